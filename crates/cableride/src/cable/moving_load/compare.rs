//! Comparing moving-load responses: the deflection under the load of any two models on one
//! grid, and the RMSE between them (thesis §2.3.1, eq. 20; physics.md §3).
//!
//! The thesis normalises the RMSE by the span ("%RMSE = RMSE / Span · 100 %", eq. 20). A
//! 131 m span makes every error look negligible that way, so [`Comparison`] reports the RMSE
//! three ways: in metres, as published (÷ span) and relative to the reference model's peak
//! deflection (the honest measure: 1 means the two models share nothing).

use crate::error::Error;

/// The deflection of the cable under a moving load, sampled along the ride.
///
/// | field | unit |
/// |---|---|
/// | `time` since the load started | s |
/// | `load_x`, horizontal load position | m |
/// | `deflection_down`, deflection under the load from the unloaded shape, positive down | m |
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LoadTrajectory {
    /// Sample times, s (increasing).
    pub time: Vec<f64>,
    /// Horizontal load position at each sample, m (increasing: the load moves right).
    pub load_x: Vec<f64>,
    /// Deflection under the load, m, positive downward.
    pub deflection_down: Vec<f64>,
}

impl LoadTrajectory {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// True if there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Largest downward deflection under the load, m (NaN if empty).
    pub fn max_deflection_down(&self) -> f64 {
        self.deflection_down
            .iter()
            .copied()
            .fold(f64::NAN, f64::max)
    }

    /// Largest |deflection| under the load, m (NaN if empty).
    pub fn max_abs_deflection(&self) -> f64 {
        self.deflection_down
            .iter()
            .map(|d| d.abs())
            .fold(f64::NAN, f64::max)
    }

    /// Deflection at load position `x` (m) by linear interpolation between samples; `None`
    /// outside the sampled range.
    pub fn deflection_at_x(&self, x: f64) -> Option<f64> {
        let xs = &self.load_x;
        let n = xs.len();
        if n == 0 || !(x >= xs[0] && x <= xs[n - 1]) {
            return None;
        }
        if n == 1 {
            return Some(self.deflection_down[0]);
        }
        // First index with xs[i] > x, clamped so [i − 1, i] is a valid interval.
        let i = xs.partition_point(|&xi| xi <= x).clamp(1, n - 1);
        let (x0, x1) = (xs[i - 1], xs[i]);
        let (y0, y1) = (self.deflection_down[i - 1], self.deflection_down[i]);
        if x1 == x0 {
            return Some(y1);
        }
        Some(y0 + (y1 - y0) * (x - x0) / (x1 - x0))
    }
}

/// RMSE between two deflection-under-the-load curves on a common grid of load positions.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The common grid of load positions, m (uniform over the overlap of both rides).
    pub load_x: Vec<f64>,
    /// Reference deflection on the grid, m (positive down).
    pub reference_deflection_down: Vec<f64>,
    /// Other model's deflection on the grid, m (positive down).
    pub other_deflection_down: Vec<f64>,
    /// Root-mean-square difference, m.
    pub rmse: f64,
    /// Span used by the as-published normalisation, m.
    pub span: f64,
    /// Largest |reference deflection| on the grid, m.
    pub reference_peak: f64,
}

impl Comparison {
    /// RMSE / span × 100 %, the thesis's eq. 20 ("as published"; makes any error look small).
    pub fn rmse_over_span_percent_as_published(&self) -> f64 {
        100.0 * self.rmse / self.span
    }

    /// RMSE / peak |reference deflection| (dimensionless; the honest measure).
    pub fn rmse_over_reference_peak(&self) -> f64 {
        self.rmse / self.reference_peak
    }
}

/// Compares `other` against `reference` on `points` uniformly spaced load positions over
/// the overlap of both rides (linear interpolation in each). `span` (m) is only used for the
/// as-published normalisation.
pub fn compare(
    reference: &LoadTrajectory,
    other: &LoadTrajectory,
    span: f64,
    points: usize,
) -> Result<Comparison, Error> {
    if points < 2 {
        return Err(Error::CompareTooFewPoints(points));
    }
    let range = |t: &LoadTrajectory| match (t.load_x.first(), t.load_x.last()) {
        (Some(&a), Some(&b)) => (a, b),
        _ => (f64::NAN, f64::NAN),
    };
    let (r0, r1) = range(reference);
    let (o0, o1) = range(other);
    let (start, end) = (r0.max(o0), r1.min(o1));
    // NaN ranges (empty trajectories) fail this test too.
    if end.partial_cmp(&start) != Some(std::cmp::Ordering::Greater) {
        return Err(Error::CompareNoOverlap {
            reference_start: r0,
            reference_end: r1,
            other_start: o0,
            other_end: o1,
        });
    }
    let mut load_x = Vec::with_capacity(points);
    let mut reference_deflection_down = Vec::with_capacity(points);
    let mut other_deflection_down = Vec::with_capacity(points);
    let mut sum_sq = 0.0;
    let mut reference_peak: f64 = 0.0;
    for i in 0..points {
        let x = if i + 1 == points {
            end
        } else {
            start + (end - start) * i as f64 / (points - 1) as f64
        };
        // Both lookups succeed: x lies inside both sampled ranges by construction.
        let r = reference.deflection_at_x(x).unwrap_or(f64::NAN);
        let o = other.deflection_at_x(x).unwrap_or(f64::NAN);
        sum_sq += (r - o) * (r - o);
        reference_peak = reference_peak.max(r.abs());
        load_x.push(x);
        reference_deflection_down.push(r);
        other_deflection_down.push(o);
    }
    Ok(Comparison {
        load_x,
        reference_deflection_down,
        other_deflection_down,
        rmse: (sum_sq / points as f64).sqrt(),
        span,
        reference_peak,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(x0: f64, x1: f64, n: usize, f: impl Fn(f64) -> f64) -> LoadTrajectory {
        let load_x: Vec<f64> = (0..n)
            .map(|i| x0 + (x1 - x0) * i as f64 / (n - 1) as f64)
            .collect();
        LoadTrajectory {
            time: load_x.clone(),
            deflection_down: load_x.iter().map(|&x| f(x)).collect(),
            load_x,
        }
    }

    #[test]
    fn rmse_of_a_constant_offset_is_the_offset() {
        // Independent: RMSE of a − (a + 0.01) is 0.01 on any grid.
        let a = line(0.0, 10.0, 11, |x| 3.0 * x);
        let b = line(2.0, 12.0, 101, |x| 3.0 * x + 0.01);
        let c = compare(&a, &b, 10.0, 50).unwrap();
        assert!(c.load_x[0] == 2.0 && *c.load_x.last().unwrap() == 10.0);
        assert!((c.rmse - 0.01).abs() < 1e-12);
        assert!((c.rmse_over_span_percent_as_published() - 0.1).abs() < 1e-10);
        assert!((c.reference_peak - 30.0).abs() < 1e-12);
    }

    #[test]
    fn rmse_of_a_sine_against_zero_is_one_over_root_two() {
        // ∫ sin² over whole periods / length = 1/2, so RMSE = A/√2 (grid error ~1/n).
        let a = line(0.0, 1.0, 2001, |x| (2.0 * std::f64::consts::PI * x).sin());
        let b = line(0.0, 1.0, 2, |_| 0.0);
        let c = compare(&a, &b, 1.0, 2001).unwrap();
        assert!((c.rmse - 0.5f64.sqrt()).abs() < 1e-3);
        assert!((c.rmse_over_reference_peak() - 0.5f64.sqrt()).abs() < 1e-3);
    }

    #[test]
    fn disjoint_rides_are_an_error() {
        let a = line(0.0, 1.0, 3, |x| x);
        let b = line(2.0, 3.0, 3, |x| x);
        assert!(matches!(
            compare(&a, &b, 1.0, 10),
            Err(Error::CompareNoOverlap { .. })
        ));
        assert!(compare(&a, &a, 1.0, 1).is_err());
    }
}
