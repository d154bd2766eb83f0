//! Tables of named columns as CSV and Parquet files: a sweep's rows (one Parquet column per CSV
//! column, the plan in the file's metadata, `ridelab.plan`) and an optimisation's evaluations;
//! each Parquet field's unit in its metadata (`unit`). Parquet is behind the `parquet` feature (on
//! by default).

use ridelab::sweep::SweepRow;
use std::path::Path;

/// The unit of a row column (`""` for names and counts).
#[cfg_attr(not(feature = "parquet"), allow(dead_code))]
fn unit(column: &str) -> String {
    if let Some(doc) = ridelab::scenario::key_doc(column) {
        return doc.split(';').next().unwrap_or("").trim().to_string();
    }
    let u = match column {
        "speed_m_s" => "m/s",
        "driver_mass_kg" => "kg",
        "aw_m_s2" | "rms_m_s2" => "m/s²",
        "vdv_m_s175" => "m/s^1.75",
        "travel_rms_m" => "m",
        c if c.ends_with("_rel_passive") => "1",
        c if c.ends_with("_kv_mm") => "kV/mm",
        c if c.ends_with("_v") => "V",
        _ => "",
    };
    u.to_string()
}

/// A column of a table.
pub enum Column {
    /// Real numbers (Parquet double).
    F64(Vec<f64>),
    /// Counts and seeds (uint64).
    U64(Vec<u64>),
    /// Flags (boolean).
    Bool(Vec<bool>),
    /// Names and messages (UTF-8).
    Text(Vec<String>),
}

impl Column {
    fn len(&self) -> usize {
        match self {
            Column::F64(v) => v.len(),
            Column::U64(v) => v.len(),
            Column::Bool(v) => v.len(),
            Column::Text(v) => v.len(),
        }
    }

    /// Row `i` as a CSV field: numbers as Rust prints them (shortest round trip), text quoted
    /// when it holds a comma, a quote, a space or a line break.
    fn csv_field(&self, i: usize, out: &mut String) {
        use std::fmt::Write;
        let _ = match self {
            Column::F64(v) => write!(out, "{}", v[i]),
            Column::U64(v) => write!(out, "{}", v[i]),
            Column::Bool(v) => write!(out, "{}", v[i]),
            Column::Text(v) if v[i].contains([',', '"', ' ', '\n', '\r']) => {
                write!(out, "\"{}\"", v[i].replace('"', "\"\""))
            }
            Column::Text(v) => write!(out, "{}", v[i]),
        };
    }
}

/// Named columns of equal length as CSV: a header of the names, one line per row.
pub fn csv(columns: &[(String, Column)]) -> String {
    let mut o = columns.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(",");
    o.push('\n');
    for i in 0..columns.first().map_or(0, |(_, c)| c.len()) {
        for (j, (_, c)) in columns.iter().enumerate() {
            if j > 0 {
                o.push(',');
            }
            c.csv_field(i, &mut o);
        }
        o.push('\n');
    }
    o
}

/// A sweep's rows as named columns: the keys, then the columns of its CSV.
fn sweep_columns(keys: &[String], rows: &[SweepRow]) -> Vec<(String, Column)> {
    let f64s = |f: &dyn Fn(&SweepRow) -> f64| Column::F64(rows.iter().map(f).collect());
    let u64s = |f: &dyn Fn(&SweepRow) -> u64| Column::U64(rows.iter().map(f).collect());
    let mut columns: Vec<(String, Column)> = Vec::new();
    for (i, k) in keys.iter().enumerate() {
        columns.push((k.clone(), f64s(&|r| r.set.values[i])));
    }
    let command = SweepRow::command_column(rows);
    columns.push((
        "controller".into(),
        Column::Text(rows.iter().map(|r| r.row.controller.to_string()).collect()),
    ));
    columns.push(("road".into(), Column::Text(rows.iter().map(|r| r.row.road.clone()).collect())));
    columns.push(("speed_m_s".into(), f64s(&|r| r.row.speed_m_s)));
    columns.push(("driver_mass_kg".into(), f64s(&|r| r.row.driver_mass_kg)));
    columns.push(("seed".into(), u64s(&|r| r.row.seed)));
    columns.push(("aw_m_s2".into(), f64s(&|r| r.row.aw_m_s2)));
    columns.push(("vdv_m_s175".into(), f64s(&|r| r.row.vdv_m_s175)));
    columns.push(("rms_m_s2".into(), f64s(&|r| r.row.rms_m_s2)));
    columns.push(("travel_rms_m".into(), f64s(&|r| r.row.travel_rms_m)));
    columns.push(("end_stop_hits".into(), u64s(&|r| r.row.end_stop_hits as u64)));
    columns.push((command, f64s(&|r| r.row.command_mean.value)));
    columns.push(("aw_rel_passive".into(), f64s(&|r| r.row.aw_rel_passive)));
    columns.push(("vdv_rel_passive".into(), f64s(&|r| r.row.vdv_rel_passive)));
    columns.push(("rms_rel_passive".into(), f64s(&|r| r.row.rms_rel_passive)));
    columns.push(("travel_rel_passive".into(), f64s(&|r| r.row.travel_rel_passive)));
    columns
}

/// `path` checked as `--parquet` checks it before a run: a file in a writable directory.
pub fn target(path: &str) -> anyhow::Result<std::path::PathBuf> {
    crate::common::writable_file(path).map_err(anyhow::Error::msg)
}

/// A sweep's rows as a Parquet file, the plan in the file's metadata (`ridelab.plan`).
pub fn write(
    path: &Path,
    keys: &[String],
    rows: &[SweepRow],
    plan: &serde_json::Value,
) -> anyhow::Result<()> {
    write_table(path, sweep_columns(keys, rows), ("ridelab.plan", serde_json::to_string(plan)?))
}

/// Named columns as one Parquet record batch, each field's unit in its metadata (`unit`) and
/// `meta` in the file's.
#[cfg(feature = "parquet")]
pub fn write_table(path: &Path, columns: Vec<(String, Column)>, meta: (&str, String)) -> anyhow::Result<()> {
    use arrow_array::{ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array};
    use arrow_schema::{Field, Schema};
    use std::collections::HashMap;
    use std::sync::Arc;
    let (names, arrays): (Vec<String>, Vec<ArrayRef>) = columns
        .into_iter()
        .map(|(name, c)| {
            let a: ArrayRef = match c {
                Column::F64(v) => Arc::new(Float64Array::from(v)),
                Column::U64(v) => Arc::new(UInt64Array::from(v)),
                Column::Bool(v) => Arc::new(BooleanArray::from(v)),
                Column::Text(v) => Arc::new(StringArray::from(v)),
            };
            (name, a)
        })
        .unzip();
    let fields: Vec<Field> = names
        .iter()
        .zip(&arrays)
        .map(|(name, a)| {
            Field::new(name, a.data_type().clone(), false)
                .with_metadata(HashMap::from([("unit".to_string(), unit(name))]))
        })
        .collect();
    let schema = Arc::new(Schema::new(fields).with_metadata(HashMap::from([(meta.0.to_string(), meta.1)])));
    let batch = RecordBatch::try_new(schema.clone(), arrays)?;
    let mut tmp = crate::common::pending_file(path)?;
    let not_written = |e: parquet::errors::ParquetError| {
        let e = match e {
            parquet::errors::ParquetError::External(inner) => inner.to_string(),
            e => e.to_string(),
        };
        anyhow::anyhow!("cannot write {}: {e}; the file was not written", path.display())
    };
    let mut w = parquet::arrow::ArrowWriter::try_new(&mut tmp, schema, None).map_err(not_written)?;
    w.write(&batch).map_err(not_written)?;
    w.close().map_err(not_written)?;
    crate::common::commit(tmp, path)
}

#[cfg(not(feature = "parquet"))]
pub fn write_table(_: &Path, _: Vec<(String, Column)>, _: (&str, String)) -> anyhow::Result<()> {
    anyhow::bail!(
        "--parquet: this ridelab was built without the `parquet` feature (cargo build --features parquet)"
    )
}

#[cfg(test)]
mod tests {
    use super::unit;

    #[test]
    fn csv_quotes_only_text_that_needs_it() {
        use super::{csv, Column};
        let t = vec![
            ("x_m".to_string(), Column::F64(vec![0.1, 2.0])),
            ("n".to_string(), Column::U64(vec![3, 4])),
            ("ok".to_string(), Column::Bool(vec![true, false])),
            ("why".to_string(), Column::Text(vec![String::new(), "a \"b\", c".into()])),
        ];
        assert_eq!(csv(&t), "x_m,n,ok,why\n0.1,3,true,\n2,4,false,\"a \"\"b\"\", c\"\n");
    }

    #[test]
    fn units_of_keys_and_metrics() {
        assert_eq!(unit("damper.ce_ns_m"), "N·s/m");
        assert_eq!(unit("aw_m_s2"), "m/s²");
        assert_eq!(unit("coil_voltage_mean_v"), "V");
        assert_eq!(unit("field_mean_kv_mm"), "kV/mm");
        assert_eq!(unit("controller"), "");
    }
}
