//! One plan for the Table 7 robot, printed (a quick look at the planner; the docs table is
//! `plan_table`). Usage: `cargo run --release -p cableride --example plan_one -- [DISTANCE]
//! [HALF_WIDTH] [TOLERANCE_DEG]` (defaults 3 m, 0.1, 0.5°).

use cableride::plan::{
    ConstantBand, MoveLimits, OptimumSource, PlanOptions, PlanRequest, ResidualTolerance,
    plan_for_scenario,
};
use cableride::scenario::Scenario;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse::<f64>())
        .collect::<Result<_, _>>()?;
    let distance = args.first().copied().unwrap_or(3.0);
    let half_width = args.get(1).copied().unwrap_or(0.1);
    let tolerance = args.get(2).copied().unwrap_or(0.5);
    let mut scenario = Scenario::default();
    scenario.set_number("command.distance", distance)?;
    let resolved = scenario.resolve()?;
    let f = resolved.robot.natural_frequency_hz(resolved.robot.l_act);
    let band = ConstantBand::relative(f, half_width)?;
    let request = PlanRequest {
        limits: MoveLimits {
            distance,
            max_velocity: 0.3,
            max_acceleration: 1.0,
            max_jerk: None,
        },
        band: &band,
        damping: 0.0,
        tolerance: ResidualTolerance::Degrees(tolerance),
        options: PlanOptions::default(),
        verify: true,
    };
    let t0 = std::time::Instant::now();
    let p = plan_for_scenario(&resolved, &request)?;
    let elapsed = t0.elapsed();
    println!(
        "{distance} m, band {:.4}–{:.4} Hz, tolerance {tolerance}°: {elapsed:?}, source {:?}, lower bound {:.4} s",
        band.low_hz(),
        band.high_hz(),
        p.plan.source,
        p.plan.lower_bound_s
    );
    let nl = |c: Option<&cableride::plan::NonlinearCheck>| {
        c.map_or(f64::NAN, |c| c.residual_rad.to_degrees())
    };
    println!(
        "{:<12} {:>10} {:>14} {:>14} {:>6} {:>6}",
        "name", "duration", "worst_lin_deg", "nonlin_deg", "limits", "meets"
    );
    let rows = std::iter::once((&p.plan.optimum, p.optimum_check.as_ref())).chain(
        p.plan
            .candidates
            .iter()
            .zip(p.candidate_checks.iter().map(Option::as_ref)),
    );
    for (m, c) in rows {
        println!(
            "{:<12} {:>10.4} {:>14.6} {:>14.6} {:>6} {:>6}",
            m.name,
            m.duration_s,
            m.worst_residual_rad.to_degrees(),
            nl(c),
            m.within_limits,
            m.meets_tolerance
        );
    }
    if let OptimumSource::Grid { intervals, solves } = p.plan.source {
        println!("grid: {intervals} intervals, {solves} solves");
    }
    Ok(())
}
