//! CLI tests of `cableride cable frequency|response|compare`: JSON keys, files, exit codes and
//! error messages.

mod common;
use common::{cableride, json, stderr};

#[test]
fn frequency_json_has_the_default_points() {
    let v = json(&["cable", "frequency", "--json"]);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 7);
    let xs: Vec<f64> = points
        .iter()
        .map(|p| p["x_over_span"].as_f64().unwrap())
        .collect();
    for (x, expected) in xs.iter().zip([0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]) {
        assert!((x - expected).abs() < 1e-12);
    }
    for p in points {
        assert!(p["stiffness_n_per_m"].is_number() && p["frequency_hz"].is_number());
    }
    // Hand estimate at mid-span for Table 1 (as published): K = 2 EA sin²θ / l with
    // θ = atan(2.5/68.5), l ≈ 68.56 m, EA = 3.534e8 N -> 1.371e4 N/m, f = 1.964 Hz (±1 %).
    let f_mid = points[3]["frequency_hz"].as_f64().unwrap();
    assert!((f_mid / 1.964 - 1.0).abs() < 1e-2, "{f_mid}");
    // Symmetric span: X and 1 − X give the same frequency.
    let f = |i: usize| points[i]["frequency_hz"].as_f64().unwrap();
    assert!((f(0) / f(6) - 1.0).abs() < 1e-9);
    // Corrected adds tension stiffness: higher everywhere.
    let c = json(&["cable", "frequency", "--model", "corrected", "--json"]);
    assert!(c["points"][3]["frequency_hz"].as_f64().unwrap() > f_mid);
}

#[test]
fn response_reports_every_model() {
    for model in ["two-spring", "two-spring-corrected", "beam", "string"] {
        let v = json(&[
            "cable",
            "response",
            "--model",
            model,
            "--start-x",
            "60",
            "--distance",
            "5",
            "--json",
        ]);
        assert_eq!(v["model"], model);
        let peak = v["max_deflection_under_load_m"].as_f64().unwrap();
        assert!(peak > 0.0, "{model}: {peak}");
        assert!(v["residual_amplitude_m"].as_f64().unwrap() >= 0.0);
    }
    let beam = json(&[
        "cable", "response", "--model", "beam", "--preset", "table4", "--json",
    ]);
    // P l³/(48EI) for Table 4: 46.8 m (physics.md §3: "~47 m").
    let s = beam["static_midspan_deflection_m"].as_f64().unwrap();
    assert!((s - 46.8).abs() < 0.1);
    assert_eq!(beam["left_span"], true);
}

#[test]
fn two_spring_whole_span_stops_one_step_short_of_the_support() {
    let v = json(&["cable", "response", "--json"]);
    assert!((v["end_x_m"].as_f64().unwrap() - 136.999).abs() < 1e-9);
    assert_eq!(v["segments"], 136_999);
}

#[test]
fn response_writes_csv_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("ride.csv");
    let png = dir.path().join("ride.png");
    let o = cableride(&[
        "cable",
        "response",
        "--start-x",
        "130",
        "--distance",
        "2",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,load_x_m,deflection_down_m"));
    assert_eq!(lines.count(), 2001); // 2 m in 1 mm steps, plus the start
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    // Fig. 23 style: one curve per Table 2 set, as SVG.
    let svg = dir.path().join("fig23.svg");
    let o = cableride(&[
        "cable",
        "frequency",
        "--plot",
        svg.to_str().unwrap(),
        "--table2-sets",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("set 7") && text.contains("457.2"));
}

#[test]
fn compare_reports_both_rmse_measures_and_sweeps() {
    let v = json(&[
        "cable", "compare", "--preset", "table4", "--modes", "10", "--json",
    ]);
    for key in [
        "rmse_m",
        "rmse_over_span_percent_as_published",
        "rmse_over_reference_peak",
        "reference_peak_m",
        "other_peak_m",
    ] {
        assert!(v[key].is_number(), "missing {key}");
    }
    let rmse = v["rmse_m"].as_f64().unwrap();
    let percent = v["rmse_over_span_percent_as_published"].as_f64().unwrap();
    assert!((percent - 100.0 * rmse / 131.0).abs() < 1e-9);
    let sweep = json(&[
        "cable",
        "compare",
        "--reference",
        "string",
        "--other",
        "two-spring-corrected",
        "--speeds",
        "0.3,0.38,0.43",
        "--distances-to-support",
        "2,3.5",
        "--modes",
        "20",
        "--json",
    ]);
    let rows = sweep["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 6);
    assert_eq!(rows[1]["distance_to_support_m"], 3.5);
    assert_eq!(rows[2]["speed_m_per_s"], 0.38);
}

#[test]
fn bad_input_exits_2_with_a_clear_message() {
    let cases: [(&[&str], &str); 11] = [
        // Regression (issue 12): a sweep's shapes were silently the last point's.
        (
            &[
                "cable",
                "compare",
                "--speeds",
                "0.3,0.4",
                "--shapes-out",
                "shapes.csv",
            ],
            "--shapes-out writes the shapes of a single comparison",
        ),
        (&["cable", "response", "--span", "-1"], "--span = -1 m"),
        (&["cable", "response", "--speed", "0"], "--speed = 0 m/s"),
        (
            &["cable", "response", "--start-x", "200"],
            "--start-x = 200 m",
        ),
        (
            &["cable", "response", "--start-x", "100", "--distance", "40"],
            "--distance = 40 m",
        ),
        (
            &["cable", "response", "--damping-ratio", "1"],
            "--damping-ratio = 1",
        ),
        (&["cable", "frequency", "--radius", "0"], "--radius = 0 m"),
        (
            &["cable", "frequency", "--youngs-modulus", "-5"],
            "--youngs-modulus = -5 Pa",
        ),
        (
            &["cable", "response", "--model", "beam", "--density", "-1"],
            "--density = -1",
        ),
        (
            &["cable", "frequency", "--preset", "nope"],
            "unknown preset `nope`",
        ),
        (
            &["cable", "response", "--model", "beam", "--modes", "0"],
            "--modes = 0",
        ),
    ];
    for (args, message) in cases {
        let o = cableride(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert!(err.contains(message), "{args:?}: {err}");
    }
    // Work that would run for minutes is refused at once, naming the flag to change.
    for (args, message) in [
        (
            &[
                "cable",
                "response",
                "--model",
                "beam",
                "--moving-mass",
                "--speed",
                "1e-3",
            ][..],
            "--speed = 0.001 m/s is outside",
        ),
        (
            &[
                "cable",
                "response",
                "--continuous",
                "--start-x",
                "1",
                "--speed",
                "1e-6",
            ][..],
            "for the continuous model",
        ),
        (&["cable", "response", "--step", "1e-9"][..], "--step = "),
    ] {
        let o = cableride(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(message), "{args:?}: {}", stderr(&o));
    }
    // The two spring-mass load may not reach the support (its springs are infinitely stiff).
    let o = cableride(&["cable", "response", "--start-x", "135", "--distance", "2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("stop short of the support"),
        "{}",
        stderr(&o)
    );
}
