//! Scenario parsing, overrides, resolution errors and the thesis's qualitative findings.

use super::*;
use crate::robot::{Direction, PathModel};

fn linear() -> Scenario {
    let mut s = Scenario::default();
    s.set("solver.method", "linear").unwrap();
    s
}

#[test]
fn default_is_table7() {
    let r = Scenario::default().resolve().unwrap();
    // Table 7 read as arc length 274 m + sag 9.7 m: span 2a asinh(S/2a), a = (S²/4 − s²)/2s.
    let a = (137.0f64 * 137.0 - 9.7 * 9.7) / (2.0 * 9.7);
    let span = 2.0 * a * (137.0 / a).asinh();
    match r.path.model() {
        PathModel::Catenary(c) => {
            assert!((c.span() - span).abs() < 1e-9);
            // Support slope ≈ 8.1° (atan(sinh(L/2a))).
            let slope = c.support_slope_angles().1.to_degrees();
            assert!((slope - (span / (2.0 * a)).sinh().atan().to_degrees()).abs() < 1e-9);
            assert!((slope - 8.1).abs() < 0.05);
        }
        other @ (PathModel::Straight(_) | PathModel::Loaded(_)) => panic!("{other:?}"),
    }
    assert!((r.start - (274.0 - 3.0)).abs() < 1e-9);
    assert!((r.shaper_mode.frequency_hz() - 0.4747).abs() < 1e-4);
    assert_eq!(r.shaper.as_ref().unwrap().0, ShaperKind::Zv);
    assert!((r.command.end_time() - 10.3).abs() < 1e-12);
}

#[test]
fn toml_round_trip_and_dump_of_filled_scenario() {
    let text = r#"
        [cable]
        span = 300.0
        sag = 10.0
        [command]
        distance = 2.5
        max_velocity = 0.4
        direction = "backward"
        placement = "mid_span"
        [shaper]
        kind = "none"
    "#;
    let s = Scenario::from_toml_str(text).unwrap();
    assert_eq!(s.cable.span, Some(300.0));
    assert_eq!(s.command.direction, Direction::Backward);
    let resolved = s.resolve().unwrap();
    let dumped = resolved.filled.to_toml_string().unwrap();
    let again = Scenario::from_toml_str(&dumped).unwrap();
    assert_eq!(again, resolved.filled);
    assert_eq!(again.resolve().unwrap(), resolved);
}

#[test]
fn unknown_keys_and_wrong_types_are_errors() {
    let e = Scenario::from_toml_str("[robot]\nmass = 3.0\n").unwrap_err();
    assert!(e.to_string().contains("robot.mass = 3.0 (line 2)"), "{e}");
    let e = Scenario::from_toml_str("# ride\n[command]\ndistance = \"far\"\n").unwrap_err();
    assert!(
        e.to_string()
            .contains("command.distance = \"far\" (line 3)"),
        "{e}"
    );
    let e = Scenario::from_toml_str("[rocket]\nx = 1\n").unwrap_err();
    assert!(e.to_string().contains("rocket"), "{e}");

    let mut s = Scenario::default();
    let e = s.set("robot.mass", "3").unwrap_err();
    assert!(
        matches!(&e, Error::UnknownKey { key, .. } if key == "robot.mass"),
        "{e}"
    );
    let e = s.set("rocket.x", "3").unwrap_err();
    assert!(matches!(e, Error::UnknownKey { .. }));
    let e = s.set("command.distance", "abc").unwrap_err();
    assert!(
        matches!(&e, Error::InvalidValue { key, .. } if key == "command.distance"),
        "{e}"
    );
    let e = s.set("command.direction", "sideways").unwrap_err();
    assert!(e.to_string().contains("command.direction"), "{e}");
    // A failed set leaves the scenario unchanged.
    assert_eq!(s, Scenario::default());
}

#[test]
fn set_accepts_numbers_words_and_resets() {
    let mut s = Scenario::default();
    s.apply_overrides([
        "command.max_velocity=0.4",
        "shaper.kind=none",
        "robot.m_t=12",
    ])
    .unwrap();
    assert_eq!(s.command.max_velocity, 0.4);
    assert_eq!(s.shaper.kind, "none");
    assert_eq!(s.robot.m_t, 12.0);
    s.set("robot.m_t", "").unwrap();
    assert_eq!(s.robot.m_t, 10.0);
    s.set("cable.span", "260").unwrap();
    s.set("cable.sag", "8").unwrap();
    // span + sag now; the default length is not used.
    let r = s.resolve().unwrap();
    assert!(matches!(r.path.model(), PathModel::Catenary(c) if (c.span() - 260.0).abs() < 1e-9));
    s.set("cable.length", "270").unwrap();
    assert!(matches!(s.resolve(), Err(Error::OverdeterminedCable)));
    // Every key of the default scenario can be set to its own value.
    let table = toml::Table::try_from(Scenario::default()).unwrap();
    for (section, fields) in &table {
        for (field, value) in fields.as_table().unwrap() {
            let mut s = Scenario::default();
            s.set(&format!("{section}.{field}"), &value.to_string())
                .unwrap();
            assert_eq!(s, Scenario::default(), "{section}.{field}");
        }
    }
}

#[test]
fn bad_values_name_their_key_path() {
    let cases = [
        (
            "command.max_velocity",
            "-0.3",
            "command.max_velocity = -0.3 m/s is outside (0, ∞)",
        ),
        ("robot.m_act", "-25", "robot.m_act"),
        ("robot.l_up", "-0.1", "robot.l_up"),
        (
            "command.distance",
            "300",
            "command.distance = 300 m is outside (0, 274",
        ),
        (
            "shaper.damping",
            "1",
            "shaper.damping = 1 is outside [0, 1)",
        ),
        ("robot.damping_ratio", "1.5", "robot.damping_ratio"),
        ("cable.sag", "-1", "cable.sag"),
        (
            "solver.relative_tolerance",
            "0",
            "solver.relative_tolerance",
        ),
        ("shaper.frequency_hz", "0", "shaper.frequency_hz"),
        ("shaper.kind", "zzv", "shaper.kind = \"zzv\""),
    ];
    for (key, value, expected) in cases {
        let mut s = Scenario::default();
        s.set(key, value).unwrap();
        let e = s.resolve().unwrap_err().to_string();
        assert!(e.contains(expected), "{key}={value}: got `{e}`");
    }
}

#[test]
fn shaped_run_has_time_penalty_of_half_period() {
    let r = simulate(&linear()).unwrap();
    assert_eq!(r.runs.len(), 2);
    let half = 0.5 / r.natural_frequency_hz;
    assert!(r.runs[0].time_penalty.abs() < 1e-12);
    assert!((r.runs[1].time_penalty - half).abs() < 1e-12);
    assert!((r.runs[1].metrics.command_duration - (10.3 + half)).abs() < 1e-12);
}

#[test]
fn move_distance_study_reproduces_thesis_pattern() {
    // Thesis §3.4.1 (Figs. 57–61, v_max = 0.3 m/s): high unshaped residual at 2 m and 2.78 m,
    // low at 2.52 m and 3.17 m; ZV removes it at every distance. Independent expectation from
    // the linear closed form: a trapezoid's residual ∝ |sin(ω t_a/2)| |cos(ω (d/v)/2)|-type
    // interference, with minima where the coast time d/v ≈ integer periods.
    let omega = RobotParameters::table7().natural_angular_frequency(0.75);
    let period = 2.0 * core::f64::consts::PI / omega;
    let mut s = Scenario::default();
    s.set("solver.method", "dp54").unwrap();
    let mut result = |d: f64| {
        s.set("command.distance", &d.to_string()).unwrap();
        let r = simulate(&s).unwrap();
        (
            r.runs[0].metrics.residual_amplitude,
            r.runs[1].metrics.residual_amplitude,
        )
    };
    let (high_2, zv_2) = result(2.0);
    let (low_252, zv_252) = result(2.52);
    let (high_278, zv_278) = result(2.78);
    let (low_317, zv_317) = result(3.17);
    assert!(high_2 > 5.0 * low_252 && high_278 > 5.0 * low_317);
    for zv in [zv_2, zv_252, zv_278, zv_317] {
        // Nonlinear + catenary leaves ≲ 0.01° after ZV.
        assert!(zv < 2e-4, "{zv}");
    }
    // Minima where the move time d/v is close to a multiple of the period (t_a = 0.3 s
    // offsets it a little): 2.52/0.3 = 8.4 s ≈ 4 periods of 2.107 s.
    assert!(((2.52 / 0.3) / period - 4.0).abs() < 0.05);
}

#[test]
fn transition_and_lowering_phases_run_as_one_timeline() {
    let mut s = Scenario::default();
    s.apply_overrides([
        "counterweight.transition=true",
        "counterweight.lowering=true",
        "command.start_time=5",
        "command.distance=3.5",
    ])
    .unwrap();
    let r = s.resolve().unwrap();
    assert!((r.initial_l_act - 0.0).abs() < 1e-15);
    let out = r.simulate().unwrap();
    let ride = r.ride(r.command.clone()).unwrap();
    // The quiet time is the end of the lowering: ride end + delay + counterweight move.
    let cw_move = 0.75 / 0.35 + 0.35;
    assert!((ride.quiet_time() - (5.0 + 3.5 / 0.3 + 0.3 + 1.0 + cw_move)).abs() < 1e-9);
    assert!(
        out.runs
            .iter()
            .all(|run| run.metrics.residual_amplitude.is_finite())
    );
    // Linear closed form needs a constant l_act.
    s.set("solver.method", "linear").unwrap();
    assert!(s.resolve().is_err());
}

#[test]
fn every_shaper_kind_cancels_the_linear_residual() {
    // Each standard shaper has V = 0 at its design mode (ZV family, MZV, UM-ZV) or V = V_tol
    // (EI family, which trades exact zero for robustness): on the linear model at the robot's
    // own frequency the residual must be ≤ V_tol of the unshaped one, and far below for the
    // zero-vibration kinds.
    for kind in ShaperKind::ALL {
        let mut s = linear();
        s.set("shaper.kind", kind.name()).unwrap();
        let r = simulate(&s).unwrap();
        assert_eq!(r.runs[1].shaper, Some(kind));
        let ratio = r.runs[1].metrics.residual_amplitude / r.runs[0].metrics.residual_amplitude;
        let bound = if kind.uses_vtol() { 0.05 + 1e-9 } else { 1e-9 };
        assert!(ratio <= bound, "{kind}: {ratio}");
        assert!(r.runs[1].time_penalty > 0.0);
    }
}

#[test]
fn speed_and_distance_study_matches_linear_interference_theory() {
    // Thesis §3.4.1 / Figs. 61–65: distances 2–3.5 m at 0.3–0.6 m/s. Independent prediction
    // (flat-path linear theory, physics.md §8): a trapezoid of acceleration time t_a = v/a and
    // deceleration starting at d/v leaves δ_res = (a/g)|1 − e^{iωt_a}||1 − e^{iωd/v}|, so
    // zeros at d = N v T and maxima 4 (a/g) sin(ω t_a/2) at d = (N + ½) v T. The nonlinear
    // catenary ride must follow within a few per cent; ZV must remove it at every point.
    let omega = RobotParameters::table7().natural_angular_frequency(0.75);
    let period = 2.0 * core::f64::consts::PI / omega;
    for v in [0.3, 0.4, 0.5, 0.6] {
        let bound = 4.0 / 9.81 * (omega * v / 2.0).sin();
        let mut s = Scenario::default();
        s.set("command.max_velocity", &v.to_string()).unwrap();
        let mut residuals = |d: f64| {
            s.set("command.distance", &d.to_string()).unwrap();
            let r = simulate(&s).unwrap();
            (
                r.runs[0].metrics.residual_amplitude,
                r.runs[1].metrics.residual_amplitude,
            )
        };
        let (mut zeros, mut peaks) = (0, 0);
        for half in 0..20 {
            let d = 0.5 * f64::from(half) * v * period;
            if !(2.0..=3.5).contains(&d) {
                continue;
            }
            let (unshaped, zv) = residuals(d);
            if half % 2 == 0 {
                zeros += 1;
                assert!(
                    unshaped < 0.02 * bound,
                    "v {v} d {d}: {unshaped} vs {bound}"
                );
            } else {
                peaks += 1;
                assert!(
                    (unshaped / bound - 1.0).abs() < 0.03,
                    "v {v} d {d}: {unshaped} vs {bound}"
                );
            }
            assert!(zv < 2e-3 * bound, "v {v} d {d}: ZV {zv}");
        }
        assert!(zeros >= 1 && peaks >= 1, "v {v}");
    }
}

#[test]
fn fast_number_path_equals_toml_round_trip() {
    // Every float key of the scenario (including the optional ones), set to a new value by
    // the fast path and by the TOML round trip, must give identical scenarios.
    let mut keys: Vec<String> = Vec::new();
    let mut full = Scenario::default();
    full.cable.span = Some(1.0);
    full.command.start_arc_length = Some(1.0);
    full.shaper.frequency_hz = Some(1.0);
    full.shaper.damping = Some(0.1);
    let table = toml::Table::try_from(full).unwrap();
    for (section, fields) in &table {
        for (field, value) in fields.as_table().unwrap() {
            if value.is_float() {
                keys.push(format!("{section}.{field}"));
            }
        }
    }
    assert!(keys.len() >= 30, "{keys:?}");
    for key in &keys {
        let (mut fast, mut slow, mut typed) = (
            Scenario::default(),
            Scenario::default(),
            Scenario::default(),
        );
        fast.set(key, "1.2345").unwrap();
        slow.set_via_toml(key, "1.2345").unwrap();
        typed.set_number(key, 1.2345).unwrap();
        assert_eq!(fast, slow, "{key}");
        assert_eq!(typed, slow, "{key}");
        assert_ne!(fast, Scenario::default(), "{key}");
    }
    // Integers keys and unknown keys still go through TOML (and its checks).
    let mut s = Scenario::default();
    s.set("solver.max_steps", "500").unwrap();
    assert_eq!(s.solver.max_steps, 500);
    assert!(s.set("solver.max_steps", "0.5").is_err());
    assert!(s.set("robot.mass", "1.0").is_err());
}

#[test]
fn counterweight_shaping_applies_to_the_shaped_run_only() {
    // The physics of a shaped counterweight move is checked in
    // robot::tests::shaped_transition_leaves_far_less_rocking; here: the option shapes the
    // counterweight commands of the shaped run (each longer by the shaper's duration at the
    // frequency of the configuration it ends in) and leaves the unshaped run alone.
    let mut s = Scenario::default();
    s.apply_overrides([
        "counterweight.transition=true",
        "counterweight.lowering=true",
        "command.start_time=5",
    ])
    .unwrap();
    let plain = s.resolve().unwrap();
    s.set("counterweight.shaped", "true").unwrap();
    let shaped = s.resolve().unwrap();
    let command = shaped.command.shaped(&shaped.shaper.as_ref().unwrap().1);
    let (a, b) = (
        plain.shaped_ride(command.clone()).unwrap(),
        shaped.shaped_ride(command).unwrap(),
    );
    let robot = RobotParameters::table7();
    let half = |l: f64| 0.5 / robot.natural_frequency_hz(l);
    // Transition end moves by T(0.75 m)/2 and the lowering end by T(0 m)/2.
    // (the transition ends before the ride starts at 5 s, the lowering after it)
    let transition_end = |r: &Ride| {
        r.counterweight
            .steps()
            .iter()
            .map(|s| s.time_s)
            .filter(|&t| t < 5.0)
            .fold(0.0, f64::max)
    };
    assert!(((transition_end(&b) - transition_end(&a)) - half(0.75)).abs() < 1e-9);
    assert!(((b.quiet_time() - a.quiet_time()) - half(0.0)).abs() < 1e-9);
    assert_eq!(
        plain.ride(plain.command.clone()).unwrap(),
        shaped.ride(shaped.command.clone()).unwrap()
    );
    // It needs a shaper.
    s.set("shaper.kind", "none").unwrap();
    assert!(
        s.resolve()
            .unwrap_err()
            .to_string()
            .contains("counterweight.shaped")
    );
}

/// Regression (issue 12): sweep files were re-serialised before parsing, so errors pointed at
/// lines of a text the user never wrote. The reference lines are those of the literal below,
/// counted by hand (comments and blank lines included).
#[test]
fn sweep_file_errors_give_the_line_of_the_text_as_written() {
    let text = "# sweep of the ride distance\n\
                \n\
                [command]\n\
                # the thesis's acceleration\n\
                max_acceleration = 1.0\n\
                bogus = 2\n\
                \n\
                [sweep]\n\
                axes = [{ key = \"command.distance\", values = [2.0, 3.0] }]\n";
    let e = SweepFile::from_toml_str(text).unwrap_err();
    assert!(
        matches!(&e, Error::Toml { key: Some(k), line: Some(6), .. } if k == "command.bogus"),
        "{e:?}"
    );
    assert!(e.to_string().contains("command.bogus = 2 (line 6)"), "{e}");

    // Unknown key inside [sweep] and inside an axis: the line of that key's table.
    let text = "[sweep]\n\naxes = [{ key = \"command.distance\", values = [2.0] }]\nstep = 1\n";
    let e = SweepFile::from_toml_str(text).unwrap_err();
    assert!(matches!(&e, Error::Toml { line: Some(4), .. }), "{e:?}");
    let text = "[sweep]\n\n\naxes = [{ key = \"command.distance\", valuez = [2.0] }]\n";
    let e = SweepFile::from_toml_str(text).unwrap_err();
    assert!(matches!(&e, Error::Toml { line: Some(4), .. }), "{e:?}");
    assert!(e.to_string().contains("valuez"), "{e}");

    // An axis that describes no values: named by index and key, with its line.
    let text = "[sweep]\naxes = [\n  { key = \"command.max_velocity\", values = [0.3] },\n  { key = \"command.distance\", from = 2.0, to = 3.0 },\n]\n";
    let e = SweepFile::from_toml_str(text).unwrap_err();
    assert!(
        matches!(&e, Error::SweepFile { line: Some(4), at, .. } if at == "sweep.axes[1] (command.distance)"),
        "{e:?}"
    );

    // A good file: scenario keys and axes as written.
    let text = "[command]\nmax_velocity = 0.4\n[sweep]\naxes = [\n  { key = \"command.distance\", from = 2, to = 3, points = 3 },\n  { key = \"shaper.kind\", values = [\"zv\", \"zvd\"] },\n]\n";
    let f = SweepFile::from_toml_str(text).unwrap();
    assert_eq!(f.scenario.command.max_velocity, 0.4);
    assert_eq!(f.axes.len(), 2);
    assert_eq!(f.axes[0].numbers(), Some(vec![2.0, 2.5, 3.0]));
    assert_eq!(
        f.axes[1].values,
        vec![
            crate::sweep::AxisValue::Text("zv".into()),
            crate::sweep::AxisValue::Text("zvd".into())
        ]
    );
}

/// Regression (issue 12): a `--set` value that was neither TOML nor a bare word was silently
/// taken as a string (`"zvd` with its stray quote, `[1, 2` …); it is now an error naming the
/// key. Bare words keep working.
#[test]
fn malformed_set_values_are_errors_not_strings() {
    let mut s = Scenario::default();
    for (key, value) in [
        ("shaper.kind", "\"zvd"),
        ("command.distance", "[1, 2"),
        ("shaper.kind", "zv d"),
    ] {
        let e = s.set(key, value).unwrap_err();
        assert!(
            matches!(&e, Error::InvalidValue { key: k, .. } if k == key),
            "{key}={value}: {e:?}"
        );
    }
    assert_eq!(s, Scenario::default(), "a rejected value changes nothing");
    s.set("shaper.kind", "um-zv").unwrap();
    assert_eq!(
        s.shaper.kind().unwrap(),
        ShaperChoice::Shaper(ShaperKind::UmZv)
    );
    s.set("command.placement", "mid_span").unwrap();
    assert_eq!(s.command.placement, PlacementKind::MidSpan);
}

/// Regression (issue 12): a catenary that cannot be solved was reported as
/// "shaper: no catenary found"; it is a cable error.
#[test]
fn an_unsolvable_cable_is_a_cable_error() {
    let e = resolve::cable_error(Error::CatenaryNoSolution {
        inputs: vec![("length".into(), 1e308), ("sag".into(), 1.0)],
    });
    assert!(matches!(e, Error::Cable(_)), "{e:?}");
    assert!(e.to_string().starts_with("cable: no catenary found"), "{e}");
    // Through the whole resolve: a span of 1e300 m with a sag of 1e-300 m has no catenary in
    // f64 (a = L²/8s overflows), and it must come back as the cable's error.
    let mut s = Scenario::default();
    s.set("cable.span", "1e300").unwrap();
    s.set("cable.sag", "1e-300").unwrap();
    let e = s.resolve().unwrap_err();
    assert!(
        matches!(&e, Error::Cable(inner) if matches!(**inner, Error::CatenaryNoSolution { .. })),
        "{e:?}"
    );
    // Parameter errors of the catenary get the key path.
    let mut s = Scenario::default();
    s.set("cable.sag", "-1").unwrap();
    let e = s.resolve().unwrap_err();
    assert!(
        matches!(&e, Error::Parameter(p) if p.name == "cable.sag"),
        "{e:?}"
    );
}

/// Issue 12: the library names its own parameters; only the scenario adds key paths.
#[test]
fn library_errors_name_parameters_and_scenarios_name_keys() {
    let mut s = Scenario::default();
    s.set("solver.sample_interval", "1e-9").unwrap();
    let resolved = s.resolve().unwrap();
    // Straight from the library: the option's own name.
    let ride = resolved.ride(resolved.command.clone()).unwrap();
    let e = simulate_ride(&ride, &resolved.options).unwrap_err();
    assert!(
        matches!(&e, Error::Parameter(p) if p.name == "sample_interval"),
        "{e:?}"
    );
    // Through the scenario: the key path.
    let e = resolved.simulate().unwrap_err();
    assert!(
        matches!(&e, Error::Parameter(p) if p.name == "solver.sample_interval"),
        "{e:?}"
    );
    // Placement errors: `distance` in the library, `command.distance` in a scenario.
    s.set("solver.sample_interval", "0").unwrap();
    s.set("command.distance", "1000").unwrap();
    let e = s.resolve().unwrap_err();
    assert!(
        matches!(&e, Error::Parameter(p) if p.name == "command.distance"),
        "{e:?}"
    );
}

#[test]
fn the_loaded_path_sinks_by_the_exact_elastic_deflection() {
    // cable.model = "loaded" on ASTER570 with the Table 7 cable shape (274 m of cable, 9.7 m
    // sag, level): the resolved path's height at 11 positions against an independently built
    // elastic catenary of the same span and sag (elastic.rs) under the robot's 35 kg.
    // Tolerance 0.1 % of the deflection (issue 17).
    let mut s = Scenario::default();
    s.apply_overrides(["cable.model=loaded", "cable.conductor=aster570"])
        .unwrap();
    let r = s.resolve().unwrap();
    let PathModel::Loaded(path) = r.path.model() else {
        panic!("{:?}", r.path.model())
    };
    let rigid = Scenario::default().resolve().unwrap();
    let PathModel::Catenary(cat) = rigid.path.model() else {
        panic!()
    };
    let aster = crate::cable::conductor::aster570();
    let props = crate::cable::CableProperties {
        mass_per_length: aster.mass_per_length(),
        axial_stiffness: aster.axial_stiffness(),
        gravity: r.robot.gravity,
    };
    let elastic =
        crate::cable::ElasticCatenary::from_span_sag(&props, cat.span(), cat.midspan_sag())
            .unwrap();
    let weight = (r.robot.m_t + r.robot.m_act) * r.robot.gravity;
    for k in 1..12 {
        let x = cat.span() * f64::from(k) / 12.0;
        let (exact, _) = elastic.point_load_deflection(x, weight).unwrap();
        let ours = elastic.height_at_x(x) - path.height_at_x(x);
        assert!(
            (ours / exact - 1.0).abs() < 1e-3,
            "x {x}: {ours} vs {exact}"
        );
    }
}

#[test]
fn a_stiff_heavy_loaded_cable_gives_the_rigid_residual() {
    // μ = 1e4 kg/m and EA = 1e14 N: the robot's 35 kg sinks the cable by ~1e-5 of its sag,
    // so the loaded path is the rigid catenary and the residual must agree within 1 %.
    let rigid = simulate(&Scenario::default()).unwrap();
    let mut s = Scenario::default();
    s.apply_overrides([
        "cable.model=loaded",
        "cable.mass_per_length=1e4",
        "cable.axial_stiffness=1e14",
    ])
    .unwrap();
    let loaded = simulate(&s).unwrap();
    for (a, b) in rigid.runs.iter().zip(&loaded.runs) {
        let (ra, rb) = (a.metrics.residual_amplitude, b.metrics.residual_amplitude);
        assert!((rb / ra - 1.0).abs() < 0.01, "{ra} vs {rb}");
    }
}

#[test]
fn cable_model_keys_are_refused_where_unused() {
    for (key, value, expected) in [
        ("cable.segments", "200", "cable.segments"),
        ("cable.damping_ratio", "0.01", "cable.damping_ratio"),
        ("cable.conductor", "aster570", "used only by cable.model"),
        ("cable.mass_per_length", "1.5", "used only by cable.model"),
    ] {
        let mut s = Scenario::default();
        s.set(key, value).unwrap();
        let e = s.resolve().unwrap_err().to_string();
        assert!(e.contains(expected), "{key}={value}: got `{e}`");
    }
    let mut s = Scenario::default();
    s.apply_overrides(["cable.model=loaded", "cable.conductor=copper"])
        .unwrap();
    let e = s.resolve().unwrap_err().to_string();
    assert!(
        e.contains("cable.conductor") && e.contains("aster570"),
        "{e}"
    );
    let mut s = Scenario::default();
    s.apply_overrides(["cable.model=loaded", "cable.kind=straight"])
        .unwrap();
    assert!(s.resolve().unwrap_err().to_string().contains("cable.model"));
    let mut s = Scenario::default();
    s.apply_overrides(["cable.model=loaded", "cable.axial_stiffness=-1"])
        .unwrap();
    assert!(
        s.resolve()
            .unwrap_err()
            .to_string()
            .contains("cable.axial_stiffness")
    );
}
