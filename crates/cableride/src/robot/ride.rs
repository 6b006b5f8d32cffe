//! A ride: the path seen from the travelling robot ([`TravelPath`]), where on it the ride
//! happens ([`Placement`]) and the fully specified [`Ride`] (robot, path, commands, initial
//! state). See the [module docs](super) for the travel frame.

use super::loaded_path::LoadedPath;
use super::parameters::RobotParameters;
use super::path::{Path, PathPoint, StraightPath};
use crate::cable::Catenary;
use crate::error::ParameterError;
use cableride_shaping::Command;
use serde::{Deserialize, Serialize};

/// Direction of travel along the cable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Toward the right support (increasing arc length from the left support).
    #[default]
    Forward,
    /// Toward the left support.
    Backward,
}

/// The curve the pivot follows.
// The loaded path's tables (≈ 2 KB) live inline so paths stay `Copy` (a ride copies its
// path once; the right-hand side reads it by reference): no allocation, no indirection.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathModel {
    /// A catenary cable between two supports (arc length from the left support).
    Catenary(Catenary),
    /// A straight line (zero curvature), for tests and rigid rails.
    Straight(StraightPath),
    /// The locus of the robot's own loaded point on an elastic cable (`cable.model =
    /// "loaded"`, physics.md §13; arc length from the left support).
    Loaded(LoadedPath),
}

impl PathModel {
    /// Total arc length, m.
    pub fn length(&self) -> f64 {
        match self {
            PathModel::Catenary(c) => c.length(),
            PathModel::Straight(s) => s.length,
            PathModel::Loaded(p) => p.length(),
        }
    }
}

/// A path seen by the travelling robot: arc length `s` from the end it starts toward the end
/// it travels to, slope and curvature in the robot's frame (x forward). Travelling backward
/// is the mirror image: s = S − σ, slope φ → −φ, curvature unchanged (the centre of curvature
/// stays on the same side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TravelPath {
    model: PathModel,
    direction: Direction,
    length: f64,
    // Catenary fast path: sinh m = offset + rate·s in travel coordinates (sinh m(σ) =
    // σ/a − sinh b with σ = s forward, S − s backward), 1/a, and the slope's sign.
    sinh_offset: f64,
    sinh_rate: f64,
    inv_a: f64,
    slope_sign: f64,
}

impl TravelPath {
    /// `model` travelled in `direction`.
    pub fn new(model: PathModel, direction: Direction) -> Self {
        let length = model.length();
        let slope_sign = match direction {
            Direction::Forward => 1.0,
            Direction::Backward => -1.0,
        };
        let (sinh_offset, sinh_rate, inv_a) = match (&model, direction) {
            (PathModel::Catenary(c), Direction::Forward) => {
                (-c.b().sinh(), 1.0 / c.a(), 1.0 / c.a())
            }
            (PathModel::Catenary(c), Direction::Backward) => {
                (length / c.a() - c.b().sinh(), -1.0 / c.a(), 1.0 / c.a())
            }
            (PathModel::Straight(_) | PathModel::Loaded(_), _) => (f64::NAN, f64::NAN, f64::NAN),
        };
        Self {
            model,
            direction,
            length,
            sinh_offset,
            sinh_rate,
            inv_a,
            slope_sign,
        }
    }

    /// The underlying path.
    pub fn model(&self) -> &PathModel {
        &self.model
    }

    /// Direction of travel.
    pub fn direction(&self) -> Direction {
        self.direction
    }

    /// Total arc length, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Arc length from the left support (cable coordinates) of travel coordinate `s`, m.
    pub fn cable_arc_length(&self, s: f64) -> f64 {
        match self.direction {
            Direction::Forward => s,
            Direction::Backward => self.length - s,
        }
    }

    /// (cos φ, sin φ, κ) at travel coordinate `s` (m) in the robot's frame (x forward):
    /// φ the slope (positive uphill ahead), κ the curvature along the upward-left normal
    /// (1/m, positive on a sagging cable). Extrapolated analytically beyond the ends.
    #[inline]
    pub fn slope_and_curvature(&self, s: f64) -> (f64, f64, f64) {
        match &self.model {
            PathModel::Catenary(_) => {
                // Catenary::point_at_arc_length's formulas without x and y: cos φ = 1/cosh m,
                // sin φ = tanh m, κ = 1/(a cosh² m); one division and one square root.
                let sinh_m = self.sinh_offset + self.sinh_rate * s;
                let inv_cosh2 = 1.0 / (1.0 + sinh_m * sinh_m);
                let inv_cosh = inv_cosh2.sqrt();
                (
                    inv_cosh,
                    self.slope_sign * sinh_m * inv_cosh,
                    inv_cosh2 * self.inv_a,
                )
            }
            PathModel::Straight(p) => {
                let q = p.point_at(self.cable_arc_length(s));
                (q.cos_slope, self.slope_sign * q.sin_slope, q.curvature)
            }
            PathModel::Loaded(p) => {
                let q = p.point_at(self.cable_arc_length(s));
                (q.cos_slope, self.slope_sign * q.sin_slope, q.curvature)
            }
        }
    }

    /// The point of the path (cable coordinates: x from the left support, y up, slope toward
    /// increasing cable arc length) at travel coordinate `s`, m. For drawing the robot on its
    /// cable; the dynamics use [`Self::slope_and_curvature`].
    pub fn world_point(&self, s: f64) -> PathPoint {
        let sigma = self.cable_arc_length(s);
        match &self.model {
            PathModel::Catenary(c) => c.point_at_arc_length(sigma).into(),
            PathModel::Straight(p) => p.point_at(sigma),
            PathModel::Loaded(p) => p.point_at(sigma),
        }
    }

    /// Pivot acceleration (Ẍ, Ÿ), m/s², in the robot's frame at travel coordinate `s` (m) with
    /// path speed `v` (m/s) and path acceleration `a` (m/s²).
    #[inline]
    pub fn pivot_acceleration(&self, s: f64, v: f64, a: f64) -> (f64, f64) {
        let (c, sn, k) = self.slope_and_curvature(s);
        let centripetal = v * v * k;
        (a * c - centripetal * sn, a * sn + centripetal * c)
    }
}

/// Where on the path the ride happens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Placement {
    /// The ride ends at the support it travels toward (the suspension clamp at the tower: the
    /// thesis's acrobatic case).
    EndAtFarSupport,
    /// The ride starts at this arc length from the **left** support, m.
    StartArcLength(f64),
    /// The ride is centred on mid-span (mid arc length).
    MidSpan,
}

impl Placement {
    /// Start of a ride of `distance` metres in travel coordinates, m, checking that it fits.
    ///
    /// # Errors
    /// [`ParameterError`] naming `distance` or `start_arc_length` when the ride does not fit.
    pub fn start(&self, path: &TravelPath, distance: f64) -> Result<f64, ParameterError> {
        let length = path.length();
        if !(distance > 0.0 && distance <= length) {
            return Err(ParameterError::new(
                "distance",
                distance,
                "m",
                format!("(0, {length}] m (the cable's arc length)"),
            ));
        }
        match *self {
            Placement::EndAtFarSupport => Ok(length - distance),
            Placement::MidSpan => Ok(0.5 * (length - distance)),
            Placement::StartArcLength(sigma) => {
                let (lo, hi) = match path.direction() {
                    Direction::Forward => (0.0, length - distance),
                    Direction::Backward => (distance, length),
                };
                if !(sigma.is_finite() && sigma >= lo && sigma <= hi) {
                    return Err(ParameterError::new(
                        "start_arc_length",
                        sigma,
                        "m",
                        format!("[{lo}, {hi}] m (the ride must stay on the cable)"),
                    ));
                }
                Ok(match path.direction() {
                    Direction::Forward => sigma,
                    Direction::Backward => length - sigma,
                })
            }
        }
    }
}

/// A fully specified ride: robot, path, start, the two commands and the initial state.
#[derive(Debug, Clone, PartialEq)]
pub struct Ride {
    /// The robot (its `l_act` is the riding-phase offset used for the shaper's design).
    pub robot: RobotParameters,
    /// Path and direction of travel.
    pub path: TravelPath,
    /// Start position, travel coordinates, m.
    pub start: f64,
    /// Path-acceleration command in absolute time (s, m/s²), already shaped if shaping is
    /// wanted, starting from rest.
    pub command: Command,
    /// Counterweight offset at t = 0, m.
    pub initial_l_act: f64,
    /// Counterweight acceleration command l̈_act in absolute time (s, m/s²), from rest.
    pub counterweight: Command,
    /// Initial (θ − θ_eq, θ') at t = 0 (rad, rad/s); (0, 0) is rest at equilibrium.
    pub initial_offset: [f64; 2],
}

impl Ride {
    /// Checks the ride's own inputs (the robot is checked by [`RobotParameters::validate`]).
    pub fn validate(&self) -> Result<(), ParameterError> {
        crate::error::require_non_negative("initial_l_act", self.initial_l_act, "m")?;
        crate::error::require_finite("start", self.start, "m")?;
        crate::error::require_finite("initial_offset", self.initial_offset[0], "rad")?;
        crate::error::require_finite("initial_rate", self.initial_offset[1], "rad/s")?;
        Ok(())
    }

    /// Counterweight offset, rate and acceleration (m, m/s, m/s²) at time `t`, s.
    pub fn l_act(&self, t: f64) -> (f64, f64, f64) {
        (
            self.initial_l_act + self.counterweight.position(t),
            self.counterweight.velocity(t),
            self.counterweight.acceleration(t),
        )
    }

    /// Commanded path position (travel coordinates), speed and acceleration (m, m/s, m/s²) at
    /// time `t`, s.
    pub fn path_state(&self, t: f64) -> (f64, f64, f64) {
        (
            self.start + self.command.position(t),
            self.command.velocity(t),
            self.command.acceleration(t),
        )
    }

    /// Time of the last step of either command, s: afterwards the pivot rests and l_act is
    /// constant.
    pub fn quiet_time(&self) -> f64 {
        self.command.end_time().max(self.counterweight.end_time())
    }

    /// Start time of the ride command (its first step), s; 0 for an empty command.
    pub fn command_start(&self) -> f64 {
        self.command.steps().first().map_or(0.0, |s| s.time_s)
    }

    /// Duration of the ride command (first to last step), s.
    pub fn command_duration(&self) -> f64 {
        self.command.end_time() - self.command_start()
    }
}
