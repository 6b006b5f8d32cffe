//! Reference-cable benchmarks: the issue-6 target (137 m span, 200 segments, the robot
//! crossing the whole span at 0.43 m/s in ≤ 2 s on one core), plus the statics behind it.

use cableride::cable::lumped::{LoadMotion, LumpedCable, SimulationSettings};
use cableride::cable::{CableProperties, ElasticCatenary};
use cableride::reference;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// Thesis Table 1 steel rod (r = 0.025 m, E = 180 GPa, 7847 kg/m³), the case of the tests.
fn thesis_rod() -> CableProperties {
    cableride::cable::conductor::thesis_rod_properties(reference::ROUNDED_STEEL_MASS_DENSITY)
}

/// ASTER570 all-aluminium-alloy conductor (μ = 1.571 kg/m, EA = 3.65e7 N; physics.md §5).
fn aster570() -> CableProperties {
    CableProperties {
        mass_per_length: 1.571,
        axial_stiffness: 3.65e7,
        gravity: 9.81,
    }
}

fn crossing(c: &mut Criterion, name: &str, props: CableProperties) {
    let elastic = ElasticCatenary::from_span_sag(&props, 137.0, 2.5).unwrap();
    let cable = LumpedCable::from_elastic(&elastic, 200, 0.0, 0.0).unwrap();
    let motion = LoadMotion::ConstantSpeed {
        start: 0.0,
        speed: 0.43,
        distance: elastic.unstretched_length(),
    };
    let settings = SimulationSettings::default();
    let mut group = c.benchmark_group("lumped");
    group.sample_size(10);
    group.bench_function(
        format!("crossing 137 m, 200 segments, 0.43 m/s, 90 kg, max_step 0.02 s ({name})"),
        |b| {
            b.iter(|| {
                cable
                    .simulate_moving_mass(black_box(90.0), &motion, &settings)
                    .unwrap()
            });
        },
    );
    group.finish();
}

fn lumped(c: &mut Criterion) {
    crossing(c, "thesis rod", thesis_rod());
    crossing(c, "ASTER570", aster570());
    let elastic = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 2.5).unwrap();
    let cable = LumpedCable::from_elastic(&elastic, 200, 0.0, 0.0).unwrap();
    c.bench_function("lumped/static_state 200 segments (thesis rod)", |b| {
        b.iter(|| cable.static_state(None).unwrap());
    });
    let state = cable.static_state(None).unwrap();
    c.bench_function("lumped/natural_modes 3+3, 200 segments (thesis rod)", |b| {
        b.iter(|| cable.natural_modes(&state, None, 3).unwrap());
    });
    c.bench_function(
        "elastic/from_span_sag + point load at x/L = 0.3 (thesis rod)",
        |b| {
            b.iter(|| {
                let e = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 2.5).unwrap();
                e.point_load_deflection(black_box(0.3 * 137.0), 90.0 * 9.81)
                    .unwrap()
            });
        },
    );
}

criterion_group!(benches, lumped);
criterion_main!(benches);
