//! `cableride plan`: the fastest move whose residual rocking stays below a tolerance over an
//! uncertain band, beside the candidates (shapers, SI, tuned speed), each checked on the
//! nonlinear ride. The planner is `cableride::plan`; this module parses, calls and formats.

use crate::args::flag_name;
use crate::output::plot::{Drawable, LinePlot, Series, render_to_file};
use crate::output::table::{Table, json_number};
use crate::output::{emit, emit_json_allowing_null, human_number};
use anyhow::{Context, anyhow};
use cableride::plan::{
    BandMap, BandTable, ConstantBand, LinearRocking, MoveLimits, NonlinearCheck, OptimumSource,
    PlanOptions, PlanRequest, PlannedMove, ResidualTolerance, ScenarioPlan, plan_for_scenario,
    residual_over_band,
};
use cableride::scenario::Scenario;
use cableride::{Error, ParameterError};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Flags of `cableride plan`.
#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("band").required(true).args(["band_hz", "band_table"])))]
#[command(group(clap::ArgGroup::new("tolerance").required(true).args(["residual_deg", "residual_v"])))]
pub struct Args {
    /// Scenario TOML file (robot, cable, placement, solver); without it, the thesis's Table 7
    /// robot and cable, the ride ending at the far support's clamp.
    #[arg(value_name = "SCENARIO.toml")]
    scenario: Option<PathBuf>,
    /// Override a scenario key (repeatable), e.g. `--set robot.m_act=20`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Rest-to-rest distance, m (default: the scenario's command.distance).
    #[arg(long)]
    distance: Option<f64>,
    /// Largest speed, m/s (default: the scenario's command.max_velocity).
    #[arg(long)]
    max_velocity: Option<f64>,
    /// Largest acceleration, m/s² (default: the scenario's command.max_acceleration).
    #[arg(long)]
    max_acceleration: Option<f64>,
    /// Largest jerk, m/s³ (bounds each acceleration jump of the grid by max_jerk × h).
    #[arg(long)]
    max_jerk: Option<f64>,
    /// The rocking band's edges, Hz (LO = HI: one known frequency).
    #[arg(long, num_args = 2, value_names = ["LO", "HI"])]
    band_hz: Option<Vec<f64>>,
    /// A band that depends on position: CSV with columns position_m, band_low_hz,
    /// band_high_hz (m travelled from the start; linear in between, held beyond the ends).
    #[arg(long, value_name = "FILE.csv")]
    band_table: Option<PathBuf>,
    /// Damping ratio of the rocking mode, [0, 1) (default: the scenario's robot.damping_ratio).
    #[arg(long)]
    damping: Option<f64>,
    /// Tolerance: rocking semi-amplitude after the stop, degrees, at every band frequency.
    #[arg(long)]
    residual_deg: Option<f64>,
    /// Tolerance as the dimensionless V: residual relative to that of one acceleration step of
    /// max_acceleration.
    #[arg(long)]
    residual_v: Option<f64>,
    /// Longest move tried before the tolerance is declared infeasible, s (default: the
    /// rigid-body time plus 20 periods of the band's lowest frequency).
    #[arg(long, value_name = "S")]
    max_duration: Option<f64>,
    /// Band samples carrying a residual constraint (each result is checked on 10× as many).
    #[arg(long, default_value_t = 64)]
    band_samples: usize,
    /// Skip the nonlinear check of each command (faster).
    #[arg(long)]
    linear_only: bool,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// Write the optimum's command as optimum_command.csv (time, acceleration, velocity,
    /// position at each step) and the printed table as moves.csv (move, duration, residuals)
    /// into this directory (created if missing).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Draw the commands and their residual over the band (.svg or .png).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
}

/// The flag a planner parameter name comes from.
fn plan_flag(name: &str) -> String {
    match name {
        "band_low_hz" => "--band-hz LO".into(),
        "band_high_hz" => "--band-hz HI".into(),
        "position_m" => "--band-table position_m".into(),
        "band_table" => "--band-table".into(),
        "max_duration_s" => "--max-duration".into(),
        other => flag_name(other),
    }
}

/// A planner error worded with the user's flags (the band given by `--band-hz`).
fn plan_error(e: Error) -> anyhow::Error {
    plan_error_for(e, "--band-hz")
}

/// A planner error worded with the user's flags, the band given by `band_flag`.
fn plan_error_for(e: Error, band_flag: &str) -> anyhow::Error {
    match e {
        Error::Parameter(ParameterError {
            name,
            value,
            unit,
            allowed,
        }) => {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            // A band edge from a table is the table's column, not `--band-hz`.
            let flag = match name.as_str() {
                "band_low_hz" | "band_high_hz" if band_flag == "--band-table" => {
                    format!("--band-table {name}")
                }
                _ => plan_flag(&name),
            };
            anyhow!("{flag} = {value}{unit} is outside {allowed}")
        }
        Error::PlanBandReversed {
            low_hz,
            high_hz,
            position_m,
        } => anyhow!(
            "{band_flag}: LO = {low_hz} Hz is above HI = {high_hz} Hz{} (a reversed band); \
             allowed: LO ≤ HI",
            if position_m == 0.0 {
                String::new()
            } else {
                format!(" at position {position_m} m")
            }
        ),
        Error::PlanInfeasible { .. } => anyhow!("--residual-deg/--residual-v: {e}"),
        other => anyhow::Error::new(other),
    }
}

fn read_band_table(path: &Path) -> anyhow::Result<BandTable> {
    let mut reader = csv::Reader::from_path(path)
        .with_context(|| format!("reading band table {}", path.display()))?;
    let headers = reader.headers()?.clone();
    let want = ["position_m", "band_low_hz", "band_high_hz"];
    let columns: Vec<usize> = want
        .iter()
        .map(|w| {
            headers.iter().position(|h| h.trim() == *w).ok_or_else(|| {
                anyhow!(
                    "--band-table {}: missing column {w} (expected {})",
                    path.display(),
                    want.join(", ")
                )
            })
        })
        .collect::<anyhow::Result<_>>()?;
    let mut rows = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let record = record?;
        let value = |c: usize, name: &str| -> anyhow::Result<f64> {
            let text = record.get(columns[c]).unwrap_or("").trim();
            text.parse::<f64>().map_err(|_| {
                anyhow!(
                    "--band-table {} row {}: {name} = {text:?} is not a number",
                    path.display(),
                    i + 1
                )
            })
        };
        rows.push((value(0, want[0])?, value(1, want[1])?, value(2, want[2])?));
    }
    BandTable::new(&rows).map_err(|e| plan_error_for(e, "--band-table"))
}

/// Runs `cableride plan`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut scenario = match &args.scenario {
        Some(path) => crate::args::read_scenario_file(path)?,
        None => Scenario::default(),
    };
    scenario.apply_overrides(args.set.iter().map(String::as_str))?;
    let limits = MoveLimits {
        distance: args.distance.unwrap_or(scenario.command.distance),
        max_velocity: args.max_velocity.unwrap_or(scenario.command.max_velocity),
        max_acceleration: args
            .max_acceleration
            .unwrap_or(scenario.command.max_acceleration),
        max_jerk: args.max_jerk,
    };
    limits.validate().map_err(plan_error)?;
    let tolerance = match (args.residual_deg, args.residual_v) {
        (Some(d), _) => ResidualTolerance::Degrees(d),
        (None, Some(v)) => ResidualTolerance::Dimensionless(v),
        (None, None) => unreachable!("clap requires one tolerance"),
    };
    // Checked before the scenario so the error names the flag (the gain does not matter).
    tolerance.radians(1.0, 1.0).map_err(plan_error)?;
    let band: Box<dyn BandMap> = match (&args.band_hz, &args.band_table) {
        (Some(edges), _) => Box::new(ConstantBand::new(edges[0], edges[1]).map_err(plan_error)?),
        (None, Some(path)) => Box::new(read_band_table(path)?),
        (None, None) => unreachable!("clap requires one band"),
    };
    crate::args::check_count("--band-samples", args.band_samples, 1, 100_000)?;
    scenario.set_number("command.distance", limits.distance)?;
    scenario.set_number("command.max_velocity", limits.max_velocity)?;
    scenario.set_number("command.max_acceleration", limits.max_acceleration)?;
    let resolved = scenario.resolve().map_err(|e| match e {
        // The flags set these keys: name the flag (e.g. a distance longer than the cable).
        Error::Parameter(mut p) if p.name.starts_with("command.") => {
            p.name = p.name.trim_start_matches("command.").to_string();
            plan_error(Error::Parameter(p))
        }
        other => anyhow::Error::new(other),
    })?;
    let damping = args.damping.unwrap_or(resolved.robot.damping_ratio);
    let request = PlanRequest {
        limits,
        band: band.as_ref(),
        damping,
        tolerance,
        options: PlanOptions {
            band_samples: args.band_samples,
            max_duration_s: args.max_duration,
            ..PlanOptions::default()
        },
        verify: !args.linear_only,
    };
    let band_flag = if args.band_table.is_some() {
        "--band-table"
    } else {
        "--band-hz"
    };
    let plan = plan_for_scenario(&resolved, &request).map_err(|e| plan_error_for(e, band_flag))?;
    if args.json {
        emit_json_allowing_null(
            &summary_json(&plan, band.as_ref()),
            nullable_json_keys(args.linear_only),
        )?;
    } else {
        emit(&summary_text(&plan, &request))?;
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        command_table(&plan.plan.optimum).write_csv(&dir.join("optimum_command.csv"))?;
        moves_table(&plan, !args.linear_only).write_csv(&dir.join("moves.csv"))?;
    }
    if let Some(path) = &args.plot {
        let plant = LinearRocking {
            gain_rad_per_m_s2: plan.gain_rad_per_m_s2,
            damping,
        };
        render_to_file(&plots(&plan, band.as_ref(), plant), path)?;
    }
    Ok(())
}

fn rows(plan: &ScenarioPlan) -> Vec<(&PlannedMove, Option<&NonlinearCheck>)> {
    std::iter::once((&plan.plan.optimum, plan.optimum_check.as_ref()))
        .chain(
            plan.plan
                .candidates
                .iter()
                .zip(plan.candidate_checks.iter().map(Option::as_ref)),
        )
        .collect()
}

/// Keys of `plan --json` that may be `null`: `source_candidate` when the optimum is the grid's
/// (not a candidate's), and with `--linear-only` the nonlinear residuals it does not ride.
pub fn nullable_json_keys(linear_only: bool) -> &'static [&'static str] {
    if linear_only {
        &["source_candidate", "nonlinear_residual_deg"]
    } else {
        &["source_candidate"]
    }
}

fn nonlinear_deg(check: Option<&NonlinearCheck>) -> f64 {
    check.map_or(f64::NAN, |c| c.residual_rad.to_degrees())
}

fn source_text(source: &OptimumSource) -> String {
    match source {
        OptimumSource::Grid { intervals, solves } => {
            format!("conic solution on {intervals} intervals ({solves} solves)")
        }
        OptimumSource::Candidate {
            name,
            grid_duration_s,
            solves,
        } => {
            if grid_duration_s.is_nan() {
                format!("candidate {name} (the grid found none as fast; {solves} solves)")
            } else {
                format!(
                    "candidate {name} (faster than the grid's {grid_duration_s:.4} s; {solves} solves)"
                )
            }
        }
    }
}

fn summary_text(plan: &ScenarioPlan, request: &PlanRequest<'_>) -> String {
    let l = &request.limits;
    let (lo, hi) = request.band.band_hz(0.0);
    let p = &plan.plan;
    let mut s = format!(
        "Move plan: {} m, |v| ≤ {} m/s, |a| ≤ {} m/s²{}; band {lo}–{hi} Hz at the start{}, ζ = {}\n",
        l.distance,
        l.max_velocity,
        l.max_acceleration,
        l.max_jerk
            .map_or(String::new(), |j| format!(", |jerk| ≤ {j} m/s³")),
        if request.band.is_constant() {
            ""
        } else {
            " (varies along the move)"
        },
        request.damping
    );
    s += &format!(
        "  tolerance {}° residual at every band frequency ({} samples, checked on 10× more); \
         rigid-body lower bound {} s\n",
        human_number(p.tolerance_rad.to_degrees()),
        request.options.band_samples,
        human_number(p.lower_bound_s)
    );
    s += &format!("  optimum: {}\n", source_text(&p.source));
    if let Some(c) = plan.optimum_check {
        s += &format!(
            "  nonlinear check: the scenario's robot scaled to rock at {:.4} Hz (the band centre at the end)\n",
            c.frequency_hz
        );
    }
    s += "\n  candidate     duration_s  worst_residual_deg  nonlinear_residual_deg  within_limits  meets_tolerance\n";
    for (m, c) in rows(plan) {
        s += &format!(
            "  {:<12}  {:>10.4}  {:>18.6}  {:>22}  {:>13}  {:>15}\n",
            m.name,
            m.duration_s,
            m.worst_residual_rad.to_degrees(),
            // No check (--linear-only): say so rather than print NaN.
            c.map_or_else(
                || "skipped".to_string(),
                |c| format!("{:.6}", c.residual_rad.to_degrees())
            ),
            yes_no(m.within_limits),
            yes_no(m.meets_tolerance)
        );
    }
    s += "\n  worst_residual: largest linear-model residual over the band; nonlinear: the ride at the band centre.\n";
    s
}

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn summary_json(plan: &ScenarioPlan, band: &dyn BandMap) -> serde_json::Value {
    let p = &plan.plan;
    let o = &p.optimum;
    let mut acceleration = 0.0;
    let steps: Vec<serde_json::Value> = o
        .command
        .steps()
        .iter()
        .map(|s| {
            acceleration += s.delta_acceleration;
            json!({
                "time_s": json_number(s.time_s),
                "acceleration_m_per_s2": json_number(acceleration),
            })
        })
        .collect();
    let (source, source_candidate) = match &p.source {
        OptimumSource::Grid { .. } => ("grid", None),
        OptimumSource::Candidate { name, .. } => ("candidate", Some(name.clone())),
    };
    let (lo, hi) = band.band_hz(0.0);
    json!({
        "optimum": {
            "duration_s": json_number(o.duration_s),
            "worst_residual_deg": json_number(o.worst_residual_rad.to_degrees()),
            "nonlinear_residual_deg": json_number(nonlinear_deg(plan.optimum_check.as_ref())),
            "source": source,
            "source_candidate": source_candidate,
            "steps": steps,
        },
        "candidates": p.candidates.iter().zip(&plan.candidate_checks).map(|(c, chk)| json!({
            "name": c.name,
            "duration_s": json_number(c.duration_s),
            "worst_residual_deg": json_number(c.worst_residual_rad.to_degrees()),
            "nonlinear_residual_deg": json_number(nonlinear_deg(chk.as_ref())),
            "within_limits": c.within_limits,
            "meets_tolerance": c.meets_tolerance,
        })).collect::<Vec<_>>(),
        "tolerance_deg": json_number(p.tolerance_rad.to_degrees()),
        "lower_bound_s": json_number(p.lower_bound_s),
        "band_hz_at_start": [json_number(lo), json_number(hi)],
        "gain_deg_per_m_s2": json_number(plan.gain_rad_per_m_s2.to_degrees()),
    })
}

/// The command at each step: the acceleration from then on, velocity and position there.
fn command_table(m: &PlannedMove) -> Table {
    let steps = m.command.steps();
    let time: Vec<f64> = steps.iter().map(|s| s.time_s).collect();
    let mut a = 0.0;
    let acceleration: Vec<f64> = steps
        .iter()
        .map(|s| {
            a += s.delta_acceleration;
            a
        })
        .collect();
    let velocity = time.iter().map(|&t| m.command.velocity(t)).collect();
    let position = time.iter().map(|&t| m.command.position(t)).collect();
    Table::new()
        .with_f64("time_s", "s", time)
        .with_f64("acceleration_m_per_s2", "m/s²", acceleration)
        .with_f64("velocity_m_per_s", "m/s", velocity)
        .with_f64("position_m", "m", position)
}

/// The printed table as CSV: the optimum first, then every candidate, with their duration and
/// residuals (the nonlinear one only when the rides were checked: no NaN column).
fn moves_table(plan: &ScenarioPlan, nonlinear: bool) -> Table {
    let moves = rows(plan);
    let table = Table::new()
        .with_str(
            "move",
            std::iter::once("optimum".to_string())
                .chain(plan.plan.candidates.iter().map(|c| c.name.clone()))
                .collect(),
        )
        .with_f64(
            "duration_s",
            "s",
            moves.iter().map(|(m, _)| m.duration_s).collect(),
        )
        .with_f64(
            "worst_residual_deg",
            "deg",
            moves
                .iter()
                .map(|(m, _)| m.worst_residual_rad.to_degrees())
                .collect(),
        );
    if nonlinear {
        table.with_f64(
            "nonlinear_residual_deg",
            "deg",
            moves
                .iter()
                .map(|&(_, check)| nonlinear_deg(check))
                .collect(),
        )
    } else {
        table
    }
}

/// Two panels: the commands (optimum, best candidate, unshaped) and every move's residual
/// over the band.
struct PlanPlots {
    commands: LinePlot,
    residuals: LinePlot,
}

impl Drawable for PlanPlots {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> anyhow::Result<()> {
        let panels = root.split_evenly((2, 1));
        self.commands.draw(&panels[0])?;
        self.residuals.draw(&panels[1])?;
        Ok(())
    }
}

fn plots(plan: &ScenarioPlan, band: &dyn BandMap, plant: LinearRocking) -> PlanPlots {
    let p = &plan.plan;
    let mut shown: Vec<&PlannedMove> = vec![&p.optimum];
    if let Some(best) = p.best_candidate() {
        shown.push(best);
    }
    shown.push(&p.candidates[0]);
    let commands = shown
        .iter()
        .map(|m| {
            let (mut x, mut y) = (vec![0.0], vec![0.0]);
            let mut a = 0.0;
            for s in m.command.steps() {
                x.push(s.time_s);
                y.push(a);
                a += s.delta_acceleration;
                x.push(s.time_s);
                y.push(a);
            }
            Series {
                label: plot_label(&m.name),
                x,
                y,
            }
        })
        .collect();
    // The optimum, the best candidate and the usual shapers (ZV, SI), with the tolerance.
    let mut curves: Vec<&PlannedMove> = shown[..shown.len() - 1].to_vec();
    for name in ["bcb+zv", "bcb+si"] {
        let already = curves.iter().any(|m| m.name == name);
        if let Some(c) = p
            .candidates
            .iter()
            .find(|c| c.name == name)
            .filter(|_| !already)
        {
            curves.push(c);
        }
    }
    let residuals: Vec<Series> = curves
        .into_iter()
        .map(|m| {
            let (f, r) = residual_over_band(band, plant, &m.command, 200);
            Series {
                label: plot_label(&m.name),
                x: f,
                y: r.into_iter().map(f64::to_degrees).collect(),
            }
        })
        .collect();
    let tolerance_deg = p.tolerance_rad.to_degrees();
    PlanPlots {
        commands: LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: "Acceleration commands".into(),
            x_label: "time (s)".into(),
            y_label: "acceleration (m/s²)".into(),
            series: commands,
        },
        residuals: LinePlot {
            // The tolerance dashed, as V_tol is on the shaper plots.
            decor: crate::output::plot::Decor {
                y_lines: vec![(
                    tolerance_deg,
                    format!("tolerance {}°", crate::output::human_number(tolerance_deg)),
                )],
                ..crate::output::plot::Decor::default()
            },
            title: format!(
                "Linear-model residual over the band (tolerance {}°)",
                crate::output::human_number(tolerance_deg)
            ),
            x_label: "frequency at the start of the move (Hz)".into(),
            // The linearised model's semi-amplitude after the stop (plan::residual_over_band).
            y_label: "semi-amplitude (deg)".into(),
            series: residuals,
        },
    }
}

/// A planned move's legend label: the shaper it carries first, so the series takes that
/// shaper's colour in every figure (`bcb` → "unshaped (bcb)", `bcb+zv` → "ZV-shaped
/// (bcb+zv)", `bcb-tuned` → "tuned speed (bcb-tuned)"); the optimum keeps its name.
fn plot_label(name: &str) -> String {
    match name.split_once('+') {
        Some(("bcb", shaper)) => format!("{}-shaped ({name})", shaper.to_ascii_uppercase()),
        _ if name == "bcb" => "unshaped (bcb)".into(),
        _ if name == "bcb-tuned" => "tuned speed (bcb-tuned)".into(),
        _ => name.into(),
    }
}

#[cfg(test)]
mod plot_tests {
    use super::plot_label;
    use crate::output::plot::shaper_colour;

    /// The plan figure's moves take the colours their shapers have in every other figure
    /// (unshaped grey, ZV blue, SI black), and the optimum one no shaper has.
    #[test]
    fn planned_moves_take_their_shapers_colours() {
        for (name, shaper) in [
            ("bcb", "unshaped"),
            ("bcb+zv", "zv"),
            ("bcb+si", "si"),
            ("bcb+ei", "ei"),
        ] {
            assert_eq!(
                shaper_colour(&plot_label(name)),
                shaper_colour(shaper),
                "{name} → {}",
                plot_label(name)
            );
        }
        let optimum = shaper_colour(&plot_label("optimum")).expect("optimum has a fixed colour");
        for shaper in [
            "unshaped", "zv", "zvd", "zvdd", "zvddd", "mzv", "ei", "ei2", "ei3", "umzv", "si",
            "custom",
        ] {
            assert_ne!(
                Some(optimum),
                shaper_colour(shaper),
                "optimum coloured as {shaper}"
            );
        }
        assert_eq!(shaper_colour(&plot_label("bcb-tuned")), None);
    }
}
