//! The fitted model: Σ Re(c_k G(λ_k) e^{λ_k τ}) + offset + drift·τ (τ = t − t₀), with
//! λ = −ζω + iω√(1−ζ²), ω = 2πf, c = a − ib, and G the sensor's gain (see [`Sensor`]).
//! Parameters per mode are (f, ζ, a, b), then offset and drift: f and ζ are fitted directly,
//! so their intervals come straight from the covariance.

use super::Sensor;
use core::f64::consts::PI;
use nalgebra::Complex;

/// Parameters per mode in the parameter vector (f, ζ, a, b).
pub(crate) const PER_MODE: usize = 4;

/// Number of parameters for `modes` modes (plus offset and drift).
pub(crate) fn parameter_count(modes: usize) -> usize {
    PER_MODE * modes + 2
}

/// λ and its derivatives ∂λ/∂f, ∂λ/∂ζ for frequency `f` (Hz) and damping `zeta`.
pub(crate) fn pole(f: f64, zeta: f64) -> (Complex<f64>, Complex<f64>, Complex<f64>) {
    let omega = 2.0 * PI * f;
    let root = (1.0 - zeta * zeta).max(1e-12).sqrt();
    let lambda = Complex::new(-zeta * omega, omega * root);
    let d_f = Complex::new(-zeta * 2.0 * PI, 2.0 * PI * root);
    let d_zeta = Complex::new(-omega, -omega * zeta / root);
    (lambda, d_f, d_zeta)
}

/// Sensor gain G(λ) and its derivative G'(λ).
pub(crate) fn gain(sensor: Sensor, lambda: Complex<f64>) -> (Complex<f64>, Complex<f64>) {
    match sensor {
        Sensor::Angle => (Complex::new(1.0, 0.0), Complex::new(0.0, 0.0)),
        Sensor::Rate => (lambda, Complex::new(1.0, 0.0)),
        Sensor::TangentialAccelerometer {
            radius_m,
            gravity_projection_m_per_s2,
        } => (
            lambda * lambda * radius_m + gravity_projection_m_per_s2,
            lambda * (2.0 * radius_m),
        ),
    }
}

/// Model values at relative times `tau` for parameters `p` into `out`; with `jacobian`
/// (row-major, `tau.len()` × `p.len()`), also ∂model/∂p.
pub(crate) fn evaluate(
    sensor: Sensor,
    p: &[f64],
    tau: &[f64],
    out: &mut [f64],
    mut jacobian: Option<&mut [f64]>,
) {
    let modes = (p.len() - 2) / PER_MODE;
    let np = p.len();
    let offset = p[np - 2];
    let drift = p[np - 1];
    for (i, (&t, o)) in tau.iter().zip(out.iter_mut()).enumerate() {
        *o = offset + drift * t;
        if let Some(j) = jacobian.as_deref_mut() {
            j[i * np + np - 2] = 1.0;
            j[i * np + np - 1] = t;
        }
    }
    for k in 0..modes {
        let q = &p[k * PER_MODE..(k + 1) * PER_MODE];
        let (lambda, d_f, d_zeta) = pole(q[0], q[1]);
        let (g, g_prime) = gain(sensor, lambda);
        let c = Complex::new(q[2], -q[3]);
        for (i, (&t, o)) in tau.iter().zip(out.iter_mut()).enumerate() {
            let decay = (lambda.re * t).exp();
            let (s, co) = (lambda.im * t).sin_cos();
            let e = Complex::new(decay * co, decay * s);
            let ge = g * e;
            *o += (c * ge).re;
            if let Some(j) = jacobian.as_deref_mut() {
                // ∂/∂λ of c G(λ) e^{λτ} = c (G' + τ G) e^{λτ}.
                let dl = c * (g_prime + g * t) * e;
                let row = &mut j[i * np + k * PER_MODE..i * np + (k + 1) * PER_MODE];
                row[0] = (dl * d_f).re;
                row[1] = (dl * d_zeta).re;
                row[2] = ge.re;
                row[3] = ge.im;
            }
        }
    }
}

/// Amplitude of mode `k`'s angle (in the record's angle unit) at τ: |c| e^{−ζωτ}.
pub(crate) fn angle_amplitude(p: &[f64], k: usize, tau: f64) -> f64 {
    let q = &p[k * PER_MODE..(k + 1) * PER_MODE];
    let omega = 2.0 * PI * q[0];
    q[2].hypot(q[3]) * (-q[1] * omega * tau).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian against central differences of the model itself, for each
    /// sensor (tolerance 1e-6 relative: the differences' truncation error at h = 1e-6).
    #[test]
    fn jacobian_matches_finite_differences() {
        let p = [0.47, 0.03, 1.2, -0.4, 0.55, 0.01, 0.3, 0.2, 0.05, -0.002];
        let tau: Vec<f64> = (0..50).map(|i| f64::from(i) * 0.17).collect();
        for sensor in [
            Sensor::Angle,
            Sensor::Rate,
            Sensor::TangentialAccelerometer {
                radius_m: 0.3,
                gravity_projection_m_per_s2: 6.0,
            },
        ] {
            let mut out = vec![0.0; tau.len()];
            let mut jac = vec![0.0; tau.len() * p.len()];
            evaluate(sensor, &p, &tau, &mut out, Some(&mut jac));
            for j in 0..p.len() {
                let h = 1e-6 * p[j].abs().max(1e-3);
                let (mut up, mut down) = (p, p);
                up[j] += h;
                down[j] -= h;
                let (mut yu, mut yd) = (vec![0.0; tau.len()], vec![0.0; tau.len()]);
                evaluate(sensor, &up, &tau, &mut yu, None);
                evaluate(sensor, &down, &tau, &mut yd, None);
                for i in 0..tau.len() {
                    let fd = (yu[i] - yd[i]) / (2.0 * h);
                    let an = jac[i * p.len() + j];
                    assert!(
                        (fd - an).abs() <= 1e-6 * (1.0 + an.abs()),
                        "{sensor:?} p[{j}] row {i}: {an} vs {fd}"
                    );
                }
            }
        }
    }
}
