//! Flags and helpers shared by the `cable` subcommands: the conductor-and-load flags
//! ([`CaseArgs`], resolved by the library's [`Case::from_preset`]), the model flags
//! ([`ModelArgs`] → the library's `ResponseOptions`), and library errors reworded to name the
//! flags. Both `commands::cable` and `commands::cable_reference` use this module; neither
//! imports the other's internals.

use crate::args::flag_error;
use crate::output::table::{Table, json_number};
use cableride::ParameterError;
pub use cableride::cable::case::Case;
use cableride::cable::case::CaseOverrides;
use cableride::cable::lumped::CrossingSettings;
use cableride::cable::response::{
    ModalDetails, ModelResponse, ResponseDetails, ResponseOptions, respond,
};
use cableride::cable::two_spring::SegmentRule;
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// Conductor and load flags of the moving-load subcommands (`frequency`, `response`,
/// `compare`): the conductor ([`ConductorArgs`]) plus the ride (speed, start, distance,
/// damping). Start from `--preset` (default `table1`) and override any value.
#[derive(clap::Args, Debug, Clone)]
pub struct CaseArgs {
    /// The conductor and the load's mass.
    #[command(flatten)]
    pub conductor: ConductorArgs,
    /// Viscous damping ratio ζ in [0, 1) (two spring-mass: local ratio; beam/string: mode 1).
    #[arg(long)]
    pub damping_ratio: Option<f64>,
    /// Horizontal speed of the load, m/s.
    #[arg(long)]
    pub speed: Option<f64>,
    /// Start position from the left support, m.
    #[arg(long)]
    pub start_x: Option<f64>,
    /// Distance travelled toward the right support, m (default: up to the right support; the
    /// two spring-mass models stop one step short of it, where their springs are infinitely
    /// stiff).
    #[arg(long)]
    pub distance: Option<f64>,
}

/// Conductor and standing-load flags of the static subcommands (`static`, `modes`), which
/// have no ride: no speed, start, distance or damping flags (issue 14, item 5: a subcommand
/// shows only the flags that mean something there). Start from `--preset` and override.
#[derive(clap::Args, Debug, Clone)]
pub struct ConductorArgs {
    /// Named input set, e.g. table1, table2-set1 … table2-set7, table4 (thesis Tables 1, 2, 4),
    /// aster570, drake (real conductors); an unknown name lists them all. `--conductor NAME`
    /// is the same flag.
    #[arg(long, alias = "conductor", default_value = "table1")]
    pub preset: String,
    /// Horizontal span between the level supports, m.
    #[arg(long)]
    pub span: Option<f64>,
    /// Mid-span sag of the unloaded cable, m.
    #[arg(long)]
    pub sag: Option<f64>,
    /// Radius of a solid round conductor, m (sets area π r² and second moment π r⁴/4).
    #[arg(long, conflicts_with = "area")]
    pub radius: Option<f64>,
    /// Cross-sectional area, m² (second moment then A²/(4π) unless given).
    #[arg(long)]
    pub area: Option<f64>,
    /// Second moment of area for the beam model, m⁴.
    #[arg(long)]
    pub second_moment_of_area: Option<f64>,
    /// Young's modulus E, Pa.
    #[arg(long)]
    pub youngs_modulus: Option<f64>,
    /// Mass density ρ, kg/m³.
    #[arg(long, conflicts_with = "weight_density")]
    pub density: Option<f64>,
    /// Weight density γ = ρ g, N/m³ (the thesis's Table 4 gives 76980 N/m³).
    #[arg(long)]
    pub weight_density: Option<f64>,
    /// Mass per length μ, kg/m (sets the density to μ/A for the current area).
    #[arg(long, conflicts_with_all = ["density", "weight_density"])]
    pub mass_per_length: Option<f64>,
    /// Axial stiffness EA, N (sets Young's modulus to EA/A for the current area).
    #[arg(long, conflicts_with = "youngs_modulus")]
    pub axial_stiffness: Option<f64>,
    /// Load (robot) mass, kg.
    #[arg(long)]
    pub load_mass: Option<f64>,
    /// Gravitational acceleration, m/s².
    #[arg(long)]
    pub gravity: Option<f64>,
}

/// A library parameter error, with the library's field names mapped to this command's flags.
pub fn case_flag_error(mut e: ParameterError) -> anyhow::Error {
    // Library names that are not this command's flags.
    match e.name.as_str() {
        "mass_density" => e.name = "density".into(),
        "snapshot_interval" => e.name = "shape_interval".into(),
        _ => {}
    }
    flag_error(e)
}

/// A library error in this command's terms: parameter names become the flags that set them.
pub fn cable_error(e: cableride::Error) -> anyhow::Error {
    match e {
        cableride::Error::Parameter(p) => case_flag_error(p),
        cableride::Error::NoRoomForStep {
            start_x,
            span,
            step,
        } => anyhow::anyhow!(
            "--start-x = {} m leaves no room before the right support at {} m for a step of {} m",
            cableride::error::format_value(start_x),
            cableride::error::format_value(span),
            cableride::error::format_value(step)
        ),
        cableride::Error::StudyPoint {
            span,
            speed,
            source,
        } => cable_error(*source).context(format!("span {span} m, speed {speed} m/s")),
        other => other.into(),
    }
}

impl CaseArgs {
    /// The flags as library overrides of the preset.
    pub fn overrides(&self) -> CaseOverrides {
        CaseOverrides {
            damping_ratio: self.damping_ratio,
            speed: self.speed,
            start_x: self.start_x,
            distance: self.distance,
            ..self.conductor.overrides()
        }
    }

    /// Resolves the flags over the preset and validates them.
    pub fn resolve(&self) -> anyhow::Result<Case> {
        resolve_case(&self.conductor.preset, &self.overrides())
    }
}

/// [`Case::from_preset`] with errors in flag terms.
fn resolve_case(preset: &str, overrides: &CaseOverrides) -> anyhow::Result<Case> {
    Case::from_preset(preset, overrides).map_err(|e| match e {
        e @ cableride::Error::UnknownPreset { .. } => anyhow::anyhow!("--preset: {e}"),
        other => cable_error(other),
    })
}

impl ConductorArgs {
    /// The flags as library overrides of the preset (the ride's keep the preset's values).
    pub fn overrides(&self) -> CaseOverrides {
        CaseOverrides {
            span: self.span,
            sag: self.sag,
            radius: self.radius,
            area: self.area,
            second_moment_of_area: self.second_moment_of_area,
            youngs_modulus: self.youngs_modulus,
            mass_density: self.density,
            weight_density: self.weight_density,
            mass_per_length: self.mass_per_length,
            axial_stiffness: self.axial_stiffness,
            load_mass: self.load_mass,
            gravity: self.gravity,
            ..CaseOverrides::default()
        }
    }

    /// Resolves the flags over the preset and validates them.
    pub fn resolve(&self) -> anyhow::Result<Case> {
        resolve_case(&self.preset, &self.overrides())
    }
}

/// The moving-load response models.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResponseModel {
    /// Two spring-mass model, stiffness as published (thesis eqs. 6–16).
    TwoSpring,
    /// Two spring-mass model, chord geometry plus tension stiffness (physics.md §2).
    TwoSpringCorrected,
    /// Simply supported beam, corrected Fryba series (thesis eqs. 17–19 corrected).
    Beam,
    /// Thesis eq. 17 exactly as printed (not a deflection; for comparison only).
    BeamAsPublished,
    /// Taut string with the catenary's horizontal tension.
    String,
    /// Reference cable: geometrically nonlinear lumped-mass elastic cable carrying the robot
    /// as a moving mass (weight and inertia); `--segments`, `--max-step`, `--settle-time`.
    LumpedMass,
}

impl ResponseModel {
    /// The library's model.
    pub fn model(self) -> cableride::cable::ResponseModel {
        use cableride::cable::ResponseModel as M;
        match self {
            Self::TwoSpring => M::TwoSpring,
            Self::TwoSpringCorrected => M::TwoSpringCorrected,
            Self::Beam => M::Beam,
            Self::BeamAsPublished => M::BeamAsPublished,
            Self::String => M::String,
            Self::LumpedMass => M::LumpedMass,
        }
    }

    /// Name used in reports.
    pub fn name(self) -> &'static str {
        self.model().name()
    }
}

/// Where each two spring-mass step takes its stiffness.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum RuleArg {
    /// End of the step (thesis Fig. 24).
    End,
    /// Start of the step.
    Start,
    /// Middle of the step (second order in the step).
    Midpoint,
}

/// Model-numerics flags shared by `response` and `compare`.
#[derive(clap::Args, Debug, Clone)]
pub struct ModelArgs {
    /// Two spring-mass: step d, m (thesis: 0.001 m).
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// Two spring-mass: where each step's stiffness is taken.
    #[arg(long, value_enum, default_value_t = RuleArg::End)]
    pub segment_rule: RuleArg,
    /// Two spring-mass: integrate the continuous time-varying ODE (RK4) instead of stepping.
    #[arg(long)]
    pub continuous: bool,
    /// Beam/string: number of modes.
    #[arg(long, default_value_t = 50)]
    pub modes: usize,
    /// Beam/string: output samples over the ride.
    #[arg(long, default_value_t = 2001)]
    pub points: usize,
    /// Beam/string: include the load's inertia (moving mass; RK4, slower).
    #[arg(long)]
    pub moving_mass: bool,
    /// Lumped-mass: number of cable segments.
    #[arg(long, default_value_t = 200)]
    pub segments: usize,
    /// Lumped-mass: largest time step, s.
    #[arg(long, default_value_t = 0.02)]
    pub max_step: f64,
    /// Lumped-mass: free vibration simulated after the ride, s (for the residual amplitude).
    #[arg(long, default_value_t = 10.0)]
    pub settle_time: f64,
    /// Lumped-mass: write the cable shape over time (time_s, node, x_m, y_m) as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub shapes_out: Option<PathBuf>,
    /// Lumped-mass: interval between the shapes written by --shapes-out, s.
    #[arg(long, default_value_t = 1.0)]
    pub shape_interval: f64,
}

impl ModelArgs {
    /// The flags as library options.
    pub fn options(&self) -> ResponseOptions {
        ResponseOptions {
            step: self.step,
            segment_rule: match self.segment_rule {
                RuleArg::End => SegmentRule::AtSegmentEnd,
                RuleArg::Start => SegmentRule::AtSegmentStart,
                RuleArg::Midpoint => SegmentRule::AtMidpoint,
            },
            continuous: self.continuous,
            modes: self.modes,
            points: self.points,
            moving_mass: self.moving_mass,
            lumped: CrossingSettings {
                segments: self.segments,
                max_step: self.max_step,
                settle_time: self.settle_time,
                snapshot_interval: self.shapes_out.is_some().then_some(self.shape_interval),
            },
        }
    }
}

fn modal_details(d: &ModalDetails, details: &mut Map<String, Value>) {
    details.insert("modes".into(), json!(d.modes));
    details.insert(
        "truncation_change_m".into(),
        json_number(d.truncation_change),
    );
    details.insert(
        "residual_reference_x_m".into(),
        json_number(d.residual_reference_x),
    );
    details.insert(
        "residual_mode1_amplitude_m".into(),
        json_number(d.residual_mode1_amplitude),
    );
    details.insert("left_span".into(), json!(d.left_span));
}

/// A model's own numbers for the JSON report (keys carry units).
pub fn details_json(details: &ResponseDetails) -> Map<String, Value> {
    let mut m = Map::new();
    match details {
        ResponseDetails::TwoSpring(d) => {
            m.insert("segments".into(), json!(d.segments));
            m.insert(
                "max_dynamic_offset_m".into(),
                json_number(d.max_dynamic_offset),
            );
            m.insert(
                "final_static_deflection_m".into(),
                json_number(d.final_static_deflection),
            );
            m.insert(
                "midspan_frequency_hz".into(),
                json_number(d.midspan_frequency_hz),
            );
        }
        ResponseDetails::Beam(d) => {
            m.insert(
                "fundamental_frequency_hz".into(),
                json_number(d.fundamental_frequency_hz),
            );
            m.insert(
                "speed_parameter_alpha".into(),
                json_number(d.speed_parameter_alpha),
            );
            m.insert(
                "static_midspan_deflection_m".into(),
                json_number(d.static_midspan_deflection),
            );
            modal_details(&d.modal, &mut m);
        }
        ResponseDetails::BeamAsPublished { modes } => {
            m.insert("modes".into(), json!(modes));
            m.insert(
                "note".into(),
                json!("thesis eq. 17 as printed: no modal denominator, grows with --modes"),
            );
        }
        ResponseDetails::String(d) => {
            m.insert("tension_n".into(), json_number(d.tension));
            m.insert("wave_speed_m_per_s".into(), json_number(d.wave_speed));
            m.insert(
                "fundamental_frequency_hz".into(),
                json_number(d.fundamental_frequency_hz),
            );
            modal_details(&d.modal, &mut m);
        }
        ResponseDetails::LumpedMass(d) => {
            m.insert("segments".into(), json!(d.settings.segments));
            m.insert("max_step_s".into(), json!(d.settings.max_step));
            m.insert("settle_time_s".into(), json!(d.settings.settle_time));
            m.insert("steps".into(), json!(d.steps));
            m.insert("newton_iterations".into(), json!(d.newton_iterations));
            m.insert(
                "final_static_deflection_m".into(),
                json_number(d.final_static_deflection),
            );
            m.insert(
                "fundamental_frequency_hz".into(),
                json_number(d.fundamental_frequency_hz),
            );
            m.insert(
                "irvine_lambda_squared".into(),
                json_number(d.irvine_lambda_squared),
            );
            m.insert(
                "segment_rest_length_m".into(),
                json_number(d.segment_rest_length),
            );
            m.insert(
                "node_passing_frequency_hz".into(),
                json_number(d.node_passing_frequency_hz),
            );
            // Where residual_amplitude_m is measured (issue 14, item 8): under the load's
            // final position, or the node nearest mid-span when the ride ended at the support.
            m.insert(
                "residual_reference_x_m".into(),
                json_number(d.residual_reference_x),
            );
            m.insert("left_span".into(), json!(d.left_span));
        }
    }
    m
}

/// Writes a lumped-mass run's cable shapes (time_s, node, x_m, y_m) as CSV.
pub fn write_shapes(details: &ResponseDetails, path: &std::path::Path) -> anyhow::Result<()> {
    let ResponseDetails::LumpedMass(d) = details else {
        return Ok(());
    };
    let rows = d.snapshots.iter().map(|s| s.positions.len()).sum();
    let (mut t, mut node, mut x, mut y) = (
        Vec::with_capacity(rows),
        Vec::with_capacity(rows),
        Vec::with_capacity(rows),
        Vec::with_capacity(rows),
    );
    for snap in &d.snapshots {
        for (i, p) in snap.positions.iter().enumerate() {
            t.push(snap.time);
            node.push(i as f64);
            x.push(p[0]);
            y.push(p[1]);
        }
    }
    Table::new()
        .with_f64("time_s", "s", t)
        .with_f64("node", "", node)
        .with_f64("x_m", "m", x)
        .with_f64("y_m", "m", y)
        .write_csv(path)
}

/// Runs one response model on a case (the library's [`respond`], errors in flag terms; the
/// lumped-mass shapes written when `--shapes-out` is given).
pub fn run_model(
    model: ResponseModel,
    case: &Case,
    opts: &ModelArgs,
) -> anyhow::Result<ModelResponse> {
    let r = respond(model.model(), case, &opts.options()).map_err(cable_error)?;
    if let Some(path) = &opts.shapes_out {
        write_shapes(&r.details, path)?;
    }
    Ok(r)
}
