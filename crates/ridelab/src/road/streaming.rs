//! The paper's Gaussian roads generated as the ride runs: the same random stream and the same
//! numbers as [`RoadSpec::sample`](super::RoadSpec::sample), in memory of the wheelbase's delay
//! instead of the whole ride (an 8-hour ride at 1 ms would hold 230 MB of road).

use super::gaussian;
use super::signal::{split_index, RoadInput, RoadProfile};
use rand::rngs::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::cell::RefCell;

/// What a streamed road is made of; [`Self::start`] gives a fresh road for one ride.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussianStream {
    /// Roughness α, 1/m.
    pub roughness_1_m: f64,
    /// Variance σ², m².
    pub variance_m2: f64,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Sample step, s.
    pub dt_s: f64,
    /// Road seed (stream 0 front, stream 1 an independent rear).
    pub seed: u64,
    /// Wheelbase over speed, s.
    pub delay_s: f64,
    /// Whether the rear tyre has its own profile (else the front's, delayed).
    pub independent_rear: bool,
}

impl GaussianStream {
    /// A road at its start.
    pub fn start(&self) -> StreamingRoad {
        let keep = (self.delay_s / self.dt_s).ceil() as usize + 16;
        let lane = |stream| Lane::new(self, keep, gaussian::rng(self.seed, stream));
        let t0 = if self.independent_rear { 0.0 } else { -self.delay_s };
        StreamingRoad {
            t0_s: t0,
            rate_hz: 1.0 / self.dt_s,
            delay_samples: self.delay_s / self.dt_s,
            lanes: RefCell::new((lane(0), self.independent_rear.then(|| lane(1)))),
        }
    }
}

/// One profile: the exact OU recursion of [`gaussian::sample`], drawn as far as it is read, kept
/// in a ring of a power of two samples longer than the delay.
#[derive(Debug)]
struct Lane {
    rng: ChaCha8Rng,
    phi: f64,
    kick: f64,
    next: f64,
    ring: Vec<f64>,
    mask: usize,
    /// Samples drawn: `end - ring.len()..end` are kept.
    end: usize,
}

impl Lane {
    fn new(g: &GaussianStream, keep: usize, mut rng: ChaCha8Rng) -> Self {
        let beta = g.roughness_1_m * g.speed_m_s;
        let phi = (-beta * g.dt_s).exp();
        let sigma = g.variance_m2.sqrt();
        let z0: f64 = StandardNormal.sample(&mut rng);
        let len = keep.next_power_of_two();
        Self {
            rng,
            phi,
            kick: sigma * (1.0 - phi * phi).sqrt(),
            next: sigma * z0,
            ring: vec![0.0; len],
            mask: len - 1,
            end: 0,
        }
    }

    /// Sample `i`, drawn if it is new. Reads go forward in time and never further back than the
    /// delay, which the ring covers.
    #[inline(always)]
    fn get(&mut self, i: usize) -> f64 {
        while self.end <= i {
            self.ring[self.end & self.mask] = self.next;
            let w: f64 = StandardNormal.sample(&mut self.rng);
            self.next = self.phi * self.next + self.kick * w;
            self.end += 1;
        }
        debug_assert!(i + self.ring.len() >= self.end, "sample {i} no longer kept");
        self.ring[i & self.mask]
    }

    /// Linear interpolation at fractional index `x` (held at the first sample before it).
    #[inline(always)]
    fn at(&mut self, x: f64) -> f64 {
        if x <= 0.0 {
            return self.get(0);
        }
        let (i, f) = split_index(x);
        let a = self.get(i + 1);
        let b = self.ring[i & self.mask];
        b + (a - b) * f
    }
}

/// A Gaussian road generated as it is read, for one ride (not shared between threads).
#[derive(Debug)]
pub struct StreamingRoad {
    t0_s: f64,
    rate_hz: f64,
    delay_samples: f64,
    lanes: RefCell<(Lane, Option<Lane>)>,
}

impl RoadProfile for StreamingRoad {
    #[inline(always)]
    fn at(&self, t: f64) -> RoadInput {
        let x = (t - self.t0_s) * self.rate_hz;
        let mut lanes = self.lanes.borrow_mut();
        let (front, rear) = &mut *lanes;
        let f = front.at(x);
        let r = match rear {
            Some(r) => r.at(x),
            None => front.at(x - self.delay_samples),
        };
        RoadInput { front_m: f, rear_m: r }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{RearInput, RoadConfig, RoadSpec};

    #[test]
    fn a_streamed_road_is_the_sampled_road_at_every_stage_of_every_step() {
        for (road, rear) in [
            ("asphalt", RearInput::Delayed),
            ("paved", RearInput::Delayed),
            ("paved", RearInput::Independent),
        ] {
            let cfg = RoadConfig { rear, ..RoadConfig::default() };
            let spec: RoadSpec = road.parse().unwrap();
            let (v, wb, dur, dt, seed) = (spec.preset_speed(&cfg).unwrap(), 3.2, 20.0, 1e-3, 7);
            let whole = spec.sample(&cfg, v, wb, dur, dt, seed, None).unwrap();
            let streamed = spec.stream(&cfg, v, wb, dur, dt, seed).unwrap().unwrap().start();
            let steps = (dur / dt) as usize;
            for k in 0..steps {
                let t = k as f64 * dt;
                for t in [t, t + dt / 2.0, t + dt / 2.0, t + dt] {
                    assert_eq!(RoadProfile::at(&streamed, t), whole.at(t), "{road} {rear:?} at {t}");
                }
            }
            // Memory of the delay, not of the ride.
            let lanes = streamed.lanes.borrow();
            assert!(lanes.0.ring.len() <= 2 * (wb / v / dt + 16.0) as usize, "{}", lanes.0.ring.len());
        }
        assert!(RoadSpec::Iso8608('C')
            .stream(&RoadConfig::default(), 10.0, 3.2, 1.0, 1e-3, 1)
            .unwrap()
            .is_none());
    }
}
