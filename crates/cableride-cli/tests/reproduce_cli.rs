//! `cableride reproduce`: files, report entries and `--only` selection.

mod common;
use common::cableride;

#[test]
fn reproduces_a_family_with_data_plots_and_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = cableride(&[
        "reproduce",
        "--only",
        "ride",
        "--only",
        "fig68",
        "--only",
        "fig22",
        "--only",
        "fig27",
        "--out",
        out,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for id in ["fig22", "fig27", "fig47", "fig49", "fig54", "fig68"] {
        for ext in ["csv", "png", "svg"] {
            let p = dir.path().join(format!("{id}.{ext}"));
            assert!(p.exists(), "missing {}", p.display());
        }
    }
    let report = std::fs::read_to_string(dir.path().join("REPORT.md")).unwrap();
    assert!(
        report.contains("## fig54")
            && report.contains("**Thesis:**")
            && report.contains("**Ours:**")
    );
    // The console and the report print the same verdict word for every figure, one of the
    // four the issue names.
    let words = [
        "agrees",
        "same finding, numbers differ",
        "does not reproduce",
        "beyond the thesis",
    ];
    let console = String::from_utf8_lossy(&o.stdout);
    for id in ["fig22", "fig27", "fig47", "fig54", "fig68"] {
        let line = console
            .lines()
            .find(|l| l.split_whitespace().next() == Some(id))
            .unwrap_or_else(|| panic!("no console line for {id}: {console}"));
        let section = report
            .split(&format!("## {id}:"))
            .nth(1)
            .unwrap_or_else(|| panic!("no report section for {id}"));
        let verdict = section
            .lines()
            .find_map(|l| l.strip_prefix("- **Verdict:** "))
            .unwrap_or_else(|| panic!("no verdict for {id}"));
        assert!(words.contains(&verdict), "{id}: {verdict:?}");
        assert!(
            line[id.len()..].trim_start().starts_with(verdict),
            "{id}: console {line:?}, report {verdict:?}"
        );
        // Each verdict comes with its checks: the thesis's number and ours.
        assert!(
            section.contains("  - ") && section.contains("→ "),
            "{id}: {section}"
        );
    }
    let html = std::fs::read_to_string(dir.path().join("index.html")).unwrap();
    assert!(html.contains("<img src=\"fig54.png\""));
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "index.html must work offline"
    );
    // fig61 is not in the selection.
    assert!(!dir.path().join("fig61.csv").exists());
    check_report_page(&html, dir.path(), &console);
}

/// Issue 14, item 4: index.html has REPORT.md's overview: one row per figure linking to a
/// section that exists, with the console's verdict word; every file it links exists; no empty
/// "Why" cell; the documents are named.
fn check_report_page(html: &str, dir: &std::path::Path, console: &str) {
    let start = html
        .find("<table class=\"overview\"")
        .expect("index.html has no overview table");
    let table = &html[start..start + html[start..].find("</table>").unwrap()];
    let rows: Vec<&str> = table.split("<tr>").skip(2).collect();
    assert_eq!(
        rows.len(),
        console.lines().filter(|l| l.starts_with("fig")).count(),
        "one overview row per figure"
    );
    for row in rows {
        let href = row
            .split("href=\"#")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .unwrap_or_else(|| panic!("overview row without a link: {row}"));
        assert!(
            html.contains(&format!("id=\"{href}\"")),
            "the overview links #{href}, which is not on the page"
        );
        let verdict = row
            .split("<td class=\"v\">")
            .nth(1)
            .and_then(|r| r.split('<').next())
            .unwrap_or_else(|| panic!("overview row without a verdict: {row}"));
        let line = console
            .lines()
            .find(|l| l.split_whitespace().next() == Some(href))
            .unwrap_or_else(|| panic!("no console line for {href}"));
        assert!(
            line[href.len()..].trim_start().starts_with(verdict),
            "{href}: console {line:?}, page {verdict:?}"
        );
    }
    // Every local link and image resolves to a file of the reproduction.
    for attr in ["src=\"", "href=\""] {
        for target in html.split(attr).skip(1).filter_map(|r| r.split('"').next()) {
            if let Some(anchor) = target.strip_prefix('#') {
                assert!(html.contains(&format!("id=\"{anchor}\"")), "{target}");
            } else {
                assert!(
                    dir.join(target).exists(),
                    "index.html links {target}, which is missing"
                );
            }
        }
    }
    assert!(!html.contains("<th>Why</th><td></td>"), "empty Why cell");
    for doc in ["docs/physics.md", "docs/validation.md"] {
        assert!(html.contains(doc), "index.html does not name {doc}");
    }
}

/// Inside a checkout, the page links the documents relative to the reproduction folder, and
/// the links resolve.
#[test]
fn report_page_links_the_docs_from_inside_a_checkout() {
    let dir = tempfile::tempdir_in(env!("CARGO_MANIFEST_DIR")).unwrap();
    let o = cableride(&[
        "reproduce",
        "--only",
        "fig47",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(dir.path().join("index.html")).unwrap();
    let link = html
        .split("href=\"")
        .filter_map(|r| r.split('"').next())
        .find(|t| t.ends_with("docs/physics.md"))
        .expect("no link to docs/physics.md");
    assert!(dir.path().join(link).is_file(), "{link} does not resolve");
    check_report_page(&html, dir.path(), &String::from_utf8_lossy(&o.stdout));
}

#[test]
fn unknown_figure_is_rejected() {
    let dir = tempfile::tempdir().unwrap();
    let o = cableride(&[
        "reproduce",
        "--only",
        "fig999",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("fig999") && err.contains("fig54"), "{err}");
}

/// The column `name` of a CSV text, as numbers.
fn csv_column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let j = header
        .iter()
        .position(|h| *h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    lines
        .map(|l| l.split(',').nth(j).unwrap().parse().unwrap())
        .collect()
}

/// Issue 17, item 5: the coupled frequency map (beyond the thesis). Its mid-span row is the
/// `modes --at-x 150` of the same case, run separately through the scenario file and `--set`
/// (the same solver at the same x: agreement to 1e-12, rounding only); its mid-span numbers are
/// physics.md §17's (printed to 5 digits for frequencies, 3 for shares: half the last digit);
/// the in-plane map is mirror-symmetric about mid-span (level supports, and the in-plane body
/// does not depend on which way the robot faces; out of plane it does: physics.md §15); and the
/// report's computed numbers are the CSV's.
#[test]
fn coupled_frequency_map_matches_the_modes_command_and_physics_17() {
    let dir = tempfile::tempdir().unwrap();
    let o = cableride(&[
        "reproduce",
        "--only",
        "coupled-frequency-map",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for file in [
        "coupled-frequency-map.csv",
        "coupled-frequency-map.png",
        "coupled-frequency-map.svg",
        "coupled-frequency-map-shares.png",
        "coupled-frequency-map-shares.svg",
    ] {
        assert!(dir.path().join(file).is_file(), "missing {file}");
    }
    let csv = std::fs::read_to_string(dir.path().join("coupled-frequency-map.csv")).unwrap();
    let x = csv_column(&csv, "x_m");
    // 41 positions k L/42 on the 300 m span: the 21st is mid-span.
    assert_eq!(x.len(), 41);
    let mid = 20;
    assert!((x[mid] - 150.0).abs() < 1e-9, "{}", x[mid]);
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/table7-ride.toml"
    );
    let at_mid = common::json(&[
        "modes",
        scenario,
        "--set",
        "cable.conductor=aster570",
        "--set",
        "cable.span=300",
        "--set",
        "cable.sag=6",
        "--set",
        "cable.segments=200",
        "--at-x",
        "150",
        "--count",
        "4",
        "--json",
    ]);
    let close = |a: f64, b: f64, tol: f64, what: &str| {
        assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tolerance {tol})");
    };
    close(
        csv_column(&csv, "rigid_path_rocking_hz")[mid],
        at_mid["rocking_rigid_path_hz"].as_f64().unwrap(),
        1e-12,
        "f_r",
    );
    for (family, key, angle) in [
        ("in_plane", "in_plane_modes", "rocking"),
        ("out_of_plane", "out_of_plane_modes", "roll"),
    ] {
        let modes = at_mid[key].as_array().unwrap();
        assert_eq!(modes.len(), 4);
        for (k, m) in modes.iter().enumerate() {
            let n = k + 1;
            for (column, field) in [
                (format!("{family}_{n}_hz"), "frequency_hz"),
                (format!("{family}_{n}_robot"), "robot_participation"),
                (format!("{family}_{n}_{angle}"), "rocking_share"),
            ] {
                close(
                    csv_column(&csv, &column)[mid],
                    m[field].as_f64().unwrap(),
                    1e-12,
                    &column,
                );
            }
        }
    }
    // physics.md §17: f_r = 0.47471 Hz; at mid-span the least robot share 0.802, the pair
    // 0.46747 / 0.47635 Hz (from its 299-position map at 200 segments).
    close(
        csv_column(&csv, "rigid_path_rocking_hz")[0],
        0.47471,
        5e-6,
        "f_r (§17)",
    );
    close(
        csv_column(&csv, "in_plane_2_hz")[mid],
        0.46747,
        5e-6,
        "pair, lower (§17)",
    );
    close(
        csv_column(&csv, "in_plane_3_hz")[mid],
        0.47635,
        5e-6,
        "pair, upper (§17)",
    );
    close(
        csv_column(&csv, "in_plane_3_robot")[mid],
        0.802,
        5e-4,
        "robot share (§17)",
    );
    // In plane the map is its own mirror image, x ↔ L − x (the solver's rounding: 1e-9).
    let columns: Vec<String> = csv
        .lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect();
    for column in columns.iter().filter(|c| c.starts_with("in_plane_")) {
        let v = csv_column(&csv, column);
        for k in 0..v.len() {
            let mirror = v[v.len() - 1 - k];
            close(v[k], mirror, 1e-9 * v[k].abs().max(1.0), column);
        }
    }
    // The report's computed numbers, recomputed from the CSV: per position the in-plane mode
    // with the largest robot share (the robot mode, §17), its least share and its largest
    // relative distance from f_r.
    let f_r = csv_column(&csv, "rigid_path_rocking_hz")[0];
    let hz: Vec<Vec<f64>> = (1..=4)
        .map(|n| csv_column(&csv, &format!("in_plane_{n}_hz")))
        .collect();
    let robot: Vec<Vec<f64>> = (1..=4)
        .map(|n| csv_column(&csv, &format!("in_plane_{n}_robot")))
        .collect();
    let (mut least, mut deviation) = (f64::INFINITY, 0.0_f64);
    for i in 0..x.len() {
        let best = (0..4)
            .max_by(|&a, &b| robot[a][i].total_cmp(&robot[b][i]))
            .unwrap();
        least = least.min(robot[best][i]);
        let d = hz[best][i] / f_r - 1.0;
        if d.abs() > deviation.abs() {
            deviation = d;
        }
    }
    let report = std::fs::read_to_string(dir.path().join("REPORT.md")).unwrap();
    let section = report
        .split("## coupled-frequency-map:")
        .nth(1)
        .expect("no report section");
    assert!(
        section.contains("- **Verdict:** beyond the thesis"),
        "{section}"
    );
    for text in [
        format!("its least robot share is {least:.3}"),
        format!("f_c/f_r − 1 at most {deviation:+.1e}"),
    ] {
        assert!(section.contains(&text), "{text:?} not in {section}");
    }
}

/// The rows of a CSV text as (first column, the row's cells).
fn csv_rows(csv: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

/// The scenario keys of `coupled-shaper-residuals` (its note prints them), without the model:
/// the Table 7 ride (the scenario defaults) centred on mid-span of ASTER570, 300 m, sag 6 m.
const SHAPER_CASE: [&str; 6] = [
    "--set",
    "cable.span=300",
    "--set",
    "cable.sag=6",
    "--set",
    "command.placement=mid_span",
];

/// Issue 17, item 5: the residuals of rigid-path vs coupling-aware shapers (beyond the
/// thesis). References:
/// - the coupled column's ZV-at-f_r row is `simulate --set cable.model=coupled`'s ZV run of the
///   same case and window, run separately (the same computation by another path: the
///   scenario's own ZV design; 1e-9° allows the CSV's and JSON's decimal round trips only);
/// - the rigid column's unshaped, ZV, ZVD and EI rows are `simulate`'s on the rigid path with
///   `shaper.kind` = zv, zvd, ei (1e-9°, likewise);
/// - closed forms on the rigid path: EI leaves V_tol = 0.05 of the unshaped residual at its
///   design frequency (linear theory; tolerance 0.001, five times the relative nonlinear floor
///   that the ZV leaves, 0.0013° of 7.25°); a ZV designed at f_c leaves
///   |cos(π f_r / (2 f_c))| of it (undamped ZV, impulses ½ at 0 and T_c/2), with f_c from an
///   independent `modes` run at the move's end (400 segments, as the design), within twice the
///   ZV-at-f_r residual (the nonlinear part the closed form omits);
/// - the report's ratio, rigid-path ZV over the best coupling-aware residual on the coupled
///   ride, recomputed from the CSV.
#[test]
fn coupled_shaper_residuals_match_simulate_and_the_closed_forms() {
    let dir = tempfile::tempdir().unwrap();
    let o = cableride(&[
        "reproduce",
        "--only",
        "coupled-shaper-residuals",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for file in [
        "coupled-shaper-residuals.csv",
        "coupled-shaper-residuals.png",
        "coupled-shaper-residuals.svg",
    ] {
        assert!(dir.path().join(file).is_file(), "missing {file}");
    }
    let csv = std::fs::read_to_string(dir.path().join("coupled-shaper-residuals.csv")).unwrap();
    let (header, rows) = csv_rows(&csv);
    assert_eq!(
        header,
        ["shaper", "rigid_residual_deg", "coupled_residual_deg"]
    );
    let names: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(
        names,
        [
            "unshaped",
            "ZV f_r",
            "ZVD f_r",
            "EI f_r",
            "ZV f_c",
            "scheduled ZV f_c ⊗ ZV f₂"
        ]
    );
    let value = |shaper: &str, column: usize| -> f64 {
        rows.iter().find(|r| r[0] == shaper).unwrap()[column]
            .parse()
            .unwrap()
    };
    let (rigid, coupled) = (1, 2);
    let close = |a: f64, b: f64, tol: f64, what: &str| {
        assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tolerance {tol})");
    };
    let simulate = |extra: &[&str]| {
        let mut args = vec!["simulate"];
        args.extend_from_slice(&SHAPER_CASE);
        args.extend_from_slice(extra);
        args.push("--json");
        common::json(&args)
    };
    let residual =
        |runs: &serde_json::Value, k: usize| runs["runs"][k]["residual_amplitude_deg"].as_f64();
    // The ZV run alone (a coupled ride takes a minute in a debug build), over the figure's
    // window: one beat of the split pair and 1.5 periods, 55 periods (physics.md §18).
    let on_coupled = simulate(&[
        "--set",
        "cable.model=coupled",
        "--set",
        "cable.conductor=aster570",
        "--set",
        "cable.segments=634",
        "--set",
        "solver.residual_window_periods=55",
        "--set",
        "shaper.compare_unshaped=false",
    ]);
    assert_eq!(on_coupled["runs"][0]["shaper"], "zv");
    close(
        value("ZV f_r", coupled),
        residual(&on_coupled, 0).unwrap(),
        1e-9,
        "coupled, ZV f_r",
    );
    for (kind, row) in [("zv", "ZV f_r"), ("zvd", "ZVD f_r"), ("ei", "EI f_r")] {
        let on_rigid = simulate(&["--set", &format!("shaper.kind={kind}")]);
        assert_eq!(on_rigid["runs"][1]["shaper"], kind);
        close(
            value("unshaped", rigid),
            residual(&on_rigid, 0).unwrap(),
            1e-9,
            "rigid, unshaped",
        );
        close(
            value(row, rigid),
            residual(&on_rigid, 1).unwrap(),
            1e-9,
            row,
        );
    }
    // Closed forms on the rigid path.
    let unshaped = value("unshaped", rigid);
    let floor = value("ZV f_r", rigid);
    close(
        value("EI f_r", rigid) / unshaped,
        0.05,
        0.001,
        "EI / unshaped",
    );
    let f_r = on_coupled["natural_frequency_hz"].as_f64().unwrap();
    let modes = common::json(&[
        "modes",
        "--set",
        "cable.conductor=aster570",
        "--set",
        "cable.span=300",
        "--set",
        "cable.sag=6",
        "--set",
        "cable.segments=400",
        "--at-x",
        "151.5",
        "--count",
        "12",
        "--json",
    ]);
    let robot_mode = modes["in_plane_modes"]
        .as_array()
        .unwrap()
        .iter()
        .max_by(|a, b| {
            let share = |m: &serde_json::Value| m["robot_participation"].as_f64().unwrap();
            share(a).total_cmp(&share(b))
        })
        .unwrap();
    let f_c = robot_mode["frequency_hz"].as_f64().unwrap();
    // The other mode holding the most rocking: f₂, whose beat with f_c sets the window.
    let f2 = modes["in_plane_modes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["frequency_hz"] != robot_mode["frequency_hz"])
        .max_by(|a, b| {
            let share = |m: &serde_json::Value| m["rocking_share"].as_f64().unwrap();
            share(a).total_cmp(&share(b))
        })
        .unwrap()["frequency_hz"]
        .as_f64()
        .unwrap();
    let window = (1.5 + f_r / (f_c - f2).abs()).max(20.0).ceil();
    assert_eq!(window, 55.0, "physics.md §18's window");
    let zv_at_f_c = (std::f64::consts::FRAC_PI_2 * f_r / f_c).cos().abs() * unshaped;
    close(
        value("ZV f_c", rigid),
        zv_at_f_c,
        2.0 * floor,
        "rigid, ZV f_c",
    );
    // The report's ratio, from the CSV.
    let best_aware = ["ZV f_c", "scheduled ZV f_c ⊗ ZV f₂"]
        .iter()
        .map(|s| value(s, coupled))
        .fold(f64::INFINITY, f64::min);
    let ratio = value("ZV f_r", coupled) / best_aware;
    let report = std::fs::read_to_string(dir.path().join("REPORT.md")).unwrap();
    let section = report
        .split("## coupled-shaper-residuals:")
        .nth(1)
        .expect("no report section");
    assert!(
        section.contains("- **Verdict:** beyond the thesis"),
        "{section}"
    );
    for text in [
        format!("The rigid-path ZV leaves {ratio:.1} × the best coupling-aware"),
        format!("over {window} rigid-path periods on the coupled ride"),
    ] {
        assert!(section.contains(&text), "{text:?} not in {section}");
    }
}
