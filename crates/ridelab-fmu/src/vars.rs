//! The FMU's variables: the block's signals as inputs and outputs (names from
//! [`ridelab::signals`]), scenario keys as parameters, and `modelDescription.xml` made from them.

use ridelab::scenario::Scenario;
use ridelab::signals::{self, Signal};

/// The model identifier: the name of the binary in the FMU and of the model.
pub const MODEL_IDENTIFIER: &str = "ridelab_seat";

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
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Var {
    /// Its name (a signal name or a scenario key).
    pub name: &'static str,
    /// Its value reference.
    pub vr: u32,
    /// Input, output or parameter.
    pub causality: Causality,
    /// SI unit (kV/mm for the field).
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

const fn signal(s: Signal, vr: u32, causality: Causality) -> Var {
    Var { name: s.name, vr, causality, unit: s.unit, description: s.description }
}

const fn param(name: &'static str, vr: u32, unit: &'static str, description: &'static str) -> Var {
    Var { name, vr, causality: Causality::Parameter, unit, description }
}

/// Every variable, in `<ModelVariables>` order.
pub const VARS: &[Var] = &[
    signal(signals::FLOOR_M, 1, Causality::Input),
    signal(signals::FLOOR_VELOCITY_M_S, 2, Causality::Input),
    signal(signals::Q1_M, 10, Causality::Output),
    signal(signals::Q2_M, 11, Causality::Output),
    signal(signals::TRAVEL_M, 12, Causality::Output),
    signal(signals::CUSHION_ACCEL_M_S2, 13, Causality::Output),
    signal(signals::DAMPER_FORCE_N, 14, Causality::Output),
    signal(signals::DEMAND_N, 15, Causality::Output),
    signal(signals::FIELD_KV_MM, 16, Causality::Output),
    param("seat.driver_mass_kg", 100, "kg", "actual driver mass m2 on the seat (paper 4.1: 50)"),
    param("seat.nominal_driver_mass_kg", 101, "kg", "nominal driver mass m20 of the controller's model"),
    param("seat.m1_kg", 102, "kg", "seat frame mass m1 (paper 4.1: 20)"),
    param("seat.ks_n_m", 103, "N/m", "suspension spring k_s (paper 4.1: 6300)"),
    param("seat.k2_n_m", 104, "N/m", "cushion stiffness k2 (paper 4.1: 8228.78)"),
    param("seat.c2_ns_m", 105, "N.s/m", "cushion damping c2 (paper 4.1: 152.8)"),
    param("damper.ke_n_m", 110, "N/m", "gas-spring stiffness k_e of Eq. 7 (paper 4.1: 1114.86)"),
    param("damper.ce_ns_m", 111, "N.s/m", "viscous damping c_e of Eq. 7 (paper 4.1: 1429.84)"),
    param("damper.field_max_kv_mm", 112, "kV/mm", "amplifier's maximum field (paper 2.2: 5)"),
    param("damper.er_force_scale", 113, "1", "multiplies F_ER of Eq. 8 (1 = as printed)"),
    param("fluid.alpha_pa", 114, "Pa", "alpha of Eq. 1 (paper 2.1: 35.19)"),
    param("fluid.chi", 115, "1", "chi of Eq. 1 (paper 2.1: 1.5)"),
    param("control.sample_rate_hz", 120, "Hz", "controller sample rate (zero-order hold)"),
    param("control.field_lag_s", 121, "s", "first-order lag of the field (0 = as the paper)"),
    param("control.smc.k", 122, "1", "K of Eq. 16 (paper: 35)"),
    param("control.smc.epsilon", 123, "1", "boundary layer epsilon of sat(S/epsilon) (paper: 0.18)"),
    param("control.smc.phi", 124, "1", "phi of Eqs. 12, 16 (paper: 0.53)"),
    param("control.skyhook.c_sky_ns_m", 125, "N.s/m", "c_sky of continuous skyhook"),
    param("control.skyhook.field_on_kv_mm", 126, "kV/mm", "field of on-off skyhook when on"),
    param("control.groundhook.c_ground_ns_m", 127, "N.s/m", "c_gnd of groundhook"),
    param("control.hybrid.gain_ns_m", 128, "N.s/m", "G of the hybrid law"),
    param("control.hybrid.alpha", 129, "1", "alpha of the hybrid law: 1 skyhook, 0 groundhook"),
    param("control.constant.field_kv_mm", 130, "kV/mm", "E0 of the constant-field controller"),
    param("sim.dt_s", 140, "s", "the internal RK4 step; communication steps are whole multiples of it"),
];

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    VARS.iter().find(|v| v.vr == vr)
}

/// The GUID of this variable table: a hash of every name, value reference and causality, so that
/// the XML and the binary cannot disagree.
pub fn guid() -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in VARS {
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

/// `modelDescription.xml` for the seat under `scenario` (its controller is
/// `scenario.control.controller`; the parameters' start values are the scenario's).
pub fn model_description_xml(scenario: &Scenario) -> String {
    let mut units: Vec<&str> = VARS.iter().map(|v| v.unit).collect();
    units.sort_unstable();
    units.dedup();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" guid=\"{}\" \
         description=\"{}\" generationTool=\"ridelab {}\" variableNamingConvention=\"flat\" \
         numberOfEventIndicators=\"0\">\n",
        guid(),
        escape(&format!(
            "ER seat suspension of Choi & Han (2003) with the {} controller: floor motion in, seat motion, damper force and field out",
            scenario.control.controller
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
    x.push_str("  <ModelVariables>\n");
    for v in VARS {
        let (causality, variability, rest) = match v.causality {
            Causality::Input => ("input", "continuous", " start=\"0\"".to_string()),
            Causality::Output => ("output", "continuous", String::new()),
            Causality::Parameter => {
                let start = scenario.get_f64(v.name).unwrap_or(f64::NAN);
                ("parameter", "fixed", format!(" start=\"{start:?}\""))
            }
        };
        let initial = match v.causality {
            Causality::Output => " initial=\"calculated\"",
            Causality::Parameter => " initial=\"exact\"",
            Causality::Input => "",
        };
        x.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{causality}\" \
             variability=\"{variability}\"{initial}>\n      <Real unit=\"{}\"{rest}/>\n    </ScalarVariable>\n",
            escape(v.name),
            v.vr,
            escape(v.description),
            escape(v.unit),
        ));
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let outputs: Vec<usize> = VARS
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

    #[test]
    fn the_table_is_consistent_with_the_scenario_and_the_signals() {
        let s = Scenario::default();
        for (i, v) in VARS.iter().enumerate() {
            assert!(VARS[i + 1..].iter().all(|w| w.vr != v.vr && w.name != v.name), "{} twice", v.name);
            match v.causality {
                Causality::Parameter => assert!(s.get_f64(v.name).is_ok(), "{} is no scenario key", v.name),
                _ => assert!(signals::by_name(v.name).is_some(), "{} is no signal", v.name),
            }
        }
        let xml = model_description_xml(&s);
        assert!(xml.contains(&guid()) && xml.contains("start=\"50.0\""));
        assert_eq!(xml.matches("<ScalarVariable").count(), VARS.len());
    }
}
