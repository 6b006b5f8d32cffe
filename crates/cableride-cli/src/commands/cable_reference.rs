//! The reference cable in the `cable` command (issue 6): `cable static` (elastic catenary
//! under the robot), `cable modes` (Irvine's linear theory, optionally the lumped-mass cable's
//! own small-oscillation frequencies) and `cable study` (the library's reference study,
//! `cableride::cable::study`, written as a table and plots).

use crate::args::check_count;
use crate::commands::cable_args::{ConductorArgs, cable_error};
use crate::output::plot::{Format, LinePlot, Series};
use crate::output::table::{Table, json_number};
use crate::output::{emit, emit_json};
use anyhow::bail;
use cableride::cable::compare::LoadTrajectory;
use cableride::cable::irvine::{IrvineCable, LinearTheoryCheck, MAX_SAG_TO_SPAN};
use cableride::cable::lumped::{LumpedCable, ModeSymmetry, StationaryMass};
use cableride::cable::study::{ReferenceStudyRow, ReferenceStudySpec, reference_study_case};
use serde_json::{Map, Value, json};
use std::path::PathBuf;

use cableride::cable::irvine::LINEAR_THEORY_TOLERANCE as LINEAR_TOLERANCE;

fn load_position(x_over_span: f64) -> anyhow::Result<f64> {
    if !(x_over_span.is_finite() && (0.0..=1.0).contains(&x_over_span)) {
        bail!("--load-position = {x_over_span} is outside [0, 1] (fraction of the span, x/L)");
    }
    Ok(x_over_span)
}

fn check_json(c: &LinearTheoryCheck) -> Value {
    json!({
        "linear_deflection_m": json_number(c.linear_deflection),
        "exact_deflection_m": json_number(c.exact_deflection),
        "relative_error": json_number(c.relative_error),
        "load_to_cable_weight": json_number(c.load_to_cable_weight),
        "within_range": c.within_range,
    })
}

// ---------------------------------------------------------------- static

/// Flags of `cable static`.
#[derive(clap::Args, Debug)]
pub struct StaticArgs {
    #[command(flatten)]
    case: ConductorArgs,
    /// Where the load stands, as a fraction x/L of the span (horizontal position of the
    /// loaded point).
    #[arg(long, default_value_t = 0.5)]
    load_position: f64,
    /// Also report the deflection under the load as it moves along the span.
    #[arg(long)]
    profile: bool,
    /// Points of the profile, evenly spaced in x/L over [0, 1].
    #[arg(long, default_value_t = 51)]
    points: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Write the profile (x_over_span, load_x_m, deflection_down_m, linear_deflection_down_m,
    /// horizontal_tension_n) as CSV (implies --profile).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Plot the profile and the loaded cable shape (.png or .svg; implies --profile).
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
}

/// Runs `cable static`.
pub fn run_static(args: StaticArgs) -> anyhow::Result<()> {
    let case = args.case.resolve()?;
    let xi = load_position(args.load_position)?;
    let points = check_count("--points", args.points, 2, 100_000)?;
    if let Some(path) = &args.plot {
        Format::of(path)?;
    }
    let elastic = case.elastic_catenary().map_err(cable_error)?;
    let irvine = IrvineCable::from_elastic(&elastic);
    let force = case.load.weight();
    let span = case.conductor.span;
    let (deflection, loaded) = elastic
        .point_load_deflection(xi * span, force)
        .map_err(cable_error)?;
    let check = irvine
        .check_point_load(&elastic, xi * span, force, LINEAR_TOLERANCE)
        .map_err(cable_error)?;
    let (t_left, t_right) = loaded.support_tensions();
    let mut report = Map::new();
    report.insert("deflection_under_load_m".into(), json_number(deflection));
    report.insert(
        "horizontal_tension_n".into(),
        json_number(loaded.horizontal_tension()),
    );
    report.insert(
        "unloaded_horizontal_tension_n".into(),
        json_number(elastic.horizontal_tension()),
    );
    report.insert("load_position_x_over_span".into(), json!(xi));
    report.insert("load_mass_kg".into(), json!(case.load.mass));
    report.insert("span_m".into(), json!(span));
    report.insert("sag_m".into(), json!(case.conductor.sag));
    report.insert(
        "unstretched_length_m".into(),
        json_number(elastic.unstretched_length()),
    );
    report.insert("support_tension_left_n".into(), json_number(t_left));
    report.insert("support_tension_right_n".into(), json_number(t_right));
    report.insert(
        "irvine_lambda_squared".into(),
        json_number(irvine.lambda_squared()),
    );
    report.insert("linear_theory".into(), check_json(&check));
    let want_profile = args.profile || args.out.is_some() || args.plot.is_some();
    let mut table = None;
    if want_profile {
        let xs: Vec<f64> = (0..points)
            .map(|k| k as f64 / (points - 1) as f64)
            .collect();
        let mut d = Vec::with_capacity(points);
        let mut lin = Vec::with_capacity(points);
        let mut h = Vec::with_capacity(points);
        for &x in &xs {
            let (dk, lk) = elastic
                .point_load_deflection(x * span, force)
                .map_err(cable_error)?;
            d.push(dk);
            h.push(lk.horizontal_tension());
            lin.push(irvine.point_load(x * span, force).deflection_down);
        }
        let rows: Vec<Value> = (0..points)
            .map(|k| {
                json!({
                    "x_over_span": xs[k],
                    "deflection_down_m": json_number(d[k]),
                    "linear_deflection_down_m": json_number(lin[k]),
                    "horizontal_tension_n": json_number(h[k]),
                })
            })
            .collect();
        report.insert("profile".into(), Value::Array(rows));
        table = Some(
            Table::new()
                .with_f64("x_over_span", "", xs.clone())
                .with_f64("load_x_m", "m", xs.iter().map(|x| x * span).collect())
                .with_f64("deflection_down_m", "m", d)
                .with_f64("linear_deflection_down_m", "m", lin)
                .with_f64("horizontal_tension_n", "N", h),
        );
    }
    if args.json {
        emit_json(&Value::Object(report))?;
    } else {
        let mut s = format!(
            "Elastic catenary under a {} kg load at x/L = {xi} (span {span} m, sag {} m)\n",
            case.load.mass, case.conductor.sag
        );
        s += &format!(
            "  deflection under the load   {deflection:.6} m (down, below the unloaded cable)\n"
        );
        s += &format!(
            "  horizontal tension          {:.1} N (unloaded {:.1} N)\n",
            loaded.horizontal_tension(),
            elastic.horizontal_tension()
        );
        s += &format!("  support tensions            {t_left:.1} N left, {t_right:.1} N right\n");
        s += &format!(
            "  Irvine λ²                   {:.4}; linear theory {:.6} m ({:.2} % off{})\n",
            irvine.lambda_squared(),
            check.linear_deflection,
            100.0 * check.relative_error,
            if check.within_range {
                ""
            } else {
                ": OUT OF RANGE, use the exact value"
            }
        );
        emit(&s)?;
    }
    if let (Some(table), Some(path)) = (&table, &args.out) {
        table.write_csv(path)?;
    }
    if let (Some(table), Some(path)) = (&table, &args.plot) {
        let col = |name: &str| match table.column(name).map(|c| &c.data) {
            Some(crate::output::table::ColumnData::F64(v)) => v.clone(),
            _ => Vec::new(),
        };
        // The loaded cable (as promised by --plot's help) above the moving-load profile.
        let samples = 400;
        let shape = |cable: &cableride::cable::ElasticCatenary| -> (Vec<f64>, Vec<f64>) {
            (0..=samples)
                .map(|k| {
                    cable.position(cable.unstretched_length() * f64::from(k) / f64::from(samples))
                })
                .unzip()
        };
        let (ux, uy) = shape(&elastic);
        let (lx, ly) = shape(&loaded);
        let load_x = xi * span;
        let unloaded_y = elastic.height_at_x(load_x);
        let shape_plot = LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: format!(
                "Cable under {} kg at x/L = {xi} (span {span} m, sag {} m)",
                case.load.mass, case.conductor.sag
            ),
            x_label: "x (m)".into(),
            y_label: "height y (m, up)".into(),
            series: vec![
                Series {
                    label: "unloaded".into(),
                    x: ux,
                    y: uy,
                },
                Series {
                    label: "loaded".into(),
                    x: lx,
                    y: ly,
                },
                Series {
                    label: format!("load: {deflection:.4} m down"),
                    x: vec![load_x, load_x],
                    y: vec![unloaded_y, unloaded_y - deflection],
                },
            ],
        };
        let profile_plot = LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: format!(
                "Static deflection under {} kg moving along the span ({span} m, sag {} m)",
                case.load.mass, case.conductor.sag
            ),
            x_label: "load position x (m)".into(),
            y_label: "deflection under the load, down (m)".into(),
            series: vec![
                Series {
                    label: "elastic catenary (exact)".into(),
                    x: col("load_x_m"),
                    y: col("deflection_down_m"),
                },
                Series {
                    label: "Irvine linear theory".into(),
                    x: col("load_x_m"),
                    y: col("linear_deflection_down_m"),
                },
            ],
        };
        crate::output::plot::LinePanels {
            panels: vec![shape_plot, profile_plot],
        }
        .render(path)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- modes

/// Flags of `cable modes`.
#[derive(clap::Args, Debug)]
pub struct ModesArgs {
    #[command(flatten)]
    case: ConductorArgs,
    /// Number of frequencies of each family.
    #[arg(long, default_value_t = 3)]
    count: usize,
    /// Also compute the lumped-mass cable's small-oscillation frequencies with N segments.
    #[arg(long)]
    segments: Option<usize>,
    /// With --segments: include the robot's mass standing at --load-position.
    #[arg(long)]
    with_load: bool,
    /// Where the robot stands for --with-load and for the linear-theory check, x/L.
    #[arg(long, default_value_t = 0.5)]
    load_position: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// Runs `cable modes`.
pub fn run_modes(args: ModesArgs) -> anyhow::Result<()> {
    let case = args.case.resolve()?;
    let count = check_count("--count", args.count, 1, 100)?;
    let xi = load_position(args.load_position)?;
    let elastic = case.elastic_catenary().map_err(cable_error)?;
    let irvine = IrvineCable::from_elastic(&elastic);
    let span = case.conductor.span;
    let sym = irvine.in_plane_symmetric_hz(count);
    let anti = irvine.in_plane_antisymmetric_hz(count);
    let out = irvine.out_of_plane_hz(count);
    let check = irvine
        .check_point_load(&elastic, xi * span, case.load.weight(), LINEAR_TOLERANCE)
        .map_err(cable_error)?;
    let mut notes = Vec::new();
    if !irvine.sag_within_range() {
        notes.push(format!(
            "sag/span = {:.4} exceeds {:.4} (1:8): Irvine's flat-sag theory is outside its range",
            case.conductor.sag / span,
            MAX_SAG_TO_SPAN
        ));
    }
    if check.relative_error > LINEAR_TOLERANCE {
        notes.push(format!(
            "the {} kg load deflects the cable {:.4} m exactly but {:.4} m by linear theory \
             ({:.1} % off): the robot changes the cable, linear theory is outside its range",
            case.load.mass,
            check.exact_deflection,
            check.linear_deflection,
            100.0 * check.relative_error
        ));
    }
    let in_range = notes.is_empty();
    let mut report = Map::new();
    report.insert(
        "irvine_lambda_squared".into(),
        json_number(irvine.lambda_squared()),
    );
    report.insert("in_plane_symmetric_hz".into(), json!(sym));
    report.insert("in_plane_antisymmetric_hz".into(), json!(anti));
    report.insert("out_of_plane_hz".into(), json!(out));
    report.insert(
        "horizontal_tension_n".into(),
        json_number(elastic.horizontal_tension()),
    );
    report.insert(
        "wave_speed_m_per_s".into(),
        json_number(irvine.wave_speed()),
    );
    report.insert("sag_to_span".into(), json!(case.conductor.sag / span));
    report.insert("linear_theory_in_range".into(), json!(in_range));
    report.insert("range_notes".into(), json!(notes));
    report.insert("linear_point_load_check".into(), check_json(&check));
    let mut lumped_text = String::new();
    if let Some(n) = args.segments {
        let n = check_count("--segments", n, 2, 100_000)?;
        let lumped = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).map_err(cable_error)?;
        let load = args.with_load.then(|| StationaryMass {
            mass: case.load.mass,
            material_position: elastic.material_at_x(xi * span),
        });
        let state = lumped.static_state(load).map_err(cable_error)?;
        let (modes, out_l) = lumped
            .natural_modes(&state, load, count)
            .map_err(cable_error)?;
        let names: Vec<&str> = modes
            .iter()
            .map(|m| match m.symmetry {
                ModeSymmetry::Symmetric => "symmetric",
                ModeSymmetry::Antisymmetric => "antisymmetric",
            })
            .collect();
        let freqs: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
        report.insert(
            "lumped_mass".into(),
            json!({
                "segments": n,
                "with_load": args.with_load,
                "in_plane_hz": freqs,
                "in_plane_symmetry": names,
                "out_of_plane_hz": out_l,
            }),
        );
        lumped_text = format!(
            "  lumped mass, {n} segments{}: in-plane {} Hz; out-of-plane {} Hz\n",
            if args.with_load {
                " with the robot"
            } else {
                ""
            },
            freqs
                .iter()
                .zip(&names)
                .map(|(f, s)| format!("{f:.4} ({})", &s[..4]))
                .collect::<Vec<_>>()
                .join(", "),
            list(&out_l)
        );
    }
    if args.json {
        emit_json(&Value::Object(report))?;
    } else {
        let mut s = format!(
            "Irvine linear theory: span {span} m, sag {} m, H = {:.1} N, c = {:.3} m/s, λ² = {:.4}\n",
            case.conductor.sag,
            elastic.horizontal_tension(),
            irvine.wave_speed(),
            irvine.lambda_squared()
        );
        s += &format!("  in-plane symmetric       {} Hz\n", list(&sym));
        s += &format!("  in-plane antisymmetric   {} Hz\n", list(&anti));
        s += &format!("  out-of-plane             {} Hz\n", list(&out));
        s += &lumped_text;
        if in_range {
            s += "  linear theory is within its range for this cable and load\n";
        }
        for n in &notes {
            s += &format!("  warning: {n}\n");
        }
        emit(&s)?;
    }
    Ok(())
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|f| format!("{f:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

// ---------------------------------------------------------------- comparison study

/// Flags of `cable study`.
#[derive(clap::Args, Debug)]
pub struct StudyArgs {
    /// Conductor presets to study (comma-separated).
    #[arg(long, value_delimiter = ',', default_values_t = ["table1".to_string(), "aster570".to_string(), "drake".to_string()])]
    conductors: Vec<String>,
    /// Thesis Table 2 sets (span/sag) to use, 1–7 (comma-separated).
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4, 5, 6, 7])]
    sets: Vec<usize>,
    /// Robot mass, kg.
    #[arg(long, default_value_t = 90.0)]
    load_mass: f64,
    /// Robot speed, m/s (the crossing covers the whole span).
    #[arg(long, default_value_t = 0.43)]
    speed: f64,
    /// Lumped-mass cable segments.
    #[arg(long, default_value_t = 200)]
    segments: usize,
    /// Lumped-mass largest time step, s.
    #[arg(long, default_value_t = 0.02)]
    max_step: f64,
    /// Directory for study_summary.csv and the plots of the first set (`--out` is a directory
    /// wherever a command writes several files; `--out-dir`, its old name, still works).
    #[arg(long = "out", visible_alias = "out-dir", value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// Plot format for the plots in --out.
    #[arg(long, default_value = "png")]
    plot_format: String,
    /// Print JSON rows instead of a Markdown table.
    #[arg(long)]
    json: bool,
}

/// Runs `cable study`: for each conductor preset and Table 2 span, the two spring-mass model
/// (as published and corrected) against the elastic catenary (static deflection under the
/// robot) and against the lumped-mass cable (dynamic response to the crossing); the library's
/// [`reference_study_case`] computes each row, this command writes the table and plots.
pub fn run_study(args: StudyArgs) -> anyhow::Result<()> {
    let format = match args.plot_format.as_str() {
        "png" | "svg" => args.plot_format.clone(),
        other => bail!("--plot-format = {other} is not one of png, svg"),
    };
    if let Some(dir) = &args.out_dir {
        std::fs::create_dir_all(dir)
            .map_err(|e| anyhow::anyhow!("creating {}: {e}", dir.display()))?;
    }
    let spec = ReferenceStudySpec {
        conductors: args.conductors.clone(),
        sets: args.sets.clone(),
        load_mass: args.load_mass,
        speed: args.speed,
        segments: args.segments,
        max_step: args.max_step,
    };
    let mut rows = Vec::new();
    for name in &args.conductors {
        for (k, &set) in args.sets.iter().enumerate() {
            let study = reference_study_case(name, set, &spec).map_err(|e| match e {
                e @ cableride::Error::UnknownPreset { .. } => {
                    anyhow::anyhow!("--conductors: {e}")
                }
                other => cable_error(other),
            })?;
            let (span, sag, mass, speed) = (
                study.case.conductor.span,
                study.case.conductor.sag,
                study.case.load.mass,
                study.case.load.speed,
            );
            if let (Some(dir), 0) = (&args.out_dir, k) {
                let xs = &study.static_x;
                LinePlot {
                    decor: crate::output::plot::Decor::default(),
                    title: format!(
                        "{name}: static deflection under {mass} kg, span {span} m, sag {sag} m"
                    ),
                    x_label: "load position x (m)".into(),
                    y_label: "static deflection under the load, down (m)".into(),
                    series: vec![
                        Series {
                            label: "elastic catenary (exact)".into(),
                            x: xs.clone(),
                            y: study.static_exact.clone(),
                        },
                        Series {
                            label: "two spring-mass, as published".into(),
                            x: xs.clone(),
                            y: study.static_published.clone(),
                        },
                        Series {
                            label: "two spring-mass, corrected".into(),
                            x: xs.clone(),
                            y: study.static_corrected.clone(),
                        },
                    ],
                }
                .render(&dir.join(format!("static_{name}.{format}")))?;
                let series = |label: &str, t: &LoadTrajectory| Series {
                    label: label.into(),
                    x: t.load_x.clone(),
                    y: t.deflection_down.clone(),
                };
                LinePlot {
                    decor: crate::output::plot::Decor::default(),
                    title: format!(
                        "{name}: crossing at {speed} m/s, span {span} m (lumped mass: {} segments)",
                        args.segments
                    ),
                    x_label: "load position x (m)".into(),
                    y_label: "deflection under the load, down (m)".into(),
                    series: vec![
                        series("lumped-mass cable (reference)", &study.lumped.trajectory),
                        series("two spring-mass, as published", &study.published.trajectory),
                        series("two spring-mass, corrected", &study.corrected.trajectory),
                    ],
                }
                .render(&dir.join(format!("dynamic_{name}.{format}")))?;
            }
            rows.push(study.row);
        }
    }
    let col = |f: &dyn Fn(&ReferenceStudyRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let table = Table::new()
        .with_str(
            "conductor",
            rows.iter().map(|r| r.conductor.clone()).collect(),
        )
        .with_f64("span_m", "m", col(&|r| r.span))
        .with_f64("sag_m", "m", col(&|r| r.sag))
        .with_f64(
            "irvine_lambda_squared",
            "",
            col(&|r| r.irvine_lambda_squared),
        )
        .with_f64(
            "static_exact_midspan_m",
            "m",
            col(&|r| r.static_exact_midspan),
        )
        .with_f64(
            "static_two_spring_published_midspan_m",
            "m",
            col(&|r| r.static_published_midspan),
        )
        .with_f64(
            "static_two_spring_corrected_midspan_m",
            "m",
            col(&|r| r.static_corrected_midspan),
        )
        .with_f64(
            "static_worst_relative_error_published",
            "",
            col(&|r| r.static_worst_relative_error_published),
        )
        .with_f64(
            "static_worst_relative_error_corrected",
            "",
            col(&|r| r.static_worst_relative_error_corrected),
        )
        .with_f64("lumped_peak_m", "m", col(&|r| r.lumped_peak))
        .with_f64(
            "two_spring_published_peak_m",
            "m",
            col(&|r| r.published_peak),
        )
        .with_f64(
            "two_spring_corrected_peak_m",
            "m",
            col(&|r| r.corrected_peak),
        )
        .with_f64("rmse_published_m", "m", col(&|r| r.rmse_published))
        .with_f64(
            "rmse_published_over_lumped_peak",
            "",
            col(&|r| r.rmse_published / r.lumped_peak),
        )
        .with_f64(
            "rmse_published_over_span_percent_as_published",
            "%",
            col(&|r| r.rmse_published_over_span_percent),
        )
        .with_f64("rmse_corrected_m", "m", col(&|r| r.rmse_corrected))
        .with_f64(
            "rmse_corrected_over_lumped_peak",
            "",
            col(&|r| r.rmse_corrected / r.lumped_peak),
        )
        .with_f64(
            "lumped_fundamental_hz",
            "Hz",
            col(&|r| r.lumped_fundamental_hz),
        );
    if let Some(dir) = &args.out_dir {
        table.write_csv(&dir.join("study_summary.csv"))?;
    }
    if args.json {
        emit_json(&table.to_json())?;
    } else {
        let mut s = String::from(
            "| conductor | span (m) | sag (m) | λ² | static mid exact (m) | as published (m) | corrected (m) | worst static error pub / corr | lumped peak (m) | RMSE pub (m) | RMSE pub / peak | RMSE pub / span (eq. 20) | RMSE corr / peak | f₁ lumped (Hz) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in &rows {
            s += &format!(
                "| {} | {:.1} | {:.1} | {:.1} | {:.4} | {:.4} | {:.4} | {:.0} % / {:.0} % | {:.4} | {:.4} | {:.2} | {:.4} % | {:.2} | {:.3} |\n",
                r.conductor,
                r.span,
                r.sag,
                r.irvine_lambda_squared,
                r.static_exact_midspan,
                r.static_published_midspan,
                r.static_corrected_midspan,
                100.0 * r.static_worst_relative_error_published,
                100.0 * r.static_worst_relative_error_corrected,
                r.lumped_peak,
                r.rmse_published,
                r.rmse_published / r.lumped_peak,
                r.rmse_published_over_span_percent,
                r.rmse_corrected / r.lumped_peak,
                r.lumped_fundamental_hz
            );
        }
        emit(&s)?;
    }
    Ok(())
}
