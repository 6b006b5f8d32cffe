//! The linearised model's closed forms (the sweeps' fast path; see the
//! [module docs](super)): δ'' + 2ζωδ' + ω²δ = −(ω²/g) u(t) for a piecewise-constant u.

use super::ride::Ride;
use cableride_shaping::AccelerationStep;
use core::f64::consts::PI;

/// Closed-form response of the linearised model (module docs) to a piecewise-constant
/// forcing u(t) given as steps (Δu_k at t_k, m/s²): δ'' + 2ζωδ' + ω²δ = −(ω²/g) u, from rest
/// at δ = 0. Returns (δ, δ') at time `t` (rad, rad/s). `omega` in rad/s, `zeta` in [0, 1),
/// `gravity` in m/s².
pub fn linear_response(
    omega: f64,
    zeta: f64,
    gravity: f64,
    steps: &[AccelerationStep],
    t: f64,
) -> (f64, f64) {
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let zw = zeta * omega;
    let (mut d, mut d_dot) = (0.0, 0.0);
    for s in steps.iter().take_while(|s| s.time_s <= t) {
        let tau = t - s.time_s;
        // Undamped (the default): e^0 = 1 exactly, without the call.
        let decay = if zw == 0.0 { 1.0 } else { (-zw * tau).exp() };
        let (sn, cs) = cableride_shaping::math::sin_cos(wd * tau);
        // Unit-step response: δ = −(1/g)[1 − e^{−ζωτ}(cos ω_d τ + (ζω/ω_d) sin ω_d τ)],
        // δ' = −(1/g) e^{−ζωτ} (ω²/ω_d) sin ω_d τ.
        d -= s.delta_acceleration * (1.0 - decay * (cs + zw / wd * sn));
        d_dot -= s.delta_acceleration * decay * omega * omega / wd * sn;
    }
    (d / gravity, d_dot / gravity)
}

/// Closed-form linearised residual semi-amplitude (rad) after a rest-to-rest command whose
/// forcing steps are `steps` (Δu_k at t_k, m/s², Σ Δu_k = 0): √(δ² + (δ'/ω)²) at the last
/// step, the amplitude of the free oscillation that follows (for ζ = 0 it stays constant;
/// with damping it is the amplitude at the end of the command). Cost: one sin/cos per step.
pub fn linear_residual_amplitude(
    omega: f64,
    zeta: f64,
    gravity: f64,
    steps: &[AccelerationStep],
) -> f64 {
    let t_end = steps.last().map_or(0.0, |s| s.time_s);
    let (d, d_dot) = linear_response(omega, zeta, gravity, steps, t_end);
    d.hypot(d_dot / omega)
}

/// Samples per period of the damped transient-peak search.
const SAMPLES_PER_PERIOD: f64 = 64.0;
/// Periods of each long constant piece the damped transient-peak search samples (see there).
const SAMPLED_PERIODS: f64 = 2.0;
/// Longest piece (in samples) the damped search still samples over its whole length.
const MAX_PIECE_SAMPLES: f64 = 1e5;

fn wd_of(omega: f64, zeta: f64) -> f64 {
    omega * (1.0 - zeta * zeta).sqrt()
}

/// Closed-form linearised transient peak (rad): the largest |δ| between the first and last
/// step of the forcing. For ζ = 0 it is exact (on each constant piece δ = c + R cos(ωt − ψ),
/// whose extrema are checked analytically); with damping each piece is sampled at 64 points
/// per period over its first two damped periods (where its peak lies). Work: O(steps²),
/// independent of the durations.
pub fn linear_transient_peak(
    omega: f64,
    zeta: f64,
    gravity: f64,
    steps: &[AccelerationStep],
) -> f64 {
    let mut peak: f64 = 0.0;
    for (k, w) in steps.windows(2).enumerate() {
        let (ta, tb) = (w[0].time_s, w[1].time_s);
        let mut check = |t: f64| {
            let (d, _) = linear_response(omega, zeta, gravity, &steps[..=k], t);
            peak = peak.max(d.abs());
        };
        check(ta);
        check(tb);
        if zeta == 0.0 {
            // δ(t) = −U/g + Re(Z e^{−iωt})/g with Z = Σ Δu_k e^{iωt_k}: extrema where
            // ωt − arg Z = mπ.
            let (mut re, mut im) = (0.0, 0.0);
            for s in &steps[..=k] {
                let (sn, cs) = cableride_shaping::math::sin_cos(omega * s.time_s);
                re += s.delta_acceleration * cs;
                im += s.delta_acceleration * sn;
            }
            let psi = im.atan2(re);
            let m_start = ((omega * ta - psi) / PI).ceil() as i64;
            let m_end = ((omega * tb - psi) / PI).floor() as i64;
            // Only the first two interior extrema per sign can matter (the rest repeat them).
            for m in m_start..=m_end.min(m_start + 1) {
                check((psi + m as f64 * PI) / omega);
            }
        } else {
            // On a constant piece δ = c + e^{−ζωτ} R cos(ω_d τ − ψ): |δ| ≤ |c| + e^{−ζωτ} R
            // decreases with τ and is reached within the first damped period, so the first
            // two periods hold the piece's peak. Sampling only them bounds the work by the
            // number of steps, not by the command's length (a 3e11 s acceleration phase used
            // to mean 1e13 samples: issue 13, item 5). Pieces of up to MAX_PIECE_SAMPLES
            // samples (1560 periods) are sampled over their whole length exactly as before.
            let periods = (tb - ta) * omega / (2.0 * PI);
            if periods * SAMPLES_PER_PERIOD <= MAX_PIECE_SAMPLES {
                let n = (periods * SAMPLES_PER_PERIOD).ceil().max(1.0) as usize;
                for j in 1..n {
                    check(ta + (tb - ta) * j as f64 / n as f64);
                }
            } else {
                let n = (SAMPLED_PERIODS * SAMPLES_PER_PERIOD) as usize;
                let dt = 2.0 * PI / (wd_of(omega, zeta) * SAMPLES_PER_PERIOD);
                for j in 1..=n {
                    check(ta + dt * j as f64);
                }
            }
        }
    }
    peak
}

/// The linearised fast path for `ride` (module docs): forcing u = a cos φ̄ with φ̄ the slope
/// at mid-ride, robot at its riding l_act, counterweight moves ignored. Returns
/// (transient peak, residual semi-amplitude), rad.
pub fn linear_residual(ride: &Ride) -> (f64, f64) {
    let robot = &ride.robot;
    let omega = robot.natural_angular_frequency(robot.l_act);
    let end = ride.command.end_time();
    let distance = ride.command.position(end);
    let (cos, _, _) = ride.path.slope_and_curvature(ride.start + 0.5 * distance);
    let steps: Vec<AccelerationStep> = ride
        .command
        .steps()
        .iter()
        .map(|s| AccelerationStep {
            time_s: s.time_s,
            delta_acceleration: s.delta_acceleration * cos,
        })
        .collect();
    let z = robot.damping_ratio;
    (
        linear_transient_peak(omega, z, robot.gravity, &steps),
        linear_residual_amplitude(omega, z, robot.gravity, &steps),
    )
}
