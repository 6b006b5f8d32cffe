//! The coupled modes of a scenario's robot on its conductor (`cableride modes`, physics.md §14,
//! §15): the scenario's robot standing on the lumped-mass model of its elastic conductor,
//! linearised at one position or at N positions along the span.
//!
//! **What is read.** The robot (`robot.*`, its riding `robot.l_act`), the span and sag
//! (`cable.*` as the completion rule gives them), the conductor (`cable.conductor`, default the
//! rod, `cable.mass_per_length`, `cable.axial_stiffness`: read whatever `cable.model` says,
//! since the analysis always stands the robot on the elastic cable), `cable.segments` (default
//! [`DEFAULT_MODES_SEGMENTS`]), `robot.roll_inertia` (default: derived from the body,
//! [`RobotParameters::roll_inertia_model`]) and `command.direction` (the robot faces its
//! direction of travel, which decides on which side of the pivot its counterweight hangs and so
//! its roll inertia on a slope). The rest of the scenario must resolve as for `simulate`.
//! `cable.damping_ratio` is refused (the modes are undamped) and `cable.kind = "straight"`
//! (a straight path has no conductor).
//!
//! **Where.** `at_x` (m from the left support, inside the span), else N positions
//! x_k = k L/(N + 1), k = 1 … N, else where the scenario's ride starts. The robot stands at
//! the material point of the unloaded cable above x (as `cable modes --with-load`); its loaded
//! pivot is reported.

use super::Scenario;
use super::resolve::conductor_cable;
use crate::cable::ElasticCatenary;
use crate::cable::lumped::{CoupledModes, LumpedCable, RockingBody, RollInertia};
use crate::error::{Error, ParameterError, format_approx, format_value};
use crate::robot::{Direction, MAX_LOADED_STRAIN, PathModel, RobotParameters};
use rayon::prelude::*;

/// Segments of the lumped cable when `cable.segments` is unset.
pub const DEFAULT_MODES_SEGMENTS: usize = 100;
/// Fewest segments `cable.segments` may give (fewer do not resolve a sagging cable's first
/// modes to a percent).
pub const MIN_MODES_SEGMENTS: usize = 8;
/// Most segments `cable.segments` may give.
pub const MAX_MODES_SEGMENTS: usize = 100_000;
/// Most positions of a map along the span.
pub const MAX_MODES_POSITIONS: usize = 10_000;
/// Largest positions × segments of one request (about 50 µs each on one core: 100 s at most).
pub const MODES_WORK_BUDGET: usize = 2_000_000;
/// Most modes of each family.
pub const MAX_MODES_COUNT: usize = 50;

/// Where to linearise and how many modes to report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModesRequest {
    /// One position, m from the left support (exclusive with `along_span`).
    pub at_x: Option<f64>,
    /// N positions k L/(N + 1), k = 1 … N (exclusive with `at_x`).
    pub along_span: Option<usize>,
    /// Modes of each family (in plane, out of plane).
    pub count: usize,
}

impl Default for ModesRequest {
    fn default() -> Self {
        Self {
            at_x: None,
            along_span: None,
            count: 6,
        }
    }
}

/// How the analysed position was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PositionSource {
    /// `at_x` given.
    Given,
    /// Where the scenario's ride starts.
    RideStart,
    /// A map along the span.
    AlongSpan,
}

impl PositionSource {
    /// `given`, `ride start` or `along span`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Given => "given",
            Self::RideStart => "ride start",
            Self::AlongSpan => "along span",
        }
    }
}

/// The coupled modes at one position.
#[derive(Debug, Clone, PartialEq)]
pub struct PositionModes {
    /// Horizontal position asked for, m from the left support.
    pub x_m: f64,
    /// Material coordinate where the robot stands (unstretched arc length from the left
    /// support), m.
    pub material_position_m: f64,
    /// The modes.
    pub modes: CoupledModes,
}

/// The coupled modes of a scenario (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ModesStudy {
    /// Conductor name (`rod`, `table4`, `aster570`, `drake`).
    pub conductor: String,
    /// Mass per length μ, kg/m.
    pub mass_per_length: f64,
    /// Axial stiffness EA, N.
    pub axial_stiffness: f64,
    /// Unstretched length L₀, m.
    pub unstretched_length_m: f64,
    /// Horizontal tension of the unloaded cable, N.
    pub horizontal_tension_n: f64,
    /// Segments of the lumped cable.
    pub segments: usize,
    /// Horizontal span, m.
    pub span_m: f64,
    /// Unloaded mid-span sag, m.
    pub sag_m: f64,
    /// The robot's mass on the cable, m_t + m_act, kg.
    pub robot_mass_kg: f64,
    /// The body the analysis stands on the cable.
    pub body: RockingBody,
    /// Where `robot.roll_inertia` came from: `given` or `derived`.
    pub roll_inertia_source: &'static str,
    /// The rigid-path rocking frequency √(g D / I_P) / 2π at `robot.l_act`, Hz (what
    /// `simulate` reports as natural_frequency_hz).
    pub rocking_rigid_path_hz: f64,
    /// How the positions were chosen.
    pub position_source: PositionSource,
    /// One entry per position, in ascending x.
    pub positions: Vec<PositionModes>,
}

/// Refusal of `key` with `value` for `reason`.
fn refuse(key: &str, value: String, reason: impl Into<String>) -> Error {
    Error::InvalidValue {
        key: key.into(),
        value,
        reason: reason.into(),
    }
}

impl RobotParameters {
    /// The roll inertia the coupled out-of-plane analysis uses (physics.md §15): the given
    /// `roll_inertia`, or, unset, the point masses' second moment about the pivot at the
    /// equilibrium angle (world axes, the robot facing `direction`) plus J_p.
    pub fn roll_inertia_model(&self, direction: Direction) -> RollInertia {
        if let Some(value) = self.roll_inertia {
            return RollInertia::Given(value);
        }
        let theta = self.equilibrium_angle(self.l_act);
        let (top, counterweight) = self.mass_positions(theta, self.l_act);
        let mirror = if direction == Direction::Backward {
            -1.0
        } else {
            1.0
        };
        let mut j = [0.0; 3];
        for (m, r) in [(self.m_t, top), (self.m_act, counterweight)] {
            let x = mirror * r[0];
            j[0] += m * x * x;
            j[1] += m * x * r[1];
            j[2] += m * r[1] * r[1];
        }
        RollInertia::Planar {
            second_moment: j,
            extra: self.pulley_inertia,
        }
    }
}

/// The coupled modes of `raw`'s robot on its conductor (module docs).
///
/// # Errors
/// Any key `simulate` would refuse; `cable.segments`, `cable.damping_ratio`, `cable.kind`,
/// `robot.roll_inertia` out of range or unused; `at_x`, `along_span`, `count` out of range
/// (named so); a conductor that cannot carry the robot (named by `cable.conductor`, or
/// `cable.mass_per_length` when that was given).
pub fn coupled_modes_for_scenario(
    raw: &Scenario,
    request: &ModesRequest,
) -> Result<ModesStudy, Error> {
    let count = request.count;
    if !(1..=MAX_MODES_COUNT).contains(&count) {
        return Err(ParameterError::new(
            "count",
            count as f64,
            "",
            format!("[1, {MAX_MODES_COUNT}]"),
        )
        .into());
    }
    let c = &raw.cable;
    if let Some(z) = c.damping_ratio {
        return Err(refuse(
            "cable.damping_ratio",
            format_value(z),
            "the coupled modes are undamped (the key belongs to cable.model = \"coupled\", \
             the damped ride)",
        ));
    }
    let segments = c.segments.unwrap_or(DEFAULT_MODES_SEGMENTS);
    if !(MIN_MODES_SEGMENTS..=MAX_MODES_SEGMENTS).contains(&segments) {
        return Err(ParameterError::new(
            "cable.segments",
            segments as f64,
            "",
            format!("[{MIN_MODES_SEGMENTS}, {MAX_MODES_SEGMENTS}]"),
        )
        .into());
    }
    // The ride scenario without the keys only `modes` reads: it must resolve as `simulate`'s.
    let mut ride = raw.clone();
    ride.cable.segments = None;
    ride.cable.conductor = None;
    ride.cable.mass_per_length = None;
    ride.cable.axial_stiffness = None;
    ride.cable.model = super::CableModel::Rigid;
    ride.robot.roll_inertia = None;
    let resolved = ride.resolve()?;
    let robot = resolved.robot;
    if let Some(v) = raw.robot.roll_inertia {
        crate::error::require_positive("robot.roll_inertia", v, "kg m²")?;
        if v > crate::robot::MAX_INERTIA {
            return Err(ParameterError::new(
                "robot.roll_inertia",
                v,
                "kg m²",
                format!("(0, {:e}]", crate::robot::MAX_INERTIA),
            )
            .into());
        }
    }
    let robot = RobotParameters {
        roll_inertia: raw.robot.roll_inertia,
        ..robot
    };
    let PathModel::Catenary(cat) = *resolved.path.model() else {
        return Err(refuse(
            "cable.kind",
            "straight".into(),
            "the coupled modes need cable.kind = \"catenary\" (a conductor with sag)",
        ));
    };
    let span = cat.span();
    let (name, elastic) = conductor_cable(c, &robot, &cat)?;
    let (x, source) = positions(request, &resolved, span)?;
    if x.len().saturating_mul(segments) > MODES_WORK_BUDGET {
        return Err(ParameterError::new(
            "along_span",
            x.len() as f64,
            "",
            format!(
                "[1, {}] with cable.segments = {segments} (positions × segments ≤ \
                 {MODES_WORK_BUDGET:e})",
                (MODES_WORK_BUDGET / segments).clamp(1, MAX_MODES_POSITIONS)
            ),
        )
        .into());
    }
    let mass = robot.m_t + robot.m_act;
    let body = RockingBody {
        mass,
        moment: robot.restoring_moment(robot.l_act),
        inertia: robot.inertia(robot.l_act),
    };
    let roll = robot.roll_inertia_model(resolved.path.direction());
    let cannot_carry = |x: f64, reason: String| {
        let (key, value) = match (c.mass_per_length, c.axial_stiffness) {
            (Some(v), _) => ("cable.mass_per_length", format_value(v)),
            (None, Some(v)) => ("cable.axial_stiffness", format_value(v)),
            _ => ("cable.conductor", name.clone()),
        };
        let p = elastic.properties();
        refuse(
            key,
            value,
            format!(
                "the conductor (μ = {} kg/m, EA = {} N) cannot carry the robot's {} N at x = {} m: \
                 {reason}",
                format_approx(p.mass_per_length),
                format_approx(p.axial_stiffness),
                format_approx(mass * robot.gravity),
                format_approx(x)
            ),
        )
    };
    let cable = LumpedCable::from_elastic(&elastic, segments, 0.0, 0.0)?;
    let unloaded = cable
        .static_state(None)
        .map_err(|e| cannot_carry(0.5 * span, format!("no unloaded equilibrium: {e}")))?;
    let single = x.len() == 1;
    // Positions are independent: in parallel on the current rayon pool, in order.
    let out = x
        .par_iter()
        .map(|&xk| {
            check_strain(&elastic, xk, mass * robot.gravity).map_err(|r| cannot_carry(xk, r))?;
            let s = elastic.material_at_x(xk);
            let modes = cable
                .coupled_modes(&unloaded, &body, roll, s, count, single)
                .map_err(|e| match e {
                    Error::Parameter(p) if p.name == "roll_inertia" => p.prefixed("robot.").into(),
                    Error::LumpedStaticNotConverged { .. } => cannot_carry(xk, e.to_string()),
                    other => other,
                })?;
            Ok(PositionModes {
                x_m: xk,
                material_position_m: s,
                modes,
            })
        })
        .collect::<Vec<Result<_, Error>>>()
        .into_iter()
        // The leftmost failure, whatever thread met it first.
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(ModesStudy {
        conductor: name,
        mass_per_length: elastic.properties().mass_per_length,
        axial_stiffness: elastic.properties().axial_stiffness,
        unstretched_length_m: elastic.unstretched_length(),
        horizontal_tension_n: elastic.horizontal_tension(),
        segments,
        span_m: span,
        sag_m: cat.midspan_sag(),
        robot_mass_kg: mass,
        body,
        roll_inertia_source: if robot.roll_inertia.is_some() {
            "given"
        } else {
            "derived"
        },
        rocking_rigid_path_hz: robot.natural_frequency_hz(robot.l_act),
        position_source: source,
        positions: out,
    })
}

/// The positions of `request` on a span of `span` m.
fn positions(
    request: &ModesRequest,
    resolved: &super::ResolvedScenario,
    span: f64,
) -> Result<(Vec<f64>, PositionSource), Error> {
    let inside = |name: &str, x: f64, what: &str| {
        if x.is_finite() && x > 0.0 && x < span {
            Ok(x)
        } else {
            Err(ParameterError::new(
                name,
                x,
                "m",
                format!(
                    "(0, {}) m ({what}: the robot stands on the span, not on a support)",
                    format_value(span)
                ),
            ))
        }
    };
    match (request.at_x, request.along_span) {
        (Some(_), Some(n)) => Err(refuse(
            "along_span",
            n.to_string(),
            "give at_x (one position) or along_span (a map), not both",
        )),
        (Some(x), None) => Ok((vec![inside("at_x", x, "the span")?], PositionSource::Given)),
        (None, Some(n)) => {
            if !(1..=MAX_MODES_POSITIONS).contains(&n) {
                return Err(ParameterError::new(
                    "along_span",
                    n as f64,
                    "",
                    format!("[1, {MAX_MODES_POSITIONS}]"),
                )
                .into());
            }
            let step = span / (n + 1) as f64;
            Ok((
                (1..=n).map(|k| k as f64 * step).collect(),
                PositionSource::AlongSpan,
            ))
        }
        (None, None) => {
            let x = resolved.path.world_point(resolved.start).x;
            Ok((
                vec![inside("at_x", x, "unset: where the ride starts")?],
                PositionSource::RideStart,
            ))
        }
    }
}

/// `Err(reason)` when the robot's weight `force` (N) at `x` (m) strains the elastic cable by
/// more than [`MAX_LOADED_STRAIN`] or has no exact equilibrium.
fn check_strain(elastic: &ElasticCatenary, x: f64, force: f64) -> Result<(), String> {
    let (_, loaded) = elastic
        .point_load_deflection(x, force)
        .map_err(|e| e.to_string())?;
    let (left, right) = loaded.support_tensions();
    let strain = left.max(right) / elastic.properties().axial_stiffness;
    if strain > MAX_LOADED_STRAIN {
        return Err(format!(
            "its strain would be {} (the model holds up to {MAX_LOADED_STRAIN})",
            format_approx(strain)
        ));
    }
    Ok(())
}
