//! CLI tests of `cableride modes` (issue 17, item 3): the coupled modes against closed forms
//! and against `cable modes`, participations, the map along the span and its files.

mod common;
use common::{cableride, json, stderr};
use serde_json::Value;
use std::f64::consts::PI;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Table 7's rigid-path rocking frequency √(g D / I_P)/2π by hand (physics.md §8): B = 17.5,
/// C = 18.75 kg m, I_P = 28.281 kg m² (m_t = 10, m_act = 25, l_up = 0.125, l_low = l_act =
/// 0.75), g = 9.81.
fn table7_rocking_hz() -> f64 {
    let (b, c): (f64, f64) = (25.0 * 0.75 - 10.0 * 0.125, 25.0 * 0.75);
    let i_p = 10.0 * 0.125f64.powi(2) + 25.0 * (0.75f64.powi(2) + 0.75f64.powi(2));
    (9.81 * b.hypot(c) / i_p).sqrt() / (2.0 * PI)
}

/// Table 7's roll inertia about a horizontal axis through the pivot, Σ m_i y_i², by hand.
fn table7_roll_inertia_horizontal() -> f64 {
    let theta = f64::atan2(25.0 * 0.75, 25.0 * 0.75 - 10.0 * 0.125);
    let y_t = 0.125 * theta.cos();
    let y_act = -0.75 * theta.sin() - 0.75 * theta.cos();
    10.0 * y_t * y_t + 25.0 * y_act * y_act
}

fn assert_close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a / b - 1.0).abs() < tol, "{what}: {a} vs {b} (tol {tol})");
}

#[test]
fn rigid_path_rocking_frequency_is_the_closed_form_and_simulates_own() {
    // Reference: √(gD/I_P)/2π by hand (0.47471 Hz), and `simulate`'s natural_frequency_hz.
    let v = json(&["modes", "--json", "--count", "2"]);
    let f = v["rocking_rigid_path_hz"].as_f64().unwrap();
    assert_close(f, table7_rocking_hz(), 1e-12, "closed form");
    let sim = json(&["simulate", "--json"]);
    assert_eq!(
        f,
        sim["natural_frequency_hz"].as_f64().unwrap(),
        "simulate's"
    );
    // Default position: where the ride starts (3 m before the far clamp, physics.md §8).
    assert_eq!(v["position_source"], "ride start");
    assert!(v["at_x_m"].as_f64().unwrap() > v["span_m"].as_f64().unwrap() - 4.0);
}

#[test]
fn weak_coupling_splits_into_the_rigid_path_rocking_and_the_cable_with_load() {
    // A very heavy, stiff cable (μ = 3e3 kg/m, EA = 1e10 N on the Table 7 span: 8.2e5 kg of
    // cable against the 35 kg robot, mass ratio 4e-5): the coupled in-plane list is the
    // rigid-path rocking frequency (closed form) plus the loaded cable's own modes, which are
    // `cable modes --with-load` with the robot's 35 kg at the same point (independent command,
    // same lumped cable). Tolerance 1e-5 relative (a shift bounded by the mass ratio times the
    // robot's small share of each mode; 4e-7 seen); the rocking mode's
    // energy is in the robot, the others' in the cable.
    let x = 100.0;
    let v = json(&[
        "modes",
        "--json",
        "--at-x",
        "100",
        "--count",
        "5",
        "--set",
        "cable.mass_per_length=3e3",
        "--set",
        "cable.axial_stiffness=1e10",
    ]);
    let span = v["span_m"].as_f64().unwrap();
    let sag = v["sag_m"].as_f64().unwrap();
    let (span_s, sag_s, pos) = (span.to_string(), sag.to_string(), (x / span).to_string());
    let own = json(&[
        "cable",
        "modes",
        "--preset",
        "table1",
        "--span",
        &span_s,
        "--sag",
        &sag_s,
        // A larger section keeps the preset's density and modulus within their ranges.
        "--area",
        "0.1",
        "--mass-per-length",
        "3e3",
        "--axial-stiffness",
        "1e10",
        "--segments",
        "100",
        "--with-load",
        "--load-mass",
        "35",
        "--load-position",
        &pos,
        "--count",
        "5",
        "--json",
    ]);
    let mut expected: Vec<(f64, bool)> = numbers(&own["lumped_mass"]["in_plane_hz"])
        .into_iter()
        .map(|f| (f, false))
        .collect();
    expected.push((table7_rocking_hz(), true));
    expected.sort_by(|a, b| a.0.total_cmp(&b.0));
    let modes = v["in_plane_modes"].as_array().unwrap();
    assert_eq!(modes.len(), 5);
    // Weak coupling: the rocking lies (almost) wholly in the robot's mode; the listed shares
    // are a part of a sum that is 1 over every mode, so they cannot exceed it.
    let shares: Vec<f64> = modes
        .iter()
        .map(|m| m["rocking_share"].as_f64().unwrap())
        .collect();
    assert!(shares.iter().all(|s| (0.0..=1.0).contains(s)), "{shares:?}");
    assert!(shares.iter().sum::<f64>() <= 1.0 + 1e-9, "{shares:?}");
    for (m, (f, is_robot)) in modes.iter().zip(&expected) {
        let share = m["rocking_share"].as_f64().unwrap();
        assert!(
            if *is_robot {
                share > 0.999
            } else {
                share < 1e-3
            },
            "{m}"
        );
        let fm = m["frequency_hz"].as_f64().unwrap();
        assert_close(fm, *f, 1e-5, "in plane");
        let robot = m["robot_participation"].as_f64().unwrap();
        assert!(
            if *is_robot {
                robot > 0.999
            } else {
                robot < 1e-3
            },
            "{m}"
        );
    }
    // The same split is reported next to the coupled list.
    let alone = numbers(&v["cable_alone_in_plane_hz"]);
    for (a, b) in alone
        .iter()
        .zip(numbers(&own["lumped_mass"]["in_plane_hz"]))
    {
        assert_close(*a, b, 1e-12, "cable alone = cable modes --with-load");
    }
}

#[test]
fn on_a_stiff_cable_the_roll_is_the_fixed_pivot_pendulum() {
    // A short, taut, heavy cable (20 m span, 1 cm sag, μ = 1e4 kg/m, EA = 1e12 N): its lowest
    // sideways mode is √(g/(8 sag))/2 ≈ 5.5 Hz, ten times the robot's roll, and it outweighs
    // the robot 6000:1, so the pivot stands still and the roll is the pendulum
    // √(g D / I_t)/2π at mid-span (axis horizontal), with D = √(B² + C²) and I_t = Σ m_i y_i²
    // by hand (physics.md §15). Tolerance 1e-4: the pivot's motion shifts it by about
    // (mass ratio) × (f_roll/f_cable)² ≈ 1e-6.
    let v = json(&[
        "modes",
        "--json",
        "--at-x",
        "10",
        "--count",
        "3",
        "--set",
        "cable.span=20",
        "--set",
        "cable.sag=0.01",
        "--set",
        "cable.mass_per_length=1e4",
        "--set",
        "cable.axial_stiffness=1e12",
    ]);
    let d = (25.0f64 * 0.75 - 10.0 * 0.125).hypot(25.0 * 0.75);
    let i_t = table7_roll_inertia_horizontal();
    let pendulum = (9.81 * d / i_t).sqrt() / (2.0 * PI);
    assert_close(
        v["roll_inertia_kg_m2"].as_f64().unwrap(),
        i_t,
        1e-9,
        "roll inertia",
    );
    assert_close(
        v["roll_fixed_pivot_hz"].as_f64().unwrap(),
        pendulum,
        1e-9,
        "fixed pivot",
    );
    let first = &v["out_of_plane_modes"][0];
    assert_close(
        first["frequency_hz"].as_f64().unwrap(),
        pendulum,
        1e-4,
        "coupled roll",
    );
    assert!(first["robot_participation"].as_f64().unwrap() > 0.999);
    // The cable's own sideways modes are far above (≥ 5 Hz).
    assert!(numbers(&v["coupled_out_of_plane_hz"])[1] > 5.0);
}

#[test]
fn a_vanishing_robot_leaves_the_cable_own_sideways_modes() {
    // The Table 7 robot scaled 1000× down in mass (frequencies unchanged): the coupled
    // out-of-plane list is `cable modes --segments 100` (the unloaded cable's lumped
    // out-of-plane frequencies, an independent command) plus the fixed-pivot roll.
    // Mass ratio 35e-3 kg / 4200 kg ≈ 1e-5: tolerance 1e-4.
    let v = json(&[
        "modes",
        "--json",
        "--at-x",
        "120",
        "--count",
        "5",
        "--set",
        "robot.m_t=0.01",
        "--set",
        "robot.m_act=0.025",
    ]);
    let span_s = v["span_m"].as_f64().unwrap().to_string();
    let sag_s = v["sag_m"].as_f64().unwrap().to_string();
    let own = json(&[
        "cable",
        "modes",
        "--preset",
        "table1",
        "--span",
        &span_s,
        "--sag",
        &sag_s,
        "--segments",
        "100",
        "--count",
        "5",
        "--json",
    ]);
    let mut expected: Vec<(f64, bool)> = numbers(&own["lumped_mass"]["out_of_plane_hz"])
        .into_iter()
        .map(|f| (f, false))
        .collect();
    expected.push((v["roll_fixed_pivot_hz"].as_f64().unwrap(), true));
    expected.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (m, (f, is_robot)) in v["out_of_plane_modes"]
        .as_array()
        .unwrap()
        .iter()
        .zip(&expected)
    {
        assert_close(
            m["frequency_hz"].as_f64().unwrap(),
            *f,
            1e-4,
            "out of plane",
        );
        let robot = m["robot_participation"].as_f64().unwrap();
        assert!(
            if *is_robot {
                robot > 0.99
            } else {
                robot < 0.01
            },
            "{m}"
        );
    }
}

#[test]
fn participations_lie_in_the_unit_interval_and_sum_to_one_along_the_span() {
    // Robot and cable shares are computed from their own velocities (physics.md §15): their
    // sum is checked against 1 (tolerance 1e-9), on ASTER570 at 7 positions, both families.
    let v = json(&[
        "modes",
        "--json",
        "--along-span",
        "7",
        "--count",
        "6",
        "--set",
        "cable.conductor=aster570",
    ]);
    let map = v["map"].as_array().unwrap();
    assert_eq!(map.len(), 7);
    let span = v["span_m"].as_f64().unwrap();
    for (k, p) in map.iter().enumerate() {
        // Positions x_k = k L/(N + 1).
        assert_close(
            p["at_x_m"].as_f64().unwrap(),
            (k + 1) as f64 * span / 8.0,
            1e-12,
            "x_k",
        );
        for family in ["in_plane_modes", "out_of_plane_modes"] {
            let modes = p[family].as_array().unwrap();
            assert_eq!(modes.len(), 6);
            let mut last = 0.0;
            for m in modes {
                let (r, c) = (
                    m["robot_participation"].as_f64().unwrap(),
                    m["cable_participation"].as_f64().unwrap(),
                );
                assert!((0.0..=1.0).contains(&r) && (0.0..=1.0).contains(&c), "{m}");
                assert!((r + c - 1.0).abs() < 1e-9, "{m}");
                let f = m["frequency_hz"].as_f64().unwrap();
                assert!(f > last, "ascending: {modes:?}");
                last = f;
            }
        }
    }
}

#[test]
fn along_span_writes_the_map_as_csv_and_a_plot() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out/map.csv");
    std::fs::create_dir_all(csv.parent().unwrap()).unwrap();
    let svg = dir.path().join("out/map.svg");
    let o = cableride(&[
        "modes",
        "--along-span",
        "5",
        "--count",
        "3",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("wrote") && err.contains("map.csv") && err.contains("map.svg"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "x_m",
        "in_plane_1_hz",
        "in_plane_3_robot",
        "out_of_plane_2_cable",
        "roll_fixed_pivot_hz",
    ] {
        assert!(header.contains(&col), "{header:?}");
    }
    assert_eq!(lines.count(), 5);
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.contains("<svg") && plot.contains("rigid-path rocking"));
    assert!(plot.contains("roll, pivot held still"));
    // The readable map lists the positions.
    let t = cableride(&["modes", "--along-span", "5", "--count", "3"]);
    assert!(t.status.success());
    let text = String::from_utf8_lossy(&t.stdout);
    assert!(text.contains("map at 5 positions"), "{text}");
}

#[test]
fn readable_output_is_a_table_of_both_families() {
    let o = cableride(&["modes", "--count", "3", "--set", "cable.conductor=drake"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    for needle in [
        "rigid-path rocking frequency 0.47471 Hz",
        "in plane",
        "out of plane",
        "robot   cable",
        "the loaded cable alone",
    ] {
        assert!(text.contains(needle), "{needle}: {text}");
    }
}
