//! The built pair, below the jobs: from a `PairSpec` to both members'
//! exact models, B-reps, mass properties and meshes ([`build_pair`]), and
//! from a built pair to the bytes of its files ([`files`]: STEP, STL, 3MF,
//! report.json, drawings), all in memory. `generate`, `batch`, `sweep` and
//! the Python binding share it; the jobs write the bytes.

pub mod files;

pub use files::{
    assembly_step_text, member_part, member_step_text, member_stl_bytes, output_files,
    output_files_selected, owned_files, report_json, Outputs, PLATE_COLOURS, PLATE_GAP, STAMP_FILE,
};

use crate::brep::{self, GearBrep};
use crate::design::stated::{design_spec, Trust};
use crate::design::PairDesign;
use crate::export::orient;
use crate::mass::{mass_properties, MassProperties};
use crate::mesh::{mesh_gear, Mesh};
use crate::model::{pair_models, GearModel};
use crate::spec::PairSpec;
use truck_modeling::{Matrix4, Rad, Vector3};

/// Largest distance allowed between a fitted face and the exact tooth, mm
/// (the issue asks for 0.1 um; half of it leaves room for the check's sampling).
pub const FIT_TARGET: f64 = 5e-5;

pub use crate::stress::materials::member_densities;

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

/// Why a pair cannot be built: it cannot be designed, its tooth or blank
/// cannot be made, or (a bug) its B-rep cannot.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    /// A parameter is out of range (a forced print face the blank lacks).
    #[error("{0}")]
    Spec(#[from] crate::spec::SpecError),
    /// The pair cannot be designed from these parameters.
    #[error("{0}")]
    Design(#[from] crate::design::DesignError),
    /// The tooth or blank cannot be built.
    #[error("{0}")]
    Model(#[from] crate::model::ModelError),
    /// The B-rep could not be made (an internal failure).
    #[error("{0}")]
    Brep(#[from] crate::brep::BrepError),
}

/// Builds everything for `spec` (no files written); stated values that
/// contradict the primary parameters are refused.
pub fn build_pair(spec: &PairSpec) -> Result<PairResult, BuildError> {
    build_pair_trusting(spec, Trust::Primary)
}

/// [`build_pair`], with [`Trust::Stated`] building from the stated values.
pub fn build_pair_trusting(spec: &PairSpec, trust: Trust) -> Result<PairResult, BuildError> {
    let design = design_spec(spec, trust)?;
    let [pm, gm] = pair_models(&design, spec)?;
    check_print_faces(spec, [&pm, &gm])?;
    let density = member_densities(spec);
    let build = |model: GearModel, density: f64| -> Result<MemberResult, BuildError> {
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
fn check_print_faces(spec: &PairSpec, models: [&GearModel; 2]) -> Result<(), BuildError> {
    for model in models {
        let k = model.member as usize;
        let Some(role) = spec.output.print_face[k].role() else {
            continue;
        };
        let faces = orient::rest_faces(model);
        if !faces.iter().any(|f| f.face == role) {
            let mut have: Vec<&str> = faces.iter().map(|f| f.face).collect();
            have.dedup();
            return Err(BuildError::Spec(crate::spec::SpecError::OutOfRange {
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

/// Vector helper kept for the pair frame's documentation tests.
pub fn gear_axis_in_pair_frame(design: &PairDesign) -> Vector3 {
    let m = gear_placement(design);
    Vector3::new(m[2][0], m[2][1], m[2][2])
}
