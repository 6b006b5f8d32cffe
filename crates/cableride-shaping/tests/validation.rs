//! Validation of the shaper family, analysis, SI design, exact and sampled shaping against
//! closed forms and independent computations. Each reference says where it comes from.

use cableride_shaping::analysis::{
    insensitivity, low_vibration_bands, max_residual_over_band, sensitivity_curve,
    time_penalty_periods,
};
use cableride_shaping::si::si_design;
use cableride_shaping::streaming::shape_samples;
use cableride_shaping::{Command, Impulse, Mode, Shaper, ShaperKind, StreamingShaper};
use std::f64::consts::PI;

const ZETAS: [f64; 4] = [0.0, 0.05, 0.1, 0.2];

fn sum(s: &Shaper) -> f64 {
    s.impulses().iter().map(|i| i.amplitude).sum()
}

#[test]
fn every_kind_sums_to_one_starts_at_zero_and_is_sorted() {
    for z in ZETAS {
        let mode = Mode::new(0.4747, z).unwrap();
        for kind in ShaperKind::ALL {
            let s = Shaper::design(kind, mode, 0.05).unwrap();
            assert!((sum(&s) - 1.0).abs() < 1e-12, "{kind} ζ={z}");
            assert_eq!(s.impulses()[0].time_s, 0.0);
            assert!(s.impulses().windows(2).all(|w| w[1].time_s > w[0].time_s));
        }
    }
}

#[test]
fn zero_vibration_shapers_cancel_their_design_mode() {
    // Defining condition V(ω_n, ζ) = 0 (Singer & Seering 1990; MZV, UM-ZV by vector sums).
    for z in ZETAS {
        let mode = Mode::new(1.3, z).unwrap();
        for kind in [
            ShaperKind::Zv,
            ShaperKind::Zvd,
            ShaperKind::Zvdd,
            ShaperKind::Zvddd,
            ShaperKind::Mzv,
            ShaperKind::UmZv,
            ShaperKind::Ei2,
        ] {
            let s = Shaper::design(kind, mode, 0.05).unwrap();
            assert!(s.residual_vibration(mode) < 1e-12, "{kind} ζ={z}");
        }
    }
}

#[test]
fn derivative_shapers_have_flat_zeros() {
    // ZVD: V = O(δ²), ZVDD: O(δ³) near the design mode (V of a convolution = product of
    // ZV factors, each O(δ)); check the local order by halving δ: ratio 2^p.
    let mode = Mode::new(1.0, 0.1).unwrap();
    for (kind, order) in [
        (ShaperKind::Zv, 1.0),
        (ShaperKind::Zvd, 2.0),
        (ShaperKind::Zvdd, 3.0),
        (ShaperKind::Zvddd, 4.0),
    ] {
        let s = Shaper::design(kind, mode, 0.05).unwrap();
        let v1 = s.residual_vibration(mode.scaled(1.0 + 1e-3).unwrap());
        let v2 = s.residual_vibration(mode.scaled(1.0 + 5e-4).unwrap());
        let p = (v1 / v2).log2();
        assert!((p - order).abs() < 0.02, "{kind}: order {p}");
    }
}

#[test]
fn undamped_insensitivities_match_closed_forms() {
    // Undamped V(r): ZV |cos(πr/2)| → I = (4/π) asin V; ZVD cos² → (4/π) asin √V; ZVDD
    // |cos³| → (4/π) asin V^{1/3}; EI |(1+V)/2 cos πr + (1−V)/2| → I = 2 − (2/π) acos((3V−1)/(1+V)).
    // (Derived from the impulse sums; Singhose, Seering & Singer 1994 quote I(5 %) ≈ 0.40
    // for EI and 0.29 for ZVD.)
    let mode = Mode::undamped(2.0).unwrap();
    for v in [0.01, 0.05, 0.1, 0.2] {
        let cases = [
            (Shaper::zv(mode), 4.0 / PI * f64::asin(v)),
            (Shaper::zvd(mode), 4.0 / PI * f64::asin(v.sqrt())),
            (Shaper::zvdd(mode), 4.0 / PI * f64::asin(v.cbrt())),
            (
                Shaper::ei(mode, v).unwrap(),
                2.0 - 2.0 / PI * f64::acos((3.0 * v - 1.0) / (1.0 + v)),
            ),
        ];
        for (i, (s, expected)) in cases.iter().enumerate() {
            let got = insensitivity(s, mode, v).unwrap().width();
            assert!(
                (got - expected).abs() < 1e-9,
                "case {i} V={v}: {got} vs {expected}"
            );
        }
    }
}

/// Local extrema of V(ω) on a fine grid (ratios r = ω/ω_n), found independently of the
/// design code: (minima, maxima) as (ratio, V), refined by parabolic interpolation.
type Extrema = Vec<(f64, f64)>;

fn extrema(s: &Shaper, mode: Mode, lo: f64, hi: f64) -> (Extrema, Extrema) {
    let n = 1_000;
    let h = (hi - lo) / n as f64;
    let g = |x: f64| s.residual_vibration(mode.scaled(x).unwrap());
    let v: Vec<f64> = (0..=n).map(|k| g(lo + h * k as f64)).collect();
    // Golden-section search of the extremum in [r − h, r + h]; `sign` = 1 for a minimum.
    let refine = |r: f64, sign: f64| {
        let (mut a, mut b) = (r - h, r + h);
        for _ in 0..80 {
            let c = b - 0.618 * (b - a);
            let d = a + 0.618 * (b - a);
            if sign * g(c) < sign * g(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let m = 0.5 * (a + b);
        (m, g(m))
    };
    let (mut mins, mut maxs) = (Vec::new(), Vec::new());
    for k in 1..n {
        let r = lo + h * k as f64;
        if v[k] < v[k - 1] && v[k] <= v[k + 1] {
            mins.push(refine(r, 1.0));
        }
        if v[k] > v[k - 1] && v[k] >= v[k + 1] {
            maxs.push(refine(r, -1.0));
        }
    }
    (mins, maxs)
}

#[test]
fn ei_family_meets_its_defining_conditions() {
    // EI: hump V = V_tol at ω_n, a zero each side. EI2: zero at ω_n, humps V_tol and zeros
    // each side. EI3: humps V_tol at ω_n and one each side, two zeros each side (Singhose,
    // Seering & Singer 1994, 1997). Extrema are located on a grid and refined by golden-section
    // search: humps must equal V_tol to 1e-9 relative and zeros be below 1e-9.
    for z in [0.0, 0.1, 0.2] {
        for v_tol in [0.02, 0.1] {
            let mode = Mode::new(1.0, z).unwrap();
            for (kind, humps, zeros) in [
                (ShaperKind::Ei, 1, 2),
                (ShaperKind::Ei2, 2, 3),
                (ShaperKind::Ei3, 3, 4),
            ] {
                let s = Shaper::design(kind, mode, v_tol).unwrap();
                // Every defining zero and hump lies in the band where V ≤ V_tol.
                let band = insensitivity(&s, mode, v_tol).unwrap();
                let (mins, maxs) = extrema(&s, mode, band.low_ratio, band.high_ratio.min(4.0));
                let low_humps: Vec<_> = maxs
                    .iter()
                    .filter(|(_, v)| (v / v_tol - 1.0).abs() < 1e-9)
                    .collect();
                let zero_mins: Vec<_> = mins.iter().filter(|(_, v)| *v < 1e-9).collect();
                assert_eq!(low_humps.len(), humps, "{kind} ζ={z} V={v_tol}: {maxs:?}");
                assert_eq!(zero_mins.len(), zeros, "{kind} ζ={z} V={v_tol}: {mins:?}");
                // No hump inside the band exceeds V_tol.
                let worst = max_residual_over_band(&s, z, band.low_ratio, band.high_ratio.min(4.0))
                    .unwrap()
                    .residual_vibration;
                assert!(worst <= v_tol * (1.0 + 1e-9), "{kind}: {worst}");
            }
        }
    }
}

#[test]
fn ei_family_matches_undamped_closed_forms() {
    // Closed forms at ζ = 0 (Singhose, Seering & Singer 1994 / 1997), V = 5 %.
    let v: f64 = 0.05;
    let mode = Mode::undamped(1.0).unwrap();
    let ei = Shaper::ei(mode, v).unwrap();
    let expected = [(1.0 + v) / 4.0, (1.0 - v) / 2.0, (1.0 + v) / 4.0];
    for (i, e) in ei.impulses().iter().zip(expected) {
        assert!((i.amplitude - e).abs() < 1e-12);
    }
    let ei2 = Shaper::ei2(mode, v).unwrap();
    let x = (v * v * ((1.0 - v * v).sqrt() + 1.0)).cbrt();
    let a1 = (3.0 * x * x + 2.0 * x + 3.0 * v * v) / (16.0 * x);
    assert!((ei2.impulses()[0].amplitude - a1).abs() < 1e-12);
    assert!((ei2.duration() - 1.5).abs() < 1e-12);
    let ei3 = Shaper::ei3(mode, v).unwrap();
    let a1 = (1.0 + 3.0 * v + 2.0 * (2.0 * v * (v + 1.0)).sqrt()) / 16.0;
    assert!((ei3.impulses()[0].amplitude - a1).abs() < 1e-12);
    assert!((ei3.duration() - 2.0).abs() < 1e-12);
}

/// Cubic fit c₀ + c₁ζ + c₂ζ² + c₃ζ³.
fn cubic(c: &[f64; 4], z: f64) -> f64 {
    c[0] + c[1] * z + c[2] * z * z + c[3] * z * z * z
}

#[test]
fn damped_multi_hump_ei_matches_the_published_fits() {
    // Singhose, Seering & Singer 1997 ("Vibration reduction using multi-hump input shapers",
    // ASME JDSMC 119) cubic fits for V_tol = 5 %, times in units of the UNDAMPED period T
    // (physics.md §6). The coefficients are identical, digit for digit, to those of the
    // published fits as tabulated in Klipper's klippy/extras/shaper_defs.py (public source);
    // two independent checks support them too: for each fit the coefficients of ζ⁰ sum to 1
    // and those of ζ¹, ζ², ζ³ to 0 within 7e-4 (Σ A = 1 for every ζ), and the ζ = 0 values
    // match the closed forms to 1e-3.
    // Measured agreement of the exact designs, 0 ≤ ζ ≤ 0.2: EI2 amplitudes 1.1e-3, times
    // 2.5e-3 T (the fit's own error at ζ = 0: t₃ = 0.99748 T vs T exactly); EI3 amplitudes
    // 5.2e-4. Tolerances: 2e-3 (amplitudes), 3e-3 T (times).
    let ei2_a = [
        [0.16054, 0.76699, 2.26560, -1.22750],
        [0.33911, 0.45081, -2.58080, 1.73650],
        [0.34089, -0.61533, -0.68765, 0.42261],
        [0.15997, -0.60246, 1.00280, -0.93145],
    ];
    let ei2_t = [
        [0.0, 0.0, 0.0, 0.0],
        [0.49890, 0.16270, -0.54262, 6.16180],
        [0.99748, 0.18382, -1.58270, 8.17120],
        [1.49920, -0.09297, -0.28338, 1.85710],
    ];
    let ei3_a = [
        [0.11275, 0.76632, 3.29160, -1.44380],
        [0.23698, 0.61164, -2.57850, 4.85220],
        [0.30008, -0.19062, -2.14560, 0.13744],
        [0.23775, -0.73297, 0.46885, -2.08650],
        [0.11244, -0.45439, 0.96382, -1.46000],
    ];
    for fit in [&ei2_a[..], &ei3_a[..]] {
        for power in 0..4 {
            let total: f64 = fit.iter().map(|c| c[power]).sum();
            let expected = if power == 0 { 1.0 } else { 0.0 };
            assert!((total - expected).abs() < 7e-4, "power {power}: {total}");
        }
    }
    for z in [0.0, 0.05, 0.1, 0.15, 0.2] {
        // Undamped period T = 1 s at 1 Hz.
        let mode = Mode::new(1.0, z).unwrap();
        let ei2 = Shaper::ei2(mode, 0.05).unwrap();
        for (k, imp) in ei2.impulses().iter().enumerate() {
            let (a, t) = (cubic(&ei2_a[k], z), cubic(&ei2_t[k], z));
            assert!(
                (imp.amplitude - a).abs() < 2e-3,
                "EI2 ζ={z} A{}: {} vs {a}",
                k + 1,
                imp.amplitude
            );
            assert!(
                (imp.time_s - t).abs() < 3e-3,
                "EI2 ζ={z} t{}: {} vs {t}",
                k + 1,
                imp.time_s
            );
        }
        let ei3 = Shaper::ei3(mode, 0.05).unwrap();
        for (k, imp) in ei3.impulses().iter().enumerate() {
            let a = cubic(&ei3_a[k], z);
            assert!(
                (imp.amplitude - a).abs() < 2e-3,
                "EI3 ζ={z} A{}: {} vs {a}",
                k + 1,
                imp.amplitude
            );
        }
    }
}

#[test]
fn damped_ei_matches_singhoses_curve_fit() {
    // Singhose, Seering & Singer 1994 ("Residual vibration reduction using vector diagrams to
    // generate shaping inputs", ASME J. Mech. Design 116) curve fit of the damped EI shaper,
    // as tabulated in Klipper's klippy/extras/shaper_defs.py: amplitudes quadratic in ζ with
    // V-dependent coefficients, t₂ cubic in ζ, and t₃ pinned at T_d. The fit is itself only
    // approximate (its V at the design mode is off V_tol by up to 5 % relative, e.g. 0.0952
    // for V_tol = 0.1 at ζ = 0), and pinning t₃ = T_d is not exact: the exact design's t₃
    // falls below T_d as ζ grows (measured −0.011 T_d at V = 5 %, −0.020 T_d at 10 %, ζ = 0.2).
    // Measured agreement for V_tol = 2–10 %, ζ ≤ 0.2: amplitudes 2.4e-3, t₂ 8.6e-3 T_d.
    // Tolerances: 3e-3 (amplitudes), 1e-2 T_d (t₂), 2.5e-2 T_d (t₃).
    for v in [0.02, 0.05, 0.1] {
        for z in [0.0, 0.05, 0.1, 0.15, 0.2] {
            let a1 = (0.24968 + 0.24961 * v)
                + ((0.80008 + 1.23328 * v) + (0.49599 + 3.17316 * v) * z) * z;
            let a3 = (0.25149 + 0.21474 * v)
                + ((-0.83249 + 1.41498 * v) + (0.85181 - 4.90094 * v) * z) * z;
            let a2 = 1.0 - a1 - a3;
            let t2 = 0.4999
                + (((0.46159 + 8.57843 * v) * v)
                    + (((4.26169 - 108.644 * v) * v) + ((1.75601 + 336.989 * v) * v) * z) * z)
                    * z;
            let mode = Mode::new(1.0, z).unwrap();
            let td = mode.damped_period();
            let s = Shaper::ei(mode, v).unwrap();
            let imp = s.impulses();
            assert_eq!(imp.len(), 3);
            for (got, fit) in imp.iter().zip([a1, a2, a3]) {
                assert!(
                    (got.amplitude - fit).abs() < 3e-3,
                    "V={v} ζ={z}: {} vs {fit}",
                    got.amplitude
                );
            }
            assert!(
                (imp[1].time_s / td - t2).abs() < 1e-2,
                "V={v} ζ={z}: t2 {} vs {t2}",
                imp[1].time_s / td
            );
            assert!(
                (imp[2].time_s / td - 1.0).abs() < 2.5e-2,
                "V={v} ζ={z}: t3 {}",
                imp[2].time_s / td
            );
        }
    }
}

#[test]
fn damped_ei_is_close_to_the_scaled_undamped_approximation() {
    // The common approximation (Klipper, RepRapFirmware): undamped EI amplitudes scaled by
    // K^k, times at multiples of T_d/2. It is only first-order in ζ; at ζ ≤ 0.1 it stays within
    // 0.02 in amplitude and 0.01 T_d in time of the exact design.
    for z in [0.02, 0.05, 0.1] {
        let mode = Mode::new(1.0, z).unwrap();
        let k = (-z * PI / (1.0 - z * z).sqrt()).exp();
        let raw = [0.2625, 0.475 * k, 0.2625 * k * k];
        let total: f64 = raw.iter().sum();
        let s = Shaper::ei(mode, 0.05).unwrap();
        let td = mode.damped_period();
        for (j, i) in s.impulses().iter().enumerate() {
            assert!((i.amplitude - raw[j] / total).abs() < 0.02, "ζ={z}");
            assert!((i.time_s - 0.5 * td * j as f64).abs() < 0.01 * td, "ζ={z}");
        }
    }
}

#[test]
fn convolution_multiplies_residuals() {
    // V of a convolution is the product of the factors' V on any mode (the impulse sums
    // multiply): two-mode shaper cancels both modes.
    let m1 = Mode::new(0.5, 0.02).unwrap();
    let m2 = Mode::new(1.7, 0.05).unwrap();
    let a = Shaper::zvd(m1);
    let b = Shaper::ei(m2, 0.05).unwrap();
    let c = a.convolve(&b);
    assert!((sum(&c) - 1.0).abs() < 1e-12);
    assert!((c.duration() - (a.duration() + b.duration())).abs() < 1e-12);
    for f in [0.3, 0.5, 0.9, 1.7, 2.5] {
        let m = Mode::new(f, 0.03).unwrap();
        let prod = a.residual_vibration(m) * b.residual_vibration(m);
        assert!((c.residual_vibration(m) - prod).abs() < 1e-12);
    }
    // ZV ⊛ ZV = ZVD exactly (coincident impulses merged).
    let zv = Shaper::zv(m1);
    let zz = zv.convolve(&zv);
    assert_eq!(zz.impulses().len(), 3);
    for (p, q) in zz.impulses().iter().zip(Shaper::zvd(m1).impulses()) {
        assert!((p.time_s - q.time_s).abs() < 1e-12 && (p.amplitude - q.amplitude).abs() < 1e-12);
    }
}

#[test]
fn time_penalties_are_the_textbook_fractions_of_a_period() {
    // Undamped: ZV T/2, ZVD T, ZVDD 3T/2, MZV 3T/4, EI T, EI2 3T/2, EI3 2T, UM-ZV T/3.
    let mode = Mode::undamped(3.0).unwrap();
    for (kind, periods) in [
        (ShaperKind::Zv, 0.5),
        (ShaperKind::Zvd, 1.0),
        (ShaperKind::Zvdd, 1.5),
        (ShaperKind::Zvddd, 2.0),
        (ShaperKind::Mzv, 0.75),
        (ShaperKind::Ei, 1.0),
        (ShaperKind::Ei2, 1.5),
        (ShaperKind::Ei3, 2.0),
        (ShaperKind::UmZv, 1.0 / 3.0),
    ] {
        let s = Shaper::design(kind, mode, 0.05).unwrap();
        assert!(
            (time_penalty_periods(&s, mode) - periods).abs() < 1e-12,
            "{kind}"
        );
    }
}

#[test]
fn si_covers_the_band_and_is_no_longer_than_any_standard_shaper_that_does() {
    for (lo, hi, z) in [
        (0.85, 1.15, 0.0),
        (0.9, 1.1, 0.05),
        (0.7, 1.3, 0.1),
        (0.98, 1.02, 0.0),
    ] {
        let d = si_design(lo, hi, z, 0.05).unwrap();
        // Independent dense check: 20 001 evenly spaced frequencies.
        for k in 0..=20_000 {
            let f = lo + (hi - lo) * f64::from(k) / 20_000.0;
            let v = d.shaper.residual_vibration(Mode::new(f, z).unwrap());
            assert!(v <= 0.05 * (1.0 + 1e-9), "[{lo},{hi}] ζ={z} f={f}: V={v}");
        }
        assert!(d.shaper.impulses().iter().all(|i| i.amplitude >= 0.0));
        // Every standard shaper that meets V ≤ 5 % on the band when designed at the band centre
        // or placed optimally is at least as long.
        for kind in ShaperKind::ALL {
            let c = cableride_shaping::recommend::place_standard(kind, lo, hi, z, 0.05).unwrap();
            if c.meets_tolerance && !kind.has_negative_impulses() {
                assert!(
                    d.shaper.duration() <= c.duration_s * (1.0 + 1e-12),
                    "{kind}"
                );
            }
        }
    }
}

/// The general optimiser searches every 2..5-impulse positive shaper; the fast design only
/// EI-type structures. Measured gap ≤ 1.2 % ([0.7, 1.3] Hz, ζ = 0.1); require ≤ 2 %.
fn compare_with_general(cases: &[(f64, f64, f64)]) {
    for &(lo, hi, z) in cases {
        let fast = si_design(lo, hi, z, 0.05).unwrap().shaper.duration();
        let general = cableride_shaping::si_general::si_general(lo, hi, z, 0.05)
            .unwrap()
            .shaper
            .duration();
        assert!(
            fast <= general * 1.02,
            "[{lo},{hi}] ζ={z}: {fast} vs {general}"
        );
    }
}

#[test]
fn si_is_close_to_the_general_cobyla_optimum() {
    // The case where the SI optimum is not a standard shaper (hump height ≠ V_tol).
    compare_with_general(&[(0.9, 1.1, 0.0)]);
}

#[test]
#[ignore = "slow in the debug profile (COBYLA); run with --ignored"]
fn si_is_close_to_the_general_cobyla_optimum_more_cases() {
    compare_with_general(&[(0.85, 1.15, 0.1), (0.7, 1.3, 0.1), (0.98, 1.02, 0.05)]);
}

/// Exact state propagation of ÿ + 2ζω ẏ + ω² y = ω² u for piecewise-constant u: over a
/// segment with constant u, e = y − u obeys the homogeneous equation, whose solution is
/// e(t) = e^{−ζωt}(e₀ cos ω_d t + (ė₀ + ζω e₀)/ω_d sin ω_d t).
fn propagate(y: &mut f64, v: &mut f64, u: f64, mode: Mode, dt: f64) {
    let w = mode.angular_frequency();
    let z = mode.damping();
    let wd = mode.damped_angular_frequency();
    let e0 = *y - u;
    let b = (*v + z * w * e0) / wd;
    let decay = (-z * w * dt).exp();
    let (s, c) = (wd * dt).sin_cos();
    *y = u + decay * (e0 * c + b * s);
    *v = decay * ((-z * w) * (e0 * c + b * s) + (-e0 * wd * s + b * wd * c));
}

/// Amplitude of the free oscillation about u: √(e² + ((ė + ζω e)/ω_d)²).
fn amplitude(y: f64, v: f64, u: f64, mode: Mode) -> f64 {
    let e = y - u;
    let b = (v + mode.damping() * mode.angular_frequency() * e) / mode.damped_angular_frequency();
    (e * e + b * b).sqrt()
}

#[test]
fn simulated_oscillator_leaves_the_predicted_residual() {
    // A damped oscillator driven by a shaped unit step (design mode ≠ actual mode) is
    // propagated exactly; after the last impulse its oscillation amplitude, divided by that
    // of an unshaped unit step applied at the last impulse time t_n and observed at the same
    // instant, must equal V: the e^{−ζω t_n} factor of physics.md §6 is exactly this
    // normalisation (Singer & Seering 1990).
    let design = Mode::new(0.4747, 0.05).unwrap();
    for kind in ShaperKind::ALL {
        let s = Shaper::design(kind, design, 0.05).unwrap();
        for ratio in [0.8, 1.0, 1.1] {
            let actual = design.scaled(ratio).unwrap();
            let t_end = s.duration() + 1.234;
            let (mut y, mut v, mut t, mut u) = (0.0, 0.0, 0.0, 0.0);
            for imp in s.impulses() {
                propagate(&mut y, &mut v, u, actual, imp.time_s - t);
                t = imp.time_s;
                u += imp.amplitude;
            }
            propagate(&mut y, &mut v, u, actual, t_end - t);
            let (mut y0, mut v0) = (0.0, 0.0);
            propagate(&mut y0, &mut v0, 1.0, actual, t_end - s.duration());
            let measured = amplitude(y, v, 1.0, actual) / amplitude(y0, v0, 1.0, actual);
            let predicted = s.residual_vibration(actual);
            assert!(
                (measured - predicted).abs() < 1e-11,
                "{kind} r={ratio}: {measured} vs {predicted}"
            );
        }
    }
}

#[test]
fn exact_and_sampled_shaping_agree_with_second_order_convergence() {
    // Shaping sampled positions with linearly interpolated delays has the error of linear
    // interpolation of a C¹ piecewise-quadratic signal: O(Δt²). Halving Δt must divide the
    // worst error by ≈ 4 (3.5..4.5 accepted) and the final position is preserved exactly.
    let cmd = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
    let shaper = Shaper::ei(Mode::new(0.4747, 0.05).unwrap(), 0.05).unwrap();
    let exact = cmd.shaped(&shaper);
    let t_end = exact.end_time() + 0.5;
    let error = |dt: f64| {
        let n = (t_end / dt).ceil() as usize + 1;
        let samples: Vec<f64> = (0..n).map(|k| cmd.position(k as f64 * dt)).collect();
        let shaped = shape_samples(&shaper, dt, &samples).unwrap();
        assert!((shaped[n - 1] - 3.0).abs() < 1e-12);
        (0..n)
            .map(|k| (shaped[k] - exact.position(k as f64 * dt)).abs())
            .fold(0.0, f64::max)
    };
    let e1 = error(0.01);
    let e2 = error(0.005);
    assert!(e1 < 1e-4, "e1 = {e1}");
    let ratio = e1 / e2;
    assert!((3.5..4.5).contains(&ratio), "ratio {ratio}");
}

#[test]
fn streaming_filter_equals_batch() {
    let shaper = Shaper::zvd(Mode::new(0.4747, 0.05).unwrap());
    let dt = 0.001;
    let cmd = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
    let samples: Vec<f64> = (0..15_000)
        .map(|k| cmd.velocity(f64::from(k) * dt))
        .collect();
    let batch = shape_samples(&shaper, dt, &samples).unwrap();
    let mut filter = StreamingShaper::new(&shaper, dt, samples[0]).unwrap();
    for (k, &x) in samples.iter().enumerate() {
        assert_eq!(filter.process(x), batch[k], "sample {k}");
    }
    let mut block = vec![0.0; samples.len()];
    filter.reset(samples[0]);
    filter.process_block(&samples, &mut block);
    assert_eq!(block, batch);
    assert!(filter.tap_count() <= 6);
}

#[test]
fn sensitivity_curve_and_bands_are_consistent() {
    let mode = Mode::undamped(1.0).unwrap();
    let ei = Shaper::ei(mode, 0.05).unwrap();
    let curve = sensitivity_curve(&ei, 0.0, 0.5, 1.5, 101).unwrap();
    assert_eq!(curve.frequency_hz.len(), 101);
    assert_eq!(curve.frequency_hz[100], 1.5);
    // V at ω_n is V_tol (EI defining condition).
    assert!((curve.residual_vibration[50] - 0.05).abs() < 1e-12);
    let bands = low_vibration_bands(&ei, mode, 0.05, 1.9).unwrap();
    let around_one = bands
        .iter()
        .find(|b| b.low_ratio < 1.0 && b.high_ratio > 1.0)
        .unwrap();
    let ins = insensitivity(&ei, mode, 0.05).unwrap();
    assert!((around_one.low_ratio - ins.low_ratio).abs() < 1e-9);
    assert!((around_one.high_ratio - ins.high_ratio).abs() < 1e-9);
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let mode = Mode::undamped(1.0).unwrap();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(Mode::new(bad, 0.0).is_err());
        assert!(si_design(bad, 1.0, 0.0, 0.05).is_err());
    }
    for bad in [-0.1, 1.0, 1.5, f64::NAN] {
        assert!(Mode::new(1.0, bad).is_err());
    }
    // Frequencies beyond [1e-6, 1e6] Hz would only produce infinities and NaNs.
    for bad in [1e-7, 2e6, 1e308, 5e-324] {
        assert!(Mode::new(bad, 0.0).is_err());
        assert!(si_design(bad, bad * 1.1, 0.0, 0.05).is_err());
    }
    for bad in [0.0, 1.0, -0.5, f64::NAN] {
        assert!(Shaper::ei(mode, bad).is_err());
        assert!(Shaper::design(ShaperKind::Zv, mode, bad).is_err());
        assert!(si_design(0.9, 1.1, 0.0, bad).is_err());
    }
    assert!(si_design(1.1, 0.9, 0.0, 0.05).is_err());
    // Beyond the end of its branch (ζ ≈ 0.28 at 5 %) the exact EI3 does not exist: an error
    // naming the shaper, not a panic or a wrong shaper.
    let err = Shaper::ei3(Mode::new(1.0, 0.35).unwrap(), 0.05).unwrap_err();
    assert!(err.to_string().contains("ei3"), "{err}");
    assert!(si_design(1.0, 1.0, 0.0, 0.05).is_err());
    assert!(sensitivity_curve(&Shaper::zv(mode), 0.0, 1.0, 2.0, 1).is_err());
    assert!(StreamingShaper::new(&Shaper::zv(mode), 0.0, 0.0).is_err());
    assert!(StreamingShaper::new(&Shaper::zv(mode), 1e-12, 0.0).is_err());
    assert!(shape_samples(&Shaper::zv(mode), f64::NAN, &[1.0]).is_err());
    let neg_time = vec![
        Impulse {
            time_s: 0.0,
            amplitude: 0.5,
        },
        Impulse {
            time_s: -0.1,
            amplitude: 0.5,
        },
    ];
    assert!(Shaper::from_impulses(neg_time).is_err());
}

#[test]
fn placement_matches_the_closed_form_for_zv() {
    // Undamped ZV: V ≤ V_tol for |r − 1| ≤ δ = (2/π) asin V_tol. The shortest ZV covering
    // [lo, hi] is designed at f_d = lo/(1 − δ), feasible iff hi/lo ≤ (1 + δ)/(1 − δ); its
    // duration is 1/(2 f_d).
    let v: f64 = 0.05;
    let delta = 2.0 / PI * v.asin();
    let (lo, hi) = (0.98, 1.02);
    let c = cableride_shaping::recommend::place_standard(ShaperKind::Zv, lo, hi, 0.0, v).unwrap();
    let f_d = lo / (1.0 - delta);
    assert!(c.meets_tolerance);
    assert!(
        (c.design_frequency_hz - f_d).abs() < 1e-9,
        "{} vs {f_d}",
        c.design_frequency_hz
    );
    assert!((c.duration_s - 0.5 / f_d).abs() < 1e-9);
    // Just too wide: not feasible, and reported at the geometric centre.
    let too_wide = lo * (1.0 + delta) / (1.0 - delta) * 1.001;
    let c =
        cableride_shaping::recommend::place_standard(ShaperKind::Zv, lo, too_wide, 0.0, v).unwrap();
    assert!(!c.meets_tolerance);
    assert!((c.design_frequency_hz - (lo * too_wide).sqrt()).abs() < 1e-12);
}

#[test]
fn time_scaling_equals_redesign() {
    // For a fixed ζ every design scales exactly with 1/f: the EI designed at 2 Hz is the one
    // designed at 1 Hz with its times halved (what placement relies on).
    let one = Shaper::ei(Mode::new(1.0, 0.1).unwrap(), 0.05).unwrap();
    let two = Shaper::ei(Mode::new(2.0, 0.1).unwrap(), 0.05).unwrap();
    let scaled = one.time_scaled(0.5);
    for (a, b) in scaled.impulses().iter().zip(two.impulses()) {
        assert!((a.time_s - b.time_s).abs() < 1e-12 && (a.amplitude - b.amplitude).abs() < 1e-12);
    }
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(one.time_scaled(bad), one);
        assert!(one.try_time_scaled(bad).is_err());
    }
}

#[test]
fn damped_um_zv_matches_the_published_fit() {
    // Singhose, Seering & Singer 1997 ("Time-optimal negative input shapers", ASME JDSMC 119)
    // cubic fits for UM-ZV, impulses [1, −1, 1], times in the undamped period T
    // (coefficients transcribed from memory; at ζ = 0 they give T/6 and T/3 to 1e-4):
    // t₂ = (0.16658 + 0.29277ζ + 0.07544ζ² + 0.21335ζ³) T,
    // t₃ = (0.33323 + 0.00010ζ + 0.17914ζ² + 0.20125ζ³) T.
    // Measured agreement of the exact solution for ζ ≤ 0.3: 1e-4 T (t₂), 1.5e-3 T (t₃);
    // tolerance 2e-3 T.
    let t2_fit = [0.16658, 0.29277, 0.07544, 0.21335];
    let t3_fit = [0.33323, 0.00010, 0.17914, 0.20125];
    for z in [0.0, 0.05, 0.1, 0.2, 0.3] {
        let s = Shaper::um_zv(Mode::new(1.0, z).unwrap()).unwrap();
        let t = [s.impulses()[1].time_s, s.impulses()[2].time_s];
        assert!(
            (t[0] - cubic(&t2_fit, z)).abs() < 2e-3,
            "ζ={z}: t2 {}",
            t[0]
        );
        assert!(
            (t[1] - cubic(&t3_fit, z)).abs() < 2e-3,
            "ζ={z}: t3 {}",
            t[1]
        );
        assert_eq!(
            s.impulses().iter().map(|i| i.amplitude).collect::<Vec<_>>(),
            [1.0, -1.0, 1.0]
        );
    }
}

#[test]
fn si_covers_bands_too_wide_for_one_structure_by_convolution() {
    // ±50 % (ratio 3) and a ratio of 6.7 at V_tol = 5 %: no 2–5-impulse ZV/EI-type shaper covers
    // them; the convolution of sub-band designs must, on an independent 20 001-point grid.
    for (lo, hi, z) in [(0.5, 1.5, 0.0), (0.3, 2.0, 0.05)] {
        let s = Shaper::si(lo, hi, z, 0.05).unwrap();
        assert!(s.impulses().len() > 5);
        assert!(s.impulses().iter().all(|i| i.amplitude > 0.0));
        for k in 0..=20_000 {
            let f = lo + (hi - lo) * f64::from(k) / 20_000.0;
            let v = s.residual_vibration(Mode::new(f, z).unwrap());
            assert!(v <= 0.05 * (1.0 + 1e-9), "[{lo},{hi}] f={f}: V={v}");
        }
    }
}
