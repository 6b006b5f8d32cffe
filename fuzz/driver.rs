//! A small, dependency-free fuzz driver shared by the `fuzz_*` integration tests (included with
//! `#[path = "../../../fuzz/driver.rs"] mod driver;`). See fuzz/README.md.
//!
//! A target is a name (its corpus is `fuzz/corpus/<name>/`, one input per file), a mutator
//! and a check. [`run`] first replays the whole corpus, then mutates corpus entries for
//! `CABLERIDE_FUZZ_SECONDS` seconds (default 2) with a seed from `CABLERIDE_FUZZ_SEED`
//! (default fixed, so a plain `cargo test` is reproducible). Each case runs on its own thread
//! under a time limit: a panic, a hang (over the limit) or a check that fails stops the test and
//! prints the input, escaped, so it can be added to the corpus.

#![allow(dead_code)]

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Fixed default seed: a plain test run fuzzes the same inputs every time.
pub const DEFAULT_SEED: u64 = 0x0c0f_fee5_eed5_2026;
/// Default fuzzing time after the corpus replay, s.
pub const DEFAULT_SECONDS: f64 = 2.0;

/// The repository's `fuzz/corpus/<name>` directory.
pub fn corpus_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/corpus")
        .join(name)
}

/// The corpus of `name`: every file of its directory except `README.md`, sorted by name.
pub fn corpus(name: &str) -> Vec<(String, Vec<u8>)> {
    let dir = corpus_dir(name);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("corpus {}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.file_name().is_some_and(|n| n != "README.md"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

/// xorshift64*: small, fast, reproducible.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed` (0 is replaced by a fixed non-zero state).
    pub fn new(seed: u64) -> Self {
        Self(if seed == 0 { DEFAULT_SEED } else { seed })
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// A uniform index below `n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    /// One element of `items`.
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Numbers that broke models before (issue 13) and the edges of the stated ranges.
pub const INTERESTING_NUMBERS: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1",
    "2",
    "0.5",
    "3.0",
    "1e-300",
    "-1e-300",
    "1e308",
    "-1e308",
    "1e-12",
    "1e12",
    "1e16",
    "1e-160",
    "1e100",
    "nan",
    "inf",
    "-inf",
    "1e-6",
    "1e6",
    "1e9",
    "0.999999",
    "1e-320",
    "1000",
    "100000",
    "4294967296",
    "18446744073709551616",
    "\"3.0\"",
    "true",
    "[]",
];

/// A text mutation of `input` (structure-aware for `key = value` lines and flags): replace a
/// number by an interesting one, replace, insert, delete or duplicate a token or a line
/// (tokens from `dictionary`), flip a byte, or truncate.
pub fn mutate_text(input: &[u8], dictionary: &[&str], rng: &mut Rng) -> Vec<u8> {
    let text = String::from_utf8_lossy(input).into_owned();
    let mut out = match rng.below(10) {
        0..=3 => replace_number(&text, rng),
        4 => {
            let mut lines: Vec<&str> = text.lines().collect();
            let word = rng.pick(dictionary);
            let line = format!("{word} = {}", rng.pick(INTERESTING_NUMBERS));
            let at = rng.below(lines.len() + 1);
            lines.insert(at, &line);
            lines.join("\n").into_bytes()
        }
        5 => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let i = rng.below(lines.len());
                if rng.below(2) == 0 {
                    lines.remove(i);
                } else {
                    lines.insert(i, lines[i]);
                }
            }
            lines.join("\n").into_bytes()
        }
        6 => {
            let mut words: Vec<String> = text.split(' ').map(str::to_string).collect();
            let i = rng.below(words.len());
            words[i] = (*rng.pick(dictionary)).to_string();
            words.join(" ").into_bytes()
        }
        7 => {
            let mut bytes = input.to_vec();
            if !bytes.is_empty() {
                let i = rng.below(bytes.len());
                bytes[i] ^= 1 << rng.below(8);
            }
            bytes
        }
        8 => {
            let mut bytes = input.to_vec();
            bytes.truncate(rng.below(bytes.len() + 1));
            bytes
        }
        _ => {
            let mut words: Vec<String> = text.split(' ').map(str::to_string).collect();
            let at = rng.below(words.len() + 1);
            words.insert(at, (*rng.pick(dictionary)).to_string());
            words.join(" ").into_bytes()
        }
    };
    if out.len() > 1 << 16 {
        out.truncate(1 << 16);
    }
    out
}

/// `text` with one numeric literal (or `nan`/`inf`) replaced by an interesting number.
fn replace_number(text: &str, rng: &mut Rng) -> Vec<u8> {
    let bytes = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            || (matches!(bytes[i], b'-' | b'.')
                && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        let boundary = i == 0 || !bytes[i - 1].is_ascii_alphanumeric() && bytes[i - 1] != b'_';
        if starts && boundary {
            let start = i;
            i += 1;
            while i < bytes.len()
                && (bytes[i].is_ascii_digit()
                    || matches!(bytes[i], b'.' | b'e' | b'E' | b'-' | b'+'))
            {
                i += 1;
            }
            spans.push((start, i));
        } else {
            i += 1;
        }
    }
    if spans.is_empty() {
        return text.as_bytes().to_vec();
    }
    let (a, b) = *rng.pick(&spans);
    let mut out = String::with_capacity(text.len() + 8);
    out.push_str(&text[..a]);
    out.push_str(rng.pick::<&str>(INTERESTING_NUMBERS));
    out.push_str(&text[b..]);
    out.into_bytes()
}

/// `input` as printable text (escapes for control and non-UTF-8 bytes), for reports.
pub fn escaped(input: &[u8]) -> String {
    String::from_utf8_lossy(input).escape_debug().to_string()
}

/// What a fuzz run did (printed at its end; docs/reliability.md quotes these numbers).
#[derive(Debug, Clone, Copy, Default)]
pub struct Stats {
    /// Corpus entries replayed.
    pub corpus: usize,
    /// Mutated inputs run.
    pub mutated: usize,
    /// Wall time of the fuzzing phase, s.
    pub seconds: f64,
}

/// Runs `check` on `input` on its own thread, under `limit`. `Err` says what went wrong.
fn run_one<F>(check: &F, input: &[u8], limit: Duration) -> Result<(), String>
where
    F: Fn(&[u8]) -> Result<(), String> + Clone + Send + 'static,
{
    let (tx, rx) = mpsc::channel();
    let owned = input.to_vec();
    let check = check.clone();
    std::thread::spawn(move || {
        let outcome = catch_unwind(AssertUnwindSafe(|| check(&owned)));
        let _ = tx.send(outcome);
    });
    match rx.recv_timeout(limit) {
        Ok(Ok(result)) => result,
        Ok(Err(panic)) => Err(format!(
            "panicked: {}",
            panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_string()))
                .unwrap_or_default()
        )),
        Err(_) => Err(format!("still running after {limit:?} (a hang)")),
    }
}

/// Replays the corpus of `name`, then fuzzes (module docs). Panics with the failing input.
pub fn run<F, M>(name: &str, limit: Duration, mutate: M, check: F) -> Stats
where
    F: Fn(&[u8]) -> Result<(), String> + Clone + Send + 'static,
    M: Fn(&[u8], &mut Rng) -> Vec<u8>,
{
    let seconds = std::env::var("CABLERIDE_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(DEFAULT_SECONDS);
    let seed = std::env::var("CABLERIDE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
        .unwrap_or(DEFAULT_SEED);
    let corpus = corpus(name);
    assert!(!corpus.is_empty(), "fuzz target {name}: empty corpus");
    for (file, input) in &corpus {
        if let Err(e) = run_one(&check, input, limit) {
            panic!(
                "fuzz target {name}: corpus file {file} fails: {e}\n  input: \"{}\"",
                escaped(input)
            );
        }
    }
    let mut rng = Rng::new(seed);
    let start = Instant::now();
    let mut mutated = 0;
    while start.elapsed().as_secs_f64() < seconds {
        let (_, base) = rng.pick(&corpus).clone();
        // Stack 1–3 mutations.
        let mut input = base;
        for _ in 0..=rng.below(3) {
            input = mutate(&input, &mut rng);
        }
        if let Err(e) = run_one(&check, &input, limit) {
            panic!(
                "fuzz target {name} (seed {seed}, case {mutated}): {e}\n  input (add it to \
                 fuzz/corpus/{name}/): \"{}\"",
                escaped(&input)
            );
        }
        mutated += 1;
    }
    let stats = Stats {
        corpus: corpus.len(),
        mutated,
        seconds: start.elapsed().as_secs_f64(),
    };
    eprintln!(
        "fuzz target {name}: {} corpus inputs replayed, {} mutated inputs in {:.1} s ({:.0}/s), seed {seed}",
        stats.corpus,
        stats.mutated,
        stats.seconds,
        stats.mutated as f64 / stats.seconds.max(1e-9)
    );
    stats
}
