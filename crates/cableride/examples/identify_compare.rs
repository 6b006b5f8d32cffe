//! Writes the records of the SciPy comparison (bench/identify_scipy.py) and our estimates of
//! them: `cargo run --release -p cableride --example identify_compare -- DIR [RECORDS]`.
//! DIR gets record_NNN.csv (time_s, theta_deg), truth.json and ours.json (estimates, 95 %
//! intervals, CRB at the truth, and the time per identification).

use cableride::identify::synthetic::{Rng, SyntheticRecord};
use cableride::identify::{DampedMode, IdentifyOptions, Sensor, cramer_rao_bound, identify};
use std::fmt::Write as _;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().ok_or("usage: identify_compare DIR [RECORDS]")?);
    let records: usize = args.next().map_or(Ok(200), |s| s.parse())?;
    std::fs::create_dir_all(&dir)?;
    let mut rng = Rng::new(2027);
    let (mut truth, mut ours) = (Vec::new(), Vec::new());
    for i in 0..records {
        let mode = DampedMode {
            frequency_hz: 0.47,
            damping_ratio: rng.uniform_in(0.01, 0.05),
            amplitude: 2.0,
            phase_rad: rng.uniform_in(-core::f64::consts::PI, core::f64::consts::PI),
        };
        let noise = 2.0 * rng.uniform_in(0.01, 0.10);
        let spec = SyntheticRecord {
            modes: vec![mode],
            sensor: Sensor::Angle,
            duration_s: rng.uniform_in(10.0, 20.0),
            sample_rate_hz: rng.uniform_in(50.0, 200.0),
            jitter: 0.0,
            noise_std: noise,
            offset: 2.0 * rng.uniform_in(-0.5, 0.5),
            drift: 2.0 * rng.uniform_in(-0.02, 0.02),
            seed: 5000 + i as u64,
        };
        let (t, y) = spec.generate();
        let mut csv = String::from("time_s,theta_deg\n");
        for (a, b) in t.iter().zip(&y) {
            writeln!(csv, "{a:.17e},{b:.17e}")?;
        }
        std::fs::write(dir.join(format!("record_{i:03}.csv")), csv)?;
        let crb = cramer_rao_bound(Sensor::Angle, &[mode], &t, noise).ok_or("singular")?[0];
        let window = [t[0], t[t.len() - 1]];
        let options = IdentifyOptions::default();
        let repeats = 20;
        let start = std::time::Instant::now();
        let mut id = identify(&t, &y, window, &options)?;
        for _ in 1..repeats {
            id = identify(&t, &y, window, &options)?;
        }
        let seconds = start.elapsed().as_secs_f64() / f64::from(repeats);
        let m = id.primary();
        truth.push(format!(
            "{{\"frequency_hz\": {}, \"damping_ratio\": {}, \"noise_std\": {noise}, \"crb\": [{}, {}], \"samples\": {}}}",
            mode.frequency_hz, mode.damping_ratio, crb[0], crb[1], t.len()
        ));
        ours.push(format!(
            "{{\"frequency_hz\": {}, \"damping_ratio\": {}, \"frequency_hz_ci95\": [{}, {}], \"damping_ratio_ci95\": [{}, {}], \"seconds\": {seconds}}}",
            m.frequency_hz, m.damping_ratio, m.frequency_hz_ci95[0], m.frequency_hz_ci95[1],
            m.damping_ratio_ci95[0], m.damping_ratio_ci95[1]
        ));
    }
    std::fs::write(dir.join("truth.json"), format!("[{}]\n", truth.join(",\n")))?;
    std::fs::write(dir.join("ours.json"), format!("[{}]\n", ours.join(",\n")))?;
    Ok(())
}
