//! The spectrum path for forced or operating data: Welch's averaged periodogram (Hann window,
//! 50 % overlap) and the half-power estimate of a peak, with the resolution check that refuses
//! a damping ratio the bins cannot resolve.

use crate::error::{Error, ParameterError};
use core::f64::consts::PI;
use nalgebra::Complex;

/// A one-sided power spectral density.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Bin frequencies, Hz (0 … Nyquist).
    pub frequency_hz: Vec<f64>,
    /// Density, signal unit² per Hz.
    pub density: Vec<f64>,
    /// Bin width fs / segment length, Hz.
    pub bin_width_hz: f64,
    /// Segments averaged.
    pub segments: usize,
}

/// The peak of a [`Psd`] and what its width supports.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectrumEstimate {
    /// Peak frequency (parabolic interpolation of the log-density), Hz.
    pub frequency_hz: f64,
    /// Bin width, Hz.
    pub bin_width_hz: f64,
    /// Measured half-power (−3 dB) width of the peak, Hz.
    pub half_power_bandwidth_hz: f64,
    /// ζ = Δf / (2 f), only when the peak is at least [`MIN_BINS_PER_BANDWIDTH`] bins wide;
    /// otherwise `None` (the width is the window's, not the mode's).
    pub damping_ratio: Option<f64>,
}

/// A half-power bandwidth narrower than this many bins is the Hann window's own width
/// (its −3 dB main lobe is 1.44 bins): no damping is reported from it.
pub const MIN_BINS_PER_BANDWIDTH: f64 = 4.0;

/// In-place radix-2 FFT (length a power of two).
fn fft(x: &mut [Complex<f64>]) {
    let n = x.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            x.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let w = Complex::from_polar(1.0, ang * k as f64);
                let u = x[start + k];
                let v = x[start + k + len / 2] * w;
                x[start + k] = u + v;
                x[start + k + len / 2] = u - v;
            }
        }
        len <<= 1;
    }
}

/// Welch PSD of uniform samples `values` at `sample_rate_hz` with segments of
/// `segment_length` samples (a power of two, ≥ 8, ≤ the record).
///
/// # Errors
/// [`Error::Parameter`] naming `segment_length` or `sample_rate`.
pub fn welch_psd(values: &[f64], sample_rate_hz: f64, segment_length: usize) -> Result<Psd, Error> {
    crate::error::require_positive("sample_rate", sample_rate_hz, "Hz")?;
    if !segment_length.is_power_of_two() || segment_length < 8 || segment_length > values.len() {
        return Err(ParameterError::new(
            "segment_length",
            segment_length as f64,
            "",
            format!(
                "powers of two in [8, {}] (the record's samples)",
                values.len()
            ),
        )
        .into());
    }
    let window: Vec<f64> = (0..segment_length)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment_length as f64).cos())
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let hop = segment_length / 2;
    let bins = segment_length / 2 + 1;
    let mut density = vec![0.0; bins];
    let mut segments = 0;
    let mut buf = vec![Complex::new(0.0, 0.0); segment_length];
    let mut start = 0;
    while start + segment_length <= values.len() {
        let seg = &values[start..start + segment_length];
        let mean = seg.iter().sum::<f64>() / segment_length as f64;
        for (b, (v, w)) in buf.iter_mut().zip(seg.iter().zip(&window)) {
            *b = Complex::new((v - mean) * w, 0.0);
        }
        fft(&mut buf);
        for (k, d) in density.iter_mut().enumerate() {
            let one_sided = if k == 0 || k == bins - 1 { 1.0 } else { 2.0 };
            *d += one_sided * buf[k].norm_sqr() / (sample_rate_hz * window_power);
        }
        segments += 1;
        start += hop;
    }
    for d in &mut density {
        *d /= segments as f64;
    }
    let bin = sample_rate_hz / segment_length as f64;
    Ok(Psd {
        frequency_hz: (0..bins).map(|k| k as f64 * bin).collect(),
        density,
        bin_width_hz: bin,
        segments,
    })
}

/// The largest peak of `psd` above `min_hz` (Hz) with its half-power width; the damping only
/// when the peak spans at least [`MIN_BINS_PER_BANDWIDTH`] bins.
///
/// # Errors
/// [`Error::NoOscillation`] when no bin lies above `min_hz` or the spectrum is flat zero.
pub fn spectrum_peak(psd: &Psd, min_hz: f64) -> Result<SpectrumEstimate, Error> {
    let n = psd.density.len();
    let lo = psd.frequency_hz.partition_point(|&f| f <= min_hz).max(1);
    let peak = (lo..n.saturating_sub(1))
        .max_by(|&a, &b| psd.density[a].total_cmp(&psd.density[b]))
        .filter(|&k| psd.density[k] > 0.0)
        .ok_or(Error::NoOscillation {
            samples: 2 * (n - 1),
            noise_std: 0.0,
        })?;
    let d = &psd.density;
    let (l, c, r) = (
        d[peak - 1].max(1e-300).ln(),
        d[peak].ln(),
        d[peak + 1].max(1e-300).ln(),
    );
    let denom = l - 2.0 * c + r;
    let shift = if denom < 0.0 {
        0.5 * (l - r) / denom
    } else {
        0.0
    };
    let frequency_hz = (peak as f64 + shift.clamp(-0.5, 0.5)) * psd.bin_width_hz;
    let half = 0.5 * d[peak];
    let mut left = peak;
    while left > 0 && d[left] > half {
        left -= 1;
    }
    let mut right = peak;
    while right + 1 < n && d[right] > half {
        right += 1;
    }
    let cross = |a: usize, b: usize| {
        let (da, db) = (d[a], d[b]);
        let w = if da == db {
            0.0
        } else {
            (half - da) / (db - da)
        };
        psd.frequency_hz[a] + w * (psd.frequency_hz[b] - psd.frequency_hz[a])
    };
    let f_left = cross(left, left + 1);
    let f_right = cross(right - 1, right);
    let bandwidth = f_right - f_left;
    let damping_ratio = (bandwidth >= MIN_BINS_PER_BANDWIDTH * psd.bin_width_hz)
        .then(|| bandwidth / (2.0 * frequency_hz));
    Ok(SpectrumEstimate {
        frequency_hz,
        bin_width_hz: psd.bin_width_hz,
        half_power_bandwidth_hz: bandwidth,
        damping_ratio,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FFT against the direct DFT sum (tolerance 1e-9 of the input's size).
    #[test]
    fn fft_matches_direct_dft() {
        let x: Vec<Complex<f64>> = (0..64)
            .map(f64::from)
            .map(|i| Complex::new((i * 0.37).sin() + 0.1 * i, i.cos()))
            .collect();
        let mut y = x.clone();
        fft(&mut y);
        for (k, got) in y.iter().enumerate() {
            let direct: Complex<f64> = x
                .iter()
                .enumerate()
                .map(|(n, v)| v * Complex::from_polar(1.0, -2.0 * PI * (k * n) as f64 / 64.0))
                .sum();
            assert!((direct - got).norm() < 1e-9 * 64.0, "bin {k}");
        }
    }

    /// Parseval: a unit-variance white sequence's PSD integrates to its variance (within 5 %
    /// for 64 averaged segments of a deterministic pseudo-random sequence).
    #[test]
    fn psd_integrates_to_variance() {
        let mut rng = crate::identify::synthetic::Rng::new(7);
        let x: Vec<f64> = (0..16384).map(|_| rng.normal()).collect();
        let psd = welch_psd(&x, 100.0, 512).unwrap();
        let total: f64 = psd.density.iter().sum::<f64>() * psd.bin_width_hz;
        assert!((total - 1.0).abs() < 0.05, "{total}");
    }

    /// A lightly damped mode: at 0.05 Hz bins (20 s segments) the 0.019 Hz half-power width of
    /// 0.47 Hz at ζ = 0.02 is not resolved, so no damping is reported; at ζ = 0.2 (0.19 Hz
    /// wide) it is, within 25 % (the Hann window widens the peak by about one bin).
    #[test]
    fn resolution_check_refuses_unresolved_damping() {
        for (zeta, resolved) in [(0.02, false), (0.2, true)] {
            let fs = 20.0;
            let mut rng = crate::identify::synthetic::Rng::new(3);
            // Response of the mode to white forcing: an AR(2) with the mode's pole.
            let omega = 2.0 * PI * 0.47;
            let dt = 1.0 / fs;
            let r = (-zeta * omega * dt).exp();
            let wd = omega * (1.0 - zeta * zeta).sqrt();
            let (a1, a2) = (2.0 * r * (wd * dt).cos(), -r * r);
            let mut y = vec![0.0; 40000];
            for i in 2..y.len() {
                y[i] = a1 * y[i - 1] + a2 * y[i - 2] + rng.normal();
            }
            let psd = welch_psd(&y, fs, 512).unwrap();
            let est = spectrum_peak(&psd, 0.1).unwrap();
            assert!((est.frequency_hz - 0.47).abs() < 0.05, "{est:?}");
            assert_eq!(est.damping_ratio.is_some(), resolved, "{est:?}");
            if let Some(z) = est.damping_ratio {
                assert!((z - zeta).abs() < 0.25 * zeta, "{est:?}");
            }
        }
    }
}
