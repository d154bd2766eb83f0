//! The grid's cells on the batched kernel ([`BatchedRides`]): up to [`LANES`] cells that share
//! a truck, a step, a controller rate and a ride length are stepped together, one batch per
//! controller, their roads generated chunk by chunk and shared by the cell's controllers. Cells
//! the kernel does not cover (another damper or occupant, a thermal model, the frequency-domain
//! weighting, a shock road whose ISO 2631-5 dose needs the record) run on the scalar path. A
//! ride's row is the scalar ride's, bit for bit, on any path and in any batch.

use rayon::prelude::*;

use super::cells::{CompareGrid, Job};
use super::kernel::{FloorLanes, FloorLanesTrack, LaneOutputs, SeatLaneRides};
use super::twins::{Stepped, Twins};
use super::{BatchedRides, RoadLanes};
use crate::comfort::{time_domain_filter, LaneMetrics, LaneSample, RideScore, Weighting, WeightingMethod};
use crate::control::ControllerKind;
use crate::error::Result;
use crate::lanes::Lanes;
use crate::ride::{self, RideConfig, RideRoad, StartedRoad};
use crate::road::{RoadProfile, RoadSpec};
use crate::system::System;
use crate::truck::Truck;
use serde::Serialize;

/// Rides stepped at once (eight f64 lanes: one AVX-512 register, two AVX2 registers).
pub const LANES: usize = 8;

/// Steps of road or floor made at a time for a batch (its memory: 3 × 2 × 8 × 8 B a step of
/// road, 9 × 8 × 8 B of floor).
const CHUNK_STEPS: usize = 1024;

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
    /// x86-64 AVX-512F: a batch's lane vector is one register.
    Avx512,
    /// x86-64 AVX2: two registers.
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
            if std::arch::is_x86_feature_detected!("avx2") {
                out.push(KernelPath::Avx2);
            }
            if std::arch::is_x86_feature_detected!("avx512f") {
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
    /// (see [`twins`](super::twins)).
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

/// Jobs run together: up to [`LANES`] covered cells with one key and the same controllers to
/// step on the batched kernel, or one cell on the scalar path.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Unit {
    /// These jobs (indices, in order) in one batch.
    Batch(Vec<usize>),
    /// This job alone, scalar.
    Scalar(usize),
}

impl Unit {
    /// Its jobs' indices.
    pub fn jobs(&self) -> &[usize] {
        match self {
            Unit::Batch(b) => b,
            Unit::Scalar(i) => std::slice::from_ref(i),
        }
    }
}

/// The jobs in units, in the order of each unit's first job (`path` `None`: every job scalar).
/// A batch takes covered jobs of one key whose rides `twins` leaves to step under the same
/// controllers, [`LANES`] at a time in job order, neighbours or not (a ride's bytes do not depend
/// on its batch), so that no lane steps a ride that a twin gives.
pub(crate) fn units(
    jobs: &[Job<'_>],
    grid: &CompareGrid,
    path: Option<KernelPath>,
    twins: &Twins,
) -> Vec<Unit> {
    let mut out: Vec<Unit> = Vec::new();
    // The covered jobs by key and controllers to step, in order.
    let mut groups: Vec<(BatchKey, Vec<bool>, Vec<usize>)> = Vec::new();
    for (i, job) in jobs.iter().enumerate() {
        let Some(key) = path.and_then(|_| batch_key(job, grid)) else {
            out.push(Unit::Scalar(i));
            continue;
        };
        let steps = twins.steps(i);
        match groups.iter_mut().find(|(k, s, _)| *k == key && *s == steps) {
            Some((_, _, group)) => group.push(i),
            None => groups.push((key, steps, vec![i])),
        }
    }
    for (_, _, group) in &groups {
        out.extend(group.chunks(LANES).map(|batch| Unit::Batch(batch.to_vec())));
    }
    out.sort_by_key(|u| u.jobs()[0]);
    out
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

/// A cell made ready: its system with the cell's driver, its ride, road and speed.
struct Ready {
    system: System,
    cfg: RideConfig,
    road: RideRoad,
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
#[target_feature(enable = "avx2")]
fn chunk_avx2<R: LaneRides>(rides: &mut R, sink: &mut LaneMetrics<LANES>, chunk: Chunk<'_, R::Input>) {
    chunk_steps(rides, sink, chunk)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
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
    let mut ready = Vec::with_capacity(jobs.len());
    for job in jobs {
        let (system, cfg) = grid.cell_ride(job.system, job.base, job.cell);
        let (_, road) = ride::RideRoad::plan(&system, &cfg, None).ok()?;
        let (_, speed_m_s) = cfg.road_and_speed(&system.roads).ok()?;
        ready.push(Ready { system, cfg, road, speed_m_s });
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

/// Steps the ready cells (1..=LANES) under each controller `stepped` marks; per cell, each
/// ride's score in `kinds` order (`None` for those not stepped).
fn step_batch(
    cells: &[Ready],
    kinds: &[ControllerKind],
    stepped: &[bool],
    path: KernelPath,
    progress: &(dyn Fn() + Sync),
) -> Option<Vec<Vec<Option<Result<RideScore>>>>> {
    let m = cells.len();
    let lane = |i: usize| &cells[i.min(m - 1)];
    let first = &cells[0].system;
    let dt = first.dt_s;
    let (warm, steps) = cells[0].cfg.steps(dt);
    let filter = time_domain_filter(Weighting::Wk, 1.0 / dt)?;
    let limits = Lanes::from_fn(|i| lane(i).cfg.travel_limit_m);
    let controllers = |kind| -> Option<[_; LANES]> {
        let built: Vec<_> =
            (0..LANES).map(|i| lane(i).system.bare_controller(kind)).collect::<Result<_>>().ok()?;
        Some(std::array::from_fn(|i| built[i]))
    };
    let seats = || std::array::from_fn(|i| lane(i).system.er_seat());
    let rate = first.control.sample_rate_hz;
    let kinds_stepped = || kinds.iter().enumerate().filter(|&(k, _)| stepped[k]);
    let roads: Vec<StartedRoad<'_>> = cells.iter().map(|c| c.road.start()).collect();
    let run = Run { total: warm + steps, warm, dt, path, rides: m * kinds_stepped().count() };
    let sink = || LaneMetrics::new(&filter, limits);
    let finished = match FloorLanesTrack::new(first.truck, dt) {
        // One-way: the trucks once for every controller's seats.
        Some(track) => {
            let mut batches = Vec::with_capacity(kinds.len());
            for (k, &kind) in kinds_stepped() {
                batches.push((k, SeatLaneRides::new(seats(), controllers(kind)?, dt, rate).ok()?, sink()));
            }
            let finite = run.floors(roads, track, &mut batches, progress);
            finish(&batches, m, kinds.len(), |j| finite[j])
        }
        None => {
            let mut batches = Vec::with_capacity(kinds.len());
            for (k, &kind) in kinds_stepped() {
                batches.push((
                    k,
                    BatchedRides::new(first.truck, seats(), controllers(kind)?, dt, rate).ok()?,
                    sink(),
                ));
            }
            run.roads(roads, &mut batches, progress);
            finish(&batches, m, kinds.len(), |_| true)
        }
    };
    Some(finished)
}

/// Each cell's scores in `kinds` order from the batches (`None` for the controllers not
/// stepped); `base_finite` says whether a lane's truck stayed finite.
fn finish<R: LaneRides>(
    batches: &[(usize, R, LaneMetrics<LANES>)],
    cells: usize,
    kinds: usize,
    base_finite: impl Fn(usize) -> bool,
) -> Vec<Vec<Option<Result<RideScore>>>> {
    let mut per_cell: Vec<Vec<Option<Result<RideScore>>>> = vec![vec![None; kinds]; cells];
    for (k, rides, sink) in batches {
        for (j, cell) in per_cell.iter_mut().enumerate() {
            let finite = base_finite(j) && rides.is_finite(j);
            cell[*k] = Some(if finite { sink.finish(j) } else { Err(ride::diverged()) });
        }
    }
    per_cell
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
    /// Steps `batches` chunk by chunk while `ahead` makes the next chunk's inputs: each
    /// controller's lanes are independent, so the pool steps them side by side while the next
    /// inputs are made, so that a grid of one batch still uses every core; the bytes are those
    /// of a serial loop (the inputs are made in the same order).
    fn chunks<R: LaneRides>(
        &self,
        batches: &mut [(usize, R, LaneMetrics<LANES>)],
        mut ahead: impl FnMut(&mut [R::Input], usize) + Send,
        progress: &(dyn Fn() + Sync),
    ) {
        let total = self.total;
        let chunk_len = |first_step: usize| CHUNK_STEPS.min(total - first_step);
        let mut now = vec![R::Input::default(); CHUNK_STEPS.min(total)];
        let mut next = now.clone();
        ahead(&mut now[..chunk_len(0)], 0);
        let mut reported = RidesDone::new(self.rides, total);
        for first_step in (0..total).step_by(CHUNK_STEPS) {
            let len = chunk_len(first_step);
            let following = first_step + len;
            let chunk = Chunk { input: &now[..len], first: first_step, warm: self.warm };
            let (into, ahead, path) = (&mut next, &mut ahead, self.path);
            rayon::join(
                || batches.par_iter_mut().for_each(|(_, rides, sink)| path.run_chunk(rides, sink, chunk)),
                move || {
                    if following < total {
                        ahead(&mut into[..chunk_len(following)], following);
                    }
                },
            );
            std::mem::swap(&mut now, &mut next);
            reported.advance(following, progress);
        }
    }

    /// The coupled batches on the cells' roads.
    fn roads(
        &self,
        roads: Vec<StartedRoad<'_>>,
        batches: &mut [(usize, BatchedRides<LANES>, LaneMetrics<LANES>)],
        progress: &(dyn Fn() + Sync),
    ) {
        let dt = self.dt;
        // Moved in: the roads are Send, not Sync (a streamed road keeps its state in a cell).
        self.chunks(batches, move |into, first| fill_roads(&roads, into, first, dt), progress);
    }

    /// The seats' batches on the floors of the cells' trucks, integrated once ahead of them on
    /// the cells' roads; whether each lane's truck stayed finite.
    fn floors(
        &self,
        roads: Vec<StartedRoad<'_>>,
        mut track: FloorLanesTrack<LANES>,
        batches: &mut [(usize, SeatLaneRides<LANES>, LaneMetrics<LANES>)],
        progress: &(dyn Fn() + Sync),
    ) -> [bool; LANES] {
        let (dt, path) = (self.dt, self.path);
        let mut road = vec![[RoadLanes::<LANES>::default(); 3]; CHUNK_STEPS.min(self.total)];
        let trucks = &mut track;
        // The roads moved in, as above.
        let ahead = move |into: &mut [FloorLanes<LANES>], first: usize| {
            let road = &mut road[..into.len()];
            fill_roads(&roads, road, first, dt);
            path.track_chunk(trucks, road, into);
        };
        self.chunks(batches, ahead, progress);
        std::array::from_fn(|j| track.is_finite(j))
    }
}

/// The batch's rides reported done in proportion to its steps, so that a progress bar moves
/// (and a caller that cancels from its progress callback stops) within about one ride's work,
/// as on the scalar path, instead of once at the end of all of them.
struct RidesDone {
    rides: usize,
    steps: usize,
    told: usize,
}

impl RidesDone {
    fn new(rides: usize, steps: usize) -> Self {
        Self { rides, steps, told: 0 }
    }

    /// After `done` of the steps: one `progress` call per ride now counted done (all of them
    /// once `done == steps`).
    fn advance(&mut self, done: usize, progress: &(dyn Fn() + Sync)) {
        let due = self.rides * done / self.steps;
        for _ in self.told..due {
            progress();
        }
        self.told = self.told.max(due);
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
