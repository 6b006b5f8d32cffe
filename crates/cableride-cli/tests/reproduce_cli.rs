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
