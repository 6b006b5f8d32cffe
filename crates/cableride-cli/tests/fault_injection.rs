//! Fault injection (hardening issue, items 1, 2, 10 and 11): interrupts at seeded random
//! moments of a sweep and of a big table write, every class of journal corruption, and full
//! disks. The promise checked each time: the final table is byte-identical to an
//! uninterrupted run's, or the run fails (exit 2) saying why; never a wrong table with exit 0,
//! never a partial file or a leftover temporary.
//!
//! Interrupts per signal: 4 in the normal test run, 20 in the `#[ignore]`d `*_in_full` tests
//! (about two minutes in a debug build: `cargo test -p cableride-cli --test fault_injection
//! -- --ignored`, which `.ci/run` runs); `CABLERIDE_FAULT_INTERRUPTS` overrides both, and
//! `CABLERIDE_FAULT_SEED` (default fixed) seeds the moments. Each test prints what it saw (how
//! many interrupts landed mid-run, which corruption gave which outcome) for
//! docs/reliability.md.

use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cableride"))
}

fn run(args: &[String]) -> Output {
    bin().args(args).output().expect("run cableride")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Interrupts per signal: `CABLERIDE_FAULT_INTERRUPTS`, else `default`.
fn interrupts_per_signal(default: usize) -> usize {
    std::env::var("CABLERIDE_FAULT_INTERRUPTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Interrupts per signal in the normal run and in the full (ignored) tests.
const QUICK: usize = 4;
const FULL: usize = 20;

/// xorshift64* (Vigna 2016): a small seeded generator, so a failing schedule can be replayed.
struct Rng(u64);

impl Rng {
    fn seeded(salt: u64) -> Self {
        let seed = std::env::var("CABLERIDE_FAULT_SEED")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(0x5eed_cab1_e71d_e000_u64);
        println!("seed {seed} (CABLERIDE_FAULT_SEED)");
        Self((seed ^ salt.wrapping_mul(0x9e37_79b9_7f4a_7c15)) | 1)
    }

    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in `lo..hi` (milliseconds, say).
    fn between(&mut self, lo: u64, hi: u64) -> u64 {
        lo + self.next() % (hi - lo)
    }
}

/// The three signals of the tests: name, number (Linux).
const SIGNALS: [(&str, i32); 3] = [("INT", 2), ("TERM", 15), ("KILL", 9)];

fn send(signal: &str, child: &Child) {
    // The process may have finished just before the signal: not a failure.
    let _ = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(child.id().to_string())
        .status();
}

/// Names in `dir` that a finished or cleanly interrupted run must not leave.
fn leftovers(dir: &Path, lock_too: bool) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    entries
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            n.contains(".tmp-")
                || (lock_too && Path::new(n).extension().is_some_and(|e| e == "lock"))
        })
        .collect()
}

fn args(list: &[&str], out: &Path) -> Vec<String> {
    let mut v: Vec<String> = list.iter().map(|s| (*s).to_owned()).collect();
    v.push("--out".into());
    v.push(out.to_str().unwrap().to_owned());
    v
}

fn reference_table(sweep: &[&str], dir: &Path) -> Vec<u8> {
    let o = run(&args(sweep, dir));
    assert!(o.status.success(), "{}", text(&o.stderr));
    std::fs::read(dir.join("sweep.csv")).unwrap()
}

/// A sweep of 1201 points: about a second in a debug build on one core.
const SWEEP: &[&str] = &[
    "sweep",
    "--axis",
    "command.distance=2:3.5:0.00125",
    "--threads",
    "2",
];

#[test]
fn interrupted_sweeps_resume_to_the_uninterrupted_table() {
    interrupt_sweeps(interrupts_per_signal(QUICK));
}

#[test]
#[ignore = "two minutes in debug: run with --ignored (.ci/run does)"]
fn interrupted_sweeps_resume_to_the_uninterrupted_table_in_full() {
    interrupt_sweeps(interrupts_per_signal(FULL));
}

fn interrupt_sweeps(count: usize) {
    let root = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let reference = reference_table(SWEEP, &root.path().join("reference"));
    // Moments scaled to this machine: a resumed run is cut after 1/20 to 1/3 of a whole run,
    // so that several interrupts fall into each pass over the sweep.
    let whole = (started.elapsed().as_millis() as u64).max(60);
    let mut rng = Rng::seeded(1);
    for (signal, number) in SIGNALS {
        let out = root.path().join(format!("sig{signal}"));
        let (mut landed, mut finished) = (0, 0);
        let mut journalled = Vec::new();
        for k in 0..count {
            let mut resume = args(SWEEP, &out);
            resume.push("--resume".into());
            let mut child = bin()
                .args(&resume)
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()
                .unwrap();
            std::thread::sleep(Duration::from_millis(rng.between(whole / 20, whole / 3)));
            send(signal, &child);
            let status = child.wait().unwrap();
            match (status.code(), status.signal()) {
                (None, Some(s)) if s == number => landed += 1,
                (Some(0), None) => {
                    // Finished before the signal: a complete table; start over.
                    finished += 1;
                    assert_eq!(std::fs::read(out.join("sweep.csv")).unwrap(), reference);
                    std::fs::remove_dir_all(&out).unwrap();
                }
                other => panic!("SIG{signal} #{k}: unexpected end {other:?}"),
            }
            // SIGKILL cannot be caught: its temporaries and lock are the next run's to clear.
            if signal != "KILL" {
                let left = leftovers(&out, true);
                assert!(left.is_empty(), "SIG{signal} #{k} left {left:?}");
            }
            if let Ok(table) = std::fs::read(out.join("sweep.csv")) {
                assert_eq!(table, reference, "SIG{signal} #{k}: a partial table");
            }
            let journal = std::fs::read(out.join("sweep.journal.jsonl")).unwrap_or_default();
            journalled.push(journal.split(|&b| b == b'\n').count() - 1);
        }
        let mut resume = args(SWEEP, &out);
        resume.push("--resume".into());
        let o = run(&resume);
        assert!(o.status.success(), "{}", text(&o.stderr));
        assert_eq!(std::fs::read(out.join("sweep.csv")).unwrap(), reference);
        let left = leftovers(&out, true);
        assert!(left.is_empty(), "after the final resume: {left:?}");
        assert!(!out.join("sweep.journal.jsonl").exists());
        println!(
            "sweep, SIG{signal}: {count} interrupts, {landed} landed mid-run, {finished} runs \
             finished first; journal lines after each: {journalled:?} of 1201; final table \
             identical"
        );
        assert!(landed * 2 > count, "too few interrupts landed");
    }
}

/// A cheap sweep with a big table (5001 points, 1.5 MB): the linear solver is fast.
const BIG: &[&str] = &[
    "sweep",
    "--set",
    "solver.method=linear",
    "--axis",
    "command.distance=2:3.5:0.0003",
    "--threads",
    "2",
];

/// The temporary of the table that process `pid` writes.
fn table_temporary(dir: &Path, pid: u32) -> PathBuf {
    dir.join(format!(".sweep.csv.tmp-{pid}.csv"))
}

/// The table of an uninterrupted run, and how long its table write took (from the temporary's
/// appearance to the table's, polled every millisecond).
fn reference_with_write_time(sweep: &[&str], dir: &Path) -> (Vec<u8>, Duration) {
    let mut child = bin()
        .args(args(sweep, dir))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    assert!(wait_for_table_write(&mut child, dir), "no table write seen");
    let began = Instant::now();
    while !dir.join("sweep.csv").exists() {
        std::thread::sleep(Duration::from_millis(1));
    }
    let write = began.elapsed();
    assert!(child.wait().unwrap().success());
    println!("table write of the reference run: {write:?}");
    (std::fs::read(dir.join("sweep.csv")).unwrap(), write)
}

/// Waits (up to a minute) until the run writes its table; false if it ended first.
fn wait_for_table_write(child: &mut Child, dir: &Path) -> bool {
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(60) {
        if table_temporary(dir, child.id()).exists() {
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    panic!("the table write did not start within a minute");
}

#[test]
fn interrupts_during_a_big_table_write_leave_no_partial_file() {
    interrupt_table_writes(interrupts_per_signal(QUICK));
}

#[test]
#[ignore = "a minute in debug: run with --ignored (.ci/run does)"]
fn interrupts_during_a_big_table_write_leave_no_partial_file_in_full() {
    interrupt_table_writes(interrupts_per_signal(FULL));
}

fn interrupt_table_writes(count: usize) {
    let root = tempfile::tempdir().unwrap();
    let reference_dir = root.path().join("reference");
    let (reference, write) = reference_with_write_time(BIG, &reference_dir);
    // Moments scaled to this machine: within the first eighth of the reference run's table
    // write (which a busy machine makes several times longer than a quiet one's).
    let window = (write.as_millis() as u64 / 8).max(2);
    let mut rng = Rng::seeded(2);
    for (signal, number) in SIGNALS {
        let out = root.path().join(format!("sig{signal}"));
        let (mut landed, mut finished) = (0, 0);
        let mut k = 0;
        while k < count {
            let mut resume = args(BIG, &out);
            resume.push("--resume".into());
            let mut child = bin()
                .args(&resume)
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()
                .unwrap();
            // The first run journals every point; later ones go straight to the table.
            let writing = wait_for_table_write(&mut child, &out);
            std::thread::sleep(Duration::from_millis(rng.between(0, window)));
            let temporary_before = table_temporary(&out, child.id()).exists();
            send(signal, &child);
            let status = child.wait().unwrap();
            match (status.code(), status.signal()) {
                (None, Some(s)) if s == number => {
                    k += 1;
                    if writing && temporary_before {
                        landed += 1;
                    }
                }
                (Some(0), None) => {
                    finished += 1;
                    assert_eq!(std::fs::read(out.join("sweep.csv")).unwrap(), reference);
                    std::fs::remove_dir_all(&out).unwrap();
                    k += 1;
                }
                other => panic!("SIG{signal} #{k}: unexpected end {other:?}"),
            }
            if signal != "KILL" {
                let left = leftovers(&out, true);
                assert!(left.is_empty(), "SIG{signal} #{k} left {left:?}");
            }
            if let Ok(table) = std::fs::read(out.join("sweep.csv")) {
                assert_eq!(table, reference, "SIG{signal} #{k}: a partial table");
            }
        }
        let mut resume = args(BIG, &out);
        resume.push("--resume".into());
        let o = run(&resume);
        assert!(o.status.success(), "{}", text(&o.stderr));
        assert_eq!(std::fs::read(out.join("sweep.csv")).unwrap(), reference);
        let left = leftovers(&out, true);
        assert!(left.is_empty(), "after the final resume: {left:?}");
        println!(
            "big table write, SIG{signal}: {count} interrupts, {landed} landed while the table \
             was being written, {finished} runs finished first; final table identical"
        );
        assert!(landed * 2 > count, "too few interrupts landed");
    }
}

/// The rows of a sweep table by point, as the journal stores them.
fn rows_by_point(table: &[u8]) -> Vec<Vec<Vec<String>>> {
    let mut reader = csv::Reader::from_reader(table);
    let mut points: Vec<Vec<Vec<String>>> = Vec::new();
    for record in reader.records() {
        let row: Vec<String> = record.unwrap().iter().map(str::to_owned).collect();
        let p: usize = row[0].parse().unwrap();
        if points.len() <= p {
            points.resize(p + 1, Vec::new());
        }
        points[p].push(row);
    }
    points
}

/// The sweep's fingerprint, from the journal of a run killed as soon as it wrote a line.
fn fingerprint_of(sweep: &[&str], dir: &Path) -> String {
    let mut child = bin()
        .args(args(sweep, dir))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let journal = dir.join("sweep.journal.jsonl");
    let start = Instant::now();
    let line = loop {
        let text = std::fs::read_to_string(&journal).unwrap_or_default();
        if let Some(line) = text.lines().next().filter(|_| text.contains('\n')) {
            break line.to_owned();
        }
        assert!(start.elapsed() < Duration::from_secs(60), "no journal line");
        std::thread::sleep(Duration::from_millis(2));
    };
    child.kill().unwrap();
    child.wait().unwrap();
    std::fs::remove_dir_all(dir).unwrap();
    let json: serde_json::Value = serde_json::from_str(&line[9..]).unwrap();
    json["sweep"].as_str().unwrap().to_owned()
}

/// A small sweep whose every point is journalled: the base of the corruption cases.
const SMALL: &[&str] = &[
    "sweep",
    "--axis",
    "command.distance=2:3.5:0.05",
    "--axis",
    "shaper.kind=zv,none",
    "--threads",
    "2",
];

fn edit_line(journal: &str, n: usize, edit: impl Fn(&str) -> String) -> String {
    journal
        .lines()
        .enumerate()
        .map(|(i, l)| if i == n { edit(l) } else { l.to_owned() } + "\n")
        .collect()
}

fn rechecksum(l: &str) -> String {
    let json = &l[9..];
    format!("{:08x}\t{json}", crc32fast::hash(json.as_bytes()))
}

#[test]
fn every_journal_corruption_is_recomputed_or_refused_never_a_wrong_table() {
    use cableride_cli::output::sweep_journal::encode_journal_line;
    let root = tempfile::tempdir().unwrap();
    let reference = reference_table(SMALL, &root.path().join("reference"));
    let fingerprint = fingerprint_of(SMALL, &root.path().join("probe"));
    let points = rows_by_point(&reference);
    let journal: String = points
        .iter()
        .enumerate()
        .map(|(p, rows)| encode_journal_line(&fingerprint, p, rows))
        .collect();
    let foreign: String = points
        .iter()
        .enumerate()
        .take(3)
        .map(|(p, rows)| encode_journal_line("0123456789abcdef", p, rows))
        .collect();
    // Point 4 is distance 2.1 with ZV (two rows: unshaped and ZV); point 5 the same distance
    // with shaper none (one row).
    type Corrupt = Box<dyn Fn(&str) -> String>;
    let foreign_for_mix = foreign.clone();
    let cases: Vec<(&str, Corrupt)> = vec![
        (
            "a flipped bit in a cell",
            Box::new(|j| {
                let mut b = j.as_bytes().to_vec();
                let line4 = j.lines().take(4).map(|l| l.len() + 1).sum::<usize>();
                let cell = line4 + j.lines().nth(4).unwrap().find("2.1").unwrap() + 2;
                b[cell] ^= 0x01;
                String::from_utf8(b).unwrap()
            }),
        ),
        (
            "a changed digit in a cell",
            Box::new(|j| edit_line(j, 4, |l| l.replacen("\"2.1", "\"2.3", 1))),
        ),
        (
            "an altered point field",
            Box::new(|j| edit_line(j, 4, |l| l.replacen("\"point\":4", "\"point\":6", 1))),
        ),
        (
            "an altered point field, checksum redone",
            Box::new(|j| {
                edit_line(j, 4, |l| {
                    rechecksum(&l.replacen("\"point\":4", "\"point\":6", 1))
                })
            }),
        ),
        (
            "\"rows\":[]",
            Box::new(|j| {
                edit_line(j, 4, |l| {
                    l[..l.find("\"rows\":").unwrap()].to_owned() + "\"rows\":[]}"
                })
            }),
        ),
        (
            "\"rows\":[], checksum redone",
            Box::new(|j| {
                edit_line(j, 4, |l| {
                    rechecksum(&(l[..l.find("\"rows\":").unwrap()].to_owned() + "\"rows\":[]}"))
                })
            }),
        ),
        (
            "a row dropped, checksum redone",
            Box::new(|j| {
                edit_line(j, 4, |l| {
                    rechecksum(&(l[..=l.find("],[").unwrap()].to_owned() + "]}"))
                })
            }),
        ),
        (
            "a row added, checksum redone",
            Box::new(|j| {
                edit_line(j, 5, |l| {
                    let rows = &l[l.find("\"rows\":[").unwrap() + 8..l.len() - 2];
                    rechecksum(&(l[..l.len() - 2].to_owned() + "," + rows + "]}"))
                })
            }),
        ),
        (
            "a status flipped, checksum redone",
            Box::new(|j| edit_line(j, 5, |l| rechecksum(&l.replace("\"ok\"", "\"error\"")))),
        ),
        (
            "truncated mid-line",
            Box::new(|j| j[..j.len() / 2].to_owned()),
        ),
        (
            "truncated at a line end",
            Box::new(|j| j.lines().take(10).map(|l| l.to_owned() + "\n").collect()),
        ),
        (
            "appended garbage",
            Box::new(|j| j.to_owned() + "\u{1}\u{ff}not json at all\n{\"sweep\":\n"),
        ),
        (
            "garbage without a newline",
            Box::new(|j| j.to_owned() + "#!%"),
        ),
        (
            "duplicated lines",
            Box::new(|j| {
                let l: Vec<&str> = j.lines().collect();
                format!("{j}{}\n{}\n{}\n", l[0], l[7], l[7])
            }),
        ),
        (
            "a point twice with different rows",
            Box::new(|j| {
                // Another value of a model cell (the axis cells stay right).
                let l = j.lines().nth(4).unwrap();
                let other = l.replacen("0.4747127161641703", "0.4747127161641704", 1);
                assert_ne!(other, l);
                format!("{j}{}\n", rechecksum(&other))
            }),
        ),
        (
            "lines of another sweep mixed in",
            Box::new(move |j| format!("{j}{foreign_for_mix}")),
        ),
        (
            "another sweep's journal",
            Box::new(move |_| foreign.clone()),
        ),
        (
            "the older format without checksums",
            Box::new(|j| j.lines().map(|l| l[9..].to_owned() + "\n").collect()),
        ),
        (
            "lines swapped",
            Box::new(|j| {
                let mut l: Vec<&str> = j.lines().collect();
                l.swap(1, 20);
                l.iter().map(|l| (*l).to_owned() + "\n").collect()
            }),
        ),
        ("an empty journal", Box::new(|_| String::new())),
    ];
    let mut report = Vec::new();
    for (name, corrupt) in &cases {
        let out = root.path().join("case");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("sweep.journal.jsonl"), corrupt(&journal)).unwrap();
        let mut resume = args(SMALL, &out);
        resume.push("--resume".into());
        let o = run(&resume);
        let stderr = text(&o.stderr);
        let outcome = match o.status.code() {
            Some(0) => {
                let table = std::fs::read(out.join("sweep.csv")).unwrap();
                assert!(table == reference, "{name}: a wrong table with exit 0");
                let note = stderr
                    .lines()
                    .find(|l| l.contains("not trusted"))
                    .map_or_else(|| "all lines trusted".to_owned(), str::to_owned);
                format!("recovered: {}", note.replace(out.to_str().unwrap(), "OUT"))
            }
            Some(2) => {
                assert!(!out.join("sweep.csv").exists(), "{name}: refused but wrote");
                assert!(stderr.contains("sweep.journal.jsonl"), "{name}: {stderr}");
                format!(
                    "refused: {}",
                    stderr
                        .lines()
                        .next()
                        .unwrap_or("")
                        .replace(out.to_str().unwrap(), "OUT")
                )
            }
            other => panic!("{name}: exit {other:?}: {stderr}"),
        };
        assert!(leftovers(&out, true).is_empty(), "{name}: leftovers");
        report.push(format!("{name}: {outcome}"));
        std::fs::remove_dir_all(&out).unwrap();
    }
    println!("{} corruption cases:\n{}", cases.len(), report.join("\n"));
    // The damaged-cell cases must have been caught as such, not merely survived.
    for damaged in [
        "a flipped bit",
        "a changed digit",
        "an altered point field:",
    ] {
        let line = report
            .iter()
            .find(|l| l.starts_with(damaged.trim_end_matches(':')))
            .unwrap();
        assert!(line.contains("1 journal lines not trusted"), "{line}");
    }
}

/// A tmpfs of `size` mounted at a fresh directory, unmounted on drop; None (with a message)
/// where mounting is not allowed (not root, no CAP_SYS_ADMIN).
struct SmallDisk {
    dir: tempfile::TempDir,
}

impl SmallDisk {
    fn mount(size: &str) -> Option<Self> {
        let dir = tempfile::tempdir().unwrap();
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(dir.path())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if ok {
            Some(Self { dir })
        } else {
            println!("SKIPPED: cannot mount a tmpfs here (needs root): disk-full cases not run");
            None
        }
    }

    fn path(&self) -> &Path {
        self.dir.path()
    }

    /// Fills the disk, leaving `pages` pages of 4 KiB free.
    fn fill(&self, pages: usize) {
        use std::io::Write;
        let reserve = self.path().join("reserve");
        std::fs::write(&reserve, vec![0u8; 4096 * pages]).unwrap();
        let mut filler = std::fs::File::create(self.path().join("filler")).unwrap();
        while filler.write_all(&[0u8; 4096]).is_ok() {}
        std::fs::remove_file(reserve).unwrap();
    }

    fn free(&self) {
        let _ = std::fs::remove_file(self.path().join("filler"));
    }
}

impl Drop for SmallDisk {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.dir.path()).status();
    }
}

/// A command that must fail on the full disk with exit 2, naming a path on it, and leave no
/// temporary there.
fn fails_naming_the_path(args: &[String], disk: &Path, what: &str) -> String {
    let o = run(args);
    let stderr = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{what}: {stderr}");
    let first = stderr.lines().next().unwrap_or("").to_owned();
    assert!(
        first.contains(disk.to_str().unwrap()) && first.contains("No space left"),
        "{what}: the first line must name the path and the cause: {stderr}"
    );
    assert!(!first.contains("panicked"), "{what}: {stderr}");
    let mut left = Vec::new();
    for entry in walk(disk) {
        let name = entry.file_name().unwrap().to_string_lossy().into_owned();
        if name.contains(".tmp-") || Path::new(&name).extension().is_some_and(|e| e == "lock") {
            left.push(name);
        }
    }
    assert!(left.is_empty(), "{what}: left {left:?}");
    first.replace(disk.to_str().unwrap(), "DISK")
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(walk(&p));
        }
        out.push(p);
    }
    out
}

#[test]
fn a_full_disk_is_an_error_naming_the_file_and_the_journal_survives() {
    let Some(disk) = SmallDisk::mount("1m") else {
        return;
    };
    let root = tempfile::tempdir().unwrap();
    let reference = reference_table(SMALL, &root.path().join("reference"));
    let fingerprint = fingerprint_of(SMALL, &root.path().join("probe"));
    let mut seen = Vec::new();

    // 1. No room for the lock; then room for the lock (one page) but not for the journal.
    let out = disk.path().join("sweep");
    for (pages, what) in [(0, "lock"), (1, "journal")] {
        disk.fill(pages);
        let first = fails_naming_the_path(&args(SMALL, &out), disk.path(), what);
        seen.push(format!("{what}: {first}"));
        disk.free();
        let _ = std::fs::remove_dir_all(&out);
    }

    // 2. Every point is journalled, but the table does not fit (one page left: the lock's).
    std::fs::create_dir_all(&out).unwrap();
    let journal: String = rows_by_point(&reference)
        .iter()
        .enumerate()
        .map(|(p, rows)| {
            cableride_cli::output::sweep_journal::encode_journal_line(&fingerprint, p, rows)
        })
        .collect();
    std::fs::write(out.join("sweep.journal.jsonl"), &journal).unwrap();
    disk.fill(1);
    let mut resume = args(SMALL, &out);
    resume.push("--resume".into());
    seen.push(format!(
        "sweep table: {}",
        fails_naming_the_path(&resume, disk.path(), "sweep table")
    ));
    assert_eq!(
        std::fs::read_to_string(out.join("sweep.journal.jsonl")).unwrap(),
        journal,
        "the journal must survive a failed table write"
    );
    // A damaged journal is rewritten with its trusted lines first: no room for that either.
    disk.free();
    let damaged = journal.replacen("\"ok\"", "\"ok \"", 1);
    std::fs::write(out.join("sweep.journal.jsonl"), &damaged).unwrap();
    disk.fill(1);
    seen.push(format!(
        "journal compaction: {}",
        fails_naming_the_path(&resume, disk.path(), "journal compaction")
    ));
    assert_eq!(
        std::fs::read_to_string(out.join("sweep.journal.jsonl")).unwrap(),
        damaged,
        "the journal must survive a failed compaction"
    );
    disk.free();
    std::fs::write(out.join("sweep.journal.jsonl"), &journal).unwrap();
    // Room again: the resumed table is the uninterrupted one.
    disk.free();
    let o = run(&resume);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read(out.join("sweep.csv")).unwrap(), reference);

    // 3. `sweep merge` into the full disk.
    let shards_dir = root.path().join("shards");
    let mut shards = Vec::new();
    for k in 1..=2 {
        let mut a = args(SMALL, &shards_dir);
        a.extend(["--shard".into(), format!("{k}/2")]);
        let o = run(&a);
        assert!(o.status.success(), "{}", text(&o.stderr));
        shards.push(shards_dir.join(format!("sweep-shard-{k}-of-2.csv")));
    }
    disk.fill(0);
    let mut merge: Vec<String> = vec!["sweep".into(), "merge".into()];
    merge.extend(shards.iter().map(|s| s.to_str().unwrap().to_owned()));
    merge.extend([
        "--out".into(),
        disk.path().join("merged.csv").to_str().unwrap().to_owned(),
    ]);
    seen.push(format!(
        "sweep merge: {}",
        fails_naming_the_path(&merge, disk.path(), "merge")
    ));
    assert!(!disk.path().join("merged.csv").exists());

    // 4. The other writers: plots (SVG written by us, PNG by the encoder), simulate's and
    //    reproduce's output directories, a shaper table.
    let d = |name: &str| disk.path().join(name).to_str().unwrap().to_owned();
    let others: Vec<(&str, Vec<String>)> = vec![
        ("sweep --plot png", {
            let mut a = args(
                &["sweep", "--axis", "command.distance=2:2.5:0.1"],
                &root.path().join("plotted"),
            );
            a.extend(["--plot".into(), d("plot.png")]);
            a
        }),
        (
            "simulate --out",
            vec!["simulate".into(), "--out".into(), d("ride")],
        ),
        (
            "reproduce --out",
            vec![
                "reproduce".into(),
                "--only".into(),
                "ride".into(),
                "--out".into(),
                d("repro"),
            ],
        ),
        (
            "shaper --out",
            vec![
                "shaper".into(),
                "zv".into(),
                "--frequency-hz".into(),
                "0.5".into(),
                "--sensitivity".into(),
                "--out".into(),
                d("zv.csv"),
            ],
        ),
        (
            "cable response --out",
            vec![
                "cable".into(),
                "response".into(),
                "--model".into(),
                "beam".into(),
                "--out".into(),
                d("beam.csv"),
            ],
        ),
        (
            "catenary --plot svg",
            vec![
                "catenary".into(),
                "--span".into(),
                "100".into(),
                "--sag".into(),
                "2".into(),
                "--plot".into(),
                d("cat.svg"),
            ],
        ),
    ];
    for (what, a) in others {
        seen.push(format!(
            "{what}: {}",
            fails_naming_the_path(&a, disk.path(), what)
        ));
    }
    println!("disk-full cases ({}):\n{}", seen.len(), seen.join("\n"));
}

#[test]
fn two_sweeps_into_one_directory_the_second_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("shared");
    let mut first = bin()
        .args(args(SWEEP, &out))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let lock = out.join("sweep.lock");
    let start = Instant::now();
    while !lock.exists() {
        assert!(start.elapsed() < Duration::from_secs(60), "no lock taken");
        std::thread::sleep(Duration::from_millis(2));
    }
    let second = run(&args(SWEEP, &out));
    let stderr = text(&second.stderr);
    assert_eq!(second.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(out.to_str().unwrap()),
        "names the directory: {stderr}"
    );
    assert!(
        stderr.contains(&format!("process {}", first.id())),
        "names the holder: {stderr}"
    );
    // Another shard into the same directory is a different output: it may run alongside.
    let mut shard = args(SWEEP, &out);
    shard.extend(["--shard".into(), "2/2".into()]);
    let o = run(&shard);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(first.wait().unwrap().success());
    assert!(!lock.exists());
    // A SIGKILLed holder leaves a stale lock: the next run takes it over and says so.
    std::fs::write(&lock, "4194304\n").unwrap();
    let o = run(&args(SWEEP, &out));
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        text(&o.stderr).contains("stale lock"),
        "{}",
        text(&o.stderr)
    );
    assert!(!lock.exists());
}

/// Runs shard `k`/`n` of `sweep` (plus `extra` flags) into `dir`; returns its table.
fn shard(sweep: &[&str], extra: &[&str], dir: &Path, k: usize, n: usize) -> String {
    let mut a = args(sweep, dir);
    a.extend(extra.iter().map(|s| (*s).to_owned()));
    a.extend(["--shard".into(), format!("{k}/{n}")]);
    let o = run(&a);
    assert!(o.status.success(), "{}", text(&o.stderr));
    dir.join(format!("sweep-shard-{k}-of-{n}.csv"))
        .to_str()
        .unwrap()
        .to_owned()
}

fn merge_args(shards: &[&String], out: &Path) -> Vec<String> {
    let mut a: Vec<String> = vec!["sweep".into(), "merge".into()];
    a.extend(shards.iter().map(|s| (*s).clone()));
    a.extend(["--out".into(), out.to_str().unwrap().to_owned()]);
    a
}

#[test]
fn merge_refuses_shards_of_other_sweeps_missing_shards_and_changed_tables() {
    let root = tempfile::tempdir().unwrap();
    let reference = reference_table(SMALL, &root.path().join("reference"));
    let d = root.path().join("shards");
    let s: Vec<String> = (1..=4).map(|k| shard(SMALL, &[], &d, k, 4)).collect();
    let out = root.path().join("merged.csv");
    // All four, in any order: the unsharded table.
    let o = run(&merge_args(&[&s[2], &s[0], &s[3], &s[1]], &out));
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read(&out).unwrap(), reference);
    std::fs::remove_file(&out).unwrap();

    let refused = |shards: &[&String], needles: &[&str]| {
        let o = run(&merge_args(shards, &out));
        let stderr = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        for needle in needles {
            assert!(stderr.contains(needle), "{needle:?} not in: {stderr}");
        }
        assert!(!out.exists(), "a refused merge wrote {}", out.display());
        stderr.lines().next().unwrap_or("").to_owned()
    };
    // The first, a middle and the last shard left out, each named.
    refused(
        &[&s[1], &s[2], &s[3]],
        &["1 of the 4 shards", "1/4 (sweep-shard-1-of-4)"],
    );
    refused(&[&s[0], &s[1], &s[3]], &["3/4 (sweep-shard-3-of-4)"]);
    refused(&[&s[0], &s[1], &s[2]], &["4/4 (sweep-shard-4-of-4)"]);
    refused(&[&s[0], &s[3]], &["2 of the 4 shards", "2/4", "3/4"]);
    refused(
        &[&s[0], &s[1], &s[1], &s[2], &s[3]],
        &["shard 2/4 is given twice"],
    );
    // Shards of other sweeps: another shaper, other axis values; named with their sweep.
    let zvd = shard(
        SMALL,
        &["--set", "shaper.kind=zvd"],
        &root.path().join("zvd"),
        2,
        4,
    );
    refused(&[&s[0], &zvd, &s[2], &s[3]], &["2 different sweeps", &zvd]);
    let mut other_axes = SMALL.to_vec();
    other_axes[2] = "command.distance=2:3.5:0.1";
    let axes = shard(&other_axes, &[], &root.path().join("axes"), 4, 4);
    refused(&[&s[0], &s[1], &s[2], &axes], &["different sweeps", &axes]);
    // A shard of another split of the same sweep.
    let half = shard(SMALL, &[], &root.path().join("halves"), 2, 2);
    refused(&[&s[0], &s[1], &half], &["shards of one split only"]);
    // A cell changed after the shard run wrote the table.
    let table = std::fs::read_to_string(&s[1]).unwrap();
    let changed = table.replacen("0.47", "0.48", 1);
    assert_ne!(changed, table);
    std::fs::write(&s[1], changed).unwrap();
    refused(
        &[&s[0], &s[1], &s[2], &s[3]],
        &["changed after its shard run wrote it", &s[1]],
    );
    std::fs::write(&s[1], table).unwrap();
    // A table without its manifest (an older shard, or copied alone).
    std::fs::remove_file(format!("{}.manifest.json", s[3])).unwrap();
    refused(&[&s[0], &s[1], &s[2], &s[3]], &["no shard manifest", &s[3]]);
}
