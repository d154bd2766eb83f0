//! The end-stop guard (`[control.end_stop_guard]`), after Wu & Griffin (1997, J. Sound Vib.
//! 203): near the end stops and moving toward them, the damper gets its largest command,
//! whatever the controller asked, so that the seat is slowed before it meets the buffer; the
//! semi-active stage still applies (the damper can only resist). It wraps any controller, which
//! keeps being asked at every sample so that its own state runs on.

use super::controller::{Controller, Demand, Observation};
use crate::damper::Stroke;
use crate::error::{require_non_negative, Error, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `control.end_stop_guard`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct EndStopGuardConfig {
    /// How near the end stops' gap the guard takes over, m (0 = off, the paper's).
    pub margin_m: f64,
}

/// The guard of one seat: where it begins and what it commands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndStopGuard {
    /// |travel| from which it acts, m (the gap less the margin); infinite when off.
    from_m: f64,
    /// The damper's largest command, in its unit.
    command: f64,
}

impl EndStopGuard {
    /// The guard of `cfg` for end stops at `gap_m` (m; `None` where no gap is known) and a damper
    /// whose largest command is `largest_command`; `p` is the section's scenario name.
    pub fn new(p: &str, cfg: &EndStopGuardConfig, gap_m: Option<f64>, largest_command: f64) -> Result<Self> {
        let key = format!("{p}.margin_m");
        require_non_negative(&key, cfg.margin_m)?;
        if cfg.margin_m == 0.0 {
            return Ok(Self::off());
        }
        let gap = gap_m.ok_or_else(|| {
            Error::invalid(
                &key,
                "0 without end stops' gap (seat.end_stops.gap_m or ride.travel_limit_m)",
                cfg.margin_m,
            )
        })?;
        if cfg.margin_m > gap {
            return Err(Error::invalid(&key, format!("<= the end stops' gap ({gap} m)"), cfg.margin_m));
        }
        Ok(Self { from_m: gap - cfg.margin_m, command: largest_command })
    }

    /// No guard.
    pub fn off() -> Self {
        Self { from_m: f64::INFINITY, command: 0.0 }
    }

    /// Whether it is on.
    pub fn is_on(&self) -> bool {
        self.from_m.is_finite()
    }

    /// Whether it takes over at the stroke `s`: within the margin and moving outward.
    #[inline(always)]
    pub fn engaged(&self, s: Stroke) -> bool {
        s.x_m.abs() >= self.from_m && s.x_m * s.v_m_s > 0.0
    }
}

/// A controller with the end-stop guard around it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guarded<C> {
    /// The controller.
    pub inner: C,
    /// The guard.
    pub guard: EndStopGuard,
}

impl<C: Controller> Controller for Guarded<C> {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        let asked = self.inner.demand(obs);
        if self.guard.engaged(obs.stroke()) {
            Demand::Command(self.guard.command)
        } else {
            asked
        }
    }

    fn name(&self) -> &str {
        self.inner.name()
    }

    fn reset(&mut self) {
        self.inner.reset()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seat::PaperState;

    struct Asks(f64);
    impl Controller for Asks {
        fn demand(&mut self, _: &Observation) -> Demand {
            Demand::Force(self.0)
        }
    }

    #[test]
    fn the_guard_takes_over_only_within_its_margin_moving_outward() {
        let guard = EndStopGuard::new("g", &EndStopGuardConfig { margin_m: 0.01 }, Some(0.05), 5.0).unwrap();
        let mut c = Guarded { inner: Asks(-3.0), guard };
        let at = |x: f64, v: f64| Observation { x: PaperState::new(x, x, v, v), ..Default::default() };
        for (x, v, takes) in [
            (0.045, 0.1, true),
            (-0.045, -0.1, true),
            (0.045, -0.1, false),
            (0.039, 0.1, false),
            (0.06, 0.0, false),
        ] {
            let expected = if takes { Demand::Command(5.0) } else { Demand::Force(-3.0) };
            assert_eq!(c.demand(&at(x, v)), expected, "x {x}, v {v}");
        }
        let off = EndStopGuard::new("g", &EndStopGuardConfig::default(), None, 5.0).unwrap();
        assert!(!off.is_on() && !off.engaged(Stroke { x_m: 1e9, v_m_s: 1.0 }));
        let e = EndStopGuard::new("g", &EndStopGuardConfig { margin_m: 0.06 }, Some(0.05), 5.0).unwrap_err();
        assert_eq!(e.to_string(), "g.margin_m must be <= the end stops' gap (0.05 m), got 0.06");
        assert!(EndStopGuard::new("g", &EndStopGuardConfig { margin_m: -1.0 }, Some(0.05), 5.0).is_err());
        assert!(EndStopGuard::new("g", &EndStopGuardConfig { margin_m: 0.01 }, None, 5.0).is_err());
    }
}
