//! The files of a built pair, as bytes: each member's STEP and STL, the
//! `pair.step` assembly, the `pair.3mf` print plate, `report.json` and the
//! axial-section drawings; which of them a run writes ([`Outputs`]) and
//! which names of a pair's folder `generate` and `batch` own.

use super::{gear_placement, MemberResult, PairResult};
use crate::brep::FitCertificate;
use crate::design::{Member, PairDesign};
use crate::export::assembly::{self, PartFrame};
use crate::export::part21::Part21;
use crate::export::{orient, step, stl, threemf};
use crate::mass::MassProperties;
use crate::mesh::Mesh;
use crate::spec::{Orientation, PairSpec};
use serde::Serialize;

/// The stamp `batch` leaves in a row's folder (what built it, for
/// `--resume`).
pub const STAMP_FILE: &str = ".bevelforge-batch.json";

/// The files a pair's folder `NAME/` holds from `generate` or `batch`
/// (every `--write` choice and the batch stamp): what they replace or
/// remove. Any other entry (`check/`, `ltca/`, `stress.json`, ...) is
/// another job's and stays.
pub fn owned_files() -> Vec<&'static str> {
    let mut names = Outputs::ALL.file_names();
    names.push(STAMP_FILE);
    names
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
