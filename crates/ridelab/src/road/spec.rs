//! Road specifications (`asphalt`, `paved`, `iso8608:C`, `bump:H:L`, `file:PATH`, …), their
//! scenario section and their sampling into a [`RoadSignal`].

use super::signal::RoadSignal;
use super::streaming::GaussianStream;
use super::{gaussian, iso8608};
use crate::error::{require_finite, require_non_negative, require_positive, Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::str::FromStr;

/// The parameters of the paper's Gaussian road (Section 5.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaussianRoad {
    /// Roughness factor α, 1/m.
    pub roughness_1_m: f64,
    /// Variance σ² (the paper's "covariance"), m².
    pub variance_m2: f64,
    /// The vehicle speed the paper uses with it, m/s.
    pub speed_m_s: f64,
}

/// What the rear tyre sees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum RearInput {
    /// The front profile delayed by the wheelbase (a + b) over the speed (default).
    #[default]
    Delayed,
    /// An independent profile of the same kind (its own random stream).
    Independent,
}

/// Scenario section `road`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoadConfig {
    /// The paper's asphalt road (α = 0.15 1/m, σ² = 9 mm², V = 20 m/s); keys left out of the
    /// section keep these values.
    #[serde(deserialize_with = "asphalt_keys")]
    pub asphalt: GaussianRoad,
    /// The paper's paved road (α = 0.45 1/m, σ² = 300 mm², V = 7 m/s); keys left out keep these.
    #[serde(deserialize_with = "paved_keys")]
    pub paved: GaussianRoad,
    /// Lowest spatial frequency of ISO 8608 synthesis, cycles/m.
    pub iso8608_n_min_cycles_m: f64,
    /// Highest spatial frequency of ISO 8608 synthesis, cycles/m.
    pub iso8608_n_max_cycles_m: f64,
    /// Distance from the start at which a bump, pothole or step begins under the front tyre, m.
    pub event_start_m: f64,
    /// `delayed` (default) or `independent`.
    pub rear: RearInput,
}

/// The paper's asphalt road (Section 5.2).
pub const ASPHALT: GaussianRoad = GaussianRoad { roughness_1_m: 0.15, variance_m2: 9e-6, speed_m_s: 20.0 };
/// The paper's paved road (Section 5.2).
pub const PAVED: GaussianRoad = GaussianRoad { roughness_1_m: 0.45, variance_m2: 300e-6, speed_m_s: 7.0 };

/// A road section of which any key may be left out.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GaussianKeys {
    roughness_1_m: Option<f64>,
    variance_m2: Option<f64>,
    speed_m_s: Option<f64>,
}

fn keys_over<'de, D: serde::Deserializer<'de>>(
    d: D,
    preset: GaussianRoad,
) -> std::result::Result<GaussianRoad, D::Error> {
    let k = GaussianKeys::deserialize(d)?;
    Ok(GaussianRoad {
        roughness_1_m: k.roughness_1_m.unwrap_or(preset.roughness_1_m),
        variance_m2: k.variance_m2.unwrap_or(preset.variance_m2),
        speed_m_s: k.speed_m_s.unwrap_or(preset.speed_m_s),
    })
}

fn asphalt_keys<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<GaussianRoad, D::Error> {
    keys_over(d, ASPHALT)
}

fn paved_keys<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<GaussianRoad, D::Error> {
    keys_over(d, PAVED)
}

impl Default for RoadConfig {
    fn default() -> Self {
        Self {
            asphalt: ASPHALT,
            paved: PAVED,
            iso8608_n_min_cycles_m: 0.011,
            iso8608_n_max_cycles_m: 2.83,
            event_start_m: 5.0,
            rear: RearInput::Delayed,
        }
    }
}

impl RoadConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        for (name, g) in [("asphalt", &self.asphalt), ("paved", &self.paved)] {
            require_positive(&format!("{p}.{name}.roughness_1_m"), g.roughness_1_m)?;
            require_non_negative(&format!("{p}.{name}.variance_m2"), g.variance_m2)?;
            require_positive(&format!("{p}.{name}.speed_m_s"), g.speed_m_s)?;
        }
        require_positive(&format!("{p}.iso8608_n_min_cycles_m"), self.iso8608_n_min_cycles_m)?;
        if self.iso8608_n_max_cycles_m.is_nan() || self.iso8608_n_max_cycles_m <= self.iso8608_n_min_cycles_m
        {
            return Err(Error::invalid(
                format!("{p}.iso8608_n_max_cycles_m"),
                format!("> {p}.iso8608_n_min_cycles_m ({})", self.iso8608_n_min_cycles_m),
                self.iso8608_n_max_cycles_m,
            ));
        }
        require_non_negative(&format!("{p}.event_start_m"), self.event_start_m)
    }
}

/// A road, as named on the command line and in `ride.road`.
#[derive(Debug, Clone, PartialEq)]
pub enum RoadSpec {
    /// The paper's asphalt road.
    Asphalt,
    /// The paper's paved road.
    Paved,
    /// ISO 8608 class A–H.
    Iso8608(char),
    /// `sine:AMPLITUDE_M:WAVELENGTH_M`.
    Sine {
        /// m.
        amplitude_m: f64,
        /// m.
        wavelength_m: f64,
    },
    /// `step:HEIGHT_M`.
    Step {
        /// m.
        height_m: f64,
    },
    /// `bump:HEIGHT_M:LENGTH_M`, a half-sine.
    Bump {
        /// m.
        height_m: f64,
        /// m.
        length_m: f64,
    },
    /// `haversine:HEIGHT_M:LENGTH_M`, a (1 − cos)/2 bump.
    Haversine {
        /// m.
        height_m: f64,
        /// m.
        length_m: f64,
    },
    /// `pothole:DEPTH_M:LENGTH_M`, a half-sine dip.
    Pothole {
        /// m.
        depth_m: f64,
        /// m.
        length_m: f64,
    },
    /// `file:PATH`: a measured profile, a CSV with `distance_m,elevation_m`.
    File(String),
}

impl FromStr for RoadSpec {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let bad = |why: &str| Error::invalid("road", why, format!("\"{s}\""));
        let num = |x: &str, what: &str| -> Result<f64> {
            let v: f64 = x.trim().parse().map_err(|_| bad(&format!("a number for the {what}")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(bad(&format!("a finite {what}")))
            }
        };
        let (kind, rest) = s.split_once(':').unwrap_or((s, ""));
        let args: Vec<&str> = if rest.is_empty() { vec![] } else { rest.split(':').collect() };
        let two = |a: &[&str], w1: &str, w2: &str| -> Result<(f64, f64)> {
            if a.len() != 2 {
                return Err(bad(&format!("{kind}:{w1}:{w2}")));
            }
            let (x, y) = (num(a[0], w1)?, num(a[1], w2)?);
            if y <= 0.0 {
                return Err(bad(&format!("a positive {w2}")));
            }
            Ok((x, y))
        };
        Ok(match kind {
            "asphalt" if args.is_empty() => RoadSpec::Asphalt,
            "paved" if args.is_empty() => RoadSpec::Paved,
            "iso8608" => match rest.chars().collect::<Vec<_>>().as_slice() {
                [c] if "ABCDEFGHabcdefgh".contains(*c) => RoadSpec::Iso8608(c.to_ascii_uppercase()),
                _ => return Err(bad("iso8608:A to iso8608:H")),
            },
            "sine" => {
                let (amplitude_m, wavelength_m) = two(&args, "amplitude_m", "wavelength_m")?;
                RoadSpec::Sine { amplitude_m, wavelength_m }
            }
            "step" if args.len() == 1 => RoadSpec::Step { height_m: num(args[0], "height_m")? },
            "bump" => {
                let (height_m, length_m) = two(&args, "height_m", "length_m")?;
                RoadSpec::Bump { height_m, length_m }
            }
            "haversine" => {
                let (height_m, length_m) = two(&args, "height_m", "length_m")?;
                RoadSpec::Haversine { height_m, length_m }
            }
            "pothole" => {
                let (depth_m, length_m) = two(&args, "depth_m", "length_m")?;
                RoadSpec::Pothole { depth_m, length_m }
            }
            "file" if !rest.is_empty() => RoadSpec::File(rest.to_string()),
            _ => {
                return Err(bad(
                    "asphalt, paved, iso8608:A..H, sine:AMP_M:WAVELENGTH_M, step:H_M, bump:H_M:LENGTH_M, \
                     haversine:H_M:LENGTH_M, pothole:DEPTH_M:LENGTH_M or file:PATH",
                ))
            }
        })
    }
}

impl std::fmt::Display for RoadSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RoadSpec::Asphalt => write!(f, "asphalt"),
            RoadSpec::Paved => write!(f, "paved"),
            RoadSpec::Iso8608(c) => write!(f, "iso8608:{c}"),
            RoadSpec::Sine { amplitude_m, wavelength_m } => write!(f, "sine:{amplitude_m}:{wavelength_m}"),
            RoadSpec::Step { height_m } => write!(f, "step:{height_m}"),
            RoadSpec::Bump { height_m, length_m } => write!(f, "bump:{height_m}:{length_m}"),
            RoadSpec::Haversine { height_m, length_m } => write!(f, "haversine:{height_m}:{length_m}"),
            RoadSpec::Pothole { depth_m, length_m } => write!(f, "pothole:{depth_m}:{length_m}"),
            RoadSpec::File(p) => write!(f, "file:{p}"),
        }
    }
}

/// A measured profile: distances (m, increasing) and elevations (m).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    /// Distances along the road, m (increasing).
    pub distance_m: Vec<f64>,
    /// Elevations, m.
    pub elevation_m: Vec<f64>,
}

impl MeasuredProfile {
    /// That the profile covers the front tyre's path from 0 m to `speed_m_s` · `duration_s` (the
    /// rear tyre, a wheelbase behind, sees the first elevation before the start): a profile that
    /// ends early is an error, not a road silently extended flat.
    pub fn check_covers(&self, path: &str, speed_m_s: f64, duration_s: f64) -> Result<()> {
        let (first, last) = match (self.distance_m.first(), self.distance_m.last()) {
            (Some(&f), Some(&l)) => (f, l),
            _ => return Err(Error::Parse(format!("road file {path} has no rows"))),
        };
        let needed = speed_m_s * duration_s;
        if first > 0.0 || last < needed {
            return Err(Error::Parse(format!(
                "road file {path} covers {first} m to {last} m, but the ride needs 0 m to {needed} m \
                 ({speed_m_s} m/s for {duration_s} s, run-in included): give a longer profile, a lower speed or a shorter ride"
            )));
        }
        Ok(())
    }

    /// Linear interpolation, held constant beyond the ends.
    pub fn at(&self, x: f64) -> f64 {
        let d = &self.distance_m;
        match d.partition_point(|&v| v <= x) {
            0 => self.elevation_m[0],
            i if i >= d.len() => self.elevation_m[d.len() - 1],
            i => {
                let f = (x - d[i - 1]) / (d[i] - d[i - 1]);
                self.elevation_m[i - 1] + f * (self.elevation_m[i] - self.elevation_m[i - 1])
            }
        }
    }
}

impl RoadSpec {
    /// The speed the paper uses with a preset, m/s.
    pub fn preset_speed(&self, cfg: &RoadConfig) -> Option<f64> {
        match self {
            RoadSpec::Asphalt => Some(cfg.asphalt.speed_m_s),
            RoadSpec::Paved => Some(cfg.paved.speed_m_s),
            _ => None,
        }
    }

    /// The paper's Gaussian parameters of a preset.
    pub fn gaussian(&self, cfg: &RoadConfig) -> Option<GaussianRoad> {
        match self {
            RoadSpec::Asphalt => Some(cfg.asphalt),
            RoadSpec::Paved => Some(cfg.paved),
            _ => None,
        }
    }

    /// The deterministic elevation at distance `x` (m) for the closed-form roads.
    /// Whether the road is a single event (a shock for ISO 2631-5): a step, bump, haversine or pothole.
    pub fn is_shock(&self) -> bool {
        matches!(
            self,
            RoadSpec::Step { .. }
                | RoadSpec::Bump { .. }
                | RoadSpec::Haversine { .. }
                | RoadSpec::Pothole { .. }
        )
    }

    fn elevation(&self, x: f64, start: f64) -> f64 {
        let local = x - start;
        match *self {
            RoadSpec::Sine { amplitude_m, wavelength_m } => amplitude_m * (2.0 * PI * x / wavelength_m).sin(),
            RoadSpec::Step { height_m } if local >= 0.0 => height_m,
            RoadSpec::Bump { height_m: h, length_m: l } if (0.0..=l).contains(&local) => {
                h * (PI * local / l).sin()
            }
            RoadSpec::Pothole { depth_m: h, length_m: l } if (0.0..=l).contains(&local) => {
                -h * (PI * local / l).sin()
            }
            RoadSpec::Haversine { height_m: h, length_m: l } if (0.0..=l).contains(&local) => {
                h * 0.5 * (1.0 - (2.0 * PI * local / l).cos())
            }
            _ => 0.0,
        }
    }

    /// The road generated as a ride runs, for the Gaussian presets (`None` for the others, which
    /// are sampled whole): the numbers of [`Self::sample`] with the same arguments.
    pub fn stream(
        &self,
        cfg: &RoadConfig,
        speed_m_s: f64,
        wheelbase_m: f64,
        duration_s: f64,
        dt_s: f64,
        seed: u64,
    ) -> Result<Option<GaussianStream>> {
        let Some(g) = self.gaussian(cfg) else { return Ok(None) };
        check_ride(speed_m_s, wheelbase_m, duration_s)?;
        Ok(Some(GaussianStream {
            roughness_1_m: g.roughness_1_m,
            variance_m2: g.variance_m2,
            speed_m_s,
            dt_s,
            seed,
            delay_s: wheelbase_m / speed_m_s,
            independent_rear: cfg.rear == RearInput::Independent,
        }))
    }

    /// Samples the road for a vehicle at `speed_m_s` with wheelbase `wheelbase_m`, from t = 0 to
    /// `duration_s` at step `dt_s`. `profile` is the loaded measured profile for `file:`;
    /// random roads use `seed` (stream 0 front, stream 1 an independent rear).
    #[allow(clippy::too_many_arguments)]
    pub fn sample(
        &self,
        cfg: &RoadConfig,
        speed_m_s: f64,
        wheelbase_m: f64,
        duration_s: f64,
        dt_s: f64,
        seed: u64,
        profile: Option<&MeasuredProfile>,
    ) -> Result<RoadSignal> {
        check_ride(speed_m_s, wheelbase_m, duration_s)?;
        let delay = wheelbase_m / speed_m_s;
        let independent = cfg.rear == RearInput::Independent;
        let t0 = if independent { 0.0 } else { -delay };
        let n = ((duration_s - t0) / dt_s).ceil() as usize + 2;
        let times = |k: usize| t0 + k as f64 * dt_s;
        let generate = |stream: u64| -> Result<Vec<f64>> {
            Ok(match self {
                RoadSpec::Asphalt | RoadSpec::Paved => {
                    let g = self.gaussian(cfg).ok_or_else(|| Error::Numerical("preset".into()))?;
                    gaussian::sample(
                        g.roughness_1_m,
                        g.variance_m2,
                        speed_m_s,
                        dt_s,
                        n,
                        &mut gaussian::rng(seed, stream),
                    )
                }
                RoadSpec::Iso8608(c) => iso8608::synthesise(
                    iso8608::class_gd_n0(*c)?,
                    cfg.iso8608_n_min_cycles_m,
                    cfg.iso8608_n_max_cycles_m,
                    speed_m_s * dt_s,
                    n,
                    &mut gaussian::rng(seed, stream),
                )?,
                RoadSpec::File(path) => {
                    let p =
                        profile.ok_or_else(|| Error::Parse(format!("road file {path} was not loaded")))?;
                    p.check_covers(path, speed_m_s, duration_s)?;
                    (0..n).map(|k| p.at(speed_m_s * times(k))).collect()
                }
                _ => (0..n).map(|k| self.elevation(speed_m_s * times(k), cfg.event_start_m)).collect(),
            })
        };
        let front = generate(0)?;
        let rear = if independent {
            let r = match self {
                RoadSpec::Asphalt | RoadSpec::Paved | RoadSpec::Iso8608(_) => generate(1)?,
                _ => front.clone(),
            };
            Some(r)
        } else {
            None
        };
        Ok(RoadSignal::new(t0, dt_s, front, rear, delay))
    }
}

/// The ride a road is made for: a positive speed and duration, a finite wheelbase.
fn check_ride(speed_m_s: f64, wheelbase_m: f64, duration_s: f64) -> Result<()> {
    require_positive("ride.speed_m_s", speed_m_s)?;
    require_positive("ride.duration_s", duration_s)?;
    require_finite("wheelbase", wheelbase_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_kind_and_rejects_nonsense() {
        for s in [
            "asphalt",
            "paved",
            "iso8608:C",
            "sine:0.01:5",
            "step:0.02",
            "bump:0.05:0.5",
            "haversine:0.05:1",
            "pothole:0.03:0.4",
            "file:x.csv",
        ] {
            let r: RoadSpec = s.parse().unwrap();
            assert_eq!(r.to_string(), s);
        }
        for s in ["gravel", "iso8608:Z", "bump:0.05", "bump:0.05:-1", "sine:a:1", "asphalt:3"] {
            let e = s.parse::<RoadSpec>().unwrap_err().to_string();
            assert!(e.contains(&format!("\"{s}\"")), "{e}");
        }
    }

    #[test]
    fn the_rear_sees_the_front_delayed() {
        let cfg = RoadConfig::default();
        let sig = RoadSpec::Asphalt.sample(&cfg, 20.0, 3.95, 10.0, 1e-3, 3, None).unwrap();
        let delay = 3.95 / 20.0;
        for t in [1.0, 2.5, 7.3] {
            let a = sig.at(t);
            let b = sig.at(t - delay);
            assert!((a.rear_m - b.front_m).abs() < 1e-15);
        }
    }

    #[test]
    fn a_bump_arrives_at_its_distance() {
        let cfg = RoadConfig::default();
        let spec: RoadSpec = "bump:0.05:0.5".parse().unwrap();
        let sig = spec.sample(&cfg, 10.0, 3.95, 3.0, 1e-3, 0, None).unwrap();
        assert_eq!(sig.at(0.49).front_m, 0.0);
        assert!((sig.at(0.5125).front_m - 0.05 * (PI * 0.125 / 0.5).sin()).abs() < 1e-4);
        assert!((sig.at(0.525).front_m - 0.05).abs() < 1e-6);
        assert_eq!(sig.at(0.6).front_m, 0.0);
    }

    #[test]
    fn measured_profile_interpolates() {
        let p = MeasuredProfile { distance_m: vec![0.0, 1.0, 3.0], elevation_m: vec![0.0, 0.1, -0.1] };
        assert!((p.at(0.5) - 0.05).abs() < 1e-12);
        assert!((p.at(2.0) - 0.0).abs() < 1e-12);
        assert_eq!(p.at(10.0), -0.1);
        assert_eq!(p.at(-1.0), 0.0);
    }
}
