//! A sweep's rows as a Parquet file: one column per CSV column, its unit in the field's metadata
//! (`unit`), the plan in the file's (`ridelab.plan`). Behind the `parquet` feature (on by default).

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

#[cfg(feature = "parquet")]
pub fn write(
    path: &Path,
    keys: &[String],
    rows: &[SweepRow],
    plan: &serde_json::Value,
) -> anyhow::Result<()> {
    use arrow_array::{ArrayRef, Float64Array, RecordBatch, StringArray, UInt64Array};
    use arrow_schema::{Field, Schema};
    use std::collections::HashMap;
    use std::sync::Arc;
    let f64s = |f: &dyn Fn(&SweepRow) -> f64| {
        Arc::new(Float64Array::from_iter_values(rows.iter().map(f))) as ArrayRef
    };
    let u64s = |f: &dyn Fn(&SweepRow) -> u64| {
        Arc::new(UInt64Array::from_iter_values(rows.iter().map(f))) as ArrayRef
    };
    let mut columns: Vec<(String, ArrayRef)> = Vec::new();
    for (i, k) in keys.iter().enumerate() {
        columns.push((k.clone(), f64s(&|r| r.set.values[i])));
    }
    let command = SweepRow::command_column(rows);
    columns.push((
        "controller".into(),
        Arc::new(StringArray::from_iter_values(rows.iter().map(|r| r.row.controller.to_string()))),
    ));
    columns.push((
        "road".into(),
        Arc::new(StringArray::from_iter_values(rows.iter().map(|r| r.row.road.as_str()))),
    ));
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
    let fields: Vec<Field> = columns
        .iter()
        .map(|(name, a)| {
            Field::new(name, a.data_type().clone(), false)
                .with_metadata(HashMap::from([("unit".to_string(), unit(name))]))
        })
        .collect();
    let schema = Arc::new(
        Schema::new(fields)
            .with_metadata(HashMap::from([("ridelab.plan".to_string(), serde_json::to_string(plan)?)])),
    );
    let batch = RecordBatch::try_new(schema.clone(), columns.into_iter().map(|(_, a)| a).collect())?;
    let tmp = crate::common::pending_file(path)?;
    let mut w = parquet::arrow::ArrowWriter::try_new(tmp.reopen()?, schema, None)?;
    w.write(&batch)?;
    w.close()?;
    crate::common::commit(tmp, path)
}

#[cfg(not(feature = "parquet"))]
pub fn write(_: &Path, _: &[String], _: &[SweepRow], _: &serde_json::Value) -> anyhow::Result<()> {
    anyhow::bail!(
        "--parquet: this ridelab was built without the `parquet` feature (cargo build --features parquet)"
    )
}

#[cfg(test)]
mod tests {
    use super::unit;

    #[test]
    fn units_of_keys_and_metrics() {
        assert_eq!(unit("damper.ce_ns_m"), "N·s/m");
        assert_eq!(unit("aw_m_s2"), "m/s²");
        assert_eq!(unit("coil_voltage_mean_v"), "V");
        assert_eq!(unit("field_mean_kv_mm"), "kV/mm");
        assert_eq!(unit("controller"), "");
    }
}
