//! The spec being filled in while a file is read: the key table
//! (`keys.rs`) writes each value into it, the builder (`build.rs`) then
//! completes and checks it. Its own file so the two need not use each
//! other.

use super::types::{
    BlankSpec, EndFaces, FileFormats, LoadSpec, MaterialSpec, Orientation, OutputSpec, PairParams,
    PairSpec, PrintFace, ProfileKind, StatedValues, ToothSystem,
};

/// The spec being filled in. Keyway parts wait here until both are known.
pub(crate) struct Draft {
    pub spec: PairSpec,
    pub pinion_keyway: KeywayParts,
    pub gear_keyway: KeywayParts,
}

#[derive(Default)]
pub(crate) struct KeywayParts {
    pub width: Option<f64>,
    pub depth: Option<f64>,
}

impl Draft {
    /// Placeholder values only: `finish` overwrites every one that is not an
    /// `Option`, with the given value or the table's default.
    pub(super) fn new() -> Self {
        let blank = BlankSpec {
            bore: None,
            hub_diameter: None,
            hub_length: 0.0,
            mounting_distance: None,
            front_face: None,
            crowning: 0.0,
            profile_relief: 0.0,
            relief_start: 0.5,
            web_thickness: None,
            rim_thickness: None,
            keyway: None,
        };
        let pair = PairParams {
            shaft_angle: 0.0,
            teeth_pinion: 0,
            teeth_gear: 0,
            module: 0.0,
            pressure_angle: 0.0,
            face_width: 0.0,
            tooth_system: ToothSystem::Standard,
            profile_shift: 0.0,
            thickness_change: 0.0,
            thickness_factor: 0.0,
            backlash: 0.0,
            tool_edge_radius: None,
            profile: ProfileKind::SphericalInvolute,
            end_faces: EndFaces::Cone,
        };
        let spec = PairSpec {
            name: String::new(),
            pair,
            pinion: blank.clone(),
            gear: blank,
            output: OutputSpec {
                stl_tolerance: 0.0,
                stl_ascii: false,
                orientation: Orientation::Cad,
                exact_edges: true,
                formats: FileFormats::ALL,
                print_overhang: 0.0,
                print_face: [PrintFace::Auto; 2],
            },
            stated: StatedValues::default(),
            simulation: super::simulation::SimulationSpec::placeholder(),
            fe: super::types::FeSpec::defaults(),
            load: LoadSpec::defaults(),
            pinion_material: MaterialSpec::defaults(),
            gear_material: MaterialSpec::defaults(),
            given: vec![],
        };
        Draft {
            spec,
            pinion_keyway: KeywayParts::default(),
            gear_keyway: KeywayParts::default(),
        }
    }
}
