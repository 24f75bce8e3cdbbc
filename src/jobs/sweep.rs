//! `bevelforge sweep FILE` and `sweep merge`: the sweep job itself lives in
//! [`crate::sweep`] (grid, points, surfaces, report); these are its entry
//! points.

use crate::sweep::{merge, run_sweep, SweepOptions};
use crate::Error;
use std::path::{Path, PathBuf};

/// Runs the sweep `options` names; returns the text to print.
pub fn sweep_job(options: &SweepOptions) -> Result<String, Error> {
    run_sweep(options)
}

/// Joins shard summaries and writes the surfaces, plots and report into
/// `out` (default: the first summary's folder).
pub fn sweep_merge_job(summaries: &[PathBuf], out: Option<&Path>) -> Result<String, Error> {
    merge(summaries, out)
}
