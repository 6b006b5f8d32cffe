//! Running a sweep to disk: a journal of finished points (so an interrupted sweep keeps its
//! work and `--resume` continues it), a progress bar, the final table written atomically, and
//! merging of shard tables.
//!
//! Files in the output directory, for a table named `NAME` (`sweep` or
//! `sweep-shard-K-of-N`):
//! - `NAME.journal.jsonl`: one JSON line per finished point, appended and flushed as points
//!   finish. A line torn by a kill is ignored on resume (that point simply runs again).
//! - `NAME.csv` (or `.parquet`): the final table, written atomically from the journal in point
//!   order when every point is done; the journal is then removed. Finished rows are not kept
//!   in memory, so a sweep of millions of points needs only a small index (16 bytes per point).
//!
//! Table columns: `point` (index in the full sweep), one per axis (named by its key), the
//! model's columns, `status` (`ok`/`error`) and `message`. Cells are stored in the journal as
//! the exact CSV text, so a resumed sweep yields byte-identical output.

use crate::output::atomic::write_atomic;
use crate::output::table::format_float;
use anyhow::{Context, bail, ensure};
use cableride::sweep::{AxisValue, Cell, PointResult, Sweep, SweepModel};
use serde::{Deserialize, Serialize};
use std::fs::{self, OpenOptions};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// One journal line: a finished point's rows as CSV cell text.
#[derive(Debug, Serialize, Deserialize)]
struct JournalEntry {
    /// Fingerprint of the sweep definition, so a journal of another sweep is not resumed.
    sweep: String,
    point: usize,
    rows: Vec<Vec<String>>,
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
/// 16 bytes of index per point), and the table is written from it in point order (Parquet in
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
    let table = options
        .out_dir
        .join(format!("{name}.{}", options.format.extension()));
    let journal_path = options.out_dir.join(format!("{name}.journal.jsonl"));
    let points = sweep.shard_points(k, n);

    let mut resumed = 0;
    let mut done = vec![false; points.len()];
    if journal_path.exists() {
        if !options.resume {
            bail!(
                "{} holds an interrupted sweep: pass --resume to continue it, or remove it",
                journal_path.display()
            );
        }
        for (d, line) in done
            .iter_mut()
            .zip(index_journal(&journal_path, fingerprint, &points)?)
        {
            *d = line.is_some();
            resumed += usize::from(*d);
        }
        terminate_torn_line(&journal_path)?;
    }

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
                let entry = JournalEntry {
                    sweep: fingerprint.to_owned(),
                    point: r.point,
                    rows: point_rows(model, &r),
                };
                // One write of one whole line per point: a kill can only tear the last line.
                let mut line = serde_json::to_string(&entry).unwrap_or_default();
                line.push('\n');
                let mut file = journal
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                if let Err(e) = file.write_all(line.as_bytes()).and_then(|()| file.flush()) {
                    write_error
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner)
                        .get_or_insert(anyhow::Error::new(e).context("writing the sweep journal"));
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

    let index = index_journal(&journal_path, fingerprint, &points)?;
    let missing = index.iter().filter(|l| l.is_none()).count();
    ensure!(
        missing == 0,
        "{}: {missing} of {} points are missing after the run",
        journal_path.display(),
        points.len()
    );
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
    match options.format {
        TableFormat::Csv => write_atomic(&table, |w| {
            let mut csv = csv::Writer::from_writer(w);
            csv.write_record(&header)?;
            for &line in index.iter().flatten() {
                let rows = reader.rows_at(line)?;
                count_failed(&rows);
                for row in &rows {
                    csv.write_record(row)?;
                }
            }
            csv.flush()?;
            Ok(())
        })?,
        #[cfg(feature = "parquet")]
        TableFormat::Parquet => {
            // Two passes over the journal: the column types, then the rows in batches.
            let mut types = crate::output::parquet::ColumnTypes::new(&header);
            for &line in index.iter().flatten() {
                for row in reader.rows_at(line)? {
                    types.observe(&row);
                }
            }
            crate::output::parquet::write_parquet_streaming(&table, &types, |sink| {
                for &line in index.iter().flatten() {
                    let rows = reader.rows_at(line)?;
                    count_failed(&rows);
                    for row in rows {
                        sink.push(row)?;
                    }
                }
                Ok(())
            })?;
        }
        #[cfg(not(feature = "parquet"))]
        TableFormat::Parquet => bail!("this build has no parquet support"),
    }
    fs::remove_file(&journal_path)
        .with_context(|| format!("cannot remove {}", journal_path.display()))?;
    Ok(RunSummary {
        table,
        points: points.len(),
        resumed,
        failed,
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

/// Where one journal line is: byte offset and length (without its newline).
type LineSpan = (u64, u32);

/// For each point of `points`, the journal line that holds it (the last one, if several), or
/// None. Only complete lines count: a line torn by a kill (no newline, or not valid JSON) is
/// skipped and its point runs again. Errors if the journal belongs to another sweep.
fn index_journal(
    path: &Path,
    fingerprint: &str,
    points: &std::ops::Range<usize>,
) -> anyhow::Result<Vec<Option<LineSpan>>> {
    let file = fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut reader = std::io::BufReader::new(file);
    let mut index = vec![None; points.len()];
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
            break; // a torn last line
        }
        let Ok(entry) = serde_json::from_slice::<JournalEntry>(&buf[..n - 1]) else {
            continue;
        };
        ensure!(
            entry.sweep == fingerprint,
            "{} belongs to a different sweep definition; remove it to start afresh",
            path.display()
        );
        if points.contains(&entry.point) {
            let len = u32::try_from(n - 1).context("journal line longer than 4 GB")?;
            index[entry.point - points.start] = Some((start, len));
        }
    }
    Ok(index)
}

/// Ends a journal whose last line was torn by a kill with a newline, so that lines appended
/// on resume start on their own line (the torn text stays an unparsable line of its own).
fn terminate_torn_line(path: &Path) -> anyhow::Result<()> {
    use std::io::{Read, Seek, SeekFrom};
    let mut file = OpenOptions::new()
        .read(true)
        .append(true)
        .open(path)
        .with_context(|| format!("cannot open {}", path.display()))?;
    let len = file.metadata()?.len();
    if len == 0 {
        return Ok(());
    }
    let mut last = [0u8];
    file.seek(SeekFrom::Start(len - 1))?;
    file.read_exact(&mut last)?;
    if last[0] != b'\n' {
        file.write_all(b"\n")
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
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

    /// The rows of the journal line at `span`.
    fn rows_at(&mut self, (offset, len): LineSpan) -> anyhow::Result<Vec<Vec<String>>> {
        use std::io::{Read, Seek, SeekFrom};
        // Points mostly finish in order, so most lines follow the previous one: seek (which
        // empties the read buffer) only when they do not.
        if offset != self.position {
            self.reader.seek(SeekFrom::Start(offset))?;
        }
        self.buf.resize(len as usize + 1, 0);
        self.reader
            .read_exact(&mut self.buf)
            .with_context(|| format!("cannot read {}", self.path.display()))?;
        self.position = offset + u64::from(len) + 1;
        let entry: JournalEntry = serde_json::from_slice(&self.buf[..len as usize])
            .with_context(|| format!("{}: a journal line changed", self.path.display()))?;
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

/// Joins shard tables (any order) into the table an unsharded run writes: same header, rows
/// ordered by `point`, each point exactly once, no gaps. Inputs and output may each be CSV
/// or Parquet (by extension; Parquet needs the `parquet` feature), so Parquet shards merge
/// into the same file `--format parquet` writes unsharded. Each shard holds a contiguous run
/// of points, so the shards are ordered by their first point and streamed one after the other:
/// memory does not grow with the table.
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
    let mut header: Option<Vec<String>> = None;
    let mut shards = Vec::with_capacity(inputs.len());
    for input in inputs {
        let (h, mut rows) = open_table(input)?;
        match &header {
            None => header = Some(h.clone()),
            Some(first) => ensure!(
                *first == h,
                "{} has different columns from {}",
                input.display(),
                inputs[0].display()
            ),
        }
        ensure!(
            h.first().map(String::as_str) == Some("point"),
            "{} is not a sweep table (no point column)",
            input.display()
        );
        let first_point = match rows.next() {
            Some(row) => Some(point_of(&row?, input)?),
            None => None,
        };
        shards.push((first_point, input));
    }
    shards.sort_by_key(|&(first, _)| first);
    // The same shard given twice (or two shards starting alike): say so before any gap is
    // reported. Other overlaps are caught while streaming.
    for pair in shards.windows(2) {
        if let ((Some(a), first), (Some(b), again)) = (pair[0], pair[1]) {
            ensure!(
                a != b,
                "point {a} appears in more than one shard ({} and {})",
                first.display(),
                again.display()
            );
        }
    }
    let shards: Vec<&PathBuf> = shards.into_iter().map(|(_, p)| p).collect();
    let header = header.unwrap_or_default();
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
                total = stream_shards(&shards, |row| sink.push(row))?;
                Ok(())
            })?;
            return Ok(total);
        }
    }
    let mut total = 0;
    write_atomic(out, |w| {
        let mut csv = csv::Writer::from_writer(w);
        csv.write_record(&header)?;
        total = stream_shards(&shards, |row| Ok(csv.write_record(&row)?))?;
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
    }

    fn sweep() -> Sweep<(f64, f64)> {
        let axes = vec![
            Axis::parse("x=-0.5:3:0.25").unwrap(),
            Axis::parse("a=1,7").unwrap(),
        ];
        Sweep::new(&Toy, (0.0, 1.0), axes).unwrap()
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
            let r = s.run_point(&Toy, p);
            let entry = JournalEntry {
                sweep: "toy".into(),
                point: p,
                rows: point_rows(&Toy, &r),
            };
            text += &serde_json::to_string(&entry).unwrap();
            text.push('\n');
        }
        text += "{\"sweep\":\"toy\",\"point\":5,\"ro";
        fs::write(&journal, text).unwrap();

        let fresh = run_to_disk(&Toy, &s, "toy", &options(part.path(), 2));
        assert!(fresh.unwrap_err().to_string().contains("--resume"));
        let mut opts = options(part.path(), 2);
        opts.resume = true;
        let resumed = run_to_disk(&Toy, &s, "toy", &opts).unwrap();
        assert_eq!(resumed.resumed, 4);
        assert_eq!(
            fs::read(&resumed.table).unwrap(),
            fs::read(&reference.table).unwrap()
        );
    }

    #[test]
    fn resume_refuses_another_sweeps_journal() {
        let dir = tempfile::tempdir().unwrap();
        let s = sweep();
        let r = s.run_point(&Toy, 1);
        let entry = JournalEntry {
            sweep: "other".into(),
            point: 1,
            rows: point_rows(&Toy, &r),
        };
        fs::write(
            dir.path().join("sweep.journal.jsonl"),
            serde_json::to_string(&entry).unwrap() + "\n",
        )
        .unwrap();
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
        let err = merge(&shards[..2], &dir.path().join("short.csv")).unwrap_err();
        assert!(err.to_string().contains("missing"), "{err}");
        let dup = merge(
            &[shards[0].clone(), shards[0].clone()],
            &dir.path().join("d.csv"),
        );
        assert!(dup.unwrap_err().to_string().contains("more than one shard"));
        // Without the first shard the table would not start at point 0.
        let late = merge(&shards[..1], &dir.path().join("late.csv")).unwrap_err();
        assert!(
            late.to_string().contains("points 0..=19 are missing"),
            "{late}"
        );
        assert!(!dir.path().join("late.csv").exists());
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
