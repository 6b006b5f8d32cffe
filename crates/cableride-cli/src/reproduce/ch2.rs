//! Thesis ch. II: the two spring-mass cable model, the beam it is compared with, and the
//! acrobatic-mode rides near the clamp (Figs. 22, 23, 25, 27–30, 32–37).
//!
//! Every number comes from the same code paths as `cableride cable frequency|response|compare`;
//! docs/validation.md (Chapter II) explains each difference from the thesis.

use super::{Figure, Generator, Plot, claims};
use crate::output::plot::{Heatmap, LinePlot, Series};
use crate::output::table::Table;
use cableride::cable::case::{Case, CaseOverrides};
use cableride::cable::compare::compare;
use cableride::cable::response::{ModelResponse, ResponseModel, ResponseOptions, respond};
use cableride::cable::two_spring::{StiffnessModel, TwoSpringModel};
use cableride::reference::ACROBATIC_SPAN;

pub(super) fn figures() -> Vec<(&'static str, &'static [&'static str], Generator)> {
    vec![
        ("fig22", &["ch2", "frequency"], fig22),
        ("fig23", &["ch2", "frequency"], fig23),
        ("fig25", &["ch2", "response"], fig25),
        ("fig27", &["ch2", "beam-comparison"], fig27),
        ("fig28", &["ch2", "beam-comparison"], fig28),
        ("fig29", &["ch2", "beam-comparison"], fig29),
        ("fig30", &["ch2", "beam-comparison"], fig30),
        ("fig32", &["ch2", "acrobatic"], fig32),
        ("fig33", &["ch2", "acrobatic"], fig33),
        ("fig34", &["ch2", "acrobatic"], fig34),
        ("fig35", &["ch2", "acrobatic"], fig35),
        ("fig36", &["ch2", "acrobatic"], fig36),
        ("fig37", &["ch2", "acrobatic"], fig37),
    ]
}

/// A case from a preset with optional overrides (the library's resolution and validation).
fn case(
    preset: &str,
    span: Option<f64>,
    speed: Option<f64>,
    to_support: Option<f64>,
) -> anyhow::Result<Case> {
    let base = CaseOverrides {
        speed,
        ..CaseOverrides::default()
    };
    // The preset as it stands (span None), so a changed span can scale its sag.
    let preset_conductor = Case::from_preset(preset, &base)?.conductor;
    let mut overrides = base;
    let span = match span {
        // A changed span keeps the preset's sag-to-span ratio (as `cable compare --spans`).
        Some(new_span) => {
            overrides.span = Some(new_span);
            overrides.sag = Some(preset_conductor.sag * new_span / preset_conductor.span);
            new_span
        }
        None => preset_conductor.span,
    };
    if let Some(d) = to_support {
        // Ride the last d metres, ending one thesis step (1 mm) before the clamp, where the
        // two spring-mass springs become infinitely stiff.
        overrides.start_x = Some(span - d);
        overrides.distance = Some(d - 1e-3);
    }
    Ok(Case::from_preset(preset, &overrides)?)
}

/// The library's default numerics (1 mm steps, 2001 samples, 200 lumped segments) with
/// `modes` modes.
fn numerics(modes: usize) -> ResponseOptions {
    ResponseOptions {
        modes,
        ..ResponseOptions::default()
    }
}

fn run_model(
    model: ResponseModel,
    case: &Case,
    options: &ResponseOptions,
) -> anyhow::Result<ModelResponse> {
    Ok(respond(model, case, options)?)
}

fn x_grid() -> Vec<f64> {
    // Exact decimals 0.20, 0.21, … (issue 14, item 6).
    cableride::sweep::decimal_grid(0.2, 0.01, 61)
}

fn frequency_series(preset: &str, model: StiffnessModel) -> anyhow::Result<(Vec<f64>, Vec<f64>)> {
    let c = case(preset, None, None, None)?;
    let m = TwoSpringModel::new(&c.conductor, &c.load, model)?;
    let xs = x_grid();
    let points = m.frequency_map(&xs);
    Ok((xs, points.iter().map(|p| p.frequency_hz).collect()))
}

fn fig22() -> anyhow::Result<Figure> {
    let (xs, published) = frequency_series("table1", StiffnessModel::AsPublished)?;
    let (_, corrected) = frequency_series("table1", StiffnessModel::Corrected)?;
    let mid = xs.iter().position(|x| (x - 0.5).abs() < 1e-9).unwrap_or(0);
    let table = Table::new()
        .with_f64("x_over_span", "", xs.clone())
        .with_f64("frequency_as_published_hz", "Hz", published.clone())
        .with_f64("frequency_corrected_hz", "Hz", corrected.clone());
    Ok(Figure {
        id: "fig22".into(),
        title: "Two spring-mass natural frequency along the span, Table 1".into(),
        thesis: "ω(x) = √(K_eq/m) for X = 0.2–0.8 (values only in the plot).".into(),
        ours: format!(
            "f(0.5) = {:.3} Hz as published, {:.3} Hz corrected (tension stiffness added); \
             f(0.2) = {:.3} Hz as published.",
            published[mid], corrected[mid], published[0]
        ),
        assessment: claims::fig22(&xs, &published, &corrected),
        note: "Not a cable frequency: the robot bouncing on two massless bars. The Table 1 \
               cable's own lowest frequencies are 0.35–0.77 Hz (physics.md §5)."
            .into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                decor: crate::output::plot::Decor::default(),
                title: "fig22: two spring-mass frequency ω(x)/2π, Table 1 (137 m, 2.5 m sag)"
                    .into(),
                x_label: "X = x / L".into(),
                y_label: "frequency (Hz)".into(),
                series: vec![
                    Series {
                        label: "as published (eqs. 15–16)".into(),
                        x: xs.clone(),
                        y: published,
                    },
                    Series {
                        label: "corrected (chord + tension stiffness)".into(),
                        x: xs,
                        y: corrected,
                    },
                ],
            }),
        )],
    })
}

fn fig23() -> anyhow::Result<Figure> {
    let mut table = Table::new().with_f64("x_over_span", "", x_grid());
    let mut series = Vec::new();
    let mut mids = Vec::new();
    let mut maps = Vec::new();
    for k in 1..=7 {
        let (xs, f) = frequency_series(&format!("table2-set{k}"), StiffnessModel::AsPublished)?;
        let mid = xs.iter().position(|x| (x - 0.5).abs() < 1e-9).unwrap_or(0);
        mids.push(format!("{:.2}", f[mid]));
        maps.push(f.clone());
        table = table.with_f64(&format!("frequency_set{k}_hz"), "Hz", f.clone());
        series.push(Series {
            label: format!("Table 2 set {k}"),
            x: xs,
            y: f,
        });
    }
    Ok(Figure {
        id: "fig23".into(),
        title: "Two spring-mass frequency for the seven Table 2 spans (as published)".into(),
        thesis: "Frequency maps for the seven IEEE span/sag sets (values only in the plot).".into(),
        ours: format!("mid-span f for sets 1–7: {} Hz.", mids.join(", ")),
        assessment: claims::fig23(&x_grid(), &maps),
        note: "As fig22: the load on massless springs, not the cable's own modes.".into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                // Sets 3 and 4 differ by 0.1 %: markers keep both visible.
                decor: crate::output::plot::Decor {
                    markers: true,
                    ..crate::output::plot::Decor::default()
                },
                title: "fig23: two spring-mass frequency, Table 2 sets (as published)".into(),
                x_label: "X = x / L".into(),
                y_label: "frequency (Hz)".into(),
                series,
            }),
        )],
    })
}

/// The warning on every figure that compares against the corrected beam (fig27–30, 36, 37):
/// the Table 4 rod as a beam sags metres, far outside its small-deflection theory.
const BEAM_OUTSIDE_VALIDITY: &str =
    "Outside the beam model's validity: a metres-deep sag breaks its small-deflection assumption";

fn fig25() -> anyhow::Result<Figure> {
    let c = case("table1", None, None, None)?;
    let published = run_model(ResponseModel::TwoSpring, &c, &numerics(50))?;
    let corrected = run_model(ResponseModel::TwoSpringCorrected, &c, &numerics(50))?;
    let (x, y) = thin(
        &published.trajectory.load_x,
        &published.trajectory.deflection_down,
        4000,
    );
    let (xc, yc) = thin(
        &corrected.trajectory.load_x,
        &corrected.trajectory.deflection_down,
        4000,
    );
    let table = Table::new().with_f64("x_m", "m", x.clone()).with_f64(
        "deflection_down_as_published_m",
        "m",
        y.clone(),
    );
    Ok(Figure {
        id: "fig25".into(),
        title: "Path of the load on the two spring-mass model, Table 1, 0.3 m/s".into(),
        thesis: "The displacement under the moving load traces an imaginary line (Fig. 25).".into(),
        ours: format!(
            "peak deflection under the load {:.2} mm as published, {:.2} mm corrected; residual \
             after stopping {:.3} µm; 137 000 exact 1 mm segments.",
            1e3 * published.trajectory.max_deflection_down(),
            1e3 * corrected.trajectory.max_deflection_down(),
            1e6 * published.residual_amplitude
        ),
        assessment: claims::fig25(
            published.trajectory.max_deflection_down(),
            corrected.trajectory.max_deflection_down(),
            published.residual_amplitude,
            corrected.residual_amplitude,
        ),
        note: "Deflection positive down from the unloaded cable. The stepping algorithm is \
               exact per step (no ode45 error); it differs from the continuous model by < 1 µm."
            .into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                decor: crate::output::plot::Decor::default(),
                title: "fig25: deflection under the moving load, two spring-mass, Table 1".into(),
                x_label: "load position x (m)".into(),
                // Millimetres, as the report's numbers (the CSV keeps metres).
                y_label: "deflection under the load, down (mm)".into(),
                series: vec![
                    Series {
                        label: "as published".into(),
                        x,
                        y: y.iter().map(|d| 1e3 * d).collect(),
                    },
                    Series {
                        label: "corrected".into(),
                        x: xc,
                        y: yc.iter().map(|d| 1e3 * d).collect(),
                    },
                ],
            }),
        )],
    })
}

/// Every `step`-th point (and the last), to keep plots and tables of 137 000 steps small.
fn thin(x: &[f64], y: &[f64], max_points: usize) -> (Vec<f64>, Vec<f64>) {
    let step = x.len().div_ceil(max_points.max(1)).max(1);
    let mut idx: Vec<usize> = (0..x.len()).step_by(step).collect();
    if let Some(&last) = idx.last()
        && last + 1 != x.len()
        && !x.is_empty()
    {
        idx.push(x.len() - 1);
    }
    (
        idx.iter().map(|&i| x[i]).collect(),
        idx.iter().map(|&i| y[i]).collect(),
    )
}

fn beam_figure(id: &str, speed: f64) -> anyhow::Result<Figure> {
    let thesis_rmse = claims::TABLE5
        .iter()
        .find(|(v, _, _)| *v == speed)
        .map_or(f64::NAN, |r| r.1);
    let c = case("table4", None, Some(speed), None)?;
    let two = run_model(ResponseModel::TwoSpring, &c, &numerics(50))?;
    let beam = run_model(ResponseModel::Beam, &c, &numerics(50))?;
    let printed = run_model(ResponseModel::BeamAsPublished, &c, &numerics(1))?;
    let span = c.conductor.span;
    let vs_beam = compare(&beam.trajectory, &two.trajectory, span, 2001)?;
    let vs_printed = compare(&printed.trajectory, &two.trajectory, span, 2001)?;
    let table = Table::new()
        .with_f64("x_m", "m", vs_beam.load_x.clone())
        .with_f64(
            "two_spring_deflection_down_m",
            "m",
            vs_beam.other_deflection_down.clone(),
        )
        .with_f64(
            "beam_deflection_down_m",
            "m",
            vs_beam.reference_deflection_down.clone(),
        )
        .with_f64(
            "eq17_as_printed_n1_m",
            "m",
            vs_printed.reference_deflection_down.clone(),
        );
    let title = format!("Two spring-mass vs beam, Table 4 (131 m), {speed} m/s");
    // The beam panel in metres (it sags tens of them), the eq. 17 panel in millimetres (both
    // curves stay below 20 mm there).
    let plot = |which: &str, reference: &[f64], label: &str, warning: &str, mm: bool| {
        let (scale, unit) = if mm { (1e3, "mm") } else { (1.0, "m") };
        let scaled = |v: &[f64]| v.iter().map(|d| scale * d).collect::<Vec<f64>>();
        Plot::Line(LinePlot {
            // Said on the figure, not only in the report: the curve is outside its model.
            decor: crate::output::plot::Decor {
                note: Some(warning.to_string()),
                ..crate::output::plot::Decor::default()
            },
            title: format!("{id}: {title} — {which}"),
            x_label: "load position x (m)".into(),
            y_label: format!("deflection under the load, down ({unit})"),
            series: vec![
                Series {
                    label: "two spring-mass (as published)".into(),
                    x: vs_beam.load_x.clone(),
                    y: scaled(&vs_beam.other_deflection_down),
                },
                Series {
                    label: label.into(),
                    x: vs_beam.load_x.clone(),
                    y: scaled(reference),
                },
            ],
        })
    };
    Ok(Figure {
        id: id.into(),
        title: title.clone(),
        thesis: format!("RMSE {thesis_rmse} m between the two spring-mass model and the beam (Table 5): \"negligible\"."),
        ours: format!(
            "against the corrected beam (50 modes): RMSE {:.1} m, {:.1} % of the span (eq. 20), \
             {:.2} of the beam's peak {:.1} m; against eq. 17 as printed (N = 1): RMSE {:.4} m.",
            vs_beam.rmse,
            vs_beam.rmse_over_span_percent_as_published(),
            vs_beam.rmse_over_reference_peak(),
            vs_beam.reference_peak,
            vs_printed.rmse
        ),
        assessment: claims::beam_rmse(
            speed,
            vs_beam.rmse,
            vs_beam.rmse_over_span_percent_as_published(),
        ),
        note: "A 131 m solid steel rod (r = 0.05 m) as a beam sags ~47 m under 90 kg (P l³/48EI), \
               while the two spring-mass load sinks millimetres: no correct beam gives a mm-size \
               RMSE. Eq. 17 as printed lacks the modal denominator (units of acceleration); with one \
               mode its size matches Table 5. docs/validation.md, Chapter II."
            .into(),
        table,
        plots: vec![
            (String::new(), plot("corrected beam", &vs_beam.reference_deflection_down, "beam, corrected Fryba series (50 modes)",
                BEAM_OUTSIDE_VALIDITY, false)),
            ("-eq17".into(), plot("eq. 17 as printed", &vs_printed.reference_deflection_down, "eq. 17 as printed, N = 1 (not a deflection)",
                "Eq. 17 as printed has units of acceleration: not a deflection", true)),
        ],
    })
}

fn fig27() -> anyhow::Result<Figure> {
    beam_figure("fig27", 0.3)
}
fn fig28() -> anyhow::Result<Figure> {
    beam_figure("fig28", 0.38)
}
fn fig29() -> anyhow::Result<Figure> {
    beam_figure("fig29", 0.43)
}

/// RMSE of the two spring-mass model against `reference` for one case.
fn rmse(c: &Case, reference: ResponseModel, modes: usize) -> anyhow::Result<(f64, f64, f64)> {
    let two = run_model(ResponseModel::TwoSpring, c, &numerics(modes))?;
    let r = run_model(reference, c, &numerics(modes))?;
    let cmp = compare(&r.trajectory, &two.trajectory, c.conductor.span, 2001)?;
    Ok((
        cmp.rmse,
        cmp.rmse_over_span_percent_as_published(),
        cmp.rmse_over_reference_peak(),
    ))
}

fn fig30() -> anyhow::Result<Figure> {
    let speeds = [0.3, 0.34, 0.38, 0.43];
    let spans = [131.0, 200.0, 300.0, 400.0, 472.0];
    let mut z = vec![vec![f64::NAN; spans.len()]; speeds.len()];
    let (mut sp, mut v, mut pct, mut over_peak, mut pct17) =
        (vec![], vec![], vec![], vec![], vec![]);
    for (j, speed) in speeds.iter().enumerate() {
        for (i, span) in spans.iter().enumerate() {
            let c = case("table4", Some(*span), Some(*speed), None)?;
            let (_, p, o) = rmse(&c, ResponseModel::Beam, 50)?;
            let (_, p17, _) = rmse(&c, ResponseModel::BeamAsPublished, 1)?;
            z[j][i] = p;
            sp.push(*span);
            v.push(*speed);
            pct.push(p);
            over_peak.push(o);
            pct17.push(p17);
        }
    }
    let range = |x: &[f64]| {
        let lo = x.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let (lo, hi) = range(&pct);
    let (lo17, hi17) = range(&pct17);
    let table = Table::new()
        .with_f64("span_m", "m", sp)
        .with_f64("speed_m_per_s", "m/s", v)
        .with_f64("rmse_over_span_percent_beam", "%", pct)
        .with_f64("rmse_over_beam_peak", "", over_peak)
        .with_f64("rmse_over_span_percent_eq17_n1", "%", pct17);
    Ok(Figure {
        id: "fig30".into(),
        title: "RMSE (eq. 20, % of span) over speed 0.3–0.43 m/s and span 131–472 m".into(),
        thesis: "%RMSE between 0.0027 % and 0.46 %, rising with speed and span.".into(),
        ours: format!(
            "against the corrected beam {lo:.1}–{hi:.0} %; against eq. 17 as printed (N = 1) \
             {lo17:.4}–{hi17:.4} %."
        ),
        assessment: claims::fig30(&z),
        note: "The beam's deflection grows as l³ (kilometres at 472 m), eq. 17 as printed stays \
               at thousandths of a percent: neither reaches the thesis's range. Sag scaled with \
               Table 1's sag/span ratio. docs/validation.md, Chapter II."
            .into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Heat(Heatmap {
                z_limits: None,
                note: Some(BEAM_OUTSIDE_VALIDITY.into()),
                title: "fig30: RMSE/span (eq. 20), two spring-mass vs corrected beam".into(),
                x_label: "span (m)".into(),
                y_label: "speed (m/s)".into(),
                z_label: "RMSE / span (%)".into(),
                x: spans.to_vec(),
                y: speeds.to_vec(),
                z,
            }),
        )],
    })
}

/// Thesis Fig. 32–35 cases: (id, distance to the clamp m, speed m/s).
fn acrobatic(id: &str, distance: f64, speed: f64) -> anyhow::Result<Figure> {
    let c = case("table1", Some(ACROBATIC_SPAN), Some(speed), Some(distance))?;
    let published = run_model(ResponseModel::TwoSpring, &c, &numerics(50))?;
    let corrected = run_model(ResponseModel::TwoSpringCorrected, &c, &numerics(50))?;
    let printed = run_model(ResponseModel::BeamAsPublished, &c, &numerics(1))?;
    let vs_printed = compare(
        &printed.trajectory,
        &published.trajectory,
        ACROBATIC_SPAN,
        2001,
    )?;
    // Fig. 32 is the one the thesis gives an RMSE against the beam for (§2.4).
    let beam_rmse = if id == "fig32" {
        let (r, p, _) = rmse(&c, ResponseModel::Beam, 50)?;
        Some((r, p))
    } else {
        None
    };
    let (x, y) = thin(
        &published.trajectory.load_x,
        &published.trajectory.deflection_down,
        4000,
    );
    let (xc, yc) = thin(
        &corrected.trajectory.load_x,
        &corrected.trajectory.deflection_down,
        4000,
    );
    let table = Table::new().with_f64("x_m", "m", x.clone()).with_f64(
        "deflection_down_as_published_m",
        "m",
        y.clone(),
    );
    let thesis = if id == "fig32" {
        "Very little vibration (< 0.1 mm); RMSE vs the beam 0.00076 m, 0.0005 %."
    } else {
        "Vibration amplitude below 0.1 mm near the clamp."
    };
    Ok(Figure {
        id: id.into(),
        title: format!(
            "Last {distance} m before the clamp at {speed} m/s, Table 1 rod, 137.16 m span"
        ),
        thesis: thesis.into(),
        ours: format!(
            "peak deflection under the load {:.2} mm; residual after stopping {:.2} µm (as \
             published), {:.2} µm (corrected); RMSE vs eq. 17 as printed {:.5} m.",
            1e3 * published.trajectory.max_deflection_down(),
            1e6 * published.residual_amplitude,
            1e6 * corrected.residual_amplitude,
            vs_printed.rmse
        ),
        assessment: claims::acrobatic(published.residual_amplitude, beam_rmse),
        note: "Vibration is micrometres, as the thesis says (< 0.1 mm). Against the corrected \
               beam the RMSE is metres (the rod is no stiff beam); the thesis's 0.76 mm is of the \
               order of eq. 17 as printed. docs/validation.md, Chapter II."
            .into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                decor: crate::output::plot::Decor::default(),
                title: format!("{id}: deflection under the load, last {distance} m, {speed} m/s"),
                x_label: "load position x (m)".into(),
                // Millimetres on the plot (the CSV keeps metres): 0.9 mm, not "9e-4 m".
                y_label: "deflection under the load, down (mm)".into(),
                series: vec![
                    Series {
                        label: "two spring-mass, as published".into(),
                        x,
                        y: y.iter().map(|v| v * 1e3).collect(),
                    },
                    Series {
                        label: "two spring-mass, corrected".into(),
                        x: xc,
                        y: yc.iter().map(|v| v * 1e3).collect(),
                    },
                ],
            }),
        )],
    })
}

fn fig32() -> anyhow::Result<Figure> {
    acrobatic("fig32", 2.0, 0.38)
}
fn fig33() -> anyhow::Result<Figure> {
    acrobatic("fig33", 3.5, 0.38)
}
fn fig34() -> anyhow::Result<Figure> {
    acrobatic("fig34", 2.0, 0.43)
}
fn fig35() -> anyhow::Result<Figure> {
    acrobatic("fig35", 3.5, 0.43)
}

fn rmse_surface(id: &str, speed: f64) -> anyhow::Result<Figure> {
    let spans = [ACROBATIC_SPAN, 200.0, 300.0, 400.0, 472.0];
    let distances = [2.0, 2.5, 3.0, 3.5];
    let mut z = vec![vec![f64::NAN; spans.len()]; distances.len()];
    let (mut sp, mut ds, mut rm, mut pct, mut rm17) = (vec![], vec![], vec![], vec![], vec![]);
    for (j, d) in distances.iter().enumerate() {
        for (i, span) in spans.iter().enumerate() {
            let c = case("table1", Some(*span), Some(speed), Some(*d))?;
            let (r, p, _) = rmse(&c, ResponseModel::Beam, 50)?;
            let (r17, _, _) = rmse(&c, ResponseModel::BeamAsPublished, 1)?;
            z[j][i] = r;
            sp.push(*span);
            ds.push(*d);
            rm.push(r);
            pct.push(p);
            rm17.push(r17);
        }
    }
    let max = |x: &[f64]| x.iter().copied().fold(0.0f64, f64::max);
    let min = |x: &[f64]| x.iter().copied().fold(f64::INFINITY, f64::min);
    let ours = format!(
        "against the corrected beam RMSE {:.2}–{:.1} m ({:.2}–{:.1} % of span); against eq. 17 \
         as printed {:.5}–{:.5} m.",
        min(&rm),
        max(&rm),
        min(&pct),
        max(&pct),
        min(&rm17),
        max(&rm17)
    );
    let assessment = claims::rmse_surface(max(&rm), max(&pct));
    let table = Table::new()
        .with_f64("span_m", "m", sp)
        .with_f64("distance_to_clamp_m", "m", ds)
        .with_f64("rmse_vs_beam_m", "m", rm)
        .with_f64("rmse_over_span_percent_beam", "%", pct)
        .with_f64("rmse_vs_eq17_n1_m", "m", rm17);
    Ok(Figure {
        id: id.into(),
        title: format!("RMSE over span and acrobatic distance at {speed} m/s"),
        thesis: "RMSE below 0.015 m and below 0.003 % for all spans and distances.".into(),
        ours,
        assessment,
        note:
            "Same cause as fig27–30: the beam used for the comparison is a rod that sags metres; \
               the thesis's sizes match eq. 17 as printed, which is not a deflection."
                .into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Heat(Heatmap {
                z_limits: None,
                note: Some(BEAM_OUTSIDE_VALIDITY.into()),
                title: format!("{id}: RMSE two spring-mass vs corrected beam, {speed} m/s"),
                x_label: "span (m)".into(),
                y_label: "distance ridden to the clamp (m)".into(),
                z_label: "RMSE (m)".into(),
                x: spans.to_vec(),
                y: distances.to_vec(),
                z,
            }),
        )],
    })
}

fn fig36() -> anyhow::Result<Figure> {
    rmse_surface("fig36", 0.38)
}
fn fig37() -> anyhow::Result<Figure> {
    rmse_surface("fig37", 0.43)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reproduce::Verdict;

    /// End to end: fig22's verdict comes from this run's frequencies, so a perturbed model
    /// result changes it. The thesis prints no value for Fig. 22; its curve is eqs. 15–16 as
    /// printed, held to 5 % (claims::PLOT_READING).
    #[test]
    fn fig22_verdict_follows_the_computed_frequencies() {
        let (xs, published) = frequency_series("table1", StiffnessModel::AsPublished).unwrap();
        let (_, corrected) = frequency_series("table1", StiffnessModel::Corrected).unwrap();
        // As computed: the tension stiffness moves f(0.5) by more than 5 %.
        assert_eq!(
            claims::fig22(&xs, &published, &corrected).verdict(),
            Verdict::SameFinding
        );
        // A corrected model within 4 % of the printed one would agree.
        let close: Vec<f64> = published.iter().map(|f| 1.04 * f).collect();
        assert_eq!(
            claims::fig22(&xs, &published, &close).verdict(),
            Verdict::Agrees
        );
        // A dip moved off mid-span (lowest at X = 0.3) breaks the finding.
        let mut shifted = corrected.clone();
        let i = xs.iter().position(|x| (x - 0.3).abs() < 1e-9).unwrap();
        shifted[i] = 0.5 * corrected.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(
            claims::fig22(&xs, &published, &shifted).verdict(),
            Verdict::DoesNotReproduce
        );
    }
}
