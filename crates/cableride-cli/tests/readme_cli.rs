//! The README's promises about installing and running (issue 14, item 8).

use std::path::Path;

fn repo_file(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(name),
    )
    .unwrap()
}

/// The output paths of one example command line: the values of the flags that write files.
fn written_paths(line: &str) -> Vec<String> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let mut paths = Vec::new();
    for (i, w) in words.iter().enumerate() {
        match *w {
            "--out" | "--plot" | "--record" | "--write-scenario" | "--animate" | ">" => {
                if let Some(p) = words.get(i + 1) {
                    paths.push((*p).to_string());
                }
            }
            "--export" => {
                if let Some(p) = words.get(i + 2) {
                    paths.push((*p).to_string());
                }
            }
            _ => {}
        }
    }
    paths
}

#[test]
fn readme_examples_write_into_ignored_folders_only() {
    // A clone stays clean: every file an example writes is under `out/` (or `reproduce`'s
    // default `reproduction/`), and .gitignore ignores both.
    let readme = repo_file("README.md");
    let gitignore = repo_file(".gitignore");
    assert!(
        gitignore.lines().any(|l| l.trim() == "/out/"),
        "{gitignore}"
    );
    assert!(
        gitignore.lines().any(|l| l.trim() == "/reproduction/"),
        "{gitignore}"
    );
    let mut checked = 0;
    for line in readme
        .lines()
        .filter(|l| l.contains("-- ") || l.starts_with("cableride "))
    {
        let command = line.split('#').next().unwrap();
        for path in written_paths(command) {
            checked += 1;
            assert!(
                path.starts_with("out/") || path == "/dev/null",
                "README example writes outside out/: {path} in `{line}`"
            );
        }
        // `sweep` without --out writes its default sweep-out/; `reproduce` without --out its
        // reproduction/ (ignored).
        assert!(
            !(command.contains(" sweep ")
                && !command.contains("--out")
                && !command.contains("merge")),
            "README sweep example without --out writes sweep-out/: `{line}`"
        );
    }
    assert!(
        checked >= 5,
        "only {checked} output paths found: the parser missed the examples"
    );
}

#[test]
fn readme_states_the_minimum_rust_version_and_the_install_command() {
    let readme = repo_file("README.md");
    let manifest = repo_file("Cargo.toml");
    let declared = manifest
        .lines()
        .find_map(|l| l.strip_prefix("rust-version = "))
        .unwrap()
        .trim_matches('"');
    assert!(
        readme.contains(&format!("Rust {declared} or newer")),
        "{declared}"
    );
    assert!(readme.contains("cargo install --path crates/cableride-cli"));
}

/// Runs `cableride ARGS`, which must succeed.
fn run_ok(args: &[&str]) -> std::process::Output {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_cableride"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// The `wrote PATH` lines of stderr, as paths.
fn wrote(o: &std::process::Output) -> Vec<std::path::PathBuf> {
    let mut paths: Vec<std::path::PathBuf> = String::from_utf8_lossy(&o.stderr)
        .lines()
        .filter_map(|l| l.strip_prefix("wrote "))
        .map(std::path::PathBuf::from)
        .collect();
    paths.sort();
    paths
}

/// Every regular file under `dir`, sorted.
fn files_under(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

#[test]
fn every_command_prints_the_files_it_wrote_one_line_each_on_stderr() {
    // Issue 14, item 5: the printed list is exactly the files on disk (stdout stays the
    // result: here JSON that must still parse).
    let dir = tempfile::tempdir().unwrap();
    let ride = dir.path().join("ride");
    let o = run_ok(&[
        "simulate",
        "--set",
        "solver.method=dp54",
        "--out",
        ride.to_str().unwrap(),
        "--json",
    ]);
    serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap();
    assert_eq!(wrote(&o), files_under(&ride));
    assert!(wrote(&o).len() >= 4, "{:?}", wrote(&o));
    let csv = dir.path().join("zv.csv");
    let o = run_ok(&[
        "shaper",
        "zv",
        "--frequency-hz",
        "0.5",
        "--export",
        "csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(wrote(&o), [csv]);
}

#[test]
fn cable_study_takes_out_like_every_multi_file_command_and_keeps_out_dir_as_an_alias() {
    let dir = tempfile::tempdir().unwrap();
    for flag in ["--out", "--out-dir"] {
        let out = dir.path().join(flag.trim_start_matches('-'));
        let o = run_ok(&[
            "cable",
            "study",
            "--sets",
            "1",
            "--conductors",
            "table1",
            "--segments",
            "20",
            flag,
            out.to_str().unwrap(),
            "--json",
        ]);
        assert!(out.join("study_summary.csv").is_file(), "{flag}");
        assert_eq!(wrote(&o), files_under(&out), "{flag}");
    }
}
