//! The robot riding the lumped cable, rocking: the two-way coupled ride (physics.md §18). The
//! travelling robot is the moving mass of §5.3 (its weight and mass spread on three nodes by
//! quadratic B-spline weights, the sub-grid kink in its path) with the rocking angle δ as one
//! more unknown: the body's kinetic coupling D δ̇ (cos δ, sin δ)·ṙ_P and gravity moment enter
//! the same implicit step (`LumpedCable::step`), whose Newton matrix gains one row and column
//! (solved by its Schur complement, as in §16).

use super::exact::RockingBody;
use super::{
    BandedMatrix, CableState, Error, LoadMotion, LumpedCable, SegmentLoad, SimulationSettings,
    StationaryMass, StepWork, mid, require_non_negative,
};

/// Settings of [`LumpedCable::coupled_ride`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledRideSettings {
    /// Largest time step, s (> 0, ≤ 1).
    pub max_step: f64,
    /// Time simulated after the motion ends, s (≥ 0): the residual window.
    pub settle_time: f64,
    /// Largest number of steps allowed.
    pub max_steps: usize,
    /// Rotational damping of the rocking c_θ, N m s/rad (≥ 0; physics.md §8).
    pub rocking_damping: f64,
    /// Hold the rocking at its equilibrium (the body translates with the pivot): the cable
    /// carrying the robot's mass as the moving mass of §5.3.
    pub lock_rocking: bool,
}

impl Default for CoupledRideSettings {
    fn default() -> Self {
        Self {
            max_step: 0.01,
            settle_time: 10.0,
            max_steps: 5_000_000,
            rocking_damping: 0.0,
            lock_rocking: false,
        }
    }
}

/// A coupled ride, one row per time step (the first row is t = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledRide {
    /// Times, s.
    pub time: Vec<f64>,
    /// Rocking angle δ = θ − θ_eq, rad.
    pub rocking_angle_rad: Vec<f64>,
    /// Rocking rate δ̇, rad/s.
    pub rocking_rate_rad_s: Vec<f64>,
    /// The load's material coordinate s(t), m.
    pub load_material_position: Vec<f64>,
    /// The pivot's position (the load point with its sub-grid kink), m, (x, y) with y up.
    pub pivot: Vec<[f64; 2]>,
    /// The pivot's velocity, m/s.
    pub pivot_velocity: Vec<[f64; 2]>,
    /// Deflection under the pivot from the unloaded static cable, m (positive down).
    pub deflection_under_load: Vec<f64>,
    /// Total mechanical energy (cable and robot), J: constant once the motion has ended on an
    /// undamped ride; the drive does work while it moves.
    pub energy: Vec<f64>,
    /// Time when the motion ends, s.
    pub motion_end_time: f64,
    /// Total Newton iterations.
    pub newton_iterations: usize,
    /// The cable's final state.
    pub final_state: CableState,
}

impl CoupledRide {
    /// Largest |δ| over [t0, t1] (s), rad, each sampled maximum refined by the parabola
    /// through it and its two neighbours (the samples are a step apart).
    pub fn peak_rocking_between(&self, t0: f64, t1: f64) -> f64 {
        peak_between(&self.time, &self.rocking_angle_rad, t0, t1)
    }
}

/// Largest |y| of samples `y` at times `t` over [t0, t1], refined by parabolas at the
/// sampled local maxima of |y|.
pub(crate) fn peak_between(t: &[f64], y: &[f64], t0: f64, t1: f64) -> f64 {
    let mut best: f64 = 0.0;
    for i in 0..t.len() {
        if t[i] < t0 - 1e-12 || t[i] > t1 + 1e-12 {
            continue;
        }
        let a = y[i].abs();
        best = best.max(a);
        if i > 0 && i + 1 < t.len() {
            let (l, r) = (y[i - 1].abs(), y[i + 1].abs());
            if a >= l && a >= r && y[i - 1].signum() == y[i].signum() {
                // Vertex of the parabola through three equally spaced samples.
                let curvature = l - 2.0 * a + r;
                if curvature < 0.0 {
                    best = best.max(a - 0.125 * (r - l) * (r - l) / curvature);
                }
            }
        }
    }
    best
}

/// The rocking body in the implicit step (physics.md §18): coefficients, state (δ, δ̇) and the
/// Newton matrix's border.
pub(super) struct RideRocking {
    pub(super) moment: f64,
    pub(super) inertia: f64,
    pub(super) damping: f64,
    pub(super) delta: f64,
    pub(super) omega: f64,
    /// The border b: ∂(node momenta)/∂ω₁ = w_k D (cos δ₁, sin δ₁).
    pub(super) border_column: Vec<f64>,
    /// J⁻¹ b.
    pub(super) border_solved: Vec<f64>,
    /// c − bᵀ J⁻¹ b.
    pub(super) schur: f64,
}

/// −∂V/∂δ between δ₀ and δ₁ (rad) as the discrete gradient of V = −g D cos δ, `gd` = g D
/// (N m): g D (cos δ₁ − cos δ₀)/(δ₁ − δ₀), by its series when the two are within 1e-7 rad
/// (physics.md §16).
#[inline]
pub(super) fn gravity_moment(gd: f64, delta0: f64, delta1: f64) -> f64 {
    let jump = delta1 - delta0;
    if jump.abs() > 1e-7 {
        gd * (delta1.cos() - delta0.cos()) / jump
    } else {
        -gd * (0.5 * (delta0 + delta1)).sin() * (1.0 - jump * jump / 24.0)
    }
}

/// Σ a_i b_i.
#[inline]
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl RideRocking {
    /// Refreshes the border and its Schur complement for the factorised matrix `jac`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn border(
        &mut self,
        cable: &LumpedCable,
        l: SegmentLoad,
        jac: &BandedMatrix,
        delta1: f64,
        dt: f64,
        g: f64,
        t0: f64,
        n: usize,
    ) -> Result<(), Error> {
        let (sin1, cos1) = delta1.sin_cos();
        self.border_column.fill(0.0);
        for (node, w, _) in cable.load_weights(l.s[2], l.cell) {
            if let Some(d) = cable.dof(node) {
                self.border_column[d] += w * self.moment * cos1;
                self.border_column[d + 1] += w * self.moment * sin1;
            }
        }
        self.border_solved.copy_from_slice(&self.border_column);
        jac.solve_in_place(&mut self.border_solved);
        let c = self.inertia + 0.5 * dt * self.damping + 0.25 * dt * dt * g * self.moment * cos1;
        self.schur = c - dot(&self.border_column, &self.border_solved);
        if !(self.schur.is_finite() && self.schur > 0.0) {
            return Err(Error::LumpedSingular { time_s: t0, row: n });
        }
        Ok(())
    }
}

impl LumpedCable {
    /// Adds the body's share D ω (cos δ, sin δ) of the node momenta (through the load's
    /// weights at `when`) to `p`; returns the rocking momentum p_δ = I ω + D ṙ_P·(cos δ, sin δ).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn add_rocking_momentum(
        &self,
        q: &[f64],
        v: &[f64],
        l: SegmentLoad,
        rk: &RideRocking,
        delta: f64,
        omega: f64,
        when: usize,
        p: &mut [f64],
    ) -> f64 {
        let vp = self.load_velocity(q, v, l, when);
        let (sin, cos) = delta.sin_cos();
        let c = [rk.moment * omega * cos, rk.moment * omega * sin];
        for (node, w, _) in self.load_weights(l.s[when], l.cell) {
            if let Some(d) = self.dof(node) {
                p[d] += w * c[0];
                p[d + 1] += w * c[1];
            }
        }
        rk.inertia * omega + rk.moment * (vp[0] * cos + vp[1] * sin)
    }

    /// Adds the body's ∂T/∂q at the midpoint, ṡ w_k' D ω (cos δ, sin δ), to the node forces
    /// `f`; returns the rocking's generalised force at the midpoint: ∂T/∂δ, the gravity
    /// moment as a discrete gradient of −g D cos δ, and the damping −c_θ ω.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn add_rocking_forces(
        &self,
        q0: &[f64],
        q1: &[f64],
        v0: &[f64],
        v1: &[f64],
        l: SegmentLoad,
        rk: &RideRocking,
        delta1: f64,
        omega1: f64,
        f: &mut [f64],
    ) -> f64 {
        let g = self.params.gravity;
        let d = rk.moment;
        let dm = 0.5 * (rk.delta + delta1);
        let wm = 0.5 * (rk.omega + omega1);
        let (sin_m, cos_m) = dm.sin_cos();
        let sd = l.s_dot[1];
        for (node, _, dw) in self.load_weights(l.s[1], l.cell) {
            if let Some(i) = self.dof(node) {
                f[i] += sd * dw * d * wm * cos_m;
                f[i + 1] += sd * dw * d * wm * sin_m;
            }
        }
        let vp = mid(
            self.load_velocity(q0, v0, l, 0),
            self.load_velocity(q1, v1, l, 2),
        );
        d * wm * (-vp[0] * sin_m + vp[1] * cos_m) + gravity_moment(g * d, rk.delta, delta1)
            - rk.damping * wm
    }

    /// The robot `body` riding this cable by `motion` (material coordinate), rocking: the
    /// two-way coupled ride (physics.md §18). Starts at rest in the static equilibrium with
    /// the body's weight spread at its start (§5.3) and the rocking at its equilibrium; runs
    /// through the motion and `settings.settle_time` after it. The cable's damping is its own
    /// (`mass_damping`, `axial_damping`), the rocking's `settings.rocking_damping`.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `mass`, `moment`, `inertia` (the body, as
    /// [`Self::coupled_in_plane_modes`]), `start` / `start + command distance` (off the cable),
    /// `max_step`, `settle_time`, `rocking_damping` or `segments` (the work budget);
    /// [`Error::LumpedTooManySteps`]; the static solve's and the steps' errors.
    pub fn coupled_ride(
        &self,
        body: &RockingBody,
        motion: &LoadMotion,
        settings: &CoupledRideSettings,
    ) -> Result<CoupledRide, Error> {
        super::coupled::check_body(body)?;
        SimulationSettings {
            max_step: settings.max_step,
            settle_time: settings.settle_time,
            snapshot_interval: f64::INFINITY,
            max_steps: settings.max_steps,
        }
        .validate()?;
        require_non_negative("rocking_damping", settings.rocking_damping, "N m s/rad")?;
        motion.validate(self.params.unstretched_length)?;
        let clamp_s = |s: f64| s.clamp(0.0, self.params.unstretched_length);
        let t_motion = motion.end_time();
        let t_end = t_motion + settings.settle_time;
        self.check_run_budget(t_end, settings.max_step, settings.max_steps)?;
        let mass = body.mass;
        let weight = mass * self.params.gravity;
        let unloaded = self.static_state(None)?;
        let (q_unloaded, _) = self.split_state(&unloaded);
        let initial = self.static_state_from(
            q_unloaded,
            Some(StationaryMass {
                mass,
                material_position: clamp_s(motion.start()),
            }),
        )?;
        let (mut q, mut v) = self.split_state(&initial);
        let n = q.len();
        let mut rocking = (!settings.lock_rocking).then(|| RideRocking {
            moment: body.moment,
            inertia: body.inertia,
            damping: settings.rocking_damping,
            delta: 0.0,
            omega: 0.0,
            border_column: vec![0.0; n],
            border_solved: vec![0.0; n],
            schur: 1.0,
        });
        let capacity = (t_end / settings.max_step) as usize + 2;
        let mut out = CoupledRide {
            time: Vec::with_capacity(capacity),
            rocking_angle_rad: Vec::with_capacity(capacity),
            rocking_rate_rad_s: Vec::with_capacity(capacity),
            load_material_position: Vec::with_capacity(capacity),
            pivot: Vec::with_capacity(capacity),
            pivot_velocity: Vec::with_capacity(capacity),
            deflection_under_load: Vec::with_capacity(capacity),
            energy: Vec::with_capacity(capacity),
            motion_end_time: t_motion,
            newton_iterations: 0,
            final_state: initial.clone(),
        };
        // The pivot's velocity needs the step's load (its weights and ṡ); the first row's
        // pivot is at rest.
        let record = |out: &mut CoupledRide,
                      t: f64,
                      q: &[f64],
                      v: &[f64],
                      vp: [f64; 2],
                      rk: Option<&RideRocking>| {
            let s = clamp_s(motion.position(t));
            let state = self.to_state(q, v);
            let p = self.load_point(&state, s, weight);
            let (delta, omega) = rk.map_or((0.0, 0.0), |r| (r.delta, r.omega));
            out.time.push(t);
            out.rocking_angle_rad.push(delta);
            out.rocking_rate_rad_s.push(omega);
            out.load_material_position.push(s);
            out.pivot.push(p);
            out.pivot_velocity.push(vp);
            out.deflection_under_load
                .push(unloaded.height_at_x(p[0]) - p[1]);
            out.energy
                .push(self.ride_energy(&state, s, vp, body, delta, omega));
        };
        record(&mut out, 0.0, &q, &v, [0.0; 2], rocking.as_ref());
        let mut work = StepWork::new(n);
        let breaks = self.breakpoints(motion, t_end);
        for w in breaks.windows(2) {
            let (ta, tb) = (w[0], w[1]);
            if tb <= ta {
                continue;
            }
            let cell = self.cell_of(clamp_s(motion.position(0.5 * (ta + tb))));
            let pieces = ((tb - ta) / settings.max_step).ceil().max(1.0) as usize;
            let dt = (tb - ta) / pieces as f64;
            for k in 0..pieces {
                let t0 = ta + k as f64 * dt;
                let t1 = if k + 1 == pieces { tb } else { t0 + dt };
                let load = self.segment_load(motion, &q, (t0, t1), cell, mass);
                out.newton_iterations += self.step(
                    &mut q,
                    &mut v,
                    t0,
                    t1 - t0,
                    Some(load),
                    &mut work,
                    rocking.as_mut(),
                )?;
                let vp = self.load_velocity(&q, &v, load, 2);
                record(&mut out, t1, &q, &v, vp, rocking.as_ref());
            }
        }
        out.final_state = self.to_state(&q, &v);
        Ok(out)
    }

    /// Total mechanical energy of the cable carrying the rocking body at `s`, J: the nodes'
    /// kinetic, elastic and gravity energy, and the body's ½ M |ṙ_P|² + M g y_P +
    /// D δ̇ ṙ_P·(cos δ, sin δ) + ½ I δ̇² − g D cos δ (physics.md §16, §18), with y_P the
    /// spread point (the sub-grid kink is a function of s alone and carries no force).
    fn ride_energy(
        &self,
        state: &CableState,
        s: f64,
        vp: [f64; 2],
        body: &RockingBody,
        delta: f64,
        omega: f64,
    ) -> f64 {
        let (g, mass) = (self.params.gravity, body.mass);
        let cable = self.energy(state, None);
        let yp = self.spread_point(state, s, 0.0)[1];
        let (sin, cos) = delta.sin_cos();
        cable
            + 0.5 * mass * (vp[0] * vp[0] + vp[1] * vp[1])
            + mass * g * yp
            + body.moment * omega * (vp[0] * cos + vp[1] * sin)
            + 0.5 * body.inertia * omega * omega
            - g * body.moment * cos
    }
}

#[cfg(test)]
mod tests {
    // The tests print their measured numbers (for docs/validation.md) with --nocapture.
    #![allow(clippy::print_stderr)]
    use super::*;
    use crate::cable::case::{Case, CaseOverrides};
    use cableride_shaping::Command;

    fn cable(preset: &str, segments: usize) -> LumpedCable {
        let elastic = Case::from_preset(preset, &CaseOverrides::default())
            .unwrap()
            .elastic_catenary()
            .unwrap();
        LumpedCable::from_elastic(&elastic, segments, 0.0, 0.0).unwrap()
    }

    fn table7_body() -> RockingBody {
        let robot = crate::robot::RobotParameters::table7();
        RockingBody {
            mass: robot.m_t + robot.m_act,
            moment: robot.restoring_moment(robot.l_act),
            inertia: robot.inertia(robot.l_act),
        }
    }

    /// The thesis ride (3 m, 0.3 m/s, 1 m/s²) from a third of the cable.
    fn thesis_motion(cable: &LumpedCable) -> LoadMotion {
        LoadMotion::Command {
            start: cable.params().unstretched_length / 3.0,
            command: Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap(),
        }
    }

    #[test]
    fn locked_rocking_rides_as_the_moving_mass() {
        // Locked, the body translates with the pivot: the moving mass of §5.3 with the
        // body's mass, through the same step. Same arithmetic, so the same numbers.
        let c = cable("aster570", 40);
        let body = table7_body();
        let motion = thesis_motion(&c);
        let settings = CoupledRideSettings {
            settle_time: 3.0,
            lock_rocking: true,
            ..CoupledRideSettings::default()
        };
        let ride = c.coupled_ride(&body, &motion, &settings).unwrap();
        let reference = c
            .simulate_moving_mass(
                body.mass,
                &motion,
                &SimulationSettings {
                    max_step: settings.max_step,
                    settle_time: settings.settle_time,
                    snapshot_interval: f64::INFINITY,
                    max_steps: settings.max_steps,
                },
            )
            .unwrap();
        assert_eq!(ride.time.len(), reference.time.len());
        let mut worst: f64 = 0.0;
        for k in 0..ride.time.len() {
            worst = worst
                .max((ride.pivot[k][0] - reference.load_x[k]).abs())
                .max((ride.pivot[k][1] - reference.load_y[k]).abs());
        }
        assert!(worst <= 1e-12, "locked ride vs moving mass: {worst:e} m");
        assert!(ride.rocking_angle_rad.iter().all(|d| *d == 0.0));
    }

    #[test]
    fn coupled_ride_conserves_energy_after_the_motion_at_second_order() {
        // Undamped, once the robot stands the system is conservative: the energy's spread over
        // the settle time is the integrator's error, O(Δt²) (§16's scheme with the load's
        // weights fixed).
        let c = cable("aster570", 40);
        let body = table7_body();
        let motion = thesis_motion(&c);
        let spread = |dt: f64| {
            let settings = CoupledRideSettings {
                max_step: dt,
                settle_time: 6.0,
                ..CoupledRideSettings::default()
            };
            let ride = c.coupled_ride(&body, &motion, &settings).unwrap();
            let after: Vec<f64> = ride
                .time
                .iter()
                .zip(&ride.energy)
                .filter(|(t, _)| **t >= ride.motion_end_time)
                .map(|(_, e)| *e)
                .collect();
            let (lo, hi) = after
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), e| {
                    (a.min(*e), b.max(*e))
                });
            hi - lo
        };
        let errors: Vec<f64> = [0.02, 0.01, 0.005].iter().map(|dt| spread(*dt)).collect();
        let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        eprintln!("coupled ride, energy spread after the motion: {errors:?} J, orders {orders:?}");
        for p in &orders {
            assert!(*p > 1.7, "energy error order {p}");
        }
    }
}
