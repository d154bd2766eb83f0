//! Values that are valid but absurd for the seat of a commercial vehicle: a run goes ahead with
//! them, and the tool says so on stderr (a typo of 500 for 50 kg should not pass unseen).

use super::schema::Scenario;
use crate::error::Num;

/// The seated adult masses a suspension seat is built for, kg (ISO 7096 tests with 52 and 98 kg).
const DRIVER_MASS_KG: (f64, f64) = (30.0, 200.0);
/// Fewer time steps per period than this do not resolve a sine.
const MIN_STEPS_PER_PERIOD: f64 = 20.0;
/// The top of the ISO 2631-1 band for health and comfort, Hz.
const ISO_2631_TOP_HZ: f64 = 80.0;
/// A truck's top speed, m/s (144 km/h).
const MAX_SPEED_M_S: f64 = 40.0;

impl Scenario {
    /// Why the scenario's valid values are implausible, one sentence each (empty when they are not).
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let dt = self.sim.dt_s;
        for (key, m) in [
            ("seat.driver_mass_kg", self.seat.driver_mass_kg),
            ("seat.nominal_driver_mass_kg", self.seat.nominal_driver_mass_kg),
        ] {
            if !(DRIVER_MASS_KG.0..=DRIVER_MASS_KG.1).contains(&m) {
                w.push(format!(
                    "{key} = {} kg is outside {}–{} kg, the seated adults a suspension seat is built for",
                    Num(m),
                    DRIVER_MASS_KG.0,
                    DRIVER_MASS_KG.1
                ));
            }
        }
        let mut sine = |key: &str, f: f64| {
            let per_period = 1.0 / (f * dt);
            if per_period < MIN_STEPS_PER_PERIOD {
                w.push(format!(
                    "{key} = {} Hz at sim.dt_s = {} s is {} steps per period: the response is not \
                     resolved (at least {MIN_STEPS_PER_PERIOD} are needed; lower sim.dt_s)",
                    Num(f),
                    Num(dt),
                    Num((per_period * 10.0).round() / 10.0)
                ));
            } else if f > ISO_2631_TOP_HZ {
                w.push(format!(
                    "{key} = {} Hz is above the {ISO_2631_TOP_HZ} Hz top of the ISO 2631-1 weightings",
                    Num(f)
                ));
            }
        };
        sine("sine.freq_hz", self.sine.freq_hz);
        sine("durability.freq_hz", self.durability.freq_hz);
        sine("transmissibility.f_max_hz", self.transmissibility.f_max_hz);
        for &f in &self.damper_test.freqs_hz {
            sine("damper_test.freqs_hz", f);
        }
        if self.ride.speed_m_s > MAX_SPEED_M_S {
            w.push(format!(
                "ride.speed_m_s = {} m/s ({} km/h) is beyond a truck's top speed",
                Num(self.ride.speed_m_s),
                Num((self.ride.speed_m_s * 3.6).round())
            ));
        }
        let shock = self.ride.road.parse::<crate::road::RoadSpec>().is_ok_and(|r| r.is_shock());
        if shock && self.ride.speed_m_s > 0.0 {
            let t = self.road.event_start_m / self.ride.speed_m_s;
            if t < self.ride.warmup_s {
                w.push(format!(
                    "ride.road \"{}\" begins at road.event_start_m = {} m, reached at {t:.2} s: inside the {} s run-in \
                     (ride.warmup_s), so the evaluated ride does not see it; set road.event_start_m >= {} m",
                    self.ride.road,
                    self.road.event_start_m,
                    self.ride.warmup_s,
                    self.ride.speed_m_s * self.ride.warmup_s
                ));
            }
        }
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_scenario_has_no_warnings_and_absurd_values_have() {
        assert!(Scenario::default().warnings().is_empty(), "{:?}", Scenario::default().warnings());
        let mut s = Scenario::default();
        s.seat.driver_mass_kg = 500.0;
        s.sine.freq_hz = 600.0;
        let w = s.warnings();
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w[0].starts_with("seat.driver_mass_kg = 500 kg is outside"));
        assert!(w[1].contains("1.7 steps per period"), "{w:?}");
        // A bump ridden over during the run-in.
        let mut s = Scenario::default();
        (s.ride.road, s.ride.speed_m_s) = ("bump:0.05:0.5".into(), 10.0);
        let w = s.warnings();
        assert!(w.len() == 1 && w[0].contains("inside the 5 s run-in"), "{w:?}");
        s.road.event_start_m = 60.0;
        assert!(s.warnings().is_empty());
    }
}
