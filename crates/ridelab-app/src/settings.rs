//! Named inputs as scenario keys. Every input that sets a parameter names its key once, in the
//! declared table ([`crate::params`]); a request's scenario takes `--set KEY=VALUE` and then the
//! named inputs in one [`Scenario::set_many`]: one validation, the error naming the input or the
//! `--set` it came from, as the [`Caller`] names it. A named input wins over a `--set` of the same
//! key, and says so on stderr.

use crate::error::{Error, Result};
use crate::params::{Caller, Param};
use ridelab::scenario::Scenario;
use std::fmt::Display;

/// Where a setting came from.
#[derive(Debug, Clone, PartialEq)]
enum Origin {
    /// `--set KEY=VALUE`.
    Set,
    /// A named input such as `--driver-mass`.
    Named(&'static Param),
    /// What a named input implies unless the key is set explicitly (`--road` resets the speed to
    /// its preset's).
    Implied(&'static Param),
}

#[derive(Debug, Clone)]
struct Setting {
    origin: Origin,
    key: String,
    value: String,
}

/// The settings of one request, applied to its scenario at once.
#[derive(Debug, Clone, Default)]
pub struct Settings {
    caller: Caller,
    list: Vec<Setting>,
}

/// A group of a request's inputs that are scenario keys.
pub trait Params {
    /// Adds the inputs that were given to `settings`.
    fn settings(&self, settings: &mut Settings);
}

impl Settings {
    /// No settings, named for `caller`.
    pub fn new(caller: Caller) -> Self {
        Self { caller, list: Vec::new() }
    }

    /// Who named these settings.
    pub fn caller(&self) -> Caller {
        self.caller
    }

    /// `--set KEY=VALUE` (parsed by [`parse_set`]).
    pub fn set(&mut self, (key, value): &(String, String)) -> &mut Self {
        self.list.push(Setting { origin: Origin::Set, key: key.clone(), value: value.clone() });
        self
    }

    /// The named input `param`, if given, sets its key.
    pub fn param(&mut self, param: &'static Param, value: Option<impl Display>) -> &mut Self {
        if let Some(v) = value {
            self.list.push(Setting {
                origin: Origin::Named(param),
                key: param.key.to_string(),
                value: v.to_string(),
            });
        }
        self
    }

    /// What `param` implies for `key` unless `key` is set by `--set` or another input.
    pub fn implied(&mut self, param: &'static Param, key: &str, value: impl Display) -> &mut Self {
        self.list.push(Setting {
            origin: Origin::Implied(param),
            key: key.to_string(),
            value: value.to_string(),
        });
        self
    }

    /// The settings of `other` after these.
    pub fn extend(&mut self, other: &Settings) -> &mut Self {
        self.list.extend(other.list.iter().cloned());
        self
    }

    /// The inputs of `group`.
    pub fn with(&mut self, group: &impl Params) -> &mut Self {
        group.settings(self);
        self
    }

    /// Whether `key` was set, by `--set` or a named input.
    pub fn sets(&self, key: &str) -> bool {
        self.list.iter().any(|s| s.key == key && !matches!(s.origin, Origin::Implied(_)))
    }

    /// Applies the settings to `scenario`: `--set` first, then the named inputs, then what they
    /// imply for keys left alone; one validation. Unchanged when it fails.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        if self.list.is_empty() {
            return Ok(());
        }
        let by = |pick: fn(&Origin) -> bool| self.list.iter().filter(move |s| pick(&s.origin));
        for named in by(|o| matches!(o, Origin::Named(_))) {
            for set in by(|o| *o == Origin::Set).filter(|s| s.key == named.key && s.value != named.value) {
                let Origin::Named(param) = named.origin else { continue };
                let name = param.arg.name(self.caller);
                eprintln!("note: {name} {} wins over --set {}={}", named.value, set.key, set.value);
            }
        }
        let implied = by(|o| matches!(o, Origin::Implied(_))).filter(|s| !self.sets(&s.key));
        let order: Vec<&Setting> =
            by(|o| *o == Origin::Set).chain(by(|o| matches!(o, Origin::Named(_)))).chain(implied).collect();
        let values: Vec<(&str, &str)> = order.iter().map(|s| (s.key.as_str(), s.value.as_str())).collect();
        scenario.set_many(&values).map_err(|e| self.blame(&order, e))
    }

    /// The error `e` of a setting, naming the input or `--set` whose key it names.
    fn blame(&self, order: &[&Setting], e: ridelab::Error) -> Error {
        let ridelab::Error::InvalidParameter { key, value, .. } = &e else { return e.into() };
        // An unknown key is named as the value of the error.
        let Some(s) = order.iter().rev().find(|s| s.key == *key || format!("\"{}\"", s.key) == *value) else {
            return e.into();
        };
        let by = match s.origin {
            Origin::Set => format!("--set {}={}", s.key, s.value),
            Origin::Named(p) | Origin::Implied(p) => p.arg.name(self.caller).to_string(),
        };
        Error::By { by, error: e }
    }
}

/// `KEY=VALUE` of `--set`.
pub fn parse_set(s: &str) -> std::result::Result<(String, String), String> {
    match s.split_once('=') {
        Some((k, v)) if !k.trim().is_empty() => Ok((k.trim().to_string(), v.trim().to_string())),
        _ => Err(format!("--set must be KEY=VALUE with a key of `ridelab config`, got \"{s}\"")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{DRIVER_MASS, ROAD, SPEED};

    #[test]
    fn named_inputs_win_over_set_and_implied_values_yield() {
        let mut s = Scenario::default();
        let mut settings = Settings::new(Caller::Cli);
        settings
            .set(&("seat.driver_mass_kg".into(), "60".into()))
            .set(&("ride.speed_m_s".into(), "12".into()))
            .param(&DRIVER_MASS, Some(65.0))
            .param(&ROAD, Some("iso8608:C"))
            .implied(&ROAD, SPEED.key, 0.0);
        settings.apply(&mut s).unwrap();
        assert_eq!(
            (s.seat.driver_mass_kg, s.ride.road.as_str(), s.ride.speed_m_s),
            (65.0, "iso8608:C", 12.0)
        );
        let mut road_only = Settings::new(Caller::Cli);
        road_only.param(&ROAD, Some("paved")).implied(&ROAD, SPEED.key, 0.0);
        let mut t = Scenario::default();
        t.ride.speed_m_s = 9.0;
        road_only.apply(&mut t).unwrap();
        assert_eq!(t.ride.speed_m_s, 0.0, "a new road takes its preset's speed");
    }

    #[test]
    fn errors_name_the_input_as_its_caller_does_or_the_set_they_came_from() {
        let mut s = Scenario::default();
        let e = Settings::new(Caller::Cli).param(&DRIVER_MASS, Some(-5.0)).apply(&mut s);
        assert_eq!(e.unwrap_err().to_string(), "--driver-mass: seat.driver_mass_kg must be > 0, got -5");
        let e = Settings::new(Caller::Python).param(&DRIVER_MASS, Some(f64::NAN)).apply(&mut s);
        assert_eq!(e.unwrap_err().to_string(), "driver_mass: seat.driver_mass_kg must be > 0, got NaN");
        let e = Settings::new(Caller::Cli)
            .set(&("seat.nope".into(), "1".into()))
            .apply(&mut s)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("--set seat.nope=1: ") && e.contains("\"seat.nope\""), "{e}");
        assert_eq!(s, Scenario::default());
        assert!(parse_set("=3").is_err() && parse_set("k").is_err());
        assert_eq!(parse_set("a.b = x=y").unwrap(), ("a.b".to_string(), "x=y".to_string()));
    }
}
