//! Running a sweep to disk: a journal of finished points (so an interrupted sweep keeps its
//! work and `--resume` continues it), a progress bar, the final table written atomically, and
//! merging of shard tables.
//!
//! Files in the output directory, for a table named `NAME` (`sweep` or
//! `sweep-shard-K-of-N`):
//! - `NAME.lock`: held while a run writes `NAME` (the holder's PID); a second run into the
//!   same directory is refused, and the lock of a process that no longer runs is taken over.
//! - `NAME.journal.jsonl`: one line per finished point, appended and flushed as points
//!   finish. Each line is the CRC-32 of its JSON text (8 hex digits), a tab, and the JSON
//!   (`{"sweep": fingerprint, "point": index, "rows": [[cell, …], …]}`). On resume every line
//!   is checked (checksum, fingerprint, point in range, the point's index and axis cells, the
//!   model's row count, the status and message, one version per point); a line that fails is
//!   never trusted: its point runs again and the run reports how many did. Lines of the older
//!   format without a checksum are treated the same way (re-computed, not trusted).
//! - `NAME.csv` (or `.parquet`): the final table, written atomically from the journal in point
//!   order when every point is done; the journal is then removed. Finished rows are not kept
//!   in memory, so a sweep of millions of points needs only a small index (24 bytes per point).
//! - `NAME.csv.manifest.json` (shards only): the sweep's fingerprint, the shard's K/N and
//!   point range, and the table's size and CRC-32, so that `sweep merge` can refuse shards of
//!   different sweeps, missing shards and shard tables changed since they were written.
//!
//! Table columns: `point` (index in the full sweep), one per axis (named by its key), the
//! model's columns, `status` (`ok`/`error`) and `message`. Cells are stored in the journal as
//! the exact CSV text, so a resumed sweep yields byte-identical output.

use crate::output::atomic::write_atomic;
use crate::output::lock::OutputLock;
use crate::output::table::format_float;
use anyhow::{Context, bail, ensure};
use cableride::sweep::{AxisValue, Cell, PointResult, Sweep, SweepModel};
use serde::{Deserialize, Serialize};
use std::fs::{self, OpenOptions};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// One journal line's JSON: a finished point's rows as CSV cell text.
#[derive(Debug, Serialize, Deserialize)]
struct JournalEntry {
    /// Fingerprint of the sweep definition, so a journal of another sweep is not resumed.
    sweep: String,
    point: usize,
    rows: Vec<Vec<String>>,
}

/// The journal line (with its newline) that stores `rows` of `point`: the CRC-32 (IEEE) of
/// the JSON text in 8 lower-case hex digits, a tab, the JSON. Public so that tests and fuzz
/// targets can write journals as a run does.
pub fn encode_journal_line(fingerprint: &str, point: usize, rows: &[Vec<String>]) -> String {
    #[derive(Serialize)]
    struct Borrowed<'a> {
        sweep: &'a str,
        point: usize,
        rows: &'a [Vec<String>],
    }
    let json = serde_json::to_string(&Borrowed {
        sweep: fingerprint,
        point,
        rows,
    })
    .unwrap_or_default();
    format!("{:08x}\t{json}\n", crc32fast::hash(json.as_bytes()))
}

/// What checking a journal found: how many lines were trusted and why the others were not.
/// Every line that is not trusted has its point re-computed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct JournalCheck {
    /// Points taken from the journal.
    pub trusted: usize,
    /// A last line cut short (no newline): a kill during its write.
    pub torn: usize,
    /// Lines of the older format, without a checksum.
    pub unchecked: usize,
    /// Lines that are not a checksum, a tab and JSON at all (garbage, a torn line followed
    /// by more text).
    pub unreadable: usize,
    /// Lines whose checksum does not match their text (a flipped bit, a changed digit).
    pub bad_checksum: usize,
    /// Checksummed lines of another sweep definition (another fingerprint).
    pub foreign: usize,
    /// Checksummed lines of this sweep that contradict it: a point outside this run's range,
    /// rows whose point, axis cells, width, status or count do not fit the point.
    pub inconsistent: usize,
    /// Repeats of a trusted line, byte for byte (harmless; dropped).
    pub duplicates: usize,
    /// Lines of points stored more than once with different rows: none of them is trusted.
    pub conflicting: usize,
}

impl JournalCheck {
    /// Lines not trusted (their points run again), duplicates not counted.
    pub fn rejected(&self) -> usize {
        self.torn
            + self.unchecked
            + self.unreadable
            + self.bad_checksum
            + self.foreign
            + self.inconsistent
            + self.conflicting
    }

    /// Whether the journal holds anything besides trusted lines, each point once.
    pub fn is_clean(&self) -> bool {
        self.rejected() == 0 && self.duplicates == 0
    }

    /// One line for the user: what was not trusted, and that those points are re-computed.
    pub fn describe(&self, journal: &Path) -> String {
        let parts: Vec<String> = [
            (self.torn, "torn by an interrupt"),
            (self.unchecked, "of the older format without a checksum"),
            (self.unreadable, "unreadable"),
            (self.bad_checksum, "with a wrong checksum"),
            (self.foreign, "of another sweep"),
            (self.inconsistent, "inconsistent with the sweep"),
            (self.conflicting, "storing one point with different rows"),
        ]
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, what)| format!("{n} {what}"))
        .chain(
            (self.duplicates > 0)
                .then(|| format!("{} exact repeats of trusted lines dropped", self.duplicates)),
        )
        .collect();
        if self.rejected() == 0 {
            return format!("{}: {}", journal.display(), parts.join(", "));
        }
        format!(
            "{}: {} journal lines not trusted ({}); any point they held is computed again",
            journal.display(),
            self.rejected(),
            parts.join(", ")
        )
    }
}
/// How to run a sweep to disk.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Output directory (created if missing).
    pub out_dir: PathBuf,
    /// Worker threads (None: all cores).
    pub threads: Option<usize>,
    /// Continue from an existing journal instead of refusing to overwrite it.
    pub resume: bool,
    /// `(k, n)`: run only the k-th (1-based) of n contiguous parts.
    pub shard: Option<(usize, usize)>,
    /// Show a progress bar on stderr (indicatif hides it anyway when stderr is no terminal).
    pub progress: bool,
    /// Format of the final table.
    pub format: TableFormat,
}

/// Format of a sweep's final table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TableFormat {
    /// CSV (`NAME.csv`).
    #[default]
    Csv,
    /// Parquet (`NAME.parquet`; needs the `parquet` cargo feature).
    Parquet,
}

impl TableFormat {
    /// Parses `csv` or `parquet`; `parquet` is refused in builds without the feature.
    pub fn parse(name: &str) -> anyhow::Result<Self> {
        match name {
            "csv" => Ok(Self::Csv),
            "parquet" if cfg!(feature = "parquet") => Ok(Self::Parquet),
            "parquet" => bail!(
                "--format = parquet needs a build with the parquet feature: \
                 cargo build --release --features parquet"
            ),
            other => bail!("--format = {other:?} is not one of csv, parquet"),
        }
    }

    fn extension(self) -> &'static str {
        match self {
            Self::Csv => "csv",
            Self::Parquet => "parquet",
        }
    }
}

/// What a finished sweep run produced.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// The final table (CSV or Parquet).
    pub table: PathBuf,
    /// Points in this run's part of the sweep.
    pub points: usize,
    /// Points taken from the journal of an interrupted run.
    pub resumed: usize,
    /// Points whose status is `error`.
    pub failed: usize,
    /// What checking the journal of the interrupted run found (all zero without `--resume`).
    pub journal: JournalCheck,
}

/// The table's header: point, axis keys, model columns, status, message.
pub fn header<M: SweepModel>(model: &M, sweep: &Sweep<M::Scenario>) -> Vec<String> {
    let mut h = vec!["point".to_owned()];
    h.extend(sweep.axes().iter().map(|a| a.key.clone()));
    h.extend(model.columns().into_iter().map(|(name, _)| name));
    h.push("status".into());
    h.push("message".into());
    h
}

fn cell_text(c: &Cell) -> String {
    match c {
        Cell::Number(x) => format_float(*x),
        Cell::Text(s) => s.clone(),
    }
}

fn axis_text(v: &AxisValue) -> String {
    match v {
        AxisValue::Number(x) => format_float(*x),
        AxisValue::Text(s) => s.clone(),
    }
}

/// The CSV rows of one point: its records' cells (one NaN row if it failed), framed by the
/// point index, the axis values, the status and the message.
fn point_rows<M: SweepModel>(model: &M, r: &PointResult<M::Record>) -> Vec<Vec<String>> {
    let (status, message) = (r.status(), r.message());
    r.cells(model)
        .iter()
        .map(|cells| {
            let mut row = vec![r.point.to_string()];
            row.extend(r.axis_values.iter().map(axis_text));
            row.extend(cells.iter().map(cell_text));
            row.push(status.as_str().into());
            row.push(message.clone());
            row
        })
        .collect()
}

/// Table base name for a shard (or the whole sweep).
pub fn table_name(shard: Option<(usize, usize)>) -> String {
    match shard {
        Some((k, n)) => format!("sweep-shard-{k}-of-{n}"),
        None => "sweep".into(),
    }
}

/// Runs `sweep` with `model`, journalling each finished point, and writes the final table.
/// `fingerprint` identifies the sweep definition (e.g. its resolved scenario and axes).
///
/// Memory stays small in the number of points: finished rows live only in the journal (plus
/// 24 bytes of index per point), and the table is written from it in point order (Parquet in
/// batches, after a first pass for the column types).
pub fn run_to_disk<M: SweepModel>(
    model: &M,
    sweep: &Sweep<M::Scenario>,
    fingerprint: &str,
    options: &RunOptions,
) -> anyhow::Result<RunSummary> {
    let (k, n) = options.shard.unwrap_or((1, 1));
    ensure!(
        n >= 1 && (1..=n).contains(&k),
        "--shard {k}/{n}: K must be in [1, N] and N ≥ 1"
    );
    fs::create_dir_all(&options.out_dir)
        .with_context(|| format!("cannot create {}", options.out_dir.display()))?;
    let name = table_name(options.shard);
    let _lock = OutputLock::acquire(&options.out_dir.join(format!("{name}.lock")))?;
    let table = options
        .out_dir
        .join(format!("{name}.{}", options.format.extension()));
    let journal_path = options.out_dir.join(format!("{name}.journal.jsonl"));
    let points = sweep.shard_points(k, n);
    let checker = LineChecker::new(model, sweep, fingerprint, points.clone());

    let mut journal_check = JournalCheck::default();
    let mut done = vec![false; points.len()];
    if journal_path.exists() {
        if !options.resume {
            bail!(
                "{} holds an interrupted sweep: pass --resume to continue it, or remove it",
                journal_path.display()
            );
        }
        let (mut slots, check) = index_journal(&journal_path, &checker)?;
        ensure!(
            check.trusted > 0 || check.foreign == 0,
            "{} belongs to a different sweep definition (another scenario, axes or version); \
             remove it to start afresh",
            journal_path.display()
        );
        journal_check = check;
        if !check.is_clean() {
            // Keep only the trusted lines, so that what this run appends is never mixed with
            // lines that failed their checks (a conflicting point's new line would otherwise
            // meet its old versions again).
            compact_journal(&journal_path, &slots)?;
            let (again, recheck) = index_journal(&journal_path, &checker)?;
            ensure!(
                recheck.is_clean() && recheck.trusted == check.trusted,
                "{}: the journal changed while it was being compacted",
                journal_path.display()
            );
            slots = again;
        }
        for (d, slot) in done.iter_mut().zip(&slots) {
            *d = matches!(slot, Slot::Line(_));
        }
    }
    let resumed = journal_check.trusted;

    let journal = Mutex::new(
        OpenOptions::new()
            .create(true)
            .append(true)
            .open(&journal_path)
            .with_context(|| format!("cannot open {}", journal_path.display()))?,
    );
    let bar = progress_bar(points.len() as u64, options.progress);
    bar.inc(resumed as u64);
    let write_error: Mutex<Option<anyhow::Error>> = Mutex::new(None);
    let run = || {
        sweep.run_each(
            model,
            points.clone(),
            |p| done[p - points.start],
            |r| {
                // One write of one whole line per point: a kill can only tear the last line.
                let line = encode_journal_line(fingerprint, r.point, &point_rows(model, &r));
                let mut file = journal
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                if let Err(e) = file.write_all(line.as_bytes()).and_then(|()| file.flush()) {
                    write_error
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner)
                        .get_or_insert(anyhow::anyhow!(
                            "cannot write {}: {e} (the points journalled so far are kept: \
                             run again with --resume)",
                            journal_path.display()
                        ));
                }
                bar.inc(1);
            },
        );
    };
    match options.threads {
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .context("cannot start the worker threads")?
            .install(run),
        None => run(),
    }
    bar.finish_and_clear();
    if let Some(e) = write_error
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
    {
        return Err(e);
    }
    drop(journal);

    // Every resumed line was checked in full above; the rest this process wrote itself.
    let (slots, check) = index_journal(&journal_path, &checker.with_depth(false))?;
    let missing = slots.iter().filter(|s| !matches!(s, Slot::Line(_))).count();
    ensure!(
        missing == 0 && check.rejected() == 0,
        "{}: {missing} of {} points are missing or failed their checks after the run \
         ({} lines not trusted): run again with --resume",
        journal_path.display(),
        points.len(),
        check.rejected()
    );
    let spans: Vec<LineSpan> = slots
        .iter()
        .filter_map(|s| match s {
            Slot::Line(span) => Some(*span),
            _ => None,
        })
        .collect();
    let header = header(model, sweep);
    let mut failed = 0;
    // The status column is the second to last.
    let mut count_failed = |rows: &[Vec<String>]| {
        if rows
            .first()
            .is_some_and(|row| row.len() >= 2 && row[row.len() - 2] == "error")
        {
            failed += 1;
        }
    };
    let mut reader = JournalReader::open(&journal_path)?;
    // One line: what failed (naming the file), then where the finished points are.
    let resume_hint = |e: anyhow::Error| {
        anyhow::anyhow!(
            "{e:#} (the finished points stay in {}: run again with --resume)",
            journal_path.display()
        )
    };
    match options.format {
        TableFormat::Csv => write_atomic(&table, |w| {
            let mut csv = csv::Writer::from_writer(w);
            csv.write_record(&header)?;
            for &span in &spans {
                let rows = reader.rows_at(span)?;
                count_failed(&rows);
                for row in &rows {
                    csv.write_record(row)?;
                }
            }
            csv.flush()?;
            Ok(())
        })
        .map_err(resume_hint)?,
        #[cfg(feature = "parquet")]
        TableFormat::Parquet => {
            // Two passes over the journal: the column types, then the rows in batches.
            let mut types = crate::output::parquet::ColumnTypes::new(&header);
            for &span in &spans {
                for row in reader.rows_at(span)? {
                    types.observe(&row);
                }
            }
            crate::output::parquet::write_parquet_streaming(&table, &types, |sink| {
                for &span in &spans {
                    let rows = reader.rows_at(span)?;
                    count_failed(&rows);
                    for row in rows {
                        sink.push(row)?;
                    }
                }
                Ok(())
            })
            .map_err(resume_hint)?;
        }
        #[cfg(not(feature = "parquet"))]
        TableFormat::Parquet => bail!("this build has no parquet support"),
    }
    if let Some((k, n)) = options.shard {
        let rows = spans.iter().try_fold(0usize, |total, &span| {
            Ok::<_, anyhow::Error>(total + reader.rows_at(span)?.len())
        })?;
        ShardManifest::describe(&table, fingerprint, (k, n), &points, sweep.len(), rows)?
            .write(&table)
            .map_err(resume_hint)?;
    }
    fs::remove_file(&journal_path)
        .with_context(|| format!("cannot remove {}", journal_path.display()))?;
    Ok(RunSummary {
        table,
        points: points.len(),
        resumed,
        failed,
        journal: journal_check,
    })
}

fn progress_bar(len: u64, show: bool) -> indicatif::ProgressBar {
    if !show {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points  {per_sec}  ETA {eta}")
    {
        bar.set_style(style);
    }
    bar
}

/// Where one journal line is: byte offset, length of its text (without the newline), and the
/// CRC-32 of its JSON (which tells two versions of a point apart without reading them again).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct LineSpan {
    offset: u64,
    len: u32,
    crc: u32,
}

/// What the journal holds for one point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    /// No trusted line.
    Empty,
    /// One trusted line (and perhaps exact repeats of it).
    Line(LineSpan),
    /// Trusted-looking lines with different rows: none is trusted.
    Conflict,
}

/// The verdict on one complete journal line.
enum Verdict {
    Trusted(usize, u32),
    Unchecked,
    Unreadable,
    BadChecksum,
    Foreign,
    Inconsistent,
}

/// Checks journal lines against the sweep they claim to belong to.
struct LineChecker<'a, M: SweepModel> {
    model: &'a M,
    sweep: &'a Sweep<M::Scenario>,
    fingerprint: &'a str,
    points: std::ops::Range<usize>,
    /// Cells per row: point, axes, the model's columns, status, message.
    width: usize,
    /// The model's cells of a failed point's row (NaN, written as empty text).
    failed_cells: Vec<String>,
    /// Check each line's rows against its point ([`LineChecker::consistent`]); without it,
    /// only the checksum, the fingerprint and the point's range are checked (enough for the
    /// lines this process wrote itself, after the resumed ones were checked in full).
    deep: bool,
}

impl<'a, M: SweepModel> LineChecker<'a, M> {
    fn new(
        model: &'a M,
        sweep: &'a Sweep<M::Scenario>,
        fingerprint: &'a str,
        points: std::ops::Range<usize>,
    ) -> Self {
        let columns = model.columns().len();
        Self {
            model,
            sweep,
            fingerprint,
            points,
            width: 1 + sweep.axes().len() + columns + 2,
            failed_cells: vec![format_float(f64::NAN); columns],
            deep: true,
        }
    }

    /// The same checker, checking rows (`deep`) or not.
    fn with_depth(&self, deep: bool) -> Self {
        Self {
            model: self.model,
            sweep: self.sweep,
            fingerprint: self.fingerprint,
            points: self.points.clone(),
            width: self.width,
            failed_cells: self.failed_cells.clone(),
            deep,
        }
    }

    fn judge(&self, line: &[u8]) -> Verdict {
        let Some((crc, json)) = split_checksum(line) else {
            return if line.first() == Some(&b'{')
                && serde_json::from_slice::<JournalEntry>(line).is_ok()
            {
                Verdict::Unchecked
            } else {
                Verdict::Unreadable
            };
        };
        if crc32fast::hash(json) != crc {
            return Verdict::BadChecksum;
        }
        let Ok(entry) = serde_json::from_slice::<JournalEntry>(json) else {
            return Verdict::Unreadable;
        };
        if entry.sweep != self.fingerprint {
            return Verdict::Foreign;
        }
        let in_range = self.points.contains(&entry.point);
        if in_range && (!self.deep || self.consistent(&entry)) {
            Verdict::Trusted(entry.point, crc)
        } else {
            Verdict::Inconsistent
        }
    }

    /// Whether `entry`'s rows are what this sweep's point can have produced: in this run's
    /// range, each row as wide as the header and framed by the point's index and axis values,
    /// one status and message for all rows; a failed point one row of NaN cells with a
    /// message; a run point the model's number of rows and no message.
    fn consistent(&self, entry: &JournalEntry) -> bool {
        let point = entry.point;
        if !self.points.contains(&point) || entry.rows.is_empty() {
            return false;
        }
        let index = point.to_string();
        let axes: Vec<String> = self
            .sweep
            .axis_values(point)
            .iter()
            .map(axis_text)
            .collect();
        let first = &entry.rows[0];
        let framed = |row: &Vec<String>| {
            row.len() == self.width
                && row[0] == index
                && row[1..=axes.len()] == axes[..]
                && row[self.width - 2..] == first[self.width - 2..]
        };
        if !entry.rows.iter().all(framed) {
            return false;
        }
        let (status, message) = (&first[self.width - 2], &first[self.width - 1]);
        match status.as_str() {
            "error" => {
                entry.rows.len() == 1
                    && !message.is_empty()
                    && first[1 + axes.len()..self.width - 2] == self.failed_cells[..]
            }
            "ok" => {
                let expected = match self.sweep.scenario_at(self.model, point) {
                    Ok(scenario) => self.model.expected_records(&scenario),
                    // A point whose axis values cannot be set is an error row.
                    Err(_) => return false,
                };
                message.is_empty() && expected.is_none_or(|n| n == entry.rows.len())
            }
            _ => false,
        }
    }
}

/// The checksum and JSON text of a line `XXXXXXXX<TAB>JSON`, if it has that form.
fn split_checksum(line: &[u8]) -> Option<(u32, &[u8])> {
    let (digits, rest) = (line.get(..8)?, line.get(8..)?);
    let json = rest.strip_prefix(b"\t")?;
    if !digits
        .iter()
        .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(b))
    {
        return None;
    }
    let crc = u32::from_str_radix(std::str::from_utf8(digits).ok()?, 16).ok()?;
    Some((crc, json))
}

/// For each point of the checker's range, what the journal holds for it, and the tally of
/// the lines. Only complete, checked lines count (see [`LineChecker::consistent`]); a point
/// whose lines disagree is a [`Slot::Conflict`]. Lines are read one at a time (memory does not
/// grow with the journal).
fn index_journal<M: SweepModel>(
    path: &Path,
    checker: &LineChecker<'_, M>,
) -> anyhow::Result<(Vec<Slot>, JournalCheck)> {
    let file = fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut reader = std::io::BufReader::new(file);
    let points = &checker.points;
    let mut slots = vec![Slot::Empty; points.len()];
    let mut check = JournalCheck::default();
    let (mut offset, mut buf) = (0u64, Vec::new());
    loop {
        buf.clear();
        let n = reader
            .read_until(b'\n', &mut buf)
            .with_context(|| format!("cannot read {}", path.display()))?;
        if n == 0 {
            break;
        }
        let start = offset;
        offset += n as u64;
        if buf.last() != Some(&b'\n') {
            check.torn += 1;
            break;
        }
        let line = &buf[..n - 1];
        match checker.judge(line) {
            Verdict::Trusted(point, crc) => {
                let len = u32::try_from(line.len()).context("journal line longer than 4 GB")?;
                let span = LineSpan {
                    offset: start,
                    len,
                    crc,
                };
                let slot = &mut slots[point - points.start];
                match *slot {
                    Slot::Empty => *slot = Slot::Line(span),
                    Slot::Line(seen) if (seen.len, seen.crc) == (len, crc) => {
                        check.duplicates += 1;
                    }
                    Slot::Line(_) => {
                        *slot = Slot::Conflict;
                        check.conflicting += 2;
                    }
                    Slot::Conflict => check.conflicting += 1,
                }
            }
            Verdict::Unchecked => check.unchecked += 1,
            Verdict::Unreadable => check.unreadable += 1,
            Verdict::BadChecksum => check.bad_checksum += 1,
            Verdict::Foreign => check.foreign += 1,
            Verdict::Inconsistent => check.inconsistent += 1,
        }
    }
    check.trusted = slots.iter().filter(|s| matches!(s, Slot::Line(_))).count();
    Ok((slots, check))
}

/// Rewrites the journal atomically with only its trusted lines, in point order.
fn compact_journal(path: &Path, slots: &[Slot]) -> anyhow::Result<()> {
    let mut reader = JournalReader::open(path)?;
    write_atomic(path, |w| {
        for slot in slots {
            if let Slot::Line(span) = slot {
                w.write_all(reader.line_at(*span)?)?;
                w.write_all(b"\n")?;
            }
        }
        Ok(())
    })
}

/// Reads journal lines back by their [`LineSpan`].
struct JournalReader {
    reader: std::io::BufReader<fs::File>,
    position: u64,
    path: PathBuf,
    buf: Vec<u8>,
}

impl JournalReader {
    fn open(path: &Path) -> anyhow::Result<Self> {
        let file =
            fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
        Ok(Self {
            reader: std::io::BufReader::new(file),
            position: 0,
            path: path.to_owned(),
            buf: Vec::new(),
        })
    }

    /// The text of the journal line at `span`, checked against its checksum again (the file
    /// may have changed since it was indexed).
    fn line_at(&mut self, span: LineSpan) -> anyhow::Result<&[u8]> {
        use std::io::{Read, Seek, SeekFrom};
        // Points mostly finish in order, so most lines follow the previous one: seek (which
        // empties the read buffer) only when they do not.
        if span.offset != self.position {
            self.reader.seek(SeekFrom::Start(span.offset))?;
        }
        self.buf.resize(span.len as usize + 1, 0);
        self.reader
            .read_exact(&mut self.buf)
            .with_context(|| format!("cannot read {}", self.path.display()))?;
        self.position = span.offset + u64::from(span.len) + 1;
        let line = &self.buf[..span.len as usize];
        let intact = split_checksum(line)
            .is_some_and(|(crc, json)| crc == span.crc && crc32fast::hash(json) == crc);
        ensure!(
            intact,
            "{}: a journal line changed while the sweep ran: run again with --resume",
            self.path.display()
        );
        Ok(line)
    }

    /// The rows of the journal line at `span`.
    fn rows_at(&mut self, span: LineSpan) -> anyhow::Result<Vec<Vec<String>>> {
        let path = self.path.clone();
        let line = self.line_at(span)?;
        let json = &line[9..];
        let entry: JournalEntry = serde_json::from_slice(json)
            .with_context(|| format!("{}: a journal line changed", path.display()))?;
        Ok(entry.rows)
    }
}
/// Whether `path` names a Parquet table (by its extension; anything else is CSV).
fn is_parquet(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

/// The rows of a table as text cells, read one at a time.
type Rows = Box<dyn Iterator<Item = anyhow::Result<Vec<String>>>>;

/// A table's header and a reader of its rows, CSV or Parquet by extension.
fn open_table(path: &Path) -> anyhow::Result<(Vec<String>, Rows)> {
    if is_parquet(path) {
        #[cfg(feature = "parquet")]
        return crate::output::parquet::parquet_rows(path);
        #[cfg(not(feature = "parquet"))]
        bail!(
            "{} is a Parquet table: reading it needs a build with the parquet feature \
             (cargo build --release --features parquet)",
            path.display()
        );
    }
    let mut reader =
        csv::Reader::from_path(path).with_context(|| format!("cannot read {}", path.display()))?;
    let header = reader
        .headers()
        .with_context(|| format!("cannot read {}", path.display()))?
        .iter()
        .map(str::to_owned)
        .collect();
    let shown = path.display().to_string();
    let rows = reader.into_records().map(move |r| {
        r.map(|rec| rec.iter().map(str::to_owned).collect())
            .with_context(|| format!("cannot read {shown}"))
    });
    Ok((header, Box::new(rows)))
}

/// The `point` cell of a sweep-table row.
fn point_of(row: &[String], path: &Path) -> anyhow::Result<usize> {
    row.first()
        .and_then(|p| p.parse().ok())
        .with_context(|| format!("{}: bad point index", path.display()))
}

/// Streams the rows of `shards` (already in order of their first point) to `emit`, checking
/// that the points run 0, 1, 2, … with neither gaps nor repeats; returns the number of points.
fn stream_shards(
    shards: &[&PathBuf],
    mut emit: impl FnMut(Vec<String>) -> anyhow::Result<()>,
) -> anyhow::Result<usize> {
    let mut next = 0;
    for input in shards {
        let (_, rows) = open_table(input)?;
        let mut current = None;
        for row in rows {
            let row = row?;
            let point = point_of(&row, input)?;
            // A point's rows (unshaped, shaped, …) are consecutive within its shard.
            if current != Some(point) {
                ensure!(
                    point >= next,
                    "point {point} appears in more than one shard (again in {})",
                    input.display()
                );
                ensure!(
                    point == next,
                    "points {next}..={} are missing: no shard holds them (the next one, \
                     {point}, is in {})",
                    point - 1,
                    input.display()
                );
                next = point + 1;
                current = Some(point);
            }
            emit(row)?;
        }
    }
    Ok(next)
}

/// What a shard run records beside its table (`NAME.csv.manifest.json`), so that `sweep
/// merge` can tell which sweep and which part a table is, and whether it changed since.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShardManifest {
    /// Always [`ShardManifest::FORMAT`].
    format: String,
    /// The sweep definition's fingerprint (as in the journal).
    fingerprint: String,
    /// K of K/N (1-based).
    shard: usize,
    /// N of K/N.
    shards: usize,
    /// The shard's points, `first_point..end_point` of `0..total_points`.
    first_point: usize,
    /// One past the shard's last point.
    end_point: usize,
    /// Points of the whole sweep.
    total_points: usize,
    /// Data rows of the table.
    rows: usize,
    /// Size of the table file, bytes.
    table_bytes: u64,
    /// CRC-32 (IEEE) of the table file, 8 hex digits.
    table_crc32: String,
}

impl ShardManifest {
    const FORMAT: &'static str = "cableride sweep shard manifest 1";

    /// The manifest of the shard table just written at `table`.
    fn describe(
        table: &Path,
        fingerprint: &str,
        (shard, shards): (usize, usize),
        points: &std::ops::Range<usize>,
        total_points: usize,
        rows: usize,
    ) -> anyhow::Result<Self> {
        let (table_bytes, crc) = file_checksum(table)?;
        Ok(Self {
            format: Self::FORMAT.into(),
            fingerprint: fingerprint.into(),
            shard,
            shards,
            first_point: points.start,
            end_point: points.end,
            total_points,
            rows,
            table_bytes,
            table_crc32: format!("{crc:08x}"),
        })
    }

    fn path_for(table: &Path) -> PathBuf {
        let name = table
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        table.with_file_name(format!("{name}.manifest.json"))
    }

    fn write(&self, table: &Path) -> anyhow::Result<()> {
        let path = Self::path_for(table);
        let text = serde_json::to_string_pretty(self)? + "\n";
        write_atomic(&path, |w| Ok(w.write_all(text.as_bytes())?))
    }

    /// Reads the manifest beside `table` and checks that the table is the one it describes.
    fn read_checked(table: &Path) -> anyhow::Result<Self> {
        let path = Self::path_for(table);
        let text = match fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => bail!(
                "{}: no shard manifest {} beside it (`sweep --shard K/N` writes one with each \
                 shard table; a table without one cannot be checked: run that shard again)",
                table.display(),
                path.display()
            ),
            Err(e) => bail!("cannot read {}: {e}", path.display()),
        };
        let manifest: Self = serde_json::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{} is not a shard manifest: {e}", path.display()))?;
        ensure!(
            manifest.format == Self::FORMAT,
            "{} is not a shard manifest (format {:?}, expected {:?})",
            path.display(),
            manifest.format,
            Self::FORMAT
        );
        let total = manifest.total_points;
        let (k, n) = (manifest.shard, manifest.shards);
        let expected = (n >= 1 && (1..=n).contains(&k))
            .then(|| Some((total.checked_mul(k - 1)? / n, total.checked_mul(k)? / n)))
            .flatten();
        ensure!(
            total <= cableride::sweep::MAX_SWEEP_POINTS
                && expected == Some((manifest.first_point, manifest.end_point)),
            "{}: shard {k}/{n} of {total} points cannot hold points {}..{}",
            path.display(),
            manifest.first_point,
            manifest.end_point
        );
        let (bytes, crc) = file_checksum(table)?;
        let crc = format!("{crc:08x}");
        ensure!(
            bytes == manifest.table_bytes && crc == manifest.table_crc32,
            "{} changed after its shard run wrote it: {bytes} bytes with CRC-32 {crc}, but its \
             manifest {} says {} bytes with CRC-32 {}; run shard {k}/{n} again",
            table.display(),
            path.display(),
            manifest.table_bytes,
            manifest.table_crc32
        );
        Ok(manifest)
    }
}

/// Size and CRC-32 of a file, read in blocks.
fn file_checksum(path: &Path) -> anyhow::Result<(u64, u32)> {
    use std::io::Read;
    let mut file =
        fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let (mut hasher, mut bytes, mut block) = (crc32fast::Hasher::new(), 0u64, vec![0u8; 1 << 16]);
    loop {
        let n = file
            .read(&mut block)
            .with_context(|| format!("cannot read {}", path.display()))?;
        if n == 0 {
            return Ok((bytes, hasher.finalize()));
        }
        hasher.update(&block[..n]);
        bytes += n as u64;
    }
}

/// Checks that `shards` (table and manifest) are every part of one sweep's split, each once;
/// returns the tables in point order.
fn order_shards<'a>(shards: &[(&'a PathBuf, ShardManifest)]) -> anyhow::Result<Vec<&'a PathBuf>> {
    let list = |tables: &[&PathBuf]| {
        tables
            .iter()
            .map(|t| t.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut sweeps: Vec<(&str, Vec<&PathBuf>)> = Vec::new();
    for (table, m) in shards {
        match sweeps.iter_mut().find(|(f, _)| *f == m.fingerprint) {
            Some((_, tables)) => tables.push(table),
            None => sweeps.push((&m.fingerprint, vec![table])),
        }
    }
    if sweeps.len() > 1 {
        let groups: Vec<String> = sweeps
            .iter()
            .map(|(f, tables)| format!("sweep {f}: {}", list(tables)))
            .collect();
        bail!(
            "the shards belong to {} different sweeps (another scenario, axes, shaper or \
             version): {}; merge the shards of one sweep only",
            sweeps.len(),
            groups.join("; ")
        );
    }
    let (first, m0) = &shards[0];
    for (table, m) in shards {
        ensure!(
            m.shards == m0.shards && m.total_points == m0.total_points,
            "{} is shard {}/{} of {} points but {} is shard {}/{} of {}: shards of one split only",
            table.display(),
            m.shard,
            m.shards,
            m.total_points,
            first.display(),
            m0.shard,
            m0.shards,
            m0.total_points
        );
    }
    let n = m0.shards;
    // A map, not a vector of N: N comes from a file and may be absurd.
    let mut by_k: std::collections::BTreeMap<usize, &PathBuf> = std::collections::BTreeMap::new();
    for (table, m) in shards {
        if let Some(earlier) = by_k.insert(m.shard, table) {
            bail!(
                "shard {}/{n} is given twice: {} and {}",
                m.shard,
                earlier.display(),
                table.display()
            );
        }
    }
    let missing_count = n - by_k.len();
    // Name the first few missing shards (all of them, usually).
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_k.contains_key(k))
        .take(12)
        .map(|k| format!("{k}/{n} ({})", table_name(Some((k, n)))))
        .collect();
    ensure!(
        missing_count == 0,
        "{missing_count} of the {n} shards of sweep {} {} missing: {}{}; give every shard 1..={n}",
        m0.fingerprint,
        if missing_count == 1 { "is" } else { "are" },
        missing.join(", "),
        if missing_count > missing.len() {
            ", …"
        } else {
            ""
        }
    );
    Ok(by_k.into_values().collect())
}

/// Joins shard tables (any order) into the table an unsharded run writes: same header, rows
/// ordered by `point`, each point exactly once, no gaps. Every shard's manifest must be
/// present and match its table, and the shards must be all N parts of one sweep (one
/// fingerprint), each once; otherwise the merge is refused, naming the shards at fault.
/// Inputs and output may each be CSV or Parquet (by extension; Parquet needs the `parquet`
/// feature), so Parquet shards merge into the same file `--format parquet` writes unsharded.
/// Each shard holds a contiguous run of points, so the shards are streamed one after the
/// other: memory does not grow with the table.
pub fn merge(inputs: &[PathBuf], out: &Path) -> anyhow::Result<usize> {
    ensure!(
        !inputs.is_empty(),
        "sweep merge needs at least one shard table"
    );
    #[cfg(not(feature = "parquet"))]
    ensure!(
        !is_parquet(out),
        "--out {}: writing Parquet needs a build with the parquet feature \
         (cargo build --release --features parquet)",
        out.display()
    );
    let mut manifests = Vec::with_capacity(inputs.len());
    for input in inputs {
        if is_parquet(input) && !cfg!(feature = "parquet") {
            // Say what is missing before the manifest check would.
            drop(open_table(input)?);
        }
        manifests.push((input, ShardManifest::read_checked(input)?));
    }
    let shards = order_shards(&manifests)?;
    let total_points = manifests[0].1.total_points;
    let mut header: Option<Vec<String>> = None;
    for input in &shards {
        let (h, _) = open_table(input)?;
        match &header {
            None => header = Some(h.clone()),
            Some(first) => ensure!(
                *first == h,
                "{} has different columns from {}",
                input.display(),
                shards[0].display()
            ),
        }
        ensure!(
            h.first().map(String::as_str) == Some("point"),
            "{} is not a sweep table (no point column)",
            input.display()
        );
    }
    let header = header.unwrap_or_default();
    let complete = |total: usize| {
        ensure!(
            total == total_points,
            "the shards hold points 0..{total} of the sweep's {total_points}"
        );
        Ok(total)
    };
    if is_parquet(out) {
        #[cfg(feature = "parquet")]
        {
            // Two passes: the column types, then the rows in batches.
            let mut types = crate::output::parquet::ColumnTypes::new(&header);
            stream_shards(&shards, |row| {
                types.observe(&row);
                Ok(())
            })?;
            let mut total = 0;
            crate::output::parquet::write_parquet_streaming(out, &types, |sink| {
                total = complete(stream_shards(&shards, |row| sink.push(row))?)?;
                Ok(())
            })?;
            return Ok(total);
        }
    }
    let mut total = 0;
    write_atomic(out, |w| {
        let mut csv = csv::Writer::from_writer(w);
        csv.write_record(&header)?;
        total = complete(stream_shards(&shards, |row| Ok(csv.write_record(&row)?))?)?;
        csv.flush()?;
        Ok(())
    })?;
    Ok(total)
}
#[cfg(test)]
mod tests {
    use super::*;

    /// Writes a CSV table the plain way, from rows in memory (the reference for the tables
    /// written from the journal).
    fn write_rows<'a>(
        path: &Path,
        header: &[String],
        rows: impl Iterator<Item = &'a Vec<String>>,
    ) -> anyhow::Result<()> {
        write_atomic(path, |w| {
            let mut csv = csv::Writer::from_writer(w);
            csv.write_record(header)?;
            for row in rows {
                csv.write_record(row)?;
            }
            csv.flush()?;
            Ok(())
        })
    }
    use cableride::Error;
    use cableride::sweep::Axis;

    /// Toy model: y = a·x², fails for x < 0; two rows per point (like unshaped + shaped).
    struct Toy;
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
                "a" => s.1 = v,
                _ => {
                    return Err(Error::UnknownKey {
                        key: key.into(),
                        reason: "the keys are x and a".into(),
                    });
                }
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

    fn sweep() -> Sweep<(f64, f64)> {
        let axes = vec![
            Axis::parse("x=-0.5:3:0.25").unwrap(),
            Axis::parse("a=1,7").unwrap(),
        ];
        Sweep::new(&Toy, (0.0, 1.0), axes).unwrap()
    }

    /// The journal line a run writes for point `p` of `s`, with fingerprint `fp`.
    fn line(s: &Sweep<(f64, f64)>, p: usize, fp: &str) -> String {
        encode_journal_line(fp, p, &point_rows(&Toy, &s.run_point(&Toy, p)))
    }

    fn options(dir: &Path, threads: usize) -> RunOptions {
        RunOptions {
            out_dir: dir.to_owned(),
            threads: Some(threads),
            resume: false,
            shard: None,
            progress: false,
            format: TableFormat::Csv,
        }
    }

    #[test]
    fn identical_tables_with_one_and_two_threads() {
        let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let s = sweep();
        let a = run_to_disk(&Toy, &s, "toy", &options(d1.path(), 1)).unwrap();
        let b = run_to_disk(&Toy, &s, "toy", &options(d2.path(), 2)).unwrap();
        assert_eq!(fs::read(&a.table).unwrap(), fs::read(&b.table).unwrap());
        assert_eq!(a.points, 30);
        assert_eq!(a.failed, 4, "x = -0.5 and -0.25, for both a");
        let text = fs::read_to_string(&a.table).unwrap();
        assert!(text.starts_with("point,x,a,run,y_m,status,message\n"));
        assert_eq!(text.lines().count(), 1 + 26 * 2 + 4);
        assert!(!d1.path().join("sweep.journal.jsonl").exists());
    }

    #[test]
    fn table_from_the_journal_equals_the_table_from_memory() {
        // The final table is read back from the journal; it must be what formatting the
        // engine's in-memory results in point order gives.
        let dir = tempfile::tempdir().unwrap();
        let s = sweep();
        let out = run_to_disk(&Toy, &s, "toy", &options(dir.path(), 2)).unwrap();
        let rows: Vec<Vec<String>> = s
            .run(&Toy, 0..s.len(), |_| false, |_| {})
            .iter()
            .flat_map(|r| point_rows(&Toy, r))
            .collect();
        let expected = dir.path().join("expected.csv");
        write_rows(&expected, &header(&Toy, &s), rows.iter()).unwrap();
        assert_eq!(fs::read(&out.table).unwrap(), fs::read(&expected).unwrap());
        assert!(!dir.path().join("sweep.journal.jsonl").exists());
    }

    #[test]
    fn resume_after_interruption_gives_the_same_table() {
        let full = tempfile::tempdir().unwrap();
        let s = sweep();
        let reference = run_to_disk(&Toy, &s, "toy", &options(full.path(), 2)).unwrap();

        // Simulate a run killed part-way: a journal with some points and a torn last line.
        let part = tempfile::tempdir().unwrap();
        let journal = part.path().join("sweep.journal.jsonl");
        let mut text = String::new();
        for p in [3usize, 0, 17, 8] {
            text += &line(&s, p, "toy");
        }
        text += &line(&s, 5, "toy")[..30];
        fs::write(&journal, text).unwrap();

        let fresh = run_to_disk(&Toy, &s, "toy", &options(part.path(), 2));
        assert!(fresh.unwrap_err().to_string().contains("--resume"));
        let mut opts = options(part.path(), 2);
        opts.resume = true;
        let resumed = run_to_disk(&Toy, &s, "toy", &opts).unwrap();
        assert_eq!(resumed.resumed, 4);
        assert_eq!(resumed.journal.torn, 1);
        assert_eq!(
            fs::read(&resumed.table).unwrap(),
            fs::read(&reference.table).unwrap()
        );
    }

    /// A resumed journal with every point done, corrupted by `corrupt`: the run must give
    /// the reference table (recovering the damaged points by re-computing them), or refuse.
    fn resume_corrupted(corrupt: impl Fn(String) -> String) -> anyhow::Result<RunSummary> {
        let s = sweep();
        let dir = tempfile::tempdir().unwrap();
        let journal: String = (0..s.len()).map(|p| line(&s, p, "toy")).collect();
        fs::write(dir.path().join("sweep.journal.jsonl"), corrupt(journal)).unwrap();
        let mut opts = options(dir.path(), 2);
        opts.resume = true;
        let result = run_to_disk(&Toy, &s, "toy", &opts);
        if let Ok(summary) = &result {
            let reference = tempfile::tempdir().unwrap();
            let expected = run_to_disk(&Toy, &s, "toy", &options(reference.path(), 1)).unwrap();
            assert_eq!(
                fs::read(&summary.table).unwrap(),
                fs::read(&expected.table).unwrap(),
                "a corrupted journal gave a wrong table"
            );
        }
        result
    }

    /// Replaces the `n`-th line of a journal.
    fn edit_line(journal: &str, n: usize, edit: impl Fn(&str) -> String) -> String {
        journal
            .lines()
            .enumerate()
            .map(|(i, l)| if i == n { edit(l) } else { l.to_owned() } + "\n")
            .collect()
    }

    /// The same line with its checksum made valid again: what a bug in the writer (rather
    /// than a damaged disk) could produce; the consistency checks must catch it.
    fn rechecksum(l: &str) -> String {
        let json = &l[9..];
        format!("{:08x}\t{json}", crc32fast::hash(json.as_bytes()))
    }

    #[test]
    fn every_corruption_class_is_recomputed_or_refused() {
        let s = sweep();
        // Line 7 holds point 7: x = 0.25, a = 7, rows y = 0.4375 and 0.4375 / 3. A flipped
        // bit: '3' (0x33) ^ 0x04 = '7'.
        type Corrupt = Box<dyn Fn(String) -> String>;
        let cases: Vec<(&str, Corrupt, JournalCheck)> = vec![
            (
                "a flipped bit in a cell",
                Box::new(|j| edit_line(&j, 7, |l| l.replacen("0.4375", "0.4775", 1))),
                JournalCheck {
                    bad_checksum: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "a changed digit",
                Box::new(|j| edit_line(&j, 7, |l| l.replacen("\"0.25\"", "\"0.35\"", 1))),
                JournalCheck {
                    bad_checksum: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "an altered point field",
                Box::new(|j| edit_line(&j, 7, |l| l.replacen("\"point\":7", "\"point\":8", 1))),
                JournalCheck {
                    bad_checksum: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "an altered point field, checksum redone",
                Box::new(|j| {
                    edit_line(&j, 7, |l| {
                        rechecksum(&l.replacen("\"point\":7", "\"point\":9", 1))
                    })
                }),
                JournalCheck {
                    inconsistent: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "rows emptied",
                Box::new(|j| {
                    edit_line(&j, 7, |l| {
                        let cut = l.find("\"rows\":").unwrap();
                        l[..cut].to_owned() + "\"rows\":[]}"
                    })
                }),
                JournalCheck {
                    bad_checksum: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "rows emptied, checksum redone",
                Box::new(|j| {
                    edit_line(&j, 7, |l| {
                        let cut = l.find("\"rows\":").unwrap();
                        rechecksum(&(l[..cut].to_owned() + "\"rows\":[]}"))
                    })
                }),
                JournalCheck {
                    inconsistent: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "a row dropped, checksum redone",
                Box::new(|j| {
                    edit_line(&j, 7, |l| {
                        let cut = l.find("],[").unwrap();
                        rechecksum(&(l[..=cut].to_owned() + "]}"))
                    })
                }),
                JournalCheck {
                    inconsistent: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "truncated mid-line",
                Box::new(|j| j[..j.len() - 40].to_owned()),
                JournalCheck {
                    torn: 1,
                    ..JournalCheck::default()
                },
            ),
            (
                "appended garbage",
                Box::new(|j| j + "\u{0}\u{7f}garbage\n{\"sweep\":\n"),
                JournalCheck {
                    unreadable: 2,
                    ..JournalCheck::default()
                },
            ),
            (
                "duplicated lines",
                Box::new(|j| {
                    let lines: Vec<&str> = j.lines().collect();
                    j.clone() + lines[3] + "\n" + lines[12] + "\n"
                }),
                JournalCheck {
                    duplicates: 2,
                    ..JournalCheck::default()
                },
            ),
            (
                "a point stored twice with different rows",
                Box::new(|j| {
                    let l = j.lines().nth(7).unwrap();
                    j.clone() + &rechecksum(&l.replacen("0.4375", "0.4775", 1)) + "\n"
                }),
                JournalCheck {
                    conflicting: 2,
                    ..JournalCheck::default()
                },
            ),
            (
                "lines from another sweep",
                Box::new(move |j| j + &line(&sweep(), 4, "other") + &line(&sweep(), 5, "other")),
                JournalCheck {
                    foreign: 2,
                    ..JournalCheck::default()
                },
            ),
            (
                "lines of the older format without checksums",
                Box::new(|j| edit_line(&j, 2, |l| l[9..].to_owned())),
                JournalCheck {
                    unchecked: 1,
                    ..JournalCheck::default()
                },
            ),
        ];
        for (name, corrupt, mut expected) in cases {
            let summary = resume_corrupted(corrupt).unwrap_or_else(|e| panic!("{name}: {e}"));
            // Each case damages one point's line, except those that add lines beside the
            // intact ones (repeats, another sweep's lines, garbage).
            let intact = expected.duplicates + expected.foreign + expected.unreadable > 0;
            expected.trusted = s.len() - usize::from(!intact);
            assert_eq!(summary.journal, expected, "{name}");
            assert_eq!(summary.resumed, expected.trusted, "{name}");
        }
        // A journal of another sweep entirely is refused, not taken for this one's.
        let e = resume_corrupted(|_| (0..30).map(|p| line(&sweep(), p, "other")).collect())
            .unwrap_err();
        assert!(e.to_string().contains("different sweep"), "{e}");
    }

    #[test]
    fn journal_checksums_are_the_standard_crc32() {
        // The published check value of CRC-32 (IEEE 802.3: reflected, init and xorout
        // 0xFFFFFFFF) over the ASCII digits "123456789" is 0xCBF43926 (Greg Cook's "Catalogue
        // of parametrised CRC algorithms", entry CRC-32/ISO-HDLC). Pinned so that journals
        // written by one build stay readable by the next.
        assert_eq!(crc32fast::hash(b"123456789"), 0xcbf4_3926);
        let line = encode_journal_line("fp", 3, &[vec!["3".into(), "x".into()]]);
        let json = r#"{"sweep":"fp","point":3,"rows":[["3","x"]]}"#;
        assert_eq!(
            line,
            format!("{:08x}\t{json}\n", crc32fast::hash(json.as_bytes()))
        );
        assert_eq!(
            split_checksum(line.trim_end().as_bytes()),
            Some((crc32fast::hash(json.as_bytes()), json.as_bytes()))
        );
        for bad in [
            "",
            "cbf43926",
            "CBF43926\t{}",
            "cbf4392g\t{}",
            "cbf43926 {}",
        ] {
            assert_eq!(split_checksum(bad.as_bytes()), None, "{bad:?}");
        }
    }

    #[test]
    fn resume_refuses_another_sweeps_journal() {
        let dir = tempfile::tempdir().unwrap();
        let s = sweep();
        fs::write(dir.path().join("sweep.journal.jsonl"), line(&s, 1, "other")).unwrap();
        let mut opts = options(dir.path(), 1);
        opts.resume = true;
        let err = run_to_disk(&Toy, &s, "toy", &opts).unwrap_err();
        assert!(err.to_string().contains("different sweep"));
    }

    #[test]
    fn merged_shards_equal_the_unsharded_table() {
        let dir = tempfile::tempdir().unwrap();
        let s = sweep();
        let whole = run_to_disk(&Toy, &s, "toy", &options(dir.path(), 2)).unwrap();
        let mut shards = Vec::new();
        for k in [3, 1, 2] {
            let mut o = options(dir.path(), 1);
            o.shard = Some((k, 3));
            shards.push(run_to_disk(&Toy, &s, "toy", &o).unwrap().table);
        }
        let merged = dir.path().join("merged.csv");
        assert_eq!(merge(&shards, &merged).unwrap(), 30);
        assert_eq!(fs::read(&merged).unwrap(), fs::read(&whole.table).unwrap());
        // A missing shard is an error, not a silently short table.
        // shards = [3/3, 1/3, 2/3]: leaving out the last, the first, the middle one.
        for (given, missing) in [([1, 2], "3/3"), ([0, 2], "1/3"), ([0, 1], "2/3")] {
            let out = dir.path().join("short.csv");
            let subset = [shards[given[0]].clone(), shards[given[1]].clone()];
            let err = merge(&subset, &out).unwrap_err().to_string();
            assert!(err.contains("1 of the 3 shards"), "{err}");
            assert!(err.contains(missing), "{err}");
            assert!(!out.exists());
        }
        let dup = merge(
            &[shards[0].clone(), shards[0].clone()],
            &dir.path().join("d.csv"),
        );
        assert!(dup.unwrap_err().to_string().contains("given twice"));
    }

    #[cfg(feature = "parquet")]
    #[test]
    fn parquet_table_holds_the_csv_values_typed() {
        use arrow_array::{Array, Float64Array, StringArray, UInt64Array};
        use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
        let dir = tempfile::tempdir().unwrap();
        let s = sweep();
        let csv = run_to_disk(&Toy, &s, "toy", &options(dir.path(), 2)).unwrap();
        let mut o = options(dir.path(), 2);
        o.format = TableFormat::Parquet;
        let pq = run_to_disk(&Toy, &s, "toy", &o).unwrap();
        assert!(pq.table.extension().is_some_and(|e| e == "parquet"));
        let file = fs::File::open(&pq.table).unwrap();
        let batches: Vec<_> = ParquetRecordBatchReaderBuilder::try_new(file)
            .unwrap()
            .build()
            .unwrap()
            .collect::<Result<_, _>>()
            .unwrap();
        let text = fs::read_to_string(&csv.table).unwrap();
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let records: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
        let rows: usize = batches.iter().map(arrow_array::RecordBatch::num_rows).sum();
        assert_eq!(rows, records.len());
        let b = &batches[0];
        let point = b.column(0).as_any().downcast_ref::<UInt64Array>().unwrap();
        let y = b.column(4).as_any().downcast_ref::<Float64Array>().unwrap();
        let status = b.column(5).as_any().downcast_ref::<StringArray>().unwrap();
        for (i, rec) in records.iter().enumerate().take(b.num_rows()) {
            assert_eq!(point.value(i).to_string(), &rec[0]);
            if rec[4].is_empty() {
                assert!(y.is_null(i), "row {i}: empty CSV cell must be null");
            } else {
                assert_eq!(
                    y.value(i).to_bits(),
                    rec[4].parse::<f64>().unwrap().to_bits()
                );
            }
            assert_eq!(status.value(i), &rec[5]);
        }
    }

    #[cfg(feature = "parquet")]
    #[test]
    fn parquet_shards_merge_into_the_unsharded_parquet_and_csv_tables() {
        let dir = tempfile::tempdir().unwrap();
        let s = sweep();
        let mut o = options(dir.path(), 2);
        o.format = TableFormat::Parquet;
        let whole = run_to_disk(&Toy, &s, "toy", &o).unwrap();
        let whole_csv = run_to_disk(&Toy, &s, "toy", &options(dir.path(), 2)).unwrap();
        let mut shards = Vec::new();
        for k in [2, 1] {
            let mut o = options(dir.path(), 1);
            o.format = TableFormat::Parquet;
            o.shard = Some((k, 2));
            shards.push(run_to_disk(&Toy, &s, "toy", &o).unwrap().table);
        }
        // Parquet → Parquet: the same cells (and types) as the unsharded Parquet table.
        let merged = dir.path().join("merged.parquet");
        assert_eq!(merge(&shards, &merged).unwrap(), 30);
        assert_eq!(
            crate::output::parquet::read_parquet(&merged).unwrap(),
            crate::output::parquet::read_parquet(&whole.table).unwrap()
        );
        // Parquet → CSV: byte for byte the unsharded CSV table.
        let merged_csv = dir.path().join("merged.csv");
        merge(&shards, &merged_csv).unwrap();
        assert_eq!(
            fs::read(&merged_csv).unwrap(),
            fs::read(&whole_csv.table).unwrap()
        );
    }

    #[cfg(not(feature = "parquet"))]
    #[test]
    fn parquet_merge_without_the_feature_says_so() {
        let dir = tempfile::tempdir().unwrap();
        let shard = dir.path().join("sweep-shard-1-of-1.parquet");
        fs::write(&shard, b"PAR1").unwrap();
        let err = merge(&[shard], &dir.path().join("m.csv")).unwrap_err();
        assert!(err.to_string().contains("parquet feature"), "{err}");
        let csv = run_to_disk(&Toy, &sweep(), "toy", &options(dir.path(), 1)).unwrap();
        let out = dir.path().join("m.parquet");
        let err = merge(&[csv.table], &out).unwrap_err();
        assert!(err.to_string().contains("parquet feature"), "{err}");
        assert!(!out.exists());
    }
}
