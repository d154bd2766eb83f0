//! The seat's end stops, `[seat.end_stops]`: counted only (the paper's, the default) or rubber
//! buffers of the Hunt–Crossley law, by name from the list below (see [`crate::registry`]).

use crate::damper::Stroke;
use crate::error::{require_non_negative, require_positive, Error, Result};
use serde::{Deserialize, Serialize};

/// The list of built-in end stops, handed to the registry's macro `$callback` with `$args`.
#[doc(hidden)]
#[macro_export]
macro_rules! end_stop_models {
    ($callback:ident ! $args:tt) => {
        $crate::$callback! { $args
            /// No buffer: the hits of `ride.travel_limit_m` are counted, not modelled (the default).
            Counted = "none" => $crate::seat::CountedStops, $crate::seat::CountedStops::build;
            /// Buffers of the Hunt–Crossley law: F = k·δⁿ·(1 + λ·δ̇) beyond the gap.
            HuntCrossley = "hunt-crossley" => $crate::seat::HuntCrossley, $crate::seat::HuntCrossley::build;
        }
    };
}

end_stop_models!(__names!(
    /// The end stops by name (`seat.end_stops.model`).
    kind EndStopModel ("seat.end_stops.model"), default Counted;
));

end_stop_models!(__built!(
    /// Built end stops of any model.
    any AnyEndStops of EndStopModel: Debug, Clone, Copy, PartialEq;
    /// The end stops `kind` of `[seat.end_stops]` (errors name the key).
    build from EndStopsConfig;
));

/// Scenario section `seat.end_stops`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EndStopsConfig {
    /// `none` (counted only, default) or `hunt-crossley`.
    pub model: EndStopModel,
    /// The gap: |q1 − q0| where the buffers begin, m (default: `ride.travel_limit_m`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gap_m: Option<f64>,
    /// k, the buffers' stiffness, N/m^n (the unit of k·δⁿ being N).
    pub stiffness_n_m: f64,
    /// n, the exponent of the penetration, in [1, 3] (1.5: Hertz contact).
    pub exponent: f64,
    /// λ, the damping per unit penetration rate, s/m.
    pub damping_s_m: f64,
}

impl Default for EndStopsConfig {
    fn default() -> Self {
        Self {
            model: EndStopModel::Counted,
            gap_m: None,
            stiffness_n_m: 2.0e5,
            exponent: 1.5,
            damping_s_m: 0.5,
        }
    }
}

impl EndStopsConfig {
    /// Checks the section against the ride's end stops `travel_limit_m` (m); `p` is its scenario
    /// name (`seat.end_stops`).
    pub fn validate(&self, p: &str, travel_limit_m: f64) -> Result<()> {
        require_positive(&format!("{p}.stiffness_n_m"), self.stiffness_n_m)?;
        require_non_negative(&format!("{p}.damping_s_m"), self.damping_s_m)?;
        if !(1.0..=3.0).contains(&self.exponent) {
            return Err(Error::invalid(format!("{p}.exponent"), "in [1, 3]", self.exponent));
        }
        let gap = self.gap_or(travel_limit_m);
        require_positive(&format!("{p}.gap_m"), gap)?;
        if gap > travel_limit_m {
            return Err(Error::invalid(
                format!("{p}.gap_m"),
                format!("<= ride.travel_limit_m ({travel_limit_m})"),
                gap,
            ));
        }
        Ok(())
    }

    /// The gap, m: `gap_m`, or the ride's `travel_limit_m` when it is not given.
    pub fn gap_or(&self, travel_limit_m: f64) -> f64 {
        self.gap_m.unwrap_or(travel_limit_m)
    }
}

/// End stops: their force on the floor, N, at a stroke of the suspension.
pub trait EndStops {
    /// The buffers' force on the floor at `s` (the frame feels −F), N.
    fn force_n(&self, s: Stroke) -> f64;
    /// `f` (N) with the buffers' force at `s` added: stops with no force leave `f` as it is
    /// (not `f + 0.0`), so that the paper's seat sums exactly what it summed before.
    #[inline(always)]
    fn add_to(&self, f: f64, s: Stroke) -> f64 {
        f + self.force_n(s)
    }
    /// The gap where the buffers begin, m; `None` where none are modelled.
    fn gap_m(&self) -> Option<f64>;
}

/// No buffers: the hits are counted by the ride, no force.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CountedStops;

impl CountedStops {
    /// The built-in `none`.
    pub fn build(_: &EndStopsConfig) -> Result<Self> {
        Ok(Self)
    }
}

impl EndStops for CountedStops {
    fn force_n(&self, _: Stroke) -> f64 {
        0.0
    }
    #[inline(always)]
    fn add_to(&self, f: f64, _: Stroke) -> f64 {
        f
    }
    fn gap_m(&self) -> Option<f64> {
        None
    }
}

impl AnyEndStops {
    /// The buffers' force on the floor at `s`, N (0 where there are none).
    #[inline(always)]
    pub fn force_n(&self, s: Stroke) -> f64 {
        end_stop_models!(__dispatch!(self, seat::AnyEndStops, |e| e.force_n(s)))
    }

    /// `f` (N) with the buffers' force at `s` added ([`EndStops::add_to`]).
    #[inline(always)]
    pub fn add_to(&self, f: f64, s: Stroke) -> f64 {
        end_stop_models!(__dispatch!(self, seat::AnyEndStops, |e| e.add_to(f, s)))
    }

    /// The gap of modelled buffers, m; `None` for counted ones.
    pub fn gap_m(&self) -> Option<f64> {
        end_stop_models!(__dispatch!(self, seat::AnyEndStops, |e| e.gap_m()))
    }
}
