//! Turning library errors into messages that name the user's flag.

use cableride::ParameterError;

/// The CLI flag for a library parameter name: `load_mass` → `--load-mass`.
pub fn flag_name(parameter: &str) -> String {
    format!("--{}", parameter.replace('_', "-"))
}

/// A library [`ParameterError`] reworded to name the flag, e.g.
/// `--span = -1 m is outside (0, ∞)`.
pub fn flag_error(e: ParameterError) -> anyhow::Error {
    let unit = if e.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", e.unit)
    };
    anyhow::anyhow!(
        "{} = {}{unit} is outside {}",
        flag_name(&e.name),
        cableride::error::format_value(e.value),
        e.allowed
    )
}

/// A library error with the parameter names it carries turned into flags: a
/// [`ParameterError`] through [`flag_error`], a catenary that f64 cannot represent as
/// `no catenary found for --length = 1e308 m, --sag = 1 m: …`.
pub fn library_flag_error(e: cableride::Error) -> anyhow::Error {
    match e {
        cableride::Error::Parameter(p) => flag_error(p),
        cableride::Error::CatenaryNoSolution { inputs } => cableride::Error::CatenaryNoSolution {
            inputs: inputs
                .into_iter()
                .map(|(name, value)| (flag_name(&name), value))
                .collect(),
        }
        .into(),
        other => other.into(),
    }
}

/// Checks a count flag (e.g. `--points`) against an inclusive range.
pub fn check_count(flag: &str, value: usize, min: usize, max: usize) -> anyhow::Result<usize> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        anyhow::bail!("{flag} = {value} is outside [{min}, {max}]")
    }
}

/// Largest scenario or sweep file the CLI reads, bytes (16 MiB: the largest sweep file in
/// `scenarios/` is under 2 KiB). Reading stops one byte past it, so `/dev/zero` or a FIFO fed
/// without end is an error after 16 MiB, not an endless read that fills memory.
pub const MAX_INPUT_BYTES: u64 = 16 << 20;

/// The text of the input file `path` (a scenario or sweep file), read through a size cap of
/// [`MAX_INPUT_BYTES`]; `what` names it in errors (`scenario`, `sweep file`).
pub fn read_input_text(path: &std::path::Path, what: &str) -> anyhow::Result<String> {
    use std::io::Read;
    let file = std::fs::File::open(path)
        .map_err(|e| anyhow::anyhow!("reading {what} {}: {e}", path.display()))?;
    let mut bytes = Vec::new();
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| anyhow::anyhow!("reading {what} {}: {e}", path.display()))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        anyhow::bail!(
            "{what} {} is larger than {} MiB: not a scenario (is it a device or a pipe?)",
            path.display(),
            MAX_INPUT_BYTES >> 20
        );
    }
    String::from_utf8(bytes).map_err(|e| {
        anyhow::anyhow!(
            "{what} {}: not UTF-8 text (byte {} is invalid)",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })
}

/// The scenario file at `path`, read as every command reads one: through the size cap of
/// [`read_input_text`], errors on one line naming the file, and its relative paths
/// (`shaper.from_file`) taken relative to the file's directory.
pub fn read_scenario_file(path: &std::path::Path) -> anyhow::Result<cableride::scenario::Scenario> {
    let text = read_input_text(path, "scenario")?;
    // One line: the file, then the key, value, line and reason (issue 13, item 10).
    let mut scenario = cableride::scenario::Scenario::from_toml_str(&text)
        .map_err(|e| anyhow::anyhow!("in scenario {}: {e}", path.display()))?;
    scenario.relative_to(path.parent().unwrap_or(std::path::Path::new("")));
    Ok(scenario)
}
