//! The figures of `ridelab hil --out`: what the rig felt and how the loop kept time.

use crate::plot::{Figure, Series};
use anyhow::Result;
use ridelab_hil::hil::TickLog;
use std::path::Path;

/// Histogram bins of the period jitter.
const JITTER_BINS: usize = 40;

/// The per-tick values the figures need, kept while the loop runs (capacity reserved up front).
pub struct HilTrace {
    time_s: Vec<f64>,
    accel_m_s2: Vec<f64>,
    command: Vec<f64>,
    command_signal: &'static ridelab::signals::Signal,
    lvdt_m: Vec<f64>,
    jitter_us: Vec<f64>,
}

impl HilTrace {
    /// A trace of `ticks` ticks; the damper is commanded in `command_signal`.
    pub fn with_capacity(ticks: usize, command_signal: &'static ridelab::signals::Signal) -> Self {
        let v = || Vec::with_capacity(ticks);
        Self { time_s: v(), accel_m_s2: v(), command: v(), command_signal, lvdt_m: v(), jitter_us: v() }
    }

    pub fn push(&mut self, t: &TickLog) {
        self.time_s.push(t.time_s);
        self.accel_m_s2.push(t.accel_m_s2);
        self.command.push(t.command);
        self.lvdt_m.push(t.lvdt_m);
        self.jitter_us.push(t.jitter_us);
    }

    /// Writes hil_cushion_accel, hil_field, hil_travel and hil_jitter (SVG and PNG) into `dir`.
    pub fn save(&self, dir: &Path) -> Result<()> {
        // Ticks without a sample carry NaN: they are gaps, not points.
        let pts = |y: &[f64]| -> Vec<(f64, f64)> {
            self.time_s.iter().zip(y).filter(|(_, y)| y.is_finite()).map(|(t, y)| (*t, *y)).collect()
        };
        Figure::new("HIL: measured acceleration", "time (s)", "accelerometer (m/s²)")
            .with(Series::line("rig sample", pts(&self.accel_m_s2)))
            .save(dir, "hil_cushion_accel")?;
        let c = self.command_signal;
        Figure::new("HIL: damper command", "time (s)", format!("{} ({})", c.name, c.unit))
            .with(Series::line("command sent", pts(&self.command)))
            .save(dir, "hil_field")?;
        Figure::new("HIL: suspension travel (LVDT)", "time (s)", "LVDT travel (m)")
            .with(Series::line("rig sample", pts(&self.lvdt_m)))
            .save(dir, "hil_travel")?;
        Figure::new("HIL: wake-up after the deadline", "jitter (µs)", "ticks per bin")
            .with(Series::markers("ticks", histogram(&self.jitter_us, JITTER_BINS)))
            .save(dir, "hil_jitter")
    }
}

/// (bin centre, count) of `bins` equal bins from 0 to the largest finite value.
fn histogram(values: &[f64], bins: usize) -> Vec<(f64, f64)> {
    let top = values.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
    let width = if top > 0.0 { top / bins as f64 } else { 1.0 };
    let mut counts = vec![0u64; bins];
    for v in values.iter().copied().filter(|v| v.is_finite() && *v >= 0.0) {
        counts[((v / width) as usize).min(bins - 1)] += 1;
    }
    counts.iter().enumerate().map(|(i, c)| ((i as f64 + 0.5) * width, *c as f64)).collect()
}

#[cfg(test)]
mod tests {
    use super::histogram;

    #[test]
    fn histogram_counts_every_value_once_in_its_bin() {
        let h = histogram(&[0.0, 1.0, 2.5, 4.0, f64::NAN], 4);
        assert_eq!(h.iter().map(|b| b.1).sum::<f64>(), 4.0);
        assert_eq!(h, vec![(0.5, 1.0), (1.5, 1.0), (2.5, 1.0), (3.5, 1.0)]);
        assert_eq!(histogram(&[0.0, 0.0], 3)[0], (0.5, 2.0), "all-zero jitter lands in the first bin");
    }
}
