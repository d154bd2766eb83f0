//! One decision variable of a design search (`--vary`), or one key of a fit (`--fit`): a numeric
//! scenario key and its bounds.

use crate::error::{Error, Result};
use crate::scenario::Scenario;
use crate::sweep::SweepAxis;

/// A scenario key varied between two bounds (in the key's unit).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignVar {
    /// The dotted key, as in `ridelab config` (`damper.ce_ns_m`).
    pub key: String,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound (> `lo`).
    pub hi: f64,
}

impl DesignVar {
    /// Parses `KEY=LO:HI` of `--vary`.
    pub fn parse(spec: &str) -> Result<Self> {
        Self::parse_for("--vary", spec)
    }

    /// Parses `KEY=LO:HI` of the flag `flag`.
    pub fn parse_for(flag: &str, spec: &str) -> Result<Self> {
        let wrong = || Error::invalid(flag, "KEY=LO:HI with LO < HI", format!("\"{spec}\""));
        let (key, bounds) = spec.split_once('=').ok_or_else(wrong)?;
        let (lo, hi) = bounds.split_once(':').ok_or_else(wrong)?;
        let bound = |x: &str| x.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        match (bound(lo), bound(hi)) {
            (Some(lo), Some(hi)) if lo < hi => Ok(Self { key: key.trim().to_string(), lo, hi }),
            _ => Err(wrong()),
        }
    }

    /// The key's value at `u` in [0, 1] of its range.
    pub fn at(&self, u: f64) -> f64 {
        if u >= 1.0 {
            self.hi
        } else {
            self.lo + (self.hi - self.lo) * u
        }
    }

    /// Where `value` lies in the range, `None` outside it.
    pub fn position(&self, value: f64) -> Option<f64> {
        (self.lo..=self.hi).contains(&value).then(|| (value - self.lo) / (self.hi - self.lo))
    }

    /// Checks the key as a sweep axis does (a numeric key the grid does not set itself, both
    /// bounds valid alone) and that it takes values between whole numbers, which a search asks for.
    pub fn validate(&self, scenario: &Scenario) -> Result<()> {
        self.validate_for("--vary", scenario)
    }

    /// [`DesignVar::validate`] with errors naming the flag `flag`.
    pub fn validate_for(&self, flag: &str, scenario: &Scenario) -> Result<()> {
        let mid = self.at(0.5);
        let inner = if mid.fract() == 0.0 { mid + (0.25 * (self.hi - self.lo)).min(0.5) } else { mid };
        SweepAxis { key: self.key.clone(), values: vec![self.lo, self.hi] }.validate_as(flag, scenario)?;
        let mut s = scenario.clone();
        s.set_f64(&self.key, inner).map_err(|e| {
            Error::invalid(
                format!("{flag} {}", self.key),
                "a key with real values (not a whole number)",
                e.to_string(),
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_parse_map_and_validate_naming_the_key() {
        let v = DesignVar::parse("damper.ce_ns_m=100:1600").unwrap();
        assert_eq!((v.key.as_str(), v.lo, v.hi), ("damper.ce_ns_m", 100.0, 1600.0));
        assert_eq!((v.at(0.0), v.at(0.5), v.at(1.0)), (100.0, 850.0, 1600.0));
        assert_eq!(v.position(475.0), Some(0.25));
        assert_eq!(v.position(99.0), None);
        v.validate(&Scenario::default()).unwrap();
        for bad in ["damper.ce_ns_m", "damper.ce_ns_m=5:1", "damper.ce_ns_m=1:x", "k=1:inf"] {
            let e = DesignVar::parse(bad).unwrap_err().to_string();
            assert!(e.contains("--vary") && e.contains(bad), "{e}");
        }
        let e = DesignVar::parse("damper.nope=1:2").unwrap().validate(&Scenario::default()).unwrap_err();
        assert!(e.to_string().contains("damper.nope"), "{e}");
        let e = DesignVar::parse("damper.ce_ns_m=-5:10").unwrap().validate(&Scenario::default()).unwrap_err();
        assert!(e.to_string().contains("damper.ce_ns_m"), "{e}");
        let e = DesignVar::parse("seat.driver_mass_kg=40:90").unwrap().validate(&Scenario::default());
        assert!(e.unwrap_err().to_string().contains("--driver-masses"));
        for whole in [
            "transmissibility.points=10:50",
            "transmissibility.points=10:1000",
            "transmissibility.points=10:11",
        ] {
            let e = DesignVar::parse(whole).unwrap().validate(&Scenario::default());
            assert!(e.unwrap_err().to_string().contains("real values"), "{whole}");
        }
    }
}
