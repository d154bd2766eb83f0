//! The FMU's variables, made from the scenario it packs: the seat block's signals as inputs and
//! outputs (names from [`ridelab::signals`]; the command output is the damper's own signal,
//! `field_kv_mm` of the ER damper, `current_a` of a table in amperes), and as parameters the
//! scenario keys that the scenario's models read. `modelDescription.xml` is made from them, and
//! the binary makes the same list from the scenario in its resources, so that the two cannot
//! disagree (the GUID hashes the list).

use ridelab::damper::DamperModel;
use ridelab::scenario::{key_doc, Scenario};
use ridelab::seat::{EndStopModel, SpringModel};

/// The model identifier: the name of the binary in the FMU and of the model.
pub const MODEL_IDENTIFIER: &str = "ridelab_seat";

/// The value reference of the first input; input `i` of the block is `FIRST_INPUT + i`.
pub const FIRST_INPUT: u32 = 1;
/// The value reference of the first output; output `i` of the block is `FIRST_OUTPUT + i`.
pub const FIRST_OUTPUT: u32 = 10;
/// The value reference of the first key of the damper's and the occupant's own sections.
const FIRST_MODEL_KEY: u32 = 200;

/// What a variable is to the importer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the importer, held over each communication step.
    Input,
    /// Computed by the FMU.
    Output,
    /// A scenario key, fixed after initialisation.
    Parameter,
}

/// One variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    /// Its name (a signal name or a scenario key).
    pub name: String,
    /// Its value reference.
    pub vr: u32,
    /// Input, output or parameter.
    pub causality: Causality,
    /// SI unit (kV/mm for the field); empty when the key's documentation states none.
    pub unit: String,
    /// What it is.
    pub description: String,
    /// For an input, the largest magnitude it accepts (the model description's min and max);
    /// beyond it `fmi2SetReal` is an error.
    pub bound: Option<f64>,
}

/// Whether a scenario's models read a parameter.
type Reads = fn(&Scenario) -> bool;

fn always(_: &Scenario) -> bool {
    true
}
fn er(s: &Scenario) -> bool {
    s.damper.model == DamperModel::Er
}
fn er_or_linear(s: &Scenario) -> bool {
    matches!(s.damper.model, DamperModel::Er | DamperModel::Linear)
}
fn linear_spring(s: &Scenario) -> bool {
    s.seat.spring.model == SpringModel::Linear
}
fn air_spring(s: &Scenario) -> bool {
    s.seat.spring.model == SpringModel::Air
}
fn buffers(s: &Scenario) -> bool {
    s.seat.end_stops.model != EndStopModel::Counted
}

/// The parameters: scenario key, value reference, unit, and when the models read it (an
/// optional key the scenario leaves out, such as `seat.end_stops.gap_m`, is not a parameter).
const PARAMS: &[(&str, u32, &str, Reads)] = &[
    ("seat.driver_mass_kg", 100, "kg", always),
    ("seat.nominal_driver_mass_kg", 101, "kg", always),
    ("seat.m1_kg", 102, "kg", always),
    ("seat.ks_n_m", 103, "N/m", linear_spring),
    ("seat.k2_n_m", 104, "N/m", always),
    ("seat.c2_ns_m", 105, "N.s/m", always),
    ("damper.ke_n_m", 110, "N/m", er_or_linear),
    ("damper.ce_ns_m", 111, "N.s/m", er_or_linear),
    ("damper.field_max_kv_mm", 112, "kV/mm", er),
    ("damper.er_force_scale", 113, "1", er),
    ("fluid.alpha_pa", 114, "Pa", er),
    ("fluid.chi", 115, "1", er),
    ("control.sample_rate_hz", 120, "Hz", always),
    ("control.field_lag_s", 121, "s", always),
    ("control.smc.k", 122, "1", always),
    ("control.smc.epsilon", 123, "1", always),
    ("control.smc.phi", 124, "1", always),
    ("control.skyhook.c_sky_ns_m", 125, "N.s/m", always),
    ("control.skyhook.field_on_kv_mm", 126, "kV/mm", er),
    ("control.groundhook.c_ground_ns_m", 127, "N.s/m", always),
    ("control.hybrid.gain_ns_m", 128, "N.s/m", always),
    ("control.hybrid.alpha", 129, "1", always),
    ("control.constant.field_kv_mm", 130, "kV/mm", er),
    ("sim.dt_s", 140, "s", always),
    ("seat.friction.force_n", 150, "N", always),
    ("seat.friction.velocity_m_s", 151, "m/s", always),
    ("seat.end_stops.gap_m", 152, "m", buffers),
    ("seat.end_stops.stiffness_n_m", 153, "N/m^n", buffers),
    ("seat.end_stops.exponent", 154, "1", buffers),
    ("seat.end_stops.damping_s_m", 155, "s/m", buffers),
    ("seat.spring.effective_area_m2", 156, "m2", air_spring),
    ("seat.spring.volume_m3", 157, "m3", air_spring),
    ("seat.spring.polytropic_index", 158, "1", air_spring),
    ("seat.spring.atmospheric_pa", 159, "Pa", air_spring),
    ("control.end_stop_guard.margin_m", 160, "m", always),
];

/// The variables of the FMU of the seat under `scenario` (its controller is
/// `scenario.control.controller`): the block's inputs and outputs, the parameters of
/// `PARAMS` that its models read, then the numeric keys of its damper's and its occupant's
/// own sections (`[damper.mr_spencer]`, `[seat.fairley_griffin]`), unit and description from
/// their documentation.
pub fn variables(scenario: &Scenario) -> Result<Vec<Var>, String> {
    let system = scenario.system().map_err(|e| e.to_string())?;
    let block = system.seat_block(scenario.control.controller).map_err(|e| e.to_string())?;
    let signal = |s: &ridelab::signals::Signal, vr: u32, causality: Causality, bound: Option<f64>| Var {
        name: s.name.into(),
        vr,
        causality,
        unit: s.unit.into(),
        description: s.description.into(),
        bound,
    };
    let mut vars: Vec<Var> = Vec::new();
    for (i, (s, vr)) in block.inputs().iter().zip(FIRST_INPUT..).enumerate() {
        vars.push(signal(s, vr, Causality::Input, Some(block.input_bound(i))));
    }
    vars.extend(
        block.outputs().iter().zip(FIRST_OUTPUT..).map(|(s, vr)| signal(s, vr, Causality::Output, None)),
    );
    let parameter = |key: &str, vr: u32, unit: &str| Var {
        name: key.into(),
        vr,
        causality: Causality::Parameter,
        unit: unit.into(),
        description: key_doc(key).unwrap_or_default(),
        bound: None,
    };
    for &(key, vr, unit, reads) in PARAMS {
        if reads(scenario) && scenario.get_f64(key).is_ok() {
            vars.push(parameter(key, vr, unit));
        }
    }
    let numeric = model_keys(scenario).filter(|k| scenario.get_f64(k).is_ok());
    for (vr, key) in (FIRST_MODEL_KEY..).zip(numeric) {
        let doc = key_doc(&key).unwrap_or_default();
        let unit = doc.split_once(';').map_or("", |(u, _)| u.trim());
        vars.push(parameter(&key, vr, unit));
    }
    Ok(vars)
}

/// The keys of the scenario's damper's and occupant's own sections (none for the ER damper and
/// the rigid driver, whose keys are in [`PARAMS`]).
fn model_keys(scenario: &Scenario) -> impl Iterator<Item = String> + '_ {
    let own = [
        format!("damper.{}", scenario.damper.model.name().replace('-', "_")),
        format!("seat.{}", scenario.seat.occupant.name().replace('-', "_")),
    ];
    ridelab::damper::DamperConfig::MODEL_SECTIONS
        .iter()
        .chain(ridelab::seat::SeatConfig::MODEL_SECTIONS)
        .filter(move |s| own.iter().any(|o| o == s.key))
        .flat_map(|s| s.keys.iter().map(move |(leaf, _)| format!("{}.{leaf}", s.key)))
}

/// The GUID of a variable table: a hash of every name, value reference and causality, so that
/// the XML and the binary cannot disagree.
pub fn guid(vars: &[Var]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in vars {
        for b in v.name.bytes().chain(v.vr.to_le_bytes()).chain([v.causality as u8]) {
            h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    let v = env!("CARGO_PKG_VERSION");
    format!("{{{:08x}-{:04x}-{:04x}-ridelab-{v}}}", (h >> 32) as u32, (h >> 16) as u16, h as u16)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The longest communication step one `fmi2DoStep` takes ([`ridelab::cosim::MAX_STEPS_PER_CALL`]
/// internal steps of `sim.dt_s`).
pub fn max_step_s(scenario: &Scenario) -> f64 {
    ridelab::cosim::MAX_STEPS_PER_CALL as f64 * scenario.sim.dt_s
}

/// `modelDescription.xml` for the seat under `scenario` with its variables `vars` (from
/// [`variables`]; the parameters' start values are the scenario's).
pub fn model_description_xml(scenario: &Scenario, vars: &[Var]) -> String {
    let mut units: Vec<&str> = vars.iter().map(|v| v.unit.as_str()).filter(|u| !u.is_empty()).collect();
    units.sort_unstable();
    units.dedup();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" guid=\"{}\" \
         description=\"{}\" generationTool=\"ridelab {}\" variableNamingConvention=\"flat\" \
         numberOfEventIndicators=\"0\">\n",
        guid(vars),
        escape(&format!(
            "Seat suspension of Choi & Han (2003) with the {} damper and the {} controller: floor motion in, seat motion, damper force and command out. \
             Inputs beyond their min/max and communication steps longer than {:?} s ({} internal steps) are refused with fmi2Error",
            scenario.damper.model.name(),
            scenario.control.controller,
            max_step_s(scenario),
            ridelab::cosim::MAX_STEPS_PER_CALL,
        )),
        env!("CARGO_PKG_VERSION"),
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" \
         canGetAndSetFMUstate=\"true\" canNotUseMemoryManagementFunctions=\"true\"/>\n"
    ));
    x.push_str("  <UnitDefinitions>\n");
    for u in &units {
        x.push_str(&format!("    <Unit name=\"{}\"/>\n", escape(u)));
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str(&format!(
        "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"{}\"/>\n",
        scenario.sim.dt_s
    ));
    // The schema's order: VendorAnnotations before ModelVariables.
    x.push_str(&format!(
        "  <VendorAnnotations>\n    <Tool name=\"ridelab\">\n      <Limits maxCommunicationStepSize=\"{:?}\" \
         maxInternalStepsPerDoStep=\"{}\"/>\n    </Tool>\n  </VendorAnnotations>\n",
        max_step_s(scenario),
        ridelab::cosim::MAX_STEPS_PER_CALL
    ));
    x.push_str("  <ModelVariables>\n");
    for v in vars {
        let (causality, variability, initial, start) = match v.causality {
            Causality::Input => {
                let b = v.bound.unwrap_or(f64::INFINITY);
                ("input", "continuous", "", format!(" start=\"0\" min=\"{:?}\" max=\"{b:?}\"", -b))
            }
            Causality::Output => ("output", "continuous", " initial=\"calculated\"", String::new()),
            Causality::Parameter => {
                let start = scenario.get_f64(&v.name).unwrap_or(f64::NAN);
                ("parameter", "fixed", " initial=\"exact\"", format!(" start=\"{start:?}\""))
            }
        };
        let unit = if v.unit.is_empty() { String::new() } else { format!(" unit=\"{}\"", escape(&v.unit)) };
        x.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{causality}\" \
             variability=\"{variability}\"{initial}>\n      <Real{unit}{start}/>\n    </ScalarVariable>\n",
            escape(&v.name),
            v.vr,
            escape(&v.description),
        ));
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    for i in &outputs {
        x.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for i in &outputs {
        x.push_str(&format!("      <Unknown index=\"{i}\"/>\n"));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(vars: &[Var], causality: Causality) -> Vec<&str> {
        vars.iter().filter(|v| v.causality == causality).map(|v| v.name.as_str()).collect()
    }

    #[test]
    fn the_table_is_consistent_with_the_scenario_and_the_signals() {
        let s = Scenario::default();
        let vars = variables(&s).unwrap();
        for (i, v) in vars.iter().enumerate() {
            assert!(vars[i + 1..].iter().all(|w| w.vr != v.vr && w.name != v.name), "{} twice", v.name);
            match v.causality {
                Causality::Parameter => assert!(!v.description.is_empty(), "{} has no documentation", v.name),
                _ => assert!(ridelab::signals::by_name(&v.name).is_some(), "{} is no signal", v.name),
            }
        }
        assert_eq!(names(&vars, Causality::Output).last(), Some(&"field_kv_mm"));
        assert!(names(&vars, Causality::Parameter).contains(&"seat.friction.force_n"));
        assert!(!names(&vars, Causality::Parameter).contains(&"seat.spring.volume_m3"), "a linear spring");
        let xml = model_description_xml(&s, &vars);
        assert!(xml.contains(&guid(&vars)) && xml.contains("start=\"50.0\""));
        assert_eq!(xml.matches("<ScalarVariable").count(), vars.len());
        assert!(xml.contains("name=\"floor_m\"") && xml.contains("min=\"-1.0\" max=\"1.0\""), "{xml}");
        assert!(
            xml.contains("min=\"-10.0\" max=\"10.0\"") && xml.contains("maxCommunicationStepSize=\"1000.0\"")
        );
    }

    #[test]
    fn the_variables_follow_the_scenarios_models() {
        let mut s = Scenario::default();
        s.set_many(&[
            ("damper.model", "mr-spencer"),
            ("seat.spring.model", "air"),
            ("seat.end_stops.model", "hunt-crossley"),
            ("seat.occupant", "fairley-griffin"),
        ])
        .unwrap();
        let vars = variables(&s).unwrap();
        let outputs = names(&vars, Causality::Output);
        assert_eq!(outputs[6..], ["coil_voltage_v"], "the damper's command, no head");
        let params = names(&vars, Causality::Parameter);
        for key in [
            "seat.spring.volume_m3",
            "seat.end_stops.stiffness_n_m",
            "damper.mr_spencer.c0a_ns_m",
            "seat.fairley_griffin.natural_freq_hz",
        ] {
            assert!(params.contains(&key), "{key} missing from {params:?}");
        }
        for key in ["seat.ks_n_m", "fluid.alpha_pa", "damper.ke_n_m"] {
            assert!(!params.contains(&key), "{key}: the models do not read it");
        }
        let c0 = vars.iter().find(|v| v.name == "damper.mr_spencer.c0a_ns_m").unwrap();
        assert_eq!(c0.unit, "N·s/m");
        assert_ne!(guid(&vars), guid(&variables(&Scenario::default()).unwrap()));
        s.set_many(&[("seat.occupant", "boileau-rakheja")]).unwrap();
        let vars = variables(&s).unwrap();
        assert_eq!(names(&vars, Causality::Output)[6..], ["coil_voltage_v", "head_accel_m_s2"]);
    }
}
