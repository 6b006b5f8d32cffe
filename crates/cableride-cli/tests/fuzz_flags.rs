//! Fuzz target `flags` (issue 13): whole `cableride` command lines, run as the user runs them
//! (the built binary, in an empty directory). Corpus: `fuzz/corpus/flags/`, one command line
//! per file (arguments separated by spaces, without the program name); it holds the 8 fuzzed
//! command lines that panicked or aborted. Mutations replace flag values by extreme numbers,
//! insert flags, drop or swap words. Every run must exit 0 or 2 (never 101, a panic, or a
//! signal such as the abort of a stack overflow), finish within the time limit, print one
//! `error: ` line first when it fails, and print no inf or NaN when it succeeds.

#[path = "../../../fuzz/driver.rs"]
mod driver;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest one command may take (debug build).
const CASE_LIMIT: Duration = Duration::from_secs(120);

const DICTIONARY: &[&str] = &[
    "catenary",
    "cable",
    "frequency",
    "response",
    "compare",
    "static",
    "modes",
    "simulate",
    "shaper",
    "plan",
    "--band-hz",
    "--residual-deg",
    "--residual-v",
    "--max-velocity",
    "--max-acceleration",
    "--max-jerk",
    "--band-samples",
    "--linear-only",
    "zv",
    "ei",
    "--span",
    "--sag",
    "--length",
    "--height-difference",
    "--mass-per-length",
    "--gravity",
    "--points",
    "--json",
    "--preset",
    "table2-set7",
    "aster570",
    "--radius",
    "--area",
    "--youngs-modulus",
    "--density",
    "--axial-stiffness",
    "--damping-ratio",
    "--load-mass",
    "--speed",
    "--start-x",
    "--distance",
    "--model",
    "beam",
    "string",
    "two-spring",
    "--step",
    "--modes",
    "--segments",
    "--count",
    "--load-position",
    "--with-load",
    "--x-over-span",
    "--set",
    "command.max_acceleration=1e12",
    "robot.gravity=1e308",
    "--frequency-hz",
    "--damping",
    "--vtol",
    "--sensitivity",
    "-1",
    "0",
    "nan",
    "-inf",
    "1e308",
    "1e-300",
];

/// Whether `text` shows an inf or NaN as a number (a word of its own).
fn shows_non_finite(text: &str) -> bool {
    text.split(|c: char| c.is_whitespace() || matches!(c, ',' | ':' | '"' | '(' | ')' | '[' | ']'))
        .any(|w| matches!(w, "inf" | "-inf" | "NaN" | "nan" | "null" | "-nan"))
}

fn check(input: &[u8]) -> Result<(), String> {
    let line = String::from_utf8_lossy(input);
    // A NUL byte cannot be part of a program argument.
    let args: Vec<&str> = line
        .split(|c: char| c.is_whitespace() || c == '\0')
        .filter(|a| !a.is_empty())
        .collect();
    // Long runs are not what this target looks for: the lumped-mass cable only when coarse
    // (at most 50 segments), never the whole-study and reproduce commands.
    let coarse = args
        .windows(2)
        .any(|w| w[0] == "--segments" && w[1].parse::<usize>().is_ok_and(|n| n <= 50));
    if (args.contains(&"lumped-mass") && !coarse)
        || args.contains(&"study")
        || args.contains(&"reproduce")
    {
        return Ok(());
    }
    if args.first() == Some(&"sweep") {
        return Ok(());
    }
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let mut child = Command::new(env!("CARGO_BIN_EXE_cableride"))
        .args(&args)
        .current_dir(dir.path())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| e.to_string())?;
    let start = Instant::now();
    loop {
        if child.try_wait().map_err(|e| e.to_string())?.is_some() {
            break;
        }
        if start.elapsed() > CASE_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {CASE_LIMIT:?}"));
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let output = child.wait_with_output().map_err(|e| e.to_string())?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    match output.status.code() {
        Some(0) => {
            // JSON: nulls only under the keys documented to allow them; text: no inf/NaN.
            if let Ok(value) = serde_json::from_str::<serde_json::Value>(&stdout) {
                let nullable_here = if args.first() == Some(&"plan") {
                    cableride_cli::commands::plan::nullable_json_keys(
                        args.contains(&"--linear-only"),
                    )
                } else {
                    &[]
                };
                return cableride_cli::output::check_json_finite_allowing(&value, nullable_here)
                    .map_err(|e| format!("exit 0 with {e}:\n{stdout}"));
            }
            if shows_non_finite(&stdout) {
                Err(format!(
                    "exit 0 with a non-finite number in stdout:\n{stdout}"
                ))
            } else {
                Ok(())
            }
        }
        Some(2) => {
            let first = stderr.lines().next().unwrap_or("");
            // An error line, or clap's help when no subcommand was given.
            if first.starts_with("error: ") || stderr.contains("\nUsage: cableride") {
                Ok(())
            } else {
                Err(format!("exit 2 without an error line first: {stderr}"))
            }
        }
        code => Err(format!(
            "exit {code:?} (a panic is 101, a signal has no code): {stderr}"
        )),
    }
}

#[test]
fn fuzz_flags() {
    driver::run(
        "flags",
        CASE_LIMIT,
        |input, rng| driver::mutate_text(input, DICTIONARY, rng),
        check,
    );
}
