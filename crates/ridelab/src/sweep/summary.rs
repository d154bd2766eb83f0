//! A sweep's rows grouped into cells: mean, spread and range of each metric over the seeds (and,
//! for `compare`, the driver masses).

use super::plan::{SetValues, SweepRow};
use crate::control::ControllerKind;
use serde::Serialize;
use std::collections::HashMap;

/// Mean, standard deviation, least and largest of a quantity over a group of rides.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Spread {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (0 for one ride).
    pub sd: f64,
    /// Least.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    /// The spread of `v` (NaN for none).
    pub fn of(v: &[f64]) -> Self {
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var =
            if v.len() > 1 { v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0) } else { 0.0 };
        let (min, max) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        Self { mean, sd: var.sqrt(), min, max }
    }
}

/// What a group spans.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grouping {
    /// The seeds of one set value, controller, road, speed and driver mass (`sweep`).
    OverSeeds,
    /// The seeds and driver masses of one controller, road and speed (`compare`).
    OverSeedsAndMasses,
}

/// One group of rides.
#[derive(Debug, Clone, Serialize)]
pub struct SweepSummary {
    /// The swept keys' values.
    #[serde(flatten)]
    pub set: SetValues,
    /// The controller.
    pub controller: ControllerKind,
    /// The road.
    pub road: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Driver mass, kg (absent when the group spans the masses).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub driver_mass_kg: Option<f64>,
    /// Rides in the group.
    pub rides: usize,
    /// Cushion a_w (Wk), m/s².
    pub aw_m_s2: Spread,
    /// a_w over passive's on the same road, speed, mass and seed.
    pub aw_rel_passive: Spread,
    /// Cushion VDV, m/s^1.75.
    pub vdv_m_s175: Spread,
    /// Travel r.m.s., m.
    pub travel_rms_m: Spread,
    /// End-stop hits of all the group's rides.
    pub end_stop_hits: usize,
}

/// A group's identity: the set values', speed's and mass's bits, the controller and road.
type Key<'a> = (Vec<u64>, ControllerKind, &'a str, u64, Option<u64>);

/// The rows grouped, in the rows' order of first appearance (one pass, hashed on the values'
/// bits, so that a million rows group in moments).
pub fn summarize(rows: &[SweepRow], grouping: Grouping) -> Vec<SweepSummary> {
    let mass = |r: &SweepRow| (grouping == Grouping::OverSeeds).then_some(r.row.driver_mass_kg);
    fn key(r: &SweepRow, mass: Option<f64>) -> Key<'_> {
        (
            r.set.values.iter().map(|v| v.to_bits()).collect(),
            r.row.controller,
            r.row.road.as_str(),
            r.row.speed_m_s.to_bits(),
            mass.map(f64::to_bits),
        )
    }
    let mut index: HashMap<Key, usize> = HashMap::new();
    let mut groups: Vec<Vec<&SweepRow>> = Vec::new();
    for r in rows {
        let i = *index.entry(key(r, mass(r))).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[i].push(r);
    }
    groups
        .into_iter()
        .map(|group| {
            let h = group[0];
            let spread =
                |f: fn(&SweepRow) -> f64| Spread::of(&group.iter().map(|r| f(r)).collect::<Vec<_>>());
            SweepSummary {
                set: h.set.clone(),
                controller: h.row.controller,
                road: h.row.road.clone(),
                speed_m_s: h.row.speed_m_s,
                driver_mass_kg: mass(h),
                rides: group.len(),
                aw_m_s2: spread(|r| r.row.aw_m_s2),
                aw_rel_passive: spread(|r| r.row.aw_rel_passive),
                vdv_m_s175: spread(|r| r.row.vdv_m_s175),
                travel_rms_m: spread(|r| r.row.travel_rms_m),
                end_stop_hits: group.iter().map(|r| r.row.end_stop_hits).sum(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spreads_by_hand() {
        let s = Spread::of(&[1.0, 2.0, 4.0]);
        assert!((s.mean - 7.0 / 3.0).abs() < 1e-15);
        assert!(
            (s.sd
                - (((1.0f64 - 7.0 / 3.0).powi(2)
                    + (2.0f64 - 7.0 / 3.0).powi(2)
                    + (4.0f64 - 7.0 / 3.0).powi(2))
                    / 2.0)
                    .sqrt())
            .abs()
                < 1e-15
        );
        assert_eq!((s.min, s.max), (1.0, 4.0));
        assert_eq!(Spread::of(&[3.0]).sd, 0.0);
    }
}
