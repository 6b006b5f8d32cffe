//! Fuzz target `scenario` (issue 13): the scenario and sweep-file parser and resolver, and the
//! ride they describe. Corpus: `fuzz/corpus/scenario/` (the 51 fuzzed files that once hung or
//! gave wrong answers, and the repository's `scenarios/`). Every input must parse-and-resolve
//! into a named, one-line error, or run into finite metrics with a command that lasts — no
//! panic, no hang (a case over the time limit fails), no message with a 30-digit number.
//! `CABLERIDE_FUZZ_SECONDS` and `CABLERIDE_FUZZ_SEED` set the fuzzing time and seed
//! (fuzz/README.md).

#[path = "../../../fuzz/driver.rs"]
mod driver;

use cableride::Error;
use cableride::scenario::{RideRecord, RideSweep, Scenario, SweepFile, simulate};
use cableride::sweep::Sweep;
use std::time::Duration;

/// Longest one input may take (debug build; a ride at the time-scale bound runs ~10 s).
const CASE_LIMIT: Duration = Duration::from_secs(120);

/// Section headers, keys and sweep syntax the mutator inserts.
const DICTIONARY: &[&str] = &[
    "[cable]",
    "[robot]",
    "[command]",
    "[counterweight]",
    "[shaper]",
    "[solver]",
    "[sweep]",
    "span",
    "length",
    "sag",
    "height_difference",
    "slope_deg",
    "kind",
    "m_t",
    "m_act",
    "l_up",
    "l_low",
    "l_act",
    "pulley_inertia",
    "damping_ratio",
    "gravity",
    "distance",
    "max_velocity",
    "max_acceleration",
    "start_time",
    "start_arc_length",
    "placement",
    "direction",
    "transition",
    "lowering",
    "initial_l_act",
    "final_l_act",
    "lowering_delay",
    "transition_start_time",
    "shaped",
    "frequency_hz",
    "damping",
    "v_tol",
    "compare_unshaped",
    "method",
    "relative_tolerance",
    "absolute_tolerance",
    "fixed_step",
    "max_steps",
    "residual_window_periods",
    "sample_interval",
    "axes = [{ key = \"command.distance\", values = [2.0, 3.0] }]",
    "axes = [{ key = \"solver.max_steps\", values = [1000, 1e12] }]",
    "{ key = \"command.max_velocity\", from = 0.3, to = 0.6, points = 3 },",
    "\"linear\"",
    "\"rk4\"",
    "\"dop853\"",
    "\"straight\"",
    "\"start_arc_length\"",
    "\"backward\"",
];

/// An error message must be one line, name something, and hold no number of 30+ digits.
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

fn check_record(r: &RideRecord) -> Result<(), String> {
    let numbers = [
        r.natural_frequency_hz,
        r.command_duration,
        r.time_penalty,
        r.transient_peak,
        r.residual_amplitude,
        r.residual_peak_to_peak,
        r.linear_residual_amplitude,
    ];
    if !numbers.iter().all(|v| v.is_finite()) {
        return Err(format!("a sweep point gave non-finite numbers: {r:?}"));
    }
    if r.command_duration <= 0.0 {
        return Err(format!(
            "a ride whose command lasts {} s",
            r.command_duration
        ));
    }
    Ok(())
}

fn check_scenario(s: &Scenario) -> Result<(), String> {
    match simulate(s) {
        Err(e) => check_message(&e),
        Ok(r) => {
            if !(r.natural_frequency_hz.is_finite() && r.start_arc_length.is_finite()) {
                return Err(format!("non-finite ride summary: {r:?}"));
            }
            for run in &r.runs {
                let m = &run.metrics;
                let numbers = [
                    m.command_duration,
                    m.transient_peak,
                    m.residual_amplitude,
                    m.quiet_time,
                    run.time_penalty,
                    run.linear_transient_peak,
                    run.linear_residual_amplitude,
                ];
                if !numbers.iter().all(|v| v.is_finite()) || m.command_duration <= 0.0 {
                    return Err(format!("non-finite or empty run: {m:?}"));
                }
            }
            Ok(())
        }
    }
}

fn check(input: &[u8]) -> Result<(), String> {
    // The CLI refuses text that is not UTF-8 before parsing (tests/bad_inputs).
    let Ok(text) = std::str::from_utf8(input) else {
        return Ok(());
    };
    if text.contains("[sweep]") {
        let file = match SweepFile::from_toml_str(text) {
            Ok(file) => file,
            Err(e) => return check_message(&e),
        };
        let sweep = match Sweep::new(&RideSweep, file.scenario, file.axes) {
            Ok(sweep) => sweep,
            Err(e) => return check_message(&e),
        };
        // The first and the last point (a sweep's points are independent rides).
        let last = sweep.len().saturating_sub(1);
        for index in [0, last] {
            match sweep.run_point(&RideSweep, index).outcome {
                Ok(records) => records.iter().try_for_each(check_record)?,
                Err(e) => check_message(&e)?,
            }
        }
        Ok(())
    } else {
        match Scenario::from_toml_str(text) {
            Ok(s) => check_scenario(&s),
            Err(e) => check_message(&e),
        }
    }
}

#[test]
fn fuzz_scenario() {
    driver::run(
        "scenario",
        CASE_LIMIT,
        |input, rng| driver::mutate_text(input, DICTIONARY, rng),
        check,
    );
}
