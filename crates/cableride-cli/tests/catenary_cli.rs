//! CLI tests of `cableride catenary`: output shape, files, exit codes and error messages.

mod common;
use common::{cableride, stderr};

#[test]
fn default_run_reports_table1_span() {
    let o = cableride(&["catenary"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("137.1000 m"), "{text}");
    assert!(text.contains("2.500000 m"), "{text}");
}

#[test]
fn json_has_the_documented_keys() {
    let o = cableride(&["catenary", "--span", "137.1", "--sag", "2.5", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "a_m",
        "b",
        "c_m",
        "arc_length_m",
        "support_slope_deg",
        "min_radius_of_curvature_m",
        "horizontal_tension_n",
    ] {
        assert!(v[key].is_number(), "missing {key}");
    }
    // Parabolic estimate L²/(8s) = 939.82 m; the catenary's a is within 0.1 % of it.
    let a = v["a_m"].as_f64().unwrap();
    assert!((a / 939.8205 - 1.0).abs() < 1e-3, "a = {a}");
    // Level span: b = L/(2a).
    assert!((v["b"].as_f64().unwrap() - 137.1 / (2.0 * a)).abs() < 1e-12);
}

#[test]
fn writes_csv_and_plots_without_leftovers() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("shape.csv");
    let png = dir.path().join("shape.png");
    let svg = dir.path().join("shape.svg");
    for plot in [&png, &svg] {
        let o = cableride(&[
            "catenary",
            "--span",
            "200",
            "--sag",
            "5",
            "--points",
            "11",
            "--out",
            csv.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "x_m,y_m,slope_deg,radius_of_curvature_m,arc_length_m,tension_n"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 11);
    // Mid-span row: x = 100 m, y = −sag.
    assert!((rows[5][0] - 100.0).abs() < 1e-12);
    assert!((rows[5][1] + 5.0).abs() < 1e-9);
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        3,
        "temporary files left"
    );
}

fn assert_bad(args: &[&str], expected: &[&str]) {
    let o = cableride(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let err = stderr(&o);
    for e in expected {
        assert!(err.contains(e), "{args:?}: stderr {err:?} lacks {e:?}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert!(o.stdout.is_empty(), "nothing printed on bad input");
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_2() {
    assert_bad(
        &["catenary", "--span", "-1", "--sag", "2"],
        &["--span = -1 m", "(0, ∞)"],
    );
    assert_bad(
        &["catenary", "--span", "0", "--sag", "2"],
        &["--span = 0 m"],
    );
    assert_bad(
        &["catenary", "--span", "100", "--sag", "0"],
        &["--sag = 0 m", "(0, ∞)"],
    );
    assert_bad(
        &["catenary", "--span", "NaN", "--sag", "2"],
        &["--span = NaN m"],
    );
    assert_bad(
        &["catenary", "--span", "inf", "--sag", "2"],
        &["--span = inf m"],
    );
    assert_bad(
        &["catenary", "--span", "100", "--length", "99"],
        &["--length = 99 m", "(span, ∞) = (100, ∞) m"],
    );
    assert_bad(
        &["catenary", "--length", "10", "--sag", "6"],
        &["--length = 10 m"],
    );
    assert_bad(&["catenary", "--span", "100"], &["exactly two of"]);
    assert_bad(
        &["catenary", "--span", "100", "--sag", "1", "--points", "1"],
        &["--points = 1"],
    );
    assert_bad(&["catenary", "--spam", "100"], &["--spam"]);
    assert_bad(&["catenary", "--span", "abc", "--sag", "1"], &["abc"]);
    assert_bad(
        &[
            "catenary",
            "--span",
            "100",
            "--sag",
            "1",
            "--plot",
            "/tmp/x.jpg",
        ],
        &[".svg or .png"],
    );
}

#[test]
fn help_exits_zero() {
    let o = cableride(&["catenary", "--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).contains("--span"));
}
