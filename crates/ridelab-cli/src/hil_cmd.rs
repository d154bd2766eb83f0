//! `ridelab hil`: the hardware-in-the-loop run.

use crate::common::{ControlArgs, OutputArgs, RoadArgs, ScenarioArgs};
use crate::hil_plots::HilTrace;
use crate::rig_link::{interrupt_flag, KeyArgs};
use anyhow::{anyhow, bail, Result};
use ridelab_app::commands::hil::{named, Hil};
use ridelab_app::Caller;
use ridelab_hil::hil::{HilOptions, HilReport, StateSource, TickLog};
use ridelab_hil::rig::{damper_quantity, Rig, SimRig, SimRigConfig};
use ridelab_hil::udp::{LinkOptions, UdpRig};
use std::fmt::Write as _;
use std::io::Write;
use std::process::ExitCode;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

fn parse_state(s: &str) -> std::result::Result<StateSource, String> {
    match s {
        "estimate" => Ok(StateSource::Estimate),
        "truth" => Ok(StateSource::Truth),
        _ => Err(format!("state must be estimate or truth, got \"{s}\"")),
    }
}

/// Run the truck model in real time against a seat rig, simulated or real.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Rigs: `sim` (in-process: platform servo, LVDT and accelerometer with noise), `sim-ideal` \
(no lag, no noise), `udp://HOST:PORT` (a rig speaking docs/rig-protocol.md, e.g. `ridelab rig --listen`).\n\
Each tick: the rig's sample → state estimate → controller → field and floor command → truck one period ahead. \
With no valid sample for --watchdog periods, or on Ctrl-C, the loop goes fail-safe (field 0, platform held then \
ramped to rest), keeps its log and exits non-zero.\n\nExamples:\n  ridelab hil --rig sim --road paved --duration 30 --out results/hil\n  \
ridelab rig --listen 127.0.0.1:9000 &\n  ridelab hil --rig udp://127.0.0.1:9000 --controller smc --duration 60 --json"
)]
pub struct HilArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// sim, sim-ideal or udp://HOST:PORT.
    #[arg(long, default_value = "sim")]
    rig: String,
    #[command(flatten)]
    ride: RoadArgs,
    /// Loop rate, Hz.
    #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
    rate: f64,
    /// Run the same loop without waiting for the deadlines (offline checks).
    #[arg(long)]
    as_fast_as_possible: bool,
    /// What the controller gets as X: estimate (Kalman filter, default) or truth (simulated rigs).
    #[arg(long, value_parser = parse_state, default_value = "estimate")]
    state: StateSource,
    /// Periods without a valid sample before the fail-safe stop.
    #[arg(long, default_value_t = 50)]
    watchdog: u32,
    /// Pin the loop to this CPU (an error if there is no such CPU).
    #[arg(long, value_name = "CPU")]
    pin_cpu: Option<usize>,
    /// Run the loop under the real-time FIFO policy at this priority, 1–99 (Linux; needs root,
    /// CAP_SYS_NICE or an rtprio limit; an error if refused). Lowers the period jitter when other
    /// work shares the CPU.
    #[arg(long, value_name = "1-99")]
    rt_priority: Option<i32>,
    #[command(flatten)]
    key: KeyArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run_hil(args: HilArgs) -> Result<ExitCode> {
    let options = HilOptions {
        rate_hz: args.rate,
        as_fast_as_possible: args.as_fast_as_possible,
        watchdog_periods: args.watchdog,
        state: args.state,
        pin_cpu: args.pin_cpu,
        rt_priority: args.rt_priority,
        ..Default::default()
    };
    let request = Hil { control: args.control.request(), road: args.ride.request(), options };
    let setup = request.prepare(&args.scenario.input()?, &|spec| {
        crate::ride_cmd::load_profile(spec).map_err(|e| format!("{e:#}"))
    })?;
    let system = &setup.system;
    let key = args.key.load()?;
    let period = 1.0 / args.rate;
    let dir = args.output.dir()?;
    let mut rig: Box<dyn Rig> = match args.rig.as_str() {
        "sim" => {
            ridelab::with_seat!(system, |seat| Box::new(SimRig::new(SimRigConfig::default(), seat, period)?))
        }
        "sim-ideal" => {
            ridelab::with_seat!(system, |seat| Box::new(SimRig::new(SimRigConfig::ideal(), seat, period)?))
        }
        s => match s.strip_prefix("udp://") {
            Some(addr) => {
                let quantity = ridelab::with_damper!(system.damper, |d| damper_quantity(&d))?;
                let link = LinkOptions { key, rate_hz: args.rate, quantity, ..Default::default() };
                let udp = UdpRig::connect(addr, &link).map_err(|e| named(e, Caller::Cli))?;
                eprintln!("hil: session {:016x} with the rig at {addr}", udp.session());
                Box::new(udp)
            }
            None => bail!("--rig must be sim, sim-ideal or udp://HOST:PORT, got \"{s}\""),
        },
    };
    let mut log = match dir {
        Some(d) => Some(LogFile::create(&d.join("hil_log.csv"), system.damper.command_signal().name)?),
        None => None,
    };
    // The figures' values, reserved for the run-in, the run and the fail-safe ramp so the loop does not
    // allocate (up to 2^24 ticks, 4.7 h at 1 kHz; longer runs grow the buffers as they go).
    let ride = &setup.scenario.ride;
    let ticks = setup.ticks();
    let mut trace = dir.map(|_| HilTrace::with_capacity(ticks.min(1 << 24), system.damper.command_signal()));
    eprintln!(
        "hil: {} s run-in + {} s evaluated at {} Hz = {} ticks{}",
        ride.warmup_s,
        ride.duration_s,
        args.rate,
        ((ride.warmup_s + ride.duration_s) * args.rate).round(),
        if args.as_fast_as_possible { ", as fast as possible" } else { ", in real time" }
    );
    let interrupt = interrupt_flag();
    // The loop only counts its ticks; a thread of its own draws the bar, so no terminal output
    // happens inside the real-time loop.
    let done = Arc::new(AtomicU64::new(0));
    let total = ((ride.warmup_s + ride.duration_s) * args.rate).round() as u64;
    let watcher = watch_progress(done.clone(), total);
    let result = setup.run(rig.as_mut(), &interrupt, &mut |t| {
        done.store(t.tick + 1, Ordering::Relaxed);
        if let Some(l) = log.as_mut() {
            l.row(t);
        }
        if let Some(tr) = trace.as_mut() {
            tr.push(t);
        }
    });
    done.store(u64::MAX, Ordering::Relaxed);
    watcher.thread().unpark();
    let _ = watcher.join();
    let outcome = result?;
    if let Some(l) = log {
        l.finish()?;
    }
    if let (Some(d), Some(tr)) = (dir, &trace) {
        tr.save(d)?;
    }
    args.output.finish(&outcome, || table(&outcome.report))?;
    match outcome.failure {
        None => Ok(ExitCode::SUCCESS),
        Some(ridelab_hil::HilError::Interrupted) => {
            eprintln!("interrupted: fail-safe stop done, log kept");
            Ok(ExitCode::from(130))
        }
        Some(e) => Err(anyhow!("{e}; the log up to the fault is kept")),
    }
}

/// A thread showing the loop's progress (`done` ticks of `total`) every 100 ms until `done` is
/// set to u64::MAX and the thread unparked.
fn watch_progress(done: Arc<AtomicU64>, total: u64) -> std::thread::JoinHandle<()> {
    std::thread::spawn(move || {
        let bar = crate::common::progress_bar(total, "hil ticks");
        loop {
            let n = done.load(Ordering::Relaxed);
            if n == u64::MAX {
                break;
            }
            bar.observe(n.min(total));
            // Woken at once when the loop ends (a plain sleep would hold the exit up to 100 ms).
            std::thread::park_timeout(Duration::from_millis(100));
        }
        bar.finish_and_clear();
    })
}

/// The per-tick CSV, streamed to a pending file and renamed when the run ends (also after a fault
/// or a signal: the log up to it is complete).
struct LogFile {
    path: std::path::PathBuf,
    w: std::io::BufWriter<crate::common::Pending>,
    error: Option<std::io::Error>,
}

impl LogFile {
    /// A log at `path` whose command column is named `command` (the damper's signal).
    fn create(path: &std::path::Path, command: &str) -> Result<Self> {
        let mut w = std::io::BufWriter::new(crate::common::pending_file(path)?);
        writeln!(
            w,
            "tick,time_s,jitter_us,compute_us,platform_cmd_m,{command},lvdt_m,accel_m_s2,platform_m,\
             est_q1_m,est_q2_m,est_q1dot_m_s,est_q2dot_m_s,true_q1_m,true_q2_m,true_q1dot_m_s,true_q2dot_m_s,failsafe"
        )?;
        Ok(Self { path: path.to_path_buf(), w, error: None })
    }

    fn row(&mut self, t: &TickLog) {
        if self.error.is_some() {
            return;
        }
        let (e, x) = (&t.estimate, &t.truth);
        if let Err(err) = writeln!(
            self.w,
            "{},{},{:.1},{:.1},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            t.tick,
            t.time_s,
            t.jitter_us,
            t.compute_us,
            t.platform_cmd_m,
            t.command,
            t.lvdt_m,
            t.accel_m_s2,
            t.platform_m,
            e[0],
            e[1],
            e[2],
            e[3],
            x[0],
            x[1],
            x[2],
            x[3],
            t.failsafe as u8
        ) {
            self.error = Some(err);
        }
    }

    fn finish(mut self) -> Result<()> {
        if let Some(e) = self.error.take() {
            return Err(anyhow!("cannot write {}: {e}", self.path.display()));
        }
        let tmp = self
            .w
            .into_inner()
            .map_err(|e| anyhow!("cannot write {}: {}", self.path.display(), e.error()))?;
        crate::common::commit(tmp, &self.path)
    }
}

fn table(r: &HilReport) -> String {
    let mut o = String::new();
    let t = &r.timing;
    let _ = writeln!(
        o,
        "HIL: {} ticks at {} Hz ({}), controller {}, state from the {}",
        r.ticks,
        t.rate_hz,
        if t.real_time { "real time" } else { "as fast as possible" },
        r.controller,
        match r.state_source {
            StateSource::Estimate => "Kalman estimate",
            StateSource::Truth => "simulated rig's true state",
        }
    );
    let pinned = t.pinned_cpu.map_or("not pinned".to_string(), |c| format!("pinned to CPU {c}"));
    let policy = t.rt_priority.map_or("normal priority".to_string(), |p| format!("SCHED_FIFO priority {p}"));
    let _ = writeln!(o, "loop thread: {pinned}, {policy}");
    let _ = writeln!(
        o,
        "period jitter µs: p50 {:.1}, p99 {:.1}, max {:.1}; compute µs: p50 {:.1}, p99 {:.1}; deadline misses {}",
        t.period_jitter_us.p50, t.period_jitter_us.p99, t.period_jitter_us.max, t.compute_us.p50, t.compute_us.p99, t.deadline_misses
    );
    let f = &r.faults;
    let _ = writeln!(
        o,
        "faults: lost {}, late {}, duplicated {}, out of order {}, malformed {}, unauthenticated {}, foreign {}, \
         fault status {}, implausible {}",
        f.lost, f.late, f.duplicated, f.out_of_order, f.malformed, f.unauthenticated, f.foreign, f.status_faults, f.implausible
    );
    if let Some(e) = r.estimation_error_rms {
        let _ = writeln!(
            o,
            "estimation error r.m.s.: q1 {:.2e} m, q2 {:.2e} m, q̇1 {:.2e} m/s, q̇2 {:.2e} m/s",
            e[0], e[1], e[2], e[3]
        );
    }
    if let Some(s) = &r.ride {
        let _ = writeln!(
            o,
            "cushion a_w {:.4} m/s², r.m.s. {:.4} m/s², VDV {:.4} m/s^1.75; travel r.m.s. {:.5} m",
            s.cushion.aw_m_s2, s.cushion.rms_m_s2, s.cushion.vdv_m_s175, s.travel.rms_m
        );
    }
    if r.failsafe {
        let _ = writeln!(o, "FAIL-SAFE: {}", r.failsafe_reason.clone().unwrap_or_default());
    }
    o
}
