//! Validation of the lumped-mass cable against closed forms and the elastic catenary.

use super::*;
use crate::cable::irvine::IrvineCable;
use crate::error::Error;
use std::f64::consts::PI;

/// Thesis Table 1 steel rod: r = 0.025 m, E = 180 GPa, ρ = 7847 kg/m³ (reference.rs).
fn thesis_rod() -> CableProperties {
    crate::cable::conductor::thesis_rod_properties(crate::reference::ROUNDED_STEEL_MASS_DENSITY)
}

fn rod_cable(segments: usize) -> (ElasticCatenary, LumpedCable) {
    let elastic = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 2.5).unwrap();
    let lumped = LumpedCable::from_elastic(&elastic, segments, 0.0, 0.0).unwrap();
    (elastic, lumped)
}

/// Horizontal tension of a static state: T_e cos φ_e of the first segment.
fn horizontal_tension(cable: &LumpedCable, state: &CableState) -> f64 {
    let (a, b) = (state.positions[0], state.positions[1]);
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    cable.stiffness * (len - cable.rest) * (b[0] - a[0]) / len
}

#[test]
fn beaded_string_frequencies_are_exact() {
    // g = 0 and L₀ < L: a straight pre-tensioned beaded string. N beads of mass m on spacing
    // a = L/N under tension T have ω_n = 2 √(T/(m a)) sin(nπ/(2N)) (Lagrange; e.g. French,
    // *Vibrations and Waves*, §5-2), in plane and out of plane alike.
    let params = LumpedCableParams {
        span: 100.0,
        height_difference: 0.0,
        unstretched_length: 99.9,
        mass_per_length: 1.5,
        axial_stiffness: 3.6e7,
        gravity: 0.0,
        segments: 24,
        mass_damping: 0.0,
        axial_damping: 0.0,
    };
    let cable = LumpedCable::new(params).unwrap();
    let state = cable.static_state(None).unwrap();
    let tension: f64 = 3.6e7 * (100.0 / 99.9 - 1.0);
    let bead = 1.5 * 99.9 / 24.0;
    let spacing = 100.0 / 24.0;
    let (modes, out) = cable.natural_modes(&state, None, 4).unwrap();
    for n in 1..=4 {
        let omega = 2.0 * (tension / (bead * spacing)).sqrt() * (n as f64 * PI / 48.0).sin();
        let f = omega / (2.0 * PI);
        assert!(
            (modes[n - 1].frequency_hz / f - 1.0).abs() < 1e-9,
            "in-plane {n}"
        );
        assert!((out[n - 1] / f - 1.0).abs() < 1e-9, "out-of-plane {n}");
        let expected = if n % 2 == 1 {
            ModeSymmetry::Symmetric
        } else {
            ModeSymmetry::Antisymmetric
        };
        assert_eq!(modes[n - 1].symmetry, expected, "mode {n}");
        assert!(modes[n - 1].mirror_correlation.abs() > 0.999);
    }
}

#[test]
fn static_state_converges_to_the_elastic_catenary_at_second_order() {
    // Reference: the exact elastic catenary (independent closed form, elastic.rs). Lumping
    // the weight at nodes is a midpoint-type quadrature of the load: error O(l_r²).
    let mut errors = Vec::new();
    for n in [10, 20, 40, 80] {
        let (elastic, lumped) = rod_cable(n);
        let state = lumped.static_state(None).unwrap();
        // Node N/2 is the material mid-point, which sits at mid-span.
        let sag_error = (state.positions[n / 2][1] + elastic.sag()).abs();
        let h_error =
            (horizontal_tension(&lumped, &state) / elastic.horizontal_tension() - 1.0).abs();
        errors.push((sag_error, h_error));
    }
    for w in errors.windows(2) {
        let order_sag = (w[0].0 / w[1].0).log2();
        let order_h = (w[0].1 / w[1].1).log2();
        assert!(
            (order_sag - 2.0).abs() < 0.05,
            "sag order {order_sag} ({errors:?})"
        );
        assert!(
            (order_h - 2.0).abs() < 0.05,
            "H order {order_h} ({errors:?})"
        );
    }
    // And small in absolute terms: < 1 mm of sag with 80 segments.
    assert!(errors[3].0 < 1e-3, "{errors:?}");
}

#[test]
fn loaded_static_state_converges_to_the_elastic_point_load() {
    // 90 kg on the rod near mid-span; reference: the exact elastic-catenary point-load
    // solution (elastic.rs) at the same horizontal position. The load is spread over three
    // nodes (quadratic B-spline) plus the sub-grid kink correction (module docs): at a node
    // the error is second order; half-way between nodes it falls more slowly (~order 1.3).
    let p = 90.0 * 9.81;
    let mut at_node = Vec::new();
    for n in [20usize, 40, 80, 160] {
        let (elastic, cable) = rod_cable(n);
        let unloaded = cable.static_state(None).unwrap();
        for frac in [0.5, 0.5 + 0.5 / n as f64] {
            let s = frac * elastic.unstretched_length();
            let load = StationaryMass {
                mass: 90.0,
                material_position: s,
            };
            let loaded = cable.static_state(Some(load)).unwrap();
            let point = cable.load_point(&loaded, s, p);
            let lumped = unloaded.height_at_x(point[0]) - point[1];
            let (exact, exact_cable) = elastic.point_load_deflection(point[0], p).unwrap();
            let error = (lumped - exact).abs();
            if frac == 0.5 {
                at_node.push(error);
                let h = horizontal_tension(&cable, &loaded);
                assert!(
                    (h / exact_cable.horizontal_tension() - 1.0).abs() < 2e-3,
                    "N {n}"
                );
            }
            if n == 160 {
                assert!(
                    error < 1e-3 * exact,
                    "N {n} x/L {frac}: {lumped} vs {exact}"
                );
            }
        }
    }
    for w in at_node.windows(2) {
        assert!(w[0] / w[1] > 3.5, "node errors {at_node:?}");
    }
}

#[test]
fn small_oscillations_converge_to_irvine() {
    // Irvine's flat-sag theory (irvine.rs) for the thesis's Table 1 rod: λ² ≈ 50, above the
    // 4π² crossover, so the first symmetric mode lies above the first antisymmetric one.
    let (elastic, _) = rod_cable(10);
    let irvine = IrvineCable::from_elastic(&elastic);
    let anti = irvine.in_plane_antisymmetric_hz(2);
    let sym = irvine.in_plane_symmetric_hz(2);
    let out_ref = irvine.out_of_plane_hz(2);
    assert!(irvine.lambda_squared() > 4.0 * PI * PI);
    let mut previous_gap = f64::INFINITY;
    for n in [25, 50, 100] {
        let (_, lumped) = rod_cable(n);
        let state = lumped.static_state(None).unwrap();
        let (modes, out) = lumped.natural_modes(&state, None, 4).unwrap();
        let anti_l: Vec<f64> = modes
            .iter()
            .filter(|m| m.symmetry == ModeSymmetry::Antisymmetric)
            .map(|m| m.frequency_hz)
            .collect();
        let sym_l: Vec<f64> = modes
            .iter()
            .filter(|m| m.symmetry == ModeSymmetry::Symmetric)
            .map(|m| m.frequency_hz)
            .collect();
        // Crossover ordering: antisymmetric first.
        assert_eq!(modes[0].symmetry, ModeSymmetry::Antisymmetric);
        let gap = (anti_l[0] / anti[0] - 1.0).abs();
        assert!(gap < previous_gap + 1e-6, "N {n}: {gap}");
        previous_gap = gap;
        if n == 100 {
            // Irvine's theory neglects O((s/L)²) ≈ 3e-4 terms; the discrete string adds
            // O((π/N)²/24) ≈ 4e-5 for the first mode.
            assert!(gap < 2e-3, "antisymmetric: {anti_l:?} vs {anti:?}");
            assert!(
                (sym_l[0] / sym[0] - 1.0).abs() < 5e-3,
                "symmetric: {sym_l:?} vs {sym:?}"
            );
            for k in 0..2 {
                assert!(
                    (out[k] / out_ref[k] - 1.0).abs() < 2e-3,
                    "out {k}: {out:?} vs {out_ref:?}"
                );
            }
            assert!((anti_l[1] / anti[1] - 1.0).abs() < 3e-3);
        }
    }
}

#[test]
fn taut_stiff_cable_approaches_the_taut_string() {
    // Sag/span = 1e-3 on a stiff rod: λ² = (8 s/L)² EA/H ≪ 1, so the in-plane modes tend to
    // those of a taut string f_n = n c/(2L), c = √(H/μ) (physics.md §4), odd n symmetric.
    let elastic = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 0.137).unwrap();
    let irvine = IrvineCable::from_elastic(&elastic);
    assert!(
        irvine.lambda_squared() < 0.2,
        "λ² = {}",
        irvine.lambda_squared()
    );
    let lumped = LumpedCable::from_elastic(&elastic, 100, 0.0, 0.0).unwrap();
    let state = lumped.static_state(None).unwrap();
    let (modes, _) = lumped.natural_modes(&state, None, 3).unwrap();
    let c = (elastic.horizontal_tension() / thesis_rod().mass_per_length).sqrt();
    for (i, m) in modes.iter().enumerate() {
        let string = (i + 1) as f64 * c / (2.0 * 137.0);
        // λ² = 0.12 raises the first symmetric mode by ≈ λ²·(4/π²)... below 2 % here.
        assert!(
            (m.frequency_hz / string - 1.0).abs() < 0.02,
            "mode {}: {} vs {string}",
            i + 1,
            m.frequency_hz
        );
    }
    assert_eq!(modes[0].symmetry, ModeSymmetry::Symmetric);
    assert_eq!(modes[1].symmetry, ModeSymmetry::Antisymmetric);
}

/// The static state with every free node given a smooth velocity (a first-mode-like push).
fn pushed(cable: &LumpedCable, amplitude: f64) -> CableState {
    let mut state = cable.static_state(None).unwrap();
    let n = cable.params.segments;
    for i in 1..n {
        let f = (PI * i as f64 / n as f64).sin();
        state.velocities[i] = [0.1 * amplitude * f, -amplitude * f];
    }
    state
}

#[test]
fn energy_is_conserved_without_damping() {
    // Discrete-gradient midpoint scheme: exact energy conservation for any step, up to the
    // Newton tolerance. A 0.05 s step is ω dt ≈ 70 for the fastest axial mode (2c/l_r =
    // 1400 rad/s): an explicit scheme would be unstable 35 times over.
    let (_, cable) = rod_cable(20);
    let initial = pushed(&cable, 0.5);
    let kinetic = 0.5 * cable.node_mass * 19.0 * 0.25;
    let free = cable.simulate_free(&initial, None, 10.0, 0.05).unwrap();
    let e0 = free.energy[0];
    let drift = free
        .energy
        .iter()
        .map(|e| (e - e0).abs())
        .fold(0.0, f64::max);
    assert!(
        drift < 1e-7 * kinetic,
        "drift {drift} J of {kinetic} J kinetic"
    );
    // The cable did move.
    let travel = free
        .midspan_y
        .iter()
        .fold(0.0_f64, |m, y| m.max((y - free.midspan_y[0]).abs()));
    assert!(travel > 0.05, "{travel}");
    // With a stationary 90 kg mass too.
    let load = StationaryMass {
        mass: 90.0,
        material_position: 40.0,
    };
    let mut start = cable.static_state(Some(load)).unwrap();
    start.velocities = initial.velocities.clone();
    let free = cable.simulate_free(&start, Some(load), 10.0, 0.05).unwrap();
    let e0 = free.energy[0];
    let drift = free
        .energy
        .iter()
        .map(|e| (e - e0).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-7 * kinetic, "loaded drift {drift} J");
}

#[test]
fn static_sag_does_not_depend_on_damping() {
    // Released from a push, damped free vibration settles to the same state for any damping
    // (mass-proportional α or axial β), and that state is the Newton static solution.
    let reference = rod_cable(16).1.static_state(None).unwrap();
    let mut sags = Vec::new();
    for (alpha, beta) in [(1.0, 0.0), (0.4, 0.0), (0.4, 0.05)] {
        let (elastic, _) = rod_cable(16);
        let cable = LumpedCable::from_elastic(&elastic, 16, alpha, beta).unwrap();
        let initial = pushed(&cable, 0.5);
        let free = cable.simulate_free(&initial, None, 80.0, 0.05).unwrap();
        let sag = free.final_state.midspan_sag();
        sags.push(sag);
        assert!(
            (sag - reference.midspan_sag()).abs() < 1e-6,
            "α {alpha} β {beta}: {sag}"
        );
        // Damping removes energy monotonically (no numerical energy gain).
        let worst = free
            .energy
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::MIN, f64::max);
        assert!(
            worst <= 1e-9 * free.energy[0].abs(),
            "energy rose by {worst} J of {}",
            free.energy[0]
        );
    }
}

#[test]
fn slow_crossing_tends_to_the_static_deflection() {
    // As v → 0 the moving-mass response is quasi-static: the deflection when the mass stops
    // tends to the static deflection there, and the residual vibration vanishes. The static
    // reference is the exact elastic catenary (at a node, so the polygon carries the kink).
    let (elastic, cable) = rod_cable(80);
    let l_r = cable.segment_rest_length();
    let (start, stop) = (16.0 * l_r, 40.0 * l_r);
    let stop_x = elastic.position(stop).0;
    let (exact, _) = elastic.point_load_deflection(stop_x, 90.0 * 9.81).unwrap();
    let mut residuals = Vec::new();
    for speed in [1.6, 0.4, 0.1] {
        let motion = LoadMotion::ConstantSpeed {
            start,
            speed,
            distance: stop - start,
        };
        let settings = SimulationSettings {
            max_step: 0.1,
            settle_time: 4.0,
            ..Default::default()
        };
        let r = cable
            .simulate_moving_mass(90.0, &motion, &settings)
            .unwrap();
        // The lumped static deflection under the load (at a node: O(l_r²)) matches the exact.
        assert!(
            (r.final_static_deflection / exact - 1.0).abs() < 0.01,
            "{} vs {exact}",
            r.final_static_deflection
        );
        residuals.push(r.residual_semi_amplitude());
    }
    assert!(residuals[2] < 0.2 * residuals[0], "{residuals:?}");
    assert!(residuals[2] < 0.02 * exact, "{residuals:?} vs {exact}");
}

#[test]
fn bad_inputs_are_rejected_with_names() {
    let (_, cable) = rod_cable(10);
    let settings = SimulationSettings::default();
    let bad_speed = LoadMotion::ConstantSpeed {
        start: 0.0,
        speed: 0.0,
        distance: 10.0,
    };
    match cable.simulate_moving_mass(90.0, &bad_speed, &settings) {
        Err(Error::Parameter(e)) => assert_eq!(e.name, "speed"),
        other => panic!("{other:?}"),
    }
    let past_end = LoadMotion::ConstantSpeed {
        start: 100.0,
        speed: 1.0,
        distance: 100.0,
    };
    match cable.simulate_moving_mass(90.0, &past_end, &settings) {
        Err(Error::Parameter(e)) => assert_eq!(e.name, "start + distance"),
        other => panic!("{other:?}"),
    }
    let tiny_steps = SimulationSettings {
        max_step: 1e-6,
        ..Default::default()
    };
    let ok_motion = LoadMotion::ConstantSpeed {
        start: 0.0,
        speed: 0.4,
        distance: 10.0,
    };
    assert!(matches!(
        cable.simulate_moving_mass(90.0, &ok_motion, &tiny_steps),
        Err(Error::LumpedTooManySteps { .. })
    ));
    let mut params = *cable.params();
    params.segments = 1;
    assert_eq!(
        LumpedCable::new(params).unwrap_err(),
        Error::Parameter(ParameterError::new("segments", 1.0, "", "[2, 1000000]"))
    );
}

/// Deflection under a standing `mass` (kg) at material coordinate `s` (m) on the lumped cable,
/// its x, and the lowest two in-plane and the lowest out-of-plane loaded frequencies (Hz).
fn standing(cable: &LumpedCable, mass: f64, s: f64) -> (f64, f64, [f64; 3]) {
    let unloaded = cable.static_state(None).unwrap();
    let load = StationaryMass {
        mass,
        material_position: s,
    };
    let loaded = cable.static_state(Some(load)).unwrap();
    let p = cable.load_point(&loaded, s, mass * cable.params.gravity);
    let (modes, out) = cable.natural_modes(&loaded, Some(load), 2).unwrap();
    (
        unloaded.height_at_x(p[0]) - p[1],
        p[0],
        [modes[0].frequency_hz, modes[1].frequency_hz, out[0]],
    )
}

fn preset_elastic(name: &str) -> ElasticCatenary {
    crate::cable::case::Case::from_preset(name, &crate::cable::case::CaseOverrides::default())
        .unwrap()
        .elastic_catenary()
        .unwrap()
}

#[test]
fn standing_robot_converges_at_second_order_on_every_preset() {
    // The 90 kg robot standing at mid-span (a node for even N, mid-segment for N = 25) and at
    // s = L₀/3 (never a node for these N) on the thesis rod, ASTER570 and Drake (Table 1
    // span and sag). References: the deflection under the load from the exact elastic
    // catenary (elastic.rs, independent of the lumped code) at the lumped load's x; the
    // loaded frequencies from the point mass on a node (the scheme of MoorDyn/MoorPy/OpenSees)
    // at N = 600 and 1200 (both positions are nodes there), Richardson-extrapolated (N = 2400
    // is past the static solver's round-off floor on the rod).
    // Tolerance: the observed order log₂(e_N / e_2N) within [1.8, 2.2] for the pairs
    // (100, 200) and (200, 400), for each preset, position and quantity (the deflection
    // half-way between nodes: over (50, 200) and (100, 400), within [1.75, 2.3]).
    let mut table = String::new();
    for name in ["table1", "aster570", "drake"] {
        let elastic = preset_elastic(name);
        let l0 = elastic.unstretched_length();
        let p = 90.0 * elastic.properties().gravity;
        for (label, frac) in [("mid-span", 0.5), ("s = L0/3", 1.0 / 3.0)] {
            let s = frac * l0;
            let reference = |n: usize| {
                let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).unwrap();
                standing(&cable, 90.0, s).2
            };
            let (f1, f2) = (reference(600), reference(1200));
            let f_ref: Vec<f64> = (0..3).map(|k| (4.0 * f2[k] - f1[k]) / 3.0).collect();
            let mut rows = Vec::new();
            for n in [25usize, 50, 100, 200, 400, 800] {
                let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).unwrap();
                let (deflection, x, f) = standing(&cable, 90.0, s);
                let (exact, _) = elastic.point_load_deflection(x, p).unwrap();
                let mut errors = vec![(deflection - exact).abs()];
                errors.extend((0..3).map(|k| (f[k] - f_ref[k]).abs()));
                rows.push((n, deflection, exact, f, errors));
            }
            for (i, row) in rows.iter().enumerate() {
                let order = |q: usize, back: usize| {
                    i.checked_sub(back).map_or("–".into(), |j| {
                        format!("{:.2}", (rows[j].4[q] / row.4[q]).log2() / back as f64)
                    })
                };
                table.push_str(&format!(
                    "| {name} | {label} | {} | {:.6} | {:.3e} | {} | {} | {:.5} | {:.3e} | {} | {:.5} | {:.3e} | {} | {:.5} | {:.3e} | {} |\n",
                    row.0, row.1, row.4[0], order(0, 1), order(0, 2), row.3[0], row.4[1],
                    order(1, 1), row.3[1], row.4[2], order(2, 1), row.3[2], row.4[3], order(3, 1)
                ));
                if row.0 == 800 {
                    table.push_str(&format!(
                        "| {name} | {label} | exact / reference | {:.6} | | | | {:.5} | | | {:.5} | | | {:.5} | | |\n",
                        row.2, f_ref[0], f_ref[1], f_ref[2]
                    ));
                }
            }
            // Frequencies: order over each doubling. The deflection half-way between nodes
            // carries a term that depends on where in its segment the load stands (a third
            // or two thirds of the way for s = L₀/3 as N doubles): its order is measured
            // over N → 4N, the same place in the segment.
            let checks: [(usize, usize, usize); 2] = [(2, 3, 1), (3, 4, 1)];
            for (a, b, _) in checks {
                for q in 0..4 {
                    let (a, b) = if q == 0 && frac != 0.5 {
                        (a - 1, b)
                    } else {
                        (a, b)
                    };
                    let back = b - a;
                    let order = (rows[a].4[q] / rows[b].4[q]).log2() / back as f64;
                    // Off-node deflection: two h² terms (the polygon and the kink's place in
                    // its segment) plus visible h³ ones move the 4× order to 1.86–2.24.
                    let band = if back == 2 { 1.75..=2.3 } else { 1.8..=2.2 };
                    assert!(
                        band.contains(&order),
                        "{name} {label} quantity {q}: order {order} between N = {} and {}\n{table}",
                        rows[a].0,
                        rows[b].0
                    );
                }
            }
        }
    }
}

#[test]
fn a_vanishing_standing_load_does_not_deflect_the_cable() {
    // 1e-9 kg on the rod at 40 segments, half-way between nodes: the exact deflection is
    // 1e-11 × the 90 kg one (about 1e-12 m). Tolerance 1e-9 m (the old spread load read
    // −1.56 mm here).
    let (elastic, cable) = rod_cable(40);
    let s = 0.5 * elastic.unstretched_length() + 0.5 * cable.segment_rest_length();
    let (deflection, _, _) = standing(&cable, 1e-9, s);
    assert!(deflection.abs() < 1e-9, "{deflection}");
}

#[test]
fn weakly_coupled_rocking_splits_into_the_rigid_path_and_cable_frequencies() {
    // The Table 7 robot scaled down 1000× in mass (its rocking frequency √(gD/I_P) unchanged,
    // 0.4747 Hz) at s = L₀/3 on the thesis rod (40 segments). References: the rigid-path
    // rocking frequency (closed form, physics.md §8) and the loaded cable's own modes
    // (`natural_modes` with the body's mass). Tolerance 1e-4 relative; the rocking mode's
    // energy is in the robot (> 0.99), the cable modes' in the cable (< 0.01).
    let (elastic, cable) = rod_cable(40);
    let robot = crate::robot::RobotParameters::table7();
    let scale = 1e-3;
    let body = RockingBody {
        mass: scale * (robot.m_t + robot.m_act),
        moment: scale * robot.restoring_moment(robot.l_act),
        inertia: scale * robot.inertia(robot.l_act),
    };
    let s = elastic.unstretched_length() / 3.0;
    let coupled = cable.coupled_in_plane_modes(&body, s, 4).unwrap();
    let f_rock = robot.natural_frequency_hz(robot.l_act);
    let load = StationaryMass {
        mass: body.mass,
        material_position: s,
    };
    let state = cable.static_state(Some(load)).unwrap();
    let (own, _) = cable.natural_modes(&state, Some(load), 3).unwrap();
    let mut expected: Vec<(f64, bool)> = own.iter().map(|m| (m.frequency_hz, false)).collect();
    expected.push((f_rock, true));
    expected.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (mode, (f, is_robot)) in coupled.iter().zip(&expected) {
        assert!(
            (mode.frequency_hz / f - 1.0).abs() < 1e-4,
            "{coupled:?} vs {expected:?}"
        );
        if *is_robot {
            assert!(mode.robot_energy_fraction > 0.99, "{mode:?}");
        } else {
            assert!(mode.robot_energy_fraction < 0.01, "{mode:?}");
        }
    }
}

#[test]
fn banded_coupled_modes_match_a_dense_eigen_solve() {
    // The full Table 7 robot on ASTER570 (60 segments) at mid-span (on a node) and at
    // s = L₀/3 (its own node): the banded Sturm bisection against nalgebra's dense
    // Cholesky + symmetric eigen solve of the same matrices. Tolerances 1e-9 relative in
    // frequency, 1e-6 in the robot's energy share.
    let robot = crate::robot::RobotParameters::table7();
    let body = RockingBody {
        mass: robot.m_t + robot.m_act,
        moment: robot.restoring_moment(robot.l_act),
        inertia: robot.inertia(robot.l_act),
    };
    let elastic = preset_elastic("aster570");
    let cable = LumpedCable::from_elastic(&elastic, 60, 0.0, 0.0).unwrap();
    for frac in [0.5, 1.0 / 3.0] {
        let s = frac * elastic.unstretched_length();
        let banded = cable.coupled_in_plane_modes(&body, s, 5).unwrap();
        let dense = cable.coupled_in_plane_modes_dense(&body, s, 5).unwrap();
        for (a, b) in banded.iter().zip(&dense) {
            assert!(
                (a.frequency_hz / b.frequency_hz - 1.0).abs() < 1e-9,
                "{banded:?} {dense:?}"
            );
            assert!(
                (a.robot_energy_fraction - b.robot_energy_fraction).abs() < 1e-6,
                "{banded:?} {dense:?}"
            );
            assert!(
                (a.rocking_share - b.rocking_share).abs() < 1e-6,
                "{banded:?} {dense:?}"
            );
        }
    }
}

#[test]
fn rocking_shares_over_all_modes_sum_to_one() {
    // Completeness of M-orthogonal modes: for any vector e, Σ_k (φ_kᵀ M e)² / (φ_kᵀ M φ_k)
    // = eᵀ M e; with e the rocking (roll) unit vector eᵀ M e = I, so the shares of all
    // n + 1 modes sum to 1 (a closed form, independent of the eigen solver). Table 7 robot
    // on ASTER570 with 8 segments (every mode computed), at mid-span and at L₀/3.
    // Tolerance 1e-9 (round-off of the inverse iteration).
    let (body, roll) = table7_body(1.0);
    let elastic = preset_elastic("aster570");
    let cable = LumpedCable::from_elastic(&elastic, 8, 0.0, 0.0).unwrap();
    let unloaded = cable.static_state(None).unwrap();
    for frac in [0.5, 1.0 / 3.0] {
        let s = frac * elastic.unstretched_length();
        let c = cable
            .coupled_modes(&unloaded, &body, roll, s, 50, false)
            .unwrap();
        for family in [&c.in_plane, &c.out_of_plane] {
            let sum: f64 = family.iter().map(|m| m.rocking_share).sum();
            assert!(
                (sum - 1.0).abs() < 1e-9,
                "{sum} at s/L0 = {frac}: {family:?}"
            );
        }
        // Every mode of the in-plane family: at least the chain's 2 (N − 1) = 14 unknowns + δ.
        assert!(c.in_plane.len() >= 15, "{}", c.in_plane.len());
    }
}

/// The Table 7 robot's rocking body and its derived roll inertia (scaled in mass by `scale`).
fn table7_body(scale: f64) -> (RockingBody, RollInertia) {
    let robot = crate::robot::RobotParameters::table7();
    let body = RockingBody {
        mass: scale * (robot.m_t + robot.m_act),
        moment: scale * robot.restoring_moment(robot.l_act),
        inertia: scale * robot.inertia(robot.l_act),
    };
    let roll = match robot.roll_inertia_model(crate::robot::Direction::Forward) {
        RollInertia::Planar {
            second_moment,
            extra,
        } => RollInertia::Planar {
            second_moment: second_moment.map(|j| scale * j),
            extra: scale * extra,
        },
        given @ RollInertia::Given(_) => given,
    };
    (body, roll)
}

/// The Table 7 body's roll inertia about the horizontal axis, kg m², by hand from physics.md
/// §8's mass positions at θ_eq = atan2(C, B): Σ m_i y_i² (J_p = 0).
fn table7_roll_inertia_about_horizontal() -> f64 {
    let (m_t, m_act, l_up, l_low, l_act) = (10.0, 25.0, 0.125, 0.75, 0.75);
    let theta = f64::atan2(m_act * l_act, m_act * l_low - m_t * l_up);
    let y_t = l_up * theta.cos();
    let y_act = -l_act * theta.sin() - l_low * theta.cos();
    m_t * y_t * y_t + m_act * y_act * y_act
}

#[test]
fn derived_roll_inertia_matches_the_point_masses_by_hand() {
    // Reference: Σ m_i y_i² by hand (physics.md §8 positions); about a horizontal cable axis
    // the roll inertia is the masses' squared heights. Tolerance 1e-12 relative (round-off).
    let (_, roll) = table7_body(1.0);
    let by_hand = table7_roll_inertia_about_horizontal();
    assert!((roll.about([1.0, 0.0]) / by_hand - 1.0).abs() < 1e-12);
    // About the vertical the masses' squared horizontal offsets: the pivot-below-CoM body has
    // Σ m x² ≪ Σ m y² (0.116 against 28.17 kg m²).
    assert!(roll.about([0.0, 1.0]) < 0.01 * by_hand);
}

#[test]
fn participations_sum_to_one_and_lie_in_the_unit_interval() {
    // The robot's and the cable's kinetic energies are computed from their own velocities
    // (pivot + rocking/roll, and the grid nodes): their sum must be φᵀMφ of the assembled mass
    // matrix. Table 7 robot on ASTER570, 60 segments, at mid-span (on a grid node) and at
    // L₀/3 (its own node). Tolerance 1e-9 (round-off of the inverse iteration).
    let (body, roll) = table7_body(1.0);
    let elastic = preset_elastic("aster570");
    let cable = LumpedCable::from_elastic(&elastic, 60, 0.0, 0.0).unwrap();
    let unloaded = cable.static_state(None).unwrap();
    for frac in [0.5, 1.0 / 3.0] {
        let s = frac * elastic.unstretched_length();
        let c = cable
            .coupled_modes(&unloaded, &body, roll, s, 8, false)
            .unwrap();
        assert_eq!(c.in_plane.len(), 8);
        assert_eq!(c.out_of_plane.len(), 8);
        for m in c.in_plane.iter().chain(&c.out_of_plane) {
            let (r, k) = (m.robot_energy_fraction, m.cable_energy_fraction);
            assert!(
                (0.0..=1.0).contains(&r) && (0.0..=1.0).contains(&k),
                "{m:?}"
            );
            assert!((r + k - 1.0).abs() < 1e-9, "{m:?} at s/L0 = {frac}");
        }
        // The in-plane part is the same as coupled_in_plane_modes'.
        let inp = cable.coupled_in_plane_modes(&body, s, 8).unwrap();
        for (a, b) in c.in_plane.iter().zip(&inp) {
            assert!((a.frequency_hz / b.frequency_hz - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn weakly_coupled_roll_splits_into_the_roll_pendulum_and_the_cable_swing() {
    // Robot mass → 0 (the Table 7 robot scaled 1000× down; its roll frequency unchanged) at
    // s = L₀/3 on the thesis rod (80 segments): the out-of-plane modes are the loaded cable's
    // own sideways modes (`natural_modes`) plus the roll pendulum with the pivot held still,
    // √(g D cos²φ / I_t)/2π, D, I_t from the body by hand and φ the elastic catenary's slope
    // at s (closed form, physics.md §15). Mass ratio 35e-3 kg / 2100 kg ≈ 2e-5: tolerance
    // 1e-4 relative; the discretised tangent at the kink differs from the catenary's by
    // O(l_r²) (1e-5 here).
    let (elastic, cable) = rod_cable(80);
    let (body, roll) = table7_body(1e-3);
    let s = elastic.unstretched_length() / 3.0;
    let unloaded = cable.static_state(None).unwrap();
    let c = cable
        .coupled_modes(&unloaded, &body, roll, s, 5, true)
        .unwrap();
    let (a, b) = (elastic.position(s - 1e-4), elastic.position(s + 1e-4));
    let phi = (b.1 - a.1).atan2(b.0 - a.0);
    let robot = crate::robot::RobotParameters::table7();
    let (_, roll1) = table7_body(1.0);
    let i_t = roll1.about([phi.cos(), phi.sin()]);
    let d = robot.restoring_moment(robot.l_act);
    let f_roll = (9.81 * d * phi.cos().powi(2) / i_t).sqrt() / (2.0 * PI);
    assert!((c.roll_fixed_pivot_hz / f_roll - 1.0).abs() < 1e-4, "{c:?}");
    let (_, own) = c.cable_alone_hz.clone().unwrap();
    let mut expected: Vec<(f64, bool)> = own.iter().map(|&f| (f, false)).collect();
    expected.push((f_roll, true));
    expected.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (mode, (f, is_robot)) in c.out_of_plane.iter().zip(&expected) {
        assert!(
            (mode.frequency_hz / f - 1.0).abs() < 1e-4,
            "{:?} vs {expected:?}",
            c.out_of_plane
        );
        if *is_robot {
            assert!(mode.robot_energy_fraction > 0.99, "{mode:?}");
        } else {
            assert!(mode.robot_energy_fraction < 0.01, "{mode:?}");
        }
    }
}

#[test]
fn robot_on_a_light_cable_swings_as_the_closed_form_double_pendulum() {
    // A nearly massless cable (μ = 1e-4 kg/m, 137.5 m unstretched on a 137 m span, EA = 1e5 N
    // so that the unloaded chain's axial and sideways stiffnesses stay within 1e6 of each other)
    // carrying the Table 7 robot: the cable is two straight sides, so the pivot's sideways
    // stiffness is exactly k = T_l/ℓ_l + T_r/ℓ_r (side tensions and stretched lengths from the
    // exact elastic catenary with the point load, not from the lumped model) and the two
    // lowest out-of-plane modes solve the 2-dof problem (physics.md §15)
    //   (k − ω² M)(g D c² − ω² I_t) − ω⁴ (D c)² = 0,  c = cos φ of the roll axis.
    // The cable's mass (μL/3 = 0.005 kg against 35 kg: ~1.3e-4) shifts them by 0.6e-4 and
    // 1.4e-4 (seen): tolerance 5e-4.
    // At mid-span (a grid node: the symmetric V, horizontal axis) and at L₀/3 (its own node).
    let props = CableProperties {
        mass_per_length: 1e-4,
        axial_stiffness: 1e5,
        gravity: 9.81,
    };
    let elastic = ElasticCatenary::from_unstretched_length(&props, 137.0, 0.0, 137.5).unwrap();
    let cable = LumpedCable::from_elastic(&elastic, 40, 0.0, 0.0).unwrap();
    let unloaded = cable.static_state(None).unwrap();
    let (body, roll) = table7_body(1.0);
    for frac in [0.5, 1.0 / 3.0] {
        let s = frac * elastic.unstretched_length();
        let loaded = elastic
            .with_point_load_at_material(s, body.mass * 9.81)
            .unwrap();
        let p = loaded.position(s);
        let (tl, tr) = loaded.support_tensions();
        let (ll, lr) = (p.0.hypot(p.1), (137.0 - p.0).hypot(-p.1));
        let k = tl / ll + tr / lr;
        // The roll axis: the mean of the two sides' unit vectors.
        let (ul, ur) = ([p.0 / ll, p.1 / ll], [(137.0 - p.0) / lr, -p.1 / lr]);
        let t = [ul[0] + ur[0], ul[1] + ur[1]];
        let tn = t[0].hypot(t[1]);
        let t = [t[0] / tn, t[1] / tn];
        let i_t = roll.about(t);
        let (m, dc, kd) = (
            body.mass,
            body.moment * t[0],
            9.81 * body.moment * t[0] * t[0],
        );
        // a ω⁴ + b ω² + c = 0 with a = M I − (Dc)², b = −(k I + kd M), c = k kd.
        let (qa, qb, qc) = (m * i_t - dc * dc, -(k * i_t + kd * m), k * kd);
        let disc = (qb * qb - 4.0 * qa * qc).sqrt();
        let roots = [(-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa)]
            .map(|w2: f64| w2.sqrt() / (2.0 * PI));
        let c = cable
            .coupled_modes(&unloaded, &body, roll, s, 3, false)
            .unwrap();
        for (mode, f) in c.out_of_plane.iter().zip(roots) {
            assert!(
                (mode.frequency_hz / f - 1.0).abs() < 5e-4,
                "s/L0 = {frac}: {:?} vs {roots:?}",
                c.out_of_plane
            );
        }
        // Both modes live in the robot (the cable has almost no mass).
        assert!(c.out_of_plane[0].robot_energy_fraction > 0.999);
        assert!(c.out_of_plane[1].robot_energy_fraction > 0.999);
    }
}

#[test]
fn a_roll_inertia_below_the_centre_of_mass_own_is_refused() {
    // (D cos φ)²/M is the least inertia a body of moment D and mass M can have about an axis
    // through the pivot: below it the mass matrix is not positive, and the error names it.
    let (elastic, cable) = rod_cable(20);
    let (body, _) = table7_body(1.0);
    let unloaded = cable.static_state(None).unwrap();
    let s = 0.5 * elastic.unstretched_length();
    let least = body.moment * body.moment / body.mass;
    let e = cable
        .coupled_modes(
            &unloaded,
            &body,
            RollInertia::Given(0.5 * least),
            s,
            3,
            false,
        )
        .unwrap_err();
    assert!(e.to_string().contains("roll_inertia"), "{e}");
}

#[test]
#[allow(clippy::print_stderr, clippy::needless_range_loop)] // the table for validation.md
fn coupled_frequencies_converge_at_second_order_in_segments() {
    // The Table 7 robot on ASTER570 (137 m, 2.5 m sag) and on the thesis rod: the three lowest
    // coupled in-plane and out-of-plane frequencies for N = 25 … 800 segments. Reference: the
    // lumped cable is O(l_r²) in shape and frequencies (physics.md §5.3, §12), so the observed
    // order p = log2(|f_N − f_2N| / |f_2N − f_4N|) must be 2 (accepted [1.8, 2.2]) at
    // mid-span (the robot on a grid node for every even N); at s = L₀/3 its place inside a
    // segment alternates with N (physics.md §12), so the order there is taken over N → 4N:
    // log4(|f_N − f_4N| / |f_4N − f_16N|) with N = 25, 100, 400 … and 50, 200, 800.
    // Differences below 1e-11 relative are round-off and not judged; N = 25 is printed but is
    // not yet asymptotic (its triples are not judged). `--nocapture` prints the table quoted
    // in docs/validation.md.
    let (body, roll) = table7_body(1.0);
    for conductor in ["aster570", "table1"] {
        let elastic = preset_elastic(conductor);
        for (place, frac) in [("mid-span", 0.5), ("L0/3", 1.0 / 3.0)] {
            let s = frac * elastic.unstretched_length();
            let ns = [25usize, 50, 100, 200, 400, 800];
            let rows: Vec<Vec<f64>> = ns
                .iter()
                .map(|&n| {
                    let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0).unwrap();
                    let unloaded = cable.static_state(None).unwrap();
                    let c = cable
                        .coupled_modes(&unloaded, &body, roll, s, 3, false)
                        .unwrap();
                    c.in_plane
                        .iter()
                        .chain(&c.out_of_plane)
                        .map(|m| m.frequency_hz)
                        .collect()
                })
                .collect();
            for (n, row) in ns.iter().zip(&rows) {
                let cells: Vec<String> = row.iter().map(|f| format!("{f:.9}")).collect();
                eprintln!("{conductor} {place} N = {n}: {}", cells.join(" "));
            }
            let step = if frac == 0.5 { 1 } else { 2 };
            let base = if frac == 0.5 { 2.0f64 } else { 4.0 };
            for mode in 0..rows[0].len() {
                let mut orders = Vec::new();
                for i in 0..ns.len() {
                    if i + 2 * step >= ns.len() {
                        break;
                    }
                    let (a, b, c) = (
                        rows[i][mode],
                        rows[i + step][mode],
                        rows[i + 2 * step][mode],
                    );
                    let (d1, d2) = ((a - b).abs(), (b - c).abs());
                    if d2 < 1e-11 * c {
                        continue;
                    }
                    orders.push((ns[i], (d1 / d2).ln() / base.ln()));
                }
                eprintln!("{conductor} {place} mode {mode}: orders from N = {orders:.3?}");
                let judged: Vec<f64> = orders.iter().filter(|o| o.0 >= 50).map(|o| o.1).collect();
                assert!(!judged.is_empty(), "{conductor} {place} mode {mode}");
                for p in &judged {
                    assert!(
                        (1.7..=2.3).contains(p),
                        "{conductor} {place} mode {mode}: {orders:?}"
                    );
                }
            }
        }
    }
}
