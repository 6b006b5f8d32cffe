//! Interrupts during writes (hardening issue, items 8–9): SIGINT and SIGTERM remove the
//! temporary files of unfinished writes; a SIGKILL's leftovers are removed by the next run.
//!
//! `reproduce --only ride` writes 26 files (CSV, PNG, SVG, report), most of its run time is
//! spent inside those writes, so interrupts at spread-out times land inside one of them. After
//! each interrupt every file present must be the uninterrupted run's, byte for byte. The
//! `#[ignore]`d `*_in_full` test does 20 interrupts by each of SIGINT, SIGTERM and SIGKILL at
//! seeded moments (`cargo test -p cableride-cli --test interrupt_cli -- --ignored`).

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
    // What every file must be if it exists at all: the uninterrupted run's.
    let reference_dir = tempfile::tempdir().unwrap();
    assert!(
        start_reproduce(reference_dir.path())
            .wait()
            .unwrap()
            .success()
    );
    let reference = files(reference_dir.path());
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
        for (name, bytes) in files(dir.path()) {
            let expected = reference.iter().find(|(n, _)| *n == name);
            assert!(
                expected.is_some_and(|(_, b)| *b == bytes),
                "SIG{signal} #{k}: {name} is not the complete file"
            );
        }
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

/// Every file of `dir` (not the temporaries), by name, with its bytes.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .map(|e| e.unwrap())
                .filter(|e| !e.file_name().to_string_lossy().contains(".tmp-"))
                .map(|e| {
                    (
                        e.file_name().to_string_lossy().into_owned(),
                        std::fs::read(e.path()).unwrap(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    out.sort();
    out
}

/// xorshift64* (Vigna 2016), seeded by `CABLERIDE_FAULT_SEED` (default fixed).
fn moments(count: usize, from_ms: u64, to_ms: u64) -> Vec<u64> {
    let mut x = std::env::var("CABLERIDE_FAULT_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x5eed_cab1_e71d_e000_u64)
        | 1;
    (0..count)
        .map(|_| {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            from_ms + x.wrapping_mul(0x2545_f491_4f6c_dd1d) % (to_ms - from_ms)
        })
        .collect()
}

/// `count` interrupts by each of SIGINT, SIGTERM and SIGKILL at seeded moments of `reproduce`
/// runs into one directory (each run starting over, as a user would): after every interrupt
/// each file present is complete (byte-identical to an uninterrupted run's), SIGINT and
/// SIGTERM leave no temporary, and a final rerun gives the uninterrupted run's files.
fn interrupt_reproduce(count: usize) {
    let root = tempfile::tempdir().unwrap();
    let reference_dir = root.path().join("reference");
    let started = std::time::Instant::now();
    assert!(start_reproduce(&reference_dir).wait().unwrap().success());
    // Moments scaled to this machine: from 2 % to 95 % of an uninterrupted run.
    let whole = (started.elapsed().as_millis() as u64).max(100);
    let reference = files(&reference_dir);
    for (signal, number) in [("INT", 2), ("TERM", 15), ("KILL", 9)] {
        let dir = root.path().join(signal);
        let mut landed = 0;
        for (k, ms) in moments(count, whole / 50, whole * 19 / 20)
            .into_iter()
            .enumerate()
        {
            let mut child = start_reproduce(&dir);
            std::thread::sleep(Duration::from_millis(ms));
            send(signal, &child);
            let status = child.wait().unwrap();
            match (status.code(), status.signal()) {
                (None, Some(s)) if s == number => landed += 1,
                (Some(0), None) => {}
                other => panic!("SIG{signal} #{k}: unexpected end {other:?}"),
            }
            if signal != "KILL" {
                let left = temporaries(&dir);
                assert!(left.is_empty(), "SIG{signal} #{k} left {left:?}");
            }
            for (name, bytes) in files(&dir) {
                let expected = reference.iter().find(|(n, _)| *n == name);
                assert!(
                    expected.is_some_and(|(_, b)| *b == bytes),
                    "SIG{signal} #{k}: {name} is not the complete file"
                );
            }
        }
        assert!(start_reproduce(&dir).wait().unwrap().success());
        assert!(temporaries(&dir).is_empty());
        assert!(files(&dir) == reference, "SIG{signal}: the rerun differs");
        println!(
            "reproduce, SIG{signal}: {count} interrupts, {landed} landed mid-run; rerun identical"
        );
        assert!(landed * 2 > count, "too few interrupts landed");
    }
}

#[test]
#[ignore = "two to three minutes in debug: run with --ignored (.ci/run does)"]
fn interrupted_reproduce_runs_leave_only_complete_files_in_full() {
    interrupt_reproduce(20);
}
