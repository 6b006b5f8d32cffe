//! Dotted keys: reading a scenario from TOML text (errors give the key and the line of the
//! text as written), writing it back, and changing one key by its dotted path
//! (`command.max_velocity`), the mechanism behind `--set` and the sweeps.

use super::Scenario;
use crate::error::Error;

/// A mutable f64 scenario field (plain or optional).
enum NumberSlot<'a> {
    Plain(&'a mut f64),
    Optional(&'a mut Option<f64>),
}

impl NumberSlot<'_> {
    fn set(self, value: f64) {
        match self {
            NumberSlot::Plain(v) => *v = value,
            NumberSlot::Optional(v) => *v = Some(value),
        }
    }
}

/// Where in a TOML text an error points: the dotted key of its line (if it is a `key = value`
/// line) and the 1-based line number.
struct Location {
    key: Option<String>,
    value: Option<String>,
    line: usize,
}

fn locate(text: &str, offset: usize) -> Location {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_text = text.lines().nth(line - 1).unwrap_or("");
    let mut section = None;
    for l in before.lines() {
        let t = l.trim();
        if t.starts_with('[') && t.ends_with(']') {
            section = Some(t.trim_matches(|c| c == '[' || c == ']').trim().to_string());
        }
    }
    let trimmed = line_text.trim();
    let value = if trimmed.starts_with('[') {
        None
    } else {
        trimmed.split_once('=').map(|(_, v)| shorten(v.trim()))
    };
    let key = if trimmed.starts_with('[') {
        Some(
            trimmed
                .trim_matches(|c| c == '[' || c == ']')
                .trim()
                .to_string(),
        )
    } else {
        trimmed.split_once('=').map(|(k, _)| {
            let k = k.trim();
            match &section {
                Some(s) => format!("{s}.{k}"),
                None => k.to_string(),
            }
        })
    };
    Location { key, value, line }
}

/// `text` cut to at most 60 characters (an error line quotes the value, not a whole array).
fn shorten(text: &str) -> String {
    if text.chars().count() <= 60 {
        text.to_string()
    } else {
        format!("{}…", text.chars().take(59).collect::<String>())
    }
}

/// The TOML parser's message with serde's Rust type names said in the scenario's terms.
fn plain_message(message: &str) -> String {
    crate::error::shorten_numbers(message)
        .replace("expected f64", "expected a number")
        .replace("expected u64", "expected a whole number in [0, 2^64)")
        .replace("expected usize", "expected a whole number ≥ 0")
        .replace("expected a boolean", "expected true or false")
}

impl Scenario {
    /// Parses a scenario from TOML text; missing keys take their defaults, unknown keys and
    /// wrong types are errors (the message gives the line and the key).
    pub fn from_toml_str(text: &str) -> Result<Self, Error> {
        toml::from_str(text).map_err(|e: toml::de::Error| toml_error(text, &e))
    }

    /// The scenario as TOML text (every key, in section order; unset optional keys omitted).
    ///
    /// # Errors
    /// [`Error::Toml`] if the serializer fails (it has no reason to for these plain
    /// sections; the error is reported rather than replaced by an empty text).
    pub fn to_toml_string(&self) -> Result<String, Error> {
        toml::to_string_pretty(self).map_err(|e| Error::Toml {
            key: None,
            value: None,
            line: None,
            message: e.to_string(),
        })
    }

    /// Sets the key at dotted path `key` (`section.field`) from `value` written as a TOML
    /// value (`0.4`, `true`, `"zvd"`; bare words are taken as strings, so `zvd` works). An
    /// empty value resets the key to its default (unsets an optional key such as
    /// `cable.length`). Errors name the key.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), Error> {
        // Fast path for sweeps: plain numbers into f64 keys skip the TOML round trip
        // (~20 µs → ~50 ns); `set_via_toml` is the reference the tests compare it with.
        if let Ok(number) = value.trim().parse::<f64>()
            && let Some(slot) = self.number_slot(key)
        {
            slot.set(number);
            return Ok(());
        }
        self.set_via_toml(key, value)
    }

    /// Sets the f64 key at dotted path `key` to `value` (same as [`Scenario::set`] with the
    /// number written out).
    pub fn set_number(&mut self, key: &str, value: f64) -> Result<(), Error> {
        match self.number_slot(key) {
            Some(slot) => {
                slot.set(value);
                Ok(())
            }
            None => self.set_via_toml(key, &value.to_string()),
        }
    }

    /// The f64 field at `key`, if `key` names one.
    fn number_slot(&mut self, key: &str) -> Option<NumberSlot<'_>> {
        use NumberSlot::{Optional as O, Plain as P};
        let (c, r, m) = (&mut self.cable, &mut self.robot, &mut self.command);
        let (w, sh, so) = (&mut self.counterweight, &mut self.shaper, &mut self.solver);
        Some(match key {
            "cable.span" => O(&mut c.span),
            "cable.length" => O(&mut c.length),
            "cable.sag" => O(&mut c.sag),
            "cable.height_difference" => P(&mut c.height_difference),
            "cable.slope_deg" => P(&mut c.slope_deg),
            "cable.mass_per_length" => O(&mut c.mass_per_length),
            "cable.axial_stiffness" => O(&mut c.axial_stiffness),
            "cable.damping_ratio" => O(&mut c.damping_ratio),
            "robot.m_t" => P(&mut r.m_t),
            "robot.m_act" => P(&mut r.m_act),
            "robot.l_up" => P(&mut r.l_up),
            "robot.l_low" => P(&mut r.l_low),
            "robot.l_act" => P(&mut r.l_act),
            "robot.pulley_inertia" => P(&mut r.pulley_inertia),
            "robot.roll_inertia" => O(&mut r.roll_inertia),
            "robot.damping_ratio" => P(&mut r.damping_ratio),
            "robot.gravity" => P(&mut r.gravity),
            "command.distance" => P(&mut m.distance),
            "command.max_velocity" => P(&mut m.max_velocity),
            "command.max_acceleration" => P(&mut m.max_acceleration),
            "command.start_arc_length" => O(&mut m.start_arc_length),
            "command.start_time" => P(&mut m.start_time),
            "counterweight.initial_l_act" => P(&mut w.initial_l_act),
            "counterweight.transition_start_time" => P(&mut w.transition_start_time),
            "counterweight.max_velocity" => P(&mut w.max_velocity),
            "counterweight.max_acceleration" => P(&mut w.max_acceleration),
            "counterweight.lowering_delay" => P(&mut w.lowering_delay),
            "counterweight.final_l_act" => P(&mut w.final_l_act),
            "shaper.frequency_hz" => O(&mut sh.frequency_hz),
            "shaper.damping" => O(&mut sh.damping),
            "shaper.v_tol" => P(&mut sh.v_tol),
            "solver.relative_tolerance" => P(&mut so.relative_tolerance),
            "solver.absolute_tolerance" => P(&mut so.absolute_tolerance),
            "solver.fixed_step" => P(&mut so.fixed_step),
            "solver.residual_window_periods" => P(&mut so.residual_window_periods),
            "solver.sample_interval" => P(&mut so.sample_interval),
            _ => return None,
        })
    }

    /// [`Scenario::set`] through a TOML round trip (every key, every type).
    pub(crate) fn set_via_toml(&mut self, key: &str, value: &str) -> Result<(), Error> {
        let Some((section, field)) = key.split_once('.') else {
            return Err(Error::UnknownKey {
                key: key.into(),
                reason: "keys are written section.field, e.g. command.distance".into(),
            });
        };
        let mut root = toml::Table::try_from(&*self).map_err(|e| Error::Toml {
            key: None,
            value: None,
            line: None,
            message: e.to_string(),
        })?;
        let Some(toml::Value::Table(table)) = root.get_mut(section) else {
            return Err(Error::UnknownKey {
                key: key.into(),
                reason: "sections are cable, robot, command, counterweight, shaper, solver".into(),
            });
        };
        let trimmed = value.trim();
        if trimmed.is_empty() {
            table.remove(field);
        } else {
            let parsed = match (parse_value(key, trimmed)?, table.get(field)) {
                // A whole number written as a float (a sweep axis's `1000.0`) into an integer
                // key (`solver.max_steps`): the integer, so integer keys can be swept
                // (issue 13, item 11).
                (toml::Value::Float(x), Some(toml::Value::Integer(_)))
                    if x.fract() == 0.0 && x.abs() < 9.0e15 =>
                {
                    toml::Value::Integer(x as i64)
                }
                (parsed, _) => parsed,
            };
            table.insert(field.into(), parsed);
        }
        let updated: Scenario = root.try_into().map_err(|e: toml::de::Error| {
            let message = e.message().to_string();
            if message.contains("unknown field") {
                Error::UnknownKey {
                    key: key.into(),
                    reason: message,
                }
            } else {
                Error::InvalidValue {
                    key: key.into(),
                    value: value.into(),
                    reason: plain_message(&message),
                }
            }
        })?;
        *self = updated;
        Ok(())
    }

    /// Joins the relative paths of the scenario (`shaper.from_file`) to `dir`, the directory
    /// of the scenario file they were written in, so a scenario file and the shaper file
    /// beside it work from any working directory. Absolute paths are kept. Paths given later
    /// with [`Scenario::set`] (the CLI's `--set`) are not touched: they are relative to the
    /// working directory, as command-line paths are.
    pub fn relative_to(&mut self, dir: &std::path::Path) {
        if let Some(path) = &self.shaper.from_file
            && std::path::Path::new(path).is_relative()
            && !dir.as_os_str().is_empty()
        {
            self.shaper.from_file = Some(dir.join(path).to_string_lossy().into_owned());
        }
    }

    /// Applies `key=value` assignments in order (the CLI's `--set`).
    pub fn apply_overrides<'a>(
        &mut self,
        assignments: impl IntoIterator<Item = &'a str>,
    ) -> Result<(), Error> {
        for a in assignments {
            let Some((k, v)) = a.split_once('=') else {
                return Err(Error::InvalidValue {
                    key: a.into(),
                    value: String::new(),
                    reason: "expected key=value".into(),
                });
            };
            self.set(k.trim(), v)?;
        }
        Ok(())
    }
}

/// The TOML parser's error as [`Error::Toml`], located in `text` (the text as given: its line
/// numbers are the user's).
pub(crate) fn toml_error(text: &str, e: &toml::de::Error) -> Error {
    match e.span().map(|span| locate(text, span.start)) {
        Some(Location { key, value, line }) => Error::Toml {
            key,
            value,
            line: Some(line),
            message: plain_message(e.message()),
        },
        None => Error::Toml {
            key: None,
            value: None,
            line: None,
            message: plain_message(&e.to_string()),
        },
    }
}

/// A `--set` value as a TOML value: TOML syntax (`0.4`, `true`, `"zvd"`, `[1, 2]`), or a bare
/// word taken as a string (`zvd`, `um-zv`, `end_at_far_support`). Anything else — a value that
/// is neither, such as `"zvd` or `[1, 2` — is an error naming the key, not silently a string.
fn parse_value(key: &str, trimmed: &str) -> Result<toml::Value, Error> {
    match toml::from_str::<toml::Table>(&format!("v = {trimmed}")) {
        Ok(mut t) => match t.remove("v") {
            Some(v) if t.is_empty() => Ok(v),
            _ => Err(Error::InvalidValue {
                key: key.into(),
                value: trimmed.into(),
                reason: "expected one TOML value".into(),
            }),
        },
        Err(_) if is_bare_word(trimmed) => Ok(toml::Value::String(trimmed.into())),
        Err(e) => Err(Error::InvalidValue {
            key: key.into(),
            value: trimmed.into(),
            reason: format!("not a TOML value nor a bare word: {}", e.message()),
        }),
    }
}

/// Letters, digits, `-`, `_`, `.` and `/` only (`/` so that a path such as
/// `shaper.from_file=out/si.json` needs no quotes).
fn is_bare_word(text: &str) -> bool {
    !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | '.' | '/'))
}
