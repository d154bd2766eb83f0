//! A controller written by a user against the public trait (a clipped skyhook on the seat
//! frame), run on the paper's paved road and set against passive on the same road.
//!
//! `cargo run --release --example custom_controller` prints one JSON object.

use ridelab::control::{Controller, ControllerKind, Demand, Observation};
use ridelab::ride::{self, RideConfig};
use ridelab::System;

/// Skyhook on the frame's absolute velocity, u = c·q̇1; the semi-active stage clips it to what
/// the damper can do (Eq. 18) and turns it into a field (Eq. 19).
struct ClippedSkyhook {
    c_sky_ns_m: f64,
}

impl Controller for ClippedSkyhook {
    fn demand(&mut self, obs: &Observation) -> Demand {
        Demand::Force(self.c_sky_ns_m * obs.x[2])
    }
    fn name(&self) -> &str {
        "clipped-skyhook"
    }
}

fn main() -> ridelab::Result<()> {
    let system = System::default();
    let cfg = RideConfig { road: "paved".into(), duration_s: 60.0, ..Default::default() };
    // The road is planned once; both controllers ride it.
    let (spec, road) = ride::RideRoad::plan(&system, &cfg, None)?;
    let mine = ride::run(&system, &cfg, ClippedSkyhook { c_sky_ns_m: 2000.0 }, &spec, &road)?.summary;
    let passive =
        ride::run(&system, &cfg, system.controller(ControllerKind::Passive)?, &spec, &road)?.summary;
    let out = serde_json::json!({
        "controller": mine.controller,
        "road": mine.road.spec,
        "speed_m_s": mine.road.speed_m_s,
        "duration_s": mine.duration_s,
        "aw_m_s2": mine.cushion.aw_m_s2,
        "aw_rel_passive": mine.cushion.aw_m_s2 / passive.cushion.aw_m_s2,
        "passive_aw_m_s2": passive.cushion.aw_m_s2,
        "field_rms_kv_mm": mine.command.rms,
    });
    println!("{out}");
    Ok(())
}
