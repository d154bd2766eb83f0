//! The end stops' share of a run, where buffers are modelled: how deep the travel went beyond
//! their gap and the largest force they gave, from the samples (the force as the model reports
//! it: nothing here knows the buffers' law).

use serde::Serialize;

/// How hard a run met its end-stop buffers.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct EndStopMetrics {
    /// The deepest |travel| beyond the buffers' gap, m (0 if they were never met).
    pub max_penetration_m: f64,
    /// The largest |force| of the buffers, N.
    pub peak_force_n: f64,
}

/// The end-stop metrics of a run as its samples come, for buffers at `gap_m`; nothing where
/// they are counted only (no gap).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EndStopTally {
    gap_m: Option<f64>,
    so_far: EndStopMetrics,
}

impl EndStopTally {
    /// A tally for buffers beginning at `gap_m` (m), or none.
    pub fn new(gap_m: Option<f64>) -> Self {
        Self { gap_m, so_far: EndStopMetrics::default() }
    }

    /// Takes one sample: the travel `travel_m` (m), the buffers' force `force_n` (N).
    #[inline]
    pub fn push(&mut self, travel_m: f64, force_n: f64) {
        if let Some(gap) = self.gap_m {
            let m = &mut self.so_far;
            m.max_penetration_m = m.max_penetration_m.max(travel_m.abs() - gap);
            m.peak_force_n = m.peak_force_n.max(force_n.abs());
        }
    }

    /// The metrics so far; `None` where the buffers are not modelled.
    pub fn metrics(&self) -> Option<EndStopMetrics> {
        self.gap_m.map(|_| self.so_far)
    }
}

impl EndStopMetrics {
    /// Of several runs: the deepest and the hardest.
    pub fn worst(runs: impl IntoIterator<Item = EndStopMetrics>) -> EndStopMetrics {
        runs.into_iter().fold(EndStopMetrics::default(), |a, b| EndStopMetrics {
            max_penetration_m: a.max_penetration_m.max(b.max_penetration_m),
            peak_force_n: a.peak_force_n.max(b.peak_force_n),
        })
    }
}
