//! cableride: models of cable-riding robots.
//!
//! - [`cable`]: catenary statics and cable models.
//! - [`robot`]: the rocking robot (parameters, path, ride, simulation, linear closed forms,
//!   metrics).
//! - [`numerics`]: small, tested numerical building blocks (root finding, quadrature).
//!
//! Conventions (see `docs/conventions.md`): SI units inside (m, s, kg, N, rad); world frame x
//! horizontal along the span from the left support, y up, gravity (0, −g); cable deflections
//! reported positive downward; `omega` in rad/s and `frequency_hz` in Hz kept apart by name.
//! This crate never prints.
#![deny(clippy::print_stdout, clippy::print_stderr)]

pub mod cable;
pub mod error;
pub mod numerics;
pub mod ode;
pub mod reference;
pub mod robot;
pub mod scenario;
pub mod sweep;

pub use error::{Error, ParameterError, Result};
/// The curve a robot's pivot follows (moved to [`robot::path`]; kept here for the cable models).
pub use robot::path;

/// Standard gravity used as the default g, m/s².
pub const STANDARD_GRAVITY: f64 = 9.81;
