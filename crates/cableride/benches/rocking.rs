//! Rocking-ride benchmarks on the reference cases of the tests (thesis Table 7 ride).
//!
//! Targets (issue #4): one default ride to 1e-6° residual accuracy in ≤ 100 µs; the
//! closed-form linear residual in ≤ 1 µs.

use cableride::robot::{
    SimulationOptions, linear_residual, linear_residual_amplitude, simulate_ride,
};
use cableride::scenario::{Scenario, simulate};
use cableride_shaping::AccelerationStep;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn rocking(c: &mut Criterion) {
    let resolved = Scenario::default().resolve().unwrap();
    let unshaped = resolved
        .ride(resolved.command.clone())
        .expect("the ride is valid");
    let (_, zv) = resolved.shaper.clone().unwrap();
    let shaped = resolved
        .ride(resolved.command.shaped(&zv))
        .expect("the ride is valid");
    // Default scenario solver: DOP853, rtol = atol = 1e-9: residual within 2e-8° of a 1e-14
    // reference (docs/performance.md).
    let options = resolved.options;
    c.bench_function("rocking/default ride unshaped, dop853 tol 1e-9", |b| {
        b.iter(|| simulate_ride(black_box(&unshaped), &options).unwrap());
    });
    c.bench_function("rocking/default ride ZV-shaped, dop853 tol 1e-9", |b| {
        b.iter(|| simulate_ride(black_box(&shaped), &options).unwrap());
    });
    // Sweep settings: DOP853 at 1e-8 and no window cross-check (residual from energy only):
    // residual within 1.8e-7°, the cheapest setting that keeps the 1e-6° target with margin.
    let mut sweep = options;
    sweep.ode.relative_tolerance = 1e-8;
    sweep.ode.absolute_tolerance = 1e-8;
    sweep.residual_window_periods = 0.0;
    c.bench_function(
        "rocking/default ride unshaped, dop853 tol 1e-8, no window",
        |b| b.iter(|| simulate_ride(black_box(&unshaped), &sweep).unwrap()),
    );
    // DP5(4) at 1e-9 (residual within 2.3e-7°).
    let mut dp54 = options;
    dp54.ode.method = cableride::ode::Method::DormandPrince54;
    c.bench_function("rocking/default ride unshaped, dp54 tol 1e-9", |b| {
        b.iter(|| simulate_ride(black_box(&unshaped), &dp54).unwrap());
    });
    let mut rk4 = SimulationOptions { ..options };
    // RK4 at 5 ms: residual within 4e-8°.
    rk4.ode.method = cableride::ode::Method::Rk4;
    rk4.ode.fixed_step = 0.005;
    c.bench_function("rocking/default ride unshaped, rk4 h 5 ms", |b| {
        b.iter(|| simulate_ride(black_box(&unshaped), &rk4).unwrap());
    });
    let scenario = Scenario::default();
    c.bench_function("rocking/simulate(Scenario::default()) unshaped + ZV", |b| {
        b.iter(|| simulate(black_box(&scenario)).unwrap());
    });
    let omega = resolved.robot.natural_angular_frequency(0.75);
    let steps: Vec<AccelerationStep> = resolved.command.steps().to_vec();
    c.bench_function(
        "rocking/linear_residual_amplitude closed form (4 steps)",
        |b| b.iter(|| linear_residual_amplitude(black_box(omega), 0.0, 9.81, black_box(&steps))),
    );
    c.bench_function("rocking/linear_residual(ride) peak + residual", |b| {
        b.iter(|| linear_residual(black_box(&unshaped)));
    });
    c.bench_function("rocking/Scenario::set command.distance", |b| {
        let mut s = Scenario::default();
        b.iter(|| s.set("command.distance", black_box("2.5")).unwrap());
    });
}

criterion_group!(benches, rocking);
criterion_main!(benches);
