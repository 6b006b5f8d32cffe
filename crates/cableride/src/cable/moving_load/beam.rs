//! Simply supported Euler–Bernoulli beam under a moving load: the thesis's verification model
//! (§2.3.1, eqs. 17–19), corrected (Fryba, *Vibration of Solids and Structures under Moving
//! Loads*, 3rd ed. 1999, ch. 1; physics.md §3).
//!
//! Span l, bending stiffness EI, mass per length μ, weight P = m g moving at speed v:
//!
//! - ω_j = (jπ/l)² √(EI/μ), f_j = ω_j/2π (thesis eq. 18); Ω = πv/l (eq. 19 corrected:
//!   f = v/(2l)); speed parameter α = Ω/ω₁ = v/(2 f₁ l).
//! - Undamped, load entering at x = 0 from rest (closed form, [`BeamModel::fryba_undamped`]):
//!   w = v₀ Σ_j [sin jΩt − (α/j) sin ω_j t] sin(jπx/l) / (j²(j² − α²)), v₀ = 2Pl³/(π⁴EI),
//!   with the resonant limit at α = j.
//! - Static limit: P l³/(48EI) at mid-span (Σ_{j odd} j⁻⁴ = π⁴/96).
//!
//! [`BeamModel::response`] solves the modal equations exactly sample to sample (see
//! [`crate::cable::modal`]) with Fryba's viscous damping σ = ζ ω₁ (ζ from
//! [`Conductor::damping_ratio`]), any start point (beam in static equilibrium under the load
//! there), free vibration after the load leaves, the resonant case included continuously, and
//! an optional moving-mass correction. [`beam_as_published_eq17`] evaluates eq. 17 exactly as
//! printed, for comparison only: it multiplies every mode by P/(2π² m_b l) instead of
//! v₀/(j²(j² − α²)), so it has units of acceleration and its series does not converge as N
//! grows.
//!
//! With `moving_mass` and a ride that stops on the span, the residual vibration is that of the
//! structure alone about its static state under the force: the stopped load's inertia is
//! neglected after the ride (it would couple the modes).
//!
//! Caveat (physics.md §3): the thesis's Table 4 beam (a 131 m solid steel rod, r = 0.05 m)
//! deflects ~47 m under 90 kg; a beam is no validation of a sagging cable.

use crate::cable::compare::LoadTrajectory;
use crate::cable::conductor::{Conductor, MovingLoad};
use crate::cable::modal::{ModalOptions, ModalResponse, SimplySupported};
use crate::error::ParameterError;
use std::f64::consts::PI;

/// The beam reduced to its first N bending modes.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamModel {
    system: SimplySupported,
    bending_stiffness: f64,
    damping_ratio: f64,
}

impl BeamModel {
    /// The beam of `conductor` (span, E I, ρ A, damping ratio of mode 1) with `modes` modes.
    pub fn new(conductor: &Conductor, modes: usize) -> Result<Self, ParameterError> {
        conductor.validate()?;
        ModalOptions {
            modes,
            ..ModalOptions::default()
        }
        .validate()?;
        let ei = conductor.bending_stiffness();
        let mu = conductor.mass_per_length();
        let l = conductor.span;
        let omega1 = (PI / l).powi(2) * (ei / mu).sqrt();
        let omegas = (1..=modes).map(|j| omega1 * (j * j) as f64).collect();
        Ok(Self {
            system: SimplySupported {
                span: l,
                mass_per_length: mu,
                omegas,
                damping_rate: conductor.damping_ratio * omega1,
            },
            bending_stiffness: ei,
            damping_ratio: conductor.damping_ratio,
        })
    }

    /// Span l, m.
    pub fn span(&self) -> f64 {
        self.system.span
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

    /// ω_j of mode `j` (1-based), rad/s: (jπ/l)² √(EI/μ).
    pub fn omega(&self, j: usize) -> f64 {
        self.system.omegas[0] * (j * j) as f64
    }

    /// Fundamental frequency f₁ = ω₁/2π, Hz (thesis eq. 18 with j = 1).
    pub fn fundamental_frequency_hz(&self) -> f64 {
        self.system.omegas[0] / (2.0 * PI)
    }

    /// Speed parameter α = πv/(l ω₁) = v/(2 f₁ l) for horizontal speed `speed` (m/s).
    pub fn speed_parameter(&self, speed: f64) -> f64 {
        PI * speed / (self.span() * self.system.omegas[0])
    }

    /// Damping ratio of mode 1 (mode j has ζ/j²), dimensionless.
    pub fn damping_ratio(&self) -> f64 {
        self.damping_ratio
    }

    /// Static mid-span deflection under a mid-span weight `weight` (N): P l³/(48EI), m.
    pub fn static_midspan_deflection(&self, weight: f64) -> f64 {
        weight * self.span().powi(3) / (48.0 * self.bending_stiffness)
    }

    /// The moving-load response (module docs): `options.points` samples over the ride.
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

    /// Fryba's undamped closed form (module docs) for a load of weight `weight` (N) entering
    /// at x = 0 at t = 0 on a beam at rest, at speed `speed` (m/s): the deflection at `x` (m)
    /// and time `t` (s, 0 ≤ t ≤ l/v), summed over this model's N modes. The term with
    /// α = j uses the resonant limit (1/(2j⁴))[sin jΩt − jΩt cos jΩt].
    pub fn fryba_undamped(&self, weight: f64, speed: f64, x: f64, t: f64) -> f64 {
        let l = self.span();
        let v0 = 2.0 * weight * l.powi(3) / (PI.powi(4) * self.bending_stiffness);
        let alpha = self.speed_parameter(speed);
        let big_omega = PI * speed / l;
        (1..=self.modes())
            .map(|j| {
                let jf = j as f64;
                let phase = jf * big_omega * t;
                let shape = (jf * PI * x / l).sin();
                if (alpha - jf).abs() < 1e-12 * jf {
                    (phase.sin() - phase * phase.cos()) / (2.0 * jf.powi(4)) * shape
                } else {
                    (phase.sin() - alpha / jf * (self.omega(j) * t).sin())
                        / (jf * jf * (jf * jf - alpha * alpha))
                        * shape
                }
            })
            .sum::<f64>()
            * v0
    }
}

/// Thesis eq. 17 **as published**, for comparison only: with f = v/(2l) (eq. 19 read as the
/// thesis's Table 3 defines f, the fundamental loading frequency) and f_j from eq. 18,
///
/// y(x, t) = P/(2π² m_b l) Σ_{j=1}^{N} [sin 2πjft − (jf/f_j) sin 2πf_j t] sin(jπx/l),
///
/// sampled under the load at `points` samples of the ride, with P = m g the load's weight and
/// t = x/v (eq. 17 assumes the load entered at x = 0 at t = 0, whatever `start_x` is). Each term is O(1) (the modal denominator is missing), so the
/// value grows with N: it is not a deflection, and the function exists to show that.
pub fn beam_as_published_eq17(
    conductor: &Conductor,
    load: &MovingLoad,
    modes: usize,
    points: usize,
) -> Result<LoadTrajectory, ParameterError> {
    conductor.validate()?;
    load.validate(conductor.span)?;
    ModalOptions {
        modes,
        points,
        ..ModalOptions::default()
    }
    .validate_work()?;
    let l = conductor.span;
    let m_b = conductor.mass_per_length();
    let ei = conductor.bending_stiffness();
    let prefactor = load.weight() / (2.0 * PI * PI * m_b * l);
    let f = load.speed / (2.0 * l);
    let duration = load.travel_time();
    let mut trajectory = LoadTrajectory::default();
    for k in 0..points {
        let ride_time = duration * k as f64 / (points - 1) as f64;
        let x = load.start_x + load.speed * ride_time;
        // Eq. 17 assumes x = v t: its time runs from the load's entry at x = 0.
        let t = x / load.speed;
        let sum: f64 = (1..=modes)
            .map(|j| {
                let jf = j as f64;
                let f_j = (ei * PI.powi(4) * jf.powi(4) / m_b).sqrt() / (2.0 * PI * l * l);
                ((2.0 * PI * jf * f * t).sin() - jf * f / f_j * (2.0 * PI * f_j * t).sin())
                    * (jf * PI * x / l).sin()
            })
            .sum();
        trajectory.time.push(ride_time);
        trajectory.load_x.push(x);
        trajectory.deflection_down.push(prefactor * sum);
    }
    Ok(trajectory)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::conductor::preset;

    fn table4() -> Conductor {
        preset("table4").unwrap().conductor
    }

    #[test]
    fn static_limit_is_p_l_cubed_over_48_ei() {
        // v → 0 (α ≈ 4e-5): the deflection under the load at mid-span tends to P l³/(48EI)
        // (textbook statics); 50 modes truncate Σ j⁻⁴ after j = 49, a relative 2e-7.
        let beam = BeamModel::new(&table4(), 50).unwrap();
        let load = MovingLoad {
            speed: 1e-4,
            ..preset("table4").unwrap().load
        };
        let r = beam
            .response(
                &load,
                ModalOptions {
                    points: 3,
                    ..beam.modal_options()
                },
            )
            .unwrap();
        let mid = r.trajectory.deflection_down[1];
        let expected = beam.static_midspan_deflection(load.weight());
        assert!((mid / expected - 1.0).abs() < 1e-4, "{mid} vs {expected}");
        // Table 4: 883 N × 131³ / (48 × 180e9 × π 0.05⁴/4) = 46.8 m (physics.md §3: ~47 m).
        assert!((expected - 46.8).abs() < 0.1, "{expected}");
    }

    #[test]
    fn exact_modal_propagation_matches_frybas_closed_form() {
        let beam = BeamModel::new(&table4(), 12).unwrap();
        let load = preset("table4").unwrap().load; // 0.3 m/s from x = 0
        let r = beam
            .response(
                &load,
                ModalOptions {
                    points: 401,
                    ..beam.modal_options()
                },
            )
            .unwrap();
        let t = &r.trajectory;
        let peak = t.max_abs_deflection();
        for k in 0..t.len() {
            let reference = beam.fryba_undamped(load.weight(), load.speed, t.load_x[k], t.time[k]);
            assert!((t.deflection_down[k] - reference).abs() < 1e-10 * peak);
        }
    }

    #[test]
    fn mode_one_residual_follows_the_closed_form_and_vanishes_at_alpha_one_third() {
        // A₁ = v₀ 2α/|1 − α²| |cos(π/(2α))| (independent derivation from the closed form at
        // t = l/v: q₁ = −v₀ α sin(π/α)/(1−α²), q̇₁/ω₁ = −v₀ α (1 + cos(π/α))/(1−α²)).
        let base = table4();
        let beam = BeamModel::new(&base, 1).unwrap();
        let l = base.span;
        let load0 = preset("table4").unwrap().load;
        let v0 = 2.0 * load0.weight() * l.powi(3) / (PI.powi(4) * base.bending_stiffness());
        for alpha in [0.1f64, 0.25, 1.0 / 3.0, 0.5, 0.8, 1.0 / 5.0, 1.7] {
            let speed = alpha * 2.0 * beam.fundamental_frequency_hz() * l;
            let load = MovingLoad { speed, ..load0 };
            let r = beam
                .response(
                    &load,
                    ModalOptions {
                        points: 50,
                        ..beam.modal_options()
                    },
                )
                .unwrap();
            let expected =
                v0 * 2.0 * alpha / (1.0 - alpha * alpha).abs() * (PI / (2.0 * alpha)).cos().abs();
            let got = r.residual_mode_amplitudes[0];
            assert!(
                (got - expected).abs() < 1e-9 * v0,
                "α = {alpha}: {got} vs {expected}"
            );
            if (alpha - 1.0 / 3.0).abs() < 1e-12 || (alpha - 0.2).abs() < 1e-12 {
                assert!(got < 1e-9 * v0);
            }
            assert!(r.left_span);
        }
    }

    #[test]
    fn resonant_speed_is_continuous() {
        // α = 1 exactly and α = 1 ± 1e-7: the responses differ by O(1e-7) of the peak (the
        // closed form's 1/(1 − α²) would lose ~9 digits here).
        let base = table4();
        let beam = BeamModel::new(&base, 3).unwrap();
        let load0 = preset("table4").unwrap().load;
        let speed_at = |alpha: f64| alpha * 2.0 * beam.fundamental_frequency_hz() * base.span;
        let run = |alpha: f64| {
            beam.response(
                &MovingLoad {
                    speed: speed_at(alpha),
                    ..load0
                },
                ModalOptions {
                    points: 201,
                    ..beam.modal_options()
                },
            )
            .unwrap()
        };
        let at = run(1.0);
        let peak = at.trajectory.max_abs_deflection();
        for alpha in [1.0 - 1e-7, 1.0 + 1e-7] {
            let near = run(alpha);
            let worst = at
                .trajectory
                .deflection_down
                .iter()
                .zip(&near.trajectory.deflection_down)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(worst < 1e-6 * peak, "{worst} vs {peak}");
        }
        // And the resonant closed form (α = j term) agrees with the propagation.
        let t = &at.trajectory;
        for k in (0..t.len()).step_by(20) {
            let reference =
                beam.fryba_undamped(load0.weight(), speed_at(1.0), t.load_x[k], t.time[k]);
            assert!((t.deflection_down[k] - reference).abs() < 1e-9 * peak);
        }
    }

    #[test]
    fn residual_amplitude_is_the_free_vibration_peak() {
        // One mode, load leaving the span: w(l/2, t) = q₁(t), so the sampled peak over one
        // period equals the modal semi-amplitude within the sampling error 1 − cos(π/64).
        let beam = BeamModel::new(&table4(), 1).unwrap();
        let r = beam
            .response(&preset("table4").unwrap().load, beam.modal_options())
            .unwrap();
        let a1 = r.residual_mode_amplitudes[0];
        assert!(r.residual_amplitude <= a1 * (1.0 + 1e-12));
        assert!(r.residual_amplitude >= a1 * (1.0 - 1.3e-3));
        // A ride that stops on the span vibrates about the static state there: a very slow
        // stop leaves (almost) nothing.
        let slow = MovingLoad {
            speed: 1e-4,
            distance: 10.0,
            ..preset("table4").unwrap().load
        };
        let r = beam.response(&slow, beam.modal_options()).unwrap();
        assert!(!r.left_span && r.residual_reference_x == 10.0);
        let static_at_stop = beam.static_midspan_deflection(slow.weight());
        assert!(r.residual_amplitude < 1e-3 * static_at_stop);
    }

    #[test]
    fn damping_reduces_the_residual_and_convergence_is_reported() {
        let load = preset("table4").unwrap().load;
        let undamped = BeamModel::new(&table4(), 20).unwrap();
        let damped = BeamModel::new(&table4().with_damping_ratio(0.05), 20).unwrap();
        let options = ModalOptions {
            points: 501,
            ..undamped.modal_options()
        };
        let a = undamped.response(&load, options).unwrap();
        let b = damped.response(&load, options).unwrap();
        assert!(b.residual_amplitude < a.residual_amplitude);
        // Beam modes under the load fall off as j⁻⁴: dropping modes 11–20 changes the answer
        // by at most v₀ Σ_{j=11}^{20} j⁻⁴ ≈ v₀ (10⁻³ − 20⁻³)/3 ≈ 2.9e-4 v₀ (integral bound), and
        // the peak is ≈ v₀ (Σ_{odd} j⁻⁴ = π⁴/96 at mid-span): so < 3e-4 of the peak, and
        // not zero.
        let ratio = a.truncation_change / a.trajectory.max_abs_deflection();
        assert!(ratio < 3e-4 && ratio > 1e-6, "{ratio}");
    }

    #[test]
    fn moving_mass_tends_to_moving_force_as_the_mass_vanishes() {
        // P fixed at 883 N while the inertia mass shrinks (g scaled up): the moving-mass
        // answer approaches the moving force linearly in m.
        let base = Conductor {
            span: 20.0,
            ..table4()
        };
        let beam = BeamModel::new(&base, 4).unwrap();
        let force_load = MovingLoad {
            speed: 2.0,
            distance: 20.0,
            ..preset("table4").unwrap().load
        };
        let options = ModalOptions {
            points: 101,
            ..beam.modal_options()
        };
        let gap = |mass: f64| {
            crate::cable::modal::inertia_gap(
                |load, o| beam.response(load, o).unwrap(),
                &force_load,
                options,
                mass,
            )
        };
        let (g1, g2) = (gap(9.0), gap(0.9));
        assert!(g1 > 1e-6, "the inertia must matter at 9 kg: {g1}");
        assert!((g1 / g2 - 10.0).abs() < 1.5, "{g1} {g2}");
        assert!(gap(1e-6) < 1e-6);
    }

    #[test]
    fn eq17_as_published_grows_with_the_number_of_modes() {
        let p = preset("table4").unwrap();
        let one = beam_as_published_eq17(&p.conductor, &p.load, 1, 201).unwrap();
        let many = beam_as_published_eq17(&p.conductor, &p.load, 40, 201).unwrap();
        // Prefactor P/(2π² μ l) = 882.9/(2π² × 61.63 × 131) = 5.54e-3 (hand); with one mode
        // the bracket under the load is sin²(πX) − α sin(ω₁t) sin(πX), whose peak lies in
        // [1, 1 + α], α = 0.104.
        let ratio = one.max_abs_deflection() / 5.54e-3;
        assert!(ratio > 0.995 && ratio < 1.11, "{ratio}");
        assert!(many.max_abs_deflection() > 10.0 * one.max_abs_deflection());
    }

    /// Issue 12 bug: `ModalOptions.modes` was silently ignored (the model's N used instead).
    #[test]
    fn response_refuses_a_number_of_modes_other_than_the_models() {
        let p = preset("table4").unwrap();
        let beam = BeamModel::new(&p.conductor, 4).unwrap();
        let e = beam
            .response(
                &p.load,
                ModalOptions {
                    modes: 50,
                    ..ModalOptions::default()
                },
            )
            .unwrap_err();
        assert_eq!(e.name, "modes");
        assert_eq!(e.value, 50.0);
        assert!(beam.response(&p.load, beam.modal_options()).is_ok());
    }
}
