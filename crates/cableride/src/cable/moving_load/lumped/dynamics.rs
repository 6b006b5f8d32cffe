//! Time integration of the lumped-mass cable: free vibration and the moving-mass run, one
//! implicit step at a time (Newton on the end velocities), with the step breakpoints.

use super::ride::{RideRocking, dot};
use super::{
    CableState, Error, FreeResponse, LoadMotion, LumpedCable, MovingMassResponse, REFRESH_RATIO,
    ROUNDOFF_TOLERANCE, STEP_TOLERANCE, SegmentLoad, ShapeSnapshot, SimulationSettings,
    StationaryMass, StepWork, brent, mid, require_non_negative, require_positive,
};
use crate::error::{ParameterError, format_approx, format_value};

/// Largest lumped-mass work per run, node-steps (segments × time steps): about a minute in a
/// release build.
pub const MAX_NODE_STEPS: f64 = 2e9;

impl LumpedCable {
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
            self.step(&mut q, &mut v, t0, dt, seg_load, &mut work, None)?;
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

    /// One implicit step of length `dt` from (q, v) at `t0` (module docs), in place; with
    /// `rocking`, the robot's rocking (δ, δ̇) steps with it (physics.md §18).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn step(
        &self,
        q: &mut [f64],
        v: &mut [f64],
        t0: f64,
        dt: f64,
        load: Option<SegmentLoad>,
        work: &mut StepWork,
        mut rocking: Option<&mut RideRocking>,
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
        // The rocking body (physics.md §18): its momentum p_δ at the start, its end rate ω₁.
        let (mut omega1, mut p_delta0, mut arm) = (0.0, 0.0, 0.0);
        if let (Some(rk), Some(l)) = (rocking.as_deref(), load) {
            p_delta0 = self.add_rocking_momentum(q, v, l, rk, rk.delta, rk.omega, 0, p0);
            omega1 = rk.omega;
            arm = rk.inertia / rk.moment;
        }
        let vscale = v
            .iter()
            .fold(g * dt, |m, x| m.max(x.abs()))
            .max(omega1.abs() * arm)
            .max(1e-9);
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
            f.fill(0.0);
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
            let mut r_delta = 0.0;
            if let (Some(rk), Some(l)) = (rocking.as_deref(), load) {
                let delta1 = rk.delta + 0.5 * dt * (rk.omega + omega1);
                let p_delta1 = self.add_rocking_momentum(q1, v1, l, rk, delta1, omega1, 2, p1);
                // p₁ − p₀ was formed before the body's share of p₁ was added: add it now.
                for i in 0..n {
                    r[i] = p1[i] - p0[i];
                }
                let q_delta = self.add_rocking_forces(q, q1, v, v1, l, rk, delta1, omega1, f);
                r_delta = p_delta1 - p_delta0 - dt * q_delta;
            }
            for i in 0..n {
                r[i] -= dt * f[i];
            }
            if r.iter().any(|x| !x.is_finite()) || !r_delta.is_finite() {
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
                if let (Some(rk), Some(l)) = (rocking.as_deref_mut(), load) {
                    let delta1 = rk.delta + 0.5 * dt * (rk.omega + omega1);
                    rk.border(self, l, jac, delta1, dt, g, t0, n)?;
                }
            }
            jac.solve_in_place(r);
            let mut update: f64 = 0.0;
            if let Some(rk) = rocking.as_deref() {
                // The bordered system [J b; bᵀ c] by its Schur complement (as §16).
                let d_omega = (r_delta - dot(&rk.border_column, r)) / rk.schur;
                for (ri, zi) in r.iter_mut().zip(&rk.border_solved) {
                    *ri -= zi * d_omega;
                }
                omega1 -= d_omega;
                update = (d_omega * arm).abs();
            }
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
                if let Some(rk) = rocking.as_deref_mut() {
                    rk.delta += 0.5 * dt * (rk.omega + omega1);
                    rk.omega = omega1;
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

    /// p = M v + m Nᵀ ṙ_m with the load's ξ, ξ̇ at `when` (0 start, 2 end), into `p`.
    #[inline]
    pub(super) fn generalized_momentum(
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
    #[inline]
    pub(super) fn add_spring_forces_from(&self, seg0: &[[f64; 3]], q1: &[f64], r: &mut [f64]) {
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

    #[inline]
    pub(super) fn add_axial_damping(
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
        self.check_run_budget(t_end, settings.max_step, settings.max_steps)?;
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
            midspan_y: Vec::new(),
            final_static_midspan: final_static.positions[self.params.segments / 2],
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
            out.midspan_y
                .push(state.positions[self.params.segments / 2][1]);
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
                let load = self.segment_load(motion, &q, (t0, t1), cell, mass);
                out.newton_iterations +=
                    self.step(&mut q, &mut v, t0, t1 - t0, Some(load), &mut work, None)?;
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
    pub(super) fn breakpoints(&self, motion: &LoadMotion, t_end: f64) -> Vec<f64> {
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

impl LumpedCable {
    /// The budget check of a moving-load run before its first step: segments × steps ≤
    /// [`MAX_NODE_STEPS`] (named `segments`), steps ≤ `max_steps`.
    pub(super) fn check_run_budget(
        &self,
        t_end: f64,
        max_step: f64,
        max_steps: usize,
    ) -> Result<(), Error> {
        self.check_step_budget(t_end / max_step + self.params.segments as f64, max_steps)
    }

    /// The budget check of a run of about `estimate` steps: segments × steps ≤
    /// [`MAX_NODE_STEPS`] (named `segments`), steps ≤ `max_steps`.
    pub(super) fn check_step_budget(&self, estimate: f64, max_steps: usize) -> Result<(), Error> {
        // Each step costs a banded solve over every node, so steps × segments is bounded too
        // (a million segments fit the step limit and ran for days).
        let segments = self.params.segments as f64;
        if estimate <= max_steps as f64 && estimate * segments > MAX_NODE_STEPS {
            let most = (MAX_NODE_STEPS / estimate).floor().max(2.0);
            return Err(ParameterError::new(
                "segments",
                segments,
                "",
                format!(
                    "[2, {}] for this run of about {} steps (segments × steps ≤ {MAX_NODE_STEPS:e})",
                    format_value(most),
                    format_approx(estimate)
                ),
            )
            .into());
        }
        if estimate > max_steps as f64 {
            return Err(Error::LumpedTooManySteps {
                steps: estimate,
                limit: max_steps,
            });
        }
        Ok(())
    }

    /// The load of the step [t0, t1] in `cell`: its material positions and speeds at the
    /// start, midpoint and end (one-sided speeds at the ends, so a jump of the command stays
    /// out of the step) and the sub-grid kink's scale from the step's start `q`.
    pub(super) fn segment_load(
        &self,
        motion: &LoadMotion,
        q: &[f64],
        (t0, t1): (f64, f64),
        cell: usize,
        mass: f64,
    ) -> SegmentLoad {
        let clamp_s = |s: f64| s.clamp(0.0, self.params.unstretched_length);
        let dt = t1 - t0;
        let times = [t0, 0.5 * (t0 + t1), t1];
        let mut s_pos = [0.0; 3];
        let mut s_dot = [0.0; 3];
        for c in 0..3 {
            s_pos[c] = clamp_s(motion.position(times[c]));
            let tc = match c {
                0 => times[0] + 1e-9 * dt,
                2 => times[2] - 1e-9 * dt,
                _ => times[1],
            };
            s_dot[c] = motion.velocity(tc);
        }
        SegmentLoad {
            mass,
            cell,
            s: s_pos,
            s_dot,
            kink_scale: self.kink_scale(q, s_pos[0], mass * self.params.gravity),
        }
    }
}
