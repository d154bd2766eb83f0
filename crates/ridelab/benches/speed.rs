//! Speed of the hot paths: `cargo bench -p ridelab`.
//! - one RK4 step of the coupled truck + seat + SMC (with the semi-active stage), with the ER
//!   damper, with the Spencer MR damper, with the Wan–Schimmels occupant and with the seat's
//!   elements modelled (air spring, friction, end stops), and with those and a dyno-table damper;
//! - the parts of a one-way coupled step: the truck alone (the floor track) on a sampled and on
//!   a streamed road, the seat under SMC on the recorded floor;
//! - a 100 s asphalt ride at a 1 ms step with its comfort metrics;
//! - a Welch PSD of 2^20 samples;
//! - the seat test: a 120 s EM3 test signal, and SEAT of one test person (three 120 s runs);
//! - `compare` throughput on one core and on all cores, and the scaling between them.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use ridelab::control::ControllerKind;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare;
use ridelab::ride::{self, RideConfig};
use ridelab::signal::welch_psd;
use ridelab::sim::ClosedLoop;
use ridelab::System;
use std::hint::black_box;

/// The coupled step of `system`'s seat (its damper of `damper.model`) under SMC, 10k steps.
fn bench_seat_step(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    s: &System,
) {
    const STEPS: u64 = 10_000;
    let (_, road) = ride::RideRoad::sample(s, &RideConfig::default(), None).unwrap();
    let controller = s.controller(ControllerKind::Smc).unwrap();
    ridelab::with_seat!(s, |seat| {
        let plant =
            ridelab::sim::SeatOn { base: ridelab::sim::TruckOnRoad { truck: s.truck, road: &road }, seat };
        let lp = ClosedLoop::new(plant, controller, 1e-3, 1000.0).unwrap();
        g.throughput(Throughput::Elements(STEPS));
        g.bench_function(name, |b| {
            b.iter_batched(
                || lp.clone(),
                |mut lp| {
                    for _ in 0..STEPS {
                        lp.step();
                    }
                    black_box(*lp.state())
                },
                BatchSize::SmallInput,
            )
        });
    });
}

fn coupled_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("coupled_rk4_step");
    bench_seat_step(&mut g, "truck+seat+smc, 10k steps", &System::default());
    let mut mr = ridelab::scenario::Scenario::default();
    mr.damper.model = ridelab::damper::DamperModel::MrSpencer;
    bench_seat_step(&mut g, "truck+seat(mr-spencer)+smc, 10k steps", &mr.system().unwrap());
    let mut ws = ridelab::scenario::Scenario::default();
    ws.seat.occupant = ridelab::occupant::OccupantModel::WanSchimmels;
    bench_seat_step(&mut g, "truck+seat(wan-schimmels)+smc, 10k steps", &ws.system().unwrap());
    bench_seat_step(
        &mut g,
        "truck+seat(air spring, friction, end stops)+smc, 10k steps",
        &real_seat().system().unwrap(),
    );
    let mut table = real_seat();
    table.damper.model = ridelab::damper::DamperModel::Table;
    table.damper.table = Some(ridelab::damper::TableConfig {
        file: concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/damper_table_mr.csv").into(),
        command_signal: Some("current_a".into()),
        command_unit: Some("A".into()),
        table: None,
    });
    let name = "truck+seat(air spring, friction, end stops, table damper)+smc, 10k steps";
    bench_seat_step(&mut g, name, &table.system().unwrap());
    g.finish();
}

/// Where a one-way coupled step's time goes, 10k steps each: the truck on a sampled road, the
/// truck on a streamed road (the road generated as it is read), and the seat under SMC on the
/// recorded floor alone.
fn one_way_parts(c: &mut Criterion) {
    const STEPS: usize = 10_000;
    let s = System::default();
    let cfg = RideConfig::default();
    let mut g = c.benchmark_group("one_way_step_parts");
    g.throughput(Throughput::Elements(STEPS as u64));
    let (_, sampled) = ride::RideRoad::sample(&s, &cfg, None).unwrap();
    let (_, planned) = ride::RideRoad::plan(&s, &cfg, None).unwrap();
    let mut floor = vec![ridelab::sim::FloorStep::default(); STEPS];
    g.bench_function("truck alone (floor track), sampled road, 10k steps", |b| {
        b.iter(|| {
            let base = ridelab::sim::TruckOnRoad { truck: s.truck, road: &sampled };
            let Ok(mut track) = ridelab::sim::FloorTrack::new(base, s.dt_s) else { unreachable!() };
            track.fill(&mut floor);
            black_box(floor[STEPS - 1])
        })
    });
    g.bench_function("truck alone (floor track), streamed road, 10k steps", |b| {
        b.iter(|| {
            let base = ridelab::sim::TruckOnRoad { truck: s.truck, road: planned.start() };
            let Ok(mut track) = ridelab::sim::FloorTrack::new(base, s.dt_s) else { unreachable!() };
            track.fill(&mut floor);
            black_box(floor[STEPS - 1])
        })
    });
    let controller = s.controller(ControllerKind::Smc).unwrap();
    let block = ridelab::cosim::HeldSeatBlock::held(s.er_seat(), controller, s.dt_s, 1000.0).unwrap();
    g.bench_function("seat+smc on the recorded floor, 10k steps", |b| {
        b.iter_batched(
            || block.clone(),
            |mut block| {
                for f in &floor {
                    block.advance_on(f);
                }
                black_box(*block.lp.state())
            },
            BatchSize::SmallInput,
        )
    });
    g.finish();
}

/// The paper's scenario with the seat's elements modelled: an air spring, 60 N of linkage
/// friction, Hunt–Crossley end stops.
fn real_seat() -> ridelab::scenario::Scenario {
    let mut s = ridelab::scenario::Scenario::default();
    s.seat.spring.model = ridelab::seat::SpringModel::Air;
    s.seat.friction.force_n = 60.0;
    s.seat.end_stops.model = ridelab::seat::EndStopModel::HuntCrossley;
    s
}

fn ride_100s(c: &mut Criterion) {
    let s = System::default();
    let cfg = RideConfig { duration_s: 100.0, warmup_s: 0.0, ..Default::default() };
    let mut g = c.benchmark_group("ride");
    g.sample_size(20);
    g.bench_function("asphalt 100 s, smc, with metrics", |b| {
        b.iter(|| {
            let (spec, road) = ride::RideRoad::plan(&s, &cfg, None).unwrap();
            let smc = s.controller(ControllerKind::Smc).unwrap();
            black_box(ride::run(&s, &cfg, smc, &spec, &road).unwrap().summary.cushion.aw_m_s2)
        })
    });
    g.finish();
}

fn welch(c: &mut Criterion) {
    let x: Vec<f64> =
        (0..1 << 20).map(|i| ((i as f64) * 0.001).sin() + ((i * 7919 % 1000) as f64) * 1e-3).collect();
    let mut g = c.benchmark_group("welch");
    g.sample_size(20);
    g.bench_function("2^20 samples, 8192 segment", |b| {
        b.iter(|| black_box(welch_psd(&x, 1000.0, 8192).unwrap().density[10]))
    });
    g.finish();
}

fn seat_test(c: &mut Criterion) {
    use ridelab::experiments::seat_test::{seat_values, SeatTestPlan};
    use ridelab::scenario::sections::SeatTestConfig;
    use ridelab::test_input::{SpectralClass, TestSignal};
    let s = System::default();
    let class = SpectralClass::by_name("EM3").unwrap();
    let plan = SeatTestPlan { cfg: SeatTestConfig::default(), seed: 1, travel_limit_m: 0.05 };
    let mut g = c.benchmark_group("seat_test");
    g.sample_size(10);
    g.bench_function("EM3 signal, 120 s at 1 kHz", |b| {
        b.iter(|| black_box(TestSignal::generate(&class, 120.0, 1e-3, 1).unwrap().accel_m_s2[1000]))
    });
    g.bench_function("SEAT, one test person, 3 runs of 120 s, smc + passive", |b| {
        b.iter(|| {
            black_box(
                seat_values(&s, &class, ControllerKind::Smc, &[75.0], &plan, &|| {}).unwrap().1[0]
                    .seat
                    .seat_value,
            )
        })
    });
    g.finish();
}

fn compare_throughput(c: &mut Criterion) {
    let (s, base) = (System::default(), RideConfig::default());
    let grid = compare::CompareGrid {
        controllers: vec![ControllerKind::Passive, ControllerKind::Skyhook, ControllerKind::Smc],
        roads: vec!["asphalt".into(), "paved".into()],
        speeds_m_s: vec![0.0],
        driver_masses_kg: vec![50.0, 65.0],
        seeds: 2,
        duration_s: 20.0,
    };
    let mut g = c.benchmark_group("compare");
    g.sample_size(10);
    g.throughput(Throughput::Elements(grid.rides() as u64));
    for kernel in [Kernel::Auto, Kernel::Scalar] {
        for threads in [1, 2] {
            g.bench_function(format!("24 rides of 20 s, {threads} thread(s), kernel {kernel}"), |b| {
                b.iter(|| {
                    black_box(compare::run_with(&s, &base, &grid, threads, kernel, &|| {}).unwrap().len())
                })
            });
        }
    }
    g.finish();
    scaling(&s, &base, &grid);
}

/// One-to-two-core scaling of `compare` from alternating pairs of runs, so that the host's slow
/// spells (this machine is a virtual one) fall on both sides of a ratio alike; prints the median.
fn scaling(s: &System, base: &RideConfig, grid: &compare::CompareGrid) {
    let time = |threads| {
        let t0 = std::time::Instant::now();
        black_box(compare::run(s, base, grid, threads, &|| {}).unwrap().len());
        t0.elapsed().as_secs_f64()
    };
    let mut ratios: Vec<f64> = (0..9).map(|_| time(1) / time(2)).collect();
    ratios.sort_by(f64::total_cmp);
    eprintln!(
        "compare scaling, 1 → 2 threads, 9 alternating pairs: median {:.2}×, range {:.2}–{:.2}×",
        ratios[4], ratios[0], ratios[8]
    );
}

criterion_group!(benches, coupled_step, one_way_parts, ride_100s, welch, seat_test, compare_throughput);
criterion_main!(benches);
