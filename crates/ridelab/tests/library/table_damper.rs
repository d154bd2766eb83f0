//! The damper from a dyno table against references outside its code: a linear table is the
//! linear damper, the interpolant keeps the table's shape (through every point, monotone, C¹,
//! straight beyond it), a semi-active table can never push, the inverse is exact, the step-size
//! check sees its steepest slope, and its file is found beside the scenario.

use super::damper_models::table_set;
use ridelab::control::ControllerKind;
use ridelab::damper::{Damper, DamperModel, DamperTable, Stroke, TableConfig, TablePoint};
use ridelab::scenario::Scenario;

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The cushion acceleration of the scenario's seat (passive) on a 1.8 Hz, 15 mm floor sine, 3 s.
fn cushion(s: &Scenario) -> Vec<f64> {
    let mut block = s.system().unwrap().seat_block(ControllerKind::Passive).unwrap();
    let w = 2.0 * std::f64::consts::PI * 1.8;
    (0..3000)
        .map(|k| {
            let t = k as f64 * 1e-3;
            block.set("floor_m", 0.015 * (w * t).sin()).unwrap();
            block.set("floor_velocity_m_s", 0.015 * w * (w * t).cos()).unwrap();
            block.step(1e-3).unwrap();
            block.get("cushion_accel_m_s2").unwrap()
        })
        .collect()
}

#[test]
fn a_linear_table_is_the_linear_damper_without_its_gas_spring() {
    let mut linear = Scenario::default();
    linear.damper.model = DamperModel::Linear;
    linear.damper.ke_n_m = 0.0;
    let mut table = Scenario::default();
    table.damper.model = DamperModel::Table;
    table.damper.table = Some(TableConfig {
        file: data("damper_table_linear.csv"),
        command_signal: None,
        command_unit: None,
        table: None,
    });
    let (a, b) = (cushion(&linear), cushion(&table));
    let peak = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    assert!(peak > 0.5 && worst <= 1e-9 * peak, "peak {peak} m/s², largest difference {worst}");
    let (sa, sb) = (linear.system().unwrap(), table.system().unwrap());
    assert_eq!(sb.damper.linear().damping_ns_m, 1429.84);
    assert_eq!(sa.linear_seat(), sb.linear_seat());
}

fn mr_table() -> &'static DamperTable {
    ridelab::scenario::read_damper_table(&table_set()).unwrap()
}

#[test]
fn the_interpolant_passes_through_the_points_keeps_their_order_and_is_straight_beyond_them() {
    let t = mr_table();
    let text = std::fs::read_to_string(data("damper_table_mr.csv")).unwrap();
    let rows: Vec<[f64; 3]> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("current_a"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    for [i, v, f] in &rows {
        assert_eq!(t.force_n(*i, *v), *f, "{i} A, {v} m/s");
    }
    for i in [0.0, 0.3, 0.5, 1.0] {
        let at = |v: f64| t.force_n(i, v);
        let mut last = f64::NEG_INFINITY;
        for k in -1200..=1200 {
            let f = at(k as f64 * 1e-3);
            assert!(f >= last, "{i} A: not monotone at {} m/s", k as f64 * 1e-3);
            last = f;
        }
        // C¹ at every knot: the one-sided slopes agree (to the finite differences' error).
        for v in [-0.6, -0.2, -0.05, 0.0, 0.05, 0.2, 0.6] {
            let h = 1e-7;
            let (left, right) = ((at(v) - at(v - h)) / h, (at(v + h) - at(v)) / h);
            assert!((left - right).abs() <= 1e-4 * left.abs().max(1.0), "{i} A at {v}: {left} vs {right}");
        }
        // Beyond the table: the end slopes' straight lines.
        for v in [-2.0, 2.0] {
            assert!((at(v) - 0.5 * (at(v - 0.5) + at(v + 0.5))).abs() < 1e-9 * at(2.0).abs(), "{i} A at {v}");
        }
        assert!(at(2.5) - at(1.5) > 0.0 && at(-1.5) - at(-2.5) > 0.0);
    }
    // Linear between the levels.
    let v = 0.3;
    assert!((t.force_n(0.25, v) - 0.5 * (t.force_n(0.0, v) + t.force_n(0.5, v))).abs() < 1e-9);
}

#[test]
fn no_command_of_a_table_can_push_so_the_semi_active_stage_never_adds_energy() {
    // The stage only picks a command in the range; at every command and velocity, beyond the
    // table too, F·v ≥ 0 (this table's force at rest is exactly 0; a table may have up to 0.1 %
    // of its range there, which `DamperTable::new` bounds).
    let (t, d) = (mr_table(), ridelab::damper::TableDamper { table: mr_table() });
    let (lo, hi) = d.command_range();
    assert_eq!((lo, hi), (0.0, 1.0));
    for k in 0..=20 {
        let u = lo + (hi - lo) * k as f64 / 20.0;
        for j in -300..=300 {
            let v = j as f64 * 5e-3;
            assert!(t.force_n(u, v) * v >= 0.0, "{u} A, {v} m/s: {} N", t.force_n(u, v));
        }
    }
}

#[test]
fn the_inverse_returns_the_command_of_a_controllable_force() {
    let d = ridelab::damper::TableDamper { table: mr_table() };
    let s = d.initial_state();
    for v in [-0.8, -0.1, -0.01, 0.02, 0.3, 1.4] {
        let stroke = Stroke { x_m: 0.0, v_m_s: v };
        for u in [0.0, 0.1, 0.5, 0.7, 1.0] {
            let f = d.controllable_force_n(&s, stroke, u);
            let back = d.command_for(&s, stroke, f);
            assert!((back - u).abs() < 1e-9, "{v} m/s, {u} A: {f} N gave {back} A");
        }
        let (fmin, fmax) = d.controllable_range_n(&s, stroke);
        assert_eq!(d.command_for(&s, stroke, 10.0 * (fmax + fmin.abs())), if v > 0.0 { 1.0 } else { 0.0 });
    }
}

#[test]
fn the_step_check_takes_the_steepest_slope_of_the_table() {
    // A bilinear table whose low-speed slope is 4e5 N·s/m: at 1 ms the seat frame's mode
    // c/m1 = 2e4 1/s is far beyond RK4's 2.785/dt.
    let dir = std::env::temp_dir().join(format!("ridelab-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("steep.csv"),
        "velocity_m_s,force_n\n-1,-1200\n-0.001,-400\n0,0\n0.001,400\n1,1200\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("seat.toml"),
        "[damper]\nmodel = \"table\"\n[damper.table]\nfile = \"steep.csv\"\n",
    )
    .unwrap();
    let path = dir.join("seat.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let e = Scenario::from_file_text(&text, &path).unwrap_err().to_string();
    assert!(e.starts_with("step size 0.001 s is unstable"), "{e}");
    // Found beside the scenario, not in the working directory.
    let e = Scenario::from_toml_str(&text, "seat.toml").unwrap_err().to_string();
    assert!(e.starts_with("cannot read damper.table.file steep.csv"), "{e}");
    std::fs::write(
        dir.join("steep.csv"),
        "velocity_m_s,force_n\n-1,-1200\n-0.5,-600\n0,0\n0.5,600\n1,1200\n",
    )
    .unwrap();
    assert!(Scenario::from_file_text(&text, &path).is_ok());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_tables_are_refused_naming_the_row() {
    let p =
        |line: u64, command: f64, v: f64, f: f64| TablePoint { line, command, velocity_m_s: v, force_n: f };
    let err = |points: &[TablePoint]| DamperTable::new("t.csv", None, points).unwrap_err().to_string();
    let good = [p(2, 0.0, -0.5, -50.0), p(3, 0.0, 0.0, 0.0), p(4, 0.0, 0.5, 50.0)];
    assert!(DamperTable::new("t.csv", None, &good).is_ok());
    assert_eq!(err(&[]), "t.csv must be a table of at least 2 rows per command level, got no rows");
    let e = err(&[good[0], good[2], good[1]]);
    assert!(e.starts_with("t.csv:3: velocity_m_s must be > the velocity of the row before"), "{e}");
    let e = err(&[good[0], good[1], p(4, 0.0, 0.5, -1.0)]);
    assert!(e.starts_with("t.csv:4: force_n must be at least the force of the row before (0 N)"), "{e}");
    let e = err(&[good[0], p(3, 0.0, 0.0, 0.2), good[2]]);
    assert!(
        e.starts_with("t.csv:3: force_n must be 0 at 0 m/s within 0.1 % of the level's range (±0.1 N)"),
        "{e}"
    );
    let e = err(&[p(2, 0.0, -0.4, -50.0), good[1], good[2]]);
    assert!(e.starts_with("t.csv:2: velocity_m_s must be a range from <= -0.5 to >= 0.5 m/s"), "{e}");
    let weaker = [p(5, 1.0, -0.5, -40.0), p(6, 1.0, 0.0, 0.0), p(7, 1.0, 0.5, 90.0)];
    let all: Vec<TablePoint> = good.iter().chain(&weaker).copied().collect();
    let e = err(&all);
    assert!(e.starts_with("t.csv:5: force_n must be as strong as the force of the smaller command 0"), "{e}");
}
