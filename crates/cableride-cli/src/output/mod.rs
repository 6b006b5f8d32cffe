//! Output plumbing shared by every subcommand: atomic files, tables, plots, stdout.

pub mod animation;
pub mod atomic;
pub mod bar_chart;
pub mod lock;
pub mod modes_plot;
#[cfg(feature = "parquet")]
pub mod parquet;
pub mod plot;
pub mod sweep_journal;
pub mod table;

use std::io::Write;

/// A number as human-readable output shows it (issue 14, item 5): at most `4` significant
/// decimals beyond the integer part for ordinary magnitudes, trailing zeros dropped
/// (`30.2`, `0.4747`, `274`, `-1.5`), scientific notation only outside [1e-4, 1e9)
/// (`3.2e-7`). Every readable printer uses it; JSON and tables keep full precision.
pub fn human_number(x: f64) -> String {
    human_number_digits(x, 4)
}

/// [`human_number`] with `significant` significant digits for numbers below 1 in magnitude and
/// `significant` decimals (at least) for larger ones, trailing zeros dropped.
pub fn human_number_digits(x: f64, significant: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    let magnitude = x.abs();
    if !(1e-4..1e9).contains(&magnitude) {
        let text = format!("{x:.prec$e}", prec = significant.saturating_sub(1));
        // 3.200e-7 → 3.2e-7
        return match text.split_once('e') {
            Some((mantissa, exponent)) if mantissa.contains('.') => {
                let m = mantissa.trim_end_matches('0').trim_end_matches('.');
                format!("{m}e{exponent}")
            }
            _ => text,
        };
    }
    // Decimals: enough for `significant` significant digits below 1, and 4 at most above
    // (30.2 m, 274.05 m, 0.4747 Hz, 0.00123).
    let leading = magnitude.log10().floor() as i32;
    let decimals = if leading < 0 {
        (significant as i32 - 1 - leading).max(0) as usize
    } else {
        significant
            .saturating_sub(usize::try_from(leading).unwrap_or(0) + 1)
            .clamp(2, 4)
    };
    let text = format!("{x:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" { "0".into() } else { text }
}

/// A JSON value as readable output shows it: numbers by [`human_number`] (integers as they
/// are), strings without quotes, everything else as JSON.
pub fn human_json(value: &serde_json::Value) -> String {
    match value {
        serde_json::Value::Number(n) if n.is_f64() => {
            n.as_f64().map_or_else(|| n.to_string(), human_number)
        }
        serde_json::Value::String(text) => text.clone(),
        other => other.to_string(),
    }
}

/// Writes `text` (plus a newline) to stdout. A closed pipe surfaces as an
/// [`std::io::ErrorKind::BrokenPipe`] error, which `main` treats as a normal exit.
pub fn emit(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    if !text.ends_with('\n') {
        out.write_all(b"\n")?;
    }
    out.flush()?;
    Ok(())
}

/// Writes `value` as pretty JSON to stdout (one object, then a newline), after
/// [`check_json_finite`]: JSON has no inf or NaN, so serde writes them as `null`, and a null
/// where a number belongs is a wrong answer printed with exit 0 (issue 13, item 7).
pub fn emit_json(value: &serde_json::Value) -> anyhow::Result<()> {
    emit_json_allowing_null(value, &[])
}

/// [`emit_json`] for a command whose output documents further keys as nullable (e.g. `plan`'s
/// `source_candidate` when the optimum is the grid's, `identify --method spectrum`'s refused
/// `damping_ratio`): `null` is allowed under those keys in this document only.
pub fn emit_json_allowing_null(
    value: &serde_json::Value,
    nullable_here: &[&str],
) -> anyhow::Result<()> {
    check_json_finite_allowing(value, nullable_here)?;
    emit(&serde_json::to_string_pretty(value)?)
}

/// Keys whose value may be `null` in JSON output, each documented where it is produced:
/// `distance_to_support_m` (a comparison that rides to the support has no distance),
/// the residual-window cross-checks of the closed-form (`solver.method = "linear"`) runs, and
/// the cable models' optional details (a model without that quantity).
pub const NULLABLE_JSON_KEYS: &[&str] = &[
    "distance_to_support_m",
    "residual_window_max_deg",
    "residual_window_peak_to_peak_deg",
    "truncation_change_m",
    "residual_reference_x_m",
    "residual_mode1_amplitude_m",
    "residual_amplitude_m",
];

/// Refuses a JSON document with a `null` under a key that is not in [`NULLABLE_JSON_KEYS`]:
/// the null came from an inf or NaN the models should have refused (the error names the path,
/// e.g. `support_tension_left_n`).
pub fn check_json_finite(value: &serde_json::Value) -> anyhow::Result<()> {
    check_json_finite_allowing(value, &[])
}

/// [`check_json_finite`] with `nullable_here` allowed as `null` besides [`NULLABLE_JSON_KEYS`].
pub fn check_json_finite_allowing(
    value: &serde_json::Value,
    nullable_here: &[&str],
) -> anyhow::Result<()> {
    fn walk(
        value: &serde_json::Value,
        path: &mut Vec<String>,
        nullable_here: &[&str],
    ) -> anyhow::Result<()> {
        match value {
            serde_json::Value::Null => {
                let key = path.last().map_or("", String::as_str);
                if !NULLABLE_JSON_KEYS.contains(&key) && !nullable_here.contains(&key) {
                    anyhow::bail!(
                        "output {} is not a finite number (inf or NaN): the inputs are outside \
                         the model's range; nothing was printed",
                        path.join(".")
                    );
                }
            }
            serde_json::Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    path.push(format!("[{i}]"));
                    walk(item, path, nullable_here)?;
                    path.pop();
                }
            }
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    path.push(k.clone());
                    walk(v, path, nullable_here)?;
                    path.pop();
                }
            }
            _ => {}
        }
        Ok(())
    }
    walk(value, &mut Vec::new(), nullable_here)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// Issue 13, item 7: a null (an inf or NaN turned into JSON) is refused unless its key is
    /// documented as nullable; the error names the path.
    #[test]
    fn json_with_an_undocumented_null_is_refused() {
        let bad = json!({ "runs": [{ "residual_amplitude_deg": f64::NAN }] });
        let e = check_json_finite(&bad).unwrap_err().to_string();
        assert!(e.contains("runs.[0].residual_amplitude_deg"), "{e}");
        let ok = json!({ "rows": [{ "distance_to_support_m": f64::NAN, "span_m": 137.0 }] });
        assert!(check_json_finite(&ok).is_ok());
        assert!(emit_json(&json!({ "tension_n": f64::INFINITY })).is_err());
        // A key one command documents as nullable is allowed there only.
        let refused = json!({ "damping_ratio": f64::NAN });
        assert!(check_json_finite(&refused).is_err());
        assert!(check_json_finite_allowing(&refused, &["damping_ratio"]).is_ok());
    }
}

#[cfg(test)]
mod human_number_tests {
    use super::{human_number, human_number_digits};

    #[test]
    fn numbers_read_naturally() {
        // Reference: the decimals a person writes (issue 14, item 5: 30.2 m, not 3.02331e1).
        assert_eq!(human_number(30.2331), "30.23");
        assert_eq!(human_number(30.2), "30.2");
        assert_eq!(human_number(274.0), "274");
        assert_eq!(human_number(201.24907331328234), "201.25");
        assert_eq!(human_number(0.4747127161641703), "0.4747");
        assert_eq!(human_number(0.0003588987565363174), "0.0003589");
        assert_eq!(human_number(-1.5), "-1.5");
        assert_eq!(human_number(0.0), "0");
        assert_eq!(human_number(-1e-20), "-1e-20");
        assert_eq!(human_number(3.2e-7), "3.2e-7");
        assert_eq!(human_number(2.5e12), "2.5e12");
        assert_eq!(human_number(f64::NAN), "NaN");
        assert_eq!(human_number_digits(1.0532968190436065, 6), "1.0533");
        assert_eq!(human_number_digits(1.0532968190436065e-9, 6), "1.0533e-9");
    }
}
