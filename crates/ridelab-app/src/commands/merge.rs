//! `merge`: the shards of a `sweep` or `compare` run (`--shard I/N`) joined into the rows of one
//! run, checked to be the parts of one plan, each once and in order. The shards' files are read
//! by the caller.

use crate::error::{Error, Result};
use ridelab::control::ControllerKind;
use ridelab::grid::compare::CompareGrid;
use ridelab::grid::Shard;
use ridelab::sweep::{Grouping, RowKey, SweepAxis, SweepPlan, SweepRow};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The command whose files these are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GridCommand {
    /// `ridelab compare`: groups span the seeds and driver masses.
    Compare,
    /// `ridelab sweep`: groups span the seeds.
    Sweep,
}

impl GridCommand {
    /// The command's name, which names its files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Compare => "compare",
            Self::Sweep => "sweep",
        }
    }

    /// How its summary groups the rows.
    pub fn grouping(self) -> Grouping {
        match self {
            Self::Compare => Grouping::OverSeedsAndMasses,
            Self::Sweep => Grouping::OverSeeds,
        }
    }
}

/// What a shard says of itself: which part of which plan it is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardManifest {
    /// The command.
    pub command: GridCommand,
    /// 1..=count.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
    /// The shard's cells, [start, end) of `cells`.
    pub cell_range: [usize; 2],
    /// Cells of the whole plan.
    pub cells: usize,
    /// The plan: its axes, grid and scenario, as given; shards of one plan have the same.
    pub plan: serde_json::Value,
    /// The data files the shard wrote, each with its SHA-256 and rows (filled in as they are
    /// written; `merge` checks them before it reads a row).
    pub files: Vec<FileDigest>,
}

/// A file of a shard as written: its name in the shard's directory, the SHA-256 of its bytes
/// (lowercase hex) and its data rows (lines after the header).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FileDigest {
    /// The file's name.
    pub name: String,
    /// SHA-256 of its bytes, lowercase hex.
    pub sha256: String,
    /// Its rows after the header.
    pub rows: usize,
}

/// The manifest of `shard` of a plan, or none for the whole.
pub fn manifest(
    command: GridCommand,
    shard: Shard,
    cells: usize,
    plan: &serde_json::Value,
) -> Option<ShardManifest> {
    (!shard.is_whole()).then(|| {
        let r = shard.range(cells);
        ShardManifest {
            command,
            index: shard.index,
            count: shard.count,
            cell_range: [r.start, r.end],
            cells,
            plan: plan.clone(),
            files: Vec::new(),
        }
    })
}

/// The grid of a plan as [`GridReport::plan`](super::grid::GridReport) describes it.
#[derive(Deserialize)]
struct DescribedPlan {
    axes: Vec<DescribedAxis>,
    controllers: Vec<ControllerKind>,
    roads: Vec<String>,
    speeds_m_s: Vec<f64>,
    driver_masses_kg: Vec<f64>,
    seeds: u64,
    duration_s: f64,
}

#[derive(Deserialize)]
struct DescribedAxis {
    key: String,
    values: Vec<f64>,
}

impl DescribedPlan {
    fn sweep_plan(self) -> SweepPlan {
        SweepPlan {
            axes: self.axes.into_iter().map(|a| SweepAxis { key: a.key, values: a.values }).collect(),
            grid: CompareGrid {
                controllers: self.controllers,
                roads: self.roads,
                speeds_m_s: self.speeds_m_s,
                driver_masses_kg: self.driver_masses_kg,
                seeds: self.seeds,
                duration_s: self.duration_s,
            },
        }
    }
}

/// The first field in which manifest `m` differs from `first`, as `name (this, not that)`.
fn differing_field(m: &ShardManifest, first: &ShardManifest) -> Option<String> {
    let show = |v: &serde_json::Value| {
        let t = v.to_string();
        if t.chars().count() > 60 {
            format!("{}…", t.chars().take(60).collect::<String>())
        } else {
            t
        }
    };
    if m.command != first.command {
        return Some(format!("command ({}, not {})", m.command.name(), first.command.name()));
    }
    if m.count != first.count {
        return Some(format!("count of shards ({}, not {})", m.count, first.count));
    }
    if m.cells != first.cells {
        return Some(format!("cells ({}, not {})", m.cells, first.cells));
    }
    let null = serde_json::Value::Null;
    let (a, b) = (m.plan.as_object(), first.plan.as_object());
    let fields: Vec<&String> = a.into_iter().chain(b).flat_map(|o| o.keys()).collect();
    for f in fields {
        let (x, y) = (m.plan.get(f).unwrap_or(&null), first.plan.get(f).unwrap_or(&null));
        if x != y {
            return Some(format!("plan's {f} ({}, not {})", show(x), show(y)));
        }
    }
    (m.plan != first.plan).then(|| "plan".to_string())
}

/// One shard: its manifest, its rows' swept keys and its rows.
pub struct ShardPart {
    /// What the shard says of itself.
    pub manifest: ShardManifest,
    /// The swept keys of its rows.
    pub keys: Arc<[String]>,
    /// Its rows, in plan order.
    pub rows: Vec<SweepRow>,
    /// The files its manifest lists, as found in its directory (read by the caller).
    pub files: Vec<FileDigest>,
}

/// The shards of one run, in any order.
pub struct Merge {
    /// The shards.
    pub parts: Vec<ShardPart>,
}

/// The rows of the whole run.
pub struct Merged {
    /// The command.
    pub command: GridCommand,
    /// The swept keys.
    pub keys: Arc<[String]>,
    /// The rows, in plan order.
    pub rows: Vec<SweepRow>,
    /// The plan.
    pub plan: serde_json::Value,
}

fn refused(reason: String) -> Error {
    Error::Input(reason)
}

impl Merge {
    /// Joins the shards, checking that they are the parts 1..=N of one plan, each once.
    pub fn run(self) -> Result<Merged> {
        let mut parts = self.parts;
        parts.sort_by_key(|p| p.manifest.index);
        let Some(first) = parts.first().map(|p| p.manifest.clone()) else {
            return Err(refused("merge: no shard directories given".into()));
        };
        for ShardPart { manifest: m, .. } in &parts {
            if let Some(field) = differing_field(m, &first) {
                return Err(refused(format!(
                    "shard {}/{} is of another plan than shard {}/{}: its {field} differs",
                    m.index, m.count, first.index, first.count
                )));
            }
        }
        let mut next_cell = 0;
        for (i, ShardPart { manifest: m, .. }) in parts.iter().enumerate() {
            if m.index != i + 1 {
                let missing = (1..=first.count).find(|j| !parts.iter().any(|p| p.manifest.index == *j));
                return Err(refused(match missing {
                    Some(j) if j <= i + 1 => format!("shard {j}/{} is missing", first.count),
                    _ => format!("shard {}/{} is given twice", m.index, m.count),
                }));
            }
            if m.cell_range[0] != next_cell || m.cell_range[1] < m.cell_range[0] {
                return Err(refused(format!(
                    "shard {}/{} does not start where shard {} ends",
                    m.index, m.count, i
                )));
            }
            next_cell = m.cell_range[1];
        }
        if parts.len() != first.count {
            return Err(refused(format!("shard {}/{} is missing", parts.len() + 1, first.count)));
        }
        let (command, plan, keys) = (first.command, first.plan.clone(), parts[0].keys.clone());
        let described: DescribedPlan = serde_json::from_value(plan.clone()).map_err(|e| {
            refused(format!("shard 1/{}: its manifest's plan is not a grid's: {e}", first.count))
        })?;
        let sweep_plan = described.sweep_plan();
        sweep_plan
            .check_size()
            .map_err(|e| refused(format!("shard 1/{}: its manifest's plan: {e}", first.count)))?;
        if next_cell != first.cells {
            return Err(refused(format!(
                "shard {0}/{0} ends at cell {next_cell}, not at the plan's {1} cells",
                first.count, first.cells
            )));
        }
        if sweep_plan.cells() != first.cells {
            return Err(refused(format!(
                "shard 1/{}: its manifest says {} cells, its plan has {}",
                first.count,
                first.cells,
                sweep_plan.cells()
            )));
        }
        let mut rows = Vec::new();
        for p in parts {
            if p.keys != keys {
                return Err(refused("the shards' CSV columns differ".into()));
            }
            check_rows(&p, &sweep_plan)?;
            check_files(&p)?;
            rows.extend(p.rows);
        }
        Ok(Merged { command, keys, rows, plan })
    }
}

/// The rows of `part` are the plan's for its cells: as many, with the key columns of each in
/// plan order. The first that is not names the shard, the file and the row.
fn check_rows(part: &ShardPart, plan: &SweepPlan) -> Result<()> {
    let m = &part.manifest;
    let file = format!("{}.csv", m.command.name());
    let expected = plan.row_keys(m.cell_range[0]..m.cell_range[1]);
    for (i, (row, want)) in part.rows.iter().zip(&expected).enumerate() {
        let got = RowKey::of(row);
        if got != *want {
            return Err(refused(format!(
                "shard {}/{}: {file} row {} (line {}) is ({got}), the plan's is ({want})",
                m.index,
                m.count,
                i + 1,
                i + 2
            )));
        }
    }
    if part.rows.len() != expected.len() {
        return Err(refused(format!(
            "shard {}/{}: {file} has {} rows, its cells {}..{} of the plan have {}",
            m.index,
            m.count,
            part.rows.len(),
            m.cell_range[0],
            m.cell_range[1],
            expected.len()
        )));
    }
    Ok(())
}

/// The files of `part` are those its manifest describes: the data file among them, each with
/// the rows and the SHA-256 it had when the shard wrote it.
fn check_files(part: &ShardPart) -> Result<()> {
    let m = &part.manifest;
    let data = format!("{}.csv", m.command.name());
    if !m.files.iter().any(|f| f.name == data) {
        return Err(refused(format!("shard {}/{}: its manifest lists no {data}", m.index, m.count)));
    }
    for want in &m.files {
        let Some(got) = part.files.iter().find(|f| f.name == want.name) else {
            return Err(refused(format!("shard {}/{}: {} is missing", m.index, m.count, want.name)));
        };
        if got.rows != want.rows {
            return Err(refused(format!(
                "shard {}/{}: {} has {} rows, its manifest says {}",
                m.index, m.count, want.name, got.rows, want.rows
            )));
        }
        if got.sha256 != want.sha256 {
            return Err(refused(format!(
                "shard {}/{}: {} is not the file the shard wrote (SHA-256 {}, its manifest says {}): \
                 it changed after the run",
                m.index, m.count, want.name, got.sha256, want.sha256
            )));
        }
    }
    Ok(())
}
