//! Helpers shared by the CLI test files: run the built `cableride` binary and read its output.
// Each test file is its own crate and uses only some of these.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs `cableride ARGS` and returns its exit status and output.
pub fn cableride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cableride"))
        .args(args)
        .output()
        .expect("run cableride")
}

/// The standard error of a run, as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs `cableride ARGS`, which must succeed, and parses its standard output as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let o = cableride(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}
