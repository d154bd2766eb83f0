//! The files of a sweep or a compare grid, written the same way by the run itself and by
//! `ridelab merge` from its shards: `{command}.csv` (one row per ride), `{command}_summary.csv`
//! (one row per group), the a_w plot, `summary.json`, optionally Parquet; a shard adds
//! `{command}.shard.json`, what `merge` needs to join it.

use crate::common::{write_file, OutputArgs};
use crate::plot::{BarChart, Figure, Series};
use anyhow::{anyhow, bail, Context, Result};
use ridelab::control::ControllerKind;
use ridelab::grid::by_command::ByCommand;
use ridelab::grid::compare::CompareRow;
use ridelab::sweep::{self, SetValues, SweepRow, SweepSummary};
use ridelab_app::commands::merge::{FileDigest, GridCommand, Merge, ShardManifest, ShardPart};
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The columns of a row after the swept keys; `command_mean` is named after the damper's command.
const ROW_COLUMNS: [&str; 15] = [
    "controller",
    "road",
    "speed_m_s",
    "driver_mass_kg",
    "seed",
    "aw_m_s2",
    "vdv_m_s175",
    "rms_m_s2",
    "travel_rms_m",
    "end_stop_hits",
    "command_mean",
    "aw_rel_passive",
    "vdv_rel_passive",
    "rms_rel_passive",
    "travel_rel_passive",
];

/// A finished grid: its rows and what produced them.
pub struct GridResult {
    /// The command.
    pub command: GridCommand,
    /// The swept keys (none for `compare`).
    pub keys: Arc<[String]>,
    /// The rows, in plan order.
    pub rows: Vec<SweepRow>,
    /// The plan, for a shard's manifest and the Parquet metadata.
    pub plan: serde_json::Value,
}

impl GridResult {
    /// Writes the files into `--out` and `parquet`, then prints `{rows, summary}` or the table.
    pub fn finish(
        &self,
        output: &OutputArgs,
        parquet: Option<&Path>,
        manifest: Option<&ShardManifest>,
    ) -> Result<()> {
        let summary = self.files(output.dir()?, parquet, manifest)?;
        // A struct, not `json!`: a map would sort the rows' keys; the columns keep the CSV's order.
        #[derive(Serialize)]
        struct Out<'a> {
            rows: &'a [SweepRow],
            summary: &'a [SweepSummary],
        }
        let out = Out { rows: &self.rows, summary: &summary };
        output.finish(&out, || match self.command {
            GridCommand::Compare => rows_table(&self.rows) + &summary_table(&summary),
            GridCommand::Sweep => summary_table(&summary),
        })
    }

    /// Writes the files into `dir` (the rows, the summary, the plot, a shard's manifest) and
    /// `parquet`; returns the summary's rows.
    pub fn files(
        &self,
        dir: Option<&Path>,
        parquet: Option<&Path>,
        manifest: Option<&ShardManifest>,
    ) -> Result<Vec<SweepSummary>> {
        let summary = sweep::summarize(&self.rows, self.command.grouping());
        if let Some(path) = parquet {
            crate::table_out::write(path, &self.keys, &self.rows, &self.plan)?;
        }
        if let Some(dir) = dir {
            let files = self.write(dir, &summary)?;
            if let Some(m) = manifest {
                let m = ShardManifest { files, ..m.clone() };
                let name = format!("{}.shard.json", self.command.name());
                write_file(&dir.join(name), serde_json::to_string_pretty(&m)?.as_bytes())?;
            }
        }
        Ok(summary)
    }

    /// Writes the CSVs and the plot into `dir`; returns the CSVs' digests (a shard's manifest).
    fn write(&self, dir: &Path, summary: &[SweepSummary]) -> Result<Vec<FileDigest>> {
        let name = self.command.name();
        let mut files = Vec::new();
        for (file, text) in [
            (format!("{name}.csv"), rows_csv(&self.keys, &self.rows)),
            (format!("{name}_summary.csv"), summary_csv(&self.keys, summary)),
        ] {
            write_file(&dir.join(&file), text.as_bytes())?;
            files.push(digest(file, text.as_bytes()));
        }
        match self.keys.first() {
            Some(key) => self.line_plot(dir, key, summary)?,
            None => self.bar_plot(dir)?,
        }
        Ok(files)
    }

    /// Mean a_w against the first swept key, a line per controller and road.
    fn line_plot(&self, dir: &Path, key: &str, summary: &[SweepSummary]) -> Result<()> {
        let mut fig = Figure::new("Cushion a_w (Wk), mean over the other axes", key, "a_w (m/s²)");
        for (ctl, road) in unique(summary.iter().map(|s| (s.controller, s.road.clone()))) {
            let mut xs: Vec<f64> = Vec::new();
            let mut sums: Vec<(f64, usize)> = Vec::new();
            for s in summary.iter().filter(|s| s.controller == ctl && s.road == road) {
                let x = s.set.values[0];
                match xs.iter().position(|&v| v == x) {
                    Some(i) => sums[i] = (sums[i].0 + s.aw_m_s2.mean, sums[i].1 + 1),
                    None => {
                        xs.push(x);
                        sums.push((s.aw_m_s2.mean, 1));
                    }
                }
            }
            let mut pts: Vec<(f64, f64)> =
                xs.iter().zip(&sums).map(|(&x, &(s, n))| (x, s / n as f64)).collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            fig = fig.with(Series::line(format!("{ctl} {road}"), pts));
        }
        fig.save(dir, &format!("{}_aw", self.command.name()))
    }

    /// Mean a_w per road and controller.
    fn bar_plot(&self, dir: &Path) -> Result<()> {
        let roads = unique(self.rows.iter().map(|r| r.row.road.clone()));
        let ctls = unique(self.rows.iter().map(|r| r.row.controller));
        let series = ctls
            .iter()
            .map(|c| {
                let means = roads
                    .iter()
                    .map(|road| {
                        let v: Vec<f64> = self
                            .rows
                            .iter()
                            .filter(|r| &r.row.road == road && r.row.controller == *c)
                            .map(|r| r.row.aw_m_s2)
                            .collect();
                        v.iter().sum::<f64>() / v.len().max(1) as f64
                    })
                    .collect();
                (c.to_string(), means)
            })
            .collect();
        BarChart {
            title: "Cushion a_w (Wk) by road and controller, mean over the grid".into(),
            y_label: "a_w (m/s²)".into(),
            categories: roads,
            series,
        }
        .save(dir, &format!("{}_aw", self.command.name()))
    }
}

fn unique<T: PartialEq>(it: impl Iterator<Item = T>) -> Vec<T> {
    let mut out: Vec<T> = Vec::new();
    for x in it {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

/// The rows as CSV: the swept keys, then `ROW_COLUMNS`; numbers as Rust prints them (the
/// shortest text that reads back to the same value).
pub fn rows_csv(keys: &[String], rows: &[SweepRow]) -> String {
    let command = SweepRow::command_column(rows);
    let names: Vec<&str> = keys.iter().map(String::as_str).chain(ROW_COLUMNS).collect();
    let mut text = names.join(",").replace("command_mean", &command);
    text.push('\n');
    for SweepRow { set, row: r } in rows {
        for v in &set.values {
            let _ = write!(text, "{v},");
        }
        let _ = writeln!(
            text,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.controller,
            r.road,
            r.speed_m_s,
            r.driver_mass_kg,
            r.seed,
            r.aw_m_s2,
            r.vdv_m_s175,
            r.rms_m_s2,
            r.travel_rms_m,
            r.end_stop_hits,
            r.command_mean.value,
            r.aw_rel_passive,
            r.vdv_rel_passive,
            r.rms_rel_passive,
            r.travel_rel_passive
        );
    }
    text
}

/// Reads back what [`rows_csv`] wrote (a shard's rows for `merge`), `source` naming the file.
pub fn parse_rows_csv(text: &str, source: &str) -> Result<(Arc<[String]>, Vec<SweepRow>)> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or_else(|| anyhow!("{source}: empty"))?.split(',').collect();
    let k = header
        .iter()
        .position(|&c| c == "controller")
        .ok_or_else(|| anyhow!("{source}: no controller column"))?;
    let keys: Arc<[String]> = header[..k].iter().map(|s| s.to_string()).collect();
    let command = header.get(k + 10).copied().unwrap_or("");
    let signal = ridelab::signals::ALL
        .iter()
        .find(|s| ByCommand::new(s, "mean", 0.0).key() == command)
        .ok_or_else(|| anyhow!("{source}: unknown command column \"{command}\""))?;
    let expected: Vec<String> = ROW_COLUMNS
        .iter()
        .map(|c| if *c == "command_mean" { command.to_string() } else { c.to_string() })
        .collect();
    if header[k..] != expected.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        bail!("{source}: not the columns of a ridelab sweep or compare ({})", header.join(","));
    }
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        let at = || format!("{source}:{}", i + 2);
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != header.len() {
            bail!("{}: {} cells, the header has {}", at(), cells.len(), header.len());
        }
        let f = |j: usize| {
            cells[j].parse::<f64>().with_context(|| format!("{}: {} \"{}\"", at(), header[j], cells[j]))
        };
        let n = |j: usize| {
            cells[j].parse::<u64>().with_context(|| format!("{}: {} \"{}\"", at(), header[j], cells[j]))
        };
        let c = |j: usize| f(k + j);
        rows.push(SweepRow {
            set: SetValues { keys: keys.clone(), values: (0..k).map(f).collect::<Result<_>>()? },
            row: CompareRow {
                controller: cells[k].parse::<ControllerKind>().with_context(at)?,
                road: cells[k + 1].to_string(),
                speed_m_s: c(2)?,
                driver_mass_kg: c(3)?,
                seed: n(k + 4)?,
                aw_m_s2: c(5)?,
                vdv_m_s175: c(6)?,
                rms_m_s2: c(7)?,
                travel_rms_m: c(8)?,
                end_stop_hits: n(k + 9)? as usize,
                command_mean: ByCommand::new(signal, "mean", c(10)?),
                aw_rel_passive: c(11)?,
                vdv_rel_passive: c(12)?,
                rms_rel_passive: c(13)?,
                travel_rel_passive: c(14)?,
            },
        });
    }
    Ok((keys, rows))
}

/// One row per group: the group's identity, rides, then mean, sd, min, max of each metric.
fn summary_csv(keys: &[String], summary: &[SweepSummary]) -> String {
    let by_mass = summary.first().is_some_and(|s| s.driver_mass_kg.is_some());
    let mut names: Vec<String> = keys.to_vec();
    names.extend(["controller", "road", "speed_m_s"].map(String::from));
    if by_mass {
        names.push("driver_mass_kg".into());
    }
    names.push("rides".into());
    for m in ["aw_m_s2", "aw_rel_passive", "vdv_m_s175", "travel_rms_m"] {
        names.extend(["mean", "sd", "min", "max"].map(|s| format!("{m}_{s}")));
    }
    names.push("end_stop_hits".into());
    let mut text = names.join(",") + "\n";
    for s in summary {
        for v in &s.set.values {
            let _ = write!(text, "{v},");
        }
        let _ = write!(text, "{},{},{},", s.controller, s.road, s.speed_m_s);
        if let Some(m) = s.driver_mass_kg {
            let _ = write!(text, "{m},");
        }
        let _ = write!(text, "{},", s.rides);
        for sp in [s.aw_m_s2, s.aw_rel_passive, s.vdv_m_s175, s.travel_rms_m] {
            let _ = write!(text, "{},{},{},{},", sp.mean, sp.sd, sp.min, sp.max);
        }
        let _ = writeln!(text, "{}", s.end_stop_hits);
    }
    text
}

/// The rows sorted by road, then a_w, as a table.
fn rows_table(rows: &[SweepRow]) -> String {
    let mut sorted: Vec<&CompareRow> = rows.iter().map(|r| &r.row).collect();
    sorted.sort_by(|a, b| a.road.cmp(&b.road).then(a.aw_m_s2.total_cmp(&b.aw_m_s2)));
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{:>14} {:>12} {:>7} {:>7} {:>5} {:>9} {:>8} {:>9} {:>8} {:>10} {:>5} {:>7}",
        "controller",
        "road",
        "V m/s",
        "m2 kg",
        "seed",
        "a_w",
        "a_w/pas",
        "VDV",
        "VDV/pas",
        "travel m",
        "hits",
        "command"
    );
    for r in sorted {
        let _ = writeln!(
            o,
            "{:>14} {:>12} {:>7.1} {:>7.1} {:>5} {:>9.4} {:>8.3} {:>9.4} {:>8.3} {:>10.5} {:>5} {:>7.3}",
            r.controller.to_string(),
            r.road,
            r.speed_m_s,
            r.driver_mass_kg,
            r.seed,
            r.aw_m_s2,
            r.aw_rel_passive,
            r.vdv_m_s175,
            r.vdv_rel_passive,
            r.travel_rms_m,
            r.end_stop_hits,
            r.command_mean.value
        );
    }
    let command = SweepRow::command_column(rows);
    let _ =
        writeln!(o, "units: a_w and r.m.s. m/s², VDV m/s^1.75; command: {command}; sorted by road, then a_w");
    o
}

fn summary_table(summary: &[SweepSummary]) -> String {
    let over = if summary.first().is_some_and(|s| s.driver_mass_kg.is_some()) {
        "seeds"
    } else {
        "seeds and driver masses"
    };
    let mut o = format!("\nover {over} (mean ± sd, min–max):\n");
    for s in summary {
        let set: Vec<String> =
            s.set.keys.iter().zip(&s.set.values).map(|(k, v)| format!("{k}={v}")).collect();
        let mass = s.driver_mass_kg.map_or(String::new(), |m| format!(" {m:>5.1} kg"));
        let _ = writeln!(
            o,
            "{}{:>14} {:>12} {:>6.1} m/s{mass}  a_w {:.4} ± {:.4} ({:.4}–{:.4}) m/s²  a_w/passive {:.3} ± {:.3} ({:.3}–{:.3})  {} rides",
            if set.is_empty() { String::new() } else { set.join(" ") + " " },
            s.controller.to_string(),
            s.road,
            s.speed_m_s,
            s.aw_m_s2.mean,
            s.aw_m_s2.sd,
            s.aw_m_s2.min,
            s.aw_m_s2.max,
            s.aw_rel_passive.mean,
            s.aw_rel_passive.sd,
            s.aw_rel_passive.min,
            s.aw_rel_passive.max,
            s.rides
        );
    }
    o
}

/// A CSV file's digest: SHA-256 of its bytes and its rows after the header.
fn digest(name: String, bytes: &[u8]) -> FileDigest {
    use sha2::Digest;
    let sha256 = sha2::Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect();
    let rows = bytes.split(|&b| b == b'\n').filter(|l| !l.is_empty()).count().saturating_sub(1);
    FileDigest { name, sha256, rows }
}

/// The shard directories' manifests and rows, checked to be the shards of one plan, each once,
/// their files those the shards wrote.
pub fn read_shards(dirs: &[PathBuf]) -> Result<GridResult> {
    let mut parts: Vec<ShardPart> = Vec::new();
    for dir in dirs {
        let found: Vec<PathBuf> = [GridCommand::Compare, GridCommand::Sweep]
            .iter()
            .map(|c| dir.join(format!("{}.shard.json", c.name())))
            .filter(|p| p.is_file())
            .collect();
        let [path] = &found[..] else {
            bail!(
                "{}: no sweep.shard.json or compare.shard.json (a directory of `--shard I/N --out DIR`)",
                dir.display()
            );
        };
        let m: ShardManifest = serde_json::from_str(&read_limited(path)?)
            .with_context(|| format!("{}: not a shard manifest", path.display()))?;
        let data = format!("{}.csv", m.command.name());
        let mut files = Vec::new();
        let mut csv_text = None;
        for f in &m.files {
            if f.name.contains(['/', '\\']) || f.name.starts_with('.') {
                bail!(
                    "{}: a file name that is not a plain name in its directory: \"{}\"",
                    path.display(),
                    f.name
                );
            }
            let file = dir.join(&f.name);
            if !file.is_file() {
                continue; // named as missing by the merge
            }
            let text = read_limited(&file)?;
            files.push(digest(f.name.clone(), text.as_bytes()));
            if f.name == data {
                csv_text = Some(text);
            }
        }
        let csv = dir.join(&data);
        let text = match csv_text {
            Some(t) => t,
            None => read_limited(&csv)?,
        };
        let (keys, rows) = parse_rows_csv(&text, &csv.display().to_string())?;
        parts.push(ShardPart { manifest: m, keys, rows, files });
    }
    let m = Merge { parts }.run()?;
    Ok(GridResult { command: m.command, keys: m.keys, rows: m.rows, plan: m.plan })
}

/// A file of a shard, read up to 2 GiB (a million rows are ≈ 200 MB).
fn read_limited(path: &Path) -> Result<String> {
    use std::io::Read;
    let mut text = String::new();
    ridelab::table_file::open_capped(path, 2 << 30, "shard file")?.read_to_string(&mut text)?;
    Ok(text)
}
