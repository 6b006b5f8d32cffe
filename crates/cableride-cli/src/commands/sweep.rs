//! `cableride sweep`: the rocking ride over a cartesian grid of scenario keys.
//!
//! A sweep file is an ordinary `simulate` scenario plus a `[sweep]` table:
//!
//! ```toml
//! [command]
//! max_acceleration = 1.0
//!
//! [sweep]
//! axes = [
//!   { key = "command.distance", from = 2.0, to = 3.5, step = 0.01 },
//!   { key = "command.max_velocity", values = [0.3, 0.4, 0.5, 0.6] },
//! ]
//! ```
//!
//! Axes may also be given as `--axis KEY=FROM:TO:STEP` or `--axis KEY=V1,V2,...`.

use crate::output::plot::{Format, Heatmap, HeatmapPanels, LinePlot, Series};
use crate::output::sweep_journal::{RunOptions, TableFormat, merge, run_to_disk};
use crate::output::{emit, emit_json};
use anyhow::{Context, bail};
use cableride::scenario::{RideSweep, Scenario, SweepFile};
use cableride::sweep::{Axis, Sweep, SweepModel};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Flags of `cableride sweep`.
#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    merge: Option<MergeCommand>,
    /// Sweep file: a simulate scenario plus a [sweep] table of axes (default: the default
    /// simulate scenario, unshaped and ZV).
    scenario: Option<PathBuf>,
    /// Override a scenario key, e.g. --set shaper.kind=zvd (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Add an axis: KEY=FROM:TO:STEP or KEY=V1,V2,... (repeatable; after the file's axes).
    #[arg(long = "axis", value_name = "SPEC")]
    axis: Vec<String>,
    /// Output directory for the table (and its journal while running).
    #[arg(long, default_value = "sweep-out")]
    out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Table format: csv, or parquet (in builds with the `parquet` cargo feature).
    #[arg(long, default_value = "csv")]
    format: String,
    /// Continue an interrupted sweep from its journal in --out.
    #[arg(long)]
    resume: bool,
    /// Run only part K of N (1-based), e.g. --shard 2/8 for a cluster job array.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Plot a metric of the table into FILE: one axis → one line per shaper; two axes → one
    /// heatmap panel per shaper, side by side in FILE, each with its colour bar.
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
    /// The column to plot.
    #[arg(long, default_value = "residual_amplitude_deg")]
    metric: String,
    /// Print a JSON summary instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Subcommand, Debug)]
enum MergeCommand {
    /// Join shard tables into the table an unsharded run writes.
    Merge {
        /// Shard tables (sweep-shard-K-of-N.csv or .parquet), in any order, each with the
        /// manifest its run wrote beside it (NAME.manifest.json): all N shards of one sweep.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
        /// Merged table to write: .csv, or .parquet (in builds with the parquet feature).
        #[arg(long, default_value = "sweep.csv")]
        out: PathBuf,
    },
}

/// Runs `cableride sweep`.
pub fn run(args: Args) -> anyhow::Result<()> {
    if let Some(MergeCommand::Merge { inputs, out }) = args.merge {
        let points = merge(&inputs, &out)?;
        return emit(&format!("merged {points} points into {}", out.display()));
    }
    let format = TableFormat::parse(&args.format)?;
    if format == TableFormat::Parquet && args.plot.is_some() {
        bail!("--plot reads the CSV table: use it with --format csv");
    }
    if let Some(t) = args.threads {
        crate::args::check_count("--threads", t, 1, 1024)?;
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    if let Some(p) = &args.plot {
        Format::of(p)?;
    }
    let (mut scenario, mut axes) = match &args.scenario {
        Some(path) => read_sweep_file(path)?,
        None => (Scenario::default(), Vec::new()),
    };
    scenario
        .apply_overrides(args.set.iter().map(String::as_str))
        .map_err(|e| anyhow::anyhow!("--set: {e}"))?;
    for spec in &args.axis {
        axes.push(Axis::parse(spec).map_err(|e| anyhow::anyhow!("--axis: {e}"))?);
    }
    if axes.is_empty() {
        bail!(
            "a sweep needs at least one axis: a [sweep] axes table in the file or --axis KEY=FROM:TO:STEP"
        );
    }
    // Fail on a bad base scenario before any point runs.
    let resolved = scenario.resolve().map_err(|e| anyhow::anyhow!("{e}"))?;
    let sweep = Sweep::new(&RideSweep, scenario, axes)?;
    if args.plot.is_some() {
        check_metric(&sweep, &args.metric)?;
    }
    let fingerprint = fingerprint(&resolved.filled, &sweep)?;
    let options = RunOptions {
        out_dir: args.out.clone(),
        threads: args.threads,
        resume: args.resume,
        shard,
        progress: true,
        format,
    };
    let summary = run_to_disk(&RideSweep, &sweep, &fingerprint, &options)?;
    if !summary.journal.is_clean() {
        let journal = options.out_dir.join(format!(
            "{}.journal.jsonl",
            crate::output::sweep_journal::table_name(shard)
        ));
        eprintln!("note: {}", summary.journal.describe(&journal));
    }
    if let Some(plot) = &args.plot {
        plot_table(&summary.table, &sweep, &args.metric, plot)?;
    }
    if args.json {
        emit_json(&json!({
            "table": summary.table.display().to_string(),
            "points": summary.points,
            "resumed_points": summary.resumed,
            "failed_points": summary.failed,
        }))
    } else {
        emit(&format!(
            "{} points ({} resumed, {} failed) -> {}",
            summary.points,
            summary.resumed,
            summary.failed,
            summary.table.display()
        ))
    }
}

fn parse_shard(spec: &str) -> anyhow::Result<(usize, usize)> {
    let parsed = spec.split_once('/').and_then(|(k, n)| {
        Some((
            k.trim().parse::<usize>().ok()?,
            n.trim().parse::<usize>().ok()?,
        ))
    });
    match parsed {
        Some((k, n)) if n >= 1 && (1..=n).contains(&k) => Ok((k, n)),
        _ => bail!("--shard = {spec:?} must be K/N with 1 ≤ K ≤ N, e.g. 2/8"),
    }
}

/// Identifies a sweep definition, for `--resume` (journal lines) and `sweep merge` (shard
/// manifests): the resolved base scenario (every key, defaults filled in: the shaper too),
/// the axes with their values, the table's columns and the program's version (whose models
/// made the rows). Anything that changes the table changes it.
fn fingerprint(resolved: &Scenario, sweep: &Sweep<Scenario>) -> anyhow::Result<String> {
    let axes: Vec<String> = sweep
        .axes()
        .iter()
        .map(|a| {
            let values: Vec<String> = a
                .values
                .iter()
                .map(std::string::ToString::to_string)
                .collect();
            format!("{}=[{}]", a.key, values.join(","))
        })
        .collect();
    let columns: Vec<String> = RideSweep
        .columns()
        .into_iter()
        .map(|(name, unit)| format!("{name}[{unit}]"))
        .collect();
    // FNV-1a over the text: short, stable across runs and platforms.
    let text = format!(
        "cableride {}\n{}\n{}\n{}",
        env!("CARGO_PKG_VERSION"),
        resolved.to_toml_string()?,
        axes.join(";"),
        columns.join(",")
    );
    let hash = text.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    Ok(format!("{hash:016x}"))
}

/// Reads a sweep file ([`SweepFile`]: the scenario sections plus `[sweep] axes = [...]`).
pub fn read_sweep_file(path: &Path) -> anyhow::Result<(Scenario, Vec<Axis>)> {
    let text = crate::args::read_input_text(path, "sweep file")?;
    // One line: the file, then the key, value, line and reason (issue 13, item 10).
    let mut file = SweepFile::from_toml_str(&text)
        .map_err(|e| anyhow::anyhow!("in sweep file {}: {e}", path.display()))?;
    file.scenario
        .relative_to(path.parent().unwrap_or(Path::new("")));
    Ok((file.scenario, file.axes))
}

/// An axis label with the unit of a scenario key (keys are SI; see docs/conventions.md).
fn key_label(key: &str) -> String {
    if let Some(label) = cableride::scenario::ride_sweep::key_label(key) {
        return label.to_owned();
    }
    let field = key.rsplit('.').next().unwrap_or(key);
    let unit = if field.ends_with("_hz") {
        "Hz"
    } else if field.ends_with("_deg") {
        "deg"
    } else if field.contains("velocity") {
        "m/s"
    } else if field.contains("acceleration") {
        "m/s²"
    } else if field.starts_with("m_") || field.contains("mass") {
        "kg"
    } else if ["distance", "span", "sag", "length", "start_arc_length"].contains(&field)
        || field.starts_with("l_")
    {
        "m"
    } else {
        ""
    };
    if unit.is_empty() {
        key.to_owned()
    } else {
        format!("{key} ({unit})")
    }
}

/// A metric column's label with the unit its suffix names.
fn metric_label(metric: &str) -> String {
    if let Some(label) = cableride::scenario::ride_sweep::metric_label(metric) {
        return label.to_owned();
    }
    if let Some(label) = cableride::scenario::ride_sweep::key_label(metric) {
        return label.to_owned();
    }
    for (suffix, unit) in [("_deg", "deg"), ("_hz", "Hz"), ("_s", "s"), ("_m", "m")] {
        if metric.ends_with(suffix) {
            return format!("{metric} ({unit})");
        }
    }
    metric.to_owned()
}

/// `--metric` must name a numeric column of the table (a metric or a numeric axis), checked
/// before any point runs: `--metric shaper` drew an empty plot (issue 13, item 11).
fn check_metric(sweep: &Sweep<Scenario>, metric: &str) -> anyhow::Result<()> {
    use cableride::sweep::SweepModel;
    let numeric: Vec<String> = RideSweep
        .columns()
        .into_iter()
        .map(|(name, _)| name)
        .filter(|name| name != "shaper")
        .collect();
    let numeric_axis = sweep.axes().iter().any(|a| {
        a.key == metric
            && a.values
                .iter()
                .all(|v| matches!(v, cableride::sweep::AxisValue::Number(_)))
    });
    if numeric.iter().any(|n| n == metric) || numeric_axis {
        Ok(())
    } else {
        bail!(
            "--metric = {metric:?} is not a numeric column of the sweep table; expected one of: {}",
            numeric.join(", ")
        )
    }
}

/// The quantity of `metric`'s label without its unit, for titles.
fn metric_name(metric: &str) -> String {
    without_unit(metric_label(metric))
}

/// `label` without a trailing ` (unit)`.
fn without_unit(label: String) -> String {
    match label.rfind(" (") {
        Some(at) if label.ends_with(')') => label[..at].to_owned(),
        _ => label,
    }
}

/// A shaper column value for a legend or panel title: `none` → `unshaped`, `zv` → `ZV`.
fn shaper_caption(shaper: &str) -> String {
    if shaper == "none" {
        "unshaped".to_owned()
    } else {
        shaper.to_uppercase()
    }
}

/// Plots `metric` from the finished table: lines for one axis, heatmaps for two.
fn plot_table(
    table: &Path,
    sweep: &Sweep<Scenario>,
    metric: &str,
    plot: &Path,
) -> anyhow::Result<()> {
    let mut reader = csv::Reader::from_path(table)?;
    let header = reader.headers()?.clone();
    let col = |name: &str| header.iter().position(|h| h == name);
    let Some(m) = col(metric) else {
        bail!("--metric = {metric:?} is not a column of the sweep table");
    };
    let shaper = col("shaper").context("the sweep table has no shaper column")?;
    let axes = sweep.axes();
    let ax: Vec<usize> = axes.iter().filter_map(|a| col(&a.key)).collect();
    let records: Vec<csv::StringRecord> = reader.records().collect::<Result<_, _>>()?;
    let num = |r: &csv::StringRecord, i: usize| {
        r.get(i)
            .and_then(|s| s.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    // An empty plot is not a plot: refuse one whose metric has no finite value at all.
    if !records.iter().any(|r| num(r, m).is_finite()) {
        bail!(
            "--metric = {metric:?} has no finite value in the {} rows of the sweep table: nothing to plot",
            records.len()
        );
    }
    let mut shapers: Vec<String> = Vec::new();
    for r in &records {
        let s = r.get(shaper).unwrap_or("").to_owned();
        if !s.is_empty() && !shapers.contains(&s) {
            shapers.push(s);
        }
    }
    let numeric = |a: &Axis| a.numbers().is_some();
    match axes {
        [a] if numeric(a) => LinePlot {
            decor: crate::output::plot::Decor::default(),
            title: format!(
                "{} over {}",
                metric_name(metric),
                without_unit(key_label(&a.key))
            ),
            x_label: key_label(&a.key),
            y_label: metric_label(metric),
            series: shapers
                .iter()
                .map(|s| {
                    let rows: Vec<&csv::StringRecord> = records
                        .iter()
                        .filter(|r| r.get(shaper) == Some(s))
                        .collect();
                    Series {
                        label: shaper_caption(s),
                        x: rows.iter().map(|r| num(r, ax[0])).collect(),
                        y: rows.iter().map(|r| num(r, m)).collect(),
                    }
                })
                .collect(),
        }
        .render(plot),
        [a, b] if numeric(a) && numeric(b) => {
            let xs = a.numbers().unwrap_or_default();
            let ys = b.numbers().unwrap_or_default();
            // One figure, one panel per shaper on a shared colour scale: --plot writes FILE.
            let mut panels = Vec::new();
            for s in &shapers {
                let mut z = vec![vec![f64::NAN; xs.len()]; ys.len()];
                for r in records.iter().filter(|r| r.get(shaper) == Some(s)) {
                    let point: usize = r.get(0).and_then(|p| p.parse().ok()).unwrap_or(usize::MAX);
                    if point == usize::MAX {
                        continue;
                    }
                    // Row-major numbering: the second (last) axis varies fastest.
                    let (i, j) = (point / ys.len(), point % ys.len());
                    if i < xs.len() {
                        z[j][i] = num(r, m);
                    }
                }
                panels.push(Heatmap {
                    z_limits: None,
                    note: None,
                    title: format!("{}, {}", metric_name(metric), shaper_caption(s)),
                    x_label: key_label(&a.key),
                    y_label: key_label(&b.key),
                    z_label: metric_label(metric),
                    x: xs.clone(),
                    y: ys.clone(),
                    z,
                });
            }
            HeatmapPanels { panels }.render(plot)
        }
        _ => bail!(
            "--plot needs one or two numeric axes (this sweep has {})",
            axes.len()
        ),
    }
}
