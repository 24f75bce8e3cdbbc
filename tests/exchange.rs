//! Exchange files read back by readers bevelforge has no part in
//! (`tests/interop/exchange_check.py` in the interop venv): `pair.step` as an
//! assembly and the face colours through OpenCascade's document reader
//! (XCAF), `pair.3mf` through lib3mf (the 3MF Consortium's library), the
//! print-posed STL through trimesh. Expected values come from the parameter
//! files (hub and bore diameters, tooth counts, shaft angle), OpenCascade's
//! volume integrals of the single-part STEP files, and the colours the README
//! documents.

mod common;

use common::{repo, scratch, venv_python as python};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// `exchange_check.py WHAT FILE` as JSON.
fn check(what: &str, file: &Path) -> Value {
    let out = Command::new(python())
        .arg(repo().join("tests/interop/exchange_check.py"))
        .arg(what)
        .arg(file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "exchange_check {what} {}: {}",
        file.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn template(name: &str) -> String {
    std::fs::read_to_string(repo().join("templates").join(name)).unwrap()
}

/// `bevelforge generate` of `text` (named `name` in it) with `args`; the pair's folder.
fn generate(tag: &str, text: &str, name: &str, args: &[&str]) -> PathBuf {
    let dir = scratch("exchange", tag);
    let spec = dir.join("spec.toml");
    std::fs::write(&spec, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .arg("generate")
        .arg(&spec)
        .arg("--out")
        .arg(&dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "generate {tag}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir.join(name)
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The colours the README documents for flanks, fillets, lands and the blank.
const FLANK: [f64; 3] = [0.45, 0.60, 0.80];
const FILLET: [f64; 3] = [0.85, 0.65, 0.35];
const LAND: [f64; 3] = [0.60, 0.75, 0.55];
const BLANK: [f64; 3] = [0.75, 0.75, 0.75];

/// Counts the faces of one part by the colour OpenCascade read for them;
/// every face must have one of the four, and its name must match its zone.
fn colour_counts(component: &Value) -> [usize; 4] {
    let mut counts = [0; 4];
    for (name, rgb) in component["face_colours"].as_object().unwrap() {
        let rgb: Vec<f64> = rgb
            .as_array()
            .unwrap_or_else(|| panic!("face {name} has no colour"))
            .iter()
            .map(f)
            .collect();
        let zone = [FLANK, FILLET, LAND, BLANK]
            .iter()
            .position(|c| c.iter().zip(&rgb).all(|(a, b)| (a - b).abs() < 1e-6))
            .unwrap_or_else(|| panic!("face {name}: colour {rgb:?} is none of the four"));
        let by_name = if name.contains("_flank_") {
            0
        } else if name.contains("_fillet_") {
            1
        } else if name.ends_with("_tip") || name.ends_with("_root") {
            2
        } else {
            3
        };
        assert_eq!(zone, by_name, "face {name}");
        counts[zone] += 1;
    }
    counts
}

/// The assembly, its placement and its colours, for one template of `z1:z2`
/// teeth at shaft angle `sigma_deg`.
fn check_assembly(tag: &str, file: &str, name: &str, teeth: [usize; 2], sigma_deg: f64) {
    let dir = generate(tag, &template(file), name, &[]);
    let a = check("assembly", &dir.join("pair.step"));
    assert_eq!(a["reader_status"], "IFSelect_RetDone");
    assert_eq!(a["transfer_ok"], true);
    assert_eq!(a["free_shapes"], 1, "{a}");
    assert_eq!(a["top_is_assembly"], true);
    assert_eq!(a["top_name"], name);
    let comps = a["components"].as_array().unwrap();
    assert_eq!(comps.len(), 2);
    let mut own_centroid = vec![];
    for (k, member) in ["pinion", "gear"].iter().enumerate() {
        let c = &comps[k];
        assert_eq!(c["name"], *member);
        assert_eq!(c["part_name"], *member);
        // The component is the part file's solid: same volume (OpenCascade's
        // integral of the single file).
        let v_single =
            f(&check("volume", &dir.join(format!("{member}.step")))["solids"][0]["volume"]);
        assert!(
            rel(f(&c["part_volume"]), v_single) < 1e-9,
            "{tag} {member}: {} vs {v_single}",
            c["part_volume"]
        );
        // Every face coloured by its zone: each tooth has two flanks, two
        // fillets and two lands.
        let z = teeth[k];
        let counts = colour_counts(c);
        assert_eq!(counts[..3], [2 * z, 2 * z, 2 * z], "{tag} {member}");
        assert!(
            counts[3] >= 2 * z + 4,
            "{tag} {member}: heel, toe and blank faces"
        );
        if k == 0 {
            // The pinion sits in the pair frame as in its own file.
            own_centroid = c["placed_centroid"]
                .as_array()
                .unwrap()
                .iter()
                .map(f)
                .collect();
        }
    }
    // The gear's placement: its axis at the shaft angle from the pinion's
    // in the XZ plane, through the common apex. A rotation about the apex
    // keeps the centroid's distance; along the placed axis it keeps its own z.
    let gear_single = check("volume", &dir.join("gear.step"));
    let own: Vec<f64> = gear_single["solids"][0]["centroid"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let placed: Vec<f64> = comps[1]["placed_centroid"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let s = sigma_deg.to_radians();
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let along = placed[0] * s.sin() + placed[2] * s.cos();
    assert!(
        (norm(&placed) - norm(&own)).abs() < 1e-6,
        "{placed:?} vs {own:?}"
    );
    assert!((along - own[2]).abs() < 1e-6, "{placed:?} vs {own:?}");
    assert!(placed[1].abs() < 1e-6, "{placed:?}");
    assert!(own_centroid[0].abs() < 1e-6 && own_centroid[1].abs() < 1e-6);
    // The two placed members do not overlap: the common volume is nil, or
    // for a pair without backlash (flanks touching along lines) the
    // boolean's noise, below 1e-9 of a member's volume.
    let v_pinion = f(&comps[0]["part_volume"]);
    assert!(
        f(&a["overlap_volume"]).abs() < 1e-9 * v_pinion,
        "{tag}: overlap {}",
        a["overlap_volume"]
    );
}

#[test]
fn pair_step_is_an_assembly_of_the_part_files_with_coloured_faces() {
    check_assembly(
        "asm17x35",
        "seed001_17x35.toml",
        "seed001_17x35",
        [17, 35],
        90.0,
    );
    check_assembly(
        "asm120",
        "seed002_12x12_120deg.toml",
        "seed002_12x12_120deg",
        [12, 12],
        120.0,
    );
}

/// pi (D^2 - d^2) / 4: the area of an annulus, mm^2.
fn annulus(outer: f64, inner: f64) -> f64 {
    std::f64::consts::PI * (outer * outer - inner * inner) / 4.0
}

#[test]
fn pair_3mf_holds_both_members_on_one_plate() {
    // Seed 001: pinion hub 24 / bore 12, gear hub 45 / bore 25, both with a
    // hub behind the back face, so each stands on its hub end.
    let dir = generate(
        "plate",
        &template("seed001_17x35.toml"),
        "seed001_17x35",
        &[],
    );
    let t = check("threemf", &dir.join("pair.3mf"));
    assert_eq!(t["unit"], "MilliMeter");
    assert_eq!(
        t["warnings"].as_array().unwrap().len(),
        0,
        "{}",
        t["warnings"]
    );
    assert_eq!(t["build_items"], 2);
    assert_eq!(t["metadata"]["Title"], "seed001_17x35");
    assert_eq!(t["metadata"]["Designer"], "bevelforge");
    assert!(t["metadata"]["Application"]
        .as_str()
        .unwrap()
        .starts_with("bevelforge "));
    let objects = t["objects"].as_array().unwrap();
    assert_eq!(objects.len(), 2);
    let mut x_ranges = vec![];
    for (o, (member, hub, bore)) in objects
        .iter()
        .zip([("pinion", 24.0, 12.0), ("gear", 45.0, 25.0)])
    {
        assert_eq!(o["name"], member);
        assert_eq!(o["material"], member);
        assert_eq!(o["has_transform"], true, "{member}");
        assert_eq!(o["manifold_and_oriented"], true, "{member}");
        assert_eq!(o["bad_edges"], 0, "{member}");
        let v_step =
            f(&check("volume", &dir.join(format!("{member}.step")))["solids"][0]["volume"]);
        assert!(
            rel(f(&o["volume"]), v_step) < 5e-4,
            "{member}: {} vs STEP {v_step}",
            o["volume"]
        );
        // The mesh sits at its own origin (the axis through x = y = 0) and
        // its build item's transform moves it onto the plate, volume kept.
        let own: Vec<f64> = o["bbox"].as_array().unwrap().iter().map(f).collect();
        assert!(own[0] < 0.0 && own[3] > 0.0 && own[1] < 0.0 && own[4] > 0.0);
        let placed = &o["placed"];
        assert!(rel(f(&placed["volume"]), v_step) < 5e-4, "{member} placed");
        let bbox: Vec<f64> = placed["bbox"].as_array().unwrap().iter().map(f).collect();
        assert_eq!(bbox[2], 0.0, "{member}: z min");
        assert!(bbox[0] >= 0.0 && bbox[1] >= 0.0, "{member}: {bbox:?}");
        assert_eq!(f(&placed["bed_area"]), f(&o["bed_area"]));
        // The face on the plate is the hub end: the annulus between hub and bore
        // (a polygon inscribed at 0.01 mm chordal tolerance: within 0.5 %).
        let want = annulus(hub, bore);
        assert!(
            rel(f(&o["bed_area"]), want) < 5e-3,
            "{member}: bed {} vs {want}",
            o["bed_area"]
        );
        x_ranges.push((bbox[0], bbox[3]));
    }
    // Side by side: the x ranges are at least the plate gap (10 mm) apart.
    assert!(x_ranges[0].1 + 10.0 <= x_ranges[1].0, "{x_ranges:?}");
    // Each member in its own colour, as read by lib3mf (sRGB bytes, opaque).
    let colours: Vec<&Value> = objects.iter().map(|o| &o["colour"]).collect();
    assert_ne!(colours[0], colours[1]);
    for c in &colours {
        assert_eq!(c[3], 255, "{c}");
    }

    // Same input, same bytes.
    let again = generate(
        "plate_again",
        &template("seed001_17x35.toml"),
        "seed001_17x35",
        &[],
    );
    for file in ["pair.3mf", "pair.step", "pinion.step"] {
        assert!(
            std::fs::read(dir.join(file)).unwrap() == std::fs::read(again.join(file)).unwrap(),
            "{file} differs between two runs"
        );
    }
}

/// A template with the hubs taken off, so that the back face is the plane
/// each member stands on.
fn hubless() -> String {
    let text = template("seed001_17x35.toml")
        .replace(
            "hub_length = 8.0            # mm behind the back face",
            "hub_length = 0.0",
        )
        .replace("hub_length = 10.0", "hub_length = 0.0")
        .replace("name = \"seed001_17x35\"", "name = \"hubless\"");
    assert_eq!(
        text.matches("hub_length = 0.0").count(),
        2,
        "template changed"
    );
    text
}

#[test]
fn orient_print_stands_each_stl_on_its_back_plane() {
    let cad = generate(
        "stl_cad",
        &template("seed001_17x35.toml"),
        "seed001_17x35",
        &["--write", "stl"],
    );
    let print = generate(
        "stl_print",
        &template("seed001_17x35.toml"),
        "seed001_17x35",
        &["--write", "stl", "--orient", "print"],
    );
    let flat = generate(
        "stl_flat",
        &hubless(),
        "hubless",
        &["--write", "stl,report", "--orient", "print"],
    );
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(flat.join("report.json")).unwrap()).unwrap();
    for (k, (member, hub, bore)) in [("pinion", 24.0, 12.0), ("gear", 45.0, 25.0)]
        .into_iter()
        .enumerate()
    {
        let c = check("stl", &cad.join(format!("{member}.stl")));
        let p = check("stl", &print.join(format!("{member}.stl")));
        assert_eq!(p["watertight"], true);
        assert_eq!(p["z_min"], 0.0, "{member}");
        assert!(
            rel(f(&p["trimesh_volume"]), f(&c["trimesh_volume"])) < 1e-6,
            "volume kept"
        );
        // The vertices on z = 0 form one flat face, facing down: the hub end.
        let bed = p["bed_facet_areas"].as_array().unwrap();
        assert_eq!(bed.len(), 1, "{member}: {bed:?}");
        assert_eq!(p["bed_normals_down"], true);
        assert!(
            rel(f(&p["bed_area"]), annulus(hub, bore)) < 5e-3,
            "{member}: {}",
            p["bed_area"]
        );
        // The CAD pose is the STEP's: the apex at the origin, the body above.
        assert!(f(&c["bbox"][2]) > 0.0);

        // Without a hub the member stands on its back face, its largest flat face:
        // the annulus from the bore to the back face's outer radius (the
        // blank section's first point).
        let h = check("stl", &flat.join(format!("{member}.stl")));
        assert_eq!(h["z_min"], 0.0);
        let bed = h["bed_facet_areas"].as_array().unwrap();
        assert_eq!(bed.len(), 1, "{member}: {bed:?}");
        assert_eq!(
            f(&bed[0]),
            f(&h["largest_facet_area"]),
            "{member}: not the largest face"
        );
        let outer = f(&report["members"][k]["blank_section"][0][0]) * 2.0;
        assert!(
            rel(f(&h["bed_area"]), annulus(outer, bore)) < 5e-3,
            "{member}: {}",
            h["bed_area"]
        );
    }
}

#[test]
fn generate_writes_only_what_write_selects() {
    let dir = generate(
        "select",
        &template("seed001_17x35.toml"),
        "seed001_17x35",
        &["--write", "3mf,report"],
    );
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names, ["pair.3mf", "report.json"]);
}

/// The print pose against the poses a test measures itself on the CAD STL:
/// laid on either end of the axis (every planar face of a blank lies
/// across the axis), contact and overhang (facets facing down more than
/// 45 deg from the vertical, not on the bed) computed by trimesh.
fn check_print_pose(tag: &str, file: &str, name: &str) {
    let cad = generate(
        &format!("{tag}_cad"),
        &template(file),
        name,
        &["--write", "stl"],
    );
    let print = generate(
        &format!("{tag}_print"),
        &template(file),
        name,
        &["--write", "stl,report", "--orient", "print"],
    );
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(print.join("report.json")).unwrap()).unwrap();
    for (k, member) in ["pinion", "gear"].into_iter().enumerate() {
        let measured = check("support", &cad.join(format!("{member}.stl")));
        let chosen = check("support", &print.join(format!("{member}.stl")))["as_written"].clone();
        // A pose that stands on a face (contact > 0): the others rest on
        // tooth tip edges.
        let standing: Vec<&Value> = [&measured["axis_down"], &measured["axis_up"]]
            .into_iter()
            .filter(|p| f(&p["contact_area"]) > 0.0)
            .collect();
        assert!(!standing.is_empty(), "{tag} {member}: {measured}");
        let least = standing
            .iter()
            .map(|p| f(&p["overhang_area"]))
            .fold(f64::INFINITY, f64::min);
        assert!(f(&chosen["contact_area"]) > 0.0, "{tag} {member}");
        // float32 STL coordinates: areas agree to about 1e-6.
        assert!(
            rel(f(&chosen["overhang_area"]), least) < 1e-5,
            "{tag} {member}: chose {chosen}, candidates {measured}"
        );
        let pose = &report["members"][k]["print_pose"];
        assert!(
            rel(f(&pose["overhang_area_mm2"]), f(&chosen["overhang_area"])) < 1e-5,
            "{tag} {member}: report {pose} vs STL {chosen}"
        );
        assert!(
            rel(f(&pose["contact_area_mm2"]), f(&chosen["contact_area"])) < 1e-5,
            "{tag} {member}: report {pose} vs STL {chosen}"
        );
        // Every candidate is reported, the chosen one among them.
        let candidates = pose["candidates"].as_array().unwrap();
        assert!(candidates.iter().any(|c| c["face"] == pose["face"]));
        assert!(candidates.iter().any(|c| c["face"] == "front_face"));
    }
}

#[test]
fn the_print_pose_needs_the_least_support_of_its_candidates() {
    check_print_pose("pose_seed001", "seed001_17x35.toml", "seed001_17x35");
    check_print_pose("pose_gleason", "gleason_20x40.toml", "gleason_20x40");
}

#[test]
fn a_forced_print_face_is_used_or_refused_by_name() {
    // Forced onto its front face the pinion is laid axis down: it rests on
    // its toe tooth tips (the front face stands back from them), as the CAD
    // STL measured laid on its lowest points.
    let text = template("seed001_17x35.toml").replace(
        "stl_tolerance = 0.01        # mm",
        "stl_tolerance = 0.01\nprint_face_pinion = \"front_face\"",
    );
    assert!(text.contains("front_face"), "template changed");
    let forced = generate(
        "forced_face",
        &text,
        "seed001_17x35",
        &["--write", "stl,report", "--orient", "print"],
    );
    let cad = generate(
        "forced_face_cad",
        &template("seed001_17x35.toml"),
        "seed001_17x35",
        &["--write", "stl"],
    );
    let posed = check("support", &forced.join("pinion.stl"))["as_written"].clone();
    let down = check("support", &cad.join("pinion.stl"))["axis_down"].clone();
    assert!(rel(f(&posed["overhang_area"]), f(&down["overhang_area"])) < 1e-5);
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(forced.join("report.json")).unwrap())
            .unwrap();
    let pose = &report["members"][0]["print_pose"];
    assert_eq!(pose["face"], "front_face");
    assert_eq!(pose["forced"], true);

    // The hubless blank has no hub end: refused before anything is built.
    let dir = scratch("exchange", "forced_missing");
    let spec = dir.join("spec.toml");
    std::fs::write(
        &spec,
        hubless().replace(
            "stl_tolerance = 0.01        # mm",
            "stl_tolerance = 0.01\nprint_face_gear = \"hub_end\"",
        ),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .arg("generate")
        .arg(&spec)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    for want in [
        "output.print_face_gear",
        "hub_end",
        "back_face",
        "front_face",
    ] {
        assert!(err.contains(want), "{want} not in: {err}");
    }
    assert!(!dir.join("hubless").exists(), "nothing written");
}

#[test]
fn a_bad_orientation_is_refused_by_name() {
    let dir = scratch("exchange", "bad_orient");
    let spec = dir.join("spec.toml");
    let text = template("seed001_17x35.toml").replace(
        "stl_tolerance = 0.01        # mm",
        "stl_tolerance = 0.01\norientation = \"upside\"",
    );
    assert!(text.contains("upside"), "template changed");
    std::fs::write(&spec, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .arg("generate")
        .arg(&spec)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    for want in ["output.orientation", "upside", "cad", "print"] {
        assert!(err.contains(want), "{want} not in: {err}");
    }
    assert!(!dir.join("seed001_17x35").exists(), "nothing written");
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["generate", "--orient", "sideways", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("sideways"));
}

/// BOPAlgo_ArgumentAnalyzer (argument type, self-interference, small-edge
/// and curve-on-surface tests) on `member`.step of the pair folder `dir`.
fn analyze(dir: &Path, member: &str) -> Value {
    let a = check("analyze", &dir.join(format!("{member}.step")));
    a["solids"][0].clone()
}

#[test]
fn every_template_passes_opencascades_argument_analyzer_by_default() {
    // The default file of every template, both members, and seed 001's
    // octoid variant with spherical ends (its pinion): zero faults of any
    // kind (the test; heel and toe edges within 5e-8 mm of their end
    // faces, under OpenCascade's Precision::Confusion of 1e-7 mm). Each
    // distinct solid is checked once (some 20 s of CPU each): templates that
    // differ only in their analysis sections give the same bytes, and a
    // miter's gear is its pinion but for the names.
    let mut texts: Vec<(String, String)> = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(repo().join("templates"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".toml") && !n.starts_with("batch_"))
        .collect();
    names.sort();
    for n in &names {
        texts.push((n.trim_end_matches(".toml").to_string(), template(n)));
    }
    let sphere = template("seed001_17x35.toml")
        .replace("name = \"seed001_17x35\"", "name = \"sphere\"")
        .replace(
            "[pair]",
            "[pair]\nprofile = \"octoid\"\nend_faces = \"sphere\"",
        );
    assert!(
        sphere.contains("end_faces = \"sphere\""),
        "template changed"
    );
    texts.push(("sphere".into(), sphere));
    let mut seen = std::collections::HashSet::new();
    let mut checked = 0;
    for (name, text) in &texts {
        let pair_name = text
            .lines()
            .find_map(|l| l.strip_prefix("name = \""))
            .and_then(|l| l.split('"').next())
            .unwrap_or_else(|| panic!("{name}: no name"))
            .to_string();
        // The table-1 template holds stated values that contradict its
        // primary parameters on purpose: it builds from them when told to.
        let args: &[&str] = if name.ends_with("_as_stated") {
            &["--write", "step", "--trust", "stated"]
        } else {
            &["--write", "step"]
        };
        let dir = generate(&format!("analyze_{name}"), text, &pair_name, args);
        let members: &[&str] = if name == "sphere" {
            &["pinion"]
        } else {
            &["pinion", "gear"]
        };
        for member in members {
            let text = std::fs::read_to_string(dir.join(format!("{member}.step"))).unwrap();
            let geometry = text.replace("gear", "pinion").replace(&pair_name, "");
            if !seen.insert(geometry) {
                continue;
            }
            let solid = analyze(&dir, member);
            assert_eq!(
                solid["faults"],
                serde_json::json!({}),
                "{name} {member}: {solid}"
            );
            assert_eq!(solid["has_faulty"], false, "{name} {member}");
            checked += 1;
        }
    }
    // Seeds 000, 001 (its stated table and sphere variant), 002, Gleason and Shigley at
    // least: not a vacuous loop.
    assert!(checked >= 9, "only {checked} distinct members checked");
}

#[test]
fn the_opt_out_exact_edges_false_fails_the_curve_on_surface_check() {
    // Without exact edges the heel and toe edges are fitted to the faces'
    // 5e-5 mm target only; OpenCascade's curve-on-surface check then finds
    // them off the exact end faces by more than its tolerance (the failure
    // the default removes, so the test above can fail).
    let text = template("seed001_17x35.toml")
        .replace("name = \"seed001_17x35\"", "name = \"loose\"")
        .replace("[output]", "[output]\nexact_edges = false");
    assert!(text.contains("exact_edges = false"), "template changed");
    let dir = generate("loose", &text, "loose", &["--write", "step"]);
    let solid = analyze(&dir, "pinion");
    let faults = f(&solid["faults"]["BOPAlgo_InvalidCurveOnSurface"]);
    assert!(faults > 0.0, "{solid}");
    assert!(f(&solid["max_curve_on_surface_distance"]) > 1e-7, "{solid}");
}

#[test]
fn output_formats_chooses_the_files_and_write_wins() {
    let text = template("seed001_17x35.toml")
        .replace("name = \"seed001_17x35\"", "name = \"formats\"")
        .replace("[output]", "[output]\nformats = \"3mf, report\"");
    assert!(text.contains("formats = "), "template changed");
    let listing = |dir: &Path| {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        names
    };
    let dir = generate("formats_file", &text, "formats", &[]);
    assert_eq!(listing(&dir), ["pair.3mf", "report.json"]);
    let dir = generate("formats_flag", &text, "formats", &["--write", "drawing"]);
    assert_eq!(listing(&dir), ["gear.svg", "pinion.svg"]);
}

#[test]
fn a_bad_output_format_is_refused_by_name() {
    let dir = scratch("exchange", "bad_formats");
    let spec = dir.join("spec.toml");
    let text =
        template("seed001_17x35.toml").replace("[output]", "[output]\nformats = \"step,stp\"");
    std::fs::write(&spec, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .arg("generate")
        .arg(&spec)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    for want in [
        "output.formats",
        "\"stp\"",
        "step",
        "stl",
        "3mf",
        "report",
        "drawing",
    ] {
        assert!(err.contains(want), "{want} not in: {err}");
    }
    assert!(!dir.join("seed001_17x35").exists(), "nothing written");
}
