//! `bevelforge check --step A.step B.step`: the mesh-based cross-check job.

use crate::export::folder::write_folder;
use crate::meshcheck::{
    clearance_sweep, pitch_asymmetry, step_text_mesh, MeshCheckError, MeshCheckOptions,
    MeshClearance, TriangleMesh,
};
use crate::Error;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Reads the one solid of a STEP file and tessellates it with chordal
/// tolerance `tol` (mm): the file read here, the parsing in
/// `meshcheck::step_text_mesh`.
fn read_step_mesh(path: &Path, tol: f64) -> Result<TriangleMesh, MeshCheckError> {
    let text = crate::input::read_text(path).map_err(|e| MeshCheckError::Read {
        path: path.display().to_string(),
        what: e.to_string(),
    })?;
    step_text_mesh(&path.display().to_string(), &text, tol)
}

/// What the user gave, in file units (deg, mm).
#[derive(Debug, Clone)]
pub struct MeshCheckRequest {
    /// Pinion and gear STEP files.
    pub files: [PathBuf; 2],
    /// Shaft angle, deg.
    pub shaft_angle_deg: f64,
    /// "z1:z2".
    pub teeth: String,
    /// Tessellation tolerance, mm.
    pub tolerance: f64,
    /// Roll positions.
    pub positions: usize,
    /// Pinion roll range, deg; `None`: one pinion pitch.
    pub range_deg: Option<f64>,
    /// Extra gear turn, deg.
    pub phase_deg: f64,
}

fn parse_teeth(s: &str) -> Result<(u32, u32), Error> {
    let err = || {
        Error::out_of_range(
            "--teeth",
            s.to_string(),
            "Z1:Z2 with whole numbers from 5 to 400, e.g. 17:35",
        )
    };
    let (a, b) = s.split_once(':').ok_or_else(err)?;
    let (a, b): (u32, u32) = (
        a.trim().parse().map_err(|_| err())?,
        b.trim().parse().map_err(|_| err())?,
    );
    if !(5..=400).contains(&a) || !(5..=400).contains(&b) {
        return Err(err());
    }
    Ok((a, b))
}

/// Largest share of a solid's surface a turn of one pitch may move (a
/// keyway, a flat); see [`crate::meshcheck::pitch_asymmetry`].
const MAX_ASYMMETRY: f64 = 0.1;

/// Runs the cross-check and writes OUT/mesh_check/; returns the summary.
pub fn mesh_check_job(r: &MeshCheckRequest, out: &Path) -> Result<String, Error> {
    let (z1, z2) = parse_teeth(&r.teeth)?;
    if !(r.shaft_angle_deg.is_finite() && (1.0..=179.0).contains(&r.shaft_angle_deg)) {
        return Err(Error::out_of_range(
            "--shaft-angle",
            format!("{} deg", r.shaft_angle_deg),
            "1 to 179 deg",
        ));
    }
    if !(r.tolerance.is_finite() && (0.0005..=0.5).contains(&r.tolerance)) {
        return Err(Error::out_of_range(
            "--tolerance",
            format!("{} mm", r.tolerance),
            "0.0005 to 0.5 mm",
        ));
    }
    if !(1..=10_000).contains(&r.positions) {
        return Err(Error::out_of_range(
            "--positions",
            r.positions.to_string(),
            "1 to 10000",
        ));
    }
    if !(r.phase_deg.is_finite() && r.phase_deg.abs() <= 360.0) {
        return Err(Error::out_of_range(
            "--phase",
            format!("{} deg", r.phase_deg),
            "-360 to 360 deg",
        ));
    }
    let range = match r.range_deg {
        Some(d) if d.is_finite() && (0.0..=36_000.0).contains(&d) => d.to_radians(),
        Some(d) => {
            return Err(Error::out_of_range(
                "--range-deg",
                format!("{d} deg"),
                "0 to 36000 deg",
            ))
        }
        None => std::f64::consts::TAU / z1 as f64,
    };
    let read = |p: &PathBuf| {
        read_step_mesh(p, r.tolerance).map_err(|e| match p.exists() {
            true => Error::out_of_range(
                "--step",
                p.display().to_string(),
                &format!("a readable STEP solid ({e})"),
            ),
            false => Error::Io {
                path: p.clone(),
                source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
            },
        })
    };
    let (a, b) = (read(&r.files[0])?, read(&r.files[1])?);
    // A wrong --teeth rolls the gear at the wrong ratio into the pinion
    // and reports a clearance of 0: refuse a count the solid does not have.
    for (mesh, z, file, which) in [(&a, z1, &r.files[0], "Z1"), (&b, z2, &r.files[1], "Z2")] {
        let gap = 10.0 * r.tolerance + 1e-3;
        let moved = pitch_asymmetry(mesh, z, gap).unwrap_or(1.0);
        // A divisor of the true count is a symmetry too: the solid must not
        // also repeat at a half or a third of that pitch.
        let finer = [2, 3]
            .into_iter()
            .find(|k| pitch_asymmetry(mesh, k * z, gap).unwrap_or(1.0) <= MAX_ASYMMETRY);
        if let Some(k) = finer {
            return Err(Error::out_of_range(
                "--teeth",
                r.teeth.clone(),
                &format!(
                    "the tooth counts of the files: {} repeats every 360/{} deg, so it has at least {} teeth ({which} is not its tooth count)",
                    file.display(),
                    k * z,
                    k * z
                ),
            ));
        }
        if moved > MAX_ASYMMETRY {
            return Err(Error::out_of_range(
                "--teeth",
                r.teeth.clone(),
                &format!(
                    "the tooth counts of the files: a turn of 360/{z} deg moves {:.0} % of {}'s surface more than {gap:.4} mm ({which} is not its tooth count)",
                    moved * 100.0,
                    file.display()
                ),
            ));
        }
    }
    let o = MeshCheckOptions {
        shaft_angle: r.shaft_angle_deg.to_radians(),
        teeth_pinion: z1,
        teeth_gear: z2,
        phase: r.phase_deg.to_radians(),
        range,
        positions: r.positions,
    };
    let sweep = clearance_sweep(&a, &b, &o);
    let min = sweep
        .iter()
        .copied()
        .min_by(|x, y| x.distance.total_cmp(&y.distance))
        .ok_or_else(|| Error::out_of_range("--positions", r.positions.to_string(), "at least 1"))?;
    let mut csv = String::from("pinion_roll_rad,distance_mm\n");
    for c in &sweep {
        let _ = writeln!(csv, "{:.9},{:.6}", c.pinion_roll, c.distance);
    }
    #[derive(serde::Serialize)]
    struct Summary<'a> {
        units: &'static str,
        files: [String; 2],
        tolerance: f64,
        triangles: [usize; 2],
        mesh_volumes: [f64; 2],
        options: &'a MeshCheckOptions,
        min_distance: f64,
        at_pinion_roll: f64,
        positions: &'a [MeshClearance],
    }
    let summary = Summary {
        units: "mm, rad",
        files: [
            r.files[0].display().to_string(),
            r.files[1].display().to_string(),
        ],
        tolerance: r.tolerance,
        triangles: [a.triangles.len(), b.triangles.len()],
        mesh_volumes: [a.volume(), b.volume()],
        options: &o,
        min_distance: min.distance,
        at_pinion_roll: min.pinion_roll,
        positions: &sweep,
    };
    let mut json = serde_json::to_string_pretty(&summary).expect("summary serialises");
    json.push('\n');
    let written = write_folder(
        &out.join("mesh_check"),
        &[
            ("mesh_check.json".into(), json.into_bytes()),
            ("clearance.csv".into(), csv.into_bytes()),
        ],
    )?;
    let mut m = format!(
        "meshes: {} and {} triangles at {} mm (volumes {:.3} and {:.3} mm^3)\nsmallest clearance {:.5} mm at pinion roll {:.4} deg over {} positions (0 means touching or overlapping)\n",
        a.triangles.len(),
        b.triangles.len(),
        r.tolerance,
        a.volume(),
        b.volume(),
        min.distance,
        min.pinion_roll.to_degrees(),
        sweep.len(),
    );
    for p in written {
        let _ = writeln!(m, "wrote {}", p.display());
    }
    Ok(m)
}
