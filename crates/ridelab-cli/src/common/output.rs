//! `--out DIR` and `--json`: a command's summary on stdout and in `summary.json`.

use super::files::{writable_dir, write_file};
use anyhow::{Context, Result};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// `--out DIR` and `--json`.
#[derive(clap::Args, Debug, Clone)]
pub struct OutputArgs {
    /// Directory for the command's files (CSV data, SVG/PNG plots, summary JSON); created if absent.
    #[arg(long, value_name = "DIR", value_parser = writable_dir)]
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
        let text = if self.json { serde_json::to_string(summary)? + "\n" } else { table() };
        print_stdout(&text)
    }
}

/// Writes to stdout; a closed pipe (`ridelab … | head`) is not an error.
pub fn print_stdout(text: &str) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => Ok(r?),
    }
}
