//! The moving or stationary point mass on the lumped-mass cable: where it sits (cell and
//! node weights), the kink it makes, its velocity, forces and Jacobian in the time step.

use super::{BandedMatrix, CableState, LoadWeights, LumpedCable, SegmentLoad, mid};

impl LumpedCable {
    /// The cell of material coordinate `s`: the node nearest to it.
    #[inline]
    pub(super) fn cell_of(&self, s: f64) -> usize {
        ((s / self.rest).round().max(0.0) as usize).min(self.params.segments)
    }

    /// Quadratic B-spline weights of a point load at material coordinate `s` in cell `cell`
    /// (module docs): w_k = B(s/l_r − k) for k = cell − 1, cell, cell + 1, with the ghost
    /// nodes beyond the supports folded back by linear extrapolation (r₋₁ = 2r₀ − r₁), so
    /// Σ w_k = 1 and Σ w_k r_k reproduces straight lines exactly.
    #[inline]
    pub(super) fn load_weights(&self, s: f64, cell: usize) -> LoadWeights {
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
    #[inline]
    pub(super) fn kink_scale(&self, q: &[f64], s: f64, force: f64) -> f64 {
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

    /// Position of a load of weight `force` (N) at material coordinate `s` on `state`, m: the
    /// state's own load node when it carries one (a standing load, the exact kink), else the
    /// spread point Σ w_k r_k lowered by the sub-grid kink it cannot represent,
    /// δ = (P / 2H) Σ_a Σ_b w_a w_b |x_a − x_b| (module docs; H from the segment under the
    /// load). With `force` = 0 this is the plain spread point.
    pub fn load_point(&self, state: &CableState, s: f64, force: f64) -> [f64; 2] {
        match state.load {
            Some(l) => l.position,
            None => self.spread_point(state, s, force),
        }
    }

    /// The spread load's point: Σ w_k r_k lowered by the sub-grid kink δ (module docs).
    pub(super) fn spread_point(&self, state: &CableState, s: f64, force: f64) -> [f64; 2] {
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

    /// ṙ_m = Σ w_k ṙ_k + ṡ Σ w_k' r_k at `when` (0 start, 1 midpoint, 2 end).
    #[inline]
    pub(super) fn load_velocity(
        &self,
        q: &[f64],
        v: &[f64],
        l: SegmentLoad,
        when: usize,
    ) -> [f64; 2] {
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
    #[inline]
    pub(super) fn add_load_forces(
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
    #[inline]
    pub(super) fn add_load_jacobian(&self, l: SegmentLoad, dt: f64, jac: &mut BandedMatrix) {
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
}
