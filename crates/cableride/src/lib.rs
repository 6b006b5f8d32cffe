//! cableride: models of cable-riding robots — catenary and cable models under a moving load,
//! the rocking Expliner robot on its pulley, scenarios and sweeps. Input shaping lives in the
//! `cableride-shaping` crate (no_std capable), which this crate builds on.
//!
//! | need | API |
//! |---|---|
//! | catenary statics of a level or inclined span | [`cable::Catenary`] (`from_span_sag`, `from_span_length`, `from_length_sag`, inclined forms) |
//! | an elastic catenary, exact static deflection under a point load | [`cable::ElasticCatenary`], [`cable::CableProperties`] |
//! | Irvine's λ² and natural frequencies | [`cable::irvine::IrvineCable`] |
//! | the reference cases (thesis rod, Tables 1/2/4/9, ASTER570, Drake) | the numbers in [`reference`](mod@reference); conductors built from them in [`cable::conductor`] ([`cable::conductor::thesis_rod`], [`cable::conductor::aster570`], …); named presets [`cable::conductor::preset`] |
//! | a validated conductor-and-load case, from a preset or parameters | [`cable::case::Case`], [`cable::case::CaseOverrides`] |
//! | the moving-load response of any cable model | [`cable::response::respond`] with a [`cable::ResponseModel`] (two spring-mass published/corrected, beam, taut string, lumped mass) |
//! | a nonlinear lumped-mass crossing with modal damping | [`cable::lumped::crossing::simulate_crossing`] |
//! | the robot standing on the lumped cable (its own node, second order): static state and loaded modes | [`cable::lumped::LumpedCable::static_state`], [`cable::lumped::LumpedCable::natural_modes`] with a [`cable::lumped::StationaryMass`] |
//! | the robot rocking on the loaded lumped cable, linearised: coupled in-plane frequencies and each mode's robot share | [`cable::lumped::LumpedCable::coupled_in_plane_modes`] with a [`cable::lumped::RockingBody`] |
//! | the robot's coupled in-plane (rocking) and out-of-plane (roll) modes at one position, with robot and cable participations | [`cable::lumped::LumpedCable::coupled_modes`] with a [`cable::lumped::RollInertia`] |
//! | the robot standing on the lumped cable, rocking, nonlinear, in the time domain (two-way coupled free response) | [`cable::lumped::LumpedCable::coupled_free_response`] with a [`cable::lumped::CoupledInitial`] |
//! | a scenario's robot on its conductor, at one position or mapped along the span (`cableride modes`) | [`scenario::modes::coupled_modes_for_scenario`] with a [`scenario::modes::ModesRequest`] |
//! | the pivot's path on a cable that sinks under the robot (`cable.model = "loaded"`) | [`robot::LoadedPath`] in [`robot::PathModel::Loaded`] |
//! | RMSE between two models' trajectories | [`cable::compare::compare`] |
//! | the `cable compare` / `cable study` comparisons | [`cable::study::compare_models`], [`cable::study::compare_sweep`], [`cable::study::reference_study`] |
//! | the robot's parameters, rocking frequency, equilibrium | [`robot::RobotParameters`] (`table7()`) |
//! | one ride of the robot on a path, integrated | [`robot::Ride`], [`robot::simulate_ride`] with [`robot::SimulationOptions`] |
//! | the linear closed form of a ride's residual | [`robot::linear`] |
//! | drawing a ride: where the pivot is on the cable, where the masses are | [`robot::TimeSeries::travel_position`], [`robot::TravelPath::world_point`], [`robot::RobotParameters::mass_positions`] |
//! | axis labels with units for sweep metrics and scenario keys | [`scenario::ride_sweep::metric_label`], [`scenario::ride_sweep::key_label`] |
//! | a whole scenario (TOML or defaults + dotted keys), unshaped vs shaped | [`scenario::Scenario`], [`scenario::simulate`] |
//! | a scenario's shaper: a standard kind, SI for a band, custom impulses inline or from a `shaper --json` file | [`scenario::ShaperSection`] (`kind`, `band_hz`, `impulses`, `from_file`), [`scenario::ShaperName`], [`scenario::Scenario::relative_to`] |
//! | every scenario key's unit, default, range and meaning; how a partial cable is completed | [`scenario::key_table::scenario_keys`], [`scenario::CABLE_COMPLETION_RULE`], [`scenario::CableValues`] |
//! | axis values that are the exact decimals of their definition | [`sweep::decimal_grid`], [`sweep::Axis::range_step`] |
//! | a grid of scenario keys, in parallel, typed records | [`sweep::Sweep`], [`scenario::RideSweep`], [`scenario::SweepFile`] |
//! | check a stored sweep point against its model (its scenario, its row count) | [`sweep::Sweep::scenario_at`], [`sweep::SweepModel::expected_records`] |
//! | the fastest move whose residual rocking stays below a tolerance over an uncertain band, with the candidates (shapers, SI, tuned speed) and their nonlinear check | [`plan::plan`], [`plan::plan_for_scenario`] with a [`plan::BandMap`] ([`plan::ConstantBand`], [`plan::BandTable`], a closure) |
//! | integrators (DOP853, DP5(4), RK4; fixed- and slice-sized states) | [`ode::integrate`], [`ode::rk4`] |
//! | root finding, quadrature, damped single-degree closed forms | [`numerics`] |
//! | rocking frequency and damping with 95 % intervals from a measured record (matrix pencil + Levenberg–Marquardt, CRB, warnings) | [`identify::identify`], [`identify::select_window`], [`identify::IdentifyOptions`] |
//! | a Welch spectrum and its peak, refusing unresolved damping | [`identify::welch_psd`], [`identify::spectrum_peak`] |
//! | seeded synthetic records, IMU noise on a simulated ride | [`identify::synthetic`] |
//! | the scenario key that reproduces identified frequencies; the shaper for the identified interval | [`identify::calibrate`] |
//! | what went wrong | [`Error`](enum@Error): one enum, variants carry names, values and ranges |
//! | the valid ranges of inputs (cable, load, robot, solver, time scale) | [`cable::ranges`], [`robot::parameters::MAX_GRAVITY`] and its neighbours, [`scenario::resolve::MAX_RIDE_PERIODS`], [`ode::MAX_STEPS_LIMIT`] (docs/reliability.md, Inputs) |
//! | numbers in messages (short, never 300 digits) | [`error::format_value`], [`error::format_approx`], [`error::shorten_numbers`] |
//!
//! Conventions (see `docs/conventions.md`): SI units inside (m, s, kg, N, rad); world frame x
//! horizontal along the span from the left support, y up, gravity (0, −g); cable deflections
//! reported positive downward; `omega` in rad/s and `frequency_hz` in Hz kept apart by name.
//! The equations and the departures from the thesis are in `docs/physics.md`.
//! This crate never prints.
#![deny(clippy::print_stdout, clippy::print_stderr)]

pub mod cable;
pub mod error;
pub mod identify;
pub mod numerics;
pub mod ode;
pub mod plan;
pub mod reference;
pub mod robot;
pub mod scenario;
pub mod sweep;

pub use error::{Error, ParameterError, Result};
/// The curve a robot's pivot follows (moved to [`robot::path`]; kept here for the cable models).
pub use robot::path;

/// Standard gravity used as the default g, m/s².
pub const STANDARD_GRAVITY: f64 = 9.81;
