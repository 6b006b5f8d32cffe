//! Generates the two tables of physics.md §17: does the rigid-path shaper survive the conductor's
//! coupling? The Table 7 robot on the rod, ASTER570 and Drake, spans 100–400 m with a sag of
//! 2 % of the span, 200 segments, the coupled in-plane modes at 40 positions along the span
//! (`cableride::scenario::rigid_path`). Prints Markdown.
//!
//! `cargo run --release -p cableride --example coupling_study [-- POSITIONS SEGMENTS]`
//! (default 40 200).

use cableride::scenario::Scenario;
use cableride::scenario::modes::{ModesRequest, coupled_modes_for_scenario};
use cableride::scenario::rigid_path::{
    ROBOT_MODE_SHARE, RobotModeShare, SECOND_MODE_SHARE, rigid_path_check,
};

/// Sag over span.
const SAG_RATIO: f64 = 0.02;
/// In-plane modes per position: enough that the highest lies above twice the rocking.
const MODE_COUNT: usize = 16;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let positions: usize = args.next().map_or(Ok(40), |a| a.parse())?;
    let segments: usize = args.next().map_or(Ok(200), |a| a.parse())?;
    let base = Scenario::default();
    let resolved = base.resolve()?;
    let damping = resolved.shaper_mode.damping();
    let v_tol = base.shaper.v_tol;
    println!(
        "Table 7 robot (35 kg, l_act = 0.75 m), sag {:.0} % of the span, {segments} segments, \
         {positions} positions x_k = k L/({}), in-plane coupled modes; shapers designed at the \
         rigid-path rocking f_r with ζ = {damping}, EI V_tol = {v_tol}; V evaluated at the mode's \
         frequency with the same ζ. Robot mode: the mode with the robot's largest energy share. \
         Multi-mode: robot mode share < {ROBOT_MODE_SHARE} or another mode's > \
         {SECOND_MODE_SHARE}.\n",
        100.0 * SAG_RATIO,
        positions + 1
    );
    let mut first_table = vec![
        "| conductor | span (m) | sag (m) | f_r (Hz) | robot mode f_c (Hz), min–max | (f_c/f_r − 1) worst | robot share, min | rocking share, min | worst V at f_c: ZV / ZVD / EI |".to_string(),
        "|---|---|---|---|---|---|---|---|---|".to_string(),
    ];
    let mut second_table = vec![
        "| conductor | span (m) | second mode: largest robot share (x m, f Hz) | multi-mode positions | worst V at the second mode there: ZV / ZVD / EI | other mode: largest rocking share (x m, f Hz) | V at that mode: ZV / ZVD / EI |".to_string(),
        "|---|---|---|---|---|---|---|".to_string(),
    ];
    for conductor in ["rod", "aster570", "drake"] {
        for span in [100.0, 200.0, 300.0, 400.0] {
            let mut raw = base.clone();
            raw.cable.conductor = Some(conductor.into());
            raw.cable.span = Some(span);
            raw.cable.sag = Some(SAG_RATIO * span);
            raw.cable.length = None;
            raw.cable.segments = Some(segments);
            let study = coupled_modes_for_scenario(
                &raw,
                &ModesRequest {
                    along_span: Some(positions),
                    count: MODE_COUNT,
                    ..ModesRequest::default()
                },
            )?;
            let f_r = study.rocking_rigid_path_hz;
            let top = study
                .positions
                .iter()
                .filter_map(|p| p.modes.in_plane.last().map(|m| m.frequency_hz))
                .fold(f64::INFINITY, f64::min);
            if top < 2.0 * f_r {
                eprintln!(
                    "{conductor} {span} m: highest computed mode {top} Hz < 2 f_r: raise MODE_COUNT"
                );
            }
            let checks = rigid_path_check(&study, damping, v_tol)?;
            let (mut lo, mut hi, mut dev) = (f64::INFINITY, 0.0_f64, 0.0_f64);
            let (mut share, mut rocking) = (f64::INFINITY, f64::INFINITY);
            let mut worst = [0.0_f64; 3];
            let mut second: Option<(f64, RobotModeShare)> = None;
            let mut other_rocking: Option<(f64, RobotModeShare)> = None;
            let mut multi = 0;
            let mut worst_second = [0.0_f64; 3];
            for c in &checks {
                let m = c.robot_mode;
                lo = lo.min(m.frequency_hz);
                hi = hi.max(m.frequency_hz);
                let d = m.frequency_hz / f_r - 1.0;
                if d.abs() > dev.abs() {
                    dev = d;
                }
                share = share.min(m.robot_share);
                rocking = rocking.min(m.rocking_share);
                for (w, v) in worst.iter_mut().zip(m.residual) {
                    *w = w.max(v);
                }
                if let Some(s) = c.second_mode
                    && second.is_none_or(|(_, b)| s.robot_share > b.robot_share)
                {
                    second = Some((c.x_m, s));
                }
                if let Some(s) = c.second_rocking_mode
                    && other_rocking.is_none_or(|(_, b)| s.rocking_share > b.rocking_share)
                {
                    other_rocking = Some((c.x_m, s));
                }
                if c.multi_mode() {
                    multi += 1;
                    if let Some(s) = c.second_mode {
                        for (w, v) in worst_second.iter_mut().zip(s.residual) {
                            *w = w.max(v);
                        }
                    }
                }
            }
            let v3 = |v: [f64; 3]| format!("{:.3} / {:.3} / {:.3}", v[0], v[1], v[2]);
            let at = |m: Option<(f64, RobotModeShare)>, pick: fn(&RobotModeShare) -> f64| {
                m.map_or("–".into(), |(x, s)| {
                    format!("{:.3} ({x:.1}, {:.4})", pick(&s), s.frequency_hz)
                })
            };
            first_table.push(format!(
                "| {conductor} | {span:.0} | {:.1} | {f_r:.5} | {lo:.5}–{hi:.5} | {dev:+.1e} | {share:.4} | {rocking:.4} | {:.1e} / {:.1e} / {:.1e} |",
                SAG_RATIO * span,
                worst[0],
                worst[1],
                worst[2],
            ));
            second_table.push(format!(
                "| {conductor} | {span:.0} | {} | {multi}/{} | {} | {} | {} |",
                at(second, |s| s.robot_share),
                checks.len(),
                if multi > 0 {
                    v3(worst_second)
                } else {
                    "–".into()
                },
                at(other_rocking, |s| s.rocking_share),
                other_rocking.map_or("–".into(), |(_, s)| v3(s.residual)),
            ));
        }
    }
    println!("{}\n", first_table.join("\n"));
    println!("{}", second_table.join("\n"));
    Ok(())
}
