//! Elementary functions that work with and without `std`.
//!
//! With the `std` feature the platform's math library is used (fast, correctly rounded in
//! practice); without it the pure-Rust `libm` port is used.

/// e^x.
#[inline]
pub fn exp(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.exp()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::exp(x)
    }
}

/// sin x (x in radians).
#[inline]
pub fn sin(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sin()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sin(x)
    }
}

/// cos x (x in radians).
#[inline]
pub fn cos(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.cos()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::cos(x)
    }
}

/// (sin x, cos x) (x in radians), < 1 ulp: bit for bit musl's `sincos` (as ported by the
/// `libm` crate), with its common case inlined.
///
/// For |x| ≤ 3π/4 (the rocking body's range about θ_eq ≈ 47°) this is musl's own code path,
/// inlined into the caller: the kernels directly below π/4, one subtraction of π/2 (in two
/// pieces) above. That saves the two calls (sincos, then its argument reduction) and the
/// register spills around them on the right-hand side of every ride; everything else goes to
/// `libm::sincos`. Kernel polynomials and reduction constants: FreeBSD msun `k_sin.c`,
/// `k_cos.c`, `e_rem_pio2.c` (Copyright (C) 1993 by Sun Microsystems, Inc.; permission to use,
/// copy, modify and distribute freely granted, provided this notice is preserved).
// msun's published constants, verbatim.
#[allow(clippy::excessive_precision)]
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    const PIO2_1: f64 = 1.57079632673412561417e+00;
    const PIO2_1T: f64 = 6.07710050650619224932e-11;
    let ix = ((x.to_bits() >> 32) as u32) & 0x7fff_ffff;
    if ix <= 0x3fe9_21fb {
        // |x| ≲ π/4; below 2⁻²⁷√2, sin x = x (keeping the sign of −0) and cos x = 1.
        if ix < 0x3e46_a09e {
            return (x, 1.0);
        }
        return (kernel_sin(x, 0.0, false), kernel_cos(x, 0.0));
    }
    // |x| ≲ 3π/4 but not within musl's cancellation guard around π/2.
    if ix <= 0x4002_d97c && (ix & 0xfffff) != 0x921fb {
        if x > 0.0 {
            // x − π/2 = y0 + y1; sin x = cos(x − π/2), cos x = −sin(x − π/2).
            let z = x - PIO2_1;
            let y0 = z - PIO2_1T;
            let y1 = (z - y0) - PIO2_1T;
            return (kernel_cos(y0, y1), -kernel_sin(y0, y1, true));
        }
        // x + π/2 = y0 + y1; sin x = −cos(x + π/2), cos x = sin(x + π/2).
        let z = x + PIO2_1;
        let y0 = z + PIO2_1T;
        let y1 = (z - y0) + PIO2_1T;
        return (-kernel_cos(y0, y1), kernel_sin(y0, y1, true));
    }
    libm::sincos(x)
}

/// sin(x + y) for |x| ≤ π/4, y a tail below ulp(x) (msun `__kernel_sin`); `tail` false
/// means y = 0 and uses the shorter form.
// msun's published constants, verbatim.
#[allow(clippy::excessive_precision)]
#[inline(always)]
fn kernel_sin(x: f64, y: f64, tail: bool) -> f64 {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    if tail {
        x - ((z * (0.5 * y - v * r) - y) - v * S1)
    } else {
        x + v * (S1 + z * r)
    }
}

/// cos(x + y) for |x| ≤ π/4, y a tail below ulp(x) (msun `__kernel_cos`).
// msun's published constants, verbatim.
#[allow(clippy::excessive_precision)]
#[inline(always)]
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// √x.
#[inline]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// |x|.
#[inline]
pub fn abs(x: f64) -> f64 {
    if x < 0.0 { -x } else { x }
}

/// ∛x (real cube root).
#[inline]
pub fn cbrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.cbrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::cbrt(x)
    }
}

/// arcsin x, rad.
#[inline]
pub fn asin(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.asin()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::asin(x)
    }
}

/// arccos x, rad.
#[inline]
pub fn acos(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.acos()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::acos(x)
    }
}

/// ⌈x⌉.
#[inline]
pub fn ceil(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.ceil()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::ceil(x)
    }
}

/// ⌊x⌋.
#[inline]
pub fn floor(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.floor()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::floor(x)
    }
}

/// ln x.
#[inline]
pub fn ln(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.ln()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::log(x)
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    /// Compares with the `libm` crate's `sincos` (the reference: the same algorithm through
    /// musl's branchy code path); they must agree bit for bit.
    fn check(x: f64) {
        let (s, c) = sin_cos(x);
        let (rs, rc) = libm::sincos(x);
        if rs.is_nan() {
            assert!(s.is_nan() && c.is_nan() && rc.is_nan(), "x = {x:e}");
        } else {
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (rs.to_bits(), rc.to_bits()),
                "x = {x:e} ({:#x}): ({s:e}, {c:e}) vs ({rs:e}, {rc:e})",
                x.to_bits()
            );
        }
    }

    #[test]
    fn sin_cos_equals_musl_on_a_dense_grid() {
        // Every quadrant boundary in [−20, 20] is crossed many times.
        for i in -250_000..=250_000 {
            check(f64::from(i) * 8e-5);
        }
    }

    #[test]
    fn sin_cos_equals_musl_on_random_arguments_of_every_size() {
        // xorshift64: uniform bit patterns cover every exponent, sign and mantissa.
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..250_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            check(f64::from_bits(state));
            // And uniform magnitudes up to 2²¹ (past the medium-range limit 2²⁰·π/2).
            check((state >> 11) as f64 / (1u64 << 53) as f64 * 4e6 - 2e6);
        }
    }

    #[test]
    fn sin_cos_equals_musl_next_to_multiples_of_half_pi() {
        // Near k·π/2 the reduction cancels and needs its second and third rounds.
        for k in (-2_000_000i64..=2_000_000).step_by(61).chain(-64..=64) {
            let x = k as f64 * core::f64::consts::FRAC_PI_2;
            for d in -3i64..=3 {
                check(f64::from_bits(
                    (x.to_bits().cast_signed() + d).cast_unsigned(),
                ));
            }
        }
    }

    #[test]
    fn sin_cos_special_values() {
        for x in [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            5e-324,
            1e-300,
            1e-9,
            core::f64::consts::FRAC_PI_4,
            -core::f64::consts::FRAC_PI_4,
            1e300,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            check(x);
        }
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
