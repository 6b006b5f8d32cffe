//! Geometrically nonlinear lumped-mass cable carrying a moving mass (physics.md §5, the
//! reference dynamic model).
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
//! without it the small periodic part of δ still forced the cable at v/l_r). With it
//! the static deflection under the load converges to the elastic catenary's at second order at
//! the nodes (≈ order 1.3 half-way between them; 0.08 % at 160 segments on the thesis rod).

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

pub mod crossing;

pub use crossing::{Crossing, CrossingSettings, simulate_crossing};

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

/// Errors of the lumped-mass cable: the crate's [`Error`] (kept under its former name so
/// existing callers compile; prefer [`crate::Error`]).
pub type LumpedCableError = Error;

/// Positions and velocities of all N + 1 nodes (supports included), m and m/s, (x, y) with y up.
#[derive(Debug, Clone, PartialEq)]
pub struct CableState {
    /// Node positions r_i, m.
    pub positions: Vec<[f64; 2]>,
    /// Node velocities ṙ_i, m/s (zero at the supports).
    pub velocities: Vec<[f64; 2]>,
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

impl SimulationSettings {
    /// Check every field, naming the first one out of its domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_positive("max_step", self.max_step, "s")?;
        require_non_negative("settle_time", self.settle_time, "s")?;
        if self.snapshot_interval.is_nan() || self.snapshot_interval <= 0.0 {
            return Err(ParameterError::new(
                "snapshot_interval",
                self.snapshot_interval,
                "s",
                "(0, ∞]",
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

    fn n_nodes(&self) -> usize {
        self.params.segments + 1
    }

    fn n_dofs(&self) -> usize {
        2 * (self.params.segments - 1)
    }

    fn support(&self, i: usize) -> Option<[f64; 2]> {
        if i == 0 {
            Some([0.0, 0.0])
        } else if i == self.params.segments {
            Some([self.params.span, self.params.height_difference])
        } else {
            None
        }
    }

    fn node(&self, q: &[f64], i: usize) -> [f64; 2] {
        self.support(i)
            .unwrap_or_else(|| [q[2 * (i - 1)], q[2 * (i - 1) + 1]])
    }

    fn node_velocity(&self, v: &[f64], i: usize) -> [f64; 2] {
        if self.support(i).is_some() {
            [0.0, 0.0]
        } else {
            [v[2 * (i - 1)], v[2 * (i - 1) + 1]]
        }
    }

    fn dof(&self, i: usize) -> Option<usize> {
        self.support(i).is_none().then(|| 2 * (i - 1))
    }

    fn to_state(&self, q: &[f64], v: &[f64]) -> CableState {
        CableState {
            positions: (0..self.n_nodes()).map(|i| self.node(q, i)).collect(),
            velocities: (0..self.n_nodes())
                .map(|i| self.node_velocity(v, i))
                .collect(),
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
    fn spring_energy(&self, len: f64) -> f64 {
        let e = (len - self.rest).max(0.0);
        0.5 * self.stiffness * e * e
    }

    /// A starting shape: the continuous elastic catenary when it exists, else the chord.
    fn initial_positions(&self) -> Vec<f64> {
        let p = &self.params;
        let mut q = Vec::with_capacity(self.n_dofs());
        let elastic = (p.gravity > 0.0)
            .then(|| {
                ElasticCatenary::from_unstretched_length(
                    &CableProperties {
                        mass_per_length: p.mass_per_length,
                        axial_stiffness: p.axial_stiffness,
                        gravity: p.gravity,
                    },
                    p.span,
                    p.height_difference,
                    p.unstretched_length,
                )
                .ok()
            })
            .flatten();
        for i in 1..p.segments {
            let s = i as f64 * self.rest;
            match &elastic {
                Some(c) => {
                    let (x, y) = c.position(s);
                    q.extend_from_slice(&[x, y]);
                }
                None => {
                    let f = i as f64 / p.segments as f64;
                    q.extend_from_slice(&[f * p.span, f * p.height_difference]);
                }
            }
        }
        q
    }

    /// Static equilibrium, optionally with a stationary mass, by Newton's method with a
    /// backtracking line search, starting from the continuous elastic catenary.
    ///
    /// ```
    /// use cableride::cable::{CableProperties, ElasticCatenary};
    /// use cableride::cable::lumped::LumpedCable;
    /// let props = CableProperties { mass_per_length: 1.571, axial_stiffness: 3.65e7, gravity: 9.81 };
    /// let elastic = ElasticCatenary::from_span_sag(&props, 137.0, 2.5).unwrap();
    /// let cable = LumpedCable::from_elastic(&elastic, 80, 0.0, 0.0).unwrap();
    /// let state = cable.static_state(None).unwrap();
    /// // Lumping the weight at the nodes costs O(l_r²): 0.2 mm of sag with 80 segments.
    /// assert!((state.midspan_sag() - 2.5).abs() < 1e-3);
    /// ```
    pub fn static_state(&self, load: Option<StationaryMass>) -> Result<CableState, Error> {
        let q0 = self.initial_positions();
        self.static_state_from(q0, load)
    }

    fn static_state_from(
        &self,
        mut q: Vec<f64>,
        load: Option<StationaryMass>,
    ) -> Result<CableState, Error> {
        let load = self.validate_stationary(load)?;
        let n = self.n_dofs();
        let g = self.params.gravity;
        let weight_scale = (self.node_mass * g + load.map_or(0.0, |l| l.mass * g))
            .max(self.stiffness * self.rest * 1e-9);
        // Round-off floor: forces are differences of tensions of size T_max.
        let tension_scale = (0..self.params.segments)
            .map(|e| {
                let (a, b) = (self.node(&q, e), self.node(&q, e + 1));
                self.stiffness * ((b[0] - a[0]).hypot(b[1] - a[1]) - self.rest).abs()
            })
            .fold(0.0, f64::max);
        let tol = 1e-9 * weight_scale + 1e-12 * tension_scale;
        let mut r = vec![0.0; n];
        let mut k = BandedMatrix::zeros(n, 3);
        let residual = |q: &[f64], r: &mut [f64]| -> f64 {
            self.static_residual(q, load, r);
            r.iter().fold(0.0, |m, x| m.max(x.abs()))
        };
        let mut norm = residual(&q, &mut r);
        const MAX_ITER: usize = 200;
        for _ in 0..MAX_ITER {
            if norm <= tol {
                return Ok(self.to_state(&q, &vec![0.0; n]));
            }
            k.clear();
            self.add_tangent(&q, &q, 1.0, 0.0, &mut k);
            k.factorize()
                .map_err(|row| Error::LumpedSingular { time_s: 0.0, row })?;
            let mut dq = r.clone();
            k.solve_in_place(&mut dq);
            let mut step = 1.0;
            let mut trial = vec![0.0; n];
            let mut accepted = false;
            for _ in 0..40 {
                for (t, (qi, di)) in trial.iter_mut().zip(q.iter().zip(&dq)) {
                    *t = qi + step * di;
                }
                let mut rt = vec![0.0; n];
                let nt = residual(&trial, &mut rt);
                if nt.is_finite() && nt < norm {
                    q.copy_from_slice(&trial);
                    r = rt;
                    norm = nt;
                    accepted = true;
                    break;
                }
                step *= 0.5;
            }
            if !accepted {
                break;
            }
        }
        if norm <= 1e3 * tol {
            return Ok(self.to_state(&q, &vec![0.0; n]));
        }
        Err(Error::LumpedStaticNotConverged {
            iterations: MAX_ITER,
            residual_n: norm,
        })
    }

    fn validate_stationary(
        &self,
        load: Option<StationaryMass>,
    ) -> Result<Option<StationaryMass>, ParameterError> {
        if let Some(l) = load {
            require_non_negative("load_mass", l.mass, "kg")?;
            let len = self.params.unstretched_length;
            if !(l.material_position.is_finite() && (0.0..=len).contains(&l.material_position)) {
                return Err(ParameterError::new(
                    "load_material_position",
                    l.material_position,
                    "m",
                    format!("[0, {len}] m"),
                ));
            }
        }
        Ok(load)
    }

    /// The cell of material coordinate `s`: the node nearest to it.
    fn cell_of(&self, s: f64) -> usize {
        ((s / self.rest).round().max(0.0) as usize).min(self.params.segments)
    }

    /// Quadratic B-spline weights of a point load at material coordinate `s` in cell `cell`
    /// (module docs): w_k = B(s/l_r − k) for k = cell − 1, cell, cell + 1, with the ghost
    /// nodes beyond the supports folded back by linear extrapolation (r₋₁ = 2r₀ − r₁), so
    /// Σ w_k = 1 and Σ w_k r_k reproduces straight lines exactly.
    fn load_weights(&self, s: f64, cell: usize) -> LoadWeights {
        let n = self.params.segments as isize;
        let t = s / self.rest;
        let j = cell as isize;
        let basis = |u: f64| -> (f64, f64) {
            let a = u.abs();
            if a <= 0.5 {
                (0.75 - u * u, -2.0 * u)
            } else if a <= 1.5 {
                let r = 1.5 - a;
                (0.5 * r * r, -u.signum() * r)
            } else {
                (0.0, 0.0)
            }
        };
        let mut out: LoadWeights = [(cell, 0.0, 0.0); 3];
        let mut used = 0;
        let mut add = |k: isize, w: f64, d: f64| {
            let k = k.clamp(0, n) as usize;
            for e in out.iter_mut().take(used) {
                if e.0 == k {
                    e.1 += w;
                    e.2 += d;
                    return;
                }
            }
            if used < 3 {
                out[used] = (k, w, d);
                used += 1;
            }
        };
        for k in [j - 1, j, j + 1] {
            let (w, dw) = basis(t - k as f64);
            let dw = dw / self.rest;
            if k < 0 {
                add(0, 2.0 * w, 2.0 * dw);
                add(1, -w, -dw);
            } else if k > n {
                add(n, 2.0 * w, 2.0 * dw);
                add(n - 1, -w, -dw);
            } else {
                add(k, w, dw);
            }
        }
        out
    }

    /// P h_x/(2H) for a load of weight `force` (N) at `s` on the free-node positions `q`, m.
    fn kink_scale(&self, q: &[f64], s: f64, force: f64) -> f64 {
        let e = ((s / self.rest).floor().max(0.0) as usize).min(self.params.segments - 1);
        let (a, b) = (self.node(q, e), self.node(q, e + 1));
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let h = self.stiffness * (len - self.rest).max(0.0) * (b[0] - a[0]) / len;
        if h > 0.0 {
            force * (b[0] - a[0]) / (2.0 * h)
        } else {
            0.0
        }
    }

    /// Position of a load of weight `force` (N) at material coordinate `s` on `state`, m:
    /// the spread point Σ w_k r_k lowered by the sub-grid kink it cannot represent,
    /// δ = (P / 2H) Σ_a Σ_b w_a w_b |x_a − x_b| (module docs; H from the segment under the
    /// load). With `force` = 0 this is the plain spread point.
    pub fn load_point(&self, state: &CableState, s: f64, force: f64) -> [f64; 2] {
        let s = s.clamp(0.0, self.params.unstretched_length);
        let w = self.load_weights(s, self.cell_of(s));
        let mut p = [0.0; 2];
        for (k, wk, _) in w {
            p[0] += wk * state.positions[k][0];
            p[1] += wk * state.positions[k][1];
        }
        if force > 0.0 {
            let e = ((s / self.rest).floor().max(0.0) as usize).min(self.params.segments - 1);
            let (a, b) = (state.positions[e], state.positions[e + 1]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let h = self.stiffness * (len - self.rest).max(0.0) * (b[0] - a[0]) / len;
            let mut spread = 0.0;
            for (ka, wa, _) in w {
                for (kb, wb, _) in w {
                    spread += wa * wb * (state.positions[ka][0] - state.positions[kb][0]).abs();
                }
            }
            if h > 0.0 {
                p[1] -= force * spread / (2.0 * h);
            }
        }
        p
    }

    /// Out-of-balance nodal forces (internal + gravity + stationary load), N.
    fn static_residual(&self, q: &[f64], load: Option<StationaryMass>, r: &mut [f64]) {
        r.iter_mut().for_each(|x| *x = 0.0);
        self.add_spring_forces(q, q, 1.0, r);
        let g = self.params.gravity;
        for i in 1..self.params.segments {
            r[2 * (i - 1) + 1] -= self.node_mass * g;
        }
        if let Some(l) = load {
            let s = l.material_position;
            for (node, weight, _) in self.load_weights(s, self.cell_of(s)) {
                if let Some(d) = self.dof(node) {
                    r[d + 1] -= weight * l.mass * g;
                }
            }
        }
    }

    /// Adds `scale` × the spring forces to `r`. With q0 = q1 these are the forces at q;
    /// otherwise the discrete-gradient forces between q0 and q1 (module docs).
    fn add_spring_forces(&self, q0: &[f64], q1: &[f64], scale: f64, r: &mut [f64]) {
        for e in 0..self.params.segments {
            let (a0, b0) = (self.node(q0, e), self.node(q0, e + 1));
            let (a1, b1) = (self.node(q1, e), self.node(q1, e + 1));
            let d0 = [b0[0] - a0[0], b0[1] - a0[1]];
            let d1 = [b1[0] - a1[0], b1[1] - a1[1]];
            let (l0, l1) = (d0[0].hypot(d0[1]), d1[0].hypot(d1[1]));
            let tau = self.discrete_tension_ratio(l0, l1);
            if tau == 0.0 {
                continue;
            }
            let dm = [0.5 * (d0[0] + d1[0]), 0.5 * (d0[1] + d1[1])];
            let f = [scale * tau * dm[0], scale * tau * dm[1]];
            if let Some(i) = self.dof(e) {
                r[i] += f[0];
                r[i + 1] += f[1];
            }
            if let Some(i) = self.dof(e + 1) {
                r[i] -= f[0];
                r[i + 1] -= f[1];
            }
        }
    }

    /// τ = 2 [V(λ₁) − V(λ₀)] / (λ₁² − λ₀²); T/λ when λ₀ = λ₁.
    fn discrete_tension_ratio(&self, l0: f64, l1: f64) -> f64 {
        let (r, k) = (self.rest, self.stiffness);
        match (l0 > r, l1 > r) {
            (true, true) => k * (1.0 - 2.0 * r / (l0 + l1)),
            (false, false) => 0.0,
            _ => {
                let dv = self.spring_energy(l1) - self.spring_energy(l0);
                let dq = (l1 - l0) * (l1 + l0);
                if dq == 0.0 { 0.0 } else { 2.0 * dv / dq }
            }
        }
    }

    /// Adds `scale_k` × tangent stiffness (at the midpoint of q0, q1) and `scale_axial` × the
    /// axial part EA/l_r n nᵀ of taut segments (for the strain-rate damping) to `m`.
    fn add_tangent(
        &self,
        q0: &[f64],
        q1: &[f64],
        scale_k: f64,
        scale_axial: f64,
        m: &mut BandedMatrix,
    ) {
        for e in 0..self.params.segments {
            let a = mid(self.node(q0, e), self.node(q1, e));
            let b = mid(self.node(q0, e + 1), self.node(q1, e + 1));
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
            if len.is_nan() || len <= 0.0 {
                continue;
            }
            let n = [d[0] / len, d[1] / len];
            let taut = len > self.rest;
            let tension = if taut {
                self.stiffness * (len - self.rest)
            } else {
                0.0
            };
            let axial = if taut { self.stiffness } else { 0.0 };
            let geo = tension / len;
            let mut block = [[0.0; 2]; 2];
            for (p, row) in block.iter_mut().enumerate() {
                for (c, v) in row.iter_mut().enumerate() {
                    let nn = n[p] * n[c];
                    let eye = if p == c { 1.0 } else { 0.0 };
                    *v = scale_k * (axial * nn + geo * (eye - nn)) + scale_axial * axial * nn;
                }
            }
            add_pair_block(m, self.dof(e), self.dof(e + 1), &block);
        }
    }

    /// Small-oscillation natural frequencies about a static `state` (with the stationary mass
    /// `load`, if any, adding its inertia): the lowest `count` in-plane modes (with their
    /// symmetry) and the lowest `count` out-of-plane frequencies, Hz. Eigenvalues of
    /// K φ = ω² M φ by Sturm-count bisection (see `banded`), eigenvectors by inverse iteration.
    pub fn natural_modes(
        &self,
        state: &CableState,
        load: Option<StationaryMass>,
        count: usize,
    ) -> Result<(Vec<LumpedMode>, Vec<f64>), Error> {
        let load = self.validate_stationary(load)?;
        let (q, _) = self.split_state(state);
        let n = self.n_dofs();
        let mut k = BandedMatrix::zeros(n, LOAD_BANDWIDTH);
        self.add_tangent(&q, &q, 1.0, 0.0, &mut k);
        let mut m = BandedMatrix::zeros(n, LOAD_BANDWIDTH);
        let weights = load.map(|l| {
            let s = l.material_position;
            (l.mass, self.load_weights(s, self.cell_of(s)))
        });
        self.add_mass(&mut m, weights);
        let count = count.min(n / 2);
        let in_plane_omega2 =
            lowest_eigenvalues(&k, &m, LOAD_BANDWIDTH, count, 0.0).map_err(eigen_error)?;
        let mut modes = Vec::with_capacity(count);
        for &lam in &in_plane_omega2 {
            let vector = inverse_iteration(&k, &m, LOAD_BANDWIDTH, lam).map_err(eigen_error)?;
            // Vertical components: node i ↔ node N − i.
            let nodes = self.params.segments - 1;
            let y = |i: usize| vector[2 * i + 1];
            let (mut cross, mut norm) = (0.0, 0.0);
            for i in 0..nodes {
                cross += y(i) * y(nodes - 1 - i);
                norm += y(i) * y(i);
            }
            let corr = if norm > 0.0 { cross / norm } else { 0.0 };
            modes.push(LumpedMode {
                frequency_hz: lam.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
                symmetry: if corr >= 0.0 {
                    ModeSymmetry::Symmetric
                } else {
                    ModeSymmetry::Antisymmetric
                },
                mirror_correlation: corr,
            });
        }
        // Out of plane: one z per free node, stiffness T_e/λ_e between neighbours.
        let nodes = self.params.segments - 1;
        let mut kz = BandedMatrix::zeros(nodes, 2);
        let mut mz = BandedMatrix::zeros(nodes, 2);
        for e in 0..self.params.segments {
            let (a, b) = (self.node(&q, e), self.node(&q, e + 1));
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let kg = self.stiffness * (len - self.rest).max(0.0) / len;
            let (ia, ib) = (
                e.checked_sub(1).filter(|_| e >= 1),
                (e < nodes).then_some(e),
            );
            if let Some(i) = ia {
                kz.add(i, i, kg);
            }
            if let Some(i) = ib {
                kz.add(i, i, kg);
            }
            if let (Some(i), Some(j)) = (ia, ib) {
                kz.add(i, j, -kg);
                kz.add(j, i, -kg);
            }
        }
        for i in 0..nodes {
            mz.add(i, i, self.node_mass);
        }
        if let Some((mass, w)) = weights {
            for (na, wa, _) in w {
                for (nb, wb, _) in w {
                    if (1..=nodes).contains(&na) && (1..=nodes).contains(&nb) {
                        mz.add(na - 1, nb - 1, mass * wa * wb);
                    }
                }
            }
        }
        let out = lowest_eigenvalues(&kz, &mz, LOAD_BANDWIDTH, count.min(nodes), 0.0)
            .map_err(eigen_error)?
            .into_iter()
            .map(|lam| lam.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        Ok((modes, out))
    }

    /// Adds the mass matrix (node masses + the point mass spread by w wᵀ) to `m`.
    fn add_mass(&self, m: &mut BandedMatrix, load: Option<(f64, LoadWeights)>) {
        for i in 0..self.n_dofs() {
            m.add(i, i, self.node_mass);
        }
        if let Some((mass, w)) = load {
            for (na, wa, _) in w {
                for (nb, wb, _) in w {
                    if let (Some(a), Some(b)) = (self.dof(na), self.dof(nb)) {
                        m.add(a, b, mass * wa * wb);
                        m.add(a + 1, b + 1, mass * wa * wb);
                    }
                }
            }
        }
    }

    /// Total mechanical energy, J: kinetic (nodes and a stationary mass) + elastic + gravity
    /// (zero at y = 0).
    pub fn energy(&self, state: &CableState, load: Option<StationaryMass>) -> f64 {
        let g = self.params.gravity;
        let mut e = 0.0;
        for i in 1..self.params.segments {
            let (r, v) = (state.positions[i], state.velocities[i]);
            e += 0.5 * self.node_mass * (v[0] * v[0] + v[1] * v[1]) + self.node_mass * g * r[1];
        }
        for w in state.positions.windows(2) {
            e += self.spring_energy((w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
        }
        if let Some(l) = load {
            let s = l.material_position;
            let mut v = [0.0; 2];
            for (k, wk, _) in self.load_weights(s, self.cell_of(s)) {
                v[0] += wk * state.velocities[k][0];
                v[1] += wk * state.velocities[k][1];
            }
            let r = self.load_point(state, s, 0.0);
            e += 0.5 * l.mass * (v[0] * v[0] + v[1] * v[1]) + l.mass * g * r[1];
        }
        e
    }

    /// Free vibration from `initial` over `duration` (s) with steps of at most `max_step` (s),
    /// with an optional stationary mass.
    pub fn simulate_free(
        &self,
        initial: &CableState,
        load: Option<StationaryMass>,
        duration: f64,
        max_step: f64,
    ) -> Result<FreeResponse, Error> {
        require_non_negative("duration", duration, "s")?;
        require_positive("max_step", max_step, "s")?;
        let load = self.validate_stationary(load)?;
        let steps = (duration / max_step).ceil();
        if steps > 5e6 {
            return Err(Error::LumpedTooManySteps {
                steps,
                limit: 5_000_000,
            });
        }
        let steps = steps.max(1.0) as usize;
        let dt = duration / steps as f64;
        let (mut q, mut v) = self.split_state(initial);
        let seg_load = load.map(|l| SegmentLoad {
            mass: l.mass,
            cell: self.cell_of(l.material_position),
            s: [l.material_position; 3],
            s_dot: [0.0; 3],
            kink_scale: 0.0,
        });
        let mid_node = self.params.segments / 2;
        let mut out = FreeResponse {
            time: vec![0.0],
            energy: vec![self.energy(initial, load)],
            midspan_y: vec![initial.positions[mid_node][1]],
            final_state: initial.clone(),
        };
        let mut work = StepWork::new(self.n_dofs());
        for k in 0..steps {
            let t0 = k as f64 * dt;
            self.step(&mut q, &mut v, t0, dt, seg_load, &mut work)?;
            let state = self.to_state(&q, &v);
            out.time.push(t0 + dt);
            out.energy.push(self.energy(&state, load));
            out.midspan_y.push(state.positions[mid_node][1]);
            if k + 1 == steps {
                out.final_state = state;
            }
        }
        Ok(out)
    }

    /// One implicit step of length `dt` from (q, v) at `t0` (module docs), in place.
    fn step(
        &self,
        q: &mut [f64],
        v: &mut [f64],
        t0: f64,
        dt: f64,
        load: Option<SegmentLoad>,
        work: &mut StepWork,
    ) -> Result<usize, Error> {
        let n = self.n_dofs();
        let StepWork {
            q1,
            v1,
            r,
            f,
            p0,
            p1,
            seg0,
            jac,
        } = work;
        // Segment vectors and lengths at the step start, reused by every iteration.
        for (e, s0) in seg0.iter_mut().enumerate() {
            let (a, b) = (self.node(q, e), self.node(q, e + 1));
            let d = [b[0] - a[0], b[1] - a[1]];
            *s0 = [d[0], d[1], (d[0] * d[0] + d[1] * d[1]).sqrt()];
        }
        // Predictor v₁ = v₀. (Extrapolating the last step's change was measured: it does not
        // reduce the iterations, which are set by the stiff axial springs' Jacobian.)
        v1.copy_from_slice(v);
        let alpha = self.params.mass_damping;
        let beta = self.params.axial_damping;
        let g = self.params.gravity;
        self.generalized_momentum(q, v, load, 0, p0);
        let vscale = v.iter().fold(g * dt, |m, x| m.max(x.abs())).max(1e-9);
        const MAX_ITER: usize = 30;
        let mut last_update = f64::INFINITY;
        let mut refresh = false;
        for iter in 0..MAX_ITER {
            for i in 0..n {
                q1[i] = q[i] + 0.5 * dt * (v[i] + v1[i]);
            }
            // Residual R = p1 − p0 − dt · (forces at the midpoint).
            self.generalized_momentum(q1, v1, load, 2, p1);
            for i in 0..n {
                r[i] = p1[i] - p0[i];
            }
            f.iter_mut().for_each(|x| *x = 0.0);
            self.add_spring_forces_from(seg0, q1, f);
            for i in 1..self.params.segments {
                f[2 * (i - 1) + 1] -= self.node_mass * g;
            }
            for i in 0..n {
                f[i] -= alpha * self.node_mass * 0.5 * (v[i] + v1[i]);
            }
            if beta > 0.0 {
                self.add_axial_damping(q, q1, v, v1, beta, f);
            }
            if let Some(l) = load {
                self.add_load_forces(q, q1, v, v1, l, f);
            }
            for i in 0..n {
                r[i] -= dt * f[i];
            }
            if r.iter().any(|x| !x.is_finite()) {
                return Err(Error::LumpedNonFinite { time_s: t0 });
            }
            // Modified Newton: one factorisation per step, refreshed when the last update
            // shrank by less than REFRESH_RATIO (the Jacobian has drifted from the iterate).
            if iter == 0 || refresh {
                jac.clear();
                self.add_mass(
                    jac,
                    load.map(|l| (l.mass, self.load_weights(l.s[2], l.cell))),
                );
                for i in 0..n {
                    jac.add(i, i, 0.5 * dt * alpha * self.node_mass);
                }
                self.add_tangent(q, q1, 0.25 * dt * dt, 0.5 * dt * beta, jac);
                if let Some(l) = load {
                    self.add_load_jacobian(l, dt, jac);
                }
                jac.factorize()
                    .map_err(|row| Error::LumpedSingular { time_s: t0, row })?;
            }
            jac.solve_in_place(r);
            let mut update: f64 = 0.0;
            for i in 0..n {
                v1[i] -= r[i];
                update = update.max(r[i].abs());
            }
            if !update.is_finite() {
                return Err(Error::LumpedNonFinite { time_s: t0 });
            }
            // Converged, or stalled at the round-off floor (axial forces of size EA·ε carry
            // ~1e-16 EA of noise into the transverse equations; the update stops shrinking).
            let stalled = update <= ROUNDOFF_TOLERANCE * vscale && update > 0.5 * last_update;
            refresh = update > REFRESH_RATIO * last_update.min(vscale);
            last_update = update;
            if update <= STEP_TOLERANCE * vscale || stalled {
                for i in 0..n {
                    q[i] += 0.5 * dt * (v[i] + v1[i]);
                }
                v.copy_from_slice(v1);
                return Ok(iter + 1);
            }
        }
        Err(Error::LumpedStepNotConverged {
            time_s: t0,
            iterations: MAX_ITER,
            update_m_per_s: last_update,
        })
    }

    /// p = M v + m Nᵀ ṙ_m with the load's ξ, ξ̇ at `when` (0 start, 2 end), into `p`.
    fn generalized_momentum(
        &self,
        q: &[f64],
        v: &[f64],
        load: Option<SegmentLoad>,
        when: usize,
        p: &mut [f64],
    ) {
        for (pi, vi) in p.iter_mut().zip(v) {
            *pi = self.node_mass * vi;
        }
        if let Some(l) = load {
            let rdot = self.load_velocity(q, v, l, when);
            for (node, w, _) in self.load_weights(l.s[when], l.cell) {
                if let Some(d) = self.dof(node) {
                    p[d] += l.mass * w * rdot[0];
                    p[d + 1] += l.mass * w * rdot[1];
                }
            }
        }
    }

    /// [`Self::add_spring_forces`] with the step-start segments `seg0` = (dx, dy, λ₀) cached.
    fn add_spring_forces_from(&self, seg0: &[[f64; 3]], q1: &[f64], r: &mut [f64]) {
        for (e, s0) in seg0.iter().enumerate() {
            let (a1, b1) = (self.node(q1, e), self.node(q1, e + 1));
            let d1 = [b1[0] - a1[0], b1[1] - a1[1]];
            let l1 = (d1[0] * d1[0] + d1[1] * d1[1]).sqrt();
            let tau = self.discrete_tension_ratio(s0[2], l1);
            if tau == 0.0 {
                continue;
            }
            let fx = 0.5 * tau * (s0[0] + d1[0]);
            let fy = 0.5 * tau * (s0[1] + d1[1]);
            if let Some(i) = self.dof(e) {
                r[i] += fx;
                r[i + 1] += fy;
            }
            if let Some(i) = self.dof(e + 1) {
                r[i] -= fx;
                r[i + 1] -= fy;
            }
        }
    }

    /// ṙ_m = Σ w_k ṙ_k + ṡ Σ w_k' r_k at `when` (0 start, 1 midpoint, 2 end).
    fn load_velocity(&self, q: &[f64], v: &[f64], l: SegmentLoad, when: usize) -> [f64; 2] {
        let sd = l.s_dot[when];
        let mut out = [0.0; 2];
        let weights = self.load_weights(l.s[when], l.cell);
        for (k, w, dw) in weights {
            let (vk, rk) = (self.node_velocity(v, k), self.node(q, k));
            out[0] += w * vk[0] + sd * dw * rk[0];
            out[1] += w * vk[1] + sd * dw * rk[1];
        }
        if l.kink_scale != 0.0 {
            // d/dt of −δ(s): −ṡ · scale · 2 Σ w_a' w_b |a − b|.
            let mut slope = 0.0;
            for (ka, _, dwa) in weights {
                for (kb, wb, _) in weights {
                    slope += 2.0 * dwa * wb * (ka as f64 - kb as f64).abs();
                }
            }
            out[1] -= sd * l.kink_scale * slope;
        }
        out
    }

    /// Load forces at the midpoint: weight −m g w_k ŷ and the term m ṡ w_k' ṙ_m.
    fn add_load_forces(
        &self,
        q0: &[f64],
        q1: &[f64],
        v0: &[f64],
        v1: &[f64],
        l: SegmentLoad,
        f: &mut [f64],
    ) {
        let r0 = self.load_velocity(q0, v0, l, 0);
        let r1 = self.load_velocity(q1, v1, l, 2);
        let rm = mid(r0, r1);
        let sd = l.s_dot[1];
        let g = self.params.gravity;
        for (node, w, dw) in self.load_weights(l.s[1], l.cell) {
            if let Some(i) = self.dof(node) {
                f[i] += l.mass * sd * dw * rm[0];
                f[i + 1] += l.mass * (sd * dw * rm[1] - w * g);
            }
        }
    }

    /// Jacobian of the load terms with respect to the end velocities (module docs):
    /// J_ab += m c_b [w₁(a) − (dt/2) ṡ_m w_m'(a)] I with c_b = w₁(b) + ṡ₁ w₁'(b) dt/2; the
    /// mass part m w₁(a) w₁(b) is already added by `add_mass`, so only the rest goes here.
    fn add_load_jacobian(&self, l: SegmentLoad, dt: f64, jac: &mut BandedMatrix) {
        let end = self.load_weights(l.s[2], l.cell);
        let midpoint = self.load_weights(l.s[1], l.cell);
        let (sd1, sdm) = (l.s_dot[2], l.s_dot[1]);
        for (&(na, wa, _), &(_, _, dwm_a)) in end.iter().zip(&midpoint) {
            let Some(a) = self.dof(na) else { continue };
            for &(nb, wb, dwb) in &end {
                let Some(b) = self.dof(nb) else { continue };
                let cb = wb + sd1 * dwb * 0.5 * dt;
                let value = l.mass * (cb * (wa - 0.5 * dt * sdm * dwm_a) - wa * wb);
                jac.add(a, b, value);
                jac.add(a + 1, b + 1, value);
            }
        }
    }

    fn add_axial_damping(
        &self,
        q0: &[f64],
        q1: &[f64],
        v0: &[f64],
        v1: &[f64],
        beta: f64,
        f: &mut [f64],
    ) {
        for e in 0..self.params.segments {
            let a = mid(self.node(q0, e), self.node(q1, e));
            let b = mid(self.node(q0, e + 1), self.node(q1, e + 1));
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]);
            if len <= self.rest {
                continue;
            }
            let n = [d[0] / len, d[1] / len];
            let va = mid(self.node_velocity(v0, e), self.node_velocity(v1, e));
            let vb = mid(self.node_velocity(v0, e + 1), self.node_velocity(v1, e + 1));
            let rate = n[0] * (vb[0] - va[0]) + n[1] * (vb[1] - va[1]);
            let t = beta * self.stiffness * rate;
            if let Some(i) = self.dof(e) {
                f[i] += t * n[0];
                f[i + 1] += t * n[1];
            }
            if let Some(i) = self.dof(e + 1) {
                f[i] -= t * n[0];
                f[i + 1] -= t * n[1];
            }
        }
    }

    /// The robot crossing: a mass `mass` (kg) moving by `motion`, starting from the static
    /// equilibrium with the mass standing at its start. Records the trajectory under the load
    /// and the cable shape (module docs for the model and integrator).
    pub fn simulate_moving_mass(
        &self,
        mass: f64,
        motion: &LoadMotion,
        settings: &SimulationSettings,
    ) -> Result<MovingMassResponse, Error> {
        require_non_negative("load_mass", mass, "kg")?;
        settings.validate()?;
        motion.validate(self.params.unstretched_length)?;
        let clamp_s = |s: f64| s.clamp(0.0, self.params.unstretched_length);
        let t_motion = motion.end_time();
        let t_end = t_motion + settings.settle_time;
        let estimate = t_end / settings.max_step + self.params.segments as f64;
        if estimate > settings.max_steps as f64 {
            return Err(Error::LumpedTooManySteps {
                steps: estimate,
                limit: settings.max_steps,
            });
        }
        let unloaded = self.static_state(None)?;
        let start = clamp_s(motion.start());
        let (q_unloaded, _) = self.split_state(&unloaded);
        let initial = self.static_state_from(
            q_unloaded.clone(),
            Some(StationaryMass {
                mass,
                material_position: start,
            }),
        )?;
        let end_s = clamp_s(motion.position(t_motion));
        let final_static = self.static_state_from(
            q_unloaded,
            Some(StationaryMass {
                mass,
                material_position: end_s,
            }),
        )?;
        let weight = mass * self.params.gravity;
        let final_point = self.load_point(&final_static, end_s, weight);
        let final_static_deflection = unloaded.height_at_x(final_point[0]) - final_point[1];

        let breaks = self.breakpoints(motion, t_end);
        let (mut q, mut v) = self.split_state(&initial);
        let mut out = MovingMassResponse {
            time: Vec::new(),
            load_material_position: Vec::new(),
            load_x: Vec::new(),
            load_y: Vec::new(),
            deflection_under_load: Vec::new(),
            snapshots: Vec::new(),
            motion_end_time: t_motion,
            final_static_deflection,
            newton_iterations: 0,
            final_state: initial.clone(),
        };
        let record = |out: &mut MovingMassResponse, t: f64, state: &CableState| {
            let s = clamp_s(motion.position(t));
            let p = self.load_point(state, s, weight);
            out.time.push(t);
            out.load_material_position.push(s);
            out.load_x.push(p[0]);
            out.load_y.push(p[1]);
            out.deflection_under_load
                .push(unloaded.height_at_x(p[0]) - p[1]);
        };
        record(&mut out, 0.0, &initial);
        out.snapshots.push(ShapeSnapshot {
            time: 0.0,
            positions: initial.positions.clone(),
        });
        let mut next_snapshot = settings.snapshot_interval;
        let mut work = StepWork::new(self.n_dofs());
        for w in breaks.windows(2) {
            let (ta, tb) = (w[0], w[1]);
            if tb <= ta {
                continue;
            }
            let s_mid = clamp_s(motion.position(0.5 * (ta + tb)));
            let cell = self.cell_of(s_mid);
            let pieces = ((tb - ta) / settings.max_step).ceil().max(1.0) as usize;
            let dt = (tb - ta) / pieces as f64;
            for k in 0..pieces {
                let t0 = ta + k as f64 * dt;
                let t1 = if k + 1 == pieces { tb } else { t0 + dt };
                let times = [t0, 0.5 * (t0 + t1), t1];
                let mut s_pos = [0.0; 3];
                let mut s_dot = [0.0; 3];
                for c in 0..3 {
                    s_pos[c] = clamp_s(motion.position(times[c]));
                    // One-sided speeds at the step ends keep a jump inside the step out.
                    let tc = match c {
                        0 => times[0] + 1e-9 * dt,
                        2 => times[2] - 1e-9 * dt,
                        _ => times[1],
                    };
                    s_dot[c] = motion.velocity(tc);
                }
                let load = SegmentLoad {
                    mass,
                    cell,
                    s: s_pos,
                    s_dot,
                    kink_scale: self.kink_scale(&q, s_pos[0], weight),
                };
                out.newton_iterations +=
                    self.step(&mut q, &mut v, t0, t1 - t0, Some(load), &mut work)?;
                let state = self.to_state(&q, &v);
                record(&mut out, t1, &state);
                if t1 >= next_snapshot {
                    out.snapshots.push(ShapeSnapshot {
                        time: t1,
                        positions: state.positions.clone(),
                    });
                    next_snapshot += settings.snapshot_interval;
                }
                if t1 >= t_end {
                    out.final_state = state;
                }
            }
        }
        if out.snapshots.last().map(|s| s.time) != out.time.last().copied() {
            out.snapshots.push(ShapeSnapshot {
                time: *out.time.last().unwrap_or(&0.0),
                positions: out.final_state.positions.clone(),
            });
        }
        Ok(out)
    }

    /// Times where the stepper must stop: 0, segment crossings of the load, jumps of the
    /// commanded acceleration, the end of the motion, and `t_end`.
    fn breakpoints(&self, motion: &LoadMotion, t_end: f64) -> Vec<f64> {
        let t_motion = motion.end_time();
        let mut breaks = vec![0.0, t_motion.min(t_end), t_end];
        match motion {
            LoadMotion::ConstantSpeed {
                start,
                speed,
                distance,
            } => {
                // Cell boundaries sit half-way between nodes: s = (k + ½) l_r.
                let first = (start / self.rest - 0.5).floor() as isize + 1;
                let last = ((start + distance) / self.rest - 0.5).ceil() as isize;
                for k in first.max(0)..last {
                    breaks.push(((k as f64 + 0.5) * self.rest - start) / speed);
                }
            }
            LoadMotion::Command { command, .. } => {
                breaks.extend(command.steps().iter().map(|s| s.time_s));
                // Scan for crossings on a fine grid, then locate each by Brent.
                let samples = ((t_motion / 0.01).ceil() as usize).clamp(1, 10_000_000);
                let h = t_motion / samples as f64;
                let seg = |t: f64| (motion.position(t) / self.rest - 0.5).floor();
                for k in 0..samples {
                    let (a, b) = (k as f64 * h, (k + 1) as f64 * h);
                    let (sa, sb) = (seg(a), seg(b));
                    if sa != sb {
                        let boundary = (sa.max(sb) + 0.5) * self.rest;
                        if let Some(tc) = brent(|t| motion.position(t) - boundary, a, b, 1e-13, 200)
                        {
                            breaks.push(tc);
                        }
                    }
                }
            }
        }
        breaks.retain(|t| t.is_finite() && *t >= 0.0 && *t <= t_end);
        breaks.sort_by(f64::total_cmp);
        breaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * t_end.max(1.0));
        breaks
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

fn mid(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

/// Adds a segment's 2×2 block B to the matrix as [[B, −B], [−B, B]] over its end nodes' dofs.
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
