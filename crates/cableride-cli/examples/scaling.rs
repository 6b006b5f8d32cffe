//! Scaling measurements for docs/performance.md: sweep time against the number of points and
//! the thread count (1 vs 2), and the lumped-mass cable's crossing time against its number of
//! segments.
//!
//! `cargo run --release -p cableride-cli --example scaling -- [OUT_DIR]` (default `docs/img`):
//! writes `scaling-sweep.{csv,png,svg}` and `scaling-lumped.{csv,png,svg}` and prints both
//! tables. Sweep times are the best of 3 runs (wall clock) of the library's sweep engine on the
//! default ride scenario over `command.distance` (unshaped and ZV: two rides per point);
//! lumped-mass times are one crossing of the 137 m Table 1 span by the 90 kg robot at
//! 0.43 m/s (best of 2, one thread).

use cableride::cable::lumped::{LoadMotion, LumpedCable, SimulationSettings};
use cableride::cable::{CableProperties, ElasticCatenary};
use cableride::scenario::{RideSweep, Scenario};
use cableride::sweep::{Axis, Sweep};
use cableride_cli::output::plot::{LinePlot, Series};
use cableride_cli::output::table::Table;
use std::path::PathBuf;
use std::time::Instant;

fn best_of(runs: usize, mut f: impl FnMut()) -> f64 {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() -> anyhow::Result<()> {
    let out = std::env::args()
        .nth(1)
        .map_or_else(|| PathBuf::from("docs/img"), PathBuf::from);
    std::fs::create_dir_all(&out)?;
    let sizes = [100usize, 300, 1000, 3000, 9000];
    let mut points = Vec::new();
    let mut times = [Vec::new(), Vec::new()];
    println!("points  rides  1 thread (s)  2 threads (s)  speed-up  µs/ride (1 thread)");
    for &n in &sizes {
        let axis = Axis::range_points("command.distance", 2.0, 3.5, n)?;
        let sweep = Sweep::new(&RideSweep, Scenario::default(), vec![axis])?;
        let mut row = [0.0; 2];
        for (k, threads) in [1usize, 2].into_iter().enumerate() {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()?;
            row[k] = best_of(3, || {
                pool.install(|| sweep.run(&RideSweep, 0..sweep.len(), |_| false, |_| {}));
            });
            times[k].push(row[k]);
        }
        points.push(n as f64);
        println!(
            "{n:>6}  {:>5}  {:>12.4}  {:>13.4}  {:>8.2}  {:>8.1}",
            2 * n,
            row[0],
            row[1],
            row[0] / row[1],
            1e6 * row[0] / (2 * n) as f64
        );
    }
    let table = Table::new()
        .with_f64("points", "", points.clone())
        .with_f64("rides", "", points.iter().map(|p| 2.0 * p).collect())
        .with_f64("time_1_thread_s", "s", times[0].clone())
        .with_f64("time_2_threads_s", "s", times[1].clone())
        .with_f64(
            "speedup",
            "",
            times[0].iter().zip(&times[1]).map(|(a, b)| a / b).collect(),
        );
    table.write_csv(&out.join("scaling-sweep.csv"))?;
    let plot = LinePlot {
        decor: cableride_cli::output::plot::Decor::default(),
        title: "Sweep time vs points (default ride, unshaped + ZV per point)".into(),
        x_label: "sweep points".into(),
        y_label: "wall time (s)".into(),
        series: vec![
            Series {
                label: "1 thread".into(),
                x: points.clone(),
                y: times[0].clone(),
            },
            Series {
                label: "2 threads".into(),
                x: points,
                y: times[1].clone(),
            },
        ],
    };
    plot.render(&out.join("scaling-sweep.png"))?;
    plot.render(&out.join("scaling-sweep.svg"))?;
    lumped_scaling(&out)
}

/// Crossing time of the lumped-mass cable against its number of segments.
fn lumped_scaling(out: &std::path::Path) -> anyhow::Result<()> {
    // Thesis Table 1 steel rod: r = 0.025 m, E = 180 GPa, 7847 kg/m³.
    let area = std::f64::consts::PI * 0.025_f64.powi(2);
    let props = CableProperties {
        mass_per_length: 7847.0 * area,
        axial_stiffness: 180e9 * area,
        gravity: 9.81,
    };
    let elastic = ElasticCatenary::from_span_sag(&props, 137.0, 2.5)?;
    let motion = LoadMotion::ConstantSpeed {
        start: 0.0,
        speed: 0.43,
        distance: elastic.unstretched_length(),
    };
    let settings = SimulationSettings::default();
    let mut segments = Vec::new();
    let mut seconds = Vec::new();
    println!("\nsegments  crossing time (s)");
    for n in [25usize, 50, 100, 200, 400] {
        let cable = LumpedCable::from_elastic(&elastic, n, 0.0, 0.0)?;
        let t = best_of(2, || {
            let _ = cable.simulate_moving_mass(90.0, &motion, &settings);
        });
        println!("{n:>8}  {t:>17.3}");
        segments.push(n as f64);
        seconds.push(t);
    }
    Table::new()
        .with_f64("segments", "", segments.clone())
        .with_f64("crossing_time_s", "s", seconds.clone())
        .write_csv(&out.join("scaling-lumped.csv"))?;
    let plot = LinePlot {
        decor: cableride_cli::output::plot::Decor::default(),
        title: "Lumped-mass cable: robot crossing 137 m at 0.43 m/s".into(),
        x_label: "segments".into(),
        y_label: "wall time for one crossing (s)".into(),
        series: vec![Series {
            label: "thesis rod, 1 thread".into(),
            x: segments,
            y: seconds,
        }],
    };
    plot.render(&out.join("scaling-lumped.png"))?;
    plot.render(&out.join("scaling-lumped.svg"))?;
    Ok(())
}
