//! What a ride reports: its summary (the metrics of the comfort sink, the road as driven, the
//! damper's command), the cushion PSD and the decimated time histories.

use super::config::RideConfig;
use crate::comfort::{
    CushionMetrics, FdpPsdCheck, FloorMetrics, HeadMetrics, HoursToValues, RideMetricsConfig,
    RideMetricsReport, RideSpineDose, TravelMetrics,
};
use crate::road::{RoadConfig, RoadSpec};
use crate::signal::Psd;
use crate::signals::Signal;
use serde::Serialize;

/// The damper command's statistics, named after the damper's command signal: in a summary
/// `"field": {"rms_kv_mm", "mean_kv_mm", "saturated_fraction"}` for the ER damper,
/// `"coil_voltage": {"rms_v", "mean_v", …}` for an MR damper.
#[derive(Debug, Clone, Copy)]
pub struct CommandMetrics {
    /// The damper's command signal.
    pub signal: &'static Signal,
    /// r.m.s. of the applied command, in its unit.
    pub rms: f64,
    /// Mean of the applied command, in its unit.
    pub mean: f64,
    /// Fraction of samples at which the demand saturated the command.
    pub saturated_fraction: f64,
}

impl Serialize for CommandMetrics {
    /// One entry, `{quantity: {rms_unit, mean_unit, saturated_fraction}}`, flattened into the
    /// summary.
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let (quantity, unit) = self.signal.quantity_and_unit();
        let inner: std::collections::BTreeMap<String, f64> = [
            (format!("rms_{unit}"), self.rms),
            (format!("mean_{unit}"), self.mean),
            ("saturated_fraction".to_string(), self.saturated_fraction),
        ]
        .into();
        let mut m = s.serialize_map(Some(1))?;
        m.serialize_entry(quantity, &inner)?;
        m.end()
    }
}

/// The road as driven.
#[derive(Debug, Clone, Serialize)]
pub struct RoadMetrics {
    /// The road as given (`asphalt`, `iso8608:C`, …).
    pub spec: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Variance of the front profile over the evaluated time, m².
    pub sample_variance_m2: f64,
    /// σ² of the paper's Gaussian road, where it applies, m².
    pub expected_variance_m2: Option<f64>,
}

/// Summary of one ride.
#[derive(Debug, Clone, Serialize)]
pub struct RideSummary {
    /// The controller's name.
    pub controller: String,
    /// The occupant's mass, kg.
    pub driver_mass_kg: f64,
    /// Evaluated time, s.
    pub duration_s: f64,
    /// Seed of the road.
    pub seed: u64,
    /// The cushion.
    pub cushion: CushionMetrics,
    /// The cabin floor under the seat.
    pub floor: FloorMetrics,
    /// SEAT = a_w(cushion)/a_w(floor) (ISO 10326-1).
    pub seat_effective_amplitude_transmissibility: f64,
    /// The suspension travel.
    pub travel: TravelMetrics,
    /// The applied command (`field` for the ER damper, `coil_voltage` for MR).
    #[serde(flatten)]
    pub command: CommandMetrics,
    /// The occupant's head, for occupants that have one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head: Option<HeadMetrics>,
    /// The road.
    pub road: RoadMetrics,
    /// The cushion PSD against the FDP boundary.
    pub fdp_1h: FdpPsdCheck,
    /// Hours a day of this ride until the EU 2002/44/EC action and limit values are reached.
    pub hours_to: HoursToValues,
    /// ISO 2631-5 of the cushion, on roads with shocks (`step:`, `bump:`, `haversine:`, `pothole:`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iso2631_5: Option<RideSpineDose>,
}

/// Decimated time histories (columns named by [`signals`](crate::signals)).
#[derive(Debug, Clone, Default)]
pub struct RideHistory {
    /// s, from the end of the run-in.
    pub time_s: Vec<f64>,
    /// m.
    pub road_front_m: Vec<f64>,
    /// m.
    pub floor_m: Vec<f64>,
    /// m.
    pub q2_m: Vec<f64>,
    /// m.
    pub travel_m: Vec<f64>,
    /// m/s².
    pub cushion_accel_m_s2: Vec<f64>,
    /// m/s².
    pub floor_accel_m_s2: Vec<f64>,
    /// The damper's command, in its unit.
    pub command: Vec<f64>,
    /// The name of the damper's command signal (`field_kv_mm` for ER).
    pub command_signal: &'static str,
}

impl RideHistory {
    /// Empty histories of the command `command_signal` with room for `rows` rows each, so that
    /// the ride loop never grows them.
    pub fn with_capacity(command_signal: &'static str, rows: usize) -> Self {
        let col = || Vec::with_capacity(rows);
        Self {
            time_s: col(),
            road_front_m: col(),
            floor_m: col(),
            q2_m: col(),
            travel_m: col(),
            cushion_accel_m_s2: col(),
            floor_accel_m_s2: col(),
            command: col(),
            command_signal,
        }
    }

    /// The columns under their signal names ([`signals`](crate::signals)), in CSV order.
    pub fn columns(&self) -> [(&'static str, &[f64]); 8] {
        use crate::signals as sig;
        [
            (sig::TIME_S.name, &self.time_s),
            (sig::ROAD_FRONT_M.name, &self.road_front_m),
            (sig::FLOOR_M.name, &self.floor_m),
            (sig::Q2_M.name, &self.q2_m),
            (sig::TRAVEL_M.name, &self.travel_m),
            (sig::CUSHION_ACCEL_M_S2.name, &self.cushion_accel_m_s2),
            (sig::FLOOR_ACCEL_M_S2.name, &self.floor_accel_m_s2),
            (self.command_signal, &self.command),
        ]
    }
}

/// A ride: the summary, the cushion PSD and the histories.
#[derive(Debug, Clone)]
pub struct RideResult {
    /// The summary.
    pub summary: RideSummary,
    /// The cushion acceleration's PSD, (m/s²)²/Hz.
    pub cushion_psd: Psd,
    /// Decimated histories, when asked.
    pub history: Option<RideHistory>,
}

/// The comfort sink's settings for a ride at step `dt_s` on a seat whose end-stop buffers (if
/// modelled) begin at `end_stop_gap_m`.
pub fn metrics_config(cfg: &RideConfig, dt_s: f64, end_stop_gap_m: Option<f64>) -> RideMetricsConfig {
    RideMetricsConfig {
        dt_s,
        travel_limit_m: cfg.travel_limit_m,
        end_stop_gap_m,
        psd_segment: cfg.psd_segment,
        fdp_exposure_h: cfg.fdp_exposure_h,
        fdp_psd_conversion: cfg.fdp_psd_conversion,
        spine_dose: cfg.road.parse::<RoadSpec>().is_ok_and(|r| r.is_shock()),
        weighting_method: cfg.weighting_method,
    }
}

/// The summary of a ride from the comfort sink's report; `command` is the damper's command
/// signal.
#[allow(clippy::too_many_arguments)]
pub fn summarize(
    controller: &str,
    driver_mass_kg: f64,
    cfg: &RideConfig,
    roads: &RoadConfig,
    spec: &RoadSpec,
    speed_m_s: f64,
    command: &'static Signal,
    m: &RideMetricsReport,
) -> RideSummary {
    RideSummary {
        controller: controller.to_string(),
        driver_mass_kg,
        duration_s: cfg.duration_s,
        seed: cfg.seed,
        cushion: m.cushion,
        floor: m.floor,
        seat_effective_amplitude_transmissibility: m.seat_effective_amplitude_transmissibility,
        travel: m.travel,
        command: CommandMetrics {
            signal: command,
            rms: m.command.rms,
            mean: m.command.mean,
            saturated_fraction: m.command.saturated_fraction,
        },
        head: m.head,
        road: RoadMetrics {
            spec: spec.to_string(),
            speed_m_s,
            sample_variance_m2: m.road_variance_m2,
            expected_variance_m2: spec.gaussian(roads).map(|g| g.variance_m2),
        },
        fdp_1h: m.fdp,
        hours_to: m.hours_to,
        iso2631_5: m.iso2631_5.clone(),
    }
}
