//! `bevelforge batch merge`: joins the summaries of a table's shards into
//! one, sorted by row, after checking that they come from the same table,
//! bevelforge version and `--write` selection and cover every row once.

use super::summary::{BatchSummary, RowCounts, RowStatus};
use super::{list_rows, BatchError};
use crate::Error;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Merges the JSON summaries `inputs` and writes the result as
/// `OUT.json` and `OUT.csv` (the extension of `out` is replaced). Refused
/// (exit code 2, nothing written) if rows are missing, duplicated or from
/// another table; [`BatchError::RowsFailed`] (exit code 2, 1 for a bug) after writing
/// if any merged row has status `error`.
pub fn merge_summaries(inputs: &[PathBuf], out: &Path) -> Result<String, Error> {
    let refuse = |message: String| Error::Batch(BatchError::Merge(message));
    let mut summaries = Vec::with_capacity(inputs.len());
    for path in inputs {
        let text = crate::input::read_text(path)?;
        let summary: BatchSummary = serde_json::from_str(&text).map_err(|e| {
            refuse(format!(
                "{}: not a batch summary (batch-summary*.json): {e}",
                path.display()
            ))
        })?;
        summaries.push((path, summary));
    }
    let Some((first_path, first)) = summaries.first() else {
        return Err(refuse("give at least one summary to merge".into()));
    };
    for (path, summary) in &summaries[1..] {
        let differs = [
            ("table_sha256", &first.table_sha256, &summary.table_sha256),
            ("write", &first.write, &summary.write),
            ("bevelforge", &first.bevelforge, &summary.bevelforge),
        ]
        .into_iter()
        .find(|(_, a, b)| a != b);
        let rows_differ = first.table_rows != summary.table_rows;
        if let Some((field, a, b)) = differs {
            return Err(refuse(format!(
                "{} and {} do not belong together: {field} is {a:?} in one and {b:?} in the other (merge the shards of one run of one table)",
                first_path.display(),
                path.display()
            )));
        }
        if rows_differ {
            return Err(refuse(format!(
                "{} and {} do not belong together: table_rows is {} in one and {} in the other",
                first_path.display(),
                path.display(),
                first.table_rows,
                summary.table_rows
            )));
        }
    }

    let table_rows = first.table_rows;
    let mut by_row = BTreeMap::new();
    let mut duplicated = Vec::new();
    for (path, summary) in &summaries {
        for line in &summary.rows {
            if line.row == 0 || line.row > table_rows {
                return Err(refuse(format!(
                    "{}: row {} is outside the table's rows 1 to {table_rows}",
                    path.display(),
                    line.row
                )));
            }
            if let Some((earlier, _)) = by_row.insert(line.row, (*path, line.clone())) {
                duplicated.push(format!(
                    "row {} is in {} and {}",
                    line.row,
                    earlier.display(),
                    path.display()
                ));
            }
        }
    }
    if !duplicated.is_empty() {
        let more = duplicated.len().saturating_sub(5);
        duplicated.truncate(5);
        let tail = if more > 0 {
            format!(" and {more} more")
        } else {
            String::new()
        };
        return Err(refuse(format!(
            "rows given twice: {}{tail}; give each shard's summary once",
            duplicated.join("; ")
        )));
    }
    let missing: Vec<usize> = (1..=table_rows)
        .filter(|r| !by_row.contains_key(r))
        .collect();
    if !missing.is_empty() {
        let hint = first.shard.map_or_else(String::new, |s| {
            format!(
                " (the table was split into {} shards; give all of them)",
                s.count
            )
        });
        return Err(refuse(format!(
            "{} of the table's {table_rows} rows are in no summary: {}{hint}",
            missing.len(),
            list_rows(&missing)
        )));
    }

    let rows: Vec<_> = by_row.into_values().map(|(_, line)| line).collect();
    let merged = BatchSummary {
        shard: None,
        counts: RowCounts::of(&rows),
        rows,
        ..first.clone()
    };
    let dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = out
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("batch-summary");
    let [csv_path, json_path] = merged.write(dir, stem)?;
    let failed: Vec<usize> = merged
        .rows
        .iter()
        .filter(|l| l.status == RowStatus::Error)
        .map(|l| l.row)
        .collect();
    if !failed.is_empty() {
        return Err(BatchError::RowsFailed {
            failed: failed.len(),
            total: merged.rows.len(),
            rows: list_rows(&failed),
            summary: csv_path,
            internal: merged.rows.iter().any(|l| {
                l.error
                    .as_deref()
                    .is_some_and(|e| e.starts_with("internal failure"))
            }),
        }
        .into());
    }
    Ok(format!(
        "merged {} summaries: {table_rows} rows, {} ok, {} skipped, 0 failed\nwrote {}\nwrote {}\n",
        summaries.len(),
        merged.counts.ok,
        merged.counts.skipped,
        csv_path.display(),
        json_path.display()
    ))
}
