//! Rubber end-stop buffers of the Hunt–Crossley (1975) law: with the penetration
//! δ = |x| − gap > 0 and its rate δ̇ = sgn(x)·v, the buffer pushes the frame back with
//! k·δⁿ·(1 + λ·δ̇), never pulling (the max with 0: the buffer lets go as the frame leaves it).
//! The damping grows with the penetration, so the force starts from zero at contact and the
//! coefficient of restitution falls with the impact velocity, e ≈ 1 − α·v_in with
//! α = 2λ/3 for n = 1.5 (Hunt & Crossley 1975; Marhefka & Orin 1999).

use super::end_stops::{EndStops, EndStopsConfig};
use crate::damper::Stroke;
use crate::error::{Error, Result};

/// Hunt–Crossley buffers at ±gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HuntCrossley {
    /// The gap, m.
    pub gap_m: f64,
    /// k, N/m^n.
    pub stiffness_n_m: f64,
    /// n.
    pub exponent: f64,
    /// λ, s/m.
    pub damping_s_m: f64,
}

impl HuntCrossley {
    /// The built-in `hunt-crossley` of `[seat.end_stops]`, whose gap must be known (the
    /// scenario gives `ride.travel_limit_m` where `gap_m` is not given).
    pub fn build(cfg: &EndStopsConfig) -> Result<Self> {
        let gap_m = cfg.gap_m.ok_or_else(|| {
            Error::invalid(
                "seat.end_stops.gap_m",
                "given for seat.end_stops.model = \"hunt-crossley\"",
                "none",
            )
        })?;
        Ok(Self {
            gap_m,
            stiffness_n_m: cfg.stiffness_n_m,
            exponent: cfg.exponent,
            damping_s_m: cfg.damping_s_m,
        })
    }

    /// The penetration δ at the travel `x_m`, m (≤ 0 away from the buffers).
    #[inline(always)]
    pub fn penetration_m(&self, x_m: f64) -> f64 {
        x_m.abs() - self.gap_m
    }
}

impl EndStops for HuntCrossley {
    #[inline(always)]
    fn force_n(&self, s: Stroke) -> f64 {
        let delta = self.penetration_m(s.x_m);
        if delta <= 0.0 {
            return 0.0;
        }
        let sign = s.x_m.signum();
        let rate = sign * s.v_m_s;
        sign * (self.stiffness_n_m * delta.powf(self.exponent) * (1.0 + self.damping_s_m * rate)).max(0.0)
    }
    fn gap_m(&self) -> Option<f64> {
        Some(self.gap_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stops() -> HuntCrossley {
        HuntCrossley { gap_m: 0.05, stiffness_n_m: 2.0e5, exponent: 1.5, damping_s_m: 0.5 }
    }

    #[test]
    fn the_buffers_push_back_beyond_the_gap_and_never_pull() {
        let h = stops();
        let f = |x: f64, v: f64| h.force_n(Stroke { x_m: x, v_m_s: v });
        assert_eq!((f(0.049, 1.0), f(-0.0499, -1.0)), (0.0, 0.0));
        // On the floor with the sign of x: the frame is pushed back toward the middle.
        let k_only = 2.0e5 * 0.01f64.powf(1.5);
        assert!((f(0.06, 0.0) - k_only).abs() < 1e-9 && (f(-0.06, 0.0) + k_only).abs() < 1e-9);
        // Going in it is stiffer than coming out; leaving fast it lets go rather than pull.
        assert!(f(0.06, 0.5) > f(0.06, -0.5));
        assert_eq!(f(0.06, -3.0), 0.0);
        assert_eq!(f(-0.06, 3.0), 0.0);
    }
}
