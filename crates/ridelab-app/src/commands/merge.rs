//! `merge`: the shards of a `sweep` or `compare` run (`--shard I/N`) joined into the rows of one
//! run, checked to be the parts of one plan, each once and in order. The shards' files are read
//! by the caller.

use crate::error::{Error, Result};
use ridelab::grid::Shard;
use ridelab::sweep::{Grouping, SweepRow};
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
        }
    })
}

/// One shard: its manifest, its rows' swept keys and its rows.
pub struct ShardPart {
    /// What the shard says of itself.
    pub manifest: ShardManifest,
    /// The swept keys of its rows.
    pub keys: Arc<[String]>,
    /// Its rows, in plan order.
    pub rows: Vec<SweepRow>,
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
            if m.command != first.command
                || m.plan != first.plan
                || m.count != first.count
                || m.cells != first.cells
            {
                return Err(refused(format!(
                    "shard {}/{} is of another plan than shard {}/{}",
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
            if m.cell_range[0] != next_cell {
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
        let mut rows = Vec::new();
        for p in parts {
            if p.keys != keys {
                return Err(refused("the shards' CSV columns differ".into()));
            }
            rows.extend(p.rows);
        }
        Ok(Merged { command, keys, rows, plan })
    }
}
