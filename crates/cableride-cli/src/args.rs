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
