//! The main job: from a parameter file to the files of a pair. Everything is
//! computed in memory first ([`crate::pair`]); only a complete result is
//! written, into a fresh folder that then replaces the old one, so a failed
//! run leaves neither a partial nor a stale output.

use crate::design::stated::Trust;
use crate::export::folder::{write_folder_owning, Owned};
use crate::pair::{build_pair_trusting, output_files_selected, owned_files, Outputs};
use crate::spec::{Orientation, PairSpec};
use crate::Error;
use std::path::Path;

/// The parameter file used when none is given (seed 001's 17:35 pair).
pub const DEFAULT_TEMPLATE: &str = include_str!("../../templates/seed001_17x35.toml");

/// What `bevelforge generate` was asked for beyond the parameter file.
#[derive(Debug, Clone, Copy)]
pub struct GenerateRequest {
    /// Chordal tolerance of the STL meshes, mm (overrides `output.stl_tolerance`).
    pub stl_tolerance: Option<f64>,
    /// Write ASCII STL instead of binary.
    pub ascii: bool,
    /// Pose of the STL meshes (overrides `output.orientation`).
    pub orientation: Option<Orientation>,
    /// The files to write (`--write`); `None`: the file's `output.formats`.
    pub outputs: Option<Outputs>,
    /// Which values the geometry is built from.
    pub trust: Trust,
}

/// `bevelforge generate`: builds both members of `spec` and writes
/// `out/NAME/` (only the files generate and batch own; other jobs' folders
/// stay); returns the text to print.
pub fn generate_job(
    mut spec: PairSpec,
    req: &GenerateRequest,
    out: &Path,
) -> Result<String, Error> {
    if let Some(tol) = req.stl_tolerance {
        if !(tol.is_finite() && (0.0005..=1.0).contains(&tol)) {
            return Err(Error::Spec(crate::spec::SpecError::OutOfRange {
                key: "--stl-tolerance".into(),
                value: format!("{tol} mm"),
                allowed: "0.0005..1 mm".into(),
            }));
        }
        spec.output.stl_tolerance = tol;
    }
    if req.ascii {
        spec.output.stl_ascii = true;
    }
    if let Some(o) = req.orientation {
        spec.output.orientation = o;
    }
    let result = build_pair_trusting(&spec, req.trust)?;
    // The command line's --write wins over the file's output.formats.
    let chosen = req.outputs.unwrap_or_else(|| spec.output.formats.into());
    let files = output_files_selected(&result, &chosen);
    // NAME/ may hold other jobs' folders (check/, ltca/, ...): replace
    // only the files generate and batch write.
    let owned = owned_files();
    let written = write_folder_owning(&out.join(&spec.name), &files, Owned::Names(&owned))?;
    let mut msg = String::new();
    for w in &result.design.warnings {
        msg.push_str(&format!("warning: {w}\n"));
    }
    for mr in &result.members {
        msg.push_str(&format!(
            "{}: {} teeth, {} faces, fit within {:.3} um, volume {:.3} mm^3, {} triangles\n",
            mr.model.member.name(),
            mr.model.tooth.teeth,
            mr.brep.face_names.len(),
            mr.brep.certificate.max_deviation * 1e3,
            mr.mass.volume,
            mr.mesh.triangles.len()
        ));
    }
    for p in written {
        msg.push_str(&format!("wrote {}\n", p.display()));
    }
    Ok(msg)
}
