//! The sliding surface S = C·X (Eq. 14): design by eigenstructure assignment (Eq. 15, after
//! Dorling & Zinober and El-Ghezawi et al.) and analysis of any given C.

use crate::error::{Error, Result};
use nalgebra::{Complex, DMatrix, Matrix4, Vector4};
use std::fmt;

/// A desired or computed pole, 1/s.
pub type Pole = Complex<f64>;

/// Parses a pole list such as `-10+10i,-10-10i,-60` (also `j` for the imaginary unit).
pub fn parse_poles(text: &str) -> Result<Vec<Pole>> {
    text.split(',').map(|p| parse_pole(p.trim())).collect()
}

fn parse_pole(p: &str) -> Result<Pole> {
    let bad = || Error::invalid("poles", "numbers like -10+10i or -60", format!("\"{p}\""));
    let s: String = p.chars().filter(|c| !c.is_whitespace()).collect();
    if s.is_empty() {
        return Err(bad());
    }
    if let Some(body) = s.strip_suffix(['i', 'j']) {
        // Split at the last sign that is not the leading one nor an exponent's.
        let bytes = body.as_bytes();
        let split = (1..bytes.len())
            .rev()
            .find(|&k| (bytes[k] == b'+' || bytes[k] == b'-') && !matches!(bytes[k - 1], b'e' | b'E'));
        let (re, im) = match split {
            Some(k) => (&body[..k], &body[k..]),
            None => ("0", body),
        };
        let im = match im {
            "+" | "" => "1",
            "-" => "-1",
            x => x,
        };
        let re: f64 = re.parse().map_err(|_| bad())?;
        let im: f64 = im.parse().map_err(|_| bad())?;
        Ok(Complex::new(re, im))
    } else {
        s.parse::<f64>().map(|r| Complex::new(r, 0.0)).map_err(|_| bad())
    }
}

/// Checks a desired sliding pole set: `n` poles, finite, in the open left half-plane, complex
/// ones in conjugate pairs.
pub fn validate_poles(poles: &[Pole], n: usize) -> Result<()> {
    let list = PoleList(poles).to_string();
    if poles.len() != n {
        return Err(Error::invalid(
            "poles",
            format!("{n} poles (the sliding dynamics have order {n})"),
            list,
        ));
    }
    for p in poles {
        if !(p.re.is_finite() && p.im.is_finite()) || p.re >= 0.0 {
            return Err(Error::invalid("poles", "in the open left half-plane (Re < 0)", list));
        }
        if p.im != 0.0 {
            let partners = poles.iter().filter(|q| (**q - p.conj()).norm() <= 1e-9 * p.norm()).count();
            let same = poles.iter().filter(|q| (**q - *p).norm() <= 1e-9 * p.norm()).count();
            if partners != same {
                return Err(Error::invalid("poles", "complex poles in conjugate pairs", list));
            }
        }
    }
    Ok(())
}

/// Displays a pole list as `-10+10i, -10-10i, -60`.
pub struct PoleList<'a>(pub &'a [Pole]);

impl fmt::Display for PoleList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let items: Vec<String> = self
            .0
            .iter()
            .map(|p| if p.im == 0.0 { format!("{}", p.re) } else { format!("{}{:+}i", p.re, p.im) })
            .collect();
        f.write_str(&items.join(", "))
    }
}

/// Designs C (1×4) so that the sliding motion of ẋ = A·x + B·u on C·x = 0 has the given poles,
/// with C·B = 1 (Eq. 15): each pole λ gets the eigenvector w = (A − λI)⁻¹·B (N = 1), a complex
/// pair contributes Re w and Im w, and C is the last row of [W B]⁻¹ (so C·W = 0, C·B = 1).
pub fn design_surface(a: &Matrix4<f64>, b: &Vector4<f64>, poles: &[Pole]) -> Result<Vector4<f64>> {
    validate_poles(poles, 3)?;
    let mut cols: Vec<Vector4<f64>> = Vec::with_capacity(4);
    let mut used = vec![false; poles.len()];
    for (i, &p) in poles.iter().enumerate() {
        if used[i] {
            continue;
        }
        used[i] = true;
        let m = DMatrix::from_fn(4, 4, |r, c| {
            Complex::new(a[(r, c)], 0.0) - if r == c { p } else { Complex::new(0.0, 0.0) }
        });
        let rhs = DMatrix::from_fn(4, 1, |r, _| Complex::new(b[r], 0.0));
        let w = m.lu().solve(&rhs).ok_or_else(|| {
            Error::invalid("poles", "not eigenvalues of the open-loop A0", PoleList(poles).to_string())
        })?;
        if p.im == 0.0 {
            cols.push(Vector4::from_fn(|r, _| w[r].re));
        } else {
            cols.push(Vector4::from_fn(|r, _| w[r].re));
            cols.push(Vector4::from_fn(|r, _| w[r].im));
            if let Some(j) =
                (0..poles.len()).find(|&j| !used[j] && (poles[j] - p.conj()).norm() <= 1e-9 * p.norm())
            {
                used[j] = true;
            }
        }
    }
    cols.push(*b);
    let wb = Matrix4::from_columns(&cols);
    let inv = wb.try_inverse().ok_or_else(|| {
        Error::invalid(
            "poles",
            "giving independent eigenvectors (repeated poles?)",
            PoleList(poles).to_string(),
        )
    })?;
    Ok(inv.row(3).transpose())
}

/// The sliding poles of a surface C on ẋ = A·x + B·u: the non-zero eigenvalues of the
/// equivalent-control dynamics (I − B·(C·B)⁻¹·C)·A, sorted by real part then imaginary part.
pub fn sliding_poles(a: &Matrix4<f64>, b: &Vector4<f64>, c: &Vector4<f64>) -> Result<Vec<Pole>> {
    let cb = c.dot(b);
    if cb.abs() < 1e-12 {
        return Err(Error::invalid("c", "a surface with C·B ≠ 0", format!("{c:?}")));
    }
    let a_eq = (Matrix4::identity() - b * c.transpose() / cb) * a;
    let mut eig: Vec<Pole> = a_eq.complex_eigenvalues().iter().copied().collect();
    // Drop the structural zero eigenvalue (left eigenvector C).
    let k = (0..4).min_by(|&i, &j| eig[i].norm().total_cmp(&eig[j].norm())).unwrap_or(0);
    eig.remove(k);
    sort_poles(&mut eig);
    Ok(eig)
}

/// Sorts poles by real part, then imaginary part descending.
pub fn sort_poles(p: &mut [Pole]) {
    p.sort_by(|x, y| x.re.total_cmp(&y.re).then(y.im.total_cmp(&x.im)));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::System;

    fn nominal() -> (Matrix4<f64>, Vector4<f64>) {
        let s = System::default().nominal_seat();
        (s.a_matrix(), s.b_vector())
    }

    /// Independent analysis: regular form. With B = −e3/m1, the state [q1, q2, q̇2] is
    /// unactuated and q̇1 = −(c1·q1 + c2·q2 + c4·q̇2)/c3 on the surface; the reduced 3×3
    /// dynamics follow from rows 1, 2, 4 of A.
    fn regular_form_poles(a: &Matrix4<f64>, c: &Vector4<f64>) -> Vec<Pole> {
        let idx = [0usize, 1, 3];
        let mut r = nalgebra::Matrix3::zeros();
        for (ri, &i) in idx.iter().enumerate() {
            for (cj, &j) in idx.iter().enumerate() {
                r[(ri, cj)] = a[(i, j)] - a[(i, 2)] * c[j] / c[2];
            }
        }
        let mut p: Vec<Pole> = r.complex_eigenvalues().iter().copied().collect();
        sort_poles(&mut p);
        p
    }

    fn close(p: &[Pole], q: &[Pole], tol: f64) -> bool {
        p.len() == q.len() && p.iter().zip(q).all(|(a, b)| (a - b).norm() <= tol * b.norm().max(1.0))
    }

    #[test]
    fn designed_surface_reproduces_requested_poles() {
        let (a, b) = nominal();
        for set in ["-10+10i,-10-10i,-60", "-5,-8,-12", "-2+3i,-2-3i,-40", "-30,-1+0.5i,-1-0.5i"] {
            let mut want = parse_poles(set).unwrap();
            sort_poles(&mut want);
            let c = design_surface(&a, &b, &want).unwrap();
            assert!((c.dot(&b) - 1.0).abs() < 1e-9, "CB = {}", c.dot(&b));
            let got = sliding_poles(&a, &b, &c).unwrap();
            assert!(close(&got, &want, 1e-6), "{set}: got {}", PoleList(&got));
            assert!(close(&regular_form_poles(&a, &c), &want, 1e-6), "{set}: regular form");
        }
    }

    #[test]
    fn analysis_of_the_printed_c_matches_the_regular_form() {
        let (a, b) = nominal();
        let c = Vector4::new(-1137.63, 739.726, -20.0, -126.279);
        let p = sliding_poles(&a, &b, &c).unwrap();
        assert!(close(&p, &regular_form_poles(&a, &c), 1e-9), "{}", PoleList(&p));
        assert!(p.iter().all(|p| p.re < 0.0));
    }

    #[test]
    fn invalid_pole_sets_are_clear_errors() {
        let (a, b) = nominal();
        let err = |s: &str| design_surface(&a, &b, &parse_poles(s).unwrap()).unwrap_err().to_string();
        assert!(err("-1,-2").contains("3 poles"));
        assert!(err("-1,2,-3").contains("left half-plane"));
        assert!(err("-1+2i,-1-3i,-4").contains("conjugate pairs"));
        assert!(err("-1+2i,-5,-4").contains("conjugate pairs"));
        assert!(parse_poles("-1,abc").unwrap_err().to_string().contains("\"abc\""));
    }

    #[test]
    fn parses_pole_notations() {
        let p = parse_poles("-10+10i, -10-10j, -60, -1e1+2e0i, -3i").unwrap();
        assert_eq!(p[0], Complex::new(-10.0, 10.0));
        assert_eq!(p[1], Complex::new(-10.0, -10.0));
        assert_eq!(p[2], Complex::new(-60.0, 0.0));
        assert_eq!(p[3], Complex::new(-10.0, 2.0));
        assert_eq!(p[4], Complex::new(0.0, -3.0));
    }
}
