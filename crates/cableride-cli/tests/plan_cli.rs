//! CLI tests of `cableride plan`: the table, the JSON shape, the command CSV, the plot, and
//! bad input (named errors, exit 2, no output files).

mod common;
use common::{cableride, json, stderr};

/// The issue's example, Table 7 robot: 3 m, 0.3 m/s, 1 m/s², 0.4747 Hz ± 10 %.
const EXAMPLE: [&str; 15] = [
    "plan",
    "--distance",
    "3",
    "--max-velocity",
    "0.3",
    "--max-acceleration",
    "1",
    "--band-hz",
    "0.42723",
    "0.52217",
    "--damping",
    "0",
    "--residual-deg",
    "0.5",
    "--linear-only",
];

#[test]
fn table_lists_the_optimum_first() {
    let o = cableride(&EXAMPLE);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let first_row = text
        .lines()
        .skip_while(|l| !l.trim_start().starts_with("candidate"))
        .nth(1)
        .unwrap();
    assert!(first_row.trim_start().starts_with("optimum"), "{text}");
    for name in ["bcb ", "bcb-tuned", "bcb+zv ", "bcb+ei ", "bcb+si"] {
        assert!(text.contains(name), "missing {name}: {text}");
    }
}

#[test]
fn json_has_the_issue_shape_and_a_consistent_optimum() {
    let v = json(&[&EXAMPLE[..], &["--json"]].concat());
    let o = &v["optimum"];
    let duration = o["duration_s"].as_f64().unwrap();
    let worst = o["worst_residual_deg"].as_f64().unwrap();
    assert!(worst <= 0.5 * (1.0 + 1e-9) + 1e-6, "{worst}");
    let steps = o["steps"].as_array().unwrap();
    assert!(steps.len() >= 3);
    for s in steps {
        assert!(s["time_s"].is_number() && s["acceleration_m_per_s2"].is_number());
    }
    // The last step returns the acceleration to zero at the end of the move.
    let last = steps.last().unwrap();
    assert!((last["time_s"].as_f64().unwrap() - duration).abs() < 1e-12);
    assert!(last["acceleration_m_per_s2"].as_f64().unwrap().abs() < 1e-12);
    let candidates = v["candidates"].as_array().unwrap();
    assert!(candidates.len() >= 10);
    let best = candidates
        .iter()
        .filter(|c| c["meets_tolerance"] == true && c["within_limits"] == true)
        .map(|c| c["duration_s"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!(duration <= best, "{duration} vs {best}");
    for c in candidates {
        assert!(c["name"].is_string() && c["duration_s"].is_number());
        assert!(c["worst_residual_deg"].is_number());
    }
}

#[test]
fn out_writes_the_command_and_moves_csv_and_plot_draws() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let plot = dir.path().join("plan.svg");
    let o = cableride(
        &[
            &EXAMPLE[..],
            &[
                "--out",
                out.to_str().unwrap(),
                "--plot",
                plot.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("optimum_command.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,acceleration_m_per_s2,velocity_m_per_s,position_m"
    );
    let last: Vec<f64> = lines
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    // At the end: zero acceleration and velocity, 3 m travelled.
    assert!(last[1].abs() < 1e-12 && last[2].abs() < 1e-9, "{last:?}");
    assert!((last[3] - 3.0).abs() < 1e-9, "{last:?}");
    // moves.csv is the --json table: the optimum first, then each candidate, same numbers
    // (--linear-only: no nonlinear column rather than a column of NaN).
    let v = json(&[&EXAMPLE[..], &["--json"]].concat());
    let moves = std::fs::read_to_string(out.join("moves.csv")).unwrap();
    let mut lines = moves.lines();
    assert_eq!(lines.next().unwrap(), "move,duration_s,worst_residual_deg");
    let expected = std::iter::once(("optimum".to_string(), &v["optimum"])).chain(
        v["candidates"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| (c["name"].as_str().unwrap().to_string(), c)),
    );
    let mut count = 0;
    for (line, (name, m)) in lines.zip(expected) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[0], name);
        for (cell, key) in cells[1..].iter().zip(["duration_s", "worst_residual_deg"]) {
            assert_eq!(
                cell.parse::<f64>().unwrap(),
                m[key].as_f64().unwrap(),
                "{name} {key}"
            );
        }
        count += 1;
    }
    assert_eq!(count, 1 + v["candidates"].as_array().unwrap().len());
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("residual over the band") && svg.contains("optimum"));
}

#[test]
fn default_run_checks_every_command_on_the_nonlinear_ride() {
    let v = json(&[
        "plan",
        "--band-hz",
        "0.4747",
        "0.4747",
        "--residual-deg",
        "0.5",
        "--json",
    ]);
    assert!(v["optimum"]["nonlinear_residual_deg"].is_number());
    for c in v["candidates"].as_array().unwrap() {
        assert!(c["nonlinear_residual_deg"].is_number(), "{c}");
    }
}

/// Bad input: one line naming the flag, its value and the allowed range; exit 2; no file.
#[test]
fn bad_input_names_the_flag_and_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let cases: [(&[&str], &str); 9] = [
        (
            &["--distance", "400"],
            "--distance = 400 m is outside (0, 274] m (the cable's arc length)",
        ),
        (&["--distance", "0"], "--distance = 0 m is outside (0, ∞)"),
        (&["--distance", "-3"], "--distance = -3 m is outside (0, ∞)"),
        (
            &["--max-velocity", "0"],
            "--max-velocity = 0 m/s is outside (0, ∞)",
        ),
        (
            &["--max-acceleration", "-1"],
            "--max-acceleration = -1 m/s² is outside (0, ∞)",
        ),
        (
            &["--band-hz", "0.5", "0.4"],
            "--band-hz: LO = 0.5 Hz is above HI = 0.4 Hz",
        ),
        (
            &["--band-hz", "0", "0.4"],
            "--band-hz LO = 0 Hz is outside [1e-6, 1e6] Hz",
        ),
        (
            &["--band-hz", "0.4", "inf"],
            "--band-hz HI = inf Hz is outside [1e-6, 1e6] Hz",
        ),
        (
            &["--residual-deg", "-1"],
            "--residual-deg = -1 ° is outside [0, ∞)",
        ),
    ];
    for (extra, message) in cases {
        // Later flags win in clap only for single values, so build each case from scratch.
        let mut args = vec!["plan", "--out", out.to_str().unwrap()];
        let has = |f: &str| extra.contains(&f);
        if !has("--band-hz") {
            args.extend(["--band-hz", "0.42", "0.52"]);
        }
        if !has("--residual-deg") {
            args.extend(["--residual-deg", "0.5"]);
        }
        args.extend_from_slice(extra);
        let o = cableride(&args);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(err.contains(message), "{extra:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(!out.exists(), "{extra:?} left {}", out.display());
    }
}

#[test]
fn infeasible_tolerance_says_so_with_the_best_achievable_residual() {
    let o = cableride(&[
        "plan",
        "--band-hz",
        "0.33",
        "0.62",
        "--residual-deg",
        "0.0000001",
        "--max-duration",
        "12",
        "--linear-only",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("is infeasible within the limits")
            && err.contains("best achievable worst-case residual")
            && err.contains("up to 12 s tried"),
        "{err}"
    );
}

#[test]
fn band_table_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let table = dir.path().join("band.csv");
    std::fs::write(
        &table,
        "position_m,band_low_hz,band_high_hz\n0,0.45,0.50\n3,0.50,0.55\n",
    )
    .unwrap();
    let v = json(&[
        "plan",
        "--band-table",
        table.to_str().unwrap(),
        "--residual-deg",
        "0.5",
        "--linear-only",
        "--json",
    ]);
    assert_eq!(v["band_hz_at_start"][0].as_f64().unwrap(), 0.45);
    let reversed = dir.path().join("reversed.csv");
    std::fs::write(
        &reversed,
        "position_m,band_low_hz,band_high_hz\n0,0.45,0.50\n3,0.56,0.55\n",
    )
    .unwrap();
    let o = cableride(&[
        "plan",
        "--band-table",
        reversed.to_str().unwrap(),
        "--residual-deg",
        "0.5",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("at position 3 m"), "{}", stderr(&o));
}

/// `--linear-only` leaves the nonlinear column empty: the table says `skipped`, never NaN.
#[test]
fn linear_only_table_prints_no_nan() {
    let o = cableride(&EXAMPLE);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(!text.contains("NaN") && text.contains("skipped"), "{text}");
}

/// A `--max-duration` below the rigid-body bound (10.3 s here) and a jerk limit no command
/// can meet are named errors, exit 2 (both used to print a candidate as the optimum).
#[test]
fn impossible_duration_or_jerk_limits_are_errors() {
    let o = cableride(&[&EXAMPLE[..], &["--max-duration", "1"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--max-duration = 1"), "{}", stderr(&o));
    let o = cableride(&[&EXAMPLE[..], &["--max-jerk", "1e-6"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("infeasible"), "{}", stderr(&o));
}
