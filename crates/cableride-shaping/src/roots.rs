//! Bracketing root finding.
//!
//! [`illinois`]: the Illinois variant of regula falsi (Dowell & Jarratt 1971, *BIT* 11,
//! 168–174; also Ford 1995, *Improved algorithms of Illinois-type for the numerical solution
//! of nonlinear equations*, Univ. of Essex CSM-257). Each step is the secant through the two
//! bracket ends; when the same end is replaced twice in a row, the function value kept at the
//! other end is halved, which restores superlinear convergence (order ≈ 1.44) where plain
//! regula falsi would creep toward the root from one side. A step that is not strictly inside
//! the bracket (a degenerate secant) falls back to bisection, so the bracket always shrinks.
//!
//! Used by the shaper analysis (insensitivity band edges) and by the `cableride` rocking
//! simulation (turning points on the integrator's dense output).

use crate::math;

/// The final bracket of [`illinois`]: `g(good) ≤ 0 < g(bad)` (with the values as last
/// evaluated, the kept end's possibly halved).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// The end where g ≤ 0.
    pub good: f64,
    /// The end where g > 0.
    pub bad: f64,
}

impl Bracket {
    /// The bracket's midpoint.
    #[must_use]
    #[inline]
    pub fn midpoint(&self) -> f64 {
        0.5 * (self.good + self.bad)
    }
}

/// Which end of the bracket a step replaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    /// The end where g ≤ 0.
    Good,
    /// The end where g > 0.
    Bad,
}

/// The state of an Illinois iteration (module docs): the two bracket ends with their
/// function values and the end the previous step replaced. [`illinois`] drives it with a
/// bisection safeguard and a width tolerance; callers with their own stopping rule drive it
/// step by step with [`Illinois::secant`] and [`Illinois::update`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Illinois {
    good: f64,
    g_good: f64,
    bad: f64,
    g_bad: f64,
    last: Option<End>,
}

impl Illinois {
    /// A bracket with `g(good.0) = good.1 ≤ 0 < g(bad.0) = bad.1` (ends in either order).
    #[must_use]
    #[inline]
    pub fn new(good: (f64, f64), bad: (f64, f64)) -> Self {
        Self {
            good: good.0,
            g_good: good.1,
            bad: bad.0,
            g_bad: bad.1,
            last: None,
        }
    }

    /// The secant (regula falsi) point through the two ends with their current values.
    #[must_use]
    #[inline]
    pub fn secant(&self) -> f64 {
        (self.good * self.g_bad - self.bad * self.g_good) / (self.g_bad - self.g_good)
    }

    /// Replaces the end on `gx`'s side by `(x, gx)` (`gx ≤ 0`: the good end). When the same
    /// end is replaced twice in a row, the value kept at the other end is halved (the
    /// Illinois modification). Returns the end replaced.
    #[inline]
    pub fn update(&mut self, x: f64, gx: f64) -> End {
        let end = if gx <= 0.0 { End::Good } else { End::Bad };
        let again = self.last == Some(end);
        match end {
            End::Good => {
                self.good = x;
                self.g_good = gx;
                if again {
                    self.g_bad *= 0.5;
                }
            }
            End::Bad => {
                self.bad = x;
                self.g_bad = gx;
                if again {
                    self.g_good *= 0.5;
                }
            }
        }
        self.last = Some(end);
        end
    }

    /// |bad − good|, in the argument's unit.
    #[must_use]
    #[inline]
    pub fn width(&self) -> f64 {
        math::abs(self.bad - self.good)
    }

    /// The current ends.
    #[must_use]
    #[inline]
    pub fn bracket(&self) -> Bracket {
        Bracket {
            good: self.good,
            bad: self.bad,
        }
    }
}

/// Shrinks the bracket [`good`, `bad`] (in either order) of a sign change of `g` —
/// `g(good) = g_good ≤ 0 < g(bad) = g_bad`, both given — by the Illinois variant of regula
/// falsi ([`Illinois`]) until its width is below `tolerance` (same unit as the argument) or
/// after `max_iterations` evaluations of `g`. A secant point not strictly inside the bracket
/// is replaced by the midpoint. Cost: one evaluation of `g` per iteration.
///
/// ```
/// use cableride_shaping::roots::illinois;
/// // √2 as the root of x² − 2 on [1, 2].
/// let g = |x: f64| x * x - 2.0;
/// let b = illinois(g, (1.0, g(1.0)), (2.0, g(2.0)), 1e-14, 100);
/// assert!((b.good - 2f64.sqrt()).abs() < 1e-14);
/// ```
pub fn illinois(
    mut g: impl FnMut(f64) -> f64,
    good: (f64, f64),
    bad: (f64, f64),
    tolerance: f64,
    max_iterations: usize,
) -> Bracket {
    let mut state = Illinois::new(good, bad);
    for _ in 0..max_iterations {
        if state.width() < tolerance {
            break;
        }
        let mut x = state.secant();
        // Keep strictly inside the bracket (fall back to bisection on degenerate steps).
        if !(x.is_finite() && (x - state.good) * (x - state.bad) < 0.0) {
            x = 0.5 * (state.good + state.bad);
        }
        state.update(x, g(x));
    }
    state.bracket()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_square_root_of_two_from_either_order() {
        // Reference: √2 (closed form); the bracket width tolerance bounds the error.
        let g = |x: f64| x * x - 2.0;
        let b = illinois(g, (1.0, g(1.0)), (2.0, g(2.0)), 1e-13, 100);
        assert!((b.good - 2f64.sqrt()).abs() < 1e-13, "{b:?}");
        assert!(g(b.good) <= 0.0 && g(b.bad) > 0.0);
        // Decreasing function: the good end is to the right.
        let h = |x: f64| 2.0 - x * x;
        let b = illinois(h, (2.0, h(2.0)), (1.0, h(1.0)), 1e-13, 100);
        assert!((b.good - 2f64.sqrt()).abs() < 1e-13, "{b:?}");
    }

    #[test]
    fn converges_superlinearly_where_regula_falsi_creeps() {
        // x^10 − 0.5 on [0, 1] makes plain regula falsi retain the end x = 1 for hundreds of
        // steps; the Illinois halving must get to 1e-12 within 40 evaluations.
        // Reference: 0.5^(1/10) (closed form).
        let mut calls = 0;
        let b = illinois(
            |x: f64| {
                calls += 1;
                x.powi(10) - 0.5
            },
            (0.0, -0.5),
            (1.0, 0.5),
            1e-12,
            1000,
        );
        assert!((b.midpoint() - 0.5f64.powf(0.1)).abs() < 1e-12, "{b:?}");
        assert!(calls <= 40, "{calls} evaluations");
    }
}
