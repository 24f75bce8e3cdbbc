//! Reads a TOML parameter file into (key, value) pairs in file order and
//! hands them to the [`Builder`].

use toml::de::{DeInteger, DeTable, DeValue};

use super::build::{Builder, Raw};
use super::error::SpecError;
use super::keys;
use super::types::PairSpec;

/// A dotted key and its value, or the error found at that place in the file.
type Item = Result<(String, Raw), SpecError>;

pub(crate) fn parse(text: &str) -> Result<PairSpec, SpecError> {
    let document = DeTable::parse(text).map_err(|error| syntax_error(text, &error))?;
    parse_table(document.get_ref(), SWEEP_SECTION)
}

/// The top-level `[sweep]` section belongs to `bevelforge sweep`
/// (`crate::sweep::config` reads it); a pair read from the file ignores it.
const SWEEP_SECTION: Option<&str> = Some("sweep");

/// Reads a list of parameter sets: `[[list_key]]` tables, each laid out like
/// a whole parameter file. The outer error is a syntax error, or `list_key`
/// holding something other than tables; each element has its own result.
pub(crate) fn parse_list(text: &str, list_key: &str) -> Result<TomlList, SpecError> {
    let document = DeTable::parse(text).map_err(|error| syntax_error(text, &error))?;
    let mut list = TomlList {
        items: None,
        other_keys: Vec::new(),
    };
    let mut others: Vec<(usize, String)> = Vec::new();
    for (key, value) in document.get_ref() {
        if key.get_ref().as_ref() != list_key {
            others.push((key.span().start, key.get_ref().to_string()));
            continue;
        }
        let not_tables = |found: String| SpecError::WrongType {
            key: list_key.to_string(),
            expected: "an array of tables (`[[...]]` headers)",
            found,
        };
        let DeValue::Array(array) = value.get_ref() else {
            return Err(not_tables(raw(value.get_ref()).describe()));
        };
        let mut items = Vec::with_capacity(array.len());
        for element in array.iter() {
            let DeValue::Table(table) = element.get_ref() else {
                return Err(not_tables(format!(
                    "an array holding {}",
                    raw(element.get_ref()).describe()
                )));
            };
            let name = table.iter().find_map(|(k, v)| match v.get_ref() {
                DeValue::String(s) if k.get_ref().as_ref() == "name" => Some(s.to_string()),
                _ => None,
            });
            items.push(TomlListItem {
                line: line_and_column(text, element.span().start).0,
                name,
                spec: parse_table(table, None),
            });
        }
        list.items = Some(items);
    }
    others.sort();
    list.other_keys = others.into_iter().map(|(_, k)| k).collect();
    Ok(list)
}

/// A TOML file holding a list of parameter sets (see [`parse_list`]).
#[derive(Debug, Clone)]
pub struct TomlList {
    /// The elements in file order; `None` if the list key is absent.
    pub items: Option<Vec<TomlListItem>>,
    /// Top-level keys other than the list key, in file order.
    pub other_keys: Vec<String>,
}

/// One parameter set of a [`TomlList`].
#[derive(Debug, Clone)]
pub struct TomlListItem {
    /// 1-based line of the element's `[[...]]` header in the file.
    pub line: usize,
    /// The element's `name` as written, if it is a string (even when the
    /// element is otherwise invalid), so callers can tell folders apart.
    pub name: Option<String>,
    /// The element read as a parameter file.
    pub spec: Result<PairSpec, SpecError>,
}

/// Reads one parameter file's table (the whole document, or a list element).
/// `skip`: a top-level key left to another reader (`[sweep]`).
fn parse_table(document: &DeTable<'_>, skip: Option<&str>) -> Result<PairSpec, SpecError> {
    // The parsed tables are sorted by key, not by position; sorting by the
    // key's offset restores file order, so the first error reported is the
    // first one in the file.
    let mut items: Vec<(usize, Item)> = Vec::new();
    for (key, value) in document {
        let name: &str = key.get_ref();
        if skip == Some(name) {
            continue;
        }
        match value.get_ref() {
            DeValue::Table(section) if keys::is_section(name) => {
                for (inner_key, inner_value) in section {
                    let full = format!("{name}.{}", inner_key.get_ref());
                    items.push((
                        inner_key.span().start,
                        Ok((full, raw(inner_value.get_ref()))),
                    ));
                }
            }
            other if keys::is_section(name) => {
                let error = SpecError::WrongType {
                    key: name.into(),
                    expected: "a table",
                    found: raw(other).describe(),
                };
                items.push((key.span().start, Err(error)));
            }
            // A quoted key with a dot ("pair.module" = 3) is one key whose
            // name holds the dot, not the key `module` of [pair]: named as
            // written rather than read as pair.module (which then clashed
            // with [pair]'s own as "given in two columns").
            _ if name.contains('.') => {
                let shown = super::error::clip(name);
                let error = SpecError::Inconsistent {
                    keys: format!("\"{shown}\""),
                    message: format!(
                        "a quoted key is one name with a dot in it, not a key of a section; write {shown} = ... unquoted, or the key under its [section]"
                    ),
                };
                items.push((key.span().start, Err(error)));
            }
            // Unknown sections land here too, as "a table" under an unknown key.
            other => items.push((key.span().start, Ok((name.to_string(), raw(other))))),
        }
    }
    items.sort_by_key(|(offset, _)| *offset);

    let mut builder = Builder::new();
    for (_, item) in items {
        let (name, value) = item?;
        builder.give(&name, Some(value))?;
    }
    builder.finish()
}

fn raw(value: &DeValue<'_>) -> Raw {
    match value {
        DeValue::String(text) => Raw::Str(text.to_string()),
        DeValue::Integer(integer) => Raw::Number {
            value: integer_value(integer),
            text: integer.to_string(),
        },
        // An unreadable float becomes nan, which every range rejects.
        DeValue::Float(float) => Raw::Number {
            value: float.as_str().parse().unwrap_or(f64::NAN),
            text: float.to_string(),
        },
        DeValue::Boolean(b) => Raw::Bool(*b),
        DeValue::Datetime(_) => Raw::Other("a date-time"),
        DeValue::Array(_) => Raw::Other("an array"),
        DeValue::Table(_) => Raw::Other("a table"),
    }
}

fn integer_value(integer: &DeInteger<'_>) -> f64 {
    // Beyond i64 is beyond every allowed range, so infinity reports it correctly.
    i64::from_str_radix(integer.as_str(), integer.radix()).map_or(f64::INFINITY, |i| i as f64)
}

fn syntax_error(text: &str, error: &toml::de::Error) -> SpecError {
    let (line, column) = match error.span() {
        Some(span) => line_and_column(text, span.start),
        None => (0, 0),
    };
    let mut message = error.message().trim().to_string();
    // The parser names no key: take it from the offending text (the span
    // covers the repeated key or table header).
    if message.starts_with("duplicate key") {
        if let Some(span) = error.span() {
            let key = text
                .get(span.clone())
                .map(|k| k.trim().trim_matches(|c| c == '[' || c == ']').trim())
                .filter(|k| !k.is_empty());
            if let Some(key) = key {
                message = format!(
                    "duplicate key `{}`: each key may be given once per section",
                    super::error::clip(key)
                );
            }
        }
    }
    SpecError::Syntax {
        line,
        column,
        message,
    }
}

/// 1-based line and column (in characters) of a byte offset.
fn line_and_column(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset).unwrap_or(text);
    let line_start = before.rfind('\n').map_or(0, |at| at + 1);
    (
        before.matches('\n').count() + 1,
        before[line_start..].chars().count() + 1,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_list_reads_each_element_as_a_parameter_file() {
        let text = "[[row]]\nname = \"a\"\n[row.pair]\nteeth_pinion = 17\nteeth_gear = 35\nmodule = 3\nface_width = 12\n\n[[row]]\nname = \"b\"\n[row.pair]\nmodule = -1\n";
        let list = parse_list(text, "row").unwrap();
        assert!(list.other_keys.is_empty());
        let items = list.items.unwrap();
        assert_eq!(items.len(), 2);
        assert_eq!(items[0].spec.as_ref().unwrap().pair.teeth_gear, 35);
        assert_eq!((items[1].line, items[1].name.as_deref()), (9, Some("b")));
        assert!(
            matches!(&items[1].spec, Err(SpecError::OutOfRange { key, .. }) if key == "pair.module")
        );
        let other = parse_list("x = 1\n[pair]\nmodule = 3\n", "row").unwrap();
        assert_eq!(
            (other.items.is_none(), other.other_keys),
            (true, vec!["x".to_string(), "pair".to_string()])
        );
        assert!(matches!(
            parse_list("row = 3\n", "row"),
            Err(SpecError::WrongType { .. })
        ));
    }

    #[test]
    fn line_and_column_count_from_one() {
        assert_eq!(line_and_column("ab\ncd", 0), (1, 1));
        assert_eq!(line_and_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_and_column("°x", 2), (1, 2));
    }
}
