//! Choosing the free-decay window: given times, after the end of the motion (from a velocity
//! or position column), or after the last growth of the signal's envelope.

use crate::error::Error;

/// How to choose the window.
#[derive(Debug, Clone, PartialEq)]
pub enum WindowChoice {
    /// Between `from_s` and `to_s` (each defaulting to the record's start and end), s.
    Between {
        /// Window start, s.
        from_s: Option<f64>,
        /// Window end, s.
        to_s: Option<f64>,
    },
    /// After the last moving sample of a motion column sampled at the record's times: a velocity
    /// (it ends at rest near 0) or a position (it ends away from 0, and is differentiated).
    AfterMotion {
        /// The motion column's values.
        motion: Vec<f64>,
        /// Window end, s (default: the record's end).
        to_s: Option<f64>,
    },
    /// After the last block (1/40 of the record, or 1.5 periods if longer) whose envelope grew by
    /// more than 10 % over the block before: a free decay's envelope only shrinks.
    AfterLastChange {
        /// Window end, s (default: the record's end).
        to_s: Option<f64>,
    },
}

/// How a window was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowReason {
    /// Given times (or the whole record).
    Given,
    /// End of the motion column's movement.
    AfterMotion,
    /// Last growth of the signal's envelope.
    AfterLastChange,
}

/// A chosen window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelectedWindow {
    /// [t₀, t₁], s.
    pub window_s: [f64; 2],
    /// How it was chosen.
    pub reason: WindowReason,
}

/// Chooses the fit window of (`time_s`, `values`) (validated as by
/// [`super::validate_record`]).
///
/// # Errors
/// [`Error::RecordLengthMismatch`] for a motion column of another length,
/// [`Error::RecordNotFinite`] for a non-finite motion value, [`Error::WindowOutsideRecord`] for
/// given times outside the record or in the wrong order, [`Error::MotionNeverStops`] when the
/// motion lasts to the record's end.
pub fn select_window(
    time_s: &[f64],
    values: &[f64],
    choice: &WindowChoice,
) -> Result<SelectedWindow, Error> {
    super::validate_record(time_s, values)?;
    let (first, last) = (time_s[0], time_s[time_s.len() - 1]);
    let outside = |from_s: f64, to_s: f64| Error::WindowOutsideRecord {
        from_s,
        to_s,
        record_start_s: first,
        record_end_s: last,
    };
    let end_at = |to: Option<f64>| to.unwrap_or(last);
    let (from, to, reason) = match choice {
        WindowChoice::Between { from_s, to_s } => {
            (from_s.unwrap_or(first), end_at(*to_s), WindowReason::Given)
        }
        WindowChoice::AfterMotion { motion, to_s } => {
            if motion.len() != time_s.len() {
                return Err(Error::RecordLengthMismatch {
                    times: time_s.len(),
                    values: motion.len(),
                });
            }
            if let Some(i) = motion.iter().position(|v| !v.is_finite()) {
                return Err(Error::RecordNotFinite {
                    column: super::RecordColumn::Motion,
                    sample: i,
                    value: motion[i],
                });
            }
            let stop = motion_end(motion);
            if stop + 1 >= time_s.len() {
                return Err(Error::MotionNeverStops { end_s: last });
            }
            (time_s[stop + 1], end_at(*to_s), WindowReason::AfterMotion)
        }
        WindowChoice::AfterLastChange { to_s } => (
            last_change(time_s, values),
            end_at(*to_s),
            WindowReason::AfterLastChange,
        ),
    };
    if !(from.is_finite() && to.is_finite())
        || from >= to
        || from >= last
        || to <= first
        || from < first - 1e-9 * first.abs().max(1.0)
        || to > last + 1e-9 * last.abs().max(1.0)
    {
        return Err(outside(from, to));
    }
    Ok(SelectedWindow {
        window_s: [from, to],
        reason,
    })
}

/// Index of the last moving sample of a velocity or position column.
fn motion_end(motion: &[f64]) -> usize {
    let scale = motion.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if scale == 0.0 {
        return 0;
    }
    let last = motion[motion.len() - 1];
    if last.abs() <= 1e-3 * scale {
        // A velocity: moving while |v| > 0.1 % of its peak.
        motion
            .iter()
            .rposition(|v| v.abs() > 1e-3 * scale)
            .unwrap_or(0)
    } else {
        // A position: moving while it still changes by more than 10⁻⁶ of its range.
        let min = motion.iter().copied().fold(f64::INFINITY, f64::min);
        let range = (scale - min.abs()).abs().max(scale * 1e-3);
        motion
            .windows(2)
            .rposition(|w| (w[1] - w[0]).abs() > 1e-6 * range)
            .map_or(0, |i| i + 1)
    }
}

/// Start of the free decay by the last growth of the block envelope (see
/// [`WindowChoice::AfterLastChange`]).
fn last_change(time_s: &[f64], values: &[f64]) -> f64 {
    const BLOCKS: usize = 40;
    let n = values.len();
    let tail = &values[n - n / 5..];
    let level = tail.iter().sum::<f64>() / tail.len() as f64;
    let noise = super::pencil::noise_from_second_differences(values);
    // A block must hold at least about a period, or its peak depends on the phase: the period
    // from the crossings of the level (with a ±3σ hysteresis so noise does not cross).
    let band = 3.0 * noise;
    let (mut crossings, mut side) = (0usize, 0i8);
    for v in values {
        let d = v - level;
        let now = if d > band {
            1
        } else if d < -band {
            -1
        } else {
            side
        };
        if side != 0 && now != side {
            crossings += 1;
        }
        side = now;
    }
    let period = if crossings >= 2 { 2 * n / crossings } else { 0 };
    let block = (n / BLOCKS).max(period + period / 2).max(2);
    let peaks: Vec<f64> = values
        .chunks(block)
        .map(|c| c.iter().fold(0.0_f64, |m, v| m.max((v - level).abs())))
        .collect();
    let mut start_block = 0;
    for j in 1..peaks.len() {
        // Growth that stands above the noise: the signal was driven in that block.
        if peaks[j] > 1.1 * peaks[j - 1] && peaks[j] > 5.0 * noise {
            start_block = j + 1;
        }
    }
    let i = (start_block * block).min(n - 2);
    time_s[i]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A ride then a decay: the velocity column ends at sample 499, the window starts at 500.
    #[test]
    fn window_after_velocity_stops() {
        let t: Vec<f64> = (0..1000).map(|i| f64::from(i) * 0.01).collect();
        let v: Vec<f64> = t
            .iter()
            .map(|&t| if t < 5.0 { (t * 0.6).sin() } else { 0.0 })
            .collect();
        let y: Vec<f64> = t.iter().map(|&t| (3.0 * t).sin()).collect();
        let w = select_window(
            &t,
            &y,
            &WindowChoice::AfterMotion {
                motion: v,
                to_s: None,
            },
        )
        .unwrap();
        assert_eq!(w.window_s, [t[500], t[999]]);
        assert_eq!(w.reason, WindowReason::AfterMotion);
    }

    /// A position column that stops changing at 4 s.
    #[test]
    fn window_after_position_stops() {
        let t: Vec<f64> = (0..1000).map(|i| f64::from(i) * 0.01).collect();
        let x: Vec<f64> = t.iter().map(|&t| 1.0 + t.min(4.0)).collect();
        let y: Vec<f64> = t.iter().map(|&t| (3.0 * t).sin()).collect();
        let w = select_window(
            &t,
            &y,
            &WindowChoice::AfterMotion {
                motion: x,
                to_s: None,
            },
        )
        .unwrap();
        assert!((w.window_s[0] - 4.01).abs() < 0.011, "{:?}", w.window_s);
    }

    /// Growing (driven) for 6 s, then decaying: the window starts after 6 s, within a block.
    #[test]
    fn window_after_last_growth() {
        let t: Vec<f64> = (0..2000).map(|i| f64::from(i) * 0.01).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| {
                let env = if t < 6.0 {
                    t / 6.0
                } else {
                    (-(t - 6.0) * 0.2).exp()
                };
                env * (2.0 * core::f64::consts::PI * 0.8 * t).sin()
            })
            .collect();
        let w = select_window(&t, &y, &WindowChoice::AfterLastChange { to_s: None }).unwrap();
        // Never before the drive stops; at most 1.6 blocks (1.5 periods of 1.25 s each) late.
        assert!(
            w.window_s[0] >= 6.0 && w.window_s[0] <= 6.0 + 1.6 * 1.875,
            "{:?}",
            w.window_s
        );
    }

    /// Given times outside the record are refused with the record's range.
    #[test]
    fn given_window_outside_is_refused() {
        let t: Vec<f64> = (0..100).map(f64::from).collect();
        let y = vec![0.0; 100];
        let e = select_window(
            &t,
            &y,
            &WindowChoice::Between {
                from_s: Some(120.0),
                to_s: None,
            },
        )
        .unwrap_err();
        assert!(matches!(e, Error::WindowOutsideRecord { from_s, .. } if from_s == 120.0));
    }
}
