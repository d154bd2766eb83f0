//! The built-in controllers by name: their scenario section and one enum that dispatches to
//! them by `match` (no dynamic dispatch per step), both from the list in `models.rs`. A user's
//! own controller does not need them.

use super::config::ControlConfig;
use super::controller::{Controller, Demand, Observation};
use super::inputs::ControllerInputs;
use super::kind::ControllerKind;

controller_models!(__built!(
    /// Any controller of [`ControllerKind`], dispatched by `match` (no dynamic dispatch per
    /// step); it forwards every method of [`Controller`].
    any AnyController of ControllerKind: Debug, Clone, Copy, PartialEq;
    /// Builds the controller `kind` from its parameters; the sliding-mode controller's model is
    /// the nominal seat (driver mass m20), the actual one is the plant it reports its poles for.
    /// The laws that give a command take it in the unit of the damper's command (the field keys
    /// for kV/mm, the voltage keys for V; zero for a damper with nothing to command).
    build from ControllerInputs<'_, ControlConfig>;
));

impl Controller for AnyController {
    fn name(&self) -> &str {
        self.kind().name()
    }

    /// Written out rather than through `with_controller!`: the two sliding-mode controllers share
    /// one arm, which the ride's step needs (one arm per name costs 1.2 % more instructions a
    /// coupled step, 1393 against 1377 under callgrind, and measured 1.06x the time). A new
    /// built-in controller's line in `models.rs` makes this match non-exhaustive until it has
    /// its arm.
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        match self {
            AnyController::Passive(c) => c.demand(obs),
            AnyController::Constant(c) => c.demand(obs),
            AnyController::Skyhook(c) => c.demand(obs),
            AnyController::SkyhookOnOff(c) => c.demand(obs),
            AnyController::Groundhook(c) => c.demand(obs),
            AnyController::Hybrid(c) => c.demand(obs),
            AnyController::Smc(c) | AnyController::SmcDesigned(c) => c.demand(obs),
            AnyController::Lqr(c) => c.demand(obs),
        }
    }

    fn reset(&mut self) {
        with_controller!(self, |c| c.reset())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_family_forwards_every_method_and_parses_every_name() {
        for kind in ControllerKind::ALL {
            assert_eq!(kind.name().parse::<ControllerKind>().unwrap(), kind);
            assert_eq!(kind.to_string(), kind.name());
        }
        assert_eq!(ControllerKind::NAMES.len(), ControllerKind::COUNT);
        let e = "fuzzy".parse::<ControllerKind>().unwrap_err().to_string();
        assert!(e.starts_with("controller must be one of passive, constant, skyhook"), "{e}");
        let system = crate::System::default();
        for kind in ControllerKind::ALL {
            let c = system.controller(kind).unwrap();
            assert_eq!((c.inner.kind(), c.name()), (kind, kind.name()));
        }
    }
}
