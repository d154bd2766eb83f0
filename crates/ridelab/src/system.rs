//! The built models of one run: the damper, the seat with its occupant, the truck, the roads'
//! presets, the controllers' parameters and the integration step. Experiments take a `System`
//! (or the models in it) and their own configuration; the scenario file builds it.

use crate::control::{AnyController, ControlConfig, ControllerKind};
use crate::cosim::HeldSeatBlock;
use crate::damper::{Damper, DamperConfig, ErDamper};
use crate::error::{require_positive, Result};
use crate::fluid::BinghamFluid;
use crate::linear;
use crate::occupant::RigidOccupant;
use crate::road::{RoadConfig, RoadSignal};
use crate::seat::{LinearSeat, Seat, SeatConfig};
use crate::sim::{check_step, SeatOn, TruckOnRoad};
use crate::truck::{Truck, TruckConfig};
use nalgebra::DMatrix;

/// The models of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// The ER damper (with the field lag of the controllers' section).
    pub damper: ErDamper,
    /// The seat's masses, springs and cushion; `driver_mass_kg` is the occupant's mass and
    /// `nominal_driver_mass_kg` the controller's model's.
    pub seat: SeatConfig,
    /// The truck.
    pub truck: Truck,
    /// The road presets and synthesis settings.
    pub roads: RoadConfig,
    /// The controllers' parameters and sample rate.
    pub control: ControlConfig,
    /// The fixed RK4 step, s.
    pub dt_s: f64,
}

/// The paper's seat: the ER damper and a rigid driver.
pub type PaperSeat = Seat<ErDamper, RigidOccupant>;

impl Default for System {
    /// The paper as printed.
    fn default() -> Self {
        let (fluid, damper) = (BinghamFluid::default(), DamperConfig::default());
        let (seat, truck, roads, control) =
            (SeatConfig::default(), TruckConfig::default(), RoadConfig::default(), ControlConfig::default());
        // The paper's printed values, not user input: a test checks that they build.
        Self::new(&fluid, &damper, seat, truck, roads, control, 1.0e-3)
            .expect("the paper's defaults are a valid system")
    }
}

impl System {
    /// The models of the sections, each checked (errors name the scenario key), and the step
    /// checked against the fastest mode of the truck carrying the seat.
    pub fn new(
        fluid: &BinghamFluid,
        damper: &DamperConfig,
        seat: SeatConfig,
        truck: TruckConfig,
        roads: RoadConfig,
        control: ControlConfig,
        dt_s: f64,
    ) -> Result<Self> {
        fluid.validate("fluid")?;
        damper.validate("damper")?;
        seat.validate("seat")?;
        truck.validate("truck")?;
        roads.validate("road")?;
        control.validate(damper.field_max_kv_mm)?;
        let damper = ErDamper::new(damper, fluid).with_field_lag(control.field_lag_s);
        let s = Self { damper, seat, truck: Truck::new(truck), roads, control, dt_s };
        s.check_step()?;
        Ok(s)
    }

    /// Rejects a step too large for RK4 on the truck carrying the seat.
    pub fn check_step(&self) -> Result<()> {
        check_step("truck + seat", self.dt_s, &linear::eigenvalues(&self.ride_state_matrix()))
    }

    /// The same system with another driver mass (kg, > 0) on the seat.
    pub fn with_driver_mass(&self, driver_mass_kg: f64) -> Result<Self> {
        require_positive("seat.driver_mass_kg", driver_mass_kg)?;
        let mut s = self.clone();
        s.seat.driver_mass_kg = driver_mass_kg;
        s.check_step()?;
        Ok(s)
    }

    /// The occupant: a rigid driver of `seat.driver_mass_kg`.
    pub fn occupant(&self) -> RigidOccupant {
        RigidOccupant::new(self.seat.driver_mass_kg)
    }

    /// The seat with its damper and occupant.
    pub fn seat(&self) -> PaperSeat {
        Seat::new(&self.seat, self.damper, self.occupant())
    }

    /// The paper's linear seat (Eq. 10) with the actual driver mass.
    pub fn linear_seat(&self) -> LinearSeat {
        LinearSeat::new(&self.seat, &self.damper.linear(), self.seat.driver_mass_kg)
    }

    /// The controller's model: the linear seat with the nominal driver mass m20.
    pub fn nominal_seat(&self) -> LinearSeat {
        LinearSeat::new(&self.seat, &self.damper.linear(), self.seat.nominal_driver_mass_kg)
    }

    /// The built-in controller `kind` with the scenario's parameters.
    pub fn controller(&self, kind: ControllerKind) -> Result<AnyController> {
        AnyController::build(kind, &self.control, &self.nominal_seat(), &self.linear_seat())
    }

    /// The seat on the truck driven by `road`.
    pub fn ride_plant<'a>(&self, road: &'a RoadSignal) -> SeatOn<TruckOnRoad<'a>, ErDamper, RigidOccupant> {
        SeatOn { base: TruckOnRoad { truck: self.truck, road }, seat: self.seat() }
    }

    /// The state matrix of the truck carrying the seat, field off (16 × 16).
    pub fn ride_state_matrix(&self) -> DMatrix<f64> {
        let still = RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
        self.ride_plant(&still).state_matrix(&Default::default())
    }

    /// The seat under the built-in controller `kind` as a co-simulation block driven by a floor
    /// motion held over each step.
    pub fn seat_block(
        &self,
        kind: ControllerKind,
    ) -> Result<HeldSeatBlock<ErDamper, RigidOccupant, AnyController>> {
        HeldSeatBlock::held(self.seat(), self.controller(kind)?, self.dt_s, self.control.sample_rate_hz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_printed_defaults_are_a_valid_system() {
        let (fluid, damper) = (BinghamFluid::default(), DamperConfig::default());
        let cfg =
            (SeatConfig::default(), TruckConfig::default(), RoadConfig::default(), ControlConfig::default());
        assert!(System::new(&fluid, &damper, cfg.0, cfg.1, cfg.2, cfg.3, 1e-3).is_ok());
        let d = System::default();
        assert!(d.check_step().is_ok());
        assert_eq!(d.linear_seat().k1, 6300.0 + 1114.86);
        assert_eq!(d.nominal_seat().m2, 50.0);
        assert!(d.with_driver_mass(-1.0).is_err());
    }
}
