//! `cableride shaper`: design input shapers, plot their sensitivity, rank them for a band.
//!
//! - `cableride shaper KIND --frequency-hz F [--damping Z] [--vtol V] [--json]`
//! - `cableride shaper si --band-hz LO HI [--damping Z] [--vtol V] [--json]`
//! - `cableride shaper KIND [KIND ...] ... --sensitivity [--from-hz A --to-hz B --points N]
//!   [--out FILE.csv] [--plot FILE.png|svg]`
//! - `cableride shaper recommend --band-hz LO HI [--damping Z] [--vtol V] [--json]`
//! - `cableride shaper custom --impulses T:A,T:A,... [--frequency-hz F] ...`
//! - any single design with `--export c|json|csv FILE`: the impulse table for a controller

use crate::args::check_count;
use crate::output::plot::{Format, LinePlot, Series};
use crate::output::table::Table;
use crate::output::{emit, emit_json};
use anyhow::{Context, bail};
use cableride_shaping::analysis::{self, sensitivity_curve};
use cableride_shaping::{
    DEFAULT_VTOL, Impulse, Mode, Shaper, ShaperKind, ShapingError, recommend::Candidate,
};
use serde_json::{Value, json};
use std::path::PathBuf;

/// Flags of `cableride shaper`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Shaper kind(s): zv, zvd, zvdd, zvddd, mzv, ei, ei2, ei3, umzv, si (needs --band-hz),
    /// custom (needs --impulses); or `recommend` to rank every shaper for --band-hz. Several kinds: with --sensitivity
    /// they share one table and plot.
    #[arg(required = true, value_name = "KIND")]
    kinds: Vec<String>,
    /// Undamped natural frequency of the mode to cancel, Hz (standard kinds).
    #[arg(long)]
    frequency_hz: Option<f64>,
    /// Impulses of a `custom` shaper: TIME_S:AMPLITUDE pairs separated by commas, times
    /// sorted from 0, amplitudes summing to 1 (e.g. `0:0.5,1.05:0.5`).
    #[arg(long, value_name = "T:A,...")]
    impulses: Option<String>,
    /// Uncertain frequency band LO HI, Hz (for `si` and `recommend`).
    #[arg(long, num_args = 2, value_names = ["LO", "HI"])]
    band_hz: Option<Vec<f64>>,
    /// Damping ratio ζ of the mode, in [0, 1).
    #[arg(long, default_value_t = 0.0)]
    damping: f64,
    /// Residual-vibration tolerance V_tol in (0, 1) (EI family, SI, recommend).
    #[arg(long, default_value_t = DEFAULT_VTOL)]
    vtol: f64,
    /// Print JSON instead of the readable summary.
    #[arg(long)]
    json: bool,
    /// Compute the sensitivity curve V(f) (written with --out / --plot, summarised on stdout).
    #[arg(long)]
    sensitivity: bool,
    /// Lowest frequency of the sensitivity curve, Hz (default: half the design frequency).
    #[arg(long)]
    from_hz: Option<f64>,
    /// Highest frequency of the sensitivity curve, Hz (default: 1.5 × the design frequency).
    #[arg(long)]
    to_hz: Option<f64>,
    /// Number of frequencies of the sensitivity curve.
    #[arg(long, default_value_t = 401)]
    points: usize,
    /// Write the sensitivity curve as CSV (columns shaper, frequency_hz, residual_vibration).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Plot the sensitivity curve(s) (.png or .svg).
    #[arg(long, value_name = "FILE.png|svg")]
    plot: Option<PathBuf>,
    /// Write the impulse table of one designed shaper for a controller: FORMAT `c` (a header
    /// with `static const double` arrays of times (s) and amplitudes, the count, and the mode
    /// it was designed for), `json` (what --json prints) or `csv` (time_s, amplitude).
    #[arg(long, num_args = 2, value_names = ["FORMAT", "FILE"])]
    export: Option<Vec<String>>,
}

/// What `--export FORMAT FILE` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ExportFormat {
    C,
    Json,
    Csv,
}

/// `--export FORMAT FILE` parsed.
fn export_target(args: &Args) -> anyhow::Result<Option<(ExportFormat, PathBuf)>> {
    let Some(v) = &args.export else {
        return Ok(None);
    };
    let format = match v[0].to_ascii_lowercase().as_str() {
        "c" | "h" => ExportFormat::C,
        "json" => ExportFormat::Json,
        "csv" => ExportFormat::Csv,
        other => bail!("--export FORMAT = `{other}` is not one of c, json, csv"),
    };
    Ok(Some((format, PathBuf::from(&v[1]))))
}

/// A library error reworded to name the user's flag (`v_tol` → `--vtol`).
fn flag_error(e: ShapingError) -> anyhow::Error {
    match e {
        ShapingError::OutOfRange {
            name,
            value,
            unit,
            allowed,
        } => {
            let flag = match name {
                "frequency_hz" => "--frequency-hz",
                "damping" => "--damping",
                "v_tol" => "--vtol",
                "band_low_hz" => "--band-hz LO",
                "band_high_hz" => "--band-hz HI",
                "points" => "--points",
                other => return anyhow::anyhow!("{other} = {value} {unit} is outside {allowed}"),
            };
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            // 1e308 rather than its 309 digits; ordinary values as typed.
            let shown = if value != 0.0 && !(1e-5..1e16).contains(&value.abs()) {
                format!("{value:e}")
            } else {
                format!("{value}")
            };
            anyhow::anyhow!("{flag} = {shown}{unit} is outside {allowed}")
        }
        ShapingError::InvalidBand { low_hz, high_hz } => anyhow::anyhow!(
            "--band-hz {low_hz} {high_hz}: the lower edge must be below the upper edge"
        ),
        other => anyhow::Error::new(other),
    }
}

/// What the user asked to design.
enum Design {
    Standard(ShaperKind),
    Si,
    Custom,
}

impl Design {
    fn label(&self) -> String {
        match self {
            Design::Standard(k) => k.to_string(),
            Design::Si => "si".into(),
            Design::Custom => "custom".into(),
        }
    }
}

/// Parses `--impulses T:A,T:A,...` (times in s, amplitudes) into a validated shaper.
fn parse_impulses(text: &str) -> anyhow::Result<Shaper> {
    let mut impulses = Vec::new();
    for (i, item) in text.split(',').enumerate() {
        let (t, a) = item.split_once(':').with_context(|| {
            format!("--impulses item {} `{item}` is not TIME_S:AMPLITUDE", i + 1)
        })?;
        let parse = |v: &str, what: &str| {
            v.trim().parse::<f64>().with_context(|| {
                format!(
                    "--impulses item {} `{item}`: {what} `{v}` is not a number",
                    i + 1
                )
            })
        };
        impulses.push(Impulse {
            time_s: parse(t, "time")?,
            amplitude: parse(a, "amplitude")?,
        });
    }
    Shaper::from_impulses(impulses).map_err(|e| anyhow::anyhow!("--impulses {text}: {e}"))
}

/// A designed shaper with what it was designed for.
struct Designed {
    label: String,
    shaper: Shaper,
    /// Design frequency, Hz (SI: geometric band centre).
    frequency_hz: f64,
}

/// Runs `cableride shaper`.
pub fn run(args: Args) -> anyhow::Result<()> {
    // Validate shared inputs first so every error names its flag.
    Mode::new(1.0, args.damping).map_err(flag_error)?;
    if !(args.vtol.is_finite() && args.vtol > 0.0 && args.vtol < 1.0) {
        bail!("--vtol = {} is outside (0, 1)", args.vtol);
    }
    let band = match &args.band_hz {
        Some(b) => {
            let (lo, hi) = (b[0], b[1]);
            analysis::validate_band(lo, hi).map_err(flag_error)?;
            Some((lo, hi))
        }
        None => None,
    };
    if let Some(path) = &args.plot {
        Format::of(path)?;
    }
    let export = export_target(&args)?;
    if export.is_some() && args.kinds.len() != 1 {
        bail!(
            "--export writes one shaper's table: give one KIND (got {})",
            args.kinds.len()
        );
    }
    if args.kinds.len() == 1 && args.kinds[0].eq_ignore_ascii_case("recommend") {
        if export.is_some() {
            bail!(
                "--export writes a designed shaper; `recommend` ranks several (export its winner with `shaper KIND`)"
            );
        }
        let (lo, hi) = band.context("`shaper recommend` needs --band-hz LO HI")?;
        return recommend(lo, hi, &args);
    }
    let mut designs = Vec::new();
    for name in &args.kinds {
        if name.eq_ignore_ascii_case("si") {
            designs.push(Design::Si);
        } else if name.eq_ignore_ascii_case("custom") {
            designs.push(Design::Custom);
        } else if name.eq_ignore_ascii_case("recommend") {
            bail!("`recommend` cannot be combined with shaper kinds");
        } else {
            let kind: ShaperKind = name.parse().map_err(anyhow::Error::new)?;
            designs.push(Design::Standard(kind));
        }
    }
    let mut designed = Vec::new();
    for d in &designs {
        let (shaper, frequency_hz) = match d {
            Design::Standard(kind) => {
                let f = args.frequency_hz.with_context(|| {
                    format!("shaper `{kind}` needs --frequency-hz (the mode's natural frequency)")
                })?;
                let mode = Mode::new(f, args.damping).map_err(flag_error)?;
                (
                    Shaper::design(*kind, mode, args.vtol).map_err(flag_error)?,
                    f,
                )
            }
            Design::Si => {
                let (lo, hi) = band.context("shaper `si` needs --band-hz LO HI")?;
                (
                    Shaper::si(lo, hi, args.damping, args.vtol).map_err(flag_error)?,
                    (lo * hi).sqrt(),
                )
            }
            Design::Custom => {
                let text = args
                    .impulses
                    .as_deref()
                    .context("shaper `custom` needs --impulses T:A,T:A,...")?;
                let shaper = parse_impulses(text)?;
                // A custom shaper has no design frequency; report --frequency-hz if given,
                // else the ZV-equivalent 1/(2 × duration).
                let f = match args.frequency_hz {
                    Some(f) => Mode::new(f, args.damping)
                        .map_err(flag_error)?
                        .frequency_hz(),
                    None if shaper.duration() > 0.0 => 0.5 / shaper.duration(),
                    None => bail!("a single-impulse custom shaper needs --frequency-hz"),
                };
                (shaper, f)
            }
        };
        designed.push(Designed {
            label: d.label(),
            shaper,
            frequency_hz,
        });
    }
    if let Some((format, path)) = &export {
        write_export(&designed[0], *format, path, &args, band)?;
    }
    if args.sensitivity || args.out.is_some() || args.plot.is_some() {
        return sensitivity(&designed, band, &args);
    }
    let objects: Vec<Value> = designed
        .iter()
        .map(|d| shaper_json(d, args.damping))
        .collect();
    if args.json {
        if objects.len() == 1 {
            emit_json(&objects[0])?;
        } else {
            emit_json(&Value::Array(objects))?;
        }
    } else {
        let text: String = designed
            .iter()
            .map(|d| shaper_text(d, args.damping))
            .collect();
        emit(&text)?;
    }
    Ok(())
}

/// Writes `--export`'s impulse table (atomically).
fn write_export(
    d: &Designed,
    format: ExportFormat,
    path: &std::path::Path,
    args: &Args,
    band: Option<(f64, f64)>,
) -> anyhow::Result<()> {
    match format {
        ExportFormat::Csv => {
            let imp = d.shaper.impulses();
            Table::new()
                .with_f64("time_s", "s", imp.iter().map(|i| i.time_s).collect())
                .with_f64("amplitude", "", imp.iter().map(|i| i.amplitude).collect())
                .write_csv(path)
        }
        ExportFormat::Json => {
            let value = shaper_json(d, args.damping);
            crate::output::check_json_finite(&value)?;
            let text = serde_json::to_string_pretty(&value)? + "\n";
            crate::output::atomic::write_atomic(path, |w| Ok(w.write_all(text.as_bytes())?))
        }
        ExportFormat::C => {
            let text = c_header(d, args.damping, args.vtol, band);
            crate::output::atomic::write_atomic(path, |w| Ok(w.write_all(text.as_bytes())?))
        }
    }
}

/// The C header of `--export c`: the count, the times (s) and the amplitudes as
/// `static const` arrays, each number the shortest decimal that reads back to the same
/// double (a C compiler rounds decimal literals correctly), and a comment naming the mode.
fn c_header(d: &Designed, damping: f64, vtol: f64, band: Option<(f64, f64)>) -> String {
    let imp = d.shaper.impulses();
    let list = |values: Vec<f64>| {
        values
            .iter()
            .map(|v| format!("    {v:?}"))
            .collect::<Vec<_>>()
            .join(",\n")
    };
    let designed_for = match (d.label.as_str(), band) {
        ("si", Some((lo, hi))) => format!(
            "band {lo:?} to {hi:?} Hz (geometric centre f = {:?} Hz)",
            d.frequency_hz
        ),
        _ => format!("f = {:?} Hz", d.frequency_hz),
    };
    let count = imp.len();
    [
        format!(
            "/* Input shaper impulse table written by cableride {} (`cableride shaper ... --export c`).",
            env!("CARGO_PKG_VERSION")
        ),
        format!(" * kind: {}", d.label),
        format!(
            " * designed for: {designed_for}, damping ratio zeta = {damping:?}, V_tol = {vtol:?}"
        ),
        " * (V_tol applies to the EI family, si and recommend; other kinds ignore it)".into(),
        format!(" * duration: {:?} s", d.shaper.duration()),
        " * Shaped command: u_shaped(t) = sum_i amplitudes[i] * u(t - times_s[i]).".into(),
        " */".into(),
        "#ifndef CABLERIDE_SHAPER_H".into(),
        "#define CABLERIDE_SHAPER_H".into(),
        String::new(),
        format!("#define CABLERIDE_SHAPER_IMPULSE_COUNT {count}"),
        String::new(),
        "/* Number of impulses. */".into(),
        format!("static const unsigned int cableride_shaper_impulse_count = {count};"),
        String::new(),
        "/* Impulse times, s (the first at 0, non-decreasing). */".into(),
        format!("static const double cableride_shaper_times_s[{count}] = {{"),
        list(imp.iter().map(|i| i.time_s).collect()),
        "};".into(),
        String::new(),
        "/* Impulse amplitudes (dimensionless, summing to 1). */".into(),
        format!("static const double cableride_shaper_amplitudes[{count}] = {{"),
        list(imp.iter().map(|i| i.amplitude).collect()),
        "};".into(),
        String::new(),
        "#endif /* CABLERIDE_SHAPER_H */".into(),
    ]
    .join("\n")
        + "\n"
}

fn shaper_json(d: &Designed, damping: f64) -> Value {
    json!({
        "kind": d.label,
        "frequency_hz": d.frequency_hz,
        "damping": damping,
        "impulses": d.shaper.impulses().iter()
            .map(|i| json!({"time_s": i.time_s, "amplitude": i.amplitude}))
            .collect::<Vec<_>>(),
        "duration_s": d.shaper.duration(),
    })
}

/// A number of the readable output: [`crate::output::human_number_digits`] with 6 significant
/// digits (scientific notation only for very small or large ones: a 1 GHz mode's impulses are
/// nanoseconds apart).
fn num(x: f64) -> String {
    crate::output::human_number_digits(x, 6)
}

fn shaper_text(d: &Designed, damping: f64) -> String {
    let mut s = format!(
        "{} shaper for {} Hz, damping {damping}: {} impulses, duration {} s\n",
        d.label,
        num(d.frequency_hz),
        d.shaper.impulses().len(),
        num(d.shaper.duration())
    );
    s += &format!("  {:>13}  {:>12}\n", "time_s", "amplitude");
    for i in d.shaper.impulses() {
        s += &format!("  {:>13}  {:>12.8}\n", num(i.time_s), i.amplitude);
    }
    s
}

fn sensitivity(designed: &[Designed], band: Option<(f64, f64)>, args: &Args) -> anyhow::Result<()> {
    let centre = designed
        .iter()
        .map(|d| d.frequency_hz)
        .fold(f64::NAN, f64::max);
    let (default_lo, default_hi) = match band {
        Some((lo, hi)) => (0.5 * lo, 1.5 * hi),
        None => (0.5 * centre, 1.5 * centre),
    };
    let from = args.from_hz.unwrap_or(default_lo);
    let to = args.to_hz.unwrap_or(default_hi);
    if !(from.is_finite() && from > 0.0) {
        bail!("--from-hz = {from} Hz is outside (0, ∞)");
    }
    if !(to.is_finite() && to > from) {
        bail!("--to-hz = {to} Hz must be finite and above --from-hz = {from} Hz");
    }
    let points = check_count("--points", args.points, 2, 1_000_000)?;
    let mut labels = Vec::new();
    let mut freqs = Vec::new();
    let mut values = Vec::new();
    let mut series = Vec::new();
    let mut summary = Vec::new();
    for d in designed {
        let curve =
            sensitivity_curve(&d.shaper, args.damping, from, to, points).map_err(flag_error)?;
        labels.extend(std::iter::repeat_n(d.label.clone(), points));
        freqs.extend_from_slice(&curve.frequency_hz);
        values.extend_from_slice(&curve.residual_vibration);
        let worst = curve.residual_vibration.iter().copied().fold(0.0, f64::max);
        summary.push(json!({
            "kind": d.label,
            "frequency_hz": d.frequency_hz,
            "duration_s": d.shaper.duration(),
            "max_residual_vibration": worst,
        }));
        series.push(Series {
            // Shaper names as the figures of `reproduce` write them (ZV, EI, SI).
            label: format!(
                "{} ({} Hz)",
                d.label.to_ascii_uppercase(),
                crate::output::human_number(d.frequency_hz)
            ),
            x: curve.frequency_hz,
            y: curve.residual_vibration,
        });
    }
    let table = Table::new()
        .with_str("shaper", labels)
        .with_f64("frequency_hz", "Hz", freqs)
        .with_f64("residual_vibration", "", values);
    if let Some(path) = &args.out {
        table.write_csv(path)?;
    }
    if let Some(path) = &args.plot {
        let uses_vtol = designed.iter().any(|d| {
            let l = d.label.to_ascii_lowercase();
            l.starts_with("ei") || l.starts_with("si")
        });
        LinePlot {
            decor: sensitivity_decor(band, (band.is_some() || uses_vtol).then_some(args.vtol)),
            title: format!(
                "Sensitivity curves, damping {} (V = 1: as unshaped)",
                args.damping
            ),
            x_label: "mode frequency (Hz)".into(),
            y_label: "residual vibration V (fraction of unshaped)".into(),
            series,
        }
        .render(path)?;
    }
    if args.json {
        emit_json(&json!({ "from_hz": from, "to_hz": to, "points": points, "shapers": summary }))?;
    } else {
        let mut s = format!(
            "Sensitivity from {} Hz to {} Hz ({points} points)\n",
            num(from),
            num(to)
        );
        for v in &summary {
            s += &format!(
                "  {:<6} design {:>12} Hz  duration {:>12} s  max V {:.6}\n",
                v["kind"].as_str().unwrap_or(""),
                num(v["frequency_hz"].as_f64().unwrap_or(f64::NAN)),
                num(v["duration_s"].as_f64().unwrap_or(f64::NAN)),
                v["max_residual_vibration"].as_f64().unwrap_or(f64::NAN),
            );
        }
        emit(&s)?;
    }
    Ok(())
}

fn candidate_json(c: &Candidate, rank: usize) -> Value {
    json!({
        "rank": rank,
        "kind": c.kind.to_string(),
        "meets_tolerance": c.meets_tolerance,
        "design_frequency_hz": c.design_frequency_hz,
        "duration_s": c.duration_s,
        "max_residual_vibration": c.max_residual_vibration,
        "negative_impulses": c.shaper.impulses().iter().any(|i| i.amplitude < 0.0),
        "impulses": c.shaper.impulses().iter()
            .map(|i| json!({"time_s": i.time_s, "amplitude": i.amplitude}))
            .collect::<Vec<_>>(),
    })
}

/// The band LO–HI shaded and V_tol dashed on a sensitivity plot.
fn sensitivity_decor(band: Option<(f64, f64)>, vtol: Option<f64>) -> crate::output::plot::Decor {
    crate::output::plot::Decor {
        x_bands: band
            .map(|(lo, hi)| (lo, hi, format!("band {lo} – {hi} Hz")))
            .into_iter()
            .collect(),
        y_lines: vtol
            .map(|v| (v, format!("V_tol = {v}")))
            .into_iter()
            .collect(),
        ..crate::output::plot::Decor::default()
    }
}

fn recommend(lo: f64, hi: f64, args: &Args) -> anyhow::Result<()> {
    let ranking =
        cableride_shaping::recommend(lo, hi, args.damping, args.vtol).map_err(flag_error)?;
    if let Some(path) = &args.plot {
        // Every ranked candidate's sensitivity over the band and half of it again each side.
        let (from, to) = (
            args.from_hz.unwrap_or(0.5 * lo),
            args.to_hz.unwrap_or(1.5 * hi),
        );
        if !(from.is_finite() && from > 0.0 && to.is_finite() && to > from) {
            bail!("--from-hz = {from} Hz and --to-hz = {to} Hz must satisfy 0 < from < to");
        }
        let points = check_count("--points", args.points, 2, 1_000_000)?;
        let mut series = Vec::new();
        for c in &ranking {
            let curve =
                sensitivity_curve(&c.shaper, args.damping, from, to, points).map_err(flag_error)?;
            series.push(Series {
                label: format!(
                    "{} ({} s)",
                    c.kind.to_string().to_ascii_uppercase(),
                    crate::output::human_number(c.duration_s)
                ),
                x: curve.frequency_hz,
                y: curve.residual_vibration,
            });
        }
        LinePlot {
            decor: sensitivity_decor(Some((lo, hi)), Some(args.vtol)),
            title: format!(
                "Candidates for {lo} – {hi} Hz, damping {}, V_tol {}",
                args.damping, args.vtol
            ),
            x_label: "mode frequency (Hz)".into(),
            y_label: "residual vibration V (fraction of unshaped)".into(),
            series,
        }
        .render(path)?;
    }
    if args.json {
        let list: Vec<Value> = ranking
            .iter()
            .enumerate()
            .map(|(i, c)| candidate_json(c, i + 1))
            .collect();
        return emit_json(&json!({
            "band_hz": [lo, hi],
            "damping": args.damping,
            "v_tol": args.vtol,
            "ranking": list,
        }));
    }
    let mut s = format!(
        "Shapers for {} – {} Hz, damping {}, V_tol {} (shortest first among those meeting it)\n",
        num(lo),
        num(hi),
        args.damping,
        args.vtol
    );
    s += "  rank  kind   meets  design_hz     duration_s  max_V      impulses\n";
    for (i, c) in ranking.iter().enumerate() {
        let negative = c.shaper.impulses().iter().any(|i| i.amplitude < 0.0);
        s += &format!(
            "  {:>4}  {:<6} {:<5}  {:>11}  {:>10}  {:<9.6}  {}{}\n",
            i + 1,
            c.kind.to_string(),
            if c.meets_tolerance { "yes" } else { "no" },
            num(c.design_frequency_hz),
            num(c.duration_s),
            c.max_residual_vibration,
            c.shaper.impulses().len(),
            if negative { " (negative)" } else { "" },
        );
    }
    if !ranking.iter().any(|c| c.meets_tolerance) {
        s += "  none meets V_tol over the band: widen --vtol, narrow --band-hz, or convolve \
              shapers designed for sub-bands\n";
    }
    emit(&s)
}
