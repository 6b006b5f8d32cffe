//! The Fig. 65 sweep (151 distances × 31 speeds, unshaped and ZV: 9 362 rides) through the
//! library's sweep engine, on all cores and on one.

use cableride::scenario::{RideSweep, Scenario};
use cableride::sweep::{Axis, Sweep};
use criterion::{Criterion, criterion_group, criterion_main};

fn fig65(c: &mut Criterion) {
    let axes = vec![
        Axis::range_step("command.distance", 2.0, 3.5, 0.01).unwrap(),
        Axis::range_step("command.max_velocity", 0.3, 0.6, 0.01).unwrap(),
    ];
    let sweep = Sweep::new(&RideSweep, Scenario::default(), axes).unwrap();
    assert_eq!(sweep.len(), 151 * 31);
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        group.bench_function(format!("fig65 9362 rides, {threads} thread(s)"), |b| {
            b.iter(|| pool.install(|| sweep.run(&RideSweep, 0..sweep.len(), |_| false, |_| {})));
        });
    }
    group.finish();
}

criterion_group!(benches, fig65);
criterion_main!(benches);
