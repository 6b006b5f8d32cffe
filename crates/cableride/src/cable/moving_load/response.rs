//! One moving-load response API for every model: [`respond`] runs a [`ResponseModel`] on a
//! [`Case`] with [`ResponseOptions`] and returns a [`ModelResponse`]: the deflection under the
//! load, the residual vibration after the ride, and the model's own numbers as a typed
//! [`ResponseDetails`].
//!
//! [`ResponseModel::ALL`] is the registry: a new model is one variant, one arm in [`respond`]
//! and one details struct. Rules every caller used to repeat live here:
//!
//! - a ride to the support (no distance given) of a two spring-mass model stops one step short
//!   of it, where its springs are infinitely stiff ([`Case::two_spring_load`]);
//! - the two spring-mass "dynamic offset" is the largest |y − m g / K(x)| over the ride: the
//!   vibration about the moving static equilibrium;
//! - the lumped-mass cable gets modal damping α = 2ζω₁ and its trajectory is trimmed to the
//!   ride ([`crate::cable::lumped::crossing`]).
//!
//! ```
//! use cableride::cable::case::{Case, CaseOverrides};
//! use cableride::cable::response::{ResponseModel, ResponseOptions, respond};
//! let case = Case::from_preset("table1", &CaseOverrides::default()).unwrap();
//! let beam = respond(ResponseModel::Beam, &case, &ResponseOptions::default()).unwrap();
//! assert!(beam.trajectory.max_deflection_down() > 0.0);
//! ```

use crate::cable::beam::{BeamModel, beam_as_published_eq17};
use crate::cable::case::Case;
use crate::cable::compare::LoadTrajectory;
/// Numbers of a lumped-mass crossing (defined with the crossing).
pub use crate::cable::lumped::crossing::LumpedDetails;
use crate::cable::lumped::crossing::{CrossingSettings, simulate_crossing};
use crate::cable::modal::{ModalOptions, ModalResponse};
use crate::cable::taut_string::StringModel;
use crate::cable::two_spring::{SegmentRule, SteppingOptions, StiffnessModel, TwoSpringModel};
use crate::error::Result;
use std::f64::consts::PI;

/// The moving-load response models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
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
    /// as a moving mass (weight and inertia).
    LumpedMass,
}

impl ResponseModel {
    /// Every model, in a fixed order (the registry).
    pub const ALL: [Self; 6] = [
        Self::TwoSpring,
        Self::TwoSpringCorrected,
        Self::Beam,
        Self::BeamAsPublished,
        Self::String,
        Self::LumpedMass,
    ];

    /// Name used in reports and on the command line.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::TwoSpring => "two-spring",
            Self::TwoSpringCorrected => "two-spring-corrected",
            Self::Beam => "beam",
            Self::BeamAsPublished => "beam-as-published",
            Self::String => "string",
            Self::LumpedMass => "lumped-mass",
        }
    }

    /// The model named `name` (see [`ResponseModel::name`]).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// True for the two spring-mass variants.
    #[must_use]
    pub fn is_two_spring(self) -> bool {
        matches!(self, Self::TwoSpring | Self::TwoSpringCorrected)
    }
}

/// Numerics of every model; each model reads its own fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseOptions {
    /// Two spring-mass: step d, m (thesis: 0.001 m); also the continuous model's output step.
    pub step: f64,
    /// Two spring-mass: where each step's stiffness is taken.
    pub segment_rule: SegmentRule,
    /// Two spring-mass: integrate the continuous time-varying ODE (RK4) instead of stepping.
    pub continuous: bool,
    /// Beam/string (and eq. 17 as published): number of modes.
    pub modes: usize,
    /// Beam/string: output samples over the ride.
    pub points: usize,
    /// Beam/string: include the load's inertia (moving mass).
    pub moving_mass: bool,
    /// Lumped mass: segments, time step, settle time and snapshots.
    pub lumped: CrossingSettings,
}

impl Default for ResponseOptions {
    fn default() -> Self {
        Self {
            step: 1e-3,
            segment_rule: SegmentRule::AtSegmentEnd,
            continuous: false,
            modes: 50,
            points: 2001,
            moving_mass: false,
            lumped: CrossingSettings::default(),
        }
    }
}

/// Numbers of a two spring-mass response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoSpringDetails {
    /// Steps (segments) of the ride.
    pub segments: usize,
    /// Largest |y − m g / K(x)| over the ride, m: the vibration about the moving equilibrium.
    pub max_dynamic_offset: f64,
    /// Static deflection at the end point, m.
    pub final_static_deflection: f64,
    /// ω(L/2)/2π, Hz.
    pub midspan_frequency_hz: f64,
}

/// Numbers shared by the modal (beam and string) responses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalDetails {
    /// Number of modes used.
    pub modes: usize,
    /// Convergence check: max |w_N − w_⌈N/2⌉| under the load, m.
    pub truncation_change: f64,
    /// Where the residual vibration is measured, m.
    pub residual_reference_x: f64,
    /// Residual semi-amplitude of mode 1, m.
    pub residual_mode1_amplitude: f64,
    /// True if the ride ended at the right support.
    pub left_span: bool,
}

impl ModalDetails {
    fn of(r: &ModalResponse) -> Self {
        Self {
            modes: r.modes,
            truncation_change: r.truncation_change,
            residual_reference_x: r.residual_reference_x,
            residual_mode1_amplitude: r.residual_mode_amplitudes[0],
            left_span: r.left_span,
        }
    }
}

/// Numbers of a beam response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamDetails {
    /// f₁, Hz.
    pub fundamental_frequency_hz: f64,
    /// Speed parameter α = πv/(l ω₁).
    pub speed_parameter_alpha: f64,
    /// P l³/(48 EI), m.
    pub static_midspan_deflection: f64,
    /// Modal numbers.
    pub modal: ModalDetails,
}

/// Numbers of a taut-string response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StringDetails {
    /// Tension T, N.
    pub tension: f64,
    /// Wave speed √(T/μ), m/s.
    pub wave_speed: f64,
    /// f₁ = c/(2l), Hz.
    pub fundamental_frequency_hz: f64,
    /// Modal numbers.
    pub modal: ModalDetails,
}

/// Each model's own numbers.
#[derive(Debug, Clone, PartialEq)]
pub enum ResponseDetails {
    /// Two spring-mass (either stiffness).
    TwoSpring(TwoSpringDetails),
    /// Beam.
    Beam(BeamDetails),
    /// Eq. 17 as published, with its number of modes.
    BeamAsPublished {
        /// Number of modes summed.
        modes: usize,
    },
    /// Taut string.
    String(StringDetails),
    /// Lumped-mass cable.
    LumpedMass(LumpedDetails),
}

/// One model's response to one case.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelResponse {
    /// The model.
    pub model: ResponseModel,
    /// Deflection under the load over the ride.
    pub trajectory: LoadTrajectory,
    /// Residual semi-amplitude after the ride, m (NaN if the model has none).
    pub residual_amplitude: f64,
    /// The model's own numbers.
    pub details: ResponseDetails,
}

impl ModelResponse {
    /// Fundamental frequency the model reports, Hz (beam, string, lumped mass; NaN otherwise).
    #[must_use]
    pub fn fundamental_frequency_hz(&self) -> f64 {
        match &self.details {
            ResponseDetails::Beam(d) => d.fundamental_frequency_hz,
            ResponseDetails::String(d) => d.fundamental_frequency_hz,
            ResponseDetails::LumpedMass(d) => d.fundamental_frequency_hz,
            _ => f64::NAN,
        }
    }
}

/// Runs `model` on `case` (module docs).
///
/// # Errors
/// [`crate::Error::Parameter`] naming the input outside its domain (library names, e.g. `step`,
/// `modes`, `mass_density`), [`crate::Error::NoRoomForStep`], or a model's solver error.
pub fn respond(
    model: ResponseModel,
    case: &Case,
    options: &ResponseOptions,
) -> Result<ModelResponse> {
    // The two spring-mass step: from a micrometre to a tenth of the span (the thesis's
    // 1 mm); 1e-300 m and 1e308 m gave errors naming --distance and --start-x.
    let span = case.conductor.span;
    let step = crate::error::require_in_range("step", options.step, "m", (1e-6, span / 10.0))?;
    let load = if model.is_two_spring() {
        case.two_spring_load(step)?
    } else {
        case.load
    };
    let modal = ModalOptions {
        modes: options.modes,
        points: options.points,
        moving_mass: options.moving_mass,
        ..ModalOptions::default()
    };
    let (trajectory, residual_amplitude, details) = match model {
        ResponseModel::TwoSpring | ResponseModel::TwoSpringCorrected => {
            let stiffness = if model == ResponseModel::TwoSpring {
                StiffnessModel::AsPublished
            } else {
                StiffnessModel::Corrected
            };
            let m = TwoSpringModel::new(&case.conductor, &load, stiffness)?;
            let r = if options.continuous {
                m.response_continuous(&load, step, 10.0)
            } else {
                m.response_stepped(
                    &load,
                    SteppingOptions {
                        step,
                        rule: options.segment_rule,
                    },
                )
            }?;
            let dynamic = r
                .trajectory
                .load_x
                .iter()
                .zip(&r.trajectory.deflection_down)
                .map(|(&x, &y)| (y - m.static_deflection(x)).abs())
                .fold(0.0, f64::max);
            let details = TwoSpringDetails {
                segments: r.trajectory.len() - 1,
                max_dynamic_offset: dynamic,
                final_static_deflection: r.final_static_deflection,
                midspan_frequency_hz: m.omega(0.5 * case.conductor.span) / (2.0 * PI),
            };
            (
                r.trajectory,
                r.residual_amplitude,
                ResponseDetails::TwoSpring(details),
            )
        }
        ResponseModel::Beam => {
            let beam = BeamModel::new(&case.conductor, options.modes)?;
            let r = beam.response(&load, modal)?;
            let details = BeamDetails {
                fundamental_frequency_hz: beam.fundamental_frequency_hz(),
                speed_parameter_alpha: beam.speed_parameter(load.speed),
                static_midspan_deflection: beam.static_midspan_deflection(load.weight()),
                modal: ModalDetails::of(&r),
            };
            (
                r.trajectory,
                r.residual_amplitude,
                ResponseDetails::Beam(details),
            )
        }
        ResponseModel::BeamAsPublished => {
            let t = beam_as_published_eq17(&case.conductor, &load, options.modes, options.points)?;
            (
                t,
                f64::NAN,
                ResponseDetails::BeamAsPublished {
                    modes: options.modes,
                },
            )
        }
        ResponseModel::String => {
            let s = StringModel::new(&case.conductor, load.gravity, options.modes)?;
            let r = s.response(&load, modal)?;
            let details = StringDetails {
                tension: s.tension(),
                wave_speed: s.wave_speed(),
                fundamental_frequency_hz: s.fundamental_frequency_hz(),
                modal: ModalDetails::of(&r),
            };
            (
                r.trajectory,
                r.residual_amplitude,
                ResponseDetails::String(details),
            )
        }
        ResponseModel::LumpedMass => {
            let c = simulate_crossing(case, &options.lumped)?;
            (
                c.trajectory,
                c.residual_amplitude,
                ResponseDetails::LumpedMass(c.details),
            )
        }
    };
    Ok(ModelResponse {
        model,
        trajectory,
        residual_amplitude,
        details,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::case::CaseOverrides;
    use crate::cable::conductor::preset;
    use crate::cable::two_spring::StiffnessModel;

    #[test]
    fn a_lumped_mass_ride_to_the_support_reports_a_mid_span_residual_of_the_string_s_order() {
        // Issue 14, item 8: a ride that ends at the right support has zero deflection under
        // the load there, so the residual is measured at the node nearest mid-span (the rule of
        // the modal models). Reference: the taut-string modal series (physics.md §4) on the same
        // case, measured at mid-span too. The string neglects sag and extensibility (λ² ≈ 53
        // here), so only the order of magnitude can agree: within a factor 10 either way. On
        // this case (table1 at 0.43 m/s) the CLI gives 0.20 mm (200 segments) vs 0.36 mm.
        let case = Case::from_preset(
            "table1",
            &CaseOverrides {
                speed: Some(0.43),
                ..CaseOverrides::default()
            },
        )
        .unwrap();
        let options = ResponseOptions {
            lumped: CrossingSettings {
                segments: 40,
                ..CrossingSettings::default()
            },
            ..ResponseOptions::default()
        };
        let lumped = respond(ResponseModel::LumpedMass, &case, &options).unwrap();
        let string = respond(ResponseModel::String, &case, &options).unwrap();
        let ResponseDetails::LumpedMass(d) = &lumped.details else {
            panic!("lumped-mass details expected");
        };
        assert!(d.left_span);
        assert!(
            (d.residual_reference_x - 68.5).abs() < 0.5,
            "{}",
            d.residual_reference_x
        );
        let (a, b) = (lumped.residual_amplitude, string.residual_amplitude);
        assert!(a > 0.0 && a.is_finite(), "{a}");
        assert!(
            (0.1..=10.0).contains(&(a / b)),
            "lumped {a} m vs string {b} m"
        );
        // And it is a vibration about the final static shape, far below the ride's own
        // deflection under the load.
        let peak = lumped
            .trajectory
            .deflection_down
            .iter()
            .copied()
            .fold(0.0, f64::max);
        assert!(a < 0.1 * peak, "{a} vs {peak}");
    }

    #[test]
    fn registry_names_round_trip() {
        for m in ResponseModel::ALL {
            assert_eq!(ResponseModel::from_name(m.name()), Some(m));
        }
        assert_eq!(ResponseModel::from_name("nope"), None);
    }

    /// Issue 12 bug: `preset("table1")`'s whole-span load was rejected by its own two
    /// spring-mass model (the CLI hid it by shortening the distance itself).
    #[test]
    fn table1_preset_load_runs_on_its_own_two_spring_model() {
        let p = preset("table1").unwrap();
        let case = p.case().unwrap();
        let r = respond(ResponseModel::TwoSpring, &case, &ResponseOptions::default()).unwrap();
        // The ride ends one 1 mm step before the right support at 137 m.
        let end = *r.trajectory.load_x.last().unwrap();
        assert!((end - (137.0 - 1e-3)).abs() < 1e-9, "{end}");
        // Direct use of the model on the preset's load is refused with a clear error, not
        // silently changed.
        let m = TwoSpringModel::new(&p.conductor, &p.load, StiffnessModel::AsPublished).unwrap();
        let e = m
            .response_stepped(&p.load, SteppingOptions::default())
            .unwrap_err();
        assert!(e.to_string().contains("stop short of the support"), "{e}");
    }

    #[test]
    fn two_spring_details_are_the_offset_from_the_moving_equilibrium() {
        // 1 m of ride at 0.3 m/s in 1 mm steps: 1000 segments; the offset is measured from
        // the model's own static deflection m g / K(x) at each sample.
        let case = Case::from_preset(
            "table1",
            &CaseOverrides {
                start_x: Some(60.0),
                distance: Some(1.0),
                ..CaseOverrides::default()
            },
        )
        .unwrap();
        let r = respond(ResponseModel::TwoSpring, &case, &ResponseOptions::default()).unwrap();
        let ResponseDetails::TwoSpring(d) = r.details else {
            panic!("two spring-mass details expected");
        };
        assert_eq!(d.segments, 1000);
        let m =
            TwoSpringModel::new(&case.conductor, &case.load, StiffnessModel::AsPublished).unwrap();
        let offset = r
            .trajectory
            .load_x
            .iter()
            .zip(&r.trajectory.deflection_down)
            .map(|(&x, &y)| (y - m.static_deflection(x)).abs())
            .fold(0.0, f64::max);
        assert_eq!(d.max_dynamic_offset, offset);
        // The load starts at rest in equilibrium, so the offset at the first sample is 0.
        assert_eq!(r.trajectory.deflection_down[0], m.static_deflection(60.0));
    }

    #[test]
    fn lumped_mass_damping_ratio_becomes_two_zeta_omega1() {
        // α = 2ζω₁ with ω₁ = 2π f₁ of the unloaded lumped cable (40 segments).
        let case = Case::from_preset(
            "table1",
            &CaseOverrides {
                damping_ratio: Some(0.02),
                ..CaseOverrides::default()
            },
        )
        .unwrap();
        let (cable, f1) = crate::cable::lumped::crossing::modally_damped_cable(&case, 40).unwrap();
        let alpha = cable.params().mass_damping;
        assert!(
            (alpha - 2.0 * 0.02 * 2.0 * PI * f1).abs() < 1e-15,
            "{alpha} {f1}"
        );
        // f₁ itself against an independent closed form: the lowest in-plane mode of this
        // cable (λ² ≈ 53, above 4π²) is Irvine's first antisymmetric one, f = (1/2L)√(H/μ)
        // (Irvine's linear theory, physics.md §5.2); 40 segments come within 1 % of it.
        let irvine =
            crate::cable::irvine::IrvineCable::from_elastic(&case.elastic_catenary().unwrap());
        let f_irvine = irvine.in_plane_antisymmetric_hz(1)[0];
        assert!((f1 / f_irvine - 1.0).abs() < 0.01, "{f1} vs {f_irvine}");
    }
}
