//! Generates the table of physics.md §18: the residual rocking the rigid-path shapers and the
//! coupling-aware ones leave on the coupled ride (`cable.model = "coupled"`). The Table 7 robot
//! and move (3 m, 0.3 m/s, 1 m/s²) on the rod, ASTER570 and Drake, spans 100–400 m with a sag
//! of 2 % of the span, level, ending at the far clamp and centred on mid-span. Each case runs at
//! the default segments N (node passing at twice the rocking frequency) and again at ⌊1.37 N⌋
//! for the rigid-path ZV and the scheduled ZV, whose spread shows the discretisation's floor.
//! Prints Markdown.
//!
//! `cargo run --release -p cableride --example coupled_shapers`

use cableride::scenario::Scenario;
use cableride::scenario::coupled_shapers::{
    CoupledShaper, DESIGN_MODES_SEGMENTS, SECOND_ROCKING_SHARE, coupled_shaper_commands,
};

/// Sag over span.
const SAG_RATIO: f64 = 0.02;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let base = Scenario::default();
    println!(
        "Coupled ride (physics.md §18), Table 7 robot and move, sag {:.0} % of the span, level, \
         ζ = 0; residual semi-amplitude max|δ| over 20 rigid-path periods after the move (42 s; \
         1.5 periods plus the beat 1/|f_c − f₂| where a second mode shares the rocking), in \
         degrees. f_c: the robot mode of the coupled in-plane modes ({DESIGN_MODES_SEGMENTS} segments) \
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
                // The window covers the beat of two modes sharing the rocking (physics.md §18).
                let set = coupled_shaper_commands(&raw)?;
                let resolved = &set.scenario;
                raw.solver.residual_window_periods = set.window_periods;
                let n = resolved.coupled.as_ref().ok_or("not coupled")?.segments;
                let (fc_start, fc_end) = (set.design.coupled_start_hz, set.design.coupled_end_hz);
                let second_end = set.design.second_end_hz;
                let command_of = |kind: CoupledShaper| {
                    set.commands
                        .iter()
                        .find(|(k, _)| *k == kind)
                        .map(|(_, c)| c.clone())
                        .ok_or("missing shaper")
                };
                let mut cells = Vec::new();
                for (_, c) in &set.commands {
                    let run = resolved.simulate_command(c.clone())?;
                    cells.push(format!(
                        "{:.5}",
                        run.metrics.residual_amplitude.to_degrees()
                    ));
                }
                let mut finer = raw.clone();
                finer.set("cable.segments", &((1.37 * n as f64) as usize).to_string())?;
                let finer = finer.resolve()?;
                let again = [
                    command_of(CoupledShaper::ZvRigidPath)?,
                    command_of(CoupledShaper::ScheduledZv)?,
                ]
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
