//! The classic fourth-order Runge–Kutta step over any [`StateVector`]. Inputs that a controller
//! computes are held over the step by the caller (zero-order hold); the step never allocates.

use crate::state::StateVector;

/// What RK4 needs of a state: a zero and `x + h·k`. Every [`StateVector`] is one; so is a batch
/// of rides' states in lanes.
pub trait Stages: Copy {
    /// The zero state.
    fn zero() -> Self;
    /// `self + h·k`, each entry as `x + k·h`.
    fn add_scaled(&self, k: &Self, h: f64) -> Self;
}

/// ẋ = f(u, x) for RK4: any closure, or a model type whose `slope` is always inlined (so that
/// it is compiled with the instructions of the step that calls it).
pub trait Slope<U, S> {
    /// ẋ under input `u` at state `x`.
    fn slope(&mut self, u: &U, x: &S) -> S;
}

impl<U, S, F: FnMut(&U, &S) -> S> Slope<U, S> for F {
    #[inline(always)]
    fn slope(&mut self, u: &U, x: &S) -> S {
        self(u, x)
    }
}

impl<S: StateVector> Stages for S {
    #[inline(always)]
    fn zero() -> Self {
        StateVector::zero()
    }
    #[inline(always)]
    fn add_scaled(&self, k: &Self, h: f64) -> Self {
        StateVector::add_scaled(self, k, h)
    }
}

/// The inputs of RK4's four stages: the step's start, middle and end (`[U; 3]`, the two middle
/// stages sharing one, for an input that is a function of time), or one per stage (`[U; 4]`, for
/// an input recorded from another system's own stages: the cabin floor of a truck integrated
/// on its own, [`FloorTrack`](super::FloorTrack)).
pub trait StageInputs<U> {
    /// The input of stage `k` (0..4).
    fn stage(&self, k: usize) -> &U;
}

impl<U> StageInputs<U> for [U; 3] {
    #[inline(always)]
    fn stage(&self, k: usize) -> &U {
        const INPUT: [usize; 4] = [0, 1, 1, 2];
        &self[INPUT[k]]
    }
}

impl<U, I: StageInputs<U>> StageInputs<U> for &I {
    #[inline(always)]
    fn stage(&self, k: usize) -> &U {
        (*self).stage(k)
    }
}

impl<U> StageInputs<U> for [U; 4] {
    #[inline(always)]
    fn stage(&self, k: usize) -> &U {
        &self[k]
    }
}

/// One classic RK4 step of ẋ = f(t, x) from `x` at `t` over `dt`.
#[inline(always)]
pub fn rk4_step<S: StateVector, F>(x: &S, t: f64, dt: f64, f: F) -> S
where
    F: FnMut(f64, &S) -> S,
{
    rk4_step_with_slope(x, t, dt, f).0
}

/// One RK4 step that also returns the slope f(t, x) at its start (k1), for outputs that are
/// derivatives of the state (accelerations) without another evaluation.
#[inline(always)]
pub fn rk4_step_with_slope<S: StateVector, F>(x: &S, t: f64, dt: f64, mut f: F) -> (S, S)
where
    F: FnMut(f64, &S) -> S,
{
    rk4_step_with_inputs(x, dt, [t, t + 0.5 * dt, t + dt], |&t, x| f(t, x))
}

/// One RK4 step of ẋ = f(u, x) where the time enters only through an input u known at the
/// step's start, middle and end (`inputs`): the two middle stages share one evaluation of it.
/// Returns the new state and the slope at the start (k1).
#[inline(always)]
pub fn rk4_step_with_inputs<S: Stages, U, F>(x: &S, dt: f64, inputs: [U; 3], f: F) -> (S, S)
where
    F: FnMut(&U, &S) -> S,
{
    rk4_step_of(x, dt, inputs, f)
}

/// [`rk4_step_with_inputs`] of a model's [`Slope`], with the inputs of each stage.
#[inline(always)]
pub fn rk4_step_of<S: Stages, U, F: Slope<U, S>>(
    x: &S,
    dt: f64,
    inputs: impl StageInputs<U>,
    mut f: F,
) -> (S, S) {
    // The four stages in one loop: one call site of `f`, which the compiler then inlines.
    const NODE: [f64; 4] = [0.0, 0.5, 0.5, 1.0];
    const WEIGHT: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
    let (mut sum, mut k, mut k1) = (*x, S::zero(), S::zero());
    for stage in 0..4 {
        k = f.slope(inputs.stage(stage), &x.add_scaled(&k, NODE[stage] * dt));
        sum = sum.add_scaled(&k, WEIGHT[stage] * dt);
        if stage == 0 {
            k1 = k;
        }
    }
    (sum, k1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

    #[test]
    fn rk4_converges_at_fourth_order_against_the_matrix_exponential() {
        // A damped oscillator ẋ = A·x; exact solution exp(A·t)·x0.
        let a = Matrix2::new(0.0, 1.0, -(2.0 * std::f64::consts::PI * 1.5).powi(2), -2.0);
        let x0 = Vector2::new(1.0, 0.0);
        let t_end = 2.0;
        let exact = (a * t_end).exp() * x0;
        let err = |n: usize| {
            let dt = t_end / n as f64;
            let mut x = x0;
            for i in 0..n {
                x = rk4_step(&x, i as f64 * dt, dt, |_, x| a * x);
            }
            (x - exact).norm()
        };
        let (e1, e2, e3) = (err(100), err(200), err(400));
        let (r1, r2) = ((e1 / e2).log2(), (e2 / e3).log2());
        assert!((r1 - 4.0).abs() < 0.15 && (r2 - 4.0).abs() < 0.15, "orders {r1} {r2}");
    }
}
