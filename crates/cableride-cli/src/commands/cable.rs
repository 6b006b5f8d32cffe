//! `cableride cable`: a cable under a moving load (thesis ch. II; physics.md §2–4).
//!
//! - `cable frequency`: the two spring-mass stiffness and frequency along the span (Figs. 22–23).
//! - `cable response`: one model's deflection under the moving load and its residual vibration.
//! - `cable compare`: two models on one grid, RMSE as published (÷ span) and ÷ reference peak;
//!   optional sweeps over speeds, spans and acrobatic distances (Table 5, Figs. 30, 36–37).
//!
//! The models, the case resolution, the comparison and the sweep are the library's
//! (`cableride::cable::{case, response, study}`); this module parses, calls, formats and plots.
//! Extending: a new subcommand is one [`CableCommand`] variant plus one match arm in [`run`];
//! a new response model is one variant of the library's `ResponseModel` (and its arm in
//! `respond`) plus one value of this command's [`ResponseModel`] flag. The conductor/load flags
//! ([`CaseArgs`]) and model flags ([`ModelArgs`]) live in `cable_args`, shared by all.

use crate::commands::cable_args::write_shapes;
pub use crate::commands::cable_args::{
    Case, CaseArgs, ModelArgs, ResponseModel, RuleArg, cable_error, case_flag_error, details_json,
    run_model,
};
use crate::output::plot::{Format, LinePlot, Series};
use crate::output::table::{Table, json_number};
use crate::output::{emit, emit_json};
use crate::output::{human_number, human_number_digits};
use anyhow::bail;
use cableride::cable::compare::LoadTrajectory;
use cableride::cable::conductor::{Conductor, preset};
use cableride::cable::study::{ComparisonRow, SweepGrid, compare_models, compare_sweep};
use cableride::cable::two_spring::{StiffnessModel, TwoSpringModel};
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// Flags of `cableride cable`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    command: CableCommand,
}

/// The `cable` subcommands.
#[derive(clap::Subcommand, Debug)]
pub enum CableCommand {
    /// Two spring-mass stiffness K(x) and frequency ω(x)/2π along the span (thesis Figs. 22–23).
    Frequency(FrequencyArgs),
    /// Deflection under a moving load for one model, with its residual vibration.
    Response(ResponseArgs),
    /// RMSE between two models' deflection under the load (thesis Table 5, Figs. 30, 36–37).
    Compare(CompareArgs),
    /// Elastic catenary under the robot: exact static deflection (and its profile along the span).
    Static(crate::commands::cable_reference::StaticArgs),
    /// Natural frequencies: Irvine's linear theory (λ², in-plane, out-of-plane), optionally the
    /// lumped-mass cable's; says when linear theory is out of its range.
    Modes(crate::commands::cable_reference::ModesArgs),
    /// Comparison study: two spring-mass model vs elastic catenary (static) and lumped-mass
    /// cable (crossing), for conductor presets on the thesis's Table 2 spans.
    Study(crate::commands::cable_reference::StudyArgs),
}

/// Runs `cableride cable ...`.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        CableCommand::Frequency(a) => frequency(a),
        CableCommand::Response(a) => response(a),
        CableCommand::Compare(a) => compare_command(a),
        CableCommand::Static(a) => crate::commands::cable_reference::run_static(a),
        CableCommand::Modes(a) => crate::commands::cable_reference::run_modes(a),
        CableCommand::Study(a) => crate::commands::cable_reference::run_study(a),
    }
}

// ---------------------------------------------------------------- frequency

/// Which two spring-mass stiffness to report.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum StiffnessArg {
    /// Thesis eqs. 6–16.
    AsPublished,
    /// Chord geometry plus tension stiffness.
    Corrected,
}

/// Flags of `cable frequency`.
#[derive(clap::Args, Debug)]
pub struct FrequencyArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Stiffness variant.
    #[arg(long, value_enum, default_value_t = StiffnessArg::AsPublished)]
    model: StiffnessArg,
    /// Positions X = x/L to report (comma-separated, each in (0, 1)).
    #[arg(long, value_delimiter = ',', default_values_t = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8])]
    x_over_span: Vec<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Write the points as CSV.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Plot frequency against X for both variants (.png or .svg), X from 0.2 to 0.8.
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
    /// With --plot: one curve per thesis Table 2 set (the chosen --model) instead, as in Fig. 23.
    #[arg(long, requires = "plot")]
    table2_sets: bool,
}

fn frequency(args: FrequencyArgs) -> anyhow::Result<()> {
    let case = args.case.resolve()?;
    for &x in &args.x_over_span {
        if !(x > 0.0 && x < 1.0) {
            bail!("--x-over-span = {x} is outside (0, 1)");
        }
    }
    if let Some(path) = &args.plot {
        Format::of(path)?;
    }
    let variant = match args.model {
        StiffnessArg::AsPublished => StiffnessModel::AsPublished,
        StiffnessArg::Corrected => StiffnessModel::Corrected,
    };
    let build = |v| TwoSpringModel::new(&case.conductor, &case.load, v).map_err(cable_error);
    let model = build(variant)?;
    let points = model.frequency_map(&args.x_over_span);
    let name = match args.model {
        StiffnessArg::AsPublished => "as-published",
        StiffnessArg::Corrected => "corrected",
    };
    if args.json {
        let rows: Vec<Value> = points
            .iter()
            .map(|p| {
                json!({
                    "x_over_span": p.x_over_span,
                    "stiffness_n_per_m": json_number(p.stiffness),
                    "frequency_hz": json_number(p.frequency_hz),
                })
            })
            .collect();
        emit_json(&json!({ "model": name, "span_m": case.conductor.span, "points": rows }))?;
    } else {
        let mut s = format!(
            "Two spring-mass frequency ({name}), span {} m, sag {} m, load {} kg\n  X = x/L   K (N/m)        f (Hz)\n",
            case.conductor.span, case.conductor.sag, case.load.mass
        );
        for p in &points {
            s += &format!(
                "  {:<8.3} {:<14} {}\n",
                p.x_over_span,
                human_number_digits(p.stiffness, 6),
                human_number(p.frequency_hz)
            );
        }
        emit(&s)?;
    }
    if let Some(path) = &args.out {
        Table::new()
            .with_f64(
                "x_over_span",
                "",
                points.iter().map(|p| p.x_over_span).collect(),
            )
            .with_f64(
                "stiffness_n_per_m",
                "N/m",
                points.iter().map(|p| p.stiffness).collect(),
            )
            .with_f64(
                "frequency_hz",
                "Hz",
                points.iter().map(|p| p.frequency_hz).collect(),
            )
            .write_csv(path)?;
    }
    if let Some(path) = &args.plot {
        let xs: Vec<f64> = (0..=120)
            .map(|i| 0.2 + 0.6 * f64::from(i) / 120.0)
            .collect();
        let mut series = Vec::new();
        let title = if args.table2_sets {
            for i in 1..=7 {
                let set = preset(&format!("table2-set{i}"))?.conductor;
                let conductor = Conductor {
                    span: set.span,
                    sag: set.sag,
                    ..case.conductor
                };
                let m =
                    TwoSpringModel::new(&conductor, &case.load, variant).map_err(cable_error)?;
                series.push(Series {
                    label: format!("set {i}: {} m / {} m", set.span, set.sag),
                    x: xs.clone(),
                    y: m.frequency_map(&xs)
                        .iter()
                        .map(|p| p.frequency_hz)
                        .collect(),
                });
            }
            format!(
                "Two spring-mass frequency ({name}), thesis Table 2 spans/sags, {} kg",
                case.load.mass
            )
        } else {
            for (label, v) in [
                ("as published (eqs. 6–16)", StiffnessModel::AsPublished),
                ("corrected (chord + tension)", StiffnessModel::Corrected),
            ] {
                let m = build(v)?;
                series.push(Series {
                    label: label.into(),
                    x: xs.clone(),
                    y: m.frequency_map(&xs)
                        .iter()
                        .map(|p| p.frequency_hz)
                        .collect(),
                });
            }
            format!(
                "Two spring-mass frequency: span {} m, sag {} m, {} kg",
                case.conductor.span, case.conductor.sag, case.load.mass
            )
        };
        LinePlot {
            decor: crate::output::plot::Decor::default(),
            title,
            x_label: "X = x / L".into(),
            y_label: "frequency (Hz)".into(),
            series,
        }
        .render(path)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- response

/// Flags of `cable response`.
#[derive(clap::Args, Debug)]
pub struct ResponseArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Response model.
    #[arg(long, value_enum, default_value_t = ResponseModel::TwoSpring)]
    model: ResponseModel,
    #[command(flatten)]
    numerics: ModelArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Write the trajectory (time_s, load_x_m, deflection_down_m) as CSV.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Plot the deflection under the load against x (.png or .svg).
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
}

fn trajectory_table(t: &LoadTrajectory) -> Table {
    Table::new()
        .with_f64("time_s", "s", t.time.clone())
        .with_f64("load_x_m", "m", t.load_x.clone())
        .with_f64("deflection_down_m", "m", t.deflection_down.clone())
}

/// Largest deflection under the load, as a fraction of the span, within which the beam's
/// small-deflection theory is taken to hold: 2 % (a half-sine of that depth slopes by
/// π · 0.02 ≈ 0.06 rad, where the linearised curvature is off by under 0.6 %).
const BEAM_SMALL_DEFLECTION_FRACTION: f64 = 0.02;

/// The warning a deflection plot carries (issue 14: "a plot of physics outside its validity
/// says so on the figure"), as fig27 has it: eq. 17 as printed is no deflection at all, and
/// a beam deflecting by more than [`BEAM_SMALL_DEFLECTION_FRACTION`] of the span is outside
/// its small-deflection theory. `None` when every curve is within its model's validity.
fn validity_note(curves: &[(ResponseModel, &[f64])], span_m: f64) -> Option<String> {
    if curves
        .iter()
        .any(|(m, _)| *m == ResponseModel::BeamAsPublished)
    {
        return Some("Eq. 17 as printed has units of acceleration: not a deflection".into());
    }
    let beam_max = curves
        .iter()
        .filter(|(m, _)| *m == ResponseModel::Beam)
        .flat_map(|(_, d)| d.iter().copied())
        .filter(|d| d.is_finite())
        .fold(0.0f64, |m, d| m.max(d.abs()));
    (beam_max > BEAM_SMALL_DEFLECTION_FRACTION * span_m).then(|| {
        format!(
            "Outside the beam model's validity: it deflects {} m, {:.0} % of the span \
             (small-deflection theory: ≤ {} %)",
            human_number(beam_max),
            100.0 * beam_max / span_m,
            100.0 * BEAM_SMALL_DEFLECTION_FRACTION
        )
    })
}

fn response(args: ResponseArgs) -> anyhow::Result<()> {
    let case = args.case.resolve()?;
    if let Some(path) = &args.plot {
        Format::of(path)?;
    }
    let run = run_model(args.model, &case, &args.numerics)?;
    let model_name = run.model.name();
    let t = &run.trajectory;
    let mut report = Map::new();
    report.insert("model".into(), json!(model_name));
    report.insert(
        "max_deflection_under_load_m".into(),
        json_number(t.max_deflection_down()),
    );
    report.insert(
        "residual_amplitude_m".into(),
        json_number(run.residual_amplitude),
    );
    report.insert("span_m".into(), json!(case.conductor.span));
    report.insert("speed_m_per_s".into(), json!(case.load.speed));
    report.insert("start_x_m".into(), json!(t.load_x.first().copied()));
    report.insert("end_x_m".into(), json!(t.load_x.last().copied()));
    report.insert("samples".into(), json!(t.len()));
    let details = details_json(&run.details);
    report.extend(details.clone());
    if args.json {
        emit_json(&Value::Object(report))?;
    } else {
        let mut s = format!(
            "{} under a {} kg load at {} m/s, x = {:.4} → {:.4} m (span {} m)\n",
            model_name,
            case.load.mass,
            case.load.speed,
            t.load_x.first().copied().unwrap_or(f64::NAN),
            t.load_x.last().copied().unwrap_or(f64::NAN),
            case.conductor.span
        );
        s += &format!(
            "  max deflection under the load   {} m (down)\n",
            human_number(t.max_deflection_down())
        );
        let at = match details
            .get("residual_reference_x_m")
            .and_then(Value::as_f64)
        {
            Some(x) if details.get("left_span") == Some(&Value::Bool(true)) => {
                format!(
                    " at x = {} m (mid-span: the ride ended at the support)",
                    human_number(x)
                )
            }
            Some(x) => format!(
                " at x = {} m (under the load's final position)",
                human_number(x)
            ),
            None => String::new(),
        };
        s += &format!(
            "  residual semi-amplitude         {} m{at}\n",
            human_number(run.residual_amplitude)
        );
        for (k, v) in &details {
            s += &format!("  {k:<31} {}\n", crate::output::human_json(v));
        }
        emit(&s)?;
    }
    if let Some(path) = &args.out {
        trajectory_table(t)
            .write_csv(path)
            .map_err(|e| crate::output::atomic::naming_path(e, "writing", path))?;
    }
    if let Some(path) = &args.plot {
        LinePlot {
            decor: crate::output::plot::Decor {
                note: validity_note(&[(args.model, &t.deflection_down)], case.conductor.span),
                ..crate::output::plot::Decor::default()
            },
            title: format!(
                "{}: {} kg at {} m/s, span {} m",
                model_name, case.load.mass, case.load.speed, case.conductor.span
            ),
            x_label: "load position x (m)".into(),
            y_label: "deflection under the load, down (m)".into(),
            series: vec![Series {
                label: model_name.into(),
                x: t.load_x.clone(),
                y: t.deflection_down.clone(),
            }],
        }
        .render(path)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- compare

/// Flags of `cable compare`.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Reference model.
    #[arg(long, value_enum, default_value_t = ResponseModel::Beam)]
    reference: ResponseModel,
    /// Model compared against the reference.
    #[arg(long, value_enum, default_value_t = ResponseModel::TwoSpring)]
    other: ResponseModel,
    #[command(flatten)]
    numerics: ModelArgs,
    /// Points of the common comparison grid (uniform in load position over the overlap).
    #[arg(long, default_value_t = 2001)]
    grid_points: usize,
    /// Sweep: speeds, m/s (comma-separated; thesis Table 5: 0.3,0.38,0.43).
    #[arg(long, value_delimiter = ',')]
    speeds: Vec<f64>,
    /// Sweep: spans, m (comma-separated; the sag keeps the case's sag/span ratio; Fig. 30:
    /// 131–472 m).
    #[arg(long, value_delimiter = ',')]
    spans: Vec<f64>,
    /// Sweep: ride only the last D metres before the right support (comma-separated;
    /// Figs. 32–37: 2–3.5 m). Overrides --start-x and --distance.
    #[arg(long, value_delimiter = ',')]
    distances_to_support: Vec<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Write the comparison grid (single run) or the sweep table as CSV.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Plot both deflections under the load against x (single run only; .png or .svg).
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
}

fn row_json(args: &CompareArgs, r: &ComparisonRow) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("reference_model".into(), json!(args.reference.name()));
    m.insert("other_model".into(), json!(args.other.name()));
    m.insert("span_m".into(), json_number(r.span));
    m.insert("speed_m_per_s".into(), json_number(r.speed));
    m.insert("grid_start_x_m".into(), json_number(r.grid_start_x));
    m.insert("grid_end_x_m".into(), json_number(r.grid_end_x));
    m.insert("rmse_m".into(), json_number(r.rmse));
    m.insert(
        "rmse_over_span_percent_as_published".into(),
        json_number(r.rmse_over_span_percent_as_published),
    );
    m.insert(
        "rmse_over_reference_peak".into(),
        json_number(r.rmse_over_reference_peak),
    );
    m.insert("reference_peak_m".into(), json_number(r.reference_peak));
    m.insert("other_peak_m".into(), json_number(r.other_peak));
    m
}

fn compare_command(args: CompareArgs) -> anyhow::Result<()> {
    crate::args::check_count("--grid-points", args.grid_points, 2, 10_000_000)?;
    let base = args.case.resolve()?;
    let sweeping =
        !(args.speeds.is_empty() && args.spans.is_empty() && args.distances_to_support.is_empty());
    if let Some(path) = &args.plot {
        Format::of(path)?;
        if sweeping {
            bail!("--plot draws a single comparison; drop --speeds/--spans/--distances-to-support");
        }
    }
    if sweeping && args.numerics.shapes_out.is_some() {
        // One shapes file cannot hold a sweep's many runs (it once got the last point's).
        bail!(
            "--shapes-out writes the shapes of a single comparison; drop \
             --speeds/--spans/--distances-to-support"
        );
    }
    if !sweeping {
        let run = compare_models(
            &base,
            args.reference.model(),
            args.other.model(),
            &args.numerics.options(),
            args.grid_points,
        )
        .map_err(cable_error)?;
        if let Some(path) = &args.numerics.shapes_out {
            write_shapes(&run.reference.details, path)?;
            write_shapes(&run.other.details, path)?;
        }
        let (row, c) = (run.row, run.comparison);
        let mut report = row_json(&args, &row);
        report.insert("grid_points".into(), json!(args.grid_points));
        if args.json {
            emit_json(&Value::Object(report))?;
        } else {
            emit(&format!(
                "{} vs {} (reference), span {} m, {} m/s, x = {} → {} m\n  RMSE {} m\n  RMSE / span (as published, eq. 20) {} %\n  RMSE / reference peak {}\n  peaks: reference {} m, other {} m\n",
                args.other.name(),
                args.reference.name(),
                human_number(row.span),
                human_number(row.speed),
                human_number(row.grid_start_x),
                human_number(row.grid_end_x),
                human_number(row.rmse),
                human_number(row.rmse_over_span_percent_as_published),
                human_number(row.rmse_over_reference_peak),
                human_number(row.reference_peak),
                human_number(row.other_peak)
            ))?;
        }
        if let Some(path) = &args.out {
            Table::new()
                .with_f64("load_x_m", "m", c.load_x.clone())
                .with_f64(
                    "reference_deflection_down_m",
                    "m",
                    c.reference_deflection_down.clone(),
                )
                .with_f64(
                    "other_deflection_down_m",
                    "m",
                    c.other_deflection_down.clone(),
                )
                .write_csv(path)?;
        }
        if let Some(path) = &args.plot {
            LinePlot {
                decor: crate::output::plot::Decor {
                    note: validity_note(
                        &[
                            (args.reference, &c.reference_deflection_down),
                            (args.other, &c.other_deflection_down),
                        ],
                        row.span,
                    ),
                    ..crate::output::plot::Decor::default()
                },
                title: format!(
                    "{} vs {}: span {} m, {} m/s (RMSE {} m)",
                    args.other.name(),
                    args.reference.name(),
                    row.span,
                    row.speed,
                    crate::output::human_number(row.rmse)
                ),
                x_label: "load position x (m)".into(),
                y_label: "deflection under the load, down (m)".into(),
                series: vec![
                    Series {
                        label: args.reference.name().into(),
                        x: c.load_x.clone(),
                        y: c.reference_deflection_down.clone(),
                    },
                    Series {
                        label: args.other.name().into(),
                        x: c.load_x.clone(),
                        y: c.other_deflection_down.clone(),
                    },
                ],
            }
            .render(path)?;
        }
        return Ok(());
    }
    // Sweep: every combination, rows in a fixed order (span, speed, distance).
    let grid = SweepGrid {
        spans: args.spans.clone(),
        speeds: args.speeds.clone(),
        distances_to_support: args.distances_to_support.clone(),
    };
    let rows: Vec<(ComparisonRow, Option<f64>)> = compare_sweep(
        &base,
        args.reference.model(),
        args.other.model(),
        &args.numerics.options(),
        args.grid_points,
        &grid,
    )
    .map_err(|e| match e {
        // A value of a list flag is named by that flag (--speeds), not by the single-value
        // flag of the same parameter (--speed).
        cableride::Error::Parameter(mut p) if list_flag_names(&p.name, &grid) => {
            p.name = format!("{}s", p.name);
            cable_error(p.into())
        }
        other => cable_error(other),
    })?
    .into_iter()
    .map(|r| (r.row, r.distance_to_support))
    .collect();
    let table = Table::new()
        .with_f64("span_m", "m", rows.iter().map(|r| r.0.span).collect())
        .with_f64(
            "speed_m_per_s",
            "m/s",
            rows.iter().map(|r| r.0.speed).collect(),
        )
        .with_f64(
            "distance_to_support_m",
            "m",
            rows.iter().map(|r| r.1.unwrap_or(f64::NAN)).collect(),
        )
        .with_f64(
            "grid_start_x_m",
            "m",
            rows.iter().map(|r| r.0.grid_start_x).collect(),
        )
        .with_f64(
            "grid_end_x_m",
            "m",
            rows.iter().map(|r| r.0.grid_end_x).collect(),
        )
        .with_f64("rmse_m", "m", rows.iter().map(|r| r.0.rmse).collect())
        .with_f64(
            "rmse_over_span_percent_as_published",
            "%",
            rows.iter()
                .map(|r| r.0.rmse_over_span_percent_as_published)
                .collect(),
        )
        .with_f64(
            "rmse_over_reference_peak",
            "",
            rows.iter().map(|r| r.0.rmse_over_reference_peak).collect(),
        )
        .with_f64(
            "reference_peak_m",
            "m",
            rows.iter().map(|r| r.0.reference_peak).collect(),
        )
        .with_f64(
            "other_peak_m",
            "m",
            rows.iter().map(|r| r.0.other_peak).collect(),
        );
    if args.json {
        let mut doc = table.to_json();
        doc["reference_model"] = json!(args.reference.name());
        doc["other_model"] = json!(args.other.name());
        emit_json(&doc)?;
    } else {
        let mut s = format!(
            "{} vs {} (reference)\n  span_m    speed_m/s  dist_m   rmse_m        rmse/span_%(eq.20)  rmse/ref_peak\n",
            args.other.name(),
            args.reference.name()
        );
        for (r, d) in &rows {
            s += &format!(
                "  {:<9} {:<10} {:<8} {:<13} {:<19} {}\n",
                human_number(r.span),
                human_number(r.speed),
                d.map_or("-".to_string(), human_number),
                human_number(r.rmse),
                human_number(r.rmse_over_span_percent_as_published),
                human_number(r.rmse_over_reference_peak)
            );
        }
        emit(&s)?;
    }
    if let Some(path) = &args.out {
        table.write_csv(path)?;
    }
    Ok(())
}

/// Whether the parameter `name` was swept by a list flag of `grid` (`speed` by `--speeds`,
/// `span` by `--spans`).
fn list_flag_names(name: &str, grid: &SweepGrid) -> bool {
    (name == "speed" && !grid.speeds.is_empty()) || (name == "span" && !grid.spans.is_empty())
}

#[cfg(test)]
mod tests {
    use super::{ResponseModel, validity_note};

    /// A plot of the beam deflecting tens of metres on a 131 m span (Table 4, `cable compare
    /// --preset table4 --plot`) says it is outside the beam's validity; a beam deflection of
    /// 1 % of the span, the two spring-mass curves and the lumped-mass reference carry no note;
    /// eq. 17 as printed is always flagged.
    #[test]
    fn deflection_plots_flag_physics_outside_its_validity() {
        let fig27_like = [0.0, 20.0, 50.2, 30.0, 0.0];
        let two_spring = [0.0, 0.01, 0.015, 0.01, 0.0];
        let note = validity_note(
            &[
                (ResponseModel::Beam, &fig27_like),
                (ResponseModel::TwoSpring, &two_spring),
            ],
            131.0,
        )
        .expect("a 50 m beam deflection on a 131 m span is flagged");
        assert!(note.contains("Outside the beam model's validity"), "{note}");
        assert!(note.contains("50.2 m"), "{note}");
        assert_eq!(
            validity_note(&[(ResponseModel::Beam, &[0.0, 1.31, 0.0])], 131.0),
            None
        );
        assert_eq!(
            validity_note(
                &[
                    (ResponseModel::TwoSpringCorrected, &fig27_like),
                    (ResponseModel::LumpedMass, &two_spring)
                ],
                131.0
            ),
            None
        );
        assert!(
            validity_note(&[(ResponseModel::BeamAsPublished, &two_spring)], 131.0)
                .is_some_and(|n| n.contains("not a deflection"))
        );
    }
}
