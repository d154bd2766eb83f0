//! Reading data files: CSV files of numbers with a header row, with errors that name the
//! file, the line (counting comment lines, as an editor does) and the problem, quoting at most a
//! short excerpt of what was found. The command line's measured signals and the scenario's damper
//! tables are read here.

use crate::error::{excerpt, Error, Result};
use std::io::Read;
use std::path::Path;

/// An [`Error::Data`] of a format string.
macro_rules! data {
    ($($arg:tt)*) => { Error::Data(format!($($arg)*)) };
}

/// The largest CSV read, bytes (1 GiB: 8 h at 1 kHz in a few columns).
pub const MAX_TABLE_BYTES: u64 = 1 << 30;

/// The most columns of a CSV (a measurement has a handful; a damper table a few dozen).
pub const MAX_COLUMNS: usize = 1024;

/// The longest line of a CSV, bytes: far beyond [`MAX_COLUMNS`] numbers, and what bounds the
/// memory a line can take before its fields are counted (one line of 3·10⁷ columns is refused
/// at its first MiB, not parsed into gigabytes).
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// The most cells (numbers) of a CSV: 2²⁷, 1 GiB of `f64`, 8 h at 1 kHz in 4 columns.
pub const MAX_CELLS: usize = 1 << 27;

/// A CSV file read into columns.
pub struct Table {
    /// The file, as errors name it.
    pub path: String,
    /// The header row's names.
    pub headers: Vec<String>,
    /// The columns, in the header's order.
    pub columns: Vec<Vec<f64>>,
    /// The file's line number of each data row.
    lines: Vec<u64>,
}

impl Table {
    /// Reads `path`: a header row, then rows of finite numbers.
    pub fn read(path: &Path) -> Result<Self> {
        Self::from_reader(&path.display().to_string(), open_capped(path, MAX_TABLE_BYTES, "data file")?)
    }

    /// Reads a table from `input`, named `name` in errors.
    pub fn from_reader(name: &str, input: impl std::io::Read) -> Result<Self> {
        let name = name.to_string();
        // Comments are skipped here rather than by the reader, so that every line counts in the
        // line numbers of errors, as an editor shows them.
        let mut rdr = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .has_headers(false)
            .flexible(true)
            .from_reader(LineCapped { inner: input, line_bytes: 0 });
        let mut cells = 0usize;
        let mut headers: Option<Vec<String>> = None;
        let mut columns: Vec<Vec<f64>> = Vec::new();
        let mut lines = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| match e.position() {
                Some(p) => data!("{name}:{}: {e}", p.line()),
                None => data!("{name}: {e}"),
            })?;
            let line = rec.position().map(|p| p.line()).unwrap_or(0);
            if rec.get(0).is_some_and(|c| c.starts_with('#')) || rec.iter().all(str::is_empty) {
                continue;
            }
            if rec.len() > MAX_COLUMNS {
                return Err(data!(
                    "{name}:{line}: {} columns, more than the {MAX_COLUMNS} accepted",
                    rec.len()
                ));
            }
            let Some(hdr) = &headers else {
                columns = vec![Vec::new(); rec.len()];
                headers = Some(rec.iter().map(String::from).collect());
                continue;
            };
            if rec.len() != hdr.len() {
                return Err(data!("{name}:{line}: {} fields where the header has {}", rec.len(), hdr.len()));
            }
            cells += rec.len();
            if cells > MAX_CELLS {
                return Err(data!("{name}:{line}: more than the {MAX_CELLS} numbers accepted in one file"));
            }
            for (i, cell) in rec.iter().enumerate() {
                let col = excerpt(&hdr[i]);
                let v: f64 = cell
                    .parse()
                    .map_err(|_| data!("{name}:{line}: column {col}: {} is not a number", excerpt(cell)))?;
                if !v.is_finite() {
                    return Err(data!(
                        "{name}:{line}: column {col}: {} is not a finite number",
                        excerpt(cell)
                    ));
                }
                columns[i].push(v);
            }
            lines.push(line);
        }
        let headers = headers.unwrap_or_default();
        if headers.iter().all(|h| h.is_empty()) {
            return Err(data!("{name}: the file is empty (a header row is needed)"));
        }
        Ok(Self { path: name, headers, columns, lines })
    }

    /// Whether a column exists.
    pub fn has(&self, name: &str) -> bool {
        self.headers.iter().any(|h| h == name)
    }

    /// A column by name, or an error listing the columns there are.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        self.headers.iter().position(|h| h == name).map(|i| self.columns[i].as_slice()).ok_or_else(|| {
            let there: Vec<String> = self.headers.iter().take(12).map(|h| excerpt(h)).collect();
            let more = if self.headers.len() > 12 { ", …" } else { "" };
            data!("{}: no column '{name}' (columns: {}{more})", self.path, there.join(", "))
        })
    }

    /// The file's line number of data row `row`.
    pub fn line_of(&self, row: usize) -> u64 {
        self.lines.get(row).copied().unwrap_or(0)
    }

    /// The sample rate of a `time_s` column that increases uniformly (every step within 1 % of the first).
    pub fn uniform_rate(&self, time_col: &str) -> Result<f64> {
        uniform_rate(&self.path, time_col, self.column(time_col)?, &|i| self.line_of(i))
    }
}

/// The sample rate, Hz, of the times `t` (s) of the column `time_col` of `source`: increasing,
/// every step within 1 % of the first; an error names `source` and the line (`line_of` of the
/// row) where they are not.
pub fn uniform_rate(source: &str, time_col: &str, t: &[f64], line_of: &dyn Fn(usize) -> u64) -> Result<f64> {
    if t.len() < 2 {
        return Err(data!("{source}: too few rows ({}) for a time series", t.len()));
    }
    for i in 1..t.len() {
        if t[i] <= t[i - 1] {
            return Err(data!(
                "{source}:{}: {time_col} does not increase ({} after {})",
                line_of(i),
                t[i],
                t[i - 1]
            ));
        }
    }
    let first = t[1] - t[0];
    for i in 2..t.len() {
        let step = t[i] - t[i - 1];
        if (step - first).abs() > 0.01 * first {
            return Err(data!(
                "{source}:{}: {time_col} is not uniformly sampled (step {step} s after steps of {first} s)",
                line_of(i)
            ));
        }
    }
    Ok((t.len() - 1) as f64 / (t[t.len() - 1] - t[0]))
}

/// An input file that reads at most `cap` bytes: reading past it is an error naming the file and
/// the cap (a runaway input such as /dev/zero, or a file far beyond any scenario or measurement,
/// stops there instead of filling memory).
pub fn open_capped(path: &Path, cap: u64, what: &str) -> Result<impl Read> {
    let f = std::fs::File::open(path).map_err(|e| data!("cannot read {what} {}: {e}", path.display()))?;
    Ok(Capped { inner: f.take(cap + 1), read: 0, cap, name: format!("{what} {}", path.display()) })
}

/// A reader that fails on a line longer than [`MAX_LINE_BYTES`].
struct LineCapped<R> {
    inner: R,
    /// Bytes since the last newline.
    line_bytes: usize,
}

impl<R: Read> Read for LineCapped<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        let got = &buf[..n];
        // The line that goes on from the last read, and the one this read leaves open (a line
        // wholly inside one read is shorter than the read, and reads are far below the cap).
        let first = got.iter().position(|&b| b == b'\n').unwrap_or(n);
        let longest = self.line_bytes + first;
        self.line_bytes = match got.iter().rposition(|&b| b == b'\n') {
            Some(last) => n - 1 - last,
            None => longest,
        };
        if longest.max(self.line_bytes) > MAX_LINE_BYTES {
            return Err(std::io::Error::other(format!(
                "a line longer than the {MAX_LINE_BYTES} bytes accepted"
            )));
        }
        Ok(n)
    }
}

struct Capped<R> {
    inner: std::io::Take<R>,
    read: u64,
    cap: u64,
    name: String,
}

impl<R: Read> Read for Capped<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.read += n as u64;
        if self.read > self.cap {
            return Err(std::io::Error::other(format!(
                "{} is larger than the {} bytes accepted",
                self.name, self.cap
            )));
        }
        Ok(n)
    }
}
