//! Generates the Table 7 planning table of docs/planning.md: optimum vs the best candidate
//! over distances 1–5 m and bands ±0 %, ±10 %, ±20 % around the robot's 0.4747 Hz, each
//! command checked on the nonlinear ride. Prints Markdown.
//!
//! `cargo run --release -p cableride --example plan_table [-- TOLERANCE_DEG]` (default 0.5°).

use cableride::plan::{PlanOptions, ResidualTolerance, study};
use cableride::scenario::Scenario;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let tolerance = match std::env::args().nth(1) {
        Some(t) => t.parse::<f64>()?,
        None => 0.5,
    };
    let started = std::time::Instant::now();
    let rows = study(
        &Scenario::default(),
        &[1.0, 2.0, 3.0, 4.0, 5.0],
        &[0.0, 0.1, 0.2],
        ResidualTolerance::Degrees(tolerance),
        PlanOptions::default(),
    )?;
    let elapsed = started.elapsed();
    println!(
        "Tolerance {tolerance}° residual over the band; 0.3 m/s, 1 m/s², Table 7 robot and cable, \
         ride ending at the far support; nonlinear residual of the robot scaled to the band \
         centre (here the robot's own 0.4747 Hz).\n"
    );
    println!(
        "| distance (m) | band | lower bound (s) | optimum (s) | optimum linear worst (°) | optimum nonlinear (°) | best candidate | its duration (s) | its linear worst (°) | its nonlinear (°) | time saved |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for r in &rows {
        let (name, d, lin, nl) =
            r.best_candidate
                .clone()
                .unwrap_or(("none".into(), f64::NAN, f64::NAN, f64::NAN));
        let optimum = match &r.optimum_from_candidate {
            Some(c) => format!("{:.3} (= {c})", r.optimum_duration_s),
            None => format!("{:.3}", r.optimum_duration_s),
        };
        println!(
            "| {} | ±{:.0} % | {:.3} | {} | {:.4} | {:.4} | {} | {:.3} | {:.4} | {:.4} | {:.1} % |",
            r.distance_m,
            r.half_width * 100.0,
            r.lower_bound_s,
            optimum,
            r.optimum_linear_rad.to_degrees(),
            r.optimum_nonlinear_rad.to_degrees(),
            name,
            d,
            lin.to_degrees(),
            nl.to_degrees(),
            100.0 * (d - r.optimum_duration_s) / d
        );
    }
    eprintln!("{} plans in {elapsed:?}", rows.len());
    Ok(())
}
