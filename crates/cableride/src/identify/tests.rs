//! Validation of the estimator on synthetic records whose truth is known (closed-form
//! records from [`SyntheticRecord`], checked against the formula in `synthetic`'s tests).

use super::synthetic::{Rng, SyntheticRecord};
use super::*;

fn record(f: f64, zeta: f64, duration: f64, rate: f64, noise: f64, seed: u64) -> SyntheticRecord {
    SyntheticRecord {
        modes: vec![DampedMode {
            frequency_hz: f,
            damping_ratio: zeta,
            amplitude: 3.0,
            phase_rad: 0.4,
        }],
        sensor: Sensor::Angle,
        duration_s: duration,
        sample_rate_hz: rate,
        jitter: 0.0,
        noise_std: noise,
        offset: 0.8,
        drift: -0.01,
        seed,
    }
}

fn whole(t: &[f64]) -> [f64; 2] {
    [t[0], t[t.len() - 1]]
}

/// A clean 0.47 Hz, ζ = 0.02 decay: the fit returns the truth within 10⁻⁶ (noise-free, so
/// only the iteration's tolerance remains) and no warning.
#[test]
fn noise_free_record_is_recovered() {
    let (t, y) = record(0.47, 0.02, 15.0, 100.0, 0.0, 1).generate();
    let id = identify(&t, &y, whole(&t), &IdentifyOptions::default()).unwrap();
    let m = id.primary();
    assert!((m.frequency_hz - 0.47).abs() < 1e-6, "{m:?}");
    assert!((m.damping_ratio - 0.02).abs() < 1e-6, "{m:?}");
    assert!((m.amplitude - 3.0).abs() < 1e-5, "{m:?}");
    assert!((id.offset - 0.8).abs() < 1e-6 && (id.drift + 0.01).abs() < 1e-6);
}

/// Jittered (non-uniform) samples, a rate gyro and a tangential accelerometer: each within
/// 4 of its own standard errors of the truth, and each standard error below 1 % of f.
#[test]
fn sensors_and_non_uniform_samples() {
    for sensor in [
        Sensor::Angle,
        Sensor::Rate,
        Sensor::TangentialAccelerometer {
            radius_m: 0.2,
            gravity_projection_m_per_s2: 6.7,
        },
    ] {
        let mut spec = record(0.47, 0.03, 15.0, 80.0, 0.05, 5);
        spec.sensor = sensor;
        spec.jitter = 0.3;
        let (t, y) = spec.generate();
        let opts = IdentifyOptions {
            sensor,
            ..IdentifyOptions::default()
        };
        let id = identify(&t, &y, whole(&t), &opts).unwrap();
        let m = id.primary();
        assert!(
            (m.frequency_hz - 0.47).abs() < 4.0 * m.frequency_hz_std,
            "{sensor:?} {m:?}"
        );
        assert!(
            (m.damping_ratio - 0.03).abs() < 4.0 * m.damping_ratio_std,
            "{sensor:?} {m:?}"
        );
        assert!(m.frequency_hz_std < 0.01 * 0.47, "{sensor:?} {m:?}");
        assert!(id.reliable(), "{sensor:?} {:?}", id.warnings);
    }
}

/// Kay (1993), eq. 3.41: for a real sinusoid of amplitude A in white noise σ², N samples at
/// fs, var(f̂) ≥ 24 σ² fs² / ((2π)² A² N (N² − 1)). Our bound for ζ = 0 (with ζ, offset and
/// drift also unknown, nearly orthogonal over 30 cycles) agrees within 3 %.
#[test]
fn cramer_rao_bound_matches_kay_for_a_sinusoid() {
    let fs = 50.0;
    let n = 3000usize;
    let t: Vec<f64> = (0..n).map(|i| i as f64 / fs).collect();
    let (a, sigma) = (2.0, 0.1);
    let mode = DampedMode {
        frequency_hz: 0.5,
        damping_ratio: 0.0,
        amplitude: a,
        phase_rad: 0.3,
    };
    let crb = cramer_rao_bound(Sensor::Angle, &[mode], &t, sigma).unwrap();
    let nf = n as f64;
    let kay = (24.0 * sigma * sigma * fs * fs
        / ((2.0 * core::f64::consts::PI).powi(2) * a * a * nf * (nf * nf - 1.0)))
        .sqrt();
    assert!(
        (crb[0][0] / kay - 1.0).abs() < 0.03,
        "{} vs {kay}",
        crb[0][0]
    );
}

/// Two modes, 0.42 and 0.55 Hz, 20 s at 100 Hz, 2 % noise: `Auto` resolves both, each within
/// 4 standard errors, with no close-mode warning (0.13 Hz apart, 1/T = 0.05 Hz).
#[test]
fn two_modes_are_resolved_with_auto() {
    let spec = SyntheticRecord {
        modes: vec![
            DampedMode {
                frequency_hz: 0.42,
                damping_ratio: 0.02,
                amplitude: 2.0,
                phase_rad: 0.1,
            },
            DampedMode {
                frequency_hz: 0.55,
                damping_ratio: 0.03,
                amplitude: 1.2,
                phase_rad: 1.9,
            },
        ],
        ..record(0.0, 0.0, 20.0, 100.0, 0.04, 9)
    };
    let (t, y) = spec.generate();
    let opts = IdentifyOptions {
        modes: ModeCount::Auto,
        ..IdentifyOptions::default()
    };
    let id = identify(&t, &y, whole(&t), &opts).unwrap();
    assert_eq!(id.modes.len(), 2, "{:?}", id.modes);
    for (m, (f, z)) in id.modes.iter().zip([(0.42, 0.02), (0.55, 0.03)]) {
        assert!(
            (m.frequency_hz - f).abs() < 4.0 * m.frequency_hz_std,
            "{m:?}"
        );
        assert!(
            (m.damping_ratio - z).abs() < 4.0 * m.damping_ratio_std,
            "{m:?}"
        );
    }
    assert!(
        !id.warnings
            .iter()
            .any(|w| matches!(w, Warning::CloseModes { .. }))
    );
    // A single-mode fit of the same record warns about the second mode.
    let one = identify(&t, &y, whole(&t), &IdentifyOptions::default()).unwrap();
    assert!(
        one.warnings.iter().any(|w| matches!(
            w,
            Warning::SecondModeNearby { .. } | Warning::ColoredResidual { .. }
        )),
        "{:?}",
        one.warnings
    );
}

/// One cycle of 0.47 Hz (2.1 s): flagged unreliable with a few-cycles warning.
#[test]
fn single_cycle_record_is_flagged() {
    let (t, y) = record(0.47, 0.02, 2.1, 100.0, 0.03, 2).generate();
    let id = identify(&t, &y, whole(&t), &IdentifyOptions::default()).unwrap();
    assert!(!id.reliable());
    assert!(
        id.warnings
            .iter()
            .any(|w| matches!(w, Warning::FewCycles { .. }))
    );
}

/// Pure white noise: either no oscillation is found (an error) or whatever is fitted is
/// flagged unreliable — never a number presented as reliable. Checked over 20 seeds.
#[test]
fn pure_noise_is_never_reliable() {
    for seed in 0..20 {
        let mut rng = Rng::new(seed);
        let t: Vec<f64> = (0..1500).map(|i| f64::from(i) / 100.0).collect();
        let y: Vec<f64> = t.iter().map(|_| rng.normal()).collect();
        match identify(&t, &y, whole(&t), &IdentifyOptions::default()) {
            Err(e) => assert!(
                matches!(e, Error::NoOscillation { .. } | Error::TooFewModes { .. }),
                "{e}"
            ),
            Ok(id) => assert!(!id.reliable(), "seed {seed}: {:?}", id.modes),
        }
    }
}

/// Bad records are refused with the sample that is wrong.
#[test]
fn bad_records_are_refused() {
    let t: Vec<f64> = (0..100).map(|i| f64::from(i) * 0.1).collect();
    let mut y = vec![0.0; 100];
    y[7] = f64::NAN;
    let e = identify(&t, &y, whole(&t), &IdentifyOptions::default()).unwrap_err();
    assert!(matches!(e, Error::RecordNotFinite { sample: 7, .. }), "{e}");
    let mut t2 = t.clone();
    t2[50] = t2[49];
    let e = identify(&t2, &vec![0.0; 100], whole(&t), &IdentifyOptions::default()).unwrap_err();
    assert!(
        matches!(e, Error::RecordTimeNotIncreasing { sample: 50, .. }),
        "{e}"
    );
    let e = identify(&t[..5], &y[..5], [0.0, 0.4], &IdentifyOptions::default()).unwrap_err();
    assert!(matches!(e, Error::RecordTooShort { samples: 5, .. }), "{e}");
    let (t, y) = record(0.47, 0.02, 10.0, 50.0, 0.01, 1).generate();
    let e = identify(&t, &y, [20.0, 30.0], &IdentifyOptions::default()).unwrap_err();
    assert!(matches!(e, Error::WindowOutsideRecord { .. }), "{e}");
}

/// A record with a huge gap (40 samples 1 µs apart, then one at 10⁶ s) made the pencil's
/// uniform copy ask for 10¹² samples and abort: now it returns (any result or a named error),
/// with the uniform copy bounded by 16 samples per recorded one.
#[test]
fn a_huge_gap_does_not_abort() {
    let mut t: Vec<f64> = (0..40).map(|i| f64::from(i) * 1e-6).collect();
    let mut y: Vec<f64> = (0..40).map(|i| f64::from(i).sin()).collect();
    t.push(1e6);
    y.push(0.5);
    let (tb, yb, _, _) = pencil::uniform_blocks(&t, &y);
    assert!(
        tb.len() <= 160 && tb.len() == yb.len(),
        "{} blocks",
        tb.len()
    );
    let _ = identify(&t, &y, whole(&t), &IdentifyOptions::default());
}

/// A decay of 1e-300 (or 1e300) signal units made JᵀJ under- (over-)flow: ±inf intervals and
/// a NaN CRB were returned as a result. Now a named error outside [`SIGNAL_RANGE`]; inside it
/// (1e-140) the estimate and its interval are finite and ζ is recovered (noise-free, 1e-3).
#[test]
fn signal_scale_outside_the_representable_range_is_refused() {
    let t: Vec<f64> = (0..1000).map(|i| f64::from(i) * 0.01).collect();
    let decay = |scale: f64| -> Vec<f64> {
        t.iter()
            .map(|&x| scale * (-0.03 * 2.98 * x).exp() * (2.98 * x).cos())
            .collect()
    };
    for scale in [1e-300, 1e300] {
        let e = identify(&t, &decay(scale), whole(&t), &IdentifyOptions::default()).unwrap_err();
        assert!(matches!(e, Error::RecordSignalOutOfRange { .. }), "{e}");
    }
    let id = identify(&t, &decay(1e-140), whole(&t), &IdentifyOptions::default()).unwrap();
    let m = id.primary();
    assert!(m.frequency_hz_ci95.iter().all(|v| v.is_finite()), "{m:?}");
    assert!(
        m.frequency_hz_crb.is_finite() && m.damping_ratio_crb.is_finite(),
        "{m:?}"
    );
    // ζ = 0.03 × 2.98 / ω with ω ≈ 2.98 (ζω = 0.0894, ω_d = 2.98): ζ ≈ 0.02999.
    assert!((m.damping_ratio - 0.03).abs() < 1e-3, "{m:?}");
}

/// Outcome of the Monte-Carlo study (normalised errors z = (estimate − truth) / CRB).
#[derive(Debug)]
#[allow(dead_code)] // `records` is read by the Debug output of the failing assertion.
pub(crate) struct MonteCarlo {
    pub records: usize,
    pub frequency_mean_z: f64,
    pub frequency_std_z: f64,
    pub frequency_coverage: f64,
    pub damping_mean_z: f64,
    pub damping_std_z: f64,
    pub damping_coverage: f64,
}

/// The Monte-Carlo study: 0.47 Hz, ζ ∈ [0.01, 0.05], 10–20 s at 50–200 Hz, noise
/// 1–10 % of the amplitude, an offset and a drift, random phase; each estimate normalised by
/// the CRB at the truth (true noise level).
pub(crate) fn monte_carlo(records: usize, seed: u64) -> MonteCarlo {
    let mut rng = Rng::new(seed);
    let (mut zf, mut zz) = (Vec::new(), Vec::new());
    let (mut cover_f, mut cover_z) = (0usize, 0usize);
    for i in 0..records {
        let amplitude = 2.0;
        let mode = DampedMode {
            frequency_hz: 0.47,
            damping_ratio: rng.uniform_in(0.01, 0.05),
            amplitude,
            phase_rad: rng.uniform_in(-core::f64::consts::PI, core::f64::consts::PI),
        };
        let noise = amplitude * rng.uniform_in(0.01, 0.10);
        let spec = SyntheticRecord {
            modes: vec![mode],
            sensor: Sensor::Angle,
            duration_s: rng.uniform_in(10.0, 20.0),
            sample_rate_hz: rng.uniform_in(50.0, 200.0),
            jitter: 0.0,
            noise_std: noise,
            offset: amplitude * rng.uniform_in(-0.5, 0.5),
            drift: amplitude * rng.uniform_in(-0.02, 0.02),
            seed: seed.wrapping_mul(1000).wrapping_add(i as u64),
        };
        let (t, y) = spec.generate();
        let crb = cramer_rao_bound(Sensor::Angle, &[mode], &t, noise).unwrap()[0];
        let id = identify(&t, &y, whole(&t), &IdentifyOptions::default()).unwrap();
        let m = id.primary();
        zf.push((m.frequency_hz - mode.frequency_hz) / crb[0]);
        zz.push((m.damping_ratio - mode.damping_ratio) / crb[1]);
        let inside = |ci: [f64; 2], v: f64| ci[0] <= v && v <= ci[1];
        cover_f += usize::from(inside(m.frequency_hz_ci95, mode.frequency_hz));
        cover_z += usize::from(inside(m.damping_ratio_ci95, mode.damping_ratio));
    }
    let stats = |z: &[f64]| {
        let n = z.len() as f64;
        let mean = z.iter().sum::<f64>() / n;
        let std = (z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        (mean, std)
    };
    let (mf, sf) = stats(&zf);
    let (mz, sz) = stats(&zz);
    MonteCarlo {
        records,
        frequency_mean_z: mf,
        frequency_std_z: sf,
        frequency_coverage: cover_f as f64 / records as f64,
        damping_mean_z: mz,
        damping_std_z: sz,
        damping_coverage: cover_z as f64 / records as f64,
    }
}

/// The acceptance criteria on a small sample (40 records, fast in debug): spread within 1.5×
/// the CRB and |bias| < 0.5 standard deviations (the 0.2 criterion needs the full study: the
/// standard error of a 40-record mean is 0.16 σ).
#[test]
fn monte_carlo_small() {
    let mc = monte_carlo(40, 11);
    assert!(mc.frequency_std_z < 1.5 && mc.damping_std_z < 1.5, "{mc:?}");
    assert!(
        mc.frequency_mean_z.abs() < 0.5 * mc.frequency_std_z,
        "{mc:?}"
    );
    assert!(mc.damping_mean_z.abs() < 0.5 * mc.damping_std_z, "{mc:?}");
}

/// The full Monte-Carlo validation (600 records; run in release by `.ci/run`:
/// `cargo test --release -p cableride --lib identify::tests::monte_carlo_full -- --ignored`):
/// |bias| < 0.2 standard deviations, spread ≤ 1.5× the CRB, 95 % intervals covering the truth
/// in 93–97 % of records (binomial standard error at 600 records: 0.9 %).
#[test]
#[ignore = "600 records: run in release (see the doc comment)"]
fn monte_carlo_full() {
    let mc = monte_carlo(600, 2026);
    // The numbers for docs/validation.md (run with --nocapture).
    #[allow(clippy::print_stderr)]
    {
        eprintln!("{mc:?}");
    }
    assert!(
        mc.frequency_mean_z.abs() < 0.2 * mc.frequency_std_z,
        "{mc:?}"
    );
    assert!(mc.damping_mean_z.abs() < 0.2 * mc.damping_std_z, "{mc:?}");
    assert!(
        mc.frequency_std_z <= 1.5 && mc.damping_std_z <= 1.5,
        "{mc:?}"
    );
    for c in [mc.frequency_coverage, mc.damping_coverage] {
        assert!((0.93..=0.97).contains(&c), "{mc:?}");
    }
}

/// Colored (AR(1), ρ = 0.9) noise: the whiteness test fires, the Newey–West covariance is used,
/// and its standard error is not below the white-noise formula's (the CRB, here with the
/// second-difference noise floor, which colored noise makes small).
#[test]
fn colored_noise_is_detected() {
    let (t, clean) = record(0.47, 0.02, 20.0, 100.0, 0.0, 1).generate();
    let mut rng = Rng::new(8);
    let mut e = 0.0;
    let y: Vec<f64> = clean
        .iter()
        .map(|v| {
            e = 0.9 * e + 0.02 * rng.normal();
            v + e
        })
        .collect();
    let id = identify(&t, &y, whole(&t), &IdentifyOptions::default()).unwrap();
    assert!(
        id.warnings
            .iter()
            .any(|w| matches!(w, Warning::ColoredResidual { .. }))
    );
    assert_eq!(id.covariance, CovarianceMethod::NeweyWest);
    assert!(id.primary().frequency_hz_std >= id.primary().frequency_hz_crb);
}

/// The nonlinear rocking (the integrated Table 7 ride, ζ = 0.03): a pendulum's frequency falls
/// with amplitude as ω₀(1 − A²/16). Fitted over the large early decay (≈ 5° → 1.4°) the
/// frequency lies below the linear 0.4747 Hz, above ω₀(1 − A₀²/16), and the amplitude warning
/// fires; over the late decay (A < 1°) it is within 0.01 % of the linear frequency.
#[test]
fn amplitude_dependent_frequency_of_the_nonlinear_ride() {
    let mut s = crate::scenario::Scenario::default();
    s.robot.damping_ratio = 0.03;
    s.shaper.kind = "none".into();
    s.solver.sample_interval = 0.01;
    s.solver.residual_window_periods = 20.0;
    let resolved = s.resolve().unwrap();
    let linear = resolved.robot.natural_frequency_hz(resolved.robot.l_act);
    let r = resolved.simulate().unwrap();
    let ts = r.runs[0].series.as_ref().unwrap();
    let end = resolved.command.end_time();
    let deg: Vec<f64> = ts.theta.iter().map(|v| v.to_degrees()).collect();
    let opts = IdentifyOptions::default();
    let early = identify(&ts.time, &deg, [end, end + 15.0], &opts).unwrap();
    let a0 = early.primary().amplitude.to_radians();
    let f = early.primary().frequency_hz;
    assert!(
        f < linear && f > linear * (1.0 - a0 * a0 / 16.0),
        "{f} vs {linear}, A0 {a0}"
    );
    assert!(
        early
            .warnings
            .iter()
            .any(|w| matches!(w, Warning::AmplitudeDependentFrequency { .. })),
        "{:?}",
        early.warnings
    );
    let t_last = ts.time[ts.time.len() - 1];
    let late = identify(&ts.time, &deg, [end + 25.0, t_last], &opts).unwrap();
    assert!(late.primary().amplitude < 1.0, "{:?}", late.primary());
    assert!(
        (late.primary().frequency_hz / linear - 1.0).abs() < 1e-4,
        "{:?} vs {linear}",
        late.primary()
    );
    assert!(
        (late.primary().damping_ratio - 0.03).abs() < 1e-3,
        "{:?}",
        late.primary()
    );
}
