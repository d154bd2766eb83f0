//! One instance of the FMU as safe Rust: the phases of FMI 2.0 Co-Simulation, the parameters as
//! scenario keys applied at the end of initialisation, the block stepped in communication steps.

use crate::vars::{by_vr, Causality};
use ridelab::control::{AnyController, Guarded};
use ridelab::cosim::{Block, HeldSeatBlock};
use ridelab::damper::ErDamper;
use ridelab::occupant::RigidOccupant;
use ridelab::scenario::Scenario;

/// The seat block of the FMU: the ER seat (the FMU's variables are its signals).
pub type SeatFmuBlock = HeldSeatBlock<ErDamper, RigidOccupant, Guarded<AnyController>>;

/// Where an instance is in its life (FMI 2.0, section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`: parameters may be set.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initializing,
    /// Stepping.
    Stepping,
    /// After `fmi2Terminate`.
    Terminated,
}

/// An instance: the scenario it was made with, the parameters set since, the block.
#[derive(Debug, Clone)]
pub struct Instance {
    /// The scenario in the FMU's resources.
    base: Scenario,
    /// Parameters set since instantiation, by scenario key.
    pending: Vec<(&'static str, f64)>,
    /// The held inputs: floor_m, floor_velocity_m_s.
    inputs: [f64; 2],
    block: Option<SeatFmuBlock>,
    phase: Phase,
    start_s: f64,
}

impl Instance {
    /// An instance of the seat under `scenario` (its controller is `control.controller`).
    pub fn new(scenario: Scenario) -> Self {
        Self {
            base: scenario,
            pending: Vec::new(),
            inputs: [0.0; 2],
            block: None,
            phase: Phase::Instantiated,
            start_s: 0.0,
        }
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The scenario with the parameters set so far.
    pub fn scenario(&self) -> Result<Scenario, String> {
        let mut s = self.base.clone();
        s.set_many(&self.pending).map_err(|e| e.to_string())?;
        Ok(s)
    }

    fn build(&self) -> Result<SeatFmuBlock, String> {
        let s = self.scenario()?;
        let system = s.system().map_err(|e| e.to_string())?;
        paper_seat_only(&system)?;
        let controller = system.controller(s.control.controller).map_err(|e| e.to_string())?;
        let mut b =
            HeldSeatBlock::held(system.er_seat(), controller, system.dt_s, system.control.sample_rate_hz)
                .map_err(|e| e.to_string())?;
        for (i, v) in self.inputs.iter().enumerate() {
            b.set_input(i, *v);
        }
        Ok(b)
    }

    /// `fmi2SetupExperiment`: the start time.
    pub fn setup(&mut self, start_s: f64) -> Result<(), String> {
        if !start_s.is_finite() {
            return Err(format!("startTime must be finite, got {start_s}"));
        }
        self.start_s = start_s;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Result<(), String> {
        match self.phase {
            Phase::Instantiated => {
                self.phase = Phase::Initializing;
                Ok(())
            }
            p => Err(format!("fmi2EnterInitializationMode in phase {p:?}")),
        }
    }

    /// `fmi2ExitInitializationMode`: the parameters are checked and the block is built.
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        if self.phase != Phase::Initializing {
            return Err(format!("fmi2ExitInitializationMode in phase {:?}", self.phase));
        }
        self.block = Some(self.build()?);
        self.phase = Phase::Stepping;
        Ok(())
    }

    /// `fmi2SetReal` of one variable.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let var = by_vr(vr).ok_or_else(|| format!("no variable with value reference {vr}"))?;
        if !value.is_finite() {
            return Err(format!("{} must be finite, got {value}", var.name));
        }
        match var.causality {
            Causality::Input => {
                let i = (vr - 1) as usize;
                self.inputs[i] = value;
                if let Some(b) = self.block.as_mut() {
                    b.set_input(i, value);
                }
                Ok(())
            }
            Causality::Output => Err(format!("{} is an output: it cannot be set", var.name)),
            Causality::Parameter => match self.phase {
                Phase::Instantiated | Phase::Initializing => {
                    self.pending.retain(|(k, _)| *k != var.name);
                    self.pending.push((var.name, value));
                    Ok(())
                }
                _ => Err(format!(
                    "{} is a fixed parameter: set it before fmi2ExitInitializationMode",
                    var.name
                )),
            },
        }
    }

    /// `fmi2GetReal` of one variable.
    pub fn get_real(&self, vr: u32) -> Result<f64, String> {
        let var = by_vr(vr).ok_or_else(|| format!("no variable with value reference {vr}"))?;
        match var.causality {
            Causality::Input => Ok(self.inputs[(vr - 1) as usize]),
            Causality::Parameter => {
                let set = self.pending.iter().rev().find(|(k, _)| *k == var.name).map(|(_, v)| *v);
                match set {
                    Some(v) => Ok(v),
                    None => self.base.get_f64(var.name).map_err(|e| e.to_string()),
                }
            }
            Causality::Output => {
                let fresh;
                let block = match &self.block {
                    Some(b) => b,
                    None => {
                        fresh = self.build()?;
                        &fresh
                    }
                };
                block.get(var.name).map_err(|e| e.to_string())
            }
        }
    }

    /// `fmi2DoStep` from `t_s` over `h_s`.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), String> {
        if self.phase != Phase::Stepping {
            return Err(format!("fmi2DoStep in phase {:?}", self.phase));
        }
        let Some(b) = self.block.as_mut() else { return Err("no model".into()) };
        let now = self.start_s + b.time_s();
        if (t_s - now).abs() > 1e-9 * now.abs().max(1.0) {
            return Err(format!("currentCommunicationPoint {t_s} s is not the FMU's time {now} s"));
        }
        b.step(h_s).map_err(|e| e.to_string())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) {
        self.phase = Phase::Terminated;
    }

    /// `fmi2Reset`: back to the state after instantiation (parameters and inputs as in the FMU).
    pub fn reset(&mut self) {
        *self = Instance::new(self.base.clone());
    }
}

/// Refuses a system whose seat is not the paper's: the FMU's variables are the paper's seat's
/// (its command output is `field_kv_mm`, its model the ER damper, the rigid driver and the
/// linear spring without friction or buffers).
pub fn paper_seat_only(system: &ridelab::System) -> Result<(), String> {
    if system.is_paper_seat() {
        return Ok(());
    }
    Err(format!(
        "damper.model = \"{}\", seat.occupant = \"{}\", seat.spring.model = \"{}\", seat.friction.force_n = {}, seat.end_stops.model = \"{}\": the FMU's variables are the paper's seat's (its command output is field_kv_mm); use \"er\", \"rigid\", \"linear\", 0 and \"none\"",
        system.damper.kind(),
        system.seat.occupant,
        system.seat.spring.model,
        system.seat.friction.force_n,
        system.seat.end_stops.model
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_phases_parameters_and_steps_of_fmi2() {
        let mut i = Instance::new(Scenario::default());
        i.set_real(100, 65.0).unwrap();
        assert_eq!(i.get_real(100).unwrap(), 65.0);
        assert!(i.do_step(0.0, 1e-3).is_err(), "no step before initialisation");
        i.enter_initialization().unwrap();
        i.exit_initialization().unwrap();
        let e = i.set_real(100, 70.0).unwrap_err();
        assert!(e.contains("fixed parameter"), "{e}");
        assert!(i.set_real(999, 1.0).unwrap_err().contains("999"));
        assert!(i.set_real(1, f64::NAN).is_err());
        i.set_real(1, 0.01).unwrap();
        i.do_step(0.0, 1e-3).unwrap();
        assert!(i.do_step(0.0, 1e-3).unwrap_err().contains("currentCommunicationPoint"));
        assert!(i.do_step(1e-3, 1.5e-3).unwrap_err().contains("whole multiple"));
        i.do_step(1e-3, 4e-3).unwrap();
        assert!(i.get_real(11).unwrap() > 0.0, "the seat rises with the floor");
        i.reset();
        assert_eq!((i.phase(), i.get_real(100).unwrap()), (Phase::Instantiated, 50.0));
    }

    #[test]
    fn an_invalid_parameter_is_refused_at_initialisation_naming_it() {
        let mut i = Instance::new(Scenario::default());
        i.set_real(100, -5.0).unwrap();
        i.enter_initialization().unwrap();
        assert_eq!(i.exit_initialization().unwrap_err(), "seat.driver_mass_kg must be > 0, got -5");
    }
}
