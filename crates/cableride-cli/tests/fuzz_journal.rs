//! Fuzz target `journal`: a resumed sweep reads a journal that may be anything. Whatever its
//! bytes, `run_to_disk --resume` must either write the table an uninterrupted run writes,
//! byte for byte, or fail with an error: never panic, hang, or write a different table.
//!
//! The sweep is a toy model (y = a·x², two rows per point, an error row for x < 0) so that an
//! input runs in about a millisecond; the journal code it exercises is the real one. Seed
//! corpus: `fuzz/corpus/journal/` (`cargo test -p cableride-cli --test fuzz_journal --
//! --ignored` rewrites its generated entries). See `data_fuzz` for the settings.

mod data_fuzz;

use data_fuzz::Toy;

use cableride::sweep::{Axis, Cell, Sweep};
use cableride_cli::output::sweep_journal::{
    RunOptions, TableFormat, encode_journal_line, run_to_disk,
};
use std::path::Path;
use std::sync::Arc;

const FINGERPRINT: &str = "fuzz-toy-sweep";

fn sweep() -> Sweep<(f64, f64)> {
    let axes = vec![
        Axis::parse("x=-0.5:2:0.25").unwrap(),
        Axis::parse("a=1,7").unwrap(),
    ];
    Sweep::new(&Toy, (0.0, 1.0), axes).unwrap()
}

fn options(dir: &Path, resume: bool) -> RunOptions {
    RunOptions {
        out_dir: dir.to_owned(),
        threads: None,
        resume,
        shard: None,
        progress: false,
        format: TableFormat::Csv,
    }
}

fn reference_table() -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let summary = run_to_disk(&Toy, &sweep(), FINGERPRINT, &options(dir.path(), false)).unwrap();
    std::fs::read(summary.table).unwrap()
}

/// Resumes from `journal`; Ok when the outcome is allowed (the reference table or an error).
fn check(reference: &[u8], journal: &[u8]) -> Result<(), String> {
    let dir = data_fuzz::scratch_dir();
    std::fs::write(dir.path().join("sweep.journal.jsonl"), journal).unwrap();
    match run_to_disk(&Toy, &sweep(), FINGERPRINT, &options(dir.path(), true)) {
        Ok(summary) => {
            let table = std::fs::read(&summary.table).map_err(|e| e.to_string())?;
            if table != reference {
                return Err(format!(
                    "a wrong table with success:\n{}",
                    String::from_utf8_lossy(&table)
                ));
            }
            if summary.resumed > summary.points {
                return Err(format!("{} resumed of {}", summary.resumed, summary.points));
            }
        }
        Err(e) => {
            if dir.path().join("sweep.csv").exists() {
                return Err(format!("failed ({e}) but wrote a table"));
            }
        }
    }
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-") || Path::new(n).extension().is_some_and(|e| e == "lock"))
        .collect();
    if left.is_empty() {
        Ok(())
    } else {
        Err(format!("left {left:?}"))
    }
}

#[test]
fn fuzz_journal() {
    let reference = Arc::new(reference_table());
    data_fuzz::fuzz("journal", move |input| check(&reference, input));
}

/// Writes the generated seed entries of the corpus (the hand-made ones stay).
#[test]
#[ignore = "rewrites fuzz/corpus/journal/: run by hand after a journal format change"]
fn write_seed_corpus() {
    let s = sweep();
    let line = |p: usize, fp: &str| {
        let r = s.run_point(&Toy, p);
        let rows: Vec<Vec<String>> = r
            .cells(&Toy)
            .iter()
            .map(|cells| {
                let mut row = vec![p.to_string()];
                row.extend(r.axis_values.iter().map(|v| match v {
                    cableride::sweep::AxisValue::Number(x) => format!("{x:?}"),
                    cableride::sweep::AxisValue::Text(t) => t.clone(),
                }));
                row.extend(cells.iter().map(|c| match c {
                    Cell::Number(x) if x.is_nan() => String::new(),
                    Cell::Number(x) => format!("{x:?}"),
                    Cell::Text(t) => t.clone(),
                }));
                row.push(r.status().as_str().into());
                row.push(r.message());
                row
            })
            .collect();
        encode_journal_line(fp, p, &rows)
    };
    let all: String = (0..s.len()).map(|p| line(p, FINGERPRINT)).collect();
    let half: String = (0..s.len())
        .step_by(2)
        .map(|p| line(p, FINGERPRINT))
        .collect();
    let torn = format!("{half}{}", &line(1, FINGERPRINT)[..40]);
    let foreign: String = (0..4).map(|p| line(p, "another-sweep")).collect();
    let old: String = all.lines().map(|l| l[9..].to_owned() + "\n").collect();
    let repeated = format!(
        "{all}{}",
        all.lines()
            .take(5)
            .map(|l| l.to_owned() + "\n")
            .collect::<String>()
    );
    let dir = data_fuzz::corpus_dir("journal");
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in [
        ("complete.jsonl", all.clone()),
        ("every-other-point.jsonl", half),
        ("torn-last-line.jsonl", torn),
        ("another-sweep.jsonl", foreign.clone()),
        ("mixed-with-another-sweep.jsonl", format!("{all}{foreign}")),
        ("older-format-without-checksums.jsonl", old),
        ("repeated-lines.jsonl", repeated),
        ("empty.jsonl", String::new()),
    ] {
        std::fs::write(dir.join(name), text).unwrap();
    }
}
