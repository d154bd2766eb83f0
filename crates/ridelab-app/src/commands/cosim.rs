//! `cosim`: the seat block driven by a floor motion, one communication step per sample with the
//! inputs held over it, as a co-simulation master (or the FMU's importer) would.

use crate::error::{Error, Result};
use crate::groups::Control;
use crate::input::Input;
use ridelab::control::ControllerKind;
use serde::{Serialize, Serializer};

/// A floor motion sampled at communication points, and where each sample came from.
pub struct FloorMotion<'a> {
    /// Communication points, s.
    pub time_s: &'a [f64],
    /// Floor displacement at each point, m.
    pub floor_m: &'a [f64],
    /// Floor velocity at each point, m/s.
    pub floor_velocity_m_s: &'a [f64],
    /// Where the samples came from, for errors (`floor.csv`).
    pub source: &'a str,
    /// The line of sample `k` in `source`.
    pub line_of: &'a dyn Fn(usize) -> u64,
}

/// The seat block of the request's controller over a floor motion.
#[derive(Debug, Clone, Default)]
pub struct Cosim {
    /// The controller and driver.
    pub control: Control,
}

/// The block's outputs at every communication point after the first.
pub struct CosimReport {
    /// The controller of the block.
    pub controller: ControllerKind,
    /// The communication points after the first, s.
    pub time_s: Vec<f64>,
    /// The block's output names, in its order.
    pub outputs: Vec<&'static str>,
    /// Each output at `time_s`.
    pub columns: Vec<Vec<f64>>,
    /// The smallest and largest driver displacement q2, m.
    pub q2_range_m: (f64, f64),
}

impl Cosim {
    /// Steps the block over `floor` on `input`.
    pub fn run(&self, input: &Input, floor: &FloorMotion) -> Result<CosimReport> {
        let p = input.prepare(|s| {
            s.with(&self.control);
        })?;
        let controller = p.scenario.control.controller;
        let (time, q0, v0) = (floor.time_s, floor.floor_m, floor.floor_velocity_m_s);
        if time.len() < 2 {
            return Err(Error::Input(format!(
                "{}: at least 2 rows are needed, got {}",
                floor.source,
                time.len()
            )));
        }
        let mut block = p.system.seat_block(controller)?;
        let outputs: Vec<&'static str> = block.outputs().iter().map(|s| s.name).collect();
        let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(time.len()); outputs.len()];
        let mut time_s = Vec::with_capacity(time.len());
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        let q2 = block.output_index("q2_m")?;
        let (source, line_of) = (&floor.source, &floor.line_of);
        let row = |k: usize| move |error| Error::By { by: format!("{source}:{}", line_of(k)), error };
        for k in 0..time.len() - 1 {
            block.set_input(0, q0[k]).and_then(|()| block.set_input(1, v0[k])).map_err(row(k))?;
            block.step(time[k + 1] - time[k]).map_err(row(k + 1))?;
            time_s.push(time[k + 1]);
            for (i, c) in columns.iter_mut().enumerate() {
                c.push(block.output(i));
            }
            lo = lo.min(block.output(q2));
            hi = hi.max(block.output(q2));
        }
        Ok(CosimReport { controller, time_s, outputs, columns, q2_range_m: (lo, hi) })
    }
}

impl Serialize for CosimReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (lo, hi) = self.q2_range_m;
        serde_json::json!({
            "controller": self.controller.name(),
            "steps": self.time_s.len(),
            "end_time_s": self.time_s.last(),
            "q2_range_m": [lo, hi],
            "outputs": self.outputs,
        })
        .serialize(s)
    }
}
