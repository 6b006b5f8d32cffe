//! CLI tests of `cableride sweep`: determinism across threads, kill and resume, shards and
//! merge, and rejection of bad axes.

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cableride"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run cableride")
}

fn ok(args: &[&str]) {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn one_and_two_threads_give_the_same_table() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for (out, threads) in [(&a, "1"), (&b, "2")] {
        ok(&[
            "sweep",
            "--axis",
            "command.distance=2:2.5:0.05",
            "--axis",
            "command.max_velocity=0.3,0.45",
            "--threads",
            threads,
            "--out",
            out.to_str().unwrap(),
        ]);
    }
    let table = read(&a.join("sweep.csv"));
    assert_eq!(table, read(&b.join("sweep.csv")));
    // 11 × 2 points, unshaped and ZV rows for each.
    assert_eq!(table.lines().count(), 1 + 44);
    assert!(table.starts_with("point,command.distance,command.max_velocity,shaper,"));
}

#[test]
fn killed_sweep_resumes_to_the_uninterrupted_table() {
    let dir = tempfile::tempdir().unwrap();
    let reference = dir.path().join("reference");
    let resumed = dir.path().join("resumed");
    let axis = "command.distance=2:3.5:0.00075"; // 2001 points: a few seconds in a debug build
    ok(&[
        "sweep",
        "--axis",
        axis,
        "--out",
        reference.to_str().unwrap(),
    ]);

    let mut child = bin()
        .args([
            "sweep",
            "--axis",
            axis,
            "--threads",
            "1",
            "--out",
            resumed.to_str().unwrap(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Kill (SIGKILL) once some points are journalled but well before the end.
    let journal = resumed.join("sweep.journal.jsonl");
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(60) {
        if std::fs::read_to_string(&journal).is_ok_and(|t| t.lines().count() >= 50) {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let journalled = read(&journal).lines().count();
    assert!(
        journalled >= 50,
        "only {journalled} points journalled before the kill"
    );
    assert!(
        journalled < 2001,
        "the sweep finished before it could be killed"
    );
    assert!(
        !resumed.join("sweep.csv").exists(),
        "no final table from a killed run"
    );

    // Without --resume the journal is protected; with it the table comes out identical.
    let refused = run(&["sweep", "--axis", axis, "--out", resumed.to_str().unwrap()]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--resume"));
    let o = run(&[
        "sweep",
        "--axis",
        axis,
        "--resume",
        "--json",
        "--out",
        resumed.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(summary["resumed_points"].as_u64().unwrap() >= 49);
    assert_eq!(
        read(&resumed.join("sweep.csv")),
        read(&reference.join("sweep.csv"))
    );
}

#[test]
fn merged_shards_equal_the_unsharded_table() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let axis = "command.distance=2:3:0.1";
    ok(&[
        "sweep",
        "--axis",
        axis,
        "--out",
        d.join("whole").to_str().unwrap(),
    ]);
    let mut shards = Vec::new();
    for k in 1..=3 {
        let out = d.join("shards");
        ok(&[
            "sweep",
            "--axis",
            axis,
            "--shard",
            &format!("{k}/3"),
            "--out",
            out.to_str().unwrap(),
        ]);
        shards.push(out.join(format!("sweep-shard-{k}-of-3.csv")));
    }
    let merged = d.join("merged.csv");
    let mut args = vec!["sweep", "merge"];
    let shard_strs: Vec<String> = shards
        .iter()
        .rev()
        .map(|p| p.to_str().unwrap().to_owned())
        .collect();
    args.extend(shard_strs.iter().map(String::as_str));
    args.extend(["--out", merged.to_str().unwrap()]);
    ok(&args);
    assert_eq!(read(&merged), read(&d.join("whole").join("sweep.csv")));
}

fn assert_rejected(args: &[&str], expected: &str) {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(expected),
        "{args:?}: {err:?} lacks {expected:?}"
    );
    assert!(!err.contains("panicked"));
}

#[test]
fn bad_axes_are_rejected_with_the_key_path() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    assert_rejected(
        &["sweep", "--axis", "command.distnce=2:3:0.5", "--out", out],
        "command.distnce",
    );
    assert_rejected(
        &["sweep", "--axis", "command.distance=3:2:0.5", "--out", out],
        "the range is empty",
    );
    assert_rejected(
        &["sweep", "--axis", "command.distance=2:3:0", "--out", out],
        "step = 0",
    );
    assert_rejected(
        &["sweep", "--axis", "command.distance=", "--out", out],
        "no values",
    );
    assert_rejected(&["sweep", "--out", out], "at least one axis");
    assert_rejected(
        &[
            "sweep",
            "--axis",
            "command.distance=2,3",
            "--shard",
            "4/3",
            "--out",
            out,
        ],
        "--shard",
    );
    assert_rejected(
        &[
            "sweep",
            "--axis",
            "command.distance=2,3",
            "--threads",
            "0",
            "--out",
            out,
        ],
        "--threads = 0",
    );
    let file = dir.path().join("bad.toml");
    std::fs::write(
        &file,
        "[sweep]\naxes = [{ key = \"command.distance\", from = 2.0, to = 3.0 }]\n",
    )
    .unwrap();
    assert_rejected(
        &["sweep", file.to_str().unwrap(), "--out", out],
        "sweep.axes[0]",
    );
    // Regression (issue 12): errors give the line of the file as written (it used to be
    // re-serialised first, losing comments and blank lines). `bogus` is on line 5 below.
    std::fs::write(
        &file,
        "# a sweep\n\n[command]\n# the thesis's acceleration\nbogus = 1.0\n\n[sweep]\naxes = [{ key = \"command.distance\", values = [2.0] }]\n",
    )
    .unwrap();
    assert_rejected(
        &["sweep", file.to_str().unwrap(), "--out", out],
        "command.bogus = 1.0 (line 5)",
    );
}

#[test]
fn failing_points_become_error_rows() {
    let dir = tempfile::tempdir().unwrap();
    // A negative move distance is invalid for that point only.
    ok(&[
        "sweep",
        "--axis",
        "command.distance=-1,2",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    let table = read(&dir.path().join("sweep.csv"));
    let statuses: Vec<&str> = table
        .lines()
        .skip(1)
        .map(|l| if l.contains(",error,") { "error" } else { "ok" })
        .collect();
    assert!(
        statuses.contains(&"error") && statuses.contains(&"ok"),
        "{table}"
    );
}

#[cfg(not(feature = "parquet"))]
#[test]
fn parquet_without_the_feature_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    assert_rejected(
        &[
            "sweep",
            "--axis",
            "command.distance=2,3",
            "--format",
            "parquet",
            "--out",
            out,
        ],
        "--features parquet",
    );
    assert_rejected(
        &[
            "sweep",
            "--axis",
            "command.distance=2,3",
            "--format",
            "xlsx",
            "--out",
            out,
        ],
        "--format = \"xlsx\"",
    );
}

#[test]
fn a_sweep_rides_an_si_shaper() {
    // Issue 14, item 1: `sweep` accepts shaper.kind = "si" with its band (two points, two
    // rows each: none and si).
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("si-sweep");
    let o = run(&[
        "sweep",
        "--set",
        "shaper.kind=si",
        "--set",
        "shaper.band_hz=[0.4,0.55]",
        "--set",
        "solver.method=linear",
        "--axis",
        "command.max_velocity=0.3:0.4:0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(
        csv.lines().filter(|l| l.contains(",si,")).count(),
        2,
        "{csv}"
    );
}
