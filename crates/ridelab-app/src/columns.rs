//! Named columns of measured data: a CSV read by the command line ([`Table`]), Python's arrays.

use crate::error::{Error, Result};
use ridelab::table_file::Table;

/// Named columns of measured data, of one length.
pub trait Columns {
    /// The column `name`; the error names the data and the column.
    fn column(&self, name: &str) -> Result<&[f64]>;
    /// Whether there is a column `name`.
    fn has(&self, name: &str) -> bool;
    /// The sample rate, Hz, of the column `name` (time, s), which must increase uniformly.
    fn uniform_rate(&self, name: &str) -> Result<f64>;
    /// Where the data came from, for errors (`cushion.csv`).
    fn source(&self) -> &str;
    /// Where row `row` is in the source, for errors (a file's line).
    fn line_of(&self, row: usize) -> u64;
}

impl Columns for Table {
    fn column(&self, name: &str) -> Result<&[f64]> {
        Table::column(self, name).map_err(|e| Error::Input(e.to_string()))
    }

    fn has(&self, name: &str) -> bool {
        Table::has(self, name)
    }

    fn uniform_rate(&self, name: &str) -> Result<f64> {
        Table::uniform_rate(self, name).map_err(|e| Error::Input(e.to_string()))
    }

    fn source(&self) -> &str {
        &self.path
    }

    fn line_of(&self, row: usize) -> u64 {
        Table::line_of(self, row)
    }
}
