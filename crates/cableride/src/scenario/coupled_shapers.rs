//! The shapers compared on the coupled ride (physics.md §18): the rigid-path designs and the
//! coupling-aware ones, as commands for a scenario's ride. Used by the example
//! `coupled_shapers` (the table of §18) and by `cableride reproduce`'s
//! `coupled-shaper-residuals`; running them is [`ResolvedScenario::simulate_command`].
//!
//! **Rigid path.** ZV, ZVD and EI (`shaper.v_tol`) at the scenario's shaper mode (default: the
//! rigid-path rocking frequency f_r and `robot.damping_ratio`).
//!
//! **Coupling-aware.** f_c is the coupled in-plane robot mode (the mode with the robot's
//! largest energy share, §17) of the robot standing where the move starts and where it ends,
//! from [`coupled_modes_for_scenario`] at [`DESIGN_MODES_SEGMENTS`] segments; at a support the
//! cable holds the pivot still and f_c is f_r. A second mode that holds more than
//! [`SECOND_ROCKING_SHARE`] of a pure rocking there gets a ZV of its own. The shapers: ZV at
//! f_c(end); the scheduled ZV (each acceleration step of the first half of the move shaped at
//! f_c(start), each of the second half at f_c(end), [`Command::shaped_scheduled`]); and the
//! scheduled two-mode ZV, ZV(f_c) ⊗ ZV(f₂) scheduled the same way (ZV(f_c) where no second
//! mode holds enough rocking). All at the shaper mode's damping ratio.
//!
//! **Window.** Where a second mode shares the rocking the residual beats with the period
//! 1/|f_c − f₂| (physics.md §18), so the ride's residual window is widened to cover one beat
//! and [`BEAT_MARGIN_PERIODS`] more ([`beat_window_periods`]); the commands are to be run on
//! [`CoupledShaperCommands::scenario`], which has it.

use super::coupled::MIN_COUPLED_WINDOW_PERIODS;
use super::modes::{ModesRequest, coupled_modes_for_scenario};
use super::{ResolvedScenario, Scenario};
use crate::error::Error;
use cableride_shaping::{Command, Mode, Shaper};

/// A second mode holding more than this share of a pure rocking gets its own ZV.
pub const SECOND_ROCKING_SHARE: f64 = 0.02;
/// Segments of the lumped cable whose coupled modes give the design frequencies.
pub const DESIGN_MODES_SEGMENTS: usize = 400;
/// Coupled modes computed at each design position.
const DESIGN_MODES_COUNT: usize = 12;
/// Rigid-path periods the residual window covers beyond one beat of two modes.
pub const BEAT_MARGIN_PERIODS: f64 = 1.5;

/// The residual window, in periods of `f_r` (Hz), that covers one beat of modes at `f_c` and
/// `f2` (Hz) and [`BEAT_MARGIN_PERIODS`] more, at least [`MIN_COUPLED_WINDOW_PERIODS`], rounded
/// up to whole periods.
pub fn beat_window_periods(f_r: f64, f_c: f64, f2: f64) -> f64 {
    (BEAT_MARGIN_PERIODS + f_r / (f_c - f2).abs())
        .max(MIN_COUPLED_WINDOW_PERIODS)
        .ceil()
}

/// One of the compared shapers (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoupledShaper {
    /// The unshaped command.
    Unshaped,
    /// ZV at the rigid-path design mode.
    ZvRigidPath,
    /// ZVD at the rigid-path design mode.
    ZvdRigidPath,
    /// EI (`shaper.v_tol`) at the rigid-path design mode.
    EiRigidPath,
    /// ZV at the coupled robot mode where the move ends, f_c(end).
    ZvCoupledEnd,
    /// ZV scheduled: f_c(start) for the first half of the move's steps, f_c(end) after.
    ScheduledZv,
    /// ZV(f_c) ⊗ ZV(f₂) scheduled as [`CoupledShaper::ScheduledZv`].
    ScheduledTwoMode,
}

impl CoupledShaper {
    /// Every shaper, in the order of the table and the figure.
    pub const ALL: [CoupledShaper; 7] = [
        CoupledShaper::Unshaped,
        CoupledShaper::ZvRigidPath,
        CoupledShaper::ZvdRigidPath,
        CoupledShaper::EiRigidPath,
        CoupledShaper::ZvCoupledEnd,
        CoupledShaper::ScheduledZv,
        CoupledShaper::ScheduledTwoMode,
    ];

    /// A short name: `unshaped`, `ZV f_r`, `ZVD f_r`, `EI f_r`, `ZV f_c`, `scheduled ZV f_c`,
    /// `scheduled ZV f_c ⊗ ZV f₂`.
    pub fn label(self) -> &'static str {
        match self {
            CoupledShaper::Unshaped => "unshaped",
            CoupledShaper::ZvRigidPath => "ZV f_r",
            CoupledShaper::ZvdRigidPath => "ZVD f_r",
            CoupledShaper::EiRigidPath => "EI f_r",
            CoupledShaper::ZvCoupledEnd => "ZV f_c",
            CoupledShaper::ScheduledZv => "scheduled ZV f_c",
            CoupledShaper::ScheduledTwoMode => "scheduled ZV f_c ⊗ ZV f₂",
        }
    }

    /// Designed from the coupled modes (not at the rigid-path frequency).
    pub fn coupling_aware(self) -> bool {
        matches!(
            self,
            CoupledShaper::ZvCoupledEnd
                | CoupledShaper::ScheduledZv
                | CoupledShaper::ScheduledTwoMode
        )
    }
}

/// The design frequencies of the shapers, Hz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignFrequencies {
    /// The rigid-path design mode (frequency and damping ratio).
    pub rigid_path: Mode,
    /// f_c where the move starts.
    pub coupled_start_hz: f64,
    /// f_c where the move ends.
    pub coupled_end_hz: f64,
    /// f₂ where the move starts, if a second mode holds more than [`SECOND_ROCKING_SHARE`]
    /// of the rocking there.
    pub second_start_hz: Option<f64>,
    /// f₂ where the move ends, likewise.
    pub second_end_hz: Option<f64>,
}

/// The compared shapers' commands for one scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledShaperCommands {
    /// The scenario to run them on: the given one, its residual window widened to
    /// [`CoupledShaperCommands::window_periods`].
    pub scenario: ResolvedScenario,
    /// `solver.residual_window_periods` of [`CoupledShaperCommands::scenario`]: the given one,
    /// or [`beat_window_periods`] at the move's end if larger.
    pub window_periods: f64,
    /// The design frequencies.
    pub design: DesignFrequencies,
    /// Horizontal positions where the move starts and ends, m from the left support.
    pub start_x_m: f64,
    /// See [`CoupledShaperCommands::start_x_m`].
    pub end_x_m: f64,
    /// Each shaper's command (absolute time), in [`CoupledShaper::ALL`]'s order.
    pub commands: Vec<(CoupledShaper, Command)>,
}

/// The robot mode's frequency at horizontal position `x` (m), and the second mode's if it holds
/// more than [`SECOND_ROCKING_SHARE`] of the rocking; f_r at a support (module docs).
/// `modes_raw` is a scenario that `coupled_modes_for_scenario` accepts.
fn design_at(
    modes_raw: &Scenario,
    x: f64,
    span: f64,
    f_r: f64,
) -> Result<(f64, Option<f64>), Error> {
    if x <= 1e-9 * span || x >= span * (1.0 - 1e-9) {
        return Ok((f_r, None));
    }
    let mut m = modes_raw.clone();
    m.cable.segments = Some(DESIGN_MODES_SEGMENTS);
    let study = coupled_modes_for_scenario(
        &m,
        &ModesRequest {
            at_x: Some(x),
            count: DESIGN_MODES_COUNT,
            ..ModesRequest::default()
        },
    )?;
    // A request for ≥ 1 modes returns them or an error; no modes would leave f_r.
    let modes = study
        .positions
        .first()
        .map(|p| p.modes.in_plane.as_slice())
        .unwrap_or_default();
    let Some(robot) = modes
        .iter()
        .max_by(|a, b| a.robot_energy_fraction.total_cmp(&b.robot_energy_fraction))
    else {
        return Ok((f_r, None));
    };
    let second = modes
        .iter()
        .filter(|k| k.frequency_hz != robot.frequency_hz)
        .max_by(|a, b| a.rocking_share.total_cmp(&b.rocking_share))
        .filter(|k| k.rocking_share > SECOND_ROCKING_SHARE)
        .map(|k| k.frequency_hz);
    Ok((robot.frequency_hz, second))
}

/// The commands of every [`CoupledShaper`] for the ride of `raw`, and the scenario to run
/// them on (module docs). The design frequencies come from the coupled modes of `raw`'s robot
/// on its conductor whatever `cable.model` says.
///
/// # Errors
/// [`Scenario::resolve`]'s, the coupled modes' errors (named by key path), or a shaper that
/// cannot be built.
pub fn coupled_shaper_commands(raw: &Scenario) -> Result<CoupledShaperCommands, Error> {
    let resolved = raw.resolve()?;
    let mode = resolved.shaper_mode;
    let f_r = mode.frequency_hz();
    let zv = |f: f64| Mode::new(f, mode.damping()).map(Shaper::zv);
    let span = resolved.cable.span_m;
    let start_x = resolved.path.world_point(resolved.start).x;
    let end_x = resolved
        .path
        .world_point(resolved.start + resolved.filled.command.distance)
        .x;
    // The modes read the conductor whatever the model; the coupled ride's segments are not
    // theirs.
    let mut modes_raw = raw.clone();
    modes_raw.cable.model = super::CableModel::Rigid;
    modes_raw.cable.segments = None;
    modes_raw.cable.damping_ratio = None;
    let (fc_start, second_start) = design_at(&modes_raw, start_x, span, f_r)?;
    let (fc_end, second_end) = design_at(&modes_raw, end_x, span, f_r)?;
    let command = &resolved.command;
    let first = command.steps().first().map_or(0.0, |s| s.time_s);
    let t_half = 0.5 * (first + command.end_time());
    let (zv_start, zv_end) = (zv(fc_start)?, zv(fc_end)?);
    let two_mode = |f: f64, second: Option<f64>| -> Result<Shaper, Error> {
        let a = zv(f)?;
        Ok(match second {
            Some(f2) => a.convolve(&zv(f2)?),
            None => a,
        })
    };
    let (two_start, two_end) = (
        two_mode(fc_start, second_start)?,
        two_mode(fc_end, second_end)?,
    );
    let pick = |start: &Shaper, end: &Shaper, t: f64| {
        if t < t_half {
            start.clone()
        } else {
            end.clone()
        }
    };
    let v_tol = resolved.filled.shaper.v_tol;
    let commands = vec![
        (CoupledShaper::Unshaped, command.clone()),
        (
            CoupledShaper::ZvRigidPath,
            command.shaped(&Shaper::zv(mode)),
        ),
        (
            CoupledShaper::ZvdRigidPath,
            command.shaped(&Shaper::zvd(mode)),
        ),
        (
            CoupledShaper::EiRigidPath,
            command.shaped(&super::design_shaper(
                cableride_shaping::ShaperKind::Ei,
                mode,
                v_tol,
            )?),
        ),
        (CoupledShaper::ZvCoupledEnd, command.shaped(&zv_end)),
        (
            CoupledShaper::ScheduledZv,
            command.shaped_scheduled(|s| pick(&zv_start, &zv_end, s.time_s))?,
        ),
        (
            CoupledShaper::ScheduledTwoMode,
            command.shaped_scheduled(|s| pick(&two_start, &two_end, s.time_s))?,
        ),
    ];
    let given = raw.solver.residual_window_periods;
    let window_periods =
        second_end.map_or(given, |f2| beat_window_periods(f_r, fc_end, f2).max(given));
    let scenario = if window_periods == given {
        resolved
    } else {
        let mut widened = raw.clone();
        widened.solver.residual_window_periods = window_periods;
        widened.resolve()?
    };
    Ok(CoupledShaperCommands {
        scenario,
        window_periods,
        design: DesignFrequencies {
            rigid_path: mode,
            coupled_start_hz: fc_start,
            coupled_end_hz: fc_end,
            second_start_hz: second_start,
            second_end_hz: second_end,
        },
        start_x_m: start_x,
        end_x_m: end_x,
        commands,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Table 7 ride on the rod, coupled, ending at the far clamp: there the cable holds the
    /// pivot still, so f_c(end) is the rigid-path f_r and the ZV at f_c(end) is the rigid-path
    /// ZV, command for command; every shaped command still travels the 3 m (exact distance,
    /// [`Command::shaped_scheduled`]); the start lies inside the span, so f_c(start) comes from
    /// the coupled modes: not f_r, but near it (1e-3 relative: the rod is stiff and light
    /// beside the robot, and the start is 3 m from the clamp).
    #[test]
    fn at_the_clamp_the_coupled_design_is_the_rigid_path_one() {
        let mut raw = Scenario::default();
        raw.set("cable.model", "coupled").unwrap();
        raw.set("cable.segments", "100").unwrap();
        let set = coupled_shaper_commands(&raw).unwrap();
        let robot = set.scenario.robot;
        let f_r = robot.natural_frequency_hz(robot.l_act);
        assert_eq!(set.design.coupled_end_hz, f_r);
        assert_eq!(set.design.second_end_hz, None);
        // No second mode: the window is the given one.
        assert_eq!(set.window_periods, raw.solver.residual_window_periods);
        let start = set.design.coupled_start_hz;
        assert!(
            start != f_r && (start / f_r - 1.0).abs() < 1e-3,
            "{start} vs {f_r}"
        );
        let kinds: Vec<CoupledShaper> = set.commands.iter().map(|(k, _)| *k).collect();
        assert_eq!(kinds, CoupledShaper::ALL);
        let command = |kind| &set.commands.iter().find(|(k, _)| *k == kind).unwrap().1;
        assert_eq!(
            command(CoupledShaper::ZvCoupledEnd),
            command(CoupledShaper::ZvRigidPath)
        );
        for (kind, c) in &set.commands {
            let travelled = c.position(c.end_time());
            assert!((travelled - 3.0).abs() < 1e-12, "{kind:?}: {travelled} m");
        }
    }

    /// The window covers one beat and 1.5 periods: physics.md §18's 55 periods for the
    /// ASTER570 300 m mid-span pair (f_r 0.47471, 0.47635 / 0.46746 Hz: 1.5 + 53.4 → 55), and
    /// never less than the coupled ride's shortest window.
    #[test]
    fn the_window_covers_one_beat() {
        assert_eq!(beat_window_periods(0.47471, 0.47635, 0.46746), 55.0);
        assert_eq!(
            beat_window_periods(0.47471, 0.47635, 0.2),
            MIN_COUPLED_WINDOW_PERIODS
        );
    }
}
