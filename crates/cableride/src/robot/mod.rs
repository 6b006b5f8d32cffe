//! The rocking robot riding a cable (thesis §3.2–3.4, physics.md §8): its parameters, the path
//! it rides, the ride, the simulation, the linearised closed forms and the metrics.
//!
//! The pivot P moves along a [`TravelPath`] by arc length s(t) (travel coordinates: s grows in
//! the direction of travel), driven by a piecewise-constant path-acceleration
//! [`Command`](cableride_shaping::Command) (shaped or not). With slope φ and signed curvature
//! κ of the path in the robot's frame (x forward, y up), the pivot's absolute acceleration is
//! (physics.md §8)
//!
//! Ẍ = a cos φ − v² κ sin φ,  Ÿ = a sin φ + v² κ cos φ,
//!
//! with a = s̈ the commanded path acceleration and v = ṡ. The counterweight follows its own
//! piecewise-constant acceleration command (transition and lowering phases), so l_act(t) is
//! piecewise quadratic. Both inputs are evaluated in closed form inside each smooth piece; the
//! integrator ([`crate::ode`]) restarts at every step of either command and never steps over
//! a jump. The robot's equation of motion is in [`parameters`].
//!
//! | state | unit | meaning |
//! |---|---|---|
//! | θ | rad | body rotation, counter-clockwise, 0 with the l_up link vertical |
//! | θ' | rad/s | its rate |
//!
//! **Metrics** ([`RunMetrics`]). δ(t) = θ(t) − θ_eq(l_act(t)). The transient peak is the
//! largest |δ| while the ride command runs. After the *quiet time* (the last step of any
//! command) the pivot is at rest and l_act constant, so the motion is conservative (without
//! damping) and the residual semi-amplitude follows exactly from the energy at that instant
//! ([`RobotParameters::amplitude_from_energy`]); the potential is even in δ, so the
//! peak-to-peak residual is exactly twice that. Both are cross-checked by the extrema of δ
//! found over a window after the quiet time (turning points located on the dense output).
//! With damping the energy-based values are those at the quiet time, and the window values
//! are smaller.
//!
//! **Fast path** ([`linear_residual`]): the linearised model δ'' + 2ζωδ' + ω²δ = −(ω²/g) u(t)
//! (physics.md §8) with u = a cos φ̄ (φ̄ the slope at mid-ride, curvature terms dropped) has a
//! closed-form response to a piecewise-constant command.
//!
//! | module | contents |
//! |---|---|
//! | [`parameters`] | [`RobotParameters`]: the rigid body, its equilibrium, frequency and energy |
//! | [`path`] | the [`Path`] trait, [`StraightPath`], [`PathPoint`] |
//! | [`ride`] | [`TravelPath`] (the path in travel coordinates), [`Placement`], [`Ride`] |
//! | [`simulate`] | [`simulate_ride`] and its [`SimulationOptions`] |
//! | [`metrics`] | [`RunMetrics`], [`TimeSeries`], [`RunOutput`] |
//! | [`linear`] | the linearised closed forms ([`linear_residual`], …) |

pub mod linear;
pub mod loaded_path;
pub mod metrics;
pub mod parameters;
pub mod path;
pub mod ride;
pub mod simulate;

pub use linear::{
    linear_residual, linear_residual_amplitude, linear_response, linear_transient_peak,
};
pub use loaded_path::{LoadedPath, MAX_LOADED_STRAIN};
pub use metrics::{RunMetrics, RunOutput, TimeSeries};
pub use parameters::{MAX_INERTIA, RobotParameters};
pub use path::{Path, PathPoint, StraightPath};
pub use ride::{Direction, PathModel, Placement, Ride, TravelPath};
pub use simulate::{MAX_SAMPLES, SimulationOptions, simulate_ride};

#[cfg(test)]
mod tests;
