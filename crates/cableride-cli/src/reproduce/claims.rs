//! The thesis's claims, figure by figure: each number with where the thesis states it, the
//! tolerance we hold it to, and the qualitative finding it supports. The figure generators
//! (ch2.rs, ch3.rs) pass in our numbers from this run; [`super::verdict`] turns the checks
//! into verdicts.
//!
//! Tolerances follow one rule where the thesis prints a number: half a unit of its last
//! printed digit (0.005 m → ±0.0005 m, "≈ 11 s" → ±0.5 s, 0.47 Hz → ±0.005 Hz). Where the
//! thesis only plots a curve, the tolerance is 5 % (reading a value off a plot). "Zero" read
//! off the thesis's rocking plots (axes of 20–40°) is ±0.1°, half a percent of a 20° axis.
//! Inputs the command generator must reproduce exactly (Table 7's 1 m/s², 0.3 m/s) are held
//! to 10⁻⁶. Section numbers refer to the thesis ("Modeling and control of cable riding
//! robots"); docs/validation.md explains each departure.

use super::verdict::{Assessment, Check, Finding, Tolerance};

/// The chapter II acceptance threshold for %RMSE (eq. 20) between the two spring-mass model
/// and the beam: "less than 0.5 %" (§2.3.1).
pub const ACCEPTED_RMSE_PERCENT: f64 = 0.5;

/// "Much smaller" in the thesis's words ("much greater", "much lower", "very low"), made a
/// number: at most a quarter of the quantity it is compared with.
pub const MUCH_SMALLER: f64 = 0.25;

/// Tolerance of a rocking amplitude the thesis reads as zero off its plots, deg.
pub const ZERO_DEG: f64 = 0.1;

/// Tolerance of a value read off a plot (the thesis prints no number), relative.
pub const PLOT_READING: f64 = 0.05;

/// Tolerance of a command input the generator reproduces exactly (Table 7), absolute.
pub const EXACT_INPUT: f64 = 1e-6;

/// Thesis Table 5 (§2.3.1): RMSE two spring-mass vs beam, m, with its half-last-digit
/// tolerance, at 0.3, 0.38, 0.43 m/s.
pub const TABLE5: [(f64, f64, f64); 3] = [
    (0.3, 0.0037, 0.00005),
    (0.38, 0.005, 0.0005),
    (0.43, 0.005, 0.0005),
];

/// Distances (m) at which the thesis shows low unshaped residual at 0.3 m/s (Figs. 58, 60,
/// §3.4.1).
pub const THESIS_LOW_RESIDUAL_M: [f64; 2] = [2.52, 3.17];

/// Distances (m) at which the thesis shows high unshaped residual at 0.3 m/s (Figs. 57, 59).
pub const THESIS_HIGH_RESIDUAL_M: [f64; 2] = [2.0, 2.78];

/// x of the smallest y (NaN when empty).
fn argmin(x: &[f64], y: &[f64]) -> f64 {
    x.iter()
        .zip(y)
        .fold((f64::NAN, f64::INFINITY), |(bx, by), (&xi, &yi)| {
            if yi < by { (xi, yi) } else { (bx, by) }
        })
        .0
}

/// The curve is lowest at mid-span (within one 0.01 grid step) and higher at both ends.
fn lowest_at_mid_span(x: &[f64], f: &[f64]) -> bool {
    let (Some(first), Some(last)) = (f.first(), f.last()) else {
        return false;
    };
    let low = f.iter().copied().fold(f64::INFINITY, f64::min);
    (argmin(x, f) - 0.5).abs() <= 0.01 + 1e-9 && *first > low && *last > low
}

/// Fig. 22: two spring-mass frequency along the Table 1 span. The thesis prints no value; its
/// curve is eqs. 15–16 as printed (`published`), against which our corrected model
/// (`corrected`) is held to plot-reading precision.
pub fn fig22(x: &[f64], published: &[f64], corrected: &[f64]) -> Assessment {
    let mid = x.iter().position(|v| (v - 0.5).abs() < 1e-9);
    let at_mid = |f: &[f64]| mid.and_then(|i| f.get(i)).copied().unwrap_or(f64::NAN);
    Assessment::Checked(vec![
        Check::value(
            "f(X = 0.5), corrected model vs eqs. 15–16 as printed",
            "Fig. 22, §2.2 (values only plotted; eqs. 15–16 with Table 1 evaluated as printed)",
            "Hz",
            at_mid(published),
            Tolerance::Relative(PLOT_READING),
            at_mid(corrected),
        )
        .or_finding(Finding::new(
            "both curves lowest at mid-span and rising towards X = 0.2 and 0.8",
            lowest_at_mid_span(x, published) && lowest_at_mid_span(x, corrected),
        )),
    ])
}

/// Fig. 23: the frequency maps of the seven Table 2 sets (eqs. 15–16 as printed).
pub fn fig23(x: &[f64], maps: &[Vec<f64>]) -> Assessment {
    let lowest = maps.iter().filter(|f| lowest_at_mid_span(x, f)).count();
    Assessment::Checked(vec![Check::words(
        "shape of the seven frequency maps",
        "Fig. 23, §2.2 (values only plotted)",
        Finding::new(
            format!(
                "every set's map lowest at mid-span and rising towards X = 0.2 and 0.8 \
                 ({lowest} of {} sets)",
                maps.len()
            ),
            !maps.is_empty() && lowest == maps.len(),
        ),
    )])
}

/// Fig. 25: the path of the load (`peak_*` in m, `residual_*` semi-amplitudes in m).
pub fn fig25(
    peak_published: f64,
    peak_corrected: f64,
    residual_published: f64,
    residual_corrected: f64,
) -> Assessment {
    let smooth = |residual: f64, peak: f64| residual < 0.01 * peak;
    Assessment::Checked(vec![
        Check::value(
            "peak deflection under the load, corrected vs as printed",
            "Fig. 25, §2.3 (values only plotted; the model as printed evaluated)",
            "mm",
            1e3 * peak_published,
            Tolerance::Relative(PLOT_READING),
            1e3 * peak_corrected,
        )
        .or_finding(Finding::new(
            format!(
                "the load traces a smooth line in both models: residual after the stop below \
                 1 % of the peak deflection (ours {:.2} µm, {:.2} µm)",
                1e6 * residual_published,
                1e6 * residual_corrected
            ),
            smooth(residual_published, peak_published)
                && smooth(residual_corrected, peak_corrected),
        )),
    ])
}

/// The "negligible" finding of every beam comparison: %RMSE (eq. 20) below 0.5 %.
fn negligible_rmse(percent: f64) -> Finding {
    Finding::below(
        format!("%RMSE (eq. 20) below {ACCEPTED_RMSE_PERCENT} % (ours {percent:.3} %)"),
        percent,
        ACCEPTED_RMSE_PERCENT,
    )
}

/// Figs. 27–29: RMSE two spring-mass vs the corrected beam (m) and as % of span.
pub fn beam_rmse(speed: f64, rmse: f64, percent: f64) -> Assessment {
    let quantity = format!("RMSE two spring-mass vs beam at {speed} m/s");
    let Some(&(_, thesis, tolerance)) = TABLE5.iter().find(|(v, _, _)| (v - speed).abs() < 1e-12)
    else {
        // Table 5 has no number at this speed: nothing to agree with, and no finding may stand
        // in for the missing claim (a NaN thesis value never agrees).
        return Assessment::Checked(vec![Check::value(
            quantity,
            "Table 5 (no entry at this speed)",
            "m",
            f64::NAN,
            Tolerance::Absolute(0.0),
            rmse,
        )]);
    };
    Assessment::Checked(vec![
        Check::value(
            quantity,
            "Table 5, §2.3.1",
            "m",
            thesis,
            Tolerance::Absolute(tolerance),
            rmse,
        )
        .or_finding(negligible_rmse(percent)),
    ])
}

/// Fig. 30: %RMSE over speed × span; `grid[speed][span]` in %.
pub fn fig30(grid: &[Vec<f64>]) -> Assessment {
    let all: Vec<f64> = grid.iter().flatten().copied().collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let rises_with_span = grid.iter().all(|row| row.windows(2).all(|w| w[1] > w[0]));
    // Span columns (0-based) where a faster speed gives a lower %RMSE.
    let falls_with_speed: Vec<usize> = (0..grid.first().map_or(0, Vec::len))
        .filter(|&i| grid.windows(2).any(|rows| rows[1][i] <= rows[0][i]))
        .collect();
    // Half the last printed digit of 0.0027 % and 0.46 %.
    let range_end = |what: &str, thesis: f64, tolerance: f64, ours: f64| {
        Check::value(
            format!("{what} %RMSE (eq. 20) over 0.3–0.43 m/s, 131–472 m"),
            "Fig. 30, §2.3.1",
            "%",
            thesis,
            Tolerance::Absolute(tolerance),
            ours,
        )
        .or_finding(negligible_rmse(hi))
    };
    Assessment::Checked(vec![
        range_end("smallest", 0.0027, 0.00005, lo),
        range_end("largest", 0.46, 0.005, hi),
        Check::words(
            "%RMSE against span",
            "Fig. 30, §2.3.1 (\"increases with increase in velocity and length of span\")",
            Finding::new(
                "rises with span at every speed",
                !all.is_empty() && rises_with_span,
            ),
        ),
        Check::words(
            "%RMSE against speed",
            "Fig. 30, §2.3.1 (\"increases with increase in velocity and length of span\")",
            Finding::new(
                format!(
                    "rises with speed at every span ({} of {} span columns do not)",
                    falls_with_speed.len(),
                    grid.first().map_or(0, Vec::len)
                ),
                !all.is_empty() && falls_with_speed.is_empty(),
            ),
        ),
    ])
}

/// Figs. 32–35: the last metres before the clamp. `residual_m`: semi-amplitude of the
/// deflection after the load stops (two spring-mass as printed), m; `beam`: for Fig. 32,
/// RMSE vs the corrected beam (m) and as % of span.
pub fn acrobatic(residual_m: f64, beam: Option<(f64, f64)>) -> Assessment {
    let mut checks = vec![
        Check::at_most(
            "vibration: residual semi-amplitude of the deflection after the load stops",
            "Figs. 32–35, §2.4 (\"the vibration amplitude is less than 0.1mm\")",
            "mm",
            0.1,
            1e3 * residual_m,
        )
        .or_finding(Finding::below(
            "vibration below 1 mm, the §2.4 maximum over all spans",
            1e3 * residual_m,
            1.0,
        )),
    ];
    if let Some((rmse, percent)) = beam {
        checks.push(
            Check::value(
                "RMSE two spring-mass vs beam, 2 m at 0.38 m/s",
                "Fig. 32, §2.4",
                "m",
                0.00076,
                Tolerance::Absolute(0.000005),
                rmse,
            )
            .or_finding(negligible_rmse(percent)),
        );
    }
    Assessment::Checked(checks)
}

/// Figs. 36–37: RMSE vs the corrected beam over span × distance, largest value in m and %.
pub fn rmse_surface(max_rmse: f64, max_percent: f64) -> Assessment {
    Assessment::Checked(vec![
        Check::at_most(
            "largest RMSE two spring-mass vs beam",
            "Figs. 36–37, §2.4 (\"less than 0.015m for all cases\")",
            "m",
            0.015,
            max_rmse,
        )
        .or_finding(negligible_rmse(max_percent)),
        Check::at_most(
            "largest %RMSE (eq. 20)",
            "Figs. 36–37, §2.4 (\"less than 0.003%\")",
            "%",
            0.003,
            max_percent,
        )
        .or_finding(negligible_rmse(max_percent)),
    ])
}

/// An input of Table 7 the command must reproduce exactly.
fn exact_input(quantity: &str, unit: &'static str, thesis: f64, ours: f64) -> Check {
    Check::value(
        quantity,
        "Table 7, §3.3",
        unit,
        thesis,
        Tolerance::Absolute(EXACT_INPUT),
        ours,
    )
}

/// Fig. 47: peak |command acceleration|, m/s².
pub fn fig47(peak_acceleration: f64) -> Assessment {
    Assessment::Checked(vec![exact_input(
        "pulse height |ā_max|",
        "m/s²",
        1.0,
        peak_acceleration,
    )])
}

/// Fig. 48: peak command velocity, m/s.
pub fn fig48(peak_velocity: f64) -> Assessment {
    Assessment::Checked(vec![exact_input(
        "coast velocity |v̄_max|",
        "m/s",
        0.3,
        peak_velocity,
    )])
}

/// Figs. 49–50: peaks of the pivot acceleration's horizontal and vertical components, m/s².
pub fn pivot_components(peak_x: f64, peak_y: f64) -> Assessment {
    let ratio = peak_y / peak_x;
    Assessment::Checked(vec![Check::words(
        "horizontal vs vertical pivot acceleration",
        "Figs. 49–50, §3.3 (\"horizontal component … much greater than vertical\")",
        Finding::below(
            format!("peak |Ÿ| at most {MUCH_SMALLER} of peak |Ẍ| (ours {ratio:.3})"),
            ratio,
            MUCH_SMALLER,
        ),
    )])
}

/// The ZV-shaped residual read as zero (deg); `source` says where the thesis says so.
fn zero_residual(source: &str, ours_deg: f64) -> Check {
    Check::value(
        "ZV-shaped residual semi-amplitude",
        source,
        "deg",
        0.0,
        Tolerance::Absolute(ZERO_DEG),
        ours_deg,
    )
}

/// Fig. 51: linearised rocking frequency (Hz) and the unshaped residual (deg).
pub fn fig51(frequency_hz: f64, residual_deg: f64) -> Assessment {
    Assessment::Checked(vec![
        Check::value(
            "rocking natural frequency, Table 7 robot",
            "§3.3 (\"a natural frequency of 0.47Hz\")",
            "Hz",
            0.47,
            Tolerance::Absolute(0.005),
            frequency_hz,
        ),
        Check::words(
            "rocking left by the unshaped command",
            "Fig. 51, §3.3",
            Finding::above(
                format!(
                    "residual semi-amplitude visible on the plot, above {ZERO_DEG}° (ours \
                     {residual_deg:.3}°)"
                ),
                residual_deg,
                ZERO_DEG,
            ),
        ),
    ])
}

/// Fig. 52: time of the ZV shaper's second impulse, s.
pub fn fig52(second_impulse_s: f64) -> Assessment {
    Assessment::Checked(vec![Check::value(
        "ZV second impulse time t₂",
        "eq. 45, §3.4",
        "s",
        1.05,
        Tolerance::Absolute(0.005),
        second_impulse_s,
    )])
}

/// Fig. 53: time penalty of the ZV-shaped command, s.
pub fn fig53(penalty_s: f64) -> Assessment {
    Assessment::Checked(vec![Check::value(
        "time penalty of the ZV-shaped command",
        "§3.4 (\"increased by approximately 1s (12s – 11s)\")",
        "s",
        1.0,
        Tolerance::Absolute(0.5),
        penalty_s,
    )])
}

/// Transient peak and residual semi-amplitude of one run, deg.
#[derive(Debug, Clone, Copy)]
pub struct Rocking {
    /// Largest |θ − θ_eq| while the command runs, deg.
    pub transient_deg: f64,
    /// Residual semi-amplitude, deg.
    pub residual_deg: f64,
}

/// The shaped run reduces both the transient and the residual of the unshaped one.
fn zv_reduces(source: &str, unshaped: Rocking, shaped: Rocking) -> Check {
    Check::words(
        "ZV reduces transient and residual rocking",
        source,
        Finding::new(
            format!(
                "shaped transient below unshaped ({:.2}° < {:.2}°) and shaped residual below \
                 unshaped ({:.3}° < {:.3}°)",
                shaped.transient_deg,
                unshaped.transient_deg,
                shaped.residual_deg,
                unshaped.residual_deg
            ),
            shaped.transient_deg < unshaped.transient_deg
                && shaped.residual_deg < unshaped.residual_deg,
        ),
    )
}

/// Fig. 54: end times of the unshaped and shaped commands (s, from t = 0 of the plot) and the
/// rocking of both runs.
pub fn fig54(
    unshaped_end_s: f64,
    shaped_end_s: f64,
    unshaped: Rocking,
    shaped: Rocking,
) -> Assessment {
    let later = shaped_end_s - unshaped_end_s;
    let end = |what: &str, thesis: f64, ours: f64| {
        Check::value(
            format!("end of the {what} command"),
            "Fig. 54, §3.4 (\"approximately 11s\", \"approximately 12s\")",
            "s",
            thesis,
            Tolerance::Absolute(0.5),
            ours,
        )
        .or_finding(Finding::new(
            format!("the shaped command ends 1 ± 0.5 s after the unshaped one (ours {later:.3} s)"),
            (later - 1.0).abs() <= 0.5,
        ))
    };
    Assessment::Checked(vec![
        end("unshaped", 11.0, unshaped_end_s),
        end("ZV-shaped", 12.0, shaped_end_s),
        zv_reduces("Fig. 54, §3.4", unshaped, shaped),
    ])
}

/// Figs. 57–60: one move distance at 0.3 m/s, unshaped and ZV-shaped.
pub fn distance_ride(distance_m: f64, unshaped: Rocking, shaped: Rocking) -> Assessment {
    let mut checks = vec![zero_residual(
        "Figs. 57–60, §3.4.1 (\"no residual vibration\")",
        shaped.residual_deg,
    )];
    if (distance_m - 2.0).abs() < 1e-9 {
        checks.push(
            Check::value(
                "ZV-shaped transient amplitude",
                "Fig. 57, §3.4.1 (\"of amplitude 2 degrees\")",
                "deg",
                2.0,
                Tolerance::Absolute(0.5),
                shaped.transient_deg,
            )
            .or_finding(Finding::below(
                format!(
                    "the ZV-shaped transient is smaller than the unshaped one ({:.2}° < {:.2}°)",
                    shaped.transient_deg, unshaped.transient_deg
                ),
                shaped.transient_deg,
                unshaped.transient_deg,
            )),
        );
    }
    Assessment::Checked(checks)
}

/// y at the grid point nearest to `at` (NaN for an empty grid).
fn at_distance(x: &[f64], y: &[f64], at: f64) -> f64 {
    x.iter()
        .zip(y)
        .fold((f64::INFINITY, f64::NAN), |(bd, by), (&xi, &yi)| {
            if (xi - at).abs() < bd {
                ((xi - at).abs(), yi)
            } else {
                (bd, by)
            }
        })
        .1
}

/// The spacing of destructive-interference distances (local minima of the unshaped residual)
/// over the window [lo, hi], m: the smallest gap between consecutive minima, or, with one
/// minimum, a lower bound (its larger distance to a window end; the next lies outside).
fn minima_spacing(minima: &[f64], lo: f64, hi: f64) -> f64 {
    match minima {
        [] => hi - lo,
        [m] => (m - lo).max(hi - m),
        _ => minima
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min),
    }
}

/// Figs. 61–64: unshaped and ZV residual (deg) against distance `d` (m) at `speed`;
/// `minima`: our local minima of the unshaped residual, m.
pub fn residual_vs_distance(
    speed: f64,
    d: &[f64],
    unshaped: &[f64],
    max_zv_deg: f64,
    minima: &[f64],
) -> Assessment {
    let source = if speed == 0.3 {
        "Fig. 61, §3.4.1 (\"reduced the residual rocking oscillations to zero\")"
    } else {
        "Figs. 62–64, §3.4.1 (\"the shaped amplitude is zero\")"
    };
    let mut checks = vec![zero_residual(source, max_zv_deg)];
    let (lo, hi) = (
        d.first().copied().unwrap_or(f64::NAN),
        d.last().copied().unwrap_or(f64::NAN),
    );
    if speed == 0.3 {
        for t in THESIS_LOW_RESIDUAL_M {
            let nearest = minima
                .iter()
                .copied()
                .min_by(|a, b| (a - t).abs().total_cmp(&(b - t).abs()))
                .unwrap_or(f64::NAN);
            checks.push(
                Check::value(
                    format!("distance of low unshaped residual near {t} m"),
                    "Figs. 58, 60, §3.4.1",
                    "m",
                    t,
                    // The thesis prints 0.01 m; our grid step is 0.01 m.
                    Tolerance::Absolute(0.02),
                    nearest,
                )
                .or_finding(Finding::new(
                    "a local minimum within ±0.05 m",
                    (nearest - t).abs() <= 0.05,
                )),
            );
        }
        let high = THESIS_HIGH_RESIDUAL_M.map(|t| at_distance(d, unshaped, t));
        let low = THESIS_LOW_RESIDUAL_M.map(|t| at_distance(d, unshaped, t));
        let min_high = high.iter().copied().fold(f64::INFINITY, f64::min);
        let max_low = low.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        checks.push(Check::words(
            "high and low unshaped residual distances",
            "Figs. 57–61, §3.4.1",
            Finding::above(
                format!(
                    "residual at 2 and 2.78 m ({:.2}°, {:.2}°) above that at 2.52 and 3.17 m \
                     ({:.3}°, {:.3}°)",
                    high[0], high[1], low[0], low[1]
                ),
                min_high,
                max_low,
            ),
        ));
    } else {
        let thesis_spacing = THESIS_LOW_RESIDUAL_M[1] - THESIS_LOW_RESIDUAL_M[0];
        let spacing = minima_spacing(minima, lo, hi);
        checks.push(Check::words(
            "spacing of destructive interference",
            "Figs. 62–64, §3.4.1 (\"destructive interference takes place at greater interval\")",
            Finding::above(
                format!(
                    "minima spaced wider than the thesis's {thesis_spacing:.2} m at 0.3 m/s \
                     (ours {spacing:.2} m)"
                ),
                spacing,
                thesis_spacing,
            ),
        ));
    }
    Assessment::Checked(checks)
}

/// Fig. 65: largest unshaped residual semi-amplitude at 0.3 and 0.6 m/s and the largest ZV
/// residual, deg. The thesis's 20° and 39° are compared with our peak-to-peak (2 × the
/// semi-amplitude): its 20° matches that reading and not the semi-amplitude (docs/validation.md,
/// Chapter III; docs/conventions.md).
pub fn fig65(max_03_deg: f64, max_06_deg: f64, max_zv_deg: f64) -> Assessment {
    let grows = Finding::above(
        format!(
            "the largest unshaped residual grows with velocity ({max_03_deg:.2}° at 0.3 m/s, \
             {max_06_deg:.2}° at 0.6 m/s, semi-amplitudes)"
        ),
        max_06_deg,
        max_03_deg,
    );
    let largest = |v: f64, thesis: f64, semi: f64| {
        Check::value(
            format!("largest unshaped residual at {v} m/s, peak-to-peak"),
            "Fig. 65, §3.4.1 (\"reaches to 20 degrees\", \"to 39 degrees\")",
            "deg",
            thesis,
            Tolerance::Absolute(0.5),
            2.0 * semi,
        )
        .or_finding(grows.clone())
    };
    Assessment::Checked(vec![
        largest(0.3, 20.0, max_03_deg),
        largest(0.6, 39.0, max_06_deg),
        zero_residual(
            "Fig. 65, §3.4.1 (\"the residual vibration is zero\")",
            max_zv_deg,
        ),
    ])
}

/// Fig. 66: the transition phase. `transition_peak_deg`: largest |θ − θ_eq| of the unshaped
/// run before the ride starts.
pub fn fig66(transition_peak_deg: f64, unshaped: Rocking, shaped: Rocking) -> Assessment {
    Assessment::Checked(vec![
        Check::words(
            "rocking during the transition phase",
            "Fig. 66, §3.4.2 (\"much lower than that caused during riding phase\")",
            Finding::below(
                format!(
                    "largest |θ − θ_eq| before the ride starts at most {MUCH_SMALLER} of the \
                     unshaped riding transient ({transition_peak_deg:.3}° vs {:.2}°)",
                    unshaped.transient_deg
                ),
                transition_peak_deg,
                MUCH_SMALLER * unshaped.transient_deg,
            ),
        ),
        zv_reduces("Fig. 66, §3.4.2", unshaped, shaped),
    ])
}

/// Fig. 67: the lowering phase. The ZV-shaped ride leaves almost no rocking, so its residual
/// after the lowering is what the lowering causes.
pub fn fig67(unshaped: Rocking, shaped: Rocking) -> Assessment {
    Assessment::Checked(vec![Check::words(
        "rocking caused by the lowering phase",
        "Fig. 67, §3.4.3 (\"significantly lower than oscillations during riding\")",
        Finding::below(
            format!(
                "ZV-shaped residual after the lowering at most {MUCH_SMALLER} of the unshaped \
                 riding transient ({:.3}° vs {:.2}°)",
                shaped.residual_deg, unshaped.transient_deg
            ),
            shaped.residual_deg,
            MUCH_SMALLER * unshaped.transient_deg,
        ),
    )])
}

/// Fig. 68: residuals (deg) of the 28 rides, unshaped and ZV, in the same order.
pub fn fig68(unshaped: &[f64], zv: &[f64]) -> Assessment {
    let max_zv = zv.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let larger =
        unshaped.len() == zv.len() && !zv.is_empty() && unshaped.iter().zip(zv).all(|(u, z)| u > z);
    Assessment::Checked(vec![
        zero_residual(
            "Fig. 68, §3.4.3 (\"zero residual vibration for all\")",
            max_zv,
        ),
        Check::words(
            "unshaped vs shaped for every set and speed",
            "Fig. 68, §3.4.3 (\"greater for all cable spans\")",
            Finding::new(
                format!(
                    "unshaped residual above the ZV one in all {} rides",
                    zv.len()
                ),
                larger,
            ),
        ),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reproduce::Verdict;

    // The thesis numbers come from the constants above (each cited); the other inputs are
    // chosen on either side of a tolerance or a finding's limit.

    #[test]
    fn table5_at_the_thesis_value_agrees_and_a_metre_size_rmse_does_not() {
        // Thesis Table 5: 0.005 m at 0.38 m/s (±0.0005 m); %RMSE = 100 · RMSE / 131 m.
        let v = |rmse: f64| beam_rmse(0.38, rmse, 100.0 * rmse / 131.0).verdict();
        assert_eq!(v(0.005), Verdict::Agrees);
        assert_eq!(v(0.0054), Verdict::Agrees);
        // Outside the printed precision, still far below 0.5 % of the span.
        assert_eq!(v(0.0056), Verdict::SameFinding);
        // Our corrected beam's order of size (physics: a 131 m rod sags metres).
        assert_eq!(v(30.5), Verdict::DoesNotReproduce);
        // A speed the thesis gives no number for does not reproduce, even with a small RMSE.
        assert_eq!(
            beam_rmse(0.5, 0.005, 0.004).verdict(),
            Verdict::DoesNotReproduce
        );
    }

    /// An unshaped residual curve |cos| with zeros at `zeros` (m) on the 2–3.5 m grid of
    /// Fig. 61, and its local minima.
    fn curve(zeros: [f64; 2]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let d: Vec<f64> = (0..=150).map(|i| 2.0 + 0.01 * f64::from(i)).collect();
        let spacing = zeros[1] - zeros[0];
        let y: Vec<f64> = d
            .iter()
            .map(|x| {
                10.0 * (std::f64::consts::PI * (x - zeros[0]) / spacing
                    + 0.5 * std::f64::consts::PI)
                    .cos()
                    .abs()
            })
            .collect();
        let minima = (1..y.len() - 1)
            .filter(|&i| y[i] < y[i - 1] && y[i] <= y[i + 1])
            .map(|i| d[i])
            .collect();
        (d, y, minima)
    }

    #[test]
    fn fig61_minima_positions_decide_the_verdict() {
        let v = |zeros, zv| {
            let (d, y, m) = curve(zeros);
            residual_vs_distance(0.3, &d, &y, zv, &m).verdict()
        };
        // At the thesis's distances (Figs. 58, 60).
        assert_eq!(v([2.52, 3.17], 0.002), Verdict::Agrees);
        // 0.03 m off: outside ±0.02 m, inside ±0.05 m.
        assert_eq!(v([2.55, 3.20], 0.002), Verdict::SameFinding);
        // 0.2 m off: the low/high ordering and the positions fail.
        assert_eq!(v([2.72, 3.37], 0.002), Verdict::DoesNotReproduce);
        // A ZV residual above the 0.1° read-off zero does not reproduce "zero".
        assert_eq!(v([2.52, 3.17], 0.15), Verdict::DoesNotReproduce);
    }

    #[test]
    fn minima_spacing_with_none_one_and_several() {
        assert!((minima_spacing(&[], 2.0, 3.5) - 1.5).abs() < 1e-12);
        // One minimum at 2.53 m: the next one lies beyond 3.5 m, at least 0.97 m away.
        assert!((minima_spacing(&[2.53], 2.0, 3.5) - 0.97).abs() < 1e-12);
        assert!((minima_spacing(&[2.1, 2.9, 3.4], 2.0, 3.5) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn fig30_trend_fails_when_a_faster_speed_gives_less() {
        // Two speeds × two spans, in %; the thesis's range 0.0027–0.46 % (Fig. 30).
        let rising = vec![vec![0.0027, 0.2], vec![0.01, 0.46]];
        assert_eq!(fig30(&rising).verdict(), Verdict::Agrees);
        let falling = vec![vec![0.0027, 0.46], vec![0.01, 0.2]];
        assert_eq!(fig30(&falling).verdict(), Verdict::DoesNotReproduce);
    }

    #[test]
    fn fig65_compares_peak_to_peak_with_the_thesis() {
        // Thesis §3.4.1: 20° at 0.3 m/s, 39° at 0.6 m/s (±0.5°), read as peak-to-peak.
        assert_eq!(fig65(10.0, 19.5, 0.02).verdict(), Verdict::Agrees);
        // 0.3 m/s matches, 0.6 m/s is 3° short, the residual still grows with speed.
        assert_eq!(fig65(10.0, 18.0, 0.02).verdict(), Verdict::SameFinding);
        // Not growing with speed.
        assert_eq!(fig65(10.0, 9.0, 0.02).verdict(), Verdict::DoesNotReproduce);
    }

    #[test]
    fn fig57_transient_edge() {
        // Thesis Fig. 57: shaped transient "2 degrees" (±0.5°).
        let rock = |t, r| Rocking {
            transient_deg: t,
            residual_deg: r,
        };
        let v = |t| distance_ride(2.0, rock(5.0, 4.9), rock(t, 0.002)).verdict();
        assert_eq!(v(2.49), Verdict::Agrees);
        assert_eq!(v(2.51), Verdict::SameFinding);
        assert_eq!(v(5.1), Verdict::DoesNotReproduce);
    }
}
