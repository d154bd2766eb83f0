//! The files a scenario names besides itself: a table damper's CSV (`damper.table.file`),
//! found beside the scenario file when its path is relative, and read into the damper's section
//! before the models are built (the models never read files).

use super::schema::Scenario;
use crate::damper::{DamperConfig, DamperModel, DamperTable, TableConfig, TablePoint};
use crate::error::Result;
use crate::table_file::{open_capped, Table};
use std::path::Path;

/// The largest damper table read, bytes (a dyno table is a few kB).
pub const MAX_DAMPER_TABLE_BYTES: u64 = 1 << 24;

impl Scenario {
    /// Makes the relative paths of files the scenario names relative to `dir` (the scenario
    /// file's directory) instead of the working directory.
    pub(super) fn resolve_files(&mut self, dir: &Path) {
        if let Some(table) = self.damper.table.as_mut() {
            if Path::new(&table.file).is_relative() {
                table.file = dir.join(&table.file).display().to_string();
            }
        }
    }

    /// The damper section as the models take it: a table damper's table read from its file.
    pub(super) fn damper_section(&self) -> Result<DamperConfig> {
        let mut damper = self.damper.clone();
        if damper.model == DamperModel::Table {
            if let Some(table) = damper.table.as_mut() {
                table.table = Some(read_damper_table(table)?);
            }
        }
        Ok(damper)
    }
}

/// The table of `[damper.table]` from its file: `velocity_m_s`, `force_n` and the command
/// column its `command_signal` names; every point refused by [`DamperTable::new`] is named by
/// the file and line.
pub fn read_damper_table(cfg: &TableConfig) -> Result<&'static DamperTable> {
    use crate::registry::ModelSection;
    cfg.validate("damper.table", &())?;
    let signal = cfg.signal("damper.table")?;
    let path = Path::new(&cfg.file);
    let t = Table::from_reader(&cfg.file, open_capped(path, MAX_DAMPER_TABLE_BYTES, "damper.table.file")?)?;
    let (v, f) = (t.column("velocity_m_s")?, t.column("force_n")?);
    let command = signal.map(|s| t.column(s.name)).transpose()?;
    let points: Vec<TablePoint> = (0..v.len())
        .map(|i| TablePoint {
            line: t.line_of(i),
            command: command.map_or(0.0, |c| c[i]),
            velocity_m_s: v[i],
            force_n: f[i],
        })
        .collect();
    Ok(DamperTable::new(&t.path, signal, &points)?.interned())
}
