//! Accuracy and on-CPU time of the default (thesis Table 7) ride per integrator setting.
//!
//! `cargo run --release -p cableride --example cputime_rocking`
//!
//! Criterion measures wall time, which on a loaded 2-core machine includes time spent waiting
//! for the CPU; this example reads the thread's own on-CPU time from
//! `/proc/thread-self/schedstat` (Linux), so its numbers are robust to other load.
use cableride::ode::{Method, Settings};
use cableride::robot::{Ride, SimulationOptions, linear_residual_amplitude, simulate_ride};
use cableride::scenario::Scenario;
use std::hint::black_box;

fn cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

fn time_per_call(n: u32, mut f: impl FnMut()) -> Option<f64> {
    let t0 = cpu_ns()?;
    for _ in 0..n {
        f();
    }
    Some((cpu_ns()? - t0) as f64 / f64::from(n))
}

fn main() {
    let resolved = Scenario::default().resolve().unwrap();
    let unshaped = resolved
        .ride(resolved.command.clone())
        .expect("the ride is valid");
    let (_, zv) = resolved.shaper.clone().unwrap();
    let shaped = resolved
        .ride(resolved.command.shaped(&zv))
        .expect("the ride is valid");
    let reference_options = SimulationOptions {
        ode: Settings {
            method: Method::Dop853,
            relative_tolerance: 1e-14,
            absolute_tolerance: 1e-16,
            ..Settings::default()
        },
        ..resolved.options
    };
    let settings = |method, tol: f64, step: f64| SimulationOptions {
        ode: Settings {
            method,
            relative_tolerance: tol,
            absolute_tolerance: tol,
            fixed_step: step,
            ..Settings::default()
        },
        ..resolved.options
    };
    let no_window = SimulationOptions {
        residual_window_periods: 0.0,
        ..settings(Method::Dop853, 1e-8, 0.005)
    };
    let cases = [
        ("dop853 tol 1e-8, no window", no_window),
        ("dop853 tol 1e-8", settings(Method::Dop853, 1e-8, 0.005)),
        (
            "dop853 tol 1e-9 (default)",
            settings(Method::Dop853, 1e-9, 0.005),
        ),
        ("dop853 tol 1e-10", settings(Method::Dop853, 1e-10, 0.005)),
        (
            "dp54 tol 1e-9",
            settings(Method::DormandPrince54, 1e-9, 0.005),
        ),
        (
            "dp54 tol 1e-10",
            settings(Method::DormandPrince54, 1e-10, 0.005),
        ),
        ("rk4 h 5 ms", settings(Method::Rk4, 1e-9, 0.005)),
        ("rk4 h 10 ms", settings(Method::Rk4, 1e-9, 0.01)),
    ];
    println!(
        "| ride | solver | residual error (deg) | window-max error (deg) | f evaluations | CPU time per ride (µs) |"
    );
    println!("|---|---|---|---|---|---|");
    for (name, ride) in [("unshaped", &unshaped), ("ZV", &shaped)] {
        let reference = simulate_ride(ride, &reference_options)
            .unwrap()
            .metrics
            .residual_amplitude;
        for (label, options) in &cases {
            let out = simulate_ride(ride, options).unwrap();
            let run = |r: &Ride| {
                black_box(simulate_ride(black_box(r), options).unwrap());
            };
            // ≥ 0.1 s per case: the CPU clock advances in 4 ms ticks.
            let cpu = time_per_call(5000, || run(ride));
            println!(
                "| {name} | {label} | {:.1e} | {:.1e} | {} | {} |",
                (out.metrics.residual_amplitude - reference)
                    .to_degrees()
                    .abs(),
                (out.metrics.residual_window_max - reference)
                    .to_degrees()
                    .abs(),
                out.statistics.rhs_evaluations,
                cpu.map_or("n/a".into(), |ns| format!("{:.1}", ns / 1e3)),
            );
        }
    }
    let omega = resolved.robot.natural_angular_frequency(0.75);
    let steps = resolved.command.steps().to_vec();
    let mut acc = 0.0;
    let cpu = time_per_call(1_000_000, || {
        acc += linear_residual_amplitude(black_box(omega), 0.0, 9.81, black_box(&steps));
    });
    println!(
        "\nclosed-form linear residual (4 steps): {} ns CPU per call ({acc:.3})",
        cpu.map_or("n/a".into(), |ns| format!("{ns:.0}"))
    );
}
