//! A small mutation fuzzer for the data fuzz targets (`fuzz_journal.rs`, `fuzz_merge.rs`).
//!
//! Convention: each target replays its whole seed corpus (`fuzz/corpus/<target>/`), then
//! mutates corpus entries for `CABLERIDE_FUZZ_SECONDS` seconds (default 2) from the seed
//! `CABLERIDE_FUZZ_SEED` (default fixed). An input whose check fails, panics or runs longer
//! than [`HANG`] is printed (as an escaped byte string, and written to
//! `target/fuzz-failures/`) so that it can be added to the corpus, and the test fails.
// Each test file is its own crate and uses only some of these.
#![allow(dead_code)]

use cableride::Error;
use cableride::sweep::{Cell, SweepModel};
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// A run longer than this counts as a hang.
pub const HANG: Duration = Duration::from_secs(20);

/// xorshift64* (Vigna 2016).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed | 1)
    }

    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in `0..n` (`n` ≥ 1).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// A scratch directory for one input: in memory (`/dev/shm`) where there is one, since the
/// code under test syncs what it writes and a disk sync costs milliseconds.
pub fn scratch_dir() -> tempfile::TempDir {
    let shm = Path::new("/dev/shm");
    if shm.is_dir()
        && let Ok(dir) = tempfile::tempdir_in(shm)
    {
        return dir;
    }
    tempfile::tempdir().unwrap()
}

/// The corpus directory of `target`.
pub fn corpus_dir(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/corpus")
        .join(target)
}

/// The corpus of `target`: (file name, bytes), sorted by name.
pub fn corpus(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = corpus_dir(target);
    let mut entries: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap())
        .filter(|e| e.path().is_file())
        .map(|e| {
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    entries.sort();
    assert!(!entries.is_empty(), "empty corpus {}", dir.display());
    entries
}

/// Tokens a mutation may insert: the syntax of journals, CSV and JSON, and extreme numbers.
const TOKENS: &[&str] = &[
    "\n",
    "\t",
    "\"",
    ",",
    "{",
    "}",
    "[",
    "]",
    "[]",
    ":",
    "\\",
    "0",
    "1",
    "-1",
    "9",
    "00000000\t",
    "1e308",
    "-0",
    "NaN",
    "inf",
    "null",
    "\"point\":",
    "\"rows\":[]",
    "\"sweep\":\"\"",
    "ok",
    "error",
    "\u{0}",
    "\u{ff}",
    "18446744073709551615",
    "4294967295",
    "\r\n",
];

/// One to four random edits of `input`, some splicing in pieces of `others`.
pub fn mutate(rng: &mut Rng, input: &[u8], others: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut data = input.to_vec();
    for _ in 0..=rng.below(4) {
        let len = data.len();
        let at = rng.below(len + 1);
        match rng.below(11) {
            0 if len > 0 => data[at.min(len - 1)] ^= 1 << rng.below(8),
            1 if len > 0 => data[at.min(len - 1)] = rng.next() as u8,
            2 => {
                let token = TOKENS[rng.below(TOKENS.len())].as_bytes();
                data.splice(at..at, token.iter().copied());
            }
            3 if len > 0 => {
                let end = (at + 1 + rng.below(64)).min(len);
                data.drain(at.min(len - 1)..end);
            }
            4 if len > 0 => {
                // Duplicate a range (a repeated line, say).
                let start = at.min(len - 1);
                let end = (start + 1 + rng.below(256)).min(len);
                let piece = data[start..end].to_vec();
                let to = rng.below(data.len() + 1);
                data.splice(to..to, piece);
            }
            5 => data.truncate(at),
            6 if len > 0 => {
                // A digit changed into another.
                let digits: Vec<usize> = (0..len).filter(|&i| data[i].is_ascii_digit()).collect();
                if !digits.is_empty() {
                    let i = digits[rng.below(digits.len())];
                    data[i] = b'0' + rng.below(10) as u8;
                }
            }
            7 => {
                // A line of another corpus entry spliced in.
                let (_, other) = &others[rng.below(others.len())];
                let lines: Vec<&[u8]> = other.split_inclusive(|&b| b == b'\n').collect();
                if !lines.is_empty() {
                    let line = lines[rng.below(lines.len())].to_vec();
                    let to = line_start(&data, at);
                    data.splice(to..to, line);
                }
            }
            8 => {
                // Two lines swapped.
                let mut lines: Vec<Vec<u8>> = data
                    .split_inclusive(|&b| b == b'\n')
                    .map(<[u8]>::to_vec)
                    .collect();
                if lines.len() >= 2 {
                    let (i, j) = (rng.below(lines.len()), rng.below(lines.len()));
                    lines.swap(i, j);
                    data = lines.concat();
                }
            }
            9 if len > 0 => {
                // A line removed.
                let start = line_start(&data, at.min(len - 1));
                let end = data[start..]
                    .iter()
                    .position(|&b| b == b'\n')
                    .map_or(len, |p| start + p + 1);
                data.drain(start..end);
            }
            _ => {
                let token = TOKENS[rng.below(TOKENS.len())].as_bytes();
                data.extend_from_slice(token);
            }
        }
    }
    data
}

fn line_start(data: &[u8], at: usize) -> usize {
    data[..at.min(data.len())]
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1)
}

/// An input as an escaped byte string, printable and pasteable.
pub fn escaped(input: &[u8]) -> String {
    input.escape_ascii().to_string()
}

/// Runs `check` on one input in a worker thread: a panic, an `Err` or a hang fails.
fn run_one<C>(check: &C, input: &[u8]) -> Result<(), String>
where
    C: Fn(&[u8]) -> Result<(), String> + Clone + Send + 'static,
{
    let (tx, rx) = mpsc::channel();
    let (check, owned) = (check.clone(), input.to_vec());
    std::thread::spawn(move || {
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(&owned)));
        let _ = tx.send(match outcome {
            Ok(result) => result,
            Err(panic) => Err(format!(
                "panicked: {}",
                panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                    .unwrap_or_default()
            )),
        });
    });
    rx.recv_timeout(HANG)
        .unwrap_or_else(|_| Err(format!("hung for more than {HANG:?}")))
}

fn fail(target: &str, input: &[u8], why: &str) -> ! {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fuzz-failures");
    let _ = std::fs::create_dir_all(&dir);
    let name = format!("{target}-{:08x}", crc32fast::hash(input));
    let _ = std::fs::write(dir.join(&name), input);
    panic!(
        "fuzz target {target}: {why}\ninput ({} bytes, saved as target/fuzz-failures/{name}; \
         add it to fuzz/corpus/{target}/):\nb\"{}\"",
        input.len(),
        escaped(input)
    );
}

/// Replays the corpus of `target` through `check`, then fuzzes it for the configured time.
/// Prints how many inputs ran.
pub fn fuzz<C>(target: &str, check: C)
where
    C: Fn(&[u8]) -> Result<(), String> + Clone + Send + 'static,
{
    let corpus = corpus(target);
    for (name, input) in &corpus {
        if let Err(why) = run_one(&check, input) {
            fail(target, input, &format!("corpus entry {name}: {why}"));
        }
    }
    let seconds: f64 = env_or("CABLERIDE_FUZZ_SECONDS", 2.0);
    let seed: u64 = env_or("CABLERIDE_FUZZ_SEED", 0xf022_cab1_e000_0001);
    let mut rng = Rng::new(seed ^ u64::from(crc32fast::hash(target.as_bytes())));
    let start = Instant::now();
    let mut runs = 0u64;
    while start.elapsed().as_secs_f64() < seconds {
        let (_, base) = &corpus[rng.below(corpus.len())];
        let input = mutate(&mut rng, base, &corpus);
        if let Err(why) = run_one(&check, &input) {
            fail(target, &input, &format!("{why} (seed {seed}, run {runs})"));
        }
        runs += 1;
    }
    println!(
        "fuzz {target}: {} corpus entries replayed, {runs} mutated inputs in {:.1} s (seed {seed})",
        corpus.len(),
        start.elapsed().as_secs_f64()
    );
}

/// The toy sweep both data targets run: y = a·x², fails for x < 0; two rows per point (like
/// unshaped + shaped), so a point computes in microseconds and the journal and merge code are
/// what the fuzzer exercises.
pub struct Toy;

impl SweepModel for Toy {
    type Scenario = (f64, f64);
    type Record = Vec<Cell>;
    fn set(&self, s: &mut (f64, f64), key: &str, value: &str) -> Result<(), Error> {
        let v: f64 = value.parse().map_err(|_| Error::InvalidValue {
            key: key.into(),
            value: value.into(),
            reason: "not a number".into(),
        })?;
        match key {
            "x" => s.0 = v,
            _ => s.1 = v,
        }
        Ok(())
    }
    fn columns(&self) -> Vec<(String, String)> {
        vec![("run".into(), String::new()), ("y_m".into(), "m".into())]
    }
    fn run(&self, s: &(f64, f64)) -> Result<Vec<Vec<Cell>>, Error> {
        cableride::error::require_non_negative("x", s.0, "")?;
        Ok(vec![
            vec![Cell::Text("plain".into()), Cell::Number(s.1 * s.0 * s.0)],
            vec![
                Cell::Text("third".into()),
                Cell::Number(s.1 * s.0 * s.0 / 3.0),
            ],
        ])
    }
    fn cells(&self, record: &Vec<Cell>) -> Vec<Cell> {
        record.clone()
    }
    fn expected_records(&self, _: &(f64, f64)) -> Option<usize> {
        Some(2)
    }
}
