//! The three speed targets of issue 3: residual vibration of a 5-impulse shaper (≤ 50 ns),
//! SI design for a ±15 % band (≤ 5 ms), streaming filter for a 3-impulse shaper
//! (≥ 100 M samples/s on one core).

use cableride_shaping::{Mode, Shaper, StreamingShaper};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

fn residual(c: &mut Criterion) {
    // ZVDDD: 5 impulses, thesis robot frequency 0.4747 Hz, ζ = 0.05, evaluated 10 % off.
    let design = Mode::new(0.4747, 0.05).unwrap();
    let s = Shaper::zvddd(design);
    let actual = design.scaled(1.1).unwrap();
    c.bench_function("residual_vibration_5_impulses", |b| {
        b.iter(|| black_box(&s).residual_vibration(black_box(actual)));
    });
    // Damped three-hump EI: 5 impulses off any common time grid (one exp + sincos each).
    let ei3 = Shaper::ei3(design, 0.05).unwrap();
    c.bench_function("residual_vibration_5_impulses_off_grid", |b| {
        b.iter(|| black_box(&ei3).residual_vibration(black_box(actual)));
    });
}

fn si(c: &mut Criterion) {
    // ±15 % band around 0.4747 Hz, ζ = 0.05, V_tol = 5 %.
    let (lo, hi) = (0.4747 * 0.85, 0.4747 * 1.15);
    c.bench_function("si_design_pm15pct", |b| {
        b.iter(|| Shaper::si(black_box(lo), black_box(hi), 0.05, 0.05).unwrap());
    });
}

fn designs(c: &mut Criterion) {
    // Exact damped three-hump EI (continuation in ζ from the closed form) and the full
    // recommendation for the ±15 % band (every kind placed, plus SI).
    let mode = Mode::new(0.4747, 0.05).unwrap();
    c.bench_function("ei3_exact_design_zeta_0.05", |b| {
        b.iter(|| Shaper::ei3(black_box(mode), 0.05).unwrap());
    });
    let (lo, hi) = (0.4747 * 0.85, 0.4747 * 1.15);
    c.bench_function("recommend_pm15pct", |b| {
        b.iter(|| cableride_shaping::recommend(black_box(lo), black_box(hi), 0.05, 0.05).unwrap());
    });
}

fn streaming(c: &mut Criterion) {
    // ZVD (3 impulses) at 0.4747 Hz sampled at 1 kHz: impulses off the sample grid, 6 taps.
    let s = Shaper::zvd(Mode::new(0.4747, 0.05).unwrap());
    let mut filter = StreamingShaper::new(&s, 1e-3, 0.0).unwrap();
    let input: Vec<f64> = (0..65_536).map(|k| (f64::from(k) * 1e-3).sin()).collect();
    let mut output = vec![0.0; input.len()];
    let mut group = c.benchmark_group("streaming_zvd");
    group.throughput(Throughput::Elements(input.len() as u64));
    group.bench_function("process_block_65536", |b| {
        b.iter(|| {
            filter.process_block(black_box(&input), &mut output);
            black_box(output[output.len() - 1])
        });
    });
    group.bench_function("process_per_sample_65536", |b| {
        b.iter(|| {
            let mut last = 0.0;
            for &x in black_box(&input) {
                last = filter.process(x);
            }
            black_box(last)
        });
    });
    group.finish();
}

criterion_group!(benches, residual, si, designs, streaming);
criterion_main!(benches);
