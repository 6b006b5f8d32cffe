//! Beyond the thesis (issue 17, item 5): the coupled frequency map along a span. The Table 7
//! robot stands on the loaded lumped ASTER570 conductor (physics.md §14, §15); at each position
//! the lowest in-plane and out-of-plane coupled modes, each with the robot's share, beside the
//! rigid-path rocking frequency the shapers are designed at (§17). Everything is computed by
//! [`coupled_modes_for_scenario`] and [`rigid_path_check`]; this module only picks and plots.

use super::ch3::{TABLE7_RIDE, scenario};
use super::{Assessment, Figure, Generator, Plot};
use crate::output::modes_plot::map_plot;
use crate::output::plot::{Decor, LinePanels, LinePlot, Series};
use crate::output::table::Table;
use cableride::cable::lumped::CoupledMode;
use cableride::scenario::modes::{
    ModesRequest, ModesStudy, PositionModes, coupled_modes_for_scenario,
};
use cableride::scenario::rigid_path::{RIGID_PATH_SHAPERS, rigid_path_check};

/// Figure id (file stem and `--only` name).
pub const ID: &str = "coupled-frequency-map";
/// The case of the map, as scenario keys over the Table 7 ride: physics.md §17's ASTER570
/// 300 m span with a sag of 2 % of the span (level supports), where the rocking splits
/// between two modes near mid-span; 200 segments as in §17.
pub const CASE: [(&str, &str); 4] = [
    ("cable.conductor", "aster570"),
    ("cable.span", "300"),
    ("cable.sag", "6"),
    ("cable.segments", "200"),
];
/// Positions x_k = k L/(N + 1), k = 1 … N: odd, so that mid-span (k = 21) is one of them.
pub const POSITIONS: usize = 41;
/// Modes of each family computed, tabled and plotted.
pub const MODES: usize = 4;

pub(super) fn figures() -> Vec<(&'static str, &'static [&'static str], Generator)> {
    vec![(ID, &["ours", "coupled"], coupled_frequency_map)]
}

/// One family's modes at a position.
type Pick = fn(&PositionModes) -> &[CoupledMode];

fn in_plane(p: &PositionModes) -> &[CoupledMode] {
    &p.modes.in_plane
}

fn out_of_plane(p: &PositionModes) -> &[CoupledMode] {
    &p.modes.out_of_plane
}

/// The map's data: x, the rigid-path rocking frequency, then per family and mode its frequency,
/// robot share and rocking (in plane) or roll (out of plane) share.
fn map_table(study: &ModesStudy) -> Table {
    let col =
        |f: &dyn Fn(&PositionModes) -> f64| -> Vec<f64> { study.positions.iter().map(f).collect() };
    let mut t = Table::new().with_f64("x_m", "m", col(&|p| p.x_m)).with_f64(
        "rigid_path_rocking_hz",
        "Hz",
        col(&|_| study.rocking_rigid_path_hz),
    );
    for (family, angle, pick) in [
        ("in_plane", "rocking", in_plane as Pick),
        ("out_of_plane", "roll", out_of_plane),
    ] {
        for k in 0..MODES {
            let mode = |p: &PositionModes| pick(p).get(k).copied();
            let n = k + 1;
            t = t
                .with_f64(
                    &format!("{family}_{n}_hz"),
                    "Hz",
                    col(&|p| mode(p).map_or(f64::NAN, |m| m.frequency_hz)),
                )
                .with_f64(
                    &format!("{family}_{n}_robot"),
                    "",
                    col(&|p| mode(p).map_or(f64::NAN, |m| m.robot_energy_fraction)),
                )
                .with_f64(
                    &format!("{family}_{n}_{angle}"),
                    "",
                    col(&|p| mode(p).map_or(f64::NAN, |m| m.rocking_share)),
                );
        }
    }
    t
}

/// Two panels: the robot's share of each mode along the span, in plane and out of plane.
fn shares_plot(study: &ModesStudy) -> LinePanels {
    let x: Vec<f64> = study.positions.iter().map(|p| p.x_m).collect();
    let panel = |title: &str, pick: Pick| LinePlot {
        title: title.into(),
        x_label: "robot position x (m)".into(),
        y_label: "robot's energy share (0–1)".into(),
        series: (0..MODES)
            .map(|k| Series {
                label: format!("mode {}", k + 1),
                x: x.clone(),
                y: study
                    .positions
                    .iter()
                    .map(|p| pick(p).get(k).map_or(f64::NAN, |m| m.robot_energy_fraction))
                    .collect(),
            })
            .collect(),
        decor: Decor::default(),
    };
    LinePanels {
        panels: vec![
            panel(
                "Robot's share of each coupled in-plane mode (translation + rocking)",
                in_plane,
            ),
            panel(
                "Robot's share of each coupled out-of-plane mode (translation + roll)",
                out_of_plane,
            ),
        ],
    }
}

/// The mode of `modes` with the robot's largest energy share.
fn robot_mode(modes: &[CoupledMode]) -> Option<&CoupledMode> {
    modes
        .iter()
        .max_by(|a, b| a.robot_energy_fraction.total_cmp(&b.robot_energy_fraction))
}

/// The smallest over the positions of the rocking (roll) shares summed over a family's modes:
/// how much of a pure rocking (roll) the modes shown hold (1 over all modes, physics.md §17).
fn least_coverage(study: &ModesStudy, pick: Pick) -> f64 {
    study
        .positions
        .iter()
        .map(|p| pick(p).iter().map(|m| m.rocking_share).sum::<f64>())
        .fold(f64::INFINITY, f64::min)
}

/// The Table 7 scenario of the map.
fn map_scenario() -> anyhow::Result<cableride::scenario::Scenario> {
    Ok(scenario(TABLE7_RIDE, &CASE)?.0)
}

fn coupled_frequency_map() -> anyhow::Result<Figure> {
    let raw = map_scenario()?;
    let study = coupled_modes_for_scenario(
        &raw,
        &ModesRequest {
            along_span: Some(POSITIONS),
            count: MODES,
            ..ModesRequest::default()
        },
    )?;
    // The rigid-path shapers as the Table 7 ride designs them: its damping and EI tolerance.
    let (table7, _) = scenario(TABLE7_RIDE, &[])?;
    let damping = table7.resolve()?.shaper_mode.damping();
    let checks = rigid_path_check(&study, damping, table7.shaper.v_tol)?;
    let f_r = study.rocking_rigid_path_hz;
    let deviation = |c: &&cableride::scenario::rigid_path::RigidPathCheck| {
        c.robot_mode.frequency_hz / f_r - 1.0
    };
    let worst = checks
        .iter()
        .max_by(|a, b| deviation(a).abs().total_cmp(&deviation(b).abs()))
        .ok_or_else(|| anyhow::anyhow!("the map has no position"))?;
    let least = checks
        .iter()
        .min_by(|a, b| {
            a.robot_mode
                .robot_share
                .total_cmp(&b.robot_mode.robot_share)
        })
        .ok_or_else(|| anyhow::anyhow!("the map has no position"))?;
    let (f_lo, f_hi) = checks.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), c| {
        (
            lo.min(c.robot_mode.frequency_hz),
            hi.max(c.robot_mode.frequency_hz),
        )
    });
    let mut residual = [0.0_f64; 3];
    for c in &checks {
        for (w, v) in residual.iter_mut().zip(c.robot_mode.residual) {
            *w = w.max(v);
        }
    }
    let second = least.second_mode.map_or(String::new(), |m| {
        format!(
            ", where the next mode, {:.5} Hz, holds {:.3} of the robot (rocking share {:.3})",
            m.frequency_hz, m.robot_share, m.rocking_share
        )
    });
    let shapers: Vec<String> = RIGID_PATH_SHAPERS
        .iter()
        .map(|k| k.name().to_uppercase())
        .collect();
    // Out of plane: the mode holding most of the robot at each position.
    let roll: Vec<&CoupledMode> = study
        .positions
        .iter()
        .filter_map(|p| robot_mode(&p.modes.out_of_plane))
        .collect();
    let range = |f: fn(&CoupledMode) -> f64| {
        roll.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), m| {
            (lo.min(f(m)), hi.max(f(m)))
        })
    };
    let (roll_share_lo, roll_share_hi) = range(|m| m.robot_energy_fraction);
    let (roll_f_lo, roll_f_hi) = range(|m| m.frequency_hz);
    let ours = format!(
        "In plane, the robot mode (the mode with the robot's largest energy share) lies at \
         {f_lo:.5}–{f_hi:.5} Hz, f_c/f_r − 1 at most {:+.1e} (x = {:.1} m); its least robot \
         share is {:.3} (x = {:.1} m, f_c = {:.5} Hz){second}; the rigid-path {} shapers leave \
         V ≤ {:.1e} / {:.1e} / {:.1e} on it. Out of plane, the mode with the robot's largest \
         share holds {roll_share_lo:.3}–{roll_share_hi:.3} of it, at {roll_f_lo:.4}–\
         {roll_f_hi:.4} Hz. The {MODES} modes shown hold ≥ {:.4} of a pure rocking (in plane) \
         and ≥ {:.4} of a pure roll (out of plane) at every position.",
        deviation(&worst),
        worst.x_m,
        least.robot_mode.robot_share,
        least.x_m,
        least.robot_mode.frequency_hz,
        shapers.join(" / "),
        residual[0],
        residual[1],
        residual[2],
        least_coverage(&study, in_plane),
        least_coverage(&study, out_of_plane),
    );
    let note = format!(
        "Linear coupled modes of the robot standing on the loaded lumped cable (physics.md §14, \
         §15): {} kg on {} (μ = {} kg/m, EA = {} N), span {} m, sag {} m, level, {} \
         segments, at {POSITIONS} positions x_k = k L/{}; f_r = {f_r:.5} Hz is the rigid-path \
         rocking the shapers are designed at (ζ = {damping}), the robot mode as in §17. The \
         second plot gives each mode's robot share; modes are numbered by frequency, so where \
         two cross (out of plane at mid-span, where the antisymmetric cable mode has its node \
         under the robot and holds none of it) their curves swap. A standing robot, not a ride: how strongly \
         a ride excites each mode is not in these numbers (§17, not covered). The same map: \
         `cableride modes scenarios/table7-ride.toml{} --along-span {POSITIONS} --count {MODES}`.",
        crate::output::human_number(study.robot_mass_kg),
        study.conductor,
        crate::output::human_number(study.mass_per_length),
        crate::output::human_number(study.axial_stiffness),
        crate::output::human_number(study.span_m),
        crate::output::human_number(study.sag_m),
        study.segments,
        POSITIONS + 1,
        CASE.iter()
            .map(|(k, v)| format!(" --set {k}={v}"))
            .collect::<Vec<_>>()
            .concat(),
    );
    Ok(Figure {
        id: ID.into(),
        title: format!(
            "Coupled frequency map along the span: Table 7 robot on {}, {} m, sag {} m",
            study.conductor,
            crate::output::human_number(study.span_m),
            crate::output::human_number(study.sag_m)
        ),
        thesis: "Not in the thesis: the rocking frequency is taken on a rigid path (the cable \
                 does not move with the robot)."
            .into(),
        ours,
        assessment: Assessment::Beyond,
        note,
        table: map_table(&study),
        plots: vec![
            (String::new(), Plot::Panels(map_plot(&study))),
            ("-shares".into(), Plot::Panels(shares_plot(&study))),
        ],
    })
}
