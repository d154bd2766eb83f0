//! Arguments and file handling shared by every command.

use anyhow::{Context, Result};
use ridelab::scenario::Scenario;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// `--config FILE`.
#[derive(clap::Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// Scenario file (TOML). Keys left out take the paper's defaults; see `ridelab config`.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
}

impl ScenarioArgs {
    /// The scenario from `--config`, or the embedded defaults.
    pub fn load(&self) -> Result<Scenario> {
        match &self.config {
            None => Ok(Scenario::default()),
            Some(path) => {
                let text = std::fs::read_to_string(path)
                    .with_context(|| format!("cannot read scenario file {}", path.display()))?;
                Ok(Scenario::from_toml_str(&text, &path.display().to_string())?)
            }
        }
    }
}

/// `--out DIR` and `--json`.
#[derive(clap::Args, Debug, Clone)]
pub struct OutputArgs {
    /// Directory for the command's files (CSV data, SVG/PNG plots, summary JSON); created if absent.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the summary as one JSON object on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl OutputArgs {
    /// The output directory, created, if `--out` was given.
    pub fn dir(&self) -> Result<Option<&Path>> {
        if let Some(d) = &self.out {
            std::fs::create_dir_all(d)
                .with_context(|| format!("cannot create output directory {}", d.display()))?;
        }
        Ok(self.out.as_deref())
    }

    /// Prints `summary` as JSON, or `table` as text; writes `summary.json` into `--out` if given.
    pub fn finish<T: Serialize>(&self, summary: &T, table: impl FnOnce() -> String) -> Result<()> {
        let json = serde_json::to_string_pretty(summary)?;
        if let Some(dir) = self.dir()? {
            write_file(&dir.join("summary.json"), json.as_bytes())?;
        }
        if self.json {
            println!("{}", serde_json::to_string(summary)?);
        } else {
            print!("{}", table());
        }
        Ok(())
    }
}

/// Writes a file through a temporary name, so no half-written file is left that looks complete.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, bytes).with_context(|| format!("cannot write {}", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// A CSV file from a header and rows of numbers.
pub fn write_csv(path: &Path, header: &[&str], rows: impl IntoIterator<Item = Vec<f64>>) -> Result<()> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    write_file(path, text.as_bytes())
}

/// `Some(v)` overrides a scenario value after loading; the scenario is validated again.
pub fn apply_driver_mass(scenario: &mut Scenario, driver_mass_kg: Option<f64>) -> Result<()> {
    if let Some(m) = driver_mass_kg {
        scenario.seat.driver_mass_kg = m;
        scenario.validate().map_err(|e| anyhow::anyhow!("--driver-mass: {e}"))?;
    }
    Ok(())
}
