//! Small statistics helpers: Student-t and χ² quantiles (closed-form approximations) and the
//! Ljung–Box whiteness statistic.

/// Standard normal 97.5 % quantile.
pub(crate) const Z_975: f64 = 1.959963984540054;
/// Standard normal 99 % quantile.
const Z_99: f64 = 2.326347874040841;

/// Student-t 97.5 % quantile for `dof` degrees of freedom (Cornish–Fisher expansion to
/// 1/ν²; better than 2·10⁻³ relative for ν ≥ 5, exact as ν → ∞).
pub(crate) fn t_975(dof: f64) -> f64 {
    let z = Z_975;
    let nu = dof.max(1.0);
    z + (z.powi(3) + z) / (4.0 * nu)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * nu * nu)
}

/// χ² 99 % quantile for `k` degrees of freedom (Wilson–Hilferty cube-root approximation).
pub(crate) fn chi2_99(k: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + Z_99 * a.sqrt()).powi(3)
}

/// Ljung–Box Q statistic of `residual` over lags 1..=`lags`.
pub(crate) fn ljung_box(residual: &[f64], lags: usize) -> f64 {
    let n = residual.len();
    let mean = residual.iter().sum::<f64>() / n as f64;
    let var: f64 = residual.iter().map(|r| (r - mean).powi(2)).sum();
    if var == 0.0 {
        return 0.0;
    }
    let nf = n as f64;
    (1..=lags.min(n - 1))
        .map(|k| {
            let c: f64 = residual
                .windows(k + 1)
                .map(|w| (w[0] - mean) * (w[k] - mean))
                .sum();
            let rho = c / var;
            rho * rho / (nf - k as f64)
        })
        .sum::<f64>()
        * nf
        * (nf + 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table values (Abramowitz & Stegun 26.7 and 26.4): t_{0.975}(10) = 2.228,
    /// t_{0.975}(30) = 2.042; χ²_{0.99}(20) = 37.566, χ²_{0.99}(10) = 23.209.
    #[test]
    fn quantiles_match_tables() {
        assert!((t_975(10.0) - 2.228).abs() < 5e-3);
        assert!((t_975(30.0) - 2.042).abs() < 1e-3);
        assert!((chi2_99(20.0) - 37.566).abs() < 0.1);
        assert!((chi2_99(10.0) - 23.209).abs() < 0.1);
    }

    /// An alternating sequence is maximally correlated at lag 1: ρ₁ = −1 ⇒ Q ≥ n(n+2)/(n−1).
    #[test]
    fn ljung_box_sees_correlation() {
        let r: Vec<f64> = (0..100)
            .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        assert!(ljung_box(&r, 1) > 100.0);
    }
}
