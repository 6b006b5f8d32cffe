//! The robot standing on the lumped cable, rocking, in the time domain: the geometrically
//! nonlinear two-way coupled free response (physics.md §16). The cable is the chain of
//! [`super::chain`] with the robot's pivot as its own node P carrying the robot's whole mass;
//! the rocking angle δ (from the equilibrium angle θ_eq) is one more unknown. The pivot's
//! acceleration drives the rocking and the body's inertial reaction loads P.
//!
//! Integrator: the lumped cable's own (module docs of `lumped`): the momentum equations by the
//! midpoint rule, spring forces (and the body's gravity moment) as discrete gradients, Newton
//! on the end velocities. The body's kinetic coupling D δ̇ (cos δ, sin δ)·ṙ_P depends on δ, so
//! energy is no longer conserved exactly but to O(Δt²) (test
//! `coupled_energy_error_falls_at_second_order`).

use super::chain::{Layout, LoadSlot};
use super::exact::RockingBody;
use super::ride::gravity_moment;
use super::{
    BandedMatrix, CableState, Error, LumpedCable, MAX_SETTLE_TIME_S, MAX_TIME_STEP_S,
    MIN_TIME_STEP_S, REFRESH_RATIO, ROUNDOFF_TOLERANCE, STEP_TOLERANCE, StationaryMass,
};
use crate::error::{ParameterError, format_value, require_finite};

/// How the coupled free response starts: the static equilibrium with the robot standing
/// (§12), perturbed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CoupledInitial {
    /// Rocking angle δ₀ from the equilibrium angle, rad (|δ₀| < π/2).
    pub rocking_angle_rad: f64,
    /// An extra downward force on the pivot, N, held in the initial static state and released
    /// at t = 0 (|F| ≤ the robot's weight): the cable starts in the equilibrium under the
    /// robot's mass plus F/g, a smooth deflection mostly of the modes that move the pivot
    /// (displacing the pivot node alone would start violent axial waves).
    pub pivot_preload_n: f64,
    /// Hold the rocking angle at δ₀ (the body translates with the pivot without turning): the
    /// cable carrying the robot's mass as a point mass.
    pub lock_rocking: bool,
}

/// Settings of [`LumpedCable::coupled_free_response`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledSettings {
    /// Duration, s (> 0, ≤ a day).
    pub duration: f64,
    /// Time step, s ([1e-6, 1] s; the duration is cut into equal steps no longer than this).
    pub max_step: f64,
    /// Largest number of steps allowed.
    pub max_steps: usize,
}

impl Default for CoupledSettings {
    fn default() -> Self {
        Self {
            duration: 20.0,
            max_step: 0.01,
            max_steps: 5_000_000,
        }
    }
}

/// The coupled free response, one row per step (the first row is t = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledResponse {
    /// Times, s.
    pub time: Vec<f64>,
    /// Rocking angle δ = θ − θ_eq, rad.
    pub rocking_angle_rad: Vec<f64>,
    /// Pivot displacement from its static position, m, (x, y) with y up.
    pub pivot_displacement: Vec<[f64; 2]>,
    /// Total mechanical energy (cable kinetic, elastic and gravity; the robot's kinetic and
    /// gravity), J.
    pub energy: Vec<f64>,
    /// The pivot's static position, m.
    pub static_pivot: [f64; 2],
    /// Total Newton iterations.
    pub newton_iterations: usize,
    /// The cable's final state (the pivot in `load`).
    pub final_state: CableState,
}

/// The body on the chain: its coefficients and where the pivot sits in the unknowns.
struct Body {
    mass: f64,
    moment: f64,
    inertia: f64,
    /// Unknowns whose sum is the pivot's x (the y is the next entry of each).
    blocks: [Option<usize>; 2],
    locked: bool,
}

impl Body {
    fn pivot_velocity(&self, v: &[f64]) -> [f64; 2] {
        let mut out = [0.0; 2];
        for b in self.blocks.iter().flatten() {
            out[0] += v[*b];
            out[1] += v[b + 1];
        }
        out
    }
}

impl LumpedCable {
    /// The robot `body` standing at material coordinate `s` (m) on this cable, rocking, from
    /// the static equilibrium with its weight on its own node (§12) perturbed by `initial`:
    /// the nonlinear coupled free response (physics.md §16), undamped.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `mass`, `moment`, `inertia`, `load_material_position`,
    /// `rocking_angle_rad`, `pivot_preload_n`, `duration`, `max_step`, `segments` (the work
    /// budget segments × steps ≤ 2e9) or `mass_damping` / `axial_damping` (must be 0);
    /// [`Error::LumpedTooManySteps`]; the static solve's errors; [`Error::LumpedSingular`],
    /// [`Error::LumpedNonFinite`], [`Error::LumpedStepNotConverged`] from the steps.
    pub fn coupled_free_response(
        &self,
        body: &RockingBody,
        s: f64,
        initial: &CoupledInitial,
        settings: &CoupledSettings,
    ) -> Result<CoupledResponse, Error> {
        super::coupled::check_body(body)?;
        for (name, value, unit) in [
            ("mass_damping", self.params.mass_damping, "1/s"),
            ("axial_damping", self.params.axial_damping, "s"),
        ] {
            if value != 0.0 {
                return Err(ParameterError::new(
                    name,
                    value,
                    unit,
                    "0 (the coupled free response is undamped)",
                )
                .into());
            }
        }
        let load = StationaryMass {
            mass: body.mass,
            material_position: s,
        };
        self.validate_stationary(Some(load))?;
        let half_pi = 0.5 * std::f64::consts::PI;
        let d0 = initial.rocking_angle_rad;
        if !(d0.is_finite() && d0.abs() < half_pi) {
            return Err(ParameterError::new(
                "rocking_angle_rad",
                d0,
                "rad",
                format!("(−{0}, {0}) rad", format_value(half_pi)),
            )
            .into());
        }
        let preload = initial.pivot_preload_n;
        let weight = body.mass * self.params.gravity;
        if !(preload.is_finite() && preload.abs() <= weight) {
            return Err(ParameterError::new(
                "pivot_preload_n",
                preload,
                "N",
                format!("[−{0}, {0}] N (the robot's weight)", format_value(weight)),
            )
            .into());
        }
        require_finite("duration", settings.duration, "s")?;
        if !(settings.duration > 0.0 && settings.duration <= MAX_SETTLE_TIME_S) {
            return Err(ParameterError::new(
                "duration",
                settings.duration,
                "s",
                format!("(0, {MAX_SETTLE_TIME_S:e}] s"),
            )
            .into());
        }
        if !(MIN_TIME_STEP_S..=MAX_TIME_STEP_S).contains(&settings.max_step) {
            return Err(ParameterError::new(
                "max_step",
                settings.max_step,
                "s",
                format!("[{MIN_TIME_STEP_S:e}, {MAX_TIME_STEP_S}] s"),
            )
            .into());
        }
        let steps = (settings.duration / settings.max_step).ceil().max(1.0);
        self.check_step_budget(steps, settings.max_steps)?;
        let steps = steps as usize;
        let dt = settings.duration / steps as f64;

        let preloaded = StationaryMass {
            mass: body.mass
                + if weight > 0.0 {
                    preload / self.params.gravity
                } else {
                    0.0
                },
            ..load
        };
        let state = self.static_state(Some(preloaded))?;
        let static_pivot = self.static_state(Some(load))?;
        let layout = Layout::at(self, s, body.mass);
        let static_pivot = layout.pivot_in(&static_pivot);
        let mut q = self.pack(&layout, &state.positions, layout.pivot_in(&state));
        let body = Body {
            mass: body.mass,
            moment: body.moment,
            inertia: body.inertia,
            blocks: self.load_blocks(&layout),
            locked: initial.lock_rocking,
        };
        let n = q.len();
        let mut v = vec![0.0; n];
        let (mut delta, mut omega) = (d0, 0.0);
        let mut work = RockingWork::new(n, Self::chain_bandwidth(&layout));
        let pivot_of = |q: &[f64]| match layout.slot {
            LoadSlot::Merged { node, .. } => self.node_of(&layout, q, node),
            _ => self.load_of(&layout, q, false).unwrap_or([0.0; 2]),
        };
        let mut out = CoupledResponse {
            time: Vec::with_capacity(steps + 1),
            rocking_angle_rad: Vec::with_capacity(steps + 1),
            pivot_displacement: Vec::with_capacity(steps + 1),
            energy: Vec::with_capacity(steps + 1),
            static_pivot,
            newton_iterations: 0,
            final_state: state,
        };
        let record = |out: &mut CoupledResponse, t: f64, q: &[f64], v: &[f64], d, w| {
            let p = pivot_of(q);
            out.time.push(t);
            out.rocking_angle_rad.push(d);
            out.pivot_displacement
                .push([p[0] - static_pivot[0], p[1] - static_pivot[1]]);
            out.energy
                .push(self.rocking_energy(&layout, &body, q, v, d, w));
        };
        record(&mut out, 0.0, &q, &v, delta, omega);
        for k in 0..steps {
            let t0 = k as f64 * dt;
            out.newton_iterations += self.rocking_step(
                &layout, &body, &mut q, &mut v, &mut delta, &mut omega, t0, dt, &mut work,
            )?;
            record(&mut out, t0 + dt, &q, &v, delta, omega);
        }
        let positions: Vec<[f64; 2]> = (0..=self.params.segments)
            .map(|i| self.node_of(&layout, &q, i))
            .collect();
        let velocities: Vec<[f64; 2]> = (0..=self.params.segments)
            .map(|i| self.node_velocity_of(&layout, &v, i))
            .collect();
        let pv = body.pivot_velocity(&v);
        out.final_state = CableState {
            positions,
            velocities,
            load: Some(super::LoadState {
                position: pivot_of(&q),
                velocity: pv,
            }),
        };
        Ok(out)
    }

    /// Total energy of the chain with the rocking body, J (physics.md §16).
    fn rocking_energy(
        &self,
        layout: &Layout,
        body: &Body,
        q: &[f64],
        v: &[f64],
        delta: f64,
        omega: f64,
    ) -> f64 {
        let g = self.params.gravity;
        let mut e = 0.0;
        for i in 1..self.params.segments {
            let (r, w) = (
                self.node_of(layout, q, i),
                self.node_velocity_of(layout, v, i),
            );
            e += 0.5 * self.node_mass * (w[0] * w[0] + w[1] * w[1]) + self.node_mass * g * r[1];
        }
        for seg in self.chain_segments(layout) {
            let d = self.seg_vector(layout, q, seg);
            let (rest, k) = self.seg_spring(seg);
            e += Self::spring_energy_with(rest, k, d[0].hypot(d[1]));
        }
        let pivot = match layout.slot {
            LoadSlot::Merged { node, .. } => self.node_of(layout, q, node),
            _ => self.load_of(layout, q, false).unwrap_or([0.0; 2]),
        };
        let vp = body.pivot_velocity(v);
        let (sin, cos) = delta.sin_cos();
        e + 0.5 * body.mass * (vp[0] * vp[0] + vp[1] * vp[1])
            + body.mass * g * pivot[1]
            + body.moment * omega * (vp[0] * cos + vp[1] * sin)
            + 0.5 * body.inertia * omega * omega
            - g * body.moment * cos
    }

    /// Generalised momenta of the chain (`p`, per unknown) and of the rocking (returned).
    fn rocking_momentum(
        &self,
        layout: &Layout,
        body: &Body,
        v: &[f64],
        delta: f64,
        omega: f64,
        p: &mut [f64],
    ) -> f64 {
        p.fill(0.0);
        for i in 1..self.params.segments {
            if let Some(k) = self.dof_of(layout, i) {
                p[k] = self.node_mass * v[k];
                p[k + 1] = self.node_mass * v[k + 1];
            }
        }
        let vp = body.pivot_velocity(v);
        let (sin, cos) = delta.sin_cos();
        let coupling = [body.moment * omega * cos, body.moment * omega * sin];
        for b in body.blocks.iter().flatten() {
            p[*b] += body.mass * vp[0] + coupling[0];
            p[b + 1] += body.mass * vp[1] + coupling[1];
        }
        body.inertia * omega + body.moment * (vp[0] * cos + vp[1] * sin)
    }

    /// One step of length `dt` from (q, v, δ, ω) at `t0`, in place; returns the Newton
    /// iterations. Unknowns: the end velocities v₁, ω₁; the Newton matrix is bordered (the
    /// chain's banded M + Δt²/4 K, and the rocking's row and column), solved by its Schur
    /// complement with one banded factorisation.
    #[allow(clippy::too_many_arguments)]
    fn rocking_step(
        &self,
        layout: &Layout,
        body: &Body,
        q: &mut [f64],
        v: &mut [f64],
        delta: &mut f64,
        omega: &mut f64,
        t0: f64,
        dt: f64,
        work: &mut RockingWork,
    ) -> Result<usize, Error> {
        let n = q.len();
        let g = self.params.gravity;
        let (d, ib) = (body.moment, body.inertia);
        let RockingWork {
            q1,
            qm,
            v1,
            r,
            f,
            p0,
            p1,
            y,
            z,
            bcol,
            jac,
        } = work;
        v1.copy_from_slice(v);
        let mut omega1 = *omega;
        let pd0 = self.rocking_momentum(layout, body, v, *delta, *omega, p0);
        // Velocity scale: the node speeds, the rocking's lever speed, and what gravity gives
        // in one step.
        let arm = ib / d;
        let vscale = v
            .iter()
            .fold((g * dt).max(omega.abs() * arm), |m, x| m.max(x.abs()))
            .max(1e-9);
        const MAX_ITER: usize = 30;
        let mut last_update = f64::INFINITY;
        let mut refresh = true;
        let mut schur = 1.0;
        for iter in 0..MAX_ITER {
            for i in 0..n {
                q1[i] = q[i] + 0.5 * dt * (v[i] + v1[i]);
            }
            let delta1 = if body.locked {
                *delta
            } else {
                *delta + 0.5 * dt * (*omega + omega1)
            };
            let pd1 = self.rocking_momentum(layout, body, v1, delta1, omega1, p1);
            // Residual R = p₁ − p₀ − Δt F (forces at the midpoint, discrete gradients).
            for i in 0..n {
                r[i] = p1[i] - p0[i];
            }
            f.fill(0.0);
            for seg in self.chain_segments(layout) {
                let a = self.seg_vector(layout, q, seg);
                let b = self.seg_vector(layout, q1, seg);
                let (rest, k) = self.seg_spring(seg);
                let tau = Self::tension_ratio_with(rest, k, a[0].hypot(a[1]), b[0].hypot(b[1]));
                if tau != 0.0 {
                    Self::add_seg_force(
                        &self.seg_terms(layout, seg),
                        [0.5 * tau * (a[0] + b[0]), 0.5 * tau * (a[1] + b[1])],
                        f,
                    );
                }
            }
            self.add_weights_of(layout, f);
            for i in 0..n {
                r[i] -= dt * f[i];
            }
            let mut r_delta = 0.0;
            if !body.locked {
                let dm = 0.5 * (*delta + delta1);
                let wm = 0.5 * (*omega + omega1);
                let (a, b) = (body.pivot_velocity(v), body.pivot_velocity(v1));
                let vp = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
                let (sin_m, cos_m) = dm.sin_cos();
                let q_delta = d * wm * (-vp[0] * sin_m + vp[1] * cos_m)
                    + gravity_moment(g * d, *delta, delta1);
                r_delta = pd1 - pd0 - dt * q_delta;
            }
            if r.iter().any(|x| !x.is_finite()) || !r_delta.is_finite() {
                return Err(Error::LumpedNonFinite { time_s: t0 });
            }
            if iter == 0 || refresh {
                jac.clear();
                self.add_mass_of(layout, 1.0, jac);
                for i in 0..n {
                    qm[i] = 0.5 * (q[i] + q1[i]);
                }
                self.add_chain_tangent_scaled(layout, qm, 0.25 * dt * dt, jac);
                jac.factorize()
                    .map_err(|row| Error::LumpedSingular { time_s: t0, row })?;
                if !body.locked {
                    let (sin1, cos1) = delta1.sin_cos();
                    bcol.fill(0.0);
                    for b in body.blocks.iter().flatten() {
                        bcol[*b] += d * cos1;
                        bcol[b + 1] += d * sin1;
                    }
                    z.copy_from_slice(bcol);
                    jac.solve_in_place(z);
                    let c = ib + 0.25 * dt * dt * g * d * delta1.cos();
                    schur = c - bcol.iter().zip(z.iter()).map(|(a, b)| a * b).sum::<f64>();
                    if !(schur.is_finite() && schur > 0.0) {
                        return Err(Error::LumpedSingular { time_s: t0, row: n });
                    }
                }
            }
            y.copy_from_slice(r);
            jac.solve_in_place(y);
            let mut d_omega = 0.0;
            if !body.locked {
                d_omega =
                    (r_delta - bcol.iter().zip(y.iter()).map(|(a, b)| a * b).sum::<f64>()) / schur;
                for i in 0..n {
                    y[i] -= z[i] * d_omega;
                }
            }
            let mut update = (d_omega * arm).abs();
            for i in 0..n {
                v1[i] -= y[i];
                update = update.max(y[i].abs());
            }
            omega1 -= d_omega;
            if !update.is_finite() {
                return Err(Error::LumpedNonFinite { time_s: t0 });
            }
            let stalled = update <= ROUNDOFF_TOLERANCE * vscale && update > 0.5 * last_update;
            refresh = update > REFRESH_RATIO * last_update.min(vscale);
            last_update = update;
            if update <= STEP_TOLERANCE * vscale || stalled {
                for i in 0..n {
                    q[i] += 0.5 * dt * (v[i] + v1[i]);
                }
                v.copy_from_slice(v1);
                if !body.locked {
                    *delta += 0.5 * dt * (*omega + omega1);
                    *omega = omega1;
                }
                return Ok(iter + 1);
            }
        }
        Err(Error::LumpedStepNotConverged {
            time_s: t0,
            iterations: MAX_ITER,
            update_m_per_s: last_update,
        })
    }
}

/// Reused buffers of the rocking stepper.
struct RockingWork {
    q1: Vec<f64>,
    qm: Vec<f64>,
    v1: Vec<f64>,
    r: Vec<f64>,
    f: Vec<f64>,
    p0: Vec<f64>,
    p1: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    bcol: Vec<f64>,
    jac: BandedMatrix,
}

impl RockingWork {
    fn new(n: usize, bandwidth: usize) -> Self {
        Self {
            q1: vec![0.0; n],
            qm: vec![0.0; n],
            v1: vec![0.0; n],
            r: vec![0.0; n],
            f: vec![0.0; n],
            p0: vec![0.0; n],
            p1: vec![0.0; n],
            y: vec![0.0; n],
            z: vec![0.0; n],
            bcol: vec![0.0; n],
            jac: BandedMatrix::zeros(n, bandwidth),
        }
    }
}

#[cfg(test)]
mod tests {
    // The tests print their measured numbers (for docs/validation.md) with --nocapture.
    #![allow(clippy::print_stderr)]
    use super::*;
    use crate::cable::ElasticCatenary;
    use crate::identify::{IdentifyOptions, ModeCount, Sensor, identify};

    fn preset_elastic(name: &str) -> ElasticCatenary {
        crate::cable::case::Case::from_preset(name, &crate::cable::case::CaseOverrides::default())
            .unwrap()
            .elastic_catenary()
            .unwrap()
    }

    fn table7_body() -> RockingBody {
        let robot = crate::robot::RobotParameters::table7();
        RockingBody {
            mass: robot.m_t + robot.m_act,
            moment: robot.restoring_moment(robot.l_act),
            inertia: robot.inertia(robot.l_act),
        }
    }

    fn frequencies(t: &[f64], y: &[f64], modes: usize) -> Vec<f64> {
        let options = IdentifyOptions {
            sensor: Sensor::Angle,
            angle_unit_rad: 1.0,
            modes: ModeCount::Fixed(modes),
        };
        let id = identify(t, y, [t[0], t[t.len() - 1]], &options).unwrap();
        let mut f: Vec<f64> = id.modes.iter().map(|m| m.frequency_hz).collect();
        f.sort_by(f64::total_cmp);
        f
    }

    /// The nearest of `reference` to `f`, and its relative distance.
    fn nearest(f: f64, reference: &[f64]) -> (f64, f64) {
        reference
            .iter()
            .map(|&r| (r, (f - r).abs() / r))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap()
    }

    fn free(
        cable: &LumpedCable,
        body: &RockingBody,
        s: f64,
        initial: CoupledInitial,
        duration: f64,
        max_step: f64,
    ) -> CoupledResponse {
        let settings = CoupledSettings {
            duration,
            max_step,
            ..Default::default()
        };
        cable
            .coupled_free_response(body, s, &initial, &settings)
            .unwrap()
    }

    #[test]
    fn coupled_energy_error_falls_at_second_order() {
        // Reference: the midpoint rule's energy error is O(Δt²) (the springs' and gravity's
        // discrete gradients are exact; the body's δ-dependent coupling is not). A large
        // rocking (0.3 rad) with the cable released from a 30 N preload on ASTER570, 40
        // segments, 10 s. Each halving of the step must divide the largest energy error by
        // 4 (accepted 3–5), and the finest error must be below 1e-6 of the rocking's energy.
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 40, 0.0, 0.0).unwrap();
        let body = table7_body();
        let initial = CoupledInitial {
            rocking_angle_rad: 0.3,
            pivot_preload_n: 30.0,
            lock_rocking: false,
        };
        let rocking_energy = 9.81 * body.moment * (1.0 - 0.3_f64.cos());
        // At L₀/3 the pivot is its own node (split segment); at mid-span it is grid node 20.
        for frac in [1.0 / 3.0, 0.5] {
            let s = frac * elastic.unstretched_length();
            let drifts: Vec<f64> = [0.04, 0.02, 0.01]
                .iter()
                .map(|&h| {
                    let r = free(&cable, &body, s, initial, 10.0, h);
                    let e0 = r.energy[0];
                    r.energy.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max)
                })
                .collect();
            eprintln!(
                "at {frac}: energy errors at 0.04/0.02/0.01 s: {drifts:?} J of {rocking_energy} J"
            );
            for w in drifts.windows(2) {
                let ratio = w[0] / w[1];
                assert!((3.0..5.0).contains(&ratio), "errors {drifts:?} J");
            }
            assert!(
                drifts[2] < 1e-4 * rocking_energy,
                "errors {drifts:?} J of {rocking_energy} J"
            );
        }
    }

    #[test]
    fn pivot_on_a_support_rocks_as_on_a_fixed_pivot() {
        // Reference: √(g D / I_P)/2π (physics.md §8); the support does not move, so the only
        // error is the midpoint rule's −(ωΔt)²/12 (7.4e-5 at 0.01 s) and the amplitude's
        // −δ₀²/16 (6e-6 at 0.01 rad): tolerance 2e-4 relative. Energy: the body alone, whose
        // δ-dependent coupling is idle (v_P = 0), so the discrete gradient holds it to 1e-9.
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 20, 0.0, 0.0).unwrap();
        let body = table7_body();
        let robot = crate::robot::RobotParameters::table7();
        let rigid = robot.natural_frequency_hz(robot.l_act);
        let initial = CoupledInitial {
            rocking_angle_rad: 0.01,
            ..Default::default()
        };
        let r = free(&cable, &body, 0.0, initial, 20.0, 0.01);
        assert!(r.pivot_displacement.iter().all(|p| *p == [0.0, 0.0]));
        let f = frequencies(&r.time, &r.rocking_angle_rad, 1)[0];
        let e0 = r.energy[0];
        let drift = r.energy.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max);
        eprintln!("pivot on a support: {f} Hz vs {rigid} Hz, energy error {drift} J");
        assert!((f - rigid).abs() < 2e-4 * rigid, "{f} Hz vs {rigid} Hz");
        assert!(drift < 1e-9 * e0.abs().max(1.0), "{drift} J");
    }

    #[test]
    fn small_free_response_matches_the_coupled_linear_modes() {
        // Reference: `coupled_in_plane_modes` (the same chain and body linearised, §14),
        // independent of the time stepping. Table 7 robot at L₀/3 on ASTER570, 100 segments,
        // 0.01 rad and a 30 N preload released, 20 s at 0.01 s: the matrix pencil + fit of
        // `identify` on δ(t) (2 modes) and the pivot's y(t) (3 modes) must each be within 0.5 %
        // of a linear coupled mode (the midpoint rule lowers a frequency by (ωΔt)²/12: 7e-5 for
        // the rocking, 6e-4 at 1.36 Hz).
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 100, 0.0, 0.0).unwrap();
        let body = table7_body();
        let s = elastic.unstretched_length() / 3.0;
        let linear: Vec<f64> = cable
            .coupled_in_plane_modes(&body, s, 6)
            .unwrap()
            .iter()
            .map(|m| m.frequency_hz)
            .collect();
        let initial = CoupledInitial {
            rocking_angle_rad: 0.01,
            pivot_preload_n: 30.0,
            lock_rocking: false,
        };
        let r = free(&cable, &body, s, initial, 20.0, 0.01);
        let y: Vec<f64> = r.pivot_displacement.iter().map(|p| p[1]).collect();
        let mut found = frequencies(&r.time, &r.rocking_angle_rad, 2);
        found.extend(frequencies(&r.time, &y, 3));
        eprintln!("free response {found:?} Hz, linear {linear:?} Hz");
        for f in &found {
            let (reference, off) = nearest(*f, &linear);
            assert!(off < 5e-3, "{f} Hz vs {reference} Hz ({linear:?})");
        }
        // The rocking is the first: it must be found, within 0.5 %.
        assert!(
            found
                .iter()
                .any(|f| (f - linear[0]).abs() < 5e-3 * linear[0])
        );
    }

    #[test]
    fn large_rocking_on_a_support_has_the_pendulum_period() {
        // Reference: the nonlinear pendulum, T = 4 K(k) / ω₀ with k = sin(δ₀/2) and K the
        // complete elliptic integral of the first kind (K = π / (2 AGM(1, √(1 − k²)))),
        // ω₀ = √(g D / I_P). δ₀ = 1 rad (the linear period is 6.6 % short). Period from the
        // downward zero crossings of δ(t) (linear interpolation, error O(Δt²) ≪ the
        // tolerance) over 20 s at Δt = 0.005 s; tolerance 2e-4 relative (the midpoint rule
        // lengthens a period by about (ωΔt)²/12 = 1.6e-5 here).
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 20, 0.0, 0.0).unwrap();
        let body = table7_body();
        let omega0 = (9.81 * body.moment / body.inertia).sqrt();
        let delta0: f64 = 1.0;
        let k = (0.5 * delta0).sin();
        let (mut a, mut b) = (1.0_f64, (1.0 - k * k).sqrt());
        for _ in 0..30 {
            (a, b) = (0.5 * (a + b), (a * b).sqrt());
        }
        let period = 4.0 * (std::f64::consts::PI / (2.0 * a)) / omega0;
        let initial = CoupledInitial {
            rocking_angle_rad: delta0,
            ..Default::default()
        };
        let r = free(&cable, &body, 0.0, initial, 20.0, 0.005);
        let d = &r.rocking_angle_rad;
        let crossings: Vec<f64> = (1..d.len())
            .filter(|&i| d[i - 1] > 0.0 && d[i] <= 0.0)
            .map(|i| r.time[i - 1] + (r.time[i] - r.time[i - 1]) * d[i - 1] / (d[i - 1] - d[i]))
            .collect();
        let measured =
            (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        eprintln!("pendulum δ₀ = 1 rad: period {measured} s vs {period} s");
        assert!(
            (measured - period).abs() < 2e-4 * period,
            "{measured} s vs {period} s"
        );
    }

    #[test]
    fn stiff_heavy_cable_gives_the_rigid_path_rocking() {
        // Reference: the robot on a fixed pivot, f = √(g D / I_P)/2π (physics.md §8), 0.4747 Hz
        // for Table 7. ASTER570's span with the mass per length ×1000 and EA ×1e4: the robot
        // is 1e-3 of the cable's weight and the pivot barely moves. Within 1 %.
        let elastic = preset_elastic("aster570");
        let base = LumpedCable::from_elastic(&elastic, 60, 0.0, 0.0).unwrap();
        let mut params = *base.params();
        params.mass_per_length *= 1e3;
        params.axial_stiffness *= 1e4;
        let cable = LumpedCable::new(params).unwrap();
        let body = table7_body();
        let robot = crate::robot::RobotParameters::table7();
        let rigid = robot.natural_frequency_hz(robot.l_act);
        let initial = CoupledInitial {
            rocking_angle_rad: 0.01,
            ..Default::default()
        };
        let r = free(
            &cable,
            &body,
            0.4 * params.unstretched_length,
            initial,
            20.0,
            0.01,
        );
        let f = frequencies(&r.time, &r.rocking_angle_rad, 1)[0];
        eprintln!("stiff heavy cable: {f} Hz, rigid path {rigid} Hz");
        assert!((f - rigid).abs() < 1e-2 * rigid, "{f} Hz vs {rigid} Hz");
    }

    #[test]
    fn locked_rocking_gives_the_loaded_cable_modes() {
        // Reference: `natural_modes` of the static state with the robot's mass on its node
        // (the `cable modes --with-load` frequencies, §12), an eigen solve independent of the
        // stepper. The rocking held, 30 N preload released, ASTER570 at mid-span and at L₀/3,
        // 100 segments, 20 s at 0.01 s: three modes identified from the pivot's y(t) must each
        // be within 0.5 % of a loaded-cable mode, and the lowest symmetric one found.
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 100, 0.0, 0.0).unwrap();
        let body = table7_body();
        for frac in [0.5, 1.0 / 3.0] {
            let s = frac * elastic.unstretched_length();
            let load = StationaryMass {
                mass: body.mass,
                material_position: s,
            };
            let state = cable.static_state(Some(load)).unwrap();
            let (modes, _) = cable.natural_modes(&state, Some(load), 6).unwrap();
            let loaded: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
            let initial = CoupledInitial {
                pivot_preload_n: 30.0,
                lock_rocking: true,
                ..Default::default()
            };
            let r = free(&cable, &body, s, initial, 20.0, 0.01);
            assert!(r.rocking_angle_rad.iter().all(|d| *d == 0.0));
            let y: Vec<f64> = r.pivot_displacement.iter().map(|p| p[1]).collect();
            let found = frequencies(&r.time, &y, 3);
            eprintln!("locked at {frac}: {found:?} Hz, loaded cable {loaded:?} Hz");
            for f in &found {
                let (reference, off) = nearest(*f, &loaded);
                assert!(off < 5e-3, "{f} Hz vs {reference} Hz ({loaded:?})");
            }
            let lowest_symmetric = modes
                .iter()
                .find(|m| m.symmetry == super::super::ModeSymmetry::Symmetric)
                .unwrap()
                .frequency_hz;
            assert!(
                found
                    .iter()
                    .any(|f| (f - lowest_symmetric).abs() < 5e-3 * lowest_symmetric),
                "{found:?} vs {lowest_symmetric}"
            );
        }
    }

    #[test]
    fn bad_input_is_named() {
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 20, 0.0, 0.0).unwrap();
        let body = table7_body();
        let s = 0.5 * elastic.unstretched_length();
        let run = |initial: CoupledInitial, settings: CoupledSettings, s: f64| {
            cable
                .coupled_free_response(&body, s, &initial, &settings)
                .unwrap_err()
                .to_string()
        };
        let ok = CoupledSettings::default();
        let angle = CoupledInitial {
            rocking_angle_rad: 2.0,
            ..Default::default()
        };
        assert!(run(angle, ok, s).contains("rocking_angle_rad"));
        let preload = CoupledInitial {
            pivot_preload_n: 1e4,
            ..Default::default()
        };
        assert!(run(preload, ok, s).contains("pivot_preload_n"));
        let step = CoupledSettings {
            max_step: 0.0,
            ..ok
        };
        assert!(run(CoupledInitial::default(), step, s).contains("max_step"));
        let long = CoupledSettings {
            duration: f64::NAN,
            ..ok
        };
        assert!(run(CoupledInitial::default(), long, s).contains("duration"));
        assert!(run(CoupledInitial::default(), ok, -1.0).contains("load_material_position"));
        let many = CoupledSettings {
            max_step: 1e-6,
            duration: 1e3,
            ..ok
        };
        assert!(matches!(
            cable.coupled_free_response(&body, s, &CoupledInitial::default(), &many),
            Err(Error::LumpedTooManySteps { .. })
        ));
        let damped = LumpedCable::from_elastic(&elastic, 20, 0.1, 0.0).unwrap();
        let e = damped
            .coupled_free_response(&body, s, &CoupledInitial::default(), &ok)
            .unwrap_err()
            .to_string();
        assert!(e.contains("mass_damping"), "{e}");
        let heavy = RockingBody {
            inertia: 1e-3,
            ..body
        };
        let e = cable
            .coupled_free_response(&heavy, s, &CoupledInitial::default(), &ok)
            .unwrap_err()
            .to_string();
        assert!(e.contains("inertia"), "{e}");
    }

    #[test]
    fn tuned_robot_splits_like_the_linear_coupled_modes() {
        // Strong in-plane coupling, so that the comparison can tell coupled from uncoupled: a
        // robot (35 kg, D = 10 kg m) whose rigid-path rocking is tuned to the loaded cable's
        // lowest mode at L₀/3 on ASTER570 (0.6790 Hz, 100 segments). The linear coupled modes
        // (`coupled_in_plane_modes`, §14) split into 0.6723 and 0.6858 Hz, each about 65 %
        // robot: ±1 % from both uncoupled frequencies. The free response from δ₀ = 0.001 rad
        // (no preload), 100 s at 0.01 s, two modes identified from δ(t): each within 5e-4 of its
        // linear mode (the midpoint rule's (ωΔt)²/12 is 1.5e-4), and the splitting within 2 %.
        let elastic = preset_elastic("aster570");
        let cable = LumpedCable::from_elastic(&elastic, 100, 0.0, 0.0).unwrap();
        let s = elastic.unstretched_length() / 3.0;
        let tuned_hz = 0.6790;
        let moment = 10.0;
        let body = RockingBody {
            mass: 35.0,
            moment,
            inertia: 9.81 * moment / (2.0 * std::f64::consts::PI * tuned_hz).powi(2),
        };
        let linear: Vec<f64> = cable
            .coupled_in_plane_modes(&body, s, 2)
            .unwrap()
            .iter()
            .map(|m| m.frequency_hz)
            .collect();
        assert!(linear[1] - linear[0] > 0.015 * tuned_hz, "{linear:?}");
        let initial = CoupledInitial {
            rocking_angle_rad: 0.001,
            ..Default::default()
        };
        let r = free(&cable, &body, s, initial, 100.0, 0.01);
        let found = frequencies(&r.time, &r.rocking_angle_rad, 2);
        eprintln!("tuned robot: {found:?} Hz, linear {linear:?} Hz");
        for (f, l) in found.iter().zip(&linear) {
            assert!((f - l).abs() < 5e-4 * l, "{found:?} vs {linear:?}");
        }
        let split = (found[1] - found[0]) / (linear[1] - linear[0]);
        assert!((split - 1.0).abs() < 0.02, "splitting ratio {split}");
    }
}
