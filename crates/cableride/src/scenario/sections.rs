//! The raw scenario: six serde sections, every key optional (defaults: the thesis's Table 7
//! ride), unknown keys rejected. `[robot]` is [`RobotParameters`] itself.

use crate::error::Error;
use crate::robot::{Direction, RobotParameters};
use cableride_shaping::ShaperKind;
use serde::{Deserialize, Serialize};

/// Thesis Table 7 cable: arc length, m (defined in [`crate::reference`]).
pub use crate::reference::TABLE7_CABLE_LENGTH;
/// Thesis Table 7 cable: mid-span sag, m (defined in [`crate::reference`]).
pub use crate::reference::TABLE7_CABLE_SAG;

/// The path's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CableKind {
    /// Inextensible catenary from two of span / length / sag.
    #[default]
    Catenary,
    /// Straight line of `length` (default 274 m) at `slope_deg`.
    Straight,
}

/// `[cable]`: the path. Give two of `span`, `length`, `sag` (m); missing ones are taken from
/// Table 7 (length 274 m, sag 9.7 m), sag first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct CableSection {
    /// `catenary` or `straight`.
    pub kind: CableKind,
    /// Horizontal span, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub span: Option<f64>,
    /// Arc length, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// Sag, m (mid-span for a level span; largest chord-to-cable distance if inclined).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sag: Option<f64>,
    /// Height of the right support above the left one, m (catenary only).
    pub height_difference: f64,
    /// Slope of a straight path, degrees (positive uphill toward increasing arc length).
    pub slope_deg: f64,
    /// How the cable carries the robot: `rigid` (default: the pivot follows the unloaded
    /// catenary) or `loaded` (quasi-static: the pivot follows the elastic catenary deflected
    /// by the robot's weight where it stands, physics.md §13).
    #[serde(skip_serializing_if = "CableModel::is_rigid")]
    pub model: CableModel,
    /// Conductor preset of the elastic cable (`loaded`): `rod` (the thesis's Table 1 steel
    /// rod, the default), `table4` (its r = 0.05 m rod), `aster570`, `drake`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub conductor: Option<String>,
    /// Mass per length μ of the elastic cable, kg/m (`loaded`; replaces the preset's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass_per_length: Option<f64>,
    /// Axial stiffness EA of the elastic cable, N (`loaded`; replaces the preset's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axial_stiffness: Option<f64>,
    /// Segments of the lumped-mass cable (`coupled`, default 100, and `cableride modes`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segments: Option<usize>,
    /// Damping ratio of the lumped-mass cable's first unloaded mode (`coupled`, in [0, 1),
    /// default 0), applied as mass-proportional damping.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
}

/// How the cable carries the robot (`cable.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CableModel {
    /// The unloaded catenary: the thesis's path (default).
    #[default]
    Rigid,
    /// The elastic catenary's locus of the robot's own loaded point (the moving kink).
    Loaded,
    /// Two-way dynamics: the robot rocking on the lumped-mass cable that it loads
    /// (physics.md §18).
    Coupled,
}

impl CableModel {
    /// True for the default (kept out of written scenarios).
    #[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes &T
    pub fn is_rigid(&self) -> bool {
        *self == Self::Rigid
    }

    /// The name as `cable.model` spells it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rigid => "rigid",
            Self::Loaded => "loaded",
            Self::Coupled => "coupled",
        }
    }
}

/// Where the ride happens on the cable (see [`Placement`](crate::robot::Placement)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum PlacementKind {
    /// End at the support travelled toward (default; the thesis's acrobatic case).
    #[default]
    EndAtFarSupport,
    /// Start at `command.start_arc_length` from the left support.
    StartArcLength,
    /// Centred on mid-span.
    MidSpan,
}

/// `[command]`: the riding-phase bang-coast-bang move.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CommandSection {
    /// Move distance along the cable, m.
    pub distance: f64,
    /// m/s.
    pub max_velocity: f64,
    /// m/s².
    pub max_acceleration: f64,
    /// `end_at_far_support`, `start_arc_length` or `mid_span`.
    pub placement: PlacementKind,
    /// Start arc length from the left support, m (for `placement = "start_arc_length"`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start_arc_length: Option<f64>,
    /// `forward` (toward the right support) or `backward`.
    pub direction: Direction,
    /// Time the ride starts, s (5 s in the thesis's Table 8 transition study).
    pub start_time: f64,
}

impl Default for CommandSection {
    fn default() -> Self {
        Self {
            distance: 3.0,
            max_velocity: 0.3,
            max_acceleration: 1.0,
            placement: PlacementKind::EndAtFarSupport,
            start_arc_length: None,
            direction: Direction::Forward,
            start_time: 0.0,
        }
    }
}

/// `[counterweight]`: the transition (counterweight moves rearward from `initial_l_act` to
/// `robot.l_act`) and lowering (from `robot.l_act` to `final_l_act`, `lowering_delay` after
/// the ride command ends) phases, each a bang-coast-bang move (thesis Table 8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CounterweightSection {
    /// Simulate the transition phase.
    pub transition: bool,
    /// Offset before the transition, m.
    pub initial_l_act: f64,
    /// Start of the transition, s.
    pub transition_start_time: f64,
    /// Actuator speed limit, m/s.
    pub max_velocity: f64,
    /// Actuator acceleration limit, m/s².
    pub max_acceleration: f64,
    /// Simulate the lowering phase.
    pub lowering: bool,
    /// Pause between the end of the ride command and the lowering, s.
    pub lowering_delay: f64,
    /// Offset after the lowering, m.
    pub final_l_act: f64,
    /// In the shaped run, shape the counterweight moves too: each with a `shaper.kind` shaper
    /// designed at the linearised frequency of the configuration it ends in (transition:
    /// `robot.l_act`; lowering: `final_l_act`).
    pub shaped: bool,
}

impl Default for CounterweightSection {
    fn default() -> Self {
        Self {
            transition: false,
            initial_l_act: 0.0,
            transition_start_time: 0.0,
            max_velocity: 0.35,
            max_acceleration: 1.0,
            lowering: false,
            lowering_delay: 1.0,
            final_l_act: 0.0,
            shaped: false,
        }
    }
}

/// `[shaper]`: the input shaper applied to the ride command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ShaperSection {
    /// `none`, a shaper name (see [`shaper_kind_names`]: zv, zvd, zvdd, zvddd, mzv, ei, ei2,
    /// ei3, umzv), `si` (designed for `band_hz`) or `custom` (`impulses` or `from_file`).
    pub kind: String,
    /// Design frequency, Hz (default: the robot's linearised frequency at `robot.l_act`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
    /// Design damping ratio (default: `robot.damping_ratio`), [0, 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<f64>,
    /// Vibration tolerance of EI-type and SI shapers, (0, 1).
    pub v_tol: f64,
    /// Also run the unshaped command for comparison.
    pub compare_unshaped: bool,
    /// Frequency band `[lo, hi]` of an `si` shaper, Hz (0 < lo < hi).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub band_hz: Option<[f64; 2]>,
    /// Impulses `[[t, A], …]` of a `custom` shaper: times in s, finite, the first at 0,
    /// non-decreasing; amplitudes summing to 1 within
    /// [`AMPLITUDE_SUM_TOLERANCE`](cableride_shaping::shaper::AMPLITUDE_SUM_TOLERANCE).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impulses: Option<Vec<[f64; 2]>>,
    /// The impulses of a `custom` shaper from a file: the JSON `cableride shaper … --json`
    /// writes (`{"impulses": [{"time_s": …, "amplitude": …}, …], …}`). A relative path in a
    /// scenario file is relative to that file's directory ([`Scenario::relative_to`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub from_file: Option<String>,
}

impl Default for ShaperSection {
    fn default() -> Self {
        Self {
            kind: "zv".into(),
            frequency_hz: None,
            damping: None,
            v_tol: 0.05,
            compare_unshaped: true,
            band_hz: None,
            impulses: None,
            from_file: None,
        }
    }
}

/// Integration method of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SolverMethod {
    /// Adaptive Dormand–Prince 5(4).
    Dp54,
    /// Dormand–Prince 5 on a fixed step.
    Dp54Fixed,
    /// Classical RK4 on a fixed step.
    Rk4,
    /// Adaptive Dormand–Prince 8(5,3) (DOP853), the default.
    #[default]
    Dop853,
    /// The linearised closed form (no integration; [`linear_residual`](crate::robot::linear::linear_residual)).
    Linear,
}

/// `[solver]`: integration settings and outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SolverSection {
    /// `dp54`, `dop853`, `dp54_fixed`, `rk4` or `linear`.
    pub method: SolverMethod,
    /// Relative tolerance (dp54), (0, 1).
    pub relative_tolerance: f64,
    /// Absolute tolerance (dp54), rad and rad/s.
    pub absolute_tolerance: f64,
    /// Step of the fixed-step methods, s.
    pub fixed_step: f64,
    /// Step budget.
    pub max_steps: u64,
    /// Residual window after the quiet time, in linearised periods (0: no window cross-check).
    pub residual_window_periods: f64,
    /// Sampling interval of the recorded time series, s (0 records nothing).
    pub sample_interval: f64,
}

impl Default for SolverSection {
    fn default() -> Self {
        Self {
            // DOP853 at 1e-9 keeps the Table 7 residual within ~2e-8° of a 1e-14 reference
            // with ~1100 evaluations (DP5 needs ~2800 for 2e-7°): docs/performance.md.
            method: SolverMethod::Dop853,
            relative_tolerance: 1e-9,
            absolute_tolerance: 1e-9,
            fixed_step: 0.005,
            max_steps: 1_000_000,
            residual_window_periods: 1.5,
            sample_interval: 0.0,
        }
    }
}

/// A raw scenario (module docs). `Default` is the thesis's Table 7 ride.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// `[cable]`.
    pub cable: CableSection,
    /// `[robot]`: the [`RobotParameters`] themselves (SI units; defaults Table 7).
    pub robot: RobotParameters,
    /// `[command]`.
    pub command: CommandSection,
    /// `[counterweight]`.
    pub counterweight: CounterweightSection,
    /// `[shaper]`.
    pub shaper: ShaperSection,
    /// `[solver]`.
    pub solver: SolverSection,
}

/// Shaper names accepted by `shaper.kind` besides `none` (those of [`ShaperKind`]).
pub fn shaper_kind_names() -> String {
    let mut names: Vec<&str> = ShaperKind::ALL
        .map(cableride_shaping::ShaperKind::name)
        .to_vec();
    names.extend(["si", "custom"]);
    names.join(", ")
}

/// `shaper.kind` parsed: no shaper, one of the shaping crate's kinds, SI or custom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaperChoice {
    /// `none`: the unshaped command only.
    None,
    /// A shaper of this kind.
    Shaper(ShaperKind),
    /// `si`: a specified-insensitivity shaper designed for `shaper.band_hz`.
    Si,
    /// `custom`: the impulses of `shaper.impulses` or `shaper.from_file`.
    Custom,
}

/// The name of a run's shaper: a standard kind, `si` or `custom`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaperName {
    /// A standard kind of the shaping crate.
    Standard(ShaperKind),
    /// A specified-insensitivity design (`shaper.kind = "si"`).
    Si,
    /// Impulses given by the user (`shaper.kind = "custom"`).
    Custom,
}

impl ShaperName {
    /// The name as `shaper.kind` spells it.
    pub fn name(self) -> &'static str {
        match self {
            ShaperName::Standard(kind) => kind.name(),
            ShaperName::Si => "si",
            ShaperName::Custom => "custom",
        }
    }
}

impl ShaperSection {
    /// `kind` parsed (ASCII case and surrounding blanks ignored; `um-zv` is `umzv`).
    ///
    /// # Errors
    /// [`Error::UnknownShaper`] naming the value and the accepted names.
    pub fn kind(&self) -> Result<ShaperChoice, Error> {
        let lower = self.kind.trim().to_ascii_lowercase();
        match lower.as_str() {
            "none" => return Ok(ShaperChoice::None),
            "si" => return Ok(ShaperChoice::Si),
            "custom" => return Ok(ShaperChoice::Custom),
            _ => {}
        }
        lower
            .parse::<ShaperKind>()
            .map(ShaperChoice::Shaper)
            .map_err(|_| Error::UnknownShaper {
                kind: lower,
                allowed: shaper_kind_names(),
            })
    }
}
