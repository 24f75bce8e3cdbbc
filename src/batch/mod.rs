//! `bevelforge batch`: every pair of a table, in parallel, each into its own
//! folder, with a summary of every row.
//!
//! Modules, one job each: [`table`] reads a CSV or TOML table into rows,
//! [`shard`] picks a shard's rows, [`stamp`] tells whether a row's folder is
//! up to date (`--resume`), [`run`] builds and writes the rows, [`progress`]
//! reports them as they finish, [`summary`] writes the batch summary, and
//! [`merge`] joins shard summaries.
//!
//! Memory stays bounded: a row's built pair and file bytes are dropped as
//! soon as its folder is written; only its summary line is kept.

pub mod merge;
pub mod progress;
pub mod run;
pub mod shard;
pub mod stamp;
pub mod summary;
pub mod table;

pub use merge::merge_summaries;
pub use run::{owned_files, run_batch, BatchOptions};
pub use shard::{Shard, ShardChoice};

use std::path::PathBuf;

/// Why a batch (or a merge) stopped or did not fully succeed.
#[derive(Debug, thiserror::Error)]
pub enum BatchError {
    /// The table cannot be read at all (exit code 2): nothing was run.
    #[error("{}: {message}", .path.display())]
    Table {
        /// The table file.
        path: PathBuf,
        /// What is wrong, naming the column or line.
        message: String,
    },
    /// Some rows failed (exit code 2, or 1 if a row hit an internal
    /// failure, a bug); the others were written, and the summary lists
    /// every row.
    #[error("{failed} of {total} rows failed ({rows}); {} lists every row with its error", .summary.display())]
    RowsFailed {
        /// Rows with status `error`.
        failed: usize,
        /// Rows run (this shard's, with `--shard`).
        total: usize,
        /// The failed rows' numbers, abbreviated when many.
        rows: String,
        /// The summary file (CSV).
        summary: PathBuf,
        /// Whether a row failed by a bug rather than its input or the disk.
        internal: bool,
    },
    /// Shard summaries that do not fit together (exit code 2): nothing was written.
    #[error("{0}")]
    Merge(String),
    /// `--shard auto` found no cluster array, or its variables disagree
    /// (exit code 2, before any work); the message names the variable.
    #[error("{0}")]
    Shard(String),
    /// The worker threads could not be started (exit code 1).
    #[error("cannot start {jobs} worker threads: {message}")]
    Threads {
        /// Threads asked for.
        jobs: usize,
        /// What the thread pool said.
        message: String,
    },
}

impl BatchError {
    /// Process exit code: 2 for input that cannot be used and for rows
    /// failed by their input or the disk, 1 for a bug.
    pub fn exit_code(&self) -> i32 {
        match self {
            BatchError::Table { .. } | BatchError::Merge(_) | BatchError::Shard(_) => 2,
            BatchError::RowsFailed {
                internal: false, ..
            } => 2,
            BatchError::RowsFailed { internal: true, .. } | BatchError::Threads { .. } => 1,
        }
    }
}

/// "3, 17, 42" for a few row numbers; the first ten and a count for many.
pub(crate) fn list_rows(rows: &[usize]) -> String {
    const SHOWN: usize = 10;
    let word = if rows.len() == 1 { "row" } else { "rows" };
    let shown: Vec<String> = rows.iter().take(SHOWN).map(|r| r.to_string()).collect();
    let more = rows.len().saturating_sub(SHOWN);
    if more > 0 {
        format!("{word} {} and {more} more", shown.join(", "))
    } else {
        format!("{word} {}", shown.join(", "))
    }
}

/// Lowercase hex of a SHA-256 digest of `bytes`.
pub(crate) fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}
