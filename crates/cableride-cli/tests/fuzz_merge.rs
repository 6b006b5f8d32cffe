//! Fuzz target `merge`: `sweep merge` reads shard tables and their manifests that may be
//! anything. Whatever their bytes, it must either write the table an unsharded run writes,
//! byte for byte, or fail with an error and write nothing: never panic, hang, or merge a
//! short, mixed or altered table.
//!
//! An input is a bundle of files, each introduced by a line `=== NAME` (the rest up to the
//! next such line is the file's bytes); the files named `*.csv` are the shards given to
//! merge, in bundle order. The shards are those of a toy sweep (y = a·x², two rows per point,
//! an error row for x < 0) split in three. Seed corpus: `fuzz/corpus/merge/` (`cargo test -p
//! cableride-cli --test fuzz_merge -- --ignored` rewrites it). See `data_fuzz` for the
//! settings.

mod data_fuzz;

use data_fuzz::Toy;

use cableride::sweep::{Axis, Sweep};
use cableride_cli::output::sweep_journal::{RunOptions, TableFormat, merge, run_to_disk};
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn sweep() -> Sweep<(f64, f64)> {
    let axes = vec![
        Axis::parse("x=-0.5:2:0.25").unwrap(),
        Axis::parse("a=1,7").unwrap(),
    ];
    Sweep::new(&Toy, (0.0, 1.0), axes).unwrap()
}

fn run(dir: &Path, fingerprint: &str, shard: Option<(usize, usize)>) -> PathBuf {
    let options = RunOptions {
        out_dir: dir.to_owned(),
        threads: None,
        resume: false,
        shard,
        progress: false,
        format: TableFormat::Csv,
    };
    run_to_disk(&Toy, &sweep(), fingerprint, &options)
        .unwrap()
        .table
}

/// The files of a bundle: (name, bytes), names restricted to plain file names.
fn unbundle(input: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for piece in input.split_inclusive(|&b| b == b'\n') {
        if let Some(header) = piece.strip_prefix(b"=== ") {
            let name = String::from_utf8_lossy(header).trim_end().to_owned();
            files.push((name, Vec::new()));
        } else if let Some((_, bytes)) = files.last_mut() {
            bytes.extend_from_slice(piece);
        }
    }
    files.retain(|(name, _)| {
        !name.is_empty()
            && name.len() <= 80
            && !name.starts_with('.')
            && name
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b"._-".contains(&b))
    });
    files
}

fn bundle(files: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut out = Vec::new();
    for (name, bytes) in files {
        out.extend_from_slice(format!("=== {name}\n").as_bytes());
        out.extend_from_slice(bytes);
    }
    out
}

/// Merges the bundle's shards; Ok when the outcome is allowed.
fn check(reference: &[u8], input: &[u8]) -> Result<(), String> {
    let dir = data_fuzz::scratch_dir();
    let mut shards = Vec::new();
    for (name, bytes) in unbundle(input) {
        let path = dir.path().join(&name);
        std::fs::write(&path, &bytes).map_err(|e| e.to_string())?;
        if path.extension().is_some_and(|e| e == "csv") && !shards.contains(&path) {
            shards.push(path);
        }
    }
    let out = dir.path().join("merged-output.csv");
    match merge(&shards, &out) {
        Ok(points) => {
            let table = std::fs::read(&out).map_err(|e| e.to_string())?;
            if table != reference || points != sweep().len() {
                return Err(format!(
                    "merged {points} points into a wrong table with success:\n{}",
                    String::from_utf8_lossy(&table)
                ));
            }
        }
        Err(e) => {
            if out.exists() {
                return Err(format!("failed ({e}) but wrote the output"));
            }
        }
    }
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect();
    if left.is_empty() {
        Ok(())
    } else {
        Err(format!("left {left:?}"))
    }
}

#[test]
fn fuzz_merge() {
    let dir = tempfile::tempdir().unwrap();
    let reference = Arc::new(std::fs::read(run(dir.path(), "fuzz-toy-sweep", None)).unwrap());
    data_fuzz::fuzz("merge", move |input| check(&reference, input));
}

#[test]
fn bundles_round_trip() {
    let files = vec![
        ("a.csv".to_owned(), b"x\n1\n".to_vec()),
        ("a.csv.manifest.json".to_owned(), b"{}\n".to_vec()),
    ];
    assert_eq!(unbundle(&bundle(&files)), files);
}

/// Writes the seed corpus: shard bundles of the toy sweep, whole and damaged.
#[test]
#[ignore = "rewrites fuzz/corpus/merge/: run by hand after a shard format change"]
fn write_seed_corpus() {
    let dir = tempfile::tempdir().unwrap();
    let shard_files = |fingerprint: &str, n: usize, sub: &str| -> Vec<Vec<(String, Vec<u8>)>> {
        let d = dir.path().join(sub);
        (1..=n)
            .map(|k| {
                let table = run(&d, fingerprint, Some((k, n)));
                let name = table.file_name().unwrap().to_string_lossy().into_owned();
                let manifest = format!("{name}.manifest.json");
                vec![
                    (name, std::fs::read(&table).unwrap()),
                    (manifest.clone(), std::fs::read(d.join(&manifest)).unwrap()),
                ]
            })
            .collect()
    };
    let three = shard_files("fuzz-toy-sweep", 3, "three");
    let two = shard_files("fuzz-toy-sweep", 2, "two");
    let other = shard_files("another-sweep", 3, "other");
    let pick = |parts: &[&Vec<(String, Vec<u8>)>]| -> Vec<u8> {
        bundle(
            &parts
                .iter()
                .flat_map(|p| p.iter().cloned())
                .collect::<Vec<_>>(),
        )
    };
    let corpus = data_fuzz::corpus_dir("merge");
    std::fs::create_dir_all(&corpus).unwrap();
    let without_manifests: Vec<(String, Vec<u8>)> = three.iter().map(|p| p[0].clone()).collect();
    for (name, bytes) in [
        ("complete.bundle", pick(&[&three[0], &three[1], &three[2]])),
        ("reversed.bundle", pick(&[&three[2], &three[1], &three[0]])),
        ("missing-first.bundle", pick(&[&three[1], &three[2]])),
        ("missing-middle.bundle", pick(&[&three[0], &three[2]])),
        ("missing-last.bundle", pick(&[&three[0], &three[1]])),
        (
            "duplicate-shard.bundle",
            pick(&[&three[0], &three[1], &three[1], &three[2]]),
        ),
        (
            "mixed-sweeps.bundle",
            pick(&[&three[0], &other[1], &three[2]]),
        ),
        ("two-splits.bundle", pick(&[&two[0], &three[1], &three[2]])),
        ("split-in-two.bundle", pick(&[&two[1], &two[0]])),
        ("without-manifests.bundle", bundle(&without_manifests)),
    ] {
        std::fs::write(corpus.join(name), bytes).unwrap();
    }
}
