//! Ride comfort and health per ISO 2631-1:1997 and ISO 2631-5:2018, daily exposure per EU
//! 2002/44/EC, and the withdrawn ISO 2631 (1974/1985) boundaries that the paper uses. Works on any uniformly sampled acceleration, measured or simulated.

pub mod assess;
mod biquad;
mod end_stops;
pub mod exposure;
pub mod fdp;
mod lane_metrics;
pub mod metrics;
mod ride_metrics;
mod running;
pub mod spine;
pub mod weighting;

pub use assess::{assess, AssessOptions, Assessment, Axis};
pub use end_stops::{EndStopMetrics, EndStopTally};
pub use exposure::{
    daily_exposure_a8, EuExposure, HoursToValues, PartialExposure, Zone, EU_ACTION_AW_M_S2, EU_ACTION_VDV,
    EU_LIMIT_AW_M_S2, EU_LIMIT_VDV,
};
pub use lane_metrics::{LaneMetrics, LaneSample, RideScore};
pub use metrics::{
    analysis_psd, aw_from_psd, band_rms, comfort_reaction, evaluate, evaluate_by, vibration_total_value,
    AxisFactors, BandLevel,
};
pub use ride_metrics::{
    CommandMetrics, CushionMetrics, FdpPsdCheck, FloorMetrics, HeadMetrics, RideMetrics, RideMetricsConfig,
    RideMetricsReport, RideSample, RideSpineDose, TravelMetrics,
};
pub use running::{ComfortReport, RunningComfort, CREST_FACTOR_BASIC_LIMIT, MAX_ACCEL_M_S2};
pub use spine::{Sex, SpineDose, SpinePerson};
pub use weighting::{
    nominal_third_octaves, time_domain_filter, weight_in_frequency_domain, weight_signal, Weighting,
    WeightingFilter, WeightingMethod,
};
