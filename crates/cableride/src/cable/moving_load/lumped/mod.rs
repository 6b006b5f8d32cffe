//! Geometrically nonlinear lumped-mass cable carrying a moving mass (physics.md §5, the
//! reference dynamic model).
//!
//! `impl LumpedCable` is split by concern: this file holds the types, construction and node
//! bookkeeping; `statics` the equilibrium and tangent stiffness; `modes` the small-oscillation
//! modes; `dynamics` the implicit time stepper and the runs; `load` the point mass's weights,
//! forces and Jacobian; [`crossing`] a case's whole crossing with modal damping; `rocking` the
//! robot standing on the cable and rocking, nonlinear, in the time domain
//! ([`LumpedCable::coupled_free_response`], physics.md §16).
//!
//! # Model
//!
//! The cable of unstretched length L₀ is cut into N segments of rest length l_r = L₀/N. Node
//! i (i = 0 … N) sits at r_i = (x_i, y_i) (y up); nodes 0 and N are the supports, at (0, 0)
//! and (L, h). Each interior node carries the mass μ l_r and its weight; the half-segment
//! masses next to the supports are carried by the supports. Segment e joins nodes e and e+1
//! with an axial spring that pulls but never pushes (a cable goes slack):
//!
//! T_e = (EA/l_r)(λ_e − l_r)⁺,  λ_e = |r_{e+1} − r_e|.
//!
//! Optional damping: mass-proportional α (1/s, force −α m_i ṙ_i on every node, like still
//! air) and axial strain-rate damping β (s, tension increment β EA λ̇_e/l_r in a taut segment,
//! the stiffness-proportional "structural" term). The static state does not depend on either.
//!
//! **Moving mass.** The robot (mass m) sits at material coordinate s(t) (unstretched arc length
//! from the left support, prescribed). Its position is spread over the three nodes nearest to
//! it with quadratic B-spline weights w_k(s) = B(s/l_r − k) (Σ w_k = 1, straight lines
//! reproduced exactly): r_m = Σ w_k r_k. With q the free node positions, the Lagrangian
//! ½ q̇ᵀMq̇ + ½ m |ṙ_m|² − V gives (the ∂T/∂q term cancels the ẇ term exactly)
//!
//! d/dt (M q̇ + m Wᵀ ṙ_m) = F(q) + F_g + Wᵀ m g⃗ + m ṡ W'ᵀ ṙ_m,
//! ṙ_m = W q̇ + ṡ W' q,
//!
//! where W spreads a point quantity onto the nodes with the weights w_k and W' with
//! dw_k/ds. The load's weight and its full inertia (including the Coriolis and centripetal
//! terms hidden in r̈_m = W q̈ + 2ṡ W' q̇ + ṡ² W'' q + s̈ W' q) act on the cable.
//!
//! Why B-splines: with linear interpolation along the straight segments the load's kink is
//! forced onto the nodes, its velocity changes direction at every node it passes and its
//! deflection carries a scallop of P l_r/(4H). Both repeat at the node-passing frequency v/l_r,
//! which for 200 segments on 137 m at 0.43 m/s is 0.63 Hz, right on a light conductor's loaded
//! fundamental: it drove a spurious ±5 cm oscillation of the robot on ASTER570. The C¹ spread
//! removes the velocity jumps and shrinks the scallop about tenfold.
//!
//! **Sub-grid kink.** A spread load cannot make the sharp kink a point load makes in the real
//! cable, so the spread point sits slightly above the true loaded point. Locally the cable is a
//! string of horizontal tension H, whose Green's function has the diagonal kink −|x − x'|/(2H);
//! the missing part of the load's own deflection is therefore δ = (P/2H) Σ_a Σ_b w_a w_b
//! |x_a − x_b|, which [`LumpedCable::load_point`] subtracts from the reported height, and
//! which the moving mass's path includes (a prescribed offset −δ(s) ŷ: ṙ_m gains −ṡ δ'(s) ŷ;
//! without it the small periodic part of δ still forced the cable at v/l_r). With it the
//! spread load's static deflection converges to the elastic catenary's at second order at the
//! nodes on the thesis rod (≈ order 1.3 half-way between them); on light conductors the
//! spread flattens the two inner segments, an error of order l_r (P/H)² that is first order
//! (physics.md §12). The moving-mass run uses this spread load.
//!
//! **Standing load: the exact kink** ([`LumpedCable::static_state`] and
//! [`LumpedCable::natural_modes`] with a [`StationaryMass`]). The load is a node of its own, P,
//! splitting the segment it stands in into two springs of rest lengths s − e l_r and
//! (e + 1) l_r − s; P carries the load's weight and mass (module `chain`, physics.md §12). The
//! polygon then kinks at the load exactly as the cable does, and the deflection under the
//! load and the loaded frequencies converge at second order on every preset (the rod,
//! ASTER570, Drake; 25–800 segments, `standing_robot_converges_at_second_order_on_every_preset`).

//! # Integrator
//!
//! The axial waves are fast (c = √(EA/μ) ≈ 5 km/s, period ≪ 1 ms for 0.7 m segments) and the
//! transverse ones slow (≈ 1 s), so an explicit scheme would need ~10⁶ steps for one crossing.
//! The stepper is implicit: the momentum equation is discretised by the midpoint rule with the
//! spring forces taken as a **discrete gradient** (Gonzalez 1996, *J. Nonlinear Sci.* 6:449;
//! for a spring of energy V(λ): force τ (r_{n+½}) with τ = 2 [V(λ₁) − V(λ₀)]/(λ₁² − λ₀²)),
//! which conserves the total energy of the undamped unloaded (or stationary-loaded) cable
//! exactly for any step size, up to the Newton tolerance. Each step is solved by a (modified)
//! Newton iteration on the end velocities with a banded (half-bandwidth 4) Jacobian. Steps never
//! cross a cell boundary of the moving mass (half-way between nodes, where its three nodes
//! change), a jump of its commanded acceleration, or the end of its motion.
//!
//! # Range of validity
//!
//! In-plane motion only for the dynamics (out-of-plane frequencies of the static state are
//! given separately). Discretisation: O(l_r²) in the static shape and the frequencies; the
//! deflection under the load keeps a small scallop (order 0.03 P l_r/H) between nodes.
//! The load moves along the unstretched cable (its speed is ṡ; the stretched speed is
//! ṡ(1 + T/EA), a 1e-3 difference for these conductors).

mod chain;
mod coupled;
pub mod crossing;
mod dynamics;
mod exact;
mod load;
mod modes;
mod ride;
mod rocking;
mod statics;

pub use coupled::{CoupledModes, RollInertia};
pub use crossing::{Crossing, CrossingSettings, LumpedDetails, simulate_crossing};
pub use exact::{CoupledMode, RockingBody};
pub use ride::{CoupledRide, CoupledRideSettings};
pub use rocking::{CoupledInitial, CoupledResponse, CoupledSettings};

use crate::cable::ElasticCatenary;
use crate::cable::elastic::CableProperties;
use crate::error::Error;
use crate::error::{ParameterError, require_finite, require_non_negative, require_positive};
use crate::numerics::banded::{BandedMatrix, EigenFailure, inverse_iteration, lowest_eigenvalues};
use crate::numerics::brent;
use cableride_shaping::Command;

/// Inputs of the lumped-mass cable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LumpedCableParams {
    /// Horizontal span L, m (> 0).
    pub span: f64,
    /// Height of the right support above the left one, m (finite).
    pub height_difference: f64,
    /// Unstretched cable length L₀, m (> 0).
    pub unstretched_length: f64,
    /// Mass per unstretched length μ, kg/m (> 0).
    pub mass_per_length: f64,
    /// Axial stiffness EA, N (> 0).
    pub axial_stiffness: f64,
    /// Gravitational acceleration g, m/s² (≥ 0; zero gives a pre-tensioned string).
    pub gravity: f64,
    /// Number of segments N (≥ 2).
    pub segments: usize,
    /// Mass-proportional damping α, 1/s (≥ 0).
    pub mass_damping: f64,
    /// Axial strain-rate damping β, s (≥ 0).
    pub axial_damping: f64,
}

impl LumpedCableParams {
    /// Check every field, naming the first one out of its domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_positive("span", self.span, "m")?;
        require_finite("height_difference", self.height_difference, "m")?;
        require_positive("unstretched_length", self.unstretched_length, "m")?;
        require_positive("mass_per_length", self.mass_per_length, "kg/m")?;
        require_positive("axial_stiffness", self.axial_stiffness, "N")?;
        require_non_negative("gravity", self.gravity, "m/s²")?;
        require_non_negative("mass_damping", self.mass_damping, "1/s")?;
        require_non_negative("axial_damping", self.axial_damping, "s")?;
        if !(2..=1_000_000).contains(&self.segments) {
            return Err(ParameterError::new(
                "segments",
                self.segments as f64,
                "",
                "[2, 1000000]",
            ));
        }
        Ok(())
    }
}

/// Positions and velocities of all N + 1 nodes (supports included), m and m/s, (x, y) with y up.
#[derive(Debug, Clone, PartialEq)]
pub struct CableState {
    /// Node positions r_i, m.
    pub positions: Vec<[f64; 2]>,
    /// Node velocities ṙ_i, m/s (zero at the supports).
    pub velocities: Vec<[f64; 2]>,
    /// The standing point mass as its own node (the exact kink), when the state carries one:
    /// [`LumpedCable::static_state`] with a load. (`None` in the moving-mass runs, whose load
    /// is spread over three nodes.)
    pub load: Option<LoadState>,
}

/// Position and velocity of a point mass on the cable, m and m/s, (x, y) with y up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadState {
    /// Position, m.
    pub position: [f64; 2],
    /// Velocity, m/s.
    pub velocity: [f64; 2],
}

impl CableState {
    /// Height of the polygon through the nodes at horizontal position `x` (m), m, by linear
    /// interpolation (x outside the span is clamped).
    pub fn height_at_x(&self, x: f64) -> f64 {
        let p = &self.positions;
        let k = p.partition_point(|r| r[0] < x).clamp(1, p.len() - 1);
        let (a, b) = (p[k - 1], p[k]);
        let t = if b[0] == a[0] {
            0.0
        } else {
            ((x - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0)
        };
        a[1] + t * (b[1] - a[1])
    }

    /// Mid-span sag, m: chord minus polygon height at x = L/2.
    pub fn midspan_sag(&self) -> f64 {
        let last = *self.positions.last().unwrap_or(&[0.0, 0.0]);
        0.5 * last[1] - self.height_at_x(0.5 * last[0])
    }
}

/// A stationary point mass on the cable (for statics and modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationaryMass {
    /// Mass, kg (≥ 0).
    pub mass: f64,
    /// Material coordinate (unstretched arc length from the left support), m.
    pub material_position: f64,
}

/// Symmetry class of an in-plane mode of a level span.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeSymmetry {
    /// Vertical motion symmetric about mid-span.
    Symmetric,
    /// Vertical motion antisymmetric about mid-span.
    Antisymmetric,
}

/// One small-oscillation mode of the static state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LumpedMode {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Symmetry of the vertical motion (by the sign of its mirror correlation).
    pub symmetry: ModeSymmetry,
    /// Mirror correlation Σ y_i y_{N−i} / Σ y_i² of the mode's vertical motion, in [−1, 1].
    pub mirror_correlation: f64,
}

/// How the moving mass moves along the cable (material coordinate, unstretched metres).
#[derive(Debug, Clone, PartialEq)]
pub enum LoadMotion {
    /// Constant speed from `start` (m) over `distance` (m) at `speed` (m/s, > 0), then at rest.
    ConstantSpeed {
        /// Start, m of unstretched length from the left support.
        start: f64,
        /// Speed along the cable, m/s (> 0).
        speed: f64,
        /// Distance travelled, m (≥ 0).
        distance: f64,
    },
    /// A commanded profile: position `start + command.position(t)`, at rest after it ends.
    Command {
        /// Start, m of unstretched length from the left support.
        start: f64,
        /// Acceleration command (exact step list).
        command: Command,
    },
}

impl LoadMotion {
    /// Time when the motion ends, s.
    pub fn end_time(&self) -> f64 {
        match self {
            Self::ConstantSpeed {
                speed, distance, ..
            } => distance / speed,
            Self::Command { command, .. } => command.end_time(),
        }
    }

    /// Material position s(t), m.
    pub fn position(&self, t: f64) -> f64 {
        let t = t.min(self.end_time()).max(0.0);
        match self {
            Self::ConstantSpeed { start, speed, .. } => start + speed * t,
            Self::Command { start, command } => start + command.position(t),
        }
    }

    /// Material speed ṡ(t), m/s.
    pub fn velocity(&self, t: f64) -> f64 {
        if t >= self.end_time() || t < 0.0 {
            return 0.0;
        }
        match self {
            Self::ConstantSpeed { speed, .. } => *speed,
            Self::Command { command, .. } => command.velocity(t),
        }
    }

    fn start(&self) -> f64 {
        match self {
            Self::ConstantSpeed { start, .. } | Self::Command { start, .. } => *start,
        }
    }

    fn validate(&self, unstretched_length: f64) -> Result<(), ParameterError> {
        let start = self.start();
        let in_cable = |name: &str, v: f64| {
            if v.is_finite() && (-1e-12..=unstretched_length * (1.0 + 1e-12)).contains(&v) {
                Ok(())
            } else {
                Err(ParameterError::new(
                    name,
                    v,
                    "m",
                    format!("[0, {unstretched_length}] m (along the unstretched cable)"),
                ))
            }
        };
        in_cable("start", start)?;
        if let Self::ConstantSpeed {
            speed, distance, ..
        } = self
        {
            require_positive("speed", *speed, "m/s")?;
            require_non_negative("distance", *distance, "m")?;
            in_cable("start + distance", start + distance)?;
        } else {
            let end = self.position(self.end_time());
            in_cable("start + command distance", end)?;
        }
        Ok(())
    }
}

/// Settings of a dynamic run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    /// Largest time step, s (> 0). 0.02 s resolves cable modes up to ~5 Hz well.
    pub max_step: f64,
    /// Time simulated after the motion ends, s (≥ 0): the residual vibration window.
    pub settle_time: f64,
    /// Interval between stored cable shapes, s (> 0; `f64::INFINITY` stores only the ends).
    pub snapshot_interval: f64,
    /// Largest number of steps allowed (guards against runs that would never finish).
    pub max_steps: usize,
}

impl Default for SimulationSettings {
    fn default() -> Self {
        Self {
            max_step: 0.02,
            settle_time: 0.0,
            snapshot_interval: f64::INFINITY,
            max_steps: 5_000_000,
        }
    }
}

/// Smallest lumped-mass time step, s.
pub const MIN_TIME_STEP_S: f64 = 1e-6;
/// Largest lumped-mass time step, s.
pub const MAX_TIME_STEP_S: f64 = 1.0;
/// Longest lumped-mass settle time after the ride, s (a day).
pub const MAX_SETTLE_TIME_S: f64 = 86_400.0;

impl SimulationSettings {
    /// Check every field, naming the first one out of its domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        // Real ranges (issue 13): a step above 1 s does not resolve the cable's modes (its
        // Newton iteration fails to converge), a settle time above a day is no settling, and
        // shapes are recorded at most once per step.
        require_positive("max_step", self.max_step, "s")?;
        if !(MIN_TIME_STEP_S..=MAX_TIME_STEP_S).contains(&self.max_step) {
            return Err(ParameterError::new(
                "max_step",
                self.max_step,
                "s",
                format!("[{MIN_TIME_STEP_S:e}, {MAX_TIME_STEP_S}]"),
            ));
        }
        require_non_negative("settle_time", self.settle_time, "s")?;
        if self.settle_time > MAX_SETTLE_TIME_S {
            return Err(ParameterError::new(
                "settle_time",
                self.settle_time,
                "s",
                format!("[0, {MAX_SETTLE_TIME_S:e}]"),
            ));
        }
        if self.snapshot_interval.is_nan() || self.snapshot_interval < self.max_step {
            return Err(ParameterError::new(
                "snapshot_interval",
                self.snapshot_interval,
                "s",
                format!(
                    "[max_step, ∞] = [{}, ∞] s",
                    crate::error::format_value(self.max_step)
                ),
            ));
        }
        Ok(())
    }
}

/// The cable's shape at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSnapshot {
    /// Time, s.
    pub time: f64,
    /// Node positions (x, y), m, y up.
    pub positions: Vec<[f64; 2]>,
}

/// Result of a moving-mass run: one row per time step (the first row is t = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct MovingMassResponse {
    /// Times, s.
    pub time: Vec<f64>,
    /// Material position of the load, m of unstretched length.
    pub load_material_position: Vec<f64>,
    /// Horizontal position of the load, m.
    pub load_x: Vec<f64>,
    /// Height of the load, m (y up).
    pub load_y: Vec<f64>,
    /// Drop of the load below the unloaded static cable at the same x, m (positive down).
    pub deflection_under_load: Vec<f64>,
    /// Stored cable shapes (t = 0, every `snapshot_interval`, and the last step).
    pub snapshots: Vec<ShapeSnapshot>,
    /// Time when the motion ended, s.
    pub motion_end_time: f64,
    /// Static deflection under the load at its final position, m (positive down).
    pub final_static_deflection: f64,
    /// Height of the node nearest mid-span (node N/2), m, at each recorded time.
    pub midspan_y: Vec<f64>,
    /// Height of that node in the static state with the load at its final position, m, and
    /// its horizontal position there, m.
    pub final_static_midspan: [f64; 2],
    /// Total Newton iterations over the run.
    pub newton_iterations: usize,
    /// Final state.
    pub final_state: CableState,
}

impl MovingMassResponse {
    /// Largest deflection under the load over the run, m (positive down).
    pub fn max_deflection_under_load(&self) -> f64 {
        self.deflection_under_load
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Residual semi-amplitude, m: max |deflection − final static deflection| after the motion
    /// ended (zero when no settle time was simulated).
    pub fn residual_semi_amplitude(&self) -> f64 {
        self.time
            .iter()
            .zip(&self.deflection_under_load)
            .filter(|(t, _)| **t >= self.motion_end_time)
            .map(|(_, d)| (d - self.final_static_deflection).abs())
            .fold(0.0, f64::max)
    }

    /// Residual semi-amplitude at the node nearest mid-span, m: max |y − y_static| of node N/2
    /// after the motion ended, about its static height with the load at its final position
    /// (zero when no settle time was simulated). Unlike [`Self::residual_semi_amplitude`] it
    /// does not vanish when the ride ends at a support.
    pub fn residual_semi_amplitude_midspan(&self) -> f64 {
        self.time
            .iter()
            .zip(&self.midspan_y)
            .filter(|(t, _)| **t >= self.motion_end_time)
            .map(|(_, y)| (y - self.final_static_midspan[1]).abs())
            .fold(0.0, f64::max)
    }
}

/// Result of a free-vibration run.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeResponse {
    /// Times, s.
    pub time: Vec<f64>,
    /// Total mechanical energy (kinetic + elastic + gravity), J, at each time.
    pub energy: Vec<f64>,
    /// Height of the node nearest mid-span, m, at each time.
    pub midspan_y: Vec<f64>,
    /// Final state.
    pub final_state: CableState,
}

/// The moving mass in one cell of the load spreading over one time step.
#[derive(Debug, Clone, Copy)]
struct SegmentLoad {
    mass: f64,
    /// Centre node j of the cell (the load's weights live on nodes j − 1, j, j + 1).
    cell: usize,
    /// Material position s (m) and speed ṡ (m/s) at step start, midpoint and end.
    s: [f64; 3],
    s_dot: [f64; 3],
    /// P h_x / (2H), m: scale of the sub-grid kink δ(s) = scale · Σ w_a w_b |a − b| that the
    /// load's path includes (module docs); 0 for a stationary mass.
    kink_scale: f64,
}

/// Weights w_k(s) (dimensionless) and their derivatives dw_k/ds (1/m) of the load on
/// up to three nodes.
type LoadWeights = [(usize, f64, f64); 3];

/// A lumped-mass cable model (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedCable {
    params: LumpedCableParams,
    rest: f64,
    node_mass: f64,
    stiffness: f64,
}

/// Half-bandwidth of matrices that carry the moving mass: its weights span three nodes, whose
/// x (or y) dofs lie up to 4 apart.
const LOAD_BANDWIDTH: usize = 4;
/// Tolerance on Newton velocity updates, relative to the velocity scale.
const STEP_TOLERANCE: f64 = 1e-9;
/// A Newton update larger than this fraction of the previous one triggers a new Jacobian.
const REFRESH_RATIO: f64 = 1e-2;
/// Updates below this (relative to the velocity scale) that no longer shrink are round-off.
const ROUNDOFF_TOLERANCE: f64 = 1e-8;

impl LumpedCable {
    /// A model from its parameters.
    pub fn new(params: LumpedCableParams) -> Result<Self, Error> {
        params.validate()?;
        let rest = params.unstretched_length / params.segments as f64;
        Ok(Self {
            params,
            rest,
            node_mass: params.mass_per_length * rest,
            stiffness: params.axial_stiffness / rest,
        })
    }

    /// The lumped model of an unloaded elastic catenary: same span, supports, unstretched
    /// length and material, `segments` segments, damping α (1/s) and β (s).
    pub fn from_elastic(
        cable: &ElasticCatenary,
        segments: usize,
        mass_damping: f64,
        axial_damping: f64,
    ) -> Result<Self, Error> {
        let p = cable.properties();
        Self::new(LumpedCableParams {
            span: cable.span(),
            height_difference: cable.height_difference(),
            unstretched_length: cable.unstretched_length(),
            mass_per_length: p.mass_per_length,
            axial_stiffness: p.axial_stiffness,
            gravity: p.gravity,
            segments,
            mass_damping,
            axial_damping,
        })
    }

    /// Parameters.
    pub fn params(&self) -> &LumpedCableParams {
        &self.params
    }

    /// Rest length of one segment l_r, m.
    pub fn segment_rest_length(&self) -> f64 {
        self.rest
    }

    #[inline]
    fn n_nodes(&self) -> usize {
        self.params.segments + 1
    }

    #[inline]
    fn n_dofs(&self) -> usize {
        2 * (self.params.segments - 1)
    }

    #[inline]
    fn support(&self, i: usize) -> Option<[f64; 2]> {
        if i == 0 {
            Some([0.0, 0.0])
        } else if i == self.params.segments {
            Some([self.params.span, self.params.height_difference])
        } else {
            None
        }
    }

    #[inline]
    fn node(&self, q: &[f64], i: usize) -> [f64; 2] {
        self.support(i)
            .unwrap_or_else(|| [q[2 * (i - 1)], q[2 * (i - 1) + 1]])
    }

    #[inline]
    fn node_velocity(&self, v: &[f64], i: usize) -> [f64; 2] {
        if self.support(i).is_some() {
            [0.0, 0.0]
        } else {
            [v[2 * (i - 1)], v[2 * (i - 1) + 1]]
        }
    }

    #[inline]
    fn dof(&self, i: usize) -> Option<usize> {
        self.support(i).is_none().then(|| 2 * (i - 1))
    }

    fn to_state(&self, q: &[f64], v: &[f64]) -> CableState {
        CableState {
            positions: (0..self.n_nodes()).map(|i| self.node(q, i)).collect(),
            velocities: (0..self.n_nodes())
                .map(|i| self.node_velocity(v, i))
                .collect(),
            load: None,
        }
    }

    fn split_state(&self, state: &CableState) -> (Vec<f64>, Vec<f64>) {
        let mut q = Vec::with_capacity(self.n_dofs());
        let mut v = Vec::with_capacity(self.n_dofs());
        for i in 1..self.params.segments {
            q.extend_from_slice(&state.positions[i]);
            v.extend_from_slice(&state.velocities[i]);
        }
        (q, v)
    }

    /// Spring energy of a segment of length `len`, J.
    #[inline]
    fn spring_energy(&self, len: f64) -> f64 {
        let e = (len - self.rest).max(0.0);
        0.5 * self.stiffness * e * e
    }
}

/// Reused buffers of the stepper.
struct StepWork {
    q1: Vec<f64>,
    v1: Vec<f64>,
    r: Vec<f64>,
    f: Vec<f64>,
    p0: Vec<f64>,
    p1: Vec<f64>,
    seg0: Vec<[f64; 3]>,
    jac: BandedMatrix,
}

impl StepWork {
    fn new(n: usize) -> Self {
        Self {
            q1: vec![0.0; n],
            v1: vec![0.0; n],
            r: vec![0.0; n],
            f: vec![0.0; n],
            p0: vec![0.0; n],
            p1: vec![0.0; n],
            seg0: vec![[0.0; 3]; n / 2 + 1],
            jac: BandedMatrix::zeros(n, LOAD_BANDWIDTH),
        }
    }
}

#[inline]
fn mid(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

/// Adds a segment's 2×2 block B to the matrix as [[B, −B], [−B, B]] over its end nodes' dofs.
#[inline]
fn add_pair_block(m: &mut BandedMatrix, a: Option<usize>, b: Option<usize>, block: &[[f64; 2]; 2]) {
    for (p, row) in block.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            if let Some(i) = a {
                m.add(i + p, i + c, v);
            }
            if let Some(j) = b {
                m.add(j + p, j + c, v);
            }
            if let (Some(i), Some(j)) = (a, b) {
                m.add(i + p, j + c, -v);
                m.add(j + p, i + c, -v);
            }
        }
    }
}

/// A failed eigen solve of the static state (no time: it happens before any step).
fn eigen_error(e: EigenFailure) -> Error {
    match e {
        EigenFailure::Singular { row } => Error::LumpedSingular { time_s: 0.0, row },
        EigenFailure::NonFinite => Error::LumpedNonFinite { time_s: 0.0 },
    }
}

#[cfg(test)]
mod tests;

/// One damped Newton step of the static solves: tries q + s·dq for s = 1, 1/2, … (40 halvings)
/// and keeps the first whose residual max-norm is finite and below `norm`, updating `q`, `r`
/// and `norm`; false when none is (the iteration has stalled).
fn backtracking_step(
    q: &mut [f64],
    dq: &[f64],
    r: &mut Vec<f64>,
    norm: &mut f64,
    residual: impl Fn(&[f64], &mut [f64]) -> f64,
) -> bool {
    let mut step = 1.0;
    let mut trial = vec![0.0; q.len()];
    for _ in 0..40 {
        for (t, (qi, di)) in trial.iter_mut().zip(q.iter().zip(dq)) {
            *t = qi + step * di;
        }
        let mut rt = vec![0.0; r.len()];
        let nt = residual(&trial, &mut rt);
        if nt.is_finite() && nt < *norm {
            q.copy_from_slice(&trial);
            *r = rt;
            *norm = nt;
            return true;
        }
        step *= 0.5;
    }
    false
}
