//! `weighting`: an ISO 2631-1 frequency weighting at its nominal one-third-octave frequencies.

use ridelab::comfort::{nominal_third_octaves, Weighting};
use serde::{Serialize, Serializer};

/// The weighting's factors at the nominal one-third-octave frequencies of its band.
#[derive(Debug, Clone, Copy)]
pub struct WeightingTable {
    /// The weighting: Wk, Wd, Wf, Wc, We, Wj or Wb.
    pub weighting: Weighting,
}

/// |W(f)| at the nominal frequencies.
pub struct WeightingReport {
    /// The weighting.
    pub weighting: Weighting,
    /// The band shown, Hz: 0.02-4 for Wf (motion sickness), 0.1-400 for the others.
    pub band_hz: (f64, f64),
    /// (frequency, Hz; |W(f)|) at each nominal one-third-octave frequency of the band.
    pub rows: Vec<(f64, f64)>,
}

impl WeightingTable {
    /// The table.
    pub fn run(&self) -> WeightingReport {
        let w = self.weighting;
        let (lo, hi) = if w == Weighting::Wf { (0.02, 4.0) } else { (0.1, 400.0) };
        let rows = nominal_third_octaves()
            .into_iter()
            .filter(|&(_, f)| f >= lo && f <= hi)
            .map(|(_, f)| (f, w.factor(f)))
            .collect();
        WeightingReport { weighting: w, band_hz: (lo, hi), rows }
    }
}

impl Serialize for WeightingReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        serde_json::json!({
            "weighting": self.weighting,
            "freq_hz": self.rows.iter().map(|r| r.0).collect::<Vec<_>>(),
            "factor": self.rows.iter().map(|r| r.1).collect::<Vec<_>>(),
        })
        .serialize(s)
    }
}
