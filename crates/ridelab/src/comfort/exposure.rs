//! Daily exposure over a working day of one or more partial exposures: A(8) and the daily VDV
//! against the exposure action and limit values of EU Directive 2002/44/EC (Art. 3), and the
//! health guidance caution zone of ISO 2631-1:1997 Annex B.

use crate::error::{require_positive, Error, Result};
use serde::Serialize;

/// EU 2002/44/EC whole-body exposure action value A(8), m/s².
pub const EU_ACTION_AW_M_S2: f64 = 0.5;
/// EU 2002/44/EC whole-body exposure limit value A(8), m/s².
pub const EU_LIMIT_AW_M_S2: f64 = 1.15;
/// EU 2002/44/EC whole-body action value as VDV, m/s^1.75.
pub const EU_ACTION_VDV: f64 = 9.1;
/// EU 2002/44/EC whole-body limit value as VDV, m/s^1.75.
pub const EU_LIMIT_VDV: f64 = 21.0;
/// The health guidance caution zone of ISO 2631-1:1997 Annex B, Eq. (B.1), for 8 h: a_w, m/s²
/// (a_w·T^½ is constant along its boundaries, so A(8) is compared with the 8 h values).
pub const HGCZ_A8_M_S2: (f64, f64) = (0.45, 0.9);
/// The caution zone of Annex B, Eq. (B.2), as VDV, m/s^1.75.
pub const HGCZ_VDV_M_S175: (f64, f64) = (8.5, 17.0);

/// Daily exposure A(8) = a_w·√(T/8 h), m/s².
pub fn daily_exposure_a8(aw_m_s2: f64, exposure_h: f64) -> f64 {
    aw_m_s2 * (exposure_h / 8.0).sqrt()
}

/// One part of a working day: what was measured, and for how long the person is exposed to it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PartialExposure {
    /// a_w with the health factor of its axis (ISO 2631-1 7.2.3), m/s².
    pub aw_m_s2: f64,
    /// VDV over the measurement, with the same factor, m/s^1.75.
    pub vdv_m_s175: f64,
    /// Length of the measurement, s.
    pub measured_s: f64,
    /// Daily exposure to it, h.
    pub exposure_h: f64,
}

impl PartialExposure {
    /// The VDV of the whole exposure: VDV·(T/t_meas)^¼ (ISO 2631-1 Annex B.3).
    pub fn vdv_exposure_m_s175(&self) -> f64 {
        self.vdv_m_s175 * (self.exposure_h * 3600.0 / self.measured_s).powf(0.25)
    }

    /// Hours of this exposure until A(8) reaches `a8_m_s2`: 8 h·(A/a_w)².
    pub fn hours_to_a8(&self, a8_m_s2: f64) -> f64 {
        8.0 * (a8_m_s2 / self.aw_m_s2).powi(2)
    }

    /// Hours of this exposure until the daily VDV reaches `vdv_m_s175`: t_meas·(VDV/VDV_meas)⁴.
    pub fn hours_to_vdv(&self, vdv_m_s175: f64) -> f64 {
        self.measured_s / 3600.0 * (vdv_m_s175 / self.vdv_m_s175).powi(4)
    }
}

/// Where a day falls against the health guidance caution zone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Zone {
    /// Below the zone: health effects not clearly documented.
    Below,
    /// Within it: caution with respect to potential health risks.
    Within,
    /// Above it: health risks likely.
    Above,
}

impl Zone {
    fn of(value: f64, (lo, hi): (f64, f64)) -> Self {
        if value < lo {
            Zone::Below
        } else if value <= hi {
            Zone::Within
        } else {
            Zone::Above
        }
    }
}

/// A working day against EU 2002/44/EC and ISO 2631-1 Annex B.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EuExposure {
    /// Daily exposure, h (the sum of the parts).
    pub exposure_h: f64,
    /// A(8) = (Σ a_wi²·T_i / 8 h)^½, m/s².
    pub a8_m_s2: f64,
    /// The A(8) action value, m/s².
    pub action_value_m_s2: f64,
    /// The A(8) limit value, m/s².
    pub limit_value_m_s2: f64,
    /// A(8) above the action value.
    pub above_action: bool,
    /// A(8) above the limit value.
    pub above_limit: bool,
    /// The daily VDV (Σ VDV_i⁴)^¼ of the parts' exposures, m/s^1.75.
    pub vdv_day_m_s175: f64,
    /// The VDV action value, m/s^1.75.
    pub vdv_action_value_m_s175: f64,
    /// The VDV limit value, m/s^1.75.
    pub vdv_limit_value_m_s175: f64,
    /// The daily VDV above the action value.
    pub vdv_above_action: bool,
    /// The daily VDV above the limit value.
    pub vdv_above_limit: bool,
    /// A(8) against the caution zone of Eq. (B.1), 0.45–0.9 m/s² at 8 h.
    pub hgcz: Zone,
    /// The daily VDV against the caution zone of Eq. (B.2), 8.5–17 m/s^1.75.
    pub hgcz_vdv: Zone,
}

impl EuExposure {
    /// The day made of `parts` (at least one).
    pub fn of(parts: &[PartialExposure]) -> Result<Self> {
        if parts.is_empty() {
            return Err(Error::invalid("exposures", "at least one", 0));
        }
        for p in parts {
            require_positive("exposure (h)", p.exposure_h)?;
            require_positive("measurement duration (s)", p.measured_s)?;
        }
        let exposure_h: f64 = parts.iter().map(|p| p.exposure_h).sum();
        let a8 = (parts.iter().map(|p| p.aw_m_s2.powi(2) * p.exposure_h).sum::<f64>() / 8.0).sqrt();
        let vdv = parts.iter().map(|p| p.vdv_exposure_m_s175().powi(4)).sum::<f64>().powf(0.25);
        Ok(Self {
            exposure_h,
            a8_m_s2: a8,
            action_value_m_s2: EU_ACTION_AW_M_S2,
            limit_value_m_s2: EU_LIMIT_AW_M_S2,
            above_action: a8 > EU_ACTION_AW_M_S2,
            above_limit: a8 > EU_LIMIT_AW_M_S2,
            vdv_day_m_s175: vdv,
            vdv_action_value_m_s175: EU_ACTION_VDV,
            vdv_limit_value_m_s175: EU_LIMIT_VDV,
            vdv_above_action: vdv > EU_ACTION_VDV,
            vdv_above_limit: vdv > EU_LIMIT_VDV,
            hgcz: Zone::of(a8, HGCZ_A8_M_S2),
            hgcz_vdv: Zone::of(vdv, HGCZ_VDV_M_S175),
        })
    }
}

/// How long a ride's vibration may last before a value of the Directive is reached.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HoursToValues {
    /// Until A(8) reaches the action value, h.
    pub a8_action_h: f64,
    /// Until A(8) reaches the limit value, h.
    pub a8_limit_h: f64,
    /// Until the daily VDV reaches the action value, h.
    pub vdv_action_h: f64,
    /// Until the daily VDV reaches the limit value, h.
    pub vdv_limit_h: f64,
}

impl HoursToValues {
    /// For a vertical a_w (m/s²) and VDV (m/s^1.75) measured over `measured_s`.
    pub fn new(aw_m_s2: f64, vdv_m_s175: f64, measured_s: f64) -> Self {
        let p = PartialExposure { aw_m_s2, vdv_m_s175, measured_s, exposure_h: 8.0 };
        Self {
            a8_action_h: p.hours_to_a8(EU_ACTION_AW_M_S2),
            a8_limit_h: p.hours_to_a8(EU_LIMIT_AW_M_S2),
            vdv_action_h: p.hours_to_vdv(EU_ACTION_VDV),
            vdv_limit_h: p.hours_to_vdv(EU_LIMIT_VDV),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn part(aw: f64, vdv: f64, measured_s: f64, h: f64) -> PartialExposure {
        PartialExposure { aw_m_s2: aw, vdv_m_s175: vdv, measured_s, exposure_h: h }
    }

    #[test]
    fn one_part_of_eight_hours_is_its_own_a8_and_parts_add_in_energy_and_fourth_power() {
        let one = EuExposure::of(&[part(0.6, 5.0, 3600.0, 8.0)]).unwrap();
        assert!((one.a8_m_s2 - 0.6).abs() < 1e-12);
        assert!((one.vdv_day_m_s175 - 5.0 * 8f64.powf(0.25)).abs() < 1e-12);
        assert!(one.above_action && !one.above_limit && one.hgcz == Zone::Within);
        // 2 h at 1.2 and 6 h at 0.4: A(8)² = (1.44·2 + 0.16·6)/8 = 0.48.
        let day = EuExposure::of(&[part(1.2, 10.0, 600.0, 2.0), part(0.4, 4.0, 600.0, 6.0)]).unwrap();
        assert!((day.a8_m_s2 - 0.48f64.sqrt()).abs() < 1e-12);
        let vdv = (10f64.powi(4) * 12.0 + 4f64.powi(4) * 36.0).powf(0.25);
        assert!((day.vdv_day_m_s175 - vdv).abs() < 1e-9);
        assert_eq!(day.exposure_h, 8.0);
        assert!(day.vdv_above_action && !day.vdv_above_limit);
        assert_eq!(day.hgcz_vdv, Zone::Above);
    }

    #[test]
    fn the_hours_to_a_value_give_that_value_when_worked() {
        let h = HoursToValues::new(0.7, 6.0, 1000.0);
        let at = |hours: f64| EuExposure::of(&[part(0.7, 6.0, 1000.0, hours)]).unwrap();
        assert!((at(h.a8_action_h).a8_m_s2 - EU_ACTION_AW_M_S2).abs() < 1e-12);
        assert!((at(h.a8_limit_h).a8_m_s2 - EU_LIMIT_AW_M_S2).abs() < 1e-12);
        assert!((at(h.vdv_action_h).vdv_day_m_s175 - EU_ACTION_VDV).abs() < 1e-9);
        assert!((at(h.vdv_limit_h).vdv_day_m_s175 - EU_LIMIT_VDV).abs() < 1e-9);
    }

    #[test]
    fn a8_scales_with_the_root_of_the_hours() {
        assert!((daily_exposure_a8(1.0, 2.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn zero_hours_are_refused() {
        assert!(EuExposure::of(&[part(0.5, 1.0, 10.0, 0.0)]).unwrap_err().to_string().contains("exposure"));
        assert!(EuExposure::of(&[]).is_err());
    }
}
