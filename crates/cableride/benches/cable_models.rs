//! Moving-load model benchmarks (the reference cases of the two spring-mass and beam tests).
//!
//! - Two spring-mass, thesis Table 1 (137 m, 2.5 m sag), 90 kg at 0.3 m/s over the whole span
//!   in 1 mm steps: 137 000 exact constant-stiffness segments (target ≤ 10 ms).
//! - Beam, thesis Table 4 (131 m, r = 0.05 m), 50 modes at 10 000 time points (target ≤ 20 ms).

use cableride::cable::beam::BeamModel;
use cableride::cable::conductor::{MovingLoad, preset};
use cableride::cable::modal::ModalOptions;
use cableride::cable::taut_string::StringModel;
use cableride::cable::two_spring::{SteppingOptions, StiffnessModel, TwoSpringModel};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn two_spring(c: &mut Criterion) {
    let p = preset("table1").unwrap();
    // 136.9995 m in ≤ 1 mm steps: ⌈136 999.5⌉ = 137 000 segments, stopping short of the
    // support (infinite stiffness there).
    let load = MovingLoad {
        distance: 136.9995,
        ..p.load
    };
    for (name, variant) in [
        ("as published", StiffnessModel::AsPublished),
        ("corrected", StiffnessModel::Corrected),
    ] {
        let model = TwoSpringModel::new(&p.conductor, &p.load, variant).unwrap();
        assert_eq!(
            model
                .response_stepped(&load, SteppingOptions::default())
                .unwrap()
                .trajectory
                .len(),
            137_001
        );
        c.bench_function(
            &format!("two_spring/{name}: Table 1, 0.3 m/s, 137 000 segments"),
            |b| {
                b.iter(|| {
                    model
                        .response_stepped(black_box(&load), SteppingOptions::default())
                        .unwrap()
                });
            },
        );
    }
}

fn modal(c: &mut Criterion) {
    let p = preset("table4").unwrap();
    let beam = BeamModel::new(&p.conductor, 50).unwrap();
    let options = ModalOptions {
        modes: 50,
        points: 10_000,
        ..ModalOptions::default()
    };
    c.bench_function("beam/Table 4, 0.3 m/s, 50 modes x 10 000 points", |b| {
        b.iter(|| beam.response(black_box(&p.load), options).unwrap());
    });
    let string = StringModel::new(&preset("table1").unwrap().conductor, 9.81, 50).unwrap();
    let load = preset("table1").unwrap().load;
    c.bench_function("string/Table 1, 0.3 m/s, 50 modes x 10 000 points", |b| {
        b.iter(|| string.response(black_box(&load), options).unwrap());
    });
}

criterion_group!(benches, two_spring, modal);
criterion_main!(benches);
