//! Turns (key, value) pairs from either input format into a checked
//! [`PairSpec`], using only the key table. Both readers end here, which is
//! why TOML and CSV cannot disagree.

use super::angle;
use super::draft::{Draft, KeywayParts};
use super::error::SpecError;
use super::keys::{self, count_rule, Fallback, Key, Kind, Range, Unit, KEYS, NAME_RULE};
use super::simulation::MeshStiffness;
use super::types::{Keyway, PairSpec, ToothSystem};

/// One value as the input gave it, before the key table gives it meaning.
#[derive(Debug, Clone)]
pub(crate) enum Raw {
    /// A TOML integer or float; `text` as written, for messages.
    Number {
        value: f64,
        text: String,
    },
    /// A TOML string.
    Str(String),
    /// A trimmed, non-empty CSV cell: untyped text, read as whatever the key needs.
    Cell(String),
    Bool(bool),
    /// A TOML value no key accepts, described with its article ("an array").
    Other(&'static str),
}

impl Raw {
    pub fn describe(&self) -> String {
        match self {
            Raw::Number { text, .. } => format!("the number {text}"),
            Raw::Str(text) => format!("the string \"{text}\""),
            Raw::Cell(text) => format!("\"{text}\""),
            Raw::Bool(b) => b.to_string(),
            Raw::Other(kind) => (*kind).to_string(),
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Given {
    No,
    /// Named with an empty CSV cell: use the default.
    Empty,
    Value,
}

/// Collects values key by key, in input order, then completes and checks the spec.
pub(crate) struct Builder {
    draft: Draft,
    given: Vec<Given>, // indexed like KEYS
}

impl Builder {
    pub fn new() -> Self {
        Builder {
            draft: Draft::new(),
            given: vec![Given::No; KEYS.len()],
        }
    }

    /// Applies one input value; `None` means the key was named but left empty.
    pub fn give(&mut self, name: &str, value: Option<Raw>) -> Result<(), SpecError> {
        let (index, key) = keys::find(name).ok_or_else(|| SpecError::UnknownKey {
            key: name.to_string(),
            suggestion: keys::suggest(name),
        })?;
        if self.given[index] != Given::No {
            // Only a CSV row can say a key twice; TOML rejects duplicates as syntax.
            return Err(SpecError::Inconsistent {
                keys: name.to_string(),
                message: "given in two columns".into(),
            });
        }
        self.given[index] = match value {
            Some(raw) => {
                apply(&mut self.draft, key, &raw)?;
                Given::Value
            }
            None => Given::Empty,
        };
        Ok(())
    }

    /// Fills in defaults (missing required keys are errors, in table order),
    /// then checks the rules that involve more than one key.
    pub fn finish(mut self) -> Result<PairSpec, SpecError> {
        for (key, given) in KEYS.iter().zip(&self.given) {
            if *given == Given::Value {
                continue;
            }
            match key.fallback() {
                Fallback::Required => {
                    return Err(SpecError::Missing {
                        key: key.name.to_string(),
                    })
                }
                Fallback::Unset => {}
                Fallback::Text(text) => apply(&mut self.draft, key, &Raw::Cell(text))?,
            }
        }
        self.draft.spec.given = KEYS
            .iter()
            .zip(&self.given)
            .filter(|(_, g)| **g == Given::Value)
            .map(|(k, _)| k.name)
            .collect();
        let given = &self.given;
        let was_given =
            |name: &str| keys::find(name).is_some_and(|(index, _)| given[index] == Given::Value);
        check_together(self.draft, &was_given)
    }
}

/// `given(key)`: whether the input gave `key` a value (not just its default).
fn check_together(draft: Draft, given: &dyn Fn(&str) -> bool) -> Result<PairSpec, SpecError> {
    let Draft {
        mut spec,
        pinion_keyway,
        gear_keyway,
    } = draft;
    super::simulation::check_drives(&spec.simulation, given)?;
    let pair = &spec.pair;
    if pair.thickness_factor != 0.0 && pair.tooth_system != ToothSystem::Gleason {
        return Err(SpecError::Inconsistent {
            keys: "pair.thickness_factor, pair.tooth_system".into(),
            message: format!(
                "thickness_factor = {} needs tooth_system = \"gleason\"; use 0 with \"standard\"",
                pair.thickness_factor
            ),
        });
    }
    // The keys documented "< pair.module" (`Range::BelowModule`), checked
    // once the module is known; each refusal names the key as written.
    let below_module = [
        ("pair.backlash", pair.backlash),
        ("pinion.crowning", spec.pinion.crowning),
        ("pinion.profile_relief", spec.pinion.profile_relief),
        ("gear.crowning", spec.gear.crowning),
        ("gear.profile_relief", spec.gear.profile_relief),
    ];
    if let Some((key, v)) = below_module.iter().find(|(_, v)| *v >= pair.module) {
        return Err(SpecError::OutOfRange {
            key: (*key).into(),
            value: format!("{} mm", super::error::clip_number(*v)),
            allowed: format!(
                ">= 0 mm and < pair.module ({} mm)",
                super::error::clip_number(pair.module)
            ),
        });
    }
    if let (Some(t1), Some(t2)) = (spec.load.torque_pinion, spec.load.torque_gear) {
        return Err(SpecError::Inconsistent {
            keys: "load.torque_pinion, load.torque_gear".into(),
            message: format!(
                "both torques are given ({t1} and {t2}); give one, the other follows from the ratio"
            ),
        });
    }
    spec.pinion.keyway = keyway("pinion", pinion_keyway)?;
    spec.gear.keyway = keyway("gear", gear_keyway)?;
    Ok(spec)
}

fn keyway(section: &str, parts: KeywayParts) -> Result<Option<Keyway>, SpecError> {
    let lonely = match (parts.width, parts.depth) {
        (Some(width), Some(depth)) => return Ok(Some(Keyway { width, depth })),
        (None, None) => return Ok(None),
        (Some(_), None) => "width",
        (None, Some(_)) => "depth",
    };
    Err(SpecError::Inconsistent {
        keys: format!("{section}.keyway_width, {section}.keyway_depth"),
        message: format!("only the keyway {lonely} is given; give both or neither"),
    })
}

/// Reads `raw` by the rules of `key` and stores it in the draft.
fn apply(draft: &mut Draft, key: &Key, raw: &Raw) -> Result<(), SpecError> {
    let name = key.name;
    match key.kind {
        Kind::Real {
            unit, range, slot, ..
        } => *slot(draft) = read_real(name, unit, range, raw)?,
        Kind::MaybeReal { unit, range, slot } => {
            *slot(draft) = Some(read_real(name, unit, range, raw)?)
        }
        Kind::MaybeStiffness { unit, range, slot } => {
            *slot(draft) = Some(read_stiffness(name, unit, range, raw)?)
        }
        Kind::Count { min, max, slot } => *slot(draft) = read_count(name, min, max, raw)?,
        Kind::Flag { slot, .. } => *slot(draft) = read_flag(name, raw)?,
        Kind::Choice { names, set, .. } => {
            let text = read_text(name, raw)?;
            if !set(draft, text) {
                return Err(SpecError::BadEnum {
                    key: name.into(),
                    value: text.into(),
                    allowed: names,
                });
            }
        }
        Kind::List { names, set, .. } => {
            let text = read_text(name, raw)?;
            let items: Vec<&str> = text.split(',').map(str::trim).collect();
            if items.iter().any(|i| i.is_empty()) {
                // "report," has an empty entry: say so with the value as
                // written, not `""` as if the user had written that.
                return Err(SpecError::OutOfRange {
                    key: name.into(),
                    value: format!("\"{}\"", super::error::clip(text)),
                    allowed: format!(
                        "a comma-separated list of {} without empty entries",
                        names.join(", ")
                    ),
                });
            }
            if let Some(bad) = items.iter().find(|i| !names.contains(i)) {
                return Err(SpecError::BadEnum {
                    key: name.into(),
                    value: (*bad).into(),
                    allowed: names,
                });
            }
            set(draft, &items);
        }
        Kind::Expr { slot, .. } => *slot(draft) = read_expr(name, raw)?,
        Kind::MaybeExpr { slot, .. } => *slot(draft) = Some(read_expr(name, raw)?),
        Kind::Name { slot, .. } => {
            let text = read_text(name, raw)?;
            if !keys::is_valid_name(text) {
                return Err(SpecError::OutOfRange {
                    key: name.into(),
                    value: format!("\"{}\"", super::error::clip(text)),
                    allowed: NAME_RULE.into(),
                });
            }
            *slot(draft) = text.to_string();
        }
    }
    Ok(())
}

fn wrong_type(name: &str, expected: &'static str, raw: &Raw) -> SpecError {
    SpecError::WrongType {
        key: name.into(),
        expected,
        found: raw.describe(),
    }
}

/// Returns the value converted to mm or rad, after checking it in the file's unit.
fn read_real(name: &str, unit: Unit, range: Range, raw: &Raw) -> Result<f64, SpecError> {
    let (value, text) = match raw {
        Raw::Number { value, text } => (*value, text),
        // Drawings write angles as DMS, which only text can hold.
        Raw::Str(text) | Raw::Cell(text) if unit == Unit::Deg => {
            let degrees = angle::parse_degrees(text).map_err(|reason| SpecError::BadAngle {
                key: name.into(),
                value: text.clone(),
                reason,
            })?;
            (degrees, text)
        }
        Raw::Cell(text) => (
            text.parse()
                .map_err(|_| wrong_type(name, "a number", raw))?,
            text,
        ),
        _ if unit == Unit::Deg => {
            return Err(wrong_type(
                name,
                "an angle (degrees as a number, or DMS text)",
                raw,
            ))
        }
        _ => return Err(wrong_type(name, "a number", raw)),
    };
    if !range.contains(value) {
        return Err(SpecError::OutOfRange {
            key: name.into(),
            value: with_unit(text, unit),
            allowed: range.describe(unit),
        });
    }
    Ok(unit.to_internal(value))
}

/// `-2` becomes `-2 mm`; DMS text already carries its units.
fn with_unit(text: &str, unit: Unit) -> String {
    if text.trim().parse::<f64>().is_ok() {
        format!("{text}{}", unit.suffix())
    } else {
        text.to_string()
    }
}

/// A number (read as [`read_real`]) or the text `fe:PATH` (the path kept
/// as written; the command that uses it reads the table).
fn read_stiffness(
    name: &str,
    unit: Unit,
    range: Range,
    raw: &Raw,
) -> Result<MeshStiffness, SpecError> {
    if let Raw::Str(text) | Raw::Cell(text) = raw {
        if let Some(path) = text.trim().strip_prefix("fe:") {
            let path = path.trim();
            if path.is_empty() {
                return Err(SpecError::OutOfRange {
                    key: name.into(),
                    value: format!("\"{}\"", super::error::clip(text)),
                    allowed: "a stiffness in N/mm, or \"fe:PATH\" with the path of an FE mesh_stiffness.csv".into(),
                });
            }
            return Ok(MeshStiffness::Fe {
                path: path.to_string(),
                table: None,
            });
        }
        if let Raw::Str(_) = raw {
            return Err(wrong_type(name, "a number (N/mm) or \"fe:PATH\"", raw));
        }
    }
    Ok(MeshStiffness::Given(read_real(name, unit, range, raw)?))
}

fn read_count(name: &str, min: u32, max: u32, raw: &Raw) -> Result<u32, SpecError> {
    let (value, text): (f64, &str) = match raw {
        Raw::Number { value, text } => (*value, text),
        Raw::Cell(text) => (
            text.parse()
                .map_err(|_| wrong_type(name, "a whole number", raw))?,
            text,
        ),
        _ => return Err(wrong_type(name, "a whole number", raw)),
    };
    // Spreadsheets write whole numbers as `17.0`, so any integral number is fine.
    if value.fract() == 0.0 && value >= f64::from(min) && value <= f64::from(max) {
        return Ok(value as u32);
    }
    Err(SpecError::OutOfRange {
        key: name.into(),
        value: text.to_string(),
        allowed: count_rule(min, max),
    })
}

fn read_flag(name: &str, raw: &Raw) -> Result<bool, SpecError> {
    match raw {
        Raw::Bool(b) => Ok(*b),
        // Spreadsheets export TRUE/FALSE.
        Raw::Cell(text) if text.eq_ignore_ascii_case("true") => Ok(true),
        Raw::Cell(text) if text.eq_ignore_ascii_case("false") => Ok(false),
        _ => Err(wrong_type(name, "true or false", raw)),
    }
}

/// An expression's text, parsed only when a simulation starts; a bare
/// number is an expression too.
fn read_expr(name: &str, raw: &Raw) -> Result<String, SpecError> {
    Ok(match raw {
        Raw::Number { text, .. } => text.clone(),
        _ => read_text(name, raw)?.trim().to_string(),
    })
}

fn read_text<'r>(name: &str, raw: &'r Raw) -> Result<&'r str, SpecError> {
    match raw {
        Raw::Str(text) | Raw::Cell(text) => Ok(text),
        _ => Err(wrong_type(name, "a string", raw)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_obeys_its_own_rules() {
        let mut draft = Draft::new();
        for key in KEYS {
            if let Fallback::Text(text) = key.fallback() {
                let applied = apply(&mut draft, key, &Raw::Cell(text.clone()));
                assert!(
                    applied.is_ok(),
                    "default {text:?} of {} rejected: {applied:?}",
                    key.name
                );
            }
        }
    }

    #[test]
    fn a_key_given_twice_is_an_error() {
        let mut builder = Builder::new();
        assert!(builder
            .give("pair.module", Some(Raw::Cell("3".into())))
            .is_ok());
        assert!(matches!(
            builder.give("pair.module", None),
            Err(SpecError::Inconsistent { keys, .. }) if keys == "pair.module"
        ));
    }
}
