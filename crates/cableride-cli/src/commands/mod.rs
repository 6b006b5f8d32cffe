//! One module per subcommand.

pub mod cable;
pub mod cable_args;
pub mod cable_reference;
pub mod catenary;
pub mod identify;
pub mod keys;
pub mod modes;
pub mod plan;
pub mod reproduce;
pub mod shaper;
pub mod simulate;
pub mod sweep;
