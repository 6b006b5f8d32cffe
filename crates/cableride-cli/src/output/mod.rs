//! Output plumbing shared by every subcommand: atomic files, tables, plots, stdout.

pub mod atomic;
pub mod lock;
#[cfg(feature = "parquet")]
pub mod parquet;
pub mod plot;
pub mod sweep_journal;
pub mod table;

use std::io::Write;

/// Writes `text` (plus a newline) to stdout. A closed pipe surfaces as an
/// [`std::io::ErrorKind::BrokenPipe`] error, which `main` treats as a normal exit.
pub fn emit(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    if !text.ends_with('\n') {
        out.write_all(b"\n")?;
    }
    out.flush()?;
    Ok(())
}

/// Writes `value` as pretty JSON to stdout (one object, then a newline).
pub fn emit_json(value: &serde_json::Value) -> anyhow::Result<()> {
    emit(&serde_json::to_string_pretty(value)?)
}
