//! Ordinary least squares with standard errors and R².

use crate::error::{Error, Result};
use nalgebra::{DMatrix, DVector};

/// y ≈ X·β.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearFit {
    /// The coefficients, one per column.
    pub coef: Vec<f64>,
    /// Standard errors of the coefficients: √diag(s²·(XᵀX)⁻¹), s² = RSS/(n − p).
    pub stderr: Vec<f64>,
    /// Coefficient of determination 1 − RSS/TSS.
    pub r2: f64,
    /// Residual standard deviation s.
    pub residual_std: f64,
    /// The fitted values X·β.
    pub fitted: Vec<f64>,
}

/// Below this ratio of the smallest to the largest eigenvalue of the column-normalised XᵀX the
/// data cannot tell the regressors apart (their directions agree to ≈ 1e-6).
const RANK_TOL: f64 = 1e-12;

/// Fits y (named `y_name`) on the columns of `x` (each a regressor of length n, named in `names`).
/// Data that cannot determine the fit is an error saying what is missing: fewer points than
/// parameters, a measured quantity that does not vary, regressors that the data cannot tell
/// apart (a constant deflection cannot give a stiffness), or a non-finite result.
pub fn fit(columns: &[Vec<f64>], names: &[&str], y_name: &str, y: &[f64]) -> Result<LinearFit> {
    let (n, p) = (y.len(), columns.len());
    if n <= p {
        return Err(Error::invalid("number of points", format!("> {p} (the number of parameters)"), n));
    }
    let mean = y.iter().sum::<f64>() / n as f64;
    let tss: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    if !(tss > 0.0 && tss.is_finite()) {
        return Err(Error::Numerical(format!(
            "{y_name} does not vary over the data (or is not finite): nothing to fit"
        )));
    }
    let x = DMatrix::from_fn(n, p, |i, j| columns[j][i]);
    check_rank(&x, names)?;
    let yv = DVector::from_column_slice(y);
    let xtx = x.transpose() * &x;
    let inv = xtx
        .try_inverse()
        .ok_or_else(|| Error::Numerical("the regressors are linearly dependent (singular fit)".into()))?;
    let beta = &inv * x.transpose() * &yv;
    let fitted = &x * &beta;
    let rss: f64 = (&yv - &fitted).iter().map(|r| r * r).sum();
    let s2 = rss / (n - p) as f64;
    let f = LinearFit {
        coef: beta.iter().copied().collect(),
        stderr: (0..p).map(|j| (s2 * inv[(j, j)]).max(0.0).sqrt()).collect(),
        r2: 1.0 - rss / tss,
        residual_std: s2.sqrt(),
        fitted: fitted.iter().copied().collect(),
    };
    if f.coef.iter().chain(&f.stderr).chain([&f.r2]).any(|v| !v.is_finite()) {
        return Err(Error::Numerical(format!("the fit of {y_name} on {} is not finite", names.join(", "))));
    }
    Ok(f)
}

/// That the data tell the regressors apart: the smallest eigenvalue of the column-normalised
/// XᵀX against the largest; if not, its eigenvector names the regressors that move together.
fn check_rank(x: &DMatrix<f64>, names: &[&str]) -> Result<()> {
    let mut xs = x.clone();
    for (j, mut c) in xs.column_iter_mut().enumerate() {
        let norm = c.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(Error::Numerical(format!(
                "the data cannot determine {}: its regressor is zero (or not finite) throughout",
                names.get(j).unwrap_or(&"a parameter")
            )));
        }
        c /= norm;
    }
    let eig = (xs.transpose() * &xs).symmetric_eigen();
    let (imin, lmin) = eig.eigenvalues.iter().copied().enumerate().fold((0, f64::INFINITY), |a, (i, l)| {
        if l < a.1 {
            (i, l)
        } else {
            a
        }
    });
    let lmax = eig.eigenvalues.iter().copied().fold(0.0, f64::max);
    if lmin > RANK_TOL * lmax {
        return Ok(());
    }
    let v = eig.eigenvectors.column(imin);
    let tied: Vec<&str> =
        (0..v.len()).filter(|&j| v[j].abs() > 0.2).map(|j| *names.get(j).unwrap_or(&"?")).collect();
    Err(Error::Numerical(format!(
        "the data cannot tell {} apart (they vary together: e.g. a constant deflection, a single \
         frequency or amplitude where several are needed); measure over a range that separates them",
        tied.join(" and ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_line_and_textbook_standard_error() {
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| 2.0 + 3.0 * v).collect();
        let f = fit(&[vec![1.0; 10], x.clone()], &["a", "b"], "y", &y).unwrap();
        assert!((f.coef[0] - 2.0).abs() < 1e-12 && (f.coef[1] - 3.0).abs() < 1e-12);
        assert!((f.r2 - 1.0).abs() < 1e-12);
        // With noise ±1 alternating, se(slope) = s/√Σ(x − x̄)².
        let y2: Vec<f64> =
            y.iter().enumerate().map(|(i, v)| v + if i % 2 == 0 { 1.0 } else { -1.0 }).collect();
        let f2 = fit(&[vec![1.0; 10], x.clone()], &["a", "b"], "y", &y2).unwrap();
        let sxx: f64 = x.iter().map(|v| (v - 4.5).powi(2)).sum();
        assert!((f2.stderr[1] - f2.residual_std / sxx.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn data_that_cannot_determine_the_fit_is_an_error_saying_what() {
        let ones = vec![1.0; 10];
        let x: Vec<f64> = (0..10).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|v| 2.0 + 3.0 * v).collect();
        // A constant regressor beside the intercept: k_s would be anything.
        let e =
            fit(&[vec![0.02; 10], ones.clone()], &["k_s", "preload"], "force_n", &y).unwrap_err().to_string();
        assert!(e.contains("cannot tell k_s and preload apart"), "{e}");
        let e = fit(&[x.clone(), ones.clone()], &["k_s", "preload"], "force_n", &[5040.0; 10])
            .unwrap_err()
            .to_string();
        assert!(e.contains("force_n does not vary"), "{e}");
        let e =
            fit(&[vec![0.0; 10], ones.clone()], &["k_s", "preload"], "force_n", &y).unwrap_err().to_string();
        assert!(e.contains("cannot determine k_s"), "{e}");
        let mut big = y.clone();
        big[3] = 1e300;
        assert!(fit(&[x.clone(), ones.clone()], &["k_s", "preload"], "force_n", &big).is_err());
        // Nearly dependent but separable data still fit.
        let x2: Vec<f64> = x.iter().map(|v| 1.0 + 1e-3 * v).collect();
        assert!(fit(&[x2, ones], &["k_s", "preload"], "force_n", &y).is_ok());
    }
}
