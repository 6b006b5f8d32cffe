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

/// The residual semi-amplitude (deg) of the shaped run of `simulate ARGS --json`.
fn shaped_residual_deg(args: &[&str]) -> (String, f64) {
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    all.push("--json");
    let o = cableride(&all);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let run = &v["runs"].as_array().unwrap()[1];
    (
        run["shaper"].as_str().unwrap().to_owned(),
        run["residual_amplitude_deg"].as_f64().unwrap(),
    )
}

#[test]
fn an_si_design_rides_from_its_json_file_as_kind_si_does() {
    // Design → simulate loop (issue 14, item 1): the SI shaper `shaper si --json` writes,
    // read back through `shaper.from_file` (relative to the scenario file), gives the same
    // ride as `shaper.kind = "si"` with the same band, damping (0, the robot's default) and
    // V_tol (0.05, both defaults). Reference: the same impulses simulated twice; serde's JSON
    // numbers round-trip f64 exactly, so the residuals must be equal to the last bit.
    let dir = tempfile::tempdir().unwrap();
    let o = cableride(&["shaper", "si", "--band-hz", "0.4", "0.55", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::create_dir(dir.path().join("shapers")).unwrap();
    std::fs::write(dir.path().join("shapers/si.json"), &o.stdout).unwrap();
    let scenario = dir.path().join("ride.toml");
    std::fs::write(
        &scenario,
        "[shaper]\nkind = \"custom\"\nfrom_file = \"shapers/si.json\"\n",
    )
    .unwrap();
    let (name, from_file) = shaped_residual_deg(&[scenario.to_str().unwrap()]);
    assert_eq!(name, "custom");
    let (name, designed) = shaped_residual_deg(&[
        "--set",
        "shaper.kind=si",
        "--set",
        "shaper.band_hz=[0.4, 0.55]",
    ]);
    assert_eq!(name, "si");
    assert_eq!(
        from_file.to_bits(),
        designed.to_bits(),
        "{from_file} vs {designed}"
    );
    // And the design does its job on the Table 7 ride (0.4747 Hz inside the band): the
    // residual is below V_tol = 5 % of the unshaped ride's 12.8 deg (golden simulate-zvd's
    // unshaped run at 0.4 m/s is 12.8 deg; this ride at 0.3 m/s is of the same order).
    assert!(designed > 0.0 && designed < 0.05 * 12.8, "{designed}");
}

#[test]
fn custom_impulses_in_a_scenario_ride_as_the_shaper_they_spell() {
    // A ZV shaper written out by hand as shaper.impulses: the ride equals kind = "zv" at the
    // same frequency. Reference: ZV at f = 0.4747127161641703 Hz, ζ = 0 is [0.5, 0.5] at
    // [0, 1/(2f)] (physics.md §6); the times differ from the designed ZV's by round-off only,
    // so the residuals agree to 1e-9 deg, not bitwise.
    let f = 0.4747127161641703_f64;
    let half = 0.5 / f;
    let (_, zv) = shaped_residual_deg(&["--set", &format!("shaper.frequency_hz={f}")]);
    let (name, custom) = shaped_residual_deg(&[
        "--set",
        "shaper.kind=custom",
        "--set",
        &format!("shaper.impulses=[[0, 0.5], [{half}, 0.5]]"),
    ]);
    assert_eq!(name, "custom");
    assert!((zv - custom).abs() < 1e-9, "{zv} vs {custom}");
}

/// `shaper ARGS --export FORMAT FILE` and `shaper ARGS --json`: the file's text and the JSON.
fn export(args: &[&str], format: &str, file: &std::path::Path) -> (String, serde_json::Value) {
    let mut all = vec!["shaper"];
    all.extend_from_slice(args);
    let mut with_export = all.clone();
    with_export.extend_from_slice(&["--export", format, file.to_str().unwrap()]);
    let o = cableride(&with_export);
    assert!(o.status.success(), "{}", stderr(&o));
    all.push("--json");
    let o = cableride(&all);
    assert!(o.status.success(), "{}", stderr(&o));
    (
        std::fs::read_to_string(file).unwrap(),
        serde_json::from_slice(&o.stdout).unwrap(),
    )
}

#[test]
fn the_exported_c_header_compiles_and_holds_the_json_values() {
    // A C program includes the exported header and prints every value with %.17g (enough
    // digits to identify a double); each must be exactly the double in `--json`'s output.
    // Skipped (with a note) only if no C compiler is installed; CI has gcc.
    let Some(cc) = ["cc", "gcc", "clang"].into_iter().find(|c| {
        std::process::Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    }) else {
        eprintln!("note: no C compiler found; the C export test did not run");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let header = dir.path().join("shaper.h");
    for args in [
        &["si", "--band-hz", "0.4", "0.55", "--vtol", "0.03"][..],
        &["ei", "--frequency-hz", "0.4747", "--damping", "0.05"][..],
    ] {
        let (text, json) = export(args, "c", &header);
        assert!(text.contains(&format!("kind: {}", args[0])), "{text}");
        assert!(text.contains("V_tol"), "{text}");
        let program = dir.path().join("print.c");
        std::fs::write(
            &program,
            "#include <stdio.h>\n#include \"shaper.h\"\nint main(void) {\n\
             printf(\"%u\\n\", cableride_shaper_impulse_count);\n\
             for (unsigned int i = 0; i < CABLERIDE_SHAPER_IMPULSE_COUNT; i++)\n\
             printf(\"%.17g %.17g\\n\", cableride_shaper_times_s[i], cableride_shaper_amplitudes[i]);\n\
             return 0;\n}\n",
        )
        .unwrap();
        let exe = dir.path().join("print");
        let built = std::process::Command::new(cc)
            .args(["-std=c99", "-Wall", "-Werror", "-o"])
            .arg(&exe)
            .arg(&program)
            .output()
            .unwrap();
        assert!(
            built.status.success(),
            "{}",
            String::from_utf8_lossy(&built.stderr)
        );
        let out = std::process::Command::new(&exe).output().unwrap();
        let out = String::from_utf8(out.stdout).unwrap();
        let mut lines = out.lines();
        let impulses = json["impulses"].as_array().unwrap();
        assert_eq!(lines.next().unwrap(), impulses.len().to_string());
        for (line, imp) in lines.zip(impulses) {
            let (t, a) = line.split_once(' ').unwrap();
            assert_eq!(t.parse::<f64>().unwrap(), imp["time_s"].as_f64().unwrap());
            assert_eq!(
                a.parse::<f64>().unwrap(),
                imp["amplitude"].as_f64().unwrap()
            );
        }
    }
}

#[test]
fn json_and_csv_exports_hold_the_same_impulses() {
    let dir = tempfile::tempdir().unwrap();
    let args = &["zvd", "--frequency-hz", "0.4747"][..];
    let (text, json) = export(args, "json", &dir.path().join("zvd.json"));
    let exported: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(exported, json);
    let (text, json) = export(args, "csv", &dir.path().join("zvd.csv"));
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "time_s,amplitude");
    let impulses = json["impulses"].as_array().unwrap();
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), impulses.len());
    for (row, imp) in rows.iter().zip(impulses) {
        let (t, a) = row.split_once(',').unwrap();
        assert_eq!(t.parse::<f64>().unwrap(), imp["time_s"].as_f64().unwrap());
        assert_eq!(
            a.parse::<f64>().unwrap(),
            imp["amplitude"].as_f64().unwrap()
        );
    }
}

#[test]
fn a_sweep_file_reads_its_shaper_file_relative_to_itself() {
    // `sweep FILE.toml` with shaper.from_file = "zv.json" beside it, run from another working
    // directory: the shaper is found and every point has a custom row.
    let dir = tempfile::tempdir().unwrap();
    let o = cableride(&["shaper", "zv", "--frequency-hz", "0.4747", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::write(dir.path().join("zv.json"), &o.stdout).unwrap();
    let file = dir.path().join("sweep.toml");
    std::fs::write(
        &file,
        "[shaper]\nkind = \"custom\"\nfrom_file = \"zv.json\"\n[solver]\nmethod = \"linear\"\n\
         [sweep]\naxes = [{ key = \"command.max_velocity\", values = [0.3, 0.4] }]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = cableride(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(
        csv.lines().filter(|l| l.contains(",custom,")).count(),
        2,
        "{csv}"
    );
}

#[test]
fn a_shaper_file_given_with_set_is_relative_to_the_working_directory() {
    // The README's loop: `shaper si … --json > out/si.json`, then
    // `simulate --set shaper.kind=custom --set shaper.from_file=out/si.json` (no quotes).
    let dir = tempfile::tempdir().unwrap();
    let o = cableride(&["shaper", "si", "--band-hz", "0.4", "0.55", "--json"]);
    std::fs::create_dir(dir.path().join("out")).unwrap();
    std::fs::write(dir.path().join("out/si.json"), &o.stdout).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_cableride"))
        .current_dir(dir.path())
        .args([
            "simulate",
            "--set",
            "shaper.kind=custom",
            "--set",
            "shaper.from_file=out/si.json",
            "--set",
            "solver.method=linear",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["runs"][1]["shaper"], "custom");
}
