//! The robot standing on the lumped cable as its own node: the exact kink (module docs,
//! "Standing load"). Static equilibrium by Newton's method and the small-oscillation modes
//! about it, on the chain of [`super::chain`].

use super::chain::{Layout, LoadSlot};
use super::{
    BandedMatrix, CableState, Error, LoadState, LumpedCable, LumpedMode, ModeSymmetry,
    StationaryMass, backtracking_step, eigen_error, inverse_iteration, lowest_eigenvalues,
};

impl LumpedCable {
    /// The static state with `load` standing as its own node (or on the grid node it stands
    /// on), from the unloaded free-node positions `q_grid`.
    pub(super) fn exact_static_state(
        &self,
        q_grid: &[f64],
        load: StationaryMass,
    ) -> Result<CableState, Error> {
        let layout = Layout::at(self, load.material_position, load.mass);
        let nodes: Vec<[f64; 2]> = (0..=self.params.segments)
            .map(|i| self.node(q_grid, i))
            .collect();
        let start = Self::polygon_point(&nodes, load.material_position / self.rest);
        let q = self.pack(&layout, &nodes, start);
        self.solve_chain(&layout, q)
    }

    /// Newton's method with a backtracking line search for the equilibrium of `layout`.
    fn solve_chain(&self, layout: &Layout, mut q: Vec<f64>) -> Result<CableState, Error> {
        let n = self.n_dofs_of(layout);
        let g = self.params.gravity;
        let weight_scale =
            (self.node_mass * g + layout.load_mass() * g).max(self.stiffness * self.rest * 1e-9);
        // Round-off floor: forces are differences of tensions of size T_max.
        let tension_scale = self
            .chain_segments(layout)
            .map(|seg| {
                let d = self.seg_vector(layout, &q, seg);
                let (rest, k) = self.seg_spring(seg);
                k * (d[0].hypot(d[1]) - rest).abs()
            })
            .fold(0.0, f64::max);
        let tol = 1e-9 * weight_scale + 1e-12 * tension_scale;
        let bw = Self::chain_bandwidth(layout);
        let mut r = vec![0.0; n];
        let mut k = BandedMatrix::zeros(n, bw);
        let residual = |q: &[f64], r: &mut [f64]| -> f64 {
            r.fill(0.0);
            self.add_chain_forces(layout, q, r);
            self.add_weights_of(layout, r);
            r.iter().fold(0.0, |m, x| m.max(x.abs()))
        };
        let mut norm = residual(&q, &mut r);
        const MAX_ITER: usize = 200;
        for _ in 0..MAX_ITER {
            if norm <= tol {
                return Ok(self.chain_state(layout, &q));
            }
            k.clear();
            self.add_chain_tangent(layout, &q, &mut k);
            k.factorize()
                .map_err(|row| Error::LumpedSingular { time_s: 0.0, row })?;
            let mut dq = r.clone();
            k.solve_in_place(&mut dq);
            if !backtracking_step(&mut q, &dq, &mut r, &mut norm, residual) {
                break;
            }
        }
        if norm <= 1e3 * tol {
            return Ok(self.chain_state(layout, &q));
        }
        Err(Error::LumpedStaticNotConverged {
            iterations: MAX_ITER,
            residual_n: norm,
        })
    }

    /// Half-bandwidth of the matrices of `layout`.
    pub(super) fn chain_bandwidth(layout: &Layout) -> usize {
        if layout.split().is_some() {
            super::chain::CHAIN_BANDWIDTH
        } else {
            3
        }
    }

    /// Adds the spring forces of the chain at `q` to `r`, N.
    fn add_chain_forces(&self, layout: &Layout, q: &[f64], r: &mut [f64]) {
        for seg in self.chain_segments(layout) {
            let d = self.seg_vector(layout, q, seg);
            let len = d[0].hypot(d[1]);
            let (rest, k) = self.seg_spring(seg);
            let tau = Self::tension_ratio_with(rest, k, len, len);
            if tau != 0.0 {
                Self::add_seg_force(&self.seg_terms(layout, seg), [tau * d[0], tau * d[1]], r);
            }
        }
    }

    /// Adds the chain's tangent stiffness at `q` to `m`.
    pub(super) fn add_chain_tangent(&self, layout: &Layout, q: &[f64], m: &mut BandedMatrix) {
        self.add_chain_tangent_scaled(layout, q, 1.0, m);
    }

    /// Adds `scale` × the chain's tangent stiffness at `q` to `m`.
    pub(super) fn add_chain_tangent_scaled(
        &self,
        layout: &Layout,
        q: &[f64],
        scale: f64,
        m: &mut BandedMatrix,
    ) {
        for seg in self.chain_segments(layout) {
            let d = self.seg_vector(layout, q, seg);
            let len = d[0].hypot(d[1]);
            if len.is_nan() || len <= 0.0 {
                continue;
            }
            let (rest, stiffness) = self.seg_spring(seg);
            let n = [d[0] / len, d[1] / len];
            // A sub-segment at the load keeps its axial stiffness when a Newton iterate finds
            // it slack: it is taut in every equilibrium with the load.
            let sub = !matches!(seg, super::chain::Seg::Plain(_));
            let taut = len > rest;
            let tension = if taut { stiffness * (len - rest) } else { 0.0 };
            let axial = if taut || sub { stiffness } else { 0.0 };
            let geo = tension / len;
            let mut block = [[0.0; 2]; 2];
            for (p, row) in block.iter_mut().enumerate() {
                for (c, v) in row.iter_mut().enumerate() {
                    let nn = n[p] * n[c];
                    let eye = if p == c { 1.0 } else { 0.0 };
                    *v = scale * (axial * nn + geo * (eye - nn));
                }
            }
            Self::add_seg_block(&self.seg_terms(layout, seg), m, &block);
        }
    }

    /// The state of `q` in `layout` (at rest), with the load's position.
    fn chain_state(&self, layout: &Layout, q: &[f64]) -> CableState {
        let positions: Vec<[f64; 2]> = (0..=self.params.segments)
            .map(|i| self.node_of(layout, q, i))
            .collect();
        let load = match layout.slot {
            LoadSlot::None => None,
            LoadSlot::Merged { node, .. } => Some(positions[node]),
            LoadSlot::Split { .. } => self.load_of(layout, q, false),
        }
        .map(|position| LoadState {
            position,
            velocity: [0.0; 2],
        });
        CableState {
            velocities: vec![[0.0; 2]; positions.len()],
            positions,
            load,
        }
    }

    /// The point at t = s / l_r (segments) on the polygon `nodes` (linear along the chord).
    pub(super) fn polygon_point(nodes: &[[f64; 2]], t: f64) -> [f64; 2] {
        let last = nodes.len() - 1;
        let t = t.clamp(0.0, last as f64);
        let e = (t.floor() as usize).min(last - 1);
        let f = t - e as f64;
        let (a, b) = (nodes[e], nodes[e + 1]);
        [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
    }

    /// In-plane modes and out-of-plane frequencies about a static `state` carrying the
    /// standing `load` as its own node (see [`LumpedCable::natural_modes`]).
    pub(super) fn exact_modes(
        &self,
        state: &CableState,
        load: StationaryMass,
        count: usize,
    ) -> Result<(Vec<LumpedMode>, Vec<f64>), Error> {
        let layout = Layout::at(self, load.material_position, load.mass);
        let p = state.load.map_or_else(
            || Self::polygon_point(&state.positions, load.material_position / self.rest),
            |l| l.position,
        );
        let q = self.pack(&layout, &state.positions, p);
        let n = self.n_dofs_of(&layout);
        let bw = Self::chain_bandwidth(&layout);
        let mut k = BandedMatrix::zeros(n, bw);
        self.add_chain_tangent(&layout, &q, &mut k);
        let mut m = BandedMatrix::zeros(n, bw);
        self.add_mass_of(&layout, 1.0, &mut m);
        let count = count.min(self.n_dofs() / 2);
        let omega2 = lowest_eigenvalues(&k, &m, bw, count, 0.0).map_err(eigen_error)?;
        let nodes = self.params.segments - 1;
        let mut modes = Vec::with_capacity(count);
        for &lam in &omega2 {
            let vector = inverse_iteration(&k, &m, bw, lam).map_err(eigen_error)?;
            // Vertical components of the grid nodes: node i ↔ node N − i.
            let y = |i: usize| self.dof_of(&layout, i + 1).map_or(0.0, |d| vector[d + 1]);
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
        // Out of plane: one z per chain node (the load's own node in chain order), stiffness
        // T/λ between neighbours.
        let (kz, mz, _) = self.chain_out_of_plane(&layout, &q);
        let chain_nodes = kz.order();
        let out = lowest_eigenvalues(&kz, &mz, 1, count.min(chain_nodes), 0.0)
            .map_err(eigen_error)?
            .into_iter()
            .map(|lam| lam.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        Ok((modes, out))
    }
}

/// A rigid body rocking about its pivot, the pivot riding the cable (physics.md §8, §14):
/// what the coupled linear analysis needs of the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RockingBody {
    /// Total mass carried by the pivot, kg (it loads the cable).
    pub mass: f64,
    /// Gravity moment per unit g, D = √(B² + C²), kg m (physics.md §8).
    pub moment: f64,
    /// Moment of inertia about the pivot I_P, kg m².
    pub inertia: f64,
}

/// One small-oscillation mode of the robot rocking on the loaded cable, in plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledMode {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Fraction of the mode's kinetic energy in the robot (its translation with the pivot and
    /// its rocking, or its roll out of plane), in [0, 1].
    pub robot_energy_fraction: f64,
    /// Fraction of the mode's kinetic energy in the cable (its nodes' masses), in [0, 1],
    /// computed from the cable's own velocities: with the robot's share it sums to 1.
    pub cable_energy_fraction: f64,
    /// Effective-mass fraction of the robot's rocking angle (its roll angle out of plane) in
    /// this mode, (φᵀ M e_δ)² / (I φᵀ M φ) with I the angle's own inertia, in [0, 1]: the
    /// share of a pure rocking motion (δ̇ alone, the pivot still, as on the rigid path) that
    /// lies in this mode. Over all modes of a family the shares sum to 1 (physics.md §17).
    pub rocking_share: f64,
}

impl LumpedCable {
    /// The lowest `count` in-plane modes of `body` rocking on this cable with its pivot at
    /// material coordinate `s` (m), linearised about the static equilibrium with the body's
    /// weight on the cable (its own node, physics.md §12, §14). The rocking angle is one more
    /// unknown placed right after the pivot's own, so the matrices stay banded: Sturm-count
    /// bisection and inverse iteration as in [`LumpedCable::natural_modes`].
    ///
    /// # Errors
    /// The static solve's errors; [`Error::LumpedSingular`] / [`Error::LumpedNonFinite`] from
    /// the eigen solve.
    pub fn coupled_in_plane_modes(
        &self,
        body: &RockingBody,
        s: f64,
        count: usize,
    ) -> Result<Vec<CoupledMode>, Error> {
        let load = StationaryMass {
            mass: body.mass,
            material_position: s,
        };
        let state = self.static_state(Some(load))?;
        let layout = Layout::at(self, s, body.mass);
        let q = self.pack(&layout, &state.positions, layout.pivot_in(&state));
        self.in_plane_coupled(&layout, &q, body, count)
    }

    /// [`LumpedCable::coupled_in_plane_modes`] by a dense generalised eigen solve (Cholesky
    /// of M, symmetric eigenvalues): the independent check of the banded one in the tests.
    #[cfg(test)]
    pub(super) fn coupled_in_plane_modes_dense(
        &self,
        body: &RockingBody,
        s: f64,
        count: usize,
    ) -> Result<Vec<CoupledMode>, Error> {
        use nalgebra::DMatrix;
        let load = StationaryMass {
            mass: body.mass,
            material_position: s,
        };
        let state = self.static_state(Some(load))?;
        let layout = Layout::at(self, s, body.mass);
        let q = self.pack(&layout, &state.positions, layout.pivot_in(&state));
        let n = self.n_dofs_of(&layout);
        let bw = Self::chain_bandwidth(&layout);
        let mut kb = BandedMatrix::zeros(n, bw);
        self.add_chain_tangent(&layout, &q, &mut kb);
        let mut mb = BandedMatrix::zeros(n, bw);
        self.add_mass_of(&layout, 1.0, &mut mb);
        // The rocking angle δ is unknown n: K_δδ = g D, M_δδ = I_P, and the pivot's
        // horizontal velocity couples with δ̇ through D (its x is near_x + d_x).
        let mut k = DMatrix::<f64>::from_fn(n + 1, n + 1, |i, j| {
            if i < n && j < n { kb.get(i, j) } else { 0.0 }
        });
        let mut m = DMatrix::<f64>::from_fn(n + 1, n + 1, |i, j| {
            if i < n && j < n { mb.get(i, j) } else { 0.0 }
        });
        k[(n, n)] = self.params.gravity * body.moment;
        m[(n, n)] = body.inertia;
        let blocks = self.load_blocks(&layout);
        for b in blocks.iter().flatten() {
            m[(*b, n)] += body.moment;
            m[(n, *b)] += body.moment;
        }
        let chol = nalgebra::Cholesky::new(m.clone()).ok_or(Error::LumpedSingular {
            time_s: 0.0,
            row: n,
        })?;
        let l = chol.l();
        let l_inv = l.clone().try_inverse().ok_or(Error::LumpedSingular {
            time_s: 0.0,
            row: n,
        })?;
        let a = &l_inv * &k * l_inv.transpose();
        let a = 0.5 * (&a + a.transpose());
        let eigen = nalgebra::SymmetricEigen::new(a);
        let mut order: Vec<usize> = (0..=n).collect();
        order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
        let mut out = Vec::with_capacity(count);
        for &i in order.iter().take(count) {
            let y = eigen.eigenvectors.column(i);
            // φ = L⁻ᵀ y has φᵀ M φ = 1: the robot's share is its own quadratic form.
            let phi = l_inv.transpose() * y;
            let mut vp = [0.0; 2];
            for b in blocks.iter().flatten() {
                vp[0] += phi[*b];
                vp[1] += phi[b + 1];
            }
            let delta = phi[n];
            let robot = body.mass * (vp[0] * vp[0] + vp[1] * vp[1])
                + 2.0 * body.moment * vp[0] * delta
                + body.inertia * delta * delta;
            let m_phi = &m * &phi;
            let total = phi.dot(&m_phi);
            let robot = (robot / total).clamp(0.0, 1.0);
            out.push(CoupledMode {
                frequency_hz: eigen.eigenvalues[i].max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
                robot_energy_fraction: robot,
                cable_energy_fraction: 1.0 - robot,
                rocking_share: (m_phi[n] * m_phi[n] / (body.inertia * total)).clamp(0.0, 1.0),
            });
        }
        Ok(out)
    }
}
