//! Generates the table of physics.md §18: the residual rocking the rigid-path shapers and the
//! coupling-aware ones leave on the coupled ride (`cable.model = "coupled"`). The Table 7 robot
//! and move (3 m, 0.3 m/s, 1 m/s²) on the rod, ASTER570 and Drake, spans 100–400 m with a sag
//! of 2 % of the span, level, ending at the far clamp and centred on mid-span. Each case runs at
//! the default segments N (node passing at twice the rocking frequency) and again at ⌊1.37 N⌋
//! for the rigid-path ZV and the scheduled ZV, whose spread shows the discretisation's floor.
//! Prints Markdown.
//!
//! `cargo run --release -p cableride --example coupled_shapers`

use cableride::cable::lumped::CoupledMode;
use cableride::scenario::Scenario;
use cableride::scenario::modes::{ModesRequest, coupled_modes_for_scenario};
use cableride_shaping::{Command, Impulse, Mode, Shaper};

/// Sag over span.
const SAG_RATIO: f64 = 0.02;
/// A second mode holding more than this rocking share gets its own ZV in the multi-mode design.
const SECOND_ROCKING_SHARE: f64 = 0.02;
/// Segments of the coupled modes that give the design frequencies.
const MODES_SEGMENTS: usize = 400;

/// The design frequencies at horizontal position `x` (m): the robot mode's (largest robot
/// energy share) and, if one holds more than [`SECOND_ROCKING_SHARE`] of the rocking, the
/// other mode's. At a support the cable holds the pivot still: the rigid-path `f_r`.
fn design_at(
    raw: &Scenario,
    x: f64,
    span: f64,
    f_r: f64,
) -> Result<(f64, Option<f64>), Box<dyn std::error::Error>> {
    if x <= 1e-9 * span || x >= span * (1.0 - 1e-9) {
        return Ok((f_r, None));
    }
    let mut m = raw.clone();
    m.cable.segments = Some(MODES_SEGMENTS);
    let study = coupled_modes_for_scenario(
        &m,
        &ModesRequest {
            at_x: Some(x),
            count: 12,
            ..ModesRequest::default()
        },
    )?;
    let modes = &study.positions[0].modes.in_plane;
    let robot = modes
        .iter()
        .max_by(|a, b| a.robot_energy_fraction.total_cmp(&b.robot_energy_fraction))
        .ok_or("no modes")?;
    let second = modes
        .iter()
        .filter(|k| k.frequency_hz != robot.frequency_hz)
        .max_by(|a, b| a.rocking_share.total_cmp(&b.rocking_share))
        .filter(|k: &&CoupledMode| k.rocking_share > SECOND_ROCKING_SHARE)
        .map(|k| k.frequency_hz);
    Ok((robot.frequency_hz, second))
}

fn zv(f: f64) -> Shaper {
    Shaper::zv(Mode::new(f, 0.0).expect("positive frequency"))
}

/// ZV(f₁) convolved with ZV(f₂).
fn two_mode(f1: f64, f2: f64) -> Shaper {
    let (a, b) = (zv(f1), zv(f2));
    let mut impulses = Vec::new();
    for i in a.impulses() {
        for j in b.impulses() {
            impulses.push(Impulse {
                time_s: i.time_s + j.time_s,
                amplitude: i.amplitude * j.amplitude,
            });
        }
    }
    impulses.sort_by(|p, q| p.time_s.total_cmp(&q.time_s));
    // Equal times (f₁ = f₂) merge into one impulse.
    let mut merged: Vec<Impulse> = Vec::with_capacity(impulses.len());
    for i in impulses {
        match merged.last_mut() {
            Some(last) if i.time_s - last.time_s <= 1e-12 => last.amplitude += i.amplitude,
            _ => merged.push(i),
        }
    }
    Shaper::from_impulses(merged).expect("a convolution of two shapers")
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let base = Scenario::default();
    println!(
        "Coupled ride (physics.md §18), Table 7 robot and move, sag {:.0} % of the span, level, \
         ζ = 0; residual semi-amplitude max|δ| over 20 rigid-path periods after the move (42 s; \
         1.5 periods plus the beat 1/|f_c − f₂| where a second mode shares the rocking), in \
         degrees. f_c: the robot mode of the coupled in-plane modes ({MODES_SEGMENTS} segments) \
         where the move starts / ends. Shapers: ZV, ZVD, EI (V_tol 5 %) at the rigid-path f_r; \
         ZV(f_c end); scheduled ZV: the acceleration's steps at f_c(start), the deceleration's \
         at f_c(end) (`Command::shaped_scheduled`); scheduled 2-mode: ZV(f_c) ⊗ ZV(f₂) where \
         another mode holds more than {SECOND_ROCKING_SHARE} of the rocking. Last column: the \
         rigid-path ZV and the scheduled ZV again at ⌊1.37 N⌋ segments.\n",
        100.0 * SAG_RATIO
    );
    println!(
        "| conductor | span (m) | move | N | f_c start / end (Hz) | f₂ end (Hz) | rigid path: unshaped / ZV | unshaped | ZV f_r | ZVD f_r | EI f_r | ZV f_c end | scheduled ZV | scheduled 2-mode | at 1.37 N: ZV f_r / scheduled ZV |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let command = Command::bang_coast_bang(3.0, 0.3, 1.0)?;
    for conductor in ["rod", "aster570", "drake"] {
        for span in [100.0, 200.0, 300.0, 400.0] {
            for placement in ["end_at_far_support", "mid_span"] {
                let mut raw = base.clone();
                raw.set("cable.model", "coupled")?;
                raw.set("cable.conductor", conductor)?;
                raw.set("cable.span", &span.to_string())?;
                raw.set("cable.sag", &(SAG_RATIO * span).to_string())?;
                raw.set("cable.length", "")?;
                raw.set("command.placement", placement)?;
                let resolved = raw.resolve()?;
                let mut rigid_raw = raw.clone();
                rigid_raw.set("cable.model", "rigid")?;
                rigid_raw.set("cable.conductor", "")?;
                rigid_raw.set("shaper.kind", "zv")?;
                rigid_raw.set("shaper.compare_unshaped", "true")?;
                let rigid = cableride::scenario::simulate(&rigid_raw)?;
                let rigid_cell = format!(
                    "{:.5} / {:.5}",
                    rigid.runs[0].metrics.residual_amplitude.to_degrees(),
                    rigid.runs[1].metrics.residual_amplitude.to_degrees()
                );
                let f_r = resolved.shaper_mode.frequency_hz();
                let n = resolved.coupled.as_ref().ok_or("not coupled")?.segments;
                let start_x = resolved.path.world_point(resolved.start).x;
                let end_x = resolved.path.world_point(resolved.start + 3.0).x;
                let mut modes_raw = raw.clone();
                modes_raw.set("cable.model", "rigid")?;
                modes_raw.set("cable.segments", "")?;
                let (fc_start, second_start) = design_at(&modes_raw, start_x, span, f_r)?;
                let (fc_end, second_end) = design_at(&modes_raw, end_x, span, f_r)?;
                // The window covers the beat of two modes sharing the rocking (physics.md §18).
                if let Some(f2) = second_end {
                    let periods = (1.5 + f_r / (fc_end - f2).abs()).max(20.0).ceil();
                    raw.set("solver.residual_window_periods", &periods.to_string())?;
                }
                let resolved = raw.resolve()?;
                let t_half = 0.5 * command.end_time();
                let scheduled = command
                    .shaped_scheduled(|s| zv(if s.time_s < t_half { fc_start } else { fc_end }))?;
                let scheduled_two = command.shaped_scheduled(|s| {
                    let (f, second) = if s.time_s < t_half {
                        (fc_start, second_start)
                    } else {
                        (fc_end, second_end)
                    };
                    second.map_or_else(|| zv(f), |f2| two_mode(f, f2))
                })?;
                let mode = Mode::new(f_r, 0.0)?;
                let commands = [
                    command.clone(),
                    command.shaped(&Shaper::zv(mode)),
                    command.shaped(&Shaper::zvd(mode)),
                    command.shaped(&Shaper::ei(mode, 0.05)?),
                    command.shaped(&zv(fc_end)),
                    scheduled.clone(),
                    scheduled_two,
                ];
                let mut cells = Vec::new();
                for c in commands {
                    let run = resolved.simulate_command(c)?;
                    cells.push(format!(
                        "{:.5}",
                        run.metrics.residual_amplitude.to_degrees()
                    ));
                }
                let mut finer = raw.clone();
                finer.set("cable.segments", &((1.37 * n as f64) as usize).to_string())?;
                let finer = finer.resolve()?;
                let again = [command.shaped(&Shaper::zv(mode)), scheduled]
                    .into_iter()
                    .map(|c| {
                        finer
                            .simulate_command(c)
                            .map(|r| format!("{:.5}", r.metrics.residual_amplitude.to_degrees()))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                println!(
                    "| {conductor} | {span} | {} | {n} | {fc_start:.5} / {fc_end:.5} | {} | {rigid_cell} | {} | {} |",
                    if placement == "mid_span" {
                        "mid-span"
                    } else {
                        "to the clamp"
                    },
                    second_end.map_or("–".to_string(), |f| format!(
                        "{f:.5} (window {} periods)",
                        raw.solver.residual_window_periods
                    )),
                    cells.join(" | "),
                    again.join(" / ")
                );
            }
        }
    }
    Ok(())
}
