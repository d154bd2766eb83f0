//! The suspension's elements together: the spring, the linkage friction and the end stops, which
//! act beside the damper between the floor and the seat frame.

use super::super::config::SeatConfig;
use super::end_stops::{AnyEndStops, CountedStops};
use super::friction::Friction;
use super::linear_spring::LinearSpring;
use super::spring::{AnySpring, SpringInputs};
use crate::damper::Stroke;
use crate::error::Result;

/// The spring, the friction and the end stops of a seat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuspensionElements {
    /// The spring.
    pub spring: AnySpring,
    /// The linkage friction.
    pub friction: Friction,
    /// The end stops.
    pub end_stops: AnyEndStops,
}

impl SuspensionElements {
    /// The paper's: the linear spring `ks_n_m` (N/m), no friction, the end stops counted only.
    pub fn paper(ks_n_m: f64) -> Self {
        Self {
            spring: AnySpring::Linear(LinearSpring { stiffness_n_m: ks_n_m }),
            friction: Friction::none(),
            end_stops: AnyEndStops::Counted(CountedStops),
        }
    }

    /// The elements of the checked section `cfg` ([`SeatConfig::validate`]: `seat.spring`,
    /// `seat.friction`; `seat.end_stops`, whose gap must be given: the scenario gives
    /// `ride.travel_limit_m`), the spring carrying m1 and the driver.
    pub fn build(cfg: &SeatConfig) -> Result<Self> {
        let inputs = SpringInputs {
            config: &cfg.spring,
            ks_n_m: cfg.ks_n_m,
            carried_mass_kg: cfg.m1_kg + cfg.driver_mass_kg,
        };
        Ok(Self {
            spring: AnySpring::build(cfg.spring.model, &inputs)?,
            friction: Friction::new(&cfg.friction),
            end_stops: AnyEndStops::build(cfg.end_stops.model, &cfg.end_stops)?,
        })
    }

    /// Whether these are the paper's elements: a linear spring, no friction, counted end stops.
    pub fn is_paper(&self) -> bool {
        matches!(self.spring, AnySpring::Linear(_))
            && !self.friction.is_on()
            && self.end_stops.gap_m().is_none()
    }

    /// The same elements, the spring carrying `mass_kg` (the frame and its load).
    pub fn carrying(&self, mass_kg: f64) -> Self {
        Self { spring: self.spring.carrying(mass_kg), ..*self }
    }

    /// The suspension's force on the floor at the stroke `s` with the damper's `damper_n`, N:
    /// spring, damper, then the friction and the buffers where there are any.
    ///
    /// The paper's elements take one predictable test and sum exactly k_s·x + F_d, as before
    /// the elements existed; the others' code is kept out of line, so that it does not weigh on
    /// the paper's step (inlined, it made the coupled step 20–25 % slower: `cargo bench`,
    /// `coupled_rk4_step`).
    #[inline(always)]
    pub fn force_n(&self, s: Stroke, damper_n: f64) -> f64 {
        match (self.spring, self.friction.is_on(), self.end_stops) {
            (AnySpring::Linear(k), false, AnyEndStops::Counted(_)) => k.stiffness_n_m * s.x_m + damper_n,
            _ => self.modelled_force_n(s, damper_n),
        }
    }

    /// [`force_n`](Self::force_n) of any elements.
    #[inline(never)]
    fn modelled_force_n(&self, s: Stroke, damper_n: f64) -> f64 {
        let f = self.spring.force_n(s.x_m) + damper_n;
        let f = if self.friction.is_on() { f + self.friction.force_n(s.v_m_s) } else { f };
        self.end_stops.add_to(f, s)
    }

    /// The linear part: the spring's small-amplitude stiffness, no friction, no buffers (what
    /// `modes`, the LQR and the sliding-mode controller's model take).
    pub fn linearised(&self) -> Self {
        Self::paper(self.spring.stiffness_n_m())
    }
}
