//! Issue 14, item 5: `--plot FILE` writes exactly FILE, for every command that takes --plot
//! (several panels go into the one figure), and `shaper recommend --plot` and `cable static
//! --plot` write theirs.

mod common;
use common::{cableride, stderr};
use std::path::Path;

/// The image files (png, svg) in `dir`, sorted.
fn images(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            let ext = Path::new(n).extension().and_then(|e| e.to_str());
            matches!(ext, Some("png" | "svg"))
        })
        .collect();
    names.sort();
    names
}

/// Runs `args` with `--plot DIR/NAME` in a fresh directory; the only image written is NAME,
/// and it is a PNG or an SVG as its extension says.
fn writes_exactly(args: &[&str], name: &str, setup: impl FnOnce(&Path)) {
    let dir = tempfile::tempdir().unwrap();
    setup(dir.path());
    let plot = dir.path().join(name);
    let mut full: Vec<String> = args
        .iter()
        .map(|a| a.replace("{dir}", dir.path().to_str().unwrap()))
        .collect();
    full.push("--plot".into());
    full.push(plot.to_str().unwrap().into());
    let refs: Vec<&str> = full.iter().map(String::as_str).collect();
    let o = cableride(&refs);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    assert_eq!(images(dir.path()), vec![name.to_string()], "{args:?}");
    let bytes = std::fs::read(&plot).unwrap();
    if Path::new(name).extension().is_some_and(|e| e == "png") {
        assert_eq!(&bytes[1..4], b"PNG", "{args:?}");
    } else {
        assert!(bytes.starts_with(b"<svg"), "{args:?}");
    }
}

#[test]
fn every_plot_flag_writes_the_named_file() {
    let none = |_: &Path| {};
    writes_exactly(
        &["catenary", "--span", "137.1", "--sag", "2.5"],
        "cat.png",
        none,
    );
    writes_exactly(&["cable", "frequency"], "freq.svg", none);
    writes_exactly(
        &["cable", "compare", "--preset", "table4"],
        "compare.svg",
        none,
    );
    writes_exactly(
        &["cable", "response", "--model", "two-spring-corrected"],
        "response.svg",
        none,
    );
    writes_exactly(&["cable", "static"], "static.png", none);
    writes_exactly(
        &[
            "shaper",
            "zv",
            "zvd",
            "--frequency-hz",
            "0.4747",
            "--sensitivity",
        ],
        "sens.svg",
        none,
    );
    writes_exactly(
        &["shaper", "recommend", "--band-hz", "0.4", "0.55"],
        "recommend.png",
        none,
    );
    writes_exactly(
        &[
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
        ],
        "plan.svg",
        none,
    );
    writes_exactly(
        &["identify", "{dir}/ride.csv", "--signal-column", "theta_deg"],
        "fit.svg",
        |dir| {
            let record = dir.join("ride.csv");
            let o = cableride(&["simulate", "--record", record.to_str().unwrap()]);
            assert!(o.status.success(), "{}", stderr(&o));
        },
    );
    // One axis: one line per shaper.
    writes_exactly(
        &[
            "sweep",
            "--axis",
            "command.distance=2:3:0.5",
            "--out",
            "{dir}/one",
        ],
        "line.svg",
        none,
    );
    // Two axes and two shapers: one figure with a panel per shaper (it wrote fig65-none.png
    // and fig65-zv.png before).
    writes_exactly(
        &[
            "sweep",
            "--axis",
            "command.distance=2:3:0.5",
            "--axis",
            "command.max_velocity=0.3:0.4:0.1",
            "--out",
            "{dir}/two",
        ],
        "fig65.png",
        none,
    );
}

/// `cable static --plot` draws the loaded cable (its help promises it) beside the profile.
#[test]
fn cable_static_plot_shows_the_loaded_cable() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("static.svg");
    let o = cableride(&["cable", "static", "--plot", plot.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&plot).unwrap();
    for label in ["unloaded", "loaded", "load: ", "Irvine linear theory"] {
        assert!(svg.contains(label), "the plot lacks {label:?}");
    }
}

/// `shaper recommend --plot` draws every ranked candidate with the band and V_tol.
#[test]
fn shaper_recommend_plot_has_every_candidate_band_and_tolerance() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("rec.svg");
    let o = cableride(&[
        "shaper",
        "recommend",
        "--band-hz",
        "0.4",
        "0.55",
        "--json",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let ranking: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let svg = std::fs::read_to_string(&plot).unwrap();
    for c in ranking["ranking"].as_array().unwrap() {
        let kind = c["kind"].as_str().unwrap();
        // A legend entry "KIND (duration s)" per candidate, the kind as the figures write it
        // (ZV, EI2, SI); plotters puts text on its own line.
        let entry = format!("{} (", kind.to_ascii_uppercase());
        assert!(
            svg.lines().any(|l| l.trim_start().starts_with(&entry)),
            "no curve for {kind}"
        );
    }
    assert!(svg.contains("V_tol = 0.05") && svg.contains("band 0.4 – 0.55 Hz"));
}
