//! Rust side of the SciPy/Octave comparison (`bench/compare/run.sh`, README there).
//!
//! Prints one machine-readable line per measurement, `RESULT key=value ...`, parsed by
//! `bench/compare/report.py`. Times are in seconds, best of `reps` repetitions: `time_s` is
//! wall clock, `cpu_s` the on-CPU time (of this thread for the single-threaded cases, from
//! `/proc/thread-self/schedstat`; of the whole process for the sweep, from `/proc/self/stat`),
//! which is what a shared, overloaded machine distorts least.
//!
//! ```text
//! cargo run --release -p cableride --example compare_timing -- ride [reps] [tol ...]
//! cargo run --release -p cableride --example compare_timing -- sweep THREADS [reps] [CSV]
//! cargo run --release -p cableride --example compare_timing -- stepping [reps]
//! ```
//!
//! - `ride`: the default scenario (thesis Table 7, 3 m at 0.3 m/s and 1 m/s² ending at the far
//!   support's clamp, the scenario's default integrator, DOP853 at rtol = atol = 1e-9), unshaped
//!   and ZV-shaped, one
//!   `simulate_ride` per repetition of a batch; each extra `tol` repeats it at
//!   rtol = atol = tol (the line with `default=true` is the scenario's own setting).
//! - `sweep`: the Fig. 65 grid (`command.distance` 2–3.5 m step 0.01 × `command.max_velocity`
//!   0.3–0.6 m/s step 0.01, unshaped + ZV: 151 × 31 points, 9 362 rides) through the sweep
//!   engine (`Sweep` + `RideSweep`, the same path as `cableride sweep` without the journal)
//!   on a rayon pool of THREADS threads. With CSV, writes every residual there.
//! - `stepping`: the thesis's ch. II stepping algorithm (Fig. 24, 1 mm bodies, each propagated
//!   exactly) for the Table 1 conductor and a 90 kg load at 0.38 m/s over the last 3.5 m
//!   before the right support, stopping 1 cm short of it (the model's stiffness is infinite
//!   at the support).

use cableride::STANDARD_GRAVITY;
use cableride::cable::conductor::{MovingLoad, preset};
use cableride::cable::two_spring::{SteppingOptions, StiffnessModel, TwoSpringModel};
use cableride::robot::simulate_ride;
use cableride::scenario::{RideSweep, Scenario};
use cableride::sweep::{Axis, AxisValue, Sweep};
use std::hint::black_box;
use std::io::Write;
use std::time::Instant;

/// Ride length of the stepping comparison, m.
const STEPPING_DISTANCE: f64 = 3.5;
/// Where the stepping ride stops before the right support, m.
const STEPPING_GAP: f64 = 0.01;
/// Load speed of the stepping comparison, m/s (thesis Fig. 28's middle speed).
const STEPPING_SPEED: f64 = 0.38;

/// On-CPU time of the calling thread, s (NaN where /proc is unavailable).
fn thread_cpu_s() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

/// User + system CPU time of the whole process (all threads), s, at the kernel's 100 Hz tick
/// (NaN where /proc is unavailable).
fn process_cpu_s() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| fields.get(i).and_then(|f| f.parse::<f64>().ok());
    match (ticks(11), ticks(12)) {
        (Some(u), Some(s)) => (u + s) / 100.0,
        _ => f64::NAN,
    }
}

/// Best wall time and best CPU time (s, by `cpu`) over `reps` runs, and the last output.
fn best_of<T>(reps: usize, cpu: fn() -> f64, mut run: impl FnMut() -> T) -> (f64, f64, T) {
    let (mut best, mut best_cpu) = (f64::INFINITY, f64::INFINITY);
    let mut last = None;
    for _ in 0..reps.max(1) {
        let c0 = cpu();
        let start = Instant::now();
        let out = run();
        best = best.min(start.elapsed().as_secs_f64());
        best_cpu = best_cpu.min(cpu() - c0);
        last = Some(out);
    }
    (best, best_cpu, last.expect("at least one repetition"))
}

fn arg<T: std::str::FromStr>(args: &[String], i: usize, default: T) -> T {
    args.get(i).and_then(|s| s.parse().ok()).unwrap_or(default)
}

fn ride(reps: usize, tolerances: &[f64]) {
    let resolved = Scenario::default()
        .resolve()
        .expect("default scenario resolves");
    let (_, zv) = resolved
        .shaper
        .clone()
        .expect("default scenario has a ZV shaper");
    let rides = [
        (
            "none",
            resolved
                .ride(resolved.command.clone())
                .expect("the ride is valid"),
        ),
        (
            "zv",
            resolved
                .ride(resolved.command.shaped(&zv))
                .expect("the ride is valid"),
        ),
    ];
    // The scenario's default tolerance first, then any others asked for (rtol = atol).
    let default_tolerance = resolved.options.ode.relative_tolerance;
    let mut all = vec![(default_tolerance, resolved.options.ode.absolute_tolerance)];
    all.extend(tolerances.iter().map(|&t| (t, t)));
    for (rtol, atol) in all {
        let mut options = resolved.options;
        options.ode.relative_tolerance = rtol;
        options.ode.absolute_tolerance = atol;
        let method = match options.ode.method {
            cableride::ode::Method::DormandPrince54 => "dp54",
            cableride::ode::Method::DormandPrince54Fixed => "dp54-fixed",
            cableride::ode::Method::Rk4 => "rk4",
            cableride::ode::Method::Dop853 => "dop853",
        };
        for (name, ride) in &rides {
            // Batches long enough (~0.2 s) that the CPU clock's 4 ms accounting granularity
            // stays below 2 %.
            let batch = 5000;
            let (best, cpu, out) = best_of(reps, thread_cpu_s, || {
                let mut out = None;
                for _ in 0..batch {
                    out = Some(simulate_ride(black_box(ride), &options).expect("ride runs"));
                }
                out.expect("batch is not empty")
            });
            println!(
                "RESULT kind=ride side=rust shaper={name} method={method} rtol={rtol:e} atol={atol:e} \
                 default={} time_s={:e} cpu_s={:e} reps={reps} residual_rad={:.17e} \
                 rhs_evaluations={} accepted_steps={} intervals={}",
                rtol == default_tolerance,
                best / f64::from(batch),
                cpu / f64::from(batch),
                out.metrics.residual_amplitude,
                out.statistics.rhs_evaluations,
                out.statistics.accepted_steps,
                out.statistics.intervals,
            );
        }
    }
}

fn sweep(threads: usize, reps: usize, csv: Option<&str>) {
    let axes = vec![
        Axis::range_step("command.distance", 2.0, 3.5, 0.01).expect("valid axis"),
        Axis::range_step("command.max_velocity", 0.3, 0.6, 0.01).expect("valid axis"),
    ];
    let sweep = Sweep::new(&RideSweep, Scenario::default(), axes).expect("valid sweep");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    let (best, cpu, results) = best_of(reps, process_cpu_s, || {
        pool.install(|| sweep.run(&RideSweep, 0..sweep.len(), |_| false, |_| {}))
    });
    let mut rides = 0;
    let mut failed = 0;
    let mut out = csv.map(|p| std::io::BufWriter::new(std::fs::File::create(p).expect("csv")));
    if let Some(w) = out.as_mut() {
        writeln!(
            w,
            "distance_m,max_velocity_m_per_s,shaper,residual_amplitude_deg"
        )
        .unwrap();
    }
    for r in &results {
        match &r.outcome {
            Ok(records) => rides += records.len(),
            Err(_) => failed += 1,
        }
        let num = |v: &AxisValue| match v {
            AxisValue::Number(x) => *x,
            AxisValue::Text(_) => f64::NAN,
        };
        if let Some(w) = out.as_mut() {
            for row in r.outcome.as_deref().unwrap_or_default() {
                let shaper = row.shaper.map_or("none", |k| k.name());
                let res = row.residual_amplitude.to_degrees();
                writeln!(
                    w,
                    "{:?},{:?},{shaper},{res:.17e}",
                    num(&r.axis_values[0]),
                    num(&r.axis_values[1])
                )
                .unwrap();
            }
        }
    }
    println!(
        "RESULT kind=sweep side=rust threads={threads} points={} rides={rides} failed={failed} \
         time_s={best:e} cpu_s={cpu:e} reps={reps}",
        results.len()
    );
}

fn stepping(reps: usize) {
    let table1 = preset("table1").expect("table1 preset");
    let model = TwoSpringModel::new(&table1.conductor, &table1.load, StiffnessModel::AsPublished)
        .expect("Table 1 model");
    let span = table1.conductor.span;
    let load = MovingLoad {
        mass: table1.load.mass,
        speed: STEPPING_SPEED,
        start_x: span - STEPPING_DISTANCE - STEPPING_GAP,
        distance: STEPPING_DISTANCE,
        gravity: STANDARD_GRAVITY,
    };
    let options = SteppingOptions::default();
    let batch = 100;
    let (best, cpu, out) = best_of(reps, thread_cpu_s, || {
        let mut out = None;
        for _ in 0..batch {
            out = Some(
                model
                    .response_stepped(black_box(&load), options)
                    .expect("stepping ride runs"),
            );
        }
        out.expect("batch is not empty")
    });
    let n = out.trajectory.deflection_down.len();
    println!(
        "RESULT kind=stepping side=rust bodies={} step_m={} time_s={:e} cpu_s={:e} reps={reps} \
         final_deflection_m={:.17e} final_velocity_m_per_s={:.17e} residual_m={:.17e} \
         start_x_m={:?} speed_m_per_s={STEPPING_SPEED}",
        n - 1,
        options.step,
        best / f64::from(batch),
        cpu / f64::from(batch),
        out.trajectory.deflection_down[n - 1],
        out.velocity_down[n - 1],
        out.residual_amplitude,
        load.start_x,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("ride") => {
            let extra: Vec<f64> = args.iter().skip(3).filter_map(|a| a.parse().ok()).collect();
            ride(arg(&args, 2, 5), &extra);
        }
        Some("sweep") => sweep(
            arg(&args, 2, 1),
            arg(&args, 3, 3),
            args.get(4).map(|s| &**s),
        ),
        Some("stepping") => stepping(arg(&args, 2, 5)),
        _ => {
            eprintln!(
                "usage: compare_timing ride [reps] | sweep THREADS [reps] [CSV] | stepping [reps]"
            );
            std::process::exit(2);
        }
    }
}
