//! Flags as scenario keys. Every flag that sets a parameter names its key in one place (the
//! flag groups' [`FlagKeys`] and each command's own flags, through [`Settings::flag`]); the
//! loaded scenario takes `--set KEY=VALUE` and then the named flags in one
//! [`Scenario::set_many`]: one validation, the error naming the flag or the `--set` it came from.
//! A named flag wins over a `--set` of the same key, and says so on stderr.

use anyhow::{anyhow, Result};
use ridelab::scenario::Scenario;
use std::fmt::Display;

/// Where a setting came from.
#[derive(Debug, Clone, PartialEq)]
enum Origin {
    /// `--set KEY=VALUE`.
    Set,
    /// A named flag such as `--driver-mass`.
    Flag(&'static str),
    /// What a named flag implies unless the key is set explicitly (`--road` resets the speed to
    /// its preset's).
    Implied(&'static str),
}

#[derive(Debug, Clone)]
struct Setting {
    origin: Origin,
    key: String,
    value: String,
}

/// The settings of one command line, applied to its scenario at once.
#[derive(Debug, Clone, Default)]
pub struct Settings(Vec<Setting>);

/// A flag group whose flags are scenario keys.
pub trait FlagKeys {
    /// Adds the flags that were given to `settings`.
    fn settings(&self, settings: &mut Settings);
}

impl Settings {
    /// No settings.
    pub fn new() -> Self {
        Self::default()
    }

    /// `--set KEY=VALUE` (parsed by [`parse_set`]).
    pub fn set(&mut self, (key, value): &(String, String)) -> &mut Self {
        self.0.push(Setting { origin: Origin::Set, key: key.clone(), value: value.clone() });
        self
    }

    /// The named flag `flag`, if given, sets `key`.
    pub fn flag(&mut self, flag: &'static str, key: &str, value: Option<impl Display>) -> &mut Self {
        if let Some(v) = value {
            self.0.push(Setting { origin: Origin::Flag(flag), key: key.to_string(), value: v.to_string() });
        }
        self
    }

    /// What `flag` implies for `key` unless `key` is set by `--set` or another flag.
    pub fn implied(&mut self, flag: &'static str, key: &str, value: impl Display) -> &mut Self {
        self.0.push(Setting {
            origin: Origin::Implied(flag),
            key: key.to_string(),
            value: value.to_string(),
        });
        self
    }

    /// The settings of `other` after these.
    pub fn extend(&mut self, other: &Settings) -> &mut Self {
        self.0.extend(other.0.iter().cloned());
        self
    }

    /// The flags of `group`.
    pub fn with(&mut self, group: &impl FlagKeys) -> &mut Self {
        group.settings(self);
        self
    }

    /// Whether `key` was set, by `--set` or a named flag.
    pub fn sets(&self, key: &str) -> bool {
        self.0.iter().any(|s| s.key == key && !matches!(s.origin, Origin::Implied(_)))
    }

    /// Applies the settings to `scenario`: `--set` first, then the named flags, then what they
    /// imply for keys left alone; one validation. Unchanged when it fails.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        if self.0.is_empty() {
            return Ok(());
        }
        let by = |pick: fn(&Origin) -> bool| self.0.iter().filter(move |s| pick(&s.origin));
        for flag in by(|o| matches!(o, Origin::Flag(_))) {
            for set in by(|o| *o == Origin::Set).filter(|s| s.key == flag.key && s.value != flag.value) {
                let Origin::Flag(name) = flag.origin else { continue };
                eprintln!("note: {name} {} wins over --set {}={}", flag.value, set.key, set.value);
            }
        }
        let implied = by(|o| matches!(o, Origin::Implied(_))).filter(|s| !self.sets(&s.key));
        let order: Vec<&Setting> =
            by(|o| *o == Origin::Set).chain(by(|o| matches!(o, Origin::Flag(_)))).chain(implied).collect();
        let values: Vec<(&str, &str)> = order.iter().map(|s| (s.key.as_str(), s.value.as_str())).collect();
        scenario.set_many(&values).map_err(|e| blame(&order, e))
    }
}

/// The error `e` of a setting, naming the flag or `--set` whose key it names.
fn blame(order: &[&Setting], e: ridelab::Error) -> anyhow::Error {
    let ridelab::Error::InvalidParameter { key, value, .. } = &e else { return anyhow!(e) };
    // An unknown key is named as the value of the error.
    let Some(s) = order.iter().rev().find(|s| s.key == *key || format!("\"{}\"", s.key) == *value) else {
        return anyhow!(e);
    };
    match s.origin {
        Origin::Set => anyhow!("--set {}={}: {e}", s.key, s.value),
        Origin::Flag(flag) | Origin::Implied(flag) => anyhow!("{flag}: {e}"),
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

    #[test]
    fn named_flags_win_over_set_and_implied_values_yield() {
        let mut s = Scenario::default();
        let mut settings = Settings::new();
        settings
            .set(&("seat.driver_mass_kg".into(), "60".into()))
            .set(&("ride.speed_m_s".into(), "12".into()))
            .flag("--driver-mass", "seat.driver_mass_kg", Some(65.0))
            .flag("--road", "ride.road", Some("iso8608:C"))
            .implied("--road", "ride.speed_m_s", 0.0);
        settings.apply(&mut s).unwrap();
        assert_eq!(
            (s.seat.driver_mass_kg, s.ride.road.as_str(), s.ride.speed_m_s),
            (65.0, "iso8608:C", 12.0)
        );
        let mut road_only = Settings::new();
        road_only.flag("--road", "ride.road", Some("paved")).implied("--road", "ride.speed_m_s", 0.0);
        let mut t = Scenario::default();
        t.ride.speed_m_s = 9.0;
        road_only.apply(&mut t).unwrap();
        assert_eq!(t.ride.speed_m_s, 0.0, "a new road takes its preset's speed");
    }

    #[test]
    fn errors_name_the_flag_or_the_set_they_came_from() {
        let mut s = Scenario::default();
        let e = Settings::new().flag("--driver-mass", "seat.driver_mass_kg", Some(-5.0)).apply(&mut s);
        assert_eq!(e.unwrap_err().to_string(), "--driver-mass: seat.driver_mass_kg must be > 0, got -5");
        let e = Settings::new().set(&("seat.nope".into(), "1".into())).apply(&mut s).unwrap_err().to_string();
        assert!(e.starts_with("--set seat.nope=1: ") && e.contains("\"seat.nope\""), "{e}");
        assert_eq!(s, Scenario::default());
        assert!(parse_set("=3").is_err() && parse_set("k").is_err());
        assert_eq!(parse_set("a.b = x=y").unwrap(), ("a.b".to_string(), "x=y".to_string()));
    }
}
