//! Reading a batch table: a CSV file (one pair per row, headers are the
//! parameter file's dotted keys) or a TOML file holding `[[row]]` tables,
//! each laid out like a whole parameter file.
//!
//! A table that cannot be read as a whole (missing file, bad header, unknown
//! or repeated column, TOML syntax) is refused before anything runs. A row
//! whose values are wrong only fails that row: its error is kept with it.

use super::InputError;
use crate::spec::{self, PairSpec};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The TOML key of the list: each `[[row]]` table is one pair.
pub const LIST_KEY: &str = "row";

/// Folder names may not start with this: the summary files use it.
pub const RESERVED_PREFIX: &str = "batch-summary";

/// A whole table, read and checked row by row.
#[derive(Debug)]
pub struct Table {
    /// The file it was read from.
    pub path: PathBuf,
    /// SHA-256 of the file's bytes (lowercase hex), so shard summaries can
    /// be checked to come from the same table.
    pub sha256: String,
    /// Every row, in table order.
    pub rows: Vec<TableRow>,
}

/// One row of a table.
#[derive(Debug)]
pub struct TableRow {
    /// 1-based row number: data rows of a CSV (header and `#` comment lines
    /// not counted), or `[[row]]` tables of a TOML list, in file order.
    pub number: usize,
    /// Folder name: the row's `name`, else `row-0001` from the row number.
    pub name: String,
    /// Whether the row may write or clean `OUT/NAME`: its name is valid and
    /// no earlier row uses it.
    pub owns_folder: bool,
    /// The row's parameters, or why they cannot be used (naming the field,
    /// the value and what is allowed).
    pub input: Result<PairSpec, String>,
}

/// The folder name a row gets when it names none: `row-0001`, `row-0002`, ...
pub fn automatic_name(number: usize) -> String {
    format!("row-{number:04}")
}

/// Reads a `.csv` or `.toml` table. Errors: the file cannot be read
/// (exit code 2 if missing), or its layout is wrong ([`InputError::Table`]).
pub fn read_table(path: &Path) -> Result<Table, InputError> {
    let bytes = super::read_input_bytes(path)?;
    let refuse = |message: String| InputError::Table {
        path: path.to_path_buf(),
        message,
    };
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let raw_rows = match extension.as_deref() {
        Some("csv") => csv_rows(&bytes).map_err(refuse)?,
        Some("toml") => {
            let text = String::from_utf8(bytes.clone())
                .map_err(|e| refuse(format!("not UTF-8 text ({e})")))?;
            toml_rows(&text).map_err(refuse)?
        }
        _ => {
            return Err(refuse(
                "a batch table is a .csv or a .toml file (the extension tells which)".into(),
            ))
        }
    };
    if raw_rows.is_empty() {
        return Err(refuse("the table has no rows".into()));
    }
    Ok(Table {
        path: path.to_path_buf(),
        sha256: super::sha256_hex(&bytes),
        rows: claim_names(raw_rows),
    })
}

/// A row as read, before names are checked across the table.
struct RawRow {
    /// The name as written, if any.
    given_name: Option<String>,
    input: Result<PairSpec, String>,
}

fn csv_rows(bytes: &[u8]) -> Result<Vec<RawRow>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        // Rows of the wrong length fail alone instead of stopping the reader.
        .flexible(true)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let headers: Vec<String> = reader
        .headers()
        .map_err(|e| format!("cannot read the CSV header: {e}"))?
        .iter()
        .map(|h| h.trim_start_matches('\u{feff}').trim().to_string())
        .collect();
    check_headers(&headers)?;
    let name_column = headers.iter().position(|h| h == "name");

    let mut rows = Vec::new();
    for (index, record) in reader.records().enumerate() {
        let number = index + 1;
        let record = match record {
            Ok(record) => record,
            // Text that is not UTF-8 spoils only its row.
            Err(e) if matches!(e.kind(), csv::ErrorKind::Utf8 { .. }) => {
                rows.push(RawRow {
                    given_name: None,
                    input: Err(format!("row {number}: {e}")),
                });
                continue;
            }
            Err(e) => return Err(format!("cannot read row {number}: {e}")),
        };
        let given_name = name_column
            .and_then(|c| record.get(c))
            .filter(|cell| !cell.is_empty())
            .map(str::to_string);
        let input = if record.len() != headers.len() {
            let line = record.position().map_or(0, |p| p.line());
            Err(format!(
                "line {line}: {} cells, but the header has {} columns",
                record.len(),
                headers.len()
            ))
        } else {
            let mut cells: Vec<(String, String)> = headers
                .iter()
                .cloned()
                .zip(record.iter().map(str::to_string))
                .collect();
            let automatic = automatic_name(number);
            match name_column {
                Some(c) if given_name.is_none() => cells[c].1 = automatic,
                Some(_) => {}
                None => cells.push(("name".into(), automatic)),
            }
            // The batch's files come from its own --write; a row's
            // output.formats is not read (README, Exchange files), so a bad
            // one cannot fail the row.
            cells.retain(|(key, _)| key != "output.formats");
            spec::parse_flat(&cells).map_err(|e| e.to_string())
        };
        rows.push(RawRow { given_name, input });
    }
    Ok(rows)
}

/// Every header must be a key, once; every required key needs a column.
fn check_headers(headers: &[String]) -> Result<(), String> {
    if headers.iter().all(|h| h.is_empty()) {
        return Err(
            "the table is empty: its first line must name the parameter keys (e.g. pair.module)"
                .into(),
        );
    }
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (index, header) in headers.iter().enumerate() {
        let column = index + 1;
        if header.is_empty() {
            return Err(format!(
                "column {column} has no header (a parameter key such as pair.module)"
            ));
        }
        spec::check_key(header).map_err(|e| format!("column {column}: {e}"))?;
        if let Some(first) = seen.insert(header, column) {
            return Err(format!(
                "column {column}: `{header}` is already column {first}; give each key once"
            ));
        }
    }
    for doc in spec::known_keys() {
        if doc.default == "required" && !seen.contains_key(doc.key) {
            return Err(format!(
                "no column for `{}`: it is required ({}, {}), so every row needs it",
                doc.key, doc.meaning, doc.range
            ));
        }
    }
    Ok(())
}

fn toml_rows(text: &str) -> Result<Vec<RawRow>, String> {
    let list = spec::parse_toml_list(text, LIST_KEY).map_err(|e| e.to_string())?;
    let layout = format!(
        "a batch TOML file holds only [[{LIST_KEY}]] tables, each laid out like a parameter file (name, [{LIST_KEY}.pair], [{LIST_KEY}.pinion], [{LIST_KEY}.gear], [{LIST_KEY}.output], [{LIST_KEY}.stated])"
    );
    if let Some(key) = list.other_keys.first() {
        return Err(format!("top-level key `{key}`: {layout}"));
    }
    let items = list
        .items
        .ok_or_else(|| format!("no [[{LIST_KEY}]] tables: {layout}"))?;
    Ok(items
        .into_iter()
        .enumerate()
        .map(|(index, item)| {
            let given_name = item.name;
            let input = match item.spec {
                Ok(mut spec) => {
                    if given_name.is_none() {
                        spec.name = automatic_name(index + 1);
                    }
                    Ok(spec)
                }
                Err(e) => Err(e.to_string()),
            };
            RawRow { given_name, input }
        })
        .collect())
}

/// Gives each row its folder name. A name used by an earlier row (ignoring
/// case, so folders cannot collide on case-insensitive file systems) fails
/// the later row; so does the summary files' prefix.
fn claim_names(raw_rows: Vec<RawRow>) -> Vec<TableRow> {
    let mut owners: HashMap<String, usize> = HashMap::new();
    raw_rows
        .into_iter()
        .enumerate()
        .map(|(index, raw)| {
            let number = index + 1;
            let name = raw
                .given_name
                .clone()
                .unwrap_or_else(|| automatic_name(number));
            let mut input = raw.input;
            let mut owns_folder = spec::is_valid_name(&name);
            if let Some(first) = owners.get(&name.to_lowercase()) {
                owns_folder = false;
                input = Err(format!(
                    "name = \"{name}\": already used by row {first}; each row needs its own folder name (compared ignoring case)"
                ));
            } else if owns_folder && name.starts_with(RESERVED_PREFIX) {
                owns_folder = false;
                input = Err(format!(
                    "name = \"{name}\": allowed names not starting with \"{RESERVED_PREFIX}\" (the summary files use it)"
                ));
            }
            owners.entry(name.to_lowercase()).or_insert(number);
            TableRow {
                number,
                name,
                owns_folder,
                input,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(csv: &str) -> Result<Vec<TableRow>, String> {
        csv_rows(csv.as_bytes()).map(claim_names)
    }

    const HEAD: &str = "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\n";

    #[test]
    fn empty_cells_and_missing_names_get_defaults() {
        let table = rows(&format!("{HEAD},17,35,3,12\nb,17,35,3,\n")).unwrap();
        assert_eq!(table[0].name, "row-0001");
        assert_eq!(table[0].input.as_ref().unwrap().name, "row-0001");
        assert!(table[1]
            .input
            .as_ref()
            .unwrap_err()
            .contains("pair.face_width"));
    }

    #[test]
    fn a_later_duplicate_name_fails_alone() {
        let table = rows(&format!("{HEAD}a,17,35,3,12\nA,17,35,3,12\n")).unwrap();
        assert!(table[0].input.is_ok() && table[0].owns_folder);
        let error = table[1].input.as_ref().unwrap_err();
        assert!(error.contains("already used by row 1"), "{error}");
        assert!(!table[1].owns_folder);
    }

    #[test]
    fn unknown_and_repeated_columns_refuse_the_table() {
        let unknown = rows("name,pair.modul\n").unwrap_err();
        assert!(
            unknown.contains("column 2") && unknown.contains("pair.module"),
            "{unknown}"
        );
        let twice = rows("pair.module,pair.module\n").unwrap_err();
        assert!(twice.contains("already column 1"), "{twice}");
        let missing = rows("name,pair.teeth_pinion,pair.teeth_gear,pair.module\n").unwrap_err();
        assert!(missing.contains("pair.face_width"), "{missing}");
    }

    #[test]
    fn a_short_row_fails_alone() {
        let table = rows(&format!("{HEAD}a,17,35\nb,17,35,3,12\n")).unwrap();
        assert!(table[0].input.as_ref().unwrap_err().contains("3 cells"));
        assert!(table[1].input.is_ok());
    }
}
