//! `cableride reproduce`: regenerate the thesis's figures with a report.

use crate::output::emit;
use crate::reproduce::reproduce;
use std::path::PathBuf;

/// Flags of `cableride reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output directory for CSV data, PNG/SVG plots, REPORT.md and index.html.
    #[arg(long, default_value = "reproduction")]
    out: PathBuf,
    /// Only these figures or families (repeatable), e.g. --only fig65 --only ch2.
    #[arg(long, value_name = "NAME")]
    only: Vec<String>,
    /// Leave out these figures or families (repeatable), e.g. --skip coupled-shaper-residuals
    /// (about 20 s in a release build, minutes in a debug one).
    #[arg(long, value_name = "NAME")]
    skip: Vec<String>,
}

/// Runs `cableride reproduce`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let started = std::time::Instant::now();
    let figures = reproduce(&args.out, &args.only, &args.skip)?;
    let mut text = String::new();
    // The id column as wide as the longest id, so the verdicts line up.
    let width = figures.iter().map(|f| f.id.len()).max().unwrap_or(0);
    for f in &figures {
        // The same word as the report's, from the same computed verdict.
        text += &format!("{:<width$} {:<28} {}\n", f.id, f.verdict().label(), f.title);
    }
    text += &format!(
        "\n{} figures in {:.1} s -> {} (open index.html or REPORT.md)",
        figures.len(),
        started.elapsed().as_secs_f64(),
        args.out.join("index.html").display()
    );
    emit(&text)
}
