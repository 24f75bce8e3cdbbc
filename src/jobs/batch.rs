//! `bevelforge batch TABLE` and `batch merge`: the table job itself lives
//! in [`crate::batch`] (tables, shards, resume stamps, summaries); these are
//! its entry points.

use crate::batch::{merge_summaries, run_batch, BatchOptions};
use crate::Error;
use std::path::{Path, PathBuf};

/// Builds every row of the table `options` names; returns the text to print.
pub fn batch_job(options: &BatchOptions) -> Result<String, Error> {
    run_batch(options)
}

/// Joins shard summaries into `out` (.json and the .csv beside it).
pub fn batch_merge_job(summaries: &[PathBuf], out: &Path) -> Result<String, Error> {
    merge_summaries(summaries, out)
}
