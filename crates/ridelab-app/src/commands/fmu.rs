//! `fmu`: the seat as an FMI 2.0 Co-Simulation FMU (modelDescription.xml, the binary, the
//! scenario in resources/ with the files it names), for another simulator's vehicle model.

use crate::error::{Error, Result};
use crate::groups::Control;
use crate::input::Input;
use ridelab::control::ControllerKind;
use ridelab::scenario::{Scenario, MAX_DAMPER_TABLE_BYTES};
use ridelab_fmu::vars::{guid, variables, Causality, Var};
use ridelab_fmu::{model_description_xml, MODEL_IDENTIFIER};
use serde::{Serialize, Serializer};
use std::io::Write;

/// FMI 2.0's name of this platform's binary folder, and the library's file name and extension.
pub fn platform() -> Result<(&'static str, &'static str, &'static str)> {
    Ok(match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => ("linux64", "libridelab_fmu.so", "so"),
        ("macos", _) => ("darwin64", "libridelab_fmu.dylib", "dylib"),
        ("windows", "x86_64") => ("win64", "ridelab_fmu.dll", "dll"),
        (os, arch) => return Err(Error::Input(format!("no FMI 2.0 platform folder for {os} on {arch}"))),
    })
}

/// The FMU of the seat with the request's controller.
#[derive(Debug, Clone, Default)]
pub struct Fmu {
    /// The controller (fixed in the FMU) and the driver.
    pub control: Control,
}

/// The name in the FMU's resources of a table damper's file (`damper.table.file`).
pub const TABLE_RESOURCE: &str = "damper_table.csv";

/// The archive and what it holds.
pub struct FmuReport {
    /// The FMU's bytes (a zip).
    pub bytes: Vec<u8>,
    /// The binaries' platform folder.
    pub platform: &'static str,
    /// The controller in the FMU.
    pub controller: ControllerKind,
    /// The FMU's internal step, s (`sim.dt_s`).
    pub step_s: f64,
    /// Its variables.
    pub vars: Vec<Var>,
    /// The damper's model.
    pub damper: &'static str,
}

impl Fmu {
    /// Packs the FMU around `library`, the FMU's shared library for this platform.
    pub fn run(&self, input: &Input, library: &[u8]) -> Result<FmuReport> {
        let scenario = input.scenario(|s| {
            s.with(&self.control);
        })?;
        let (dir, _, ext) = platform()?;
        let vars = variables(&scenario).map_err(Error::Input)?;
        let xml = model_description_xml(&scenario, &vars);
        let (packed, resources) = with_files_in_resources(&scenario)?;
        let bytes = pack(
            &xml,
            library,
            &format!("binaries/{dir}/{MODEL_IDENTIFIER}.{ext}"),
            &packed.to_commented_toml(),
            &resources,
        )
        .map_err(|e| Error::Input(format!("cannot pack the FMU: {e}")))?;
        Ok(FmuReport {
            bytes,
            platform: dir,
            controller: scenario.control.controller,
            step_s: scenario.sim.dt_s,
            vars,
            damper: scenario.damper.model.name(),
        })
    }
}

impl FmuReport {
    /// The names of the variables of `causality`.
    pub fn names(&self, causality: Causality) -> Vec<&str> {
        self.vars.iter().filter(|v| v.causality == causality).map(|v| v.name.as_str()).collect()
    }

    /// The summary, naming the FMU's file `file`.
    pub fn summary(&self, file: &str) -> serde_json::Value {
        serde_json::json!({
            "fmu": file,
            "fmi_version": "2.0",
            "kind": "co-simulation",
            "model_identifier": MODEL_IDENTIFIER,
            "guid": guid(&self.vars),
            "platform": self.platform,
            "controller": self.controller.name(),
            "damper": self.damper,
            "step_s": self.step_s,
            "inputs": self.names(Causality::Input),
            "outputs": self.names(Causality::Output),
            "parameters": self.names(Causality::Parameter),
            "bytes": self.bytes.len(),
        })
    }
}

impl Serialize for FmuReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.summary("").serialize(s)
    }
}

/// A file in the FMU's resources: its name there and its bytes.
type Resource = (&'static str, Vec<u8>);

/// The scenario as the FMU packs it, and the files it names as resources (name, bytes): a table
/// damper's file becomes [`TABLE_RESOURCE`] beside `scenario.toml`, which names it so (the
/// binary reads it from there, as a scenario file's neighbour).
fn with_files_in_resources(scenario: &Scenario) -> Result<(Scenario, Vec<Resource>)> {
    let mut packed = scenario.clone();
    let mut files = Vec::new();
    if let (ridelab::damper::DamperModel::Table, Some(table)) =
        (scenario.damper.model, packed.damper.table.as_mut())
    {
        let path = std::path::Path::new(&table.file);
        let mut bytes = Vec::new();
        use std::io::Read;
        ridelab::table_file::open_capped(path, MAX_DAMPER_TABLE_BYTES, "damper.table.file")?
            .read_to_end(&mut bytes)
            .map_err(|e| Error::Input(format!("damper.table.file {}: {e}", path.display())))?;
        table.file = TABLE_RESOURCE.into();
        files.push((TABLE_RESOURCE, bytes));
    }
    Ok((packed, files))
}

/// The zip of an FMU: modelDescription.xml, the binary, the scenario and the files it names in
/// resources/.
fn pack(
    xml: &str,
    binary: &[u8],
    binary_path: &str,
    scenario_toml: &str,
    resources: &[Resource],
) -> std::io::Result<Vec<u8>> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut z = zip::ZipWriter::new(&mut buf);
        let opts =
            zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let exe = opts.unix_permissions(0o755);
        z.start_file("modelDescription.xml", opts)?;
        z.write_all(xml.as_bytes())?;
        z.start_file(binary_path, exe)?;
        z.write_all(binary)?;
        z.start_file("resources/scenario.toml", opts)?;
        z.write_all(scenario_toml.as_bytes())?;
        for (name, bytes) in resources {
            z.start_file(format!("resources/{name}"), opts)?;
            z.write_all(bytes)?;
        }
        z.finish()?;
    }
    Ok(buf.into_inner())
}
