//! CLI tests of `cableride simulate`: default comparison, JSON keys, overrides, files, errors.

mod common;
use common::{cableride, json, stderr};

#[test]
fn default_run_compares_unshaped_and_zv() {
    let o = cableride(&["simulate"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("0.474"), "{text}");
    assert!(text.contains("none") && text.contains("zv"), "{text}");
}

#[test]
fn json_has_the_documented_keys_and_table7_values() {
    let v = json(&["simulate", "--json"]);
    // physics.md §8: Table 7 gives f = 0.4747 Hz, θ_eq = 46.975°.
    assert!((v["natural_frequency_hz"].as_f64().unwrap() - 0.4747).abs() < 1e-4);
    assert!((v["equilibrium_angle_deg"].as_f64().unwrap() - 46.975).abs() < 1e-3);
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for run in runs {
        for key in [
            "command_duration_s",
            "transient_peak_deg",
            "residual_amplitude_deg",
            "residual_peak_to_peak_deg",
        ] {
            assert!(run[key].is_number(), "missing {key}: {run}");
        }
    }
    assert_eq!(runs[0]["shaper"], "none");
    assert_eq!(runs[1]["shaper"], "zv");
    // 3 m at 0.3 m/s and 1 m/s²: 0.3 + 9.7 + 0.3 = 10.3 s; ZV adds half a period (1.0533 s).
    assert!((runs[0]["command_duration_s"].as_f64().unwrap() - 10.3).abs() < 1e-9);
    let penalty = runs[1]["time_penalty_s"].as_f64().unwrap();
    assert!((penalty - 1.0533).abs() < 1e-3, "{penalty}");
    let unshaped = runs[0]["residual_amplitude_deg"].as_f64().unwrap();
    let shaped = runs[1]["residual_amplitude_deg"].as_f64().unwrap();
    assert!(shaped < 0.01 * unshaped, "{shaped} vs {unshaped}");
}

#[test]
fn overrides_change_the_ride() {
    let v = json(&[
        "simulate",
        "--json",
        "--set",
        "command.max_velocity=0.4",
        "--set",
        "shaper.kind=zvd",
        "--set",
        "shaper.compare_unshaped=false",
    ]);
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 1);
    assert_eq!(runs[0]["shaper"], "zvd");
    // 3 m at 0.4 m/s, 1 m/s²: 0.4 + 7.1 + 0.4 = 7.9 s, plus ZVD's full period 2.1066 s.
    let d = runs[0]["command_duration_s"].as_f64().unwrap();
    assert!((d - (7.9 + 2.1066)).abs() < 1e-3, "{d}");
}

#[test]
fn scenario_file_and_dump_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ride.toml");
    std::fs::write(
        &file,
        "[command]\ndistance = 2.52\n[shaper]\nkind = \"ei\"\n[solver]\nmethod = \"linear\"\n",
    )
    .unwrap();
    let f = file.to_str().unwrap();
    let o = cableride(&["simulate", f, "--dump-scenario"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let dumped = String::from_utf8(o.stdout).unwrap();
    assert!(dumped.contains("distance = 2.52"), "{dumped}");
    assert!(dumped.contains("frequency_hz = 0.47"), "{dumped}");
    // The dump is itself a scenario giving the same results.
    let file2 = dir.path().join("dumped.toml");
    std::fs::write(&file2, &dumped).unwrap();
    let mut a = json(&["simulate", f, "--json"]);
    let mut b = json(&["simulate", file2.to_str().unwrap(), "--json"]);
    // Only the cable values' sources differ: the dump writes the Table 7 defaults out, so
    // there they are given.
    assert_eq!(a["cable"]["sources"]["length"], "table7");
    assert_eq!(b["cable"]["sources"]["length"], "given");
    a["cable"]["sources"] = serde_json::Value::Null;
    b["cable"]["sources"] = serde_json::Value::Null;
    assert_eq!(a, b);
}

#[test]
fn out_writes_series_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let o = cableride(&["simulate", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for name in [
        "rocking_none.csv",
        "rocking_zv.csv",
        "theta.png",
        "command_acceleration.png",
        "command_velocity.png",
        "summary.json",
    ] {
        assert!(out.join(name).is_file(), "missing {name}");
    }
    let csv = std::fs::read_to_string(out.join("rocking_zv.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for col in [
        "time_s",
        "theta_deg",
        "theta_minus_eq_deg",
        "command_acceleration_m_per_s2",
        "command_velocity_m_per_s",
        "pivot_acceleration_x_m_per_s2",
        "pivot_acceleration_y_m_per_s2",
    ] {
        assert!(header.contains(col), "{header}");
    }
    // 0.01 s samples over 11.35 s of command plus 1.5 periods (3.16 s).
    assert!(csv.lines().count() > 1400);
    let leftovers: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(std::result::Result::ok)
        .filter(|e| e.file_name().to_string_lossy().contains("tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn bad_input_names_the_key_and_exits_2() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--set", "robot.m_t=-10"],
            "robot.m_t = -10 kg is outside (0, ∞)",
        ),
        (&["--set", "robot.l_low=-0.75"], "robot.l_low"),
        (
            &["--set", "command.max_velocity=-0.3"],
            "command.max_velocity = -0.3 m/s is outside (0, ∞)",
        ),
        (
            &["--set", "command.distance=500"],
            "command.distance = 500 m",
        ),
        (
            &["--set", "shaper.damping=1"],
            "shaper.damping = 1 is outside [0, 1)",
        ),
        (&["--set", "robot.damping_ratio=1"], "robot.damping_ratio"),
        (&["--set", "robot.mass=3"], "unknown key `robot.mass`"),
        (&["--set", "command.distance=far"], "command.distance = far"),
        (&["--set", "shaper.kind=zz"], "shaper.kind = \"zz\""),
        (&["--set", "nokey"], "expected key=value"),
        (
            &[
                "--set",
                "solver.sample_interval=1e-9",
                "--out",
                "/nonexistent-never-written",
            ],
            "solver.sample_interval",
        ),
        (
            &["--set", "solver.max_steps=10"],
            "solver.max_steps = 10 is outside budgets that cover this ride",
        ),
    ];
    for (extra, expected) in cases {
        let mut args = vec!["simulate"];
        args.extend_from_slice(extra);
        let o = cableride(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        let e = stderr(&o);
        assert!(e.contains(expected), "{extra:?}: {e}");
        assert!(!e.contains("panicked"), "{e}");
    }
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    std::fs::write(&file, "[robot]\nm_t = \"heavy\"\n").unwrap();
    let o = cableride(&["simulate", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("m_t"), "{}", stderr(&o));
    let o = cableride(&["simulate", "/nonexistent/ride.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("reading scenario"), "{}", stderr(&o));
}
