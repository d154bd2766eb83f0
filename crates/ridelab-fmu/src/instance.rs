//! One instance of the FMU as safe Rust: the phases of FMI 2.0 Co-Simulation, the parameters as
//! scenario keys applied at the end of initialisation, the block stepped in communication steps.

use crate::vars::{guid, variables, Causality, Var, FIRST_INPUT, FIRST_OUTPUT};
use ridelab::cosim::BoxedBlock;
use ridelab::scenario::Scenario;
use std::sync::Arc;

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

/// An instance: the scenario it was made with, its variables, the parameters set since, the
/// block (the seat of the scenario's models, whichever they are).
#[derive(Debug, Clone)]
pub struct Instance {
    /// The scenario in the FMU's resources.
    base: Scenario,
    /// Its variables (shared by the instance's saved states).
    vars: Arc<[Var]>,
    /// Parameters set since instantiation, by scenario key.
    pending: Vec<(String, f64)>,
    /// The held inputs: floor_m, floor_velocity_m_s.
    inputs: [f64; 2],
    block: Option<Box<dyn BoxedBlock>>,
    phase: Phase,
    start_s: f64,
}

impl Instance {
    /// An instance of the seat under `scenario` (its controller is `control.controller`); an
    /// error when the scenario's models cannot be built.
    pub fn new(scenario: Scenario) -> Result<Self, String> {
        let vars = variables(&scenario)?.into();
        Ok(Self::fresh(scenario, vars))
    }

    fn fresh(base: Scenario, vars: Arc<[Var]>) -> Self {
        Self {
            base,
            vars,
            pending: Vec::new(),
            inputs: [0.0; 2],
            block: None,
            phase: Phase::Instantiated,
            start_s: 0.0,
        }
    }

    /// The GUID of the instance's variables: the one its `modelDescription.xml` states.
    pub fn guid(&self) -> String {
        guid(&self.vars)
    }

    fn var(&self, vr: u32) -> Result<&Var, String> {
        self.vars.iter().find(|v| v.vr == vr).ok_or_else(|| format!("no variable with value reference {vr}"))
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The scenario with the parameters set so far.
    pub fn scenario(&self) -> Result<Scenario, String> {
        let mut s = self.base.clone();
        let pending: Vec<(&str, f64)> = self.pending.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        s.set_many(&pending).map_err(|e| e.to_string())?;
        Ok(s)
    }

    fn build(&self) -> Result<Box<dyn BoxedBlock>, String> {
        let s = self.scenario()?;
        let system = s.system().map_err(|e| e.to_string())?;
        let mut b = system.seat_block(s.control.controller).map_err(|e| e.to_string())?;
        for (i, v) in self.inputs.iter().enumerate() {
            b.set_input(i, *v).map_err(|e| e.to_string())?;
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
        let var = self.var(vr)?;
        if !value.is_finite() {
            return Err(format!("{} must be finite, got {value:?}", var.name));
        }
        match var.causality {
            Causality::Input => {
                let bound = var.bound.unwrap_or(f64::INFINITY);
                if value.abs() > bound {
                    return Err(format!(
                        "{} must be within ±{bound:?} {} (the model description's min and max), got {value:?}",
                        var.name, var.unit
                    ));
                }
                let i = (vr - FIRST_INPUT) as usize;
                if let Some(b) = self.block.as_mut() {
                    b.set_input(i, value).map_err(|e| e.to_string())?;
                }
                self.inputs[i] = value;
                Ok(())
            }
            Causality::Output => Err(format!("{} is an output: it cannot be set", var.name)),
            Causality::Parameter => match self.phase {
                Phase::Instantiated | Phase::Initializing => {
                    let key = var.name.clone();
                    self.pending.retain(|(k, _)| *k != key);
                    self.pending.push((key, value));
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
        let var = self.var(vr)?;
        match var.causality {
            Causality::Input => Ok(self.inputs[(vr - FIRST_INPUT) as usize]),
            Causality::Parameter => {
                let set = self.pending.iter().rev().find(|(k, _)| *k == var.name).map(|(_, v)| *v);
                match set {
                    Some(v) => Ok(v),
                    None => self.base.get_f64(&var.name).map_err(|e| e.to_string()),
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
                Ok(block.output((vr - FIRST_OUTPUT) as usize))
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
        *self = Self::fresh(self.base.clone(), self.vars.clone());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_phases_parameters_and_steps_of_fmi2() {
        let mut i = Instance::new(Scenario::default()).unwrap();
        i.set_real(100, 65.0).unwrap();
        assert_eq!(i.get_real(100).unwrap(), 65.0);
        assert!(i.do_step(0.0, 1e-3).is_err(), "no step before initialisation");
        i.enter_initialization().unwrap();
        i.exit_initialization().unwrap();
        let e = i.set_real(100, 70.0).unwrap_err();
        assert!(e.contains("fixed parameter"), "{e}");
        assert!(i.set_real(999, 1.0).unwrap_err().contains("999"));
        assert!(i.set_real(1, f64::NAN).is_err());
        let e = i.set_real(1, 1e300).unwrap_err();
        assert_eq!(e, "floor_m must be within ±1.0 m (the model description's min and max), got 1e300");
        assert!(i.set_real(2, -10.5).unwrap_err().contains("floor_velocity_m_s"));
        i.set_real(1, 0.01).unwrap();
        i.do_step(0.0, 1e-3).unwrap();
        assert!(i.do_step(0.0, 1e-3).unwrap_err().contains("currentCommunicationPoint"));
        assert!(i.do_step(1e-3, 1.5e-3).unwrap_err().contains("whole multiple"));
        i.do_step(1e-3, 4e-3).unwrap();
        let e = i.do_step(5e-3, 1e9).unwrap_err();
        assert!(e.contains("at most 1000000 internal steps") && e.contains("≤ 1000 s"), "{e}");
        assert!(i.get_real(11).unwrap() > 0.0, "the seat rises with the floor");
        i.reset();
        assert_eq!((i.phase(), i.get_real(100).unwrap()), (Phase::Instantiated, 50.0));
    }

    #[test]
    fn an_invalid_parameter_is_refused_at_initialisation_naming_it() {
        let mut i = Instance::new(Scenario::default()).unwrap();
        i.set_real(100, -5.0).unwrap();
        i.enter_initialization().unwrap();
        assert_eq!(i.exit_initialization().unwrap_err(), "seat.driver_mass_kg must be > 0, got -5");
    }
}
