//! Tests of the planner against independent evaluations and a closed-form time optimum.

use super::*;
use crate::robot::{RobotParameters, linear_residual_amplitude};
use crate::scenario::Scenario;
use core::f64::consts::PI;

/// Table 7's rocking frequency (physics.md §8): 0.4747 Hz.
const F7: f64 = 0.4747;
/// Gain of a level path: G = 1/g (rad per m/s²).
const GAIN: f64 = 1.0 / 9.81;

fn problem(
    band: &dyn BandMap,
    limits: MoveLimits,
    damping: f64,
    tolerance: ResidualTolerance,
) -> PlanProblem<'_> {
    PlanProblem {
        limits,
        band,
        plant: LinearRocking {
            gain_rad_per_m_s2: GAIN,
            damping,
        },
        tolerance,
        options: PlanOptions::default(),
    }
}

fn limits(distance: f64, max_velocity: f64, max_acceleration: f64) -> MoveLimits {
    MoveLimits {
        distance,
        max_velocity,
        max_acceleration,
        max_jerk: None,
    }
}

/// The command's final position, final velocity, peak |a| and peak |v|, evaluated from its
/// steps by the shaping crate's exact sums (not by the planner's projection).
fn kinematics(c: &cableride_shaping::Command) -> (f64, f64, f64, f64) {
    let end = c.end_time();
    let (mut peak_a, mut peak_v): (f64, f64) = (0.0, 0.0);
    for s in c.steps() {
        peak_a = peak_a.max(c.acceleration(s.time_s).abs());
        peak_v = peak_v.max(c.velocity(s.time_s).abs());
    }
    (c.position(end), c.velocity(end), peak_a, peak_v)
}

/// Must show (issue 18): the optimum is never slower than the best candidate, keeps the
/// limits and the rest-to-rest distance, and meets the tolerance at every band sample and at
/// 10× denser frequencies between them — evaluated here with the robot module's closed form
/// (`linear_residual_amplitude`), not with the planner's own check.
#[test]
fn optimum_beats_candidates_and_meets_the_tolerance_densely() {
    let cases = [
        // (distance, half-width, damping, tolerance °)
        (3.0, 0.1, 0.0, 0.5),
        (2.0, 0.2, 0.0, 1.0),
        (4.0, 0.0, 0.0, 0.2),
        (3.0, 0.1, 0.05, 0.5),
        (1.0, 0.2, 0.0, 0.3),
    ];
    let mut grid_wins = 0;
    for (d, w, zeta, tol_deg) in cases {
        let band = ConstantBand::relative(F7, w).unwrap();
        let p = problem(
            &band,
            limits(d, 0.3, 1.0),
            zeta,
            ResidualTolerance::Degrees(tol_deg),
        );
        let plan = plan(&p).unwrap();
        let o = &plan.optimum;
        let best = plan
            .best_candidate()
            .expect("some shaper meets these tolerances");
        // `plan` falls back on the best candidate when the grid is not faster, so this bound
        // holds by construction; what can fail is the grid beating it, counted below.
        if matches!(plan.source, OptimumSource::Grid { .. }) && o.duration_s < best.duration_s {
            grid_wins += 1;
        }
        assert!(
            o.duration_s <= best.duration_s,
            "{d} m ±{w}: optimum {} s slower than {} ({} s)",
            o.duration_s,
            best.name,
            best.duration_s
        );
        assert!(o.duration_s >= plan.lower_bound_s - 1e-12);
        let (end, v_end, peak_a, peak_v) = kinematics(&o.command);
        assert!((end - d).abs() < 1e-9 * d, "ends at {end} m, not {d} m");
        assert!(v_end.abs() < 1e-9, "ends at {v_end} m/s");
        assert!(peak_a <= 1.0 + 1e-6 && peak_v <= 0.3 * (1.0 + 1e-6));
        // 64 samples → 631 check frequencies; here 10× denser still (6301), independently.
        let dense: usize = 6301;
        let tol = tol_deg.to_radians();
        let slack = RESIDUAL_SLACK_V * GAIN;
        for j in 0..dense {
            let f =
                band.low_hz() + (band.high_hz() - band.low_hz()) * j as f64 / (dense - 1) as f64;
            let r = linear_residual_amplitude(2.0 * PI * f, zeta, 9.81, o.command.steps());
            assert!(
                r <= tol * (1.0 + 1e-9) + slack,
                "{d} m ±{w}: residual {}° at {f} Hz above {tol_deg}°",
                r.to_degrees()
            );
        }
    }
    // The four cases with a band (w > 0) or damping leave room below the best shaper (docs/planning.md
    // §7: 0.5–18 % saved); the zero-width undamped 4 m case may tie a candidate.
    assert!(
        grid_wins >= 4,
        "the grid beat the best candidate in only {grid_wins} of 5 cases"
    );
}

/// With an uncertain band the conic optimum itself (not a candidate) is strictly faster than
/// every candidate: 3 m, ±10 %, 0.5°, Table 7 limits. Reference: the best candidate is the
/// SI-shaped move (12.16 s, the module docs' table); the optimum saves more than 0.5 s.
#[test]
fn uncertain_band_optimum_comes_from_the_grid() {
    let band = ConstantBand::relative(F7, 0.1).unwrap();
    let p = problem(
        &band,
        limits(3.0, 0.3, 1.0),
        0.0,
        ResidualTolerance::Degrees(0.5),
    );
    let plan = plan(&p).unwrap();
    assert!(
        matches!(plan.source, OptimumSource::Grid { .. }),
        "{:?}",
        plan.source
    );
    let best = plan.best_candidate().unwrap();
    assert!(
        plan.optimum.duration_s < best.duration_s - 0.5,
        "{} vs {}",
        plan.optimum.duration_s,
        best.duration_s
    );
}

/// The time-optimal rest-to-rest command for one undamped mode under |a| ≤ a_max alone
/// (velocity not binding) is bang-bang, antisymmetric about T/2 with three switches at
/// t1, T/2, T − t1 (Singh & Vadali 1993, "Robust time-optimal control: a frequency domain
/// approach", J. Guidance Control Dyn. 17(2); Liu & Wie 1992). Derivation here: its steps
/// +a, −2a, +2a, −2a, +a at 0, t1, T/2, T − t1, T leave the residual phasor
/// a e^{iωT/2}[2 cos(ωT/2) − 4 cos(ωx) + 2] with x = T/2 − t1, zero when
/// cos(ωx) = cos²(ωT/4); the distance is d = a (T²/4 − 2x²). So T(x) = 2√(d/a + 2x²) and x is
/// the smallest positive root of cos(ωx) − cos²(ωT(x)/4). The planner's grid can only
/// approach this optimum from above: within one grid interval h, converging as h shrinks,
/// and never below it (beyond the solver slack).
#[test]
fn zero_width_band_reproduces_the_three_switch_time_optimum() {
    let (d, a) = (0.5, 1.0);
    let omega = 2.0 * PI * F7;
    let big_t = |x: f64| 2.0 * (d / a + 2.0 * x * x).sqrt();
    let g = |x: f64| (omega * x).cos() - (omega * big_t(x) / 4.0).cos().powi(2);
    // Bracket the first sign change on a fine scan, then bisect.
    let mut lo = 1e-6;
    let mut hi = lo;
    while g(hi) * g(lo) > 0.0 {
        lo = hi;
        hi += 1e-3;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if g(mid) * g(lo) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t_star = big_t(0.5 * (lo + hi));
    // 2.0529 s here (x = 0.52611 s; recomputed independently in Python by the same scan and
    // bisection), against the rigid bang-bang 1.4142 s and ZV-shaped bang-bang 2.4675 s.
    assert!((t_star - 2.0529).abs() < 1e-4, "{t_star}");
    let band = ConstantBand::new(F7, F7).unwrap();
    let mut errors = Vec::new();
    for per_period in [12.0, 24.0, 48.0] {
        let mut p = problem(
            &band,
            limits(d, 10.0, a),
            0.0,
            ResidualTolerance::Degrees(0.0),
        );
        p.options.intervals_per_period = per_period;
        let plan = plan(&p).unwrap();
        let OptimumSource::Grid { intervals, .. } = plan.source else {
            panic!("expected the grid optimum, got {:?}", plan.source)
        };
        let t = plan.optimum.duration_s;
        let h = t / intervals as f64;
        assert!(
            t >= t_star - 1e-6,
            "grid {t} s beats the time optimum {t_star} s"
        );
        assert!(
            t - t_star <= h,
            "grid {t} s more than h = {h} s above {t_star} s"
        );
        errors.push(t - t_star);
    }
    assert!(errors[2] < errors[0], "no convergence: {errors:?}");
}

/// At a valley of the unshaped move (d/v = m periods: the two pulses cancel) the optimum is
/// the rigid-body time-optimal move itself, d/v + v/a, exactly.
#[test]
fn valley_distance_gives_the_rigid_body_optimum() {
    let d = 5.0 * 0.3 / F7;
    let band = ConstantBand::new(F7, F7).unwrap();
    let p = problem(
        &band,
        limits(d, 0.3, 1.0),
        0.0,
        ResidualTolerance::Degrees(0.0),
    );
    let plan = plan(&p).unwrap();
    assert!((plan.optimum.duration_s - (d / 0.3 + 0.3)).abs() < 1e-12);
    assert!(matches!(&plan.source, OptimumSource::Candidate { name, .. } if name == "bcb"));
}

/// A tolerance no move up to the longest duration reaches is an error that gives the best
/// achievable residual (above the tolerance).
#[test]
fn infeasible_tolerance_reports_the_best_achievable() {
    let band = ConstantBand::relative(F7, 0.3).unwrap();
    let mut p = problem(
        &band,
        limits(3.0, 0.3, 1.0),
        0.0,
        ResidualTolerance::Degrees(1e-7),
    );
    p.options.max_duration_s = Some(12.0);
    match plan(&p) {
        Err(Error::PlanInfeasible {
            tolerance,
            best_achievable,
            unit,
            max_duration_s,
        }) => {
            assert_eq!(unit, "°");
            assert_eq!(max_duration_s, 12.0);
            assert!(best_achievable > tolerance && best_achievable.is_finite());
        }
        other => panic!("expected PlanInfeasible, got {other:?}"),
    }
}

#[test]
fn bad_inputs_are_named_errors() {
    let band = ConstantBand::relative(F7, 0.1).unwrap();
    let name = |l: MoveLimits, tol: ResidualTolerance| match plan(&problem(&band, l, 0.0, tol)) {
        Err(Error::Parameter(p)) => p.name,
        other => panic!("expected a parameter error, got {other:?}"),
    };
    let ok = ResidualTolerance::Degrees(0.5);
    assert_eq!(name(limits(0.0, 0.3, 1.0), ok), "distance");
    assert_eq!(name(limits(3.0, -0.3, 1.0), ok), "max_velocity");
    assert_eq!(name(limits(3.0, 0.3, f64::NAN), ok), "max_acceleration");
    assert_eq!(
        name(limits(3.0, 0.3, 1.0), ResidualTolerance::Degrees(-1.0)),
        "residual_deg"
    );
    assert_eq!(
        name(
            MoveLimits {
                max_jerk: Some(0.0),
                ..limits(3.0, 0.3, 1.0)
            },
            ok
        ),
        "max_jerk"
    );
    let reversed = |s: f64| (0.5 + s, 0.4);
    assert!(matches!(
        plan(&problem(&reversed, limits(3.0, 0.3, 1.0), 0.0, ok)),
        Err(Error::PlanBandReversed { .. })
    ));
}

/// The dimensionless tolerance V is relative to one acceleration step of a_max: V = 0.05
/// is 0.05 G a_max rad.
#[test]
fn dimensionless_tolerance_scales_with_the_step() {
    let r = ResidualTolerance::Dimensionless(0.05)
        .radians(GAIN, 2.0)
        .unwrap();
    assert!((r - 0.05 * GAIN * 2.0).abs() < 1e-18);
}

/// A candidate (instantaneous steps) never counts as within a jerk limit: with a jerk limit
/// so small that no grid command reaches the tolerance, the plan is infeasible. Before, the
/// ZV-shaped move was returned as the optimum, `within_limits`, with steps of a_max.
#[test]
fn candidates_do_not_pass_a_jerk_limit() {
    let band = ConstantBand::relative(F7, 0.1).unwrap();
    let p = problem(
        &band,
        MoveLimits {
            max_jerk: Some(1e-6),
            ..limits(3.0, 0.3, 1.0)
        },
        0.02,
        ResidualTolerance::Degrees(1.0),
    );
    let Err(Error::PlanInfeasible { .. }) = plan(&p) else {
        panic!("a 1e-6 m/s³ jerk limit was met")
    };
    let c = candidates(&p, 1f64.to_radians()).unwrap();
    assert!(c.iter().all(|m| !m.within_limits));
}

/// A longest duration below the rigid-body time-optimal move (10.3 s for 3 m at 0.3 m/s,
/// 1 m/s²: d/v + v/a) is refused by name; before, it was silently ignored and a candidate
/// longer than it returned.
#[test]
fn max_duration_below_the_rigid_bound_is_named() {
    let band = ConstantBand::relative(F7, 0.1).unwrap();
    let mut p = problem(
        &band,
        limits(3.0, 0.3, 1.0),
        0.02,
        ResidualTolerance::Degrees(1.0),
    );
    p.options.max_duration_s = Some(5.0);
    let Err(Error::Parameter(e)) = plan(&p) else {
        panic!("max_duration 5 s < 10.3 s accepted")
    };
    assert_eq!(e.name, "max_duration_s");
}

/// A jerk limit is kept: every acceleration jump of the grid optimum is ≤ j_max h.
#[test]
fn jerk_limit_bounds_every_jump() {
    let band = ConstantBand::relative(F7, 0.1).unwrap();
    let jerk = 5.0;
    let p = problem(
        &band,
        MoveLimits {
            max_jerk: Some(jerk),
            ..limits(3.0, 0.3, 1.0)
        },
        0.0,
        ResidualTolerance::Degrees(0.5),
    );
    let plan = plan(&p).unwrap();
    let OptimumSource::Grid { intervals, .. } = plan.source else {
        panic!("jerk-limited candidates do not exist; expected the grid")
    };
    let h = plan.optimum.duration_s / intervals as f64;
    for s in plan.optimum.command.steps() {
        assert!(
            s.delta_acceleration.abs() <= jerk * h * (1.0 + 1e-6),
            "{s:?} (h = {h})"
        );
    }
}

/// Time-varying check of a position-dependent band: δ'' + ω(s)² δ = −ω(s)² G u integrated
/// by RK4 at 2 ms steps (independent of the planner's frozen-ω transition matrices), the
/// optimum meets the tolerance at the band samples to 1 % (the planner's frozen-ω model is
/// second-order accurate per sub-step).
#[test]
fn position_dependent_band_is_met_along_the_move() {
    // The band drifts from 0.4747 ± 5 % at the start to 0.55 ± 5 % at the end.
    let table =
        BandTable::new(&[(0.0, F7 * 0.95, F7 * 1.05), (3.0, 0.55 * 0.95, 0.55 * 1.05)]).unwrap();
    let tol_deg = 0.5;
    let p = problem(
        &table,
        limits(3.0, 0.3, 1.0),
        0.0,
        ResidualTolerance::Degrees(tol_deg),
    );
    let plan = plan(&p).unwrap();
    let c = &plan.optimum.command;
    for u in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let omega_at = |s: f64| {
            let (lo, hi) = table.band_hz(s);
            2.0 * PI * (lo + u * (hi - lo))
        };
        let rhs = |t: f64, x: [f64; 2]| {
            let w = omega_at(c.position(t));
            [x[1], -w * w * x[0] - w * w * GAIN * c.acceleration(t)]
        };
        // RK4 on each piece of constant acceleration (no step across a jump).
        let mut x = [0.0, 0.0];
        for (t0, t1, _) in c.segments() {
            let n = ((t1 - t0) / 2e-3).ceil().max(1.0) as usize;
            let h = (t1 - t0) / n as f64;
            for k in 0..n {
                let t = t0 + k as f64 * h;
                let eps = 1e-12;
                let k1 = rhs(t + eps, x);
                let k2 = rhs(
                    t + h / 2.0,
                    [x[0] + h / 2.0 * k1[0], x[1] + h / 2.0 * k1[1]],
                );
                let k3 = rhs(
                    t + h / 2.0,
                    [x[0] + h / 2.0 * k2[0], x[1] + h / 2.0 * k2[1]],
                );
                let k4 = rhs(t + h - eps, [x[0] + h * k3[0], x[1] + h * k3[1]]);
                for i in 0..2 {
                    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
            }
        }
        let w_end = omega_at(3.0);
        let r = x[0].hypot(x[1] / w_end).to_degrees();
        assert!(r <= tol_deg * 1.01, "u = {u}: residual {r}° > {tol_deg}°");
    }
    // The map matters: the optimum for the band at the start only misses it somewhere.
    let start_only = ConstantBand::new(F7 * 0.95, F7 * 1.05).unwrap();
    let p0 = problem(
        &start_only,
        limits(3.0, 0.3, 1.0),
        0.0,
        ResidualTolerance::Degrees(tol_deg),
    );
    let naive = super::plan(&p0).unwrap().optimum.command;
    let (worst, _) = model::worst_residual(&table, 11, p.plant, &naive);
    assert!(worst.to_degrees() > tol_deg, "{}", worst.to_degrees());
}

/// Geometric scaling moves the frequency and keeps θ_eq and the static gain.
#[test]
fn robot_scaled_to_a_frequency_keeps_its_equilibrium() {
    let r = RobotParameters::table7();
    let (s, lambda) = r.scaled_to_frequency(0.6).unwrap();
    assert!((s.natural_frequency_hz(s.l_act) - 0.6).abs() < 1e-12);
    assert!((s.equilibrium_angle(s.l_act) - r.equilibrium_angle(r.l_act)).abs() < 1e-14);
    assert!((lambda - (r.natural_frequency_hz(r.l_act) / 0.6).powi(2)).abs() < 1e-14);
}

/// The nonlinear check of the unshaped candidate at the robot's own frequency is the default
/// scenario's unshaped ride (λ = 1): same residual as `scenario::simulate` to 1e-9 relative.
#[test]
fn nonlinear_check_is_the_scenario_ride() {
    let resolved = Scenario::default().resolve().unwrap();
    let f = resolved.robot.natural_frequency_hz(resolved.robot.l_act);
    let check = nonlinear_residual(&resolved, &resolved.command, f, 0.0).unwrap();
    let reference = resolved.simulate().unwrap().runs[0]
        .metrics
        .residual_amplitude;
    assert!(
        (check.residual_rad - reference).abs() <= 1e-9 * reference,
        "{} vs {reference}",
        check.residual_rad
    );
}

/// The study behind the docs table: one point, the optimum not slower than its best
/// candidate and both checked on the nonlinear ride (finite residuals).
#[test]
fn study_row_compares_optimum_and_best_candidate() {
    let rows = study(
        &Scenario::default(),
        &[2.0],
        &[0.1],
        ResidualTolerance::Degrees(0.5),
        PlanOptions::default(),
    )
    .unwrap();
    assert_eq!(rows.len(), 1);
    let r = &rows[0];
    let (_, best_duration, _, best_nonlinear) = r.best_candidate.clone().unwrap();
    assert!(r.optimum_duration_s <= best_duration);
    assert!(r.optimum_duration_s >= r.lower_bound_s);
    assert!(r.optimum_nonlinear_rad.is_finite() && best_nonlinear.is_finite());
    assert!(r.optimum_linear_rad <= 0.5_f64.to_radians() * (1.0 + 1e-9) + RESIDUAL_SLACK_V * GAIN);
}
