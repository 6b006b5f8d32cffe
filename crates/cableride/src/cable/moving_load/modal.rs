//! Modal solution of a simply supported one-dimensional continuum (Euler–Bernoulli beam or
//! taut string) under a load moving at constant speed (Fryba, *Vibration of Solids and
//! Structures under Moving Loads*, 3rd ed. 1999, ch. 1 and 5; physics.md §3–4).
//!
//! With w(x, t) = Σ_{j=1}^{N} q_j(t) sin(jπx/l), span l, mass per length μ, load weight P at
//! x_P(t) = x₀ + v t and Fryba's viscous damping rate σ (= ω_b; here σ = ζ ω₁, so mode j has
//! damping ratio ζ ω₁/ω_j), each **moving force** mode obeys
//!
//! q_j'' + 2σ q_j' + ω_j² q_j = (2P/(μl)) sin(jπ x_P(t)/l),
//!
//! i.e. an oscillator driven at the frequency jΩ, Ω = πv/l. It is propagated exactly between
//! output samples: the free part with the closed-form transition of
//! [`crate::numerics::sdof::propagate_segment`], the forced part with the zero-state
//! response to e^{iΩτ} written with exprel(z) = (e^z − 1)/z, which stays exact and continuous
//! through resonance (jΩ = ω_j, e.g. α = j for the beam) instead of dividing by ω_j² − j²Ω².
//!
//! The **moving mass** adds the load's inertia: its vertical acceleration at x_P is
//! w_tt + 2v w_xt + v² w_xx, so the Galerkin equations become
//! [(μl/2) I + m φφᵀ] q'' = −(μl/2)(2σ q' + Ω² q) + φ (P − m (2v φ'·q' + v² φ''·q)),
//! φ_j = sin(jπx_P/l), solved here with the Sherman–Morrison formula (O(N) per evaluation)
//! and integrated with classical RK4 at a step resolving the highest mode. As m → 0 (P fixed)
//! it reduces to the moving force.
//!
//! The load starts at rest in static equilibrium at x₀ (q_j = 2P φ_j(x₀)/(μ l ω_j²); zero for
//! x₀ = 0, the classical case). After the ride the load either **leaves the span** (end at
//! x = l: every mode vibrates freely from its exit state, no force is applied any more) or
//! **stops** on the span (the force stays at x_end and the structure vibrates about the new
//! static state).

use crate::cable::compare::LoadTrajectory;
use crate::cable::conductor::MovingLoad;
use crate::error::ParameterError;
use crate::numerics::sdof::decayed_cos_sin;
use crate::ode::rk4::{self, DynSystem, Rk4Workspace};
use core::cell::RefCell;
use std::f64::consts::PI;

/// Largest modal work per ride: RK4 steps × modes (moving mass), output points × modes (moving
/// force).
const MAX_MODE_STEPS: f64 = 2e8;

/// Options of a modal moving-load response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalOptions {
    /// Number of modes N (≥ 1).
    pub modes: usize,
    /// Output samples over the ride, including both ends (≥ 2).
    pub points: usize,
    /// Include the load's inertia (moving mass) instead of a pure moving force.
    pub moving_mass: bool,
    /// Moving mass only: RK4 steps per radian of the highest mode (accuracy knob, > 0).
    pub steps_per_radian: f64,
}

impl Default for ModalOptions {
    fn default() -> Self {
        Self {
            modes: 50,
            points: 2001,
            moving_mass: false,
            steps_per_radian: 8.0,
        }
    }
}

impl ModalOptions {
    /// Checks the options, naming the first offender.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if self.modes == 0 || self.modes > 100_000 {
            return Err(ParameterError::new(
                "modes",
                self.modes as f64,
                "",
                "[1, 100000]",
            ));
        }
        if self.points < 2 || self.points > 10_000_000 {
            return Err(ParameterError::new(
                "points",
                self.points as f64,
                "",
                "[2, 1e7]",
            ));
        }
        crate::error::require_positive("steps_per_radian", self.steps_per_radian, "")?;
        Ok(())
    }
}

impl ModalOptions {
    /// [`ModalOptions::validate`] and the work budget of a response with these options.
    pub fn validate_work(&self) -> Result<(), ParameterError> {
        self.validate()?;
        // Work budget, checked before the sums start: the moving force costs modes × points
        // (1e5 modes × 1e7 points ran for hours, issue 13, item 5).
        let work = self.modes as f64 * self.points as f64;
        if work > MAX_MODE_STEPS {
            let most = (MAX_MODE_STEPS / self.modes as f64).floor().max(2.0);
            return Err(ParameterError::new(
                "points",
                self.points as f64,
                "",
                format!(
                    "[2, {}] with {} modes (modes × points ≤ {MAX_MODE_STEPS:e})",
                    crate::error::format_value(most),
                    self.modes
                ),
            ));
        }
        Ok(())
    }
}

/// A modal moving-load response (beam or string).
#[derive(Debug, Clone, PartialEq)]
pub struct ModalResponse {
    /// Deflection under the load along the ride.
    pub trajectory: LoadTrajectory,
    /// Number of modes used.
    pub modes: usize,
    /// Convergence check: max |w_N − w_⌈N/2⌉| under the load over the ride, m (the change from
    /// dropping the upper half of the modes).
    pub truncation_change: f64,
    /// Where the residual vibration is measured, m: mid-span if the load left the span, else
    /// the load's final position.
    pub residual_reference_x: f64,
    /// Largest |w − w_static| at `residual_reference_x` over one fundamental period after the
    /// ride ends, m (semi-amplitude of the residual vibration).
    pub residual_amplitude: f64,
    /// Semi-amplitude of each modal coordinate's free vibration just after the ride, m.
    pub residual_mode_amplitudes: Vec<f64>,
    /// True if the ride ended at the right support (the load left the span).
    pub left_span: bool,
}

/// Minimal complex arithmetic for the forced-response formula.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Complex {
    re: f64,
    im: f64,
}

impl Complex {
    const fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
    fn scale(self, s: f64) -> Self {
        Self::new(self.re * s, self.im * s)
    }
    fn exp(self) -> Self {
        let (s, c) = self.im.sin_cos();
        let e = self.re.exp();
        Self::new(e * c, e * s)
    }
    /// (e^z − 1)/z: Taylor series for |z| < 0.5 (16 terms, error < 1e-17), direct otherwise.
    fn exprel(self) -> Self {
        let norm2 = self.re * self.re + self.im * self.im;
        if norm2 < 0.25 {
            let mut sum = Self::new(1.0, 0.0);
            let mut term = Self::new(1.0, 0.0);
            for n in 2..=17 {
                term = term.mul(self).scale(1.0 / f64::from(n));
                sum = sum.add(term);
            }
            sum
        } else {
            let num = self.exp().sub(Self::new(1.0, 0.0));
            // num / z = num z̄ / |z|²
            Self::new(
                (num.re * self.re + num.im * self.im) / norm2,
                (num.im * self.re - num.re * self.im) / norm2,
            )
        }
    }
}

/// Zero-state response (R, R') at time t of q'' + 2σq' + ω²q = e^{iΩτ} (σ < ω):
/// R = t (E₁ − E₂)/(2iω_d), R' = t (E₁ + E₂)/2 − σ R, with
/// E₁ = e^{(−σ+iω_d)t} exprel((σ + i(Ω − ω_d))t), E₂ = e^{(−σ−iω_d)t} exprel((σ + i(Ω + ω_d))t)
/// (Duhamel's integral with h(s) = e^{−σs} sin(ω_d s)/ω_d; no division by ω² − Ω²).
fn forced_zero_state(sigma: f64, omega: f64, drive: f64, t: f64) -> (Complex, Complex) {
    let omega_d = (omega * omega - sigma * sigma).sqrt();
    let e1 = Complex::new(-sigma * t, omega_d * t)
        .exp()
        .mul(Complex::new(sigma * t, (drive - omega_d) * t).exprel());
    let e2 = Complex::new(-sigma * t, -omega_d * t)
        .exp()
        .mul(Complex::new(sigma * t, (drive + omega_d) * t).exprel());
    let diff = e1.sub(e2).scale(t / (2.0 * omega_d));
    // diff / i = (diff.im, −diff.re)
    let r = Complex::new(diff.im, -diff.re);
    let rp = e1.add(e2).scale(0.5 * t).sub(r.scale(sigma));
    (r, rp)
}

/// Exact one-step propagation data of one damped mode over Δt.
#[derive(Debug, Clone, Copy)]
struct ModeStep {
    a11: f64,
    a12: f64,
    a21: f64,
    a22: f64,
    /// Response (q, q') over Δt to cos(Ω_j τ) and sin(Ω_j τ) forcing from zero state.
    cos_q: f64,
    cos_p: f64,
    sin_q: f64,
    sin_p: f64,
}

impl ModeStep {
    fn new(sigma: f64, omega: f64, drive: f64, dt: f64) -> Self {
        let (ec, es) = decayed_cos_sin(sigma, omega * omega - sigma * sigma, dt);
        let (r, rp) = forced_zero_state(sigma, omega, drive, dt);
        Self {
            a11: ec + sigma * es,
            a12: es,
            a21: -omega * omega * es,
            a22: ec - sigma * es,
            cos_q: r.re,
            cos_p: rp.re,
            sin_q: r.im,
            sin_p: rp.im,
        }
    }
}

/// A simply supported continuum reduced to N modes sin(jπx/l).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SimplySupported {
    pub span: f64,
    pub mass_per_length: f64,
    /// ω_j, rad/s, j = 1..N.
    pub omegas: Vec<f64>,
    /// Fryba's damping rate σ, 1/s (σ = ζ ω₁).
    pub damping_rate: f64,
}

impl SimplySupported {
    /// Modal force per unit weight: 2/(μ l).
    fn modal_force_per_newton(&self) -> f64 {
        2.0 / (self.mass_per_length * self.span)
    }

    /// Static modal coordinates under weight P at x.
    fn static_modes(&self, weight: f64, x: f64) -> Vec<f64> {
        let f = self.modal_force_per_newton() * weight;
        self.omegas
            .iter()
            .enumerate()
            .map(|(i, w)| f * ((i + 1) as f64 * PI * x / self.span).sin() / (w * w))
            .collect()
    }

    /// The response of the beam or string built on this system: validates the load and the
    /// options (`options.modes` must be this system's N), then the moving force or mass.
    pub fn response(
        &self,
        load: &MovingLoad,
        options: ModalOptions,
    ) -> Result<ModalResponse, ParameterError> {
        load.validate(self.span)?;
        options.validate_work()?;
        let modes = self.omegas.len();
        if options.modes != modes {
            return Err(ParameterError::new(
                "modes",
                options.modes as f64,
                "",
                format!("{{{modes}}} (the model was built with {modes} modes)"),
            ));
        }
        if options.moving_mass {
            self.moving_mass(load, options.points, options.steps_per_radian)
        } else {
            Ok(self.moving_force(load, options.points))
        }
    }

    /// Moving-force response, propagated exactly sample to sample.
    pub fn moving_force(&self, load: &MovingLoad, points: usize) -> ModalResponse {
        let n = self.omegas.len();
        let weight = load.weight();
        let duration = load.travel_time();
        let dt = duration / (points - 1) as f64;
        let force = self.modal_force_per_newton() * weight;
        let time: Vec<f64> = (0..points).map(|k| k as f64 * dt).collect();
        let load_x: Vec<f64> = time
            .iter()
            .map(|&t| (load.start_x + load.speed * t).min(load.end_x()))
            .collect();
        let mut deflection = vec![0.0; points];
        let mut half = vec![0.0; points];
        let half_modes = n.div_ceil(2);
        let initial = self.static_modes(weight, load.start_x);
        let mut final_state = Vec::with_capacity(n);
        for (i, &omega) in self.omegas.iter().enumerate() {
            let j = (i + 1) as f64;
            let wave = j * PI / self.span; // jπ/l, 1/m
            let drive = wave * load.speed; // jΩ, rad/s
            let step = ModeStep::new(self.damping_rate, omega, drive, dt);
            let (rot_s, rot_c) = (drive * dt).sin_cos();
            let (mut q, mut p) = (initial[i], 0.0);
            let (mut s, mut c) = (wave * load.start_x).sin_cos();
            for k in 0..points {
                if k > 0 {
                    let q_next =
                        step.a11 * q + step.a12 * p + force * (s * step.cos_q + c * step.sin_q);
                    let p_next =
                        step.a21 * q + step.a22 * p + force * (s * step.cos_p + c * step.sin_p);
                    (q, p) = (q_next, p_next);
                    if k % 512 == 0 {
                        // Re-anchor the rotation recurrence to keep it at full precision.
                        (s, c) = (wave * (load.start_x + load.speed * time[k])).sin_cos();
                    } else {
                        (s, c) = (s * rot_c + c * rot_s, c * rot_c - s * rot_s);
                    }
                }
                deflection[k] += q * s;
            }
            final_state.push((q, p));
            if i + 1 == half_modes {
                half.copy_from_slice(&deflection);
            }
        }
        let truncation_change = deflection
            .iter()
            .zip(&half)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let trajectory = LoadTrajectory {
            time,
            load_x,
            deflection_down: deflection,
        };
        self.finish(load, trajectory, final_state, truncation_change)
    }

    /// Moving-mass response (RK4 on the coupled Galerkin equations, module docs).
    pub fn moving_mass(
        &self,
        load: &MovingLoad,
        points: usize,
        steps_per_radian: f64,
    ) -> Result<ModalResponse, ParameterError> {
        let n = self.omegas.len();
        let weight = load.weight();
        let duration = load.travel_time();
        let dt_out = duration / (points - 1) as f64;
        let omega_max = self.omegas.iter().copied().fold(0.0, f64::max);
        let h_max = 1.0 / (steps_per_radian * omega_max);
        let substeps = (dt_out / h_max).ceil().max(1.0);
        // Refuse rides that would take minutes (slow loads, many stiff modes) instead of hanging:
        // at most 2e8 mode-steps (about ten seconds in a release build).
        let work = substeps * (points - 1) as f64 * n as f64;
        if work.is_nan() || work > MAX_MODE_STEPS {
            let slowest = load.speed * work / MAX_MODE_STEPS;
            return Err(ParameterError::new(
                "speed",
                load.speed,
                "m/s",
                format!(
                    "[{}, ∞) m/s for the moving-mass model with {n} modes (≈ {work:.3e} \
                     mode-steps; at most {MAX_MODE_STEPS:e}); use fewer modes or the moving force",
                    crate::error::format_approx(slowest)
                ),
            ));
        }
        let substeps = substeps as usize;
        let h = dt_out / substeps as f64;
        let diag = 0.5 * self.mass_per_length * self.span;
        let mut shapes = Workspace::new(n);
        let mut q = self.static_modes(weight, load.start_x);
        let mut p = vec![0.0; n];
        let mut time = Vec::with_capacity(points);
        let mut load_x = Vec::with_capacity(points);
        let mut deflection = Vec::with_capacity(points);
        let mut half = Vec::with_capacity(points);
        let half_modes = n.div_ceil(2);
        let record = |t: f64,
                      q: &[f64],
                      shapes: &mut Workspace,
                      time: &mut Vec<f64>,
                      load_x: &mut Vec<f64>,
                      deflection: &mut Vec<f64>,
                      half: &mut Vec<f64>| {
            let x = (load.start_x + load.speed * t).min(load.end_x());
            shapes.evaluate(PI * x / self.span, PI / self.span);
            let w: f64 = q.iter().zip(&shapes.phi).map(|(a, b)| a * b).sum();
            let w_half: f64 = q[..half_modes]
                .iter()
                .zip(&shapes.phi)
                .map(|(a, b)| a * b)
                .sum();
            time.push(t);
            load_x.push(x);
            deflection.push(w);
            half.push(w_half);
        };
        record(
            0.0,
            &q,
            &mut shapes,
            &mut time,
            &mut load_x,
            &mut deflection,
            &mut half,
        );
        let system = MovingMass {
            modes: self,
            load,
            weight,
            diag,
            shapes: RefCell::new(Workspace::new(n)),
        };
        let mut state: Vec<f64> = q.iter().chain(&p).copied().collect();
        let mut work = Rk4Workspace::new(2 * n);
        let mut t = 0.0;
        for k in 1..points {
            for s in 0..substeps {
                let t0 = (k - 1) as f64 * dt_out + s as f64 * h;
                rk4::step(&system, t0, &mut state, h, &mut work);
            }
            q.copy_from_slice(&state[..n]);
            t = k as f64 * dt_out;
            record(
                t,
                &q,
                &mut shapes,
                &mut time,
                &mut load_x,
                &mut deflection,
                &mut half,
            );
        }
        let _ = t;
        let truncation_change = deflection
            .iter()
            .zip(&half)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let trajectory = LoadTrajectory {
            time,
            load_x,
            deflection_down: deflection,
        };
        p.copy_from_slice(&state[n..]);
        let final_state = q.into_iter().zip(p).collect();
        Ok(self.finish(load, trajectory, final_state, truncation_change))
    }

    /// Residual vibration after the ride (module docs). For a moving mass that stops on the
    /// span the mass would stay coupled to the structure; the free vibration here is that of
    /// the structure alone about its static state under the force (the load's inertia after the
    /// ride is neglected, stated in the beam and string docs).
    fn finish(
        &self,
        load: &MovingLoad,
        trajectory: LoadTrajectory,
        final_state: Vec<(f64, f64)>,
        truncation_change: f64,
    ) -> ModalResponse {
        let left_span = load.end_x() >= self.span * (1.0 - 1e-12);
        let reference_x = if left_span {
            0.5 * self.span
        } else {
            load.end_x()
        };
        let statics = if left_span {
            vec![0.0; self.omegas.len()]
        } else {
            self.static_modes(load.weight(), load.end_x())
        };
        let sigma = self.damping_rate;
        let offsets: Vec<(f64, f64)> = final_state
            .iter()
            .zip(&statics)
            .map(|(&(q, p), s)| (q - s, p))
            .collect();
        let amplitudes: Vec<f64> = offsets
            .iter()
            .zip(&self.omegas)
            .map(|(&(u, p), &w)| {
                let wd = (w * w - sigma * sigma).sqrt();
                u.hypot((p + sigma * u) / wd)
            })
            .collect();
        let shapes: Vec<f64> = (1..=self.omegas.len())
            .map(|j| (j as f64 * PI * reference_x / self.span).sin())
            .collect();
        let contributions: Vec<f64> = amplitudes
            .iter()
            .zip(&shapes)
            .map(|(a, s)| (a * s).abs())
            .collect();
        let largest = contributions.iter().copied().fold(0.0, f64::max);
        let residual_amplitude = if largest == 0.0 {
            0.0
        } else {
            // Sample one fundamental period finely enough for the highest mode that matters.
            let active = contributions
                .iter()
                .rposition(|&c| c > 1e-4 * largest)
                .unwrap_or(0);
            let ratio = self.omegas[active] / self.omegas[0];
            let samples = (16.0 * ratio).clamp(64.0, 100_000.0) as usize;
            let period = 2.0 * PI / self.omegas[0];
            let mut worst: f64 = 0.0;
            for k in 0..samples {
                let t = period * k as f64 / samples as f64;
                let mut w = 0.0;
                for ((&(u, p), &omega), &shape) in offsets.iter().zip(&self.omegas).zip(&shapes) {
                    if shape == 0.0 {
                        continue;
                    }
                    let (ec, es) = decayed_cos_sin(sigma, omega * omega - sigma * sigma, t);
                    w += (u * ec + (p + sigma * u) * es) * shape;
                }
                worst = worst.max(w.abs());
            }
            worst
        };
        ModalResponse {
            trajectory,
            modes: self.omegas.len(),
            truncation_change,
            residual_reference_x: reference_x,
            residual_amplitude,
            residual_mode_amplitudes: amplitudes,
            left_span,
        }
    }
}

/// The coupled Galerkin equations of a moving mass on N modes as a first-order system in
/// (q, p = q̇), 2N components, for the slice RK4: M(x) p' = D(−2σ p − ω² q) + φ F_point with
/// M = D + m φ φᵀ inverted by Sherman–Morrison (module docs).
struct MovingMass<'a> {
    modes: &'a SimplySupported,
    load: &'a MovingLoad,
    weight: f64,
    diag: f64,
    shapes: RefCell<Workspace>,
}

impl DynSystem for MovingMass<'_> {
    fn dimension(&self) -> usize {
        2 * self.modes.omegas.len()
    }

    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.modes.omegas.len();
        let (q, p) = y.split_at(n);
        let (out_q, out_p) = dy.split_at_mut(n);
        let load = self.load;
        let span = self.modes.span;
        let diag = self.diag;
        let mut shapes = self.shapes.borrow_mut();
        let x = load.start_x + load.speed * t;
        shapes.evaluate(PI * x / span, PI / span);
        let v = load.speed;
        let mut convective = 0.0;
        for i in 0..n {
            convective += 2.0 * v * shapes.dphi[i] * p[i] + v * v * shapes.ddphi[i] * q[i];
        }
        let point_force = self.weight - load.mass * convective;
        // r = D(−2σ p − ω² q) + φ F_point, then M⁻¹ r by Sherman–Morrison.
        let mut phi_r = 0.0;
        let mut phi_phi = 0.0;
        for i in 0..n {
            let w2 = self.modes.omegas[i] * self.modes.omegas[i];
            let r = diag * (-2.0 * self.modes.damping_rate * p[i] - w2 * q[i])
                + shapes.phi[i] * point_force;
            out_p[i] = r;
            phi_r += shapes.phi[i] * r;
            phi_phi += shapes.phi[i] * shapes.phi[i];
        }
        let correction = load.mass * phi_r / (diag + load.mass * phi_phi);
        for i in 0..n {
            out_p[i] = (out_p[i] - shapes.phi[i] * correction) / diag;
            out_q[i] = p[i];
        }
    }
}

/// Mode shapes and their x-derivatives at one point, by the angle-addition recurrence.
struct Workspace {
    phi: Vec<f64>,
    dphi: Vec<f64>,
    ddphi: Vec<f64>,
}

impl Workspace {
    fn new(n: usize) -> Self {
        Self {
            phi: vec![0.0; n],
            dphi: vec![0.0; n],
            ddphi: vec![0.0; n],
        }
    }

    /// φ_j = sin(jθ), φ_j' = jk cos(jθ), φ_j'' = −(jk)² sin(jθ), θ = πx/l, k = π/l.
    fn evaluate(&mut self, theta: f64, wave: f64) {
        let (s1, c1) = theta.sin_cos();
        let (mut s, mut c) = (s1, c1);
        for i in 0..self.phi.len() {
            let jk = (i + 1) as f64 * wave;
            self.phi[i] = s;
            self.dphi[i] = jk * c;
            self.ddphi[i] = -jk * jk * s;
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
        }
    }
}

/// Shared by the beam and string tests: the largest gap between the moving-mass and the
/// moving-force responses, relative to the moving-force peak, for a load of inertia `mass`
/// (kg) with the same weight as `force_load` (g scaled so m g is unchanged).
#[cfg(test)]
pub(crate) fn inertia_gap(
    respond: impl Fn(&MovingLoad, ModalOptions) -> ModalResponse,
    force_load: &MovingLoad,
    options: ModalOptions,
    mass: f64,
) -> f64 {
    let force = respond(force_load, options);
    let peak = force.trajectory.max_abs_deflection();
    let load = MovingLoad {
        mass,
        gravity: force_load.weight() / mass,
        ..*force_load
    };
    let r = respond(
        &load,
        ModalOptions {
            moving_mass: true,
            steps_per_radian: 20.0,
            ..options
        },
    );
    r.trajectory
        .deflection_down
        .iter()
        .zip(&force.trajectory.deflection_down)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / peak
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exprel_matches_its_definition_on_both_sides_of_the_switch() {
        for z in [
            Complex::new(0.3, 0.35),
            Complex::new(0.36, 0.36),
            Complex::new(-2.0, 5.0),
            Complex::new(1e-9, -1e-9),
        ] {
            let e = z.exprel();
            // e z + 1 = e^z (identity).
            let back = e.mul(z).add(Complex::new(1.0, 0.0));
            let exp = z.exp();
            assert!((back.re - exp.re).abs() < 1e-15 && (back.im - exp.im).abs() < 1e-15);
        }
    }

    #[test]
    fn forced_response_matches_the_undamped_closed_forms() {
        // q'' + ω² q = sin(Ωt) from rest (Duhamel integral by hand, textbook result):
        // q = (sin Ωt − (Ω/ω) sin ωt)/(ω² − Ω²); resonance Ω = ω: (sin ωt − ωt cos ωt)/(2ω²).
        let (w, t) = (2.0f64, 3.7f64);
        for drive in [0.5f64, 1.9, 3.0] {
            let (r, _) = forced_zero_state(0.0, w, drive, t);
            let expected =
                ((drive * t).sin() - drive / w * (w * t).sin()) / (w * w - drive * drive);
            assert!((r.im - expected).abs() < 1e-14, "{drive}");
        }
        let (r, _) = forced_zero_state(0.0, w, w, t);
        let expected = ((w * t).sin() - w * t * (w * t).cos()) / (2.0 * w * w);
        assert!((r.im - expected).abs() < 1e-14);
        // Continuity through resonance: Ω = ω(1 ± 1e-9) differs from the limit by O(1e-9).
        let (near, _) = forced_zero_state(0.0, w, w * (1.0 + 1e-9), t);
        assert!((near.im - expected).abs() < 1e-8);
        // Cosine forcing, damped: compare with RK4 (independent).
        let (sigma, drive) = (0.3, 1.7);
        let (r, rp) = forced_zero_state(sigma, w, drive, t);
        let (mut q, mut p, mut tt) = (0.0f64, 0.0f64, 0.0f64);
        let h = t / 20_000.0;
        let acc = |t: f64, q: f64, p: f64| (drive * t).cos() - 2.0 * sigma * p - w * w * q;
        for _ in 0..20_000 {
            let (k1q, k1p) = (p, acc(tt, q, p));
            let (k2q, k2p) = (
                p + 0.5 * h * k1p,
                acc(tt + 0.5 * h, q + 0.5 * h * k1q, p + 0.5 * h * k1p),
            );
            let (k3q, k3p) = (
                p + 0.5 * h * k2p,
                acc(tt + 0.5 * h, q + 0.5 * h * k2q, p + 0.5 * h * k2p),
            );
            let (k4q, k4p) = (p + h * k3p, acc(tt + h, q + h * k3q, p + h * k3p));
            q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
            p += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
            tt += h;
        }
        assert!((r.re - q).abs() < 1e-12 && (rp.re - p).abs() < 1e-12);
    }
}
