//! Beyond the paper: a real seat (`reproduce`'s section). The paper's seat is an ideal one: a
//! linear spring and the damper, the end stops counted, not modelled. Real seats are dominated
//! by what it leaves out; here the paper's seat gains them one at a time, then together:
//! - Hunt–Crossley end stops at `ride.travel_limit_m`, with `[seat.end_stops]`'s defaults;
//! - 60 N of linkage friction (`[seat.friction]`, within the tens to 150 N of scissor seats);
//! - an air spring of A = 0.005 m² whose small-amplitude stiffness is the paper's k_s for the
//!   nominal driver (V0 = n·p_s·A²/k_s), so that `modes`, the LQR and the sliding-mode
//!   controller's model are unchanged and only the nonlinearity differs;
//! - all three, and all three with the end-stop guard of 10 mm (Wu & Griffin 1997).
//!
//! Each seat runs the EM3 seat test (ISO 7096's input for the class of a truck's seat: SEAT,
//! VDV and ISO 2631-5's D_z of the cushion, for the nominal driver) and the paved road of
//! Fig. 11 (a_w, VDV, travel), passive and under the paper's sliding-mode controller. The
//! numbers are what the models give with these stated choices, not a calibration.

use super::seat_test::{self, SeatRuns, SeatTestPlan};
use crate::comfort::{CushionMetrics, TravelMetrics};
use crate::control::ControllerKind;
use crate::error::Result;
use crate::ride::{self, RideConfig};
use crate::seat::{AirSpring, EndStopModel, SpringModel};
use crate::system::System;
use crate::test_input::SpectralClass;
use serde::Serialize;

/// The linkage friction of the section, N.
pub const FRICTION_N: f64 = 60.0;
/// The air spring's effective area, m².
pub const AIR_AREA_M2: f64 = 0.005;
/// The end-stop guard's margin, m.
pub const GUARD_MARGIN_M: f64 = 0.01;
/// The seat-test input class.
pub const CLASS: &str = "EM3";
/// The road.
pub const ROAD: &str = "paved";

/// A seat of the section.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variant {
    /// Its name in the tables.
    pub name: &'static str,
    /// Hunt–Crossley end stops.
    pub end_stops: bool,
    /// The linkage friction.
    pub friction: bool,
    /// The air spring.
    pub air_spring: bool,
    /// The end-stop guard.
    pub guard: bool,
}

/// The seats, in the tables' order: the paper's, each element alone, all three, all three with
/// the guard.
pub const VARIANTS: [Variant; 6] = [
    Variant { name: "paper", end_stops: false, friction: false, air_spring: false, guard: false },
    Variant { name: "end stops", end_stops: true, friction: false, air_spring: false, guard: false },
    Variant { name: "friction 60 N", end_stops: false, friction: true, air_spring: false, guard: false },
    Variant { name: "air spring", end_stops: false, friction: false, air_spring: true, guard: false },
    Variant { name: "all three", end_stops: true, friction: true, air_spring: true, guard: false },
    Variant { name: "all three + guard", end_stops: true, friction: true, air_spring: true, guard: true },
];

/// One seat under one controller.
#[derive(Debug, Clone, Serialize)]
pub struct RealSeatRow {
    /// The seat ([`Variant::name`]).
    pub seat: &'static str,
    /// The controller.
    pub controller: &'static str,
    /// The EM3 seat test of the nominal driver.
    pub em3: SeatRuns,
    /// The paved road's cushion.
    pub paved_cushion: CushionMetrics,
    /// The paved road's travel.
    pub paved_travel: TravelMetrics,
}

impl Variant {
    /// The paper's `system` with this seat's elements, the end stops' gap `travel_limit_m` (m)
    /// unless the seat section gives one.
    pub fn system(&self, system: &System, travel_limit_m: f64) -> Result<System> {
        let mut seat = system.seat.clone();
        seat.end_stops.gap_m.get_or_insert(travel_limit_m);
        if self.end_stops {
            seat.end_stops.model = EndStopModel::HuntCrossley;
        }
        if self.friction {
            seat.friction.force_n = FRICTION_N;
        }
        if self.air_spring {
            let mut spring = seat.spring;
            (spring.model, spring.effective_area_m2) = (SpringModel::Air, AIR_AREA_M2);
            let carried = seat.m1_kg + seat.nominal_driver_mass_kg;
            spring.volume_m3 = AirSpring::volume_for_stiffness_m3(&spring, carried, seat.ks_n_m);
            seat.spring = spring;
        }
        let mut s = system.with_seat_section(seat)?;
        if self.guard {
            s.control.end_stop_guard.margin_m = GUARD_MARGIN_M;
            s.end_stop_guard()?;
        }
        Ok(s)
    }
}

/// Every seat of [`VARIANTS`] on EM3 (`plan`) and the paved road (`ride`'s duration and seed),
/// passive and under SMC; `progress` after each seat.
pub fn run(
    system: &System,
    plan: &SeatTestPlan,
    ride_cfg: &RideConfig,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<RealSeatRow>> {
    let class = [SpectralClass::by_name(CLASS)?];
    let kinds = [ControllerKind::Passive, ControllerKind::Smc];
    let r = RideConfig { road: ROAD.into(), speed_m_s: 0.0, ..ride_cfg.clone() };
    // The floor does not depend on the seat (one-way coupling): one road for every seat.
    let (spec, sig) = ride::RideRoad::sample(system, &r, None)?;
    let road = ride::RideRoad::Sampled(sig);
    let systems =
        VARIANTS.iter().map(|v| v.system(system, ride_cfg.travel_limit_m)).collect::<Result<Vec<_>>>()?;
    // Every seat under both controllers on one floor (the truck does not feel the seat).
    let seats = systems.iter().map(|s| (s, &r));
    let mut paved = ride::run_kinds_on_one_floor(seats, &kinds, &spec, &road, &|| {}).into_iter();
    let mut rows = Vec::with_capacity(VARIANTS.len() * kinds.len());
    for (v, sys) in VARIANTS.iter().zip(&systems) {
        let cells = seat_test::seat_table(sys, &class, &kinds, &[sys.seat.driver_mass_kg], plan, &|| {})?;
        for (kind, cell) in kinds.into_iter().zip(cells) {
            let paved = paved.next().expect("a ride of each seat and controller")?.summary;
            rows.push(RealSeatRow {
                seat: v.name,
                controller: kind.name(),
                em3: cell.seat,
                paved_cushion: paved.cushion,
                paved_travel: paved.travel,
            });
        }
        progress();
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_seat_has_its_elements_and_the_air_spring_keeps_the_linear_analyses() {
        let paper = System::default();
        let lin = paper.linear_seat();
        for v in VARIANTS {
            let s = v.system(&paper, 0.05).unwrap();
            assert_eq!(s.elements.end_stops.gap_m().is_some(), v.end_stops, "{}", v.name);
            assert_eq!(s.elements.friction.force_n, if v.friction { FRICTION_N } else { 0.0 });
            assert_eq!(s.end_stop_guard().unwrap().is_on(), v.guard);
            assert_eq!(s.is_paper_seat(), v.name == "paper");
            // The air spring's small-amplitude stiffness is k_s for the nominal driver.
            let k1 = s.linear_seat().k1;
            assert!((k1 / lin.k1 - 1.0).abs() < 1e-12, "{}: k1 {k1} vs {}", v.name, lin.k1);
        }
    }
}
