//! Input shapers as data: a sequence of impulses (time, amplitude).
//!
//! Residual vibration (Singer & Seering 1990; thesis eqs. 23–25 with the sign of eq. 30
//! corrected, physics.md §6): for impulses (A_i, t_i) acting on a mode (ω, ζ),
//! ω_d = ω √(1 − ζ²),
//!
//! V = e^{−ζω t_n} √(C² + S²) / Σ A_i,
//! C = Σ A_i e^{ζω t_i} cos(ω_d t_i),  S = Σ A_i e^{ζω t_i} sin(ω_d t_i),
//!
//! i.e. the amplitude of vibration left after the last impulse, relative to that of a single
//! unit impulse.

use crate::error::ShapingError;
use crate::math;
use crate::mode::Mode;
use alloc::vec::Vec;

/// One impulse of a shaper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impulse {
    /// Time of the impulse, s (≥ 0; the first impulse of a shaper is at 0).
    pub time_s: f64,
    /// Amplitude (dimensionless; the amplitudes of a shaper sum to 1).
    pub amplitude: f64,
}

/// An input shaper: impulses sorted by time, the first at t = 0, amplitudes summing to 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Shaper {
    impulses: Vec<Impulse>,
    /// If every impulse time is a small integer multiple of one step, V is evaluated by
    /// Horner's rule with one complex exponential instead of one per impulse.
    grid: Option<TimeGrid>,
}

/// Impulse times t_i = k_i · step_s with small integers k_i.
#[derive(Debug, Clone, PartialEq)]
struct TimeGrid {
    step_s: f64,
    multiples: Vec<u32>,
}

/// Largest multiple accepted in a [`TimeGrid`] (beyond it Horner's rule needs more complex
/// multiplications than the direct sum costs exponentials).
const GRID_MAX_MULTIPLE: u32 = 32;

/// The time grid of `impulses`, if one exists (times multiples of the first gap to 1e-13
/// relative).
fn time_grid(impulses: &[Impulse]) -> Option<TimeGrid> {
    let step = impulses.get(1)?.time_s;
    if step <= 0.0 {
        return None;
    }
    let mut multiples = Vec::with_capacity(impulses.len());
    for imp in impulses {
        let q = imp.time_s / step;
        let k = math::floor(q + 0.5);
        if math::abs(q - k) > 1e-13 * k.max(1.0) || k > f64::from(GRID_MAX_MULTIPLE) {
            return None;
        }
        multiples.push(k as u32);
    }
    // Times equal to round-off of k·step: use the exact grid step so both paths agree.
    Some(TimeGrid {
        step_s: step,
        multiples,
    })
}

/// Tolerance on Σ A_i = 1 accepted by [`Shaper::from_impulses`].
pub const AMPLITUDE_SUM_TOLERANCE: f64 = 1e-9;

impl Shaper {
    /// A validated custom shaper.
    ///
    /// Requirements: at least one impulse; all values finite; times non-decreasing, ≥ 0, the
    /// first at exactly 0; amplitudes summing to 1 within [`AMPLITUDE_SUM_TOLERANCE`].
    pub fn from_impulses(impulses: Vec<Impulse>) -> Result<Self, ShapingError> {
        let Some(first) = impulses.first() else {
            return Err(ShapingError::InvalidImpulses {
                reason: "at least one impulse is required",
            });
        };
        if impulses
            .iter()
            .any(|i| !i.time_s.is_finite() || !i.amplitude.is_finite())
        {
            return Err(ShapingError::InvalidImpulses {
                reason: "times and amplitudes must be finite",
            });
        }
        if first.time_s != 0.0 {
            return Err(ShapingError::InvalidImpulses {
                reason: "the first impulse must be at time 0 s",
            });
        }
        if impulses.windows(2).any(|w| w[1].time_s < w[0].time_s) {
            return Err(ShapingError::InvalidImpulses {
                reason: "impulse times must be sorted in increasing order",
            });
        }
        let sum: f64 = impulses.iter().map(|i| i.amplitude).sum();
        if math::abs(sum - 1.0) > AMPLITUDE_SUM_TOLERANCE {
            return Err(ShapingError::InvalidImpulses {
                reason: "impulse amplitudes must sum to 1",
            });
        }
        Ok(Self::from_trusted(impulses))
    }

    /// Zero-vibration (ZV) shaper (Smith 1957; Singer & Seering 1990, eq. 29–30 of the thesis
    /// with the sign of eq. 30 corrected): K = exp(−ζπ/√(1 − ζ²)),
    /// A = [1, K] / (1 + K), t = [0, T_d / 2].
    pub fn zv(mode: Mode) -> Self {
        let k = zv_k(mode);
        let half = 0.5 * mode.damped_period();
        Self::from_trusted(alloc::vec![
            Impulse {
                time_s: 0.0,
                amplitude: 1.0 / (1.0 + k),
            },
            Impulse {
                time_s: half,
                amplitude: k / (1.0 + k),
            },
        ])
    }

    /// A shaper from impulses the crate has built itself (sorted, first at 0, Σ A = 1).
    pub(crate) fn from_trusted(impulses: Vec<Impulse>) -> Self {
        debug_assert!(!impulses.is_empty());
        let grid = time_grid(&impulses);
        Self { impulses, grid }
    }

    /// The impulses, sorted by time.
    pub fn impulses(&self) -> &[Impulse] {
        &self.impulses
    }

    /// Time of the last impulse, s (the delay the shaper adds to a command).
    pub fn duration(&self) -> f64 {
        self.impulses.last().map_or(0.0, |i| i.time_s)
    }

    /// Residual vibration V(ω, ζ) of this shaper on `mode` (see the module docs), relative to a
    /// single unit impulse. Exact; 0 means no vibration left, 1 means as much as unshaped.
    pub fn residual_vibration(&self, mode: Mode) -> f64 {
        match &self.grid {
            Some(g) => residual_vibration_on_grid(&self.impulses, g, mode),
            None => residual_vibration(&self.impulses, mode),
        }
    }
}

/// K = exp(−ζπ/√(1 − ζ²)), the ZV amplitude ratio (thesis eq. 30 with its sign corrected).
pub fn zv_k(mode: Mode) -> f64 {
    let z = mode.damping();
    math::exp(-z * core::f64::consts::PI / math::sqrt(1.0 - z * z))
}

/// Residual vibration of an impulse list on `mode`, normalised by Σ A_i (see module docs).
pub fn residual_vibration(impulses: &[Impulse], mode: Mode) -> f64 {
    let Some(last) = impulses.last() else {
        return 0.0;
    };
    let zw = mode.damping() * mode.angular_frequency();
    let wd = mode.damped_angular_frequency();
    let tn = last.time_s;
    let (mut c, mut s, mut sum) = (0.0, 0.0, 0.0);
    for imp in impulses {
        // e^{ζω(t_i − t_n)} instead of e^{ζω t_i} e^{−ζω t_n}: no overflow for long shapers.
        let decay = imp.amplitude * math::exp(zw * (imp.time_s - tn));
        let (sn, cs) = math::sin_cos(wd * imp.time_s);
        c += decay * cs;
        s += decay * sn;
        sum += imp.amplitude;
    }
    math::sqrt(c * c + s * s) / math::abs(sum)
}

/// V for impulses on a time grid: with v = e^{−(ζω + iω_d)Δ} (|v| ≤ 1, no overflow),
/// Σ A_i e^{ζω(t_i − t_n)} e^{iω_d(t_i − t_n)} = Σ A_i v^{k_n − k_i}, evaluated by Horner's rule
/// (|·| is the same as the module-doc sum, which differs by the unimodular e^{−iω_d t_n}).
fn residual_vibration_on_grid(impulses: &[Impulse], grid: &TimeGrid, mode: Mode) -> f64 {
    let zw = mode.damping() * mode.angular_frequency();
    let wd = mode.damped_angular_frequency();
    let decay = math::exp(-zw * grid.step_s);
    let (sn, cs) = math::sin_cos(-wd * grid.step_s);
    let (vr, vi) = (decay * cs, decay * sn);
    let (mut re, mut im) = (0.0, 0.0);
    let mut sum = 0.0;
    let mut prev = 0u32;
    for (imp, &k) in impulses.iter().zip(&grid.multiples) {
        for _ in prev..k {
            let r = re * vr - im * vi;
            im = re * vi + im * vr;
            re = r;
        }
        re += imp.amplitude;
        sum += imp.amplitude;
        prev = k;
    }
    math::sqrt(re * re + im * im) / math::abs(sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zv_cancels_its_design_mode() {
        // V = 0 at the design mode is the ZV defining condition (Singer & Seering 1990).
        for z in [0.0, 0.05, 0.2, 0.5] {
            let mode = Mode::new(0.4747, z).unwrap();
            let zv = Shaper::zv(mode);
            let sum: f64 = zv.impulses().iter().map(|i| i.amplitude).sum();
            assert!((sum - 1.0).abs() < 1e-15);
            assert!(zv.residual_vibration(mode) < 1e-14, "zeta {z}");
        }
    }

    #[test]
    fn grid_path_equals_direct_sum() {
        // Horner on the time grid vs the per-impulse sum of the module docs.
        for z in [0.0, 0.1, 0.5] {
            let design = Mode::new(0.7, z).unwrap();
            let k = zv_k(design);
            let half = 0.5 * design.damped_period();
            let imps: Vec<Impulse> = (0..5)
                .map(|j| Impulse {
                    time_s: j as f64 * half,
                    amplitude: [1.0, 4.0 * k, 6.0 * k * k, 4.0 * k * k * k, k * k * k * k][j]
                        / (1.0 + k).powi(4),
                })
                .collect();
            let s = Shaper::from_impulses(imps.clone()).unwrap();
            assert!(s.grid.is_some());
            for r in [0.3, 0.9, 1.0, 1.37, 4.0] {
                let m = design.scaled(r).unwrap();
                let direct = residual_vibration(&imps, m);
                assert!(
                    (s.residual_vibration(m) - direct).abs() < 1e-13,
                    "ζ={z} r={r}"
                );
            }
        }
    }

    #[test]
    fn single_impulse_has_unit_residual() {
        let mode = Mode::new(1.0, 0.1).unwrap();
        let one = Shaper::from_impulses(alloc::vec![Impulse {
            time_s: 0.0,
            amplitude: 1.0
        }])
        .unwrap();
        assert!((one.residual_vibration(mode) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_impulse_lists() {
        let bad = [
            alloc::vec![],
            alloc::vec![Impulse {
                time_s: 0.1,
                amplitude: 1.0
            }],
            alloc::vec![
                Impulse {
                    time_s: 0.0,
                    amplitude: 0.5
                },
                Impulse {
                    time_s: -1.0,
                    amplitude: 0.5
                }
            ],
            alloc::vec![Impulse {
                time_s: 0.0,
                amplitude: 0.9
            }],
            alloc::vec![Impulse {
                time_s: 0.0,
                amplitude: f64::NAN
            }],
        ];
        for list in bad {
            assert!(Shaper::from_impulses(list).is_err());
        }
    }
}
