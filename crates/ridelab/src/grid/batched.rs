//! The grid's cells on the batched kernel ([`BatchedRides`]): up to [`LANES`] cells that share
//! a truck, a step, a controller rate and a ride length are stepped together, one batch per
//! controller, their roads generated chunk by chunk and shared by the cell's controllers. Cells
//! the kernel does not cover (another damper or occupant, a thermal model, the frequency-domain
//! weighting, a shock road whose ISO 2631-5 dose needs the record) run on the scalar path. A
//! ride's row is the scalar ride's, bit for bit, on any path and in any batch.

use rayon::prelude::*;

use super::cells::{CompareGrid, Job};
use super::kernel::{FloorLanes, FloorLanesTrack, FloorPointLanes, LaneOutputs, SeatLaneRides};
use super::twins::{Stepped, Twins};
use super::{BatchedRides, RoadLanes};
use crate::comfort::{time_domain_filter, LaneMetrics, LaneSample, RideScore, Weighting, WeightingMethod};
use crate::control::{AnyController, ControllerKind};
use crate::error::Result;
use crate::lanes::Lanes;
use crate::ride::{self, RideConfig, RideRoad, RidesDone, StartedRoad};
use crate::road::{RoadConfig, RoadProfile, RoadSpec};
use crate::sim::run_ahead_in_pool;
use crate::system::System;
use crate::truck::Truck;
use serde::Serialize;

/// Rides stepped at once (eight f64 lanes: one AVX-512 register, two AVX2 registers).
pub const LANES: usize = 8;

/// Steps of road or floor made at a time for a batch (its memory: 3 × 2 × 8 × 8 B a step of
/// road, 9 × 8 × 8 B of floor).
const CHUNK_STEPS: usize = 1024;

/// Layouts of [`LANES`] seats at most on one batch's floors: a unit's memory is that of its
/// layouts (each holds its gathered floors, 0.6 MB a chunk, and its controllers' lanes), and
/// beyond a few the floors' share of the work is small. A 10⁹-ride-step sweep of 2 floor sets
/// took 373 MiB in units of 476 layouts.
const MAX_LAYOUTS: usize = 16;

/// Which path a grid's rides may take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kernel {
    /// The batched kernel where it covers the cell, at the widest instructions this CPU has.
    #[default]
    Auto,
    /// The batched kernel on AVX-512F (an error where the CPU has none).
    Avx512,
    /// The batched kernel on AVX2 (an error where the CPU has none).
    Avx2,
    /// The batched kernel on the build's baseline instructions.
    Portable,
    /// One ride at a time (the reference the batched kernel is tested against).
    Scalar,
}

impl Kernel {
    /// Every choice.
    pub const ALL: [Kernel; 5] =
        [Kernel::Auto, Kernel::Avx512, Kernel::Avx2, Kernel::Portable, Kernel::Scalar];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Auto => "auto",
            Kernel::Avx512 => "avx512",
            Kernel::Avx2 => "avx2",
            Kernel::Portable => "portable",
            Kernel::Scalar => "scalar",
        }
    }

    /// The batched kernel's instructions (`None` for the scalar path); an error for
    /// instructions this CPU does not have.
    pub fn path(self) -> Result<Option<KernelPath>> {
        let want = match self {
            Kernel::Auto => return Ok(Some(KernelPath::detect())),
            Kernel::Scalar => return Ok(None),
            Kernel::Avx512 => KernelPath::Avx512,
            Kernel::Avx2 => KernelPath::Avx2,
            Kernel::Portable => KernelPath::Portable,
        };
        if KernelPath::available().contains(&want) {
            Ok(Some(want))
        } else {
            Err(crate::error::Error::invalid(
                "kernel",
                format!(
                    "one this CPU runs ({})",
                    KernelPath::available().iter().map(|p| p.name()).collect::<Vec<_>>().join(", ")
                ),
                self.name(),
            ))
        }
    }
}

crate::names::named_choice!(Kernel, "kernel");

/// The instructions the batched kernel runs on, chosen at run time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum KernelPath {
    /// x86-64 AVX-512F (with FMA): a batch's lane vector is one register.
    Avx512,
    /// x86-64 AVX2 (with FMA): two registers.
    Avx2,
    /// What the compiler makes of the lanes for the build's baseline (SSE2 on x86-64).
    Portable,
}

impl KernelPath {
    /// The widest path this CPU runs.
    pub fn detect() -> Self {
        *Self::available().last().unwrap_or(&KernelPath::Portable)
    }

    /// Every path this CPU runs, narrowest first.
    pub fn available() -> Vec<Self> {
        let mut out = vec![KernelPath::Portable];
        #[cfg(target_arch = "x86_64")]
        {
            // FMA for the field inversion's cube root (`damper::cube_root`): its `mul_add`s are
            // then instructions, not calls. Rust never fuses a multiply and an add by itself and
            // no other code of a chunk calls `mul_add`, so the results are every other path's.
            let fma = std::arch::is_x86_feature_detected!("fma");
            if fma && std::arch::is_x86_feature_detected!("avx2") {
                out.push(KernelPath::Avx2);
            }
            if fma && std::arch::is_x86_feature_detected!("avx512f") {
                out.push(KernelPath::Avx512);
            }
        }
        out
    }

    /// Its name in reports.
    pub fn name(self) -> &'static str {
        match self {
            KernelPath::Avx512 => "avx512",
            KernelPath::Avx2 => "avx2",
            KernelPath::Portable => "portable",
        }
    }

    /// One chunk of steps of a batch into its sink.
    fn run_chunk<R: LaneRides>(
        self,
        rides: &mut R,
        sink: &mut LaneMetrics<LANES>,
        chunk: Chunk<'_, R::Input>,
    ) {
        match self {
            // SAFETY: `detect` chose these paths only where the CPU has the features.
            #[cfg(target_arch = "x86_64")]
            KernelPath::Avx512 => unsafe { chunk_avx512(rides, sink, chunk) },
            #[cfg(target_arch = "x86_64")]
            KernelPath::Avx2 => unsafe { chunk_avx2(rides, sink, chunk) },
            _ => chunk_steps(rides, sink, chunk),
        }
    }

    /// The trucks' floors over a chunk of roads.
    fn track_chunk(
        self,
        track: &mut FloorLanesTrack<LANES>,
        road: &[[RoadLanes<LANES>; 3]],
        out: &mut [FloorLanes<LANES>],
    ) {
        match self {
            // SAFETY: as above.
            #[cfg(target_arch = "x86_64")]
            KernelPath::Avx512 => unsafe { track_avx512(track, road, out) },
            #[cfg(target_arch = "x86_64")]
            KernelPath::Avx2 => unsafe { track_avx2(track, road, out) },
            _ => track_steps(track, road, out),
        }
    }
}

/// Which path a grid's rides took: the batched kernel's instructions, the rides stepped on each
/// path and those taken from a twin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct KernelUse {
    /// The batched kernel's instructions (`None`: every ride scalar).
    pub path: Option<KernelPath>,
    /// Rides stepped on the batched kernel.
    pub batched_rides: usize,
    /// Rides stepped on the scalar path.
    pub scalar_rides: usize,
    /// Rides not stepped: the same inputs as another ride of the grid, whose scores they take
    /// (see `grid::twins`).
    pub shared_rides: usize,
}

impl std::fmt::Display for KernelUse {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let path = self.path.map_or("scalar", KernelPath::name);
        match (self.batched_rides, self.scalar_rides) {
            (0, s) => write!(f, "scalar kernel for all {s} rides stepped"),
            (b, 0) => write!(f, "batched kernel ({path}, {LANES} lanes) for all {b} rides stepped"),
            (b, s) => write!(
                f,
                "batched kernel ({path}, {LANES} lanes) for {b} rides, scalar for {s} (not covered: another damper, occupant, seat element, weighting, a shock road or the end-stop guard)"
            ),
        }?;
        match self.shared_rides {
            0 => Ok(()),
            n => write!(
                f,
                "; {n} more rides repeat one of these exactly (only another controller's keys or a repeated value tell them apart) and take its scores"
            ),
        }
    }
}

/// What cells must share to be stepped together.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BatchKey {
    truck: Truck,
    dt_s: f64,
    sample_rate_hz: f64,
    warm: usize,
    steps: usize,
}

/// The key of a cell the batched kernel covers, `None` for the scalar path.
fn batch_key(job: &Job<'_>, grid: &CompareGrid) -> Option<BatchKey> {
    let (s, cfg) = (job.system, grid.ride_for(job.base, job.cell));
    let shock = cfg.road.parse::<RoadSpec>().map_or(true, |r| r.is_shock());
    let (warm, steps) = cfg.steps(s.dt_s);
    let covered = s.is_paper_seat()
        && s.er_damper.thermal.is_none()
        && s.control.end_stop_guard.margin_m == 0.0
        && cfg.weighting_method == WeightingMethod::TimeDomain
        && !shock
        // The scalar sink's PSD needs a segment of 64 samples; shorter rides take its error.
        && steps >= 64
        && time_domain_filter(Weighting::Wk, 1.0 / s.dt_s).is_some();
    covered.then_some(BatchKey {
        truck: s.truck,
        dt_s: s.dt_s,
        sample_rate_hz: s.control.sample_rate_hz,
        warm,
        steps,
    })
}

/// Jobs run together: covered cells with one key and the same controllers to step on the
/// batched kernel, or cells on the scalar path that ride one floor.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Unit {
    /// These jobs (indices, in order) in one batch.
    Batch(Vec<usize>),
    /// These jobs on the scalar path: with one-way coupling up to [`MAX_SHARED_JOBS`] cells with
    /// one floor and the same controllers to step, their rides on that floor
    /// ([`ride::run_on_one_floor`]); with two-way one cell.
    Scalar(Vec<usize>),
}

impl Unit {
    /// Its jobs' indices.
    pub fn jobs(&self) -> &[usize] {
        match self {
            Unit::Batch(b) | Unit::Scalar(b) => b,
        }
    }
}

/// Cells at most on one floor of the scalar path: each of their rides keeps its metrics (and on
/// a shock road its record) until the floor ends (20 drivers × 7 controllers of the MR damper on
/// one road took 55 MiB in units of 16, against 16 MiB a cell at a time).
const MAX_SHARED_JOBS: usize = 16;

/// Adds job `i` to the group of `key` and `steps` (the controllers it steps) that has room for
/// it (at most `cap` jobs), or to a new group.
fn group_job<K: PartialEq>(
    groups: &mut Vec<(K, Vec<bool>, Vec<usize>)>,
    key: K,
    steps: Vec<bool>,
    i: usize,
    cap: usize,
) {
    match groups.iter_mut().find(|(k, s, g)| *k == key && *s == steps && g.len() < cap) {
        Some((_, _, group)) => group.push(i),
        None => groups.push((key, steps, vec![i])),
    }
}

/// The jobs in units, in the order of each unit's first job (`path` `None`: every job scalar).
/// A batch takes covered jobs of one key whose rides `twins` leaves to step under the same
/// controllers, in job order, neighbours or not (a ride's bytes do not depend on its batch), so
/// that no lane steps a ride that a twin gives: with one-way coupling the jobs that ride one of
/// [`LANES`] floors (whose trucks are then integrated once), up to [`MAX_LAYOUTS`] × [`LANES`]
/// of them; with two-way [`LANES`] jobs.
pub(crate) fn units(
    jobs: &[Job<'_>],
    grid: &CompareGrid,
    path: Option<KernelPath>,
    twins: &Twins,
) -> Vec<Unit> {
    let mut out: Vec<Unit> = Vec::new();
    // The covered jobs by key and controllers to step, in order; the others by floor.
    let mut groups: Vec<(BatchKey, Vec<bool>, Vec<usize>)> = Vec::new();
    let mut scalar: Vec<(SharedFloorKey, Vec<bool>, Vec<usize>)> = Vec::new();
    for (i, job) in jobs.iter().enumerate() {
        let steps = twins.steps(i);
        let Some(key) = path.and_then(|_| batch_key(job, grid)) else {
            let s = job.system;
            if s.truck.feels_seat() {
                out.push(Unit::Scalar(vec![i]));
                continue;
            }
            let cfg = grid.ride_for(job.base, job.cell);
            let (warm, n) = cfg.steps(s.dt_s);
            let key =
                SharedFloorKey { truck: s.truck, dt_s: s.dt_s, steps: warm + n, floor: floor_key(s, &cfg) };
            group_job(&mut scalar, key, steps, i, MAX_SHARED_JOBS);
            continue;
        };
        group_job(&mut groups, key, steps, i, usize::MAX);
    }
    for (key, _, group) in &groups {
        if key.truck.feels_seat() {
            out.extend(group.chunks(LANES).map(|batch| Unit::Batch(batch.to_vec())));
            continue;
        }
        // One-way: the jobs of up to LANES distinct floors in one unit, however many seats ride
        // them (driver masses, designs, sweep points that leave the truck and road alone).
        let mut floors: Vec<FloorKey> = Vec::new();
        let mut sets: Vec<Vec<usize>> = Vec::new();
        for &i in group {
            let job = &jobs[i];
            let (f, _) = floor_index(&mut floors, floor_key(job.system, &grid.ride_for(job.base, job.cell)));
            if f / LANES == sets.len() {
                sets.push(Vec::new());
            }
            sets[f / LANES].push(i);
        }
        out.extend(
            sets.iter().flat_map(|set| set.chunks(LANES * MAX_LAYOUTS).map(|c| Unit::Batch(c.to_vec()))),
        );
    }
    out.extend(scalar.into_iter().map(|(_, _, group)| Unit::Scalar(group)));
    out.sort_by_key(|u| u.jobs()[0]);
    out
}

/// What a ride's floor is made of besides what a batch's cells share ([`BatchKey`]): the road
/// presets, the road, the speed and the seed.
#[derive(Debug, Clone, PartialEq)]
struct FloorKey {
    roads: RoadConfig,
    road: String,
    speed_m_s: f64,
    seed: u64,
}

fn floor_key(system: &System, cfg: &RideConfig) -> FloorKey {
    FloorKey { roads: system.roads.clone(), road: cfg.road.clone(), speed_m_s: cfg.speed_m_s, seed: cfg.seed }
}

/// What cells on the scalar path share to ride one floor: the truck, the step, the ride's length
/// in steps (a road read whole is planned for the unit's first cell) and the floor's key.
#[derive(Debug, Clone, PartialEq)]
struct SharedFloorKey {
    truck: Truck,
    dt_s: f64,
    steps: usize,
    floor: FloorKey,
}

/// The index of `key` among `floors`, added when it is new (and whether it was).
fn floor_index(floors: &mut Vec<FloorKey>, key: FloorKey) -> (usize, bool) {
    match floors.iter().position(|k| *k == key) {
        Some(f) => (f, false),
        None => {
            floors.push(key);
            (floors.len() - 1, true)
        }
    }
}

/// The rides of a grid on each path, and those taken from a twin.
pub(crate) fn kernel_use(jobs: &[Job<'_>], grid: &CompareGrid, path: Option<KernelPath>) -> KernelUse {
    let (kinds, _) = grid.kinds();
    let twins = Twins::find(jobs, &kinds);
    let mut used = KernelUse { path: None, batched_rides: 0, scalar_rides: 0, shared_rides: 0 };
    for unit in units(jobs, grid, path, &twins) {
        let at = unit.jobs();
        let n = at.len() * twins.steps(at[0]).iter().filter(|&&s| s).count();
        match unit {
            Unit::Batch(_) => used.batched_rides += n,
            Unit::Scalar(_) => used.scalar_rides += n,
        }
        used.shared_rides += at.len() * kinds.len() - n;
    }
    used.path = path.filter(|_| used.batched_rides > 0);
    used
}

/// A cell made ready: its system with the cell's driver, its ride, its floor's lane among the
/// batch's, its road (planned for the first cell of each floor) and speed.
struct Ready {
    system: System,
    cfg: RideConfig,
    floor: usize,
    road: Option<RideRoad>,
    speed_m_s: f64,
}

/// A batch's rides in lanes, stepped on their input of a step: the roads (the coupled truck)
/// or the recorded floors (the seats alone).
trait LaneRides: Send {
    /// What a step takes.
    type Input: Copy + Default + Send + Sync;
    /// One step; the outputs at its start.
    fn step(&mut self, input: &Self::Input) -> LaneOutputs<LANES>;
    /// Whether ride `lane`'s states are finite.
    fn is_finite(&self, lane: usize) -> bool;
}

impl LaneRides for BatchedRides<LANES> {
    type Input = [RoadLanes<LANES>; 3];
    #[inline(always)]
    fn step(&mut self, road: &Self::Input) -> LaneOutputs<LANES> {
        BatchedRides::step(self, road)
    }
    fn is_finite(&self, lane: usize) -> bool {
        BatchedRides::is_finite(self, lane)
    }
}

impl LaneRides for SeatLaneRides<LANES> {
    type Input = FloorLanes<LANES>;
    #[inline(always)]
    fn step(&mut self, floor: &Self::Input) -> LaneOutputs<LANES> {
        SeatLaneRides::step(self, floor)
    }
    fn is_finite(&self, lane: usize) -> bool {
        SeatLaneRides::is_finite(self, lane)
    }
}

/// A chunk of steps: each step's input, the first step's index and the run-in's length in
/// steps.
#[derive(Clone, Copy)]
struct Chunk<'a, I> {
    input: &'a [I],
    first: usize,
    warm: usize,
}

#[inline(always)]
fn chunk_steps<R: LaneRides>(rides: &mut R, sink: &mut LaneMetrics<LANES>, chunk: Chunk<'_, R::Input>) {
    for (s, input) in chunk.input.iter().enumerate() {
        let o = rides.step(input);
        if chunk.first + s >= chunk.warm {
            sink.push(&LaneSample {
                cushion_m_s2: o.cushion_accel_m_s2,
                floor_m_s2: o.floor_accel_m_s2,
                travel_m: o.travel_m,
                command: o.command,
            });
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn chunk_avx2<R: LaneRides>(rides: &mut R, sink: &mut LaneMetrics<LANES>, chunk: Chunk<'_, R::Input>) {
    chunk_steps(rides, sink, chunk)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
fn chunk_avx512<R: LaneRides>(rides: &mut R, sink: &mut LaneMetrics<LANES>, chunk: Chunk<'_, R::Input>) {
    chunk_steps(rides, sink, chunk)
}

#[inline(always)]
fn track_steps(
    track: &mut FloorLanesTrack<LANES>,
    road: &[[RoadLanes<LANES>; 3]],
    out: &mut [FloorLanes<LANES>],
) {
    for (r, o) in road.iter().zip(out) {
        *o = track.step(r);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn track_avx2(
    track: &mut FloorLanesTrack<LANES>,
    road: &[[RoadLanes<LANES>; 3]],
    out: &mut [FloorLanes<LANES>],
) {
    track_steps(track, road, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn track_avx512(
    track: &mut FloorLanesTrack<LANES>,
    road: &[[RoadLanes<LANES>; 3]],
    out: &mut [FloorLanes<LANES>],
) {
    track_steps(track, road, out)
}

/// The rides of a batch of covered cells (one key), per cell in `kinds` order with the ride's
/// speed (m/s): those of the controllers `stepped` marks, the others left to their twins. `None`
/// when a cell's road or a controller cannot be made, for the scalar path to report as it does.
pub(crate) fn run_batch(
    jobs: &[Job<'_>],
    grid: &CompareGrid,
    kinds: &[ControllerKind],
    stepped: &[bool],
    path: KernelPath,
    progress: &(dyn Fn() + Sync),
) -> Option<Vec<Result<Stepped>>> {
    let mut ready: Vec<Ready> = Vec::with_capacity(jobs.len());
    let mut floors: Vec<FloorKey> = Vec::new();
    for job in jobs {
        let (system, cfg) = grid.cell_ride(job.system, job.base, job.cell);
        let key = floor_key(&system, &cfg);
        let (floor, new) = if system.truck.feels_seat() {
            // Two-way, every cell rides its own truck.
            floors.push(key);
            (floors.len() - 1, true)
        } else {
            floor_index(&mut floors, key)
        };
        let road = if new { Some(ride::RideRoad::plan(&system, &cfg, None).ok()?.1) } else { None };
        let (_, speed_m_s) = cfg.road_and_speed(&system.roads).ok()?;
        ready.push(Ready { system, cfg, floor, road, speed_m_s });
    }
    let scores = step_batch(&ready, kinds, stepped, path, progress)?;
    Some(
        scores
            .into_iter()
            .zip(&ready)
            .map(|(s, r)| Ok(s.into_iter().map(|o| o.map(|s| s.map(|score| (score, r.speed_m_s)))).collect()))
            .collect(),
    )
}

/// Steps the ready cells (on at most [`LANES`] floors; with two-way coupling at most
/// [`LANES`] cells) under each controller `stepped` marks; per cell, each ride's score in `kinds`
/// order (`None` for those not stepped).
fn step_batch(
    cells: &[Ready],
    kinds: &[ControllerKind],
    stepped: &[bool],
    path: KernelPath,
    progress: &(dyn Fn() + Sync),
) -> Option<Vec<Vec<Option<Result<RideScore>>>>> {
    let first = &cells[0].system;
    let dt = first.dt_s;
    let (warm, steps) = cells[0].cfg.steps(dt);
    let filter = time_domain_filter(Weighting::Wk, 1.0 / dt)?;
    let rate = first.control.sample_rate_hz;
    let kinds_stepped: Vec<(usize, ControllerKind)> =
        kinds.iter().copied().enumerate().filter(|&(k, _)| stepped[k]).collect();
    let roads: Vec<StartedRoad<'_>> =
        cells.iter().filter_map(|c| c.road.as_ref().map(RideRoad::start)).collect();
    let run = Run { total: warm + steps, warm, dt, path, rides: cells.len() * kinds_stepped.len() };
    // The cells LANES at a time, each layout's lanes past its cells repeating its last.
    let layouts: Vec<&[Ready]> = cells.chunks(LANES).collect();
    let lanes = |l: &[Ready]| -> [usize; LANES] { std::array::from_fn(|i| i.min(l.len() - 1)) };
    let seats = |l: &[Ready]| lanes(l).map(|i| l[i].system.er_seat());
    let controllers = |l: &[Ready], kind| -> Option<[AnyController; LANES]> {
        let built: Vec<_> =
            lanes(l).iter().map(|&i| l[i].system.bare_controller(kind)).collect::<Result<_>>().ok()?;
        Some(std::array::from_fn(|i| built[i]))
    };
    let sink = |l: &[Ready]| {
        let at = lanes(l);
        LaneMetrics::new(&filter, Lanes::from_fn(|i| l[at[i]].cfg.travel_limit_m))
    };
    let mut per_cell: Vec<Vec<Option<Result<RideScore>>>> = vec![vec![None; kinds.len()]; cells.len()];
    match FloorLanesTrack::new(first.truck, dt) {
        // One-way: the trucks once for every controller's seats of every layout.
        Some(track) => {
            let mut riding = Vec::with_capacity(layouts.len());
            for l in &layouts {
                let mut batches = Vec::with_capacity(kinds_stepped.len());
                for &(k, kind) in &kinds_stepped {
                    batches.push((
                        k,
                        SeatLaneRides::new(seats(l), controllers(l, kind)?, dt, rate).ok()?,
                        sink(l),
                    ));
                }
                riding.push(OnFloors::new(lanes(l).map(|i| l[i].floor), batches));
            }
            let finite = run.floors(roads, track, &mut riding, progress);
            for (n, layout) in riding.iter().enumerate() {
                let at = n * LANES;
                finish(&layout.batches, &mut per_cell[at..at + layouts[n].len()], |j| {
                    finite[layout.floor[j]]
                });
            }
        }
        None => {
            let l = cells;
            let mut batches = Vec::with_capacity(kinds_stepped.len());
            for &(k, kind) in &kinds_stepped {
                let rides = BatchedRides::new(first.truck, seats(l), controllers(l, kind)?, dt, rate).ok()?;
                batches.push((k, rides, sink(l)));
            }
            run.roads(roads, &mut batches, progress);
            finish(&batches, &mut per_cell, |_| true);
        }
    }
    Some(per_cell)
}

/// The scores of the cells of one layout (`per_cell`, in `kinds` order) from its batches; a
/// lane's ride diverged where its states or (`base_finite`) its truck's did.
fn finish<R: LaneRides>(
    batches: &[(usize, R, LaneMetrics<LANES>)],
    per_cell: &mut [Vec<Option<Result<RideScore>>>],
    base_finite: impl Fn(usize) -> bool,
) {
    for (k, rides, sink) in batches {
        for (j, cell) in per_cell.iter_mut().enumerate() {
            let finite = base_finite(j) && rides.is_finite(j);
            cell[*k] = Some(if finite { sink.finish(j) } else { Err(ride::diverged()) });
        }
    }
}

/// One layout of seats on a batch's floors: each lane's floor among them, the floors as its
/// lanes take them (gathered when a lane's floor is not its own), every controller's batch.
struct OnFloors {
    floor: [usize; LANES],
    own: bool,
    gathered: Vec<FloorLanes<LANES>>,
    batches: Vec<(usize, SeatLaneRides<LANES>, LaneMetrics<LANES>)>,
}

impl OnFloors {
    fn new(floor: [usize; LANES], batches: Vec<(usize, SeatLaneRides<LANES>, LaneMetrics<LANES>)>) -> Self {
        let own = floor.iter().enumerate().all(|(i, &f)| f == i);
        Self { floor, own, gathered: Vec::new(), batches }
    }

    /// Steps every batch over the chunk of the batch's floors.
    fn run_chunk(&mut self, chunk: Chunk<'_, FloorLanes<LANES>>, path: KernelPath) {
        let input = if self.own {
            chunk.input
        } else {
            self.gathered.clear();
            let floor = &self.floor;
            self.gathered.extend(chunk.input.iter().map(|f| gather(f, floor)));
            &self.gathered
        };
        let chunk = Chunk { input, ..chunk };
        self.batches.par_iter_mut().for_each(|(_, rides, sink)| path.run_chunk(rides, sink, chunk));
    }
}

/// The floors of lanes `floor` (lane i takes floor lane `floor[i]`).
fn gather(f: &FloorLanes<LANES>, floor: &[usize; LANES]) -> FloorLanes<LANES> {
    let pick = |l: Lanes<LANES>| Lanes::from_fn(|i| l.0[floor[i]]);
    FloorLanes {
        stages: f.stages.map(|s| FloorPointLanes { q0_m: pick(s.q0_m), v0_m_s: pick(s.v0_m_s) }),
        a0_m_s2: pick(f.a0_m_s2),
    }
}

/// How a batch runs: its steps, the run-in's, the step (s), the instructions and the rides it
/// reports.
struct Run {
    total: usize,
    warm: usize,
    dt: f64,
    path: KernelPath,
    rides: usize,
}

impl Run {
    /// Hands `consume` the inputs chunk by chunk while `ahead` makes the next chunk's: the
    /// controllers' lanes are independent, so the pool steps them side by side while the next
    /// inputs are made, and a grid of one batch still uses every core; the bytes are those of
    /// a serial loop (the inputs are made in the same order).
    fn chunks<I: Copy + Default + Send + Sync>(
        &self,
        mut consume: impl FnMut(Chunk<'_, I>) + Send,
        ahead: impl FnMut(&mut [I], usize) + Send,
        progress: &(dyn Fn() + Sync),
    ) {
        let warm = self.warm;
        let mut reported = RidesDone::new(self.rides, self.total);
        run_ahead_in_pool(
            self.total,
            CHUNK_STEPS,
            ahead,
            |input, first| consume(Chunk { input, first, warm }),
            |done| reported.advance(done, progress),
        );
    }

    /// The coupled batches on the cells' roads.
    fn roads(
        &self,
        roads: Vec<StartedRoad<'_>>,
        batches: &mut [(usize, BatchedRides<LANES>, LaneMetrics<LANES>)],
        progress: &(dyn Fn() + Sync),
    ) {
        let (dt, path) = (self.dt, self.path);
        let consume = |chunk: Chunk<'_, _>| {
            batches.par_iter_mut().for_each(|(_, rides, sink)| path.run_chunk(rides, sink, chunk))
        };
        // Moved in: the roads are Send, not Sync (a streamed road keeps its state in a cell).
        self.chunks(consume, move |into, first| fill_roads(&roads, into, first, dt), progress);
    }

    /// The layouts' seats on the floors of the trucks, integrated once ahead of them on the
    /// floors' roads (one a lane); whether each lane's truck stayed finite.
    fn floors(
        &self,
        roads: Vec<StartedRoad<'_>>,
        mut track: FloorLanesTrack<LANES>,
        layouts: &mut [OnFloors],
        progress: &(dyn Fn() + Sync),
    ) -> [bool; LANES] {
        let (dt, path) = (self.dt, self.path);
        let mut road = vec![[RoadLanes::<LANES>::default(); 3]; CHUNK_STEPS.min(self.total)];
        let trucks = &mut track;
        let consume = |chunk: Chunk<'_, _>| layouts.par_iter_mut().for_each(|l| l.run_chunk(chunk, path));
        // The roads moved in, as above.
        let ahead = move |into: &mut [FloorLanes<LANES>], first: usize| {
            let road = &mut road[..into.len()];
            fill_roads(&roads, road, first, dt);
            path.track_chunk(trucks, road, into);
        };
        self.chunks(consume, ahead, progress);
        std::array::from_fn(|j| track.is_finite(j))
    }
}

/// The road of each lane at the start, middle and end of every step of a chunk (the times the
/// scalar loop asks for); lanes past the cells repeat the last cell's road.
fn fill_roads(roads: &[StartedRoad<'_>], buf: &mut [[RoadLanes<LANES>; 3]], first_step: usize, dt: f64) {
    // Road by road, so that each road's state stays in registers across the chunk.
    for (j, road) in roads.iter().enumerate() {
        for (s, slot) in buf.iter_mut().enumerate() {
            let t = (first_step + s) as f64 * dt;
            for (k, tk) in [t, t + 0.5 * dt, t + dt].into_iter().enumerate() {
                let u = road.at(tk);
                slot[k].front_m.0[j] = u.front_m;
                slot[k].rear_m.0[j] = u.rear_m;
            }
        }
    }
    let last = roads.len() - 1;
    for slot in buf.iter_mut() {
        for lanes in slot.iter_mut() {
            for j in roads.len()..LANES {
                lanes.front_m.0[j] = lanes.front_m.0[last];
                lanes.rear_m.0[j] = lanes.rear_m.0[last];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::compare::{self, CompareRow};
    use crate::scenario::Scenario;

    fn grid(controllers: Vec<ControllerKind>, seeds: u64) -> CompareGrid {
        CompareGrid {
            controllers,
            roads: vec!["asphalt".into(), "paved".into(), "iso8608:C".into()],
            speeds_m_s: vec![7.0, 20.0],
            driver_masses_kg: vec![50.0, 65.0],
            seeds,
            duration_s: 3.0,
        }
    }

    /// The rows of every cell: on the scalar path, or all in batches on `path`.
    fn rows(
        system: &System,
        base: &RideConfig,
        grid: &CompareGrid,
        path: Option<KernelPath>,
    ) -> Vec<CompareRow> {
        let cells = grid.cells();
        let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system, base, cell }).collect();
        let used = kernel_use(&jobs, grid, path);
        assert_eq!(used.batched_rides == 0, path.is_none(), "{used}");
        assert_eq!(used.scalar_rides == 0, path.is_some(), "{used}");
        compare::run_jobs(&jobs, grid, path, &|| {}).into_iter().flat_map(Result::unwrap).collect()
    }

    fn assert_same(scalar: &[CompareRow], batched: &[CompareRow], what: &str) {
        assert_eq!(scalar.len(), batched.len());
        for (a, b) in scalar.iter().zip(batched) {
            let (a, b) = (serde_json::to_string(a).unwrap(), serde_json::to_string(b).unwrap());
            assert_eq!(a, b, "{what}");
        }
    }

    /// The kernel against the scalar ride, which it shares no stepping code with but the control
    /// law and the semi-active stage: every built-in controller, Gaussian roads streamed and an
    /// ISO 8608 road sampled, two speeds and masses, partial batches (24 cells in batches of
    /// 8, then 3 cells), on every instruction path: the same bytes (tighter than the 1e-12 asked).
    #[test]
    fn batched_rides_are_the_scalar_rides_bit_for_bit() {
        let (system, base) = (System::default(), RideConfig::default());
        for seeds in [2, 1] {
            let g = grid(ControllerKind::ALL.to_vec(), seeds);
            let scalar = rows(&system, &base, &g, None);
            for p in KernelPath::available() {
                assert_same(&scalar, &rows(&system, &base, &g, Some(p)), p.name());
            }
        }
    }

    /// The options the kernel covers beyond the paper's defaults: the two-way coupled truck, the
    /// field's lag, a controller sampling every 4th step, the designed sliding surface.
    #[test]
    fn coupling_field_lag_and_slow_sampling_match_the_scalar_rides() {
        let toml = "[truck]\ncoupling = \"two-way\"\n[control]\nfield_lag_s = 0.004\nsample_rate_hz = 250.0\n[control.smc]\nsurface = \"designed\"\n";
        let system = Scenario::from_toml_str(toml, "t").unwrap().system().unwrap();
        let g = CompareGrid { seeds: 1, speeds_m_s: vec![10.0], ..grid(ControllerKind::ALL.to_vec(), 1) };
        let base = RideConfig::default();
        let scalar = rows(&system, &base, &g, None);
        assert_same(&scalar, &rows(&system, &base, &g, Some(KernelPath::detect())), "two-way, lag, 250 Hz");
    }

    /// One-way, the jobs that ride one of 8 floors are one unit, whatever their driver (so their
    /// trucks are integrated once): 24 cells on 12 floors (3 roads × 2 speeds × 2 seeds) make a
    /// unit of 16 cells on 8 floors and one of 8 on 4. Two-way, 8 cells a unit.
    #[test]
    fn one_way_units_share_their_floors_across_drivers() {
        let g = grid(vec![ControllerKind::Smc], 2);
        let cells = g.cells();
        let base = RideConfig::default();
        for (coupling, sizes) in [("one-way", vec![16, 8]), ("two-way", vec![8, 8, 8])] {
            let system = Scenario::from_toml_str(&format!("[truck]\ncoupling = \"{coupling}\"\n"), "t")
                .unwrap()
                .system()
                .unwrap();
            let jobs: Vec<Job<'_>> =
                cells.iter().map(|cell| Job { system: &system, base: &base, cell }).collect();
            let (kinds, _) = g.kinds();
            let twins = Twins::find(&jobs, &kinds);
            let units = units(&jobs, &g, Some(KernelPath::Portable), &twins);
            let got: Vec<usize> = units.iter().map(|u| u.jobs().len()).collect();
            assert_eq!(got, sizes, "{coupling}");
            assert!(units.iter().all(|u| matches!(u, Unit::Batch(_))));
        }
        // 20 drivers × 8 seeds on one road and speed: 160 cells on 8 floors, cut into units of at
        // most MAX_LAYOUTS layouts of LANES cells.
        let many = CompareGrid {
            roads: vec!["asphalt".into()],
            speeds_m_s: vec![20.0],
            driver_masses_kg: (0..20).map(|i| 50.0 + i as f64).collect(),
            ..grid(vec![ControllerKind::Smc], 8)
        };
        let (system, cells) = (System::default(), many.cells());
        let jobs: Vec<Job<'_>> =
            cells.iter().map(|cell| Job { system: &system, base: &base, cell }).collect();
        let (kinds, _) = many.kinds();
        let units = units(&jobs, &many, Some(KernelPath::Portable), &Twins::find(&jobs, &kinds));
        let got: Vec<usize> = units.iter().map(|u| u.jobs().len()).collect();
        assert_eq!(got, [MAX_LAYOUTS * LANES, 160 - MAX_LAYOUTS * LANES]);
    }

    /// A batch reports its rides as its steps go, one call per ride in all: 56 rides over 10
    /// chunks are told 5 or 6 at a time, not 56 at the end; a whole run calls once per ride.
    #[test]
    fn a_batch_reports_its_rides_as_it_steps() {
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let count = || {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        let mut told = Vec::new();
        let mut done = RidesDone::new(56, 10 * CHUNK_STEPS);
        for chunk in 1..=10 {
            done.advance(chunk * CHUNK_STEPS, &count);
            told.push(calls.load(std::sync::atomic::Ordering::Relaxed));
        }
        assert_eq!(told, [5, 11, 16, 22, 28, 33, 39, 44, 50, 56]);
        let (system, base) = (System::default(), RideConfig::default());
        let g = grid(vec![ControllerKind::Skyhook, ControllerKind::Smc], 1);
        let cells = g.cells();
        let jobs: Vec<Job<'_>> =
            cells.iter().map(|cell| Job { system: &system, base: &base, cell }).collect();
        calls.store(0, std::sync::atomic::Ordering::Relaxed);
        compare::run_jobs(&jobs, &g, Some(KernelPath::detect()), &count);
        let rides = kernel_use(&jobs, &g, Some(KernelPath::detect())).batched_rides;
        assert_eq!(calls.load(std::sync::atomic::Ordering::Relaxed), rides);
    }

    #[test]
    fn what_the_kernel_does_not_cover_runs_scalar_and_is_counted() {
        let mr =
            Scenario::from_toml_str("[damper]\nmodel = \"mr-spencer\"\n", "t").unwrap().system().unwrap();
        let base = RideConfig::default();
        let g = grid(vec![ControllerKind::Skyhook], 1);
        let cells = g.cells();
        let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system: &mr, base: &base, cell }).collect();
        let used = kernel_use(&jobs, &g, Kernel::Auto.path().unwrap());
        assert_eq!((used.batched_rides, used.scalar_rides), (0, 24));
        // On the scalar path the cells of a floor are one unit: 12 cells on 6 floors (3 roads × 2
        // speeds), the two drivers of each together.
        let (kinds, _) = g.kinds();
        let scalar = units(&jobs, &g, Kernel::Auto.path().unwrap(), &Twins::find(&jobs, &kinds));
        assert!(scalar.iter().all(|u| matches!(u, Unit::Scalar(_))));
        assert_eq!(
            scalar.iter().map(|u| u.jobs().to_vec()).collect::<Vec<_>>()[..2],
            [vec![0, 1], vec![2, 3]]
        );
        assert_eq!(scalar.len(), 6);
        // 20 drivers × 8 seeds: 8 floors of 20 cells, cut into units of at most MAX_SHARED_JOBS.
        let many = CompareGrid {
            roads: vec!["asphalt".into()],
            speeds_m_s: vec![20.0],
            driver_masses_kg: (0..20).map(|i| 50.0 + i as f64).collect(),
            ..grid(vec![ControllerKind::Smc], 8)
        };
        let cells = many.cells();
        let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system: &mr, base: &base, cell }).collect();
        let scalar = units(&jobs, &many, None, &Twins::find(&jobs, &many.kinds().0));
        let sizes: Vec<usize> = scalar.iter().map(|u| u.jobs().len()).collect();
        assert_eq!(sizes, [[MAX_SHARED_JOBS; 8], [20 - MAX_SHARED_JOBS; 8]].concat());
        let two = Scenario::from_toml_str(
            "[damper]\nmodel = \"mr-spencer\"\n[truck]\ncoupling = \"two-way\"\n",
            "t",
        )
        .unwrap()
        .system()
        .unwrap();
        let cells = g.cells();
        let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system: &two, base: &base, cell }).collect();
        assert_eq!(units(&jobs, &g, None, &Twins::find(&jobs, &kinds)).len(), 12);
        let paper = System::default();
        let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system: &paper, base: &base, cell }).collect();
        let used = kernel_use(&jobs, &g, Kernel::Auto.path().unwrap());
        assert_eq!((used.batched_rides, used.scalar_rides), (24, 0));
        assert_eq!(kernel_use(&jobs, &g, None).batched_rides, 0);
        assert_eq!(Kernel::Portable.path().unwrap(), Some(KernelPath::Portable));
        let fd = RideConfig { weighting_method: WeightingMethod::FrequencyDomain, ..RideConfig::default() };
        let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system: &paper, base: &fd, cell }).collect();
        assert_eq!(kernel_use(&jobs, &g, Kernel::Auto.path().unwrap()).batched_rides, 0);
        assert!(used.to_string().starts_with("batched kernel ("), "{used}");
    }
}
