//! Rocking-ride scenarios: TOML files resolved into validated types, and the pure
//! [`simulate`] function.
//!
//! A [`Scenario`] is the raw, serde-able form with six sections, every key optional (defaults:
//! the thesis's Table 7 ride, 3 m at 0.3 m/s and 1 m/s² ending at the far support's clamp,
//! unshaped and ZV-shaped). Unknown keys are errors. [`Scenario::set`] changes any key by its
//! dotted path (`command.max_velocity`, `shaper.kind`), the mechanism behind the CLI's
//! `--set key=value` and the sweeps. [`Scenario::resolve`] checks everything and returns a
//! [`ResolvedScenario`]; every error names its key path, e.g.
//! `command.max_velocity = -0.3 m/s is outside (0, ∞)`: the library's own parameter names
//! (`max_velocity`, `m_t`) get their key paths here, at the scenario edge.
//!
//! | module | contents |
//! |---|---|
//! | [`sections`] | the raw sections ([`Scenario`], [`CableSection`], …) |
//! | this one | the resolved and simulated forms ([`ResolvedScenario`], [`RideResult`]) |
//! | [`keys`] | TOML text in and out, [`Scenario::set`] by dotted key |
//! | [`key_table`] | every key's unit, default, range and meaning ([`key_table::scenario_keys`]) |
//! | [`resolve`] | one resolve per section ([`Scenario::resolve`]) |
//! | [`ride_sweep`] | the ride as a [`crate::sweep`] model ([`RideSweep`], [`RideRecord`]) |
//! | [`sweep_file`] | a scenario plus a `[sweep]` table of axes ([`SweepFile`]) |
//! | [`coupled_shapers`] | the rigid-path and coupling-aware shapers of a coupled ride |
//!
//! ```toml
//! [cable]          # kind = "catenary" (default) or "straight"
//! length = 274.0   # give two of span / length / sag (missing ones from Table 7:
//! sag = 9.7        #   length 274 m, sag 9.7 m); height_difference for inclined spans
//! [robot]          # m_t, m_act, l_up, l_low, l_act, pulley_inertia, damping_ratio, gravity
//! [command]        # distance, max_velocity, max_acceleration, placement, start_arc_length,
//!                  # direction, start_time
//! [counterweight]  # transition, initial_l_act, transition_start_time, max_velocity,
//!                  # max_acceleration, lowering, lowering_delay, final_l_act, shaped
//! [shaper]         # kind ("none", a shaper, "si" or "custom"), frequency_hz, damping, v_tol,
//!                  # compare_unshaped, band_hz (si), impulses or from_file (custom)
//! [solver]         # method, relative_tolerance, absolute_tolerance, fixed_step, max_steps,
//!                  # residual_window_periods, sample_interval
//! ```

pub mod coupled;
pub mod coupled_shapers;
pub mod key_table;
pub mod keys;
pub mod modes;
pub mod resolve;
pub mod ride_sweep;
pub mod rigid_path;
pub mod sections;
pub mod sweep_file;

pub use resolve::{CABLE_COMPLETION_RULE, design_shaper};
pub use ride_sweep::{RideRecord, RideSweep};
pub use sections::{
    CableKind, CableModel, CableSection, CommandSection, CounterweightSection, PlacementKind,
    Scenario, ShaperChoice, ShaperName, ShaperSection, SolverMethod, SolverSection,
    TABLE7_CABLE_LENGTH, TABLE7_CABLE_SAG, shaper_kind_names,
};
pub use sweep_file::{AxisSpec, AxisSpecValue, SweepFile};

use crate::error::{Error, ParameterError};
use crate::ode::Statistics;
use crate::robot::{
    Ride, RobotParameters, RunMetrics, SimulationOptions, TimeSeries, TravelPath, linear_residual,
    simulate_ride,
};
use cableride_shaping::{Command, Mode, Shaper};

impl Scenario {
    /// Checks every key and builds the validated scenario.
    ///
    /// # Errors
    /// The first key found outside its domain, named by its key path.
    pub fn resolve(&self) -> Result<ResolvedScenario, Error> {
        resolve::resolve(self)
    }
}

/// Where a resolved cable value came from (the completion rule of [`CableSection`]: give
/// two of span, length, sag; a missing one is Table 7's if fewer than two are given — sag
/// 9.7 m first, then length 274 m — and the rest is derived by the catenary).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CableValueSource {
    /// Given in the scenario (file or `--set`).
    Given,
    /// Not given: taken from the thesis's Table 7 cable.
    Table7,
    /// Computed from the other two by the catenary (or, for a straight path, by its geometry).
    Derived,
}

impl CableValueSource {
    /// `given`, `table7` or `derived`, as the CLI's JSON writes it.
    pub fn name(self) -> &'static str {
        match self {
            CableValueSource::Given => "given",
            CableValueSource::Table7 => "table7",
            CableValueSource::Derived => "derived",
        }
    }
}

/// The cable a scenario resolved to: span, arc length and sag (m), each with its source.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableValues {
    /// Horizontal span, m.
    pub span_m: f64,
    /// Arc length, m.
    pub length_m: f64,
    /// Sag, m (mid-span for a level span; largest chord-to-cable distance if inclined; 0 for a
    /// straight path).
    pub sag_m: f64,
    /// Where `span_m` came from.
    pub span: CableValueSource,
    /// Where `length_m` came from.
    pub length: CableValueSource,
    /// Where `sag_m` came from.
    pub sag: CableValueSource,
}

/// A validated scenario, ready to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedScenario {
    /// The raw scenario with every default filled in (cable keys actually used, shaper
    /// frequency and damping): loading it back resolves to the same scenario.
    pub filled: Scenario,
    /// The robot.
    pub robot: RobotParameters,
    /// The path and direction.
    pub path: TravelPath,
    /// The cable's span, length and sag, each marked given, Table 7 or derived.
    pub cable: CableValues,
    /// Start of the ride, travel coordinates, m.
    pub start: f64,
    /// The unshaped ride command (absolute time).
    pub command: Command,
    /// The shaper and its kind, if `shaper.kind` is not `none`.
    pub shaper: Option<(ShaperName, Shaper)>,
    /// Design mode of the shaper (frequency Hz, damping).
    pub shaper_mode: Mode,
    /// Run the unshaped command as well.
    pub compare_unshaped: bool,
    /// Counterweight offset at t = 0, m.
    pub initial_l_act: f64,
    /// Transition-phase counterweight command (absolute time).
    pub transition: Command,
    /// Lowering: (delay after the ride command, move from robot.l_act to final), if enabled.
    pub lowering: Option<(f64, Command)>,
    /// With `counterweight.shaped`: the shaped transition and lowering moves used by the
    /// shaped run.
    pub shaped_counterweight: Option<(Command, Option<(f64, Command)>)>,
    /// Integration method.
    pub method: SolverMethod,
    /// Simulation options.
    pub options: SimulationOptions,
    /// The coupled lumped cable that carries the rides (`cable.model = "coupled"`).
    pub coupled: Option<coupled::CoupledCable>,
}

/// One simulated command of a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The shaper of this run's command (`None` for the unshaped command).
    pub shaper: Option<ShaperName>,
    /// The metrics (rad, s). For `solver.method = "linear"` they come from the closed form
    /// and the window cross-checks are NaN.
    pub metrics: RunMetrics,
    /// Command duration minus the unshaped command's, s (the shaper's time penalty).
    pub time_penalty: f64,
    /// Linearised closed-form transient peak, rad (cross-check).
    pub linear_transient_peak: f64,
    /// Linearised closed-form residual semi-amplitude, rad (cross-check).
    pub linear_residual_amplitude: f64,
    /// Integrator statistics (zero for the closed form).
    pub statistics: Statistics,
    /// Sampled time series, if `solver.sample_interval` > 0 and an integrator ran.
    pub series: Option<TimeSeries>,
}

impl Run {
    /// The shaper's name as `shaper.kind` spells it, `none` for the unshaped command.
    pub fn shaper_name(&self) -> &'static str {
        self.shaper.map_or("none", ShaperName::name)
    }
}

/// Result of simulating a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct RideResult {
    /// Linearised natural frequency at the riding l_act, Hz.
    pub natural_frequency_hz: f64,
    /// Equilibrium angle at the riding l_act, rad.
    pub equilibrium_angle: f64,
    /// Design mode of the shaper (frequency Hz, damping).
    pub shaper_mode: Mode,
    /// Ride start, arc length from the left support, m.
    pub start_arc_length: f64,
    /// The runs: unshaped first (if compared), then shaped.
    pub runs: Vec<Run>,
}

/// Library parameter names of [`simulate_ride`]'s errors and the scenario keys they come from.
const RIDE_KEYS: &[(&str, &str)] = &[
    ("initial_l_act", "counterweight.initial_l_act"),
    ("final_l_act", "counterweight.final_l_act"),
    ("residual_window_periods", "solver.residual_window_periods"),
    ("sample_interval", "solver.sample_interval"),
];

/// A [`simulate_ride`] error with the library's parameter names replaced by key paths
/// (`sample_interval` → `solver.sample_interval`, `ode.fixed_step` → `solver.fixed_step`,
/// `m_t` → `robot.m_t`).
fn ride_error_at_keys(e: Error) -> Error {
    let Error::Parameter(mut p) = e else {
        return e;
    };
    p.name = if let Some((_, key)) = RIDE_KEYS.iter().find(|(name, _)| *name == p.name) {
        (*key).to_string()
    } else if let Some(field) = p.name.strip_prefix("ode.") {
        format!("solver.{field}")
    } else {
        format!("robot.{}", p.name)
    };
    Error::Parameter(p)
}

impl ResolvedScenario {
    /// The ride for `command` (absolute time, shaped or not), with the (unshaped) counterweight
    /// phases.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `counterweight.lowering_delay` if the lowering cannot be
    /// placed after `command`.
    pub fn ride(&self, command: Command) -> Result<Ride, Error> {
        self.ride_with(command, &self.transition, self.lowering.as_ref())
    }

    /// The ride of the shaped run: `command` with the shaped counterweight moves if
    /// `counterweight.shaped`, otherwise the same as [`ResolvedScenario::ride`].
    ///
    /// # Errors
    /// As [`ResolvedScenario::ride`].
    pub fn shaped_ride(&self, command: Command) -> Result<Ride, Error> {
        match &self.shaped_counterweight {
            Some((transition, lowering)) => self.ride_with(command, transition, lowering.as_ref()),
            None => self.ride(command),
        }
    }

    fn ride_with(
        &self,
        command: Command,
        transition: &Command,
        lowering: Option<&(f64, Command)>,
    ) -> Result<Ride, Error> {
        let mut counterweight = transition.clone();
        if let Some((delay, lowering)) = lowering {
            let lowering = lowering
                .delayed(command.end_time() + delay)
                .map_err(|e| resolve::shaping_error(e, "counterweight.lowering_"))?;
            let mut steps = counterweight.steps().to_vec();
            steps.extend_from_slice(lowering.steps());
            counterweight = Command::from_steps(steps)
                .map_err(|e| resolve::shaping_error(e, "counterweight."))?;
        }
        Ok(Ride {
            robot: self.robot,
            path: self.path,
            start: self.start,
            command,
            initial_l_act: self.initial_l_act,
            counterweight,
            initial_offset: [0.0, 0.0],
        })
    }

    /// A ride's error at the scenario's keys; a step budget that ran out names
    /// `solver.max_steps` and how far the ride got (the error used to name no key).
    fn budget_error(&self, ride: &Ride, e: Error) -> Error {
        match e {
            Error::Integration(crate::ode::IntegrationFailure::TooManySteps {
                max_steps,
                time,
            }) => {
                let period = 1.0 / self.robot.natural_frequency_hz(self.robot.l_act);
                let end = ride.quiet_time() + self.options.residual_window_periods * period;
                ParameterError::new(
                    "solver.max_steps",
                    max_steps as f64,
                    "",
                    format!(
                        "budgets that cover this ride: it ran out at t = {} s of {} s; raise \
                         solver.max_steps (≤ {}) or shorten the ride",
                        crate::error::format_approx(time),
                        crate::error::format_approx(end),
                        crate::ode::MAX_STEPS_LIMIT
                    ),
                )
                .into()
            }
            other => ride_error_at_keys(other),
        }
    }

    fn run(&self, shaper: Option<ShaperName>, ride: &Ride) -> Result<Run, Error> {
        let (lin_peak, lin_res) = linear_residual(ride);
        let time_penalty = ride.command_duration() - self.command.end_time()
            + self.command.steps().first().map_or(0.0, |s| s.time_s);
        let (metrics, statistics, series) = if self.method == SolverMethod::Linear {
            (
                RunMetrics {
                    command_duration: ride.command_duration(),
                    transient_peak: lin_peak,
                    residual_amplitude: lin_res,
                    residual_peak_to_peak: 2.0 * lin_res,
                    residual_window_max: f64::NAN,
                    residual_window_peak_to_peak: f64::NAN,
                    rotates: false,
                    quiet_time: ride.quiet_time(),
                },
                Statistics::default(),
                None,
            )
        } else if let Some(c) = &self.coupled {
            coupled::run_coupled(
                c,
                ride,
                self.options.residual_window_periods,
                self.options.sample_interval,
            )?
        } else {
            let out = simulate_ride(ride, &self.options).map_err(|e| self.budget_error(ride, e))?;
            (out.metrics, out.statistics, out.series)
        };
        Ok(Run {
            shaper,
            metrics,
            time_penalty,
            linear_transient_peak: lin_peak,
            linear_residual_amplitude: lin_res,
            statistics,
            series,
        })
    }

    /// Simulates `command` (absolute time, shaped or not, e.g. by
    /// [`Command::shaped_scheduled`]) on this scenario's robot, cable model and counterweight
    /// phases, as one unshaped-labelled run.
    ///
    /// # Errors
    /// As [`ResolvedScenario::simulate`].
    pub fn simulate_command(&self, command: Command) -> Result<Run, Error> {
        self.run(None, &self.ride(command)?)
    }

    /// Simulates every run (unshaped if compared or unshaped only, then shaped).
    ///
    /// # Errors
    /// A ride's parameter errors named by key path, or [`Error::Integration`].
    pub fn simulate(&self) -> Result<RideResult, Error> {
        let mut runs = Vec::with_capacity(2);
        if self.shaper.is_none() || self.compare_unshaped {
            runs.push(self.run(None, &self.ride(self.command.clone())?)?);
        }
        if let Some((kind, shaper)) = &self.shaper {
            let ride = self.shaped_ride(self.command.shaped(shaper))?;
            runs.push(self.run(Some(*kind), &ride)?);
        }
        Ok(RideResult {
            natural_frequency_hz: self.robot.natural_frequency_hz(self.robot.l_act),
            equilibrium_angle: self.robot.equilibrium_angle(self.robot.l_act),
            shaper_mode: self.shaper_mode,
            start_arc_length: self.path.cable_arc_length(self.start),
            runs,
        })
    }
}

/// Resolves and simulates `scenario`: the pure core used by the CLI and by sweeps (no I/O).
///
/// ```
/// use cableride::scenario::{Scenario, simulate};
/// let mut s = Scenario::default(); // thesis Table 7: 3 m, 0.3 m/s, 1 m/s², ZV vs unshaped
/// s.set("solver.method", "linear").unwrap();
/// let r = simulate(&s).unwrap();
/// assert!((r.natural_frequency_hz - 0.4747).abs() < 1e-4);
/// assert!(r.runs[1].metrics.residual_amplitude < 1e-3 * r.runs[0].metrics.residual_amplitude);
/// ```
///
/// # Errors
/// As [`Scenario::resolve`] and [`ResolvedScenario::simulate`].
pub fn simulate(scenario: &Scenario) -> Result<RideResult, Error> {
    scenario.resolve()?.simulate()
}

#[cfg(test)]
mod tests;
