//! `cable.model = "coupled"` through the scenario (physics.md §18): its limits against the
//! rigid and loaded rides, its mirror symmetry and its refusals.

use cableride::Error;
use cableride::scenario::{RideResult, Scenario, simulate};

fn ride(settings: &[(&str, &str)]) -> Result<RideResult, Error> {
    let mut s = Scenario::default();
    for (k, v) in settings {
        s.set(k, v)?;
    }
    simulate(&s)
}

/// Residual semi-amplitude of the first (unshaped) run, rad.
fn unshaped_residual(settings: &[(&str, &str)]) -> f64 {
    let mut all = vec![("shaper.kind", "none")];
    all.extend_from_slice(settings);
    ride(&all).unwrap().runs[0].metrics.residual_amplitude
}

#[test]
fn a_stiff_heavy_cable_gives_the_rigid_residual() {
    // The limit: a very stiff and heavy cable (the rod's μ × 100, EA × 1000) barely
    // moves under the robot, so the loaded and coupled rides must give the rigid ride's
    // residual (the thesis ride, 7.2185°) within 1 %. What is left: the coupled ride's
    // midpoint rule lowers the rocking frequency by (ωΔt)²/12 = 7.4e-5 at Δt = 0.01 s, which
    // moves this residual by about +0.1 % (physics.md §18).
    let heavy = [
        ("cable.mass_per_length", "1540"),
        ("cable.axial_stiffness", "4e11"),
    ];
    let rigid = unshaped_residual(&[]);
    let mut loaded_keys = vec![("cable.model", "loaded")];
    loaded_keys.extend_from_slice(&heavy);
    let loaded = unshaped_residual(&loaded_keys);
    let mut coupled_keys = vec![("cable.model", "coupled"), ("cable.segments", "200")];
    coupled_keys.extend_from_slice(&heavy);
    let coupled = unshaped_residual(&coupled_keys);
    eprintln!(
        "rigid {:.6}°, loaded {:.6}°, coupled {:.6}°",
        rigid.to_degrees(),
        loaded.to_degrees(),
        coupled.to_degrees()
    );
    assert!(
        (loaded / rigid - 1.0).abs() < 0.01,
        "loaded {loaded} vs rigid {rigid}"
    );
    assert!(
        (coupled / rigid - 1.0).abs() < 0.01,
        "coupled {coupled} vs rigid {rigid}"
    );
}

#[test]
fn the_coupled_ride_is_its_own_mirror_image() {
    // Travelling backward on a cable rising by h is the mirror image of travelling forward
    // on the cable falling by h: the same ride in the robot's frame, so the same numbers up
    // to round-off (the backward ride builds the mirrored cable itself).
    let run = |direction: &str, h: &str| {
        ride(&[
            ("cable.model", "coupled"),
            ("cable.conductor", "aster570"),
            ("cable.segments", "60"),
            ("cable.span", "137"),
            ("cable.sag", "2.5"),
            ("cable.length", ""),
            ("cable.height_difference", h),
            ("command.direction", direction),
        ])
        .unwrap()
    };
    let forward = run("forward", "-5");
    let backward = run("backward", "5");
    for (f, b) in forward.runs.iter().zip(&backward.runs) {
        let (rf, rb) = (f.metrics.residual_amplitude, b.metrics.residual_amplitude);
        assert!(
            (rf - rb).abs() <= 1e-9 * rf,
            "forward {rf} vs backward {rb}"
        );
        let (pf, pb) = (f.metrics.transient_peak, b.metrics.transient_peak);
        assert!(
            (pf - pb).abs() <= 1e-9 * pf,
            "forward {pf} vs backward {pb}"
        );
    }
}

#[test]
fn bad_coupled_inputs_are_named() {
    let named = |settings: &[(&str, &str)], key: &str| {
        let mut all = vec![("cable.model", "coupled")];
        all.extend_from_slice(settings);
        let e = ride(&all).expect_err(key).to_string();
        assert!(e.contains(key), "{key}: {e}");
    };
    named(&[("cable.segments", "4")], "cable.segments");
    named(&[("cable.damping_ratio", "1.5")], "cable.damping_ratio");
    named(&[("cable.damping_ratio", "-0.1")], "cable.damping_ratio");
    named(&[("cable.conductor", "unobtainium")], "cable.conductor");
    named(
        &[("counterweight.transition", "true")],
        "counterweight.transition",
    );
    named(&[("solver.method", "linear")], "solver.method");
    named(&[("cable.kind", "straight")], "cable.model");
    // A robot the light conductor cannot carry within the small-strain model (strain > 1 %).
    named(
        &[("cable.conductor", "aster570"), ("robot.m_act", "20000")],
        "cable.model",
    );
    // The keys of the coupled ride are refused by the other models.
    for model in ["rigid", "loaded"] {
        let e = ride(&[("cable.model", model), ("cable.segments", "100")])
            .expect_err(model)
            .to_string();
        assert!(e.contains("cable.segments"), "{e}");
    }
}
