//! Occupant models on the seat: a custom chain from TOML that is the Fairley–Griffin model rides
//! exactly as the named model, every occupant rides with every damper, and bad chains name their
//! key.

use ridelab::control::ControllerKind;
use ridelab::occupant::OccupantModel;
use ridelab::ride::{self, RideConfig};
use ridelab::scenario::Scenario;

fn ride_of(s: &Scenario, kind: ControllerKind) -> ride::RideSummary {
    let cfg = RideConfig { road: "paved".into(), duration_s: 20.0, ..Default::default() };
    let system = s.system().unwrap();
    let (spec, road) = ride::RideRoad::plan(&system, &cfg, None).unwrap();
    ride::run(&system, &cfg, system.controller(kind).unwrap(), &spec, &road).unwrap().summary
}

#[test]
fn a_custom_chain_equal_to_fairley_griffin_rides_as_it() {
    let w = 2.0 * std::f64::consts::PI * 5.0;
    let (k, c) = (50.0 * w * w, 2.0 * 0.475 * 50.0 * w);
    let text = format!(
        "[seat]\noccupant = \"custom\"\n[seat.custom_occupant]\nmasses_kg = [0.0, 50.0]\nlinks = [{{ from = 0, to = 1, k_n_m = {k}, c_ns_m = {c} }}]\n"
    );
    let custom = Scenario::from_toml_str(&text, "custom.toml").unwrap();
    let mut fg = Scenario::default();
    fg.seat.occupant = OccupantModel::FairleyGriffin;
    for kind in [ControllerKind::Passive, ControllerKind::Smc] {
        let (a, b) = (ride_of(&custom, kind), ride_of(&fg, kind));
        assert!(
            (a.cushion.aw_m_s2 / b.cushion.aw_m_s2 - 1.0).abs() < 1e-9,
            "{kind}: {} vs {}",
            a.cushion.aw_m_s2,
            b.cushion.aw_m_s2
        );
    }
}

#[test]
fn every_occupant_rides_with_every_damper() {
    for damper in [ridelab::damper::DamperModel::Er, ridelab::damper::DamperModel::MrSpencer] {
        for occupant in [
            OccupantModel::Rigid,
            OccupantModel::FairleyGriffin,
            OccupantModel::WanSchimmels,
            OccupantModel::BoileauRakheja,
        ] {
            let mut s = Scenario::default();
            (s.damper.model, s.seat.occupant) = (damper, occupant);
            let r = ride_of(&s, ControllerKind::Skyhook);
            assert!(
                r.cushion.aw_m_s2.is_finite() && r.cushion.aw_m_s2 > 0.1,
                "{damper} {occupant}: {}",
                r.cushion.aw_m_s2
            );
            assert_eq!(
                r.head.is_some(),
                matches!(occupant, OccupantModel::WanSchimmels | OccupantModel::BoileauRakheja)
            );
            assert!(
                (r.driver_mass_kg - 50.0).abs() < 1e-9,
                "scaled to the driver mass: {}",
                r.driver_mass_kg
            );
        }
    }
}

#[test]
fn bad_custom_occupants_name_their_key() {
    let cases = [
        ("masses_kg = [0.0, 50.0, 10.0]\nlinks = [{ from = 0, to = 1, k_n_m = 1e4, c_ns_m = 100.0 }]", "seat.custom_occupant.links must be a path"),
        ("masses_kg = [0.0, 50.0]\nlinks = [{ from = 0, to = 3, k_n_m = 1e4, c_ns_m = 100.0 }]", "seat.custom_occupant.links[0] must be two different masses"),
        ("masses_kg = [0.0, 50.0]\nlinks = [{ from = 0, to = 1, k_n_m = -1.0, c_ns_m = 100.0 }]", "seat.custom_occupant.links[0].k_n_m must be >= 0"),
        ("masses_kg = [0.0, 1, 1, 1, 1, 1, 1, 1, 1, 1]\nlinks = [{ from = 0, to = 1, k_n_m = 1e4, c_ns_m = 1.0 }]", "seat.custom_occupant.masses_kg must be 2 to 9 masses"),
    ];
    for (body, want) in cases {
        let text = format!("[seat]\noccupant = \"custom\"\n[seat.custom_occupant]\n{body}\n");
        let e = Scenario::from_toml_str(&text, "c.toml")
            .and_then(|s| s.system().map(|_| ()))
            .unwrap_err()
            .to_string();
        assert!(e.contains(want), "{e}");
    }
}
