//! The suspension spring, `[seat.spring]`: the paper's linear k_s (the default) or an air
//! spring, by name from the list below (see [`crate::registry`]).

use crate::error::{require_positive, Error, Result};
use serde::{Deserialize, Serialize};

/// The list of built-in springs, handed to the registry's macro `$callback` with `$args`.
#[doc(hidden)]
#[macro_export]
macro_rules! spring_models {
    ($callback:ident ! $args:tt) => {
        $crate::$callback! { $args
            /// The paper's linear spring k_s (`seat.ks_n_m`), the default.
            Linear = "linear" => $crate::seat::LinearSpring, $crate::seat::LinearSpring::build;
            /// An air spring on a levelling valve: the polytropic law about the ride height.
            Air = "air" => $crate::seat::AirSpring, $crate::seat::AirSpring::build;
        }
    };
}

spring_models!(__names!(
    /// The springs by name (`seat.spring.model`).
    kind SpringModel ("seat.spring.model"), default Linear;
));

spring_models!(__built!(
    /// A built spring of any model.
    any AnySpring of SpringModel: Debug, Clone, Copy, PartialEq;
    /// The spring `kind` of `[seat.spring]` (errors name the key).
    build from SpringInputs<'_>;
));

/// A suspension spring between the floor and the seat frame.
pub trait Spring {
    /// Its force on the floor at the travel `x_m` = q1 − q0 (m), N: the frame feels −F, so a
    /// spring that restores has F of the sign of x.
    fn force_n(&self, x_m: f64) -> f64;
    /// Its small-amplitude stiffness dF/dx at x = 0, N/m: what `modes`, the LQR and the
    /// sliding-mode controller's model take.
    fn stiffness_n_m(&self) -> f64;
    /// The same spring carrying `mass_kg` (the seat frame and its load) at its ride height.
    fn carrying(&self, mass_kg: f64) -> Self;
}

/// Scenario section `seat.spring`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpringConfig {
    /// `linear` (k_s, `seat.ks_n_m`, the paper's; default) or `air` (replaces k_s).
    pub model: SpringModel,
    /// A, the air spring's effective area, m².
    pub effective_area_m2: f64,
    /// V0, its volume at the ride height (bellows plus reservoir), m³.
    pub volume_m3: f64,
    /// n, the polytropic index, in [1.0 (isothermal), 1.4 (adiabatic)].
    pub polytropic_index: f64,
    /// p_atm, the ambient pressure, Pa.
    pub atmospheric_pa: f64,
}

impl Default for SpringConfig {
    /// The linear spring. The air keys: A = 0.005 m², V0 = 1.23 L (about the paper's k_s at
    /// 20 + 50 kg), n = 1.3, p_atm = 101325 Pa.
    fn default() -> Self {
        Self {
            model: SpringModel::Linear,
            effective_area_m2: 0.005,
            volume_m3: 1.23e-3,
            polytropic_index: 1.3,
            atmospheric_pa: 101_325.0,
        }
    }
}

impl SpringConfig {
    /// Checks the section; `p` is its scenario name (`seat.spring`).
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.effective_area_m2"), self.effective_area_m2)?;
        require_positive(&format!("{p}.volume_m3"), self.volume_m3)?;
        require_positive(&format!("{p}.atmospheric_pa"), self.atmospheric_pa)?;
        let n = self.polytropic_index;
        if !(1.0..=1.4).contains(&n) {
            return Err(Error::invalid(format!("{p}.polytropic_index"), "in [1.0, 1.4]", n));
        }
        Ok(())
    }
}

/// What a built-in spring is built from: its section, k_s and the mass it carries.
#[derive(Debug, Clone, Copy)]
pub struct SpringInputs<'a> {
    /// `[seat.spring]`.
    pub config: &'a SpringConfig,
    /// k_s, N/m (`seat.ks_n_m`).
    pub ks_n_m: f64,
    /// The seat frame and its load, kg (m1 + the driver or the test mass).
    pub carried_mass_kg: f64,
}

/// Evaluates `$body` with `$s` bound to the concrete spring inside an [`AnySpring`].
macro_rules! with_spring {
    ($spring:expr, |$s:ident| $body:expr) => {
        spring_models!(__dispatch!($spring, seat::AnySpring, |$s| $body))
    };
}

/// `match $value { AnySpring::V(s) => AnySpring::V($body), … }`: the same model, changed.
macro_rules! map_spring {
    ($value:expr, |$s:ident| $body:expr) => {
        spring_models!(__map!($value, seat::AnySpring, |$s| $body))
    };
}

impl AnySpring {
    /// The spring's force on the floor at the travel `x_m` (m), N.
    #[inline(always)]
    pub fn force_n(&self, x_m: f64) -> f64 {
        with_spring!(self, |s| s.force_n(x_m))
    }
    /// Its small-amplitude stiffness, N/m.
    pub fn stiffness_n_m(&self) -> f64 {
        with_spring!(self, |s| s.stiffness_n_m())
    }
    /// The same spring carrying `mass_kg`.
    pub fn carrying(&self, mass_kg: f64) -> Self {
        map_spring!(*self, |s| s.carrying(mass_kg))
    }
}
