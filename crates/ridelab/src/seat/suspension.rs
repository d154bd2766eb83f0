//! The seat as simulated (Eq. 9 with the damper and the occupant as models of their own): the
//! frame m1 on the suspension spring k_s and the damper, the cushion k2, c2, and the occupant.

use super::config::SeatConfig;
use super::elements::SuspensionElements;
use super::linear::{LinearSeat, PaperState};
use crate::damper::{Damper, LinearDamper, Stroke};
use crate::occupant::{Cushion, Occupant};
use crate::state::StateVector;
use nalgebra::{Complex, DMatrix, DVector};

/// The seat's states: the frame's q1 (m) and q̇1 (m/s), then the occupant's own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatState<S> {
    /// q1, seat frame displacement, m.
    pub q1_m: f64,
    /// q̇1, seat frame velocity, m/s.
    pub v1_m_s: f64,
    /// The occupant's states.
    pub occupant: S,
}

impl<S: StateVector> StateVector for SeatState<S> {
    const LEN: usize = 2 + S::LEN;
    #[inline(always)]
    fn zero() -> Self {
        Self { q1_m: 0.0, v1_m_s: 0.0, occupant: S::zero() }
    }
    #[inline(always)]
    fn add_scaled(&self, k: &Self, h: f64) -> Self {
        Self {
            q1_m: self.q1_m + k.q1_m * h,
            v1_m_s: self.v1_m_s + k.v1_m_s * h,
            occupant: self.occupant.add_scaled(&k.occupant, h),
        }
    }
    fn write_to(&self, out: &mut [f64]) {
        out[0] = self.q1_m;
        out[1] = self.v1_m_s;
        self.occupant.write_to(&mut out[2..]);
    }
    fn read_from(src: &[f64]) -> Self {
        Self { q1_m: src[0], v1_m_s: src[1], occupant: S::read_from(&src[2..]) }
    }
    fn all_finite(&self) -> bool {
        self.q1_m.is_finite() && self.v1_m_s.is_finite() && self.occupant.all_finite()
    }
}

/// A seat: frame, suspension spring, damper `D`, cushion and occupant `O`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seat<D, O> {
    /// m1, the seat frame's mass, kg.
    pub frame_mass_kg: f64,
    inverse_frame_mass: f64,
    /// The spring, the linkage friction and the end stops beside the damper.
    pub elements: SuspensionElements,
    /// The damper between the floor and the frame.
    pub damper: D,
    /// The cushion between the frame and the occupant.
    pub cushion: Cushion,
    /// The occupant.
    pub occupant: O,
}

impl<D: Damper, O: Occupant> Seat<D, O> {
    /// The seat of `cfg` (m1, k2, c2) on the suspension `elements` with `damper` and
    /// `occupant`; the spring carries the frame and the occupant (an air spring's pressure).
    pub fn new(cfg: &SeatConfig, elements: &SuspensionElements, damper: D, occupant: O) -> Self {
        Self {
            frame_mass_kg: cfg.m1_kg,
            inverse_frame_mass: 1.0 / cfg.m1_kg,
            elements: elements.carrying(cfg.m1_kg + occupant.mass_kg()),
            damper,
            cushion: Cushion { stiffness_n_m: cfg.k2_n_m, damping_ns_m: cfg.c2_ns_m },
            occupant,
        }
    }

    /// The same seat with another damper.
    pub fn with_damper<D2: Damper>(self, damper: D2) -> Seat<D2, O> {
        Seat {
            frame_mass_kg: self.frame_mass_kg,
            inverse_frame_mass: self.inverse_frame_mass,
            elements: self.elements,
            damper,
            cushion: self.cushion,
            occupant: self.occupant,
        }
    }

    /// The same seat with another occupant, the spring carrying it.
    pub fn with_occupant<O2: Occupant>(self, occupant: O2) -> Seat<D, O2> {
        Seat {
            frame_mass_kg: self.frame_mass_kg,
            inverse_frame_mass: self.inverse_frame_mass,
            elements: self.elements.carrying(self.frame_mass_kg + occupant.mass_kg()),
            damper: self.damper,
            cushion: self.cushion,
            occupant,
        }
    }

    /// The seat at rest.
    pub fn rest(&self) -> SeatState<O::State> {
        SeatState { q1_m: 0.0, v1_m_s: 0.0, occupant: self.occupant.rest() }
    }

    /// The damper's stroke on the floor at `q0` (m), `v0` (m/s).
    #[inline(always)]
    pub fn stroke(&self, s: &SeatState<O::State>, q0: f64, v0: f64) -> Stroke {
        Stroke { x_m: s.q1_m - q0, v_m_s: s.v1_m_s - v0 }
    }

    /// The suspension's force on the floor at `q0` (m), `v0` (m/s), N: the spring's (k_s·(q1 −
    /// q0) for the paper's), the damper's in state `d`, the friction's and the buffers'.
    #[inline(always)]
    pub fn suspension_force_n(&self, s: &SeatState<O::State>, q0: f64, v0: f64, d: &D::State) -> f64 {
        let stroke = self.stroke(s, q0, v0);
        self.elements.force_n(stroke, self.damper.force_n(d, stroke))
    }

    /// The seat's state derivative on the floor at `q0` (m), `v0` (m/s) with the damper in state
    /// `d` (Eq. 9): m1·q̈1 = F_cushion − k_s·(q1 − q0) − F_d. Returns it with the force of the
    /// suspension on the floor, N (the reaction the two-way coupled cabin feels).
    #[inline(always)]
    pub fn derivative(
        &self,
        s: &SeatState<O::State>,
        q0: f64,
        v0: f64,
        d: &D::State,
    ) -> (SeatState<O::State>, f64) {
        let suspension = self.suspension_force_n(s, q0, v0, d);
        let (occupant, cushion) = self.occupant.derivative(&s.occupant, s.q1_m, s.v1_m_s, &self.cushion);
        let ds =
            SeatState { q1_m: s.v1_m_s, v1_m_s: (cushion - suspension) * self.inverse_frame_mass, occupant };
        (ds, suspension)
    }

    /// The occupant's seat-contact point q2 (m) and q̇2 (m/s).
    #[inline(always)]
    pub fn contact(&self, s: &SeatState<O::State>) -> (f64, f64) {
        self.occupant.contact(&s.occupant, s.q1_m, s.v1_m_s, &self.cushion)
    }

    /// The cushion accelerometer, q̈2 (m/s²), from the state `s` and its derivative `ds`.
    #[inline(always)]
    pub fn cushion_accel(&self, s: &SeatState<O::State>, ds: &SeatState<O::State>) -> f64 {
        self.occupant.contact_accel(&ds.occupant, s.v1_m_s, ds.v1_m_s, &self.cushion)
    }

    /// The paper's X = [q1, q2, q̇1, q̇2], q2 the occupant's seat-contact point.
    #[inline(always)]
    pub fn paper_state(&self, s: &SeatState<O::State>) -> PaperState {
        let (q2, v2) = self.contact(s);
        PaperState::new(s.q1_m, q2, s.v1_m_s, v2)
    }

    /// The paper's linear model of this seat (Eq. 10): the spring's small-amplitude stiffness
    /// and the damper's passive linear part in k1 and c1 (no friction, no buffers), the
    /// occupant as a rigid mass of its total mass.
    pub fn linear_model(&self) -> LinearSeat {
        let lin = self.damper.linear();
        LinearSeat {
            m1: self.frame_mass_kg,
            m2: self.occupant.mass_kg(),
            k1: self.elements.spring.stiffness_n_m() + lin.stiffness_n_m,
            c1: lin.damping_ns_m,
            k2: self.cushion.stiffness_n_m,
            c2: self.cushion.damping_ns_m,
        }
    }

    /// The same seat with the damper replaced by its passive linear part and the elements by
    /// theirs (the spring's small-amplitude stiffness, no friction, no buffers): the seat's
    /// linearisation for modes and frequency responses.
    pub fn linearised(&self) -> Seat<LinearDamper, O>
    where
        O: Clone,
    {
        Seat {
            frame_mass_kg: self.frame_mass_kg,
            inverse_frame_mass: self.inverse_frame_mass,
            elements: self.elements.linearised(),
            damper: LinearDamper::of(&self.damper),
            cushion: self.cushion,
            occupant: self.occupant.clone(),
        }
    }
}

impl<D: Damper, O: Occupant + Clone> Seat<D, O> {
    /// The linearised seat at its stiffest, for the step-size check: as [`Seat::linearised`],
    /// with the damper's steepest slope ([`Damper::stiffest_damping_ns_m`]: a table's largest
    /// dF/dv) and the friction's largest slope F_c/v_f as its damping.
    pub fn linearised_stiffest(&self) -> Seat<LinearDamper, O> {
        let mut lin = self.linearised();
        lin.damper.coefficients.damping_ns_m =
            self.damper.stiffest_damping_ns_m() + self.elements.friction.max_slope_ns_m();
        lin
    }

    /// q2/q0 of the linearised seat (the damper's passive linear part) on a floor moving
    /// harmonically at `freq_hz`: X = (jω·I − A)⁻¹·(B_q + jω·B_v) with A and B probed from the
    /// seat's own derivative, for any occupant.
    pub fn floor_transmissibility(&self, freq_hz: f64) -> Complex<f64> {
        let lin = self.linearised();
        let n = SeatState::<O::State>::LEN;
        let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let slope = |s: &[f64], q0: f64, v0: f64| {
            let (ds, _) = lin.derivative(&SeatState::read_from(s), q0, v0, &());
            let mut out = vec![0.0; n];
            ds.write_to(&mut out);
            out
        };
        let mut m = DMatrix::<Complex<f64>>::zeros(n, n);
        let mut unit = vec![0.0; n];
        for j in 0..n {
            unit[j] = 1.0;
            for (i, a) in slope(&unit, 0.0, 0.0).into_iter().enumerate() {
                m[(i, j)] = Complex::new(-a, 0.0);
            }
            m[(j, j)] += jw;
            unit[j] = 0.0;
        }
        let (bq, bv) = (slope(&unit, 1.0, 0.0), slope(&unit, 0.0, 1.0));
        let rhs = DVector::from_fn(n, |i, _| Complex::new(bq[i], 0.0) + jw * bv[i]);
        let Some(x) = m.lu().solve(&rhs) else { return Complex::new(f64::NAN, f64::NAN) };
        // q2 is linear in the state: its real and imaginary parts from the parts of X.
        let q2 = |part: fn(&Complex<f64>) -> f64| {
            let v: Vec<f64> = x.iter().map(part).collect();
            lin.contact(&SeatState::read_from(&v)).0
        };
        Complex::new(q2(|c| c.re), q2(|c| c.im))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::{DamperConfig, ErDamper};
    use crate::fluid::BinghamFluid;
    use crate::occupant::RigidOccupant;
    use approx::assert_relative_eq;

    #[test]
    fn the_seat_with_the_er_damper_at_zero_field_is_the_linear_seat_of_eq10() {
        let d = ErDamper::new(&DamperConfig::default(), &BinghamFluid::default());
        let seat = Seat::new(
            &SeatConfig::default(),
            &SuspensionElements::paper(6300.0),
            d,
            RigidOccupant::new(50.0),
        );
        let lin = seat.linear_model();
        let s = SeatState { q1_m: 0.01, v1_m_s: 0.3, occupant: nalgebra::Vector2::new(-0.02, -0.1) };
        let (q0, v0) = (0.005, -0.2);
        let (ds, _) = seat.derivative(&s, q0, v0, &d.initial_state());
        let x = seat.paper_state(&s);
        let dx = lin.derivative(&x, q0, v0, 0.0);
        let dxs = seat.paper_state(&ds);
        for i in 0..4 {
            assert_relative_eq!(dxs[i], dx[i], max_relative = 1e-12);
        }
    }

    #[test]
    fn the_probed_floor_transmissibility_is_the_closed_form_of_eq10() {
        let d = ErDamper::new(&DamperConfig::default(), &BinghamFluid::default());
        let seat = Seat::new(
            &SeatConfig::default(),
            &SuspensionElements::paper(6300.0),
            d,
            RigidOccupant::new(50.0),
        );
        for f in [0.5, 1.6, 3.0, 10.0] {
            let (a, b) = (seat.floor_transmissibility(f), seat.linear_model().transmissibility(f));
            assert!((a - b).norm() < 1e-12 * b.norm(), "{f} Hz: {a} vs {b}");
        }
    }
}
