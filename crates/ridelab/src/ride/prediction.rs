//! The frequency-domain check of a ride: the passive linear seat's cushion r.m.s. on the paper's
//! Gaussian roads.

use super::config::RideConfig;
use crate::damper::LinearDamper;
use crate::error::Result;
use crate::linear;
use crate::occupant::Occupant;
use crate::road::{gaussian, RearInput, RoadInput, RoadSignal};
use crate::sim::{MountedStateOf, SeatOn, StateVector, TruckOnRoad};
use crate::system::System;
use nalgebra::Complex;

/// The state of a seat with occupant `O` on the truck on a sampled road.
type TruckSeatState<'a, O> = MountedStateOf<TruckOnRoad<&'a RoadSignal>, O>;

/// The passive (field-off, linear) seat's cushion-acceleration r.m.s. predicted in the frequency
/// domain for the paper's Gaussian roads: ∫|H(f)|²·G_road(f) df, H the transfer from the front
/// road input (the rear delayed) to q̈2. `None` for other roads.
pub fn passive_cushion_rms_prediction(system: &System, cfg: &RideConfig) -> Result<Option<f64>> {
    let (spec, v) = cfg.road_and_speed(&system.roads)?;
    let Some(g) = spec.gaussian(&system.roads) else { return Ok(None) };
    let still = RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
    crate::with_seat!(system, |seat| {
        let plant =
            SeatOn { base: TruckOnRoad { truck: system.truck, road: &still }, seat: seat.linearised() };
        predict_cushion_rms(system, &plant, g, v).map(Some)
    })
}

/// The prediction of [`passive_cushion_rms_prediction`] on the linear `plant`.
fn predict_cushion_rms<O: Occupant + Clone>(
    system: &System,
    plant: &SeatOn<TruckOnRoad<&RoadSignal>, LinearDamper, O>,
    g: crate::road::GaussianRoad,
    v: f64,
) -> Result<f64> {
    let a = plant.state_matrix(&RoadInput::default());
    let bf = plant.input_column(&RoadInput { front_m: 1.0, rear_m: 0.0 });
    let br = plant.input_column(&RoadInput { front_m: 0.0, rear_m: 1.0 });
    // The cushion acceleration is linear in (s, road): its row from the state and the derivative
    // of each unit state, and its feed-through from the derivative of each unit road input.
    let n = a.nrows();
    let cushion = |s: &[f64], ds: &[f64]| {
        let (s, ds): (TruckSeatState<'_, O>, TruckSeatState<'_, O>) =
            (StateVector::read_from(s), StateVector::read_from(ds));
        plant.seat.cushion_accel(&s.seat, &ds.seat)
    };
    let unit = |j: usize| (0..n).map(|i| if i == j { 1.0 } else { 0.0 }).collect::<Vec<f64>>();
    let zero = vec![0.0; n];
    let c_row: Vec<f64> = (0..n).map(|j| cushion(&unit(j), a.column(j).as_slice())).collect();
    let (df, dr) = (cushion(&zero, &bf), cushion(&zero, &br));
    let reduced = linear::HessenbergResponse::new(&a);
    let (c_red, bf_red, br_red) =
        (reduced.reduce_output(&c_row), reduced.reduce_input(&bf), reduced.reduce_input(&br));
    let delay = (system.truck.config.a_m + system.truck.config.b_m) / v;
    let independent = system.roads.rear == RearInput::Independent;
    let fmax = 0.5 / system.dt_s;
    let points = 20_000;
    let mut ms = 0.0;
    let mut prev: Option<(f64, f64)> = None;
    let mut work = Vec::new();
    for i in 0..=points {
        let f = 1e-3 * (fmax / 1e-3f64).powf(i as f64 / points as f64);
        let w = 2.0 * std::f64::consts::PI * f;
        let s = Complex::new(0.0, w);
        let hf = reduced.transfer(s, &c_red, &bf_red, &mut work)? + df;
        let hr = reduced.transfer(s, &c_red, &br_red, &mut work)? + dr;
        let gr = gaussian::psd(g.roughness_1_m, g.variance_m2, v, f);
        let h2 = if independent {
            hf.norm_sqr() + hr.norm_sqr()
        } else {
            (hf + hr * Complex::from_polar(1.0, -w * delay)).norm_sqr()
        };
        let y = h2 * gr;
        if let Some((f0, y0)) = prev {
            ms += 0.5 * (y + y0) * (f - f0);
        }
        prev = Some((f, y));
    }
    Ok(ms.sqrt())
}
