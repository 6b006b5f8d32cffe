//! The degrees of freedom of the lumped cable with (or without) the point mass: which
//! vector entries hold which node, and the segments of the chain with their rest lengths.
//!
//! Without a load the chain is the N segments between the N + 1 grid nodes. A load strictly
//! between grid nodes e and e + 1 is a node of its own, P, splitting segment e into two
//! sub-segments of rest lengths s − e l_r and (e + 1) l_r − s (module docs: the exact kink).
//! P is stored relative to the grid node nearest to it, d = r_P − r_near, so the short
//! sub-segment's vector is ±d itself and its length is computed without cancellation even
//! when it is a millionth of a segment. Its block sits between those of nodes e and e + 1,
//! so the matrices stay banded (half-bandwidth [`CHAIN_BANDWIDTH`]). A load exactly on a grid
//! node is that node's extra mass (`merged`); on a support it loads the support only.

use super::LumpedCable;
use crate::numerics::banded::BandedMatrix;

/// Within this fraction of a segment from a grid node the load is merged into the node (its
/// sub-segment there would be shorter than round-off resolves).
pub(super) const NODE_GUARD: f64 = 1e-12;

/// Half-bandwidth of the chain's matrices: the long sub-segment joins nodes e, e + 1 (whose
/// blocks are 4 entries apart) and P (between them).
pub(super) const CHAIN_BANDWIDTH: usize = 5;

/// Where the point mass sits in the degrees of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum LoadSlot {
    /// No load (or a massless one).
    None,
    /// The load's mass (kg) on grid node `node` (a support carries it without moving).
    Merged { node: usize, mass: f64 },
    /// The load as its own node P between grid nodes `segment` and `segment + 1`.
    Split {
        segment: usize,
        /// The grid node P is stored relative to: `segment` or `segment + 1`.
        near: usize,
        /// Rest length of the left sub-segment (from node `segment` to P), m.
        left_rest: f64,
        mass: f64,
    },
}

/// The layout of the degrees of freedom for one load slot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Layout {
    pub(super) slot: LoadSlot,
}

/// One segment of the chain: its vector is Σ cₖ xₖ (+ the support positions), with up to
/// three blocks k (two grid nodes and P).
#[derive(Debug, Clone, Copy)]
pub(super) enum Seg {
    /// Grid segment e (nodes e, e + 1), rest l_r.
    Plain(usize),
    /// The sub-segment at P's near node: vector `sign` · d; rest length, m.
    Short { sign: f64, rest: f64 },
    /// The other sub-segment: vector (r_{e+1} − r_e) + `sign` · d; rest length, m.
    Long {
        segment: usize,
        sign: f64,
        rest: f64,
    },
}

impl Layout {
    /// The pivot's absolute position (m) in a static `state` of this layout: its merged node,
    /// or the load's own position.
    pub(super) fn pivot_in(&self, state: &super::CableState) -> [f64; 2] {
        match self.slot {
            LoadSlot::Merged { node, .. } => state.positions[node],
            _ => state.load.map_or([0.0; 2], |l| l.position),
        }
    }

    /// No load.
    pub(super) const UNLOADED: Self = Self {
        slot: LoadSlot::None,
    };

    /// The layout of a load of `mass` (kg) at material coordinate `s` (m) on `cable`. Within
    /// [`NODE_GUARD`] l_r of a grid node the load is merged into it.
    pub(super) fn at(cable: &LumpedCable, s: f64, mass: f64) -> Self {
        if mass <= 0.0 {
            return Self::UNLOADED;
        }
        let n = cable.params.segments;
        let t = (s / cable.rest).clamp(0.0, n as f64);
        let nearest = t.round();
        if (t - nearest).abs() <= NODE_GUARD {
            return Self {
                slot: LoadSlot::Merged {
                    node: nearest as usize,
                    mass,
                },
            };
        }
        let segment = (t.floor() as usize).min(n - 1);
        let near = (nearest as usize).clamp(segment, segment + 1);
        Self {
            slot: LoadSlot::Split {
                segment,
                near,
                left_rest: s - segment as f64 * cable.rest,
                mass,
            },
        }
    }

    /// The split segment and near node, if the load is its own node.
    #[inline]
    pub(super) fn split(&self) -> Option<(usize, usize)> {
        match self.slot {
            LoadSlot::Split { segment, near, .. } => Some((segment, near)),
            _ => None,
        }
    }

    /// The load's mass, kg (0 without a load).
    #[inline]
    pub(super) fn load_mass(&self) -> f64 {
        match self.slot {
            LoadSlot::None => 0.0,
            LoadSlot::Merged { mass, .. } | LoadSlot::Split { mass, .. } => mass,
        }
    }
}

impl LumpedCable {
    /// Number of unknowns of `layout`.
    #[inline]
    pub(super) fn n_dofs_of(&self, layout: &Layout) -> usize {
        self.n_dofs() + if layout.split().is_some() { 2 } else { 0 }
    }

    /// First entry of grid node `i` in `layout` (None for a support).
    #[inline]
    pub(super) fn dof_of(&self, layout: &Layout, i: usize) -> Option<usize> {
        let base = self.dof(i)?;
        Some(match layout.split() {
            Some((segment, _)) if i > segment => base + 2,
            _ => base,
        })
    }

    /// First entry of P's d in `layout`.
    #[inline]
    pub(super) fn load_dof(segment: usize) -> usize {
        2 * segment
    }

    /// Position of grid node `i` in `q` of `layout`.
    #[inline]
    pub(super) fn node_of(&self, layout: &Layout, q: &[f64], i: usize) -> [f64; 2] {
        self.support(i).unwrap_or_else(|| {
            let k = self.dof_of(layout, i).unwrap_or(0);
            [q[k], q[k + 1]]
        })
    }

    /// Velocity of grid node `i` in `v` of `layout`.
    #[inline]
    pub(super) fn node_velocity_of(&self, layout: &Layout, v: &[f64], i: usize) -> [f64; 2] {
        match self.dof_of(layout, i) {
            Some(k) => [v[k], v[k + 1]],
            None => [0.0, 0.0],
        }
    }

    /// Absolute position (from `q`) or velocity (from `v`) of the load, if it is its own node.
    #[inline]
    pub(super) fn load_of(&self, layout: &Layout, x: &[f64], velocity: bool) -> Option<[f64; 2]> {
        let (segment, near) = layout.split()?;
        let k = Self::load_dof(segment);
        let base = if velocity {
            self.node_velocity_of(layout, x, near)
        } else {
            self.node_of(layout, x, near)
        };
        Some([base[0] + x[k], base[1] + x[k + 1]])
    }

    /// The chain's segments in order, with their rest lengths.
    pub(super) fn chain_segments(&self, layout: &Layout) -> impl Iterator<Item = Seg> + '_ {
        let split = match layout.slot {
            LoadSlot::Split {
                segment,
                near,
                left_rest,
                ..
            } => Some((segment, near, left_rest)),
            _ => None,
        };
        let rest = self.rest;
        (0..self.params.segments).flat_map(move |e| {
            let mut out = [None, None];
            match split {
                Some((segment, near, left)) if segment == e => {
                    let right = rest - left;
                    if near == e {
                        out[0] = Some(Seg::Short {
                            sign: 1.0,
                            rest: left,
                        });
                        out[1] = Some(Seg::Long {
                            segment: e,
                            sign: -1.0,
                            rest: right,
                        });
                    } else {
                        out[0] = Some(Seg::Long {
                            segment: e,
                            sign: 1.0,
                            rest: left,
                        });
                        out[1] = Some(Seg::Short {
                            sign: -1.0,
                            rest: right,
                        });
                    }
                }
                _ => out[0] = Some(Seg::Plain(e)),
            }
            out.into_iter().flatten()
        })
    }

    /// Vector of segment `seg` in `q` of `layout`, m.
    #[inline]
    pub(super) fn seg_vector(&self, layout: &Layout, q: &[f64], seg: Seg) -> [f64; 2] {
        let chord = |e: usize| {
            let (a, b) = (self.node_of(layout, q, e), self.node_of(layout, q, e + 1));
            [b[0] - a[0], b[1] - a[1]]
        };
        let d = |sign: f64| {
            let (segment, _) = layout.split().unwrap_or((0, 0));
            let k = Self::load_dof(segment);
            [sign * q[k], sign * q[k + 1]]
        };
        match seg {
            Seg::Plain(e) => chord(e),
            Seg::Short { sign, .. } => d(sign),
            Seg::Long { segment, sign, .. } => {
                let (c, dd) = (chord(segment), d(sign));
                [c[0] + dd[0], c[1] + dd[1]]
            }
        }
    }

    /// Rest length and stiffness EA/rest of `seg`.
    #[inline]
    pub(super) fn seg_spring(&self, seg: Seg) -> (f64, f64) {
        match seg {
            Seg::Plain(_) => (self.rest, self.stiffness),
            Seg::Short { rest, .. } | Seg::Long { rest, .. } => {
                (rest, self.params.axial_stiffness / rest)
            }
        }
    }

    /// The blocks (first entry) and coefficients making up `seg`'s vector.
    #[inline]
    pub(super) fn seg_terms(&self, layout: &Layout, seg: Seg) -> [(Option<usize>, f64); 3] {
        let load = layout.split().map(|(segment, _)| Self::load_dof(segment));
        match seg {
            Seg::Plain(e) => [
                (self.dof_of(layout, e), -1.0),
                (self.dof_of(layout, e + 1), 1.0),
                (None, 0.0),
            ],
            Seg::Short { sign, .. } => [(load, sign), (None, 0.0), (None, 0.0)],
            Seg::Long { segment, sign, .. } => [
                (self.dof_of(layout, segment), -1.0),
                (self.dof_of(layout, segment + 1), 1.0),
                (load, sign),
            ],
        }
    }

    /// Spring energy of a spring (rest, stiffness) at length `len`, J.
    #[inline]
    pub(super) fn spring_energy_with(rest: f64, stiffness: f64, len: f64) -> f64 {
        let e = (len - rest).max(0.0);
        0.5 * stiffness * e * e
    }

    /// τ = 2 [V(λ₁) − V(λ₀)] / (λ₁² − λ₀²) of a spring (rest, stiffness); T/λ when λ₀ = λ₁.
    #[inline]
    pub(super) fn tension_ratio_with(rest: f64, stiffness: f64, l0: f64, l1: f64) -> f64 {
        match (l0 > rest, l1 > rest) {
            (true, true) => stiffness * (1.0 - 2.0 * rest / (l0 + l1)),
            (false, false) => 0.0,
            _ => {
                let dv = Self::spring_energy_with(rest, stiffness, l1)
                    - Self::spring_energy_with(rest, stiffness, l0);
                let dq = (l1 - l0) * (l1 + l0);
                if dq == 0.0 { 0.0 } else { 2.0 * dv / dq }
            }
        }
    }

    /// Adds a segment's 2×2 block B as cₖ cₗ B over its blocks.
    #[inline]
    pub(super) fn add_seg_block(
        terms: &[(Option<usize>, f64); 3],
        m: &mut BandedMatrix,
        block: &[[f64; 2]; 2],
    ) {
        for &(a, ca) in terms {
            let Some(a) = a else { continue };
            for &(b, cb) in terms {
                let Some(b) = b else { continue };
                let c = ca * cb;
                for (p, row) in block.iter().enumerate() {
                    for (k, &v) in row.iter().enumerate() {
                        m.add(a + p, b + k, c * v);
                    }
                }
            }
        }
    }

    /// Adds the generalised force `f` (N) acting along `seg`'s vector to `r`: −cₖ f on block k.
    #[inline]
    pub(super) fn add_seg_force(terms: &[(Option<usize>, f64); 3], f: [f64; 2], r: &mut [f64]) {
        for &(k, c) in terms {
            if let Some(k) = k {
                r[k] -= c * f[0];
                r[k + 1] -= c * f[1];
            }
        }
    }

    /// The blocks the load's position is made of (near node, if free, and d), or the merged
    /// node.
    #[inline]
    pub(super) fn load_blocks(&self, layout: &Layout) -> [Option<usize>; 2] {
        match layout.slot {
            LoadSlot::None => [None, None],
            LoadSlot::Merged { node, .. } => [self.dof_of(layout, node), None],
            LoadSlot::Split { segment, near, .. } => {
                [self.dof_of(layout, near), Some(Self::load_dof(segment))]
            }
        }
    }

    /// Adds `scale` × the mass matrix of `layout` (node masses and the load) to `m`.
    pub(super) fn add_mass_of(&self, layout: &Layout, scale: f64, m: &mut BandedMatrix) {
        for i in 1..self.params.segments {
            if let Some(k) = self.dof_of(layout, i) {
                m.add(k, k, scale * self.node_mass);
                m.add(k + 1, k + 1, scale * self.node_mass);
            }
        }
        let mass = scale * layout.load_mass();
        let blocks = self.load_blocks(layout);
        for a in blocks.iter().flatten() {
            for b in blocks.iter().flatten() {
                m.add(*a, *b, mass);
                m.add(a + 1, b + 1, mass);
            }
        }
    }

    /// Adds the weights (node masses and the load) to the force vector `r`.
    pub(super) fn add_weights_of(&self, layout: &Layout, r: &mut [f64]) {
        let g = self.params.gravity;
        for i in 1..self.params.segments {
            if let Some(k) = self.dof_of(layout, i) {
                r[k + 1] -= self.node_mass * g;
            }
        }
        let weight = layout.load_mass() * g;
        for b in self.load_blocks(layout).iter().flatten() {
            r[b + 1] -= weight;
        }
    }

    /// Unknowns of `layout` from absolute node positions (or velocities) `nodes` (N + 1) and
    /// the load's absolute position (or velocity) `load` (used when the load is its own node).
    pub(super) fn pack(&self, layout: &Layout, nodes: &[[f64; 2]], load: [f64; 2]) -> Vec<f64> {
        let mut x = vec![0.0; self.n_dofs_of(layout)];
        for (i, r) in nodes.iter().enumerate() {
            if let Some(k) = self.dof_of(layout, i) {
                x[k] = r[0];
                x[k + 1] = r[1];
            }
        }
        if let Some((segment, near)) = layout.split() {
            let k = Self::load_dof(segment);
            x[k] = load[0] - nodes[near][0];
            x[k + 1] = load[1] - nodes[near][1];
        }
        x
    }
}
