//! The static state of the lumped-mass cable: initial shape, Newton solve for equilibrium
//! (with or without a stationary mass), spring forces and the tangent stiffness, energy.

use super::{
    BandedMatrix, CableProperties, CableState, ElasticCatenary, Error, LumpedCable, ParameterError,
    StationaryMass, add_pair_block, backtracking_step, mid, require_non_negative,
};

impl LumpedCable {
    /// A starting shape: the continuous elastic catenary when it exists, else the chord.
    pub(super) fn initial_positions(&self) -> Vec<f64> {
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
            if let Some(c) = &elastic {
                let (x, y) = c.position(s);
                q.extend_from_slice(&[x, y]);
            } else {
                let f = i as f64 / p.segments as f64;
                q.extend_from_slice(&[f * p.span, f * p.height_difference]);
            }
        }
        q
    }

    /// Static equilibrium, optionally with a stationary mass, by Newton's method with a
    /// backtracking line search, starting from the continuous elastic catenary. The mass
    /// stands as its own node between the grid nodes, splitting its segment in two (the
    /// exact kink, second order in l_r; module docs); the returned state carries its position
    /// in [`CableState::load`].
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
        match self.validate_stationary(load)? {
            // The standing load as its own node: the exact kink (module docs).
            Some(l) if l.mass > 0.0 => {
                let unloaded = self.static_state_from(q0, None)?;
                let (q, _) = self.split_state(&unloaded);
                self.exact_static_state(&q, l)
            }
            _ => self.static_state_from(q0, None),
        }
    }

    pub(super) fn static_state_from(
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
            if !backtracking_step(&mut q, &dq, &mut r, &mut norm, residual) {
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

    pub(super) fn validate_stationary(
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

    /// Out-of-balance nodal forces (internal + gravity + stationary load), N.
    #[inline]
    pub(super) fn static_residual(&self, q: &[f64], load: Option<StationaryMass>, r: &mut [f64]) {
        r.fill(0.0);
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
    #[inline]
    pub(super) fn add_spring_forces(&self, q0: &[f64], q1: &[f64], scale: f64, r: &mut [f64]) {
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
    #[inline]
    pub(super) fn discrete_tension_ratio(&self, l0: f64, l1: f64) -> f64 {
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
    #[inline]
    pub(super) fn add_tangent(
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
            let r = self.spread_point(state, s, 0.0);
            e += 0.5 * l.mass * (v[0] * v[0] + v[1] * v[1]) + l.mass * g * r[1];
        }
        e
    }
}
