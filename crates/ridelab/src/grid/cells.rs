//! The grid of `compare` and `sweep`: controllers × roads × speeds × driver masses × seeds, its
//! cells and the ride settings of each.

use crate::control::ControllerKind;
use crate::error::{Error, Result};
use crate::ride::RideConfig;
use crate::system::System;

/// The grid.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareGrid {
    /// The controllers.
    pub controllers: Vec<ControllerKind>,
    /// The roads (as `ride.road`).
    pub roads: Vec<String>,
    /// Speeds, m/s; 0 = each road preset's own speed.
    pub speeds_m_s: Vec<f64>,
    /// Driver masses, kg.
    pub driver_masses_kg: Vec<f64>,
    /// Seeds 1..=seeds.
    pub seeds: u64,
    /// Evaluated time of each ride, s.
    pub duration_s: f64,
}

/// A cell's inputs: the rides of every controller on one road, speed, driver mass and seed.
#[derive(Debug, Clone)]
pub(crate) struct Cell {
    /// Its place among the grid's cells.
    pub index: usize,
    pub road: String,
    pub speed: f64,
    pub mass: f64,
    pub seed: u64,
}

/// A cell of a grid with its system and ride settings.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Job<'a> {
    pub system: &'a System,
    pub base: &'a RideConfig,
    pub cell: &'a Cell,
}

impl CompareGrid {
    /// Checks the grid against the system and the ride settings.
    pub fn validate(&self, system: &System, base: &RideConfig) -> Result<()> {
        if self.controllers.is_empty()
            || self.roads.is_empty()
            || self.speeds_m_s.is_empty()
            || self.driver_masses_kg.is_empty()
        {
            return Err(Error::invalid(
                "compare grid",
                "non-empty lists of controllers, roads, speeds and driver masses",
                "an empty list",
            ));
        }
        if self.seeds == 0 {
            return Err(Error::invalid("--seeds", ">= 1", 0));
        }
        let cells = [self.roads.len(), self.speeds_m_s.len(), self.driver_masses_kg.len()]
            .iter()
            .fold(u128::from(self.seeds), |n, &k| n.saturating_mul(k as u128));
        let rides = cells.saturating_mul((self.controllers.len() + 1) as u128);
        if rides > crate::budget::MAX_RIDES as u128 {
            return Err(Error::invalid(
                "compare grid (controllers × roads × speeds × driver masses × seeds)",
                format!("at most {} rides", crate::budget::MAX_RIDES),
                format!("{rides} rides"),
            ));
        }
        crate::budget::steps(
            "ride.warmup_s + --duration",
            base.warmup_s + self.duration_s,
            "sim.dt_s",
            system.dt_s,
        )?;
        for c in self.cells() {
            self.ride_for(base, &c).validate("ride", &system.roads)?;
        }
        for &m in &self.driver_masses_kg {
            system.with_driver_mass(m).map_err(|e| Error::Parse(format!("--driver-masses {m}: {e}")))?;
        }
        Ok(())
    }

    /// The cells in grid order (road, speed, mass, seed).
    pub(crate) fn cells(&self) -> Vec<Cell> {
        let mut out = Vec::new();
        for road in &self.roads {
            for &speed in &self.speeds_m_s {
                for &mass in &self.driver_masses_kg {
                    for seed in 1..=self.seeds {
                        out.push(Cell { index: out.len(), road: road.clone(), speed, mass, seed });
                    }
                }
            }
        }
        out
    }

    /// The ride settings of cell `c`.
    pub(crate) fn ride_for(&self, base: &RideConfig, c: &Cell) -> RideConfig {
        RideConfig {
            road: c.road.clone(),
            speed_m_s: c.speed,
            seed: c.seed,
            duration_s: self.duration_s,
            history_decimation: 0,
            ..base.clone()
        }
    }

    /// The system (with the cell's driver) and the ride settings of cell `c`. The masses were
    /// checked with the grid.
    pub(crate) fn cell_ride(&self, system: &System, base: &RideConfig, c: &Cell) -> (System, RideConfig) {
        let mut system = system.clone();
        system.seat.driver_mass_kg = c.mass;
        (system, self.ride_for(base, c))
    }

    /// Number of cells (road × speed × mass × seed).
    pub fn cell_count(&self) -> usize {
        self.roads.len() * self.speeds_m_s.len() * self.driver_masses_kg.len() * self.seeds as usize
    }

    /// Rides per cell (passive is always run as the reference).
    pub fn rides_per_cell(&self) -> usize {
        self.controllers.len() + usize::from(!self.controllers.contains(&ControllerKind::Passive))
    }

    /// Number of rides.
    pub fn rides(&self) -> usize {
        self.cell_count() * self.rides_per_cell()
    }

    /// The controllers a cell runs, passive added last when the grid leaves it out (the relative
    /// values need it), and where passive is among them.
    pub(crate) fn kinds(&self) -> (Vec<ControllerKind>, usize) {
        let n = self.controllers.len();
        let passive_at = self.controllers.iter().position(|&k| k == ControllerKind::Passive).unwrap_or(n);
        let extra = (passive_at == n).then_some(ControllerKind::Passive);
        (self.controllers.iter().copied().chain(extra).collect(), passive_at)
    }
}
