//! `cableride catenary`: statics of one span.

use crate::args::{check_count, flag_error, library_flag_error};
use crate::output::plot::{Format, LinePlot, Series};
use crate::output::table::Table;
use crate::output::{emit, emit_json};
use anyhow::bail;
use cableride::cable::Catenary;
use cableride::cable::conductor::require_physical;
use cableride::reference;
use serde_json::json;
use std::path::PathBuf;

/// The default span: the thesis's 450 ft span as Table 2 set 1 prints it (137.1 m), with the
/// 8.1 ft ≈ 2.5 m sag of Table 1 (reference.rs names the three printings of this span).
const DEFAULT_SPAN_M: f64 = reference::TABLE2_SET1_SPAN;
const DEFAULT_SAG_M: f64 = reference::TABLE1_SAG;
/// Thesis Table 1 conductor: solid steel rod, radius 0.025 m, mass density 7847 kg/m³
/// (the 76 980 N/m³ weight density of Table 4 divided by 9.81 m/s², rounded): μ = π r² ρ.
const TABLE1_MASS_PER_LENGTH: f64 = std::f64::consts::PI
    * reference::TABLE1_RADIUS
    * reference::TABLE1_RADIUS
    * reference::ROUNDED_STEEL_MASS_DENSITY;

/// Flags of `cableride catenary`. Give two of `--span`, `--sag`, `--length` (or none for the
/// thesis's 450 ft span as Table 2 set 1 prints it: 137.1 m, sag 2.5 m).
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Horizontal distance between the supports, m.
    #[arg(long)]
    span: Option<f64>,
    /// Sag, m: mid-span drop below the supports (level span), or the largest vertical
    /// chord-to-cable distance (inclined span).
    #[arg(long)]
    sag: Option<f64>,
    /// Cable arc length between the supports, m.
    #[arg(long)]
    length: Option<f64>,
    /// Height of the right support above the left one, m (negative: below).
    #[arg(long, default_value_t = 0.0)]
    height_difference: f64,
    /// Cable mass per length, kg/m, for tensions (default: Table 1's 0.025 m steel rod,
    /// 15.41 kg/m).
    #[arg(long, default_value_t = TABLE1_MASS_PER_LENGTH)]
    mass_per_length: f64,
    /// Gravitational acceleration, m/s².
    #[arg(long, default_value_t = cableride::STANDARD_GRAVITY)]
    gravity: f64,
    /// Print one JSON object instead of the readable summary.
    #[arg(long)]
    json: bool,
    /// Number of evenly spaced points in x for `--out` and `--plot`.
    #[arg(long, default_value_t = 201)]
    points: usize,
    /// Write a CSV table of x, y, slope, radius of curvature, arc length and tension.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Draw the cable shape (.png or .svg).
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
}

/// Runs `cableride catenary`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let catenary = solve(&args)?;
    // The cable ranges of the moving-load models (cable::conductor::RANGES): a mass of
    // 1e308 kg/m once printed `inf N` tensions.
    let mass = require_physical("mass_per_length", args.mass_per_length).map_err(flag_error)?;
    let g = require_physical("gravity", args.gravity).map_err(flag_error)?;
    let points = check_count("--points", args.points, 2, 10_000_000)?;
    if let Some(path) = &args.plot {
        Format::of(path)?;
    }
    let w = mass * g;
    // The text summary shows the same numbers as the JSON one: refuse both alike.
    crate::output::check_json_finite(&summary_json(&catenary, mass, w))?;
    if args.json {
        emit_json(&summary_json(&catenary, mass, w))?;
    } else {
        emit(&summary_text(&catenary, mass, w))?;
    }
    if args.out.is_some() || args.plot.is_some() {
        let table = profile(&catenary, points, w);
        if let Some(path) = &args.out {
            table.write_csv(path)?;
        }
        if let Some(path) = &args.plot {
            shape_plot(&catenary, &table).render(path)?;
        }
    }
    Ok(())
}

fn solve(args: &Args) -> anyhow::Result<Catenary> {
    let h = args.height_difference;
    let result = match (args.span, args.sag, args.length) {
        (None, None, None) if h == 0.0 => Catenary::from_span_sag(DEFAULT_SPAN_M, DEFAULT_SAG_M),
        (Some(span), Some(sag), None) => Catenary::inclined_from_span_sag(span, h, sag),
        (Some(span), None, Some(length)) => Catenary::inclined_from_span_length(span, h, length),
        (None, Some(sag), Some(length)) if h == 0.0 => Catenary::from_length_sag(length, sag),
        (None, Some(_), Some(_)) => bail!(
            "--length with --sag describes a level span only; give --span with --height-difference"
        ),
        _ => bail!(
            "give exactly two of --span, --sag, --length (or none of them for the thesis's Table 1 span)"
        ),
    };
    let catenary = result.map_err(library_flag_error)?;
    check_physical(&catenary, args)?;
    Ok(catenary)
}

/// The physical ranges of a catenary this command reports on (the cable ranges of
/// `cableride::cable::ranges`): span in [0.1, 1e5] m and sag at least 1e-7 of the span. A sag
/// of 1e-301 m gave 300-digit tensions or inf; the flag that was given is named.
fn check_physical(c: &Catenary, args: &Args) -> anyhow::Result<()> {
    let (lo, hi) = cableride::cable::ranges::RANGES
        .iter()
        .find(|r| r.0 == "span")
        .map_or((0.1, 1e5), |r| r.2);
    let span = c.span();
    if !(lo..=hi).contains(&span) {
        let (flag, value) = match (args.span, args.length) {
            (Some(s), _) => ("--span", s),
            (None, Some(l)) => ("--length", l),
            (None, None) => ("--sag", args.sag.unwrap_or(DEFAULT_SAG_M)),
        };
        bail!(
            "{flag} = {} m gives a span of {} m, outside [{}, {}] m",
            cableride::error::format_value(value),
            cableride::error::format_approx(span),
            cableride::error::format_value(lo),
            cableride::error::format_value(hi)
        );
    }
    let min_ratio = cableride::cable::ranges::SAG_TO_SPAN.0;
    if c.sag().is_nan() || c.sag() < min_ratio * span {
        let (flag, value) = match (args.sag, args.length) {
            (Some(s), _) => ("--sag", s),
            (None, Some(l)) => ("--length", l),
            (None, None) => ("--span", span),
        };
        bail!(
            "{flag} = {} m gives a sag of {} m, below 1e-7 × span = {} m",
            cableride::error::format_value(value),
            cableride::error::format_approx(c.sag()),
            cableride::error::format_approx(min_ratio * span)
        );
    }
    Ok(())
}

fn summary_json(c: &Catenary, mass: f64, w: f64) -> serde_json::Value {
    let (left, right) = c.support_slope_angles();
    let (t_left, t_right) = c.support_tensions(w);
    json!({
        "span_m": c.span(),
        "height_difference_m": c.height_difference(),
        "sag_m": c.sag(),
        "midspan_sag_m": c.midspan_sag(),
        "a_m": c.a(),
        "b": c.b(),
        "c_m": c.c(),
        "arc_length_m": c.length(),
        "lowest_point_x_m": c.lowest_point_x(),
        "support_slope_deg": left.abs().max(right.abs()).to_degrees(),
        "support_slope_left_deg": left.to_degrees(),
        "support_slope_right_deg": right.to_degrees(),
        "min_radius_of_curvature_m": c.min_radius_of_curvature(),
        "mass_per_length_kg_per_m": mass,
        "weight_per_length_n_per_m": w,
        "horizontal_tension_n": c.horizontal_tension(w),
        "support_tension_left_n": t_left,
        "support_tension_right_n": t_right,
    })
}

fn summary_text(c: &Catenary, mass: f64, w: f64) -> String {
    let (left, right) = c.support_slope_angles();
    let (t_left, t_right) = c.support_tensions(w);
    let mut s = String::new();
    let kind = if c.height_difference() == 0.0 {
        "level"
    } else {
        "inclined"
    };
    s += &format!(
        "Catenary ({kind} span), y(x) = a cosh(x/a − b) + c, y up, x from the left support\n"
    );
    s += &format!("  span L                  {:>14.4} m\n", c.span());
    if c.height_difference() == 0.0 {
        s += &format!("  sag s                   {:>14.6} m\n", c.sag());
    } else {
        s += &format!(
            "  height difference h     {:>14.4} m\n",
            c.height_difference()
        );
        s += &format!("  sag (max chord-cable)   {:>14.6} m\n", c.sag());
        s += &format!("  mid-span sag            {:>14.6} m\n", c.midspan_sag());
    }
    s += &format!("  arc length S            {:>14.6} m\n", c.length());
    s += &format!(
        "  a = H/w                 {:>14.4} m   (parabolic estimate L²/8s = {:.4} m)\n",
        c.a(),
        c.span().powi(2) / (8.0 * c.sag())
    );
    s += &format!("  b                       {:>14.8}\n", c.b());
    s += &format!("  c                       {:>14.4} m\n", c.c());
    s += &format!("  lowest point at x       {:>14.4} m\n", c.lowest_point_x());
    s += &format!(
        "  support slopes          {:>+10.4}° left, {:+.4}° right\n",
        left.to_degrees(),
        right.to_degrees()
    );
    s += &format!(
        "  min radius of curvature {:>14.4} m\n",
        c.min_radius_of_curvature()
    );
    s += &format!("Tensions for μ = {mass:.4} kg/m (w = {w:.3} N/m)\n");
    s += &format!(
        "  horizontal H            {:>14.1} N\n",
        c.horizontal_tension(w)
    );
    s += &format!("  at supports             {t_left:>14.1} N left, {t_right:.1} N right\n");
    s
}

/// Evenly spaced profile table (x from 0 to L).
fn profile(c: &Catenary, points: usize, w: f64) -> Table {
    let xs: Vec<f64> = (0..points)
        .map(|i| c.span() * i as f64 / (points - 1) as f64)
        .collect();
    Table::new()
        .with_f64("x_m", "m", xs.clone())
        .with_f64("y_m", "m", xs.iter().map(|&x| c.height(x)).collect())
        .with_f64(
            "slope_deg",
            "deg",
            xs.iter().map(|&x| c.slope_angle(x).to_degrees()).collect(),
        )
        .with_f64(
            "radius_of_curvature_m",
            "m",
            xs.iter().map(|&x| c.radius_of_curvature(x)).collect(),
        )
        .with_f64(
            "arc_length_m",
            "m",
            xs.iter().map(|&x| c.arc_length_to(x)).collect(),
        )
        .with_f64(
            "tension_n",
            "N",
            xs.iter().map(|&x| c.tension(x, w)).collect(),
        )
}

fn shape_plot(c: &Catenary, table: &Table) -> LinePlot {
    let col = |name| match table.column(name).map(|c| &c.data) {
        Some(crate::output::table::ColumnData::F64(v)) => v.clone(),
        _ => Vec::new(),
    };
    LinePlot {
        decor: crate::output::plot::Decor::default(),
        title: format!(
            "Catenary: span {} m, sag {} m, arc length {} m",
            crate::output::human_number(c.span()),
            crate::output::human_number(c.sag()),
            crate::output::human_number(c.length())
        ),
        x_label: "x along the span (m)".into(),
        y_label: "height y (m)".into(),
        series: vec![
            Series {
                label: "cable".into(),
                x: col("x_m"),
                y: col("y_m"),
            },
            Series {
                label: "chord between supports".into(),
                x: vec![0.0, c.span()],
                y: vec![0.0, c.height_difference()],
            },
        ],
    }
}
