//! Thesis ch. III: the Expliner rocking on one pulley unit (Figs. 47–54, 57–68).

use super::claims::{self, Rocking};
use super::{Assessment, Figure, Generator, Plot};
use crate::output::plot::{Heatmap, LinePlot, Series};
use crate::output::table::Table;
use anyhow::Context;
use cableride::scenario::{RideRecord, RideResult, RideSweep, Run, Scenario};
use cableride::sweep::{Axis, Sweep};

/// The scenario files (also run by the test suite), compiled in so the binary is
/// self-contained.
pub const TABLE7_RIDE: &str = include_str!("../../../../scenarios/table7-ride.toml");
/// Figs. 61–64.
pub const DISTANCE_SWEEP: &str = include_str!("../../../../scenarios/distance-sweep.toml");
/// Fig. 65.
pub const SURFACE: &str = include_str!("../../../../scenarios/distance-speed-surface.toml");
/// Fig. 66.
pub const TRANSITION: &str = include_str!("../../../../scenarios/transition-riding.toml");
/// Fig. 67.
pub const LOWERING: &str = include_str!("../../../../scenarios/lowering.toml");
/// Fig. 68.
pub const CABLE_SETS: &str = include_str!("../../../../scenarios/cable-sets.toml");

/// Thesis Table 9 (= Table 2) span/sag sets, m.
pub const TABLE9: [(f64, f64); 7] = cableride::cable::conductor::TABLE2_SETS;

pub(super) fn figures() -> Vec<(&'static str, &'static [&'static str], Generator)> {
    vec![
        ("fig47", &["ch3", "ride"], fig47),
        ("fig48", &["ch3", "ride"], fig48),
        ("fig49", &["ch3", "ride"], fig49),
        ("fig50", &["ch3", "ride"], fig50),
        ("fig51", &["ch3", "ride"], fig51),
        ("fig52", &["ch3", "ride"], fig52),
        ("fig53", &["ch3", "ride"], fig53),
        ("fig54", &["ch3", "ride"], fig54),
        ("fig57", &["ch3", "distances"], fig57),
        ("fig58", &["ch3", "distances"], fig58),
        ("fig59", &["ch3", "distances"], fig59),
        ("fig60", &["ch3", "distances"], fig60),
        ("fig61", &["ch3", "residual-vs-distance"], fig61),
        ("fig62", &["ch3", "residual-vs-distance"], fig62),
        ("fig63", &["ch3", "residual-vs-distance"], fig63),
        ("fig64", &["ch3", "residual-vs-distance"], fig64),
        ("fig65", &["ch3", "surface"], fig65),
        ("fig66", &["ch3", "phases"], fig66),
        ("fig67", &["ch3", "phases"], fig67),
        ("fig68", &["ch3", "cable-sets"], fig68),
    ]
}

/// A scenario (and its sweep axes, if any) from embedded TOML text plus overrides.
pub(super) fn scenario(
    text: &str,
    overrides: &[(&str, &str)],
) -> anyhow::Result<(Scenario, Vec<Axis>)> {
    let cableride::scenario::SweepFile {
        scenario: mut s,
        axes,
    } = cableride::scenario::SweepFile::from_toml_str(text)?;
    for (k, v) in overrides {
        s.set(k, v)?;
    }
    Ok((s, axes))
}

fn simulate(text: &str, overrides: &[(&str, &str)]) -> anyhow::Result<RideResult> {
    let (s, _) = scenario(text, overrides)?;
    Ok(s.resolve()?.simulate()?)
}

fn deg(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| x.to_degrees()).collect()
}

fn label(run: &Run) -> String {
    if run.shaper.is_none() {
        "unshaped".into()
    } else {
        format!("{}-shaped", run.shaper_name().to_uppercase())
    }
}

/// Which time series of a run a figure shows.
#[derive(Clone, Copy)]
enum Quantity {
    Acceleration,
    Velocity,
    PivotX,
    PivotY,
    Theta,
}

impl Quantity {
    fn column(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Self::Acceleration => (
                "command_acceleration_m_per_s2",
                "m/s²",
                "path acceleration command (m/s²)",
            ),
            Self::Velocity => (
                "command_velocity_m_per_s",
                "m/s",
                "path velocity command (m/s)",
            ),
            Self::PivotX => (
                "pivot_acceleration_x_m_per_s2",
                "m/s²",
                "horizontal pivot acceleration Ẍ (m/s²)",
            ),
            Self::PivotY => (
                "pivot_acceleration_y_m_per_s2",
                "m/s²",
                "vertical pivot acceleration Ÿ (m/s²)",
            ),
            Self::Theta => ("theta_deg", "deg", "rocking angle θ (deg)"),
        }
    }

    fn values(self, run: &Run) -> Vec<f64> {
        let Some(ts) = run.series.as_ref() else {
            return Vec::new();
        };
        match self {
            Self::Acceleration => ts.command_acceleration.clone(),
            Self::Velocity => ts.command_velocity.clone(),
            Self::PivotX => ts.pivot_acceleration_x.clone(),
            Self::PivotY => ts.pivot_acceleration_y.clone(),
            Self::Theta => deg(&ts.theta),
        }
    }
}

/// A time-series figure of `quantity` for the runs selected by `which`.
fn series_figure(
    id: &str,
    title: &str,
    result: &RideResult,
    quantity: Quantity,
    which: impl Fn(&Run) -> bool,
) -> anyhow::Result<(Table, Plot)> {
    let runs: Vec<&Run> = result.runs.iter().filter(|r| which(r)).collect();
    let first = runs
        .first()
        .and_then(|r| r.series.as_ref())
        .context("no time series recorded")?;
    let (name, unit, axis) = quantity.column();
    let mut table = Table::new().with_f64("time_s", "s", first.time.clone());
    let mut series = Vec::new();
    for run in &runs {
        let v = quantity.values(run);
        // Runs of different durations are sampled to different ends: pad to a common length.
        let mut padded = v.clone();
        padded.resize(first.time.len(), f64::NAN);
        padded.truncate(first.time.len());
        table = table.with_f64(&format!("{name}_{}", run.shaper_name()), unit, padded);
        series.push(Series {
            label: label(run),
            x: run
                .series
                .as_ref()
                .map(|s| s.time.clone())
                .unwrap_or_default(),
            y: v,
        });
    }
    let plot = LinePlot {
        decor: crate::output::plot::Decor::default(),
        title: format!("{id}: {title}"),
        x_label: "time (s)".into(),
        y_label: axis.into(),
        series,
    };
    Ok((table, Plot::Line(plot)))
}

fn thesis_ride() -> anyhow::Result<RideResult> {
    simulate(TABLE7_RIDE, &[])
}

fn unshaped(r: &Run) -> bool {
    r.shaper.is_none()
}

/// What the thesis says about a figure, and why ours differs.
struct Claim {
    thesis: &'static str,
    note: &'static str,
}

/// Transient peak and residual of the run named `shaper`, deg (NaN if there is none).
fn rocking(r: &RideResult, shaper: &str) -> Rocking {
    run_of(r, shaper).map_or(
        Rocking {
            transient_deg: f64::NAN,
            residual_deg: f64::NAN,
        },
        |u| Rocking {
            transient_deg: u.metrics.transient_peak.to_degrees(),
            residual_deg: u.metrics.residual_amplitude.to_degrees(),
        },
    )
}

fn ride_figure(
    id: &str,
    title: &str,
    quantity: Quantity,
    which: fn(&Run) -> bool,
    claim: Claim,
    ours: impl Fn(&RideResult) -> String,
    assess: impl Fn(&RideResult) -> Assessment,
) -> anyhow::Result<Figure> {
    let result = thesis_ride()?;
    let (table, plot) = series_figure(id, title, &result, quantity, which)?;
    Ok(Figure {
        id: id.into(),
        title: title.into(),
        thesis: claim.thesis.into(),
        ours: ours(&result),
        assessment: assess(&result),
        note: claim.note.into(),
        table,
        plots: vec![(String::new(), plot)],
    })
}

/// Largest |value| of a time series of the run named `shaper`.
fn peak(r: &RideResult, shaper: &str, pick: fn(&cableride::robot::TimeSeries) -> &Vec<f64>) -> f64 {
    run_of(r, shaper)
        .and_then(|u| u.series.as_ref())
        .map_or(f64::NAN, |s| {
            pick(s).iter().fold(0.0f64, |m, v| m.max(v.abs()))
        })
}

fn run_of<'a>(r: &'a RideResult, shaper: &str) -> Option<&'a Run> {
    r.runs.iter().find(|run| run.shaper_name() == shaper)
}

fn fig47() -> anyhow::Result<Figure> {
    ride_figure(
        "fig47",
        "Unshaped (bang-coast-bang) acceleration input",
        Quantity::Acceleration,
        unshaped,
        Claim {
            thesis: "±1 m/s² pulses of 0.3 s around a coast, 3 m at 0.3 m/s (Table 7).",
            note: "",
        },
        |r| {
            let d = run_of(r, "none").map_or(f64::NAN, |u| u.metrics.command_duration);
            let a = peak(r, "none", |s| &s.command_acceleration);
            format!("±{a:.3} m/s² pulses; command duration {d:.3} s (3 m / 0.3 m/s + 0.3 s).")
        },
        |r| claims::fig47(peak(r, "none", |s| &s.command_acceleration)),
    )
}

fn fig48() -> anyhow::Result<Figure> {
    ride_figure(
        "fig48",
        "Velocity command",
        Quantity::Velocity,
        unshaped,
        Claim {
            thesis: "Trapezoidal velocity, peak 0.3 m/s.",
            note: "",
        },
        |r| {
            let v = peak(r, "none", |s| &s.command_velocity);
            format!("Trapezoid with peak {v:.4} m/s, exact (no sampling of the command).")
        },
        |r| claims::fig48(peak(r, "none", |s| &s.command_velocity)),
    )
}

fn fig49() -> anyhow::Result<Figure> {
    ride_figure(
        "fig49",
        "Horizontal component Ẍ of the pivot acceleration",
        Quantity::PivotX,
        unshaped,
        Claim {
            thesis: "Horizontal component much larger than the vertical one.",
            note: "The thesis's eqs. 40–44 use a normal vector that is not perpendicular to the tangent; \
         we use e_n = (−sin φ, cos φ) (physics.md §8).",
        },
        |r| {
            let peak = peak(r, "none", |s| &s.pivot_acceleration_x);
            format!("peak |Ẍ| = {peak:.4} m/s² (a cos φ − v² κ sin φ with φ ≈ 8° near the clamp).")
        },
        |r| {
            claims::pivot_components(
                peak(r, "none", |s| &s.pivot_acceleration_x),
                peak(r, "none", |s| &s.pivot_acceleration_y),
            )
        },
    )
}

fn fig50() -> anyhow::Result<Figure> {
    ride_figure(
        "fig50",
        "Vertical component Ÿ of the pivot acceleration",
        Quantity::PivotY,
        unshaped,
        Claim {
            thesis: "Vertical component much smaller than the horizontal one.",
            note: "",
        },
        |r| {
            let peak = peak(r, "none", |s| &s.pivot_acceleration_y);
            format!("peak |Ÿ| = {peak:.4} m/s² (a sin φ + v² κ cos φ): about tan 8° of Ẍ.")
        },
        |r| {
            claims::pivot_components(
                peak(r, "none", |s| &s.pivot_acceleration_x),
                peak(r, "none", |s| &s.pivot_acceleration_y),
            )
        },
    )
}

fn residual_text(r: &RideResult) -> String {
    let mut parts = Vec::new();
    for run in &r.runs {
        parts.push(format!(
            "{}: transient peak {:.2}°, residual {:.3}° (peak-to-peak {:.3}°), command {:.3} s",
            label(run),
            run.metrics.transient_peak.to_degrees(),
            run.metrics.residual_amplitude.to_degrees(),
            run.metrics.residual_peak_to_peak.to_degrees(),
            run.metrics.command_duration
        ));
    }
    parts.join("; ")
}

fn fig51() -> anyhow::Result<Figure> {
    ride_figure(
        "fig51",
        "Unshaped rocking oscillation, move distance 3 m",
        Quantity::Theta,
        unshaped,
        Claim {
            thesis: "Transient and residual rocking around the equilibrium (no amplitude stated).",
            note: "θ is measured from the posture with the upper link vertical (physics.md §8), so the \
         robot rocks about θ_eq ≈ 47°, not about 0.",
        },
        |r| {
            format!(
                "θ_eq = {:.3}°, f = {:.4} Hz; {}",
                r.equilibrium_angle.to_degrees(),
                r.natural_frequency_hz,
                residual_text(&RideResult {
                    runs: r.runs.iter().filter(|u| unshaped(u)).cloned().collect(),
                    ..r.clone()
                })
            )
        },
        |r| claims::fig51(r.natural_frequency_hz, rocking(r, "none").residual_deg),
    )
}

fn fig52() -> anyhow::Result<Figure> {
    ride_figure(
        "fig52",
        "ZV-shaped acceleration command",
        Quantity::Acceleration,
        |_| true,
        Claim {
            thesis: "ZV = [0.5 0.5; 0 1.05 s] (eq. 45) convolved with the command: 0.5 m/s² steps.",
            note: "The thesis rounds f to 0.47 Hz and t₂ to 1.05 s; the Table 7 robot's frequency is \
         0.4747 Hz, half period 1.0533 s (a ZV designed at 0.47 Hz leaves a small residual).",
        },
        |r| {
            let t2 = r.shaper_mode.damped_period() / 2.0;
            format!(
                "ZV for f = {:.4} Hz, ζ = {}: impulses 0.5, 0.5 at 0, {t2:.4} s; shaped command is \
                 the exact convolution (8 steps).",
                r.shaper_mode.frequency_hz(),
                r.shaper_mode.damping()
            )
        },
        |r| claims::fig52(r.shaper_mode.damped_period() / 2.0),
    )
}

fn fig53() -> anyhow::Result<Figure> {
    ride_figure(
        "fig53",
        "Shaped velocity",
        Quantity::Velocity,
        |_| true,
        Claim {
            thesis: "Shaped velocity reaches 0.3 m/s in two 0.5 m/s² stages; the move ends ~1 s later.",
            note: "",
        },
        |r| {
            let pen = run_of(r, "zv").map_or(f64::NAN, |z| z.time_penalty);
            format!("time penalty {pen:.4} s (= half the damped period).")
        },
        |r| claims::fig53(run_of(r, "zv").map_or(f64::NAN, |z| z.time_penalty)),
    )
}

fn fig54() -> anyhow::Result<Figure> {
    ride_figure(
        "fig54",
        "Unshaped and ZV-shaped rocking oscillation, 3 m",
        Quantity::Theta,
        |_| true,
        Claim {
            thesis: "ZV removes the transient and residual rocking; unshaped command ends at ≈ 11 s, \
         shaped at ≈ 12 s (penalty ≈ 1 s).",
            note: "The shaped residual is not exactly 0 on the nonlinear model (ZV is designed on the \
         linearised frequency; the catenary's slope and curvature change along the ride).",
        },
        residual_text,
        |r| {
            // The plot's time axis starts at 0; the command starts at the scenario's start time.
            let start = scenario(TABLE7_RIDE, &[]).map_or(f64::NAN, |(s, _)| s.command.start_time);
            let end =
                |shaper| run_of(r, shaper).map_or(f64::NAN, |u| start + u.metrics.command_duration);
            claims::fig54(end("none"), end("zv"), rocking(r, "none"), rocking(r, "zv"))
        },
    )
}

fn distance_figure(id: &str, distance: f64, thesis: &str) -> anyhow::Result<Figure> {
    let d = format!("{distance}");
    let result = simulate(TABLE7_RIDE, &[("command.distance", &d)])?;
    let title = format!("Unshaped and ZV-shaped rocking, move distance {distance} m");
    let (table, plot) = series_figure(id, &title, &result, Quantity::Theta, |_| true)?;
    Ok(Figure {
        id: id.into(),
        title,
        thesis: thesis.into(),
        ours: residual_text(&result),
        assessment: claims::distance_ride(
            distance,
            rocking(&result, "none"),
            rocking(&result, "zv"),
        ),
        note: "See fig61 for where the unshaped residual peaks and vanishes with distance; \
               docs/validation.md (Chapter III) compares the positions."
            .into(),
        table,
        plots: vec![(String::new(), plot)],
    })
}

fn fig57() -> anyhow::Result<Figure> {
    distance_figure(
        "fig57",
        2.0,
        "2 m: high unshaped residual (constructive interference); shaped: none, transient ≈ 2°.",
    )
}
fn fig58() -> anyhow::Result<Figure> {
    distance_figure(
        "fig58",
        2.52,
        "2.52 m: low unshaped residual (destructive interference).",
    )
}
fn fig59() -> anyhow::Result<Figure> {
    distance_figure("fig59", 2.78, "2.78 m: high unshaped residual.")
}
fn fig60() -> anyhow::Result<Figure> {
    distance_figure("fig60", 3.17, "3.17 m: low unshaped residual.")
}

/// The numeric axis values of one sweep point and its records (unshaped, shaped).
type PointRows = (Vec<f64>, Vec<RideRecord>);

/// Runs a sweep in memory and returns (axis values, rows) per point.
fn sweep_rows(base: Scenario, axes: Vec<Axis>) -> anyhow::Result<Vec<PointRows>> {
    let sweep = Sweep::new(&RideSweep, base, axes)?;
    let results = sweep.run(&RideSweep, 0..sweep.len(), |_| false, |_| {});
    results
        .into_iter()
        .map(|r| {
            let axes = r
                .axis_values
                .iter()
                .map(|v| match v {
                    cableride::sweep::AxisValue::Number(x) => *x,
                    cableride::sweep::AxisValue::Text(_) => f64::NAN,
                })
                .collect();
            let records = r
                .outcome
                .map_err(|e| anyhow::anyhow!("point {}: {e}", r.point))?;
            Ok((axes, records))
        })
        .collect()
}

/// The residual semi-amplitude of a sweep record, degrees (the sweep table's
/// `residual_amplitude_deg`).
fn residual_deg(r: &RideRecord) -> f64 {
    r.residual_amplitude.to_degrees()
}

/// Residual (unshaped, ZV) against distance at one speed.
fn residual_vs_distance(v: f64) -> anyhow::Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let (mut base, _) = scenario(DISTANCE_SWEEP, &[])?;
    base.set("command.max_velocity", &v.to_string())?;
    let axes = vec![Axis::range_step("command.distance", 2.0, 3.5, 0.01)?];
    let rows = sweep_rows(base, axes)?;
    let mut d = Vec::new();
    let mut none = Vec::new();
    let mut zv = Vec::new();
    for (axis, point_rows) in rows {
        d.push(axis[0]);
        for row in point_rows {
            match row.shaper {
                None => none.push(residual_deg(&row)),
                Some(_) => zv.push(residual_deg(&row)),
            }
        }
    }
    Ok((d, none, zv))
}

/// Local minima of `y` (interior points lower than both neighbours).
fn local_minima(x: &[f64], y: &[f64]) -> Vec<f64> {
    (1..y.len().saturating_sub(1))
        .filter(|&i| y[i] < y[i - 1] && y[i] <= y[i + 1])
        .map(|i| x[i])
        .collect()
}

fn residual_distance_figure(id: &str, v: f64, thesis: &str) -> anyhow::Result<Figure> {
    let (d, none, zv) = residual_vs_distance(v)?;
    let found = local_minima(&d, &none);
    let max_none = none.iter().fold(0.0f64, |m, x| m.max(*x));
    let max_zv = zv.iter().fold(0.0f64, |m, x| m.max(*x));
    let minima: Vec<String> = found.iter().map(|m| format!("{m:.2}")).collect();
    let title = format!("Residual rocking vs move distance, v_max = {v} m/s");
    let assessment = claims::residual_vs_distance(v, &d, &none, max_zv, &found);
    let table = Table::new()
        .with_f64("distance_m", "m", d.clone())
        .with_f64("residual_amplitude_unshaped_deg", "deg", none.clone())
        .with_f64("residual_amplitude_zv_deg", "deg", zv.clone());
    let plot = LinePlot {
        decor: crate::output::plot::Decor::default(),
        title: format!("{id}: {title}"),
        x_label: "move distance (m)".into(),
        y_label: "residual semi-amplitude (deg)".into(),
        series: vec![
            Series {
                label: "unshaped".into(),
                x: d.clone(),
                y: none,
            },
            Series {
                label: "ZV-shaped".into(),
                x: d,
                y: zv,
            },
        ],
    };
    Ok(Figure {
        id: id.into(),
        title,
        thesis: thesis.into(),
        ours: format!(
            "unshaped residual up to {max_none:.2}° (peak-to-peak {:.2}°), near zero at \
             {} m; ZV-shaped at most {max_zv:.4}°.",
            2.0 * max_none,
            minima.join(", ")
        ),
        assessment,
        note: "Zeros occur where the deceleration cancels the acceleration's vibration (coast \
               time close to a multiple of the rocking period). The thesis's amplitude axis \
               does not say semi-amplitude or peak-to-peak; our peak-to-peak values match its \
               numbers (fig65); docs/validation.md (Chapter III)."
            .into(),
        table,
        plots: vec![(String::new(), Plot::Line(plot))],
    })
}

fn fig61() -> anyhow::Result<Figure> {
    residual_distance_figure(
        "fig61",
        0.3,
        "Residual varies with distance (high at 2 and 2.78 m, low at 2.52 and 3.17 m); ZV residual is zero for every distance.",
    )
}
fn fig62() -> anyhow::Result<Figure> {
    residual_distance_figure(
        "fig62",
        0.4,
        "Same at 0.4 m/s; destructive interference at wider intervals as speed rises; ZV zero.",
    )
}
fn fig63() -> anyhow::Result<Figure> {
    residual_distance_figure("fig63", 0.5, "Same at 0.5 m/s; ZV zero.")
}
fn fig64() -> anyhow::Result<Figure> {
    residual_distance_figure("fig64", 0.6, "Same at 0.6 m/s; ZV zero.")
}

fn fig65() -> anyhow::Result<Figure> {
    let (base, axes) = scenario(SURFACE, &[])?;
    let xs: Vec<f64> = axis_numbers(&axes[0]);
    let ys: Vec<f64> = axis_numbers(&axes[1]);
    let rows = sweep_rows(base, axes)?;
    let mut z_none = vec![vec![f64::NAN; xs.len()]; ys.len()];
    let mut z_zv = z_none.clone();
    let (mut d, mut v, mut cn, mut cz) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (k, (axis, point_rows)) in rows.iter().enumerate() {
        let (i, j) = (k / ys.len(), k % ys.len());
        d.push(axis[0]);
        v.push(axis[1]);
        for row in point_rows {
            let value = residual_deg(row);
            if row.shaper.is_none() {
                z_none[j][i] = value;
                cn.push(value);
            } else {
                z_zv[j][i] = value;
                cz.push(value);
            }
        }
    }
    let max_at = |vel: f64| {
        let j = ys.iter().position(|y| (y - vel).abs() < 1e-9).unwrap_or(0);
        z_none[j].iter().fold(0.0f64, |m, x| m.max(*x))
    };
    let (m03, m06) = (max_at(0.3), max_at(0.6));
    let max_zv = cz.iter().fold(0.0f64, |m, x| m.max(*x));
    let table = Table::new()
        .with_f64("distance_m", "m", d)
        .with_f64("max_velocity_m_per_s", "m/s", v)
        .with_f64("residual_amplitude_unshaped_deg", "deg", cn)
        .with_f64("residual_amplitude_zv_deg", "deg", cz);
    let heat = |z, name: &str| Heatmap {
        z_limits: None,
        note: None,
        title: format!("fig65: {name} residual semi-amplitude"),
        x_label: "move distance (m)".into(),
        y_label: "v_max (m/s)".into(),
        z_label: "residual semi-amplitude (deg)".into(),
        x: xs.clone(),
        y: ys.clone(),
        z,
    };
    Ok(Figure {
        id: "fig65".into(),
        title: "Residual vs move distance and velocity (151 × 31 points)".into(),
        thesis: "Unshaped residual reaches 20° at 0.3 m/s and 39° at 0.6 m/s; ZV-shaped zero everywhere.".into(),
        ours: format!(
            "unshaped max {m03:.2}° at 0.3 m/s and {m06:.2}° at 0.6 m/s (peak-to-peak {:.2}° and \
             {:.2}°); ZV-shaped at most {max_zv:.4}° anywhere.",
            2.0 * m03,
            2.0 * m06
        ),
        assessment: claims::fig65(m03, m06, max_zv),
        note: "Our semi-amplitudes are about half the thesis's numbers and our peak-to-peak \
               values close to them, which suggests the thesis reports peak-to-peak swings; \
               docs/validation.md (Chapter III)."
            .into(),
        table,
        plots: vec![
            (String::new(), Plot::Heat(heat(z_none, "unshaped"))),
            ("-zv".into(), Plot::Heat(heat(z_zv, "ZV-shaped"))),
        ],
    })
}

fn axis_numbers(a: &Axis) -> Vec<f64> {
    a.numbers().unwrap_or_default()
}

fn phase_figure(
    id: &str,
    text: &str,
    title: &str,
    thesis: &str,
    assess: fn(&RideResult) -> Assessment,
) -> anyhow::Result<Figure> {
    let result = simulate(text, &[])?;
    let (table, plot) = series_figure(id, title, &result, Quantity::Theta, |_| true)?;
    Ok(Figure {
        id: id.into(),
        title: title.into(),
        thesis: thesis.into(),
        ours: residual_text(&result),
        assessment: assess(&result),
        note: "Counterweight moves follow Table 8 (1 m/s², 0.35 m/s, 0.75 m) and are not \
               shaped: the ZV-shaped residual that remains is what the counterweight move itself \
               leaves (the rocking is undamped, so it persists). The rocking frequency changes \
               with l_act (0.553 Hz at l_act = 0, 0.4747 Hz at 0.75 m); the ride shaper is \
               designed for the riding-phase value."
            .into(),
        table,
        plots: vec![(String::new(), plot)],
    })
}

fn fig66() -> anyhow::Result<Figure> {
    phase_figure(
        "fig66",
        TRANSITION,
        "Transition phase (0–5 s) then riding phase, unshaped and ZV-shaped",
        "Very low rocking during the transition phase; it barely affects the riding phase; ZV \
         reduces transient and residual vibration.",
        |r| {
            // Table 8: the ride starts at 5 s; before it only the counterweight moves.
            let transition =
                run_of(r, "none")
                    .and_then(|u| u.series.as_ref())
                    .map_or(f64::NAN, |s| {
                        s.time
                            .iter()
                            .zip(&s.theta_deviation)
                            .filter(|(t, _)| **t < 5.0)
                            .fold(0.0f64, |m, (_, d)| m.max(d.abs()))
                            .to_degrees()
                    });
            claims::fig66(transition, rocking(r, "none"), rocking(r, "zv"))
        },
    )
}

fn fig67() -> anyhow::Result<Figure> {
    phase_figure(
        "fig67",
        LOWERING,
        "Riding phase then lowering phase",
        "Very low rocking during the lowering phase, much lower than during riding.",
        |r| claims::fig67(rocking(r, "none"), rocking(r, "zv")),
    )
}

fn fig68() -> anyhow::Result<Figure> {
    let (base, axes) = scenario(CABLE_SETS, &[])?;
    let speeds = axis_numbers(&axes[0]);
    let (mut set_col, mut v_col, mut none_col, mut zv_col) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (k, (span, sag)) in TABLE9.iter().enumerate() {
        let mut s = base.clone();
        s.set("cable.span", &span.to_string())?;
        s.set("cable.sag", &sag.to_string())?;
        for (_, rows) in sweep_rows(s, axes.clone())? {
            set_col.push((k + 1) as f64);
            for row in rows {
                if row.shaper.is_none() {
                    none_col.push(residual_deg(&row));
                } else {
                    zv_col.push(residual_deg(&row));
                }
            }
        }
        v_col.extend(speeds.iter().copied());
    }
    // Unshaped for every speed, then ZV for every speed: the colour says the shaper, the
    // marker the speed (the k-th series of each group gets the k-th marker shape).
    let mut series = Vec::new();
    for (label, column) in [("unshaped", &none_col), ("ZV", &zv_col)] {
        for (i, v) in speeds.iter().enumerate() {
            let pick = |c: &[f64]| {
                (0..TABLE9.len())
                    .map(|k| c[k * speeds.len() + i])
                    .collect::<Vec<_>>()
            };
            series.push(Series {
                label: format!("{label}, {v} m/s"),
                x: (1..=TABLE9.len()).map(|k| k as f64).collect(),
                y: pick(column),
            });
        }
    }
    let max_zv = zv_col.iter().fold(0.0f64, |m, x| m.max(*x));
    let min_none = none_col.iter().fold(f64::INFINITY, |m, x| m.min(*x));
    let assessment = claims::fig68(&none_col, &zv_col);
    let table = Table::new()
        .with_f64("cable_set", "", set_col)
        .with_f64("max_velocity_m_per_s", "m/s", v_col)
        .with_f64("residual_amplitude_unshaped_deg", "deg", none_col)
        .with_f64("residual_amplitude_zv_deg", "deg", zv_col);
    Ok(Figure {
        id: "fig68".into(),
        title: "Residual for the seven Table 9 cable sets and four speeds (3 m to the clamp)".into(),
        thesis: "Unshaped amplitudes are larger for all cable spans; shaped residual zero for all sets and speeds.".into(),
        ours: format!("unshaped residual from {min_none:.2}° upward; ZV-shaped at most {max_zv:.4}° over all 28 rides."),
        assessment,
        note: "Each set is a level catenary from span and sag; the ride ends at the far support's clamp.".into(),
        table,
        plots: vec![(
            String::new(),
            Plot::Line(LinePlot {
                // On a log axis with markers: the ZV residuals, thousands of times smaller
                // than the unshaped ones, stay apart instead of overlapping at 0.
                decor: crate::output::plot::Decor {
                    markers: true,
                    log_y: true,
                    ..crate::output::plot::Decor::default()
                },
                title: "fig68: residual semi-amplitude per cable set (Table 9)".into(),
                x_label: "cable set (Table 9)".into(),
                y_label: "residual semi-amplitude (deg)".into(),
                series,
            }),
        )],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reproduce::Verdict;

    /// End to end: the Table 7 ride's computed ZV timing against eq. 45 (t₂ = 1.05 s, ±0.005 s)
    /// and §3.4's penalty (≈ 1 s, ±0.5 s); a shifted result changes the verdict.
    #[test]
    fn table7_ride_verdicts_follow_the_computed_ride() {
        let r = thesis_ride().unwrap();
        let t2 = r.shaper_mode.damped_period() / 2.0;
        assert_eq!(claims::fig52(t2).verdict(), Verdict::Agrees);
        assert_eq!(
            claims::fig52(t2 + 0.01).verdict(),
            Verdict::DoesNotReproduce
        );
        let penalty = run_of(&r, "zv").unwrap().time_penalty;
        assert_eq!(claims::fig53(penalty).verdict(), Verdict::Agrees);
        assert_eq!(
            claims::fig53(penalty + 0.6).verdict(),
            Verdict::DoesNotReproduce
        );
        // fig54: "ZV removes the residual"; a shaped residual as large as the unshaped one
        // does not reproduce it.
        let (none, zv) = (rocking(&r, "none"), rocking(&r, "zv"));
        let ends = |a: f64, b: f64| claims::fig54(11.0 + a, 12.0 + b, none, zv);
        assert_eq!(ends(0.3, 0.35).verdict(), Verdict::Agrees);
        let spoiled = Rocking {
            residual_deg: none.residual_deg,
            ..zv
        };
        assert_eq!(
            claims::fig54(11.3, 12.35, none, spoiled).verdict(),
            Verdict::DoesNotReproduce
        );
        // Ends 0.6 s late but 1 s apart: same finding.
        assert_eq!(ends(0.6, 0.6).verdict(), Verdict::SameFinding);
    }
}
