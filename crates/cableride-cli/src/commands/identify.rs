//! `cableride identify`: rocking frequency and damping, with 95 % intervals, from a measured
//! record (CSV), and the shaper that follows.
//!
//! - `cableride identify FILE.csv --time-column time_s --signal-column theta_deg [--from T0]
//!   [--to T1] [--motion-column COL | --auto-window] [--modes N|auto] [--plot fit.png] [--json]`
//! - `… --recommend [--margin M] [--vtol V] [--scenario FILE [--set KEY=VALUE]]`
//! - `… --scenario FILE --fit-key KEY [--fit-damping] [--write-scenario OUT.toml]`, with several
//!   files and `--record-set KEY=V1,V2,…` (one value per file) for one key by least squares.
//!
//! Rows in error messages are the file's lines (the header is row 1).

use crate::output::plot::{LinePlot, Series};
use crate::output::table::json_number;
use crate::output::{emit, emit_json, emit_json_allowing_null, human_number, human_number_digits};
use anyhow::{Context, anyhow, bail};
use cableride::Error as LibError;
use cableride::identify::calibrate::{self, FrequencyObservation, KeyFit};
use cableride::identify::{
    self, Identification, IdentifiedMode, IdentifyOptions, ModeCount, Sensor, WindowChoice,
    WindowReason,
};
use cableride::scenario::Scenario;
use cableride_shaping::DEFAULT_VTOL;
use cableride_shaping::recommend::{Candidate, CandidateKind};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// Flags of `cableride identify`.
// Each bool is an independent switch of the command line (--json, --recommend, …).
#[allow(clippy::struct_excessive_bools)]
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Record(s): CSV with a header row. Several files (with --fit-key) fit one scenario key.
    #[arg(required = true, value_name = "FILE.csv")]
    files: Vec<PathBuf>,
    /// Name of the time column, s.
    #[arg(long, default_value = "time_s")]
    time_column: String,
    /// Name of the signal column. Its unit comes from the name's suffix (`_deg`, `_rad`,
    /// `_deg_per_s`, `_rad_per_s`, `_m_per_s2`) or from --units.
    #[arg(long, default_value = "theta_deg")]
    signal_column: String,
    /// Unit of the signal: deg, rad (an angle), deg_per_s, rad_per_s (a rate gyro: the derivative
    /// model is fitted) or m_per_s2 (a tangential accelerometer, needs --radius-m).
    #[arg(long)]
    units: Option<String>,
    /// Accelerometer's distance from the pivot, m.
    #[arg(long)]
    radius_m: Option<f64>,
    /// Accelerometer's gravity projection g cos θ_eq, m/s².
    #[arg(long, default_value_t = cableride::STANDARD_GRAVITY)]
    gravity_projection: f64,
    /// Window start, s (default: the record's start, or the automatic choice).
    #[arg(long, value_name = "T0")]
    from: Option<f64>,
    /// Window end, s (default: the record's end).
    #[arg(long, value_name = "T1")]
    to: Option<f64>,
    /// Start the window after this velocity or position column stops moving.
    #[arg(long, value_name = "COLUMN", conflicts_with_all = ["from", "auto_window"])]
    motion_column: Option<String>,
    /// Start the window after the last growth of the signal's envelope.
    #[arg(long, conflicts_with = "from")]
    auto_window: bool,
    /// Number of modes (1–6) or `auto`.
    #[arg(long, default_value = "1")]
    modes: String,
    /// `fit` (time-domain estimator) or `spectrum` (Welch PSD; for forced or operating data).
    #[arg(long, default_value = "fit")]
    method: String,
    /// Welch segment length for --method spectrum, s (rounded down to a power-of-two count of
    /// samples; default: half the window, i.e. at least three overlapping segments).
    #[arg(long)]
    segment_s: Option<f64>,
    /// Draw data, fit and residual into this file (.png or .svg; first record).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// Print one JSON object instead of the readable report.
    #[arg(long)]
    json: bool,
    /// Rank the shapers for the identified interval and recommend one.
    #[arg(long)]
    recommend: bool,
    /// Widen the identified 95 % frequency interval by this fraction on each side, [0, 1).
    #[arg(long, default_value_t = 0.05)]
    margin: f64,
    /// Residual-vibration tolerance of the recommendation, (0, 1).
    #[arg(long, default_value_t = DEFAULT_VTOL)]
    vtol: f64,
    /// Scenario TOML of the user's ride: simulate the recommended shaper on it, or calibrate it.
    #[arg(long, value_name = "SCENARIO.toml")]
    scenario: Option<PathBuf>,
    /// Override a scenario key (repeatable), as in `simulate`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Fit this scenario key (a robot.* key, e.g. robot.pulley_inertia, alias robot.J_p) to the
    /// identified frequency (several files: weighted least squares).
    #[arg(long, value_name = "KEY")]
    fit_key: Option<String>,
    /// Per-file scenario settings for --fit-key: KEY=V1,V2,… with one value per file
    /// (repeatable), e.g. `--record-set robot.l_act=0.5,0.6,0.75`.
    #[arg(long, value_name = "KEY=V1,V2,...")]
    record_set: Vec<String>,
    /// Set the scenario's robot.damping_ratio from the identified ζ.
    #[arg(long)]
    fit_damping: bool,
    /// Write the calibrated scenario (and the recommended standard shaper) to this TOML file.
    #[arg(long, value_name = "OUT.toml")]
    write_scenario: Option<PathBuf>,
}

/// Signal unit and what it implies.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Units {
    name: &'static str,
    sensor_kind: SensorKind,
    angle_unit_rad: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum SensorKind {
    Angle,
    Rate,
    Accelerometer,
}

const UNITS: [(&str, SensorKind, f64); 5] = [
    ("deg_per_s", SensorKind::Rate, core::f64::consts::PI / 180.0),
    ("rad_per_s", SensorKind::Rate, 1.0),
    ("m_per_s2", SensorKind::Accelerometer, 1.0),
    ("deg", SensorKind::Angle, core::f64::consts::PI / 180.0),
    ("rad", SensorKind::Angle, 1.0),
];

fn units(args: &Args) -> anyhow::Result<Units> {
    let pick = |name: &str| {
        UNITS
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|&(name, sensor_kind, angle_unit_rad)| Units {
                name,
                sensor_kind,
                angle_unit_rad,
            })
    };
    if let Some(u) = &args.units {
        let u = u.replace('/', "_per_");
        return pick(&u).ok_or_else(|| {
            anyhow!(
                "--units = {u} is not a unit; expected one of: deg, rad, deg_per_s, rad_per_s, m_per_s2"
            )
        });
    }
    UNITS
        .iter()
        .find(|(n, _, _)| args.signal_column.ends_with(&format!("_{n}")))
        .and_then(|(n, _, _)| pick(n))
        .ok_or_else(|| {
            anyhow!(
                "--signal-column {} names no unit (suffix _deg, _rad, _deg_per_s, _rad_per_s or \
                 _m_per_s2): give --units",
                args.signal_column
            )
        })
}

/// The plot axis label of a signal in `u`: the quantity its sensor measures and the unit
/// (`deg_per_s` → "rocking rate dθ/dt (deg/s)"), not the column's key.
fn signal_label(u: Units) -> String {
    let quantity = match u.sensor_kind {
        SensorKind::Angle => "rocking angle θ",
        SensorKind::Rate => "rocking rate dθ/dt",
        SensorKind::Accelerometer => "tangential acceleration",
    };
    let unit = match u.name {
        "deg_per_s" => "deg/s",
        "rad_per_s" => "rad/s",
        "m_per_s2" => "m/s²",
        other => other,
    };
    format!("{quantity} ({unit})")
}

fn sensor(args: &Args, u: Units) -> anyhow::Result<Sensor> {
    Ok(match u.sensor_kind {
        SensorKind::Angle => Sensor::Angle,
        SensorKind::Rate => Sensor::Rate,
        SensorKind::Accelerometer => {
            let r = args.radius_m.ok_or_else(|| {
                anyhow!("--units m_per_s2 (a tangential accelerometer) needs --radius-m")
            })?;
            if !(r.is_finite() && r >= 0.0) {
                bail!("--radius-m = {r} m is outside [0, ∞)");
            }
            if !args.gravity_projection.is_finite() {
                bail!(
                    "--gravity-projection = {} m/s² is not finite",
                    args.gravity_projection
                );
            }
            Sensor::TangentialAccelerometer {
                radius_m: r,
                gravity_projection_m_per_s2: args.gravity_projection,
            }
        }
    })
}

/// The columns read from one file.
struct Columns {
    time: Vec<f64>,
    signal: Vec<f64>,
    motion: Option<Vec<f64>>,
}

/// Reads the named columns of `path`; every error is one line naming the file and the row
/// (file line, header = 1) or column.
fn read_columns(
    path: &Path,
    time: &str,
    signal: &str,
    motion: Option<&str>,
) -> anyhow::Result<Columns> {
    let file = path.display();
    let bytes = std::fs::read(path).map_err(|e| anyhow!("cannot read {file}: {e}"))?;
    if bytes.is_empty() {
        bail!("{file} is empty: expected a header row and data rows");
    }
    if let Some(i) = bytes.iter().position(|&b| b == 0) {
        bail!("{file} is not a text CSV file (byte {i} is NUL)");
    }
    if let Err(e) = std::str::from_utf8(&bytes) {
        bail!(
            "{file} is not a text CSV file (byte {} is not UTF-8)",
            e.valid_up_to()
        );
    }
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .from_reader(bytes.as_slice());
    let header = reader
        .headers()
        .map_err(|e| anyhow!("{file}: cannot read the header row: {e}"))?
        .clone();
    let names: Vec<&str> = header.iter().collect();
    let index = |name: &str| {
        names.iter().position(|h| *h == name).ok_or_else(|| {
            anyhow!(
                "{file} has no column `{name}`; its columns are: {}",
                names.join(", ")
            )
        })
    };
    let ti = index(time)?;
    let si = index(signal)?;
    let mi = motion.map(index).transpose()?;
    let wanted: Vec<(usize, &str)> = [(ti, time), (si, signal)]
        .into_iter()
        .chain(mi.zip(motion))
        .collect();
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); wanted.len()];
    for (k, record) in reader.records().enumerate() {
        let row = k + 2;
        let record = record.map_err(|e| anyhow!("{file}: row {row}: {e}"))?;
        for (c, &(i, name)) in wanted.iter().enumerate() {
            let cell = record.get(i).unwrap_or("");
            let v: f64 = cell.parse().map_err(|_| {
                anyhow!("{file}: row {row}, column `{name}`: `{cell}` is not a number")
            })?;
            if !v.is_finite() {
                bail!("{file}: row {row}, column `{name}`: {cell} is not a finite number");
            }
            cols[c].push(v);
        }
    }
    let rows = cols[0].len();
    if rows < identify::MIN_SAMPLES {
        bail!(
            "{file} has {rows} data row{}; an identification needs at least {}",
            if rows == 1 { "" } else { "s" },
            identify::MIN_SAMPLES
        );
    }
    let t = &cols[0];
    for i in 1..rows {
        if t[i] <= t[i - 1] {
            let what = if t[i] == t[i - 1] {
                "repeats"
            } else {
                "goes back from"
            };
            bail!(
                "{file}: row {}, column `{time}`: time {} s {what} the previous row's {} s (times must increase)",
                i + 2,
                t[i],
                t[i - 1]
            );
        }
    }
    let mut it = cols.into_iter();
    Ok(Columns {
        time: it.next().unwrap(),
        signal: it.next().unwrap(),
        motion: it.next(),
    })
}

/// A library error about a record, reworded for `file` (sample → row).
fn record_error(file: &Path, args: &Args, e: LibError) -> anyhow::Error {
    let file = file.display();
    match e {
        LibError::WindowOutsideRecord {
            from_s,
            to_s,
            record_start_s,
            record_end_s,
        } => anyhow!(
            "--from/--to: window [{from_s}, {to_s}] s is outside {file}'s record \
             [{record_start_s}, {record_end_s}] s or empty"
        ),
        LibError::RecordTooShort { samples, minimum } => anyhow!(
            "{file}: the window holds {samples} samples, fewer than the {minimum} an identification needs"
        ),
        LibError::MotionNeverStops { end_s } => anyhow!(
            "{file}: column `{}` still moves at the record's end ({end_s} s): no free decay to fit",
            args.motion_column.as_deref().unwrap_or("")
        ),
        LibError::Parameter(p) => crate::args::flag_error(p),
        other => anyhow!("{file}: {other}"),
    }
}

fn mode_count(spec: &str) -> anyhow::Result<ModeCount> {
    if spec.eq_ignore_ascii_case("auto") {
        return Ok(ModeCount::Auto);
    }
    match spec.parse::<usize>() {
        Ok(n) if (1..=identify::MAX_MODES).contains(&n) => Ok(ModeCount::Fixed(n)),
        _ => bail!(
            "--modes = {spec} is outside [1, {}] (or `auto`)",
            identify::MAX_MODES
        ),
    }
}

/// One identified record.
struct Identified {
    file: PathBuf,
    id: Identification,
    reason: WindowReason,
}

/// Runs `cableride identify`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let u = units(&args)?;
    let sensor = sensor(&args, u)?;
    let modes = mode_count(&args.modes)?;
    if !(args.margin.is_finite() && (0.0..1.0).contains(&args.margin)) {
        bail!("--margin = {} is outside [0, 1)", args.margin);
    }
    if !(args.vtol.is_finite() && args.vtol > 0.0 && args.vtol < 1.0) {
        bail!("--vtol = {} is outside (0, 1)", args.vtol);
    }
    if args.files.len() > 1 && args.fit_key.is_none() {
        bail!(
            "several records are fitted together only with --fit-key (got {} files)",
            args.files.len()
        );
    }
    if (args.fit_key.is_some() || args.fit_damping || args.write_scenario.is_some())
        && args.scenario.is_none()
    {
        bail!("--fit-key, --fit-damping and --write-scenario need --scenario FILE");
    }
    match args.method.as_str() {
        "fit" => {}
        "spectrum" => return run_spectrum(&args),
        other => bail!("--method = {other} is not a method; expected fit or spectrum"),
    }
    let options = IdentifyOptions {
        sensor,
        angle_unit_rad: u.angle_unit_rad,
        modes,
    };
    let mut results = Vec::new();
    for file in &args.files {
        results.push(identify_file(file, &args, &options)?);
    }
    if let Some(plot) = &args.plot {
        plot_fit(&results[0], &args, plot)?;
    }
    let needs_reliable = args.recommend || args.fit_key.is_some() || args.fit_damping;
    if needs_reliable {
        for r in &results {
            if !r.id.reliable() {
                let why: Vec<String> =
                    r.id.warnings
                        .iter()
                        .filter(|w| w.makes_unreliable())
                        .map(ToString::to_string)
                        .collect();
                bail!(
                    "{}: the identification is not reliable, no shaper or calibration follows from it: {}",
                    r.file.display(),
                    why.join("; ")
                );
            }
        }
    }
    let mut scenario = match &args.scenario {
        Some(path) => {
            let mut s = crate::args::read_scenario_file(path)?;
            s.apply_overrides(args.set.iter().map(String::as_str))?;
            Some(s)
        }
        None => None,
    };
    let key_fit = match (&args.fit_key, scenario.as_mut()) {
        (Some(key), Some(s)) => {
            let fit = fit_key(&args, key, s, &results)?;
            s.set_number(&fit.key, fit.value)?;
            Some(fit)
        }
        _ => None,
    };
    if args.fit_damping
        && let Some(s) = scenario.as_mut()
    {
        s.robot.damping_ratio = results[0].id.primary().damping_ratio.max(0.0);
    }
    let ranking = if args.recommend {
        Some(
            calibrate::recommend(results[0].id.primary(), args.margin, args.vtol)
                .map_err(lib_flag_error)?,
        )
    } else {
        None
    };
    let check = match (&ranking, &scenario) {
        (Some(r), Some(s)) if !r.is_empty() => {
            let resolved = s.resolve().context("resolving the scenario")?;
            let [unshaped, shaped] = calibrate::residuals_with_shaper(&resolved, &r[0].shaper)?;
            Some((unshaped, shaped))
        }
        _ => None,
    };
    if let (Some(path), Some(s)) = (&args.write_scenario, scenario.as_mut()) {
        if let Some(r) = &ranking
            && let Some(c) = r
                .iter()
                .find(|c| matches!(c.kind, CandidateKind::Standard(_)) && c.meets_tolerance)
            && let CandidateKind::Standard(kind) = c.kind
        {
            s.shaper.kind = kind.name().to_string();
            s.shaper.frequency_hz = Some(c.design_frequency_hz);
            s.shaper.damping = Some(results[0].id.primary().damping_ratio_ci95[0].clamp(0.0, 0.9));
            s.shaper.v_tol = args.vtol;
        }
        let text = s.to_toml_string()?;
        crate::output::atomic::write_atomic(path, |w| Ok(w.write_all(text.as_bytes())?))?;
    }
    let out = Outcome {
        results: &results,
        ranking: ranking.as_deref(),
        check,
        key_fit: key_fit.as_ref(),
        damping_set: if args.fit_damping {
            scenario.as_ref().map(|s| s.robot.damping_ratio)
        } else {
            None
        },
        units: u,
    };
    if args.json {
        emit_json(&out.json(&args))
    } else {
        emit(&out.text(&args))
    }
}

fn lib_flag_error(e: LibError) -> anyhow::Error {
    match e {
        LibError::Parameter(p) => crate::args::flag_error(p),
        LibError::Shaping(s) => anyhow!("shaper ranking: {s}"),
        other => anyhow!("{other}"),
    }
}

fn identify_file(
    file: &Path,
    args: &Args,
    options: &IdentifyOptions,
) -> anyhow::Result<Identified> {
    let cols = read_columns(
        file,
        &args.time_column,
        &args.signal_column,
        args.motion_column.as_deref(),
    )?;
    let choice = match (&cols.motion, args.auto_window) {
        (Some(m), _) => WindowChoice::AfterMotion {
            motion: m.clone(),
            to_s: args.to,
        },
        (None, true) => WindowChoice::AfterLastChange { to_s: args.to },
        (None, false) => WindowChoice::Between {
            from_s: args.from,
            to_s: args.to,
        },
    };
    let window = identify::select_window(&cols.time, &cols.signal, &choice)
        .map_err(|e| record_error(file, args, e))?;
    let id = identify::identify(&cols.time, &cols.signal, window.window_s, options)
        .map_err(|e| record_error(file, args, e))?;
    Ok(Identified {
        file: file.to_path_buf(),
        id,
        reason: window.reason,
    })
}

fn fit_key(
    args: &Args,
    key: &str,
    scenario: &Scenario,
    results: &[Identified],
) -> anyhow::Result<KeyFit> {
    let mut per_file: Vec<Vec<(String, f64)>> = vec![Vec::new(); results.len()];
    for spec in &args.record_set {
        let (k, values) = spec
            .split_once('=')
            .ok_or_else(|| anyhow!("--record-set {spec}: expected KEY=V1,V2,…"))?;
        let values: Vec<f64> = values
            .split(',')
            .map(|v| {
                match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(x),
                    // NaN and inf parse, but no scenario key takes them.
                    _ => Err(anyhow!("--record-set {k}: `{v}` is not a finite number")),
                }
            })
            .collect::<anyhow::Result<_>>()?;
        if values.len() != results.len() {
            bail!(
                "--record-set {k}: {} values for {} files (one value per file)",
                values.len(),
                results.len()
            );
        }
        for (settings, v) in per_file.iter_mut().zip(values) {
            settings.push((k.trim().to_string(), v));
        }
    }
    let observations: Vec<FrequencyObservation> = results
        .iter()
        .zip(per_file)
        .map(|(r, settings)| FrequencyObservation {
            settings,
            frequency_hz: r.id.primary().frequency_hz,
            frequency_hz_std: r.id.primary().frequency_hz_std,
        })
        .collect();
    calibrate::fit_key(scenario, key, &observations).map_err(|e| anyhow!("--fit-key {key}: {e}"))
}

fn run_spectrum(args: &Args) -> anyhow::Result<()> {
    if args.recommend || args.fit_key.is_some() || args.fit_damping {
        bail!(
            "--method spectrum gives no intervals: use --method fit for --recommend, --fit-key, --fit-damping"
        );
    }
    let file = &args.files[0];
    let cols = read_columns(
        file,
        &args.time_column,
        &args.signal_column,
        args.motion_column.as_deref(),
    )?;
    // The same window rules (and errors) as the fit path.
    let window = identify::select_window(
        &cols.time,
        &cols.signal,
        &WindowChoice::Between {
            from_s: args.from,
            to_s: args.to,
        },
    )
    .map_err(|e| record_error(file, args, e))?;
    let [from, to] = window.window_s;
    let idx: Vec<usize> = (0..cols.time.len())
        .filter(|&i| cols.time[i] >= from && cols.time[i] <= to)
        .collect();
    if idx.len() < identify::MIN_SAMPLES {
        bail!(
            "--from/--to: window [{from}, {to}] s holds {} samples of {}, fewer than {}",
            idx.len(),
            file.display(),
            identify::MIN_SAMPLES
        );
    }
    let t: Vec<f64> = idx.iter().map(|&i| cols.time[i]).collect();
    let y: Vec<f64> = idx.iter().map(|&i| cols.signal[i]).collect();
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let fs = 1.0 / dt;
    let seg_samples = match args.segment_s {
        Some(s) if s.is_finite() && s > 0.0 => (s * fs) as usize,
        Some(s) => bail!("--segment-s = {s} s is outside (0, ∞)"),
        None => t.len() / 2,
    };
    let seg = if seg_samples >= 8 {
        1usize << seg_samples.ilog2()
    } else {
        seg_samples
    };
    if let (Some(s), false) = (args.segment_s, (8..=t.len()).contains(&seg)) {
        // Named in the user's flag and unit (the library's error speaks of samples).
        bail!(
            "--segment-s = {s} s is outside [{:.6}, {:.6}] s (8 samples to the window's {})",
            8.0 / fs,
            t.len() as f64 / fs,
            t.len()
        );
    }
    let psd = identify::welch_psd(&y, fs, seg).map_err(lib_flag_error)?;
    let est = identify::spectrum_peak(&psd, 0.5 * psd.bin_width_hz)
        .map_err(|e| anyhow!("{}: {e}", file.display()))?;
    let refusal = "the peak is narrower than 4 bins: the bins are too wide for this mode's \
                   half-power bandwidth, so no damping is reported (record longer or use --method fit on a free decay)";
    if args.json {
        // A refused damping is null, with the refusal among the warnings.
        let nullable: &[&str] = if est.damping_ratio.is_none() {
            &["damping_ratio"]
        } else {
            &[]
        };
        return emit_json_allowing_null(
            &json!({
                "file": file.display().to_string(),
                "method": "spectrum",
                "frequency_hz": json_number(est.frequency_hz),
                "bin_width_hz": json_number(est.bin_width_hz),
                "half_power_bandwidth_hz": json_number(est.half_power_bandwidth_hz),
                "damping_ratio": est.damping_ratio.map_or(Value::Null, json_number),
                "segments": psd.segments,
                "window_s": [json_number(from), json_number(to)],
                "warnings": if est.damping_ratio.is_none() { vec![refusal] } else { vec![] },
            }),
            nullable,
        );
    }
    let mut s = format!(
        "Spectrum (Welch, {} segments of {} samples, bins {:.4} Hz) of {}, column {}\n",
        psd.segments,
        seg,
        est.bin_width_hz,
        file.display(),
        args.signal_column
    );
    s += &format!(
        "  peak frequency {:.5} Hz, half-power bandwidth {:.4} Hz\n",
        est.frequency_hz, est.half_power_bandwidth_hz
    );
    match est.damping_ratio {
        Some(z) => {
            s += &format!("  damping ratio ζ ≈ {z:.4} (half-power; no interval from a spectrum)\n");
        }
        None => s += &format!("  damping: refused — {refusal}\n"),
    }
    emit(&s)
}

struct Outcome<'a> {
    results: &'a [Identified],
    ranking: Option<&'a [Candidate]>,
    check: Option<(f64, f64)>,
    key_fit: Option<&'a KeyFit>,
    damping_set: Option<f64>,
    units: Units,
}

fn mode_json(m: &IdentifiedMode) -> Value {
    json!({
        "frequency_hz": json_number(m.frequency_hz),
        "frequency_hz_std": json_number(m.frequency_hz_std),
        "frequency_hz_ci95": [json_number(m.frequency_hz_ci95[0]), json_number(m.frequency_hz_ci95[1])],
        "frequency_hz_crb": json_number(m.frequency_hz_crb),
        "damping_ratio": json_number(m.damping_ratio),
        "damping_ratio_std": json_number(m.damping_ratio_std),
        "damping_ratio_ci95": [json_number(m.damping_ratio_ci95[0]), json_number(m.damping_ratio_ci95[1])],
        "damping_ratio_crb": json_number(m.damping_ratio_crb),
        "amplitude": json_number(m.amplitude),
        "amplitude_std": json_number(m.amplitude_std),
        "phase_rad": json_number(m.phase_rad),
    })
}

fn reason_name(r: WindowReason) -> &'static str {
    match r {
        WindowReason::Given => "given",
        WindowReason::AfterMotion => "after_motion",
        WindowReason::AfterLastChange => "after_last_change",
    }
}

fn record_json(r: &Identified, args: &Args, units: Units) -> Value {
    let id = &r.id;
    let mut v = mode_json(id.primary());
    let o = v.as_object_mut().expect("object");
    o.insert("file".into(), json!(r.file.display().to_string()));
    o.insert("signal_column".into(), json!(args.signal_column));
    o.insert("units".into(), json!(units.name));
    o.insert(
        "modes".into(),
        Value::Array(id.modes.iter().map(mode_json).collect()),
    );
    o.insert(
        "window_s".into(),
        json!([json_number(id.window_s[0]), json_number(id.window_s[1])]),
    );
    o.insert("window_reason".into(), json!(reason_name(r.reason)));
    o.insert("samples".into(), json!(id.samples));
    o.insert("rms_residual".into(), json_number(id.rms_residual));
    o.insert("noise_std".into(), json_number(id.noise_std));
    o.insert("offset".into(), json_number(id.offset));
    o.insert("drift_per_s".into(), json_number(id.drift));
    o.insert(
        "covariance".into(),
        json!(match id.covariance {
            identify::CovarianceMethod::White => "white",
            identify::CovarianceMethod::NeweyWest => "newey_west",
        }),
    );
    o.insert("reliable".into(), json!(id.reliable()));
    o.insert(
        "warnings".into(),
        json!(
            id.warnings
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
        ),
    );
    o.insert("iterations".into(), json!(id.iterations));
    v
}

fn candidate_json(c: &Candidate) -> Value {
    json!({
        "kind": c.kind.to_string(),
        "design_frequency_hz": json_number(c.design_frequency_hz),
        "max_residual_vibration": json_number(c.max_residual_vibration),
        "duration_s": json_number(c.duration_s),
        "meets_tolerance": c.meets_tolerance,
        "negative_impulses": matches!(c.kind, CandidateKind::Standard(k) if k.has_negative_impulses()),
    })
}

impl Outcome<'_> {
    fn json(&self, args: &Args) -> Value {
        let mut v = record_json(&self.results[0], args, self.units);
        let o = v.as_object_mut().expect("object");
        if self.results.len() > 1 {
            o.insert(
                "records".into(),
                Value::Array(
                    self.results
                        .iter()
                        .map(|r| record_json(r, args, self.units))
                        .collect(),
                ),
            );
        }
        if let Some(ranking) = self.ranking {
            let band = calibrate::shaper_band(self.results[0].id.primary(), args.margin)
                .unwrap_or([f64::NAN; 2]);
            o.insert(
                "recommend".into(),
                json!({
                    "band_hz": [json_number(band[0]), json_number(band[1])],
                    "damping": json_number(self.results[0].id.primary().damping_ratio_ci95[0].clamp(0.0, 0.9)),
                    "v_tol": args.vtol,
                    "ranking": ranking.iter().map(candidate_json).collect::<Vec<_>>(),
                    "recommended": ranking.first().map_or(Value::Null, candidate_json),
                }),
            );
        }
        if let Some((u, s)) = self.check {
            o.insert(
                "scenario_check".into(),
                json!({
                    "unshaped_residual_deg": json_number(u.to_degrees()),
                    "shaped_residual_deg": json_number(s.to_degrees()),
                    "shaped_over_unshaped": json_number(s / u),
                }),
            );
        }
        if let Some(fit) = self.key_fit {
            o.insert(
                "fit".into(),
                json!({
                    "key": fit.key,
                    "value": json_number(fit.value),
                    "records": fit.misfits.iter().zip(self.results).map(|(m, r)| json!({
                        "file": r.file.display().to_string(),
                        "identified_hz": json_number(m.identified_hz),
                        "model_hz": json_number(m.model_hz),
                        "misfit_sigmas": json_number(m.sigmas),
                    })).collect::<Vec<_>>(),
                }),
            );
        }
        if let Some(z) = self.damping_set {
            o.insert("damping_ratio_set".into(), json_number(z));
        }
        if let Some(p) = &args.write_scenario {
            o.insert("wrote_scenario".into(), json!(p.display().to_string()));
        }
        v
    }

    fn text(&self, args: &Args) -> String {
        let mut s = String::new();
        let unit = match self.units.sensor_kind {
            SensorKind::Accelerometer => "rad",
            _ if self.units.angle_unit_rad == 1.0 => "rad",
            _ => "deg",
        };
        for r in self.results {
            let id = &r.id;
            s += &format!(
                "Identification of {}, column {} ({}), window [{:.3}, {:.3}] s ({}), {} samples\n",
                r.file.display(),
                args.signal_column,
                self.units.name,
                id.window_s[0],
                id.window_s[1],
                match r.reason {
                    WindowReason::Given => "given",
                    WindowReason::AfterMotion => "after the motion stops",
                    WindowReason::AfterLastChange => "after the last growth of the signal",
                },
                id.samples
            );
            for (k, m) in id.modes.iter().enumerate() {
                s += &format!(
                    "  mode {}: frequency {:.5} Hz, 95 % [{:.5}, {:.5}] Hz (CRB σ {} Hz)\n",
                    k + 1,
                    m.frequency_hz,
                    m.frequency_hz_ci95[0],
                    m.frequency_hz_ci95[1],
                    human_number_digits(m.frequency_hz_crb, 2)
                );
                s += &format!(
                    "          damping ratio {:.5}, 95 % [{:.5}, {:.5}] (CRB σ {}); amplitude {} {unit} at the window start\n",
                    m.damping_ratio,
                    m.damping_ratio_ci95[0],
                    m.damping_ratio_ci95[1],
                    human_number_digits(m.damping_ratio_crb, 2),
                    human_number(m.amplitude)
                );
            }
            s += &format!(
                "  RMS residual {} (noise floor {}), offset {}, drift {} /s\n",
                human_number(id.rms_residual),
                human_number(id.noise_std),
                human_number(id.offset),
                human_number(id.drift)
            );
            if id.warnings.is_empty() {
                s += "  warnings: none\n";
            } else {
                for w in &id.warnings {
                    s += &format!("  warning: {w}\n");
                }
            }
            if !id.reliable() {
                s += "  NOT RELIABLE: do not design a shaper from these numbers\n";
            }
        }
        if let Some(ranking) = self.ranking {
            let band = calibrate::shaper_band(self.results[0].id.primary(), args.margin)
                .unwrap_or([f64::NAN; 2]);
            s += &format!(
                "\nShapers for {:.4}–{:.4} Hz (95 % interval ± {} %), damping {:.4}, V_tol {}:\n",
                band[0],
                band[1],
                100.0 * args.margin,
                self.results[0].id.primary().damping_ratio_ci95[0].clamp(0.0, 0.9),
                args.vtol
            );
            s += "  kind   design_hz  worst_V    duration_s  meets\n";
            for c in ranking {
                s += &format!(
                    "  {:<6} {:>9.4}  {:<9.5}  {:>10.4}  {}\n",
                    c.kind.to_string(),
                    c.design_frequency_hz,
                    c.max_residual_vibration,
                    c.duration_s,
                    if c.meets_tolerance { "yes" } else { "no" }
                );
            }
            match ranking.first() {
                Some(c) if c.meets_tolerance => {
                    s += &format!(
                        "  recommended: {} at {:.4} Hz ({:.3} s added, worst V {:.4} over the band)\n",
                        c.kind, c.design_frequency_hz, c.duration_s, c.max_residual_vibration
                    );
                }
                _ => {
                    s += "  none meets V_tol over the band: widen --vtol or narrow the interval (longer record)\n";
                }
            }
        }
        if let Some((u, sh)) = self.check {
            s += &format!(
                "\nOn the scenario's ride: residual {:.5}° unshaped, {:.5}° with the recommended shaper ({:.2} %)\n",
                u.to_degrees(),
                sh.to_degrees(),
                100.0 * sh / u
            );
        }
        if let Some(fit) = self.key_fit {
            s += &format!("\nFitted {} = {:.6}\n", fit.key, fit.value);
            for (m, r) in fit.misfits.iter().zip(self.results) {
                s += &format!(
                    "  {}: identified {:.5} Hz, model {:.5} Hz, misfit {:+.2} σ\n",
                    r.file.display(),
                    m.identified_hz,
                    m.model_hz,
                    m.sigmas
                );
            }
        }
        if let Some(z) = self.damping_set {
            s += &format!("Set robot.damping_ratio = {z:.5}\n");
        }
        if let Some(p) = &args.write_scenario {
            s += &format!("Wrote the calibrated scenario to {}\n", p.display());
        }
        s
    }
}

fn plot_fit(r: &Identified, args: &Args, path: &Path) -> anyhow::Result<()> {
    let id = &r.id;
    let residual: Vec<f64> = id.data.iter().zip(&id.fitted).map(|(d, f)| d - f).collect();
    LinePlot {
        // The record as a light band, so the fit drawn over it leaves it visible.
        decor: crate::output::plot::Decor {
            measured: vec![0],
            ..crate::output::plot::Decor::default()
        },
        title: format!(
            "{}: f = {:.4} Hz, ζ = {:.4} (data, fit, residual)",
            r.file
                .file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
            id.primary().frequency_hz,
            id.primary().damping_ratio
        ),
        x_label: "time (s)".into(),
        y_label: units(args).map_or_else(|_| args.signal_column.clone(), signal_label),
        series: vec![
            Series {
                label: "data".into(),
                x: id.time_s.clone(),
                y: id.data.clone(),
            },
            Series {
                label: "fit".into(),
                x: id.time_s.clone(),
                y: id.fitted.clone(),
            },
            Series {
                label: "residual".into(),
                x: id.time_s.clone(),
                y: residual,
            },
        ],
    }
    .render(path)
}

#[cfg(test)]
mod tests {
    use super::{UNITS, Units, signal_label};

    /// The fit plot's y axis names the quantity and a readable unit for every signal unit, not
    /// the column's key (`theta_rate_deg_per_s` was the label).
    #[test]
    fn fit_plot_labels_name_quantity_and_unit() {
        let label = |name: &str| {
            let &(name, sensor_kind, angle_unit_rad) =
                UNITS.iter().find(|u| u.0 == name).expect("a known unit");
            signal_label(Units {
                name,
                sensor_kind,
                angle_unit_rad,
            })
        };
        assert_eq!(label("deg"), "rocking angle θ (deg)");
        assert_eq!(label("rad"), "rocking angle θ (rad)");
        assert_eq!(label("deg_per_s"), "rocking rate dθ/dt (deg/s)");
        assert_eq!(label("rad_per_s"), "rocking rate dθ/dt (rad/s)");
        assert_eq!(label("m_per_s2"), "tangential acceleration (m/s²)");
    }
}
