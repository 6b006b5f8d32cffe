//! The robot on its loaded lumped cable, linearised at one position: the coupled in-plane
//! modes (its rocking with the cable's in-plane motion, physics.md §14) and out-of-plane modes
//! (its roll about the cable axis with the cable's sideways swing, physics.md §15), with each
//! mode's kinetic-energy shares of robot and cable.

use super::chain::{Layout, LoadSlot};
use super::exact::{CoupledMode, RockingBody};
use super::{BandedMatrix, CableState, Error, LumpedCable, StationaryMass, eigen_error};
use crate::error::ParameterError;
use crate::numerics::banded::lowest_eigenpairs;
use std::f64::consts::PI;

/// The robot's moment of inertia about the cable axis through its pivot (the roll axis,
/// physics.md §15), kg m².
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RollInertia {
    /// A value given, kg m², taken as the same about the cable axis at every slope.
    Given(f64),
    /// Derived from a body whose masses lie in the cable's plane: its second moment
    /// J = Σ m_i r_i r_iᵀ about the pivot in world axes (x horizontal, y up) at its equilibrium
    /// angle, `[J_xx, J_xy, J_yy]` kg m², plus `extra` (kg m²) counted about every axis.
    Planar {
        /// `[J_xx, J_xy, J_yy]`, kg m².
        second_moment: [f64; 3],
        /// Added to the point masses' value, kg m².
        extra: f64,
    },
}

impl RollInertia {
    /// The inertia about the in-plane unit axis `t` = (t_x, t_y), kg m²: the given value, or
    /// tr J − tᵀ J t + extra (each mass's squared distance from the axis, in the plane).
    pub fn about(&self, t: [f64; 2]) -> f64 {
        match *self {
            Self::Given(value) => value,
            Self::Planar {
                second_moment: [xx, xy, yy],
                extra,
            } => {
                let along = t[0] * t[0] * xx + 2.0 * t[0] * t[1] * xy + t[1] * t[1] * yy;
                (xx + yy - along).max(0.0) + extra
            }
        }
    }
}

/// The robot's coupled modes at one position (see [`LumpedCable::coupled_modes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledModes {
    /// In-plane modes (rocking and the cable's in-plane motion), ascending.
    pub in_plane: Vec<CoupledMode>,
    /// Out-of-plane modes (roll and the cable's sideways swing), ascending.
    pub out_of_plane: Vec<CoupledMode>,
    /// The pivot's position in the loaded static state, m (x from the left support, y up).
    pub pivot: [f64; 2],
    /// Slope φ of the roll axis: the bisector of the cable's tangents either side of the
    /// pivot's kink, rad (positive uphill toward the right support; physics.md §15).
    pub axis_slope_rad: f64,
    /// Roll inertia about that axis, kg m².
    pub roll_inertia: f64,
    /// Roll frequency with the pivot held still, √(g D cos²φ / I_roll) / 2π, Hz.
    pub roll_fixed_pivot_hz: f64,
    /// The loaded cable's own frequencies (the robot's mass on its node, no rocking, no roll),
    /// in plane and out of plane, Hz, when asked for.
    pub cable_alone_hz: Option<(Vec<f64>, Vec<f64>)>,
}

impl LumpedCable {
    /// The robot `body` standing at material coordinate `s` (m), linearised about the static
    /// equilibrium with its weight on its own node (physics.md §12), from the cable's
    /// `unloaded` static state ([`LumpedCable::static_state`] without a load, computed once
    /// for a map along the span): the lowest `count` in-plane modes (rocking, §14) and the
    /// lowest `count` out-of-plane modes (roll about the cable axis with inertia `roll`,
    /// §15), each with the kinetic-energy shares of robot and cable; and the loaded cable's own
    /// frequencies if `with_cable_alone`.
    ///
    /// # Errors
    /// A [`crate::Error::Parameter`] naming `mass`, `moment`, `inertia` or `roll_inertia` out
    /// of range (a roll inertia below the centre of mass's own (D cos φ)²/M is no body);
    /// the static solve's errors; [`Error::LumpedSingular`] / [`Error::LumpedNonFinite`] from
    /// the eigen solves.
    pub fn coupled_modes(
        &self,
        unloaded: &CableState,
        body: &RockingBody,
        roll: RollInertia,
        s: f64,
        count: usize,
        with_cable_alone: bool,
    ) -> Result<CoupledModes, Error> {
        check_body(body)?;
        let load = StationaryMass {
            mass: body.mass,
            material_position: s,
        };
        self.validate_stationary(Some(load))?;
        if unloaded.positions.len() != self.n_nodes() {
            return Err(ParameterError::new(
                "unloaded",
                unloaded.positions.len() as f64,
                "nodes",
                format!("{} nodes (this cable's)", self.n_nodes()),
            )
            .into());
        }
        let (q_grid, _) = self.split_state(unloaded);
        let state = self.exact_static_state(&q_grid, load)?;
        let layout = Layout::at(self, s, body.mass);
        let pivot = layout.pivot_in(&state);
        let q = self.pack(&layout, &state.positions, pivot);
        let axis = Self::roll_axis(&layout, &state, pivot);
        let roll_inertia = roll.about(axis);
        let arm = body.moment * axis[0].abs();
        // Parallel axes: the centre of mass alone has (D cos φ)²/M about the axis.
        let least = arm * arm / body.mass;
        if !(roll_inertia.is_finite()
            && roll_inertia >= least * (1.0 - 1e-12)
            && roll_inertia > 0.0)
        {
            return Err(ParameterError::new(
                "roll_inertia",
                roll_inertia,
                "kg m²",
                format!(
                    "[{}, ∞) kg m² (the centre of mass's own (D cos φ)²/M about the cable axis)",
                    crate::error::format_approx(least)
                ),
            )
            .into());
        }
        let in_plane = self.in_plane_coupled(&layout, &q, body, count)?;
        let out_of_plane =
            self.out_of_plane_coupled(&layout, &q, body, arm, roll_inertia, count)?;
        let cable_alone_hz = if with_cable_alone {
            let (modes, out) = self.exact_modes(&state, load, count)?;
            Some((modes.iter().map(|m| m.frequency_hz).collect(), out))
        } else {
            None
        };
        Ok(CoupledModes {
            in_plane,
            out_of_plane,
            pivot,
            axis_slope_rad: axis[1].atan2(axis[0]),
            roll_inertia,
            roll_fixed_pivot_hz: (self.params.gravity * body.moment * axis[0] * axis[0]
                / roll_inertia)
                .sqrt()
                / (2.0 * PI),
            cable_alone_hz,
        })
    }

    /// Unit direction of the roll axis at the pivot: the bisector of the cable's tangents just
    /// left and just right of the kink. Each side's tangent angle is extrapolated in arc length
    /// to the pivot from the two grid chords nearest to it on that side (a chord's direction is
    /// the tangent at its midpoint to O(l_r²), and the angle is linear to O(l_r²)): second order,
    /// where the directions of the two sub-segments at the pivot would be first order (their
    /// lengths vary with the pivot's place in its segment). Within two segments of a support a
    /// side has one chord (first order) or none (the sub-segment itself).
    fn roll_axis(layout: &Layout, state: &CableState, pivot: [f64; 2]) -> [f64; 2] {
        let p = &state.positions;
        let last = p.len() - 1;
        // The grid nodes that end the smooth cable on each side of the pivot.
        let (gl, gr) = match layout.slot {
            LoadSlot::Split { segment, .. } => (segment, segment + 1),
            LoadSlot::Merged { node, .. } => (node, node),
            LoadSlot::None => (0, last),
        };
        let angle = |a: [f64; 2], b: [f64; 2]| (b[1] - a[1]).atan2(b[0] - a[0]);
        let dist = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
        let left = if gl >= 2 {
            let (c0, c1) = ((p[gl - 2], p[gl - 1]), (p[gl - 1], p[gl]));
            let (t0, t1) = (angle(c0.0, c0.1), angle(c1.0, c1.1));
            let spacing = 0.5 * (dist(c0.0, c0.1) + dist(c1.0, c1.1));
            let reach = 0.5 * dist(c1.0, c1.1) + dist(p[gl], pivot);
            t1 + (t1 - t0) * reach / spacing
        } else if gl == 1 {
            angle(p[0], p[1])
        } else {
            angle(p[0], pivot)
        };
        let right = if gr + 2 <= last {
            let (c1, c2) = ((p[gr], p[gr + 1]), (p[gr + 1], p[gr + 2]));
            let (t1, t2) = (angle(c1.0, c1.1), angle(c2.0, c2.1));
            let spacing = 0.5 * (dist(c1.0, c1.1) + dist(c2.0, c2.1));
            let reach = 0.5 * dist(c1.0, c1.1) + dist(pivot, p[gr]);
            t1 - (t2 - t1) * reach / spacing
        } else if gr + 1 == last {
            angle(p[gr], p[last])
        } else {
            angle(pivot, p[last])
        };
        let axis = 0.5 * (left + right);
        [axis.cos(), axis.sin()]
    }

    /// In-plane modes of `body` rocking on the chain of `layout` at `q` (physics.md §14).
    pub(super) fn in_plane_coupled(
        &self,
        layout: &Layout,
        q: &[f64],
        body: &RockingBody,
        count: usize,
    ) -> Result<Vec<CoupledMode>, Error> {
        let n = self.n_dofs_of(layout);
        let bw = Self::chain_bandwidth(layout);
        let mut kb = BandedMatrix::zeros(n, bw);
        self.add_chain_tangent(layout, q, &mut kb);
        let mut mb = BandedMatrix::zeros(n, bw);
        self.add_mass_of(layout, 1.0, &mut mb);
        // δ goes right after the block that carries the pivot (d when split, else the node).
        let blocks = self.load_blocks(layout);
        let pivot = blocks[1].or(blocks[0]).unwrap_or(0);
        let slot = pivot + 2;
        let at = |i: usize| if i < slot { i } else { i + 1 };
        let bw2 = bw + 1;
        let (mut k, mut m) = (
            BandedMatrix::zeros(n + 1, bw2),
            BandedMatrix::zeros(n + 1, bw2),
        );
        for i in 0..n {
            for j in i.saturating_sub(bw)..=(i + bw).min(n - 1) {
                let (kv, mv) = (kb.get(i, j), mb.get(i, j));
                if kv != 0.0 {
                    k.add(at(i), at(j), kv);
                }
                if mv != 0.0 {
                    m.add(at(i), at(j), mv);
                }
            }
        }
        k.add(slot, slot, self.params.gravity * body.moment);
        m.add(slot, slot, body.inertia);
        for b in blocks.iter().flatten() {
            m.add(at(*b), slot, body.moment);
            m.add(slot, at(*b), body.moment);
        }
        let pairs = lowest_eigenpairs(&k, &m, bw2, count.min(n + 1), 0.0).map_err(eigen_error)?;
        let mut out = Vec::with_capacity(pairs.len());
        let mut mphi = vec![0.0; n + 1];
        for (lam, phi) in pairs {
            m.mul_vec(&phi, &mut mphi);
            let total: f64 = phi.iter().zip(&mphi).map(|(a, b)| a * b).sum();
            let mut vp = [0.0; 2];
            for b in blocks.iter().flatten() {
                vp[0] += phi[at(*b)];
                vp[1] += phi[at(*b) + 1];
            }
            let delta = phi[slot];
            let robot = body.mass * (vp[0] * vp[0] + vp[1] * vp[1])
                + 2.0 * body.moment * vp[0] * delta
                + body.inertia * delta * delta;
            // The cable's own kinetic energy, from the grid nodes' velocities alone: that the
            // two shares add up to φᵀMφ checks the assembled mass matrix.
            let cable: f64 = (1..self.params.segments)
                .filter_map(|i| self.dof_of(layout, i))
                .map(|d| self.node_mass * (phi[at(d)].powi(2) + phi[at(d) + 1].powi(2)))
                .sum();
            let rocking = mphi[slot] * mphi[slot] / body.inertia;
            out.push(mode(lam, [robot, cable, rocking], total));
        }
        Ok(out)
    }

    /// Out-of-plane modes: one sideways z per chain node (the pivot's node in chain order,
    /// stiffness T/λ between neighbours) and the roll angle ψ (physics.md §15): the pivot's
    /// z couples with ψ̇ through `arm` = D cos φ (kg m), K_ψψ = g D cos²φ, M_ψψ = `roll_inertia`.
    fn out_of_plane_coupled(
        &self,
        layout: &Layout,
        q: &[f64],
        body: &RockingBody,
        arm: f64,
        roll_inertia: f64,
        count: usize,
    ) -> Result<Vec<CoupledMode>, Error> {
        let (kz, mz, pivot) = self.chain_out_of_plane(layout, q);
        let n = kz.order();
        let slot = pivot.map_or(n, |p| p + 1);
        let at = |i: usize| if i < slot { i } else { i + 1 };
        let bw = 2;
        let (mut k, mut m) = (
            BandedMatrix::zeros(n + 1, bw),
            BandedMatrix::zeros(n + 1, bw),
        );
        for i in 0..n {
            for j in i.saturating_sub(1)..=(i + 1).min(n.saturating_sub(1)) {
                let (kv, mv) = (kz.get(i, j), mz.get(i, j));
                if kv != 0.0 {
                    k.add(at(i), at(j), kv);
                }
                if mv != 0.0 {
                    m.add(at(i), at(j), mv);
                }
            }
        }
        let g = self.params.gravity;
        let cos2 = (arm / body.moment).powi(2);
        k.add(slot, slot, g * body.moment * cos2);
        m.add(slot, slot, roll_inertia);
        if let Some(p) = pivot {
            m.add(at(p), slot, arm);
            m.add(slot, at(p), arm);
        }
        let pairs = lowest_eigenpairs(&k, &m, bw, count.min(n + 1), 0.0).map_err(eigen_error)?;
        let mut out = Vec::with_capacity(pairs.len());
        let mut mphi = vec![0.0; n + 1];
        for (lam, phi) in pairs {
            m.mul_vec(&phi, &mut mphi);
            let total: f64 = phi.iter().zip(&mphi).map(|(a, b)| a * b).sum();
            let psi = phi[slot];
            let zp = pivot.map_or(0.0, |p| phi[at(p)]);
            let robot = body.mass * zp * zp + 2.0 * arm * zp * psi + roll_inertia * psi * psi;
            let cable: f64 = (0..n)
                .filter(|&c| Some(c) != Self::split_pivot(layout))
                .map(|c| self.node_mass * phi[at(c)].powi(2))
                .sum();
            let roll = mphi[slot] * mphi[slot] / roll_inertia;
            out.push(mode(lam, [robot, cable, roll], total));
        }
        Ok(out)
    }

    /// The chain index of the load's own node, when it is one.
    fn split_pivot(layout: &Layout) -> Option<usize> {
        layout.split().map(|(segment, _)| segment)
    }

    /// The chain's out-of-plane stiffness and mass (one z per interior chain node, the load's
    /// own node in chain order; the load's mass on its node) and the chain index of the node
    /// the load stands on (None on a support or without a load).
    pub(super) fn chain_out_of_plane(
        &self,
        layout: &Layout,
        q: &[f64],
    ) -> (BandedMatrix, BandedMatrix, Option<usize>) {
        let nodes = self.params.segments - 1;
        let split = layout.split();
        let chain_nodes = nodes + usize::from(split.is_some());
        let mut kz = BandedMatrix::zeros(chain_nodes, 1);
        let mut mz = BandedMatrix::zeros(chain_nodes, 1);
        // Chain segment j joins interior chain nodes j − 1 and j.
        for (j, seg) in self.chain_segments(layout).enumerate() {
            let d = self.seg_vector(layout, q, seg);
            let len = d[0].hypot(d[1]);
            let (rest, stiffness) = self.seg_spring(seg);
            let kg = stiffness * (len - rest).max(0.0) / len;
            let (ia, ib) = (j.checked_sub(1), (j < chain_nodes).then_some(j));
            if let Some(i) = ia {
                kz.add(i, i, kg);
            }
            if let Some(i) = ib {
                kz.add(i, i, kg);
            }
            if let (Some(i), Some(c)) = (ia, ib) {
                kz.add(i, c, -kg);
                kz.add(c, i, -kg);
            }
        }
        let load_index = split.map(|(segment, _)| segment);
        let mut pivot = load_index;
        let mut grid = 1;
        for c in 0..chain_nodes {
            if Some(c) == load_index {
                mz.add(c, c, layout.load_mass());
            } else {
                let extra = match layout.slot {
                    LoadSlot::Merged { node, mass } if node == grid => {
                        pivot = Some(c);
                        mass
                    }
                    _ => 0.0,
                };
                mz.add(c, c, self.node_mass + extra);
                grid += 1;
            }
        }
        (kz, mz, pivot)
    }
}

/// A mode of eigenvalue `lam` (rad²/s²) with the robot's and the cable's kinetic energies and
/// the angle's (φᵀ M e)²/I (any common scale) out of `total` = φᵀMφ.
fn mode(lam: f64, [robot, cable, angle]: [f64; 3], total: f64) -> CoupledMode {
    let share = |e: f64| {
        if total > 0.0 {
            (e / total).clamp(0.0, 1.0)
        } else {
            0.0
        }
    };
    CoupledMode {
        frequency_hz: lam.max(0.0).sqrt() / (2.0 * PI),
        robot_energy_fraction: share(robot),
        cable_energy_fraction: share(cable),
        rocking_share: share(angle),
    }
}

/// Checks the body's mass, moment and inertia.
pub(super) fn check_body(body: &RockingBody) -> Result<(), ParameterError> {
    crate::error::require_positive("mass", body.mass, "kg")?;
    crate::error::require_positive("moment", body.moment, "kg m")?;
    crate::error::require_positive("inertia", body.inertia, "kg m²")?;
    let least = body.moment * body.moment / body.mass;
    if body.inertia < least * (1.0 - 1e-12) {
        return Err(ParameterError::new(
            "inertia",
            body.inertia,
            "kg m²",
            format!(
                "[{}, ∞) kg m² (D²/M: the centre of mass's own)",
                crate::error::format_approx(least)
            ),
        ));
    }
    Ok(())
}
