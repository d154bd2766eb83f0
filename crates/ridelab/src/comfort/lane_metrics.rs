//! The metrics of a compare or sweep row for `N` rides at once, one sample of each per step: the
//! cushion's a_w through the Wk filter (ISO 2631-1 Eq. 1), its VDV (Eq. 5) and unweighted
//! r.m.s., the suspension travel's r.m.s. and end-stop hits, the command's mean. Each lane is
//! the scalar sink ([`RunningComfort`](super::RunningComfort) and
//! [`RideMetrics`](super::RideMetrics)) operation for operation, so its numbers are theirs.

use super::biquad::Biquad;
use super::running::check_record;
use super::weighting::WeightingFilter;
use crate::error::Result;
use crate::lanes::Lanes;

/// The metrics of one ride that a compare or sweep row reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideScore {
    /// Cushion a_w (Wk), m/s².
    pub aw_m_s2: f64,
    /// Cushion VDV (Wk), m/s^1.75.
    pub vdv_m_s175: f64,
    /// Cushion unweighted r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Suspension travel r.m.s., m.
    pub travel_rms_m: f64,
    /// Times |travel| went beyond the end stops' travel.
    pub end_stop_hits: usize,
    /// Mean of the command in effect, in its unit.
    pub command_mean: f64,
}

/// One step's samples of `N` rides.
#[derive(Debug, Clone, Copy)]
pub struct LaneSample<const N: usize> {
    /// Cushion acceleration, m/s².
    pub cushion_m_s2: Lanes<N>,
    /// Cabin floor acceleration, m/s² (checked as the scalar sink checks it).
    pub floor_m_s2: Lanes<N>,
    /// Suspension travel, m.
    pub travel_m: Lanes<N>,
    /// The command in effect.
    pub command: Lanes<N>,
}

/// The sink of `N` rides.
#[derive(Debug, Clone)]
pub struct LaneMetrics<const N: usize> {
    sections: Vec<Biquad>,
    filter_state: Vec<[Lanes<N>; 2]>,
    fs_hz: f64,
    travel_limit_m: Lanes<N>,
    sq: Lanes<N>,
    fourth: Lanes<N>,
    raw_sq: Lanes<N>,
    raw_peak: Lanes<N>,
    floor_peak: Lanes<N>,
    travel_sq: Lanes<N>,
    hits: Lanes<N>,
    beyond: Lanes<N>,
    command_sum: Lanes<N>,
    samples: usize,
}

/// `max(peak, |a|)`, or +∞ once a sample is not finite (as `RunningComfort`).
#[inline(always)]
fn peak<const N: usize>(peak: Lanes<N>, a: Lanes<N>) -> Lanes<N> {
    peak.zip(a, |p, a| if a.is_finite() { p.max(a.abs()) } else { f64::INFINITY })
}

impl<const N: usize> LaneMetrics<N> {
    /// A sink at the Wk filter's rate; `travel_limit_m` per ride.
    pub fn new(filter: &WeightingFilter, travel_limit_m: Lanes<N>) -> Self {
        let sections = filter.sections().to_vec();
        let z = Lanes::ZERO;
        Self {
            filter_state: vec![[z; 2]; sections.len()],
            sections,
            fs_hz: filter.fs_hz,
            travel_limit_m,
            sq: z,
            fourth: z,
            raw_sq: z,
            raw_peak: z,
            floor_peak: z,
            travel_sq: z,
            hits: z,
            beyond: z,
            command_sum: z,
            samples: 0,
        }
    }

    /// One sample of every ride.
    #[inline(always)]
    pub fn push(&mut self, s: &LaneSample<N>) {
        let raw = s.cushion_m_s2;
        let mut v = raw;
        for (b, state) in self.sections.iter().zip(self.filter_state.iter_mut()) {
            v = b.step(state, v);
        }
        self.raw_peak = peak(self.raw_peak, raw);
        self.raw_sq = self.raw_sq + raw * raw;
        self.sq = self.sq + v * v;
        self.fourth = self.fourth + v.map(|x| x.powi(4));
        self.floor_peak = peak(self.floor_peak, s.floor_m_s2);
        let t = s.travel_m;
        self.travel_sq = self.travel_sq + t * t;
        let out = Lanes::from_fn(|i| if t.0[i].abs() > self.travel_limit_m.0[i] { 1.0 } else { 0.0 });
        self.hits = self.hits + out.zip(self.beyond, |o, b| if o > b { 1.0 } else { 0.0 });
        self.beyond = out;
        self.command_sum = self.command_sum + s.command;
        self.samples += 1;
    }

    /// Ride `lane`'s row metrics; the scalar sink's errors for a record it would not rate.
    pub fn finish(&self, lane: usize) -> Result<RideScore> {
        check_record(self.raw_peak.0[lane], self.samples, self.fs_hz)?;
        check_record(self.floor_peak.0[lane], self.samples, self.fs_hz)?;
        let n = self.samples as f64;
        let nf = self.samples.max(1) as f64;
        Ok(RideScore {
            aw_m_s2: (self.sq.0[lane] / n).sqrt(),
            vdv_m_s175: (self.fourth.0[lane] / self.fs_hz).powf(0.25),
            rms_m_s2: (self.raw_sq.0[lane] / n).sqrt(),
            travel_rms_m: (self.travel_sq.0[lane] / nf).sqrt(),
            end_stop_hits: self.hits.0[lane] as usize,
            command_mean: self.command_sum.0[lane] / nf,
        })
    }
}
