//! Input shaping for oscillatory systems.
//!
//! This crate knows nothing about cables or robots: it works on a vibratory [`Mode`]
//! (natural frequency in Hz, damping ratio) and on acceleration [`Command`]s stored as exact
//! step lists. It is `no_std + alloc` capable (disable the default `std` feature) so the same
//! code can run on a robot's controller.
//!
//! Conventions: times in seconds, frequencies in Hz at the API edge (`frequency_hz`) and rad/s
//! inside (`omega`), damping as a dimensionless ratio 0 ≤ ζ < 1. Residual vibration is relative
//! to the vibration left by a single unit impulse (a value of 1 means "as bad as unshaped").
//!
//! | need | API |
//! |---|---|
//! | a standard shaper (ZV … ZVDDD, MZV, EI, EI2, EI3, UM-ZV) | [`Shaper::design`] with a [`ShaperKind`], or the named constructors ([`Shaper::zvd`], [`Shaper::ei`], …) |
//! | the shortest shaper for an uncertain band | [`Shaper::si`], [`recommend()`] |
//! | robustness numbers | [`analysis`]: sensitivity curves, insensitivity, worst case on a band, time penalty |
//! | exact shaped moves | [`Command::bang_coast_bang`], [`Command::shaped`] |
//! | bracketing root finding (Illinois regula falsi) | [`roots::illinois`] |
//! | shaping on a controller | [`StreamingShaper`] (one buffer, no allocation per sample), [`shape_samples`] |
//!
//! ```
//! use cableride_shaping::{analysis, Command, Mode, Shaper, ShaperKind, DEFAULT_VTOL};
//!
//! // The thesis robot's rocking mode (0.4747 Hz), lightly damped.
//! let mode = Mode::new(0.4747, 0.02)?;
//! let ei = Shaper::design(ShaperKind::Ei, mode, DEFAULT_VTOL)?;
//! // EI keeps V ≤ 5 % over a band about 40 % of the design frequency wide.
//! let band = analysis::insensitivity(&ei, mode, DEFAULT_VTOL)?;
//! assert!(band.width() > 0.4);
//! // Shaping a 3 m move keeps its end point and adds the shaper's duration.
//! let move_ = Command::bang_coast_bang(3.0, 0.3, 1.0)?;
//! let shaped = move_.shaped(&ei);
//! assert!((shaped.position(shaped.end_time()) - 3.0).abs() < 1e-12);
//! // The frequency is only known to ±15 %: the shortest shaper that still keeps V ≤ 5 %.
//! let si = Shaper::si(0.4747 * 0.85, 0.4747 * 1.15, 0.02, DEFAULT_VTOL)?;
//! assert!(si.duration() <= Shaper::zvd(mode).duration() * 1.1);
//! # Ok::<(), cableride_shaping::ShapingError>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
// A library never prints: results go to the caller.
#![deny(clippy::print_stdout, clippy::print_stderr)]

extern crate alloc;

pub mod analysis;
pub mod command;
pub mod error;
mod exact;
mod family;
pub mod kind;
pub mod math;
pub mod mode;
pub mod recommend;
pub mod roots;
pub mod shaper;
pub mod si;
#[cfg(feature = "std")]
pub mod si_general;
mod solve;
pub mod streaming;

pub use command::{AccelerationStep, Command};
pub use error::ShapingError;
pub use kind::{DEFAULT_VTOL, ShaperKind};
pub use mode::Mode;
pub use recommend::{Candidate, CandidateKind, recommend};
pub use shaper::{Impulse, Shaper};
pub use streaming::{StreamingShaper, shape_samples};
