//! Classical fourth-order Runge–Kutta (Kutta 1901) on a fixed step, for fixed-size states
//! ([`super::System`], used by [`super::integrate`]) and for N-dimensional states given as
//! slices ([`DynSystem`], used by the cable models whose state size is only known at run time:
//! the modal moving-mass solver and the continuous two spring-mass model).
//!
//! One step from (t, y) with step h:
//! k₁ = f(t, y), k₂ = f(t + h/2, y + h/2 k₁), k₃ = f(t + h/2, y + h/2 k₂),
//! k₄ = f(t + h, y + h k₃), y ← y + h/6 (k₁ + 2k₂ + 2k₃ + k₄). Local error O(h⁵), global O(h⁴).

use super::{System, axpy};

/// An ODE y' = f(t, y) with a state of [`DynSystem::dimension`] components, as slices.
pub trait DynSystem {
    /// Number of state components.
    fn dimension(&self) -> usize;
    /// Writes f(t, y) into `dy` (both of length [`DynSystem::dimension`]).
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]);
}

/// Stage storage of [`step`], allocated once per run.
#[derive(Debug, Clone, PartialEq)]
pub struct Rk4Workspace {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
}

impl Rk4Workspace {
    /// Storage for a state of `dimension` components.
    #[must_use]
    pub fn new(dimension: usize) -> Self {
        Self {
            k1: vec![0.0; dimension],
            k2: vec![0.0; dimension],
            k3: vec![0.0; dimension],
            k4: vec![0.0; dimension],
            stage: vec![0.0; dimension],
        }
    }
}

/// One classical RK4 step of `system` from (t, y) of size `h`, in place (module docs give the
/// formulas, evaluated in that order: y + 0.5 h k, then y += h/6 (k₁ + 2k₂ + 2k₃ + k₄)).
///
/// # Panics
/// If `y` or the workspace does not have the system's dimension.
pub fn step<S: DynSystem + ?Sized>(
    system: &S,
    t: f64,
    y: &mut [f64],
    h: f64,
    work: &mut Rk4Workspace,
) {
    let n = system.dimension();
    assert!(y.len() == n && work.k1.len() == n, "RK4 state size");
    let Rk4Workspace {
        k1,
        k2,
        k3,
        k4,
        stage,
    } = work;
    system.rhs(t, y, k1);
    for i in 0..n {
        stage[i] = y[i] + 0.5 * h * k1[i];
    }
    system.rhs(t + 0.5 * h, stage, k2);
    for i in 0..n {
        stage[i] = y[i] + 0.5 * h * k2[i];
    }
    system.rhs(t + 0.5 * h, stage, k3);
    for i in 0..n {
        stage[i] = y[i] + h * k3[i];
    }
    system.rhs(t + h, stage, k4);
    for i in 0..n {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/// One classical RK4 step of a fixed-size `system` from (t, y) with k₁ = f(t, y) already
/// known, of size `h`: the new state (weights 1/6, 1/3, 1/3, 1/6).
#[inline(always)]
pub(crate) fn step_fixed<const N: usize, S: System<N>>(
    system: &S,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k2 = system.derivative(t + 0.5 * h, &axpy(y, h, &[(0.5, k1)]));
    let k3 = system.derivative(t + 0.5 * h, &axpy(y, h, &[(0.5, &k2)]));
    let k4 = system.derivative(t + h, &axpy(y, h, &[(1.0, &k3)]));
    axpy(
        y,
        h,
        &[
            (1.0 / 6.0, k1),
            (1.0 / 3.0, &k2),
            (1.0 / 3.0, &k3),
            (1.0 / 6.0, &k4),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y'' = −y as (y, y'), exact solution (cos t, −sin t) from (1, 0).
    struct Oscillator;

    impl DynSystem for Oscillator {
        fn dimension(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -y[0];
        }
    }

    fn error_at_one(steps: usize) -> f64 {
        let mut y = [1.0, 0.0];
        let mut work = Rk4Workspace::new(2);
        let h = 1.0 / steps as f64;
        for k in 0..steps {
            step(&Oscillator, k as f64 * h, &mut y, h, &mut work);
        }
        (y[0] - 1f64.cos()).hypot(y[1] + 1f64.sin())
    }

    #[test]
    fn slice_rk4_is_fourth_order() {
        // Global error ∝ h⁴: halving h divides it by 16 (to within 10 %).
        let ratio = error_at_one(20) / error_at_one(40);
        assert!((ratio / 16.0 - 1.0).abs() < 0.1, "{ratio}");
        assert!(error_at_one(40) < 1e-7);
    }

    #[test]
    fn slice_and_fixed_rk4_agree_on_a_linear_system() {
        struct Fixed;
        impl System<2> for Fixed {
            fn derivative(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
                [y[1], -y[0]]
            }
        }
        let y0 = [1.0, 0.0];
        let k1 = Fixed.derivative(0.0, &y0);
        let fixed = step_fixed(&Fixed, 0.0, &y0, &k1, 0.1);
        let mut y = y0;
        step(&Oscillator, 0.0, &mut y, 0.1, &mut Rk4Workspace::new(2));
        // Same method, different summation order: agree to rounding.
        assert!((fixed[0] - y[0]).abs() < 1e-15 && (fixed[1] - y[1]).abs() < 1e-15);
    }
}
