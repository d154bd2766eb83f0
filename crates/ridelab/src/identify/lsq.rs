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

/// Fits y on the columns of `x` (each a regressor of length n).
pub fn fit(columns: &[Vec<f64>], y: &[f64]) -> Result<LinearFit> {
    let (n, p) = (y.len(), columns.len());
    if n <= p {
        return Err(Error::invalid("number of points", format!("> {p} (the number of parameters)"), n));
    }
    let x = DMatrix::from_fn(n, p, |i, j| columns[j][i]);
    let yv = DVector::from_column_slice(y);
    let xtx = x.transpose() * &x;
    let inv = xtx
        .try_inverse()
        .ok_or_else(|| Error::Numerical("the regressors are linearly dependent (singular fit)".into()))?;
    let beta = &inv * x.transpose() * &yv;
    let fitted = &x * &beta;
    let rss: f64 = (&yv - &fitted).iter().map(|r| r * r).sum();
    let mean = y.iter().sum::<f64>() / n as f64;
    let tss: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    let s2 = rss / (n - p) as f64;
    Ok(LinearFit {
        coef: beta.iter().copied().collect(),
        stderr: (0..p).map(|j| (s2 * inv[(j, j)]).max(0.0).sqrt()).collect(),
        r2: if tss > 0.0 { 1.0 - rss / tss } else { 1.0 },
        residual_std: s2.sqrt(),
        fitted: fitted.iter().copied().collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_line_and_textbook_standard_error() {
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| 2.0 + 3.0 * v).collect();
        let f = fit(&[vec![1.0; 10], x.clone()], &y).unwrap();
        assert!((f.coef[0] - 2.0).abs() < 1e-12 && (f.coef[1] - 3.0).abs() < 1e-12);
        assert!((f.r2 - 1.0).abs() < 1e-12);
        // With noise ±1 alternating, se(slope) = s/√Σ(x − x̄)².
        let y2: Vec<f64> =
            y.iter().enumerate().map(|(i, v)| v + if i % 2 == 0 { 1.0 } else { -1.0 }).collect();
        let f2 = fit(&[vec![1.0; 10], x.clone()], &y2).unwrap();
        let sxx: f64 = x.iter().map(|v| (v - 4.5).powi(2)).sum();
        assert!((f2.stderr[1] - f2.residual_std / sxx.sqrt()).abs() < 1e-12);
    }
}
