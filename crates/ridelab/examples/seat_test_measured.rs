//! Makes `examples/data/seat_test_measured.csv`, the repository's example of a measured seat
//! test for `ridelab validate` and `ridelab fit`: a synthetic one, the model itself with known
//! parameters ([`ridelab::experiments::validation::EXAMPLE_TRUTH`]) on the EM3 input, with
//! sensor noise (see [`ridelab::experiments::validation::example_seat_test`]).
//!
//! ```sh
//! cargo run --release -p ridelab --example seat_test_measured -- examples/data/seat_test_measured.csv
//! ```

use ridelab::experiments::validation::{example_seat_test, EXAMPLE_TRUTH};
use std::fmt::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: seat_test_measured OUT.csv")?;
    let m = example_seat_test()?;
    let truth: Vec<String> = EXAMPLE_TRUTH.iter().map(|(k, v)| format!("{k}={v}")).collect();
    let mut out = String::new();
    writeln!(out, "# A synthetic seat test, not a measured one: ridelab's model of the paper's seat with")?;
    writeln!(out, "# {} (the true parameters), passive,", truth.join(", "))?;
    writeln!(
        out,
        "# on 40 s of the EM3 input (EN 13490, seed 2024), recorded at 500 Hz with white noise of"
    )?;
    writeln!(out, "# 0.05 m/s^2 on each acceleration (travel without noise). Made by")?;
    writeln!(out, "# cargo run --release -p ridelab --example seat_test_measured -- examples/data/seat_test_measured.csv")?;
    writeln!(out, "time_s,floor_accel_m_s2,cushion_accel_m_s2,travel_m")?;
    let travel = m.travel_m.as_deref().unwrap_or_default();
    for (k, x) in travel.iter().enumerate() {
        writeln!(
            out,
            "{:.3},{:.5},{:.5},{x:.7}",
            k as f64 * m.dt_s,
            m.floor_accel_m_s2[k],
            m.cushion_accel_m_s2[k]
        )?;
    }
    std::fs::write(&path, out)?;
    eprintln!("wrote {path}: {} samples", m.len());
    Ok(())
}
