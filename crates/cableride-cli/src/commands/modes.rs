//! `cableride modes`: the scenario's robot linearised on its loaded conductor (physics.md
//! §14, §15): the rigid-path rocking frequency, the coupled in-plane and out-of-plane modes
//! with each mode's robot and cable participation, at one position or along the span.

use crate::args::flag_error;
use crate::output::modes_plot::map_plot;
use crate::output::plot::Format;
use crate::output::table::{Table, json_number};
use crate::output::{emit, emit_json};
use cableride::cable::lumped::CoupledMode;
use cableride::scenario::Scenario;
use cableride::scenario::modes::{
    ModesRequest, ModesStudy, PositionModes, PositionSource, coupled_modes_for_scenario,
};
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};

/// How a mode's participation is measured (written into the JSON and the help).
pub const PARTICIPATION_RULE: &str = "kinetic-energy fractions of the mode shape under the mass \
matrix: robot = its translation with the pivot and its rocking (in plane) or roll (out of \
plane), cable = its nodes' masses; the two sum to 1. rocking_share: the fraction of a pure \
rocking (roll) motion with the pivot still that lies in the mode (over all modes of a family \
the shares sum to 1; physics.md §17)";

/// Flags of `cableride modes`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Scenario TOML file (as `simulate` reads it); without it, the thesis's Table 7 robot on
    /// the Table 7 span. The conductor is `cable.conductor` (default the rod),
    /// `cable.mass_per_length`, `cable.axial_stiffness`, read whatever `cable.model` says;
    /// the lumped cable has `cable.segments` segments (default 100).
    #[arg(value_name = "SCENARIO.toml")]
    scenario: Option<PathBuf>,
    /// Override a scenario key, e.g. `--set cable.conductor=aster570 --set cable.segments=200`
    /// (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Horizontal position of the robot, m from the left support, inside the span (default:
    /// where the scenario's ride starts).
    #[arg(long, value_name = "X", conflicts_with = "along_span")]
    at_x: Option<f64>,
    /// A map at N positions x_k = k L/(N + 1), k = 1 … N (N ≤ 10000, and N × segments ≤ 2e6).
    #[arg(long, value_name = "N")]
    along_span: Option<usize>,
    /// Modes of each family (in plane, out of plane), 1–50.
    #[arg(long, default_value_t = 6)]
    count: usize,
    /// Print one JSON object instead of the readable table.
    #[arg(long)]
    json: bool,
    /// With --along-span: write the map as CSV (one row per position).
    #[arg(long, value_name = "MAP.csv")]
    out: Option<PathBuf>,
    /// With --along-span: plot the coupled frequencies along the span (`.svg` or `.png`).
    #[arg(long, value_name = "MAP.svg|MAP.png")]
    plot: Option<PathBuf>,
}

/// Library parameter names in this command's flags (`at_x` → `--at-x`); key paths stay keys.
fn modes_error(e: cableride::Error) -> anyhow::Error {
    match e {
        cableride::Error::Parameter(p) if !p.name.contains('.') => flag_error(p),
        other => other.into(),
    }
}

/// Runs `cableride modes`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut scenario = match &args.scenario {
        Some(path) => {
            let text = crate::args::read_input_text(path, "scenario")?;
            let mut scenario = Scenario::from_toml_str(&text)
                .map_err(|e| anyhow::anyhow!("in scenario {}: {e}", path.display()))?;
            scenario.relative_to(path.parent().unwrap_or(Path::new("")));
            scenario
        }
        None => Scenario::default(),
    };
    scenario.apply_overrides(args.set.iter().map(String::as_str))?;
    for (flag, path) in [("--out", &args.out), ("--plot", &args.plot)] {
        if let (Some(path), None) = (path, args.along_span) {
            anyhow::bail!(
                "{flag} = {}: needs --along-span N (it writes the map along the span)",
                path.display()
            );
        }
    }
    if let Some(path) = &args.plot {
        // A wrong extension is refused before the work.
        Format::of(path)?;
    }
    let request = ModesRequest {
        at_x: args.at_x,
        along_span: args.along_span,
        count: args.count,
    };
    let study = coupled_modes_for_scenario(&scenario, &request).map_err(modes_error)?;
    let report = study_json(&study);
    if args.json {
        emit_json(&report)?;
    } else {
        emit(&study_text(&study))?;
    }
    if let Some(path) = &args.out {
        map_table(&study).write_csv(path)?;
    }
    if let Some(path) = &args.plot {
        map_plot(&study).render(path)?;
    }
    Ok(())
}

fn modes_json(modes: &[CoupledMode]) -> Value {
    Value::Array(
        modes
            .iter()
            .map(|m| {
                json!({
                    "frequency_hz": json_number(m.frequency_hz),
                    "robot_participation": json_number(m.robot_energy_fraction),
                    "cable_participation": json_number(m.cable_energy_fraction),
                    "rocking_share": json_number(m.rocking_share),
                })
            })
            .collect(),
    )
}

fn frequencies(modes: &[CoupledMode]) -> Vec<f64> {
    modes.iter().map(|m| m.frequency_hz).collect()
}

/// One position's entries.
fn position_json(p: &PositionModes) -> Map<String, Value> {
    let m = &p.modes;
    let mut o = Map::new();
    o.insert("at_x_m".into(), json_number(p.x_m));
    o.insert(
        "material_position_m".into(),
        json_number(p.material_position_m),
    );
    o.insert("pivot_x_m".into(), json_number(m.pivot[0]));
    o.insert("pivot_y_m".into(), json_number(m.pivot[1]));
    o.insert(
        "axis_slope_deg".into(),
        json_number(m.axis_slope_rad.to_degrees()),
    );
    o.insert("roll_inertia_kg_m2".into(), json_number(m.roll_inertia));
    o.insert(
        "roll_fixed_pivot_hz".into(),
        json_number(m.roll_fixed_pivot_hz),
    );
    o.insert(
        "coupled_in_plane_hz".into(),
        json!(frequencies(&m.in_plane)),
    );
    o.insert(
        "coupled_out_of_plane_hz".into(),
        json!(frequencies(&m.out_of_plane)),
    );
    o.insert("in_plane_modes".into(), modes_json(&m.in_plane));
    o.insert("out_of_plane_modes".into(), modes_json(&m.out_of_plane));
    if let Some((inp, out)) = &m.cable_alone_hz {
        o.insert("cable_alone_in_plane_hz".into(), json!(inp));
        o.insert("cable_alone_out_of_plane_hz".into(), json!(out));
    }
    o
}

/// The whole report: the conductor and robot, then the position's entries (one position) or
/// `map` (along the span).
pub fn study_json(s: &ModesStudy) -> Value {
    let mut o = Map::new();
    o.insert(
        "rocking_rigid_path_hz".into(),
        json_number(s.rocking_rigid_path_hz),
    );
    o.insert("conductor".into(), json!(s.conductor));
    o.insert(
        "mass_per_length_kg_per_m".into(),
        json_number(s.mass_per_length),
    );
    o.insert("axial_stiffness_n".into(), json_number(s.axial_stiffness));
    o.insert("span_m".into(), json_number(s.span_m));
    o.insert("sag_m".into(), json_number(s.sag_m));
    o.insert(
        "unstretched_length_m".into(),
        json_number(s.unstretched_length_m),
    );
    o.insert(
        "horizontal_tension_n".into(),
        json_number(s.horizontal_tension_n),
    );
    o.insert("segments".into(), json!(s.segments));
    o.insert("robot_mass_kg".into(), json_number(s.robot_mass_kg));
    o.insert("rocking_moment_kg_m".into(), json_number(s.body.moment));
    o.insert("rocking_inertia_kg_m2".into(), json_number(s.body.inertia));
    o.insert("roll_inertia_source".into(), json!(s.roll_inertia_source));
    o.insert("position_source".into(), json!(s.position_source.name()));
    o.insert("participation".into(), json!(PARTICIPATION_RULE));
    if s.position_source == PositionSource::AlongSpan {
        o.insert("along_span".into(), json!(s.positions.len()));
        o.insert(
            "map".into(),
            Value::Array(
                s.positions
                    .iter()
                    .map(|p| Value::Object(position_json(p)))
                    .collect(),
            ),
        );
    } else if let Some(p) = s.positions.first() {
        o.extend(position_json(p));
    }
    Value::Object(o)
}

fn study_text(s: &ModesStudy) -> String {
    let mut t = format!(
        "Coupled modes: the robot ({} kg) on {} (μ = {} kg/m, EA = {} N), span {} m, sag {} m, \
         {} segments\n  rigid-path rocking frequency {:.5} Hz\n",
        crate::output::human_number(s.robot_mass_kg),
        s.conductor,
        crate::output::human_number(s.mass_per_length),
        crate::output::human_number(s.axial_stiffness),
        crate::output::human_number(s.span_m),
        crate::output::human_number(s.sag_m),
        s.segments,
        s.rocking_rigid_path_hz
    );
    if s.position_source == PositionSource::AlongSpan {
        t += &format!(
            "  map at {} positions x = k L/(N + 1); lowest coupled frequencies (Hz):\n",
            s.positions.len()
        );
        t += "       x (m)   in plane: 1st      2nd   max robot   out of plane: 1st      2nd   max robot\n";
        let shown = s.positions.len().min(40);
        let stride = s.positions.len().div_ceil(shown);
        for p in s.positions.iter().step_by(stride) {
            let f = |v: &[CoupledMode], k: usize| v.get(k).map_or(f64::NAN, |m| m.frequency_hz);
            let share = |v: &[CoupledMode]| {
                v.iter()
                    .map(|m| m.robot_energy_fraction)
                    .fold(0.0, f64::max)
            };
            let m = &p.modes;
            t += &format!(
                "  {:10.3}   {:13.5} {:8.5}   {:9.3}   {:17.5} {:8.5}   {:9.3}\n",
                p.x_m,
                f(&m.in_plane, 0),
                f(&m.in_plane, 1),
                share(&m.in_plane),
                f(&m.out_of_plane, 0),
                f(&m.out_of_plane, 1),
                share(&m.out_of_plane)
            );
        }
        if stride > 1 {
            t += &format!("  (every {stride}th position shown; --json or --out for all)\n");
        }
        t += "  max robot: the largest robot participation among the family's --count modes\n";
        return t;
    }
    let Some(p) = s.positions.first() else {
        return t;
    };
    let m = &p.modes;
    t += &format!(
        "  robot at x = {:.3} m ({}), loaded pivot at y = {:.4} m, cable axis at {:.3}°\n  \
         roll inertia {:.4} kg m² ({}), roll with the pivot held still {:.5} Hz\n",
        p.x_m,
        s.position_source.name(),
        m.pivot[1],
        m.axis_slope_rad.to_degrees(),
        m.roll_inertia,
        s.roll_inertia_source,
        m.roll_fixed_pivot_hz
    );
    t += "\n  family         mode   frequency (Hz)   robot   cable\n";
    for (name, modes) in [("in plane", &m.in_plane), ("out of plane", &m.out_of_plane)] {
        for (k, mode) in modes.iter().enumerate() {
            t += &format!(
                "  {:<13} {:>5}   {:>14.5}   {:>5.3}   {:>5.3}\n",
                if k == 0 { name } else { "" },
                k + 1,
                mode.frequency_hz,
                mode.robot_energy_fraction,
                mode.cable_energy_fraction,
            );
        }
    }
    t += &format!("  robot, cable: {PARTICIPATION_RULE}\n");
    if let Some((inp, out)) = &m.cable_alone_hz {
        let list = |v: &[f64]| {
            v.iter()
                .map(|f| format!("{f:.5}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        t += &format!(
            "  the loaded cable alone (the robot's mass on its node, no rocking, no roll):\n    \
             in plane {} Hz\n    out of plane {} Hz\n",
            list(inp),
            list(out)
        );
    }
    t
}

/// The map as a table: one row per position.
fn map_table(s: &ModesStudy) -> Table {
    let col = |f: &dyn Fn(&PositionModes) -> f64| s.positions.iter().map(f).collect::<Vec<_>>();
    let mut t = Table::new()
        .with_f64("x_m", "m", col(&|p| p.x_m))
        .with_f64("material_position_m", "m", col(&|p| p.material_position_m))
        .with_f64("pivot_y_m", "m", col(&|p| p.modes.pivot[1]))
        .with_f64(
            "axis_slope_deg",
            "deg",
            col(&|p| p.modes.axis_slope_rad.to_degrees()),
        )
        .with_f64(
            "roll_fixed_pivot_hz",
            "Hz",
            col(&|p| p.modes.roll_fixed_pivot_hz),
        );
    let count = s
        .positions
        .iter()
        .map(|p| p.modes.in_plane.len().min(p.modes.out_of_plane.len()))
        .min()
        .unwrap_or(0);
    for (family, pick) in [
        (
            "in_plane",
            (|p: &PositionModes| &p.modes.in_plane) as fn(&PositionModes) -> &Vec<CoupledMode>,
        ),
        ("out_of_plane", |p: &PositionModes| &p.modes.out_of_plane),
    ] {
        for k in 0..count {
            let n = k + 1;
            t = t
                .with_f64(
                    &format!("{family}_{n}_hz"),
                    "Hz",
                    col(&|p| pick(p)[k].frequency_hz),
                )
                .with_f64(
                    &format!("{family}_{n}_robot"),
                    "",
                    col(&|p| pick(p)[k].robot_energy_fraction),
                )
                .with_f64(
                    &format!("{family}_{n}_cable"),
                    "",
                    col(&|p| pick(p)[k].cable_energy_fraction),
                )
                .with_f64(
                    &format!("{family}_{n}_rocking"),
                    "",
                    col(&|p| pick(p)[k].rocking_share),
                );
        }
    }
    t
}
