//! The whole paper redone from its models (`ridelab reproduce`), with an audit that sets each
//! statement of the paper beside what the models give.

use super::real_seat::RealSeatRow;
use super::seat_test::{self, SeatCell, SeatTestPlan};
use super::{damper_test, durability, resonance, transmissibility};
use super::{modes, surface};
use crate::control::ControllerKind;
use crate::error::{Error, Result};
use crate::identify::{self, examples, Identification};
use crate::ride::{self, RideConfig};
use crate::scenario::sections::{
    DamperTestConfig, DurabilityConfig, SeatTestConfig, SineTestConfig, TransmissibilityConfig,
};
use crate::system::System;
use crate::truck::{Coupling, TruckConfig};
use serde::Serialize;

/// A statement of the paper against the model.
#[derive(Debug, Clone, Serialize)]
pub struct AuditRow {
    /// Where in the paper.
    pub source: String,
    /// What the paper states.
    pub statement: String,
    /// The paper's value.
    pub paper: String,
    /// What the models give.
    pub model: String,
    /// `agrees`, `differs` or `info`.
    pub verdict: &'static str,
}

/// One ride of Fig. 11.
#[derive(Debug, Clone)]
pub struct Fig11Ride {
    /// The road.
    pub road: String,
    /// Driver mass, kg.
    pub driver_mass_kg: f64,
    /// Field off.
    pub passive: ride::RideResult,
    /// Under the sliding-mode controller.
    pub smc: ride::RideResult,
}

/// Everything `reproduce` computes.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The shortened runs.
    pub quick: bool,
    /// `ridelab modes`.
    pub modes: modes::ModesReport,
    /// `ridelab surface`.
    pub surface: surface::SurfaceReport,
    /// Fig. 2b.
    pub damper: damper_test::DamperTestResult,
    /// Fig. 4: every identification on its synthetic example.
    pub identification: Vec<Identification>,
    /// Fig. 6 at the nominal and at the nominal + 15 kg driver mass.
    pub transmissibility: Vec<transmissibility::TransmissibilityResult>,
    /// Fig. 7.
    pub sine: resonance::SineResult,
    /// Fig. 8.
    pub durability: durability::DurabilityResult,
    /// Fig. 11: both roads, both driver masses.
    pub rides: Vec<Fig11Ride>,
    /// Beyond the paper: SEAT of the paper's seat on EM1–EM9 for the standards' light and heavy
    /// test persons, passive and with every controller.
    pub seat_table: Vec<SeatCell>,
    /// Beyond the paper: the paper's seat with end stops, friction and an air spring, on EM3 and
    /// the paved road ([`real_seat`](super::real_seat)).
    pub real_seat: Vec<RealSeatRow>,
    /// The paper's statements against the models.
    pub audit: Vec<AuditRow>,
    /// Scenario keys whose value differs from the paper's print.
    pub differs_from_print: Vec<String>,
}

/// The number of progress steps of [`run`].
pub const STEPS: u64 = 18;

/// The classes of the report's seat-test table: the earth-moving machinery classes of ISO 7096.
pub const SEAT_TABLE_CLASSES: [&str; 9] = ["EM1", "EM2", "EM3", "EM4", "EM5", "EM6", "EM7", "EM8", "EM9"];

/// The paper's Δm of Section 4.2, kg.
pub const PAPER_DELTA_M_KG: f64 = 15.0;

/// The experiments' own sections.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReproduceConfig {
    /// Fig. 2b.
    pub damper_test: DamperTestConfig,
    /// Fig. 6.
    pub transmissibility: TransmissibilityConfig,
    /// Fig. 7.
    pub sine: SineTestConfig,
    /// Fig. 8.
    pub durability: DurabilityConfig,
    /// Fig. 11.
    pub ride: RideConfig,
    /// Beyond the paper: the standards' seat test.
    pub seat_test: SeatTestConfig,
}

impl ReproduceConfig {
    /// The shortened runs of `--quick`.
    pub fn quick(&self) -> Self {
        let mut c = self.clone();
        c.transmissibility.points = 14;
        c.durability.duration_s = 300.0;
        c.ride.duration_s = 20.0;
        c.seat_test.duration_s = 30.0;
        c
    }
}

/// Runs every experiment on `system` with the sections `cfg` (already shortened when `quick`);
/// `differs_from_print` lists the scenario keys that are not the paper's. `progress(label)` is
/// called after each of the [`STEPS`] steps.
pub fn run(
    system: &System,
    cfg: &ReproduceConfig,
    differs_from_print: Vec<String>,
    quick: bool,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<Reproduction> {
    if !system.is_paper_seat() {
        return Err(Error::invalid(
            "damper.model / seat.occupant",
            "er / rigid for reproduce (it reproduces the paper's seat; ride, compare, damper, sine, transmissibility and hil take any)",
            format!("\"{}\" / \"{}\"", system.damper.kind(), system.seat.occupant),
        ));
    }
    let heavy_mass = system.seat.nominal_driver_mass_kg + PAPER_DELTA_M_KG;
    let with_mass = |m: f64| system.with_driver_mass(m);
    let modes = modes::run(system)?;
    let surface = surface::run(system, None)?;
    progress("modes, surface");
    let damper = damper_test::run(&system.er_damper, &cfg.damper_test)?;
    progress("damper (Fig. 2b)");
    let mut identification = Vec::new();
    for kind in examples::KINDS {
        let d = examples::make(kind, system, 1)?;
        let col = |name: &str| -> Vec<f64> {
            let j = d.headers.iter().position(|h| *h == name).unwrap_or(0);
            d.rows.iter().map(|r| r[j]).collect()
        };
        identification.push(match kind {
            "fluid" => identify::fluid(&col("field_kv_mm"), &col("shear_rate_1_s"), &col("shear_stress_pa"))?,
            "spring" => identify::spring(&col("deflection_m"), &col("force_n"))?,
            "cushion" => identify::cushion(&col("time_s"), &col("displacement_m"), &col("force_n"), None)?,
            _ => identify::damper(
                &col("time_s"),
                &col("field_kv_mm"),
                &col("displacement_m"),
                &col("force_n"),
                &system.er_damper,
            )?,
        });
    }
    progress("identification (Fig. 4)");
    let mut tr = Vec::new();
    for m in [system.seat.driver_mass_kg, heavy_mass] {
        tr.push(transmissibility::run(&with_mass(m)?, &cfg.transmissibility, ControllerKind::Smc, &|| {})?);
        progress("transmissibility (Fig. 6)");
    }
    let sine = resonance::run(system, &cfg.sine, ControllerKind::Smc)?;
    progress("resonance (Fig. 7)");
    let durability = durability::run(system, &cfg.durability, ControllerKind::Smc, &|_| {})?;
    progress("durability (Fig. 8)");
    let mut rides = Vec::new();
    let masses = [system.seat.driver_mass_kg, heavy_mass];
    let systems = [with_mass(masses[0])?, with_mass(masses[1])?];
    let kinds = [ControllerKind::Passive, ControllerKind::Smc];
    for road in ["asphalt", "paved"] {
        // Both drivers under both controllers on one floor (the truck does not feel the seat).
        let r = RideConfig { road: road.into(), speed_m_s: 0.0, ..cfg.ride.clone() };
        let (spec, sig) = ride::RideRoad::sample(system, &r, None)?;
        let shared = ride::RideRoad::Sampled(sig);
        let seats = systems.iter().map(|s| (s, &r));
        let on_floor =
            ride::run_kinds_on_one_floor(seats, &kinds, &spec, &shared, &|| progress("rides (Fig. 11)"));
        let mut done = on_floor.into_iter();
        for m in masses {
            let mut next = || done.next().expect("a ride of each driver and controller");
            rides.push(Fig11Ride { road: road.into(), driver_mass_kg: m, passive: next()?, smc: next()? });
        }
    }
    let classes = SEAT_TABLE_CLASSES
        .iter()
        .map(|c| crate::test_input::SpectralClass::by_name(c))
        .collect::<Result<Vec<_>>>()?;
    let st = &cfg.seat_test;
    let plan = SeatTestPlan { cfg: *st, seed: cfg.ride.seed, travel_limit_m: cfg.ride.travel_limit_m };
    let masses = [st.light_mass_kg, st.heavy_mass_kg];
    let seat_table = seat_test::seat_table(system, &classes, ControllerKind::TABLE, &masses, &plan, &|| {})?;
    progress("seat tests (beyond the paper)");
    let real_seat = super::real_seat::run(system, &plan, &cfg.ride, &|| {})?;
    progress("a real seat (beyond the paper)");
    let mut rep = Reproduction {
        quick,
        modes,
        surface,
        damper,
        identification,
        transmissibility: tr,
        sine,
        durability,
        rides,
        seat_table,
        real_seat,
        audit: Vec::new(),
        differs_from_print,
    };
    rep.audit = audit(system, &rep);
    progress("audit");
    Ok(rep)
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a / b - 1.0)
}

fn audit(s: &System, r: &Reproduction) -> Vec<AuditRow> {
    let row = |source: &str, statement: &str, paper: String, model: String, verdict: &'static str| AuditRow {
        source: source.into(),
        statement: statement.into(),
        paper,
        model,
        verdict,
    };
    let mut out = Vec::new();
    let seat = &r.modes.seat;
    let peak = seat.transmissibility_peak.freq_hz;
    out.push(row(
        "4.2",
        "natural frequency of the uncontrolled seat",
        "1.6 Hz".into(),
        format!(
            "passive |q2/q0| peak at {peak:.3} Hz; undamped {:.3} and {:.3} Hz; rigid-cushion 1-DOF {:.3} Hz",
            seat.undamped_freqs_hz[0], seat.undamped_freqs_hz[1], seat.rigid_cushion_freq_hz
        ),
        if (peak - 1.6).abs() < 0.05 { "agrees" } else { "differs" },
    ));
    let fmt_p =
        |p: &[surface::PoleJson]| {
            p.iter()
                .map(|p| {
                    if p.im.abs() < 1e-9 {
                        format!("{:.2}", p.re)
                    } else {
                        format!("{:.2}{:+.2}i", p.re, p.im)
                    }
                })
                .collect::<Vec<_>>()
                .join(", ")
        };
    let printed_ok = r
        .surface
        .poles_used
        .iter()
        .zip(&r.surface.poles_requested)
        .all(|(a, b)| (a.re - b.re).abs() < 0.5 && (a.im - b.im).abs() < 0.5);
    out.push(row(
        "3",
        "the printed C places the sliding poles at −10 ± 10i, −60",
        "C = [−1137.63, 739.726, −20, −126.279]".into(),
        format!(
            "printed C gives {}; the C designed for those poles is [{:.2}, {:.2}, {:.2}, {:.2}]",
            fmt_p(&r.surface.poles_used),
            r.surface.c_designed[0],
            r.surface.c_designed[1],
            r.surface.c_designed[2],
            r.surface.c_designed[3]
        ),
        if printed_ok { "agrees" } else { "differs" },
    ));
    out.push(row(
        "3, Eq. 16",
        "K = C·D̄ bounds the disturbance",
        format!("K = {}", s.control.smc.k),
        format!(
            "|C·D̄| = {:.1} for ψ1 = {} m, ψ2 = {} m/s",
            r.surface.k_bound, r.surface.psi1_m, r.surface.psi2_m_s
        ),
        if s.control.smc.k >= r.surface.k_bound { "agrees" } else { "differs" },
    ));
    let printed_phi = s.control.smc.phi;
    let half_row = 0.5 * s.seat.k2_n_m / s.seat.nominal_driver_mass_kg;
    out.push(row(
        "2.3, 3",
        "uncertainty bound: |Δm| ≤ 0.5·m20 (Eq. 11), φ = 0.53, printed Ā",
        format!("φ = {printed_phi}, ā41 = {}", s.control.smc.a_bar_row4[0]),
        format!(
            "printed ā41 = 0.5·k2/m20 = {half_row:.2} (|γ_u| ≤ 0.5); Eq. 11's range gives γ_u from −1/3 to +1, φ = 1, which breaks 1/(1 − φ)"
        ),
        "differs",
    ));
    let f_max = r.damper.controllable_force_n.iter().map(|c| c.force_n).fold(0.0, f64::max);
    let (v_lo, v_hi) = r
        .damper
        .peaks
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), p| (a.min(p.peak_velocity_m_s), b.max(p.peak_velocity_m_s)));
    out.push(row(
        "2.2, Fig. 2b",
        "the field controls the damping force over 0–5 kV/mm",
        "a controllable force comparable to the passive damper's".into(),
        format!(
            "F_ER ≤ {f_max:.1} N at {} kV/mm; the viscous force c_e·V is {:.0}–{:.0} N at the test velocities",
            s.er_damper.field_max_kv_mm,
            r.damper.linear_damping_ns_m * v_lo,
            r.damper.linear_damping_ns_m * v_hi
        ),
        "differs",
    ));
    let design_ce = s.er_damper.design_damping_ns_m(s.er_damper.fluid.viscosity_pa_s);
    out.push(row(
        "2.2, 4.1",
        "c1 = c_e of Eq. 7",
        format!("c1 = {} N·s/m (identified)", s.er_damper.ce_ns_m),
        format!("Eq. 2 with the base-oil viscosity gives c_e = {design_ce:.1} N·s/m"),
        "differs",
    ));
    for t in &r.transmissibility {
        if let Some(c) = &t.controlled {
            out.push(row(
                "4.2, Fig. 6",
                "the sliding-mode controller substantially reduces the resonance peak, also with Δm = 15 kg",
                "peak substantially reduced".into(),
                format!(
                    "driver {} kg: peak |q2/q0| {:.3} → {:.3} ({:+.1} %), at {:.2} → {:.2} Hz",
                    t.driver_mass_kg,
                    t.passive.peak.value,
                    c.peak.value,
                    pct(c.peak.value, t.passive.peak.value),
                    t.passive.peak.freq_hz,
                    c.peak.freq_hz
                ),
                if c.peak.value < 0.8 * t.passive.peak.value { "agrees" } else { "differs" },
            ));
        }
    }
    let sn = &r.sine;
    out.push(row(
        "4.2, Fig. 7",
        "control reduces the vibration at the resonance excitation",
        "reduced".into(),
        format!(
            "{} Hz, ±{} m: q2 amplitude {:.4} → {:.4} m ({:+.1} %); field r.m.s. {:.2} kV/mm, saturated {:.0} % of the time",
            sn.freq_hz,
            sn.amplitude_m,
            sn.passive.q2_amplitude_m,
            sn.controlled.q2_amplitude_m,
            pct(sn.controlled.q2_amplitude_m, sn.passive.q2_amplitude_m),
            sn.controlled.command_rms.value,
            100.0 * sn.controlled.saturated_fraction.value
        ),
        if sn.controlled.q2_amplitude_m < sn.passive.q2_amplitude_m { "agrees" } else { "differs" },
    ));
    let d = &r.durability;
    out.push(row(
        "4.2, Fig. 8",
        "without control the displacement grows as the fluid warms; with control it does not",
        "uncontrolled grows, controlled flat".into(),
        format!(
            "{} s: passive {:+.1} % (fluid {:.1} °C, c_e {:.0} N·s/m), SMC {:+.1} % (thermal model and β = {} 1/K are documented estimates)",
            d.duration_s, d.passive.q2_amplitude_change_percent, d.passive.temp_end_c, d.passive.ce_end_ns_m, d.controlled.q2_amplitude_change_percent, s.er_damper.fluid.viscosity_temp_coeff_per_k
        ),
        if d.passive.q2_amplitude_change_percent > 0.0 && d.controlled.q2_amplitude_change_percent.abs() < d.passive.q2_amplitude_change_percent { "agrees" } else { "differs" },
    ));
    for f in &r.rides {
        let (p, c) = (&f.passive.summary, &f.smc.summary);
        out.push(row(
            "5.2, Fig. 11",
            "uncontrolled cushion PSD exceeds the ISO 2631 FDP 1 h limit near the first mode; SMC satisfies it",
            "passive above the limit, SMC below".into(),
            format!(
                "{} at {} m/s, {} kg: largest PSD/limit passive {:.3} at {:.2} Hz, SMC {:.3}; a_w {:.3} → {:.3} m/s² ({:+.1} %)",
                f.road, p.road.speed_m_s, f.driver_mass_kg, p.fdp_1h.max_ratio, p.fdp_1h.freq_hz, c.fdp_1h.max_ratio, p.cushion.aw_m_s2, c.cushion.aw_m_s2, pct(c.cushion.aw_m_s2, p.cushion.aw_m_s2)
            ),
            if p.fdp_1h.max_ratio > 1.0 && c.fdp_1h.max_ratio <= 1.0 { "agrees" } else { "differs" },
        ));
    }
    let two = TruckConfig { coupling: Coupling::TwoWay, ..s.truck.config };
    let f2 = modes::truck_modes(&two).map(|m| m.undamped_freqs_hz).unwrap_or_default();
    let f1 = &r.modes.truck.undamped_freqs_hz;
    let list = |v: &[f64]| v.iter().map(|f| format!("{f:.2}")).collect::<Vec<_>>().join(", ");
    out.push(row(
        "5.1, Eq. 21",
        "the body and cabin equations",
        "no mount reactions on the body, no seat reaction on the cabin (one-way)".into(),
        format!(
            "truck undamped frequencies, one-way: {} Hz; two-way: {} Hz (in use: {})",
            list(f1),
            list(&f2),
            s.truck.config.coupling
        ),
        "info",
    ));
    for id in &r.identification {
        let params = id
            .params
            .iter()
            .map(|p| format!("{} = {:.4} ± {:.2e}", p.key, p.value, p.stderr))
            .collect::<Vec<_>>()
            .join("; ");
        out.push(row(
            "2.1, 4.1, Fig. 4",
            &format!("identification ({})", id.kind),
            "the paper's values".into(),
            params,
            "info",
        ));
    }
    out.push(row(
        "4.1, Eq. 20",
        "X in Eq. 20 is the peak-to-peak displacement",
        "peak-to-peak".into(),
        "the energy of a viscous loop is π·c·ω·X² with X the amplitude; ridelab uses the amplitude (peak-to-peak would give c2 4× too small)".into(),
        "differs",
    ));
    out
}
