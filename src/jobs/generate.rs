//! The main job: from a parameter file to the files of a pair. Everything is
//! computed in memory first; only a complete result is written, into a fresh
//! folder that then replaces the old one, so a failed run leaves neither a
//! partial nor a stale output.

use crate::brep::{self, FitCertificate, GearBrep};
use crate::design::stated::{design_spec, Trust};
use crate::design::{Member, PairDesign};
use crate::error::Error;
use crate::export::assembly::{self, PartFrame};
use crate::export::part21::Part21;
use crate::export::{orient, step, stl, threemf};
use crate::mass::{mass_properties, MassProperties};
use crate::mesh::{mesh_gear, Mesh};
use crate::model::{pair_models, GearModel};
use crate::spec::{Orientation, PairSpec};
use serde::Serialize;
use std::path::Path;
use truck_modeling::{Matrix4, Rad, Vector3};

/// Largest distance allowed between a fitted face and the exact tooth, mm
/// (the issue asks for 0.1 um; half of it leaves room for the check's sampling).
pub const FIT_TARGET: f64 = 5e-5;

pub use crate::stress::materials::member_densities;

/// The parameter file used when none is given (seed 001's 17:35 pair).
pub const DEFAULT_TEMPLATE: &str = include_str!("../../templates/seed001_17x35.toml");

/// One member's results.
pub struct MemberResult {
    /// The exact model.
    pub model: GearModel,
    /// Its B-rep.
    pub brep: GearBrep,
    /// Mass properties from the exact faces.
    pub mass: MassProperties,
    /// The STL mesh.
    pub mesh: Mesh,
    /// Its print pose: the planar face it is printed on, chosen by support.
    pub print: orient::PrintPose,
}

/// A built pair.
pub struct PairResult {
    /// The input.
    pub spec: PairSpec,
    /// Derived numbers.
    pub design: PairDesign,
    /// Pinion and gear.
    pub members: [MemberResult; 2],
}

/// Builds everything for `spec` (no files written); stated values that
/// contradict the primary parameters are refused.
pub fn build_pair(spec: &PairSpec) -> Result<PairResult, Error> {
    build_pair_trusting(spec, Trust::Primary)
}

/// [`build_pair`], with [`Trust::Stated`] building from the stated values.
pub fn build_pair_trusting(spec: &PairSpec, trust: Trust) -> Result<PairResult, Error> {
    let design = design_spec(spec, trust)?;
    let [pm, gm] = pair_models(&design, spec)?;
    check_print_faces(spec, [&pm, &gm])?;
    let density = member_densities(spec);
    let build = |model: GearModel, density: f64| -> Result<MemberResult, Error> {
        let brep = if spec.output.exact_edges {
            brep::build_exact_edges(&model, FIT_TARGET)?
        } else {
            brep::build(&model, FIT_TARGET)?
        };
        let mass = mass_properties(&model, density);
        let mesh = mesh_gear(&model, spec.output.stl_tolerance);
        let force = spec.output.print_face[model.member as usize].role();
        let print = orient::choose(
            &model,
            &mesh,
            spec.output.print_overhang.to_degrees(),
            force,
        )
        .expect("forced print faces are checked before the build");
        Ok(MemberResult {
            model,
            brep,
            mass,
            mesh,
            print,
        })
    };
    // The two members share nothing: build them on both cores (the bytes
    // are the same as one after the other).
    let (pinion, gear) = rayon::join(|| build(pm, density[0]), || build(gm, density[1]));
    Ok(PairResult {
        spec: spec.clone(),
        design,
        members: [pinion?, gear?],
    })
}

/// Refuses, before any geometry is built, a forced print face
/// (`output.print_face_*`) that the member's blank does not have.
fn check_print_faces(spec: &PairSpec, models: [&GearModel; 2]) -> Result<(), Error> {
    for model in models {
        let k = model.member as usize;
        let Some(role) = spec.output.print_face[k].role() else {
            continue;
        };
        let faces = orient::rest_faces(model);
        if !faces.iter().any(|f| f.face == role) {
            let mut have: Vec<&str> = faces.iter().map(|f| f.face).collect();
            have.dedup();
            return Err(Error::Spec(crate::spec::SpecError::OutOfRange {
                key: format!("output.print_face_{}", model.member.name()),
                value: role.into(),
                allowed: format!(
                    "auto or a planar face of this {}'s blank: {}",
                    model.member.name(),
                    have.join(", ")
                ),
            }));
        }
    }
    Ok(())
}

/// Rotation that places the gear in the pair frame: its axis in the XZ plane
/// at the shaft angle from +Z, a tooth space of the gear facing the pinion
/// tooth on +X (the spin of [`crate::kinematics::gear_spin`]).
pub fn gear_placement(design: &PairDesign) -> Matrix4 {
    let spin = crate::kinematics::gear_spin(design.gear.teeth);
    Matrix4::from_angle_y(Rad(design.shaft_angle)) * Matrix4::from_angle_z(Rad(spin))
}

/// What `generate` wrote and measured, for the report.
#[derive(Serialize)]
struct MemberReport<'a> {
    member: Member,
    teeth: u32,
    junction_polar_angle: f64,
    undercut_depth: f64,
    /// Distance the generated fillet's end was moved onto the flank at the heel, mm.
    junction_gap: f64,
    top_land_heel: f64,
    top_land_toe: f64,
    octoid_deviation: Option<f64>,
    fit: &'a FitCertificate,
    faces: usize,
    mass: &'a MassProperties,
    stl_triangles: usize,
    stl_volume: f64,
    blank_section: &'a [[f64; 2]],
    /// The face the member is located by: `hub_end`, or `back_face` without a hub.
    locating_face: &'static str,
    /// Mounting distance: apex to the locating face along the axis, mm
    /// (the `mounting_plane` datum of the STEP files).
    mounting_distance_mm: f64,
    /// Apex to the back face along the axis, mm (`mounting_distance` in the
    /// parameter file's blank keys).
    apex_to_back_face_mm: f64,
    /// Crown to back: from the crown (the heel's tip, where face cone meets
    /// back cone) to the locating face along the axis, mm.
    crown_to_back_mm: f64,
    /// Crown to the back face along the axis, mm (equal to `crown_to_back_mm`
    /// without a hub).
    crown_to_back_face_mm: f64,
    /// Apex to crown along the axis, mm.
    apex_to_crown_mm: f64,
    /// The print pose: chosen face, its contact and overhang areas, the other candidates.
    print_pose: &'a orient::PrintPose,
}

#[derive(Serialize)]
struct Report<'a> {
    bevelforge: &'static str,
    units: &'static str,
    name: &'a str,
    input: &'a PairSpec,
    design: &'a PairDesign,
    members: Vec<MemberReport<'a>>,
    gear_placement_in_pair_frame: [[f64; 4]; 4],
    stl_tolerance: f64,
}

/// The JSON report of a built pair.
pub fn report_json(r: &PairResult) -> String {
    let m = gear_placement(&r.design);
    let members = r
        .members
        .iter()
        .map(|mr| MemberReport {
            member: mr.model.member,
            teeth: mr.model.tooth.teeth,
            junction_polar_angle: mr.model.tooth.profile.junction_polar(),
            undercut_depth: mr.model.tooth.profile.undercut_depth,
            junction_gap: mr.model.tooth.profile.junction_gap() * r.design.outer_cone_distance,
            top_land_heel: mr.model.tooth.top_land(1.0),
            top_land_toe: mr.model.tooth.top_land(0.0),
            octoid_deviation: mr.model.tooth.profile.octoid_deviation,
            fit: &mr.brep.certificate,
            faces: mr.brep.face_names.len(),
            mass: &mr.mass,
            stl_triangles: mr.mesh.triangles.len(),
            stl_volume: mr.mesh.volume(),
            blank_section: &mr.model.blank.section,
            locating_face: mr.model.blank.locating_face(),
            mounting_distance_mm: mr.model.blank.mounting_distance(),
            apex_to_back_face_mm: mr.model.blank.back_z,
            crown_to_back_mm: mr.model.blank.mounting_distance()
                - r.design.member(mr.model.member).apex_to_crown,
            crown_to_back_face_mm: mr.model.blank.back_z
                - r.design.member(mr.model.member).apex_to_crown,
            apex_to_crown_mm: r.design.member(mr.model.member).apex_to_crown,
            print_pose: &mr.print,
        })
        .collect();
    let report = Report {
        bevelforge: env!("CARGO_PKG_VERSION"),
        units: "mm, rad, kg; inertia kg mm^2 about the centroid in the member's own frame",
        name: &r.spec.name,
        input: &r.spec,
        design: &r.design,
        members,
        // Row-major: cgmath stores columns, so transpose on the way out.
        gear_placement_in_pair_frame: std::array::from_fn(|i| std::array::from_fn(|j| m[j][i])),
        stl_tolerance: r.spec.output.stl_tolerance,
    };
    let mut s = serde_json::to_string_pretty(&report).expect("report types serialise");
    s.push('\n');
    s
}

/// Which files a run writes. STEP text is the most expensive output, so a
/// file left out here is never computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Outputs {
    /// `pinion.step`, `gear.step` and `pair.step`.
    pub step: bool,
    /// `pinion.stl` and `gear.stl`.
    pub stl: bool,
    /// `pair.3mf`, both members posed for print on one plate.
    pub threemf: bool,
    /// `report.json`.
    pub report: bool,
    /// `pinion.svg` and `gear.svg`, the dimensioned axial-section drawings.
    pub drawing: bool,
}

impl From<crate::spec::FileFormats> for Outputs {
    /// The files `output.formats` names.
    fn from(f: crate::spec::FileFormats) -> Outputs {
        Outputs {
            step: f.step,
            stl: f.stl,
            threemf: f.threemf,
            report: f.report,
            drawing: f.drawing,
        }
    }
}

impl Outputs {
    /// Every file (what `generate` writes).
    pub const ALL: Outputs = Outputs {
        step: true,
        stl: true,
        threemf: true,
        report: true,
        drawing: true,
    };

    /// The file names these outputs produce, in the order they are written.
    pub fn file_names(&self) -> Vec<&'static str> {
        let mut names = Vec::new();
        for (step_name, stl_name) in [("pinion.step", "pinion.stl"), ("gear.step", "gear.stl")] {
            if self.step {
                names.push(step_name);
            }
            if self.stl {
                names.push(stl_name);
            }
        }
        if self.step {
            names.push("pair.step");
        }
        if self.threemf {
            names.push("pair.3mf");
        }
        if self.report {
            names.push("report.json");
        }
        if self.drawing {
            names.extend(["pinion.svg", "gear.svg"]);
        }
        names
    }
}

/// The bytes of every output file of a built pair, by file name.
pub fn output_files(r: &PairResult) -> Vec<(String, Vec<u8>)> {
    output_files_selected(r, &Outputs::ALL)
}

/// The bytes of the selected output files of a built pair, by file name, in
/// the order of [`Outputs::file_names`].
pub fn output_files_selected(r: &PairResult, outputs: &Outputs) -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    let mut parts = Vec::new();
    // Each member's STEP text (the costliest output) and STL on its own
    // core; the files keep their order.
    let member_files = |mr: &MemberResult| {
        let name = mr.model.member.name();
        let mut files = Vec::new();
        let mut part = None;
        if outputs.step {
            let p = member_part(mr);
            files.push((format!("{name}.step"), p.render().into_bytes()));
            part = Some(p);
        }
        if outputs.stl {
            let bytes = member_stl_bytes(&r.spec, mr, &mr.mesh, r.spec.output.stl_ascii);
            files.push((format!("{name}.stl"), bytes));
        }
        (files, part)
    };
    let (pinion, gear) = rayon::join(
        || member_files(&r.members[0]),
        || member_files(&r.members[1]),
    );
    for (member, part) in [pinion, gear] {
        files.extend(member);
        parts.extend(part);
    }
    let mut parts = parts.into_iter();
    if let (Some(pinion), Some(gear)) = (parts.next(), parts.next()) {
        files.push((
            "pair.step".into(),
            pair_step_text(r, pinion, gear).into_bytes(),
        ));
    }
    if outputs.threemf {
        files.push(("pair.3mf".into(), pair_3mf(r)));
    }
    if outputs.report {
        files.push(("report.json".into(), report_json(r).into_bytes()));
    }
    if outputs.drawing {
        // The dimensioned axial-section drawings, pinion.svg and gear.svg.
        let [p, g] = &r.members;
        files.extend(crate::drawing::drawing_files(
            &r.design,
            [&p.model, &g.model],
            &r.spec.name,
        ));
    }
    files
}

/// A member's own STEP file as a part, `pinion.step` or `gear.step` once
/// rendered; the assembly reuses it.
pub fn member_part(mr: &MemberResult) -> Part21 {
    let name = mr.model.member.name();
    let named = step::NamedSolid {
        solid: &mr.brep.solid,
        face_names: &mr.brep.face_names,
    };
    step::part(named, name, &format!("{name}.step"))
}

/// A member's STL (binary, or ASCII with `ascii`) from `mesh`, its own or one
/// at another tolerance, posed as `output.orientation` says (print: on the
/// face `mr`'s print pose chose).
pub fn member_stl_bytes(spec: &PairSpec, mr: &MemberResult, mesh: &Mesh, ascii: bool) -> Vec<u8> {
    let name = mr.model.member.name();
    let posed;
    let mesh = match spec.output.orientation {
        Orientation::Cad => mesh,
        Orientation::Print => {
            posed = orient::posed(mesh, mr.print.face());
            &posed
        }
    };
    if ascii {
        stl::ascii(mesh, name)
    } else {
        stl::binary(mesh)
    }
}

/// `pinion.step` or `gear.step`: one member in its own frame.
pub fn member_step_text(mr: &MemberResult) -> String {
    member_part(mr).render()
}

/// `pair.step` on its own: the assembly of both members' parts.
pub fn assembly_step_text(r: &PairResult) -> String {
    let [p, g] = &r.members;
    pair_step_text(r, member_part(p), member_part(g))
}

/// `pair.step`: an assembly `NAME` of the two members' own files, the pinion
/// at the pair frame's origin and the gear placed in mesh position.
fn pair_step_text(r: &PairResult, pinion: Part21, gear: Part21) -> String {
    let m = gear_placement(&r.design);
    // cgmath stores columns: m[2] is the gear's axis, m[0] its +X.
    let gear_frame = PartFrame {
        origin: [m[3][0], m[3][1], m[3][2]],
        axis: [m[2][0], m[2][1], m[2][2]],
        ref_direction: [m[0][0], m[0][1], m[0][2]],
    };
    let header = step::header_for(&pinion.header, "pair.step");
    let component = |name: &str, step, placement| assembly::Component {
        name: name.into(),
        step,
        placement,
    };
    assembly::assembly(
        &r.spec.name,
        header,
        vec![
            component("pinion", pinion, PartFrame::IDENTITY),
            component("gear", gear, gear_frame),
        ],
    )
    .render()
}

/// Gap between the two members on the 3MF plate, mm.
pub const PLATE_GAP: f64 = 10.0;

/// The members' colours in `pair.3mf`, sRGB: the steel blue of the STEP's
/// flanks for the pinion, the ochre of its fillets for the gear.
pub const PLATE_COLOURS: [[u8; 3]; 2] = [[0x73, 0x99, 0xCC], [0xD9, 0xA6, 0x59]];

/// `pair.3mf`: both members posed for print (each on the face its
/// [`orient::PrintPose`] chose, meshes in their own frame, axis at x = y =
/// 0) and placed side by side on one plate by their build items,
/// `PLATE_GAP` apart, every coordinate >= 0.
fn pair_3mf(r: &PairResult) -> Vec<u8> {
    let [p, g] = &r.members;
    let posed = [p, g].map(|m| orient::posed(&m.mesh, m.print.face()));
    let [rp, rg] = [&posed[0], &posed[1]].map(orient::radius);
    let y = rp.max(rg);
    let at = [[rp, y, 0.0], [2.0 * rp + PLATE_GAP + rg, y, 0.0]];
    let objects: Vec<threemf::Object> = (0..2)
        .map(|k| threemf::Object {
            name: r.members[k].model.member.name(),
            mesh: &posed[k],
            rgb: PLATE_COLOURS[k],
            at: at[k],
        })
        .collect();
    threemf::package(&r.spec.name, &objects)
}

pub use super::input::{read_input_bytes, read_spec, read_text, MAX_INPUT_BYTES};
pub use crate::export::folder::{write_folder, write_folder_owning, Owned};

/// Vector helper kept for the pair frame's documentation tests.
pub fn gear_axis_in_pair_frame(design: &PairDesign) -> Vector3 {
    let m = gear_placement(design);
    Vector3::new(m[2][0], m[2][1], m[2][2])
}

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
    let owned = crate::batch::owned_files();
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
