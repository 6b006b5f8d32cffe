//! Closed forms of the damped single-degree oscillator m ü + c u̇ + k u = f with constant
//! coefficients: exact propagation over a step (under-, critically and over-damped), the
//! residual semi-amplitude of a free motion, and the small-angle sine/cosine the stepping
//! models use (physics.md §2). Shared by the two spring-mass model and the modal solver.

/// Semi-amplitude of the free motion m ü + c u̇ + k u = 0 from (u₀, v₀): the initial amplitude
/// √(u₀² + ((v₀ + σu₀)/ω_d)²) of the decaying oscillation when under-damped; otherwise the
/// largest |u| still ahead, now or at the single turning point u̇ = 0, where
/// v₀ C = (σ v₀ + ω² u₀) S, i.e. tanh(μt)/μ (over-damped) or t (critical) equals
/// r = v₀ / (σ v₀ + ω² u₀).
#[inline]
pub(crate) fn free_vibration_semi_amplitude(
    mass: f64,
    damping: f64,
    stiffness: f64,
    u: f64,
    v: f64,
) -> f64 {
    let sigma = damping / (2.0 * mass);
    let omega2 = stiffness / mass;
    let omega_d2 = omega2 - sigma * sigma;
    if omega_d2 > 0.0 {
        return u.hypot((v + sigma * u) / omega_d2.sqrt());
    }
    let r = v / (sigma * v + omega2 * u);
    let mu = (-omega_d2).sqrt();
    let turning = if r > 0.0 && mu * r < 1.0 {
        Some(if mu * r < 1e-8 {
            r
        } else {
            (mu * r).atanh() / mu
        })
    } else {
        None
    };
    let later = turning.map_or(0.0, |t| {
        propagate_segment(mass, damping, stiffness, 0.0, u, v, t)
            .0
            .abs()
    });
    u.abs().max(later)
}

/// Exact state (y, ẏ) after time `t` (s) of m ÿ + c ẏ + k y = f with constant mass m (kg),
/// damping c ≥ 0 (N·s/m), stiffness k > 0 (N/m) and force f (N), from (y0, v0) (m, m/s).
///
/// With u = y − f/k, σ = c/2m, ω² = k/m and λ² = ω² − σ²:
/// u(t) = e^{−σt}[u₀ C + (v₀ + σ u₀) S], u̇(t) = e^{−σt}[v₀ C − (σ v₀ + ω² u₀) S], where
/// C = cos λt and S = sin(λt)/λ when λ² > 0 (under-damped), C = 1 and S = t when λ² = 0
/// (critical), C = cosh μt and S = sinh(μt)/μ with μ² = −λ² (over-damped). The forms are
/// evaluated without cancellation or overflow in every case and are continuous across
/// critical damping.
///
/// ```
/// use cableride::numerics::sdof::propagate_segment;
/// // Undamped, released 1 cm from equilibrium: a quarter period later it passes through it.
/// let (m, k) = (90.0f64, 1.0e4f64);
/// let quarter = 0.25 * 2.0 * std::f64::consts::PI * (m / k).sqrt();
/// let (y, _v) = propagate_segment(m, 0.0, k, 0.0, 0.01, 0.0, quarter);
/// assert!(y.abs() < 1e-15);
/// ```
#[inline]
pub fn propagate_segment(
    mass: f64,
    damping: f64,
    stiffness: f64,
    force: f64,
    y0: f64,
    v0: f64,
    t: f64,
) -> (f64, f64) {
    let y_eq = force / stiffness;
    let u0 = y0 - y_eq;
    let sigma = damping / (2.0 * mass);
    let omega2 = stiffness / mass;
    let lambda2 = omega2 - sigma * sigma;
    let (ec, es) = decayed_cos_sin(sigma, lambda2, t);
    let u = u0 * ec + (v0 + sigma * u0) * es;
    let v = v0 * ec - (sigma * v0 + omega2 * u0) * es;
    (y_eq + u, v)
}

/// (sin θ, cos θ): Taylor polynomials for |θ| < 0.25 (truncation < 0.25¹⁴/14! ≈ 4e-20, below
/// rounding), the library `sin_cos` otherwise. Per-step phases ω d/v are mostly small
/// (0.04 rad at mid-span for Table 1 at 0.3 m/s), where this is several times faster. The
/// polynomials in θ² are evaluated in Estrin's scheme (short dependency chains).
#[inline]
pub(crate) fn small_sin_cos(theta: f64) -> (f64, f64) {
    if theta.abs() >= 0.25 {
        return theta.sin_cos();
    }
    let t2 = theta * theta;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    // sin θ / θ = Σ_{n=0}^{6} (−θ²)ⁿ/(2n+1)!, cos θ = Σ_{n=0}^{6} (−θ²)ⁿ/(2n)!.
    const S: [f64; 7] = [
        1.0,
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
    ];
    const C: [f64; 7] = [
        1.0,
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
    ];
    let estrin = |k: &[f64; 7]| {
        let low = (k[0] + k[1] * t2) + t4 * (k[2] + k[3] * t2);
        let high = (k[4] + k[5] * t2) + t4 * k[6];
        low + t8 * high
    };
    (theta * estrin(&S), estrin(&C))
}

/// (e^{−σt} C, e^{−σt} S) for [`propagate_segment`].
#[inline]
pub(crate) fn decayed_cos_sin(sigma: f64, lambda2: f64, t: f64) -> (f64, f64) {
    let phase2 = lambda2 * t * t; // (λt)², negative when over-damped
    if phase2.abs() < 1e-6 {
        // Near-critical: Taylor series in (λt)² (error < 1e-19 relative).
        let decay = (-sigma * t).exp();
        let c = 1.0 - phase2 / 2.0 * (1.0 - phase2 / 12.0);
        let s = t * (1.0 - phase2 / 6.0 * (1.0 - phase2 / 20.0));
        return (decay * c, decay * s);
    }
    if lambda2 > 0.0 {
        let lambda = lambda2.sqrt();
        let decay = if sigma == 0.0 {
            1.0
        } else {
            (-sigma * t).exp()
        };
        let (sin, cos) = (lambda * t).sin_cos();
        (decay * cos, decay * sin / lambda)
    } else {
        // Over-damped: e^{−σt} cosh μt = ½(e^{−(σ−μ)t} + e^{−(σ+μ)t}), with σ − μ = ω²/(σ + μ)
        // (no cancellation, no overflow).
        let mu = (-lambda2).sqrt();
        let omega2 = lambda2 + sigma * sigma;
        let slow = (-(omega2 / (sigma + mu)) * t).exp();
        let fast = (-(sigma + mu) * t).exp();
        (0.5 * (slow + fast), 0.5 * (slow - fast) / mu)
    }
}
