//! Property test over extreme values (issue 13): the public constructors and solver entries of
//! `cableride` — the catenary, the elastic catenary and Irvine's theory, every moving-load
//! model through `Case::from_preset` and `respond`, and the rocking ride through every scenario
//! key and `simulate` — given 0, ±1e-300, ±1e308, NaN or ±inf in one input (the others as the
//! thesis gives them, or ordinary), return a named error or a finite result: never a panic, an
//! abort or an endless loop. Each property runs under a watchdog thread.

use cableride::Error;
use cableride::cable::case::{Case, CaseOverrides};
use cableride::cable::irvine::IrvineCable;
use cableride::cable::lumped::CrossingSettings;
use cableride::cable::response::{ResponseOptions, respond};
use cableride::cable::{CableProperties, Catenary, ElasticCatenary, ResponseModel};
use cableride::scenario::{Scenario, simulate};
use proptest::prelude::*;
use std::time::{Duration, Instant};

const EXTREMES: [f64; 9] = [
    0.0,
    1e-300,
    -1e-300,
    1e308,
    -1e308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -0.0,
];
/// Longest one case may take (debug build).
const CASE_LIMIT: Duration = Duration::from_secs(30);

/// An extreme value (half the draws) or an ordinary one near `typical`.
fn arg(typical: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(EXTREMES.to_vec()),
        (0.5f64..2.0).prop_map(move |k| typical * k),
    ]
}

fn finite(values: impl IntoIterator<Item = f64>) -> bool {
    values.into_iter().all(f64::is_finite)
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Runs `body` on its own thread; fails when it has not finished after `limit`.
fn with_watchdog(name: &'static str, limit: Duration, body: impl FnOnce() + Send + 'static) {
    let start = Instant::now();
    let handle = std::thread::spawn(body);
    while !handle.is_finished() {
        assert!(
            start.elapsed() < limit,
            "{name}: still running after {limit:?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    if let Err(panic) = handle.join() {
        std::panic::resume_unwind(panic);
    }
}

fn check<T>(what: &str, start: Instant, r: &Result<T, Error>, ok: impl Fn(&T) -> bool) {
    assert!(
        start.elapsed() < CASE_LIMIT,
        "{what}: took {:?}",
        start.elapsed()
    );
    if let Ok(v) = r {
        assert!(ok(v), "{what}: a non-finite result was returned as Ok");
    }
}

fn finite_catenary(c: &Catenary) -> bool {
    let p = c.point_at_arc_length(0.5 * c.length());
    finite([
        c.span(),
        c.a(),
        c.b(),
        c.c(),
        c.length(),
        c.sag(),
        c.min_radius_of_curvature(),
        p.x,
        p.y,
        p.curvature,
    ])
}

#[test]
fn catenary_elastic_and_irvine() {
    with_watchdog("statics", Duration::from_secs(600), || {
        proptest!(config(2000), |(span in arg(137.0), sag in arg(2.5), length in arg(140.0), h in arg(5.0), mu in arg(15.0), ea in arg(1e8), g in arg(9.81))| {
            let t = Instant::now();
            check("from_span_sag", t, &Catenary::from_span_sag(span, sag), finite_catenary);
            check("from_span_length", t, &Catenary::from_span_length(span, length), finite_catenary);
            check("from_length_sag", t, &Catenary::from_length_sag(length, sag), finite_catenary);
            check("inclined_from_span_sag", t, &Catenary::inclined_from_span_sag(span, h, sag), finite_catenary);
            check("inclined_from_span_length", t, &Catenary::inclined_from_span_length(span, h, length), finite_catenary);
            let properties = CableProperties { mass_per_length: mu, axial_stiffness: ea, gravity: g };
            let elastic = ElasticCatenary::from_span_sag(&properties, span, sag);
            check("ElasticCatenary::from_span_sag", t, &elastic, |e| finite([e.horizontal_tension(), e.unstretched_length(), e.stretched_length()]));
            check("from_unstretched_length", t, &ElasticCatenary::from_unstretched_length(&properties, span, h, length),
                |e| finite([e.horizontal_tension(), e.stretched_length()]));
            if let Ok(e) = &elastic {
                check("with_point_load_at_x", t, &e.with_point_load_at_x(0.5 * span, 900.0), |l| finite([l.horizontal_tension()]));
                let irvine = IrvineCable::from_elastic(e);
                if irvine.validate().is_ok() {
                    prop_assert!(finite(irvine.in_plane_symmetric_hz(3)), "Irvine frequencies");
                    prop_assert!(finite(irvine.in_plane_antisymmetric_hz(3)));
                    prop_assert!(finite([irvine.lambda_squared()]));
                }
            }
        });
    });
}

/// One override of the case (by index) set to `value`.
fn overrides(field: usize, value: f64) -> CaseOverrides {
    let mut o = CaseOverrides::default();
    let slot = match field {
        0 => &mut o.span,
        1 => &mut o.sag,
        2 => &mut o.radius,
        3 => &mut o.area,
        4 => &mut o.second_moment_of_area,
        5 => &mut o.youngs_modulus,
        6 => &mut o.mass_density,
        7 => &mut o.weight_density,
        8 => &mut o.mass_per_length,
        9 => &mut o.axial_stiffness,
        10 => &mut o.damping_ratio,
        11 => &mut o.load_mass,
        12 => &mut o.speed,
        13 => &mut o.start_x,
        14 => &mut o.distance,
        _ => &mut o.gravity,
    };
    *slot = Some(value);
    o
}

#[test]
fn every_moving_load_model() {
    with_watchdog("moving-load models", Duration::from_secs(900), || {
        let fast = [
            ResponseModel::TwoSpring,
            ResponseModel::TwoSpringCorrected,
            ResponseModel::Beam,
            ResponseModel::BeamAsPublished,
            ResponseModel::String,
        ];
        proptest!(config(600), |(field in 0usize..16, value in arg(1.0), model in 0usize..5, preset in prop::sample::select(vec!["table1", "table4", "aster570"]))| {
            let t = Instant::now();
            let case = Case::from_preset(preset, &overrides(field, value));
            check("Case::from_preset", t, &case, |c| c.conductor.validate().is_ok());
            if let Ok(case) = &case {
                let options = ResponseOptions { step: 1e-2, points: 201, modes: 20, ..ResponseOptions::default() };
                let r = respond(fast[model], case, &options);
                check("respond", t, &r, |r| finite(r.trajectory.deflection_down.iter().chain(&r.trajectory.load_x).copied()));
            }
        });
        // The lumped-mass cable is the expensive model: fewer cases, a coarse cable.
        proptest!(config(48), |(field in 0usize..16, value in arg(1.0))| {
            let t = Instant::now();
            if let Ok(case) = Case::from_preset("table1", &overrides(field, value)) {
                let options = ResponseOptions {
                    lumped: CrossingSettings { segments: 6, max_step: 0.1, ..CrossingSettings::default() },
                    ..ResponseOptions::default()
                };
                let r = respond(ResponseModel::LumpedMass, &case, &options);
                check("respond lumped-mass", t, &r, |r| finite(r.trajectory.deflection_down.iter().copied()));
            }
        });
    });
}

/// Every numeric scenario key.
const KEYS: &[&str] = &[
    "cable.span",
    "cable.length",
    "cable.sag",
    "cable.height_difference",
    "cable.slope_deg",
    "robot.m_t",
    "robot.m_act",
    "robot.l_up",
    "robot.l_low",
    "robot.l_act",
    "robot.pulley_inertia",
    "robot.damping_ratio",
    "robot.gravity",
    "command.distance",
    "command.max_velocity",
    "command.max_acceleration",
    "command.start_time",
    "counterweight.initial_l_act",
    "counterweight.transition_start_time",
    "counterweight.max_velocity",
    "counterweight.max_acceleration",
    "counterweight.lowering_delay",
    "counterweight.final_l_act",
    "shaper.frequency_hz",
    "shaper.damping",
    "shaper.v_tol",
    "solver.relative_tolerance",
    "solver.absolute_tolerance",
    "solver.fixed_step",
    "solver.residual_window_periods",
    "solver.sample_interval",
];

#[test]
fn every_scenario_key_through_simulate() {
    with_watchdog("scenario", Duration::from_secs(900), || {
        proptest!(config(600), |(key in prop::sample::select(KEYS.to_vec()), value in prop::sample::select(EXTREMES.to_vec()), method in prop::sample::select(vec!["linear", "dop853", "rk4"]), phases in any::<bool>())| {
            let t = Instant::now();
            let mut s = Scenario::default();
            s.set("solver.method", method).unwrap();
            if phases && method != "linear" {
                s.set("counterweight.transition", "true").unwrap();
                s.set("counterweight.lowering", "true").unwrap();
            }
            s.set_number(key, value).unwrap();
            let r = simulate(&s);
            check("simulate", t, &r, |r| {
                finite([r.natural_frequency_hz, r.equilibrium_angle, r.start_arc_length])
                    && r.runs.iter().all(|run| {
                        let m = &run.metrics;
                        // The command reaches its distance: a duration that fits it (issue 13).
                        finite([m.command_duration, m.transient_peak, m.residual_amplitude, m.quiet_time, run.time_penalty])
                            && m.command_duration > 0.0
                    })
            });
        });
    });
}
