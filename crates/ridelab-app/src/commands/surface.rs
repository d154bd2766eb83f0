//! `surface`: the sliding surface designed from poles and any C analysed (Eqs. 14-17).

use crate::error::{Error, Result};
use crate::input::Input;
use crate::params::{DESIGN_SURFACE, DRIVER_MASS, POLES, SURFACE_C};
use nalgebra::Vector4;
use ridelab::experiments::surface::{self, SurfaceReport as SurfaceResult};
use serde::Serialize;

/// The sliding surface S = C·X: designed for `poles`, and `c` analysed and used.
#[derive(Debug, Clone, Default)]
pub struct Surface {
    /// The desired sliding poles, 1/s, `"-10+10i,-10-10i,-60"` (`control.smc.poles`).
    pub poles: Option<String>,
    /// A surface gradient c1..c4 to analyse and use.
    pub c: Option<Vec<f64>>,
    /// The designed C instead of the printed one (`control.smc.surface = "designed"`).
    pub design_surface: bool,
    /// The actual driver mass, kg, for the poles at that mass.
    pub driver_mass_kg: Option<f64>,
}

/// The designed and printed surfaces and their poles, serialised as they are.
#[derive(Serialize)]
#[serde(transparent)]
pub struct SurfaceReport {
    /// The experiment's result.
    pub result: SurfaceResult,
}

impl Surface {
    /// Runs the request on `input`.
    pub fn run(&self, input: &Input) -> Result<SurfaceReport> {
        let poles = self.poles.as_deref().map(|p| {
            let quoted: Vec<String> = p.split(',').map(|s| format!("{:?}", s.trim())).collect();
            format!("[{}]", quoted.join(", "))
        });
        let p = input.prepare(|s| {
            s.param(&POLES, poles)
                .param(&DESIGN_SURFACE, self.design_surface.then_some("designed"))
                .param(&DRIVER_MASS, self.driver_mass_kg);
        })?;
        let c = match &self.c {
            None => None,
            Some(v) if v.len() == 4 && v.iter().all(|x| x.is_finite()) => {
                Some(Vector4::new(v[0], v[1], v[2], v[3]))
            }
            Some(v) => {
                let given: Vec<String> = v.iter().map(f64::to_string).collect();
                return Err(Error::Input(format!(
                    "{} must be 4 finite numbers c1,c2,c3,c4, got \"{}\"",
                    SURFACE_C.name(input.caller()),
                    given.join(",")
                )));
            }
        };
        Ok(SurfaceReport { result: surface::run(&p.system, c)? })
    }
}
