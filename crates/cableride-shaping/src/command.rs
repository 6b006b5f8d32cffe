//! Acceleration commands stored exactly as step lists.
//!
//! A command is a piecewise-constant acceleration a(t) = Σ_{t_k ≤ t} Δa_k, zero before the
//! first step. Velocity and position follow exactly:
//! v(t) = Σ Δa_k (t − t_k)⁺, p(t) = Σ Δa_k ((t − t_k)⁺)² / 2 (starting from rest at 0).
//! Shaping (convolution with a shaper's impulses) keeps a command piecewise constant, so it is
//! exact too: no sampling error, and the final position is preserved because Σ A_i = 1.

use crate::error::{ShapingError, require_positive};
use crate::math;
use crate::shaper::Shaper;
use alloc::vec::Vec;

/// One jump of the commanded acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccelerationStep {
    /// Time of the jump, s.
    pub time_s: f64,
    /// Jump in acceleration Δa, m/s² (or the command's own unit per s²).
    pub delta_acceleration: f64,
}

/// A piecewise-constant acceleration command, as a time-sorted list of steps.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Command {
    steps: Vec<AccelerationStep>,
}

/// Steps closer in time than this (s) are merged when a command is built or shaped.
pub const MERGE_TIME_TOLERANCE_S: f64 = 1e-12;

/// Shortest acceleration phase of a [`Command::bang_coast_bang`] move, s: a million times
/// [`MERGE_TIME_TOLERANCE_S`], so the phase's two steps never merge (a 1e12 m/s² limit gave a
/// 0.3 ps phase whose steps merged into nothing: a "move" that never moved, issue 13).
pub const MIN_PHASE_S: f64 = 1e-6;
/// Longest [`Command::bang_coast_bang`] move, s (about 31.7 years): beyond it the step times
/// lose the resolution of [`MIN_PHASE_S`] in f64 and no simulation could cover them anyway.
pub const MAX_MOVE_DURATION_S: f64 = 1e9;

/// Longest [`Command::bang_coast_bang`] move as a multiple of its acceleration phase. The
/// position Σ Δa (t − t_k)²/2 sums terms of size a T² that cancel to the distance d; their
/// ratio a T²/2d is about this multiple, and at 1e7 the round-off stays below 1e-8 of d (a
/// 3 m move at 3.3e-9 m/s came out 2.75 m long, issue 13).
pub const MAX_DURATION_TO_RAMP: f64 = 1e7;

/// Largest distance (m), speed (m/s) or acceleration (m/s²) of a [`Command::bang_coast_bang`]
/// move: the position sums terms of size a T² and the triangular test squares the speed, which
/// overflow to inf near f64's 1.8e308 (1e308 for all three returned an infinite position);
/// below 1e100 every intermediate stays finite within the duration limits above.
pub const MAX_MOVE_INPUT: f64 = 1e100;

impl Command {
    /// A command from arbitrary steps: sorts them by time, merges coincident ones and drops
    /// zero jumps. Errors if any value is not finite or a time is negative.
    pub fn from_steps(mut steps: Vec<AccelerationStep>) -> Result<Self, ShapingError> {
        for s in &steps {
            if !(s.time_s.is_finite() && s.time_s >= 0.0) {
                return Err(ShapingError::OutOfRange {
                    name: "time_s",
                    value: s.time_s,
                    unit: "s",
                    allowed: "[0, ∞)",
                });
            }
            if !s.delta_acceleration.is_finite() {
                return Err(ShapingError::OutOfRange {
                    name: "delta_acceleration",
                    value: s.delta_acceleration,
                    unit: "m/s²",
                    allowed: "(−∞, ∞)",
                });
            }
        }
        steps.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        Ok(Self {
            steps: merge_steps(steps),
        })
    }

    /// Bang-coast-bang (trapezoidal-velocity) move of `distance` from rest to rest, starting
    /// at t = 0 (physics.md §7): +a_max for t_a = v_max / a_max, coast at v_max, −a_max for
    /// t_a. If d < v_max² / a_max the velocity peak √(d a_max) < v_max is reached instead
    /// (triangular profile). All three inputs must be finite and > 0 (m, m/s, m/s²).
    pub fn bang_coast_bang(
        distance: f64,
        max_velocity: f64,
        max_acceleration: f64,
    ) -> Result<Self, ShapingError> {
        let inputs = [
            ("distance", distance, "m"),
            ("max_velocity", max_velocity, "m/s"),
            ("max_acceleration", max_acceleration, "m/s²"),
        ];
        for (name, value, unit) in inputs {
            require_positive(name, value, unit)?;
        }
        let a = max_acceleration;
        let triangular = distance < max_velocity * max_velocity / a;
        let (ramp, total) = if triangular {
            let ta = math::sqrt(distance / a);
            (ta, 2.0 * ta)
        } else {
            let ta = max_velocity / a;
            (ta, ta + distance / max_velocity)
        };
        let timing = |name, value, unit, phase, duration_s| ShapingError::MoveTiming {
            name,
            value,
            unit,
            phase,
            duration_s,
            min_s: MIN_PHASE_S,
            max_s: MAX_MOVE_DURATION_S,
        };
        if total.is_nan() || total > MAX_MOVE_DURATION_S {
            // The longer of the two contributions names the input to change.
            return Err(if triangular || ramp >= distance / max_velocity {
                timing("max_acceleration", a, "m/s²", "a move", total)
            } else {
                timing("max_velocity", max_velocity, "m/s", "a move", total)
            });
        }
        if ramp.is_nan() || ramp < MIN_PHASE_S {
            return Err(timing(
                "max_acceleration",
                a,
                "m/s²",
                "an acceleration phase",
                ramp,
            ));
        }
        if total.is_nan() || total > MAX_DURATION_TO_RAMP * ramp {
            return Err(ShapingError::MoveRatio {
                name: "max_velocity",
                value: max_velocity,
                unit: "m/s",
                duration_s: total,
                ramp_s: ramp,
                max_ratio: MAX_DURATION_TO_RAMP,
            });
        }
        // After the timing checks, so a phase too short is named by the limit that makes it so.
        if let Some(&(name, value, unit)) = inputs.iter().find(|i| i.1 > MAX_MOVE_INPUT) {
            return Err(ShapingError::OutOfRange {
                name,
                value,
                unit,
                allowed: "(0, 1e100]",
            });
        }
        let steps = if triangular {
            let ta = math::sqrt(distance / a);
            alloc::vec![
                AccelerationStep {
                    time_s: 0.0,
                    delta_acceleration: a
                },
                AccelerationStep {
                    time_s: ta,
                    delta_acceleration: -2.0 * a
                },
                AccelerationStep {
                    time_s: 2.0 * ta,
                    delta_acceleration: a
                },
            ]
        } else {
            let ta = max_velocity / a;
            let coast = distance / max_velocity - ta;
            alloc::vec![
                AccelerationStep {
                    time_s: 0.0,
                    delta_acceleration: a
                },
                AccelerationStep {
                    time_s: ta,
                    delta_acceleration: -a
                },
                AccelerationStep {
                    time_s: ta + coast,
                    delta_acceleration: -a
                },
                AccelerationStep {
                    time_s: 2.0 * ta + coast,
                    delta_acceleration: a
                },
            ]
        };
        Ok(Self {
            steps: merge_steps(steps),
        })
    }

    /// The steps, sorted by time.
    pub fn steps(&self) -> &[AccelerationStep] {
        &self.steps
    }

    /// Time of the last step, s (after it the acceleration is constant: zero for a
    /// rest-to-rest move).
    pub fn end_time(&self) -> f64 {
        self.steps.last().map_or(0.0, |s| s.time_s)
    }

    /// Same command delayed by `delay` seconds (must be finite and ≥ 0).
    pub fn delayed(&self, delay: f64) -> Result<Self, ShapingError> {
        if !(delay.is_finite() && delay >= 0.0) {
            return Err(ShapingError::OutOfRange {
                name: "delay",
                value: delay,
                unit: "s",
                allowed: "[0, ∞)",
            });
        }
        Ok(Self {
            steps: self
                .steps
                .iter()
                .map(|s| AccelerationStep {
                    time_s: s.time_s + delay,
                    ..*s
                })
                .collect(),
        })
    }

    /// Commanded acceleration at time `t` (s). At a step time the new value applies.
    pub fn acceleration(&self, t: f64) -> f64 {
        self.steps
            .iter()
            .take_while(|s| s.time_s <= t)
            .map(|s| s.delta_acceleration)
            .sum()
    }

    /// Commanded velocity at time `t` (s), from rest at t = 0.
    pub fn velocity(&self, t: f64) -> f64 {
        self.steps
            .iter()
            .take_while(|s| s.time_s <= t)
            .map(|s| s.delta_acceleration * (t - s.time_s))
            .sum()
    }

    /// Commanded position at time `t` (s), from 0 at rest at t = 0.
    pub fn position(&self, t: f64) -> f64 {
        self.steps
            .iter()
            .take_while(|s| s.time_s <= t)
            .map(|s| {
                let dt = t - s.time_s;
                0.5 * s.delta_acceleration * dt * dt
            })
            .sum()
    }

    /// The constant-acceleration pieces between consecutive steps, as
    /// `(start_s, end_s, acceleration)`; the last piece ends at [`Command::end_time`]. An
    /// integrator restarts at each piece boundary so it never steps across a jump.
    pub fn segments(&self) -> Vec<(f64, f64, f64)> {
        let mut out = Vec::with_capacity(self.steps.len());
        let mut acc = 0.0;
        for w in self.steps.windows(2) {
            acc += w[0].delta_acceleration;
            out.push((w[0].time_s, w[1].time_s, acc));
        }
        out
    }

    /// This command convolved with `shaper`'s impulses: exact, still a step list.
    #[must_use]
    pub fn shaped(&self, shaper: &Shaper) -> Self {
        let mut steps = Vec::with_capacity(self.steps.len() * shaper.impulses().len());
        for imp in shaper.impulses() {
            for s in &self.steps {
                steps.push(AccelerationStep {
                    time_s: s.time_s + imp.time_s,
                    delta_acceleration: s.delta_acceleration * imp.amplitude,
                });
            }
        }
        steps.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        Self {
            steps: merge_steps(steps),
        }
    }

    /// This command with each step convolved with its own shaper, `shaper_for(step)` (a shaper
    /// scheduled on where the robot is at the step, e.g. its frequency at the start of a move
    /// for the acceleration and at its end for the deceleration). Each step is then delayed
    /// by D − d_i, d_i = Σ A_j τ_j the mean delay of its shaper and D the largest, so every step
    /// keeps the same mean delay and a rest-to-rest command still ends at rest; and the
    /// accelerations are scaled by the ratio of the unshaped and shaped final displacements
    /// (the shapers' spreads, their second moments, differ and move the end point by a little;
    /// a shaper is linear in the amplitude, so the scale changes no cancellation). With one
    /// shaper for every step this is [`Command::shaped`] (to round-off).
    ///
    /// # Errors
    /// [`ShapingError`] if a step list cannot be built (non-finite times).
    pub fn shaped_scheduled(
        &self,
        mut shaper_for: impl FnMut(&AccelerationStep) -> Shaper,
    ) -> Result<Self, ShapingError> {
        let shapers: Vec<Shaper> = self.steps.iter().map(&mut shaper_for).collect();
        let mean_delay = |sh: &Shaper| -> f64 {
            sh.impulses()
                .iter()
                .map(|i| i.amplitude * i.time_s)
                .sum::<f64>()
        };
        let largest = shapers.iter().map(mean_delay).fold(0.0, f64::max);
        let mut steps = Vec::with_capacity(self.steps.len() * 4);
        for (s, sh) in self.steps.iter().zip(&shapers) {
            let shift = largest - mean_delay(sh);
            for imp in sh.impulses() {
                steps.push(AccelerationStep {
                    time_s: s.time_s + shift + imp.time_s,
                    delta_acceleration: s.delta_acceleration * imp.amplitude,
                });
            }
        }
        steps.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        let shaped = Self::from_steps(merge_steps(steps))?;
        let (target, got) = (
            self.position(self.end_time()),
            shaped.position(shaped.end_time()),
        );
        if got == 0.0 || target == got {
            return Ok(shaped);
        }
        let k = target / got;
        Ok(Self {
            steps: shaped
                .steps
                .iter()
                .map(|s| AccelerationStep {
                    delta_acceleration: k * s.delta_acceleration,
                    ..*s
                })
                .collect(),
        })
    }
}

/// Merges time-sorted steps closer than [`MERGE_TIME_TOLERANCE_S`] and drops zero jumps.
fn merge_steps(sorted: Vec<AccelerationStep>) -> Vec<AccelerationStep> {
    let mut out: Vec<AccelerationStep> = Vec::with_capacity(sorted.len());
    for s in sorted {
        match out.last_mut() {
            Some(last) if s.time_s - last.time_s <= MERGE_TIME_TOLERANCE_S => {
                last.delta_acceleration += s.delta_acceleration;
            }
            _ => out.push(s),
        }
    }
    // A merged jump that cancels to round-off is no jump at all.
    let scale = out
        .iter()
        .map(|s| math::abs(s.delta_acceleration))
        .fold(0.0, f64::max);
    out.retain(|s| math::abs(s.delta_acceleration) > 1e-14 * scale);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Mode;

    #[test]
    fn trapezoid_reaches_distance_and_rests() {
        // Thesis Table 7 move: 3 m at 0.3 m/s, 1 m/s²: t_a = 0.3 s, coast 9.7 s, end 10.3 s.
        let c = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
        assert_eq!(c.steps().len(), 4);
        assert!((c.end_time() - 10.3).abs() < 1e-12);
        assert!((c.position(c.end_time()) - 3.0).abs() < 1e-12);
        assert!(c.velocity(c.end_time()).abs() < 1e-12);
        assert!((c.velocity(5.0) - 0.3).abs() < 1e-12);
    }

    #[test]
    fn triangle_when_vmax_not_reached() {
        // d < v²/a: peak velocity √(d a) (physics.md §7).
        let c = Command::bang_coast_bang(0.04, 0.3, 1.0).unwrap();
        assert_eq!(c.steps().len(), 3);
        let ta = 0.2;
        assert!((c.velocity(ta) - (0.04f64).sqrt()).abs() < 1e-12);
        assert!((c.position(c.end_time()) - 0.04).abs() < 1e-12);
    }

    #[test]
    fn shaping_preserves_final_position() {
        let c = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
        let zv = Shaper::zv(Mode::new(0.4747, 0.0).unwrap());
        let s = c.shaped(&zv);
        assert_eq!(s.steps().len(), 8);
        let end = s.end_time();
        assert!((end - (c.end_time() + zv.duration())).abs() < 1e-12);
        assert!((s.position(end) - 3.0).abs() < 1e-12);
        assert!(s.velocity(end).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_moves() {
        assert!(Command::bang_coast_bang(0.0, 0.3, 1.0).is_err());
        assert!(Command::bang_coast_bang(1.0, f64::NAN, 1.0).is_err());
        assert!(Command::bang_coast_bang(1.0, 0.3, -1.0).is_err());
        // Regression (issue 13, item 6): limits whose phases merge or overflow are refused by
        // name instead of giving an empty (0 s) or endless move.
        for (v, a, name) in [
            (0.3, 1e12, "max_acceleration"),
            (0.3, 1e-18, "max_acceleration"),
            (1e-9, 1.0, "max_velocity"),
            (3.0 / 9e8, 3.0 / 9e8 / MIN_PHASE_S, "max_velocity"),
        ] {
            match Command::bang_coast_bang(3.0, v, a) {
                Err(
                    ShapingError::MoveTiming { name: n, .. }
                    | ShapingError::MoveRatio { name: n, .. },
                ) => assert_eq!(n, name, "{v} {a}"),
                other => panic!("{v} {a}: {other:?}"),
            }
        }
        // Regression (found by tests/extreme_values.rs): 1e308 for all three gave a move whose
        // position overflowed to inf; each input is capped at MAX_MOVE_INPUT by name.
        match Command::bang_coast_bang(1e308, 1e308, 1e308) {
            Err(ShapingError::OutOfRange { name, .. }) => assert_eq!(name, "distance"),
            other => panic!("{other:?}"),
        }
        // At the edges of the allowed ranges the move still reaches its distance.
        for (d, v, a) in [
            (MAX_MOVE_INPUT, MAX_MOVE_INPUT, MAX_MOVE_INPUT),
            (3.0, 0.3, 0.3 / 1e-5),
            (3.0, 3.0 / 9e8, 3.0 / 9e8 / 1e2),
            (3.0, 0.3 / 1e3, 0.3 / 1e3 / (3.0 / (0.3 / 1e3) / 0.99e7)),
        ] {
            let c = Command::bang_coast_bang(d, v, a).unwrap();
            let reached = c.position(c.end_time());
            assert!((reached - d).abs() <= 1e-6 * d, "{d} {v} {a}: {reached}");
        }
    }
}

#[cfg(test)]
mod scheduled_tests {
    use super::*;
    use crate::Mode;

    #[test]
    fn one_shaper_for_every_step_is_plain_shaping() {
        let cmd = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
        let zv = Shaper::zv(Mode::new(0.4747, 0.0).unwrap());
        let plain = cmd.shaped(&zv);
        let scheduled = cmd.shaped_scheduled(|_| zv.clone()).unwrap();
        assert_eq!(plain.steps().len(), scheduled.steps().len());
        for (a, b) in plain.steps().iter().zip(scheduled.steps()) {
            assert!((a.time_s - b.time_s).abs() <= 1e-12, "{a:?} vs {b:?}");
            let tol = 1e-12 * a.delta_acceleration.abs().max(1.0);
            assert!((a.delta_acceleration - b.delta_acceleration).abs() <= tol);
        }
    }

    #[test]
    fn a_scheduled_shaper_keeps_the_move_and_cancels_each_steps_own_mode() {
        // Acceleration shaped at 0.47 Hz, deceleration at 0.50 Hz: the move still covers its
        // distance and ends at rest, and each pair of steps leaves no vibration at its own
        // frequency (each step's impulses are its ZV's, so V = 0 at that frequency by the ZV's
        // closed form), while the plain ZV at 0.47 Hz leaves some at 0.50 Hz.
        let cmd = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
        let (fa, fd) = (0.47, 0.50);
        let t_half = 0.5 * cmd.end_time();
        let scheduled = cmd
            .shaped_scheduled(|s| {
                let f = if s.time_s < t_half { fa } else { fd };
                Shaper::zv(Mode::new(f, 0.0).unwrap())
            })
            .unwrap();
        let end = scheduled.end_time();
        assert!((scheduled.position(end) - 3.0).abs() <= 1e-12);
        assert!(scheduled.velocity(end).abs() <= 1e-12);
        assert!(scheduled.acceleration(end).abs() <= 1e-12);
        // What the deceleration's steps (those after the coast) leave on an undamped mode of
        // frequency f, |Σ Δa_i e^{iωt_i}| relative to the unshaped deceleration's.
        let excitation = |c: &Command, f: f64| {
            let w = 2.0 * core::f64::consts::PI * f;
            let (mut re, mut im) = (0.0, 0.0);
            for s in c.steps().iter().filter(|s| s.time_s > t_half) {
                re += s.delta_acceleration * (w * s.time_s).cos();
                im += s.delta_acceleration * (w * s.time_s).sin();
            }
            re.hypot(im)
        };
        let v = excitation(&scheduled, fd) / excitation(&cmd, fd);
        assert!(
            v < 1e-12,
            "residual of the deceleration at its own frequency: {v}"
        );
        let plain = cmd.shaped(&Shaper::zv(Mode::new(fa, 0.0).unwrap()));
        let v_plain = excitation(&plain, fd) / excitation(&cmd, fd);
        // ZV closed form: |cos(π f / 2 f_a)| = 0.050 at 0.50 Hz for a 0.47 Hz design.
        let closed = (core::f64::consts::FRAC_PI_2 * fd / fa).cos().abs();
        assert!(
            (v_plain - closed).abs() < 1e-9,
            "plain ZV at {fd} Hz: {v_plain} vs {closed}"
        );
    }
}
