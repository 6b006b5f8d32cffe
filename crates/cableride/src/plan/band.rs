//! The uncertain rocking band, possibly depending on where the robot is: [`BandMap`] (a
//! trait, so a coupled robot–cable frequency map can plug in), [`ConstantBand`] and
//! [`BandTable`] (a user-given table, linearly interpolated).

use crate::error::{Error, ParameterError, require_finite};

/// Lowest and highest band frequency accepted, Hz (the shaping crate's mode range).
pub const MIN_BAND_HZ: f64 = 1e-6;
/// Highest band frequency accepted, Hz.
pub const MAX_BAND_HZ: f64 = 1e6;

/// The rocking band [f_lo, f_hi] (Hz) as a function of the distance travelled since the start
/// of the move (m, 0 … distance). Implemented by [`ConstantBand`], [`BandTable`] and any
/// `Fn(f64) -> (f64, f64)` closure; a coupled robot–cable map implements it the same way.
pub trait BandMap: Sync {
    /// (f_lo, f_hi) in Hz at `position_m`, m travelled from the start. Must satisfy
    /// 0 < f_lo ≤ f_hi < ∞ for every position in [0, distance] (the planner checks the
    /// positions it uses and names the first violation).
    fn band_hz(&self, position_m: f64) -> (f64, f64);

    /// True if the band does not depend on position: the linear model is then time-invariant
    /// and the planner uses its exact closed forms in one pass.
    fn is_constant(&self) -> bool {
        false
    }
}

impl<F> BandMap for F
where
    F: Fn(f64) -> (f64, f64) + Sync,
{
    fn band_hz(&self, position_m: f64) -> (f64, f64) {
        self(position_m)
    }
}

/// A band that is the same everywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantBand {
    low_hz: f64,
    high_hz: f64,
}

impl ConstantBand {
    /// The band [`low_hz`, `high_hz`] (Hz); `low_hz == high_hz` is a single known frequency.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `band_low_hz` or `band_high_hz` outside [1e-6, 1e6] Hz,
    /// [`Error::PlanBandReversed`] if `low_hz > high_hz`.
    pub fn new(low_hz: f64, high_hz: f64) -> Result<Self, Error> {
        check_band(low_hz, high_hz, None)?;
        Ok(Self { low_hz, high_hz })
    }

    /// The band `centre_hz` × (1 ± `relative_half_width`), e.g. ±10 % as 0.1.
    ///
    /// # Errors
    /// As [`ConstantBand::new`]; `relative_half_width` must lie in [0, 1).
    pub fn relative(centre_hz: f64, relative_half_width: f64) -> Result<Self, Error> {
        if !(relative_half_width.is_finite() && (0.0..1.0).contains(&relative_half_width)) {
            return Err(ParameterError::new(
                "relative_half_width",
                relative_half_width,
                "",
                "[0, 1)",
            )
            .into());
        }
        Self::new(
            centre_hz * (1.0 - relative_half_width),
            centre_hz * (1.0 + relative_half_width),
        )
    }

    /// Lower edge, Hz.
    pub fn low_hz(&self) -> f64 {
        self.low_hz
    }

    /// Upper edge, Hz.
    pub fn high_hz(&self) -> f64 {
        self.high_hz
    }

    /// Centre (f_lo + f_hi)/2, Hz.
    pub fn centre_hz(&self) -> f64 {
        0.5 * (self.low_hz + self.high_hz)
    }
}

impl BandMap for ConstantBand {
    fn band_hz(&self, _position_m: f64) -> (f64, f64) {
        (self.low_hz, self.high_hz)
    }

    fn is_constant(&self) -> bool {
        true
    }
}

/// A band given at positions along the move (m travelled from the start), linearly
/// interpolated between rows and held constant beyond the first and last rows.
#[derive(Debug, Clone, PartialEq)]
pub struct BandTable {
    position_m: Vec<f64>,
    low_hz: Vec<f64>,
    high_hz: Vec<f64>,
}

impl BandTable {
    /// A table of rows (position m, f_lo Hz, f_hi Hz), positions strictly increasing.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `band_table` (no rows), `position_m` (not finite or not
    /// increasing), `band_low_hz`/`band_high_hz` (outside [1e-6, 1e6] Hz);
    /// [`Error::PlanBandReversed`] for a row with f_lo > f_hi.
    pub fn new(rows: &[(f64, f64, f64)]) -> Result<Self, Error> {
        if rows.is_empty() {
            return Err(ParameterError::new("band_table", 0.0, "rows", "[1, ∞) rows").into());
        }
        let mut previous = f64::NEG_INFINITY;
        for &(s, lo, hi) in rows {
            require_finite("position_m", s, "m")?;
            if s <= previous {
                return Err(ParameterError::new(
                    "position_m",
                    s,
                    "m",
                    format!("({previous}, ∞) (positions must increase)"),
                )
                .into());
            }
            previous = s;
            check_band(lo, hi, Some(s))?;
        }
        Ok(Self {
            position_m: rows.iter().map(|r| r.0).collect(),
            low_hz: rows.iter().map(|r| r.1).collect(),
            high_hz: rows.iter().map(|r| r.2).collect(),
        })
    }

    /// The rows as (position m, f_lo Hz, f_hi Hz).
    pub fn rows(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        (0..self.position_m.len()).map(|i| (self.position_m[i], self.low_hz[i], self.high_hz[i]))
    }
}

impl BandMap for BandTable {
    fn band_hz(&self, position_m: f64) -> (f64, f64) {
        let p = &self.position_m;
        let last = p.len() - 1;
        if position_m <= p[0] {
            return (self.low_hz[0], self.high_hz[0]);
        }
        if position_m >= p[last] {
            return (self.low_hz[last], self.high_hz[last]);
        }
        // First row strictly above the position; the one before it is at or below.
        let i = p.partition_point(|&x| x <= position_m);
        let w = (position_m - p[i - 1]) / (p[i] - p[i - 1]);
        (
            self.low_hz[i - 1] + w * (self.low_hz[i] - self.low_hz[i - 1]),
            self.high_hz[i - 1] + w * (self.high_hz[i] - self.high_hz[i - 1]),
        )
    }

    fn is_constant(&self) -> bool {
        self.low_hz.iter().all(|&x| x == self.low_hz[0])
            && self.high_hz.iter().all(|&x| x == self.high_hz[0])
    }
}

/// Checks one band: both edges in [1e-6, 1e6] Hz, low ≤ high.
pub(crate) fn check_band(low_hz: f64, high_hz: f64, position_m: Option<f64>) -> Result<(), Error> {
    for (name, value) in [("band_low_hz", low_hz), ("band_high_hz", high_hz)] {
        if !(value.is_finite() && (MIN_BAND_HZ..=MAX_BAND_HZ).contains(&value)) {
            return Err(ParameterError::new(name, value, "Hz", "[1e-6, 1e6] Hz").into());
        }
    }
    if low_hz > high_hz {
        return Err(Error::PlanBandReversed {
            low_hz,
            high_hz,
            position_m: position_m.unwrap_or(0.0),
        });
    }
    Ok(())
}

/// Relative positions u_j ∈ [0, 1] of the `samples` band samples (evenly spaced, both edges
/// included; one sample at the lower edge when `samples == 1`).
pub(crate) fn sample_fractions(samples: usize) -> Vec<f64> {
    if samples <= 1 {
        return vec![0.0];
    }
    (0..samples)
        .map(|j| j as f64 / (samples - 1) as f64)
        .collect()
}

/// The frequency (Hz) of the band sample at relative position `u` and travelled distance `s`.
pub(crate) fn sample_frequency(band: &dyn BandMap, u: f64, s: f64) -> f64 {
    let (lo, hi) = band.band_hz(s);
    lo + u * (hi - lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_interpolates_and_holds_ends() {
        let t = BandTable::new(&[(0.0, 0.4, 0.5), (2.0, 0.6, 0.7)]).unwrap();
        // Linear interpolation: half-way is the mean of the rows.
        let (lo, hi) = t.band_hz(1.0);
        assert!((lo - 0.5).abs() < 1e-15 && (hi - 0.6).abs() < 1e-15);
        assert_eq!(t.band_hz(-1.0), (0.4, 0.5));
        assert_eq!(t.band_hz(5.0), (0.6, 0.7));
        assert!(!t.is_constant());
    }

    #[test]
    fn bad_bands_are_named() {
        assert!(matches!(
            ConstantBand::new(0.5, 0.4),
            Err(Error::PlanBandReversed { .. })
        ));
        let Err(Error::Parameter(p)) = ConstantBand::new(0.0, 0.4) else {
            panic!("zero edge accepted")
        };
        assert_eq!(p.name, "band_low_hz");
        let Err(Error::Parameter(p)) = ConstantBand::new(0.4, f64::INFINITY) else {
            panic!("infinite edge accepted")
        };
        assert_eq!(p.name, "band_high_hz");
        assert!(BandTable::new(&[(1.0, 0.4, 0.5), (1.0, 0.4, 0.5)]).is_err());
        assert!(BandTable::new(&[]).is_err());
    }
}
