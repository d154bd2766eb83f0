//! The occupants by name (`seat.occupant`, `--occupant`) and one enum of the built ones
//! dispatched once per run ([`with_occupant!`](crate::with_occupant)), from the list below; each
//! model is a file of its own (`rigid.rs`, `fairley_griffin.rs`, `published.rs`, `custom.rs`),
//! its section a field of the seat's (`[seat.fairley_griffin]`, `[seat.custom_occupant]`).

use crate::error::Result;
use crate::registry::HasSection;
use serde::{Deserialize, Serialize};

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
            Rigid = "rigid" => $crate::occupant::RigidOccupant, $crate::occupant::RigidOccupant::build;
            /// Fairley & Griffin 1989, one DOF on the contact point (`[seat.fairley_griffin]`).
            FairleyGriffin = "fairley-griffin" => $crate::occupant::LumpedOccupant<4>,
                $crate::occupant::FairleyGriffinConfig::build_from
                [fairley_griffin: $crate::occupant::FairleyGriffinConfig];
            /// Wan & Schimmels 1995, four DOF (unverified values).
            WanSchimmels = "wan-schimmels" => $crate::occupant::LumpedOccupant<10>,
                $crate::occupant::wan_schimmels_from;
            /// Boileau & Rakheja 1998, four DOF (unverified values).
            BoileauRakheja = "boileau-rakheja" => $crate::occupant::LumpedOccupant<10>,
                $crate::occupant::boileau_rakheja_from;
            /// The masses and links of `[seat.custom_occupant]`, up to eight masses.
            Custom = "custom" => $crate::occupant::LumpedOccupant<{ 2 * $crate::occupant::MAX_MASSES }>,
                $crate::occupant::CustomOccupantConfig::build_from
                [custom_occupant: Option<$crate::occupant::CustomOccupantConfig>];
        }
    };
}

occupant_models!(__names!(
    /// The occupants by name.
    kind OccupantModel ("occupant"), default Rigid;
));

occupant_models!(__sectioned!(__bound (
    /// What holds every built-in occupant's own section (the seat's section): the occupants are
    /// built from it without importing the seat.
    pub trait OccupantSections
)));

/// What a built-in occupant is built from: the section that holds the occupants' own (the
/// seat's), each read through [`HasSection`].
#[derive(Clone, Copy)]
pub struct OccupantInputs<'a> {
    /// The sections.
    pub sections: &'a dyn OccupantSections,
}

impl<'a, S> HasSection<S> for OccupantInputs<'a>
where
    dyn OccupantSections + 'a: HasSection<S>,
{
    fn section(&self) -> &S {
        self.sections.section()
    }
}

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
