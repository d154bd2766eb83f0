//! One axis of a sweep: a numeric scenario key and its values.

use crate::error::{Error, Result};
use crate::scenario::Scenario;

/// A scenario key and the values it takes, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepAxis {
    /// The dotted key, as in `ridelab config` (`control.smc.k`).
    pub key: String,
    /// Its values, in the key's unit.
    pub values: Vec<f64>,
}

/// Keys the compare grid sets itself, with the option to use instead.
const GRID_KEYS: [(&str, &str); 4] = [
    ("seat.driver_mass_kg", "--driver-masses"),
    ("ride.speed_m_s", "--speeds"),
    ("ride.seed", "--seeds"),
    ("ride.duration_s", "--duration"),
];

impl SweepAxis {
    /// Parses `KEY=A,B,C` (a list) or `KEY=LO:HI:N` (N points from LO to HI, both included).
    pub fn parse(spec: &str) -> Result<Self> {
        let (key, values) = spec
            .split_once('=')
            .ok_or_else(|| Error::invalid("--set", "KEY=A,B,C or KEY=LO:HI:N", format!("\"{spec}\"")))?;
        let key = key.trim().to_string();
        let field = format!("--set {key}");
        let number = |x: &str| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| Error::invalid(&field, "finite numbers", format!("\"{x}\"")))
        };
        let values =
            if values.contains(':') {
                let parts: Vec<&str> = values.split(':').collect();
                let [lo, hi, n] = parts[..] else {
                    return Err(Error::invalid(&field, "LO:HI:N", format!("\"{values}\"")));
                };
                let (lo, hi) = (number(lo)?, number(hi)?);
                let n: u64 =
                    n.trim().parse().ok().filter(|&n| n >= 2).ok_or_else(|| {
                        Error::invalid(&field, "N >= 2 points in LO:HI:N", format!("\"{n}\""))
                    })?;
                let n = crate::budget::count(&format!("{field} points"), n, crate::budget::MAX_POINTS)?;
                let step = (hi - lo) / (n - 1) as f64;
                (0..n).map(|i| if i + 1 == n { hi } else { lo + step * i as f64 }).collect()
            } else {
                values.split(',').map(number).collect::<Result<Vec<f64>>>()?
            };
        Ok(Self { key, values })
    }

    /// Checks the key against the scenario (a numeric key the grid does not set itself) and every
    /// value by setting it alone, so that the error names the key and the value.
    pub fn validate(&self, scenario: &Scenario) -> Result<()> {
        self.validate_as("--set", scenario)
    }

    /// [`Self::validate`] with errors naming the key as the option `flag` that gave it.
    pub(crate) fn validate_as(&self, flag: &str, scenario: &Scenario) -> Result<()> {
        let field = format!("{flag} {}", self.key);
        if let Some((_, flag)) = GRID_KEYS.iter().find(|(k, _)| *k == self.key) {
            return Err(Error::invalid(
                &field,
                format!("a key the grid does not set (use {flag})"),
                &self.key,
            ));
        }
        if self.values.is_empty() {
            return Err(Error::invalid(&field, "at least one value", "none"));
        }
        scenario.get_f64(&self.key)?;
        for &v in &self.values {
            scenario.clone().set_f64(&self.key, v)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_ranges_parse_with_both_ends_exact() {
        let a = SweepAxis::parse("damper.ce_ns_m=400:1600:7").unwrap();
        assert_eq!(a.key, "damper.ce_ns_m");
        assert_eq!(a.values, vec![400.0, 600.0, 800.0, 1000.0, 1200.0, 1400.0, 1600.0]);
        let b = SweepAxis::parse("control.smc.k=10,35,100").unwrap();
        assert_eq!(b.values, vec![10.0, 35.0, 100.0]);
        let c = SweepAxis::parse("x=0.1:0.7:3").unwrap();
        assert_eq!(c.values[2], 0.7);
        assert!((c.values[1] - 0.4).abs() < 1e-15);
    }

    #[test]
    fn bad_axes_are_errors_naming_the_key_and_the_value() {
        let e = |s: &str| SweepAxis::parse(s).unwrap_err().to_string();
        assert!(e("control.smc.k").contains("KEY=A,B,C"));
        assert!(
            e("control.smc.k=1,x").contains("--set control.smc.k")
                && e("control.smc.k=1,x").contains("\"x\"")
        );
        assert!(e("k=1:2").contains("LO:HI:N"));
        assert!(e("k=1:2:1").contains("N >= 2"));
        assert!(e("k=1:2:1000000").contains("at most 100000"));
        assert!(e("k=nan").contains("finite"));
        let s = Scenario::default();
        let v = |spec: &str| SweepAxis::parse(spec).unwrap().validate(&s).unwrap_err().to_string();
        assert!(v("seat.driver_mass_kg=50,60").contains("--driver-masses"));
        assert!(v("ride.seed=1,2").contains("--seeds"));
        assert!(v("control.smc.nope=1").contains("\"control.smc.nope\""));
        assert_eq!(v("damper.ce_ns_m=400,-1"), "damper.ce_ns_m must be >= 0, got -1");
        assert!(SweepAxis::parse("damper.ce_ns_m=400:1600:7").unwrap().validate(&s).is_ok());
    }
}
