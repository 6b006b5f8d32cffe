//! The Dormand–Prince 5(4) pair (Dormand & Prince 1980, *J. Comput. Appl. Math.* 6, 19–26)
//! with Hairer's continuous extension (DOPRI5's CONTD5; Hairer, Nørsett & Wanner, *Solving
//! ODEs I*, 2nd ed., §II.5–II.6): one step and its dense rows.

use super::{System, axpy, hermite_rows};

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980; Hairer et al., Table II.5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error estimate: 5th-order minus embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's DOPRI5, subroutine CONTD5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// One Dormand–Prince 5(4) step from (t, y) with k1 = f(t, y): the 5th-order y_new,
/// k7 = f(t + h, y_new), the error vector and the stages needed by the dense output.
#[inline(always)]
pub(super) fn step<const N: usize, S: System<N>>(
    system: &S,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> ([f64; N], [f64; N], [f64; N], [[f64; N]; 7]) {
    let k2 = system.derivative(t + C2 * h, &axpy(y, h, &[(A21, k1)]));
    let k3 = system.derivative(t + C3 * h, &axpy(y, h, &[(A31, k1), (A32, &k2)]));
    let k4 = system.derivative(
        t + C4 * h,
        &axpy(y, h, &[(A41, k1), (A42, &k2), (A43, &k3)]),
    );
    let k5 = system.derivative(
        t + C5 * h,
        &axpy(y, h, &[(A51, k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
    );
    let k6 = system.derivative(
        t + h,
        &axpy(
            y,
            h,
            &[(A61, k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
        ),
    );
    let y_new = axpy(
        y,
        h,
        &[(A71, k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
    );
    let k7 = system.derivative(t + h, &y_new);
    let err: [f64; N] = core::array::from_fn(|i| {
        h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
    });
    (y_new, k7, err, [*k1, k2, k3, k4, k5, k6, k7])
}

/// Dense rows (see [`DenseStep`]) of a DOPRI5 step from its stages (CONTD5).
pub(super) fn dense<const N: usize>(
    y0: &[f64; N],
    y1: &[f64; N],
    k: &[[f64; N]; 7],
    h: f64,
) -> [[f64; N]; 7] {
    let mut rows = hermite_rows(y0, y1, &k[0], &k[6], h);
    rows[3] = core::array::from_fn(|i| {
        h * (D1 * k[0][i]
            + D3 * k[2][i]
            + D4 * k[3][i]
            + D5 * k[4][i]
            + D6 * k[5][i]
            + D7 * k[6][i])
    });
    rows
}
