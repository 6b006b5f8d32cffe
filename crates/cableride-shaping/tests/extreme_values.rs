//! Property test over extreme values (issue 13): every public constructor and design entry of
//! the shaping crate, given 0, ±1e-300, ±1e308, NaN or ±inf in any argument (the others
//! ordinary), returns a named error or a finite result — never a panic, an abort or an endless
//! loop. Each property runs in a watchdog thread: a case that does not return within the
//! time limit fails the test instead of hanging it.

use cableride_shaping::analysis::{
    insensitivity, low_vibration_bands, max_residual_over_band, sensitivity_curve, validate_band,
};
use cableride_shaping::recommend::place_standard;
use cableride_shaping::si::si_design;
use cableride_shaping::si_general::si_general;
use cableride_shaping::streaming::taps;
use cableride_shaping::{
    AccelerationStep, Command, Impulse, Mode, Shaper, ShaperKind, ShapingError, recommend,
    shape_samples,
};
use proptest::prelude::*;
use std::time::{Duration, Instant};

/// The extreme values of the issue.
const EXTREMES: [f64; 9] = [
    0.0,
    1e-300,
    -1e-300,
    1e308,
    -1e308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -0.0,
];

/// Cases per property (each draws every argument; see `arg`).
const CASES: u32 = 256;
/// Longest one case may take (debug build; the slowest designs take ~0.1 s).
const CASE_LIMIT: Duration = Duration::from_secs(20);

/// An argument: an extreme value (half the draws) or an ordinary one near `typical`.
fn arg(typical: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(EXTREMES.to_vec()),
        (0.5f64..2.0).prop_map(move |k| typical * k),
    ]
}

fn finite(values: impl IntoIterator<Item = f64>) -> bool {
    values.into_iter().all(f64::is_finite)
}

fn finite_shaper(s: &Shaper) -> bool {
    finite(s.impulses().iter().flat_map(|i| [i.time_s, i.amplitude])) && s.duration().is_finite()
}

/// Runs `body` on a thread and fails if it does not finish within [`CASE_LIMIT`] per case.
fn with_watchdog(name: &'static str, body: impl FnOnce() + Send + 'static) {
    let start = Instant::now();
    let handle = std::thread::spawn(body);
    let limit = CASE_LIMIT * CASES;
    while !handle.is_finished() {
        assert!(
            start.elapsed() < limit,
            "{name}: still running after {limit:?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    if let Err(panic) = handle.join() {
        std::panic::resume_unwind(panic);
    }
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: CASES,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// The result is an error, or passes `ok`; a slow case fails.
fn check<T>(what: &str, start: Instant, r: Result<T, ShapingError>, ok: impl Fn(&T) -> bool) {
    assert!(
        start.elapsed() < CASE_LIMIT,
        "{what}: took {:?}",
        start.elapsed()
    );
    if let Ok(v) = &r {
        assert!(ok(v), "{what}: a non-finite result was returned as Ok");
    }
}

#[test]
fn mode_and_every_shaper_design() {
    with_watchdog("designs", || {
        proptest!(config(), |(f in arg(1.0), z in arg(0.05), v in arg(0.05), k in 0usize..9)| {
            let t = Instant::now();
            let mode = Mode::new(f, z);
            check("Mode::new", t, mode.clone(), |m| finite([m.frequency_hz(), m.damping(), m.damped_period()]));
            if let Ok(m) = mode {
                let kind = ShaperKind::ALL[k];
                check("Shaper::design", t, Shaper::design(kind, m, v), finite_shaper);
                check("Shaper::ei", t, Shaper::ei(m, v), finite_shaper);
                check("Mode::scaled", t, m.scaled(v), |s| s.frequency_hz().is_finite());
                let zv = Shaper::zv(m);
                check("try_time_scaled", t, zv.try_time_scaled(v), finite_shaper);
                check("insensitivity", t, insensitivity(&zv, m, v), |i| finite([i.low_ratio, i.high_ratio]));
                check("low_vibration_bands", t, low_vibration_bands(&zv, m, 0.05, v.abs().min(1e3)),
                    |b| b.iter().all(|i| finite([i.low_ratio, i.high_ratio])));
            }
        });
    });
}

#[test]
fn band_designs_and_analysis() {
    with_watchdog("band designs", || {
        proptest!(ProptestConfig { cases: CASES / 4, ..config() }, |(lo in arg(0.4), width in arg(0.2), z in arg(0.02), v in arg(0.05), k in 0usize..9)| {
            let t = Instant::now();
            let hi = lo + width;
            let _ = validate_band(lo, hi);
            check("si_design", t, si_design(lo, hi, z, v), |d| finite_shaper(&d.shaper) && d.max_residual_vibration.is_finite());
            check("si_general", t, si_general(lo, hi, z, v), |d| finite_shaper(&d.shaper));
            check("Shaper::si", t, Shaper::si(lo, hi, z, v), finite_shaper);
            check("recommend", t, recommend(lo, hi, z, v), |c| c.iter().all(|c| finite_shaper(&c.shaper) && c.duration_s.is_finite()));
            check("place_standard", t, place_standard(ShaperKind::ALL[k], lo, hi, z, v), |c| finite_shaper(&c.shaper));
            let zv = Shaper::zv(Mode::new(0.5, 0.0).unwrap());
            check("sensitivity_curve", t, sensitivity_curve(&zv, z, lo, hi, 64), |c| finite(c.residual_vibration.iter().copied().chain(c.frequency_hz.iter().copied())));
            check("max_residual_over_band", t, max_residual_over_band(&zv, z, lo, hi), |w| finite([w.residual_vibration, w.frequency_hz]));
        });
    });
}

#[test]
fn commands_impulses_and_streaming() {
    with_watchdog("commands", || {
        proptest!(config(), |(d in arg(3.0), vmax in arg(0.3), a in arg(1.0), delay in arg(2.0), t0 in arg(0.5), amp in arg(0.5), dt in arg(0.01))| {
            let t = Instant::now();
            let c = Command::bang_coast_bang(d, vmax, a);
            check("bang_coast_bang", t, c.clone(), |c| {
                let end = c.end_time();
                // A built move reaches its distance and rests there (issue 13, item 6).
                end.is_finite() && (c.position(end) - d).abs() <= 1e-6 * d && c.velocity(end).abs() <= 1e-6 * vmax
            });
            if let Ok(c) = &c {
                check("delayed", t, c.delayed(delay), |c| c.end_time().is_finite());
            }
            let steps = vec![
                AccelerationStep { time_s: 0.0, delta_acceleration: a },
                AccelerationStep { time_s: t0, delta_acceleration: -a },
            ];
            check("from_steps", t, Command::from_steps(steps), |c| finite(c.steps().iter().flat_map(|s| [s.time_s, s.delta_acceleration])));
            let impulses = vec![
                Impulse { time_s: 0.0, amplitude: amp },
                Impulse { time_s: t0, amplitude: 1.0 - amp },
            ];
            let shaper = Shaper::from_impulses(impulses);
            check("from_impulses", t, shaper.clone(), finite_shaper);
            if let Ok(s) = &shaper {
                check("taps", t, taps(s, dt), |taps| !taps.is_empty());
                let input = [0.0, 1.0, 1.0, 1.0];
                check("shape_samples", t, shape_samples(s, dt, &input), |out| finite(out.iter().copied()));
            }
        });
    });
}
