//! One test per rule, each with a valid and an invalid case, through the
//! public functions.

use std::f64::consts::PI;

use super::keys::KEYS;
use super::*;

/// The required keys, as (dotted key, TOML literal).
const REQUIRED: [(&str, &str); 4] = [
    ("pair.teeth_pinion", "17"),
    ("pair.teeth_gear", "35"),
    ("pair.module", "3.0"),
    ("pair.face_width", "12.0"),
];

/// Writes (dotted key, TOML literal) pairs as a TOML file: top-level keys
/// first, then one table per section in order of first appearance.
fn toml_of(pairs: &[(&str, &str)]) -> String {
    let mut top = String::new();
    let mut sections: Vec<(&str, String)> = Vec::new();
    for (key, literal) in pairs {
        match key.split_once('.') {
            None => top.push_str(&format!("{key} = {literal}\n")),
            Some((section, leaf)) => {
                let line = format!("{leaf} = {literal}\n");
                match sections.iter_mut().find(|(s, _)| *s == section) {
                    Some((_, body)) => body.push_str(&line),
                    None => sections.push((section, line)),
                }
            }
        }
    }
    top + &sections
        .iter()
        .map(|(section, body)| format!("[{section}]\n{body}"))
        .collect::<String>()
}

/// The required keys with `key` set to `literal` (added or replaced).
fn with(key: &str, literal: &str) -> Result<PairSpec, SpecError> {
    let mut pairs: Vec<(&str, &str)> = REQUIRED
        .iter()
        .copied()
        .filter(|(k, _)| *k != key)
        .collect();
    pairs.push((key, literal));
    parse_toml(&toml_of(&pairs))
}

fn row(cells: &[(&str, &str)]) -> Vec<(String, String)> {
    cells
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn assert_close(got: f64, expected: f64) {
    assert!(
        (got - expected).abs() < 1e-12,
        "got {got}, expected {expected}"
    );
}

const FULL: &str = r#"
name = "seed001_17x35"

[pair]
shaft_angle = 90.0
teeth_pinion = 17
teeth_gear = 35
module = 3.0
pressure_angle = "20°30'"
face_width = 12.0
tooth_system = "gleason"
profile_shift = 0.1
thickness_change = 0.02
thickness_factor = 0.05
backlash = 0.1
tool_edge_radius = 0.25
profile = "octoid"
end_faces = "sphere"

[pinion]
bore = 10.0
hub_diameter = 20.0
hub_length = 5.0
mounting_distance = 40.0
front_face = 20.0
keyway_width = 3.0
keyway_depth = 1.4

[gear]
bore = 16

[output]
stl_tolerance = 0.005
stl_ascii = true

[stated]
pitch_angle_pinion = "25d54m"
addendum_pinion = 3.3
"#;

/// The same content as `FULL`, as a CSV row.
fn full_row() -> Vec<(String, String)> {
    row(&[
        ("name", "seed001_17x35"),
        ("pair.shaft_angle", "90.0"),
        ("pair.teeth_pinion", "17"),
        ("pair.teeth_gear", "35.0"),
        ("pair.module", "3.0"),
        ("pair.pressure_angle", "20°30'"),
        ("pair.face_width", "12"),
        ("pair.tooth_system", "gleason"),
        ("pair.profile_shift", "0.1"),
        ("pair.thickness_change", "0.02"),
        ("pair.thickness_factor", "0.05"),
        ("pair.backlash", "0.1"),
        ("pair.tool_edge_radius", "0.25"),
        ("pair.profile", "octoid"),
        ("pair.end_faces", "sphere"),
        ("pinion.bore", "10"),
        ("pinion.hub_diameter", "20"),
        ("pinion.hub_length", "5"),
        ("pinion.mounting_distance", "40"),
        ("pinion.front_face", "20"),
        ("pinion.keyway_width", "3"),
        ("pinion.keyway_depth", "1.4"),
        ("gear.bore", " 16 "),
        ("gear.keyway_width", ""),
        ("output.stl_tolerance", "0.005"),
        ("output.stl_ascii", "TRUE"),
        ("stated.pitch_angle_pinion", "25d54m"),
        ("stated.addendum_pinion", "3.3"),
    ])
}

#[test]
fn full_file_is_read_in_mm_and_radians() {
    let spec = parse_toml(FULL).expect("valid file");
    assert_eq!(spec.name, "seed001_17x35");
    assert_close(spec.pair.shaft_angle, PI / 2.0);
    assert_close(spec.pair.pressure_angle, 20.5f64.to_radians());
    assert_eq!((spec.pair.teeth_pinion, spec.pair.teeth_gear), (17, 35));
    assert_eq!(spec.pair.tooth_system, ToothSystem::Gleason);
    assert_eq!(spec.pair.profile, ProfileKind::Octoid);
    assert_eq!(spec.pair.end_faces, EndFaces::Sphere);
    assert_eq!(
        spec.pinion.keyway,
        Some(Keyway {
            width: 3.0,
            depth: 1.4
        })
    );
    assert_eq!(spec.gear.bore, Some(16.0));
    assert_eq!(spec.gear.keyway, None);
    assert!(spec.output.stl_ascii);
    assert_close(
        spec.stated.pitch_angle_pinion.unwrap_or_default(),
        25.9f64.to_radians(),
    );
    assert_eq!(spec.stated.face_angle_gear, None);
}

#[test]
fn absent_keys_take_their_defaults() {
    let spec = parse_toml(&toml_of(&REQUIRED)).expect("required keys suffice");
    assert_eq!(spec.name, "bevel_pair");
    assert_close(spec.pair.shaft_angle, PI / 2.0);
    assert_close(spec.pair.pressure_angle, 20f64.to_radians());
    assert_eq!(spec.pair.tooth_system, ToothSystem::Standard);
    assert_eq!(spec.pair.profile, ProfileKind::SphericalInvolute);
    assert_eq!(spec.pair.end_faces, EndFaces::Cone);
    assert_eq!(
        (
            spec.pair.profile_shift,
            spec.pair.backlash,
            spec.pair.thickness_factor
        ),
        (0.0, 0.0, 0.0)
    );
    assert_eq!(spec.pair.tool_edge_radius, None);
    assert_eq!(spec.pinion.bore, None);
    assert_eq!(spec.gear.hub_length, 0.0);
    assert_eq!(
        spec.output,
        OutputSpec {
            stl_tolerance: 0.01,
            stl_ascii: false,
            orientation: crate::spec::Orientation::Cad,
            exact_edges: true,
            formats: crate::spec::FileFormats::ALL,
            // 45 deg, the fused-filament rule of thumb (the issue's default).
            print_overhang: std::f64::consts::FRAC_PI_4,
            print_face: [crate::spec::PrintFace::Auto; 2],
        }
    );
    assert_eq!(spec.stated, StatedValues::default());
}

#[test]
fn unknown_keys_get_a_suggestion() {
    assert!(with("pair.module", "3").is_ok());
    assert_eq!(
        with("pair.modul", "3").unwrap_err().to_string(),
        "unknown key `pair.modul`; did you mean `pair.module`?"
    );
    let section = parse_toml("[pinon]\nbore = 10\n").unwrap_err();
    assert_eq!(
        section,
        SpecError::UnknownKey {
            key: "pinon".into(),
            suggestion: Some("pinion".into())
        }
    );
    let csv = parse_flat(&row(&[("pinon.bore", "10")])).unwrap_err();
    assert_eq!(
        csv,
        SpecError::UnknownKey {
            key: "pinon.bore".into(),
            suggestion: Some("pinion.bore".into())
        }
    );
    let far = with("colour", "\"red\"").unwrap_err();
    assert_eq!(
        far,
        SpecError::UnknownKey {
            key: "colour".into(),
            suggestion: None
        }
    );
}

/// (key, TOML literal inside the range, TOML literal outside it), for every range rule.
const RANGES: &[(&str, &str, &str)] = &[
    ("pair.shaft_angle", "179", "180"),
    ("pair.shaft_angle", "1", "0.5"),
    ("pair.teeth_pinion", "5", "4"),
    ("pair.teeth_gear", "5", "-35"),
    ("pair.module", "0.05", "0.049"),
    ("pair.module", "100", "100.5"),
    ("pair.teeth_pinion", "400", "401"),
    ("pair.teeth_gear", "400", "2147483648"),
    ("simulation.max_steps", "1000", "999"),
    ("pair.pressure_angle", "35", "35.5"),
    ("pair.pressure_angle", "10", "9.99"),
    ("pair.face_width", "0.5", "-2"),
    ("pair.profile_shift", "-1", "-1.01"),
    ("pair.thickness_change", "0.5", "0.51"),
    ("pair.backlash", "0", "-0.01"),
    ("pair.tool_edge_radius", "0.5", "0.6"),
    ("pinion.bore", "10", "0"),
    ("gear.hub_diameter", "20", "-1"),
    ("pinion.hub_length", "0", "-0.1"),
    ("gear.mounting_distance", "40", "0"),
    ("pinion.front_face", "1", "0"),
    ("output.stl_tolerance", "0.0005", "0.0001"),
    ("output.stl_tolerance", "1", "1.5"),
    ("stated.pitch_angle_gear", "\"64d\"", "180"),
    ("stated.root_angle_pinion", "-1", "-90"),
    ("stated.outer_cone_distance", "58", "0"),
    ("stated.addendum_gear", "0", "-0.5"),
    ("stated.dedendum_pinion", "3", "0"),
];

#[test]
fn every_range_rule_accepts_inside_and_rejects_outside() {
    for (key, inside, outside) in RANGES {
        assert!(
            with(key, inside).is_ok(),
            "{key} = {inside} rejected: {:?}",
            with(key, inside)
        );
        match with(key, outside) {
            Err(SpecError::OutOfRange { key: reported, .. }) => assert_eq!(reported, *key),
            other => panic!("{key} = {outside}: expected OutOfRange, got {other:?}"),
        }
    }
}

#[test]
fn range_messages_state_value_unit_and_allowed() {
    assert_eq!(
        with("pair.teeth_pinion", "3").unwrap_err().to_string(),
        "pair.teeth_pinion = 3: allowed integers from 5 to 400"
    );
    assert_eq!(
        with("pair.face_width", "-2").unwrap_err().to_string(),
        "pair.face_width = -2 mm: allowed > 0 mm"
    );
    assert_eq!(
        with("pair.pressure_angle", "\"40d\"")
            .unwrap_err()
            .to_string(),
        "pair.pressure_angle = 40d: allowed 10 to 35 deg"
    );
}

#[test]
fn thickness_factor_range_and_gleason_only() {
    let gleason = |k: &str| {
        parse_toml(&toml_of(
            &[
                &REQUIRED[..],
                &[
                    ("pair.tooth_system", "\"gleason\""),
                    ("pair.thickness_factor", k),
                ],
            ]
            .concat(),
        ))
    };
    assert!(gleason("0.2").is_ok());
    assert!(matches!(gleason("0.25"), Err(SpecError::OutOfRange { .. })));
    assert!(with("pair.thickness_factor", "0").is_ok());
    match with("pair.thickness_factor", "0.1") {
        Err(SpecError::Inconsistent { keys, .. }) => {
            assert_eq!(keys, "pair.thickness_factor, pair.tooth_system")
        }
        other => panic!("expected Inconsistent, got {other:?}"),
    }
}

#[test]
fn backlash_must_stay_below_the_module() {
    assert!(with("pair.backlash", "2.9").is_ok());
    assert_eq!(
        with("pair.backlash", "3").unwrap_err().to_string(),
        "pair.backlash = 3 mm: allowed >= 0 mm and < pair.module (3 mm)"
    );
}

#[test]
fn non_finite_numbers_are_out_of_range() {
    for literal in ["nan", "inf", "-inf", "+nan"] {
        assert!(
            matches!(
                with("pair.module", literal),
                Err(SpecError::OutOfRange { .. })
            ),
            "{literal}"
        );
        assert!(
            matches!(
                with("pair.shaft_angle", literal),
                Err(SpecError::OutOfRange { .. })
            ),
            "{literal}"
        );
        let csv = parse_flat(&row(&[("pair.module", literal)]));
        assert!(
            matches!(csv, Err(SpecError::OutOfRange { .. })),
            "{literal}: {csv:?}"
        );
    }
    assert!(matches!(
        with("pair.teeth_gear", "1e300"),
        Err(SpecError::OutOfRange { .. })
    ));
    assert!(matches!(
        with("pair.teeth_gear", "99999999999999999999"),
        Err(SpecError::OutOfRange { .. })
    ));
    assert!(matches!(
        with("pair.teeth_gear", "4294967296"),
        Err(SpecError::OutOfRange { .. })
    ));
}

#[test]
fn wrong_types_are_named() {
    assert!(with("pair.module", "3").is_ok());
    for (key, literal, expected) in [
        ("pair.module", "\"3\"", "a number"),
        ("pair.teeth_pinion", "\"17\"", "a whole number"),
        (
            "pair.shaft_angle",
            "true",
            "an angle (degrees as a number, or DMS text)",
        ),
        ("output.stl_ascii", "\"yes\"", "true or false"),
        ("pair.tooth_system", "1", "a string"),
        ("name", "[1, 2]", "a string"),
        ("pinion.bore", "{ d = 1 }", "a number"),
    ] {
        match with(key, literal) {
            Err(SpecError::WrongType {
                key: k,
                expected: e,
                ..
            }) => assert_eq!((k.as_str(), e), (key, expected)),
            other => panic!("{key} = {literal}: expected WrongType, got {other:?}"),
        }
    }
    assert_eq!(
        with("pair.module", "\"3\"").unwrap_err().to_string(),
        "pair.module: expected a number, found the string \"3\""
    );
    let section = parse_toml("pair = 5\n").unwrap_err();
    assert!(
        matches!(section, SpecError::WrongType { key, expected: "a table", .. } if key == "pair")
    );
}

#[test]
fn required_keys_must_be_given() {
    assert!(parse_toml(&toml_of(&REQUIRED)).is_ok());
    for (left_out, _) in REQUIRED {
        let rest: Vec<_> = REQUIRED
            .iter()
            .copied()
            .filter(|(k, _)| *k != left_out)
            .collect();
        assert_eq!(
            parse_toml(&toml_of(&rest)),
            Err(SpecError::Missing {
                key: left_out.into()
            })
        );
        assert_eq!(
            parse_flat(&row(&[&rest[..], &[(left_out, "")]].concat())),
            Err(SpecError::Missing {
                key: left_out.into()
            }),
            "an empty cell is no value either"
        );
    }
}

#[test]
fn choices_must_be_listed_names() {
    assert!(with("pair.profile", "\"octoid\"").is_ok());
    assert_eq!(
        with("pair.profile", "\"involute\"")
            .unwrap_err()
            .to_string(),
        "pair.profile = \"involute\": allowed \"spherical-involute\" or \"octoid\""
    );
    assert!(matches!(
        with("pair.end_faces", "\"Cone\""),
        Err(SpecError::BadEnum { .. })
    ));
    assert!(matches!(
        with("pair.tooth_system", "\"\""),
        Err(SpecError::BadEnum { .. })
    ));
}

#[test]
fn angles_accept_dms_and_reject_bad_forms() {
    let spec = with("pair.shaft_angle", "\"89°59'60\"").map(|s| s.pair.shaft_angle);
    assert!(
        matches!(spec, Err(SpecError::BadAngle { .. })),
        "seconds = 60: {spec:?}"
    );
    let spec = with("pair.shaft_angle", r#""31°41'59\"""#).expect("DMS string");
    assert_close(
        spec.pair.shaft_angle,
        (31.0f64 + 41.0 / 60.0 + 59.0 / 3600.0).to_radians(),
    );
    let spec = with("pair.shaft_angle", "\"120d\"").expect("trailing d");
    assert_close(spec.pair.shaft_angle, 120f64.to_radians());
    match with("pair.shaft_angle", "\"31°75'\"") {
        Err(SpecError::BadAngle { key, value, reason }) => {
            assert_eq!(
                (key.as_str(), value.as_str(), reason.as_str()),
                ("pair.shaft_angle", "31°75'", "minutes must be < 60")
            )
        }
        other => panic!("expected BadAngle, got {other:?}"),
    }
    assert!(matches!(
        with("pair.pressure_angle", "\"abc\""),
        Err(SpecError::BadAngle { .. })
    ));
}

#[test]
fn output_name_is_a_safe_folder_name() {
    assert!(with("name", "\"seed-1.a_b\"").is_ok());
    for bad in ["\"a/b\"", "\"..\"", "\"\"", "\"a b\""] {
        assert!(
            matches!(with("name", bad), Err(SpecError::OutOfRange { .. })),
            "{bad}"
        );
    }
}

#[test]
fn keyway_needs_width_and_depth() {
    let both = with("pinion.keyway_width", "3").err();
    assert!(
        matches!(both, Some(SpecError::Inconsistent { ref keys, .. }) if keys == "pinion.keyway_width, pinion.keyway_depth")
    );
    let text = format!(
        "{}[gear]\nkeyway_width = 4\nkeyway_depth = 1.8\n",
        toml_of(&REQUIRED)
    );
    assert_eq!(
        parse_toml(&text).map(|s| s.gear.keyway),
        Ok(Some(Keyway {
            width: 4.0,
            depth: 1.8
        }))
    );
    assert!(matches!(
        with("gear.keyway_depth", "1"),
        Err(SpecError::Inconsistent { .. })
    ));
}

#[test]
fn csv_row_equals_the_same_toml() {
    assert_eq!(parse_flat(&full_row()), parse_toml(FULL));
    assert!(parse_flat(&full_row()).is_ok());
}

#[test]
fn empty_csv_cells_mean_default() {
    let mut cells: Vec<(&str, &str)> = REQUIRED.to_vec();
    cells.extend([
        ("pair.pressure_angle", ""),
        ("name", "  "),
        ("pinion.bore", ""),
        ("output.stl_ascii", ""),
    ]);
    assert_eq!(parse_flat(&row(&cells)), parse_toml(&toml_of(&REQUIRED)));
    assert!(matches!(
        parse_flat(&row(&[("pair.bogus", "")])),
        Err(SpecError::UnknownKey { .. })
    ));
}

#[test]
fn whole_numbers_may_be_written_as_floats() {
    let teeth = |cell: &str| {
        let mut cells: Vec<(&str, &str)> = REQUIRED.to_vec();
        cells[0].1 = cell;
        parse_flat(&row(&cells)).map(|s| s.pair.teeth_pinion)
    };
    assert_eq!(teeth("17.0"), Ok(17));
    assert!(matches!(teeth("17.5"), Err(SpecError::OutOfRange { .. })));
    assert!(matches!(
        teeth("seventeen"),
        Err(SpecError::WrongType { .. })
    ));
    assert_eq!(
        with("pair.teeth_pinion", "17.0").map(|s| s.pair.teeth_pinion),
        Ok(17)
    );
    assert!(matches!(
        with("pair.teeth_pinion", "17.5"),
        Err(SpecError::OutOfRange { .. })
    ));
}

#[test]
fn a_csv_column_given_twice_is_an_error() {
    let mut cells: Vec<(&str, &str)> = REQUIRED.to_vec();
    assert!(parse_flat(&row(&cells)).is_ok());
    cells.push(("pair.module", "4"));
    assert!(
        matches!(parse_flat(&row(&cells)), Err(SpecError::Inconsistent { keys, .. }) if keys == "pair.module")
    );
}

#[test]
fn the_first_error_in_file_order_is_reported() {
    // `zeta` sorts after `pair` but comes first in the file.
    let text = "zeta = 1\n[pair]\nmodule = -1\n";
    assert!(matches!(parse_toml(text), Err(SpecError::UnknownKey { key, .. }) if key == "zeta"));
    let text = "[pair]\nteeth_pinion = 2\nface_width = -1\n";
    assert!(
        matches!(parse_toml(text), Err(SpecError::OutOfRange { key, .. }) if key == "pair.teeth_pinion")
    );
    let text = "[pair]\nface_width = -1\nteeth_pinion = 2\n";
    assert!(
        matches!(parse_toml(text), Err(SpecError::OutOfRange { key, .. }) if key == "pair.face_width")
    );
}

#[test]
fn syntax_errors_give_line_and_column() {
    assert!(parse_toml(&toml_of(&REQUIRED)).is_ok());
    match parse_toml("[pair]\nmodule = = 3\n") {
        Err(SpecError::Syntax { line, column, .. }) => assert_eq!((line, column), (2, 10)),
        other => panic!("expected Syntax, got {other:?}"),
    }
}

#[test]
fn garbage_never_panics() {
    let garbage = [
        "",
        "\u{0}",
        "[",
        "[[pair]]\nmodule = 1",
        "pair.module.x = 1",
        "= =",
        "\"\"\"",
        "[pair]\nmodule = 1979-05-27",
        "name = '\u{feff}'",
        "[pair]\nshaft_angle = \"°'\\\"\"",
        "a.b.c.d = [[1]]",
        "[stated]\nroot_angle_gear = \"-\"",
    ];
    for text in garbage {
        let _ = parse_toml(text);
    }
    for value in [
        "", "\u{feff}", "-", "°", "1e999", "0x10", "--1", "💥", "17.0.0", "NaN", "'", "\"",
    ] {
        for key in KEYS {
            let _ = parse_flat(&row(&[(key.name, value)]));
            let _ = with(key.name, &format!("{value:?}"));
        }
        let _ = parse_flat(&row(&[(value, value)]));
    }
}

/// `simulation.mesh_stiffness`: a number (N/mm) or `"fe:PATH"`; an FE table's
/// text is refused naming the key, the value and what is wrong.
#[test]
fn mesh_stiffness_takes_a_number_or_an_fe_table() {
    use crate::spec::{parse_fe_stiffness, MeshStiffness};
    let parse = |v: &str| {
        crate::spec::parse_toml(&format!(
            "[pair]\nteeth_pinion = 12\nteeth_gear = 24\nmodule = 5\nface_width = 10\n[simulation]\nmesh_stiffness = {v}\n"
        ))
    };
    assert_eq!(
        parse("2e5").unwrap().simulation.mesh_stiffness,
        Some(MeshStiffness::Given(2e5))
    );
    assert_eq!(
        parse("\" fe:a/b.csv \"").unwrap().simulation.mesh_stiffness,
        Some(MeshStiffness::Fe {
            path: "a/b.csv".into(),
            table: None
        })
    );
    for bad in ["\"fe:\"", "\"stiff\"", "-3"] {
        let e = parse(bad).err().unwrap().to_string();
        assert!(e.contains("simulation.mesh_stiffness"), "{bad}: {e}");
    }
    let ok = "pinion_roll_deg,mesh_stiffness_n_per_um,loaded_te_urad\n10,200,1\n0,100,0\n";
    let t = parse_fe_stiffness("f", ok).unwrap();
    // Sorted by roll, N/um to N/mm: 0 deg 100e3, 10 deg 200e3; periodic over
    // 20 deg, halfway between 10 and 20 (= 0) is 150e3.
    assert_eq!(t.stiffness_n_per_mm, vec![100e3, 200e3]);
    let p = 20f64.to_radians();
    assert!((t.at(5f64.to_radians(), p) - 150e3).abs() < 1e-6);
    assert!((t.at(15f64.to_radians(), p) - 150e3).abs() < 1e-6);
    assert!((t.at(25f64.to_radians(), p) - 150e3).abs() < 1e-6);
    for (text, says) in [
        ("", "empty"),
        ("roll,k\n1,2\n", "header"),
        ("pinion_roll_deg,mesh_stiffness_n_per_um\n", "no rows"),
        (
            "pinion_roll_deg,mesh_stiffness_n_per_um\n1,x\n",
            "not a number",
        ),
        ("pinion_roll_deg,mesh_stiffness_n_per_um\n1,-2\n", "-2"),
        ("pinion_roll_deg,mesh_stiffness_n_per_um\n1,NaN\n", "NaN"),
        ("pinion_roll_deg,mesh_stiffness_n_per_um\n1,inf\n", "inf"),
        (
            "pinion_roll_deg,mesh_stiffness_n_per_um\n1,2\n1,3\n",
            "twice",
        ),
    ] {
        let e = parse_fe_stiffness("\"fe:t.csv\"", text)
            .err()
            .unwrap()
            .to_string();
        assert!(
            e.contains("simulation.mesh_stiffness") && e.contains("fe:t.csv") && e.contains(says),
            "{text:?}: {e}"
        );
    }
}
