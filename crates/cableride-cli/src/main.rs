//! `cableride`: the command-line front end of the cableride toolkit.
//!
//! A thin binary: each subcommand resolves its flags into validated library inputs, calls the
//! library, and writes tables, JSON and plots. Exit codes: 0 success, 2 bad input or failure
//! (usage errors included); a closed stdout pipe is not an error.

use cableride_cli::commands;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::process::ExitCode;

/// Modelling and control of cable-riding robots (power-line inspection robots, cable cars).
#[derive(Parser)]
#[command(name = "cableride", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Catenary statics of a span: shape, arc length, slopes, curvature, tensions.
    Catenary(commands::catenary::Args),
    /// A cable under a moving load: two spring-mass, beam and string models (thesis ch. II).
    Cable(Box<commands::cable::Args>),
    /// Expliner rocking on a catenary: unshaped vs shaped ride from a TOML scenario.
    Simulate(commands::simulate::Args),
    /// Input shapers: design (ZV … EI3, UM-ZV, SI), sensitivity curves, ranking for a band.
    Shaper(commands::shaper::Args),
    /// Sweep the rocking ride over a grid of scenario keys, in parallel, resumable.
    Sweep(commands::sweep::Args),
    /// The fastest move whose residual rocking stays below a tolerance over an uncertain band.
    Plan(commands::plan::Args),
    /// Regenerate the thesis's figures (CSV, PNG, SVG) with a report of claims vs our numbers.
    Reproduce(commands::reproduce::Args),
    /// Rocking frequency and damping with 95 % intervals from a measured record; the shaper
    /// that follows; calibrating a scenario key.
    Identify(Box<commands::identify::Args>),
    /// The scenario's robot linearised on its loaded conductor: rigid-path rocking, coupled
    /// in-plane and out-of-plane modes with robot and cable participation (--along-span: a map).
    Modes(commands::modes::Args),
    /// Every scenario key with its unit, default, allowed range and meaning (--markdown:
    /// docs/scenario.md).
    Keys(commands::keys::Args),
}

fn main() -> ExitCode {
    let parsed = allow_negative_numbers(Cli::command())
        .try_get_matches_from(join_negative_specials(std::env::args_os()))
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version are successes; every usage error exits 2.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    // An interrupt removes the temporary files of unfinished writes before the process exits.
    if let Err(e) = cableride_cli::output::atomic::remove_temporaries_on_interrupt() {
        eprintln!("error: {e:#}");
        return ExitCode::from(2);
    }
    let result = match cli.command {
        Command::Catenary(a) => commands::catenary::run(a),
        Command::Keys(a) => commands::keys::run(&a),
        Command::Modes(a) => commands::modes::run(a),
        Command::Cable(a) => commands::cable::run(*a),
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Shaper(a) => commands::shaper::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Plan(a) => commands::plan::run(a),
        Command::Reproduce(a) => commands::reproduce::run(a),
        Command::Identify(a) => commands::identify::run(*a),
    };
    let print_written = || {
        for path in cableride_cli::output::atomic::take_written() {
            eprintln!("wrote {}", path.display());
        }
    };
    match result {
        Ok(()) => {
            print_written();
            ExitCode::SUCCESS
        }
        Err(e) if is_broken_pipe(&e) => {
            print_written();
            ExitCode::SUCCESS
        }
        Err(e) => {
            // The edge defence against unreadable numbers (a 101-digit `{}` of 1e100).
            eprintln!(
                "error: {}",
                cableride::error::shorten_numbers(&e.to_string())
            );
            for cause in e.chain().skip(1) {
                eprintln!(
                    "  Cause: {}",
                    cableride::error::shorten_numbers(&cause.to_string())
                );
            }
            print_written();
            ExitCode::from(2)
        }
    }
}

/// `--span -inf` and `--span -nan` as `--span=-inf`: clap takes `-inf` for the short flags
/// `-i -n -f` (its negative-number test knows only digits), so the value never reached our range
/// check (issue 13). Only a `--flag` followed by one of these words is joined.
fn join_negative_specials(
    args: impl Iterator<Item = std::ffi::OsString>,
) -> Vec<std::ffi::OsString> {
    let mut out: Vec<std::ffi::OsString> = Vec::new();
    for arg in args {
        let special = arg.to_str().is_some_and(|a| {
            matches!(
                a.to_ascii_lowercase().as_str(),
                "-inf" | "-infinity" | "-nan"
            )
        });
        match out.last_mut() {
            Some(last)
                if special
                    && last.to_str().is_some_and(|l| {
                        l.starts_with("--") && l.len() > 2 && !l.contains('=')
                    }) =>
            {
                last.push("=");
                last.push(&arg);
            }
            _ => out.push(arg),
        }
    }
    out
}

/// `--span -1` must reach our range check (and its clear message), not be taken for a flag:
/// allow negative numbers as values in every subcommand.
fn allow_negative_numbers(cmd: clap::Command) -> clap::Command {
    cmd.allow_negative_numbers(true)
        .mut_subcommands(allow_negative_numbers)
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
