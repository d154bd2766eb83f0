//! A second-order digital section (transposed direct form II).

use crate::lanes::Real;
use nalgebra::Complex;

/// y = (b0 + b1·z⁻¹ + b2·z⁻²)/(1 + a1·z⁻¹ + a2·z⁻²)·x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    s: [f64; 2],
}

impl Biquad {
    /// A pure gain.
    pub fn gain(g: f64) -> Self {
        Self { b: [g, 0.0, 0.0], a: [0.0, 0.0], s: [0.0; 2] }
    }

    /// The bilinear transform s = c·(1 − z⁻¹)/(1 + z⁻¹) of (n0 + n1·s + n2·s²)/(d0 + d1·s + d2·s²).
    pub fn bilinear(num: [f64; 3], den: [f64; 3], c: f64) -> Self {
        let map = |p: [f64; 3]| {
            let (p0, p1, p2) = (p[0], p[1] * c, p[2] * c * c);
            [p0 + p1 + p2, 2.0 * (p0 - p2), p0 - p1 + p2]
        };
        let (b, a) = (map(num), map(den));
        Self { b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]], a: [a[1] / a[0], a[2] / a[0]], s: [0.0; 2] }
    }

    /// One sample.
    #[inline(always)]
    pub fn process(&mut self, x: f64) -> f64 {
        let mut s = self.s;
        let y = self.step(&mut s, x);
        self.s = s;
        y
    }

    /// One sample of this section's coefficients on the state `s` kept elsewhere (a lane of
    /// rides' states in the batched kernel; the same operations as [`process`](Self::process)).
    #[inline(always)]
    pub fn step<T: Real>(&self, s: &mut [T; 2], x: T) -> T {
        let p = T::splat;
        let y = p(self.b[0]) * x + s[0];
        s[0] = p(self.b[1]) * x - p(self.a[0]) * y + s[1];
        s[1] = p(self.b[2]) * x - p(self.a[1]) * y;
        y
    }

    /// H(z).
    pub fn response(&self, z: Complex<f64>) -> Complex<f64> {
        let zi = z.inv();
        let num = Complex::new(self.b[0], 0.0) + zi * self.b[1] + zi * zi * self.b[2];
        let den = Complex::new(1.0, 0.0) + zi * self.a[0] + zi * zi * self.a[1];
        num / den
    }
}
