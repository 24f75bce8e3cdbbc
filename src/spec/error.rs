//! The one error a parameter file can get: each names the full dotted key,
//! the value given and what is allowed, so the user can fix it in one go.

/// Why a parameter file or CSV row was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// The text is not valid TOML. `line` and `column` are 1-based (column in
    /// characters); both are 0 if the parser gave no position.
    #[error("TOML syntax error at line {line}, column {column}: {message}")]
    Syntax {
        /// Line, 1-based (0: unknown).
        line: usize,
        /// Column in characters, 1-based (0: unknown).
        column: usize,
        /// The parser's message.
        message: String,
    },

    /// A key or section the table does not know.
    #[error("unknown key `{}`{}", clip(.key), did_you_mean(.suggestion))]
    UnknownKey {
        /// The full dotted key as given.
        key: String,
        /// The closest known key, if one is close.
        suggestion: Option<String>,
    },

    /// A value of the wrong kind, e.g. a string where a number belongs.
    #[error("{key}: expected {expected}, found {}", clip(.found))]
    WrongType {
        /// The full dotted key.
        key: String,
        /// The kind the key takes.
        expected: &'static str,
        /// What was given.
        found: String,
    },

    /// A required key was absent (or its CSV cell was empty).
    #[error("{key} is required (it has no default)")]
    Missing {
        /// The full dotted key (or section) that is missing.
        key: String,
    },

    /// A number outside its allowed range; nan and inf are always outside.
    #[error("{key} = {value}: allowed {allowed}")]
    OutOfRange {
        /// The full dotted key or the option (`--grid`).
        key: String,
        /// The value given, with its unit.
        value: String,
        /// What is allowed, with units.
        allowed: String,
    },

    /// Text that is neither decimal degrees nor degrees-minutes-seconds.
    #[error("{key} = \"{}\" is not an angle: {reason} (write decimal degrees like 20.5, or 31°41'59\" or 31d41m59s)", clip(.value))]
    BadAngle {
        /// The full dotted key.
        key: String,
        /// The text given.
        value: String,
        /// Why it is not an angle.
        reason: String,
    },

    /// A name that is not one of the choices.
    #[error("{key} = \"{}\": allowed {}", clip(.value), quoted_list(.allowed))]
    BadEnum {
        /// The full dotted key.
        key: String,
        /// The name given.
        value: String,
        /// The names allowed.
        allowed: &'static [&'static str],
    },

    /// Keys that are each fine but do not fit together (or a CSV column given twice).
    #[error("{keys}: {message}")]
    Inconsistent {
        /// The keys or options that clash, comma-separated.
        keys: String,
        /// How they clash and what to do.
        message: String,
    },

    /// Work estimated from the inputs (positions, steps, teeth) above a
    /// documented budget; `driver` names the keys or options that set it.
    #[error("{driver}: {estimate}, above the budget of {limit}; {advice}")]
    OverBudget {
        /// The keys or options that set the work.
        driver: String,
        /// The work estimated, with its unit.
        estimate: String,
        /// The budget, with its unit.
        limit: String,
        /// What to change.
        advice: String,
    },

    /// An expression (`[simulation]` drives and loads) that does not parse;
    /// `column` is 1-based, in characters of `value`.
    #[error("{key} = \"{}\": at column {column}: {message}", clip(.value))]
    BadExpression {
        /// The full dotted key.
        key: String,
        /// The expression given.
        value: String,
        /// Column of the error, 1-based, in characters of `value`.
        column: usize,
        /// What is wrong there.
        message: String,
    },
}

impl SpecError {
    /// [`SpecError::OutOfRange`] for `key` (a dotted key or an option such
    /// as `--grid`), the value as given and what is allowed: the one
    /// constructor every refusal of a bad value goes through.
    pub fn out_of_range(key: &str, value: impl ToString, allowed: &str) -> SpecError {
        SpecError::OutOfRange {
            key: key.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// Longest user text echoed whole in a message, characters; a longer one
/// is cut to this many and its length.
pub const ECHO_CHARS: usize = 60;

/// `text` as a message echoes it, the one function every echo goes
/// through: whole up to [`ECHO_CHARS`] characters, else its first
/// [`ECHO_CHARS`] characters and its length (a 10 MB name is not printed
/// back).
pub fn clip(text: &str) -> String {
    let mut chars = text.char_indices();
    match chars.nth(ECHO_CHARS) {
        None => text.to_string(),
        Some((end, _)) => {
            let n = ECHO_CHARS + 1 + chars.count();
            format!("{}... ({n} characters)", &text[..end])
        }
    }
}

/// A number as a message echoes it: its shortest form that reads back to
/// the same `f64`, plain (`3`, `0.25`) while that is short, else with an
/// exponent (`1e300` rather than 301 digits, `1e-300`), cut by [`clip`]
/// like any text.
pub fn clip_number(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() <= 24 {
        return plain;
    }
    clip(&format!("{x:e}"))
}

fn did_you_mean(suggestion: &Option<String>) -> String {
    suggestion
        .as_ref()
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default()
}

fn quoted_list(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(" or ")
}

#[cfg(test)]
mod tests {
    use super::*;

    // Shortest round-trip forms; 1e300 written plain would be 301 digits.
    #[test]
    fn numbers_are_echoed_short() {
        assert_eq!(clip_number(3.0), "3");
        assert_eq!(clip_number(0.25), "0.25");
        assert_eq!(clip_number(1e300), "1e300");
        assert_eq!(clip_number(1e-300), "1e-300");
        assert_eq!(clip_number(f64::NAN), "NaN");
        let long = "x".repeat(61);
        assert_eq!(
            clip(&long),
            format!("{}... (61 characters)", "x".repeat(60))
        );
        assert_eq!(clip(&"y".repeat(60)), "y".repeat(60));
    }

    #[test]
    fn messages_name_key_value_and_allowed() {
        let unknown = SpecError::UnknownKey {
            key: "pair.modul".into(),
            suggestion: Some("pair.module".into()),
        };
        assert_eq!(
            unknown.to_string(),
            "unknown key `pair.modul`; did you mean `pair.module`?"
        );
        let no_guess = SpecError::UnknownKey {
            key: "zzz".into(),
            suggestion: None,
        };
        assert_eq!(no_guess.to_string(), "unknown key `zzz`");
        let range = SpecError::OutOfRange {
            key: "pair.teeth_pinion".into(),
            value: "3".into(),
            allowed: "integers >= 5".into(),
        };
        assert_eq!(
            range.to_string(),
            "pair.teeth_pinion = 3: allowed integers >= 5"
        );
        let choice = SpecError::BadEnum {
            key: "pair.profile".into(),
            value: "x".into(),
            allowed: &["a", "b"],
        };
        assert_eq!(
            choice.to_string(),
            "pair.profile = \"x\": allowed \"a\" or \"b\""
        );
    }
}
