//! A fixed-period real-time executive: absolute deadlines (no drift), sleep until shortly before
//! each deadline, then spin; timing statistics per tick.

use serde::Serialize;
use std::time::{Duration, Instant};

/// How long before a deadline to stop sleeping and spin (the kernel's timer slack oversleeps
/// a plain sleep by tens of microseconds).
pub const SPIN: Duration = Duration::from_micros(200);

/// The executive.
#[derive(Debug)]
pub struct Executive {
    period: Duration,
    as_fast_as_possible: bool,
    start: Instant,
    tick: u64,
}

/// Timing of one tick, µs.
#[derive(Debug, Clone, Copy, Default)]
pub struct TickTiming {
    /// Wake-up time after the deadline (≥ 0), µs.
    pub jitter_us: f64,
    /// Microseconds since the start.
    pub elapsed_us: u64,
}

impl Executive {
    /// An executive of `period`; `as_fast_as_possible` runs the ticks without waiting.
    pub fn new(period: Duration, as_fast_as_possible: bool) -> Self {
        Self { period, as_fast_as_possible, start: Instant::now(), tick: 0 }
    }

    /// The deadline of tick `k`.
    pub fn deadline(&self, k: u64) -> Instant {
        self.start + self.period.mul_f64(k as f64)
    }

    /// Waits for the next tick's deadline (at once when as fast as possible).
    pub fn wait(&mut self) -> TickTiming {
        let deadline = self.deadline(self.tick);
        self.tick += 1;
        if !self.as_fast_as_possible {
            let now = Instant::now();
            if deadline > now + SPIN {
                std::thread::sleep(deadline - now - SPIN);
            }
            while Instant::now() < deadline {
                std::hint::spin_loop();
            }
        }
        let woke = Instant::now();
        TickTiming {
            jitter_us: if self.as_fast_as_possible {
                0.0
            } else {
                woke.saturating_duration_since(deadline).as_secs_f64() * 1e6
            },
            elapsed_us: woke.duration_since(self.start).as_micros() as u64,
        }
    }

    /// Whether the work of the tick just started overran into the next deadline.
    pub fn missed(&self) -> bool {
        !self.as_fast_as_possible && Instant::now() > self.deadline(self.tick)
    }

    /// Time left before the next deadline.
    pub fn remaining(&self) -> Duration {
        self.deadline(self.tick).saturating_duration_since(Instant::now())
    }
}

/// Period jitter percentiles, µs.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Percentiles {
    /// Median.
    pub p50: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Largest.
    pub max: f64,
}

impl Percentiles {
    /// From a set of values (sorted here).
    pub fn of(values: &mut [f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        values.sort_by(f64::total_cmp);
        let at = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
        Self { p50: at(0.5), p99: at(0.99), max: values[values.len() - 1] }
    }
}

/// The CPU `core` if the machine has it; the error lists the CPUs it has.
pub fn check_core(core: usize) -> Result<core_affinity::CoreId, String> {
    let ids = core_affinity::get_core_ids().ok_or("the platform does not report its CPUs")?;
    ids.iter().copied().find(|c| c.id == core).ok_or_else(|| {
        let known: Vec<String> = ids.iter().map(|c| c.id.to_string()).collect();
        format!("no CPU {core} (this machine has {})", known.join(", "))
    })
}

/// Pins the calling thread to CPU `core`; the error says why not (no such CPU, or refused).
pub fn pin_to_core(core: usize) -> Result<(), String> {
    if core_affinity::set_for_current(check_core(core)?) {
        Ok(())
    } else {
        Err(format!("the system refused to pin the thread to CPU {core}"))
    }
}

/// A SCHED_FIFO priority is 1–99.
pub fn check_priority(priority: i32) -> Result<(), String> {
    if (1..=99).contains(&priority) {
        Ok(())
    } else {
        Err(format!("priority must be 1–99, got {priority}"))
    }
}

/// Runs the calling thread under the real-time FIFO policy at `priority` (1–99, higher first):
/// the kernel then runs it before every normal task on its CPU. Linux only; needs root or
/// CAP_SYS_NICE (or an `rtprio` limit). The error says why not.
pub fn set_realtime_priority(priority: i32) -> Result<(), String> {
    check_priority(priority)?;
    #[cfg(target_os = "linux")]
    {
        let param = libc::sched_param { sched_priority: priority };
        // SAFETY: pid 0 is the calling thread; `param` is a valid sched_param for the call.
        if unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) } == 0 {
            Ok(())
        } else {
            let e = std::io::Error::last_os_error();
            Err(format!("SCHED_FIFO refused: {e} (needs root, CAP_SYS_NICE or an rtprio limit)"))
        }
    }
    #[cfg(not(target_os = "linux"))]
    {
        Err("real-time priority is implemented for Linux only".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles() {
        let mut v: Vec<f64> = (1..=100).map(f64::from).collect();
        let p = Percentiles::of(&mut v);
        assert_eq!((p.p50, p.p99, p.max), (51.0, 99.0, 100.0));
    }

    #[test]
    fn deadlines_do_not_drift() {
        // 20 ticks of 2 ms with a 20 ms stall in tick 3: absolute deadlines catch up, so tick 19
        // still wakes at ≈ 38 ms; a relative schedule (sleep a period after each tick) would wake
        // at ≥ 58 ms.
        let mut e = Executive::new(Duration::from_millis(2), false);
        for k in 0..20 {
            e.wait();
            if k == 3 {
                std::thread::sleep(Duration::from_millis(20));
            }
        }
        let since = e.start.elapsed();
        assert!(since >= Duration::from_millis(38), "{since:?}");
        assert!(since < Duration::from_millis(55), "drifted: {since:?}");
    }
}
