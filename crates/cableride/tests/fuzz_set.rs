//! Fuzz target `set` (issue 13): the parsers behind the CLI's `--set KEY=VALUE` and
//! `--axis SPEC` flags (`Scenario::apply_overrides`, `Axis::parse`) and what they feed, the
//! resolver, `Sweep::new` and the first sweep point. Corpus: `fuzz/corpus/set/`, one input per
//! file, one flag per line: `set KEY=VALUE` or `axis SPEC`. Every input must end in a named,
//! one-line error or in finite metrics — no panic, no hang, no 30-digit number in a message.

#[path = "../../../fuzz/driver.rs"]
mod driver;

use cableride::Error;
use cableride::scenario::{RideSweep, Scenario, simulate};
use cableride::sweep::{Axis, Sweep};
use std::time::Duration;

const CASE_LIMIT: Duration = Duration::from_secs(120);

const DICTIONARY: &[&str] = &[
    "set",
    "axis",
    "set command.distance=",
    "set command.max_velocity=",
    "set command.max_acceleration=",
    "set command.start_time=",
    "set robot.gravity=",
    "set robot.damping_ratio=",
    "set cable.sag=",
    "set cable.length=",
    "set cable.span=",
    "set solver.method=linear",
    "set solver.max_steps=",
    "set counterweight.lowering=true",
    "set counterweight.lowering_delay=",
    "set shaper.kind=zvd",
    "axis command.distance=2:3:0.5",
    "axis solver.max_steps=1000,2000",
    "axis command.max_velocity=0.3,0.6",
    "axis shaper.kind=zv,ei",
    "=",
    ":",
    ",",
    "..",
];

fn check_message(e: &Error) -> Result<(), String> {
    let text = e.to_string();
    if text.contains('\n') || text.trim().is_empty() {
        return Err(format!("error message is not one line: {text:?}"));
    }
    let mut run = 0;
    for c in text.chars() {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        if run >= 30 {
            return Err(format!("error message with a {run}-digit number: {text}"));
        }
    }
    Ok(())
}

fn check(input: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(input);
    let mut scenario = Scenario::default();
    let mut axes = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        if let Some(assignment) = line.strip_prefix("set ") {
            if let Err(e) = scenario.apply_overrides([assignment]) {
                return check_message(&e);
            }
        } else if let Some(spec) = line.strip_prefix("axis ") {
            match Axis::parse(spec) {
                Ok(axis) => axes.push(axis),
                Err(e) => return check_message(&e),
            }
        }
    }
    if axes.is_empty() {
        return match simulate(&scenario) {
            Err(e) => check_message(&e),
            Ok(r) => {
                let finite = r.runs.iter().all(|run| {
                    let m = &run.metrics;
                    [
                        m.command_duration,
                        m.transient_peak,
                        m.residual_amplitude,
                        run.time_penalty,
                    ]
                    .iter()
                    .all(|v| v.is_finite())
                        && m.command_duration > 0.0
                });
                if finite {
                    Ok(())
                } else {
                    Err(format!("non-finite or empty run: {r:?}"))
                }
            }
        };
    }
    let sweep = match Sweep::new(&RideSweep, scenario, axes) {
        Ok(sweep) => sweep,
        Err(e) => return check_message(&e),
    };
    match sweep.run_point(&RideSweep, 0).outcome {
        Err(e) => check_message(&e),
        Ok(records) => {
            for r in &records {
                let numbers = [
                    r.command_duration,
                    r.transient_peak,
                    r.residual_amplitude,
                    r.natural_frequency_hz,
                ];
                if !numbers.iter().all(|v| v.is_finite()) || r.command_duration <= 0.0 {
                    return Err(format!("non-finite or empty sweep point: {r:?}"));
                }
            }
            Ok(())
        }
    }
}

#[test]
fn fuzz_set() {
    driver::run(
        "set",
        CASE_LIMIT,
        |input, rng| driver::mutate_text(input, DICTIONARY, rng),
        check,
    );
}
