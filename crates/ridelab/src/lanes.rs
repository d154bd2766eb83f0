//! The number types a model can be written over: `f64` for one ride, [`Lanes`] for `N` rides
//! stepped at once in structure-of-arrays form (the batched kernel). Every operation on lanes is
//! the IEEE operation of `f64` on each lane, in the same order, so a lane's result is the scalar
//! result bit for bit, whatever its neighbours hold. There is no fused multiply-add: Rust does not
//! contract `a·b + c`, and the kernel never asks for it.

use std::ops::{Add, Mul, Neg, Sub};

/// A real number or `N` of them: what the shared model code (the truck's forces, a filter
/// section) needs.
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// The same value in every lane.
    fn splat(v: f64) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
}

/// `N` values, one per ride of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes<const N: usize>(pub [f64; N]);

impl<const N: usize> Lanes<N> {
    /// Every lane 0.
    pub const ZERO: Self = Self([0.0; N]);

    /// Lane i from `f(i)`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let mut out = [0.0; N];
        for (i, o) in out.iter_mut().enumerate() {
            *o = f(i);
        }
        Self(out)
    }

    /// `f` of each lane.
    #[inline(always)]
    pub fn map(self, mut f: impl FnMut(f64) -> f64) -> Self {
        Self::from_fn(|i| f(self.0[i]))
    }

    /// `f` of each lane of `self` and `other`.
    #[inline(always)]
    pub fn zip(self, other: Self, mut f: impl FnMut(f64, f64) -> f64) -> Self {
        Self::from_fn(|i| f(self.0[i], other.0[i]))
    }
}

impl<const N: usize> Real for Lanes<N> {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Self([v; N])
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        #[allow(clippy::assign_op_pattern)]
        impl<const N: usize> $trait for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                // A plain loop over the array (no closure): what the vectoriser reads best.
                let mut out = self.0;
                for i in 0..N {
                    out[i] = out[i] $op rhs.0[i];
                }
                Self(out)
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let mut out = self.0;
        for o in out.iter_mut() {
            *o = -*o;
        }
        Self(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_lane_is_the_scalar_operation() {
        let a = Lanes([1.5, -2.0, 0.1, f64::NAN]);
        let b = Lanes([0.3, 4.0, -0.7, 1.0]);
        let c = a * b + a - b;
        for i in 0..4 {
            let want = a.0[i] * b.0[i] + a.0[i] - b.0[i];
            assert!(c.0[i].to_bits() == want.to_bits() || (c.0[i].is_nan() && want.is_nan()));
        }
        assert_eq!((-a).map(f64::abs).0[0], 1.5);
        assert_eq!(Lanes::<4>::splat(2.0).map(f64::sqrt).0[3], 2f64.sqrt());
        assert_eq!(a.zip(b, f64::max).0[1], 4.0);
        assert_eq!(a.zip(b, f64::min).0[3], 1.0, "f64::min ignores a NaN");
    }
}
