//! Reading measured data: CSV files of numbers with a header row, with errors that name the
//! file, the line and the problem.

use anyhow::{anyhow, bail, Result};
use std::path::Path;

/// A CSV file read into columns.
pub struct Table {
    pub path: String,
    pub headers: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// Reads `path`: a header row, then rows of finite numbers.
    pub fn read(path: &Path) -> Result<Self> {
        let name = path.display().to_string();
        let mut rdr = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(path)
            .map_err(|e| anyhow!("cannot read {name}: {e}"))?;
        let headers: Vec<String> = rdr
            .headers()
            .map_err(|e| anyhow!("{name}: cannot read the header row: {e}"))?
            .iter()
            .map(String::from)
            .collect();
        if headers.iter().all(|h| h.is_empty()) {
            bail!("{name}: the file is empty (a header row is needed)");
        }
        let mut columns = vec![Vec::new(); headers.len()];
        for rec in rdr.records() {
            let rec = rec.map_err(|e| match e.position() {
                Some(p) => anyhow!("{name}:{}: {e}", p.line()),
                None => anyhow!("{name}: {e}"),
            })?;
            let line = rec.position().map(|p| p.line()).unwrap_or(0);
            for (i, cell) in rec.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| {
                    anyhow!("{name}:{line}: column '{}': \"{cell}\" is not a number", headers[i])
                })?;
                if !v.is_finite() {
                    bail!("{name}:{line}: column '{}': {cell} is not a finite number", headers[i]);
                }
                columns[i].push(v);
            }
        }
        Ok(Self { path: name, headers, columns })
    }

    /// Whether a column exists.
    pub fn has(&self, name: &str) -> bool {
        self.headers.iter().any(|h| h == name)
    }

    /// A column by name, or an error listing the columns there are.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        self.headers.iter().position(|h| h == name).map(|i| self.columns[i].as_slice()).ok_or_else(|| {
            anyhow!("{}: no column '{name}' (columns: {})", self.path, self.headers.join(", "))
        })
    }

    /// The data line of row `i` (line 1 is the header).
    pub fn line_of(&self, row: usize) -> usize {
        row + 2
    }

    /// The sample rate of a `time_s` column that increases uniformly (every step within 1 % of the first).
    pub fn uniform_rate(&self, time_col: &str) -> Result<f64> {
        let t = self.column(time_col)?;
        if t.len() < 2 {
            bail!("{}: too few rows ({}) for a time series", self.path, t.len());
        }
        for i in 1..t.len() {
            if t[i] <= t[i - 1] {
                bail!(
                    "{}:{}: {time_col} does not increase ({} after {})",
                    self.path,
                    self.line_of(i),
                    t[i],
                    t[i - 1]
                );
            }
        }
        let first = t[1] - t[0];
        for i in 2..t.len() {
            let step = t[i] - t[i - 1];
            if (step - first).abs() > 0.01 * first {
                bail!(
                    "{}:{}: {time_col} is not uniformly sampled (step {step} s after steps of {first} s)",
                    self.path,
                    self.line_of(i)
                );
            }
        }
        Ok((t.len() - 1) as f64 / (t[t.len() - 1] - t[0]))
    }
}
