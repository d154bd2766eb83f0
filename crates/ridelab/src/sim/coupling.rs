//! The seat on its base: base → floor point → seat ↔ damper, integrated as one system, with the
//! seat's reaction on the floor for a base that feels it (the two-way coupled truck).

use super::plant::{Base, Plant};
use crate::control::Observation;
use crate::damper::{Damper, LinearDamper, Stroke};
use crate::occupant::Occupant;
use crate::seat::{Seat, SeatState};
use crate::state::StateVector;
use nalgebra::DMatrix;

/// The state of a seat on a base: the base's states, then the seat's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MountedState<B, S> {
    /// The base's states (the truck's twelve, a servo's two, none for a prescribed platform).
    pub base: B,
    /// The seat's states.
    pub seat: S,
}

impl<B: StateVector, S: StateVector> StateVector for MountedState<B, S> {
    const LEN: usize = B::LEN + S::LEN;
    #[inline(always)]
    fn zero() -> Self {
        Self { base: B::zero(), seat: S::zero() }
    }
    #[inline(always)]
    fn add_scaled(&self, k: &Self, h: f64) -> Self {
        Self { base: self.base.add_scaled(&k.base, h), seat: self.seat.add_scaled(&k.seat, h) }
    }
    fn write_to(&self, out: &mut [f64]) {
        self.base.write_to(&mut out[..B::LEN]);
        self.seat.write_to(&mut out[B::LEN..]);
    }
    fn read_from(src: &[f64]) -> Self {
        Self { base: B::read_from(&src[..B::LEN]), seat: S::read_from(&src[B::LEN..]) }
    }
    fn all_finite(&self) -> bool {
        self.base.all_finite() && self.seat.all_finite()
    }
}

/// The states of the seat `Seat<D, O>` on the base `B`.
pub type MountedStateOf<B, O> = MountedState<<B as Base>::State, SeatState<<O as Occupant>::State>>;

/// A seat standing on a base.
#[derive(Debug, Clone, Copy)]
pub struct SeatOn<B, D, O> {
    /// What the seat stands on.
    pub base: B,
    /// The seat.
    pub seat: Seat<D, O>,
}

impl<B: Base, D: Damper, O: Occupant> SeatOn<B, D, O> {
    /// The floor point's displacement and velocity.
    #[inline(always)]
    pub fn floor(&self, u: &B::Input, s: &MountedStateOf<B, O>) -> (f64, f64) {
        self.base.floor(u, &s.base)
    }
}

impl<B: Base, D: Damper, O: Occupant> Plant for SeatOn<B, D, O> {
    type State = MountedStateOf<B, O>;
    type Input = B::Input;
    type Damper = D;

    fn damper(&self) -> &D {
        &self.seat.damper
    }

    fn rest(&self) -> Self::State {
        MountedState { base: B::State::zero(), seat: self.seat.rest() }
    }

    #[inline(always)]
    fn input(&self, t: f64) -> B::Input {
        self.base.input(t)
    }

    #[inline(always)]
    fn derivative(&self, u: &B::Input, s: &Self::State, d: &D::State) -> Self::State {
        let (q0, v0) = self.base.floor(u, &s.base);
        let (seat, force) = self.seat.derivative(&s.seat, q0, v0, d);
        MountedState { base: self.base.derivative(u, &s.base, force), seat }
    }

    #[inline(always)]
    fn stroke(&self, u: &B::Input, s: &Self::State) -> Stroke {
        let (q0, v0) = self.base.floor(u, &s.base);
        self.seat.stroke(&s.seat, q0, v0)
    }

    #[inline(always)]
    fn observe(&self, t: f64, u: &B::Input, s: &Self::State) -> Observation {
        let (q0, v0) = self.base.floor(u, &s.base);
        Observation { t_s: t, x: self.seat.paper_state(&s.seat), q0, v0 }
    }
}

impl<B: Base + Clone, D: Damper, O: Occupant + Clone> SeatOn<B, D, O> {
    /// The plant with the damper at its passive linear part: the system's linearisation.
    pub fn linearised(&self) -> SeatOn<B, LinearDamper, O> {
        SeatOn { base: self.base.clone(), seat: self.seat.linearised() }
    }

    /// The state matrix A of the linearisation (ṡ = A·s + b(u)), by columns of the derivative
    /// with the input `zero` (a road or platform at rest).
    pub fn state_matrix(&self, zero: &B::Input) -> DMatrix<f64> {
        let lin = self.linearised();
        let n = <Self as Plant>::State::LEN;
        let mut a = DMatrix::zeros(n, n);
        let (mut unit, mut col) = (vec![0.0; n], vec![0.0; n]);
        for j in 0..n {
            unit.iter_mut().for_each(|v| *v = 0.0);
            unit[j] = 1.0;
            lin.derivative(zero, &StateVector::read_from(&unit), &()).write_to(&mut col);
            a.set_column(j, &nalgebra::DVector::from_column_slice(&col));
        }
        a
    }

    /// b(u) of the linearisation: ṡ at rest under the input `u`.
    pub fn input_column(&self, u: &B::Input) -> Vec<f64> {
        let lin = self.linearised();
        crate::state::to_vec(&lin.derivative(u, &StateVector::zero(), &()))
    }
}

#[cfg(test)]
mod tests {
    use super::MountedStateOf;
    use crate::damper::Damper;
    use crate::occupant::RigidOccupant;
    use crate::road::{RoadInput, RoadSignal};
    use crate::scenario::Scenario;
    use crate::seat::PaperState;
    use crate::sim::{Plant, StateVector, TruckOnRoad};
    use crate::truck::TruckState;

    /// The coupled derivative against the truck's Eq. 22 and the paper's Eq. 9 (the linear seat
    /// with the damper's force as u), each on its own with the floor point between them.
    #[test]
    fn the_coupled_derivative_is_the_truck_and_the_seat_by_parts() {
        for coupling in ["one-way", "two-way"] {
            let sys = Scenario::from_toml_str(&format!("[truck]\ncoupling = \"{coupling}\"\n"), "t")
                .unwrap()
                .system()
                .unwrap();
            let still = RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
            let plant = sys.ride_plant(&still);
            let mut d = sys.er_damper.initial_state();
            sys.er_damper.hold(&mut d, 3.0);
            let flat: Vec<f64> = (0..16).map(|i| ((i * 37 % 11) as f64 - 5.0) * 0.013).collect();
            let s: MountedStateOf<TruckOnRoad<&RoadSignal>, RigidOccupant> = StateVector::read_from(&flat);
            let road = RoadInput { front_m: 0.012, rear_m: -0.007 };
            let ds = plant.derivative(&road, &s, &d);
            // By parts: the floor point, the linear seat (k_e, c_e in k1, c1) with the field's
            // force u = F_ER·sgn(q̇1 − q̇0), the truck loaded (two-way) by k1·x + c1·v + u.
            let z: TruckState = s.base;
            let (q0, v0) = sys.truck.floor_point(&z);
            let seat = sys.linear_seat();
            let x = plant.seat.paper_state(&s.seat);
            let u = sys.er_damper.controllable_force_magnitude_n(3.0) * (x[2] - v0).signum();
            let dx: PaperState = seat.derivative(&x, q0, v0, u);
            let floor_force = seat.k1 * (x[0] - q0) + seat.c1 * (x[2] - v0) + u;
            let dz =
                sys.truck.config.generalized_forces(z.as_slice(), road.front_m, road.rear_m, floor_force);
            let got = plant.seat.paper_state(&ds.seat);
            assert!((got - dx).norm() <= 1e-12 * dx.norm(), "{coupling}: seat {got} vs {dx}");
            let m = [
                sys.truck.config.mp1_kg,
                sys.truck.config.mp2_kg,
                sys.truck.config.mb_kg,
                sys.truck.config.jb_kg_m2,
                sys.truck.config.mc_kg,
                sys.truck.config.jc_kg_m2,
            ];
            for dof in 0..6 {
                let want = dz[dof] / m[dof];
                assert!(
                    (ds.base[2 * dof + 1] - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{coupling}: dof {dof}"
                );
                assert_eq!(ds.base[2 * dof], z[2 * dof + 1]);
            }
        }
    }
}
