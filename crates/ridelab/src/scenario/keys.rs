//! Any key of a scenario by its dotted name (`seat.driver_mass_kg`), read and set with the same
//! validation as a file: for `--set KEY=VALUE`, the command line's named flags, sweeps, the FMU's
//! parameters and the Python package.

use super::schema::Scenario;
use crate::error::{Error, Result};

/// A value for a scenario key: a number (sweeps, optimize, the FMU), or the text of
/// `--set KEY=VALUE` and of a named flag, read as the key's own type (a number, a whole number,
/// `true`/`false`, a name such as `smc`, or a TOML array such as `[-8.0, -12.0]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KeyValue<'a> {
    /// A number, for a numeric key only.
    Number(f64),
    /// Text, read as the key's type.
    Text(&'a str),
}

impl From<f64> for KeyValue<'_> {
    fn from(v: f64) -> Self {
        KeyValue::Number(v)
    }
}

impl<'a> From<&'a str> for KeyValue<'a> {
    fn from(t: &'a str) -> Self {
        KeyValue::Text(t)
    }
}

impl Scenario {
    /// The value of the numeric key `key`.
    pub fn get_f64(&self, key: &str) -> Result<f64> {
        let tree = toml::Value::try_from(self).map_err(|e| Error::Parse(e.to_string()))?;
        let mut node = &tree;
        for part in key.split('.') {
            node = node.get(part).ok_or_else(|| unknown(key))?;
        }
        match node {
            toml::Value::Float(v) => Ok(*v),
            toml::Value::Integer(v) => Ok(*v as f64),
            _ => Err(Error::invalid(key, "a numeric scenario key", "a non-numeric key")),
        }
    }

    /// Sets the numeric key `key` to `value`; the scenario is validated again (the error names
    /// the key and the value) and left unchanged when it fails.
    pub fn set_f64(&mut self, key: &str, value: f64) -> Result<()> {
        self.set_many(&[(key, value)])
    }

    /// Sets several keys at once and validates the result once (for values that only make sense
    /// together, such as a step and a sample rate); unchanged when it fails. A later value of the
    /// same key wins. A text value may also name a key of an optional section that the scenario
    /// leaves out (`damper.mr_tanh.…`): the section is created, and the schema judges it.
    pub fn set_many<'a, V: Copy + Into<KeyValue<'a>>>(&mut self, values: &[(&str, V)]) -> Result<()> {
        let mut tree = toml::Value::try_from(&*self).map_err(|e| Error::Parse(e.to_string()))?;
        for &(key, value) in values {
            set_node(&mut tree, key, value.into())?;
        }
        let next: Scenario =
            tree.try_into().map_err(|e: toml::de::Error| refused(values, e.message().trim()))?;
        next.validate()?;
        *self = next;
        Ok(())
    }
}

/// The schema's refusal `message` of the tree that `values` made, naming the key: an unknown
/// field is the key whose last part it is, an unknown variant (a name such as a controller's)
/// the key given that text.
fn refused<'a, V: Copy + Into<KeyValue<'a>>>(values: &[(&str, V)], message: &str) -> Error {
    let quoted = |prefix: &str| message.strip_prefix(prefix).and_then(|m| m.split('`').next());
    let culprit = values.iter().rev().find(|(key, value)| match (*value).into() {
        _ if quoted("unknown field `").is_some() => key.rsplit('.').next() == quoted("unknown field `"),
        KeyValue::Text(t) => quoted("unknown variant `") == Some(t.trim()),
        KeyValue::Number(_) => false,
    });
    match culprit {
        Some((key, _)) if quoted("unknown field `").is_some() => unknown(key),
        Some((key, _)) => Error::Parse(format!("{key}: {message}")),
        None => {
            let keys: Vec<&str> = values.iter().map(|(k, _)| *k).collect();
            Error::Parse(format!("{}: {message}", keys.join(", ")))
        }
    }
}

/// Sets `key` in the scenario's tree to `value`, read as the type of the value it replaces.
fn set_node(tree: &mut toml::Value, key: &str, value: KeyValue<'_>) -> Result<()> {
    let (path, leaf) = key.rsplit_once('.').map_or(("", key), |(p, l)| (p, l));
    let mut node = tree;
    for part in path.split('.').filter(|p| !p.is_empty()) {
        let table = node.as_table_mut().ok_or_else(|| unknown(key))?;
        node = match (table.contains_key(part), value) {
            (true, _) => &mut table[part],
            // An optional section the scenario leaves out, named by text only.
            (false, KeyValue::Text(_)) => table.entry(part).or_insert(toml::Value::Table(toml::Table::new())),
            (false, KeyValue::Number(_)) => return Err(unknown(key)),
        };
    }
    let table = node.as_table_mut().ok_or_else(|| unknown(key))?;
    let next = match (table.get(leaf), value) {
        // An optional number the scenario leaves out (`seat.end_stops.gap_m`).
        (None, KeyValue::Number(v)) if super::docs::OPTIONAL_KEYS.contains(&key) => toml::Value::Float(v),
        (None, KeyValue::Number(_)) => return Err(unknown(key)),
        (None, KeyValue::Text(t)) => literal(t).unwrap_or_else(|| toml::Value::String(t.to_string())),
        (Some(old), value) => typed(key, old, value)?,
    };
    table.insert(leaf.to_string(), next);
    Ok(())
}

/// `value` as the type of `old`, the key's current value.
fn typed(key: &str, old: &toml::Value, value: KeyValue<'_>) -> Result<toml::Value> {
    use toml::Value as V;
    let whole = |v: f64| {
        if v.fract() == 0.0 && (0.0..9.0e15).contains(&v) {
            Ok(V::Integer(v as i64))
        } else {
            Err(Error::invalid(key, "a whole number", v))
        }
    };
    match (old, value) {
        (V::Float(_), KeyValue::Number(v)) => Ok(V::Float(v)),
        (V::Integer(_), KeyValue::Number(v)) => whole(v),
        (_, KeyValue::Number(_)) => Err(Error::invalid(key, "a numeric scenario key", "a non-numeric key")),
        (V::Float(_), KeyValue::Text(t)) => Ok(V::Float(number(key, t)?)),
        (V::Integer(_), KeyValue::Text(t)) => match t.trim().parse::<i64>() {
            Ok(i) if i >= 0 => Ok(V::Integer(i)),
            // Digits beyond i64 (a scenario's whole numbers are TOML integers): named as given,
            // not as the float they would round to.
            _ if !t.trim().is_empty() && t.trim().bytes().all(|b| b.is_ascii_digit()) => {
                Err(Error::invalid(key, format!("a whole number from 0 to {}", i64::MAX), t.trim()))
            }
            _ => whole(number(key, t)?),
        },
        (V::Boolean(_), KeyValue::Text(t)) => match t.trim() {
            "true" => Ok(V::Boolean(true)),
            "false" => Ok(V::Boolean(false)),
            _ => Err(Error::invalid(key, "true or false", format!("\"{t}\""))),
        },
        (V::String(_), KeyValue::Text(t)) => Ok(V::String(t.to_string())),
        (V::Array(_) | V::Table(_), KeyValue::Text(t)) => {
            literal(t).filter(|v| v.same_type(old)).ok_or_else(|| {
                Error::invalid(key, format!("a TOML {} like {old}", old.type_str()), format!("\"{t}\""))
            })
        }
        (V::Datetime(_), KeyValue::Text(t)) => Err(Error::invalid(key, "a key of `ridelab config`", t)),
    }
}

/// `t` as a number, the error naming `key`.
fn number(key: &str, t: &str) -> Result<f64> {
    t.trim().parse::<f64>().map_err(|_| Error::invalid(key, "a number", format!("\"{t}\"")))
}

/// `t` as a TOML value (`[1, 2]`, `{ a = 1 }`, `3.5`), if it is one.
fn literal(t: &str) -> Option<toml::Value> {
    format!("v = {t}").parse::<toml::Table>().ok().and_then(|mut table| table.remove("v"))
}

fn unknown(key: &str) -> Error {
    Error::invalid("scenario key", "a key of `ridelab config`", format!("\"{key}\""))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_read_set_and_validate_by_name() {
        let mut s = Scenario::default();
        assert_eq!(s.get_f64("seat.driver_mass_kg").unwrap(), 50.0);
        s.set_f64("seat.driver_mass_kg", 65.0).unwrap();
        assert_eq!(s.seat.driver_mass_kg, 65.0);
        let e = s.set_f64("seat.driver_mass_kg", -5.0).unwrap_err().to_string();
        assert_eq!(e, "seat.driver_mass_kg must be > 0, got -5");
        assert_eq!(s.seat.driver_mass_kg, 65.0, "unchanged after a rejected value");
        assert!(s.get_f64("seat.nope").unwrap_err().to_string().contains("\"seat.nope\""));
        s.set_f64("transmissibility.points", 12.0).unwrap();
        assert!(s.set_f64("transmissibility.points", 1.5).is_err());
        assert!(s.get_f64("control.controller").is_err());
        assert!(s.get_f64("seat.end_stops.gap_m").is_err(), "optional, left out");
        s.set_f64("seat.end_stops.gap_m", 0.03).unwrap();
        assert_eq!(s.seat.end_stops.gap_m, Some(0.03), "a number may set an optional key");
        assert!(s.set_f64("seat.end_stops.nope_m", 0.03).is_err());
    }

    #[test]
    fn text_values_take_the_type_of_their_key() {
        let mut s = Scenario::default();
        s.set_many(&[
            ("control.controller", "skyhook"),
            ("ride.road", "iso8608:C"),
            ("ride.speed_m_s", "15"),
            ("seat.driver_mass_kg", "65"),
            ("ride.seed", "7"),
            ("control.smc.surface", "designed"),
        ])
        .unwrap();
        assert_eq!(s.control.controller, crate::control::ControllerKind::Skyhook);
        assert_eq!((s.ride.road.as_str(), s.seat.driver_mass_kg, s.ride.seed), ("iso8608:C", 65.0, 7));
        assert_eq!(s.control.smc.surface, crate::control::smc::SurfaceChoice::Designed);
        // The later value of one key wins.
        s.set_many(&[("seat.driver_mass_kg", "70"), ("seat.driver_mass_kg", "72.5")]).unwrap();
        assert_eq!(s.seat.driver_mass_kg, 72.5);
    }

    #[test]
    fn bad_text_values_name_the_key_and_leave_the_scenario_alone() {
        let mut s = Scenario::default();
        let cases = [
            ("seat.driver_mass_kg", "heavy", "seat.driver_mass_kg must be a number, got \"heavy\""),
            ("ride.seed", "1.5", "ride.seed must be a whole number, got 1.5"),
            (
                "ride.seed",
                "18446744073709551615",
                "ride.seed must be a whole number from 0 to 9223372036854775807, got 18446744073709551615",
            ),
            ("control.controller", "fuzzy", "control.controller: unknown variant `fuzzy`, expected one of"),
            ("seat.nope", "1", "\"seat.nope\""),
            ("seat.driver_mass_kg", "-1", "seat.driver_mass_kg must be > 0, got -1"),
        ];
        for (key, value, says) in cases {
            let e = s.set_many(&[(key, value)]).unwrap_err().to_string();
            assert!(e.contains(says), "{key}={value}: {e}");
        }
        assert_eq!(s, Scenario::default());
    }
}
