//! Identification of damped modes (rocking frequency and damping, with error bars) from a
//! measured record, and the shaper that follows (method: `docs/physics.md` §10, usage:
//! `docs/identification.md`).
//!
//! The estimator, in three steps:
//! 1. **Start values** by the matrix pencil ([`pencil`](self) module): SVD of a Hankel matrix
//!    of a uniform, block-averaged copy of the record; the singular values above the noise
//!    floor give the model order, the shift invariance of the signal subspace the poles.
//! 2. **Nonlinear least squares** (Levenberg–Marquardt) of
//!    `Σ A_k e^{−ζ_k ω_k τ} cos(ω_d,k τ + φ_k) + offset + drift·τ` on the record's own
//!    (possibly non-uniform) samples, τ = t − t₀; for a rate gyro the derivative of that
//!    model, for a tangential accelerometer r θ'' + g_⊥ θ ([`Sensor`]).
//! 3. **Error bars**: 95 % intervals from the Jacobian and the residual variance (Student t;
//!    Newey–West when the residual is not white), the Cramér–Rao bound for the record's
//!    noise floor, and [`Warning`]s for what the numbers cannot show.
//!
//! [`welch_psd`] and [`spectrum_peak`] give the spectrum path (with its resolution check);
//! [`select_window`] the free-decay window; [`synthetic`] seeded synthetic records;
//! [`calibrate`] the model key that reproduces a frequency, and the recommended shaper.

pub mod calibrate;
mod fit;
mod model;
mod pencil;
mod spectrum;
mod stats;
pub mod synthetic;
mod window;

pub use spectrum::{MIN_BINS_PER_BANDWIDTH, Psd, SpectrumEstimate, spectrum_peak, welch_psd};
pub use window::{SelectedWindow, WindowChoice, WindowReason, select_window};

pub use crate::error::RecordColumn;
use crate::error::{Error, ParameterError};
use core::f64::consts::PI;
use model::PER_MODE;

/// Fewest samples a record (and a fit window) must have.
pub const MIN_SAMPLES: usize = 16;
/// Largest number of modes fitted at once.
pub const MAX_MODES: usize = 6;
/// Below this many cycles in the window a result is flagged unreliable.
pub const MIN_CYCLES: f64 = 2.0;
/// An amplitude below this many of its own standard deviations is not distinguished from
/// noise.
pub const MIN_AMPLITUDE_SNR: f64 = 5.0;
/// Lags of the Ljung–Box whiteness test on the residual.
pub const WHITENESS_LAGS: usize = 20;

/// What the signal column measures. The fitted modes are always those of the angle θ; the
/// sensor sets the gain G(λ) between the angle's complex amplitude and the signal's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sensor {
    /// The angle itself (inclinometer, encoder, or an IMU's fused attitude), G = 1.
    Angle,
    /// An angular-rate gyro: the derivative model θ' is fitted (G = λ), no integration of noise;
    /// amplitudes stay in the angle's unit (deg for a deg/s column).
    Rate,
    /// A body-fixed accelerometer's tangential axis at `radius_m` from the pivot: specific force
    /// r θ'' + g sin θ, linearised about the equilibrium as G = r λ² + g_⊥ with
    /// g_⊥ = g cos θ_eq (m/s²); amplitudes in rad.
    TangentialAccelerometer {
        /// Distance from the pivot, m.
        radius_m: f64,
        /// g cos θ_eq, m/s² (9.81 for a sensor whose equilibrium is vertical below the pivot).
        gravity_projection_m_per_s2: f64,
    },
}

/// How many modes to fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeCount {
    /// Exactly this many (1..=[`MAX_MODES`]).
    Fixed(usize),
    /// As many as the data supports (pencil candidates, then the Bayesian information criterion
    /// over 1..=4 fitted modes).
    Auto,
}

/// Options of [`identify`].
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifyOptions {
    /// What the signal measures.
    pub sensor: Sensor,
    /// Radians per unit of the angle (π/180 for degrees, 1 for radians; for a rate column the
    /// unit of its angle, for an accelerometer 1). Used for the amplitude-dependence check.
    pub angle_unit_rad: f64,
    /// How many modes.
    pub modes: ModeCount,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        Self {
            sensor: Sensor::Angle,
            angle_unit_rad: PI / 180.0,
            modes: ModeCount::Fixed(1),
        }
    }
}

/// One identified mode. Frequencies in Hz, damping dimensionless, amplitude in the angle's
/// unit (see [`Sensor`]) at the start of the window.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedMode {
    /// Undamped natural frequency f = ω/2π, Hz.
    pub frequency_hz: f64,
    /// Standard error of the frequency, Hz.
    pub frequency_hz_std: f64,
    /// 95 % confidence interval of the frequency, Hz.
    pub frequency_hz_ci95: [f64; 2],
    /// Cramér–Rao bound (standard deviation) of the frequency for this record's noise floor, Hz.
    pub frequency_hz_crb: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// Standard error of ζ.
    pub damping_ratio_std: f64,
    /// 95 % confidence interval of ζ.
    pub damping_ratio_ci95: [f64; 2],
    /// Cramér–Rao bound (standard deviation) of ζ.
    pub damping_ratio_crb: f64,
    /// Angle amplitude at the window start (angle unit).
    pub amplitude: f64,
    /// Standard error of the amplitude (angle unit).
    pub amplitude_std: f64,
    /// Phase φ of A e^{−ζωτ} cos(ω_d τ + φ) at the window start, rad.
    pub phase_rad: f64,
}

/// How the parameter covariance was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CovarianceMethod {
    /// σ̂² (JᵀJ)⁻¹ with σ̂² the residual variance (white residual).
    White,
    /// Newey–West (Bartlett kernel) sandwich: the residual failed the whiteness test.
    NeweyWest,
}

/// Something the numbers alone do not show. Each carries the values it is about.
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// Fewer than [`MIN_CYCLES`] cycles of the first mode in the window.
    FewCycles {
        /// Cycles in the window.
        cycles: f64,
    },
    /// Two fitted modes closer than the record's resolution 1/T.
    CloseModes {
        /// The two frequencies, Hz.
        frequencies_hz: [f64; 2],
        /// 1/T, Hz.
        resolution_hz: f64,
    },
    /// A single-mode fit with a second pencil candidate near the first mode.
    SecondModeNearby {
        /// The fitted mode, Hz.
        fitted_hz: f64,
        /// The other candidate, Hz.
        other_hz: f64,
        /// Its amplitude relative to the fitted mode's.
        relative_amplitude: f64,
    },
    /// The residual is not white (Ljung–Box test at 1 %): model misfit or colored noise.
    ColoredResidual {
        /// Ljung–Box Q.
        statistic: f64,
        /// χ² 99 % critical value.
        critical: f64,
    },
    /// Over the fitted amplitude range a pendulum's frequency moves (≈ A²/16) by more than the
    /// frequency's 95 % half-interval.
    AmplitudeDependentFrequency {
        /// Amplitude at the window start, deg.
        amplitude_start_deg: f64,
        /// Amplitude at the window end, deg.
        amplitude_end_deg: f64,
        /// Relative frequency change over that range.
        frequency_shift: f64,
        /// Relative 95 % half-interval of the frequency.
        interval: f64,
    },
    /// A mode whose amplitude is within [`MIN_AMPLITUDE_SNR`] standard deviations of zero.
    NotSignificant {
        /// The mode's frequency, Hz.
        frequency_hz: f64,
        /// Amplitude / its standard error.
        snr: f64,
    },
    /// The fitted damping is negative (a growing oscillation): misfit or forced response.
    NegativeDamping {
        /// The mode's frequency, Hz.
        frequency_hz: f64,
        /// ζ.
        damping_ratio: f64,
    },
    /// The least-squares iteration stopped at its limit.
    NotConverged {
        /// Iterations used.
        iterations: usize,
    },
}

impl Warning {
    /// Whether this warning makes the numbers unreliable (not just worth a look).
    pub fn makes_unreliable(&self) -> bool {
        matches!(
            self,
            Warning::FewCycles { .. }
                | Warning::NotSignificant { .. }
                | Warning::NegativeDamping { .. }
                | Warning::NotConverged { .. }
        )
    }
}

impl core::fmt::Display for Warning {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Warning::FewCycles { cycles } => write!(
                f,
                "the window holds {cycles:.2} cycles, fewer than {MIN_CYCLES}: frequency and \
                 damping are not reliable (record a longer free decay)"
            ),
            Warning::CloseModes {
                frequencies_hz,
                resolution_hz,
            } => write!(
                f,
                "modes at {:.4} Hz and {:.4} Hz are closer than the record's resolution 1/T = \
                 {resolution_hz:.4} Hz: their separation rests on the model alone",
                frequencies_hz[0], frequencies_hz[1]
            ),
            Warning::SecondModeNearby {
                fitted_hz,
                other_hz,
                relative_amplitude,
            } => write!(
                f,
                "a second mode near the first: {other_hz:.4} Hz at {:.0} % of the amplitude of \
                 the fitted {fitted_hz:.4} Hz; try --modes auto",
                100.0 * relative_amplitude
            ),
            Warning::ColoredResidual {
                statistic,
                critical,
            } => write!(
                f,
                "the residual is not white (Ljung–Box Q = {statistic:.1} > {critical:.1}): model \
                 misfit or colored noise; intervals use the Newey–West covariance"
            ),
            Warning::AmplitudeDependentFrequency {
                amplitude_start_deg,
                amplitude_end_deg,
                frequency_shift,
                interval,
            } => write!(
                f,
                "amplitude {amplitude_start_deg:.2}° → {amplitude_end_deg:.2}° in the window: a \
                 pendulum's frequency changes by {:.3} % over that range (A²/16), more than the \
                 ±{:.3} % interval; fit a later, smaller part of the decay (--from)",
                100.0 * frequency_shift,
                100.0 * interval
            ),
            Warning::NotSignificant { frequency_hz, snr } => write!(
                f,
                "the mode at {frequency_hz:.4} Hz has an amplitude only {snr:.1} standard \
                 deviations from zero: it is not distinguished from noise"
            ),
            Warning::NegativeDamping {
                frequency_hz,
                damping_ratio,
            } => write!(
                f,
                "the mode at {frequency_hz:.4} Hz has negative damping ζ = {damping_ratio:.4}: \
                 not a free decay (forced response, or a misfit)"
            ),
            Warning::NotConverged { iterations } => write!(
                f,
                "the least-squares fit stopped after {iterations} iterations without converging"
            ),
        }
    }
}

/// Result of [`identify`].
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    /// Fitted modes, largest amplitude first.
    pub modes: Vec<IdentifiedMode>,
    /// Fitted offset (signal unit).
    pub offset: f64,
    /// Fitted drift (signal unit per s).
    pub drift: f64,
    /// RMS of the residual (signal unit).
    pub rms_residual: f64,
    /// Noise floor from the record's second differences (signal unit), used for the CRB.
    pub noise_std: f64,
    /// The fitted window [t₀, t₁], s.
    pub window_s: [f64; 2],
    /// Samples in the window.
    pub samples: usize,
    /// How the covariance was computed.
    pub covariance: CovarianceMethod,
    /// Warnings.
    pub warnings: Vec<Warning>,
    /// Levenberg–Marquardt iterations.
    pub iterations: usize,
    /// The window's times, s.
    pub time_s: Vec<f64>,
    /// The window's samples (signal unit).
    pub data: Vec<f64>,
    /// The fitted model at those times.
    pub fitted: Vec<f64>,
}

impl Identification {
    /// Whether no warning marks the result unreliable.
    pub fn reliable(&self) -> bool {
        !self.warnings.iter().any(Warning::makes_unreliable)
    }

    /// The primary (largest-amplitude) mode.
    pub fn primary(&self) -> &IdentifiedMode {
        &self.modes[0]
    }
}

/// Checks a record: equal lengths, at least [`MIN_SAMPLES`] rows, finite values, strictly
/// increasing times. Errors carry the 0-based sample index.
pub fn validate_record(time_s: &[f64], values: &[f64]) -> Result<(), Error> {
    if time_s.len() != values.len() {
        return Err(Error::RecordLengthMismatch {
            times: time_s.len(),
            values: values.len(),
        });
    }
    if time_s.len() < MIN_SAMPLES {
        return Err(Error::RecordTooShort {
            samples: time_s.len(),
            minimum: MIN_SAMPLES,
        });
    }
    for (i, (&t, &v)) in time_s.iter().zip(values).enumerate() {
        if !t.is_finite() {
            return Err(Error::RecordNotFinite {
                column: RecordColumn::Time,
                sample: i,
                value: t,
            });
        }
        if !v.is_finite() {
            return Err(Error::RecordNotFinite {
                column: RecordColumn::Signal,
                sample: i,
                value: v,
            });
        }
        if i > 0 && t <= time_s[i - 1] {
            return Err(Error::RecordTimeNotIncreasing {
                sample: i,
                previous_s: time_s[i - 1],
                time_s: t,
            });
        }
    }
    Ok(())
}

/// Peak-to-peak signal range (signal unit) [`identify`] accepts: squares stay within f64.
pub const SIGNAL_RANGE: (f64, f64) = (1e-150, 1e150);

/// Identifies the damped modes of `values` (sampled at `time_s`, s) inside `window` ([t₀, t₁],
/// s; use [`select_window`] to choose it).
///
/// # Errors
/// The record errors of [`validate_record`]; [`Error::WindowOutsideRecord`],
/// [`Error::RecordTooShort`] for a window with fewer than [`MIN_SAMPLES`] samples;
/// [`Error::Parameter`] for a mode count outside 1..=[`MAX_MODES`] or a bad sensor radius;
/// [`Error::RecordSignalOutOfRange`] when the window's peak-to-peak range is outside
/// [`SIGNAL_RANGE`]; [`Error::NoOscillation`] when the record holds no oscillation above its noise;
/// [`Error::TooFewModes`] when fewer modes are found than requested.
pub fn identify(
    time_s: &[f64],
    values: &[f64],
    window: [f64; 2],
    options: &IdentifyOptions,
) -> Result<Identification, Error> {
    validate_record(time_s, values)?;
    validate_options(options)?;
    let (first, last) = (time_s[0], time_s[time_s.len() - 1]);
    let [t0, t1] = window;
    if !(t0.is_finite() && t1.is_finite() && t0 < t1 && t0 < last && t1 > first) {
        return Err(Error::WindowOutsideRecord {
            from_s: t0,
            to_s: t1,
            record_start_s: first,
            record_end_s: last,
        });
    }
    let start = time_s.partition_point(|&t| t < t0);
    let end = time_s.partition_point(|&t| t <= t1);
    let t = &time_s[start..end];
    let y = &values[start..end];
    if t.len() < MIN_SAMPLES {
        return Err(Error::RecordTooShort {
            samples: t.len(),
            minimum: MIN_SAMPLES,
        });
    }
    // The normal matrix JᵀJ holds squares of the signal's size: outside 1e±150 they under- or
    // overflow (a 1e-300° decay gave ±inf intervals and a NaN CRB, 1e300° an inf noise floor).
    let (lowest, highest) = y
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let peak_to_peak = highest - lowest;
    if peak_to_peak > 0.0 && !(SIGNAL_RANGE.0..=SIGNAL_RANGE.1).contains(&peak_to_peak) {
        return Err(Error::RecordSignalOutOfRange {
            peak_to_peak,
            min: SIGNAL_RANGE.0,
            max: SIGNAL_RANGE.1,
        });
    }
    let t_origin = t[0];
    let tau: Vec<f64> = t.iter().map(|v| v - t_origin).collect();
    let noise_std = pencil::noise_from_second_differences(y);
    let (tb, yb, dtb, q) = pencil::uniform_blocks(t, y);
    let pencil_noise = noise_std / (q as f64).sqrt();
    let found = pencil::pencil(&yb, dtb, pencil_noise, t_origin - tb[0]);
    if found.modes.is_empty() {
        return Err(Error::NoOscillation {
            samples: t.len(),
            noise_std,
        });
    }
    let fits: Vec<usize> = match options.modes {
        ModeCount::Fixed(m) => {
            if found.modes.len() < m {
                return Err(Error::TooFewModes {
                    requested: m,
                    found: found.modes.len(),
                });
            }
            vec![m]
        }
        ModeCount::Auto => (1..=found.modes.len().min(4)).collect(),
    };
    let mut best: Option<(f64, usize, fit::FitOutcome)> = None;
    for m in fits {
        let start_p = start_parameters(options.sensor, &found.modes[..m], y);
        let outcome = fit::levenberg_marquardt(options.sensor, &tau, y, &start_p);
        let n = tau.len() as f64;
        let np = start_p.len() as f64;
        let bic = n * (outcome.rss / n).max(f64::MIN_POSITIVE).ln() + np * n.ln();
        if best.as_ref().is_none_or(|(b, _, _)| bic < *b) {
            best = Some((bic, m, outcome));
        }
    }
    // `fits` is never empty (a fixed count ≥ 1, or 1..=found with found ≥ 1).
    let (_, m, outcome) = best.ok_or(Error::NoOscillation {
        samples: t.len(),
        noise_std,
    })?;
    Ok(summarize(
        options,
        t,
        y,
        &tau,
        outcome,
        m,
        noise_std,
        &found.modes,
    ))
}

fn validate_options(options: &IdentifyOptions) -> Result<(), Error> {
    if let ModeCount::Fixed(m) = options.modes
        && !(1..=MAX_MODES).contains(&m)
    {
        return Err(ParameterError::new("modes", m as f64, "", format!("[1, {MAX_MODES}]")).into());
    }
    if let Sensor::TangentialAccelerometer {
        radius_m,
        gravity_projection_m_per_s2,
    } = options.sensor
    {
        crate::error::require_non_negative("radius", radius_m, "m")?;
        crate::error::require_finite("gravity_projection", gravity_projection_m_per_s2, "m/s²")?;
        if radius_m == 0.0 && gravity_projection_m_per_s2 == 0.0 {
            return Err(ParameterError::new("radius", 0.0, "m", "(0, ∞) when g_⊥ = 0").into());
        }
    }
    crate::error::require_positive("angle_unit", options.angle_unit_rad, "rad")?;
    Ok(())
}

/// Start vector from pencil modes: the signal's complex amplitude divided by the sensor gain
/// G(λ) gives the angle's; offset from the mean, no drift.
fn start_parameters(sensor: Sensor, modes: &[pencil::PencilMode], y: &[f64]) -> Vec<f64> {
    let mut p = Vec::with_capacity(model::parameter_count(modes.len()));
    for m in modes {
        let zeta = m.damping.clamp(-0.2, 0.9);
        let (lambda, _, _) = model::pole(m.frequency_hz, zeta);
        let (g, _) = model::gain(sensor, lambda);
        let c = nalgebra::Complex::new(m.a, -m.b) / g;
        p.extend_from_slice(&[m.frequency_hz, zeta, c.re, -c.im]);
    }
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    p.extend_from_slice(&[mean, 0.0]);
    p
}

#[allow(clippy::too_many_arguments)]
fn summarize(
    options: &IdentifyOptions,
    t: &[f64],
    y: &[f64],
    tau: &[f64],
    outcome: fit::FitOutcome,
    m: usize,
    noise_std: f64,
    candidates: &[pencil::PencilMode],
) -> Identification {
    let n = tau.len();
    let np = outcome.parameters.len();
    let p = &outcome.parameters;
    let dof = (n - np).max(1) as f64;
    let sigma2 = outcome.rss / dof;
    let mut warnings = Vec::new();
    let inv = fit::inverse_normal_matrix(&outcome.jacobian, np);
    let q = stats::ljung_box(&outcome.residual, WHITENESS_LAGS);
    let critical = stats::chi2_99(WHITENESS_LAGS as f64);
    let colored = q > critical;
    if colored {
        warnings.push(Warning::ColoredResidual {
            statistic: q,
            critical,
        });
    }
    let (cov, method) = match &inv {
        Some(inv) if colored => {
            let lags = (4.0 * (n as f64 / 100.0).powf(2.0 / 9.0)).ceil() as usize;
            // The sandwich holds the residual's own variance; never report less than white.
            let nw = fit::newey_west(&outcome.jacobian, &outcome.residual, np, inv, lags);
            let white = inv * sigma2;
            (
                nalgebra::DMatrix::from_fn(np, np, |i, j| {
                    if i == j {
                        nw[(i, i)].max(white[(i, i)])
                    } else {
                        nw[(i, j)]
                    }
                }),
                CovarianceMethod::NeweyWest,
            )
        }
        Some(inv) => (inv * sigma2, CovarianceMethod::White),
        None => (
            nalgebra::DMatrix::from_element(np, np, f64::INFINITY),
            CovarianceMethod::White,
        ),
    };
    let tq = stats::t_975(dof);
    let crb_var =
        |i: usize| inv.as_ref().map_or(f64::INFINITY, |v| v[(i, i)]) * noise_std * noise_std;
    let mut modes: Vec<IdentifiedMode> = (0..m)
        .map(|k| {
            let i = k * PER_MODE;
            let (f, z, a, b) = (p[i], p[i + 1], p[i + 2], p[i + 3]);
            let fs = cov[(i, i)].max(0.0).sqrt();
            let zs = cov[(i + 1, i + 1)].max(0.0).sqrt();
            let amp = a.hypot(b);
            let amp_var = if amp > 0.0 {
                (a * a * cov[(i + 2, i + 2)]
                    + b * b * cov[(i + 3, i + 3)]
                    + 2.0 * a * b * cov[(i + 2, i + 3)])
                    / (amp * amp)
            } else {
                f64::INFINITY
            };
            IdentifiedMode {
                frequency_hz: f,
                frequency_hz_std: fs,
                frequency_hz_ci95: [f - tq * fs, f + tq * fs],
                frequency_hz_crb: crb_var(i).sqrt(),
                damping_ratio: z,
                damping_ratio_std: zs,
                damping_ratio_ci95: [z - tq * zs, z + tq * zs],
                damping_ratio_crb: crb_var(i + 1).sqrt(),
                amplitude: amp,
                amplitude_std: amp_var.max(0.0).sqrt(),
                phase_rad: (-b).atan2(a),
            }
        })
        .collect();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&x, &y| modes[y].amplitude.total_cmp(&modes[x].amplitude));
    modes = order.iter().map(|&k| modes[k].clone()).collect();
    let duration = tau[n - 1];
    let primary = &modes[0];
    let cycles = primary.frequency_hz * duration;
    if cycles < MIN_CYCLES {
        warnings.push(Warning::FewCycles { cycles });
    }
    for (i, a) in modes.iter().enumerate() {
        for b in &modes[i + 1..] {
            if (a.frequency_hz - b.frequency_hz).abs() < 1.0 / duration {
                warnings.push(Warning::CloseModes {
                    frequencies_hz: [a.frequency_hz, b.frequency_hz],
                    resolution_hz: 1.0 / duration,
                });
            }
        }
    }
    if m == 1 {
        let fitted = primary.frequency_hz;
        let pa = candidates
            .iter()
            .find(|c| (c.frequency_hz - fitted).abs() <= 0.05 * fitted)
            .map_or(primary.amplitude, pencil::PencilMode::amplitude);
        if let Some(other) = candidates.iter().find(|c| {
            (c.frequency_hz - fitted).abs() > 0.05 * fitted
                && (c.frequency_hz - fitted).abs() < 0.3 * fitted
                && c.amplitude() > 0.1 * pa
        }) {
            warnings.push(Warning::SecondModeNearby {
                fitted_hz: fitted,
                other_hz: other.frequency_hz,
                relative_amplitude: other.amplitude() / pa,
            });
        }
    }
    for mode in &modes {
        let snr = mode.amplitude / mode.amplitude_std;
        if snr.is_nan() || snr < MIN_AMPLITUDE_SNR {
            warnings.push(Warning::NotSignificant {
                frequency_hz: mode.frequency_hz,
                snr,
            });
        }
        if mode.damping_ratio < 0.0 && mode.damping_ratio_ci95[1] < 0.0 {
            warnings.push(Warning::NegativeDamping {
                frequency_hz: mode.frequency_hz,
                damping_ratio: mode.damping_ratio,
            });
        }
    }
    // Pendulum: ω(A) ≈ ω₀ (1 − A²/16), A in rad.
    let k0 = order[0];
    let a_start = model::angle_amplitude(p, k0, 0.0) * options.angle_unit_rad;
    let a_end = model::angle_amplitude(p, k0, duration) * options.angle_unit_rad;
    let shift = (a_start * a_start - a_end * a_end).abs() / 16.0;
    let interval = (primary.frequency_hz_ci95[1] - primary.frequency_hz) / primary.frequency_hz;
    if shift > interval {
        warnings.push(Warning::AmplitudeDependentFrequency {
            amplitude_start_deg: a_start.to_degrees(),
            amplitude_end_deg: a_end.to_degrees(),
            frequency_shift: shift,
            interval,
        });
    }
    if !outcome.converged {
        warnings.push(Warning::NotConverged {
            iterations: outcome.iterations,
        });
    }
    let fitted: Vec<f64> = y
        .iter()
        .zip(&outcome.residual)
        .map(|(a, r)| a - r)
        .collect();
    Identification {
        modes,
        offset: p[np - 2],
        drift: p[np - 1],
        rms_residual: (outcome.rss / n as f64).sqrt(),
        noise_std,
        window_s: [t[0], t[n - 1]],
        samples: n,
        covariance: method,
        warnings,
        iterations: outcome.iterations,
        time_s: t.to_vec(),
        data: y.to_vec(),
        fitted,
    }
}

/// A damped mode given by its parameters (for [`cramer_rao_bound`] and [`synthetic`]):
/// A e^{−ζωτ} cos(ω_d τ + φ) in the angle's unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// Amplitude at τ = 0 (angle unit).
    pub amplitude: f64,
    /// Phase at τ = 0, rad.
    pub phase_rad: f64,
}

impl DampedMode {
    pub(crate) fn parameters(&self) -> [f64; 4] {
        let (s, c) = self.phase_rad.sin_cos();
        [
            self.frequency_hz,
            self.damping_ratio,
            self.amplitude * c,
            -self.amplitude * s,
        ]
    }
}

/// Cramér–Rao bound for the record: standard deviations (frequency Hz, damping ratio) per mode
/// that no unbiased estimator can beat, for `modes` (+ offset and drift, which do not change the
/// bound's form) sampled at `time_s` with white Gaussian noise of standard deviation
/// `noise_std` (signal unit): the square roots of the diagonal of σ² (JᵀJ)⁻¹ at the truth.
/// `None` if the Fisher matrix is singular.
pub fn cramer_rao_bound(
    sensor: Sensor,
    modes: &[DampedMode],
    time_s: &[f64],
    noise_std: f64,
) -> Option<Vec<[f64; 2]>> {
    let mut p: Vec<f64> = modes.iter().flat_map(DampedMode::parameters).collect();
    p.extend_from_slice(&[0.0, 0.0]);
    let np = p.len();
    let tau: Vec<f64> = time_s.iter().map(|t| t - time_s[0]).collect();
    let mut out = vec![0.0; tau.len()];
    let mut jac = vec![0.0; tau.len() * np];
    model::evaluate(sensor, &p, &tau, &mut out, Some(&mut jac));
    let inv = fit::inverse_normal_matrix(&jac, np)?;
    Some(
        (0..modes.len())
            .map(|k| {
                let i = k * PER_MODE;
                [
                    inv[(i, i)].sqrt() * noise_std,
                    inv[(i + 1, i + 1)].sqrt() * noise_std,
                ]
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests;
