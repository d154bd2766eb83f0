//! Arguments and file handling shared by every command.

use anyhow::{anyhow, Context, Result};
use ridelab::comfort::WeightingMethod;
use ridelab::control::ControllerKind;
use ridelab::damper::DamperModel;
use ridelab::occupant::OccupantModel;
use ridelab::scenario::Scenario;
use serde::Serialize;
use std::io::Read;
use std::path::{Path, PathBuf};

/// `--config FILE`, `--damper NAME`.
#[derive(clap::Args, Debug, Clone)]
pub struct ScenarioArgs {
    /// Scenario file (TOML). Keys left out take the paper's defaults; see `ridelab config`.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// The seat's damper, overriding damper.model: er (the paper's), mr-spencer (Spencer's
    /// Bouc-Wen MR damper), mr-tanh (needs [damper.mr_tanh]) or linear (the ER damper, field off).
    #[arg(long, value_name = "NAME", value_parser = damper_model)]
    pub damper: Option<DamperModel>,
    /// The occupant on the cushion, overriding seat.occupant: rigid (the paper's), fairley-griffin,
    /// wan-schimmels, boileau-rakheja (both unverified values) or custom (needs [seat.custom_occupant]).
    #[arg(long, value_name = "NAME", value_parser = occupant_model)]
    pub occupant: Option<OccupantModel>,
}

fn occupant_model(s: &str) -> Result<OccupantModel, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

fn damper_model(s: &str) -> Result<DamperModel, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

impl ScenarioArgs {
    /// The scenario from `--config`, or the embedded defaults.
    pub fn load(&self) -> Result<Scenario> {
        let mut scenario = match &self.config {
            None => Scenario::default(),
            Some(path) => {
                let text = Scenario::read_file(path)
                    .with_context(|| format!("cannot read scenario file {}", path.display()))?;
                Scenario::from_toml_str(&text, &path.display().to_string())?
            }
        };
        if let Some(model) = self.damper {
            scenario.damper.model = model;
        }
        if let Some(model) = self.occupant {
            scenario.seat.occupant = model;
        }
        Ok(scenario)
    }
}

/// The comma-separated values of `--what`, each parsed by `parse`.
pub fn list<T>(s: &str, what: &str, parse: impl Fn(&str) -> Result<T>) -> Result<Vec<T>> {
    s.split(',')
        .map(|x| x.trim())
        .filter(|x| !x.is_empty())
        .map(|x| parse(x).map_err(|e| anyhow!("--{what}: {e}")))
        .collect()
}

/// A number of a list.
pub fn number(x: &str) -> Result<f64> {
    x.parse::<f64>().map_err(|_| anyhow!("\"{x}\" is not a number"))
}

/// The scenario's models, after saying on stderr what in it is valid but implausible.
pub fn built(scenario: &Scenario) -> Result<ridelab::System> {
    let system = scenario.system()?;
    for w in scenario.warnings() {
        eprintln!("warning: {w}");
    }
    Ok(system)
}

/// `--out DIR` and `--json`.
#[derive(clap::Args, Debug, Clone)]
pub struct OutputArgs {
    /// Directory for the command's files (CSV data, SVG/PNG plots, summary JSON); created if absent.
    #[arg(long, value_name = "DIR", value_parser = writable_dir)]
    pub out: Option<PathBuf>,
    /// Print the summary as one JSON object on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl OutputArgs {
    /// The output directory, created, if `--out` was given.
    pub fn dir(&self) -> Result<Option<&Path>> {
        if let Some(d) = &self.out {
            std::fs::create_dir_all(d)
                .with_context(|| format!("cannot create output directory {}", d.display()))?;
        }
        Ok(self.out.as_deref())
    }

    /// Prints `summary` as JSON, or `table` as text; writes `summary.json` into `--out` if given.
    pub fn finish<T: Serialize>(&self, summary: &T, table: impl FnOnce() -> String) -> Result<()> {
        let json = serde_json::to_string_pretty(summary)?;
        if let Some(dir) = self.dir()? {
            write_file(&dir.join("summary.json"), json.as_bytes())?;
        }
        let text = if self.json { serde_json::to_string(summary)? + "\n" } else { table() };
        print_stdout(&text)
    }
}

thread_local! {
    /// When set, what the commands would print on stdout is kept here instead.
    static CAPTURED: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f` with stdout captured: returns its result and what it printed.
pub fn capture<R>(f: impl FnOnce() -> R) -> (R, Option<String>) {
    CAPTURED.with(|c| *c.borrow_mut() = Some(String::new()));
    let r = f();
    let text = CAPTURED.with(|c| c.borrow_mut().take()).filter(|t| !t.is_empty());
    (r, text)
}

/// Writes to stdout; a closed pipe (`ridelab … | head`) is not an error.
pub fn print_stdout(text: &str) -> Result<()> {
    if CAPTURED.with(|c| c.borrow_mut().as_mut().map(|buf| buf.push_str(text)).is_some()) {
        return Ok(());
    }
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => Ok(r?),
    }
}

/// `--out DIR` checked before anything is computed: the directory, or the nearest part of its
/// path that exists (the rest is created later), must be a directory this process can write in.
/// Probed with an unnamed temporary file, so nothing is left behind.
fn writable_dir(s: &str) -> std::result::Result<PathBuf, String> {
    let dir = PathBuf::from(s);
    let mut probe = dir.as_path();
    while !probe.exists() {
        probe = match probe.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
    }
    if !probe.is_dir() {
        return Err(format!("{} is not a directory", probe.display()));
    }
    tempfile::tempfile_in(probe).map_err(|e| format!("cannot write in {}: {e}", probe.display()))?;
    Ok(dir)
}

/// An output file's path (`--parquet FILE`) checked before anything is computed: not a
/// directory, in a directory that [`writable_dir`] accepts (created when written).
pub fn writable_file(s: &str) -> std::result::Result<PathBuf, String> {
    let path = PathBuf::from(s);
    if path.is_dir() || s.ends_with('/') {
        return Err(format!("{s} is a directory, not a file"));
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    writable_dir(&parent.to_string_lossy())?;
    Ok(path)
}

/// A file being written: a new temporary file beside `path` (created exclusively under a random
/// name, so a link planted in the directory is never followed), renamed over `path` by [`commit`]
/// (a rename replaces a link there, it does not write through it). Dropped uncommitted, it is
/// deleted: no half-written file is left that looks complete. Its directory is created if absent.
pub fn pending_file(path: &Path) -> Result<tempfile::NamedTempFile> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let prefix = format!(".{name}.");
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(".partial");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // As a plain create would (less the umask), not tempfile's private 0600.
        b.permissions(std::fs::Permissions::from_mode(0o666 & !umask()));
    }
    b.tempfile_in(dir).with_context(|| format!("cannot write {}", path.display()))
}

/// The process's umask, read without changing it (umask(2) can only set it, process-wide, which
/// would race with other threads creating files); 022 where the kernel does not report it.
#[cfg(unix)]
fn umask() -> u32 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find_map(|l| l.strip_prefix("Umask:").map(|v| v.trim().to_string())))
        .and_then(|v| u32::from_str_radix(&v, 8).ok())
        .unwrap_or(0o022)
}

/// Renames a [`pending_file`] into place.
pub fn commit(tmp: tempfile::NamedTempFile, path: &Path) -> Result<()> {
    tmp.persist(path).map_err(|e| anyhow::anyhow!("cannot write {}: {}", path.display(), e.error))?;
    Ok(())
}

/// Reads back a file this run wrote into its output directory, refusing a link put there since
/// (it would pull another file into the report).
pub fn read_own_output(path: &Path) -> Result<String> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NOFOLLOW);
    }
    let mut text = String::new();
    o.open(path)
        .and_then(|mut f| f.read_to_string(&mut text))
        .with_context(|| format!("cannot read {} (written by this run)", path.display()))?;
    Ok(text)
}

/// Writes a file through a [`pending_file`].
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    use std::io::Write;
    let mut tmp = pending_file(path)?;
    tmp.write_all(bytes).with_context(|| format!("cannot write {}", path.display()))?;
    commit(tmp, path)
}

/// A CSV file from a header and rows of numbers.
pub fn write_csv(path: &Path, header: &[&str], rows: impl IntoIterator<Item = Vec<f64>>) -> Result<()> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    write_file(path, text.as_bytes())
}

/// `Some(v)` overrides a scenario value after loading; the scenario is validated again.
pub fn apply_driver_mass(scenario: &mut Scenario, driver_mass_kg: Option<f64>) -> Result<()> {
    if let Some(m) = driver_mass_kg {
        scenario.seat.driver_mass_kg = m;
        scenario.validate().map_err(|e| anyhow::anyhow!("--driver-mass: {e}"))?;
    }
    Ok(())
}

/// `--controller`, `--design-surface`, `--driver-mass`: the controller of a run and the plant.
#[derive(clap::Args, Debug, Clone)]
pub struct ControlArgs {
    /// Controller: passive, constant, skyhook, skyhook-onoff, groundhook, hybrid, smc, smc-designed or lqr
    /// (default: control.controller of the scenario, smc).
    #[arg(long, value_name = "NAME", value_parser = parse_controller)]
    pub controller: Option<ControllerKind>,
    /// Use the sliding surface designed from control.smc.poles instead of the printed C.
    #[arg(long)]
    pub design_surface: bool,
    /// Actual driver mass on the seat, kg (the controller keeps the nominal
    /// seat.nominal_driver_mass_kg; the paper's robustness test: 65).
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    pub driver_mass: Option<f64>,
}

fn parse_controller(s: &str) -> std::result::Result<ControllerKind, String> {
    s.parse::<ControllerKind>().map_err(|e| e.to_string())
}

impl ControlArgs {
    /// Applies the flags to the scenario and returns the controller to run.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<ControllerKind> {
        if self.design_surface {
            scenario.control.smc.surface = ridelab::control::smc::SurfaceChoice::Designed;
        }
        apply_driver_mass(scenario, self.driver_mass)?;
        Ok(self.controller.unwrap_or(scenario.control.controller))
    }
}

/// A progress bar on stderr (hidden when stderr is not a terminal); each step of progress is
/// also where a cancelled run stops ([`crate::cancel`]).
pub struct Progress(indicatif::ProgressBar);

impl Progress {
    /// One more step done.
    pub fn inc(&self, n: u64) {
        crate::cancel::check();
        self.0.inc(n);
    }
    /// `pos` steps done.
    pub fn set_position(&self, pos: u64) {
        crate::cancel::check();
        self.0.set_position(pos);
    }
    /// `pos` steps done, from a thread that watches another's work (no cancellation check).
    pub fn observe(&self, pos: u64) {
        self.0.set_position(pos);
    }
    /// The label.
    pub fn set_message(&self, msg: String) {
        crate::cancel::check();
        self.0.set_message(msg);
    }
    /// Removes the bar.
    pub fn finish_and_clear(&self) {
        self.0.finish_and_clear();
    }
}

/// A progress bar of `len` steps labelled `what`.
pub fn progress_bar(len: u64, what: &str) -> Progress {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{msg:>16} [{bar:40}] {pos}/{len} {elapsed_precise} (eta {eta})",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    Progress(bar)
}

/// A row-wise CSV from named columns of equal length.
pub fn write_columns(path: &Path, columns: &[(&str, &[f64])]) -> Result<()> {
    let n = columns.iter().map(|(_, c)| c.len()).max().unwrap_or(0);
    let header: Vec<&str> = columns.iter().map(|(h, _)| *h).collect();
    write_csv(
        path,
        &header,
        (0..n).map(|i| columns.iter().map(|(_, c)| c.get(i).copied().unwrap_or(f64::NAN)).collect()),
    )
}

/// Zips two equal-length slices into plot points.
pub fn points(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

/// `--road`, `--speed`, `--duration`, `--seed`: the ride of a run.
#[derive(clap::Args, Debug, Clone)]
pub struct RoadArgs {
    /// The road (overrides ride.road): asphalt, paved, iso8608:A..H, sine:A:L, step:H, bump:H:L,
    /// haversine:H:L, pothole:D:L or file:PATH.
    #[arg(long, value_name = "ROAD")]
    pub road: Option<String>,
    /// Vehicle speed, m/s (default: the preset's speed, asphalt 20, paved 7).
    #[arg(long, value_name = "M_S", allow_hyphen_values = true)]
    pub speed: Option<f64>,
    /// Evaluated ride time after the run-in, s (overrides ride.duration_s; default 60).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Seed of random roads (overrides ride.seed).
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    #[command(flatten)]
    pub weighting: WeightingArgs,
}

/// `--weighting-method`: how a ride weights the cushion and floor by Wk.
#[derive(clap::Args, Debug, Clone)]
pub struct WeightingArgs {
    /// time-domain (the Wk filter as the ride runs, in memory independent of its length; within
    /// 0.5 % of |Wk| up to 80 Hz at 1 kHz; the default) or frequency-domain (exact magnitude and
    /// phase from the whole record, which is kept): overrides ride.weighting_method.
    #[arg(long, value_name = "METHOD", value_parser = weighting_method)]
    pub weighting_method: Option<WeightingMethod>,
}

impl WeightingArgs {
    /// Applies the flag to the scenario.
    pub fn apply(&self, scenario: &mut Scenario) {
        if let Some(m) = self.weighting_method {
            scenario.ride.weighting_method = m;
        }
    }
}

fn weighting_method(s: &str) -> Result<WeightingMethod, String> {
    match s {
        "time-domain" => Ok(WeightingMethod::TimeDomain),
        "frequency-domain" => Ok(WeightingMethod::FrequencyDomain),
        _ => Err(format!("--weighting-method must be time-domain or frequency-domain, got \"{s}\"")),
    }
}

impl RoadArgs {
    /// Applies the flags to the scenario (a new road takes its preset's speed unless --speed).
    pub fn apply(&self, scenario: &mut Scenario) {
        if let Some(r) = &self.road {
            scenario.ride.road = r.clone();
            scenario.ride.speed_m_s = 0.0;
        }
        if let Some(v) = self.speed {
            scenario.ride.speed_m_s = v;
        }
        if let Some(d) = self.duration {
            scenario.ride.duration_s = d;
        }
        if let Some(s) = self.seed {
            scenario.ride.seed = s;
        }
        self.weighting.apply(scenario);
    }
}

/// `s` as HTML text (the report's tables and captions).
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}
