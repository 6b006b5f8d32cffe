//! `cableride simulate --animate`: the self-contained page and the animated SVG, loaded in a
//! real (headless) browser.
//!
//! The browser tests run when `CABLERIDE_BROWSER_TEST=1` (CI sets it: a missing browser then
//! fails) or when `/usr/bin/chromium` exists; `CABLERIDE_BROWSER` names another binary.
//! Otherwise they say SKIPPED and pass; the file checks without a browser always run.

mod common;
use common::{cableride, stderr};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser to use, or `None` (skip) when none is wanted.
fn browser() -> Option<PathBuf> {
    let wanted = std::env::var("CABLERIDE_BROWSER_TEST").is_ok_and(|v| v == "1");
    let path = std::env::var_os("CABLERIDE_BROWSER")
        .map_or_else(|| PathBuf::from("/usr/bin/chromium"), PathBuf::from);
    if path.exists() {
        Some(path)
    } else {
        assert!(
            !wanted,
            "CABLERIDE_BROWSER_TEST=1 but no browser at {} (apt-get install chromium)",
            path.display()
        );
        eprintln!("SKIPPED: no browser at {}", path.display());
        None
    }
}

/// Headless Chromium on `url` with `extra` flags; returns (stdout, stderr).
fn chromium(browser: &Path, profile: &Path, url: &str, extra: &[&str]) -> (String, String) {
    let o = Command::new(browser)
        .args([
            "--headless",
            "--disable-gpu",
            "--no-sandbox",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
            "--window-size=1040,860",
            "--virtual-time-budget=3000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(url)
        .output()
        .expect("run the browser");
    assert!(o.status.success(), "browser failed: {}", stderr(&o));
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The value of attribute `name` on the dumped DOM's root element.
fn root_attribute(dom: &str, name: &str) -> Option<String> {
    let start = dom.find("<html")?;
    let tag = &dom[start..start + dom[start..].find('>')?];
    let key = format!("{name}=\"");
    let at = tag.find(&key)? + key.len();
    Some(tag[at..at + tag[at..].find('"')?].to_string())
}

fn animate(dir: &Path, file: &str) -> PathBuf {
    let path = dir.join(file);
    let o = cableride(&["simulate", "--animate", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        path.exists(),
        "--animate {file} wrote no {}",
        path.display()
    );
    path
}

/// θ (deg) of the shaped run at `t` from `simulate --out`'s CSV (sampled every 0.01 s): an
/// independent read of the same simulation, for the page's value.
fn csv_theta_at(dir: &Path, t: f64) -> f64 {
    let out = dir.join("series");
    let o = cableride(&["simulate", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("rocking_zv.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let (ti, thi) = (
        header.iter().position(|h| *h == "time_s").unwrap(),
        header.iter().position(|h| *h == "theta_deg").unwrap(),
    );
    for line in lines {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        if (cells[ti] - t).abs() < 1e-9 {
            return cells[thi];
        }
    }
    panic!("no sample at t = {t} s");
}

#[test]
fn the_page_is_self_contained_and_the_svg_is_animated() {
    let dir = tempfile::tempdir().unwrap();
    let html = std::fs::read_to_string(animate(dir.path(), "ride.html")).unwrap();
    // No network: no external scripts, styles, images or fonts (the SVG namespace URI is a
    // name, not a fetch).
    let without_namespace = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    for needle in ["http://", "https://", "<link", " src=", "@import", "url("] {
        assert!(
            !without_namespace.contains(needle),
            "page refers outside itself ({needle})"
        );
    }
    for id in [
        "id=\"play\"",
        "id=\"scrub\"",
        "id=\"body-shaped\"",
        "id=\"body-unshaped\"",
    ] {
        assert!(html.contains(id), "page lacks {id}");
    }
    let svg = std::fs::read_to_string(animate(dir.path(), "ride.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
    // Rotation of both bodies, the cable under them, the dots and the cursor are animated.
    assert!(
        svg.matches("<animateTransform").count() >= 7,
        "too few animations"
    );
    assert!(svg.contains("type=\"rotate\""));
    // A wrong extension is refused before anything is simulated or written.
    let bad = dir.path().join("ride.gif");
    let o = cableride(&["simulate", "--animate", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains(".html or .svg"), "{}", stderr(&o));
    assert!(!bad.exists());
}

#[test]
fn the_page_runs_without_errors_in_a_browser_and_frames_differ() {
    let Some(browser) = browser() else { return };
    let dir = tempfile::tempdir().unwrap();
    let page = animate(dir.path(), "ride.html");
    let url = |fragment: &str| format!("file://{}{fragment}", page.display());
    let profile = dir.path().join("profile");
    let mut theta = Vec::new();
    for t in ["1.0", "3.0"] {
        let (dom, log) = chromium(
            &browser,
            &profile,
            &url(&format!("#t={t}")),
            &["--dump-dom"],
        );
        assert_eq!(
            root_attribute(&dom, "data-cableride-status").as_deref(),
            Some("ready"),
            "the page's script did not run to its end at #t={t}"
        );
        assert!(!log.contains("Uncaught"), "console error at #t={t}: {log}");
        let time: f64 = root_attribute(&dom, "data-time-s")
            .unwrap()
            .parse()
            .unwrap();
        assert!(
            (time - t.parse::<f64>().unwrap()).abs() < 1e-9,
            "page at {time} s"
        );
        let shaped: f64 = root_attribute(&dom, "data-theta-deg-shaped")
            .unwrap()
            .parse()
            .unwrap();
        theta.push(shaped);
    }
    // The page shows the simulation: θ at 1.0 s agrees with the CSV of the same ride to the
    // page's 4-decimal rounding plus linear interpolation between 0.04 s frames (< 1e-3 deg:
    // |θ''| ≲ 10 deg/s² here, so (0.04 s)²/8 · 10 deg/s² = 2e-3 bounds it; 1.0 s is a frame,
    // leaving only the rounding).
    let reference = csv_theta_at(dir.path(), 1.0);
    assert!(
        (theta[0] - reference).abs() < 1e-3,
        "page θ(1.0 s) = {} deg, CSV {reference} deg",
        theta[0]
    );
    assert!(
        (theta[0] - theta[1]).abs() > 0.1,
        "θ at 1 s and 3 s: {theta:?}"
    );
    // And the pictures at the two times differ.
    let shots: Vec<Vec<u8>> = ["1.0", "3.0"]
        .iter()
        .map(|t| {
            let png = dir.path().join(format!("frame-{t}.png"));
            chromium(
                &browser,
                &profile,
                &url(&format!("#t={t}")),
                &[&format!("--screenshot={}", png.display())],
            );
            std::fs::read(&png).unwrap()
        })
        .collect();
    assert!(
        shots[0] != shots[1],
        "the frames at 1 s and 3 s are identical"
    );

    // The error marker can fail: a page whose script throws is reported as such.
    let broken = dir.path().join("broken.html");
    let text = std::fs::read_to_string(&page)
        .unwrap()
        .replace("'use strict';", "'use strict'; null.crash();");
    std::fs::write(&broken, text).unwrap();
    let (dom, log) = chromium(
        &browser,
        &profile,
        &format!("file://{}", broken.display()),
        &["--dump-dom"],
    );
    let status = root_attribute(&dom, "data-cableride-status").unwrap();
    assert!(status.starts_with("error"), "broken page reported {status}");
    assert!(
        log.contains("Uncaught"),
        "the console check is blind: {log}"
    );
}

#[test]
fn the_animated_svg_loads_and_moves_in_a_browser() {
    let Some(browser) = browser() else { return };
    let dir = tempfile::tempdir().unwrap();
    let svg = animate(dir.path(), "ride.svg");
    let profile = dir.path().join("profile");
    let url = format!("file://{}", svg.display());
    let (dom, _) = chromium(&browser, &profile, &url, &["--dump-dom"]);
    assert!(
        !dom.contains("error on line"),
        "the SVG does not parse: {}",
        &dom[..dom.len().min(600)]
    );
    // SMIL runs on the browser's virtual clock: the pictures 0.5 s and 3 s in differ.
    let shots: Vec<Vec<u8>> = [500, 3000]
        .iter()
        .map(|ms| {
            let png = dir.path().join(format!("svg-{ms}.png"));
            chromium(
                &browser,
                &profile,
                &url,
                &[
                    &format!("--virtual-time-budget={ms}"),
                    &format!("--screenshot={}", png.display()),
                ],
            );
            std::fs::read(&png).unwrap()
        })
        .collect();
    assert!(shots[0] != shots[1], "the SVG does not move");
}
