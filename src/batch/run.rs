//! Running a table: each row is parsed, built, and written into its own
//! folder `OUT/NAME/` by the output module's atomic folder swap (`export::folder`), on a pool of
//! worker threads; a failing row is recorded and the others go on.

use super::progress::Progress;
use super::stamp::{self, STAMP_FILE};
use super::summary::{BatchSummary, RowCounts, RowStatus, SummaryLine};
use super::table::{read_table, TableRow};
use super::{list_rows, BatchError, Shard};
use crate::design::stated::Trust;
use crate::error::Error;
use crate::export::folder::{write_folder_owning, Owned};
use crate::jobs::generate::{build_pair_trusting, output_files_selected, Outputs};
use rayon::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What `bevelforge batch` was asked to do.
#[derive(Debug, Clone)]
pub struct BatchOptions {
    /// The table: a `.csv` or `.toml` file.
    pub table: PathBuf,
    /// Folder that receives one folder per row and the summary.
    pub out: PathBuf,
    /// Worker threads; `None`: one per core.
    pub jobs: Option<usize>,
    /// Skip rows whose folder is up to date with their input.
    pub resume: bool,
    /// Run only this shard's rows.
    pub shard: Option<Shard>,
    /// Which files each folder gets.
    pub outputs: Outputs,
    /// Whether rows build from their stated values (`--trust stated`).
    pub trust: Trust,
}

/// Runs every row (of the shard) and writes the summary. Returns the text
/// to print; [`BatchError::RowsFailed`] (exit code 2, 1 for a bug) if any row failed,
/// after every other row and the summary were written.
pub fn run_batch(options: &BatchOptions) -> Result<String, Error> {
    let started = Instant::now();
    let table = read_table(&options.table)?;
    // A batch killed earlier may have left staging folders even where every
    // row is now skipped (`--resume`): clear those of dead processes.
    // Not in a shard: the other shards may be writing into the same `out`
    // from other machines (a cluster array on a shared file system), whose
    // processes this one cannot see, so their staging would look stale.
    if options.shard.is_none() {
        crate::export::folder::remove_stale_staging(&options.out);
    }
    let table_rows = table.rows.len();
    let rows: Vec<TableRow> = table
        .rows
        .into_iter()
        .enumerate()
        .filter(|(position, _)| options.shard.is_none_or(|s| s.holds(*position)))
        .map(|(_, row)| row)
        .collect();
    std::fs::create_dir_all(&options.out).map_err(|source| Error::Io {
        path: options.out.clone(),
        source,
    })?;

    let jobs = options.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| BatchError::Threads {
            jobs,
            message: e.to_string(),
        })?;
    let progress = Progress::new(rows.len());
    // Each row's built pair and file bytes are dropped inside `run_row`, so
    // only the summary lines accumulate; collect keeps table order.
    let lines: Vec<SummaryLine> = pool.install(|| {
        rows.par_iter()
            .map(|row| {
                let line = run_row_guarded(row, options);
                progress.row_done(&line);
                line
            })
            .collect()
    });
    progress.finish();

    let counts = RowCounts::of(&lines);
    let failed: Vec<usize> = lines
        .iter()
        .filter(|l| l.status == RowStatus::Error)
        .map(|l| l.row)
        .collect();
    let internal = lines.iter().any(|l| {
        l.error
            .as_deref()
            .is_some_and(|e| e.starts_with("internal failure"))
    });
    let summary = BatchSummary {
        bevelforge: env!("CARGO_PKG_VERSION").to_string(),
        table: options.table.display().to_string(),
        table_sha256: table.sha256,
        table_rows,
        shard: options.shard,
        write: stamp::write_label(&options.outputs),
        counts,
        rows: lines,
    };
    let stem = options
        .shard
        .map_or_else(|| "batch-summary".to_string(), |s| s.summary_stem());
    let [csv_path, json_path] = summary.write(&options.out, &stem)?;
    if !failed.is_empty() {
        return Err(BatchError::RowsFailed {
            failed: failed.len(),
            total: summary.rows.len(),
            rows: list_rows(&failed),
            summary: csv_path,
            internal,
        }
        .into());
    }
    Ok(format!(
        "{} rows{}: {} ok, {} skipped (up to date), 0 failed in {:.1} s\nwrote {}\nwrote {}\n",
        summary.rows.len(),
        options
            .shard
            .map_or_else(String::new, |s| format!(" (shard {s} of {table_rows})")),
        counts.ok,
        counts.skipped,
        started.elapsed().as_secs_f64(),
        csv_path.display(),
        json_path.display()
    ))
}

/// [`run_row`], with a panic (a bug) recorded as that row's failure
/// instead of stopping the other rows.
fn run_row_guarded(row: &TableRow, options: &BatchOptions) -> SummaryLine {
    catch_unwind(AssertUnwindSafe(|| run_row(row, options))).unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        SummaryLine::failed(
            row.number,
            &row.name,
            format!("internal failure (a bug, please report it): {what}"),
        )
    })
}

/// Builds one row and writes its folder; the result is dropped on return.
fn run_row(row: &TableRow, options: &BatchOptions) -> SummaryLine {
    let dir = options.out.join(&row.name);
    let spec = match &row.input {
        Ok(spec) => spec,
        Err(message) => return failed(row, &dir, message.clone()),
    };
    if let Err(e) = fe_table_resolves(spec, &options.table) {
        return failed(row, &dir, e.to_string());
    }
    let hash = stamp::input_hash(spec, &options.outputs, options.trust);
    if options.resume {
        if let Some(mut line) = stamp::up_to_date(&dir, &hash, &options.outputs) {
            line.row = row.number;
            line.status = RowStatus::Skipped;
            line.folder = Some(dir.display().to_string());
            return line;
        }
    }
    let result = match build_pair_trusting(spec, options.trust) {
        Ok(result) => result,
        Err(e @ Error::Brep(_)) => return failed(row, &dir, format!("internal failure: {e}")),
        Err(e) => return failed(row, &dir, e.to_string()),
    };
    let line = SummaryLine::built(row.number, &result, &dir);
    let mut files = output_files_selected(&result, &options.outputs);
    drop(result);
    let stamp = stamp::stamp_bytes(&hash, &options.outputs, &files, &line);
    files.push((STAMP_FILE.to_string(), stamp));
    let owned = owned_files();
    match write_folder_owning(&dir, &files, Owned::Names(&owned)) {
        Ok(_) => line,
        Err(e) => failed(row, &dir, e.to_string()),
    }
}

/// A row's `simulation.mesh_stiffness = "fe:PATH"` names an FE stiffness
/// table relative to the batch table `table` (the row's parameter file):
/// read and checked as `bevelforge simulate` reads it
/// (`jobs::simulate::read_fe_stiffness`), so a missing or bad one fails
/// that row (key, value, path) and every other row is still written. The
/// batch builds the solids only, which the table does not change; the
/// row's `report.json` echoes the value as written (relative to the table).
fn fe_table_resolves(spec: &crate::spec::PairSpec, table: &Path) -> Result<(), Error> {
    if let Some(crate::spec::MeshStiffness::Fe { table: None, .. }) =
        &spec.simulation.mesh_stiffness
    {
        crate::jobs::simulate::read_fe_stiffness(spec.clone(), table)?;
    }
    Ok(())
}

/// The files a row's folder `NAME/` holds from `generate` or `batch`
/// (every `--write` choice and the stamp): what they replace or remove.
/// Any other entry (`check/`, `ltca/`, `stress.json`, ...) is another
/// job's and stays.
pub fn owned_files() -> Vec<&'static str> {
    let mut names = Outputs::ALL.file_names();
    names.push(STAMP_FILE);
    names
}

/// The summary line of a failed row. The files an earlier batch wrote for
/// this row (the folder has a stamp) are removed, so no stale output stays,
/// and other jobs' entries stay; a folder without a stamp is not the
/// batch's and is left alone, and so is the folder of a row that does not
/// own its name (a duplicate).
fn failed(row: &TableRow, dir: &Path, mut message: String) -> SummaryLine {
    if row.owns_folder && dir.join(STAMP_FILE).is_file() {
        if let Err(e) = crate::export::folder::remove_owned(dir, &owned_files()) {
            message.push_str(&format!(
                "; the earlier output {} could not be removed: {e}",
                dir.display()
            ));
        }
    }
    SummaryLine::failed(row.number, &row.name, message)
}
