//! Validation of the inextensible catenary against closed forms, independent quadrature and
//! finite differences (physics.md §1).

use cableride::Error;
use cableride::cable::Catenary;
use cableride::numerics::gauss_legendre;
use cableride::path::Path;
use cableride::reference::TABLE2_SET1_SPAN;
use proptest::prelude::*;

/// Sag-to-span ratios spanning the required range 1e-6 ..= 1 and beyond.
const RATIOS: [f64; 9] = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0, 3.0];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn sag_equation_holds_to_1e_12() {
    // Defining equation s = a (cosh(L/2a) − 1), evaluated as 2a sinh²(L/4a) to avoid the
    // cancellation of cosh − 1 (an identity, not the library's code path).
    for span in [1.0, TABLE2_SET1_SPAN, 457.2] {
        for r in RATIOS {
            let sag = r * span;
            let c = Catenary::from_span_sag(span, sag).unwrap();
            let s = 2.0 * c.a() * (span / (4.0 * c.a())).sinh().powi(2);
            assert!(rel(s, sag) < 1e-12, "span {span}, s/L {r}: {}", rel(s, sag));
            assert!(rel(c.sag(), sag) < 1e-12);
            assert!(
                c.height(span).abs() < 1e-12 * span,
                "right support not at y = 0"
            );
        }
    }
}

#[test]
fn arc_length_matches_independent_quadrature() {
    // S = ∫₀ᴸ √(1 + y'²) dx with y' = sinh(x/a − b), by 200-panel Gauss–Legendre (error far
    // below 1e-12 for this analytic integrand).
    for r in RATIOS {
        let c = Catenary::from_span_sag(100.0, 100.0 * r).unwrap();
        let integrand = |x: f64| (1.0 + (x / c.a() - c.b()).sinh().powi(2)).sqrt();
        let q = gauss_legendre(integrand, 0.0, 100.0, 200);
        assert!(rel(c.length(), q) < 1e-12, "s/L {r}: {} vs {q}", c.length());
        let part = gauss_legendre(integrand, 13.0, 71.0, 200);
        assert!(rel(c.arc_length_between(13.0, 71.0), part) < 1e-12);
    }
}

#[test]
fn inverse_arc_length_round_trips() {
    for r in RATIOS {
        let c = Catenary::from_span_sag(TABLE2_SET1_SPAN, TABLE2_SET1_SPAN * r).unwrap();
        for i in 0..=100 {
            let x = TABLE2_SET1_SPAN * f64::from(i) / 100.0;
            let back = c.x_at_arc_length(c.arc_length_to(x));
            assert!(
                (back - x).abs() < 1e-9 * TABLE2_SET1_SPAN,
                "s/L {r}, x {x}: {back}"
            );
            let p = c.point_at_arc_length(c.arc_length_to(x));
            assert!((p.x - x).abs() < 1e-9 * TABLE2_SET1_SPAN);
            assert!((p.y - c.height(x)).abs() < 1e-9 * TABLE2_SET1_SPAN);
        }
    }
}

#[test]
fn slope_and_curvature_match_finite_differences() {
    // Central differences of y(x): tan φ ≈ (y₊ − y₋)/2h, κ ≈ y''/(1 + y'²)^{3/2} with
    // y'' ≈ (y₊ − 2y + y₋)/h². With h = 1e-4 L the truncation error y'''h²/6 stays below
    // 1e-7 and the round-off ε|y|/h² below 1e-7 relative to y'' for these spans.
    for r in [1e-3, 1e-2, 0.1, 0.5] {
        let span = 200.0;
        let c = Catenary::from_span_sag(span, span * r).unwrap();
        let h = 1e-4 * span;
        for i in 1..20 {
            let x = span * f64::from(i) / 20.0;
            let (ym, y0, yp) = (c.height(x - h), c.height(x), c.height(x + h));
            let d1 = (yp - ym) / (2.0 * h);
            let d2 = (yp - 2.0 * y0 + ym) / (h * h);
            let phi = c.slope_angle(x);
            assert!(
                (phi.tan() - d1).abs() < 1e-7 * (1.0 + d1.abs()),
                "slope at {x}"
            );
            let kappa = d2 / (1.0 + d1 * d1).powf(1.5);
            assert!(
                rel(c.curvature(x), kappa) < 1e-5,
                "curvature at {x}, s/L {r}"
            );
            let p = c.point_at_arc_length(c.arc_length_to(x));
            assert!(rel(p.curvature, c.curvature(x)) < 1e-9);
            assert!((p.sin_slope - phi.sin()).abs() < 1e-12);
        }
    }
}

#[test]
fn parabolic_limit() {
    // Series of s = a(cosh(L/2a) − 1) for a ≫ L: a = L²/(8s) + s/6 + O(s³/L²).
    for r in [1e-6, 1e-4, 1e-3] {
        let span = 300.0;
        let sag = r * span;
        let c = Catenary::from_span_sag(span, sag).unwrap();
        let series = span * span / (8.0 * sag) + sag / 6.0;
        assert!(
            rel(c.a(), series) < 10.0 * r * r,
            "s/L {r}: a {} vs {series}",
            c.a()
        );
        assert!(rel(c.a(), span * span / (8.0 * sag)) < 2.0 * r * r + 1e-15);
    }
}

#[test]
fn level_span_is_symmetric() {
    for r in [1e-4, 0.05, 0.7] {
        let span = 250.0;
        let c = Catenary::from_span_sag(span, span * r).unwrap();
        for i in 0..=50 {
            let x = span * f64::from(i) / 100.0;
            assert!((c.height(x) - c.height(span - x)).abs() < 1e-12 * span);
            assert!((c.slope_angle(x) + c.slope_angle(span - x)).abs() < 1e-12);
        }
        assert!(rel(c.lowest_point_x(), span / 2.0) < 1e-14);
        assert!(rel(c.arc_length_to(span / 2.0), c.length() / 2.0) < 1e-13);
        let (tl, tr) = c.support_tensions(100.0);
        assert!(rel(tl, tr) < 1e-13);
        assert!(rel(c.min_radius_of_curvature(), c.a()) < 1e-14);
    }
}

#[test]
fn constructions_agree_with_each_other() {
    let c = Catenary::from_span_sag(TABLE2_SET1_SPAN, 2.5).unwrap();
    let by_length = Catenary::from_span_length(TABLE2_SET1_SPAN, c.length()).unwrap();
    assert!(rel(by_length.a(), c.a()) < 1e-9);
    assert!(rel(by_length.sag(), 2.5) < 1e-9);
    let by_length_sag = Catenary::from_length_sag(c.length(), 2.5).unwrap();
    assert!(rel(by_length_sag.span(), TABLE2_SET1_SPAN) < 1e-12);
    assert!(rel(by_length_sag.a(), c.a()) < 1e-10);
}

#[test]
fn thesis_table7_cable_from_length_and_sag() {
    // Table 7: "cable length 274 m, sag 9.7 m". Independent check: the solved shape must have
    // exactly that arc length and sag; the support slope is atan(S/2a) with
    // a = (S²/4 − s²)/(2s) = 962.62 m, i.e. about 8.1° (physics.md §8: "slope ~8°").
    let c = Catenary::from_length_sag(274.0, 9.7).unwrap();
    assert!(rel(c.length(), 274.0) < 1e-13);
    assert!(rel(c.sag(), 9.7) < 1e-12);
    let a = (137.0f64.powi(2) - 9.7f64.powi(2)) / (2.0 * 9.7);
    assert!(rel(c.a(), a) < 1e-14);
    let (_, right) = c.support_slope_angles();
    assert!((right.to_degrees() - (137.0 / a).atan().to_degrees()).abs() < 1e-10);
    assert!((right.to_degrees() - 8.1).abs() < 0.05);
    assert!((c.span() - 273.08).abs() < 0.01, "span {}", c.span());
}

#[test]
fn inclined_span_meets_supports_and_sag_definition() {
    for h in [-30.0, -5.0, 0.5, 12.0, 40.0] {
        let span = 300.0;
        let sag = 6.0;
        let c = Catenary::inclined_from_span_sag(span, h, sag).unwrap();
        assert!(c.height(0.0).abs() < 1e-12 * span);
        assert!(
            (c.height(span) - h).abs() < 1e-10 * span,
            "h {h}: {}",
            c.height(span)
        );
        // Sag = max vertical chord-to-cable distance, found independently by a dense scan
        // (spacing 3 cm; the distance is flat at its maximum, so the scan is within ~1e-9).
        let scan = (0..=10_000)
            .map(|i| {
                let x = span * f64::from(i) / 10_000.0;
                h * x / span - c.height(x)
            })
            .fold(f64::NEG_INFINITY, f64::max);
        assert!((scan - sag).abs() < 1e-6, "h {h}: scan {scan}");
        assert!(rel(c.sag(), sag) < 1e-12);
        let by_length = Catenary::inclined_from_span_length(span, h, c.length()).unwrap();
        assert!(rel(by_length.a(), c.a()) < 1e-8);
        assert!(rel(by_length.b(), c.b()) < 1e-8);
    }
}

#[test]
fn inclined_reduces_to_level_at_zero_height() {
    let level = Catenary::from_span_sag(228.6, 6.8).unwrap();
    let tiny = Catenary::inclined_from_span_sag(228.6, 1e-9, 6.8).unwrap();
    assert!(rel(tiny.a(), level.a()) < 1e-10);
    assert!((tiny.b() - level.b()).abs() < 1e-10);
    let zero_by_length = Catenary::inclined_from_span_length(228.6, 0.0, level.length()).unwrap();
    assert!(rel(zero_by_length.a(), level.a()) < 1e-9);
    assert!((tiny.height(100.0) - level.height(100.0)).abs() < 1e-8);
}

#[test]
fn straight_path_and_catenary_path_agree_on_length() {
    let c = Catenary::from_span_sag(TABLE2_SET1_SPAN, 2.5).unwrap();
    assert!(rel(Path::length(&c), c.length()) < 1e-15);
    let end = c.point_at(c.length());
    assert!((end.x - TABLE2_SET1_SPAN).abs() < 1e-9);
}

fn param_name(e: Error) -> String {
    match e {
        Error::Parameter(p) => p.name,
        other => panic!("expected a parameter error, got {other}"),
    }
}

#[test]
fn bad_input_names_the_parameter() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    assert_eq!(
        param_name(Catenary::from_span_sag(0.0, 1.0).unwrap_err()),
        "span"
    );
    assert_eq!(
        param_name(Catenary::from_span_sag(-5.0, 1.0).unwrap_err()),
        "span"
    );
    assert_eq!(
        param_name(Catenary::from_span_sag(nan, 1.0).unwrap_err()),
        "span"
    );
    assert_eq!(
        param_name(Catenary::from_span_sag(inf, 1.0).unwrap_err()),
        "span"
    );
    assert_eq!(
        param_name(Catenary::from_span_sag(10.0, 0.0).unwrap_err()),
        "sag"
    );
    assert_eq!(
        param_name(Catenary::from_span_sag(10.0, nan).unwrap_err()),
        "sag"
    );
    assert_eq!(
        param_name(Catenary::from_span_length(10.0, 10.0).unwrap_err()),
        "length"
    );
    assert_eq!(
        param_name(Catenary::from_span_length(10.0, 9.0).unwrap_err()),
        "length"
    );
    assert_eq!(
        param_name(Catenary::from_length_sag(10.0, 5.0).unwrap_err()),
        "length"
    );
    assert_eq!(
        param_name(Catenary::inclined_from_span_sag(10.0, nan, 1.0).unwrap_err()),
        "height_difference"
    );
    assert_eq!(
        param_name(Catenary::inclined_from_span_length(3.0, 4.0, 5.0).unwrap_err()),
        "length"
    );
}

proptest! {
    #[test]
    fn random_spans_solve_and_round_trip(span in 1.0f64..2000.0, log_r in -6.0f64..0.5, t in 0.0f64..1.0) {
        let sag = span * 10f64.powf(log_r);
        let c = Catenary::from_span_sag(span, sag).unwrap();
        prop_assert!(rel(c.sag(), sag) < 1e-11);
        let x = t * span;
        prop_assert!((c.x_at_arc_length(c.arc_length_to(x)) - x).abs() < 1e-9 * span);
        prop_assert!(c.length() > span);
    }
}
