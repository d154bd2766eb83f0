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

impl EndStopMetrics {
    /// Takes one sample: the travel `travel_m` (m) against the gap `gap_m` (m), the buffers'
    /// force `force_n` (N).
    #[inline]
    pub fn push(&mut self, gap_m: f64, travel_m: f64, force_n: f64) {
        self.max_penetration_m = self.max_penetration_m.max(travel_m.abs() - gap_m);
        self.peak_force_n = self.peak_force_n.max(force_n.abs());
    }

    /// Of several runs: the deepest and the hardest.
    pub fn worst(runs: impl IntoIterator<Item = EndStopMetrics>) -> EndStopMetrics {
        runs.into_iter().fold(EndStopMetrics::default(), |a, b| EndStopMetrics {
            max_penetration_m: a.max_penetration_m.max(b.max_penetration_m),
            peak_force_n: a.peak_force_n.max(b.peak_force_n),
        })
    }
}
