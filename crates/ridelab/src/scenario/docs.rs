//! The documentation of every key: the comment `ridelab config` prints after it (unit, meaning,
//! source), and the commented TOML of a scenario.

use super::schema::Scenario;
use crate::control::ControlConfig;
use crate::damper::DamperConfig;
use crate::registry::SectionDoc;
use crate::seat::SeatConfig;

/// The comment printed after each key of the default scenario: unit, meaning, source.
pub(crate) const KEY_DOCS: &[(&str, &str)] = &[
    ("fluid.alpha_pa", "Pa; α of Eq. 1, τ_y = α·E^χ (paper 2.1: 35.19)"),
    ("fluid.chi", "1; χ of Eq. 1 (paper 2.1: 1.5)"),
    ("fluid.viscosity_pa_s", "Pa·s; η at the reference temperature (paper 2.1: base oil 0.0027)"),
    ("fluid.reference_temp_c", "°C; temperature of the fluid data (paper 2.1: 25)"),
    ("fluid.viscosity_temp_coeff_per_k", "1/K; β of η(T) = η·exp(−β(T − T_ref)); acts only where a thermal model runs (durability); silicone oil ≈ 0.015 (paper: none)"),
    ("fluid.yield_temp_coeff_per_k", "1/K; κ of τ_y(T) = τ_y·exp(κ(T − T_ref)); 0 = constant (paper: none)"),
    ("damper.parameter_mode", "\"identified\" (k_e, c_e below, paper 4.1) or \"design\" (Eqs. 2, 3, 6)"),
    ("damper.ke_n_m", "N/m; gas-spring stiffness k_e of Eq. 7 (paper 4.1: 1114.86)"),
    ("damper.ce_ns_m", "N·s/m; viscous damping c_e = c1 of Eq. 7 (paper 4.1: 1429.84)"),
    ("damper.field_max_kv_mm", "kV/mm; amplifier's maximum field (paper 2.2: 5)"),
    ("damper.er_force_scale", "1; multiplies F_ER of Eq. 8 (1 = as printed)"),
    ("damper.geometry.gap_m", "m; electrode gap h (paper 2.2: 1 mm)"),
    ("damper.geometry.electrode_length_m", "m; electrode length L (paper 2.2: 120 mm)"),
    ("damper.geometry.electrode_width_m", "m; electrode width b (not printed; π·(36 + 1) mm)"),
    ("damper.geometry.piston_diameter_m", "m; piston diameter (paper 2.2: 30 mm)"),
    ("damper.geometry.rod_diameter_m", "m; piston rod diameter (paper 2.2: 11 mm)"),
    ("damper.geometry.inner_cylinder_diameter_m", "m; inner cylinder diameter (paper 2.2: 36 mm)"),
    ("damper.gas.volume_m3", "m³; initial gas volume V0 of Eq. 3 (not printed; design mode only)"),
    ("damper.gas.pressure_pa", "Pa; initial gas pressure P0 of Eq. 3 (not printed; design mode only)"),
    ("damper.gas.polytropic_index", "1; n of Eq. 3 (adiabatic nitrogen 1.4; design mode only)"),
    ("seat.m1_kg", "kg; seat frame mass m1 (paper 4.1: 20)"),
    ("seat.driver_mass_kg", "kg; actual driver mass m2 on the seat (paper 4.1: 50)"),
    ("seat.nominal_driver_mass_kg", "kg; nominal driver mass m20 of the controller's model (Eq. 11: 50)"),
    ("seat.ks_n_m", "N/m; suspension spring k_s, k1 = k_s + k_e (paper 4.1: 6300)"),
    ("seat.k2_n_m", "N/m; cushion stiffness k2 (paper 4.1: 8228.78)"),
    ("seat.c2_ns_m", "N·s/m; cushion damping c2 (paper 4.1: 152.8)"),
    ("seat.occupant_mass", "\"driver-mass\" (a model scaled to driver_mass_kg, frequencies kept) or \"published\""),
    ("seat.spring.model", "\"linear\" (k_s above, the paper's) or \"air\" (replaces k_s: the polytropic law on an ideal levelling valve)"),
    ("seat.spring.effective_area_m2", "m²; air spring's effective area A (constant: the bellows' change with height is left out)"),
    ("seat.spring.volume_m3", "m³; its volume V0 at the ride height, bellows plus reservoir (1.23 L ≈ k_s at 20 + 50 kg)"),
    ("seat.spring.polytropic_index", "1; n of p·Vⁿ = const, 1.0 (isothermal) to 1.4 (adiabatic)"),
    ("seat.spring.atmospheric_pa", "Pa; ambient pressure; p_s = p_atm + (m1 + load)·g/A carries the run's load"),
    ("control.end_stop_guard.margin_m", "m; within this of the end stops' gap, moving outward, the damper gets its largest command (Wu & Griffin 1997; 0 = off, the paper's)"),
    ("seat.friction.force_n", "N; linkage Coulomb friction F_c, F = -F_c·tanh(v/v_f) on the frame (paper: none, 0)"),
    ("seat.friction.velocity_m_s", "m/s; v_f, the velocity that smooths it (its slope F_c/v_f counts in the step check)"),
    ("seat.end_stops.model", "\"none\" (hits of ride.travel_limit_m counted, the paper's) or \"hunt-crossley\" (buffers)"),
    ("seat.end_stops.gap_m", "m; |q1 - q0| where the buffers begin (default ride.travel_limit_m)"),
    ("seat.end_stops.stiffness_n_m", "N/m^n; k of F = k·δⁿ·(1 + λ·δ̇), δ the penetration beyond the gap"),
    ("seat.end_stops.exponent", "1; n, in [1, 3] (1.5: Hertz contact)"),
    ("seat.end_stops.damping_s_m", "s/m; λ; restitution e ≈ 1 - (2/3)·λ·v_in (Hunt & Crossley 1975)"),
    ("truck.coupling", "\"one-way\" (Eq. 21 as printed) or \"two-way\" (mount and seat reactions)"),
    ("truck.mp1_kg", "kg; front unsprung mass m_p1 (Table 1: 803)"),
    ("truck.mp2_kg", "kg; rear unsprung mass m_p2 (Table 1: 1503)"),
    ("truck.mb_kg", "kg; body mass m_b (Table 1: 3450)"),
    ("truck.mc_kg", "kg; cabin mass m_c (Table 1: 950)"),
    ("truck.jb_kg_m2", "kg·m²; body pitch inertia J_b (Table 1: 9500)"),
    ("truck.jc_kg_m2", "kg·m²; cabin pitch inertia J_c (Table 1: 800)"),
    ("truck.kt1_n_m", "N/m; front tyre stiffness k_t1 (Table 1: 4e6)"),
    ("truck.kt2_n_m", "N/m; rear tyre stiffness k_t2 (Table 1: 4e6)"),
    ("truck.kp1_n_m", "N/m; front primary stiffness k_p1 (Table 1: 40000)"),
    ("truck.kp2_n_m", "N/m; rear primary stiffness k_p2 (Table 1: 40000)"),
    ("truck.cp1_ns_m", "N·s/m; front primary damping c_p1 (Table 1: 33000)"),
    ("truck.cp2_ns_m", "N·s/m; rear primary damping c_p2 (Table 1: 33000)"),
    ("truck.kc1_n_m", "N/m; front cabin mount stiffness k_c1 (Table 1: 63757.5)"),
    ("truck.kc2_n_m", "N/m; rear cabin mount stiffness k_c2 (Table 1: 63757.5)"),
    ("truck.cc1_ns_m", "N·s/m; front cabin mount damping c_c1 (Table 1: 5073.5)"),
    ("truck.cc2_ns_m", "N·s/m; rear cabin mount damping c_c2 (Table 1: 5073.5)"),
    ("truck.a_m", "m; body C.G. to front axle a (Table 1: 1.15)"),
    ("truck.b_m", "m; body C.G. to rear axle b (Table 1: 2.8)"),
    ("truck.a1_m", "m; body C.G. to front cabin mount a1, lever +a1 (Table 1: 1.8)"),
    ("truck.b1_m", "m; body C.G. to rear cabin mount b1, lever +b1 as printed (Table 1: 3.4)"),
    ("truck.c_m", "m; cabin C.G. to front mount c (Table 1: 0.85)"),
    ("truck.d_m", "m; cabin C.G. to rear mount d (Table 1: 1.15)"),
    ("truck.e_m", "m; cabin C.G. to seat e, q0 = z9 − e·z11 (Table 1: 0.01)"),
    ("control.sample_rate_hz", "Hz; controller sample rate, zero-order hold (paper: not given)"),
    ("control.field_lag_s", "s; first-order lag of the field, ER response time (0 = as the paper)"),
    ("damper_test.amplitude_m", "m; piston displacement amplitude (paper 2.2: 20 mm)"),
    ("damper_test.freqs_hz", "Hz; excitation frequencies (paper 2.2: 0.5 to 3.5)"),
    ("damper_test.fields_kv_mm", "kV/mm; fields of an ER damper (paper 2.2: 0 to 5)"),
    ("damper_test.voltages_v", "V; coil voltages of an MR damper"),
    ("damper_test.currents_a", "A; coil currents of a damper commanded in A (a dyno table's; [] = its smallest, middle and largest)"),
    ("damper_test.samples_per_cycle", "samples of each force loop (one integration step each)"),
    ("damper_test.cycles", "cycles at each level (>= 2): the last is the loop, the last two the force range"),
    ("transmissibility.f_min_hz", "Hz; lowest frequency of the stepped sine"),
    ("transmissibility.f_max_hz", "Hz; highest frequency"),
    ("transmissibility.points", "log-spaced frequencies"),
    ("transmissibility.amplitude_m", "m; platform amplitude (paper: not given)"),
    ("transmissibility.settle_s", "s; run-in before the fit, rounded up to whole periods"),
    ("transmissibility.measure_periods", "whole periods of the least-squares sine fit"),
    ("sine.freq_hz", "Hz; platform frequency (paper 4.2: 1.6, the resonance)"),
    ("sine.amplitude_m", "m; platform amplitude"),
    ("sine.duration_s", "s; simulated time; fundamentals fitted over the second half"),
    ("durability.freq_hz", "Hz; excitation (paper 4.2: 1.6)"),
    ("durability.amplitude_m", "m; excitation amplitude (paper 4.2: ±20 mm)"),
    ("durability.duration_s", "s; test length (paper: not given)"),
    ("durability.thermal.heat_capacity_j_k", "J/K; damper + fluid heat capacity (estimate: 0.8 kg steel + 0.05 kg fluid)"),
    ("durability.thermal.conductance_w_k", "W/K; convection to ambient (estimate: h = 10 W/m²K on 0.031 m²)"),
    ("durability.thermal.ambient_temp_c", "°C; ambient temperature"),
    ("durability.thermal.initial_temp_c", "°C; fluid temperature at the start"),
    ("seat_test.light_mass_kg", "kg; light test person (EN ISO 7096 / ISO 10326-1: 52-55 kg)"),
    ("seat_test.heavy_mass_kg", "kg; heavy test person (98-103 kg)"),
    ("seat_test.runs", "runs per test person, seeds --seed, --seed + 1, … (the standards: 3)"),
    ("seat_test.duration_s", "s; length of each run's test input (ours: the standards' is not public here)"),
    ("seat_test.run_tolerance", "1; largest deviation of a run's SEAT from the runs' mean (ISO 10326-1: 0.05)"),
    ("seat_test.damping_mass_kg", "kg; inert mass of the damping test (ISO 10326-1: 75)"),
    ("seat_test.damping_stroke_fraction", "1; damping test peak-to-peak platform displacement / the seat's stroke 2·ride.travel_limit_m (ISO 7096 5.5.2: 0.4)"),
    ("seat_test.damping_points", "frequencies of the damping test, log-spaced over 0.5-2 × the linear resonance"),
    ("seat_test.damping_settle_s", "s; run-in before each sine fit of the damping test"),
    ("seat_test.damping_measure_periods", "whole periods fitted at each frequency of the damping test"),
    ("validate.highpass_hz", "Hz; corner of the zero-phase high-pass on every signal compared, through which the floor acceleration is integrated"),
    ("validate.segment_s", "s; Welch segment of the transmissibility (H1), the coherence and the PSDs"),
    ("validate.min_coherence", "1; bins whose measured coherence is below it are shown, not scored"),
    ("validate.settle_s", "s; the records' start left out of every comparison (the model starts at rest)"),
    ("validate.max_freq_hz", "Hz; the highest frequency shown and scored"),
    ("road.iso8608_n_min_cycles_m", "cycles/m; lowest spatial frequency of ISO 8608 synthesis"),
    ("road.iso8608_n_max_cycles_m", "cycles/m; highest spatial frequency of ISO 8608 synthesis"),
    ("road.event_start_m", "m; where a bump, pothole or step begins"),
    ("road.rear", "\"delayed\" (front delayed by (a+b)/V, default) or \"independent\""),
    ("road.asphalt.roughness_1_m", "1/m; roughness factor α (paper 5.2: 0.15)"),
    ("road.asphalt.variance_m2", "m²; variance σ² (paper 5.2: 9 mm²)"),
    ("road.asphalt.speed_m_s", "m/s; its speed (paper 5.2: 20)"),
    ("road.paved.roughness_1_m", "1/m; roughness factor α (paper 5.2: 0.45)"),
    ("road.paved.variance_m2", "m²; variance σ² (paper 5.2: 300 mm²)"),
    ("road.paved.speed_m_s", "m/s; its speed (paper 5.2: 7)"),
    ("ride.road", "asphalt | paved | iso8608:A..H | sine:A:L | step:H | bump:H:L | haversine:H:L | pothole:D:L | file:PATH"),
    ("ride.speed_m_s", "m/s; 0 = the preset's speed (asphalt 20, paved 7)"),
    ("ride.duration_s", "s; evaluated ride time"),
    ("ride.warmup_s", "s; run-in before the evaluated time (truck starts at rest)"),
    ("ride.seed", "seed of random roads (same seed, same bytes)"),
    ("ride.travel_limit_m", "m; |q1 - q0| at the seat's end stops (counted, not modelled)"),
    ("ride.history_decimation", "keep every N-th step in time histories (0 = none)"),
    ("ride.psd_segment", "samples; Welch segment of the cushion PSD"),
    ("ride.fdp_exposure_h", "h; exposure of the FDP boundary over the PSD (paper Fig. 11: 1)"),
    ("ride.fdp_psd_conversion", "\"third-octave\" (G = a²/(0.2316 f)) or \"plain\" (G = a²)"),
    ("ride.weighting_method", "\"time-domain\" (Wk filter as the ride runs, within 0.5 % of |Wk| to 80 Hz; default) or \"frequency-domain\" (exact, keeps the record)"),
    ("sim.dt_s", "s; fixed RK4 step, checked against the fastest mode"),
];

/// Keys that a scenario may leave out, with no value of their own written (their default is
/// another key's): `ridelab config` names them in a comment under their section.
pub(crate) const OPTIONAL_KEYS: &[&str] = &["seat.end_stops.gap_m"];

const SECTION_DOCS: &[(&str, &str)] = &[
    ("fluid", "ER fluid, Bingham model (Eq. 1); E in kV/mm"),
    ("damper", "the seat's damper (model) and the cylindrical ER damper (Eqs. 2-8, 19)"),
    ("damper.geometry", "damper geometry (Section 2.2)"),
    ("damper.gas", "accumulator gas (Eq. 3), used in design mode"),
    ("seat", "2-DOF seat suspension (Eqs. 9-13, Section 4.1) and its occupant; on the cushion the occupant's seat-contact \
point carries the cushion in series with the model's own seat link"),
    ("seat.spring", "the suspension spring (not in the paper beyond k_s)"),
    ("seat.friction", "friction in the seat's linkage (not in the paper)"),
    ("seat.end_stops", "the end stops (the paper counts them; buffers are not in the paper)"),
    ("truck", "pitch-plane truck (Eqs. 21-22, Table 1)"),
    ("control", "controllers; every one goes through Eq. 18 and Eq. 19"),
    ("damper_test", "damper characterisation, Fig. 2b (ridelab damper)"),
    ("transmissibility", "stepped-sine transmissibility, Fig. 6 (ridelab transmissibility)"),
    ("sine", "resonance response, Fig. 7 (ridelab sine)"),
    ("durability", "durability with fluid heating, Fig. 8 (ridelab durability)"),
    ("durability.thermal", "lumped thermal model of the damper (not in the paper; estimates)"),
    ("seat_test", "laboratory seat tests of EN ISO 7096 / EN 13490 / BS ISO 5007: SEAT and the damping test (ridelab seat-test; not in the paper)"),
    ("validate", "the model against a measured seat test: floor and cushion accelerations (ridelab validate, ridelab fit; not in the paper)"),
    ("road", "roads (Section 5.2); ISO 8608 in cycles/m, geometric-mean class levels"),
    ("road.asphalt", "the paper's asphalt road"),
    ("road.paved", "the paper's paved road"),
    ("ride", "the truck ride, Fig. 11 (ridelab ride)"),
    ("sim", "time integration"),
];

/// The documentation line of a scenario key (`seat.m1_kg`), if it has one. The keys that name
/// a built-in model list their family's names, from its registry.
pub fn key_doc(key: &str) -> Option<String> {
    use crate::control::ControllerKind;
    use crate::damper::DamperModel;
    use crate::occupant::OccupantModel;
    let choice = |names: &[&str], default: &str, what: &str| {
        let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
        format!("{} (default \"{default}\"); {what}", quoted.join(" | "))
    };
    match key {
        "damper.model" => Some(choice(
            &DamperModel::NAMES,
            DamperModel::default().name(),
            "mr-tanh needs [damper.mr_tanh], table needs [damper.table], linear is k_e and c_e with the field off",
        )),
        "seat.occupant" => Some(choice(
            &OccupantModel::NAMES,
            OccupantModel::default().name(),
            "wan-schimmels and boileau-rakheja have UNVERIFIED values, custom needs [seat.custom_occupant]",
        )),
        "control.controller" => {
            Some(choice(&ControllerKind::NAMES, ControllerKind::default().name(), "the controller of a run"))
        }
        _ => KEY_DOCS.iter().find(|(k, _)| *k == key).map(|(_, d)| d.to_string()).or_else(|| {
            let (section, leaf) = key.rsplit_once('.')?;
            let section = model_sections().find(|s| s.key == section)?;
            section.keys.iter().find(|(k, _)| *k == leaf).map(|(_, d)| d.to_string())
        }),
    }
}

/// Every built-in model's own section, of every family, from the families' lists.
pub(crate) fn model_sections() -> impl Iterator<Item = &'static SectionDoc> {
    DamperConfig::MODEL_SECTIONS.iter().chain(ControlConfig::MODEL_SECTIONS).chain(SeatConfig::MODEL_SECTIONS)
}

/// The documentation line of a section (`damper.geometry`), if it has one.
fn section_doc(name: &str) -> Option<&'static str> {
    let own = SECTION_DOCS.iter().find(|(k, _)| *k == name).map(|(_, d)| *d);
    own.or_else(|| model_sections().find(|s| s.key == name).map(|s| s.doc))
}

/// Whether the scenario's tree holds the dotted `key` (a value or a section).
fn written(tree: &toml::Value, key: &str) -> bool {
    key.split('.').try_fold(tree, |node, part| node.get(part)).is_some()
}

/// The comment lines on what the section `name` may hold and the scenario leaves out: the
/// optional keys (`seat.end_stops.gap_m`) and the models' optional sections (`[damper.mr_tanh]`,
/// with their keys).
fn absent(name: &str, tree: &toml::Value) -> String {
    fn parent(key: &str) -> &str {
        key.rsplit_once('.').map_or("", |(p, _)| p)
    }
    let mut out = String::new();
    for s in model_sections().filter(|s| parent(s.key) == name && !written(tree, s.key)) {
        let keys: Vec<&str> = s.keys.iter().map(|(k, _)| *k).collect();
        out.push_str(&format!("# [{}], not written (given only when needed): {}\n", s.key, s.doc));
        out.push_str(&format!("#   its keys: {}\n", keys.join(", ")));
    }
    for key in OPTIONAL_KEYS.iter().filter(|k| parent(k) == name && !written(tree, k)) {
        let leaf = key.rsplit('.').next().unwrap_or(key);
        out.push_str(&format!("# {leaf} (not written, optional): {}\n", key_doc(key).unwrap_or_default()));
    }
    out
}

impl Scenario {
    /// The complete scenario as TOML, with a comment giving the unit, meaning and source of
    /// every key. Parsing it gives back `self`.
    pub fn to_commented_toml(&self) -> String {
        let plain = toml::to_string(self).expect("a scenario always serialises");
        let tree = toml::Value::try_from(self).expect("a scenario always serialises");
        let mut out = String::from(
            "# ridelab scenario. Defaults: Choi & Han, ASME JDSMC 125 (2003), as printed.\n\
             # SI units (m, s, kg, N) except the field E in kV/mm. Omitted keys take these defaults.\n",
        );
        let mut section = String::new();
        for line in plain.lines() {
            let trimmed = line.trim();
            if let Some(name) = trimmed.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
                section = name.to_string();
                out.push('\n');
                if let Some(d) = section_doc(name) {
                    out.push_str(&format!("# {d}\n"));
                }
                out.push_str(&absent(name, &tree));
                out.push_str(line);
                out.push('\n');
            } else if let Some((key, _)) = trimmed.split_once(" = ") {
                let full = format!("{section}.{key}");
                match key_doc(&full) {
                    Some(d) => out.push_str(&format!("{line:<46} # {d}\n")),
                    None => {
                        out.push_str(line);
                        out.push('\n');
                    }
                }
            } else if !trimmed.is_empty() {
                out.push_str(line);
                out.push('\n');
            }
        }
        out
    }
}
