//! `cableride identify` and `simulate --record` end to end: the chain measure → identify →
//! shaper → simulate, the JSON contract, and the one-line bad-input errors (exit 2).

mod common;

use common::{cableride, json, stderr};
use std::fmt::Write as _;
use std::path::Path;

fn path_str(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A free decay of 0.47 Hz, ζ = 0.02, 20 s at 100 Hz (closed form, no noise but a 10⁻³ deg
/// dither so the noise floor is not zero), as CSV.
fn decay_csv(dir: &Path, name: &str) -> std::path::PathBuf {
    let mut s = String::from("time_s,theta_deg,other\n");
    let w = 2.0 * std::f64::consts::PI * 0.47;
    for i in 0..2000 {
        let t = f64::from(i) * 0.01;
        let y = 3.0 * (-0.02 * w * t).exp() * (w * (1.0f64 - 0.0004).sqrt() * t).cos()
            + 1e-3 * if i % 2 == 0 { 1.0 } else { -1.0 };
        writeln!(s, "{t},{y},1").unwrap();
    }
    let p = dir.join(name);
    std::fs::write(&p, s).unwrap();
    p
}

/// The chain: a ride with ζ = 0.03 simulated with IMU noise → `--record` → `identify
/// --recommend --scenario` → the recommended shaper on the same ride leaves ≤ 5 % of the
/// unshaped residual; and the identified ζ's interval contains 0.03 within 10 % (the
/// amplitude dependence shifts nothing in ζ at this size).
#[test]
fn chain_simulate_record_identify_recommend() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("ride.csv");
    let scenario = dir.path().join("ride.toml");
    std::fs::write(&scenario, "[robot]\ndamping_ratio = 0.03\n").unwrap();
    let o = cableride(&[
        "simulate",
        path_str(&scenario),
        "--record",
        path_str(&rec),
        "--noise-deg",
        "0.05",
        "--sample-rate-hz",
        "100",
        "--seed",
        "7",
        "--bias-deg",
        "0.2",
        "--drift-deg-per-s",
        "0.001",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&[
        "identify",
        path_str(&rec),
        "--signal-column",
        "theta_deg",
        "--motion-column",
        "command_velocity_m_per_s",
        "--recommend",
        "--scenario",
        path_str(&scenario),
        "--json",
    ]);
    let z = v["damping_ratio"].as_f64().unwrap();
    assert!((z - 0.03).abs() < 0.003, "{v}");
    let ratio = v["scenario_check"]["shaped_over_unshaped"]
        .as_f64()
        .unwrap();
    assert!(ratio <= 0.05, "{v}");
    assert!(
        v["recommend"]["recommended"]["meets_tolerance"]
            .as_bool()
            .unwrap()
    );
    // The same with the gyro column (derivative model).
    let g = json(&[
        "identify",
        path_str(&rec),
        "--signal-column",
        "theta_rate_deg_per_s",
        "--motion-column",
        "command_velocity_m_per_s",
        "--json",
    ]);
    let fg = g["frequency_hz"].as_f64().unwrap();
    let fa = v["frequency_hz"].as_f64().unwrap();
    assert!((fg - fa).abs() < 1e-3 * fa, "{fg} vs {fa}");
}

/// The same seed gives the same record byte for byte; another seed another one.
#[test]
fn records_are_reproducible_from_the_seed() {
    let dir = tempfile::tempdir().unwrap();
    let run = |seed: &str, name: &str| {
        let p = dir.path().join(name);
        let o = cableride(&[
            "simulate",
            "--set",
            "solver.residual_window_periods=2",
            "--record",
            path_str(&p),
            "--noise-deg",
            "0.1",
            "--seed",
            seed,
            "--decay-s",
            "2",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read(p).unwrap()
    };
    assert_eq!(run("5", "a.csv"), run("5", "b.csv"));
    assert_ne!(run("5", "a.csv"), run("6", "c.csv"));
}

/// The JSON contract of the issue: the named fields exist with the right shapes.
#[test]
fn json_has_the_documented_fields() {
    let dir = tempfile::tempdir().unwrap();
    let f = decay_csv(dir.path(), "d.csv");
    let v = json(&["identify", path_str(&f), "--json"]);
    for k in ["frequency_hz", "damping_ratio"] {
        assert!(v[k].is_f64(), "{k}: {v}");
    }
    for k in ["frequency_hz_ci95", "damping_ratio_ci95", "window_s"] {
        assert_eq!(v[k].as_array().unwrap().len(), 2, "{k}");
    }
    assert!(v["modes"].as_array().unwrap()[0]["frequency_hz_ci95"].is_array());
    assert!(v["warnings"].is_array());
    assert!(
        (v["frequency_hz"].as_f64().unwrap() - 0.47).abs() < 1e-4,
        "{v}"
    );
    assert!(
        (v["damping_ratio"].as_f64().unwrap() - 0.02).abs() < 1e-3,
        "{v}"
    );
}

/// `--plot` writes a PNG.
#[test]
fn plot_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let f = decay_csv(dir.path(), "d.csv");
    let png = dir.path().join("fit.png");
    let o = cableride(&["identify", path_str(&f), "--plot", path_str(&png)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
}

/// Two modes (0.42 and 0.55 Hz) in one record are resolved by `--modes auto`.
#[test]
fn two_modes_with_modes_auto() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = String::from("time_s,theta_deg\n");
    let (w1, w2) = (
        2.0 * std::f64::consts::PI * 0.42,
        2.0 * std::f64::consts::PI * 0.55,
    );
    for i in 0..2000 {
        let t = f64::from(i) * 0.01;
        let y = 2.0 * (-0.02 * w1 * t).exp() * (w1 * t).cos()
            + 1.0 * (-0.02 * w2 * t).exp() * (w2 * t + 1.0).cos()
            + 1e-3 * if i % 2 == 0 { 1.0 } else { -1.0 };
        writeln!(s, "{t},{y}").unwrap();
    }
    let f = dir.path().join("two.csv");
    std::fs::write(&f, s).unwrap();
    let v = json(&["identify", path_str(&f), "--modes", "auto", "--json"]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2, "{v}");
    let mut fs: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    fs.sort_by(f64::total_cmp);
    assert!(
        (fs[0] - 0.42).abs() < 1e-3 && (fs[1] - 0.55).abs() < 1e-3,
        "{fs:?}"
    );
}

/// A one-cycle record is reported NOT RELIABLE, and `--recommend` refuses it (exit 2).
#[test]
fn single_cycle_is_refused_for_a_shaper() {
    let dir = tempfile::tempdir().unwrap();
    let f = decay_csv(dir.path(), "d.csv");
    let o = cableride(&["identify", path_str(&f), "--to", "2.1"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("NOT RELIABLE"));
    let o = cableride(&["identify", path_str(&f), "--to", "2.1", "--recommend"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not reliable"), "{}", stderr(&o));
}

/// Runs `identify` on a file with `content` and returns its stderr, checking exit 2 and one
/// line.
fn bad(content: &[u8], extra: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.csv");
    std::fs::write(&f, content).unwrap();
    let mut args = vec!["identify", path_str(&f)];
    args.extend_from_slice(extra);
    let o = cableride(&args);
    assert_eq!(o.status.code(), Some(2), "{args:?}");
    let e = stderr(&o);
    assert_eq!(e.trim_end().lines().count(), 1, "not one line: {e}");
    assert!(
        e.contains("bad.csv") || extra.iter().any(|a| a.starts_with("--")),
        "{e}"
    );
    e
}

fn rows(n: usize) -> String {
    let mut s = String::from("time_s,theta_deg,v\n");
    for i in 0..n {
        writeln!(s, "{},{},0", i as f64 * 0.1, (i as f64).sin()).unwrap();
    }
    s
}

/// The bad inputs: each a one-line error naming the file and the row or column.
#[test]
fn bad_inputs_are_one_line_errors() {
    let e = bad(rows(50).as_bytes(), &["--signal-column", "angle_deg"]);
    assert!(
        e.contains("no column `angle_deg`") && e.contains("time_s, theta_deg, v"),
        "{e}"
    );
    let mut s = rows(50);
    s = s
        .replacen("\n1,", "\n0.1,", 1)
        .replacen("\n0.2,", "\n0.1,", 1);
    let e = bad(s.as_bytes(), &[]);
    assert!(e.contains("row 4") && e.contains("repeats"), "{e}");
    let s = rows(50).replacen("\n0.30000000000000004,", "\n0.05,", 1);
    let e = bad(s.as_bytes(), &[]);
    assert!(e.contains("row 5") && e.contains("goes back"), "{e}");
    let s = rows(50).replacen(",0.8414709848078965,", ",NaN,", 1);
    let e = bad(s.as_bytes(), &[]);
    assert!(
        e.contains("row 3") && e.contains("`theta_deg`") && e.contains("not a finite"),
        "{e}"
    );
    let e = bad(b"", &[]);
    assert!(e.contains("empty"), "{e}");
    let e = bad(rows(1).as_bytes(), &[]);
    assert!(e.contains("1 data row;"), "{e}");
    let e = bad(&[0x89, b'P', b'N', b'G', 0, 0, 1, 2, 0xff], &[]);
    assert!(e.contains("not a text CSV"), "{e}");
    let e = bad(rows(100).as_bytes(), &["--from", "50", "--to", "60"]);
    assert!(e.contains("outside") && e.contains("bad.csv"), "{e}");
    let e = bad(rows(100).as_bytes(), &["--modes", "9"]);
    assert!(e.contains("--modes = 9"), "{e}");
    let e = bad(rows(100).as_bytes(), &["--margin", "2"]);
    assert!(e.contains("--margin = 2"), "{e}");
}

/// Several records at different counterweight positions, generated from the model with
/// J_p = 0.8 kg m² (closed-form frequencies), fit robot.pulley_inertia = 0.8 with misfits ≈ 0.
#[test]
fn several_records_fit_one_key() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("s.toml");
    std::fs::write(&scenario, "[robot]\npulley_inertia = 0.0\n").unwrap();
    let mut files = Vec::new();
    for (k, l_act) in [0.4, 0.6, 0.75].iter().enumerate() {
        // f = √(g D / I_P)/2π with Table 7 masses and lengths (independent arithmetic).
        let d = (25.0f64 * 0.75 - 10.0 * 0.125).hypot(25.0 * l_act);
        let ip = 0.8 + 10.0 * 0.125 * 0.125 + 25.0 * (0.75 * 0.75 + l_act * l_act);
        let w = (9.81 * d / ip).sqrt();
        let mut s = String::from("time_s,theta_deg\n");
        for i in 0..2000 {
            let t = f64::from(i) * 0.01;
            let wd = w * (1.0f64 - 0.0004).sqrt();
            let y = 1.0 * (-0.02 * w * t).exp() * (wd * t).cos()
                + 1e-3 * if i % 2 == 0 { 1.0 } else { -1.0 };
            writeln!(s, "{t},{y}").unwrap();
        }
        let f = dir.path().join(format!("r{k}.csv"));
        std::fs::write(&f, s).unwrap();
        files.push(f);
    }
    let mut args = vec!["identify"];
    args.extend(files.iter().map(|f| path_str(f)));
    let out = dir.path().join("cal.toml");
    args.extend_from_slice(&[
        "--scenario",
        path_str(&scenario),
        "--fit-key",
        "robot.pulley_inertia",
        "--record-set",
        "robot.l_act=0.4,0.6,0.75",
        "--write-scenario",
        path_str(&out),
        "--json",
    ]);
    let v = json(&args);
    let value = v["fit"]["value"].as_f64().unwrap();
    assert!((value - 0.8).abs() < 0.01, "{v}");
    for r in v["fit"]["records"].as_array().unwrap() {
        assert!(r["misfit_sigmas"].as_f64().unwrap().abs() < 3.0, "{r}");
    }
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.contains("pulley_inertia = 0.8") || text.contains("pulley_inertia = 0.79"),
        "{text}"
    );
}

/// The spectrum path refuses the damping of a short record's lightly damped peak.
#[test]
fn spectrum_refuses_unresolved_damping() {
    let dir = tempfile::tempdir().unwrap();
    let f = decay_csv(dir.path(), "d.csv");
    let v = json(&["identify", path_str(&f), "--method", "spectrum", "--json"]);
    assert!(v["damping_ratio"].is_null(), "{v}");
    assert!(
        (v["frequency_hz"].as_f64().unwrap() - 0.47).abs() < 0.05,
        "{v}"
    );
}

/// `--auto-window` on a simulated ride starts after the ride (the command ends at 10.3 s for
/// the default ride; the window may start later, never before) and finds ζ = 0.03 within 10 %.
#[test]
fn auto_window_on_a_simulated_ride() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("ride.csv");
    let o = cableride(&[
        "simulate",
        "--set",
        "robot.damping_ratio=0.03",
        "--record",
        path_str(&rec),
        "--noise-deg",
        "0.05",
        "--seed",
        "4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for column in ["theta_deg", "theta_rate_deg_per_s"] {
        let v = json(&[
            "identify",
            path_str(&rec),
            "--signal-column",
            column,
            "--auto-window",
            "--json",
        ]);
        let start = v["window_s"][0].as_f64().unwrap();
        assert!(start >= 10.29, "{column}: {v}");
        assert!(
            (v["damping_ratio"].as_f64().unwrap() - 0.03).abs() < 0.003,
            "{column}: {v}"
        );
    }
}

/// A tangential accelerometer column needs its radius; the unit of an unnamed column must be
/// given.
#[test]
fn accelerometer_needs_a_radius_and_units_a_name() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("a.csv");
    let mut s = String::from("time_s,acc_m_per_s2,raw\n");
    for i in 0..100 {
        writeln!(s, "{},{},0", f64::from(i) * 0.1, (f64::from(i) * 0.3).sin()).unwrap();
    }
    std::fs::write(&f, s).unwrap();
    let o = cableride(&["identify", path_str(&f), "--signal-column", "acc_m_per_s2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--radius-m"), "{}", stderr(&o));
    let o = cableride(&["identify", path_str(&f), "--signal-column", "raw"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("give --units"), "{}", stderr(&o));
}

/// A `--segment-s` too short or too long for the window is named in the user's flag and
/// unit (it used to be reported as `--segment-length` in samples, e.g. 9223372036854776000).
#[test]
fn spectrum_segment_outside_the_window_names_segment_s() {
    // 50 rows at 10 Hz: 8 samples = 0.8 s, the window's 50 = 5 s.
    for value in ["1e-300", "0.5", "1e300"] {
        let e = bad(
            rows(50).as_bytes(),
            &["--method", "spectrum", "--segment-s", value],
        );
        assert!(
            e.contains("--segment-s = ") && e.contains("s is outside [0.800000, 5.000000] s"),
            "{e}"
        );
    }
}

/// `--noise-deg 1e308` overflowed the angle column to inf and wrote it with exit 0: now a
/// one-line error naming the flags, exit 2, and no file.
#[test]
fn record_overflow_is_refused_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("r.csv");
    let o = cableride(&[
        "simulate",
        "--set",
        "solver.residual_window_periods=2",
        "--record",
        path_str(&p),
        "--noise-deg",
        "1e308",
        "--decay-s",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("--noise-deg") && e.trim_end().lines().count() == 1,
        "{e}"
    );
    assert!(!p.exists());
}

/// `--record-set KEY=NaN,…` used to reach the fit and fail as "no valid value of the fitted
/// key reproduces the frequency"; now the flag and the value are named.
#[test]
fn record_set_names_a_non_finite_value() {
    let dir = tempfile::tempdir().unwrap();
    let f = decay_csv(dir.path(), "d.csv");
    let scenario = dir.path().join("s.toml");
    std::fs::write(&scenario, "[robot]\ndamping_ratio = 0.03\n").unwrap();
    let o = cableride(&[
        "identify",
        path_str(&f),
        path_str(&f),
        "--scenario",
        path_str(&scenario),
        "--fit-key",
        "robot.pulley_inertia",
        "--record-set",
        "robot.l_act=NaN,0.6",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("--record-set robot.l_act: `NaN` is not a finite number"),
        "{e}"
    );
}

#[test]
fn the_scenario_is_read_as_simulate_reads_it() {
    // Through the same reader: the 16 MiB cap (a device is refused, not read forever), and
    // shaper.from_file relative to the scenario's directory, not the working directory.
    let dir = tempfile::tempdir().unwrap();
    let record = decay_csv(dir.path(), "decay.csv");
    let o = cableride(&[
        "identify",
        path_str(&record),
        "--recommend",
        "--scenario",
        "/dev/zero",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("larger than 16 MiB"), "{}", stderr(&o));
    let sub = dir.path().join("ride");
    std::fs::create_dir(&sub).unwrap();
    let shaper = cableride(&["shaper", "zv", "--frequency-hz", "0.47", "--json"]);
    assert!(shaper.status.success(), "{}", stderr(&shaper));
    std::fs::write(sub.join("zv.json"), &shaper.stdout).unwrap();
    let scenario = sub.join("ride.toml");
    std::fs::write(
        &scenario,
        "[shaper]\nkind = \"custom\"\nfrom_file = \"zv.json\"\n",
    )
    .unwrap();
    let o = cableride(&[
        "identify",
        path_str(&record),
        "--recommend",
        "--scenario",
        path_str(&scenario),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}
