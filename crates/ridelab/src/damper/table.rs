//! A damper known from a dyno table (`damper.model = "table"`, `[damper.table]`): its force
//! against the stroke velocity at one or more command levels (an MR damper's coil current or
//! voltage, an ER damper's field), as a dyno measures it.
//!
//! Per level the force is the monotone piecewise-cubic Hermite interpolant of Fritsch & Carlson
//! (1980, SIAM J. Numer. Anal. 17) in the velocity: it passes through every point, keeps the
//! table's monotonicity (no overshoot between points), and beyond the table it continues as the
//! straight line of the end slope. Between levels the force is linear in the command. The
//! command acts at once (a driver's lag is not modelled), and the damper adds no stiffness:
//! a gas spring belongs in `seat.spring`.
//!
//! The semi-active stage takes the controllable range at the stroke velocity (the force of the
//! largest command less that of the smallest) and turns a demanded force into the command by a
//! monotone search over the levels, exact where the force is linear in the command.
//!
//! The table is checked where it is made, each refusal naming its row: velocities that do not
//! increase or forces that decrease along a level; a level whose velocities do not span
//! ±0.5 m/s; a force at rest that is not 0 within 0.1 % of the level's range (a force at rest
//! would push the seat and, under control, add energy); a larger command that gives a smaller
//! force anywhere (the inverse would not be unique). The scenario reads the file
//! (`damper.table.file`); the model never does.

use super::interface::{Damper, LinearCoefficients, Stroke};
use crate::error::{Error, Result};
use crate::registry::{HasSection, ModelSection};
use crate::signals::{self, Signal};
use serde::{Deserialize, Serialize};
use std::sync::Mutex;

/// The velocity every level must span, both ways, m/s.
pub const SPAN_M_S: f64 = 0.5;

/// The largest force at rest, as a share of the level's force range.
pub const REST_FORCE_SHARE: f64 = 1e-3;

/// Scenario section `damper.table`: the file and what its command column is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableConfig {
    /// The CSV file, relative to the scenario file (or, given by `--set`, to the working
    /// directory): columns `velocity_m_s` and `force_n`, and the command column of a
    /// semi-active damper.
    pub file: String,
    /// The command column's signal (`current_a`, `coil_voltage_v`, `field_kv_mm`); none for a
    /// passive table.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command_signal: Option<String>,
    /// The command's unit, checked against the signal's (`A` for `current_a`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command_unit: Option<String>,
    /// The table the scenario read from `file` (not a key).
    #[serde(skip)]
    pub table: Option<&'static DamperTable>,
}

impl ModelSection for TableConfig {
    type Context = ();
    const DOC: &'static str =
        "Damper from a dyno table (model \"table\"): force against velocity per command \
level, monotone cubic (Fritsch–Carlson) in velocity, linear between levels, straight lines beyond the table";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        (
            "file",
            "path; CSV with velocity_m_s, force_n (and the command column), relative to the scenario file",
        ),
        (
            "command_signal",
            "name; the command column (current_a, coil_voltage_v, field_kv_mm); absent: passive",
        ),
        ("command_unit", "unit; the command's, checked against the signal's (A for current_a)"),
    ];

    /// Checks the command's signal and unit; the table itself is checked when it is made.
    fn validate(&self, p: &str, _: &()) -> Result<()> {
        if self.file.trim().is_empty() {
            return Err(Error::invalid(format!("{p}.file"), "a CSV file", "\"\""));
        }
        let signal = self.signal(p)?;
        match (&self.command_unit, signal) {
            (Some(unit), Some(s)) if unit != s.unit => Err(Error::invalid(
                format!("{p}.command_unit"),
                format!("{} (the unit of {})", s.unit, s.name),
                unit,
            )),
            (Some(unit), None) => Err(Error::invalid(
                format!("{p}.command_unit"),
                "absent without a command_signal (a passive table)",
                unit,
            )),
            _ => Ok(()),
        }
    }
}

impl TableConfig {
    /// The command's signal, `None` for a passive table; `p` is the section's scenario name.
    pub fn signal(&self, p: &str) -> Result<Option<&'static Signal>> {
        let Some(name) = &self.command_signal else { return Ok(None) };
        COMMAND_SIGNALS.iter().copied().find(|s| s.name == name).map(Some).ok_or_else(|| {
            let names: Vec<&str> = COMMAND_SIGNALS.iter().map(|s| s.name).collect();
            Error::invalid(format!("{p}.command_signal"), format!("one of {}", names.join(", ")), name)
        })
    }
}

/// The signals a table's command column may be.
pub const COMMAND_SIGNALS: [&Signal; 3] =
    [&signals::COIL_CURRENT_A, &signals::COIL_VOLTAGE_V, &signals::FIELD_KV_MM];

/// One measured point of a table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TablePoint {
    /// Where it came from, named in errors (the file's line).
    pub line: u64,
    /// The command, in the command's unit (0 for a passive table).
    pub command: f64,
    /// The stroke velocity, m/s.
    pub velocity_m_s: f64,
    /// The force, N (positive opposing a positive velocity).
    pub force_n: f64,
}

/// One command level: velocities (m/s, increasing), forces (N, not decreasing) and the
/// Fritsch–Carlson slopes dF/dv at them (N·s/m).
#[derive(Debug, Clone, PartialEq)]
struct Level {
    command: f64,
    lines: Vec<u64>,
    velocity_m_s: Vec<f64>,
    force_n: Vec<f64>,
    slope_ns_m: Vec<f64>,
}

/// A checked force–velocity table at its command levels.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperTable {
    command: &'static Signal,
    levels: Vec<Level>,
}

impl DamperTable {
    /// The table of `points` (in the file's order; a level is the points of one command), its
    /// command `signal` (`None`: a passive table, commanded as the paper's seat by the field);
    /// `source` names the file in errors.
    pub fn new(source: &str, signal: Option<&'static Signal>, points: &[TablePoint]) -> Result<Self> {
        if points.is_empty() {
            return Err(Error::invalid(source, "a table of at least 2 rows per command level", "no rows"));
        }
        let mut commands: Vec<f64> = Vec::new();
        for p in points {
            if !commands.contains(&p.command) {
                commands.push(p.command);
            }
        }
        commands.sort_by(f64::total_cmp);
        let levels = commands
            .iter()
            .map(|&c| Level::new(source, c, points.iter().filter(|p| p.command == c)))
            .collect::<Result<Vec<_>>>()?;
        let table = Self { command: signal.unwrap_or(&signals::FIELD_KV_MM), levels };
        table.check_commands(source)?;
        Ok(table)
    }

    /// The same table, kept for the life of the process (once per distinct table), so that the
    /// damper that reads it is as cheap to copy as the other models.
    pub fn interned(self) -> &'static DamperTable {
        static KEPT: Mutex<Vec<&'static DamperTable>> = Mutex::new(Vec::new());
        let mut kept = KEPT.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(known) = kept.iter().find(|k| ***k == self) {
            return known;
        }
        let table: &'static DamperTable = Box::leak(Box::new(self));
        kept.push(table);
        table
    }

    /// The command's signal.
    pub fn command_signal(&self) -> &'static Signal {
        self.command
    }

    /// The smallest and the largest command level.
    pub fn command_range(&self) -> (f64, f64) {
        (self.levels[0].command, self.levels[self.levels.len() - 1].command)
    }

    /// The force at `command` (clamped to the levels) and the velocity `v_m_s`, N.
    #[inline]
    pub fn force_n(&self, command: f64, v_m_s: f64) -> f64 {
        let levels = &self.levels;
        let Some(j) = levels.iter().position(|l| l.command >= command) else {
            return levels[levels.len() - 1].force_n(v_m_s);
        };
        if j == 0 || levels[j].command == command {
            return levels[j].force_n(v_m_s);
        }
        let (a, b) = (&levels[j - 1], &levels[j]);
        let w = (command - a.command) / (b.command - a.command);
        let below = a.force_n(v_m_s);
        below + w * (b.force_n(v_m_s) - below)
    }

    /// The command whose force less the smallest command's is `force_n` at `v_m_s`: the
    /// monotone search over the levels, linear within the one that brackets it; the smallest
    /// command where no command can push that way, the largest where none reaches it.
    #[inline]
    pub fn command_for(&self, v_m_s: f64, force_n: f64) -> f64 {
        let base = self.levels[0].force_n(v_m_s);
        let along = if v_m_s < 0.0 { -1.0 } else { 1.0 };
        let target = along * force_n;
        let (mut below_c, mut below_f) = (self.levels[0].command, 0.0);
        if target <= 0.0 {
            return below_c;
        }
        for l in &self.levels[1..] {
            let f = along * (l.force_n(v_m_s) - base);
            if f >= target {
                return if f > below_f {
                    below_c + (target - below_f) / (f - below_f) * (l.command - below_c)
                } else {
                    l.command
                };
            }
            (below_c, below_f) = (l.command, f);
        }
        below_c
    }

    /// The largest slope dF/dv anywhere, N·s/m (for the step-size check): the largest over the
    /// levels' cubics (the force between levels being a mean of theirs).
    pub fn max_slope_ns_m(&self) -> f64 {
        self.levels.iter().map(Level::max_slope_ns_m).fold(0.0, f64::max)
    }

    /// The smallest command's damping as a straight line: (F(0.5) − F(−0.5))/(1 m/s), N·s/m
    /// (what the controllers' linear model and the linear analyses take).
    pub fn linear_damping_ns_m(&self) -> f64 {
        let l = &self.levels[0];
        (l.force_n(SPAN_M_S) - l.force_n(-SPAN_M_S)) / (2.0 * SPAN_M_S)
    }

    /// A larger command never gives a smaller force, at each velocity of either level.
    fn check_commands(&self, source: &str) -> Result<()> {
        for pair in self.levels.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            for (k, &v) in b.velocity_m_s.iter().enumerate() {
                let (fa, fb) = (a.force_n(v), b.force_n(v));
                let range = a.range_n().max(b.range_n());
                if v != 0.0 && v.signum() * (fb - fa) < -1e-9 * range {
                    return Err(Error::invalid(
                        format!("{source}:{}: force_n", b.lines[k]),
                        format!(
                            "as strong as the force of the smaller command {} at {v} m/s ({fa} N): a larger command must not give a weaker force (its inverse would not be unique)",
                            a.command
                        ),
                        fb,
                    ));
                }
            }
        }
        Ok(())
    }
}

impl Level {
    /// The level `command` of `points`, checked and its slopes made.
    fn new<'a>(source: &str, command: f64, points: impl Iterator<Item = &'a TablePoint>) -> Result<Self> {
        let points: Vec<&TablePoint> = points.collect();
        let key = |p: &TablePoint, col: &str| format!("{source}:{}: {col}", p.line);
        if points.len() < 2 {
            return Err(Error::invalid(
                key(points[0], "velocity_m_s"),
                "one of at least 2 rows of its command level",
                command,
            ));
        }
        for w in points.windows(2) {
            if w[1].velocity_m_s <= w[0].velocity_m_s {
                return Err(Error::invalid(
                    key(w[1], "velocity_m_s"),
                    format!("> the velocity of the row before at this command ({} m/s)", w[0].velocity_m_s),
                    w[1].velocity_m_s,
                ));
            }
            if w[1].force_n < w[0].force_n {
                return Err(Error::invalid(
                    key(w[1], "force_n"),
                    format!(
                        "at least the force of the row before ({} N): a damper's force grows with velocity",
                        w[0].force_n
                    ),
                    w[1].force_n,
                ));
            }
        }
        let (first, last) = (points[0], points[points.len() - 1]);
        if first.velocity_m_s > -SPAN_M_S || last.velocity_m_s < SPAN_M_S {
            return Err(Error::invalid(
                key(first, "velocity_m_s"),
                format!("a range from <= -{SPAN_M_S} to >= {SPAN_M_S} m/s at each command level"),
                format!("{} to {} m/s at command {command}", first.velocity_m_s, last.velocity_m_s),
            ));
        }
        let velocity_m_s: Vec<f64> = points.iter().map(|p| p.velocity_m_s).collect();
        let force_n: Vec<f64> = points.iter().map(|p| p.force_n).collect();
        let slope_ns_m = fritsch_carlson_slopes(&velocity_m_s, &force_n);
        let level = Self {
            command,
            lines: points.iter().map(|p| p.line).collect(),
            velocity_m_s,
            force_n,
            slope_ns_m,
        };
        let (rest, allowed) = (level.force_n(0.0), REST_FORCE_SHARE * level.range_n());
        if rest.abs() > allowed {
            let nearest = points.iter().min_by(|a, b| a.velocity_m_s.abs().total_cmp(&b.velocity_m_s.abs()));
            return Err(Error::invalid(
                key(nearest.unwrap_or(&first), "force_n"),
                format!("0 at 0 m/s within 0.1 % of the level's range (±{allowed} N): a force at rest would add energy"),
                format!("{rest} N at 0 m/s, command {command}"),
            ));
        }
        Ok(level)
    }

    /// max F − min F over the table, N.
    fn range_n(&self) -> f64 {
        self.force_n[self.force_n.len() - 1] - self.force_n[0]
    }

    /// The interpolant at `v` (m/s), N: the Hermite cubic of the interval, or the end slope's
    /// line beyond the table.
    #[inline]
    fn force_n(&self, v: f64) -> f64 {
        let (vs, fs, ms) = (&self.velocity_m_s, &self.force_n, &self.slope_ns_m);
        let n = vs.len();
        if v <= vs[0] {
            return fs[0] + ms[0] * (v - vs[0]);
        }
        if v >= vs[n - 1] {
            return fs[n - 1] + ms[n - 1] * (v - vs[n - 1]);
        }
        let k = vs.partition_point(|&x| x <= v) - 1;
        let h = vs[k + 1] - vs[k];
        let t = (v - vs[k]) / h;
        let (t2, t3) = (t * t, t * t * t);
        (2.0 * t3 - 3.0 * t2 + 1.0) * fs[k]
            + (t3 - 2.0 * t2 + t) * h * ms[k]
            + (3.0 * t2 - 2.0 * t3) * fs[k + 1]
            + (t3 - t2) * h * ms[k + 1]
    }

    /// The largest dF/dv of the interpolant, N·s/m: on each interval the derivative is a
    /// quadratic in t, largest at an end or at its vertex.
    fn max_slope_ns_m(&self) -> f64 {
        let (vs, fs, ms) = (&self.velocity_m_s, &self.force_n, &self.slope_ns_m);
        let mut max = ms.iter().copied().fold(0.0, f64::max);
        for k in 0..vs.len() - 1 {
            let delta = (fs[k + 1] - fs[k]) / (vs[k + 1] - vs[k]);
            // dF/dv = a·t² + b·t + c.
            let a = -6.0 * delta + 3.0 * ms[k] + 3.0 * ms[k + 1];
            let b = 6.0 * delta - 4.0 * ms[k] - 2.0 * ms[k + 1];
            if a != 0.0 {
                let t = -b / (2.0 * a);
                if t > 0.0 && t < 1.0 {
                    max = max.max(a * t * t + b * t + ms[k]);
                }
            }
        }
        max
    }
}

/// The slopes of Fritsch & Carlson's monotone interpolant at the points (`v` increasing, `f`
/// monotone): the mean of the neighbouring secants where they agree in sign, 0 at a local
/// extremum or a flat interval, then scaled onto the circle α² + β² ≤ 9 of their Theorem 2, which
/// keeps each cubic monotone.
fn fritsch_carlson_slopes(v: &[f64], f: &[f64]) -> Vec<f64> {
    let n = v.len();
    let secant: Vec<f64> = (0..n - 1).map(|k| (f[k + 1] - f[k]) / (v[k + 1] - v[k])).collect();
    let mut m = vec![0.0; n];
    m[0] = secant[0];
    m[n - 1] = secant[n - 2];
    for k in 1..n - 1 {
        if secant[k - 1] * secant[k] > 0.0 {
            m[k] = 0.5 * (secant[k - 1] + secant[k]);
        }
    }
    for k in 0..n - 1 {
        if secant[k] == 0.0 {
            (m[k], m[k + 1]) = (0.0, 0.0);
            continue;
        }
        let (alpha, beta) = (m[k] / secant[k], m[k + 1] / secant[k]);
        let r2 = alpha * alpha + beta * beta;
        if r2 > 9.0 {
            let tau = 3.0 / r2.sqrt();
            (m[k], m[k + 1]) = (tau * alpha * secant[k], tau * beta * secant[k]);
        }
    }
    m
}

/// A damper of a table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableDamper {
    /// The table.
    pub table: &'static DamperTable,
}

impl TableDamper {
    /// The built-in `table` of `[damper.table]`, whose table the scenario has read.
    pub fn build(inputs: &impl HasSection<Option<TableConfig>>) -> Result<Self> {
        let missing = |what: &str| {
            Error::invalid(
                "damper.table",
                format!("{what} for damper.model = \"table\" (a [damper.table] section with its file: `ridelab config`)"),
                "no table",
            )
        };
        let section = inputs.section().as_ref().ok_or_else(|| missing("given"))?;
        let table = section.table.ok_or_else(|| missing("read from damper.table.file"))?;
        Ok(Self { table })
    }
}

impl Damper for TableDamper {
    /// The command in effect (the smallest level at rest).
    type State = f64;

    fn command_signal(&self) -> &'static Signal {
        self.table.command_signal()
    }

    fn command_range(&self) -> (f64, f64) {
        self.table.command_range()
    }

    fn initial_state(&self) -> f64 {
        self.table.command_range().0
    }

    #[inline]
    fn force_n(&self, command: &f64, stroke: Stroke) -> f64 {
        self.table.force_n(*command, stroke.v_m_s)
    }

    #[inline]
    fn controllable_force_n(&self, _: &f64, stroke: Stroke, command: f64) -> f64 {
        let v = stroke.v_m_s;
        self.table.force_n(command, v) - self.table.force_n(self.table.command_range().0, v)
    }

    #[inline]
    fn command_for(&self, _: &f64, stroke: Stroke, force_n: f64) -> f64 {
        self.table.command_for(stroke.v_m_s, force_n)
    }

    fn hold(&self, state: &mut f64, command: f64) {
        *state = command;
    }

    fn applied_command(&self, state: &f64) -> f64 {
        *state
    }

    /// No stiffness; the smallest command's damping through ±0.5 m/s.
    fn linear(&self) -> LinearCoefficients {
        LinearCoefficients { stiffness_n_m: 0.0, damping_ns_m: self.table.linear_damping_ns_m() }
    }

    /// The table's steepest cubic, at any command.
    fn stiffest_damping_ns_m(&self) -> f64 {
        self.table.max_slope_ns_m()
    }
}
