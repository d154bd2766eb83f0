//! The seat's scenario section (paper, Section 4.1).

use super::elements::{EndStopsConfig, FrictionConfig, SpringConfig};
use crate::error::{require_non_negative, require_positive, Result};
use crate::occupant::{AnyOccupant, OccupantInputs, OccupantMass, OccupantModel};

occupant_models!(__sectioned!(__section (
    /// Scenario section of the seat (paper, Section 4.1) and its occupant, with each built-in
    /// occupant's own section.
    pub struct SeatConfig ("seat", context ()): Debug, Clone, PartialEq {
        /// m1, mass of the seat frame, kg (paper: 20).
        pub m1_kg: f64 = 20.0,
        /// m2, the actual driver mass on the seat (the plant), kg (paper: 50; its test adds 15).
        pub driver_mass_kg: f64 = 50.0,
        /// m20, the nominal driver mass that the controller's model assumes, kg (paper: 50).
        pub nominal_driver_mass_kg: f64 = 50.0,
        /// k_s, suspension spring, N/m (paper: 6300). k1 = k_s + k_e.
        pub ks_n_m: f64 = 6300.0,
        /// k2, cushion stiffness, N/m (paper: 8228.78).
        pub k2_n_m: f64 = 8228.78,
        /// c2, cushion damping, N·s/m (paper: 152.8).
        pub c2_ns_m: f64 = 152.8,
        /// The occupant on the cushion: `rigid` (the paper's, default), `fairley-griffin`,
        /// `wan-schimmels`, `boileau-rakheja` (the two four-DOF sets unverified) or `custom`.
        pub occupant: OccupantModel = OccupantModel::Rigid,
        /// `driver-mass` (a multi-body model scaled to driver_mass_kg, default) or `published`.
        pub occupant_mass: OccupantMass = OccupantMass::DriverMass,
        /// The suspension spring: the paper's linear k_s (default) or an air spring.
        pub spring: SpringConfig = SpringConfig::default(),
        /// The linkage friction (none by default).
        pub friction: FrictionConfig = FrictionConfig::default(),
        /// The end stops: counted only (default) or Hunt–Crossley buffers.
        pub end_stops: EndStopsConfig = EndStopsConfig::default(),
    }
)));

impl SeatConfig {
    /// Checks every parameter; `p` is the scenario section (`seat`).
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.m1_kg"), self.m1_kg)?;
        require_positive(&format!("{p}.driver_mass_kg"), self.driver_mass_kg)?;
        require_positive(&format!("{p}.nominal_driver_mass_kg"), self.nominal_driver_mass_kg)?;
        require_non_negative(&format!("{p}.ks_n_m"), self.ks_n_m)?;
        require_positive(&format!("{p}.k2_n_m"), self.k2_n_m)?;
        require_non_negative(&format!("{p}.c2_ns_m"), self.c2_ns_m)?;
        self.spring.validate(&format!("{p}.spring"))?;
        self.friction.validate(&format!("{p}.friction"))?;
        self.validate_sections(&())
    }

    /// The occupant `seat.occupant` at its reference mass (errors name the key);
    /// [`AnyOccupant::for_driver`] gives it the driver's.
    pub fn occupant_model(&self) -> Result<AnyOccupant> {
        AnyOccupant::build(self.occupant, &OccupantInputs { sections: self })
    }
}
