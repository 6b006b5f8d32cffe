//! Does a shaper designed on the rigid path survive the conductor's coupling? (physics.md §17)
//!
//! At each position of a [`ModesStudy`] the in-plane mode holding the largest share of the
//! robot's energy (its *robot mode*, frequency f_c) is compared with the rigid-path rocking
//! frequency f_r: the rigid-path ZV, ZVD and EI shapers, designed at f_r with damping ζ, leave
//! the linear residual V(f_c, ζ) on it. Where a second in-plane mode also holds a share of the
//! robot above [`SECOND_MODE_SHARE`], or the robot mode's share is below [`ROBOT_MODE_SHARE`],
//! the robot takes part in more than one mode and the rigid-path design is not enough by
//! construction; V on that second mode is reported too.

use super::modes::ModesStudy;
use crate::cable::lumped::CoupledMode;
use crate::error::Error;
use cableride_shaping::{Mode, Shaper, ShaperKind};

/// The rigid-path shapers checked, in this order.
pub const RIGID_PATH_SHAPERS: [ShaperKind; 3] = [ShaperKind::Zv, ShaperKind::Zvd, ShaperKind::Ei];
/// Below this robot share in its own mode the robot is not in one mode only.
pub const ROBOT_MODE_SHARE: f64 = 0.9;
/// Above this robot share in another mode that mode is a second robot mode.
pub const SECOND_MODE_SHARE: f64 = 0.1;

/// One in-plane mode as the check sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotModeShare {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// The robot's share of the mode's kinetic energy (its translation with the pivot and its
    /// rocking, physics.md §14), in [0, 1].
    pub robot_share: f64,
    /// The effective-mass fraction of the robot's rocking angle in the mode
    /// ([`crate::cable::lumped::CoupledMode::rocking_share`]), in [0, 1].
    pub rocking_share: f64,
    /// Residual V of the rigid-path ZV, ZVD, EI ([`RIGID_PATH_SHAPERS`]) at this frequency.
    pub residual: [f64; 3],
}

/// The check at one position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidPathCheck {
    /// Horizontal position of the robot, m from the left support.
    pub x_m: f64,
    /// The mode with the robot's largest share.
    pub robot_mode: RobotModeShare,
    /// The other mode with the robot's largest share, if any mode was computed besides.
    pub second_mode: Option<RobotModeShare>,
    /// The mode other than `robot_mode` with the largest rocking share, if any.
    pub second_rocking_mode: Option<RobotModeShare>,
}

impl RigidPathCheck {
    /// Whether the robot takes part in more than one mode here (robot mode share below
    /// [`ROBOT_MODE_SHARE`] or a second mode above [`SECOND_MODE_SHARE`]).
    pub fn multi_mode(&self) -> bool {
        self.robot_mode.robot_share < ROBOT_MODE_SHARE
            || self
                .second_mode
                .is_some_and(|m| m.robot_share > SECOND_MODE_SHARE)
    }
}

/// The rigid-path ZV, ZVD and EI shapers designed at `rocking_hz` with `damping` (EI with
/// vibration tolerance `v_tol`).
///
/// # Errors
/// The shaper design's (frequency, damping or `v_tol` out of range), named `shaper.*`.
pub fn rigid_path_shapers(rocking_hz: f64, damping: f64, v_tol: f64) -> Result<[Shaper; 3], Error> {
    let mode = Mode::new(rocking_hz, damping)?;
    let [a, b, c] = RIGID_PATH_SHAPERS.map(|k| super::design_shaper(k, mode, v_tol));
    Ok([a?, b?, c?])
}

/// The check at every position of `study` (module docs), the shapers designed at its
/// `rocking_rigid_path_hz` with `damping` and `v_tol`; each residual is evaluated at the
/// mode's frequency with the same `damping`.
///
/// # Errors
/// The shaper design's; a study position without in-plane modes.
pub fn rigid_path_check(
    study: &ModesStudy,
    damping: f64,
    v_tol: f64,
) -> Result<Vec<RigidPathCheck>, Error> {
    let shapers = rigid_path_shapers(study.rocking_rigid_path_hz, damping, v_tol)?;
    let share = |m: &CoupledMode| -> Result<RobotModeShare, Error> {
        let mode = Mode::new(m.frequency_hz, damping)?;
        Ok(RobotModeShare {
            frequency_hz: m.frequency_hz,
            robot_share: m.robot_energy_fraction,
            rocking_share: m.rocking_share,
            residual: [0, 1, 2].map(|i| shapers[i].residual_vibration(mode)),
        })
    };
    study
        .positions
        .iter()
        .map(|p| {
            let mut by_share: Vec<_> = p.modes.in_plane.iter().collect();
            by_share.sort_by(|a, b| b.robot_energy_fraction.total_cmp(&a.robot_energy_fraction));
            let first = by_share.first().ok_or_else(|| Error::InvalidValue {
                key: "count".into(),
                value: "0".into(),
                reason: "the check needs at least one in-plane mode".into(),
            })?;
            let rocking = by_share[1..]
                .iter()
                .max_by(|a, b| a.rocking_share.total_cmp(&b.rocking_share));
            Ok(RigidPathCheck {
                x_m: p.x_m,
                robot_mode: share(first)?,
                second_mode: by_share.get(1).map(|m| share(m)).transpose()?,
                second_rocking_mode: rocking.map(|m| share(m)).transpose()?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::scenario::modes::{ModesRequest, coupled_modes_for_scenario};
    use std::f64::consts::PI;

    /// Undamped ZV on a mode at f: impulses ½, ½ at 0 and 1/(2 f_r), so
    /// V = |½ + ½ e^{iπ f/f_r}| = |cos(π f/(2 f_r))| (closed form).
    fn zv_closed_form(f: f64, f_r: f64) -> f64 {
        (PI * f / (2.0 * f_r)).cos().abs()
    }

    #[test]
    fn zv_residual_matches_the_closed_form_off_design() {
        let f_r = 0.474_71;
        let [zv, ..] = rigid_path_shapers(f_r, 0.0, 0.05).unwrap();
        for ratio in [0.5, 0.9, 0.99, 1.0, 1.03, 1.5, 2.0] {
            let f = ratio * f_r;
            let v = zv.residual_vibration(Mode::undamped(f).unwrap());
            assert!(
                (v - zv_closed_form(f, f_r)).abs() < 1e-12,
                "ratio {ratio}: {v} vs {}",
                zv_closed_form(f, f_r)
            );
        }
    }

    /// A very heavy, very stiff conductor (100 × the rod's mass per length, 1e12 N) barely
    /// moves under the robot: its robot mode is the rigid-path rocking, one mode only, and
    /// the rigid-path ZV leaves V = |cos(π f_c/(2 f_r))| (closed form, ζ = 0), which for
    /// |f_c/f_r − 1| ≤ 1e-3 is at most (π/2) · 1e-3.
    #[test]
    fn heavy_stiff_cable_gives_the_rigid_path_rocking_and_zv_residual() {
        let mut raw = Scenario::default();
        raw.cable.span = Some(137.0);
        raw.cable.sag = Some(2.5);
        raw.cable.length = None;
        raw.cable.mass_per_length = Some(3000.0);
        raw.cable.axial_stiffness = Some(1e12);
        raw.cable.segments = Some(60);
        let request = ModesRequest {
            along_span: Some(5),
            count: 8,
            ..ModesRequest::default()
        };
        let study = coupled_modes_for_scenario(&raw, &request).unwrap();
        let f_r = study.rocking_rigid_path_hz;
        let checks = rigid_path_check(&study, 0.0, 0.05).unwrap();
        assert_eq!(checks.len(), 5);
        for c in &checks {
            let f_c = c.robot_mode.frequency_hz;
            assert!(
                (f_c / f_r - 1.0).abs() < 1e-3,
                "x {}: f_c {f_c} f_r {f_r}",
                c.x_m
            );
            assert!(c.robot_mode.robot_share > 0.99, "{c:?}");
            assert!(c.robot_mode.rocking_share > 0.99, "{c:?}");
            assert!(!c.multi_mode(), "{c:?}");
            let v = c.robot_mode.residual[0];
            assert!((v - zv_closed_form(f_c, f_r)).abs() < 1e-12, "{v}");
            assert!(v < 0.5 * PI * 1e-3, "{v}");
        }
    }
}
