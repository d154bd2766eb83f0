//! The budget every size a user sets is checked against before anything is allocated or run: a
//! value beyond it is an error naming the key, its value and the largest value accepted, never an
//! abort on an 80 GB allocation, a capacity overflow or a run of days.

use crate::error::{Error, Result};

/// The most time steps of one run whose time histories are kept (a ride keeps ≈ 90 bytes per
/// step for its metrics): 2^25, 9.3 h at the 1 ms step, ≈ 3 GB.
pub const MAX_STEPS: u64 = 1 << 25;

/// The most samples of a stored series that is not a simulation (per-cycle samples, points).
pub const MAX_SAMPLES: u64 = 1 << 24;

/// The most rides of one sweep: 10^6 (10^11 ride-steps of 100 s rides, hours on a workstation).
pub const MAX_RIDES: u64 = 1_000_000;

/// The most frequencies of a frequency sweep.
pub const MAX_POINTS: u64 = 100_000;

/// The most worker threads of a sweep.
pub const MAX_THREADS: u64 = 1024;

/// The steps of one ride of `warmup_s` + `duration_s` at `dt_s`, rounded up, for counting the
/// work of many rides (no limit here: `u128::MAX` when the count is not finite).
pub fn ride_steps_bound(dt_s: f64, warmup_s: f64, duration_s: f64) -> u128 {
    let steps = ((warmup_s + duration_s) / dt_s).ceil();
    if steps.is_finite() && steps > 0.0 {
        steps as u128
    } else {
        u128::MAX
    }
}

/// The steps of `duration_s` (named `key`) at `dt_s` (named `dt_key`), within [`MAX_STEPS`].
pub fn steps(key: &str, duration_s: f64, dt_key: &str, dt_s: f64) -> Result<usize> {
    let n = (duration_s / dt_s).ceil();
    if n.is_finite() && n >= 0.0 && n <= MAX_STEPS as f64 {
        return Ok(n as usize);
    }
    Err(Error::invalid(
        key,
        format!(
            "at most {:?} s at {dt_key} = {dt_s:?} s ({MAX_STEPS} steps; it would take {n:e})",
            MAX_STEPS as f64 * dt_s
        ),
        format!("{duration_s:?} s"),
    ))
}

/// A count `n` named `key` within `max`.
pub fn count(key: &str, n: u64, max: u64) -> Result<usize> {
    if n <= max {
        Ok(n as usize)
    } else {
        Err(Error::invalid(key, format!("at most {max}"), n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_duration_beyond_the_budget_names_the_key_the_value_and_the_largest_accepted() {
        assert_eq!(steps("ride.duration_s", 60.0, "sim.dt_s", 1e-3).unwrap(), 60_000);
        let e = steps("ride.duration_s", 1e7, "sim.dt_s", 1e-3).unwrap_err().to_string();
        assert!(e.starts_with("ride.duration_s must be at most 33554.432 s at sim.dt_s = 0.001 s"), "{e}");
        assert!(e.ends_with("got 10000000.0 s"), "{e}");
        for bad in [1e300, f64::INFINITY, f64::NAN] {
            assert!(steps("ride.duration_s", bad, "sim.dt_s", 1e-3).is_err());
        }
        assert!(steps("ride.duration_s", 60.0, "sim.dt_s", 1e-12).unwrap_err().to_string().contains("1e-12"));
        assert!(count("damper_test.samples_per_cycle", 100_000_000_000, MAX_SAMPLES).is_err());
    }
}
