//! Every citation of the physics document (`physics.md §N`, `§N.M`, `§N–M`, `§N, §M`) in the
//! repository's code, docs, help texts and scripts names a numbered heading of
//! `docs/physics.md`, so no citation dangles.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The cited file's name. Kept out of the literal samples below so that this file's own
/// tests of the checker (which cite missing sections on purpose) are not citations.
const DOC: &str = "physics.md";

/// Citations found when this test was written (issue 12: 79 citations in 37 files). The
/// scan must find at least these, so it cannot pass by finding none; when references are
/// deliberately removed, lower the numbers with them.
const KNOWN_CITATIONS: usize = 79;
const KNOWN_FILES: usize = 37;

/// Text files that can hold a citation: Rust sources and rustdoc, Markdown, manifests and
/// scenarios, and the comparison scripts under `bench/`.
const EXTENSIONS: &[&str] = &["rs", "md", "toml", "py", "m", "sh", "txt", "html"];
const SKIPPED_DIRS: &[&str] = &["target", ".git"];

/// One citation: the line it is on (1-based) and the section numbers it names.
#[derive(Debug, PartialEq)]
struct Citation {
    line: usize,
    sections: Vec<String>,
}

/// Reads a section number ("5", "5.1") at the start of `s`; returns it and the rest.
fn section_number(s: &str) -> Option<(String, &str)> {
    let digits = |t: &str| t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
    let mut end = digits(s);
    if end == 0 {
        return None;
    }
    // Sub-sections: a dot followed by digits ("5.1"); a dot ending a sentence is not one.
    while s[end..].starts_with('.') && digits(&s[end + 1..]) > 0 {
        end += 1 + digits(&s[end + 1..]);
    }
    Some((s[..end].to_string(), &s[end..]))
}

/// The sections cited right after the file name in `after`, or `None` for a plain mention
/// of the file (a link, "docs/physics.md in the repository").
fn cited_sections(after: &str) -> Option<Vec<String>> {
    let rest = after.trim_start_matches([' ', '\u{a0}']);
    let rest = rest.strip_prefix('§')?.trim_start_matches('§');
    let (first, mut rest) = section_number(rest)?;
    let mut sections = vec![first];
    loop {
        if let Some(range) = rest.strip_prefix(['–', '-']) {
            // "§2–4": every section from the last one to this one.
            let Some((last, tail)) = section_number(range) else {
                break;
            };
            let from = sections.last().and_then(|s| s.parse::<u32>().ok());
            match (from, last.parse::<u32>()) {
                (Some(lo), Ok(hi)) if lo < hi => {
                    sections.extend((lo + 1..=hi).map(|n| n.to_string()));
                }
                _ => sections.push(last),
            }
            rest = tail;
        } else if let Some(next) = rest
            .strip_prefix(',')
            .map(|t| t.trim_start_matches(' '))
            .and_then(|t| t.strip_prefix('§'))
        {
            // "§3, §5".
            let Some((section, tail)) = section_number(next) else {
                break;
            };
            sections.push(section);
            rest = tail;
        } else {
            break;
        }
    }
    Some(sections)
}

/// Every citation in `text`.
fn citations(text: &str) -> Vec<Citation> {
    let mut found = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let mut rest = line;
        while let Some(at) = rest.find(DOC) {
            rest = &rest[at + DOC.len()..];
            if let Some(sections) = cited_sections(rest) {
                found.push(Citation {
                    line: index + 1,
                    sections,
                });
            }
        }
    }
    found
}

/// Section numbers of the numbered headings of a Markdown document: "## 5. Title" gives
/// "5", "### 5.1 Title" gives "5.1".
fn headings(doc: &str) -> Vec<String> {
    doc.lines()
        .filter_map(|line| {
            let title = line.strip_prefix('#')?.trim_start_matches('#');
            let title = title.strip_prefix(' ')?;
            let (number, rest) = section_number(title)?;
            (rest.starts_with(". ") || rest.starts_with(' ')).then_some(number)
        })
        .collect()
}

/// (line, section) of every cited section of `text` that is not among `headings`.
fn dangling(text: &str, headings: &BTreeSet<String>) -> Vec<(usize, String)> {
    citations(text)
        .into_iter()
        .flat_map(|c| c.sections.into_iter().map(move |s| (c.line, s)))
        .filter(|(_, s)| !headings.contains(s))
        .collect()
}

fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// Every file under `dir` with one of [`EXTENSIONS`], skipping [`SKIPPED_DIRS`].
fn text_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() {
            if !SKIPPED_DIRS.contains(&name) {
                text_files(&path, out);
            }
        } else if path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| EXTENSIONS.contains(&e))
        {
            out.push(path);
        }
    }
}

#[test]
fn every_physics_citation_names_a_heading_of_docs_physics_md() {
    let root = repository_root();
    let doc = fs::read_to_string(root.join("docs").join(DOC)).expect("docs/physics.md exists");
    let numbers = headings(&doc);
    let unique: BTreeSet<String> = numbers.iter().cloned().collect();
    assert_eq!(
        unique.len(),
        numbers.len(),
        "a section number is used twice: {numbers:?}"
    );

    let mut files = Vec::new();
    text_files(&root, &mut files);
    let (mut cited, mut citing_files, mut problems) = (0, 0, Vec::new());
    for path in &files {
        // Files that are not UTF-8 text cannot hold a citation.
        let Ok(text) = fs::read_to_string(path) else {
            continue;
        };
        let found = citations(&text).len();
        if found > 0 {
            cited += found;
            citing_files += 1;
        }
        let relative = path.strip_prefix(&root).unwrap_or(path).display();
        for (line, section) in dangling(&text, &unique) {
            problems.push(format!("{relative}:{line}: §{section}"));
        }
    }
    assert!(
        problems.is_empty(),
        "citations of sections that docs/physics.md does not have (its sections: {unique:?}):\n{}",
        problems.join("\n")
    );
    assert!(
        cited >= KNOWN_CITATIONS && citing_files >= KNOWN_FILES,
        "found {cited} citations in {citing_files} files, expected at least {KNOWN_CITATIONS} \
         in {KNOWN_FILES}: is the scan still looking at the repository?"
    );
}

#[test]
fn a_citation_of_a_missing_section_is_reported() {
    let doc = "# Title\n\n## 0. Conventions\n\n## 5. Cables\n\n### 5.1 Elastic\n";
    let known: BTreeSet<String> = headings(doc).into_iter().collect();
    assert_eq!(known, ["0", "5", "5.1"].map(String::from).into());
    let text = format!("ok ({DOC} §5)\nsee {DOC} §42 and {DOC} §5.2\n{DOC} §0.");
    assert_eq!(
        dangling(&text, &known),
        vec![(2, "42".to_string()), (2, "5.2".to_string())]
    );
}

#[test]
fn lists_and_ranges_cite_every_section_they_span() {
    let sections = |text: &str| -> Vec<Vec<String>> {
        citations(text).into_iter().map(|c| c.sections).collect()
    };
    let strings = |v: &[&str]| v.iter().map(ToString::to_string).collect::<Vec<_>>();
    assert_eq!(
        sections(&format!("({DOC} §2–4)")),
        vec![strings(&["2", "3", "4"])]
    );
    assert_eq!(
        sections(&format!("({DOC} §3, §5).")),
        vec![strings(&["3", "5"])]
    );
    assert_eq!(sections(&format!("{DOC} §8. Then")), vec![strings(&["8"])]);
    assert_eq!(
        sections(&format!("{DOC} §5.3; {DOC} §§6")),
        vec![strings(&["5.3"]), strings(&["6"])]
    );
    // "§5, 64 GPa" cites §5 only; a plain mention or a link cites nothing.
    assert_eq!(
        sections(&format!("{DOC} §5, 64 GPa")),
        vec![strings(&["5"])]
    );
    assert!(sections(&format!("[docs/{DOC}](docs/{DOC}) in the repository")).is_empty());
}
