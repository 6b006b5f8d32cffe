//! The thesis's "two spring-mass" cable model (thesis §2.1–2.3, eqs. 6–16, Fig. 24;
//! physics.md §2), as published and corrected, with its moving-load response.
//!
//! # Model
//!
//! A load of mass m at horizontal position x on the catenary hangs from two springs anchored
//! at the supports. Its vertical deflection y (positive down, from the unloaded cable) obeys
//!
//! m ÿ + c ẏ + K(x) y = m g,
//!
//! with the equivalent stiffness K(x) = k₁ + k₂ of the two springs:
//!
//! | variant | k_i |
//! |---|---|
//! | [`StiffnessModel::AsPublished`] (eqs. 8, 10, 14) | (EA / l_i) sin² θ_i, l_i the *arc* lengths to each support (eqs. 6–7), θ₁ = atan(\|y(x)\| / x), θ₂ = atan(\|y(x)\| / (L − x)) (eqs. 9, 11) |
//! | [`StiffnessModel::Corrected`] (physics.md §2) | (EA / c_i) sin² θ_i + (T_i / c_i) cos² θ_i, c_i the *chord* lengths, T_i = H / cos θ_i, H the cable's horizontal tension |
//!
//! The as-published springs are untensioned bars: the cable's tension stiffness is missing.
//! ω(x) = √(K(x)/m) (eq. 16) is the load bouncing on massless springs, not a natural
//! frequency of the cable (those are 0.35–0.77 Hz for the Table 1 span, physics.md §5).
//! At the supports K is infinite (l_i → 0 with sin θ_i finite).
//!
//! # Moving load
//!
//! The thesis's "1000 bodies per metre" are uncoupled, and its algorithm (Fig. 24: the end
//! condition of one body is the initial condition of the next) is exactly one mass on a spring
//! whose stiffness changes in steps: the load moves at speed v in steps d (default 1 mm), and
//! over each step K is held constant. Each step is then a constant-coefficient linear ODE
//! propagated here **exactly** in closed form ([`propagate_segment`]: under-, critically- and
//! over-damped), so the stepping result has no integration error at all. The same model with
//! K(x₀ + v t) varying continuously is [`TwoSpringModel::response_continuous`] (classical RK4
//! with a step that resolves the local period); the stepping result converges to it as d → 0.
//!
//! The load starts at rest in static equilibrium y = m g / K(x₀) and travels toward the right
//! support; it must stop short of it (K is infinite there). After it stops, the mass vibrates
//! freely on the spring K(x_end): the residual (semi-)amplitude is exact,
//! √(u² + ((u̇ + σ u)/ω_d)²) with u the offset from the new equilibrium.
//!
//! # Damping
//!
//! The thesis never gives C_eq. [`TwoSpringDamping::Ratio`] (the default, from
//! [`Conductor::damping_ratio`], 0 by default) keeps a constant local damping ratio ζ, i.e.
//! c(x) = 2 ζ √(K(x) m); [`TwoSpringDamping::Coefficient`] fixes c in N·s/m, so the local ratio
//! varies with K and can exceed 1 near mid-span.

use crate::cable::catenary::Catenary;
use crate::cable::compare::LoadTrajectory;
use crate::cable::conductor::{Conductor, MovingLoad};
use crate::error::Error;
use crate::error::{ParameterError, require_non_negative, require_positive};
pub use crate::numerics::sdof::propagate_segment;
use crate::numerics::sdof::{free_vibration_semi_amplitude, small_sin_cos};
use crate::ode::rk4::{self, DynSystem, Rk4Workspace};

/// Largest number of stepping segments (or continuous-model output samples) per ride.
const MAX_SEGMENTS: f64 = 1e7;
/// Largest RK4 work (steps) the continuous model accepts per ride.
const MAX_RK4_STEPS: f64 = 5e7;

/// Which spring stiffness the model uses (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StiffnessModel {
    /// Thesis eqs. 6–15 exactly as printed: arc lengths, bar stiffness only.
    #[default]
    AsPublished,
    /// Chord lengths plus the cable's tension stiffness (physics.md §2).
    Corrected,
}

/// Viscous damping of the load on its springs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TwoSpringDamping {
    /// Constant local damping ratio ζ in [0, 1): c(x) = 2 ζ √(K(x) m).
    Ratio(f64),
    /// Constant damping coefficient c ≥ 0, N·s/m.
    Coefficient(f64),
}

/// Which stiffness each constant-stiffness step uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SegmentRule {
    /// K at the end of the step, the thesis's Fig. 24 (the body at Q(X) + n d receives the end
    /// condition of the body at Q(X) + (n − 1) d): first order in d.
    #[default]
    AtSegmentEnd,
    /// K at the start of the step: first order in d.
    AtSegmentStart,
    /// K at the middle of the step: second order in d.
    AtMidpoint,
}

/// Options of the stepping algorithm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteppingOptions {
    /// Largest step d, m (the thesis uses 0.001 m). The ride is cut into ⌈distance/d⌉ equal
    /// steps so it ends exactly at x₀ + distance.
    pub step: f64,
    /// Where in each step K is evaluated.
    pub rule: SegmentRule,
}

impl Default for SteppingOptions {
    fn default() -> Self {
        Self {
            step: 1e-3,
            rule: SegmentRule::AtSegmentEnd,
        }
    }
}

/// Stiffness and frequency of the load at one position (thesis Figs. 22–23).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyPoint {
    /// X = x / L, dimensionless.
    pub x_over_span: f64,
    /// Equivalent stiffness K(x), N/m.
    pub stiffness: f64,
    /// ω(x) = √(K/m), rad/s.
    pub omega: f64,
    /// ω / 2π, Hz.
    pub frequency_hz: f64,
}

/// The two spring-mass model of one conductor carrying one load mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoSpringModel {
    catenary: Catenary,
    axial_stiffness: f64,
    horizontal_tension: f64,
    mass: f64,
    gravity: f64,
    stiffness_model: StiffnessModel,
    damping: TwoSpringDamping,
}

impl TwoSpringModel {
    /// The model for `conductor` carrying `load` (its mass m and gravity g; the ride's speed,
    /// start and distance are given to the response methods), damping ratio from
    /// `conductor.damping_ratio`.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming the first input outside its domain, or
    /// [`Error::CatenaryNoSolution`].
    pub fn new(
        conductor: &Conductor,
        load: &MovingLoad,
        stiffness_model: StiffnessModel,
    ) -> Result<Self, Error> {
        conductor.validate()?;
        let mass = require_positive("load_mass", load.mass, "kg")?;
        let gravity = require_positive("gravity", load.gravity, "m/s²")?;
        let catenary = conductor.catenary()?;
        Ok(Self {
            catenary,
            axial_stiffness: conductor.axial_stiffness(),
            horizontal_tension: catenary.horizontal_tension(conductor.weight_per_length(gravity)),
            mass,
            gravity,
            stiffness_model,
            damping: TwoSpringDamping::Ratio(conductor.damping_ratio),
        })
    }

    /// Same model with another damping law (validated here: ratio in [0, 1), coefficient ≥ 0).
    pub fn with_damping(mut self, damping: TwoSpringDamping) -> Result<Self, Error> {
        match damping {
            TwoSpringDamping::Ratio(z) => {
                require_non_negative("damping_ratio", z, "")?;
                if z >= 1.0 {
                    return Err(ParameterError::new(
                        "damping_ratio",
                        z,
                        "",
                        "[0, 1) (under-damped)",
                    )
                    .into());
                }
            }
            TwoSpringDamping::Coefficient(c) => {
                require_non_negative("damping_coefficient", c, "N·s/m")?;
            }
        }
        self.damping = damping;
        Ok(self)
    }

    /// The unloaded cable's catenary.
    pub fn catenary(&self) -> &Catenary {
        &self.catenary
    }

    /// Span L, m.
    pub fn span(&self) -> f64 {
        self.catenary.span()
    }

    /// Load mass m, kg.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// The stiffness variant.
    pub fn stiffness_model(&self) -> StiffnessModel {
        self.stiffness_model
    }

    /// Equivalent stiffness K(x), N/m, at horizontal position `x` (m); +∞ at and beyond the
    /// supports.
    pub fn stiffness(&self, x: f64) -> f64 {
        if !(x > 0.0 && x < self.span()) {
            return f64::INFINITY;
        }
        let u = x / (2.0 * self.catenary.a());
        let w = u - self.catenary.b();
        self.stiffness_from(x, u.sinh(), u.cosh(), w.sinh(), w.cosh())
    }

    /// K(x) from the hyperbolic functions of u = x/2a and w = u − b (level span, b = L/2a).
    /// In the catenary's cancellation-free product forms:
    /// drop −y(x) = −2a sinh u sinh w, arc length to the left support l₁ = 2a sinh u cosh w,
    /// to the right support l₂ = −2a cosh u sinh w.
    fn stiffness_from(&self, x: f64, sinh_u: f64, cosh_u: f64, sinh_w: f64, cosh_w: f64) -> f64 {
        let two_a = 2.0 * self.catenary.a();
        let drop = -two_a * sinh_u * sinh_w; // > 0 below the level supports
        let right = self.span() - x;
        let ea = self.axial_stiffness;
        match self.stiffness_model {
            StiffnessModel::AsPublished => {
                let l1 = two_a * sinh_u * cosh_w;
                let l2 = -two_a * cosh_u * sinh_w;
                // sin²(atan r) = r² / (1 + r²) = y² / (y² + h²), r = |y| / horizontal run h.
                // EA y² [1/(l₁ (y² + x²)) + 1/(l₂ (y² + (L − x)²))] over one division.
                let drop2 = drop * drop;
                let left_den = l1 * (drop2 + x * x);
                let right_den = l2 * (drop2 + right * right);
                ea * drop2 * (left_den + right_den) / (left_den * right_den)
            }
            StiffnessModel::Corrected => {
                let h = self.horizontal_tension;
                // With chord c and horizontal run b: sin² θ = y²/c², cos θ = b/c,
                // T/c cos² θ = (H c / b)(b²/c³) = H b / c².
                let spring = |b: f64| {
                    let c2 = b * b + drop * drop;
                    let c = c2.sqrt();
                    ea / c * (drop * drop / c2) + h * b / c2
                };
                spring(x) + spring(right)
            }
        }
    }

    /// ω(x) = √(K(x)/m), rad/s (thesis eq. 16).
    pub fn omega(&self, x: f64) -> f64 {
        (self.stiffness(x) / self.mass).sqrt()
    }

    /// Static deflection under the load m g / K(x), m, positive down (0 at the supports).
    pub fn static_deflection(&self, x: f64) -> f64 {
        self.mass * self.gravity / self.stiffness(x)
    }

    /// Stiffness and frequency at each X = x / L in `x_over_span` (thesis Figs. 22–23 use
    /// X = 0.2 … 0.8).
    pub fn frequency_map(&self, x_over_span: &[f64]) -> Vec<FrequencyPoint> {
        x_over_span
            .iter()
            .map(|&big_x| {
                let stiffness = self.stiffness(big_x * self.span());
                let omega = (stiffness / self.mass).sqrt();
                FrequencyPoint {
                    x_over_span: big_x,
                    stiffness,
                    omega,
                    frequency_hz: omega / (2.0 * std::f64::consts::PI),
                }
            })
            .collect()
    }

    /// Damping coefficient c (N·s/m) where the stiffness is `stiffness` (N/m).
    fn damping_coefficient(&self, stiffness: f64) -> f64 {
        match self.damping {
            TwoSpringDamping::Ratio(z) => {
                if z == 0.0 {
                    0.0
                } else {
                    2.0 * z * (stiffness * self.mass).sqrt()
                }
            }
            TwoSpringDamping::Coefficient(c) => c,
        }
    }

    fn check_ride(&self, load: &MovingLoad) -> Result<(), Error> {
        let span = self.span();
        load.validate(span)?;
        // The model was built for one mass and g; a ride with others would silently use the
        // model's (one home per input).
        if load.mass != self.mass {
            return Err(ParameterError::new(
                "load_mass",
                load.mass,
                "kg",
                format!("{{{}}} kg (the mass the model was built with)", self.mass),
            )
            .into());
        }
        if load.gravity != self.gravity {
            return Err(ParameterError::new(
                "gravity",
                load.gravity,
                "m/s²",
                format!("{{{}}} m/s² (the g the model was built with)", self.gravity),
            )
            .into());
        }
        let room = span - load.start_x;
        if load.distance >= room {
            return Err(ParameterError::new(
                "distance",
                load.distance,
                "m",
                format!(
                    "(0, span − start_x) = (0, {room}) m: the two spring-mass load must stop short of \
                     the support, where its springs are infinitely stiff"
                ),
            )
            .into());
        }
        Ok(())
    }

    /// The thesis's stepping algorithm (Fig. 24), each constant-stiffness step propagated
    /// exactly (module docs). The load's mass and gravity are the model's; `load` supplies the
    /// speed, start and distance.
    pub fn response_stepped(
        &self,
        load: &MovingLoad,
        options: SteppingOptions,
    ) -> Result<TwoSpringResponse, Error> {
        self.check_ride(load)?;
        require_positive("step", options.step, "m")?;
        let steps = ((load.distance / options.step) * (1.0 - 1e-12))
            .ceil()
            .max(1.0);
        if steps > MAX_SEGMENTS {
            // Four output samples of 8 bytes per segment: 1e7 segments is 320 MB.
            return Err(ParameterError::new(
                "step",
                options.step,
                "m",
                format!(
                    "[distance / 1e7, ∞) = [{}, ∞) m (at most 1e7 segments)",
                    load.distance / MAX_SEGMENTS
                ),
            )
            .into());
        }
        let steps = steps as usize;
        let d = load.distance / steps as f64;
        let dt = d / load.speed;
        let weight = self.mass * self.gravity;

        let mut time = Vec::with_capacity(steps + 1);
        let mut load_x = Vec::with_capacity(steps + 1);
        let mut deflection = Vec::with_capacity(steps + 1);
        let mut velocity = Vec::with_capacity(steps + 1);
        let (mut y, mut v) = (self.static_deflection(load.start_x), 0.0);
        time.push(0.0);
        load_x.push(load.start_x);
        deflection.push(y);
        velocity.push(v);
        let offset = match options.rule {
            SegmentRule::AtSegmentEnd => 1.0,
            SegmentRule::AtSegmentStart => 0.0,
            SegmentRule::AtMidpoint => 0.5,
        };
        // K at x_first + (k − 1) d for k = 1..=steps. The hyperbolic functions of u = x/2a and
        // w = u − b advance by exact hyperbolic rotations through δ = d/2a (two multiply-adds
        // each instead of four transcendental calls), re-anchored every 256 steps so rounding
        // cannot accumulate beyond ~256 ε.
        let x_first = load.start_x + d * offset;
        let a = self.catenary.a();
        let b = self.catenary.b();
        let (rot_s, rot_c) = ((d / (2.0 * a)).sinh(), (d / (2.0 * a)).cosh());
        let anchor = |x: f64| {
            let u = x / (2.0 * a);
            (u.sinh(), u.cosh(), (u - b).sinh(), (u - b).cosh())
        };
        let undamped = self.damping_coefficient(1.0) == 0.0;
        let inv_mass = 1.0 / self.mass;
        // Blocks of BLOCK steps: first every step's stiffness and (undamped) propagation
        // coefficients, which do not depend on the state and so pipeline well; then the short
        // sequential state update. Each block re-anchors the hyperbolic rotation.
        const BLOCK: usize = 256;
        let mut stiffness = [0.0; BLOCK];
        let mut y_eq = [0.0; BLOCK];
        let mut cos = [0.0; BLOCK];
        let mut sin_over_omega = [0.0; BLOCK];
        let mut sin_times_omega = [0.0; BLOCK];
        let mut block_y = [0.0; BLOCK];
        let mut block_v = [0.0; BLOCK];
        let mut first = 1;
        while first <= steps {
            let count = BLOCK.min(steps + 1 - first);
            let (mut su, mut cu, mut sw, mut cw) = anchor(x_first + d * (first - 1) as f64);
            for (i, k) in stiffness.iter_mut().take(count).enumerate() {
                if i > 0 {
                    (su, cu) = (su * rot_c + cu * rot_s, cu * rot_c + su * rot_s);
                    (sw, cw) = (sw * rot_c + cw * rot_s, cw * rot_c + sw * rot_s);
                }
                let x_k = x_first + d * (first - 1 + i) as f64;
                *k = if x_k > 0.0 && x_k < self.span() {
                    self.stiffness_from(x_k, su, cu, sw, cw)
                } else {
                    f64::INFINITY // at a support (start rule from x₀ = 0)
                };
            }
            if undamped {
                // The undamped case of `propagate_segment`: with u = y − y_eq,
                // y ← y_eq + u cos ωt + (v/ω) sin ωt, v ← v cos ωt − ω u sin ωt. One division:
                // 1/K gives y_eq = m g / K and 1/ω = ω m / K. An infinite K (support) gives
                // zero coefficients: the load is held at y = 0 with v = 0.
                for i in 0..count {
                    if stiffness[i].is_finite() {
                        let inv_stiffness = 1.0 / stiffness[i];
                        let omega = (stiffness[i] * inv_mass).sqrt();
                        let (sin, c) = small_sin_cos(omega * dt);
                        y_eq[i] = weight * inv_stiffness;
                        cos[i] = c;
                        sin_over_omega[i] = omega * self.mass * inv_stiffness * sin;
                        sin_times_omega[i] = omega * sin;
                    } else {
                        (y_eq[i], cos[i], sin_over_omega[i], sin_times_omega[i]) =
                            (0.0, 0.0, 0.0, 0.0);
                    }
                }
            }
            if undamped {
                for i in 0..count {
                    let u = y - y_eq[i];
                    (y, v) = (
                        y_eq[i] + u * cos[i] + v * sin_over_omega[i],
                        v * cos[i] - u * sin_times_omega[i],
                    );
                    block_y[i] = y;
                    block_v[i] = v;
                }
            } else {
                for i in 0..count {
                    if stiffness[i].is_finite() {
                        let c = self.damping_coefficient(stiffness[i]);
                        (y, v) = propagate_segment(self.mass, c, stiffness[i], weight, y, v, dt);
                    } else {
                        (y, v) = (0.0, 0.0);
                    }
                    block_y[i] = y;
                    block_v[i] = v;
                }
            }
            deflection.extend_from_slice(&block_y[..count]);
            velocity.extend_from_slice(&block_v[..count]);
            time.extend((first..first + count).map(|k| dt * k as f64));
            load_x.extend((first..first + count).map(|k| load.start_x + d * k as f64));
            first += count;
        }
        Ok(self.finish(
            LoadTrajectory {
                time,
                load_x,
                deflection_down: deflection,
            },
            velocity,
            load.end_x(),
        ))
    }

    /// The same model as one continuous time-varying ODE, m ÿ + c(x) ẏ + K(x₀ + v t) y = m g,
    /// integrated with classical RK4. Output every `output_step` metres of travel (the last
    /// interval may be shorter); the RK4 step is at most `1 / (steps_per_radian ω(x))`, so it
    /// resolves the local period everywhere (ω grows without bound toward the supports).
    pub fn response_continuous(
        &self,
        load: &MovingLoad,
        output_step: f64,
        steps_per_radian: f64,
    ) -> Result<TwoSpringResponse, Error> {
        self.check_ride(load)?;
        require_positive("output_step", output_step, "m")?;
        require_positive("steps_per_radian", steps_per_radian, "")?;
        if load.start_x <= 0.0 {
            return Err(ParameterError::new(
                "start_x",
                load.start_x,
                "m",
                "(0, span) for the continuous model: the stiffness is infinite at the support",
            )
            .into());
        }
        let outputs = (load.distance / output_step).ceil().max(1.0);
        if outputs > MAX_SEGMENTS {
            return Err(ParameterError::new(
                "output_step",
                output_step,
                "m",
                format!(
                    "[distance / 1e7, ∞) = [{}, ∞) m",
                    load.distance / MAX_SEGMENTS
                ),
            )
            .into());
        }
        // Work estimate: RK4 steps ≈ steps_per_radian × ∫ ω dt, by the midpoint rule on 1000
        // pieces (ω varies slowly away from the supports, and x > 0 here). Refuse rides that
        // would run for minutes rather than hang.
        let pieces = 1000;
        let phase: f64 = (0..pieces)
            .map(|i| {
                let x = load.start_x + load.distance * (f64::from(i) + 0.5) / f64::from(pieces);
                self.omega(x) * load.distance / f64::from(pieces) / load.speed
            })
            .sum();
        let work = steps_per_radian * phase + outputs;
        if work.is_nan() || work > MAX_RK4_STEPS {
            let slowest = load.speed * work / MAX_RK4_STEPS;
            return Err(ParameterError::new(
                "speed",
                load.speed,
                "m/s",
                format!(
                    "[{slowest}, ∞) m/s for the continuous model (≈ {work:.3e} RK4 steps; at most \
                     {MAX_RK4_STEPS:e})"
                ),
            )
            .into());
        }
        let outputs = outputs as usize;
        let d = load.distance / outputs as f64;
        let ride = ContinuousRide {
            model: self,
            load,
            weight: self.mass * self.gravity,
        };
        let mut work = Rk4Workspace::new(2);
        let mut time = vec![0.0];
        let mut load_x = vec![load.start_x];
        let mut deflection = vec![self.static_deflection(load.start_x)];
        let mut velocity = vec![0.0];
        let mut t = 0.0;
        let mut state = [deflection[0], 0.0];
        for k in 1..=outputs {
            let t_end = d * k as f64 / load.speed;
            while t < t_end {
                // Highest ω over the next step is at the end nearer a support; the step limit
                // uses the larger of ω now and ω a short way ahead.
                let x_now = load.start_x + load.speed * t;
                let omega = self
                    .omega(x_now)
                    .max(self.omega((x_now + 0.5 * d).min(load.end_x())));
                let h = (1.0 / (steps_per_radian * omega)).min(t_end - t);
                rk4::step(&ride, t, &mut state, h, &mut work);
                t = if t_end - t <= h { t_end } else { t + h };
            }
            time.push(t_end);
            load_x.push(load.start_x + d * k as f64);
            deflection.push(state[0]);
            velocity.push(state[1]);
        }
        Ok(self.finish(
            LoadTrajectory {
                time,
                load_x,
                deflection_down: deflection,
            },
            velocity,
            load.end_x(),
        ))
    }

    fn finish(
        &self,
        trajectory: LoadTrajectory,
        velocity_down: Vec<f64>,
        end_x: f64,
    ) -> TwoSpringResponse {
        let stiffness = self.stiffness(end_x);
        let c = self.damping_coefficient(stiffness);
        let y = *trajectory.deflection_down.last().unwrap_or(&0.0);
        let v = *velocity_down.last().unwrap_or(&0.0);
        let u = y - self.mass * self.gravity / stiffness;
        let residual_amplitude = free_vibration_semi_amplitude(self.mass, c, stiffness, u, v);
        TwoSpringResponse {
            trajectory,
            velocity_down,
            residual_amplitude,
            final_static_deflection: self.static_deflection(end_x),
        }
    }
}

/// The continuous two spring-mass ride m ÿ + c(x) ẏ + K(x₀ + v t) y = m g as a first-order
/// system in (y, ẏ) for the slice RK4.
struct ContinuousRide<'a> {
    model: &'a TwoSpringModel,
    load: &'a MovingLoad,
    weight: f64,
}

impl DynSystem for ContinuousRide<'_> {
    fn dimension(&self) -> usize {
        2
    }

    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let stiffness = self
            .model
            .stiffness(self.load.start_x + self.load.speed * t);
        let c = self.model.damping_coefficient(stiffness);
        dy[0] = y[1];
        dy[1] = (self.weight - c * y[1] - stiffness * y[0]) / self.model.mass;
    }
}

/// A two spring-mass moving-load response.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoSpringResponse {
    /// Deflection under the load along the ride (the thesis's Fig. 25 curve).
    pub trajectory: LoadTrajectory,
    /// Vertical velocity of the load at each sample, m/s, positive down.
    pub velocity_down: Vec<f64>,
    /// Semi-amplitude of the free vibration after the load stops at the end of its ride, m:
    /// the initial amplitude of the decaying oscillation (under-damped, module docs), or the
    /// largest offset from equilibrium still ahead (critically or over-damped).
    pub residual_amplitude: f64,
    /// Static deflection at the end point, m (the residual vibration's centre).
    pub final_static_deflection: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::conductor::preset;

    #[test]
    fn small_angle_sin_cos_matches_the_library() {
        for i in -1000..=1000 {
            let theta = 0.3 * f64::from(i) / 1000.0;
            let (s, c) = small_sin_cos(theta);
            assert!(
                (s - theta.sin()).abs() < 2e-16 && (c - theta.cos()).abs() < 2e-16,
                "{theta}"
            );
        }
    }

    fn table1(model: StiffnessModel) -> TwoSpringModel {
        let p = preset("table1").unwrap();
        TwoSpringModel::new(&p.conductor, &p.load, model).unwrap()
    }

    /// RK4 on m ÿ + c ẏ + k y = f with `n` steps: an independent reference for the closed form.
    // Mirrors propagate_segment's argument list plus the step count.
    #[allow(clippy::too_many_arguments)]
    fn rk4(m: f64, c: f64, k: f64, f: f64, y0: f64, v0: f64, t: f64, n: usize) -> (f64, f64) {
        let acc = |y: f64, v: f64| (f - c * v - k * y) / m;
        let h = t / n as f64;
        let (mut y, mut v) = (y0, v0);
        for _ in 0..n {
            let (k1y, k1v) = (v, acc(y, v));
            let (k2y, k2v) = (v + 0.5 * h * k1v, acc(y + 0.5 * h * k1y, v + 0.5 * h * k1v));
            let (k3y, k3v) = (v + 0.5 * h * k2v, acc(y + 0.5 * h * k2y, v + 0.5 * h * k2v));
            let (k4y, k4v) = (v + h * k3v, acc(y + h * k3y, v + h * k3v));
            y += h / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        (y, v)
    }

    #[test]
    fn closed_form_segment_matches_rk4_in_all_damping_regimes() {
        // m = 2 kg, k = 50 N/m: ω = 5 rad/s, critical c = 2√(km) = 20 N·s/m.
        for c in [0.0, 3.0, 19.999_999, 20.0, 20.000_001, 60.0] {
            let exact = propagate_segment(2.0, c, 50.0, 7.0, 0.3, -1.1, 2.7);
            // RK4 with h = 2.7e-4 s: global error ~ (ωh)⁴ ~ 1e-12 relative.
            let reference = rk4(2.0, c, 50.0, 7.0, 0.3, -1.1, 2.7, 10_000);
            assert!(
                (exact.0 - reference.0).abs() < 1e-11,
                "c = {c}: {exact:?} vs {reference:?}"
            );
            assert!((exact.1 - reference.1).abs() < 1e-11, "c = {c}");
        }
    }

    #[test]
    fn stationary_undamped_load_stays_at_static_equilibrium() {
        let model = table1(StiffnessModel::AsPublished);
        let k = model.stiffness(40.0);
        let weight = 90.0 * 9.81;
        let (mut y, mut v) = (weight / k, 0.0);
        for _ in 0..100_000 {
            (y, v) = propagate_segment(90.0, 0.0, k, weight, y, v, 3.3e-3);
        }
        assert!((y - weight / k).abs() < 1e-15 && v.abs() < 1e-13, "{y} {v}");
    }

    #[test]
    fn as_published_stiffness_matches_eq_15_by_hand() {
        // Independent evaluation of eq. 15 with the catenary of Table 1 (a from
        // s = a (cosh(L/2a) − 1) by bisection here, not the library's solver).
        let (span, sag, ea) = (
            137.0f64,
            2.5f64,
            180e9 * std::f64::consts::PI * 0.025f64.powi(2),
        );
        let (mut lo, mut hi) = (100.0f64, 1e5f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid * ((span / (2.0 * mid)).cosh() - 1.0) > sag {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let a = 0.5 * (lo + hi);
        let b = span / (2.0 * a);
        let c = -a * b.cosh();
        let x = 0.3 * span;
        let y = a * (x / a - b).cosh() + c;
        let l1 = a * ((x / a - b).sinh() - (-b).sinh());
        let l2 = a * ((span / a - b).sinh() - (x / a - b).sinh());
        let k = ea / l1 * (y / x).atan().sin().powi(2)
            + ea / l2 * (y / (span - x)).atan().sin().powi(2);
        let model = table1(StiffnessModel::AsPublished);
        assert!(
            (model.stiffness(x) / k - 1.0).abs() < 1e-9,
            "{} vs {k}",
            model.stiffness(x)
        );
    }

    #[test]
    fn corrected_stiffness_adds_the_string_term() {
        // Corrected − chord-bar part = H x/c₁² + H (L − x)/c₂², and with a tiny sag the bar part
        // vanishes so K → H/x + H/(L − x), the taut-string point stiffness (independent).
        let p = preset("table1").unwrap();
        let shallow = Conductor {
            sag: 1e-4,
            ..p.conductor
        };
        let model = TwoSpringModel::new(
            &shallow,
            &MovingLoad::whole_span(90.0, 0.3, shallow.span),
            StiffnessModel::Corrected,
        )
        .unwrap();
        let h = shallow.horizontal_tension(9.81).unwrap();
        let x = 40.0;
        let string = h / x + h / (137.0 - x);
        // Bar part ~ EA (y/c)²/c ~ 3.5e8 (1e-4 × 0.99 / 40)² / 40 ~ 5e-2 N/m ≪ 1 % of the string.
        assert!((model.stiffness(x) / string - 1.0).abs() < 1e-2);
        // Symmetry of both variants about mid-span.
        for variant in [StiffnessModel::AsPublished, StiffnessModel::Corrected] {
            let m = table1(variant);
            let (k1, k2) = (m.stiffness(30.0), m.stiffness(107.0));
            assert!((k1 / k2 - 1.0).abs() < 1e-9);
        }
        assert!(
            table1(StiffnessModel::Corrected).stiffness(68.5)
                > table1(StiffnessModel::AsPublished).stiffness(68.5)
        );
    }

    #[test]
    fn table1_midspan_frequency_is_about_two_hz() {
        // Hand estimate at X = 0.5: θ = atan(2.5/68.5), sin² θ = 1.330e-3, l ≈ 68.56 m,
        // K = 2 EA sin² θ / l = 2 × 3.534e8 × 1.330e-3 / 68.56 = 1.371e4 N/m,
        // f = √(K/90)/2π = 1.964 Hz (1 % tolerance for the rounding above).
        let f = table1(StiffnessModel::AsPublished).frequency_map(&[0.5])[0].frequency_hz;
        assert!((f / 1.964 - 1.0).abs() < 1e-2, "{f}");
    }

    #[test]
    fn stepping_equals_rk4_of_the_same_piecewise_constant_ode() {
        // The exact propagation against RK4 run through the same piecewise-constant stiffness
        // (fine steps inside every segment, breaking at each segment boundary).
        let p = preset("table1").unwrap();
        let model = TwoSpringModel::new(&p.conductor, &p.load, StiffnessModel::AsPublished)
            .unwrap()
            .with_damping(TwoSpringDamping::Ratio(0.02))
            .unwrap();
        let load = MovingLoad {
            start_x: 20.0,
            distance: 0.5,
            ..p.load
        };
        let options = SteppingOptions {
            step: 0.01,
            rule: SegmentRule::AtSegmentEnd,
        };
        let exact = model.response_stepped(&load, options).unwrap();
        let (mut y, mut v) = (model.static_deflection(20.0), 0.0);
        for k in 1..=50 {
            let stiffness = model.stiffness(20.0 + 0.01 * k as f64);
            let c = 2.0 * 0.02 * (stiffness * 90.0).sqrt();
            (y, v) = rk4(90.0, c, stiffness, 90.0 * 9.81, y, v, 0.01 / 0.3, 200);
            assert!((exact.trajectory.deflection_down[k] - y).abs() < 1e-12);
            assert!((exact.velocity_down[k] - v).abs() < 1e-11);
        }
    }

    #[test]
    fn incremental_geometry_matches_direct_evaluation_over_many_steps() {
        // The stepping loop advances sinh/cosh by hyperbolic rotations; replaying it with the
        // direct K(x) (four transcendental calls per step) must agree to rounding, over more
        // than one re-anchoring interval (256 steps) and from the support singularity.
        let p = preset("table1").unwrap();
        for variant in [StiffnessModel::AsPublished, StiffnessModel::Corrected] {
            let model = table1(variant);
            let load = MovingLoad {
                start_x: 0.0,
                distance: 3.0,
                ..p.load
            };
            let r = model
                .response_stepped(&load, SteppingOptions::default())
                .unwrap();
            let (mut y, mut v) = (0.0, 0.0);
            let dt = 1e-3 / load.speed;
            for k in 1..=3000 {
                let stiffness = model.stiffness(1e-3 * k as f64);
                (y, v) = propagate_segment(90.0, 0.0, stiffness, 90.0 * 9.81, y, v, dt);
                let got = r.trajectory.deflection_down[k];
                assert!(
                    (got - y).abs() < 1e-12 * y.abs().max(1e-3),
                    "{k}: {got} vs {y}"
                );
            }
        }
    }

    #[test]
    fn stepping_converges_to_the_continuous_ode() {
        let p = preset("table1").unwrap();
        let model = table1(StiffnessModel::AsPublished);
        let load = MovingLoad {
            start_x: 10.0,
            distance: 2.0,
            ..p.load
        };
        // Reference: continuous ODE with RK4 at 20 steps/rad (error ~1e-8 of the oscillation).
        let reference = model.response_continuous(&load, 0.01, 20.0).unwrap();
        let error = |step: f64, rule: SegmentRule| {
            let r = model
                .response_stepped(&load, SteppingOptions { step, rule })
                .unwrap();
            // Compare every 0.01 m (multiples of all steps used here).
            let every = (0.01 / step).round() as usize;
            reference
                .trajectory
                .deflection_down
                .iter()
                .enumerate()
                .map(|(i, y)| (r.trajectory.deflection_down[i * every] - y).abs())
                .fold(0.0, f64::max)
        };
        let (e1, e2) = (
            error(0.01, SegmentRule::AtSegmentEnd),
            error(0.005, SegmentRule::AtSegmentEnd),
        );
        // First order: halving d halves the error (ratio 2 ± 10 %).
        assert!((e1 / e2 - 2.0).abs() < 0.2, "{e1} {e2}");
        let (m1, m2) = (
            error(0.01, SegmentRule::AtMidpoint),
            error(0.005, SegmentRule::AtMidpoint),
        );
        // Second order for the midpoint rule: ratio 4 ± 15 %.
        assert!((m1 / m2 - 4.0).abs() < 0.6, "{m1} {m2}");
        assert!(m2 < e2);
    }

    #[test]
    fn slow_ride_is_quasi_static() {
        // v → 0: the deflection follows m g / K(x). Starting at rest while the equilibrium
        // moves at v dy_s/dx leaves an oscillation of (v/ω) |dy_s/dx| ≈ (1e-3/12.6) × 0.024 y_s
        // ≈ 2e-6 y_s (|dK/dx|/K ≈ 1/x − 1/(L − x) at x = 30 m), so 1e-5 relative holds for the
        // continuous ODE.
        let p = preset("table1").unwrap();
        let model = table1(StiffnessModel::AsPublished);
        let load = MovingLoad {
            start_x: 30.0,
            distance: 0.5,
            speed: 1e-3,
            ..p.load
        };
        let continuous = model.response_continuous(&load, 0.01, 10.0).unwrap();
        let t = &continuous.trajectory;
        for (x, y) in t.load_x.iter().zip(&t.deflection_down) {
            assert!((y / model.static_deflection(*x) - 1.0).abs() < 1e-5);
        }
        assert!(continuous.residual_amplitude < 1e-5 * continuous.final_static_deflection);
        // The stepped model jumps K at every step; when a step lasts longer than a period
        // (here 1 s vs 0.5 s) each jump rings like a step input of size
        // |dK/dx| d / K × y_s ≈ 2.4e-5 y_s, so its quasi-static error is of that order.
        let stepped = model
            .response_stepped(&load, SteppingOptions::default())
            .unwrap();
        let t = &stepped.trajectory;
        let worst = t
            .load_x
            .iter()
            .zip(&t.deflection_down)
            .map(|(x, y)| (y / model.static_deflection(*x) - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(worst > 1e-6 && worst < 5e-4, "{worst}");
    }

    #[test]
    fn residual_amplitude_is_the_free_vibration_peak() {
        // Continue the free motion on the final spring for one period (exact segments of 1/2000
        // period) and take the largest offset from equilibrium: it must equal the reported
        // semi-amplitude within the sampling error 1 − cos(π/2000) ≈ 1.2e-6.
        let p = preset("table1").unwrap();
        for damping in [0.0, 0.01] {
            let model = table1(StiffnessModel::AsPublished)
                .with_damping(TwoSpringDamping::Ratio(damping))
                .unwrap();
            let load = MovingLoad {
                start_x: 100.0,
                distance: 5.0,
                speed: 0.43,
                ..p.load
            };
            let r = model
                .response_stepped(&load, SteppingOptions::default())
                .unwrap();
            let k = model.stiffness(105.0);
            let c = 2.0 * damping * (k * 90.0).sqrt();
            let y_eq = 90.0 * 9.81 / k;
            let period = 2.0 * std::f64::consts::PI / (k / 90.0).sqrt();
            let (mut y, mut v) = (
                *r.trajectory.deflection_down.last().unwrap(),
                *r.velocity_down.last().unwrap(),
            );
            let mut peak: f64 = (y - y_eq).abs();
            for _ in 0..2000 {
                (y, v) = propagate_segment(90.0, c, k, 90.0 * 9.81, y, v, period / 2000.0);
                peak = peak.max((y - y_eq).abs());
            }
            assert!(
                r.residual_amplitude > 1e-7,
                "the ride must leave some vibration"
            );
            if damping == 0.0 {
                assert!((peak / r.residual_amplitude - 1.0).abs() < 2e-6, "{peak}");
            } else {
                // Damped: the envelope starts at the reported amplitude and decays.
                assert!(peak <= r.residual_amplitude * (1.0 + 1e-9));
                assert!(
                    peak > r.residual_amplitude
                        * (-2.0 * std::f64::consts::PI * damping).exp()
                        * 0.99
                );
            }
        }
    }

    #[test]
    fn free_vibration_peak_matches_fine_sampling_in_every_regime() {
        // m = 2 kg, k = 50 N/m (critical c = 20 N·s/m). Moving away from equilibrium, toward it
        // fast enough to overshoot, and toward it slowly: compare with the largest |u| seen when
        // stepping the exact solution every 1e-4 s for 20 s (sampling error ≪ 1e-6 near the
        // smooth maximum; under-damped: the envelope's start is the semi-amplitude).
        for c in [20.0, 20.0 + 1e-9, 35.0, 400.0] {
            for (u0, v0) in [(0.01, 0.5), (0.01, -0.5), (0.01, -0.001), (-0.02, 0.0)] {
                let reported = free_vibration_semi_amplitude(2.0, c, 50.0, u0, v0);
                let (mut u, mut v) = (u0, v0);
                let mut peak: f64 = u.abs();
                for _ in 0..200_000 {
                    (u, v) = propagate_segment(2.0, c, 50.0, 0.0, u, v, 1e-4);
                    peak = peak.max(u.abs());
                }
                assert!(
                    (peak / reported - 1.0).abs() < 1e-6,
                    "c {c} ({u0}, {v0}): {peak} vs {reported}"
                );
            }
        }
        // Under-damped: √(u² + ((v + σu)/ω_d)²) (closed form), e.g. undamped (0.01, 0.5) with
        // ω = 5 rad/s gives √(1e-4 + 1e-2) = 0.1005.
        let a = free_vibration_semi_amplitude(2.0, 0.0, 50.0, 0.01, 0.5);
        assert!((a - (1e-4f64 + 1e-2).sqrt()).abs() < 1e-15);
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        /// Any input either gives finite results or a named parameter error; never a panic.
        #[test]
        fn bad_or_odd_input_is_rejected_or_finite(
            span in -10.0f64..500.0,
            sag in -1.0f64..30.0,
            speed in -1.0f64..5.0,
            start in -10.0f64..500.0,
            distance in -1.0f64..50.0,
            zeta in -0.5f64..1.5,
        ) {
            let mut c = preset("table1").unwrap().conductor;
            c.span = span;
            c.sag = sag;
            c.damping_ratio = zeta;
            let load = MovingLoad { mass: 90.0, speed, start_x: start, distance, gravity: 9.81 };
            match TwoSpringModel::new(&c, &MovingLoad::whole_span(90.0, 0.3, c.span), StiffnessModel::Corrected) {
                Err(_) => proptest::prop_assert!(c.validate().is_err()),
                Ok(model) => {
                    let options = SteppingOptions { step: 0.05, ..SteppingOptions::default() };
                    match model.response_stepped(&load, options) {
                        Ok(r) => {
                            proptest::prop_assert!(r.trajectory.deflection_down.iter().all(|y| y.is_finite()));
                            proptest::prop_assert!(r.residual_amplitude.is_finite());
                        }
                        Err(Error::Parameter(e)) => {
                            proptest::prop_assert!(["speed", "start_x", "distance"].contains(&e.name.as_str()));
                        }
                        Err(e) => proptest::prop_assert!(false, "unexpected {e}"),
                    }
                }
            }
        }
    }

    #[test]
    fn ride_must_stop_short_of_the_support() {
        let p = preset("table1").unwrap();
        let model = table1(StiffnessModel::AsPublished);
        let e = model
            .response_stepped(&p.load, SteppingOptions::default())
            .unwrap_err();
        assert!(matches!(e, Error::Parameter(ref p) if p.name == "distance"));
        let e = model
            .response_stepped(
                &MovingLoad {
                    speed: -1.0,
                    ..p.load
                },
                SteppingOptions::default(),
            )
            .unwrap_err();
        assert!(matches!(e, Error::Parameter(ref p) if p.name == "speed"));
        assert!(model.with_damping(TwoSpringDamping::Ratio(1.0)).is_err());
        // From the left support (K = ∞ there: static deflection 0) is fine for stepping.
        let r = model
            .response_stepped(
                &MovingLoad {
                    distance: 1.0,
                    ..p.load
                },
                SteppingOptions::default(),
            )
            .unwrap();
        assert_eq!(r.trajectory.deflection_down[0], 0.0);
        assert!(r.trajectory.deflection_down.iter().all(|y| y.is_finite()));
    }

    /// Issue 12 bug: `TwoSpringModel::new` took a mass and g and then ignored the load's; now
    /// the model takes them from the load, and a ride with another mass or g is refused.
    #[test]
    fn the_model_uses_the_loads_mass_and_gravity() {
        let p = preset("table1").unwrap();
        let light = MovingLoad {
            mass: 45.0,
            ..p.load
        };
        let m = TwoSpringModel::new(&p.conductor, &light, StiffnessModel::AsPublished).unwrap();
        assert_eq!(m.mass(), 45.0);
        // Static deflection m g / K: half the load, half the deflection.
        let heavy =
            TwoSpringModel::new(&p.conductor, &p.load, StiffnessModel::AsPublished).unwrap();
        let ratio = m.static_deflection(60.0) / heavy.static_deflection(60.0);
        assert!((ratio - 0.5).abs() < 1e-15, "{ratio}");
        let ride = MovingLoad {
            start_x: 60.0,
            distance: 1.0,
            ..p.load
        };
        let e = m
            .response_stepped(&ride, SteppingOptions::default())
            .unwrap_err();
        assert!(
            matches!(&e, Error::Parameter(q) if q.name == "load_mass"),
            "{e}"
        );
        let e = m
            .response_stepped(
                &MovingLoad {
                    mass: 45.0,
                    gravity: 9.8,
                    ..ride
                },
                SteppingOptions::default(),
            )
            .unwrap_err();
        assert!(
            matches!(&e, Error::Parameter(q) if q.name == "gravity"),
            "{e}"
        );
    }
}
