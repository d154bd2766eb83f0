//! A synthetic seat test: the model itself on a standard's test input, sampled as a laboratory
//! would and with seeded sensor noise — data whose true parameters are known, for checking that
//! a fit can find them (and `examples/data/seat_test_measured.csv`, which `cargo run --example
//! seat_test_measured` makes with this).

use super::measured::MeasuredTest;
use super::predict::{sampled_run, steps_per_sample};
use crate::control::Controller;
use crate::error::{Error, Result};
use crate::system::System;
use crate::test_input::{SpectralClass, TestSignal};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

/// How the synthetic test is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyntheticTest {
    /// The test input's class (ISO 7096 / EN 13490, e.g. EM3).
    pub class: SpectralClass,
    /// Its length, s.
    pub duration_s: f64,
    /// The recording's sample interval, s: a whole number of `sim.dt_s`.
    pub sample_interval_s: f64,
    /// The standard deviation of the white noise added to each acceleration, m/s².
    pub noise_m_s2: f64,
    /// The seed of the test input; the noise takes the next one.
    pub seed: u64,
}

/// The system's seat under `controller` on the test input of `t`, recorded: the floor and
/// cushion accelerations with noise, the travel and the damper's command (in effect at each
/// sample, named by its signal) without.
pub fn synthetic_test<C: Controller>(
    system: &System,
    controller: C,
    t: &SyntheticTest,
) -> Result<MeasuredTest> {
    let per = steps_per_sample(system, t.sample_interval_s, "the synthetic test's sample interval")?;
    let signal = TestSignal::generate(&t.class, t.duration_s, system.dt_s, t.seed)?;
    let samples = (signal.duration_s() / t.sample_interval_s).floor() as usize;
    let noise = Normal::new(0.0, t.noise_m_s2)
        .map_err(|_| Error::invalid("the synthetic test's noise (m/s²)", ">= 0", t.noise_m_s2))?;
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(t.seed.wrapping_add(1));
    let mut m = MeasuredTest { dt_s: t.sample_interval_s, ..Default::default() };
    let platform = signal.platform();
    m.floor_accel_m_s2.push(crate::sim::PlatformInput::at(&platform, 0.0).a0_m_s2);
    m.cushion_accel_m_s2.push(0.0);
    let (mut travel, mut command) = (vec![0.0], vec![0.0]);
    sampled_run(system, controller, &platform, per, samples, "the synthetic test diverged", |s| {
        m.floor_accel_m_s2.push(s.platform.a0_m_s2);
        m.cushion_accel_m_s2.push(s.accel_m_s2);
        travel.push(s.x[0] - s.platform.q0_m);
        command.push(s.actuation.applied);
    })?;
    for v in m.floor_accel_m_s2.iter_mut().chain(m.cushion_accel_m_s2.iter_mut()) {
        *v += noise.sample(&mut rng);
    }
    m.travel_m = Some(travel);
    m.command = Some((system.damper.command_signal().name.to_string(), command));
    Ok(m)
}

/// The true keys of the repository's example seat test (`examples/data/seat_test_measured.csv`):
/// linkage friction, a softer damper and buffers 20 mm out, on the paper's seat.
pub const EXAMPLE_TRUTH: &[(&str, &str)] = &[
    ("seat.friction.force_n", "45"),
    ("damper.ce_ns_m", "1100"),
    ("seat.end_stops.model", "hunt-crossley"),
    ("seat.end_stops.gap_m", "0.02"),
];

/// The example seat test: the paper's seat with [`EXAMPLE_TRUTH`], passive, on 40 s of EM3
/// (seed 2024) recorded at 500 Hz with 0.05 m/s² of noise on each acceleration.
pub fn example_seat_test() -> Result<MeasuredTest> {
    let mut s = crate::scenario::Scenario::default();
    s.set_many(EXAMPLE_TRUTH)?;
    let system = s.system()?;
    let t = SyntheticTest {
        class: SpectralClass::by_name("EM3")?,
        duration_s: 40.0,
        sample_interval_s: 2e-3,
        noise_m_s2: 0.05,
        seed: 2024,
    };
    synthetic_test(&system, system.controller(crate::control::ControllerKind::Passive)?, &t)
}
