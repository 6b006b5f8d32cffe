//! Property tests over random valid modes and commands: Σ A = 1, no negative times, shaped
//! commands end at the same position and at rest, streaming equals batch.

use cableride_shaping::{
    Command, Mode, Shaper, ShaperKind, ShapingError, StreamingShaper, shape_samples,
};
use proptest::prelude::*;

fn kind() -> impl Strategy<Value = ShaperKind> {
    prop::sample::select(ShaperKind::ALL.to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn shapers_are_valid(f in 0.05f64..20.0, z in 0.0f64..0.15, v in 0.01f64..0.2, k in kind()) {
        let mode = Mode::new(f, z).unwrap();
        let s = match Shaper::design(k, mode, v) {
            Ok(s) => s,
            // The exact multi-hump EI designs end where two impulses merge (at V_tol = 5 % near
            // ζ = 0.45 for EI2 and 0.28 for EI3, lower for a larger V_tol): there the contract
            // is a named DesignFailed, which `ei3_outside_its_domain_is_a_named_error` pins.
            Err(ShapingError::DesignFailed { .. }) if matches!(k, ShaperKind::Ei2 | ShaperKind::Ei3) => {
                return Ok(());
            }
            Err(e) => return Err(TestCaseError::fail(format!("{k:?} at f = {f}, ζ = {z}, V = {v}: {e}"))),
        };
        let sum: f64 = s.impulses().iter().map(|i| i.amplitude).sum();
        prop_assert!((sum - 1.0).abs() < 1e-12);
        prop_assert!(s.impulses()[0].time_s == 0.0);
        prop_assert!(s.impulses().iter().all(|i| i.time_s >= 0.0 && i.time_s.is_finite()));
        prop_assert!(s.impulses().windows(2).all(|w| w[1].time_s > w[0].time_s));
        // Re-validating through the public constructor accepts it.
        prop_assert!(Shaper::from_impulses(s.impulses().to_vec()).is_ok());
    }

    #[test]
    fn shaped_moves_keep_their_end_point(
        d in 0.01f64..10.0, vmax in 0.05f64..2.0, amax in 0.1f64..5.0,
        f in 0.1f64..5.0, z in 0.0f64..0.15, k in kind(),
    ) {
        let cmd = Command::bang_coast_bang(d, vmax, amax).unwrap();
        let s = Shaper::design(k, Mode::new(f, z).unwrap(), 0.05).unwrap();
        let shaped = cmd.shaped(&s);
        let end = shaped.end_time();
        prop_assert!((end - (cmd.end_time() + s.duration())).abs() < 1e-9);
        prop_assert!((shaped.position(end) - d).abs() < 1e-9 * (1.0 + d));
        prop_assert!(shaped.velocity(end).abs() < 1e-9);
        prop_assert!(shaped.acceleration(end + 1.0).abs() < 1e-9);
        prop_assert!(shaped.steps().iter().all(|st| st.time_s >= 0.0));
    }

    #[test]
    fn streaming_matches_batch(f in 0.2f64..5.0, z in 0.0f64..0.15, dt in 0.001f64..0.05, k in kind(),
                               xs in prop::collection::vec(-10.0f64..10.0, 1..300)) {
        let s = Shaper::design(k, Mode::new(f, z).unwrap(), 0.05).unwrap();
        let batch = shape_samples(&s, dt, &xs).unwrap();
        let mut filter = StreamingShaper::new(&s, dt, xs[0]).unwrap();
        for (x, b) in xs.iter().zip(&batch) {
            prop_assert_eq!(filter.process(*x), *b);
        }
        // A constant signal passes unchanged (Σ taps = 1).
        let c = shape_samples(&s, dt, &[2.5; 50]).unwrap();
        prop_assert!(c.iter().all(|v| (v - 2.5).abs() < 1e-12));
    }

    #[test]
    fn bad_modes_are_rejected(
        f in prop_oneof![prop::num::f64::ANY, 1e-7f64..2e6],
        z in prop_oneof![prop::num::f64::ANY, -0.5f64..1.5],
    ) {
        let ok = (1e-6..=1e6).contains(&f) && z.is_finite() && (0.0..1.0).contains(&z);
        prop_assert_eq!(Mode::new(f, z).is_ok(), ok);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    #[test]
    fn si_meets_its_tolerance_or_says_why(
        centre in 0.2f64..5.0, half in 0.01f64..0.3, z in 0.0f64..0.15, v in 0.02f64..0.15,
    ) {
        let (lo, hi) = (centre * (1.0 - half), centre * (1.0 + half));
        match Shaper::si(lo, hi, z, v) {
            Ok(s) => {
                let sum: f64 = s.impulses().iter().map(|i| i.amplitude).sum();
                prop_assert!((sum - 1.0).abs() < 1e-12);
                prop_assert!(s.impulses().iter().all(|i| i.amplitude >= 0.0 && i.time_s >= 0.0));
                for k in 0..=2000 {
                    let f = lo + (hi - lo) * f64::from(k) / 2000.0;
                    let r = s.residual_vibration(Mode::new(f, z).unwrap());
                    prop_assert!(r <= v * (1.0 + 1e-9), "f = {} V = {}", f, r);
                }
            }
            Err(e) => prop_assert!(
                matches!(e, cableride_shaping::ShapingError::DesignFailed { .. }),
                "{}", e
            ),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn streaming_chunks_and_single_samples_mix(
        f in 0.3f64..3.0, dt in 0.002f64..0.05, k in kind(),
        blocks in prop::collection::vec(0usize..900, 1..12),
        seed in 0u64..1000,
    ) {
        // Several thousand samples cross the filter's internal chunk boundary (1024) many
        // times; any mix of `process` and `process_block` calls must equal the batch result
        // bit for bit.
        let s = Shaper::design(k, Mode::new(f, 0.05).unwrap(), 0.05).unwrap();
        let n = 4000;
        let mut state = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        let xs: Vec<f64> = (0..n)
            .map(|_| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let batch = shape_samples(&s, dt, &xs).unwrap();
        let mut filter = StreamingShaper::new(&s, dt, xs[0]).unwrap();
        let mut out = vec![0.0; n];
        let mut at = 0;
        let mut b = 0;
        while at < n {
            let len = blocks[b % blocks.len()].min(n - at);
            b += 1;
            if len == 0 {
                out[at] = filter.process(xs[at]);
                at += 1;
            } else {
                filter.process_block(&xs[at..at + len], &mut out[at..at + len]);
                at += len;
            }
        }
        prop_assert_eq!(out, batch);
    }
}

/// Found by the property test above (f = 0.05 Hz, ζ = 0.149, V_tol = 0.178): the exact EI3
/// design does not exist there, and the answer is a named error, not a panic or a bad shaper.
#[test]
fn ei3_outside_its_domain_is_a_named_error() {
    let mode = Mode::new(0.05, 0.149).unwrap();
    let err = Shaper::design(ShaperKind::Ei3, mode, 0.178).unwrap_err();
    assert!(
        matches!(err, ShapingError::DesignFailed { shaper: "ei3", .. }),
        "{err:?}"
    );
    // Inside the domain (smaller damping) the same design exists.
    assert!(Shaper::design(ShaperKind::Ei3, Mode::new(0.05, 0.1).unwrap(), 0.178).is_ok());
}
