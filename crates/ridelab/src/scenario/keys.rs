//! Any numeric key of a scenario by its dotted name (`seat.driver_mass_kg`), read and set with the
//! same validation as a file: for the FMU's parameters and the Python package.

use super::schema::Scenario;
use crate::error::{Error, Result};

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

    /// Sets several numeric keys at once and validates the result once (for values that only
    /// make sense together, such as a step and a sample rate); unchanged when it fails.
    pub fn set_many(&mut self, values: &[(&str, f64)]) -> Result<()> {
        let mut tree = toml::Value::try_from(&*self).map_err(|e| Error::Parse(e.to_string()))?;
        for &(key, value) in values {
            let mut node = &mut tree;
            for part in key.split('.') {
                node = node.get_mut(part).ok_or_else(|| unknown(key))?;
            }
            *node = match node {
                toml::Value::Float(_) => toml::Value::Float(value),
                toml::Value::Integer(_) if value.fract() == 0.0 && (0.0..9.0e15).contains(&value) => {
                    toml::Value::Integer(value as i64)
                }
                toml::Value::Integer(_) => return Err(Error::invalid(key, "a whole number", value)),
                _ => return Err(Error::invalid(key, "a numeric scenario key", "a non-numeric key")),
            };
        }
        let next: Scenario = tree.try_into().map_err(|e: toml::de::Error| Error::Parse(e.to_string()))?;
        next.validate()?;
        *self = next;
        Ok(())
    }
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
    }
}
