//! Golden outputs: the README's examples and the `reproduce` data files, byte for byte.
//!
//! These are *regression* references, not physics references: they were recorded from the
//! `cableride` binary at commit c81bb26, before the library-first redesign (issue 12), so that
//! the redesign can show every CLI output is unchanged to the printed digit. The physics of each
//! model is checked elsewhere against closed forms and independent derivations.
//!
//! Small outputs (JSON on stdout) are stored whole in `tests/golden/*.json`; large data files
//! (the `reproduce` CSVs, ride time series, sweep tables) are stored as their length and FNV-1a
//! 64-bit hash in `tests/golden/files.txt`. A deliberate output change re-records them with
//! `CABLERIDE_BLESS_GOLDEN=1 cargo test -p cableride-cli --test golden`, and the commit says why.

mod common;
use common::{cableride, stderr};
use std::path::{Path, PathBuf};

/// Examples whose standard output is JSON: name, arguments. The README's examples, each with
/// `--json` where the README prints text, plus the cable commands the redesign moves (every
/// moving-load model, `cable modes`, a reduced `cable study`: the full study takes a minute).
const STDOUT_CASES: &[(&str, &[&str])] = &[
    (
        "catenary-span-sag",
        &["catenary", "--span", "137.1", "--sag", "2.5", "--json"],
    ),
    (
        "catenary-length-sag",
        &["catenary", "--length", "274", "--sag", "9.7", "--json"],
    ),
    (
        "cable-frequency-corrected",
        &["cable", "frequency", "--model", "corrected", "--json"],
    ),
    (
        "cable-compare-table4",
        &[
            "cable",
            "compare",
            "--preset",
            "table4",
            "--speeds",
            "0.3,0.38,0.43",
            "--json",
        ],
    ),
    (
        "cable-static-aster570",
        &[
            "cable",
            "static",
            "--conductor",
            "aster570",
            "--profile",
            "--json",
        ],
    ),
    (
        "cable-response-lumped-200",
        &[
            "cable",
            "response",
            "--model",
            "lumped-mass",
            "--segments",
            "200",
            "--speed",
            "0.43",
            "--json",
        ],
    ),
    (
        "cable-response-two-spring",
        &["cable", "response", "--json"],
    ),
    (
        "cable-response-beam",
        &["cable", "response", "--model", "beam", "--json"],
    ),
    (
        "cable-response-string",
        &["cable", "response", "--model", "string", "--json"],
    ),
    ("cable-modes", &["cable", "modes", "--json"]),
    (
        "cable-study-reduced",
        &[
            "cable",
            "study",
            "--sets",
            "1",
            "--conductors",
            "table1,aster570",
            "--segments",
            "40",
            "--json",
        ],
    ),
    (
        "simulate-zvd",
        &[
            "simulate",
            "--set",
            "command.max_velocity=0.4",
            "--set",
            "shaper.kind=zvd",
            "--json",
        ],
    ),
    (
        "simulate-transition-riding",
        &["simulate", "SCENARIOS/transition-riding.toml", "--json"],
    ),
    (
        "shaper-ei",
        &[
            "shaper",
            "ei",
            "--frequency-hz",
            "0.4747",
            "--vtol",
            "0.05",
            "--json",
        ],
    ),
    (
        "shaper-sensitivity",
        &[
            "shaper",
            "zv",
            "zvd",
            "ei",
            "--frequency-hz",
            "0.4747",
            "--sensitivity",
            "--json",
        ],
    ),
    (
        "shaper-recommend",
        &["shaper", "recommend", "--band-hz", "0.40", "0.55", "--json"],
    ),
    (
        "sweep-fig65",
        &[
            "sweep",
            "--axis",
            "command.distance=2:3.5:0.01",
            "--axis",
            "command.max_velocity=0.3:0.6:0.01",
            "--json",
            "--out",
            "OUT/sweep-fig65",
        ],
    ),
    (
        "sweep-distance-shard",
        &[
            "sweep",
            "SCENARIOS/distance-sweep.toml",
            "--out",
            "OUT/sweep-shard",
            "--shard",
            "1/4",
            "--json",
        ],
    ),
];

/// Commands whose output files are compared by hash: name, arguments, directory written.
const FILE_CASES: &[(&str, &[&str], &str)] = &[
    (
        "simulate-out",
        &[
            "simulate",
            "--set",
            "command.max_velocity=0.4",
            "--set",
            "shaper.kind=zvd",
            "--out",
            "OUT/ride",
        ],
        "ride",
    ),
    (
        "reproduce",
        // The coupled shaper figure takes minutes in a debug build; its numbers are checked
        // against `simulate` by tests/reproduce_cli.rs instead.
        &[
            "reproduce",
            "--skip",
            "coupled-shaper-residuals",
            "--out",
            "OUT/reproduction",
        ],
        "reproduction",
    ),
];

/// FNV-1a, 64 bit (Fowler–Noll–Vo): enough to detect any change to a file.
fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

fn blessing() -> bool {
    std::env::var_os("CABLERIDE_BLESS_GOLDEN").is_some()
}

fn substitute(args: &[&str], out: &Path) -> Vec<String> {
    let scenarios = scenarios_dir();
    args.iter()
        .map(|a| {
            a.replace("SCENARIOS", scenarios.to_str().unwrap())
                .replace("OUT", out.to_str().unwrap())
        })
        .collect()
}

fn run(args: &[String]) -> std::process::Output {
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = cableride(&refs);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

#[test]
fn json_outputs_match_the_recorded_ones() {
    let out = tempfile::tempdir().unwrap();
    let mut mismatches = Vec::new();
    for (name, args) in STDOUT_CASES {
        let o = run(&substitute(args, out.path()));
        // Output paths printed in a summary are the only run-dependent text.
        let text = String::from_utf8(o.stdout)
            .unwrap()
            .replace(out.path().to_str().unwrap(), "OUT");
        let path = golden_dir().join(format!("{name}.json"));
        if blessing() {
            std::fs::write(&path, &text).unwrap();
            continue;
        }
        let expected =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        if text != expected {
            mismatches.push(format!(
                "{name}: {args:?}\n--- got\n{text}\n--- recorded\n{expected}"
            ));
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n\n"));
}

/// The data files (CSV and JSON) under `dir`, relative to it, sorted.
fn data_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("csv" | "json")))
        .map(|p| p.strip_prefix(dir).unwrap().to_path_buf())
        .collect();
    files.sort();
    files
}

#[test]
fn data_files_match_the_recorded_hashes() {
    let out = tempfile::tempdir().unwrap();
    let mut lines = Vec::new();
    for (name, args, dir) in FILE_CASES {
        run(&substitute(args, out.path()));
        let dir = out.path().join(dir);
        for file in data_files(&dir) {
            let bytes = std::fs::read(dir.join(&file)).unwrap();
            lines.push(format!(
                "{name}/{} {} {:016x}",
                file.display(),
                bytes.len(),
                fnv1a64(&bytes)
            ));
        }
    }
    let manifest = golden_dir().join("files.txt");
    if blessing() {
        std::fs::write(&manifest, lines.join("\n") + "\n").unwrap();
        return;
    }
    let recorded = std::fs::read_to_string(&manifest).unwrap();
    let recorded: Vec<&str> = recorded.lines().collect();
    let got: Vec<&str> = lines.iter().map(String::as_str).collect();
    let missing: Vec<_> = recorded.iter().filter(|l| !got.contains(l)).collect();
    let extra: Vec<_> = got.iter().filter(|l| !recorded.contains(l)).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "recorded but not produced: {missing:#?}\nproduced but not recorded: {extra:#?}"
    );
}

#[test]
fn fnv1a64_matches_its_published_test_vectors() {
    // Test vectors from the FNV reference page (Noll, "FNV hash", test suite fnv-1a 64).
    assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
    assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
}

/// The decimal literals `from, from + step, …` of an axis, written out as text: the
/// reference for the axis columns (issue 14, item 6). `cents` are the values × 100.
fn decimal_literals(cents: std::ops::RangeInclusive<i32>) -> Vec<String> {
    cents
        .map(|c| {
            let sign = if c < 0 { "-" } else { "" };
            let (whole, frac) = (c.abs() / 100, c.abs() % 100);
            let text = format!("{sign}{whole}.{frac:02}");
            // As Rust's shortest form writes the same number: 0.30 → 0.3, 2.00 → 2.0.
            let trimmed = text.trim_end_matches('0');
            if trimmed.ends_with('.') {
                format!("{trimmed}0")
            } else {
                trimmed.to_string()
            }
        })
        .collect()
}

/// The distinct values of column `name` of a CSV text, in order of first appearance.
fn column_values(csv: &str, name: &str) -> Vec<String> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let j = header.iter().position(|h| *h == name).unwrap();
    let mut seen = Vec::new();
    for line in lines {
        let cell = line.split(',').nth(j).unwrap().to_string();
        if !seen.contains(&cell) {
            seen.push(cell);
        }
    }
    seen
}

#[test]
fn sweep_and_reproduction_axis_values_are_the_decimals_of_their_definitions() {
    // Reference: the decimal literals themselves (0.33, not 0.32999999999999996), so that
    // `df[df["command.max_velocity"] == 0.33]` finds its rows. Each literal is also checked to
    // name the same double as Rust's parse of it, i.e. the CSV text is the exact decimal.
    let out = tempfile::tempdir().unwrap();
    let table = out.path().join("decimals");
    run(&substitute(
        &[
            "sweep",
            "--set",
            "solver.method=linear",
            "--axis",
            "command.max_velocity=0.3:0.6:0.01",
            "--axis",
            "command.distance=2:2.1:0.05",
            "--out",
            table.to_str().unwrap(),
        ],
        out.path(),
    ));
    let csv = std::fs::read_to_string(table.join("sweep.csv")).unwrap();
    let v = column_values(&csv, "command.max_velocity");
    assert_eq!(v, decimal_literals(30..=60));
    assert!(v.contains(&"0.33".to_string()));
    assert_eq!(
        column_values(&csv, "command.distance"),
        ["2.0", "2.05", "2.1"]
    );
    for text in &v {
        assert_eq!(format!("{:?}", text.parse::<f64>().unwrap()), *text);
    }
    // The reproduction's axis columns: Fig. 65's grid (distance 2–3.5 m by 0.01, speed
    // 0.3–0.6 m/s by 0.01), the cable frequency grid x/L = 0.2–0.8 by 0.01 (Fig. 22) and the
    // frequency-error grid −0.2–0.2 by 0.01.
    let dir = out.path().join("reproduction");
    run(&substitute(
        &[
            "reproduce",
            "--only",
            "fig65",
            "--out",
            dir.to_str().unwrap(),
        ],
        out.path(),
    ));
    let fig65 = std::fs::read_to_string(dir.join("fig65.csv")).unwrap();
    assert_eq!(
        column_values(&fig65, "distance_m"),
        decimal_literals(200..=350)
    );
    assert_eq!(
        column_values(&fig65, "max_velocity_m_per_s"),
        decimal_literals(30..=60)
    );
    run(&substitute(
        &[
            "reproduce",
            "--only",
            "fig22",
            "--out",
            dir.to_str().unwrap(),
        ],
        out.path(),
    ));
    let fig22 = std::fs::read_to_string(dir.join("fig22.csv")).unwrap();
    assert_eq!(
        column_values(&fig22, "x_over_span"),
        decimal_literals(20..=80)
    );
    run(&substitute(
        &[
            "reproduce",
            "--only",
            "frequency-error",
            "--out",
            dir.to_str().unwrap(),
        ],
        out.path(),
    ));
    let errors = std::fs::read_to_string(dir.join("frequency-error.csv")).unwrap();
    assert_eq!(
        column_values(&errors, "frequency_error"),
        decimal_literals(-20..=20)
    );
}
