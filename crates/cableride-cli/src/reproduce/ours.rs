//! Beyond the thesis (its future work): robust shapers for an uncertain rocking frequency.

use super::ch3::{TABLE7_RIDE, scenario};
use super::{Assessment, Figure, Generator, Plot};
use crate::output::plot::{LinePlot, Series};
use crate::output::table::Table;
use cableride::robot::simulate_ride;
use cableride_shaping::analysis::sensitivity_curve;
use cableride_shaping::{Mode, Shaper};

/// Half-width of the uncertain band the robust shapers are designed for (±15 %).
const BAND: f64 = 0.15;
/// Vibration tolerance of the EI and SI shapers.
const V_TOL: f64 = 0.05;

pub(super) fn figures() -> Vec<(&'static str, &'static [&'static str], Generator)> {
    vec![
        (
            "shaper-sensitivity",
            &["ours", "shaping"],
            shaper_sensitivity,
        ),
        ("frequency-error", &["ours", "shaping"], frequency_error),
    ]
}

/// The robot's own linearised frequency (Table 7), Hz, and the shapers compared.
fn shapers() -> anyhow::Result<(f64, Vec<(&'static str, Shaper)>)> {
    let (s, _) = scenario(TABLE7_RIDE, &[])?;
    let resolved = s.resolve()?;
    let f0 = resolved.shaper_mode.frequency_hz();
    let mode = Mode::new(f0, 0.0)?;
    let si = Shaper::si(f0 * (1.0 - BAND), f0 * (1.0 + BAND), 0.0, V_TOL)?;
    Ok((
        f0,
        vec![
            ("ZV", Shaper::zv(mode)),
            ("ZVD", Shaper::zvd(mode)),
            ("EI (5 %)", Shaper::ei(mode, V_TOL)?),
            ("SI (±15 %, 5 %)", si),
        ],
    ))
}

fn shaper_sensitivity() -> anyhow::Result<Figure> {
    let (f0, shapers) = shapers()?;
    let mut table = Table::new();
    let mut series = Vec::new();
    let mut ours = Vec::new();
    for (k, (name, shaper)) in shapers.iter().enumerate() {
        let curve = sensitivity_curve(shaper, 0.0, 0.5 * f0, 1.5 * f0, 201)?;
        let ratio: Vec<f64> = curve.frequency_hz.iter().map(|f| f / f0).collect();
        if k == 0 {
            table = table.with_f64("frequency_ratio", "", ratio.clone());
        }
        let band_max = curve
            .frequency_hz
            .iter()
            .zip(&curve.residual_vibration)
            .filter(|(f, _)| (*f / f0 - 1.0).abs() <= BAND + 1e-12)
            .fold(0.0f64, |m, (_, v)| m.max(*v));
        ours.push(format!(
            "{name}: duration {:.3} s, worst V over ±15 % {:.1} %",
            shaper.duration(),
            100.0 * band_max
        ));
        table = table.with_f64(
            &format!(
                "residual_vibration_{}",
                name.split(' ').next().unwrap_or(name).to_lowercase()
            ),
            "",
            curve.residual_vibration.clone(),
        );
        series.push(Series {
            label: (*name).into(),
            x: ratio,
            y: curve.residual_vibration,
        });
    }
    Ok(Figure {
        id: "shaper-sensitivity".into(),
        title: "Shaper sensitivity curves at the Table 7 rocking frequency".into(),
        thesis: "Future work: shapers that stay effective when the frequency is uncertain (only ZV is used).".into(),
        ours: ours.join("; "),
        assessment: Assessment::Beyond,
        note: format!("Design frequency f₀ = {f0:.4} Hz, ζ = 0; V relative to an unshaped impulse."),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                decor: crate::output::plot::Decor {
                    x_bands: vec![(
                        1.0 - BAND,
                        1.0 + BAND,
                        format!("SI design band ±{:.0} %", 100.0 * BAND),
                    )],
                    y_lines: vec![(V_TOL, format!("V_tol = {:.0} %", 100.0 * V_TOL))],
                    ..crate::output::plot::Decor::default()
                },
                title: "Residual vibration V vs actual/design frequency".into(),
                x_label: "actual frequency / design frequency".into(),
                y_label: "residual vibration V (1 = unshaped)".into(),
                series,
            }),
        )],
    })
}

fn frequency_error() -> anyhow::Result<Figure> {
    let (f0, shapers) = shapers()?;
    let (s, _) = scenario(TABLE7_RIDE, &[("solver.sample_interval", "0")])?;
    let resolved = s.resolve()?;
    let errors = cableride::sweep::decimal_grid(-0.2, 0.01, 41);
    let unshaped = simulate_ride(&resolved.ride(resolved.command.clone())?, &resolved.options)?
        .metrics
        .residual_amplitude
        .to_degrees();
    let mut table = Table::new().with_f64("frequency_error", "", errors.clone());
    let mut series = vec![Series {
        label: "unshaped".into(),
        x: errors.iter().map(|e| 100.0 * e).collect(),
        y: vec![unshaped; errors.len()],
    }];
    let mut ours = vec![format!("unshaped {unshaped:.2}°")];
    for (name, shaper) in &shapers {
        // The robot's true frequency is f0; the shaper believes f0·(1 + e). Rescaling a shaper
        // designed at f0 by 1/(1 + e) in time is the same as designing it at f0·(1 + e).
        let residuals: Vec<f64> = errors
            .iter()
            .map(|e| {
                let scaled = shaper.time_scaled(1.0 / (1.0 + e));
                resolved
                    .ride(resolved.command.shaped(&scaled))
                    .and_then(|ride| simulate_ride(&ride, &resolved.options))
                    .map_or(f64::NAN, |o| o.metrics.residual_amplitude.to_degrees())
            })
            .collect();
        let worst = |lim: f64| {
            errors
                .iter()
                .zip(&residuals)
                .filter(|(e, _)| e.abs() <= lim + 1e-12)
                .fold(0.0f64, |m, (_, r)| m.max(*r))
        };
        ours.push(format!(
            "{name}: ≤ {:.3}° for ±10 %, ≤ {:.3}° for ±20 %",
            worst(0.1),
            worst(0.2)
        ));
        table = table.with_f64(
            &format!(
                "residual_amplitude_{}_deg",
                name.split(' ').next().unwrap_or(name).to_lowercase()
            ),
            "deg",
            residuals.clone(),
        );
        series.push(Series {
            label: (*name).into(),
            x: errors.iter().map(|e| 100.0 * e).collect(),
            y: residuals,
        });
    }
    Ok(Figure {
        id: "frequency-error".into(),
        title: "Residual rocking of the Table 7 ride with a mis-designed shaper (±20 %)".into(),
        thesis: "Future work: robust shapers when the rocking frequency is hard to determine."
            .into(),
        ours: ours.join("; "),
        assessment: Assessment::Beyond,
        note: format!(
            "Nonlinear simulation of the 3 m ride; the shaper is designed for f₀(1 + error), \
             f₀ = {f0:.4} Hz. SI is designed for ±{:.0} % at V ≤ {:.0} %.",
            100.0 * BAND,
            100.0 * V_TOL
        ),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                decor: crate::output::plot::Decor {
                    x_bands: vec![{
                        let (lo, hi) = errors_within_si_band(BAND);
                        (
                            100.0 * lo,
                            100.0 * hi,
                            format!(
                                "f₀ inside the SI band ±{:.0} % ({:+.1} … {:+.1} %)",
                                100.0 * BAND,
                                100.0 * lo,
                                100.0 * hi
                            ),
                        )
                    }],
                    y_lines: vec![(
                        V_TOL * unshaped,
                        format!("V_tol = {:.0} % of unshaped", 100.0 * V_TOL),
                    )],
                    ..crate::output::plot::Decor::default()
                },
                title: "Residual semi-amplitude vs shaper design-frequency error".into(),
                x_label: "design frequency error (%)".into(),
                y_label: "residual semi-amplitude (deg)".into(),
                series,
            }),
        )],
    })
}

/// The design-frequency errors e (fractions) for which the robot's true frequency f₀ still lies
/// in the band of an SI shaper designed for ±`band` around f₀(1 + e): f₀(1 + e)(1 − band) ≤ f₀
/// ≤ f₀(1 + e)(1 + band), i.e. e ∈ [1/(1 + band) − 1, 1/(1 − band) − 1] (−13.0 … +17.6 % for
/// ±15 %, not ±15 %: the band moves and scales with the mis-designed frequency).
fn errors_within_si_band(band: f64) -> (f64, f64) {
    (1.0 / (1.0 + band) - 1.0, 1.0 / (1.0 - band) - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At either edge of the marked range, f₀ sits exactly on an edge of the mis-designed SI
    /// shaper's band (checked by multiplying back, not by the formula), and the shaper's own
    /// residual vibration on f₀ there is V_tol (independent of the formula): the band marks
    /// where SI keeps its promise.
    #[test]
    fn frequency_error_band_is_where_f0_stays_in_the_si_band() {
        let (lo, hi) = errors_within_si_band(BAND);
        assert!((lo - (-0.1304347826)).abs() < 1e-9, "{lo}");
        assert!((hi - 0.1764705882).abs() < 1e-9, "{hi}");
        let f0 = 0.4747;
        assert!((f0 * (1.0 + lo) * (1.0 + BAND) - f0).abs() < 1e-12);
        assert!((f0 * (1.0 + hi) * (1.0 - BAND) - f0).abs() < 1e-12);
        let si = Shaper::si(f0 * (1.0 - BAND), f0 * (1.0 + BAND), 0.0, V_TOL).unwrap();
        for e in [lo, hi] {
            // Designed for f₀(1 + e): the time axis shrinks by 1/(1 + e), as in the figure.
            let scaled = si.time_scaled(1.0 / (1.0 + e));
            let v = scaled.residual_vibration(Mode::new(f0, 0.0).unwrap());
            // The SI optimiser holds V ≤ V_tol over the band, with V = V_tol at its edges.
            assert!(v <= V_TOL + 2e-3 && v > 0.5 * V_TOL, "V({e:+.3}) = {v}");
        }
    }
}
