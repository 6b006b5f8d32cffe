//! Numerical quadrature.

/// Composite Gauss–Legendre quadrature (5 points per panel, `panels` equal panels) of `f` over
/// `[a, b]`. Exact for polynomials of degree ≤ 9 on each panel; error O(h¹⁰) for smooth `f`.
pub fn gauss_legendre(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    // Nodes and weights on [-1, 1] (Abramowitz & Stegun 25.4.29).
    const X: [f64; 5] = [
        0.0,
        0.538_469_310_105_683_1,
        -0.538_469_310_105_683_1,
        0.906_179_845_938_664,
        -0.906_179_845_938_664,
    ];
    const W: [f64; 5] = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
        0.236_926_885_056_189_1,
    ];
    let panels = panels.max(1);
    let h = (b - a) / panels as f64;
    let mut total = 0.0;
    for k in 0..panels {
        let mid = a + (k as f64 + 0.5) * h;
        let panel: f64 = X
            .iter()
            .zip(W.iter())
            .map(|(x, w)| w * f(mid + 0.5 * h * x))
            .sum();
        total += 0.5 * h * panel;
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_is_exact_for_degree_nine() {
        // ∫₀¹ x⁹ dx = 1/10 exactly, on a single panel.
        let v = gauss_legendre(|x| x.powi(9), 0.0, 1.0, 1);
        assert!((v - 0.1).abs() < 1e-15);
        // ∫₀^π sin = 2.
        let s = gauss_legendre(f64::sin, 0.0, std::f64::consts::PI, 8);
        assert!((s - 2.0).abs() < 1e-13);
    }
}
