//! Small-oscillation modes of a static state: K φ = ω² M φ by Sturm-count bisection and
//! inverse iteration on the banded matrices ([`crate::numerics::banded`]).

use super::{
    BandedMatrix, CableState, Error, LOAD_BANDWIDTH, LoadWeights, LumpedCable, LumpedMode,
    ModeSymmetry, StationaryMass, eigen_error, inverse_iteration, lowest_eigenvalues,
};

impl LumpedCable {
    /// Small-oscillation natural frequencies about a static `state` (with the stationary mass
    /// `load`, if any, as its own node: the state from [`LumpedCable::static_state`] with the
    /// same load): the lowest `count` in-plane modes (with their
    /// symmetry) and the lowest `count` out-of-plane frequencies, Hz. Eigenvalues of
    /// K φ = ω² M φ by Sturm-count bisection (see `banded`), eigenvectors by inverse iteration.
    pub fn natural_modes(
        &self,
        state: &CableState,
        load: Option<StationaryMass>,
        count: usize,
    ) -> Result<(Vec<LumpedMode>, Vec<f64>), Error> {
        let load = self.validate_stationary(load)?;
        if let Some(l) = load.filter(|l| l.mass > 0.0) {
            return self.exact_modes(state, l, count);
        }
        let load: Option<StationaryMass> = None;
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
    #[inline]
    pub(super) fn add_mass(&self, m: &mut BandedMatrix, load: Option<(f64, LoadWeights)>) {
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
}
