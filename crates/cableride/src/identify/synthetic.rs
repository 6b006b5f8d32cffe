//! Seeded synthetic records: a small deterministic generator (xoshiro256**, seeded through
//! SplitMix64; Blackman & Vigna 2018), damped-mode records with noise, offset and drift, and
//! what an IMU would log on a simulated ride.

use super::{DampedMode, Sensor, model};

/// xoshiro256** pseudo-random generator: reproducible from its seed on every platform.
#[derive(Debug, Clone)]
pub struct Rng {
    s: [u64; 4],
    spare: Option<f64>,
}

impl Rng {
    /// A generator whose state is four SplitMix64 outputs of `seed`.
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_add(0x9E3779B97F4A7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
            z ^ (z >> 31)
        };
        Self {
            s: [next(), next(), next(), next()],
            spare: None,
        }
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1) (53 random bits).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi).
    pub fn uniform_in(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Standard normal (Marsaglia's polar method).
    pub fn normal(&mut self) -> f64 {
        if let Some(v) = self.spare.take() {
            return v;
        }
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let k = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v * k);
                return u * k;
            }
        }
    }
}

/// A synthetic damped-mode record.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticRecord {
    /// The modes (angle unit).
    pub modes: Vec<DampedMode>,
    /// What the signal measures.
    pub sensor: Sensor,
    /// Length, s.
    pub duration_s: f64,
    /// Sampling rate, Hz.
    pub sample_rate_hz: f64,
    /// Each sample time is moved by up to ± this fraction of the interval (0 for uniform).
    pub jitter: f64,
    /// White-noise standard deviation (signal unit).
    pub noise_std: f64,
    /// Offset (signal unit).
    pub offset: f64,
    /// Drift (signal unit per s).
    pub drift: f64,
    /// Seed of the noise and the jitter.
    pub seed: u64,
}

impl SyntheticRecord {
    /// (times s, values): the modes through the sensor plus offset, drift and noise.
    pub fn generate(&self) -> (Vec<f64>, Vec<f64>) {
        let mut rng = Rng::new(self.seed);
        let n = (self.duration_s * self.sample_rate_hz).round() as usize + 1;
        let dt = 1.0 / self.sample_rate_hz;
        let time: Vec<f64> = (0..n)
            .map(|i| {
                let j = if i == 0 || self.jitter == 0.0 {
                    0.0
                } else {
                    rng.uniform_in(-self.jitter, self.jitter)
                };
                (i as f64 + j) * dt
            })
            .collect();
        let mut p: Vec<f64> = self.modes.iter().flat_map(DampedMode::parameters).collect();
        p.extend_from_slice(&[self.offset, self.drift]);
        let mut values = vec![0.0; n];
        model::evaluate(self.sensor, &p, &time, &mut values, None);
        for v in &mut values {
            *v += self.noise_std * rng.normal();
        }
        (time, values)
    }
}

/// What an IMU logs: the angle and the rate with white noise, a bias and a drift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImuNoise {
    /// Angle noise standard deviation, rad.
    pub angle_noise_rad: f64,
    /// Rate noise standard deviation, rad/s.
    pub rate_noise_rad_per_s: f64,
    /// Angle bias, rad.
    pub angle_bias_rad: f64,
    /// Angle drift, rad/s.
    pub angle_drift_rad_per_s: f64,
    /// Rate bias (gyro offset), rad/s.
    pub rate_bias_rad_per_s: f64,
    /// Seed.
    pub seed: u64,
}

/// The noisy (angle rad, rate rad/s) an IMU would log for the exact `time_s`, `angle_rad` and
/// `rate_rad_per_s` of a simulation.
pub fn imu_record(
    time_s: &[f64],
    angle_rad: &[f64],
    rate_rad_per_s: &[f64],
    noise: &ImuNoise,
) -> (Vec<f64>, Vec<f64>) {
    let mut rng = Rng::new(noise.seed);
    let t0 = time_s.first().copied().unwrap_or(0.0);
    let mut angle = Vec::with_capacity(time_s.len());
    let mut rate = Vec::with_capacity(time_s.len());
    for ((t, a), r) in time_s.iter().zip(angle_rad).zip(rate_rad_per_s) {
        angle.push(
            a + noise.angle_bias_rad
                + noise.angle_drift_rad_per_s * (t - t0)
                + noise.angle_noise_rad * rng.normal(),
        );
        rate.push(r + noise.rate_bias_rad_per_s + noise.rate_noise_rad_per_s * rng.normal());
    }
    (angle, rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference output of xoshiro256** for the state [1, 2, 3, 4] (the authors' reference
    /// implementation gives 11520, 0, 1509978240, 1215971899390074240 as its first outputs).
    #[test]
    fn xoshiro_matches_reference_sequence() {
        let mut r = Rng {
            s: [1, 2, 3, 4],
            spare: None,
        };
        let got: Vec<u64> = (0..4).map(|_| r.next_u64()).collect();
        assert_eq!(got, [11520, 0, 1509978240, 1215971899390074240]);
    }

    /// Uniformity: χ² over 20 bins of 100 000 draws stays below the 99.9 % quantile of χ²₁₉
    /// (43.8); normals: mean within 4 standard errors of 0, variance within 2 %.
    #[test]
    fn uniform_and_normal_statistics() {
        let mut r = Rng::new(42);
        let n = 100_000_u32;
        let mut bins = [0usize; 20];
        for _ in 0..n {
            bins[(r.uniform() * 20.0) as usize] += 1;
        }
        let expected = f64::from(n) / 20.0;
        let chi2: f64 = bins
            .iter()
            .map(|&b| (b as f64 - expected).powi(2) / expected)
            .sum();
        assert!(chi2 < 43.8, "χ² = {chi2}");
        let x: Vec<f64> = (0..n).map(|_| r.normal()).collect();
        let mean = x.iter().sum::<f64>() / f64::from(n);
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / f64::from(n);
        assert!(mean.abs() < 4.0 / f64::from(n).sqrt(), "{mean}");
        assert!((var - 1.0).abs() < 0.02, "{var}");
    }

    /// The angle model against the closed form A e^{−ζωt} cos(ω_d t + φ) + c + d t, and the
    /// rate model against its derivative written out by hand (1e-12).
    #[test]
    fn synthetic_record_matches_closed_form() {
        let mode = DampedMode {
            frequency_hz: 0.47,
            damping_ratio: 0.03,
            amplitude: 2.0,
            phase_rad: 0.7,
        };
        let mut spec = SyntheticRecord {
            modes: vec![mode],
            sensor: Sensor::Angle,
            duration_s: 5.0,
            sample_rate_hz: 10.0,
            jitter: 0.0,
            noise_std: 0.0,
            offset: 0.3,
            drift: 0.01,
            seed: 1,
        };
        let w = 2.0 * core::f64::consts::PI * 0.47;
        let (z, wd) = (0.03, w * (1.0f64 - 0.0009).sqrt());
        let (t, y) = spec.generate();
        for (t, y) in t.iter().zip(&y) {
            let e = 2.0 * (-z * w * t).exp();
            let want = e * (wd * t + 0.7).cos() + 0.3 + 0.01 * t;
            assert!((y - want).abs() < 1e-12);
        }
        spec.sensor = Sensor::Rate;
        let (t, y) = spec.generate();
        for (t, y) in t.iter().zip(&y) {
            let e = 2.0 * (-z * w * t).exp();
            let want =
                -z * w * e * (wd * t + 0.7).cos() - wd * e * (wd * t + 0.7).sin() + 0.3 + 0.01 * t;
            assert!((y - want).abs() < 1e-12);
        }
    }
}
