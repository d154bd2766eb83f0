//! The flag groups that commands share: the scenario (`--config`, `--set`, `--damper`,
//! `--occupant`), the controller and driver (`--controller`, `--design-surface`, `--driver-mass`)
//! and the ride (`--road`, `--speed`, `--duration`, `--seed`, `--weighting-method`). Each flag that
//! sets a parameter is converted once into the application layer's group of it
//! ([`ridelab_app::Models`], [`ridelab_app::Control`], [`ridelab_app::Road`]), which names its
//! scenario key in the declared table ([`ridelab_app::params`]).

use anyhow::{anyhow, Context, Result};
use ridelab::comfort::WeightingMethod;
use ridelab::control::ControllerKind;
use ridelab::damper::DamperModel;
use ridelab::occupant::OccupantModel;
use ridelab::scenario::Scenario;
use ridelab_app::{parse_set, Caller, Input};
use std::path::PathBuf;

/// `--config FILE`, `--damper NAME`, `--occupant NAME`: the scenario's file and models.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ModelArgs {
    /// Scenario file (TOML). Keys left out take the paper's defaults; see `ridelab config`.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    #[arg(long, value_name = "NAME", value_parser = damper_model,
        help = choice_help("The seat's damper, overriding damper.model", &DamperModel::NAMES, "er"))]
    pub damper: Option<DamperModel>,
    #[arg(long, value_name = "NAME", value_parser = occupant_model,
        help = choice_help("The occupant on the cushion, overriding seat.occupant", &OccupantModel::NAMES, "rigid"))]
    pub occupant: Option<OccupantModel>,
}

/// The help of a flag that names a built-in model: its family's names, from the registry
/// (`ridelab config` documents each).
pub fn choice_help(what: &str, names: &[&str], paper: &str) -> String {
    format!("{what}: {} (the paper's: {paper}; `ridelab config` says more of each)", names.join(", "))
}

fn occupant_model(s: &str) -> Result<OccupantModel, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

fn damper_model(s: &str) -> Result<DamperModel, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

impl ModelArgs {
    /// The flags as the application layer's group.
    pub fn models(&self) -> ridelab_app::Models {
        ridelab_app::Models { damper: self.damper, occupant: self.occupant }
    }

    /// The scenario from `--config`, or the embedded defaults.
    pub fn file(&self) -> Result<Scenario> {
        Ok(match &self.config {
            None => Scenario::default(),
            Some(path) => {
                let text = Scenario::read_file(path)
                    .with_context(|| format!("cannot read scenario file {}", path.display()))?;
                Scenario::from_file_text(&text, path)?
            }
        })
    }
}

/// [`ModelArgs`] and `--set KEY=VALUE`: every command that reads a scenario but `sweep` (whose
/// `--set` is an axis).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ScenarioArgs {
    #[command(flatten)]
    pub models: ModelArgs,
    /// Set any key of `ridelab config` (repeatable), after --config and before the named flags,
    /// which win and say so: `--set seat.k2_n_m=32000 --set control.controller=skyhook`.
    #[arg(long = "set", value_name = "KEY=VALUE", value_parser = parse_set)]
    pub set: Vec<(String, String)>,
}

impl ScenarioArgs {
    /// The scenario from `--config` (or the embedded defaults) with `--set` and the model flags,
    /// for a request of the application layer to apply with its own inputs.
    pub fn input(&self) -> Result<Input> {
        let mut input = Input::new(self.models.file()?, Caller::Cli);
        for kv in &self.set {
            input.settings.set(kv);
        }
        Ok(input.with(&self.models.models()))
    }

    /// The scenario from `--config`, or the embedded defaults, with `--set` and these flags.
    pub fn load(&self) -> Result<Scenario> {
        Ok(self.input()?.scenario(|_| {})?)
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
    Ok(ridelab_app::Prepared::build(scenario.clone())?.system)
}

/// `--controller`, `--design-surface`, `--driver-mass`: the controller of a run and the plant.
#[derive(clap::Args, Debug, Clone)]
pub struct ControlArgs {
    #[arg(long, value_name = "NAME", value_parser = parse_controller,
        help = choice_help("Controller (default: control.controller of the scenario)", &ControllerKind::NAMES, "smc"))]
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
    /// The flags as the application layer's group.
    pub fn request(&self) -> ridelab_app::Control {
        ridelab_app::Control {
            controller: self.controller,
            design_surface: self.design_surface,
            driver_mass_kg: self.driver_mass,
        }
    }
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

impl RoadArgs {
    /// The flags as the application layer's group.
    pub fn request(&self) -> ridelab_app::Road {
        ridelab_app::Road {
            road: self.road.clone(),
            speed_m_s: self.speed,
            duration_s: self.duration,
            seed: self.seed,
            weighting_method: self.weighting.weighting_method,
        }
    }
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

fn weighting_method(s: &str) -> Result<WeightingMethod, String> {
    WeightingMethod::ALL
        .into_iter()
        .find(|m| m.name() == s)
        .ok_or_else(|| format!("--weighting-method must be time-domain or frequency-domain, got \"{s}\""))
}

/// `--max-ride-steps`: the total work a grid or a search may take.
#[derive(clap::Args, Debug, Clone)]
pub struct WorkArgs {
    /// The most ride-steps (rides × steps of each) the run may take. They are counted before the
    /// first ride and printed on stderr with a time estimate; beyond this the run is refused
    /// (the default 1e11 is about an hour on two cores).
    #[arg(long, value_name = "N", default_value_t = ridelab_app::work::DEFAULT_MAX_RIDE_STEPS)]
    pub max_ride_steps: f64,
}
