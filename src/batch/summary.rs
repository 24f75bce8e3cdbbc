//! The batch summary: one line per row with its status, key numbers, folder
//! and error, written as `batch-summary.csv` and `batch-summary.json`
//! (each atomically). Numbers carry their unit in the column name; no
//! clock time goes in, so the same table gives the same bytes.

use super::Shard;
use crate::pair::PairResult;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// What happened to a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RowStatus {
    /// Built and written.
    Ok,
    /// Not built: bad input or an internal failure; `error` says which.
    Error,
    /// Left as it was: `--resume` found its folder up to date.
    Skipped,
}

/// One row of the summary. Lengths mm, angles deg, volumes mm^3, the fit
/// bound um; the numbers are empty (CSV) or null (JSON) for a failed row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SummaryLine {
    /// 1-based row number in the table.
    pub row: usize,
    /// Folder name.
    pub name: String,
    /// ok, error or skipped.
    pub status: RowStatus,
    /// Pinion teeth (count).
    pub teeth_pinion: Option<u32>,
    /// Gear teeth (count).
    pub teeth_gear: Option<u32>,
    /// Outer transverse module, mm.
    pub module_mm: Option<f64>,
    /// Pitch cone angle of the pinion, deg.
    pub pitch_angle_pinion_deg: Option<f64>,
    /// Pitch cone angle of the gear, deg.
    pub pitch_angle_gear_deg: Option<f64>,
    /// Outer cone distance Re, mm.
    pub outer_cone_distance_mm: Option<f64>,
    /// Outside (tip) diameter of the pinion, mm.
    pub outside_diameter_pinion_mm: Option<f64>,
    /// Outside (tip) diameter of the gear, mm.
    pub outside_diameter_gear_mm: Option<f64>,
    /// Volume of the pinion solid, mm^3.
    pub volume_pinion_mm3: Option<f64>,
    /// Volume of the gear solid, mm^3.
    pub volume_gear_mm3: Option<f64>,
    /// Largest bound of the distance of any fitted face from the exact tooth, um.
    pub fit_bound_um: Option<f64>,
    /// Triangles of the pinion's STL mesh (count).
    pub triangles_pinion: Option<usize>,
    /// Triangles of the gear's STL mesh (count).
    pub triangles_gear: Option<usize>,
    /// The row's output folder (`OUT/NAME`), empty if it has none.
    pub folder: Option<String>,
    /// The design's warnings (e.g. face width above Re/3), joined by "; ".
    pub warnings: Option<String>,
    /// Why the row failed: names the field, the value and what is allowed.
    pub error: Option<String>,
}

impl SummaryLine {
    /// A row that failed with `message`.
    pub fn failed(row: usize, name: &str, message: String) -> Self {
        SummaryLine {
            row,
            name: name.to_string(),
            status: RowStatus::Error,
            teeth_pinion: None,
            teeth_gear: None,
            module_mm: None,
            pitch_angle_pinion_deg: None,
            pitch_angle_gear_deg: None,
            outer_cone_distance_mm: None,
            outside_diameter_pinion_mm: None,
            outside_diameter_gear_mm: None,
            volume_pinion_mm3: None,
            volume_gear_mm3: None,
            fit_bound_um: None,
            triangles_pinion: None,
            triangles_gear: None,
            folder: None,
            warnings: None,
            error: Some(message),
        }
    }

    /// A row built into `folder`.
    pub fn built(row: usize, result: &PairResult, folder: &Path) -> Self {
        let d = &result.design;
        let [pinion, gear] = &result.members;
        let fit_mm = pinion
            .brep
            .certificate
            .max_deviation
            .max(gear.brep.certificate.max_deviation);
        SummaryLine {
            row,
            name: result.spec.name.clone(),
            status: RowStatus::Ok,
            teeth_pinion: Some(d.pinion.teeth),
            teeth_gear: Some(d.gear.teeth),
            module_mm: Some(d.module),
            pitch_angle_pinion_deg: Some(d.pinion.pitch_angle.to_degrees()),
            pitch_angle_gear_deg: Some(d.gear.pitch_angle.to_degrees()),
            outer_cone_distance_mm: Some(d.outer_cone_distance),
            outside_diameter_pinion_mm: Some(d.pinion.outside_diameter),
            outside_diameter_gear_mm: Some(d.gear.outside_diameter),
            volume_pinion_mm3: Some(pinion.mass.volume),
            volume_gear_mm3: Some(gear.mass.volume),
            fit_bound_um: Some(fit_mm * 1e3),
            triangles_pinion: Some(pinion.mesh.triangles.len()),
            triangles_gear: Some(gear.mesh.triangles.len()),
            folder: Some(folder.display().to_string()),
            warnings: (!d.warnings.is_empty()).then(|| d.warnings.join("; ")),
            error: None,
        }
    }
}

/// How many rows ended how.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct RowCounts {
    /// Rows built and written.
    pub ok: usize,
    /// Rows that failed.
    pub error: usize,
    /// Rows found up to date (`--resume`).
    pub skipped: usize,
}

impl RowCounts {
    /// Counts the statuses of `rows`.
    pub fn of(rows: &[SummaryLine]) -> Self {
        let mut counts = RowCounts::default();
        for line in rows {
            match line.status {
                RowStatus::Ok => counts.ok += 1,
                RowStatus::Error => counts.error += 1,
                RowStatus::Skipped => counts.skipped += 1,
            }
        }
        counts
    }
}

/// The whole summary, as `batch-summary.json` holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchSummary {
    /// bevelforge version that ran the rows.
    pub bevelforge: String,
    /// The table file as given on the command line.
    pub table: String,
    /// SHA-256 of the table file (lowercase hex).
    pub table_sha256: String,
    /// Rows in the whole table (all shards).
    pub table_rows: usize,
    /// The shard these rows are, or null for the whole table.
    pub shard: Option<Shard>,
    /// The files each folder holds: `step,stl,3mf,report,drawing` or a part of it.
    pub write: String,
    /// Rows by status.
    pub counts: RowCounts,
    /// One line per row run, sorted by row number.
    pub rows: Vec<SummaryLine>,
}

impl BatchSummary {
    /// The JSON text (pretty, ending in a newline).
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).expect("summary types serialise");
        text.push('\n');
        text
    }

    /// The CSV text: a header of the [`SummaryLine`] field names, one record per row.
    pub fn to_csv(&self) -> Vec<u8> {
        let mut writer = csv::Writer::from_writer(Vec::new());
        for line in &self.rows {
            // The text cells neutralised (a row name like `=cmd|...`); the
            // JSON keeps them as given.
            let text = |s: &Option<String>| {
                s.as_deref()
                    .map(|t| crate::export::table::neutralise(t).into_owned())
            };
            let safe = SummaryLine {
                name: crate::export::table::neutralise(&line.name).into_owned(),
                folder: text(&line.folder),
                warnings: text(&line.warnings),
                error: text(&line.error),
                ..line.clone()
            };
            writer
                .serialize(&safe)
                .expect("summary lines serialise to CSV");
        }
        let bytes = writer.into_inner().expect("writing to memory cannot fail");
        if !self.rows.is_empty() {
            return bytes;
        }
        // The csv writer emits the header with the first record only, so an
        // empty shard takes the header line of a stand-in record.
        let mut header = BatchSummary {
            rows: vec![SummaryLine::failed(0, "", String::new())],
            ..self.clone()
        }
        .to_csv();
        let end = header
            .iter()
            .position(|&b| b == b'\n')
            .map_or(header.len(), |i| i + 1);
        header.truncate(end);
        header
    }

    /// Writes `STEM.csv` and `STEM.json` in `dir`, each atomically.
    pub fn write(&self, dir: &Path, stem: &str) -> Result<[std::path::PathBuf; 2], Error> {
        let csv_path = dir.join(format!("{stem}.csv"));
        let json_path = dir.join(format!("{stem}.json"));
        // Both or neither: a failure (a full disk) removes the one written.
        crate::export::folder::write_files(
            dir,
            &[
                (format!("{stem}.csv"), self.to_csv()),
                (format!("{stem}.json"), self.to_json().into_bytes()),
            ],
        )?;
        Ok([csv_path, json_path])
    }
}
