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
