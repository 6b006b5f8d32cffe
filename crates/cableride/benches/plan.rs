//! Move-planning benchmarks (issue 18, docs/performance.md "Move planning").
//!
//! Targets: one plan (Table 7 robot, 3 m, ±10 % band, 64 band samples, 0.5° tolerance) in
//! ≤ 50 ms; the Table 7 study (distances 1–5 m × bands ±0/10/20 %, nonlinear checks
//! included) in ≤ 5 s.

use cableride::plan::{
    ConstantBand, MoveLimits, PlanOptions, PlanRequest, ResidualTolerance, plan_for_scenario, study,
};
use cableride::scenario::Scenario;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn planning(c: &mut Criterion) {
    let resolved = Scenario::default().resolve().unwrap();
    let f = resolved.robot.natural_frequency_hz(resolved.robot.l_act);
    let band = ConstantBand::relative(f, 0.1).unwrap();
    let request = PlanRequest {
        limits: MoveLimits {
            distance: 3.0,
            max_velocity: 0.3,
            max_acceleration: 1.0,
            max_jerk: None,
        },
        band: &band,
        damping: 0.0,
        tolerance: ResidualTolerance::Degrees(0.5),
        options: PlanOptions::default(),
        verify: false,
    };
    c.bench_function("plan/3 m, ±10 %, 64 samples, linear only", |b| {
        b.iter(|| plan_for_scenario(black_box(&resolved), &request).unwrap());
    });
    let verified = PlanRequest {
        verify: true,
        ..request
    };
    c.bench_function("plan/3 m, ±10 %, 64 samples, with nonlinear checks", |b| {
        b.iter(|| plan_for_scenario(black_box(&resolved), &verified).unwrap());
    });
    let mut group = c.benchmark_group("plan/study");
    group.sample_size(10);
    group.bench_function("Table 7, 1–5 m × ±0/10/20 %", |b| {
        b.iter(|| {
            study(
                &Scenario::default(),
                &[1.0, 2.0, 3.0, 4.0, 5.0],
                &[0.0, 0.1, 0.2],
                ResidualTolerance::Degrees(0.5),
                PlanOptions::default(),
            )
            .unwrap()
        });
    });
    group.finish();
}

criterion_group!(benches, planning);
criterion_main!(benches);
