//! The Expliner robot balancing on one pulley unit (thesis §3.2, physics.md §8).
//!
//! A rigid body pivots at P (the pulley on the cable). Body frame: x forward (direction of
//! travel), y up when θ = 0. Mass m_t sits at (0, +l_up), the counterweight m_act at
//! (−l_act, −l_low); l_act is positive **rearward** and is moved by the counterweight
//! actuator. θ is the body's rotation about P, positive counter-clockwise, zero when the l_up
//! link points straight up. With the pivot's absolute acceleration (Ẍ, Ÿ) prescribed
//! (x forward, y up), Lagrange's equation gives (physics.md §8):
//!
//! I_P θ'' = (g + Ÿ)[(m_t l_up − m_act l_low) sin θ + m_act l_act cos θ]
//!         + Ẍ [(m_t l_up − m_act l_low) cos θ − m_act l_act sin θ]
//!         − 2 m_act l_act l̇_act θ' + m_act l_low l̈_act − c_θ θ',
//!
//! I_P = J_p + m_t l_up² + m_act (l_low² + l_act²).
//!
//! With B = m_act l_low − m_t l_up, C = m_act l_act, D = √(B² + C²), the gravity torque is
//! g D sin(θ_eq − θ) and the potential energy −g D cos(θ − θ_eq): the equilibrium is
//! θ_eq = atan2(C, B) (thesis eq. 33's atan picks the wrong branch when l_low < R l_up,
//! R = m_t / m_act) and the small-oscillation frequency ω = √(g D / I_P).
//!
//! | parameter | unit | domain | Table 7 |
//! |---|---|---|---|
//! | `m_t` | kg | (0, 1e6] | 10 |
//! | `m_act` | kg | (0, 1e6] | 25 |
//! | `l_up` | m | [0, 1000] | 0.125 |
//! | `l_low` | m | [0, 1000] | 0.75 |
//! | `l_act` | m | [0, 1000] | 0.75 (riding phase) |
//! | `pulley_inertia` J_p | kg m² | [0, 1e9] | 0 (not in the thesis) |
//! | `damping_ratio` ζ | – | [0, 1) | 0 (not in the thesis) |
//! | `gravity` g | m/s² | (0, 1000] | 9.81 |
//! | `roll_inertia` | kg m² | (0, 1e9] | unset: derived (physics.md §15; coupled modes only) |
//!
//! The damping is given as a ratio at the riding configuration and applied as the constant
//! rotational damping c_θ = 2 ζ √(g D I_P) (N m s/rad), so it stays the same physical damper
//! when the counterweight moves.

use crate::STANDARD_GRAVITY;
use crate::error::{ParameterError, require_non_negative, require_positive};
use core::f64::consts::PI;
use serde::{Deserialize, Serialize};

/// Largest gravitational acceleration a robot may be given, m/s² (about 100 g): the real range
/// (the Moon's 1.6, Jupiter's 25) with room to spare; 1e308 made every derived number infinite.
pub const MAX_GRAVITY: f64 = 1000.0;

/// Largest mass m_t or m_act, kg (a thousand tonnes: far beyond any cable robot or cabin).
pub const MAX_MASS: f64 = 1e6;
/// Largest link length or counterweight offset (l_up, l_low, l_act), m.
pub const MAX_LENGTH: f64 = 1e3;
/// Largest pulley inertia J_p, kg m².
pub const MAX_INERTIA: f64 = 1e9;

/// `length` if it is in [0, [`MAX_LENGTH`]] m, else an error naming `name`.
///
/// # Errors
/// [`ParameterError`] naming `name`.
pub fn require_length(name: &str, length: f64) -> Result<f64, ParameterError> {
    require_non_negative(name, length, "m")?;
    if length > MAX_LENGTH {
        return Err(ParameterError::new(
            name,
            length,
            "m",
            format!("[0, {MAX_LENGTH}]"),
        ));
    }
    Ok(length)
}

/// Parameters of the rocking robot (see the module table for units and domains). In a
/// scenario they are the `[robot]` section, key for key (missing keys from Table 7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotParameters {
    /// Mass of the pulley units away from the cable, m_t, kg.
    pub m_t: f64,
    /// Counterweight mass, m_act, kg.
    pub m_act: f64,
    /// Upper link length (to m_t), l_up, m.
    pub l_up: f64,
    /// Lower link length (counterweight's drop below the pivot), l_low, m.
    pub l_low: f64,
    /// Counterweight's rearward offset in the riding phase, l_act, m.
    pub l_act: f64,
    /// Pulley/frame inertia about the pivot, J_p, kg m².
    pub pulley_inertia: f64,
    /// Rotational damping ratio ζ at the riding configuration (dimensionless).
    pub damping_ratio: f64,
    /// Gravitational acceleration g, m/s².
    pub gravity: f64,
    /// Roll inertia about the cable axis through the pivot, kg m² (physics.md §15; read by
    /// the coupled out-of-plane modes only). Unset: derived from the point masses at the
    /// equilibrium angle plus J_p ([`RobotParameters::roll_inertia_model`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub roll_inertia: Option<f64>,
}

impl Default for RobotParameters {
    fn default() -> Self {
        Self::table7()
    }
}

impl RobotParameters {
    /// The thesis's Table 7 robot: m_t = 10 kg, m_act = 25 kg, l_up = 0.125 m,
    /// l_low = 0.75 m, l_act = 0.75 m; J_p = 0, ζ = 0, g = 9.81 m/s².
    pub fn table7() -> Self {
        Self {
            m_t: 10.0,
            m_act: 25.0,
            l_up: 0.125,
            l_low: 0.75,
            l_act: 0.75,
            pulley_inertia: 0.0,
            damping_ratio: 0.0,
            gravity: STANDARD_GRAVITY,
            roll_inertia: None,
        }
    }

    /// Checks every field against its domain (module table); the error names the field.
    /// Also rejects configurations without a unique stable equilibrium (B = C = 0).
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_positive("m_t", self.m_t, "kg")?;
        require_positive("m_act", self.m_act, "kg")?;
        for (name, mass) in [("m_t", self.m_t), ("m_act", self.m_act)] {
            if mass > MAX_MASS {
                return Err(ParameterError::new(
                    name,
                    mass,
                    "kg",
                    format!("(0, {MAX_MASS:e}]"),
                ));
            }
        }
        for (name, length) in [
            ("l_up", self.l_up),
            ("l_low", self.l_low),
            ("l_act", self.l_act),
        ] {
            require_length(name, length)?;
        }
        require_non_negative("pulley_inertia", self.pulley_inertia, "kg m²")?;
        if self.pulley_inertia > MAX_INERTIA {
            return Err(ParameterError::new(
                "pulley_inertia",
                self.pulley_inertia,
                "kg m²",
                format!("[0, {MAX_INERTIA:e}]"),
            ));
        }
        if let Some(roll) = self.roll_inertia {
            require_positive("roll_inertia", roll, "kg m²")?;
            if roll > MAX_INERTIA {
                return Err(ParameterError::new(
                    "roll_inertia",
                    roll,
                    "kg m²",
                    format!("(0, {MAX_INERTIA:e}]"),
                ));
            }
        }
        let z = self.damping_ratio;
        if !(z.is_finite() && (0.0..1.0).contains(&z)) {
            return Err(ParameterError::new("damping_ratio", z, "", "[0, 1)"));
        }
        if !(self.gravity.is_finite() && self.gravity > 0.0 && self.gravity <= MAX_GRAVITY) {
            return Err(ParameterError::new(
                "gravity",
                self.gravity,
                "m/s²",
                format!("(0, {MAX_GRAVITY}]"),
            ));
        }
        if self.restoring_moment(self.l_act) <= 1e-12 * self.m_act * self.l_low.max(self.l_up) {
            return Err(ParameterError::new(
                "l_act",
                self.l_act,
                "m",
                "values giving a restoring moment: m_act l_low ≠ m_t l_up or l_act > 0",
            ));
        }
        if self.inertia(self.l_act) <= 0.0 {
            return Err(ParameterError::new(
                "pulley_inertia",
                self.pulley_inertia,
                "kg m²",
                "values giving I_P > 0 (all lengths are zero)",
            ));
        }
        Ok(())
    }

    /// B = m_act l_low − m_t l_up, kg m.
    pub fn moment_b(&self) -> f64 {
        self.m_act * self.l_low - self.m_t * self.l_up
    }

    /// D = √(B² + C²), C = m_act l_act: the gravity moment per unit g, kg m.
    pub fn restoring_moment(&self, l_act: f64) -> f64 {
        self.moment_b().hypot(self.m_act * l_act)
    }

    /// Moment of inertia about the pivot, I_P = J_p + m_t l_up² + m_act (l_low² + l_act²),
    /// kg m².
    pub fn inertia(&self, l_act: f64) -> f64 {
        self.pulley_inertia
            + self.m_t * self.l_up * self.l_up
            + self.m_act * (self.l_low * self.l_low + l_act * l_act)
    }

    /// Positions of the two masses relative to the pivot P in the robot's frame (x forward,
    /// y up), m, at rotation `theta` (rad) and counterweight offset `l_act` (m): m_t at the
    /// body point (0, l_up) and m_act at (−l_act, −l_low), both rotated by θ counter-clockwise
    /// (the module's body frame). For drawing the robot to scale.
    pub fn mass_positions(&self, theta: f64, l_act: f64) -> ([f64; 2], [f64; 2]) {
        let (s, c) = theta.sin_cos();
        let rotate = |x: f64, y: f64| [x * c - y * s, x * s + y * c];
        (rotate(0.0, self.l_up), rotate(-l_act, -self.l_low))
    }

    /// Equilibrium angle θ_eq = atan2(m_act l_act, B), rad, for counterweight offset `l_act`.
    pub fn equilibrium_angle(&self, l_act: f64) -> f64 {
        (self.m_act * l_act).atan2(self.moment_b())
    }

    /// Thesis eq. 33 **as published**: θ_eq = atan(−l_act / (R l_up − l_low)), R = m_t/m_act,
    /// rad. Equals [`RobotParameters::equilibrium_angle`] only when l_low > R l_up; otherwise
    /// it returns the unstable branch shifted by π.
    pub fn equilibrium_angle_as_published(&self, l_act: f64) -> f64 {
        let r = self.m_t / self.m_act;
        (-l_act / (r * self.l_up - self.l_low)).atan()
    }

    /// Linearised natural angular frequency ω = √(g D / I_P), rad/s, at offset `l_act` (m).
    pub fn natural_angular_frequency(&self, l_act: f64) -> f64 {
        (self.gravity * self.restoring_moment(l_act) / self.inertia(l_act)).sqrt()
    }

    /// Linearised natural frequency f = ω / 2π, Hz, at offset `l_act` (m).
    pub fn natural_frequency_hz(&self, l_act: f64) -> f64 {
        self.natural_angular_frequency(l_act) / (2.0 * PI)
    }

    /// The same robot scaled geometrically so that its natural frequency at its riding l_act
    /// is `frequency_hz`: every length × λ and J_p × λ² with λ = (f / f_target)². D grows
    /// as λ and I_P as λ², so ω scales as 1/√λ, while θ_eq (a ratio of moments) and the
    /// linear gain δ_static / a = cos φ / g stay the same: the nonlinear equation keeps its
    /// shape in dimensionless time. Returns λ with the robot.
    ///
    /// # Errors
    /// [`ParameterError`] naming `frequency_hz` unless finite and > 0, or the robot's own
    /// field errors from [`RobotParameters::validate`].
    pub fn scaled_to_frequency(&self, frequency_hz: f64) -> Result<(Self, f64), ParameterError> {
        self.validate()?;
        require_positive("frequency_hz", frequency_hz, "Hz")?;
        let ratio = self.natural_frequency_hz(self.l_act) / frequency_hz;
        let lambda = ratio * ratio;
        Ok((
            Self {
                l_up: self.l_up * lambda,
                l_low: self.l_low * lambda,
                l_act: self.l_act * lambda,
                pulley_inertia: self.pulley_inertia * lambda * lambda,
                ..*self
            },
            lambda,
        ))
    }

    /// Constant rotational damping c_θ = 2 ζ √(g D I_P) at the riding l_act, N m s/rad.
    pub fn rotational_damping(&self) -> f64 {
        2.0 * self.damping_ratio
            * (self.gravity * self.restoring_moment(self.l_act) * self.inertia(self.l_act)).sqrt()
    }

    /// Angular acceleration θ'' (rad/s²) from the equation of motion (module docs) for state
    /// (θ, θ') (rad, rad/s), pivot acceleration (Ẍ, Ÿ) (m/s², x forward, y up) and
    /// counterweight (l_act, l̇_act, l̈_act) (m, m/s, m/s²). `c_theta` is the rotational
    /// damping, N m s/rad.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn angular_acceleration(
        &self,
        theta: f64,
        theta_dot: f64,
        pivot_ax: f64,
        pivot_ay: f64,
        l_act: f64,
        l_act_dot: f64,
        l_act_ddot: f64,
        c_theta: f64,
    ) -> f64 {
        let (s, c) = theta.sin_cos();
        let upper = self.m_t * self.l_up - self.m_act * self.l_low;
        let mc = self.m_act * l_act;
        let torque = (self.gravity + pivot_ay) * (upper * s + mc * c)
            + pivot_ax * (upper * c - mc * s)
            - 2.0 * mc * l_act_dot * theta_dot
            + self.m_act * self.l_low * l_act_ddot
            - c_theta * theta_dot;
        torque / self.inertia(l_act)
    }

    /// Mechanical energy with the pivot at rest and l_act constant, J, measured from the
    /// equilibrium: E = ½ I_P θ'² + g D (1 − cos(θ − θ_eq)).
    pub fn energy(&self, theta: f64, theta_dot: f64, l_act: f64) -> f64 {
        let d = self.restoring_moment(l_act);
        let delta = theta - self.equilibrium_angle(l_act);
        // 1 − cos δ = 2 sin²(δ/2) keeps full precision for small δ.
        let half = (0.5 * delta).sin();
        0.5 * self.inertia(l_act) * theta_dot * theta_dot + 2.0 * self.gravity * d * half * half
    }

    /// Semi-amplitude of the free, undamped oscillation with energy `energy` (J, from
    /// [`RobotParameters::energy`]) at offset `l_act`, rad: the turning point where
    /// g D (1 − cos A) = E, i.e. A = 2 asin(√(E / 2gD)). `None` if E ≥ 2 g D (the body
    /// goes over the top and rotates instead of rocking).
    pub fn amplitude_from_energy(&self, energy: f64, l_act: f64) -> Option<f64> {
        let ratio = energy / (2.0 * self.gravity * self.restoring_moment(l_act));
        if ratio < 1.0 {
            Some(2.0 * ratio.max(0.0).sqrt().asin())
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table7_equilibrium_and_frequency() {
        // Independent hand calculation: B = 25·0.75 − 10·0.125 = 17.5 kg m, C = 18.75 kg m,
        // θ_eq = atan(18.75/17.5) = 46.9749°; I_P = 10·0.125² + 25·(2·0.75²) = 28.28125 kg m²,
        // D = √(17.5² + 18.75²) = 25.6479 kg m, f = √(9.81 D / I_P)/2π = 0.47472 Hz
        // (physics.md §8: 46.975°, 0.4747 Hz).
        let r = RobotParameters::table7();
        r.validate().unwrap();
        let theta = r.equilibrium_angle(r.l_act).to_degrees();
        assert!((theta - (18.75f64 / 17.5).atan().to_degrees()).abs() < 1e-12);
        assert!((theta - 46.975).abs() < 5e-4);
        let f = r.natural_frequency_hz(r.l_act);
        let d = (17.5f64 * 17.5 + 18.75 * 18.75).sqrt();
        assert!((f - (9.81 * d / 28.28125f64).sqrt() / (2.0 * PI)).abs() < 1e-14);
        assert!((f - 0.4747).abs() < 5e-5);
        // physics.md §8: 0.553 Hz with the counterweight home (l_act = 0): √(9.81·17.5/14.21875)/2π.
        let f0 = r.natural_frequency_hz(0.0);
        assert!((f0 - (9.81 * 17.5 / 14.21875f64).sqrt() / (2.0 * PI)).abs() < 1e-14);
        assert!((f0 - 0.553).abs() < 5e-4);
    }

    #[test]
    fn equilibrium_is_the_stable_zero_of_the_torque() {
        // For several parameter sets (including l_low < R l_up, B < 0), find the potential
        // minimum by brute-force scan of the gravity torque, independently of atan2.
        let sets = [
            RobotParameters::table7(),
            RobotParameters {
                l_low: 0.02,
                ..RobotParameters::table7()
            }, // B = 0.5 − 1.25 < 0
            RobotParameters {
                l_low: 0.0,
                l_act: 0.3,
                ..RobotParameters::table7()
            },
            RobotParameters {
                l_act: 0.0,
                ..RobotParameters::table7()
            },
            RobotParameters {
                m_t: 40.0,
                m_act: 5.0,
                l_up: 0.5,
                l_low: 0.1,
                l_act: 0.4,
                ..RobotParameters::table7()
            },
        ];
        for r in sets {
            r.validate().unwrap();
            let potential = |th: f64| {
                // V = g[m_t l_up cos θ + m_act (−l_act sin θ − l_low cos θ)] (heights of the masses).
                r.gravity
                    * (r.m_t * r.l_up * th.cos()
                        + r.m_act * (-r.l_act * th.sin() - r.l_low * th.cos()))
            };
            let n = 200_000;
            let (mut best, mut best_v) = (0.0, f64::INFINITY);
            for k in 0..n {
                let th = -PI + 2.0 * PI * f64::from(k) / f64::from(n);
                let v = potential(th);
                if v < best_v {
                    best_v = v;
                    best = th;
                }
            }
            let eq = r.equilibrium_angle(r.l_act);
            let diff = (eq - best + PI).rem_euclid(2.0 * PI) - PI;
            assert!(
                diff.abs() < 2.0 * PI / f64::from(n),
                "{r:?}: {eq} vs scan {best}"
            );
            let acc = r.angular_acceleration(eq, 0.0, 0.0, 0.0, r.l_act, 0.0, 0.0, 0.0);
            assert!(acc.abs() < 1e-13);
        }
    }

    #[test]
    fn published_eq33_picks_the_wrong_branch_when_b_is_negative() {
        let good = RobotParameters::table7();
        let e = good.equilibrium_angle(good.l_act);
        assert!((good.equilibrium_angle_as_published(good.l_act) - e).abs() < 1e-14);
        let bad = RobotParameters {
            l_low: 0.02,
            ..good
        };
        let diff = bad.equilibrium_angle(bad.l_act) - bad.equilibrium_angle_as_published(bad.l_act);
        assert!((diff.abs() - PI).abs() < 1e-12);
    }

    #[test]
    fn energy_gives_turning_point() {
        // At a turning point (θ' = 0) the amplitude from energy is exactly the offset.
        let r = RobotParameters::table7();
        let eq = r.equilibrium_angle(r.l_act);
        for a in [1e-6, 0.1, 1.0, 3.0] {
            let e = r.energy(eq + a, 0.0, r.l_act);
            let back = r.amplitude_from_energy(e, r.l_act).unwrap();
            assert!((back - a).abs() < 1e-12 * a.max(1.0), "{a}: {back}");
        }
        let e = r.energy(eq + PI, 0.1, r.l_act);
        assert!(r.amplitude_from_energy(e, r.l_act).is_none());
    }

    #[test]
    fn validate_names_fields() {
        let mut r = RobotParameters::table7();
        r.m_t = -1.0;
        assert_eq!(r.validate().unwrap_err().name, "m_t");
        let mut r = RobotParameters::table7();
        r.damping_ratio = 1.0;
        assert_eq!(r.validate().unwrap_err().name, "damping_ratio");
        let mut r = RobotParameters::table7();
        r.l_low = -0.1;
        assert_eq!(r.validate().unwrap_err().name, "l_low");
        // B = 0 and l_act = 0: no restoring moment.
        let r = RobotParameters {
            l_low: 0.05,
            l_act: 0.0,
            ..RobotParameters::table7()
        };
        assert_eq!(r.validate().unwrap_err().name, "l_act");
    }
}
