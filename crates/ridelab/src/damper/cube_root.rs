//! The cube root of the field inversion (Eq. 19: E = (F/c)^(1/χ), for the paper's χ = 1.5
//! E = ∛((F/c)²)), which every controlled ER ride takes at every control sample.
//!
//! It is CORE-MATH's correctly rounded `cbrt` (A. Sibidanov, MIT licence), as the `libm` crate
//! ports it and as Rust's `f64::cbrt` links it on Linux: correctly rounded, so every correct
//! implementation gives the same bits. Here its common path is inlined into the caller; the
//! call, and the two `fma` calls the library dispatches at run time, were 12–13 % of a batched
//! compare grid. Where the caller is compiled for FMA (the batched kernel's AVX2 and AVX-512
//! chunks) `mul_add` is one instruction. Every case the library treats on a cold path (zero,
//! subnormal, infinite or NaN input; a result near a rounding boundary) is the library's own
//! [`libm::cbrt`], so the result is that function's, bit for bit, for every input.

/// 2^(1/3) and 2^(2/3): the scale of each exponent residue modulo 3.
const ESCALE: [u64; 3] = [0x3ff0_0000_0000_0000, 0x3ff4_28a2_f98d_728b, 0x3ff9_65fe_a53d_6e3d];
/// c0 + c1·z + c2·z² + c3·z³ approximates z^(1/3) on [1, 2] (error < 9.2e-5).
const C: [u64; 4] =
    [0x3fe1_b0ba_bccf_ef9c, 0x3fe2_c9a3_e94d_1da5, 0xbfc4_dc30_b1a1_ddba, 0x3f97_a8d3_e4ec_9b07];
/// 1/3 and 2/9 rounded to double.
const U0: u64 = 0x3fd5_5555_5555_5555;
const U1: u64 = 0x3fcc_71c7_1c71_c71c;
/// The reciprocal's scale by residue and sign.
const RSC: [f64; 6] = [1.0, -1.0, 0.5, -0.5, 0.25, -0.25];
const SIG_MASK: u64 = (1 << 52) - 1;
/// 2^-53 (half an ulp of 1), 2^-52 + 2^-53 and 2^-75.
const HALF_ULP: u64 = 0x3ca0_0000_0000_0000;
const THREE_HALF_ULP: u64 = 0x3cb8_0000_0000_0000;
const NEAR: u64 = 0x3b40_0000_0000_0000;

/// ∛x correctly rounded to nearest: [`libm::cbrt`]'s result for every `x`.
#[inline(always)]
pub fn cbrt(x: f64) -> f64 {
    let f = f64::from_bits;
    let hx = x.to_bits();
    let sign = hx >> 63;
    let e = (hx >> 52) as u32 & 0x7ff;
    if ((e + 1) & 0x7ff) < 2 {
        return libm::cbrt(x);
    }
    let e = e + 3072;
    let (et, it) = (e / 3, e % 3);
    // x = zz·2^(3·(et − 1365)) with 1 ≤ |zz| < 8, and zz = z·2^it with 1 ≤ z < 2.
    let cvt1 = (hx & SIG_MASK) | (0x3ff << 52);
    let zz = f((cvt1 + (u64::from(it) << 52)) | (sign << 63));
    let isc = f(ESCALE[it as usize] | (sign << 63));
    let z = f(cvt1);
    let r = 1.0 / z;
    let rr = r * RSC[((it as usize) << 1) | sign as usize];
    let z2 = z * z;
    let c0 = f(C[0]) + z * f(C[1]);
    let c2 = f(C[2]) + z * f(C[3]);
    let mut y = c0 + z2 * c2;
    let y2 = y * y;
    // A cubic variant of Newton's step on 1 − z/y³, then one linear step in double-double.
    let h = y2 * (y * r) - 1.0;
    y -= (h * y) * (f(U0) - f(U1) * h);
    y *= isc;
    let y2 = y * y;
    let y2l = y.mul_add(y, -y2);
    let y3 = y2 * y;
    let y3l = y.mul_add(y2, -y3) + y * y2l;
    let h = ((y3 - zz) + y3l) * rr;
    let mut dy = h * (y * f(U0));
    let y1 = y - dy;
    dy = (y - y1) - dy;
    // ∛zz ≈ y1 + dy with |dy| < ½ ulp: too close to a rounding boundary for this path.
    let ady = dy.abs();
    if (ady - f(HALF_ULP)).abs() < f(NEAR) || (ady - f(THREE_HALF_ULP)).abs() < f(NEAR) {
        return libm::cbrt(x);
    }
    let cvt3 = y1.to_bits().wrapping_add(u64::from(et.wrapping_sub(342).wrapping_sub(1023)) << 52);
    let m0 = cvt3 << 30;
    if (m0 ^ (m0 >> 63)) <= (1 << 30) {
        return libm::cbrt(x);
    }
    f(cvt3)
}

#[cfg(test)]
mod tests {
    use super::cbrt;
    use rand::{Rng, SeedableRng};

    /// Inputs over the whole range: random bit patterns (every exponent, subnormals, both
    /// signs), the field inversion's own range (r² in [0, 100): fields up to 21.5 kV/mm), exact
    /// cubes and their neighbours (results on and next to a representable value), the specials.
    fn inputs() -> Vec<f64> {
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(38);
        let mut v: Vec<f64> = (0..400_000).map(|_| f64::from_bits(rng.next_u64())).collect();
        v.extend((0..400_000).map(|_| 100.0 * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64));
        for k in 1..20_000u64 {
            let c = (k * k * k) as f64;
            v.extend([c, f64::from_bits(c.to_bits() + 1), f64::from_bits(c.to_bits() - 1), c / 8.0]);
        }
        // The two inputs CORE-MATH corrects by hand, and specials.
        v.extend([f64::from_bits(0x4009_b782_23aa_307c), f64::from_bits(0x401a_202b_fc89_ddff)]);
        v.extend([
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            f64::INFINITY,
            -f64::INFINITY,
            f64::NAN,
            1.0,
            8.0,
        ]);
        v
    }

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    #[test]
    fn the_inlined_cube_root_is_the_librarys_bit_for_bit() {
        for x in inputs() {
            let (got, lib) = (cbrt(x), libm::cbrt(x));
            assert!(same(got, lib), "cbrt({x:e} = {:#018x}): {got:e} against libm's {lib:e}", x.to_bits());
            // What the rides used before: Rust's f64::cbrt (the same function on Linux).
            #[cfg(target_os = "linux")]
            assert!(same(got, x.cbrt()), "cbrt({x:e}): {got:e} against f64::cbrt's {:e}", x.cbrt());
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    fn cbrt_fma(x: f64) -> f64 {
        cbrt(x)
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn compiled_for_fma_it_is_the_same_function() {
        if !std::arch::is_x86_feature_detected!("fma") {
            return;
        }
        for x in inputs() {
            // SAFETY: the CPU has FMA (checked above).
            let got = unsafe { cbrt_fma(x) };
            assert!(same(got, libm::cbrt(x)), "cbrt({x:e}) with FMA: {got:e}");
        }
    }

    #[test]
    fn exact_cubes_signs_and_octaves_come_out_exact() {
        // Properties of any correctly rounded cube root, whatever its implementation.
        for k in 1..(1u64 << 17) {
            let c = (k * k * k) as f64; // exact below 2^53
            assert_eq!(cbrt(c), k as f64, "cbrt({k}³)");
            assert_eq!(cbrt(-c), -(k as f64));
        }
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(39);
        for _ in 0..100_000 {
            let x = 1.0 + (rng.next_u64() >> 12) as f64 / (1u64 << 52) as f64;
            assert_eq!(cbrt(8.0 * x), 2.0 * cbrt(x), "cbrt(8·{x})");
            assert_eq!(cbrt(x / 512.0), cbrt(x) / 8.0, "cbrt({x}/512)");
        }
    }
}
