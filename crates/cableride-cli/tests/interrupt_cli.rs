//! Interrupts during writes (hardening issue, items 8–9): SIGINT and SIGTERM remove the
//! temporary files of unfinished writes; a SIGKILL's leftovers are removed by the next run.
//!
//! `reproduce --only ride` writes 26 files (CSV, PNG, SVG, report), most of its run time is
//! spent inside those writes, so interrupts at spread-out times land inside one of them.

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

fn start_reproduce(out: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_cableride"))
        .args(["reproduce", "--only", "ride", "--out"])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start cableride")
}

fn send(signal: &str, child: &Child) {
    let status = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(child.id().to_string())
        .status()
        .expect("run kill");
    // The process may have finished just before the signal: that is not a failure.
    let _ = status;
}

fn temporaries(dir: &Path) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    entries
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect()
}

#[test]
fn sigint_and_sigterm_leave_no_temporaries() {
    let mut interrupted = 0;
    // Signal numbers on Linux: SIGINT 2, SIGTERM 15.
    for (k, (signal, number)) in [("INT", 2), ("TERM", 15)]
        .iter()
        .cycle()
        .take(8)
        .enumerate()
    {
        let dir = tempfile::tempdir().unwrap();
        let mut child = start_reproduce(dir.path());
        std::thread::sleep(Duration::from_millis(300 + 250 * k as u64));
        send(signal, &child);
        let status = child.wait().unwrap();
        // The process ends by the signal itself, as it would without the cleanup handler.
        match (status.code(), status.signal()) {
            (None, Some(s)) if s == *number => interrupted += 1,
            (Some(0), None) => {}
            other => panic!("SIG{signal} after {k}: unexpected end {other:?}"),
        }
        let left = temporaries(dir.path());
        assert!(left.is_empty(), "SIG{signal} #{k} left {left:?}");
    }
    // Otherwise every run finished before its signal and nothing was tested.
    assert!(
        interrupted >= 4,
        "only {interrupted} of 8 runs were interrupted"
    );
}

#[test]
fn temporaries_of_a_killed_run_are_removed_by_the_next_run() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = start_reproduce(dir.path());
    std::thread::sleep(Duration::from_millis(800));
    send("KILL", &child);
    let _ = child.wait().unwrap();
    // SIGKILL cannot be caught. Whether or not it hit a write, plant the leftover such a kill
    // leaves: a temporary of one of reproduce's files, named for a PID no process can have
    // (above Linux's PID_MAX_LIMIT, 2^22), so the rerun must remove it.
    let planted = dir.path().join(".fig47.csv.tmp-4194304.csv");
    std::fs::write(&planted, b"partial").unwrap();
    let rerun = start_reproduce(dir.path()).wait_with_output().unwrap();
    assert!(rerun.status.success());
    let left = temporaries(dir.path());
    assert!(left.is_empty(), "left after the rerun: {left:?}");
    assert!(!planted.exists());
}
