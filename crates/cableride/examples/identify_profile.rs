//! Runs one identification of the benchmark's record N times (default 200) and prints the mean
//! time: `cargo run --release -p cableride --example identify_profile -- N`. Under
//! `valgrind --tool=callgrind` the difference of two counts gives instructions per call.
use cableride::identify::synthetic::SyntheticRecord;
use cableride::identify::{DampedMode, IdentifyOptions, Sensor, identify};
fn main() {
    let (t, y) = SyntheticRecord {
        modes: vec![DampedMode {
            frequency_hz: 0.47,
            damping_ratio: 0.02,
            amplitude: 2.0,
            phase_rad: 0.3,
        }],
        sensor: Sensor::Angle,
        duration_s: 20.0,
        sample_rate_hz: 100.0,
        jitter: 0.0,
        noise_std: 0.1,
        offset: 0.5,
        drift: 0.01,
        seed: 1,
    }
    .generate();
    let w = [t[0], t[t.len() - 1]];
    let o = IdentifyOptions::default();
    let id = identify(&t, &y, w, &o).unwrap();
    let n: u32 = std::env::args()
        .nth(1)
        .map_or(200, |a| a.parse().expect("a count"));
    let start = std::time::Instant::now();
    for _ in 0..n {
        std::hint::black_box(identify(&t, &y, w, &o).unwrap());
    }
    println!(
        "iterations {} per identify {:?}",
        id.iterations,
        start.elapsed() / n.max(1)
    );
}
