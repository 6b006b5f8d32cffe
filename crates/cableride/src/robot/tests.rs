//! Validation tests of the rocking simulation against closed forms and symmetries.

use super::simulate::Piece;
use super::*;
use crate::Error;
use crate::cable::Catenary;
use crate::ode::{self, Integration, Method, Settings, System};
use cableride_shaping::{AccelerationStep, Command, Mode, Shaper};

fn table7_cable() -> Catenary {
    // Thesis Table 7: "cable length 274 m, sag 9.7 m" read as arc length and mid-span sag.
    Catenary::from_length_sag(
        crate::reference::TABLE7_CABLE_LENGTH,
        crate::reference::TABLE7_CABLE_SAG,
    )
    .unwrap()
}

fn flat(length: f64) -> TravelPath {
    TravelPath::new(
        PathModel::Straight(StraightPath::horizontal(length)),
        Direction::Forward,
    )
}

#[allow(clippy::large_types_passed_by_value)] // a test helper; TravelPath is Copy (ride.rs)
fn ride_on(path: TravelPath, command: Command, start: f64) -> Ride {
    Ride {
        robot: RobotParameters::table7(),
        path,
        start,
        command,
        initial_l_act: 0.75,
        counterweight: Command::default(),
        initial_offset: [0.0, 0.0],
    }
}

fn tight() -> SimulationOptions {
    SimulationOptions {
        ode: Settings {
            relative_tolerance: 1e-12,
            absolute_tolerance: 1e-14,
            ..Settings::default()
        },
        ..SimulationOptions::default()
    }
}

fn table7_ride(direction: Direction, placement: Placement) -> Ride {
    let path = TravelPath::new(PathModel::Catenary(table7_cable()), direction);
    let command = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
    let start = placement.start(&path, 3.0).unwrap();
    ride_on(path, command, start)
}

/// Complete elliptic integral of the first kind via the arithmetic–geometric mean:
/// K(k) = π / (2 AGM(1, √(1 − k²))) (Abramowitz & Stegun 17.6).
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..40 {
        let (na, nb) = (0.5 * (a + b), (a * b).sqrt());
        a = na;
        b = nb;
    }
    a
}

#[test]
fn energy_is_conserved_without_input_or_damping() {
    // Issue #4: relative drift ≤ 1e-9 over 100 periods (free rocking, 0.5 rad amplitude).
    let mut ride = ride_on(flat(10.0), Command::default(), 0.0);
    ride.initial_offset = [0.5, 0.0];
    let options = SimulationOptions {
        residual_window_periods: 100.0,
        ..tight()
    };
    let out = simulate_ride(&ride, &options).unwrap();
    let r = &ride.robot;
    let e0 = r.energy(r.equilibrium_angle(0.75) + 0.5, 0.0, 0.75);
    let e1 = r.energy(out.final_state[0], out.final_state[1], 0.75);
    let drift = ((e1 - e0) / e0).abs();
    assert!(drift <= 1e-9, "relative energy drift {drift}");
    // The window max over 100 periods must find the 0.5 rad turning points again.
    assert!((out.metrics.residual_window_max - 0.5).abs() < 1e-9);
    assert!((out.metrics.residual_amplitude - 0.5).abs() < 1e-12);
}

#[test]
fn small_oscillation_frequency_is_sqrt_gd_over_ip() {
    // After exactly 20 linearised periods 2π/√(gD/I_P) a 1e-4 rad oscillation is back at
    // its turning point; the amplitude correction to the period (A²/16 ≈ 6e-10, pendulum
    // series) is below the tolerance: |δ'|/(ωA) = |sin(2π·20·ε)| ≤ 1e-6 ⇒ ε ≲ 8e-9.
    let mut ride = ride_on(flat(10.0), Command::default(), 0.0);
    let a = 1e-4;
    ride.initial_offset = [a, 0.0];
    let options = SimulationOptions {
        residual_window_periods: 20.0,
        ..tight()
    };
    let out = simulate_ride(&ride, &options).unwrap();
    let r = &ride.robot;
    let omega = (r.gravity * r.restoring_moment(0.75) / r.inertia(0.75)).sqrt();
    let delta = out.final_state[0] - r.equilibrium_angle(0.75);
    assert!((delta - a).abs() < 1e-10);
    assert!((out.final_state[1] / (omega * a)).abs() < 1e-6);
}

#[test]
fn large_amplitude_period_matches_elliptic_integral() {
    // The free motion is a pendulum in δ: I_P δ'' = −g D sin δ, period
    // T = 2π / (ω AGM(1, cos(A/2))) (exact, via K(k) with k = sin(A/2)). Start at the
    // turning point A = 1.2 rad and integrate exactly one period.
    let mut ride = ride_on(flat(10.0), Command::default(), 0.0);
    let amp = 1.2;
    ride.initial_offset = [amp, 0.0];
    let ratio = 1.0 / agm(1.0, (0.5 * amp).cos());
    let options = SimulationOptions {
        residual_window_periods: ratio,
        ..tight()
    };
    let out = simulate_ride(&ride, &options).unwrap();
    let r = &ride.robot;
    let delta = out.final_state[0] - r.equilibrium_angle(0.75);
    assert!((delta - amp).abs() < 1e-8, "{delta}");
    assert!(out.final_state[1].abs() < 1e-8, "{}", out.final_state[1]);
}

#[test]
fn pivot_kinematics_match_finite_differences_of_the_catenary() {
    // Independent check of Ẍ, Ÿ: differentiate the position x(σ(t)), y(σ(t)) of the
    // catenary twice numerically (central differences, h = 1e-3 s, error O(h²) ≈ 1e-7).
    let cat = table7_cable();
    for direction in [Direction::Forward, Direction::Backward] {
        let path = TravelPath::new(PathModel::Catenary(cat), direction);
        let (s0, v, a) = (30.0, 0.6, 0.8);
        let pos = |t: f64| {
            let s = s0 + v * t + 0.5 * a * t * t;
            let p = cat.point_at_arc_length(path.cable_arc_length(s));
            // Robot frame: x forward.
            let sign = if direction == Direction::Forward {
                1.0
            } else {
                -1.0
            };
            (sign * p.x, p.y)
        };
        let h = 1e-3;
        let (xp, yp) = pos(h);
        let (x0, y0) = pos(0.0);
        let (xm, ym) = pos(-h);
        let ax = (xp - 2.0 * x0 + xm) / (h * h);
        let ay = (yp - 2.0 * y0 + ym) / (h * h);
        let (ex, ey) = path.pivot_acceleration(s0, v, a);
        assert!((ax - ex).abs() < 1e-5, "{direction:?}: {ax} vs {ex}");
        assert!((ay - ey).abs() < 1e-5, "{direction:?}: {ay} vs {ey}");
        // And the fast slope/curvature path equals Catenary::point_at_arc_length.
        let p = cat.point_at_arc_length(path.cable_arc_length(s0));
        let (c, sn, k) = path.slope_and_curvature(s0);
        let sign = if direction == Direction::Forward {
            1.0
        } else {
            -1.0
        };
        assert!((c - p.cos_slope).abs() < 1e-15);
        assert!((sn - sign * p.sin_slope).abs() < 1e-15);
        assert!((k - p.curvature).abs() < 1e-18);
    }
}

#[test]
fn flat_path_residual_converges_to_linear_closed_form() {
    // Scaling distance, speed and acceleration by ε keeps every step time and scales the
    // forcing by ε: the nonlinear residual / linear closed form → 1 with error O(ε²).
    let base = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
    let mut errors = Vec::new();
    for eps in [1.0, 0.1, 0.01] {
        let steps: Vec<AccelerationStep> = base
            .steps()
            .iter()
            .map(|s| AccelerationStep {
                time_s: s.time_s,
                delta_acceleration: s.delta_acceleration * eps,
            })
            .collect();
        let command = Command::from_steps(steps).unwrap();
        let ride = ride_on(flat(10.0), command, 0.0);
        let out = simulate_ride(&ride, &tight()).unwrap();
        let (_, lin) = linear_residual(&ride);
        errors.push((out.metrics.residual_amplitude / lin - 1.0).abs());
    }
    // At ε = 1 the nonlinear answer differs by ~1 % (physics.md §8); each decade of ε must
    // cut the difference by close to 100.
    assert!(errors[0] > 1e-3 && errors[0] < 5e-2, "{errors:?}");
    assert!(errors[1] < errors[0] / 50.0, "{errors:?}");
    assert!(errors[2] < errors[1] / 50.0, "{errors:?}");
    assert!(errors[2] < 1e-5, "{errors:?}");
}

#[test]
fn linear_closed_form_matches_integrated_linear_model() {
    // Integrate δ'' + 2ζωδ' + ω²δ = −(ω²/g)u numerically (an independent route) and compare
    // with the closed form, damped and undamped.
    struct Linear<'a> {
        omega: f64,
        zeta: f64,
        command: &'a Command,
    }
    impl System<2> for Linear<'_> {
        fn derivative(&self, t: f64, y: &[f64; 2]) -> [f64; 2] {
            let u = self.command.acceleration(t);
            [
                y[1],
                -2.0 * self.zeta * self.omega * y[1] - self.omega * self.omega * (y[0] + u / 9.81),
            ]
        }
    }
    let command = Command::bang_coast_bang(2.0, 0.4, 1.0).unwrap();
    for zeta in [0.0, 0.1] {
        let sys = Linear {
            omega: 3.0,
            zeta,
            command: &command,
        };
        let mut run = Integration::new(tight().ode);
        let mut y = [0.0, 0.0];
        let steps = command.steps();
        for w in steps.windows(2) {
            y = ode::integrate(&sys, w[0].time_s, y, w[1].time_s, &mut run, |_| {}).unwrap();
        }
        let (d, dd) = linear_response(3.0, zeta, 9.81, steps, command.end_time());
        assert!(
            (d - y[0]).abs() < 1e-10 && (dd - y[1]).abs() < 1e-10,
            "{zeta}"
        );
        let amp = linear_residual_amplitude(3.0, zeta, 9.81, steps);
        assert!((amp - y[0].hypot(y[1] / 3.0)).abs() < 1e-10);
    }
}

#[test]
fn linear_transient_peak_matches_dense_sampling() {
    let command = Command::bang_coast_bang(3.0, 0.3, 1.0).unwrap();
    let steps = command.steps();
    let omega = 2.98;
    let peak = linear_transient_peak(omega, 0.0, 9.81, steps);
    let mut sampled: f64 = 0.0;
    let n = 200_000;
    for j in 0..=n {
        let t = command.end_time() * f64::from(j) / f64::from(n);
        sampled = sampled.max(linear_response(omega, 0.0, 9.81, steps, t).0.abs());
    }
    // Sampling at 5e-5 s under-estimates a maximum by at most ~ (ω dt)²/2 relative.
    assert!(
        peak >= sampled && peak - sampled < 1e-9 * peak.max(1e-3),
        "{peak} {sampled}"
    );
}

/// Regression (issue 13, item 5): with damping, the transient peak sampled the whole command
/// at 64 points per period, so a 3e6 s move meant 1e8 samples (an endless run). Pieces longer
/// than 1560 periods are now sampled over their first two damped periods, where their peak
/// lies. Reference, closed form: a triangular move (+a, −2a, +a) with pieces of 26 000
/// periods settles at −a/g before the second step, then overshoots the new equilibrium +a/g by
/// 2a/g · e^{−ζπ/√(1−ζ²)}: peak (a/g)(1 + 2 e^{−ζπ/√(1−ζ²)}). Tolerance 0.5 %: 64 samples
/// per period find a maximum to (2π/64)²/2.
#[test]
fn damped_linear_transient_peak_is_bounded_and_matches_the_closed_form() {
    let (a, g, omega, zeta) = (1e-6, 9.81, 2.98, 0.05);
    let command = Command::bang_coast_bang(3000.0, 0.3, a).unwrap();
    assert_eq!(command.steps().len(), 3, "a triangular move");
    let start = std::time::Instant::now();
    let peak = linear_transient_peak(omega, zeta, g, command.steps());
    let expected =
        a / g * (1.0 + 2.0 * (-zeta * core::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp());
    assert!(
        (peak - expected).abs() <= 5e-3 * expected,
        "{peak} {expected}"
    );
    // 1.1e5 s of command, bounded work: it returns at once.
    assert!(start.elapsed().as_secs_f64() < 1.0);
}

#[test]
fn zv_at_own_frequency_cancels_linear_residual() {
    // Issue #4: ≤ 1 % of the unshaped residual on the linear model. The ZV condition makes
    // the linear residual vanish identically (Singer & Seering 1990), so far below 1 %.
    let ride = table7_ride(Direction::Forward, Placement::EndAtFarSupport);
    let f = ride.robot.natural_frequency_hz(0.75);
    let zv = Shaper::zv(Mode::new(f, 0.0).unwrap());
    let shaped = Ride {
        command: ride.command.shaped(&zv),
        ..ride.clone()
    };
    let (_, unshaped_res) = linear_residual(&ride);
    let (_, shaped_res) = linear_residual(&shaped);
    assert!(unshaped_res > 1e-3);
    assert!(shaped_res <= 0.01 * unshaped_res);
    assert!(shaped_res < 1e-12 * unshaped_res.max(1.0) + 1e-15);
    // Designed at the thesis's rounded 0.47 Hz, a visible residual remains (physics.md §6).
    let zv_rounded = Shaper::zv(Mode::new(0.47, 0.0).unwrap());
    let rounded = Ride {
        command: ride.command.shaped(&zv_rounded),
        ..ride.clone()
    };
    let (_, rounded_res) = linear_residual(&rounded);
    assert!(rounded_res > 1e-3 * unshaped_res);
}

#[test]
fn residual_from_energy_matches_window_maximum() {
    // Default Table 7 ride: two independent measures of the same residual.
    let ride = table7_ride(Direction::Forward, Placement::EndAtFarSupport);
    let out = simulate_ride(&ride, &tight()).unwrap();
    let m = out.metrics;
    assert!(m.residual_amplitude > 0.01);
    assert!((m.residual_window_max - m.residual_amplitude).abs() < 1e-9);
    assert!((m.residual_window_peak_to_peak - m.residual_peak_to_peak).abs() < 2e-9);
    assert!(!m.rotates);
    assert!((m.command_duration - 10.3).abs() < 1e-12);
    // The nonlinear answer is within a few per cent of the linear closed form (physics.md §8).
    let (lin_peak, lin_res) = linear_residual(&ride);
    assert!((m.residual_amplitude / lin_res - 1.0).abs() < 0.03);
    assert!((m.transient_peak / lin_peak - 1.0).abs() < 0.05);
}

#[test]
fn travelling_backward_mirrors_the_response() {
    // The level catenary is symmetric about mid-span, so riding backward to the left support
    // is the mirror image of riding forward to the right one: identical θ in the robot's frame.
    for placement in [Placement::EndAtFarSupport, Placement::MidSpan] {
        let fwd = simulate_ride(&table7_ride(Direction::Forward, placement), &tight()).unwrap();
        let bwd = simulate_ride(&table7_ride(Direction::Backward, placement), &tight()).unwrap();
        let (a, b) = (fwd.metrics, bwd.metrics);
        assert!((a.residual_amplitude - b.residual_amplitude).abs() < 1e-11);
        assert!((a.transient_peak - b.transient_peak).abs() < 1e-11);
    }
    // Mirror pair with explicit start positions: forward from σ = 10 m (downhill toward the
    // middle) equals backward from σ = S − 10 m.
    let cat = table7_cable();
    let s = cat.length();
    let fwd_path = TravelPath::new(PathModel::Catenary(cat), Direction::Forward);
    let bwd_path = TravelPath::new(PathModel::Catenary(cat), Direction::Backward);
    let command = Command::bang_coast_bang(3.0, 0.5, 1.0).unwrap();
    let f = Placement::StartArcLength(10.0)
        .start(&fwd_path, 3.0)
        .unwrap();
    let b = Placement::StartArcLength(s - 10.0)
        .start(&bwd_path, 3.0)
        .unwrap();
    let fo = simulate_ride(&ride_on(fwd_path, command.clone(), f), &tight()).unwrap();
    let bo = simulate_ride(&ride_on(bwd_path, command.clone(), b), &tight()).unwrap();
    assert!((fo.metrics.residual_amplitude - bo.metrics.residual_amplitude).abs() < 1e-11);
    // ...and uphill differs from downhill, so the test can tell directions apart.
    let up = simulate_ride(&ride_on(fwd_path, command.clone(), s - 13.0), &tight()).unwrap();
    assert!((up.metrics.residual_amplitude - fo.metrics.residual_amplitude).abs() > 1e-6);
}

#[test]
fn rk4_ride_shows_fourth_order() {
    // Whole ride (restarts at the command steps) with fixed-step RK4 against a tight DP5
    // reference: halving the step divides the error by ≈ 16.
    let ride = table7_ride(Direction::Forward, Placement::EndAtFarSupport);
    let reference = simulate_ride(&ride, &tight()).unwrap();
    let err = |h: f64| {
        let options = SimulationOptions {
            ode: Settings {
                method: Method::Rk4,
                fixed_step: h,
                ..Settings::default()
            },
            ..SimulationOptions::default()
        };
        let out = simulate_ride(&ride, &options).unwrap();
        (out.metrics.residual_amplitude - reference.metrics.residual_amplitude).abs()
    };
    let (e1, e2) = (err(0.02), err(0.01));
    let order = (e1 / e2).log2();
    assert!((order - 4.0).abs() < 0.3, "order {order} ({e1}, {e2})");
}

#[test]
fn counterweight_motion_is_driven_and_settles() {
    // Transition phase only (Table 8: 0 → 0.75 m, 0.35 m/s, 1 m/s², start 0 s), pivot at
    // rest. Starting at the l_act = 0 equilibrium, the body must end rocking about the
    // l_act = 0.75 m equilibrium with a small residual; the window check agrees with energy.
    let move_cw = Command::bang_coast_bang(0.75, 0.35, 1.0).unwrap();
    let mut ride = ride_on(flat(10.0), Command::default(), 0.0);
    ride.initial_l_act = 0.0;
    ride.counterweight = move_cw;
    let out = simulate_ride(&ride, &tight()).unwrap();
    let m = out.metrics;
    assert!((m.quiet_time - (0.35 + 0.75 / 0.35)).abs() < 1e-12);
    assert!(m.residual_amplitude > 0.0 && m.residual_amplitude < 0.1);
    assert!((m.residual_window_max - m.residual_amplitude).abs() < 1e-8);
}

#[test]
fn bad_rides_are_rejected() {
    let cat = table7_cable();
    let path = TravelPath::new(PathModel::Catenary(cat), Direction::Forward);
    let e = Placement::EndAtFarSupport.start(&path, 300.0).unwrap_err();
    assert_eq!(e.name, "distance");
    let e = Placement::StartArcLength(272.0)
        .start(&path, 3.0)
        .unwrap_err();
    assert_eq!(e.name, "start_arc_length");
    let mut ride = table7_ride(Direction::Forward, Placement::MidSpan);
    ride.robot.m_act = -1.0;
    assert!(matches!(
        simulate_ride(&ride, &SimulationOptions::default()),
        Err(Error::Parameter(p)) if p.name == "m_act"
    ));
}

#[test]
fn piece_derivative_equals_reference_equation() {
    // The precomputed right-hand side must equal RobotParameters::angular_acceleration (the
    // documented equation) for a resting and for a moving counterweight, with damping.
    let robot = RobotParameters {
        damping_ratio: 0.05,
        pulley_inertia: 0.7,
        ..RobotParameters::table7()
    };
    let c_theta = robot.rotational_damping();
    let path = TravelPath::new(PathModel::Catenary(table7_cable()), Direction::Backward);
    for (l_dot0, l_ddot) in [(0.0, 0.0), (0.2, -0.8)] {
        let piece = Piece::new(
            &robot,
            &path,
            1.0,
            (40.0, 0.3, 0.7),
            (0.5, l_dot0, l_ddot),
            c_theta,
        );
        let (t, y) = (1.37, [0.9, -0.4]);
        let tau = t - 1.0;
        let (s, v) = (40.0 + 0.3 * tau + 0.35 * tau * tau, 0.3 + 0.7 * tau);
        let (ax, ay) = path.pivot_acceleration(s, v, 0.7);
        let l = 0.5 + l_dot0 * tau + 0.5 * l_ddot * tau * tau;
        let expected = robot.angular_acceleration(
            y[0],
            y[1],
            ax,
            ay,
            l,
            l_dot0 + l_ddot * tau,
            l_ddot,
            c_theta,
        );
        let got = piece.derivative(t, &y);
        assert!(
            (got[1] - expected).abs() < 1e-13 * expected.abs().max(1.0),
            "{got:?} vs {expected}"
        );
        assert_eq!(got[0], y[1]);
    }
}

#[test]
fn zero_window_skips_cross_check_only() {
    // Same energy-based residual without the window; the window metrics become NaN.
    let ride = table7_ride(Direction::Forward, Placement::EndAtFarSupport);
    let with = simulate_ride(&ride, &tight()).unwrap();
    let options = SimulationOptions {
        residual_window_periods: 0.0,
        ..tight()
    };
    let without = simulate_ride(&ride, &options).unwrap();
    assert!((with.metrics.residual_amplitude - without.metrics.residual_amplitude).abs() < 1e-12);
    assert!(without.metrics.residual_window_max.is_nan());
    assert!(without.statistics.rhs_evaluations < with.statistics.rhs_evaluations);
    let bad = SimulationOptions {
        residual_window_periods: -1.0,
        ..tight()
    };
    assert!(simulate_ride(&ride, &bad).is_err());
}

#[test]
fn damped_small_ride_matches_damped_closed_form() {
    // With ζ = 0.05 (c_θ = 2ζ√(gD I_P)) and pulley inertia J_p = 2 kg m², a small ride on a
    // flat path must match the damped linear closed form δ'' + 2ζωδ' + ω²δ = −(ω²/g)u with
    // ω = √(gD/(I_P)), I_P including J_p: checks the damping and inertia terms' scale and sign.
    let steps: Vec<AccelerationStep> = Command::bang_coast_bang(3.0, 0.3, 1.0)
        .unwrap()
        .steps()
        .iter()
        .map(|s| AccelerationStep {
            time_s: s.time_s,
            delta_acceleration: 1e-3 * s.delta_acceleration,
        })
        .collect();
    let mut ride = ride_on(flat(10.0), Command::from_steps(steps.clone()).unwrap(), 0.0);
    ride.robot.damping_ratio = 0.05;
    ride.robot.pulley_inertia = 2.0;
    let r = ride.robot;
    let omega = (r.gravity * r.restoring_moment(0.75) / (r.inertia(0.75))).sqrt();
    assert!((r.inertia(0.75) - 30.28125).abs() < 1e-12);
    let out = simulate_ride(&ride, &tight()).unwrap();
    let (d, d_dot) = linear_response(omega, 0.05, r.gravity, &steps, ride.quiet_time());
    // The energy-based amplitude at the quiet time equals √(δ² + (δ'/ω)²) to first order.
    let lin = d.hypot(d_dot / omega);
    assert!(
        (out.metrics.residual_amplitude / lin - 1.0).abs() < 1e-4,
        "{} vs {lin}",
        out.metrics.residual_amplitude
    );
    // Damping: the window (after the quiet time) sees less than the energy at the quiet time.
    assert!(out.metrics.residual_window_max < out.metrics.residual_amplitude);
}

#[test]
fn shaped_transition_leaves_far_less_rocking() {
    // Counterweight transition alone (0 → 0.75 m, Table 8), pivot at rest: unshaped it leaves
    // ~0.46°; ZV-shaped at the end configuration's frequency, ≲ 0.07°. Not zero: with l_act
    // moving, the system is time-varying (frequency 0.553 → 0.475 Hz, Coriolis and l̈ terms),
    // so convolution with a fixed-frequency shaper cannot cancel it exactly.
    let up = Command::bang_coast_bang(0.75, 0.35, 1.0).unwrap();
    let r = RobotParameters::table7();
    let residual = |counterweight: Command| {
        let mut ride = ride_on(flat(10.0), Command::default(), 0.0);
        ride.initial_l_act = 0.0;
        ride.counterweight = counterweight;
        simulate_ride(&ride, &tight())
            .unwrap()
            .metrics
            .residual_amplitude
    };
    let unshaped = residual(up.clone());
    let zv = Shaper::zv(Mode::new(r.natural_frequency_hz(0.75), 0.0).unwrap());
    let shaped = residual(up.shaped(&zv));
    assert!(unshaped > 0.005 && unshaped < 0.01, "{unshaped}");
    assert!(shaped < 0.2 * unshaped, "{shaped} vs {unshaped}");
}

/// Regression (issue 12): `path::Reversed` flipped κ while [`TravelPath`] keeps it; the
/// former is gone, and the travel frame's sign convention is pinned here. Reference: a level
/// catenary y = a cosh(x/a) has curvature 1/a at its lowest point (closed form), its centre
/// of curvature above the cable; so a robot passing mid-span at speed v in either direction
/// feels the upward centripetal acceleration Ÿ = v²/a, and the slope it sees ahead is
/// mirrored (uphill ahead on the far half whichever way it travels).
#[test]
fn backward_travel_keeps_the_curvature_sign_of_a_sagging_cable() {
    let cat = table7_cable();
    let mid = 0.5 * cat.length();
    let quarter = 0.25 * cat.length();
    for direction in [Direction::Forward, Direction::Backward] {
        let path = TravelPath::new(PathModel::Catenary(cat), direction);
        let (cos, sin, kappa) = path.slope_and_curvature(mid);
        assert!(
            (kappa - 1.0 / cat.a()).abs() < 1e-12 / cat.a(),
            "{direction:?}: {kappa}"
        );
        assert!(sin.abs() < 1e-12 && (cos - 1.0).abs() < 1e-12);
        let v = 0.3;
        let (ax, ay) = path.pivot_acceleration(mid, v, 0.0);
        assert!(
            ax.abs() < 1e-15 && (ay - v * v / cat.a()).abs() < 1e-15,
            "{ax} {ay}"
        );
        // A quarter of the way along the direction of travel the cable descends ahead,
        // three quarters along it climbs, in both directions.
        assert!(path.slope_and_curvature(quarter).1 < 0.0, "{direction:?}");
        assert!(
            path.slope_and_curvature(3.0 * quarter).1 > 0.0,
            "{direction:?}"
        );
        assert!(path.slope_and_curvature(quarter).2 > 0.0, "{direction:?}");
    }
}

/// At the equilibrium θ_eq the combined centre of mass hangs straight below the pivot (zero
/// gravity torque, and stable): an independent check of `mass_positions`' body frame against
/// the module's θ_eq = atan2(C, B), for Table 7 and for a robot with l_low < R l_up.
#[test]
fn mass_positions_put_the_centre_of_mass_below_the_pivot_at_equilibrium() {
    for robot in [
        RobotParameters::table7(),
        RobotParameters {
            l_low: 0.02,
            ..RobotParameters::table7()
        },
    ] {
        for l_act in [0.0, 0.3, 0.75] {
            let theta = robot.equilibrium_angle(l_act);
            let (upper, weight) = robot.mass_positions(theta, l_act);
            let total = robot.m_t + robot.m_act;
            let com_x = (robot.m_t * upper[0] + robot.m_act * weight[0]) / total;
            let com_y = (robot.m_t * upper[1] + robot.m_act * weight[1]) / total;
            assert!(com_x.abs() < 1e-12, "l_act {l_act}: x_com = {com_x}");
            assert!(com_y < 0.0, "l_act {l_act}: y_com = {com_y}");
            // Rigid body: the link lengths do not change with θ.
            assert!((upper[0].hypot(upper[1]) - robot.l_up).abs() < 1e-12);
            assert!((weight[0].hypot(weight[1]) - robot.l_low.hypot(l_act)).abs() < 1e-12);
        }
    }
}

/// `world_point` walks the cable from the end the ride starts toward: forward it is the
/// catenary's point at σ = s, backward at σ = S − s.
#[test]
fn world_point_is_the_cable_point_in_either_direction() {
    let cable = Catenary::from_span_sag(200.0, 9.7).unwrap();
    let length = cable.length();
    for (direction, sigma) in [
        (Direction::Forward, 30.0),
        (Direction::Backward, length - 30.0),
    ] {
        let path = TravelPath::new(PathModel::Catenary(cable), direction);
        let p = path.world_point(30.0);
        let q = cable.point_at_arc_length(sigma);
        assert!((p.x - q.x).abs() < 1e-12 && (p.y - q.y).abs() < 1e-12);
    }
}
