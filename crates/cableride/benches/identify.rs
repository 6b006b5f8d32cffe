//! Identification benchmarks (issue 16): a 20 s, 100 Hz free-decay record of 0.47 Hz,
//! ζ = 0.02, 5 % noise, offset and drift (the Monte-Carlo test's kind of record).
//!
//! Target: one identification (pencil + Levenberg–Marquardt + intervals + warnings) ≤ 5 ms.

use cableride::identify::synthetic::SyntheticRecord;
use cableride::identify::{DampedMode, IdentifyOptions, ModeCount, Sensor, identify};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn record(modes: Vec<DampedMode>) -> (Vec<f64>, Vec<f64>) {
    SyntheticRecord {
        modes,
        sensor: Sensor::Angle,
        duration_s: 20.0,
        sample_rate_hz: 100.0,
        jitter: 0.0,
        noise_std: 0.1,
        offset: 0.5,
        drift: 0.01,
        seed: 1,
    }
    .generate()
}

fn bench(c: &mut Criterion) {
    let one = DampedMode {
        frequency_hz: 0.47,
        damping_ratio: 0.02,
        amplitude: 2.0,
        phase_rad: 0.3,
    };
    let (t, y) = record(vec![one]);
    let window = [t[0], t[t.len() - 1]];
    let options = IdentifyOptions::default();
    c.bench_function("identify/20 s 100 Hz one mode", |b| {
        b.iter(|| identify(black_box(&t), black_box(&y), window, &options).unwrap());
    });
    let two = DampedMode {
        frequency_hz: 0.55,
        damping_ratio: 0.03,
        amplitude: 1.0,
        phase_rad: 1.0,
    };
    let (t2, y2) = record(vec![one, two]);
    let auto = IdentifyOptions {
        modes: ModeCount::Auto,
        ..IdentifyOptions::default()
    };
    c.bench_function("identify/20 s 100 Hz two modes, --modes auto", |b| {
        b.iter(|| identify(black_box(&t2), black_box(&y2), window, &auto).unwrap());
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
