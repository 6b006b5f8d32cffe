//! CLI tests of `cableride shaper`: JSON keys, files, exit codes and error messages.

mod common;
use common::{cableride, stderr};

#[test]
fn every_kind_prints_the_documented_json() {
    for kind in [
        "zv", "zvd", "zvdd", "zvddd", "mzv", "ei", "ei2", "ei3", "umzv",
    ] {
        let o = cableride(&[
            "shaper",
            kind,
            "--frequency-hz",
            "0.4747",
            "--damping",
            "0.05",
            "--json",
        ]);
        assert!(o.status.success(), "{kind}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["kind"], kind);
        assert_eq!(v["frequency_hz"], 0.4747);
        assert_eq!(v["damping"], 0.05);
        let imps = v["impulses"].as_array().unwrap();
        let sum: f64 = imps.iter().map(|i| i["amplitude"].as_f64().unwrap()).sum();
        assert!((sum - 1.0).abs() < 1e-12);
        assert_eq!(imps[0]["time_s"], 0.0);
        assert!(v["duration_s"].as_f64().unwrap() > 0.0);
    }
    // ZV at the thesis robot's 0.4747 Hz, undamped: second impulse at half the period
    // 1/(2 · 0.4747) = 1.05330 s (physics.md §6).
    let o = cableride(&["shaper", "zv", "--frequency-hz", "0.4747", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((v["duration_s"].as_f64().unwrap() - 1.0 / (2.0 * 0.4747)).abs() < 1e-12);
}

#[test]
fn si_and_recommend_work() {
    let o = cableride(&["shaper", "si", "--band-hz", "0.4", "0.55", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["kind"], "si");
    assert!(v["impulses"].as_array().unwrap().len() >= 2);
    let o = cableride(&["shaper", "recommend", "--band-hz", "0.4", "0.55", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ranking = v["ranking"].as_array().unwrap();
    assert_eq!(ranking[0]["meets_tolerance"], true);
    // Shortest first among those meeting the tolerance.
    let ok: Vec<f64> = ranking
        .iter()
        .filter(|r| r["meets_tolerance"] == true)
        .map(|r| r["duration_s"].as_f64().unwrap())
        .collect();
    assert!(ok.windows(2).all(|w| w[0] <= w[1]));
    let o = cableride(&["shaper", "recommend", "--band-hz", "0.4", "0.55"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("rank"));
}

#[test]
fn custom_impulses_round_trip() {
    let o = cableride(&[
        "shaper",
        "custom",
        "--impulses",
        "0:0.5, 1.05:0.5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["kind"], "custom");
    assert_eq!(v["impulses"][1]["time_s"], 1.05);
    assert_eq!(v["duration_s"], 1.05);
    // ZV-equivalent frequency 1/(2 × 1.05 s).
    assert!((v["frequency_hz"].as_f64().unwrap() - 1.0 / 2.1).abs() < 1e-12);
}

#[test]
fn sensitivity_writes_csv_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let png = dir.path().join("s.png");
    let o = cableride(&[
        "shaper",
        "zv",
        "zvd",
        "ei",
        "--frequency-hz",
        "1",
        "--sensitivity",
        "--from-hz",
        "0.5",
        "--to-hz",
        "1.5",
        "--points",
        "11",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "shaper,frequency_hz,residual_vibration"
    );
    assert_eq!(text.lines().count(), 1 + 3 * 11);
    // ZV at 1 Hz, undamped: V(1 Hz) = |cos(π/2)| = 0 (row 6 of the zv block).
    let row: Vec<&str> = text.lines().nth(6).unwrap().split(',').collect();
    assert_eq!(row[0], "zv");
    assert!(row[2].parse::<f64>().unwrap() < 1e-12);
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        2,
        "no temporary files left"
    );
}

#[test]
fn bad_input_exits_2_with_a_clear_message() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["shaper", "zv", "--frequency-hz", "0"],
            "--frequency-hz = 0 Hz is outside (0, ∞)",
        ),
        (
            &["shaper", "zv", "--frequency-hz", "-2"],
            "--frequency-hz = -2 Hz",
        ),
        (
            &["shaper", "zv", "--frequency-hz", "nan"],
            "--frequency-hz = NaN",
        ),
        (
            &["shaper", "zv", "--frequency-hz", "1", "--damping", "1"],
            "--damping = 1 is outside [0, 1)",
        ),
        (
            &["shaper", "zv", "--frequency-hz", "1", "--damping", "-0.1"],
            "--damping",
        ),
        (
            &["shaper", "ei", "--frequency-hz", "1", "--vtol", "0"],
            "--vtol = 0 is outside (0, 1)",
        ),
        (
            &["shaper", "ei", "--frequency-hz", "1", "--vtol", "1"],
            "--vtol = 1 is outside (0, 1)",
        ),
        (
            &["shaper", "si", "--band-hz", "2", "1"],
            "lower edge must be below the upper edge",
        ),
        (
            &["shaper", "si", "--band-hz", "1", "1"],
            "lower edge must be below the upper edge",
        ),
        (
            &["shaper", "si", "--band-hz", "inf", "2"],
            "--band-hz LO = inf",
        ),
        (&["shaper", "si"], "needs --band-hz"),
        (&["shaper", "recommend"], "needs --band-hz"),
        (&["shaper", "zv"], "needs --frequency-hz"),
        (
            &["shaper", "zq", "--frequency-hz", "1"],
            "unknown shaper kind `zq`",
        ),
        (
            &[
                "shaper",
                "zv",
                "--frequency-hz",
                "1",
                "--sensitivity",
                "--points",
                "1",
            ],
            "--points = 1",
        ),
        (
            &["shaper", "zv", "--frequency-hz", "1", "--plot", "x.gif"],
            "gif",
        ),
    ];
    for (args, message) in cases {
        let o = cableride(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert!(err.contains(message), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
