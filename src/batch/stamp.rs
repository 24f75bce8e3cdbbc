//! The stamp `--resume` reads: each folder a batch writes holds
//! `.bevelforge-batch.json`, with a SHA-256 of the row's normalized input
//! (the parsed parameters, so `17` and `17.0` agree), the bevelforge version
//! and the files chosen with `--write`; plus each file's size and the row's
//! summary numbers, so a skipped row still reports them. It is written with
//! the other files in the same folder swap, so it never outlives them.

use super::summary::SummaryLine;
use crate::design::stated::Trust;
use crate::pair::Outputs;
use crate::spec::PairSpec;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// File name of the stamp inside each row's folder.
pub use crate::pair::STAMP_FILE;

/// Bumped when the stamp's meaning changes, so older stamps never match.
const STAMP_FORMAT: u32 = 1;

/// What a folder was made from and what it holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stamp {
    /// Layout version of this file.
    pub format: u32,
    /// [`input_hash`] of the row that made the folder (lowercase hex).
    pub input_sha256: String,
    /// bevelforge version that made it.
    pub bevelforge: String,
    /// The `--write` selection: `step,stl,3mf,report,drawing` or a part of it.
    pub write: String,
    /// Each output file's name and size in bytes.
    pub files: Vec<(String, u64)>,
    /// The row's summary line when it was built.
    pub line: SummaryLine,
}

/// `step,stl,3mf,report,drawing`, or the part selected, always in that order.
pub fn write_label(outputs: &Outputs) -> String {
    [
        (outputs.step, "step"),
        (outputs.stl, "stl"),
        (outputs.threemf, "3mf"),
        (outputs.report, "report"),
        (outputs.drawing, "drawing"),
    ]
    .iter()
    .filter(|(on, _)| *on)
    .map(|(_, name)| *name)
    .collect::<Vec<_>>()
    .join(",")
}

/// SHA-256 (lowercase hex) of the row's normalized input: the parsed
/// parameters as JSON, the bevelforge version, the `--write` selection and
/// `--trust`. Deterministic across runs, machines and Rust releases.
pub fn input_hash(spec: &PairSpec, outputs: &Outputs, trust: Trust) -> String {
    let input = serde_json::to_string(spec).expect("specs serialise");
    let text = format!(
        "bevelforge-batch-stamp {STAMP_FORMAT}\nbevelforge {}\nwrite {}\ntrust {trust:?}\ninput {input}\n",
        env!("CARGO_PKG_VERSION"),
        write_label(outputs)
    );
    crate::input::sha256_hex(text.as_bytes())
}

/// The stamp file's bytes for a folder holding `files`.
pub fn stamp_bytes(
    hash: &str,
    outputs: &Outputs,
    files: &[(String, Vec<u8>)],
    line: &SummaryLine,
) -> Vec<u8> {
    let stamp = Stamp {
        format: STAMP_FORMAT,
        input_sha256: hash.to_string(),
        bevelforge: env!("CARGO_PKG_VERSION").to_string(),
        write: write_label(outputs),
        files: files
            .iter()
            .map(|(name, bytes)| (name.clone(), bytes.len() as u64))
            .collect(),
        line: line.clone(),
    };
    let mut text = serde_json::to_string_pretty(&stamp).expect("stamps serialise");
    text.push('\n');
    text.into_bytes()
}

/// Largest stamp read, bytes (a real one is well under 2 kB).
const STAMP_MAX_BYTES: u64 = 1 << 20;

/// The stamp of `dir`, if it has a readable one.
pub fn read_stamp(dir: &Path) -> Option<Stamp> {
    // Through the bounded reader: a stamp replaced by a FIFO or a device
    // counts as no stamp rather than blocking the resume.
    let bytes = crate::input::read_bounded(&dir.join(STAMP_FILE), STAMP_MAX_BYTES).ok()?;
    serde_json::from_slice(&bytes).ok()
}

/// The stored summary line if `dir` was made from input `hash` with these
/// outputs and still holds exactly those files at their sizes; else `None`.
pub fn up_to_date(dir: &Path, hash: &str, outputs: &Outputs) -> Option<SummaryLine> {
    let stamp = read_stamp(dir)?;
    let expected = outputs.file_names();
    let fresh = stamp.format == STAMP_FORMAT
        && stamp.input_sha256 == hash
        && stamp.files.len() == expected.len()
        && stamp
            .files
            .iter()
            .zip(&expected)
            .all(|((name, size), want)| {
                name == want
                    && std::fs::metadata(dir.join(name))
                        .is_ok_and(|m| m.is_file() && m.len() == *size)
            });
    fresh.then_some(stamp.line)
}
