//! Linear modal analysis of the seat and the truck (`ridelab modes`).

use crate::error::Result;
use crate::linear::{self, Mode, Peak};
use crate::seat::LinearSeat;
use crate::sim::max_stable_step;
use crate::system::System;
use crate::truck::{self, Coupling, Truck, TruckConfig};
use nalgebra::DMatrix;
use serde::Serialize;
use std::f64::consts::PI;

/// The natural frequency the paper reports for the uncontrolled seat (Section 4.2), Hz.
pub const PAPER_SEAT_NATURAL_FREQ_HZ: f64 = 1.6;

/// Modes of the seat suspension with the field off.
#[derive(Debug, Clone, Serialize)]
pub struct SeatModes {
    /// The driver mass analysed, kg.
    pub driver_mass_kg: f64,
    /// √eig(M⁻¹K)/2π with the floor fixed, Hz, ascending.
    pub undamped_freqs_hz: Vec<f64>,
    /// Eigenvalues of A (Eq. 10), field off.
    pub modes: Vec<Mode>,
    /// The peak of the passive displacement transmissibility |q2/q0|.
    pub transmissibility_peak: Peak,
    /// √(k1/(m1 + m2))/2π: the seat with a rigid cushion, Hz.
    pub rigid_cushion_freq_hz: f64,
    /// What the paper says (1.6 Hz).
    pub paper_natural_freq_hz: f64,
}

/// Modes of the truck.
#[derive(Debug, Clone, Serialize)]
pub struct TruckModes {
    /// How the cabin and seat load what carries them.
    pub coupling: Coupling,
    /// √eig(M⁻¹K)/2π, Hz, ascending.
    pub undamped_freqs_hz: Vec<f64>,
    /// Eigenvalues of the 12-state system.
    pub modes: Vec<Mode>,
}

/// Result of `ridelab modes`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// The seat with the actual driver mass.
    pub seat: SeatModes,
    /// The truck with the coupling of the scenario.
    pub truck: TruckModes,
    /// The truck with two-way coupling, for comparison with the printed one-way model.
    pub truck_two_way: TruckModes,
    /// The largest stable RK4 step of the coupled truck + seat, s.
    pub max_stable_dt_s: f64,
    /// The step in use, s.
    pub dt_s: f64,
}

fn dmat<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

/// Modal analysis of a seat.
pub fn seat_modes(seat: &LinearSeat) -> Result<SeatModes> {
    let undamped =
        linear::undamped_frequencies_hz(&dmat(&seat.mass_matrix()), &dmat(&seat.stiffness_matrix()))?;
    let peak = linear::peak(0.05, 50.0, |f| seat.transmissibility(f).norm());
    Ok(SeatModes {
        driver_mass_kg: seat.m2,
        undamped_freqs_hz: undamped,
        modes: linear::modes(&dmat(&seat.a_matrix())),
        transmissibility_peak: peak,
        rigid_cushion_freq_hz: (seat.k1 / (seat.m1 + seat.m2)).sqrt() / (2.0 * PI),
        paper_natural_freq_hz: PAPER_SEAT_NATURAL_FREQ_HZ,
    })
}

/// Modal analysis of a truck.
pub fn truck_modes(truck: &TruckConfig) -> Result<TruckModes> {
    Ok(TruckModes {
        coupling: truck.coupling,
        undamped_freqs_hz: linear::undamped_frequencies_hz(
            &dmat(&truck.mass_matrix()),
            &dmat(&truck.stiffness_matrix()),
        )?,
        modes: linear::modes(&truck::state_matrix(&Truck::new(*truck))),
    })
}

/// `ridelab modes`: the seat (actual driver mass), the truck as configured and two-way.
pub fn run(system: &System) -> Result<ModesReport> {
    let two_way = TruckConfig { coupling: Coupling::TwoWay, ..system.truck.config };
    Ok(ModesReport {
        seat: seat_modes(&system.linear_seat())?,
        truck: truck_modes(&system.truck.config)?,
        truck_two_way: truck_modes(&two_way)?,
        max_stable_dt_s: max_stable_step(&linear::eigenvalues(&system.ride_state_matrix())),
        dt_s: system.dt_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn undamped_truck_modes_equal_the_state_matrix_without_damping() {
        // Two independent constructions: M, K assembled from the springs' end points, and the
        // state matrix from Eq. 22 with every damper set to zero.
        for coupling in [Coupling::OneWay, Coupling::TwoWay] {
            let truck = TruckConfig {
                coupling,
                cp1_ns_m: 0.0,
                cp2_ns_m: 0.0,
                cc1_ns_m: 0.0,
                cc2_ns_m: 0.0,
                ..Default::default()
            };
            let m = truck_modes(&truck).unwrap();
            let from_a: Vec<f64> = m.modes.iter().map(|m| m.im / (2.0 * PI)).collect();
            assert_eq!(from_a.len(), 6);
            for (x, y) in from_a.iter().zip(&m.undamped_freqs_hz) {
                assert_relative_eq!(x, y, max_relative = 1e-6);
            }
        }
    }

    #[test]
    fn one_way_cabin_modes_are_those_of_a_cabin_on_a_fixed_body() {
        // With one-way coupling the cabin's own frequencies are those of the cabin on its mounts
        // with the body held: heave-pitch 2-DOF with k_c1, k_c2 at c and d.
        let t = TruckConfig::default();
        let k = nalgebra::Matrix2::new(
            t.kc1_n_m + t.kc2_n_m,
            t.kc1_n_m * t.c_m - t.kc2_n_m * t.d_m,
            t.kc1_n_m * t.c_m - t.kc2_n_m * t.d_m,
            t.kc1_n_m * t.c_m.powi(2) + t.kc2_n_m * t.d_m.powi(2),
        );
        let m = nalgebra::Matrix2::new(t.mc_kg, 0.0, 0.0, t.jc_kg_m2);
        let cab = linear::undamped_frequencies_hz(&dmat(&m), &dmat(&k)).unwrap();
        let all = truck_modes(&t).unwrap().undamped_freqs_hz;
        for f in cab {
            assert!(all.iter().any(|g| (g - f).abs() < 1e-9 * f.max(1.0)), "{f} not in {all:?}");
        }
    }

    #[test]
    fn passive_peak_is_where_the_paper_measured_its_resonance() {
        // Paper, Section 4.2: "the natural frequency of 1.6 Hz without control voltage", read
        // off the measured transmissibility of Fig. 6.
        let r = run(&System::default()).unwrap();
        let peak = r.seat.transmissibility_peak.freq_hz;
        assert!((peak - PAPER_SEAT_NATURAL_FREQ_HZ).abs() < 0.05, "peak at {peak} Hz");
    }

    #[test]
    fn default_step_is_stable() {
        let r = run(&System::default()).unwrap();
        assert!(r.max_stable_dt_s > r.dt_s);
        assert_eq!(r.truck.undamped_freqs_hz.len(), 6);
        assert!(r.seat.undamped_freqs_hz[0] < r.seat.undamped_freqs_hz[1]);
    }
}
