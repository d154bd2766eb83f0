//! One of N equal parts of a sweep, for job arrays: shard I takes the I-th contiguous run of the
//! grid's cells, so that shards joined in order are the whole sweep, row for row.

use crate::error::{Error, Result};
use serde::Serialize;
use std::ops::Range;

/// Shard `index` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Shard {
    /// 1..=count.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Default for Shard {
    fn default() -> Self {
        Self { index: 1, count: 1 }
    }
}

impl Shard {
    /// Parses `I/N` (1 <= I <= N; `$SLURM_ARRAY_TASK_ID/N` with `--array=1-N`).
    pub fn parse(s: &str) -> Result<Self> {
        let bad = || Error::invalid("--shard", "I/N with 1 <= I <= N", format!("\"{s}\""));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }

    /// Whether this is the whole sweep.
    pub fn is_whole(&self) -> bool {
        self.count == 1
    }

    /// The cells of this shard out of `total`: the shards' ranges are contiguous, in order, and
    /// differ in length by at most one.
    pub fn range(&self, total: usize) -> Range<usize> {
        let at = |i: usize| (total as u128 * i as u128 / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }

    /// Checks that there are at least as many cells as shards (no shard is empty).
    pub fn check(&self, cells: usize) -> Result<()> {
        if self.count > cells {
            return Err(Error::invalid(
                "--shard",
                format!("at most {cells} shards (the grid's cells)"),
                self.count,
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_cover_the_cells_once_in_order() {
        for total in [1usize, 2, 7, 10, 101] {
            for count in 1..=total.min(9) {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.range(total);
                    assert_eq!(r.start, next);
                    assert!(!r.is_empty());
                    assert!(r.len() <= total / count + 1);
                    next = r.end;
                }
                assert_eq!(next, total);
            }
        }
    }

    #[test]
    fn bad_shards_are_errors_naming_the_flag() {
        assert_eq!(Shard::parse("3/4").unwrap(), Shard { index: 3, count: 4 });
        for bad in ["0/4", "5/4", "x", "1/", "/2", "-1/2"] {
            assert!(Shard::parse(bad).unwrap_err().to_string().starts_with("--shard must be I/N"), "{bad}");
        }
        assert!(Shard { index: 1, count: 5 }.check(4).unwrap_err().to_string().contains("at most 4 shards"));
    }
}
