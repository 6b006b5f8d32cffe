//! `cableride simulate`: the Expliner robot rocking on a catenary, unshaped vs shaped.

use crate::output::plot::{LinePlot, Series};
use crate::output::table::{Table, json_number};
use crate::output::{emit, emit_json};
use anyhow::Context;
use cableride::scenario::{ResolvedScenario, RideResult, Run, Scenario};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Sampling interval used for `--out` when the scenario records nothing, s.
const DEFAULT_SAMPLE_INTERVAL_S: f64 = 0.01;

/// Flags of `cableride simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Scenario TOML file (sections [cable] [robot] [command] [counterweight] [shaper]
    /// [solver]); without it, the thesis's Table 7 ride (3 m at 0.3 m/s, 1 m/s², ending at
    /// the far support's clamp), unshaped and ZV-shaped.
    #[arg(value_name = "SCENARIO.toml")]
    scenario: Option<PathBuf>,
    /// Override a scenario key, e.g. `--set command.max_velocity=0.4 --set shaper.kind=zvd`
    /// (repeatable; an empty value resets the key to its default).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Print one JSON object instead of the readable comparison.
    #[arg(long)]
    json: bool,
    /// Write time series (CSV, one per run), plots of θ(t) and of the commands, and
    /// summary.json into this directory (created if missing).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Write an animation of the ride: `.html` a self-contained page (robot on its cable,
    /// unshaped and shaped side by side, θ(t) with a time cursor, play/pause and a scrubber;
    /// `#t=SECONDS` opens it paused there), `.svg` an animated SVG of the same.
    #[arg(long, value_name = "RIDE.html|RIDE.svg")]
    animate: Option<PathBuf>,
    /// Print the resolved scenario (every key, defaults filled in) as TOML and exit.
    #[arg(long)]
    dump_scenario: bool,
    /// Write what an IMU would log on the ride into this CSV (time_s, theta_deg,
    /// theta_rate_deg_per_s, command_velocity_m_per_s), for `cableride identify`.
    #[arg(long, value_name = "OUT.csv")]
    record: Option<PathBuf>,
    #[command(flatten)]
    imu: RecordArgs,
}

/// Flags of `simulate --record` (the synthetic IMU log).
#[derive(clap::Args, Debug)]
pub struct RecordArgs {
    /// White-noise standard deviation of the angle column, deg.
    #[arg(long, default_value_t = 0.0, requires = "record")]
    noise_deg: f64,
    /// White-noise standard deviation of the rate column, deg/s (default: --noise-deg's number).
    #[arg(long, requires = "record")]
    rate_noise_deg_per_s: Option<f64>,
    /// Sampling rate of the record, Hz.
    #[arg(long, default_value_t = 100.0, requires = "record")]
    sample_rate_hz: f64,
    /// Seed of the noise (the same seed gives the same record).
    #[arg(long, default_value_t = 1, requires = "record")]
    seed: u64,
    /// Constant bias of the angle column, deg.
    #[arg(long, default_value_t = 0.0, requires = "record")]
    bias_deg: f64,
    /// Drift of the angle column, deg/s.
    #[arg(long, default_value_t = 0.0, requires = "record")]
    drift_deg_per_s: f64,
    /// Constant bias of the rate column (gyro offset), deg/s.
    #[arg(long, default_value_t = 0.0, requires = "record")]
    rate_bias_deg_per_s: f64,
    /// Free decay recorded after the ride ends, s (sets solver.residual_window_periods).
    #[arg(long, default_value_t = 15.0, requires = "record")]
    decay_s: f64,
    /// Which run to record: `unshaped` (default when compared) or `shaped`.
    #[arg(long, requires = "record")]
    record_run: Option<String>,
}

/// Runs `cableride simulate`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut scenario = match &args.scenario {
        Some(path) => crate::args::read_scenario_file(path)?,
        None => Scenario::default(),
    };
    scenario.apply_overrides(args.set.iter().map(String::as_str))?;
    if let Some(path) = &args.animate {
        // Refuse a wrong extension before simulating.
        crate::output::animation::check_extension(path)?;
    }
    if (args.out.is_some() || args.animate.is_some()) && scenario.solver.sample_interval == 0.0 {
        scenario.solver.sample_interval = DEFAULT_SAMPLE_INTERVAL_S;
    }
    if args.record.is_some() {
        prepare_record(&mut scenario, &args.imu)?;
    }
    let resolved = scenario.resolve()?;
    if args.dump_scenario {
        return emit(&dump(&resolved)?);
    }
    let result = resolved.simulate()?;
    // Built before anything is printed: a ride that cannot be animated fails cleanly.
    let animation = match &args.animate {
        Some(_) => Some(crate::output::animation::Animation::of_ride(
            &resolved, &result,
        )?),
        None => None,
    };
    if args.json {
        emit_json(&summary_json(&resolved, &result))?;
    } else {
        emit(&summary_text(&resolved, &result))?;
    }
    if let Some(dir) = &args.out {
        write_outputs(dir, &resolved, &result)?;
    }
    if let Some(path) = &args.record {
        write_record(path, &result, &args.imu)?;
    }
    if let (Some(path), Some(animation)) = (&args.animate, &animation) {
        animation.write(path)?;
    }
    Ok(())
}

/// Checks the record flags and sets the sampling and the free-decay length.
fn prepare_record(scenario: &mut Scenario, imu: &RecordArgs) -> anyhow::Result<()> {
    let f = imu.sample_rate_hz;
    if !(f.is_finite() && f > 0.0 && f <= 1e5) {
        anyhow::bail!("--sample-rate-hz = {f} Hz is outside (0, 100000]");
    }
    for (flag, v) in [
        ("--noise-deg", imu.noise_deg),
        (
            "--rate-noise-deg-per-s",
            imu.rate_noise_deg_per_s.unwrap_or(0.0),
        ),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            anyhow::bail!("{flag} = {v} is outside [0, ∞)");
        }
    }
    for (flag, v) in [
        ("--bias-deg", imu.bias_deg),
        ("--drift-deg-per-s", imu.drift_deg_per_s),
        ("--rate-bias-deg-per-s", imu.rate_bias_deg_per_s),
    ] {
        if !v.is_finite() {
            anyhow::bail!("{flag} = {v} is not finite");
        }
    }
    if !(imu.decay_s.is_finite() && imu.decay_s >= 0.0 && imu.decay_s <= 3600.0) {
        anyhow::bail!("--decay-s = {} s is outside [0, 3600]", imu.decay_s);
    }
    if let Some(run) = &imu.record_run
        && run != "unshaped"
        && run != "shaped"
    {
        anyhow::bail!("--record-run = {run} is not a run; expected unshaped or shaped");
    }
    scenario.solver.sample_interval = 1.0 / f;
    let r = scenario.robot;
    r.validate()
        .map_err(|e| crate::args::flag_error(e.prefixed("robot.")))?;
    let periods = imu.decay_s * r.natural_frequency_hz(r.l_act);
    scenario.solver.residual_window_periods = scenario.solver.residual_window_periods.max(periods);
    Ok(())
}

fn write_record(path: &Path, result: &RideResult, imu: &RecordArgs) -> anyhow::Result<()> {
    let want_shaped = imu.record_run.as_deref() == Some("shaped");
    let run = result
        .runs
        .iter()
        .find(|r| r.shaper.is_some() == want_shaped)
        .or_else(|| result.runs.first())
        .context("the scenario has no run to record")?;
    let ts = run
        .series
        .as_ref()
        .context("the run has no time series (solver.method = \"linear\" records nothing)")?;
    let noise = cableride::identify::synthetic::ImuNoise {
        angle_noise_rad: imu.noise_deg.to_radians(),
        rate_noise_rad_per_s: imu
            .rate_noise_deg_per_s
            .unwrap_or(imu.noise_deg)
            .to_radians(),
        angle_bias_rad: imu.bias_deg.to_radians(),
        angle_drift_rad_per_s: imu.drift_deg_per_s.to_radians(),
        rate_bias_rad_per_s: imu.rate_bias_deg_per_s.to_radians(),
        seed: imu.seed,
    };
    let (angle, rate) =
        cableride::identify::synthetic::imu_record(&ts.time, &ts.theta, &ts.theta_rate, &noise);
    let deg = |v: &[f64]| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
    let (angle, rate) = (deg(&angle), deg(&rate));
    // Huge noise, bias or drift overflow the columns: refuse rather than write inf.
    for (column, values, flags) in [
        (
            "theta_deg",
            &angle,
            "--noise-deg, --bias-deg, --drift-deg-per-s",
        ),
        (
            "theta_rate_deg_per_s",
            &rate,
            "--rate-noise-deg-per-s, --rate-bias-deg-per-s",
        ),
    ] {
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            anyhow::bail!(
                "{flags}: the record's {column} is {} at t = {} s (too large to represent); \
                 nothing written to {}",
                values[k],
                ts.time[k],
                path.display()
            );
        }
    }
    Table::new()
        .with_f64("time_s", "s", ts.time.clone())
        .with_f64("theta_deg", "deg", angle)
        .with_f64("theta_rate_deg_per_s", "deg/s", rate)
        .with_f64(
            "command_velocity_m_per_s",
            "m/s",
            ts.command_velocity.clone(),
        )
        .write_csv(path)
}

fn dump(resolved: &ResolvedScenario) -> anyhow::Result<String> {
    let r = &resolved.robot;
    let mut s = String::from("# Resolved cableride scenario (every default filled in).\n");
    if let cableride::robot::PathModel::Catenary(c) = resolved.path.model() {
        s += &format!(
            "# cable: span {:.6} m, arc length {:.6} m, sag {:.6} m, support slopes {:.4}°\n",
            c.span(),
            c.length(),
            c.sag(),
            c.support_slope_angles().1.to_degrees()
        );
    }
    if let cableride::robot::PathModel::Loaded(p) = resolved.path.model() {
        s += &format!(
            "# cable: loaded path (the locus of the robot's own kink under {:.6} N), span {:.6} m, \
             arc length {:.6} m\n",
            p.force(),
            p.span(),
            cableride::robot::Path::length(p)
        );
    }
    s += &format!(
        "# robot: θ_eq = {:.4}°, f = {:.6} Hz at l_act = {} m\n",
        r.equilibrium_angle(r.l_act).to_degrees(),
        r.natural_frequency_hz(r.l_act),
        r.l_act
    );
    s += &format!(
        "# ride starts at arc length {:.6} m from the left support\n\n",
        resolved.path.cable_arc_length(resolved.start)
    );
    s += &resolved.filled.to_toml_string()?;
    Ok(s)
}

fn run_json(run: &Run) -> serde_json::Value {
    let m = &run.metrics;
    json!({
        "shaper": run.shaper_name(),
        "command_duration_s": json_number(m.command_duration),
        "time_penalty_s": json_number(run.time_penalty),
        "transient_peak_deg": json_number(m.transient_peak.to_degrees()),
        "residual_amplitude_deg": json_number(m.residual_amplitude.to_degrees()),
        "residual_peak_to_peak_deg": json_number(m.residual_peak_to_peak.to_degrees()),
        "residual_window_max_deg": json_number(m.residual_window_max.to_degrees()),
        "residual_window_peak_to_peak_deg": json_number(m.residual_window_peak_to_peak.to_degrees()),
        "linear_transient_peak_deg": json_number(run.linear_transient_peak.to_degrees()),
        "linear_residual_amplitude_deg": json_number(run.linear_residual_amplitude.to_degrees()),
        "rotates": m.rotates,
        "quiet_time_s": json_number(m.quiet_time),
        "accepted_steps": run.statistics.accepted_steps,
        "rejected_steps": run.statistics.rejected_steps,
        "rhs_evaluations": run.statistics.rhs_evaluations,
    })
}

/// The resolved cable with each value's source (issue 14, item 7: a partial cable spec shows
/// what was derived).
fn cable_json(resolved: &ResolvedScenario) -> serde_json::Value {
    let c = &resolved.cable;
    json!({
        "span_m": json_number(c.span_m),
        "length_m": json_number(c.length_m),
        "sag_m": json_number(c.sag_m),
        "sources": {
            "span": c.span.name(),
            "length": c.length.name(),
            "sag": c.sag.name(),
        },
    })
}

/// The cable line of the readable summary: `cable: span 200 m (given), …`.
fn cable_text(resolved: &ResolvedScenario) -> String {
    let c = &resolved.cable;
    let part = |name: &str, value: f64, source: cableride::scenario::CableValueSource| {
        let source = match source {
            cableride::scenario::CableValueSource::Given => "given",
            cableride::scenario::CableValueSource::Table7 => "Table 7 default",
            cableride::scenario::CableValueSource::Derived => "derived",
        };
        format!("{name} {} m ({source})", crate::output::human_number(value))
    };
    format!(
        "  cable: {}, {}, {}\n",
        part("span", c.span_m, c.span),
        part("length", c.length_m, c.length),
        part("sag", c.sag_m, c.sag)
    )
}

fn summary_json(resolved: &ResolvedScenario, result: &RideResult) -> serde_json::Value {
    json!({
        "cable": cable_json(resolved),
        "natural_frequency_hz": json_number(result.natural_frequency_hz),
        "equilibrium_angle_deg": json_number(result.equilibrium_angle.to_degrees()),
        "shaper_frequency_hz": json_number(result.shaper_mode.frequency_hz()),
        "shaper_damping": json_number(result.shaper_mode.damping()),
        "start_arc_length_m": json_number(result.start_arc_length),
        "runs": result.runs.iter().map(run_json).collect::<Vec<_>>(),
    })
}

fn summary_text(resolved: &ResolvedScenario, result: &RideResult) -> String {
    let sc = &resolved.filled;
    let mut s = String::new();
    s += &format!(
        "Expliner rocking ride: {} m at {} m/s, {} m/s², {} from arc length {:.3} m\n",
        sc.command.distance,
        sc.command.max_velocity,
        sc.command.max_acceleration,
        match sc.command.direction {
            cableride::robot::Direction::Forward => "forward",
            cableride::robot::Direction::Backward => "backward",
        },
        result.start_arc_length
    );
    s += &cable_text(resolved);
    s += &format!(
        "  natural frequency {:.6} Hz, equilibrium θ_eq = {:.4}° (l_act = {} m)\n",
        result.natural_frequency_hz,
        result.equilibrium_angle.to_degrees(),
        resolved.robot.l_act
    );
    let sh = &resolved.filled.shaper;
    s += &match (&resolved.shaper, sh.band_hz, &sh.from_file) {
        (Some((cableride::scenario::ShaperName::Si, _)), Some([lo, hi]), _) => format!(
            "  si shaper designed for {}–{} Hz (V ≤ {} over the band), ζ = {}\n\n",
            crate::output::human_number(lo),
            crate::output::human_number(hi),
            sh.v_tol,
            result.shaper_mode.damping()
        ),
        (Some((cableride::scenario::ShaperName::Custom, shaper)), _, source) => format!(
            "  custom shaper: {} impulses over {} s{}\n\n",
            shaper.impulses().len(),
            crate::output::human_number(shaper.duration()),
            source
                .as_ref()
                .map_or_else(String::new, |path| format!(", from {path}"))
        ),
        _ => format!(
            "  shaper designed at {:.6} Hz, ζ = {}\n\n",
            result.shaper_mode.frequency_hz(),
            result.shaper_mode.damping()
        ),
    };
    s += "  shaper  duration_s  penalty_s  transient_peak_deg  residual_amplitude_deg  residual_p2p_deg  linear_residual_deg\n";
    for run in &result.runs {
        let m = &run.metrics;
        s += &format!(
            "  {:<6}  {:>10.4}  {:>9.4}  {:>18.4}  {:>22.6}  {:>16.6}  {:>19.6}{}\n",
            run.shaper_name(),
            m.command_duration,
            run.time_penalty,
            m.transient_peak.to_degrees(),
            m.residual_amplitude.to_degrees(),
            m.residual_peak_to_peak.to_degrees(),
            run.linear_residual_amplitude.to_degrees(),
            if m.rotates { "  (flips over)" } else { "" }
        );
    }
    s += "\n  Amplitudes are semi-amplitudes max|θ − θ_eq| unless marked p2p (peak-to-peak).\n";
    s
}

/// Series table of one run.
fn series_table(run: &Run) -> Option<Table> {
    let ts = run.series.as_ref()?;
    let deg = |v: &[f64]| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
    Some(
        Table::new()
            .with_f64("time_s", "s", ts.time.clone())
            .with_f64("theta_deg", "deg", deg(&ts.theta))
            .with_f64("theta_minus_eq_deg", "deg", deg(&ts.theta_deviation))
            .with_f64("theta_rate_deg_per_s", "deg/s", deg(&ts.theta_rate))
            .with_f64(
                "command_acceleration_m_per_s2",
                "m/s²",
                ts.command_acceleration.clone(),
            )
            .with_f64(
                "command_velocity_m_per_s",
                "m/s",
                ts.command_velocity.clone(),
            )
            .with_f64(
                "pivot_acceleration_x_m_per_s2",
                "m/s²",
                ts.pivot_acceleration_x.clone(),
            )
            .with_f64(
                "pivot_acceleration_y_m_per_s2",
                "m/s²",
                ts.pivot_acceleration_y.clone(),
            )
            .with_f64("l_act_m", "m", ts.l_act.clone()),
    )
}

fn write_outputs(
    dir: &Path,
    resolved: &ResolvedScenario,
    result: &RideResult,
) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut theta = Vec::new();
    let mut accel = Vec::new();
    let mut velocity = Vec::new();
    for run in &result.runs {
        let Some(table) = series_table(run) else {
            continue;
        };
        table.write_csv(&dir.join(format!("rocking_{}.csv", run.shaper_name())))?;
        let ts = run.series.as_ref().expect("table implies series");
        let label = if run.shaper.is_none() {
            "unshaped".to_string()
        } else {
            format!("{}-shaped", run.shaper_name().to_uppercase())
        };
        theta.push(Series {
            label: label.clone(),
            x: ts.time.clone(),
            y: ts.theta.iter().map(|x| x.to_degrees()).collect(),
        });
        accel.push(Series {
            label: label.clone(),
            x: ts.time.clone(),
            y: ts.command_acceleration.clone(),
        });
        velocity.push(Series {
            label,
            x: ts.time.clone(),
            y: ts.command_velocity.clone(),
        });
    }
    if !theta.is_empty() {
        LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: "Rocking angle θ(t), unshaped vs shaped".into(),
            x_label: "time (s)".into(),
            y_label: "θ (deg)".into(),
            series: theta,
        }
        .render(&dir.join("theta.png"))?;
        LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: "Path acceleration command".into(),
            x_label: "time (s)".into(),
            y_label: "acceleration (m/s²)".into(),
            series: accel,
        }
        .render(&dir.join("command_acceleration.png"))?;
        LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: "Path velocity command".into(),
            x_label: "time (s)".into(),
            y_label: "velocity (m/s)".into(),
            series: velocity,
        }
        .render(&dir.join("command_velocity.png"))?;
    }
    let summary = serde_json::to_string_pretty(&summary_json(resolved, result))?;
    crate::output::atomic::write_atomic(&dir.join("summary.json"), |w| {
        w.write_all(summary.as_bytes())?;
        w.write_all(b"\n")?;
        Ok(())
    })
}
