//! A co-simulation block: named inputs held over each step, named outputs, `step(dt)`.

use crate::error::{Error, Num, Result};
use crate::signals::Signal;

/// A system with named inputs and outputs advanced by communication steps, for an external
/// driver: another simulator one step at a time, Python, the FMU's importer. Inputs are held
/// over each step; the block integrates internally at its own step.
///
/// # Example: the paper's seat driven one millisecond at a time
/// ```
/// use ridelab::cosim::Block;
///
/// let system = ridelab::System::default();
/// let mut block = system.seat_block(ridelab::control::ControllerKind::Passive).unwrap();
/// let (amp, w) = (0.02, 2.0 * std::f64::consts::PI * 1.6);
/// let mut q2_max: f64 = 0.0;
/// for k in 0..10_000 {
///     let t = k as f64 * 1e-3;
///     block.set("floor_m", amp * (w * t).sin()).unwrap();
///     block.set("floor_velocity_m_s", amp * w * (w * t).cos()).unwrap();
///     block.step(1e-3).unwrap();
///     if t > 5.0 {
///         q2_max = q2_max.max(block.get("q2_m").unwrap().abs());
///     }
/// }
/// // Near the passive transmissibility peak (≈ 2.07 at 1.6 Hz): about 41 mm.
/// assert!((q2_max / amp - 2.07).abs() < 0.05, "{q2_max}");
/// ```
pub trait Block {
    /// The input signals.
    fn inputs(&self) -> &[Signal];
    /// The output signals.
    fn outputs(&self) -> &[Signal];
    /// The largest magnitude input `index` accepts, in its unit (a bound on what a driver may
    /// plausibly send, not a model limit: beyond it the inputs are a driver's fault, not a ride).
    fn input_bound(&self, index: usize) -> f64;
    /// Sets input `index` (of [`inputs`](Block::inputs)), held from now until it is set again.
    /// A value refused by [`check_input`](Block::check_input) is an error and changes nothing.
    fn set_input(&mut self, index: usize, value: f64) -> Result<()>;
    /// Output `index` (of [`outputs`](Block::outputs)) at the current time.
    fn output(&self, index: usize) -> f64;
    /// Advances by `dt_s`, a whole number of internal steps.
    fn step(&mut self, dt_s: f64) -> Result<()>;
    /// Back to rest at t = 0 with the inputs at zero.
    fn reset(&mut self);
    /// The time, s.
    fn time_s(&self) -> f64;
    /// The internal integration step, s.
    fn internal_step_s(&self) -> f64;

    /// Whether input `index` accepts `value`: finite and within [`input_bound`](Block::input_bound).
    fn check_input(&self, index: usize, value: f64) -> Result<()> {
        let Some(signal) = self.inputs().get(index) else {
            return Err(Error::invalid("input index", format!("< {}", self.inputs().len()), index));
        };
        let bound = self.input_bound(index);
        if value.is_finite() && value.abs() <= bound {
            Ok(())
        } else {
            Err(Error::invalid(
                signal.name,
                format!("finite, |value| ≤ {} {}", Num(bound), signal.unit),
                value,
            ))
        }
    }
    /// The internal steps of a communication step `dt_s`: a whole number ≥ 1 of
    /// [`internal_step_s`](Block::internal_step_s), at most [`MAX_STEPS_PER_CALL`] (so that one call
    /// cannot run for hours: the longest communication step is that many internal steps).
    fn steps_in(&self, dt_s: f64) -> Result<u64> {
        let internal_s = self.internal_step_s();
        let n = whole_steps(dt_s, internal_s)?;
        if n > MAX_STEPS_PER_CALL {
            return Err(Error::invalid(
                "communication step (s)",
                format!(
                    "at most {MAX_STEPS_PER_CALL} internal steps of sim.dt_s = {} s, i.e. ≤ {} s (step in several calls)",
                    Num(internal_s),
                    Num(MAX_STEPS_PER_CALL as f64 * internal_s)
                ),
                dt_s,
            ));
        }
        Ok(n)
    }

    /// The index of the input `name`.
    fn input_index(&self, name: &str) -> Result<usize> {
        index_of(self.inputs(), name, "input")
    }
    /// The index of the output `name`.
    fn output_index(&self, name: &str) -> Result<usize> {
        index_of(self.outputs(), name, "output")
    }
    /// Sets the input `name`.
    fn set(&mut self, name: &str, value: f64) -> Result<()> {
        let i = self.input_index(name)?;
        self.set_input(i, value)
    }
    /// The output `name` at the current time.
    fn get(&self, name: &str) -> Result<f64> {
        Ok(self.output(self.output_index(name)?))
    }
}

/// A [`Block`] that can be sent to another thread and copied behind its box: what
/// [`System::seat_block`](crate::System::seat_block) returns for any seat of the scenario, so
/// that the FMU can save and restore its state (`fmi2GetFMUstate`) whatever the models are.
pub trait BoxedBlock: Block + Send {
    /// A copy of the block, state and inputs included.
    fn boxed_clone(&self) -> Box<dyn BoxedBlock>;
}

impl<T: Block + Clone + Send + 'static> BoxedBlock for T {
    fn boxed_clone(&self) -> Box<dyn BoxedBlock> {
        Box::new(self.clone())
    }
}

impl Clone for Box<dyn BoxedBlock> {
    fn clone(&self) -> Self {
        self.boxed_clone()
    }
}

impl std::fmt::Debug for dyn BoxedBlock {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.outputs().iter().map(|s| s.name).collect();
        write!(f, "Block {{ t: {} s, outputs: {} }}", self.time_s(), names.join(", "))
    }
}

fn index_of(signals: &[Signal], name: &str, what: &str) -> Result<usize> {
    signals.iter().position(|s| s.name == name).ok_or_else(|| {
        let names: Vec<&str> = signals.iter().map(|s| s.name).collect();
        Error::invalid(what, format!("one of {}", names.join(", ")), format!("\"{name}\""))
    })
}

/// The most internal steps one [`Block::step`] takes (10⁶: 1000 s at the paper's 1 ms, well under
/// a second of work), stated in the FMU's model description as its longest communication step.
pub const MAX_STEPS_PER_CALL: u64 = 1_000_000;

/// The number of internal steps of `internal_s` in a communication step `dt_s`: an error unless
/// it is a whole number ≥ 1.
fn whole_steps(dt_s: f64, internal_s: f64) -> Result<u64> {
    let n = (dt_s / internal_s).round();
    if !(dt_s.is_finite() && n >= 1.0 && (n * internal_s - dt_s).abs() <= 1e-9 * dt_s) {
        return Err(Error::invalid(
            "communication step (s)",
            format!("a whole multiple ≥ 1 of the internal step sim.dt_s = {internal_s} s"),
            dt_s,
        ));
    }
    Ok(n as u64)
}
