//! The occupants by name (`seat.occupant`, `--occupant`), their published parameters, the
//! scenario's `[seat.fairley_griffin]` and `[seat.custom_occupant]`, and one enum of the built
//! ones dispatched once per run ([`with_occupant!`](crate::with_occupant)).
//!
//! - Fairley & Griffin (1989), the one-DOF apparent-mass model: natural frequency 5 Hz, damping
//!   ratio 0.475, a fraction of the mass fixed to the seat (0 by default).
//! - Wan & Schimmels (1995) and Boileau & Rakheja (1998), four-DOF models with the values as
//!   commonly reproduced in reviews: **unverified** against the original papers.

use super::lumped::{Link, LumpedOccupant, MAX_LINKS, MAX_MASSES};
use crate::error::{require_positive, Error, Result};
use serde::{Deserialize, Serialize};

/// What a built-in occupant is built from: the scenario's occupant sections.
#[derive(Debug, Clone, Copy)]
pub struct OccupantInputs<'a> {
    /// `[seat.fairley_griffin]`.
    pub fairley_griffin: &'a FairleyGriffinConfig,
    /// `[seat.custom_occupant]`, if given.
    pub custom: Option<&'a CustomOccupantConfig>,
}

/// The list of built-in occupants, handed to the registry's macro `$callback` with `$args`
/// (see [`crate::registry`]). Each is built at its reference mass (the rigid and
/// Fairley–Griffin models at 1 kg, the others as published or given);
/// [`AnyOccupant::for_driver`] scales it.
#[doc(hidden)]
#[macro_export]
macro_rules! occupant_models {
    ($callback:ident ! $args:tt) => {
        $crate::$callback! { $args
            /// The paper's rigid driver (default).
            Rigid = "rigid" => $crate::occupant::RigidOccupant, $crate::occupant::rigid_from;
            /// Fairley & Griffin 1989, one DOF on the contact point (`[seat.fairley_griffin]`).
            FairleyGriffin = "fairley-griffin" => $crate::occupant::LumpedOccupant<4>,
                $crate::occupant::FairleyGriffinConfig::build_from;
            /// Wan & Schimmels 1995, four DOF (unverified values).
            WanSchimmels = "wan-schimmels" => $crate::occupant::LumpedOccupant<10>,
                $crate::occupant::wan_schimmels_from;
            /// Boileau & Rakheja 1998, four DOF (unverified values).
            BoileauRakheja = "boileau-rakheja" => $crate::occupant::LumpedOccupant<10>,
                $crate::occupant::boileau_rakheja_from;
            /// The masses and links of `[seat.custom_occupant]`, up to eight masses.
            Custom = "custom" => $crate::occupant::LumpedOccupant<{ 2 * $crate::occupant::MAX_MASSES }>,
                $crate::occupant::CustomOccupantConfig::build_from;
        }
    };
}

occupant_models!(__names!(
    /// The occupants by name.
    kind OccupantModel ("occupant"), default Rigid;
));

occupant_models!(__built!(
    /// A built occupant of any model. It is not itself an [`Occupant`](super::interface::Occupant): generic
    /// code receives the concrete one through [`with_occupant!`](crate::with_occupant).
    any AnyOccupant of OccupantModel: Debug, Clone, Copy, PartialEq;
    /// The occupant `kind` at its reference mass (errors name the key).
    build from OccupantInputs<'_>;
));

/// Evaluates `$body` with `$o` bound to the concrete occupant inside an [`AnyOccupant`].
#[macro_export]
macro_rules! with_occupant {
    ($occupant:expr, |$o:ident| $body:expr) => {
        $crate::occupant_models!(__dispatch!($occupant, occupant::AnyOccupant, |$o| $body))
    };
}

impl OccupantModel {
    /// Whether the model has no mass of its own and takes the driver's (the rigid driver and
    /// Fairley–Griffin): see [`AnyOccupant::for_driver`].
    pub fn takes_driver_mass(self) -> bool {
        matches!(self, OccupantModel::Rigid | OccupantModel::FairleyGriffin)
    }

    /// Whether the model's values are as reproduced in reviews, not checked against the source.
    pub fn unverified(self) -> bool {
        matches!(self, OccupantModel::WanSchimmels | OccupantModel::BoileauRakheja)
    }
}

/// `seat.fairley_griffin`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FairleyGriffinConfig {
    /// Natural frequency of the moving mass on the seat, Hz (Fairley & Griffin 1989: 5).
    pub natural_freq_hz: f64,
    /// Its damping ratio, dimensionless (0.475).
    pub damping_ratio: f64,
    /// The fraction of the mass fixed to the seat (m0), dimensionless, in [0, 1) (default 0).
    pub fixed_fraction: f64,
}

impl Default for FairleyGriffinConfig {
    fn default() -> Self {
        Self { natural_freq_hz: 5.0, damping_ratio: 0.475, fixed_fraction: 0.0 }
    }
}

/// One link of `seat.custom_occupant.links`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkConfig {
    /// One end (0 = the seat-contact point).
    pub from: usize,
    /// The other end.
    pub to: usize,
    /// Stiffness, N/m.
    pub k_n_m: f64,
    /// Damping, N·s/m.
    pub c_ns_m: f64,
}

/// `seat.custom_occupant`: up to eight masses on the contact point, joined as a chain or a tree
/// (or with loops).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CustomOccupantConfig {
    /// The masses, kg; the first is the seat-contact point (0 = a massless point).
    pub masses_kg: Vec<f64>,
    /// The springs and dampers between them.
    pub links: Vec<LinkConfig>,
    /// The index of the head, if the model has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub head: Option<usize>,
}

/// How the occupant's mass is set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum OccupantMass {
    /// The model's masses, stiffnesses and dampings scaled so that its total is
    /// `seat.driver_mass_kg` (frequencies and damping ratios kept; default).
    #[default]
    DriverMass,
    /// The model's published masses as they are (the rigid and Fairley–Griffin models have none
    /// of their own: they take the driver mass).
    Published,
}

fn link(a: usize, b: usize, k_n_m: f64, c_ns_m: f64) -> Link {
    Link { a, b, k_n_m, c_ns_m }
}

/// Wan & Schimmels 1995 as reproduced in reviews (unverified): the contact point, then m1 36.0,
/// m2 5.5, m3 15.0, m4 (head) 4.17 kg; seat–m1 49340/2475, m1–m2 20000/330, m2–m3 10000/200,
/// m3–m4 134400/250, m1–m3 192000/909.1 (N/m / N·s/m).
pub fn wan_schimmels() -> LumpedOccupant<10> {
    LumpedOccupant::new(
        "wan-schimmels",
        &[0.0, 36.0, 5.5, 15.0, 4.17],
        &[
            link(0, 1, 49340.0, 2475.0),
            link(1, 2, 20000.0, 330.0),
            link(2, 3, 10000.0, 200.0),
            link(3, 4, 134400.0, 250.0),
            link(1, 3, 192000.0, 909.1),
        ],
        Some(4),
    )
    .expect("the published set is a valid model")
}

/// Boileau & Rakheja 1998 as reproduced in reviews (unverified): the contact point, then thighs
/// and pelvis 12.78, lower torso 8.62, chest and upper torso 28.49, head and neck 5.31 kg;
/// seat–pelvis 90000/2064, pelvis–lower torso 162800/4585, lower–upper torso 183000/4750, upper
/// torso–head 310000/400 (N/m / N·s/m).
pub fn boileau_rakheja() -> LumpedOccupant<10> {
    LumpedOccupant::new(
        "boileau-rakheja",
        &[0.0, 12.78, 8.62, 28.49, 5.31],
        &[
            link(0, 1, 90000.0, 2064.0),
            link(1, 2, 162800.0, 4585.0),
            link(2, 3, 183000.0, 4750.0),
            link(3, 4, 310000.0, 400.0),
        ],
        Some(4),
    )
    .expect("the published set is a valid model")
}

impl FairleyGriffinConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.natural_freq_hz"), self.natural_freq_hz)?;
        crate::error::require_non_negative(&format!("{p}.damping_ratio"), self.damping_ratio)?;
        if !(0.0..1.0).contains(&self.fixed_fraction) {
            return Err(Error::invalid(format!("{p}.fixed_fraction"), "in [0, 1)", self.fixed_fraction));
        }
        Ok(())
    }

    /// The model of total mass `mass_kg`: m0 = f·M fixed to the seat, m1 = (1 − f)·M on k = m1·ω²
    /// and c = 2ζ·m1·ω.
    pub fn build(&self, mass_kg: f64) -> Result<LumpedOccupant<4>> {
        let w = 2.0 * std::f64::consts::PI * self.natural_freq_hz;
        let (m0, m1) = (self.fixed_fraction * mass_kg, (1.0 - self.fixed_fraction) * mass_kg);
        LumpedOccupant::new(
            "seat.fairley_griffin",
            &[m0, m1],
            &[link(0, 1, m1 * w * w, 2.0 * self.damping_ratio * m1 * w)],
            None,
        )
    }
}

impl CustomOccupantConfig {
    /// The model (checked; errors name `seat.custom_occupant`).
    pub fn build(&self) -> Result<LumpedOccupant<{ 2 * MAX_MASSES }>> {
        let p = "seat.custom_occupant";
        if self.links.len() > MAX_LINKS {
            return Err(Error::invalid(
                format!("{p}.links"),
                format!("at most {MAX_LINKS} links"),
                self.links.len(),
            ));
        }
        let links: Vec<Link> = self.links.iter().map(|l| link(l.from, l.to, l.k_n_m, l.c_ns_m)).collect();
        LumpedOccupant::new(p, &self.masses_kg, &links, self.head)
    }
}

/// The occupant `model` at its reference mass (the rigid and Fairley–Griffin models at 1 kg,
/// the others as published or given); [`AnyOccupant::for_driver`] scales it.
pub fn build(
    model: OccupantModel,
    fairley_griffin: &FairleyGriffinConfig,
    custom: Option<&CustomOccupantConfig>,
) -> Result<AnyOccupant> {
    fairley_griffin.validate("seat.fairley_griffin")?;
    AnyOccupant::build(model, &OccupantInputs { fairley_griffin, custom })
}

impl FairleyGriffinConfig {
    /// The built-in `fairley-griffin` of `[seat.fairley_griffin]` at 1 kg.
    pub fn build_from(inputs: &OccupantInputs) -> Result<LumpedOccupant<4>> {
        inputs.fairley_griffin.build(1.0)
    }
}

/// The built-in `rigid` at its reference mass of 1 kg ([`AnyOccupant::for_driver`] gives it
/// the driver's).
pub fn rigid_from(_: &OccupantInputs) -> Result<super::rigid::RigidOccupant> {
    Ok(super::rigid::RigidOccupant::new(1.0))
}

/// The built-in `wan-schimmels`, as published.
pub fn wan_schimmels_from(_: &OccupantInputs) -> Result<LumpedOccupant<10>> {
    Ok(wan_schimmels())
}

/// The built-in `boileau-rakheja`, as published.
pub fn boileau_rakheja_from(_: &OccupantInputs) -> Result<LumpedOccupant<10>> {
    Ok(boileau_rakheja())
}

impl CustomOccupantConfig {
    /// The built-in `custom` of `[seat.custom_occupant]`, which must be given.
    pub fn build_from(inputs: &OccupantInputs) -> Result<LumpedOccupant<{ 2 * MAX_MASSES }>> {
        let custom = inputs.custom.ok_or_else(|| {
            Error::invalid(
                "seat.custom_occupant",
                "given for seat.occupant = \"custom\" (masses_kg and links)",
                "no section",
            )
        })?;
        custom.build()
    }
}

/// `match $value { AnyOccupant::V(o) => AnyOccupant::V($body), … }`: the same model, changed.
macro_rules! map_occupant {
    ($value:expr, |$o:ident| $body:expr) => {
        occupant_models!(__map!($value, occupant::AnyOccupant, |$o| $body))
    };
}

impl AnyOccupant {
    /// The occupant on the seat of a driver of `driver_mass_kg`: the rigid and Fairley–Griffin
    /// models take that mass; the multi-body models are scaled to it (`DriverMass`: masses,
    /// stiffnesses and dampings by one factor, which keeps their frequencies and damping ratios)
    /// or keep their own (`Published`).
    pub fn for_driver(self, driver_mass_kg: f64, mass: OccupantMass) -> AnyOccupant {
        if mass == OccupantMass::Published && !self.kind().takes_driver_mass() {
            return self;
        }
        let factor = driver_mass_kg / self.mass_kg();
        map_occupant!(self, |o| o.scaled(factor))
    }

    /// The mass fixed to the seat, kg: all of a rigid occupant's, the contact point's otherwise.
    pub fn fixed_mass_kg(&self) -> f64 {
        with_occupant!(self, |o| o.masses_kg()[0])
    }

    /// The damping of the links at a massless contact point, N·s/m (`None` when the contact
    /// point has mass, or for the rigid occupant).
    pub fn massless_contact_damping_ns_m(&self) -> Option<f64> {
        with_occupant!(self, |o| o.massless_contact_damping_ns_m())
    }

    /// The response at `freq_hz` on a rigid seat.
    pub fn rigid_seat_response(&self, freq_hz: f64) -> Result<super::lumped::Response> {
        with_occupant!(self, |o| o.response(freq_hz, super::lumped::Support::RigidSeat))
    }

    /// The total mass, kg.
    pub fn mass_kg(&self) -> f64 {
        use super::interface::Occupant;
        with_occupant!(self, |o| o.mass_kg())
    }
}
