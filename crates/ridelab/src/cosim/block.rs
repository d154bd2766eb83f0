//! A co-simulation block: named inputs held over each step, named outputs, `step(dt)`.

use crate::error::{Error, Result};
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
    /// Sets input `index` (of [`inputs`](Block::inputs)), held from now until it is set again.
    fn set_input(&mut self, index: usize, value: f64);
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
        self.set_input(i, value);
        Ok(())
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

/// The number of internal steps of `internal_s` in a communication step `dt_s`: an error unless
/// it is a whole number ≥ 1.
pub(crate) fn whole_steps(dt_s: f64, internal_s: f64) -> Result<u64> {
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
