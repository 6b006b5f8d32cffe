//! CLI tests of the reference cable: `cableride cable static|modes` and
//! `cable response --model lumped-mass`: JSON keys, exit codes and error messages.

mod common;
use common::{cableride, json, stderr};

#[test]
fn static_reports_deflection_and_tension() {
    let v = json(&["cable", "static", "--json"]);
    let d = v["deflection_under_load_m"].as_f64().unwrap();
    let h = v["horizontal_tension_n"].as_f64().unwrap();
    // Hand estimate (Irvine linear theory, Table 1 rod, 90 kg at mid-span): H ≈ wL²/8s =
    // 151.2 × 137² / 20 = 1.419e5 N unloaded; deflection ≈ 0.08 m (physics.md §5 scale).
    assert!(d > 0.05 && d < 0.12, "{d}");
    assert!(h > 1.419e5 && h < 1.6e5, "{h}");
    assert!(v["linear_theory"]["within_range"].is_boolean());
    // Light conductor: the same robot deflects ASTER570 about half a metre (physics.md §5).
    let a = json(&["cable", "static", "--conductor", "aster570", "--json"]);
    let da = a["deflection_under_load_m"].as_f64().unwrap();
    assert!(da > 0.3 && da < 0.8, "{da}");
}

#[test]
fn static_profile_is_symmetric() {
    let v = json(&["cable", "static", "--profile", "--points", "5", "--json"]);
    let p = v["profile"].as_array().unwrap();
    assert_eq!(p.len(), 5);
    let d = |i: usize| p[i]["deflection_down_m"].as_f64().unwrap();
    assert!(d(0).abs() < 1e-9 && d(4).abs() < 1e-9);
    assert!((d(1) - d(3)).abs() < 1e-6 * d(2));
    // λ² ≈ 53 ≫ 4π²: stretching resists the symmetric shape, so the load deflects the cable
    // more at the quarter points than at mid-span. Irvine's linear formula
    // v ∝ ξ(1 − ξ)[1 − (λ²/(1 + λ²/12))(P/wL)... ξ(1 − ξ)] (irvine.rs) predicts the same order.
    let lin = |i: usize| p[i]["linear_deflection_down_m"].as_f64().unwrap();
    assert!(lin(1) > lin(2));
    assert!(d(1) > d(2) && d(2) > 0.0);
}

#[test]
fn modes_reports_irvine_and_range() {
    let v = json(&["cable", "modes", "--json"]);
    for key in [
        "in_plane_symmetric_hz",
        "in_plane_antisymmetric_hz",
        "out_of_plane_hz",
    ] {
        assert_eq!(v[key].as_array().unwrap().len(), 3, "{key}");
    }
    let lambda2 = v["irvine_lambda_squared"].as_f64().unwrap();
    assert!(lambda2 > 0.0);
    // Out-of-plane f₁ = c/(2L) and antisymmetric f₁ = c/L (Irvine), c = √(H/μ).
    let c = v["wave_speed_m_per_s"].as_f64().unwrap();
    let out1 = v["out_of_plane_hz"][0].as_f64().unwrap();
    let anti1 = v["in_plane_antisymmetric_hz"][0].as_f64().unwrap();
    assert!((out1 - c / 274.0).abs() < 1e-9 && (anti1 - c / 137.0).abs() < 1e-9);
    assert!(v["linear_theory_in_range"].is_boolean());
    // A 1:5 sag is outside Irvine's flat-sag range and is reported as such.
    let deep = json(&["cable", "modes", "--sag", "27.4", "--json"]);
    assert_eq!(deep["linear_theory_in_range"], false);
    assert!(!deep["range_notes"].as_array().unwrap().is_empty());
    // The lumped-mass cable's frequencies come along on request.
    let l = json(&["cable", "modes", "--segments", "40", "--json"]);
    assert_eq!(l["lumped_mass"]["in_plane_hz"].as_array().unwrap().len(), 3);
}

#[test]
fn lumped_mass_response_has_the_summary_keys() {
    let v = json(&[
        "cable",
        "response",
        "--model",
        "lumped-mass",
        "--segments",
        "30",
        "--start-x",
        "60",
        "--distance",
        "5",
        "--speed",
        "0.43",
        "--settle-time",
        "2",
        "--json",
    ]);
    assert_eq!(v["model"], "lumped-mass");
    let d = v["max_deflection_under_load_m"].as_f64().unwrap();
    assert!(d > 0.05 && d < 0.12, "{d}");
    assert!(v["residual_amplitude_m"].as_f64().unwrap() >= 0.0);
    assert_eq!(v["segments"], 30);
}

#[test]
fn bad_input_exits_2_with_the_flag_named() {
    for (args, needle) in [
        (
            vec!["cable", "static", "--axial-stiffness", "-1"],
            "--axial-stiffness",
        ),
        (
            vec!["cable", "static", "--load-position", "1.5"],
            "--load-position",
        ),
        (
            vec!["cable", "modes", "--mass-per-length", "0"],
            "--mass-per-length",
        ),
        (
            vec!["cable", "static", "--conductor", "nope"],
            "unknown preset",
        ),
        (
            vec![
                "cable",
                "response",
                "--model",
                "lumped-mass",
                "--segments",
                "1",
            ],
            "--segments",
        ),
        (
            vec![
                "cable",
                "response",
                "--model",
                "lumped-mass",
                "--max-step",
                "0",
            ],
            "--max-step",
        ),
    ] {
        let o = cableride(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn lumped_mass_writes_the_cable_shape_over_time() {
    let dir = tempfile::tempdir().unwrap();
    let shapes = dir.path().join("shapes.csv");
    let o = cableride(&[
        "cable",
        "response",
        "--model",
        "lumped-mass",
        "--segments",
        "10",
        "--start-x",
        "60",
        "--distance",
        "2",
        "--settle-time",
        "0",
        "--shapes-out",
        shapes.to_str().unwrap(),
        "--shape-interval",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&shapes).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,node,x_m,y_m"));
    // 2 m at 0.3 m/s ≈ 6.7 s: shapes at 0, 1, …, 6 s and the end, 11 nodes each.
    let rows = lines.count();
    assert_eq!(rows % 11, 0, "{rows}");
    assert!(rows / 11 >= 7, "{rows}");
}

#[test]
fn a_run_that_would_not_finish_is_refused() {
    let o = cableride(&[
        "cable",
        "response",
        "--model",
        "lumped-mass",
        "--segments",
        "10",
        "--max-step",
        "1e-6",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("largest time step"), "{}", stderr(&o));
}

#[test]
fn study_reports_both_comparisons() {
    let dir = tempfile::tempdir().unwrap();
    let v = json(&[
        "cable",
        "study",
        "--conductors",
        "table1",
        "--sets",
        "1",
        "--segments",
        "10",
        "--max-step",
        "0.5",
        "--plot-format",
        "svg",
        "--out-dir",
        dir.path().to_str().unwrap(),
        "--json",
    ]);
    let text = v.to_string();
    for key in [
        "static_exact_midspan_m",
        "static_two_spring_published_midspan_m",
        "rmse_published_over_lumped_peak",
        "rmse_corrected_over_lumped_peak",
    ] {
        assert!(text.contains(key), "{key} missing: {text}");
    }
    for file in [
        "study_summary.csv",
        "static_table1.svg",
        "dynamic_table1.svg",
    ] {
        assert!(dir.path().join(file).exists(), "{file}");
    }
    let o = cableride(&["cable", "study", "--sets", "9"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--sets"), "{}", stderr(&o));
}
