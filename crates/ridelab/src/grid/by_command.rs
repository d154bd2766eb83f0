//! A statistic of the damper's command keyed after the damper's command signal, so that units
//! stay in the names: `field_rms_kv_mm` for the ER damper, `coil_voltage_rms_v` for MR.

use crate::signals::Signal;
use serde::Serialize;

/// `value` of the statistic `stat` of the command `signal`, serialised (flattened into its
/// parent) as one entry `{quantity}_{stat}_{unit}` (`{quantity}_saturated_fraction` for the
/// unitless fraction).
#[derive(Debug, Clone, PartialEq)]
pub struct ByCommand<T> {
    /// The damper's command signal.
    pub signal: &'static Signal,
    /// The statistic: `mean`, `rms`, `saturated_fraction`.
    pub stat: &'static str,
    /// Its value, in the command's unit.
    pub value: T,
}

impl<T> ByCommand<T> {
    /// The statistic `stat` of `signal`.
    pub fn new(signal: &'static Signal, stat: &'static str, value: T) -> Self {
        Self { signal, stat, value }
    }

    /// The key: `field_mean_kv_mm` for the ER damper's mean.
    pub fn key(&self) -> String {
        let (quantity, unit) = self.signal.quantity_and_unit();
        if self.stat == "saturated_fraction" || unit.is_empty() {
            format!("{quantity}_{}", self.stat)
        } else {
            format!("{quantity}_{}_{unit}", self.stat)
        }
    }
}

impl<T: Serialize> Serialize for ByCommand<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(1))?;
        m.serialize_entry(&self.key(), &self.value)?;
        m.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signals;

    #[test]
    fn keys_carry_the_unit_of_the_damper_command() {
        assert_eq!(ByCommand::new(&signals::FIELD_KV_MM, "mean", 1.0).key(), "field_mean_kv_mm");
        assert_eq!(ByCommand::new(&signals::COIL_VOLTAGE_V, "rms", 1.0).key(), "coil_voltage_rms_v");
        assert_eq!(
            ByCommand::new(&signals::COIL_VOLTAGE_V, "saturated_fraction", 0.5).key(),
            "coil_voltage_saturated_fraction"
        );
        let j = serde_json::to_string(&ByCommand::new(&signals::FIELD_KV_MM, "rms", vec![1.0, 2.0])).unwrap();
        assert_eq!(j, r#"{"field_rms_kv_mm":[1.0,2.0]}"#);
    }
}
