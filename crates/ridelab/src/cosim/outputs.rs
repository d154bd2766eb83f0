//! The seat's named outputs at an instant (names, units and signs from [`signals`](crate::signals)).

use crate::control::Actuation;
use crate::damper::Damper;
use crate::occupant::Occupant;
use crate::signals::{self, Signal};
use crate::sim::{Base, MountedStateOf, SeatOn};

/// The seat's outputs at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeatOutputs {
    /// [`signals::TIME_S`].
    pub time_s: f64,
    /// [`signals::FLOOR_M`].
    pub floor_m: f64,
    /// [`signals::FLOOR_VELOCITY_M_S`].
    pub floor_velocity_m_s: f64,
    /// [`signals::FLOOR_ACCEL_M_S2`].
    pub floor_accel_m_s2: f64,
    /// [`signals::Q1_M`].
    pub q1_m: f64,
    /// [`signals::Q2_M`].
    pub q2_m: f64,
    /// [`signals::TRAVEL_M`].
    pub travel_m: f64,
    /// [`signals::CUSHION_ACCEL_M_S2`].
    pub cushion_accel_m_s2: f64,
    /// [`signals::HEAD_ACCEL_M_S2`] (NaN for an occupant without a head).
    pub head_accel_m_s2: f64,
    /// [`signals::DAMPER_FORCE_N`].
    pub damper_force_n: f64,
    /// The end-stop buffers' force on the floor, N (0 where they are not modelled).
    pub end_stop_force_n: f64,
    /// [`signals::DEMAND_N`].
    pub demand_n: f64,
    /// The damper's command in effect ([`signals::FIELD_KV_MM`] for ER).
    pub command: f64,
    /// The last demand needed more than the damper could give.
    pub saturated: bool,
}

impl SeatOutputs {
    /// The outputs of the seat on `plant` at time `t_s` with input `u`, state `s`, its slope `ds`,
    /// the damper in state `d` and the stage's last actuation `act`.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn of<B: Base, D: Damper, O: Occupant>(
        plant: &SeatOn<B, D, O>,
        t_s: f64,
        u: &B::Input,
        s: &MountedStateOf<B, O>,
        ds: &MountedStateOf<B, O>,
        d: &D::State,
        act: &Actuation,
    ) -> Self {
        let (q0, v0) = plant.base.floor(u, &s.base);
        let seat = &plant.seat;
        let stroke = seat.stroke(&s.seat, q0, v0);
        Self {
            time_s: t_s,
            floor_m: q0,
            floor_velocity_m_s: v0,
            floor_accel_m_s2: plant.base.floor_accel(u, &s.base, &ds.base),
            q1_m: s.seat.q1_m,
            q2_m: seat.contact(&s.seat).0,
            travel_m: stroke.x_m,
            cushion_accel_m_s2: seat.cushion_accel(&s.seat, &ds.seat),
            head_accel_m_s2: seat.occupant.head_accel(&ds.seat.occupant).unwrap_or(f64::NAN),
            damper_force_n: seat.damper.force_n(d, stroke),
            end_stop_force_n: seat.elements.end_stops.force_n(stroke),
            demand_n: act.demand_n,
            command: act.applied,
            saturated: act.saturated,
        }
    }

    /// The value of the output `signal` (the damper's command answers to its own signal, given
    /// as `command_signal`).
    pub fn value(&self, signal: &Signal, command_signal: &Signal) -> Option<f64> {
        Some(match signal.name {
            n if n == signals::TIME_S.name => self.time_s,
            n if n == signals::FLOOR_M.name => self.floor_m,
            n if n == signals::FLOOR_VELOCITY_M_S.name => self.floor_velocity_m_s,
            n if n == signals::FLOOR_ACCEL_M_S2.name => self.floor_accel_m_s2,
            n if n == signals::Q1_M.name => self.q1_m,
            n if n == signals::Q2_M.name => self.q2_m,
            n if n == signals::TRAVEL_M.name => self.travel_m,
            n if n == signals::CUSHION_ACCEL_M_S2.name => self.cushion_accel_m_s2,
            n if n == signals::HEAD_ACCEL_M_S2.name => self.head_accel_m_s2,
            n if n == signals::DAMPER_FORCE_N.name => self.damper_force_n,
            n if n == signals::DEMAND_N.name => self.demand_n,
            n if n == command_signal.name => self.command,
            _ => return None,
        })
    }
}
