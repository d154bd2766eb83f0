//! Scenario section `damper_test`: the damper characterisation of Fig. 2b ([`crate::experiments::damper_test`]).

use crate::error::{require_positive, Error, Result};
use crate::signals;
use serde::{Deserialize, Serialize};

/// Scenario section `damper_test`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DamperTestConfig {
    /// Piston displacement amplitude, m (paper: 20 mm).
    pub amplitude_m: f64,
    /// Excitation frequencies, Hz (paper: 0.5 to 3.5).
    pub freqs_hz: Vec<f64>,
    /// Fields for an ER damper, kV/mm (paper: 0 to 5).
    pub fields_kv_mm: Vec<f64>,
    /// Coil voltages for an MR damper, V.
    pub voltages_v: Vec<f64>,
    /// Coil currents for a damper commanded in A (a dyno table's `current_a`), A; empty: its
    /// smallest, middle and largest.
    pub currents_a: Vec<f64>,
    /// Samples per cycle of each loop (the integration step is one sample).
    pub samples_per_cycle: usize,
    /// Cycles driven at each level (≥ 2): the last is the loop, the last two the force range.
    pub cycles: usize,
}

impl Default for DamperTestConfig {
    fn default() -> Self {
        Self {
            amplitude_m: 0.02,
            freqs_hz: vec![0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5],
            fields_kv_mm: vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
            voltages_v: vec![0.0, 0.5, 1.0, 1.5, 2.0],
            currents_a: Vec::new(),
            samples_per_cycle: 400,
            cycles: 3,
        }
    }
}

impl DamperTestConfig {
    /// The commands of the levels, and their key, for a damper commanded in `unit` within
    /// `range` (kV/mm: the fields, V: the voltages, A: the currents; a damper with one command: that one).
    pub fn commands(&self, unit: &str, range: (f64, f64)) -> (&'static str, Vec<f64>) {
        if range.0 == range.1 {
            ("commands", vec![range.0])
        } else if unit == signals::FIELD_KV_MM.unit {
            ("fields_kv_mm", self.fields_kv_mm.clone())
        } else if unit == signals::COIL_VOLTAGE_V.unit {
            ("voltages_v", self.voltages_v.clone())
        } else if unit == signals::COIL_CURRENT_A.unit && !self.currents_a.is_empty() {
            ("currents_a", self.currents_a.clone())
        } else if unit == signals::COIL_CURRENT_A.unit {
            ("currents_a", vec![range.0, 0.5 * (range.0 + range.1), range.1])
        } else {
            ("commands", vec![range.0])
        }
    }

    /// Checks the section; `p` is its scenario name, `key` and `commands` the levels and
    /// `command_range` the damper's admissible commands.
    pub fn validate(&self, p: &str, key: &str, commands: &[f64], command_range: (f64, f64)) -> Result<()> {
        require_positive(&format!("{p}.amplitude_m"), self.amplitude_m)?;
        if self.freqs_hz.is_empty() || commands.is_empty() {
            return Err(Error::invalid(format!("{p}.freqs_hz / {key}"), "non-empty", "[]"));
        }
        for (i, f) in self.freqs_hz.iter().enumerate() {
            require_positive(&format!("{p}.freqs_hz[{i}]"), *f)?;
        }
        let (lo, hi) = command_range;
        for (i, e) in commands.iter().enumerate() {
            if !(e.is_finite() && (lo..=hi).contains(e)) {
                return Err(Error::invalid(format!("{p}.{key}[{i}]"), format!("in [{lo}, {hi}]"), e));
            }
        }
        if self.samples_per_cycle < 16 {
            return Err(Error::invalid(format!("{p}.samples_per_cycle"), ">= 16", self.samples_per_cycle));
        }
        if !(2..=100).contains(&self.cycles) {
            return Err(Error::invalid(format!("{p}.cycles"), "in [2, 100]", self.cycles));
        }
        let loops = (commands.len() * self.freqs_hz.len()) as u64;
        crate::budget::count(
            &format!("{p}.samples_per_cycle"),
            self.samples_per_cycle as u64,
            crate::budget::MAX_SAMPLES / loops.max(1),
        )?;
        crate::budget::count(
            &format!("{p}.cycles × samples_per_cycle"),
            (self.cycles * self.samples_per_cycle) as u64 * loops,
            crate::budget::MAX_STEPS,
        )?;
        Ok(())
    }
}
