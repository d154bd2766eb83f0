//! Linear analysis: eigenvalues → modes (natural frequency, damping ratio), undamped natural
//! frequencies from mass and stiffness, and frequency responses at s = jω.

use crate::error::{Error, Result};
use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::PI;

/// One mode of a linear system ẋ = A·x.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mode {
    /// |λ|/2π, Hz: the natural frequency of an oscillatory pair, the corner of a real pole.
    pub freq_hz: f64,
    /// −Re λ/|λ|; 1 for a real (non-oscillatory) pole.
    pub damping_ratio: f64,
    /// Re λ, 1/s.
    pub re: f64,
    /// Im λ ≥ 0, rad/s.
    pub im: f64,
    /// False for a real pole.
    pub oscillatory: bool,
}

/// Eigenvalues of a square matrix (Schur decomposition).
pub fn eigenvalues(a: &DMatrix<f64>) -> Vec<Complex<f64>> {
    a.clone().complex_eigenvalues().iter().copied().collect()
}

/// The modes of ẋ = A·x, one per conjugate pair or real pole, ascending in frequency.
pub fn modes(a: &DMatrix<f64>) -> Vec<Mode> {
    let scale = a.amax().max(1.0);
    let mut out: Vec<Mode> = eigenvalues(a)
        .into_iter()
        .filter(|l| l.im >= -1e-9 * scale)
        .map(|l| {
            let r = l.norm();
            let oscillatory = l.im > 1e-9 * scale;
            Mode {
                freq_hz: r / (2.0 * PI),
                damping_ratio: if oscillatory && r > 0.0 { -l.re / r } else { 1.0 },
                re: l.re,
                im: if oscillatory { l.im } else { 0.0 },
                oscillatory,
            }
        })
        .collect();
    out.sort_by(|x, y| x.freq_hz.total_cmp(&y.freq_hz));
    out
}

/// Undamped natural frequencies √eig(M⁻¹K)/2π, Hz, ascending.
pub fn undamped_frequencies_hz(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Result<Vec<f64>> {
    let m_inv = m.clone().try_inverse().ok_or_else(|| Error::Numerical("singular mass matrix".into()))?;
    let mut f: Vec<f64> =
        eigenvalues(&(m_inv * k)).into_iter().map(|l| l.re.max(0.0).sqrt() / (2.0 * PI)).collect();
    f.sort_by(f64::total_cmp);
    Ok(f)
}

/// X(s) = (s·I − A)⁻¹·b for a complex input vector `b`.
pub fn response(
    a: &DMatrix<f64>,
    b: &DVector<Complex<f64>>,
    s: Complex<f64>,
) -> Result<DVector<Complex<f64>>> {
    let n = a.nrows();
    let m = DMatrix::from_fn(n, n, |i, j| {
        let d = if i == j { s } else { Complex::new(0.0, 0.0) };
        d - Complex::new(a[(i, j)], 0.0)
    });
    m.lu().solve(b).ok_or_else(|| Error::Numerical(format!("s·I − A is singular at s = {s}")))
}

/// A peak of |H(f)|: its frequency and value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Where, Hz.
    pub freq_hz: f64,
    /// The value there.
    pub value: f64,
}

/// The largest value of `g` over [lo, hi] Hz: a log-spaced scan refined by golden-section search.
pub fn peak(lo_hz: f64, hi_hz: f64, g: impl Fn(f64) -> f64) -> Peak {
    let n = 2000;
    let f_at = |i: usize| lo_hz * (hi_hz / lo_hz).powf(i as f64 / n as f64);
    let best = (0..=n).max_by(|&i, &j| g(f_at(i)).total_cmp(&g(f_at(j)))).unwrap_or(0);
    let (mut a, mut b) = (f_at(best.saturating_sub(1)), f_at((best + 1).min(n)));
    let r = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let c = b - r * (b - a);
        let d = a + r * (b - a);
        if g(c) > g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let f = 0.5 * (a + b);
    Peak { freq_hz: f, value: g(f) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seat::LinearSeat;
    use approx::assert_relative_eq;

    fn seat() -> LinearSeat {
        crate::system::System::default().linear_seat()
    }

    #[test]
    fn closed_form_transmissibility_equals_the_state_space_solve() {
        let s = seat();
        let a = DMatrix::from_column_slice(4, 4, s.a_matrix().as_slice());
        for f in [0.3, 1.2, 3.0, 9.0] {
            let w = 2.0 * PI * f;
            let b = DVector::from_vec(vec![
                Complex::new(0.0, 0.0),
                Complex::new(0.0, 0.0),
                Complex::new(s.k1, s.c1 * w) / s.m1,
                Complex::new(0.0, 0.0),
            ]);
            let x = response(&a, &b, Complex::new(0.0, w)).unwrap();
            let h = s.transmissibility(f);
            assert_relative_eq!(x[1].re, h.re, epsilon = 1e-12);
            assert_relative_eq!(x[1].im, h.im, epsilon = 1e-12);
        }
    }

    #[test]
    fn one_dof_limit_has_the_textbook_frequency() {
        // A rigid cushion: the seat is one mass m1 + m2 on k1: f = √(k1/(m1+m2))/2π.
        let mut s = seat();
        s.k2 = 1e10;
        let m = DMatrix::from_column_slice(2, 2, s.mass_matrix().as_slice());
        let k = DMatrix::from_column_slice(2, 2, s.stiffness_matrix().as_slice());
        let f = undamped_frequencies_hz(&m, &k).unwrap();
        assert_relative_eq!(f[0], (s.k1 / (s.m1 + s.m2)).sqrt() / (2.0 * PI), max_relative = 1e-5);
    }

    #[test]
    fn modes_of_a_known_oscillator() {
        // ẍ + 2ζω ẋ + ω² x = 0 with ω = 2π·2 Hz, ζ = 0.1.
        let w = 2.0 * PI * 2.0;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * 0.1 * w]);
        let m = modes(&a);
        assert_eq!(m.len(), 1);
        assert_relative_eq!(m[0].freq_hz, 2.0, max_relative = 1e-10);
        assert_relative_eq!(m[0].damping_ratio, 0.1, max_relative = 1e-10);
    }

    #[test]
    fn peak_finds_a_resonance() {
        let p = peak(0.1, 10.0, |f| 1.0 / ((1.0 - (f / 2.0f64).powi(2)).powi(2) + 0.01 * (f / 2.0)).sqrt());
        assert!((p.freq_hz - 2.0).abs() < 0.02, "{p:?}");
    }
}

/// Responses X(s) = (s·I − A)⁻¹·b of one A at many s: A is reduced once to upper Hessenberg form
/// A = Q·H·Qᵀ, after which each s costs one O(n²) elimination of (s·I − H) (with row pivoting
/// between neighbours) instead of a dense O(n³) LU.
#[derive(Debug, Clone)]
pub struct HessenbergResponse {
    q: DMatrix<f64>,
    h: DMatrix<f64>,
}

impl HessenbergResponse {
    /// The reduction of `a` (square).
    pub fn new(a: &DMatrix<f64>) -> Self {
        let (q, h) = a.clone().hessenberg().unpack();
        Self { q, h }
    }

    /// Qᵀ·b: an input vector in the reduced coordinates.
    pub fn reduce_input(&self, b: &[f64]) -> Vec<f64> {
        (self.q.transpose() * DVector::from_column_slice(b)).iter().copied().collect()
    }

    /// c·Q: an output row in the reduced coordinates.
    pub fn reduce_output(&self, c: &[f64]) -> Vec<f64> {
        (nalgebra::RowDVector::from_row_slice(c) * &self.q).iter().copied().collect()
    }

    /// c·(s·I − A)⁻¹·b for `c_red` = c·Q and `b_red` = Qᵀ·b; `work` is scratch of n² + n.
    pub fn transfer(
        &self,
        s: Complex<f64>,
        c_red: &[f64],
        b_red: &[f64],
        work: &mut Vec<Complex<f64>>,
    ) -> Result<Complex<f64>> {
        let n = self.h.nrows();
        work.clear();
        work.resize(n * n + n, Complex::new(0.0, 0.0));
        let (m, x) = work.split_at_mut(n * n);
        for i in 0..n {
            for j in 0..n {
                let d = if i == j { s } else { Complex::new(0.0, 0.0) };
                m[i * n + j] = d - Complex::new(self.h[(i, j)], 0.0);
            }
            x[i] = Complex::new(b_red[i], 0.0);
        }
        // Forward elimination: only the subdiagonal below each pivot is non-zero.
        for k in 0..n.saturating_sub(1) {
            if m[(k + 1) * n + k].norm() > m[k * n + k].norm() {
                for j in k..n {
                    m.swap(k * n + j, (k + 1) * n + j);
                }
                x.swap(k, k + 1);
            }
            let p = m[k * n + k];
            if p.norm() == 0.0 {
                return Err(Error::Numerical(format!("s·I − A is singular at s = {s}")));
            }
            let f = m[(k + 1) * n + k] / p;
            for j in k..n {
                let v = m[k * n + j];
                m[(k + 1) * n + j] -= f * v;
            }
            let xk = x[k];
            x[k + 1] -= f * xk;
        }
        for k in (0..n).rev() {
            let mut acc = x[k];
            for j in k + 1..n {
                acc -= m[k * n + j] * x[j];
            }
            let p = m[k * n + k];
            if p.norm() == 0.0 {
                return Err(Error::Numerical(format!("s·I − A is singular at s = {s}")));
            }
            x[k] = acc / p;
        }
        Ok((0..n).map(|i| x[i] * c_red[i]).sum())
    }
}

#[cfg(test)]
mod hessenberg_tests {
    use super::*;

    #[test]
    fn the_hessenberg_transfer_equals_the_dense_solve() {
        let a = DMatrix::from_fn(7, 7, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 - if i == j { 3.0 } else { 0.0 }
        });
        let b: Vec<f64> = (0..7).map(|i| (i as f64 * 0.7).sin()).collect();
        let c: Vec<f64> = (0..7).map(|i| (i as f64 * 0.3).cos()).collect();
        let r = HessenbergResponse::new(&a);
        let (br, cr) = (r.reduce_input(&b), r.reduce_output(&c));
        let mut work = Vec::new();
        for w in [0.0, 0.01, 1.0, 37.0] {
            let s = Complex::new(0.0, w);
            let bc = DVector::from_iterator(7, b.iter().map(|&x| Complex::new(x, 0.0)));
            let x = response(&a, &bc, s).unwrap();
            let dense: Complex<f64> = (0..7).map(|i| x[i] * c[i]).sum();
            let fast = r.transfer(s, &cr, &br, &mut work).unwrap();
            assert!((fast - dense).norm() <= 1e-12 * dense.norm().max(1.0), "{w}: {fast} vs {dense}");
        }
    }
}
