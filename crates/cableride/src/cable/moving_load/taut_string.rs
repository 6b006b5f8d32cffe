//! Taut string under a moving load (physics.md §4; Fryba 1999 ch. 5).
//!
//! A string of span l, tension T and mass per length μ, wave speed c = √(T/μ), has modes
//! sin(jπx/l) with ω_j = jπc/l. The tension is the unloaded cable's horizontal tension
//! H = μ g a (catenary parameter a), so c = √(g a): the geometry alone fixes the
//! frequencies (0.36 Hz fundamental for the thesis's Table 1 span). Under a moving force P at
//! speed v < c, from rest at x = 0:
//!
//! q_j = 2Pl/(π² j² (T − μv²)) [sin(jπvt/l) − (v/c) sin ω_j t],
//!
//! and the static deflection under the load is P x (l − x)/(T l). The response is computed by
//! the exact modal propagation of [`crate::cable::modal`] (damping σ = ζ ω₁, any start point,
//! free vibration after the ride, optional moving mass).
//!
//! With `moving_mass` and a ride that stops on the span, the residual vibration is that of the
//! structure alone about its static state under the force: the stopped load's inertia is
//! neglected after the ride (it would couple the modes).
//!
//! String modes under the load fall off only as j⁻², so the series converges slowly (the
//! deflection under a point force has a kink); [`ModalResponse::truncation_change`] reports it.
//! The string ignores sag (it is the λ² → 0 limit of Irvine's cable, physics.md §5).

use crate::cable::conductor::{Conductor, MovingLoad};
use crate::cable::modal::{ModalOptions, ModalResponse, SimplySupported};
use crate::error::Error;
use crate::error::{ParameterError, require_positive};
use std::f64::consts::PI;

/// The taut string reduced to its first N modes.
#[derive(Debug, Clone, PartialEq)]
pub struct StringModel {
    system: SimplySupported,
    tension: f64,
}

impl StringModel {
    /// The string of `conductor` with its catenary's horizontal tension H = μ g a under
    /// gravity `gravity` (m/s²), `modes` modes, damping ratio of mode 1 from the conductor.
    pub fn new(conductor: &Conductor, gravity: f64, modes: usize) -> Result<Self, Error> {
        conductor.validate()?;
        require_positive("gravity", gravity, "m/s²")?;
        let tension = conductor.horizontal_tension(gravity)?;
        Self::with_tension(conductor, tension, modes)
    }

    /// The string of `conductor`'s span, mass and damping with tension `tension` (N).
    pub fn with_tension(conductor: &Conductor, tension: f64, modes: usize) -> Result<Self, Error> {
        conductor.validate()?;
        require_positive("tension", tension, "N")?;
        ModalOptions {
            modes,
            ..ModalOptions::default()
        }
        .validate()?;
        let mu = conductor.mass_per_length();
        let l = conductor.span;
        let omega1 = PI / l * (tension / mu).sqrt();
        Ok(Self {
            system: SimplySupported {
                span: l,
                mass_per_length: mu,
                omegas: (1..=modes).map(|j| omega1 * j as f64).collect(),
                damping_rate: conductor.damping_ratio * omega1,
            },
            tension,
        })
    }

    /// Span l, m.
    pub fn span(&self) -> f64 {
        self.system.span
    }

    /// Tension T, N.
    pub fn tension(&self) -> f64 {
        self.tension
    }

    /// Number of modes N.
    pub fn modes(&self) -> usize {
        self.system.omegas.len()
    }

    /// The default [`ModalOptions`] with this model's number of modes.
    #[must_use]
    pub fn modal_options(&self) -> ModalOptions {
        ModalOptions {
            modes: self.modes(),
            ..ModalOptions::default()
        }
    }

    /// Wave speed c = √(T/μ), m/s.
    pub fn wave_speed(&self) -> f64 {
        (self.tension / self.system.mass_per_length).sqrt()
    }

    /// ω_j = jπc/l of mode `j` (1-based), rad/s.
    pub fn omega(&self, j: usize) -> f64 {
        self.system.omegas[0] * j as f64
    }

    /// Fundamental frequency c/(2l), Hz.
    pub fn fundamental_frequency_hz(&self) -> f64 {
        self.system.omegas[0] / (2.0 * PI)
    }

    /// Static deflection under a weight `weight` (N) standing at `x` (m): P x (l − x)/(T l).
    pub fn static_deflection(&self, weight: f64, x: f64) -> f64 {
        let l = self.span();
        weight * x * (l - x) / (self.tension * l)
    }

    /// The moving-load response (see [`crate::cable::modal`]): `options.points` samples over
    /// the ride.
    ///
    /// # Errors
    /// [`ParameterError`] for a load off the span, invalid options, or `options.modes`
    /// different from the model's N (one number of modes, never silently replaced).
    pub fn response(
        &self,
        load: &MovingLoad,
        options: ModalOptions,
    ) -> Result<ModalResponse, ParameterError> {
        self.system.response(load, options)
    }

    /// The closed-form undamped moving-force deflection at (x, t) for a load of weight
    /// `weight` (N) entering at x = 0 at t = 0 from rest at speed `speed` < c (module docs),
    /// summed over N modes.
    pub fn closed_form_undamped(&self, weight: f64, speed: f64, x: f64, t: f64) -> f64 {
        let l = self.span();
        let mu = self.system.mass_per_length;
        let c = self.wave_speed();
        (1..=self.modes())
            .map(|j| {
                let jf = j as f64;
                2.0 * weight * l / (PI * PI * jf * jf * (self.tension - mu * speed * speed))
                    * ((jf * PI * speed * t / l).sin() - speed / c * (self.omega(j) * t).sin())
                    * (jf * PI * x / l).sin()
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::conductor::preset;

    #[test]
    fn slow_load_gives_the_static_string_deflection() {
        // v → 0: deflection under the load → P x (l − x)/(T l) (statics). With N modes the
        // truncated Σ 2/(π² j²) sin²(jπX) misses ≈ 1/(π² N) of P l/T: 400 modes → 2.5e-4 P l/T
        // at most; compare at X = 0.5 and X = 0.25 within 2e-3 relative.
        let p = preset("table1").unwrap();
        let string = StringModel::new(&p.conductor, 9.81, 400).unwrap();
        let load = MovingLoad {
            speed: 1e-3,
            ..p.load
        };
        let r = string
            .response(
                &load,
                ModalOptions {
                    points: 5,
                    ..string.modal_options()
                },
            )
            .unwrap();
        for k in [1, 2] {
            let x = r.trajectory.load_x[k];
            let expected = string.static_deflection(load.weight(), x);
            assert!((r.trajectory.deflection_down[k] / expected - 1.0).abs() < 2e-3);
        }
        // Table 1: T = H = μ g a with a ≈ 938.6 m: c = √(g a) ≈ 96 m/s, f₁ = c/(2L) ≈ 0.35 Hz
        // (physics.md §5 quotes 0.35–0.77 Hz for this span).
        assert!((string.fundamental_frequency_hz() - 0.35).abs() < 0.01);
    }

    #[test]
    fn exact_modal_propagation_matches_the_closed_form() {
        let p = preset("table1").unwrap();
        let string = StringModel::new(&p.conductor, 9.81, 15).unwrap();
        let load = MovingLoad {
            speed: 20.0,
            ..p.load
        };
        let r = string
            .response(
                &load,
                ModalOptions {
                    points: 301,
                    ..string.modal_options()
                },
            )
            .unwrap();
        let t = &r.trajectory;
        let peak = t.max_abs_deflection();
        for k in 0..t.len() {
            let reference =
                string.closed_form_undamped(load.weight(), load.speed, t.load_x[k], t.time[k]);
            assert!((t.deflection_down[k] - reference).abs() < 1e-10 * peak);
        }
    }

    #[test]
    fn moving_mass_tends_to_moving_force_as_the_mass_vanishes() {
        let p = preset("table1").unwrap();
        let short = Conductor {
            span: 20.0,
            sag: 0.1,
            ..p.conductor
        };
        let string = StringModel::new(&short, 9.81, 6).unwrap();
        let force_load = MovingLoad {
            speed: 5.0,
            distance: 20.0,
            ..p.load
        };
        let options = ModalOptions {
            points: 81,
            ..string.modal_options()
        };
        let gap = |mass: f64| {
            crate::cable::modal::inertia_gap(
                |load, o| string.response(load, o).unwrap(),
                &force_load,
                options,
                mass,
            )
        };
        let (g1, g2) = (gap(10.0), gap(1.0));
        assert!(g1 > 1e-4, "{g1}");
        assert!((g1 / g2 - 10.0).abs() < 2.0, "{g1} {g2}");
    }

    /// Issue 12 bug: `ModalOptions.modes` was silently ignored (the model's N used instead).
    #[test]
    fn response_refuses_a_number_of_modes_other_than_the_models() {
        let p = preset("table1").unwrap();
        let string = StringModel::new(&p.conductor, 9.81, 6).unwrap();
        let options = ModalOptions {
            modes: 7,
            points: 11,
            ..ModalOptions::default()
        };
        let e = string.response(&p.load, options).unwrap_err();
        assert_eq!(e.name, "modes");
        let ok = string
            .response(
                &p.load,
                ModalOptions {
                    modes: 6,
                    ..options
                },
            )
            .unwrap();
        assert_eq!(ok.modes, 6);
    }
}
