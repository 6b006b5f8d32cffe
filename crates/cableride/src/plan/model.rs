//! The planner's linear rocking model (physics.md §11): δ'' + 2ζωδ' + ω²δ = −ω² G u(t),
//! u the commanded path acceleration, G = cos φ̄ / g the gain of [`crate::robot::linear`]
//! (rad per m/s²), and ω = ω(s) the band sample's frequency at the robot's position.
//!
//! The residual after a rest-to-rest command is the amplitude √(δ_T² + (δ'_T/ω_T)²) at its
//! end T, the measure of [`crate::robot::linear_residual_amplitude`]. On a piece of constant
//! u and frozen ω the state moves exactly by the 2×2 transition matrix Φ(h):
//! x(t+h) = x_e + Φ(h)(x(t) − x_e), x_e = (−G u, 0).

use super::band::{BandMap, sample_frequency};
use crate::robot::linear_residual_amplitude;
use cableride_shaping::{AccelerationStep, Command};
use core::f64::consts::PI;

/// The linear model's constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearRocking {
    /// Gain G = cos φ̄ / g, rad of rocking per m/s² of path acceleration (static deflection).
    pub gain_rad_per_m_s2: f64,
    /// Damping ratio ζ ∈ [0, 1).
    pub damping: f64,
}

/// Transition matrix Φ(h) of δ'' + 2ζωδ' + ω²δ = 0 over `h` seconds, row-major.
pub(crate) fn transition(omega: f64, zeta: f64, h: f64) -> [f64; 4] {
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let zw = zeta * omega;
    let e = if zw == 0.0 { 1.0 } else { (-zw * h).exp() };
    let (s, c) = (wd * h).sin_cos();
    [
        e * (c + zw / wd * s),
        e * s / wd,
        -e * omega * omega / wd * s,
        e * (c - zw / wd * s),
    ]
}

/// Sub-step of the time-varying evaluation: 1/64 of the shortest period seen.
const SUBSTEPS_PER_PERIOD: f64 = 64.0;
/// Fewest sub-pieces a whole command needs for a varying band: ω is frozen on each piece with
/// an exact transition, so a piece may span many periods, and this bounds the work whatever
/// the frequency (a 1e5 Hz band table took 7e8 sub-pieces per sample with the period rule alone).
const MAX_SUBSTEPS_PER_COMMAND: f64 = 4096.0;

/// Residual amplitude (rad) left by `command` (starting at t = 0 from rest, position 0) on
/// the band sample at relative position `u` ∈ [0, 1] of `band`.
///
/// For a constant band this is the closed form of [`crate::robot::linear`]; otherwise the
/// state is propagated piece by piece with ω frozen at each sub-piece's mid-position
/// (sub-pieces ≤ 1/64 of the local period, but never shorter than 1/4096 of the command:
/// the transition is exact for a frozen ω, so only ω's change along the path needs resolving).
pub(crate) fn residual(band: &dyn BandMap, u: f64, plant: LinearRocking, command: &Command) -> f64 {
    if band.is_constant() {
        let omega = 2.0 * PI * sample_frequency(band, u, 0.0);
        // The closed form divides by g: G = 1/g' with g' = 1/G.
        return linear_residual_amplitude(
            omega,
            plant.damping,
            1.0 / plant.gain_rad_per_m_s2,
            command.steps(),
        );
    }
    let g = plant.gain_rad_per_m_s2;
    let (mut x0, mut x1) = (0.0, 0.0);
    let (mut s, mut v) = (0.0, 0.0);
    let shortest_piece = command.end_time() / MAX_SUBSTEPS_PER_COMMAND;
    for (t0, t1, a) in command.segments() {
        let mut t = t0;
        while t < t1 {
            let omega_here = 2.0 * PI * sample_frequency(band, u, s);
            let h = (t1 - t).min((2.0 * PI / omega_here / SUBSTEPS_PER_PERIOD).max(shortest_piece));
            let mid = s + v * 0.5 * h + a * h * h / 8.0;
            let omega = 2.0 * PI * sample_frequency(band, u, mid);
            let phi = transition(omega, plant.damping, h);
            let xe = -g * a;
            let (d0, d1) = (x0 - xe, x1);
            x0 = xe + phi[0] * d0 + phi[1] * d1;
            x1 = phi[2] * d0 + phi[3] * d1;
            s += v * h + 0.5 * a * h * h;
            v += a * h;
            t += h;
        }
    }
    let omega_end = 2.0 * PI * sample_frequency(band, u, s);
    x0.hypot(x1 / omega_end)
}

/// Largest residual (rad) of `command` over `samples` evenly spaced band samples, with the
/// relative position in the band where it occurs.
pub(crate) fn worst_residual(
    band: &dyn BandMap,
    samples: usize,
    plant: LinearRocking,
    command: &Command,
) -> (f64, f64) {
    super::band::sample_fractions(samples)
        .into_iter()
        .map(|u| (residual(band, u, plant, command), u))
        .fold((0.0, 0.0), |best, x| if x.0 > best.0 { x } else { best })
}

/// The grid's response rows: for each band sample, the two rows (δ_T, δ'_T/ω_T) of the map
/// from the interval accelerations a_k (m/s², constant on [k h, (k+1) h)) to the residual
/// state, in rad per m/s². `positions` are the mid-interval positions (m) at which ω is
/// frozen (ignored for a constant band).
pub(crate) fn response_rows(
    band: &dyn BandMap,
    fractions: &[f64],
    plant: LinearRocking,
    h: f64,
    positions: &[f64],
    end_position: f64,
) -> Vec<[Vec<f64>; 2]> {
    let n = positions.len();
    fractions
        .iter()
        .map(|&u| {
            let mut rows = [vec![0.0; n], vec![0.0; n]];
            let omega_end = 2.0 * PI * sample_frequency(band, u, end_position);
            // P = Φ_{N-1} … Φ_{k+1}, accumulated backward from the end.
            let mut p = [1.0, 0.0, 0.0, 1.0];
            let constant = band.is_constant();
            let mut phi = transition(omega_end, plant.damping, h);
            for k in (0..n).rev() {
                if !constant {
                    let omega = 2.0 * PI * sample_frequency(band, u, positions[k]);
                    phi = transition(omega, plant.damping, h);
                }
                // (I − Φ_k) x_e with x_e = (−G, 0) per unit acceleration.
                let b0 = -(1.0 - phi[0]) * plant.gain_rad_per_m_s2;
                let b1 = phi[2] * plant.gain_rad_per_m_s2;
                rows[0][k] = p[0] * b0 + p[1] * b1;
                rows[1][k] = (p[2] * b0 + p[3] * b1) / omega_end;
                p = [
                    p[0] * phi[0] + p[1] * phi[2],
                    p[0] * phi[1] + p[1] * phi[3],
                    p[2] * phi[0] + p[3] * phi[2],
                    p[2] * phi[1] + p[3] * phi[3],
                ];
            }
            rows
        })
        .collect()
}

/// The piecewise-constant command a_k on [k h, (k+1) h) as a step list.
pub(crate) fn grid_command(accelerations: &[f64], h: f64) -> Command {
    let mut steps = Vec::with_capacity(accelerations.len() + 1);
    let mut previous = 0.0;
    for (k, &a) in accelerations.iter().enumerate() {
        steps.push(AccelerationStep {
            time_s: k as f64 * h,
            delta_acceleration: a - previous,
        });
        previous = a;
    }
    steps.push(AccelerationStep {
        time_s: accelerations.len() as f64 * h,
        delta_acceleration: -previous,
    });
    Command::from_steps(steps).unwrap_or_default()
}

/// The residual (rad) of `command` at `points` (≥ 2) evenly spaced relative positions across
/// the band, as (frequency at the start of the move Hz, residual rad): the curve a plot of
/// the residual over the band draws.
pub fn residual_over_band(
    band: &dyn BandMap,
    plant: LinearRocking,
    command: &Command,
    points: usize,
) -> (Vec<f64>, Vec<f64>) {
    let points = points.max(2);
    let (lo, hi) = band.band_hz(0.0);
    (0..points)
        .map(|j| {
            let u = j as f64 / (points - 1) as f64;
            (lo + u * (hi - lo), residual(band, u, plant, command))
        })
        .unzip()
}
