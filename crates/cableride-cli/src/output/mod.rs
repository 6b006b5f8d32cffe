//! Output plumbing shared by every subcommand: atomic files, tables, plots, stdout.

pub mod animation;
pub mod atomic;
pub mod lock;
#[cfg(feature = "parquet")]
pub mod parquet;
pub mod plot;
pub mod sweep_journal;
pub mod table;

use std::io::Write;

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
