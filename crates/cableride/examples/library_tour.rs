//! A tour of the library, without the CLI: a two spring-mass response, a beam response, a
//! lumped-mass crossing, a rocking ride and a `cable study`-style comparison, each with its
//! headline numbers.
//!
//! ```text
//! cargo run --release -p cableride --example library_tour
//! ```

use cableride::cable::case::{Case, CaseOverrides};
use cableride::cable::lumped::CrossingSettings;
use cableride::cable::response::{ResponseDetails, ResponseModel, ResponseOptions, respond};
use cableride::cable::study::{ReferenceStudySpec, SweepGrid, compare_sweep, reference_study};
use cableride::reference;
use cableride::scenario::{Scenario, simulate};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // 1. Two spring-mass model, thesis Table 1 (137 m, 2.5 m sag, 90 kg at 0.3 m/s): the whole
    //    span, ending one 1 mm step before the right support.
    let table1 = Case::from_preset("table1", &CaseOverrides::default())?;
    let two = respond(
        ResponseModel::TwoSpring,
        &table1,
        &ResponseOptions::default(),
    )?;
    let ResponseDetails::TwoSpring(d) = &two.details else {
        unreachable!("the two spring-mass model reports two spring-mass details")
    };
    println!(
        "two spring-mass (Table 1, {} m/s): max deflection under the load {:.4} m, residual \
         {:.3e} m, mid-span frequency {:.3} Hz, {} steps",
        table1.load.speed,
        two.trajectory.max_deflection_down(),
        two.residual_amplitude,
        d.midspan_frequency_hz,
        d.segments
    );

    // 2. Beam model, thesis Table 4 (131 m rod, r = 0.05 m), 50 modes.
    let table4 = Case::from_preset("table4", &CaseOverrides::default())?;
    let beam = respond(ResponseModel::Beam, &table4, &ResponseOptions::default())?;
    println!(
        "beam (Table 4, 50 modes): max deflection under the load {:.4} m, f1 = {:.4} Hz, \
         residual {:.3e} m",
        beam.trajectory.max_deflection_down(),
        beam.fundamental_frequency_hz(),
        beam.residual_amplitude
    );

    // 3. Lumped-mass cable (40 segments), the robot riding 20 m up to mid-span of the Table 1
    //    cable at 0.43 m/s with 1 % damping, then 5 s of residual vibration.
    let near_support = Case::from_preset(
        "table1",
        &CaseOverrides {
            speed: Some(0.43),
            start_x: Some(0.5 * reference::TABLE1_SPAN - 20.0),
            distance: Some(20.0),
            damping_ratio: Some(0.01),
            ..CaseOverrides::default()
        },
    )?;
    let lumped_options = ResponseOptions {
        lumped: CrossingSettings {
            segments: 40,
            max_step: 0.02,
            settle_time: 5.0,
            snapshot_interval: None,
        },
        ..ResponseOptions::default()
    };
    let lumped = respond(ResponseModel::LumpedMass, &near_support, &lumped_options)?;
    println!(
        "lumped mass (40 segments, 20 m to mid-span): max deflection under the load {:.4} m, \
         f1 = {:.4} Hz, residual {:.3e} m",
        lumped.trajectory.max_deflection_down(),
        lumped.fundamental_frequency_hz(),
        lumped.residual_amplitude
    );

    // 4. Rocking ride: thesis Table 7 (3 m at 0.3 m/s, 1 m/s²), unshaped and ZV-shaped.
    let ride = simulate(&Scenario::default())?;
    println!(
        "rocking ride (Table 7): f = {:.4} Hz; residual {:.3e} rad unshaped, {:.3e} rad shaped",
        ride.natural_frequency_hz,
        ride.runs[0].metrics.residual_amplitude,
        ride.runs[1].metrics.residual_amplitude
    );

    // 5. A `cable compare`-style sweep (beam vs two spring-mass at the Table 5 speeds) and a
    //    small `cable study` (Table 1 rod on Table 2 set 1, lumped mass with 40 segments).
    let rows = compare_sweep(
        &table4,
        ResponseModel::Beam,
        ResponseModel::TwoSpring,
        &ResponseOptions::default(),
        2001,
        &SweepGrid {
            speeds: reference::TABLE5_SPEEDS.to_vec(),
            ..SweepGrid::default()
        },
    )?;
    for r in &rows {
        println!(
            "compare beam vs two spring-mass at {} m/s: RMSE {:.4e} m ({:.4} % of the span, eq. 20)",
            r.row.speed, r.row.rmse, r.row.rmse_over_span_percent_as_published
        );
    }
    let study = reference_study(&ReferenceStudySpec {
        conductors: vec!["table1".into()],
        sets: vec![1],
        segments: 40,
        ..ReferenceStudySpec::default()
    })?;
    for r in &study {
        println!(
            "study {} on {} m: static mid-span exact {:.4} m vs two spring-mass {:.4} m; \
             RMSE against the lumped mass {:.4e} m ({:.2} of its peak)",
            r.conductor,
            r.span,
            r.static_exact_midspan,
            r.static_published_midspan,
            r.rmse_published,
            r.rmse_published_over_lumped_peak()
        );
    }
    Ok(())
}
