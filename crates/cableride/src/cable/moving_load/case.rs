//! A validated conductor-and-load *case*: a named preset ([`crate::cable::conductor::presets`])
//! with any of its values overridden, resolved and checked once, so every moving-load model
//! (through [`crate::cable::response`]) and every study starts from the same inputs.
//!
//! The cross-section can be given as a solid round conductor's radius (A = π r², I = π r⁴/4),
//! as an area (I = A²/(4π), the solid rod of that area, unless I is given), and the material
//! as a mass density ρ, a weight density γ (ρ = γ/g), a mass per length μ (ρ = μ/A) or an
//! axial stiffness EA (E = EA/A), each over the current area (physics.md §3).
//!
//! ```
//! use cableride::cable::case::{Case, CaseOverrides};
//! let case = Case::from_preset("table1", &CaseOverrides { speed: Some(0.43), ..Default::default() })
//!     .unwrap();
//! assert_eq!(case.load.speed, 0.43);
//! assert!(case.rides_to_support());
//! ```

use crate::cable::conductor::require_physical;
use crate::cable::conductor::{Conductor, MovingLoad, Preset, preset};
use crate::cable::elastic::{CableProperties, ElasticCatenary};
use crate::error::{Error, Result, require_positive};
use std::f64::consts::PI;

/// Values that replace a preset's; `None` keeps the preset's value. Units as in
/// [`crate::cable::conductor`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CaseOverrides {
    /// Horizontal span L, m.
    pub span: Option<f64>,
    /// Mid-span sag of the unloaded cable, m.
    pub sag: Option<f64>,
    /// Radius of a solid round conductor, m: sets A = π r² and I = π r⁴/4.
    pub radius: Option<f64>,
    /// Cross-sectional area, m²: sets I = A²/(4π) unless `second_moment_of_area` is given.
    pub area: Option<f64>,
    /// Second moment of area I, m⁴ (beam model).
    pub second_moment_of_area: Option<f64>,
    /// Young's modulus E, Pa.
    pub youngs_modulus: Option<f64>,
    /// Mass density ρ, kg/m³.
    pub mass_density: Option<f64>,
    /// Weight density γ, N/m³: sets ρ = γ/g.
    pub weight_density: Option<f64>,
    /// Mass per length μ, kg/m: sets ρ = μ/A over the current area.
    pub mass_per_length: Option<f64>,
    /// Axial stiffness EA, N: sets E = EA/A over the current area.
    pub axial_stiffness: Option<f64>,
    /// Viscous damping ratio ζ in [0, 1).
    pub damping_ratio: Option<f64>,
    /// Load (robot) mass, kg.
    pub load_mass: Option<f64>,
    /// Horizontal speed of the load, m/s.
    pub speed: Option<f64>,
    /// Start position from the left support, m (default 0).
    pub start_x: Option<f64>,
    /// Distance travelled toward the right support, m (default: up to the right support).
    pub distance: Option<f64>,
    /// Gravitational acceleration g, m/s².
    pub gravity: Option<f64>,
}

/// A resolved, validated conductor and ride.
///
/// A ride without a given distance runs to the right support; the two spring-mass models then
/// stop one step short of it, where their springs are infinitely stiff
/// ([`crate::cable::response::respond`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The conductor.
    pub conductor: Conductor,
    /// The load with `distance` as given, or the whole remaining span if none was given.
    pub load: MovingLoad,
    /// True if the distance was given explicitly (false: the ride runs to the support).
    pub distance_given: bool,
}

impl Case {
    /// A case from a conductor and a load whose distance is given explicitly, validated.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming the first field outside its domain.
    pub fn new(conductor: Conductor, load: MovingLoad) -> Result<Self> {
        conductor.validate()?;
        load.validate(conductor.span)?;
        Ok(Self {
            conductor,
            load,
            distance_given: true,
        })
    }

    /// A case whose load rides from `load.start_x` to the right support (its `distance` is
    /// replaced by `span − start_x`), validated.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming the first field outside its domain.
    pub fn to_support(conductor: Conductor, mut load: MovingLoad) -> Result<Self> {
        conductor.validate()?;
        load.distance = conductor.span - load.start_x;
        load.validate(conductor.span)?;
        Ok(Self {
            conductor,
            load,
            distance_given: false,
        })
    }

    /// The preset named `preset_name` with `overrides` applied, in the order of the fields of
    /// [`CaseOverrides`] (the cross-section before the material laws that divide by its area).
    ///
    /// # Errors
    /// [`Error::UnknownPreset`], or [`Error::Parameter`] naming the first field outside its
    /// domain (the library's field names, e.g. `mass_density`).
    pub fn from_preset(preset_name: &str, overrides: &CaseOverrides) -> Result<Self> {
        let base = preset(preset_name)?;
        let mut c = base.conductor;
        let mut load = base.load;
        let o = overrides;
        if let Some(g) = o.gravity {
            load.gravity = require_physical("gravity", g)?;
        }
        if let Some(span) = o.span {
            c.span = span;
        }
        if let Some(sag) = o.sag {
            c.sag = sag;
        }
        if let Some(r) = o.radius {
            let r = require_physical("radius", r)?;
            c.area = PI * r * r;
            c.second_moment_of_area = 0.25 * PI * r.powi(4);
        }
        if let Some(a) = o.area {
            let a = require_physical("area", a)?;
            c.area = a;
            c.second_moment_of_area = a * a / (4.0 * PI);
        }
        if let Some(i) = o.second_moment_of_area {
            c.second_moment_of_area = i;
        }
        if let Some(e) = o.youngs_modulus {
            c.youngs_modulus = e;
        }
        if let Some(rho) = o.mass_density {
            c.mass_density = rho;
        }
        if let Some(gamma) = o.weight_density {
            c.mass_density = require_physical("weight_density", gamma)? / load.gravity;
        }
        if let Some(mu) = o.mass_per_length {
            c.mass_density = require_physical("mass_per_length", mu)? / c.area;
        }
        if let Some(ea) = o.axial_stiffness {
            c.youngs_modulus = require_physical("axial_stiffness", ea)? / c.area;
        }
        if let Some(z) = o.damping_ratio {
            c.damping_ratio = z;
        }
        c.validate()?;
        if let Some(m) = o.load_mass {
            load.mass = m;
        }
        if let Some(v) = o.speed {
            load.speed = v;
        }
        load.start_x = o.start_x.unwrap_or(0.0);
        load.distance = o.distance.unwrap_or(c.span - load.start_x);
        load.validate(c.span)?;
        Ok(Self {
            conductor: c,
            load,
            distance_given: o.distance.is_some(),
        })
    }

    /// True when the ride runs to the right support (no distance given).
    #[must_use]
    pub fn rides_to_support(&self) -> bool {
        !self.distance_given
    }

    /// The load the two spring-mass models ride: the case's load, or, when the ride runs to
    /// the support, the same load stopping `step` metres short of it (the springs are
    /// infinitely stiff at the support).
    ///
    /// # Errors
    /// [`Error::NoRoomForStep`] when the start leaves no room for one step.
    pub fn two_spring_load(&self, step: f64) -> Result<MovingLoad> {
        let mut load = self.load;
        if !self.distance_given {
            load.distance -= step;
            if load.distance <= 0.0 {
                return Err(Error::NoRoomForStep {
                    start_x: load.start_x,
                    span: self.conductor.span,
                    step,
                });
            }
        }
        Ok(load)
    }

    /// The unloaded elastic catenary of the case (span, sag, μ = ρA, EA, g).
    ///
    /// # Errors
    /// [`Error::Parameter`] or [`Error::ElasticNotConverged`] from the elastic catenary.
    pub fn elastic_catenary(&self) -> Result<ElasticCatenary> {
        let props = CableProperties::from_conductor(&self.conductor, self.load.gravity);
        ElasticCatenary::from_span_sag(&props, self.conductor.span, self.conductor.sag)
    }

    /// The same case on span `span` with the sag scaled to keep the sag-to-span ratio
    /// (sag = (s/L) × span), speed `speed`, and the ride either the last `distance_to_support`
    /// metres before the right support or, if `None`, the case's own ride (to the support when
    /// no distance was given). Used by [`crate::cable::study::compare_sweep`].
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `span`, `distances_to_support` or the first field of the
    /// new case outside its domain.
    pub fn scaled(&self, span: f64, speed: f64, distance_to_support: Option<f64>) -> Result<Self> {
        let ratio = self.conductor.sag / self.conductor.span;
        let span = require_positive("span", span, "m")?;
        let mut case = *self;
        case.conductor.span = span;
        case.conductor.sag = ratio * span;
        case.conductor.validate()?;
        case.load.speed = speed;
        match distance_to_support {
            Some(d) => {
                let d = require_positive("distances_to_support", d, "m")?;
                case.load.start_x = span - d;
                case.load.distance = d;
                case.distance_given = false;
            }
            None if !self.distance_given => {
                case.load.distance = span - case.load.start_x;
            }
            None => {}
        }
        case.load.validate(span)?;
        Ok(case)
    }
}

impl Preset {
    /// The preset as a validated [`Case`] whose load rides from its start to
    /// the right support (the two spring-mass models stop one step short of it).
    ///
    /// # Errors
    /// [`Error::Parameter`] if the preset's values are outside their domains (they are not).
    pub fn case(&self) -> Result<Case, Error> {
        Case::to_support(self.conductor, self.load)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_follow_the_cross_section_laws() {
        // A = π r² with r = 0.01 m; ρ = μ/A for μ = 2 kg/m; E = EA/A for EA = 1e7 N.
        let o = CaseOverrides {
            radius: Some(0.01),
            mass_per_length: Some(2.0),
            axial_stiffness: Some(1e7),
            ..CaseOverrides::default()
        };
        let c = Case::from_preset("table1", &o).unwrap();
        let area = PI * 1e-4;
        assert!((c.conductor.area - area).abs() < 1e-18);
        assert!((c.conductor.second_moment_of_area - 0.25 * PI * 1e-8).abs() < 1e-20);
        assert!((c.conductor.mass_per_length() - 2.0).abs() < 1e-12);
        assert!((c.conductor.axial_stiffness() - 1e7).abs() < 1e-6);
        // γ = 76980 N/m³ at g = 9.81 m/s² is ρ = 7847.1 kg/m³ (thesis Table 4).
        let w = Case::from_preset(
            "table1",
            &CaseOverrides {
                weight_density: Some(76980.0),
                ..CaseOverrides::default()
            },
        )
        .unwrap();
        assert!((w.conductor.mass_density - 7847.1).abs() < 0.1);
        assert!(w.rides_to_support());
    }

    #[test]
    fn bad_overrides_name_the_field() {
        let e = Case::from_preset(
            "table1",
            &CaseOverrides {
                area: Some(-1.0),
                ..CaseOverrides::default()
            },
        )
        .unwrap_err();
        assert!(matches!(e, Error::Parameter(p) if p.name == "area"));
        assert!(matches!(
            Case::from_preset("nope", &CaseOverrides::default()),
            Err(Error::UnknownPreset { .. })
        ));
    }

    #[test]
    fn a_ride_to_the_support_stops_one_step_short_for_two_spring() {
        let c = Case::from_preset("table1", &CaseOverrides::default()).unwrap();
        let load = c.two_spring_load(1e-3).unwrap();
        // 137 m − 1 mm: one thesis step before the clamp.
        assert!((load.end_x() - (137.0 - 1e-3)).abs() < 1e-12);
        let late = Case::from_preset(
            "table1",
            &CaseOverrides {
                start_x: Some(136.9995),
                ..CaseOverrides::default()
            },
        )
        .unwrap();
        assert!(matches!(
            late.two_spring_load(1e-3),
            Err(Error::NoRoomForStep { .. })
        ));
    }
}
