//! The library half of the `cableride` binary: subcommands and output plumbing (tables, atomic
//! files, plots). Kept as a library so each piece is unit-testable and reusable; `main.rs` only
//! parses arguments and dispatches.

pub mod args;
pub mod commands;
pub mod output;
pub mod reproduce;
