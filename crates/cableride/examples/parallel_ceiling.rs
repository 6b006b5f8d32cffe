//! How much two busy cores slow each other on this machine, independent of cableride: the
//! ceiling for any 2-thread speed-up of CPU-bound work.
//!
//! `cargo run --release -p cableride --example parallel_ceiling [seconds-per-case]`
//!
//! Runs the same fixed amount of work per thread on 1 thread and on 2 threads at once, for
//! (a) one dependent floating-point chain (x ← x·a + b: no memory, no allocation, no shared
//! data, nothing but one core's FPU) and (b) the default rocking ride (thesis Table 7,
//! unshaped, default solver). If the cores were independent both would run at full speed on
//! 2 threads (throughput 2.0×). On the 2-vCPU KVM machine of docs/performance.md each thread
//! of (a) runs ~12–17 % slower when the other core is busy, so no program reaches 2.0× there.
//!
//! It also runs the 1-thread case beside a busy neighbour (a thread spinning on the same FP
//! chain), so that the penalty is in both numbers: 2 × (that time) / (2-thread time) is the
//! speed-up of the work itself (2.0 = perfect scaling).
use cableride::robot::simulate_ride;
use cableride::scenario::Scenario;
use std::hint::black_box;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// `iterations` steps of one dependent multiply-add chain.
fn chain(iterations: u64) -> f64 {
    let (mut x, a) = (black_box(1.0f64), black_box(1.000_000_1));
    for _ in 0..iterations {
        x = x * a + 1e-9;
    }
    x
}

fn rides(count: u32) -> f64 {
    let resolved = Scenario::default().resolve().expect("default scenario");
    let ride = resolved
        .ride(resolved.command.clone())
        .expect("the ride is valid");
    let mut sum = 0.0;
    for _ in 0..count {
        sum += simulate_ride(black_box(&ride), &resolved.options)
            .expect("default ride")
            .metrics
            .residual_amplitude;
    }
    sum
}

/// Wall time (s) of `work` on 1 thread, on 1 thread beside a busy neighbour, and of the same
/// `work` on each of 2 threads at once.
fn timings(work: impl Fn() -> f64 + Sync) -> (f64, f64, f64) {
    black_box(work()); // warm-up
    let t = Instant::now();
    black_box(work());
    let one = t.elapsed().as_secs_f64();
    let stop = AtomicBool::new(false);
    let beside_busy = std::thread::scope(|s| {
        s.spawn(|| {
            while !stop.load(Ordering::Relaxed) {
                black_box(chain(1_000_000));
            }
        });
        let t = Instant::now();
        black_box(work());
        let elapsed = t.elapsed().as_secs_f64();
        stop.store(true, Ordering::Relaxed);
        elapsed
    });
    let t = Instant::now();
    std::thread::scope(|s| {
        let a = s.spawn(&work);
        let b = s.spawn(&work);
        black_box((a.join().expect("thread"), b.join().expect("thread")));
    });
    (one, beside_busy, t.elapsed().as_secs_f64())
}

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .map_or(1.0, |s| s.parse().expect("seconds per case, a number"));
    // About 2.5 ns per chain iteration and 40 µs per ride on the reference machine.
    let iterations = (seconds * 4e8) as u64;
    let ride_count = (seconds / 40e-6) as u32;
    println!(
        "case, 1 thread (s), 1 thread beside a busy core (s), 2 threads (s), \
         speed-up 2 t1 / t2, speed-up 2 t1_busy / t2"
    );
    for (name, (one, busy, two)) in [
        ("dependent FP chain", timings(|| chain(iterations))),
        ("default ride", timings(|| rides(ride_count))),
    ] {
        println!(
            "{name}, {one:.3}, {busy:.3}, {two:.3}, {:.3}, {:.3}",
            2.0 * one / two,
            2.0 * busy / two
        );
    }
}
