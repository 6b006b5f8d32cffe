//! The bad-input catalogue (issue 13): every case of `tests/bad_inputs/*.txt` must exit 2 with
//! a first stderr line that names the flag or key and its value, and write no file.
//!
//! The cases are data, one per line (the file headers give the format), so anyone can append
//! one; this file only runs them. Each case runs the built binary in its own empty directory
//! under a time limit; all failures are collected and reported together.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest a bad input may take to be refused (refusals are checks, not runs; debug build).
const CASE_TIME_LIMIT: Duration = Duration::from_secs(60);
/// The issue asks for at least this many cases.
const MIN_CASES: usize = 300;

/// One catalogue line.
#[derive(Debug, Clone)]
struct Case {
    /// `file:line` of the case, for the report.
    origin: String,
    /// Text the first line of stderr must contain.
    needle: String,
    /// The command's arguments.
    args: Vec<String>,
    /// Bytes of the `{file}` scenario, if any.
    file: Option<Vec<u8>>,
}

fn catalogue_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs")
}

/// Decodes `\n`, `\\` and `\xNN` in a scenario text field.
fn unescape(text: &str) -> Vec<u8> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'\\' && i + 1 < bytes.len() {
            match bytes[i + 1] {
                b'n' => {
                    out.push(b'\n');
                    i += 2;
                    continue;
                }
                b'\\' => {
                    out.push(b'\\');
                    i += 2;
                    continue;
                }
                b'x' if i + 3 < bytes.len() => {
                    let hex = std::str::from_utf8(&bytes[i + 2..i + 4]).unwrap();
                    out.push(u8::from_str_radix(hex, 16).expect("\\xNN escape"));
                    i += 4;
                    continue;
                }
                _ => {}
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    out
}

fn parse_line(origin: String, line: &str) -> Case {
    let mut parts = line.splitn(3, " :: ");
    let needle = parts.next().unwrap().trim().to_string();
    let args = parts
        .next()
        .unwrap_or_else(|| panic!("{origin}: expected `NEEDLE :: ARGUMENTS`"))
        .split_whitespace()
        .map(str::to_string)
        .collect();
    let file = parts.next().map(unescape);
    assert!(!needle.is_empty(), "{origin}: empty needle");
    Case {
        origin,
        needle,
        args,
        file,
    }
}

/// Every case of every catalogue file, in file order.
fn read_catalogue() -> Vec<Case> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(catalogue_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    files.sort();
    let mut cases = Vec::new();
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        for (n, line) in std::fs::read_to_string(&path).unwrap().lines().enumerate() {
            let trimmed = line.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            cases.push(parse_line(format!("{name}:{}", n + 1), trimmed));
        }
    }
    cases
}

/// Files under `dir` (relative paths), recursively.
fn files_under(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let rel = path
            .strip_prefix(dir)
            .unwrap()
            .to_string_lossy()
            .into_owned();
        out.push(rel);
    }
    out.sort();
    out
}

/// Runs one case; `Err` says what went wrong.
fn run_case(case: &Case) -> Result<(), String> {
    let dir = tempfile::tempdir().unwrap();
    let mut args = case.args.clone();
    let mut expected_files = Vec::new();
    if let Some(text) = &case.file {
        std::fs::write(dir.path().join("case.toml"), text).unwrap();
        expected_files.push("case.toml".to_string());
        for a in &mut args {
            *a = a.replace("{file}", "case.toml");
        }
    }
    let mut child = Command::new(env!("CARGO_BIN_EXE_cableride"))
        .args(&args)
        .current_dir(dir.path())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > CASE_TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {CASE_TIME_LIMIT:?} (a hang)"));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    let first = stderr.lines().next().unwrap_or("");
    if status.code() != Some(2) {
        return Err(format!(
            "exit {:?} (expected 2); stderr: {first}",
            status.code()
        ));
    }
    if !first.contains(&case.needle) {
        return Err(format!(
            "first stderr line does not name {:?}: {first}",
            case.needle
        ));
    }
    if !first.starts_with("error: ") {
        return Err(format!("first stderr line is not an error line: {first}"));
    }
    if stderr.contains("panicked") {
        return Err(format!("panicked: {stderr}"));
    }
    let files = files_under(dir.path());
    if files != expected_files {
        return Err(format!("files written: {files:?}"));
    }
    Ok(())
}

#[test]
fn every_catalogued_bad_input_is_refused_by_name_without_writing() {
    let cases = read_catalogue();
    assert!(
        cases.len() >= MIN_CASES,
        "the catalogue has {} cases, fewer than {MIN_CASES}",
        cases.len()
    );
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    let chunks: Vec<Vec<Case>> = (0..threads)
        .map(|t| cases.iter().skip(t).step_by(threads).cloned().collect())
        .collect();
    let failures: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| {
                s.spawn(move || {
                    chunk
                        .iter()
                        .filter_map(|c| {
                            run_case(c)
                                .err()
                                .map(|e| format!("{}: `{}`: {e}", c.origin, c.args.join(" ")))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {} catalogue cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// The harness itself: a valid input is not refused, so a catalogue of valid lines would fail.
#[test]
fn the_harness_fails_a_valid_input() {
    let valid = parse_line(
        "self-test".into(),
        "--span = 137 :: catenary --span 137 --sag 2",
    );
    assert!(run_case(&valid).is_err());
    let wrong_needle = parse_line(
        "self-test".into(),
        "--sag = -1 :: catenary --span -1 --sag 2",
    );
    assert!(run_case(&wrong_needle).is_err());
    let right = parse_line(
        "self-test".into(),
        "--span = -1 :: catenary --span -1 --sag 2",
    );
    assert_eq!(run_case(&right), Ok(()));
    assert_eq!(unescape(r"a\nb\\c\xff"), b"a\nb\\c\xff".to_vec());
}
