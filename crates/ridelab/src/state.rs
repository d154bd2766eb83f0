//! The state vectors the models own and the integrator works on: fixed-size, copied by value, their size known at
//! compile time from the models that own them (a seat's is the frame's two states plus its
//! occupant's; a ride's the truck's twelve plus the seat's).

use nalgebra::SVector;

/// A fixed-size state: what RK4 needs (zero, `x + h·k`), a flat view for linear analysis, and a
/// finiteness check. Each model reads its own states by name; no other code indexes into them.
pub trait StateVector: Copy + std::fmt::Debug {
    /// The number of scalar states.
    const LEN: usize;
    /// All states zero (static equilibrium).
    fn zero() -> Self;
    /// `self + h·k`, component by component.
    fn add_scaled(&self, k: &Self, h: f64) -> Self;
    /// Writes the components, in the owning model's order, into `out[..LEN]`.
    fn write_to(&self, out: &mut [f64]);
    /// Reads the components from `src[..LEN]` (the order of [`write_to`](Self::write_to)).
    fn read_from(src: &[f64]) -> Self;
    /// True when every component is finite.
    fn all_finite(&self) -> bool;
}

impl<const N: usize> StateVector for SVector<f64, N> {
    const LEN: usize = N;
    #[inline(always)]
    fn zero() -> Self {
        SVector::zeros()
    }
    #[inline(always)]
    fn add_scaled(&self, k: &Self, h: f64) -> Self {
        self + k * h
    }
    fn write_to(&self, out: &mut [f64]) {
        out[..N].copy_from_slice(self.as_slice());
    }
    fn read_from(src: &[f64]) -> Self {
        SVector::from_column_slice(&src[..N])
    }
    fn all_finite(&self) -> bool {
        self.iter().all(|v| v.is_finite())
    }
}

/// The state of a model without states (a prescribed platform motion).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NoState;

impl StateVector for NoState {
    const LEN: usize = 0;
    #[inline(always)]
    fn zero() -> Self {
        NoState
    }
    #[inline(always)]
    fn add_scaled(&self, _: &Self, _: f64) -> Self {
        NoState
    }
    fn write_to(&self, _: &mut [f64]) {}
    fn read_from(_: &[f64]) -> Self {
        NoState
    }
    fn all_finite(&self) -> bool {
        true
    }
}

/// The states of a model as a flat vector (for linear analysis; not for the hot loop).
pub fn to_vec<S: StateVector>(s: &S) -> Vec<f64> {
    let mut v = vec![0.0; S::LEN];
    s.write_to(&mut v);
    v
}
