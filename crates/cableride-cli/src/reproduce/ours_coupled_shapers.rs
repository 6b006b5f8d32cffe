//! Beyond the thesis (issue 17, item 5): the residual rocking the rigid-path shapers and the
//! coupling-aware ones leave after the Table 7 move centred on mid-span of the ASTER570 300 m
//! span, where the rocking splits between two coupled modes (physics.md §17), on the rigid
//! path and on the coupled ride (§18). The commands are
//! [`coupled_shaper_commands`]'s (the example `coupled_shapers` prints the same case in its
//! table); each runs through [`ResolvedScenario::simulate_command`] on both models. This
//! module only picks, runs and plots.

use super::{Assessment, Figure, Generator, Plot};
use crate::output::bar_chart::{BarChart, BarSeries};
use crate::output::human_number;
use crate::output::table::Table;
use cableride::scenario::coupled_shapers::{
    BEAT_MARGIN_PERIODS, CoupledShaper, DESIGN_MODES_SEGMENTS, SECOND_ROCKING_SHARE,
    coupled_shaper_commands,
};
use cableride::scenario::{CableModel, ResolvedScenario, Scenario};
use cableride_shaping::Command;
use rayon::prelude::*;

/// Figure id (file stem and `--only` name).
pub const ID: &str = "coupled-shaper-residuals";
/// The case, as scenario keys over the defaults (the Table 7 robot and move, 3 m at 0.3 m/s
/// and 1 m/s²): ASTER570, span 300 m, sag 6 m (2 % of the span), level, the ride centred on
/// mid-span, on the coupled cable at 634 segments: node passing at 1.34 f_r, still above the
/// rocking. The default, 950 (2 f_r), costs 1.6× as much, and the six coupled rides over the
/// 55-period window already take about 5 CPU minutes in a debug build at 634 (the golden test
/// runs `reproduce` so); the example `coupled_shapers` has the case at 950 and 1301 segments.
pub const CASE: [(&str, &str); 6] = [
    ("cable.model", "coupled"),
    ("cable.conductor", "aster570"),
    ("cable.span", "300"),
    ("cable.sag", "6"),
    ("command.placement", "mid_span"),
    ("cable.segments", "634"),
];
/// The shapers of the figure, left to right. The scheduled single-mode ZV is left out: the
/// move is symmetric about mid-span, so f_c is the same where it starts and ends and the
/// schedule is the ZV at f_c.
pub const SHAPERS: [CoupledShaper; 6] = [
    CoupledShaper::Unshaped,
    CoupledShaper::ZvRigidPath,
    CoupledShaper::ZvdRigidPath,
    CoupledShaper::EiRigidPath,
    CoupledShaper::ZvCoupledEnd,
    CoupledShaper::ScheduledTwoMode,
];

pub(super) fn figures() -> Vec<(&'static str, &'static [&'static str], Generator)> {
    vec![(ID, &["ours", "coupled"], coupled_shaper_residuals)]
}

/// The figure's scenario on the coupled cable.
pub fn case_scenario() -> anyhow::Result<Scenario> {
    let mut s = Scenario::default();
    for (k, v) in CASE {
        s.set(k, v)?;
    }
    Ok(s)
}

/// The same ride on the rigid path: no conductor, no segments.
fn rigid_scenario(coupled: &Scenario) -> Scenario {
    let mut s = coupled.clone();
    s.cable.model = CableModel::Rigid;
    s.cable.conductor = None;
    s.cable.segments = None;
    s
}

/// Residual semi-amplitudes, deg, of `commands` on `scenario`, in order.
fn residuals_deg(scenario: &ResolvedScenario, commands: &[Command]) -> anyhow::Result<Vec<f64>> {
    commands
        .par_iter()
        .map(|c| {
            Ok(scenario
                .simulate_command(c.clone())?
                .metrics
                .residual_amplitude
                .to_degrees())
        })
        .collect()
}

fn coupled_shaper_residuals() -> anyhow::Result<Figure> {
    let raw = case_scenario()?;
    let set = coupled_shaper_commands(&raw)?;
    let coupled = &set.scenario;
    let rigid = rigid_scenario(&raw).resolve()?;
    let commands: Vec<Command> = SHAPERS
        .iter()
        .map(|kind| {
            set.commands
                .iter()
                .find(|(k, _)| k == kind)
                .map(|(_, c)| c.clone())
                .ok_or_else(|| anyhow::anyhow!("no command for {}", kind.label()))
        })
        .collect::<anyhow::Result<_>>()?;
    let (on_rigid, on_coupled) = rayon::join(
        || residuals_deg(&rigid, &commands),
        || residuals_deg(coupled, &commands),
    );
    let (on_rigid, on_coupled) = (on_rigid?, on_coupled?);
    let cable = coupled
        .coupled
        .as_ref()
        .ok_or_else(|| anyhow::anyhow!("the case is not on the coupled cable"))?;
    let at = |kind: CoupledShaper, values: &[f64]| {
        SHAPERS
            .iter()
            .position(|k| *k == kind)
            .map_or(f64::NAN, |i| values[i])
    };
    let best_of = |aware: bool| {
        SHAPERS
            .iter()
            .zip(&on_coupled)
            .filter(|(k, _)| **k != CoupledShaper::Unshaped && k.coupling_aware() == aware)
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, v)| (*k, *v))
            .ok_or_else(|| anyhow::anyhow!("no shaper to compare"))
    };
    let (best_aware, best_aware_deg) = best_of(true)?;
    let (best_rigid_design, best_rigid_design_deg) = best_of(false)?;
    let zv_rigid_on_coupled = at(CoupledShaper::ZvRigidPath, &on_coupled);
    let ratio = zv_rigid_on_coupled / best_aware_deg;
    let d = &set.design;
    let f_r = d.rigid_path.frequency_hz();
    let second = d
        .second_end_hz
        .map_or("none".to_string(), |f| format!("{f:.5} Hz"));
    let list = |values: &[f64], kinds: &[CoupledShaper]| {
        kinds
            .iter()
            .map(|k| deg(at(*k, values)))
            .collect::<Vec<_>>()
            .join(" / ")
    };
    let rigid_designs = [
        CoupledShaper::ZvRigidPath,
        CoupledShaper::ZvdRigidPath,
        CoupledShaper::EiRigidPath,
    ];
    let ours = format!(
        "Residual semi-amplitude after the move, deg. Rigid path: unshaped {}; ZV / ZVD / EI \
         at f_r = {f_r:.5} Hz leave {}. Coupled ride ({} segments): unshaped {}; ZV / ZVD / EI \
         at f_r leave {}; the ZV at the coupled robot mode f_c = {:.5} Hz leaves {}; \
         ZV(f_c) ⊗ ZV(f₂), f₂ = {second}, leaves {}. The rigid-path ZV leaves {ratio:.1} × the best coupling-aware \
         residual on the coupled ride ({}, {}); of the rigid-path designs the {} does best \
         there ({}). On the rigid path the EI leaves {:.4} of the unshaped residual, V_tol = {} \
         by design (linear).",
        deg(at(CoupledShaper::Unshaped, &on_rigid)),
        list(&on_rigid, &rigid_designs),
        cable.segments,
        deg(at(CoupledShaper::Unshaped, &on_coupled)),
        list(&on_coupled, &rigid_designs),
        d.coupled_end_hz,
        deg(at(CoupledShaper::ZvCoupledEnd, &on_coupled)),
        deg(at(CoupledShaper::ScheduledTwoMode, &on_coupled)),
        best_aware.label(),
        deg(best_aware_deg),
        best_rigid_design.label(),
        deg(best_rigid_design_deg),
        at(CoupledShaper::EiRigidPath, &on_rigid) / at(CoupledShaper::Unshaped, &on_rigid),
        human_number(coupled.filled.shaper.v_tol),
    );
    let note = format!(
        "The Table 7 robot and move (3 m at 0.3 m/s, 1 m/s², ζ = 0) centred on mid-span \
         (x = {:.1} → {:.1} m) of ASTER570, span {} m, sag {} m, level; residual = max |δ| \
         after the move, over {} rigid-path periods on the coupled ride (one beat \
         1/|f_c − f₂| of the two modes sharing the rocking and {BEAT_MARGIN_PERIODS} more, \
         physics.md §18) and {} on the rigid path (where the rocking keeps its amplitude). \
         Rigid path: cable.model = rigid (the cable does not move). Coupled ride: the two-way lumped cable of physics.md §18, {} \
         segments (node passing v/l_r = {:.3} Hz, {:.2} f_r, above the rocking; the default puts \
         it at 2 f_r, 950 segments here, where the example `coupled_shapers` gives this case, \
         and again at 1301). Design frequencies: \
         f_r = {f_r:.5} Hz (rigid path); f_c = {:.5} / {:.5} Hz where the move starts / ends, \
         the in-plane robot mode of the standing robot ({DESIGN_MODES_SEGMENTS} segments, \
         §17); f₂ = {second} where it ends, the other mode holding more than \
         {SECOND_ROCKING_SHARE} of the rocking (the ZV ⊗ ZV is scheduled with \
         Command::shaped_scheduled; f_c is the same at both ends, so the scheduled single-mode \
         ZV is the ZV at f_c and is not shown). EI: V_tol = {}. The coupled ZV at f_r is \
         `cableride simulate{} --set solver.residual_window_periods={}`'s ZV run; the example `coupled_shapers` prints this case with \
         the other conductors and spans.",
        set.start_x_m,
        set.end_x_m,
        human_number(coupled.cable.span_m),
        human_number(coupled.cable.sag_m),
        human_number(set.window_periods),
        human_number(raw.solver.residual_window_periods),
        cable.segments,
        cable.node_passing_frequency_hz,
        cable.node_passing_frequency_hz / f_r,
        d.coupled_start_hz,
        d.coupled_end_hz,
        human_number(coupled.filled.shaper.v_tol),
        CASE.iter()
            .map(|(k, v)| format!(" --set {k}={v}"))
            .collect::<Vec<_>>()
            .concat(),
        human_number(set.window_periods),
    );
    let labels: Vec<String> = SHAPERS.iter().map(|k| chart_label(*k)).collect();
    let table = Table::new()
        .with_str(
            "shaper",
            SHAPERS.iter().map(|k| k.label().to_string()).collect(),
        )
        .with_f64("rigid_residual_deg", "deg", on_rigid.clone())
        .with_f64("coupled_residual_deg", "deg", on_coupled.clone());
    let chart = BarChart {
        title: format!(
            "Residual rocking after the Table 7 move, rigid-path vs coupling-aware shapers: \
             ASTER570, {} m, sag {} m, mid-span",
            human_number(coupled.cable.span_m),
            human_number(coupled.cable.sag_m)
        ),
        x_label: "shaper (f_r: rigid-path rocking; f_c, f₂: coupled modes)".into(),
        y_label: "residual semi-amplitude (deg)".into(),
        categories: labels,
        series: vec![
            BarSeries {
                label: "rigid path (cable.model = rigid)".into(),
                values: on_rigid,
            },
            BarSeries {
                label: format!(
                    "coupled ride (cable.model = coupled, {} segments)",
                    cable.segments
                ),
                values: on_coupled,
            },
        ],
        log_y: true,
        note: None,
    };
    Ok(Figure {
        id: ID.into(),
        title: format!(
            "Residual rocking of rigid-path vs coupling-aware shapers on ASTER570, {} m, \
             mid-span",
            human_number(coupled.cable.span_m)
        ),
        thesis: "Not in the thesis: the shapers are designed at the rigid-path rocking \
                 frequency and evaluated on the rigid path."
            .into(),
        ours,
        assessment: Assessment::Beyond,
        note,
        table,
        plots: vec![(String::new(), Plot::Bars(chart))],
    })
}

/// A residual in degrees as the report prints it: 4 significant digits.
fn deg(v: f64) -> String {
    crate::output::human_number_digits(v, 4)
}

/// A shaper's name on the chart's x axis (short: six share 1000 px).
fn chart_label(kind: CoupledShaper) -> String {
    match kind {
        CoupledShaper::ScheduledTwoMode => "ZV f_c ⊗ ZV f₂".into(),
        other => other.label().into(),
    }
}
