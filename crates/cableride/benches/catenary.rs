//! Catenary solve and evaluation benchmarks (reference cases of tests/catenary.rs).

use cableride::cable::Catenary;
use cableride::reference::{TABLE1_SAG, TABLE2_SET1_SPAN};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn catenary(c: &mut Criterion) {
    c.bench_function(
        "catenary/from_span_sag thesis Table 1 (137.1 m, 2.5 m)",
        |b| {
            b.iter(|| {
                Catenary::from_span_sag(black_box(TABLE2_SET1_SPAN), black_box(TABLE1_SAG)).unwrap()
            });
        },
    );
    c.bench_function(
        "catenary/inclined_from_span_sag (300 m, h 20 m, 6 m)",
        |b| {
            b.iter(|| {
                Catenary::inclined_from_span_sag(black_box(300.0), black_box(20.0), black_box(6.0))
                    .unwrap()
            });
        },
    );
    let cat = Catenary::from_length_sag(274.0, 9.7).unwrap();
    c.bench_function("catenary/point_at_arc_length (Table 7 cable)", |b| {
        b.iter(|| cat.point_at_arc_length(black_box(270.0)));
    });
}

criterion_group!(benches, catenary);
criterion_main!(benches);
