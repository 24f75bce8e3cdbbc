//! The command line as a user meets it: bad input is refused with a message
//! naming the field, its value and what is allowed, exit code 2 and no output;
//! good input gives the same bytes every time.

use crate::helpers::{bevelforge, files_under, refused, scratch, template};

/// Where this file's scratch folders go, under target/.
const SUITE: &str = "cli-tests";

fn seed001() -> String {
    template("seed001_17x35.toml")
}

/// Generates `text` and asserts a refusal whose message holds every `needle`.
fn assert_refused(tag: &str, text: &str, needles: &[&str]) {
    let dir = scratch(SUITE, tag);
    std::fs::write(dir.join("spec.toml"), text).unwrap();
    refused(&dir, &["generate", "spec.toml", "--out", "out"], needles);
}

fn with(line_from: &str, line_to: &str) -> String {
    let s = seed001();
    assert!(s.contains(line_from), "template lacks {line_from}");
    s.replacen(line_from, line_to, 1)
}

#[test]
fn zero_teeth_are_refused() {
    assert_refused(
        "zero_teeth",
        &with("teeth_pinion = 17", "teeth_pinion = 0"),
        &["pair.teeth_pinion", "0", "integers from 5 to 400"],
    );
}

#[test]
fn a_negative_module_is_refused() {
    assert_refused(
        "negative_module",
        &with("module = 3.0", "module = -3.0"),
        &["pair.module", "-3", "allowed 0.05 to 100 mm"],
    );
}

#[test]
fn a_non_finite_module_is_refused() {
    assert_refused(
        "nan_module",
        &with("module = 3.0", "module = nan"),
        &["pair.module", "nan", "allowed 0.05 to 100 mm"],
    );
    assert_refused(
        "inf_module",
        &with("module = 3.0", "module = inf"),
        &["pair.module", "inf"],
    );
}

#[test]
fn a_face_width_beyond_the_cone_distance_is_refused() {
    // Re = m z2 / (2 sin d2) = 3 * 35 / (2 sin 64.09 deg) = 58.365 mm.
    assert_refused(
        "wide_face",
        &with("face_width = 12.0", "face_width = 60.0"),
        &["pair.face_width", "60 mm", "58.36"],
    );
}

#[test]
fn a_face_width_beyond_a_third_of_the_cone_distance_warns_and_builds() {
    let dir = scratch(SUITE, "warn_face");
    std::fs::write(
        dir.join("spec.toml"),
        with("face_width = 12.0", "face_width = 20.0"),
    )
    .unwrap();
    let out = bevelforge(&["generate", "spec.toml", "--out", "out"], &dir);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("warning: pair.face_width = 20 mm is above Re/3 = 19.45"),
        "{text}"
    );
    assert!(dir.join("out/seed001_17x35/pinion.step").exists());
}

#[test]
fn pointed_teeth_are_refused() {
    // z1 = 12 with x = 0.8: the virtual spur gear (zv = 12.7, alpha 25 deg)
    // has a negative top land, s_a = d_va (s / d_v + inv a - inv a_a) < 0.
    let text = with(
        "teeth_pinion = 17",
        "teeth_pinion = 12\nprofile_shift = 0.8",
    );
    assert_refused(
        "pointed",
        &text,
        &["pinion", "pointed teeth", "pair.profile_shift"],
    );
}

#[test]
fn a_bore_larger_than_the_root_is_refused() {
    assert_refused(
        "big_bore",
        &with("bore = 12.0", "bore = 60.0"),
        &["pinion.bore", "60"],
    );
}

#[test]
fn an_unknown_key_names_the_nearest_known_one() {
    assert_refused(
        "typo",
        &with("module = 3.0", "modul = 3.0"),
        &["modul", "pair.module"],
    );
}

#[test]
fn a_malformed_angle_is_refused() {
    assert_refused(
        "dms",
        &with("pressure_angle = 25", "pressure_angle = \"25d61m\""),
        &["pair.pressure_angle", "25d61m"],
    );
}

#[test]
fn a_missing_file_is_refused() {
    let dir = scratch(SUITE, "missing");
    let out = bevelforge(&["generate", "nowhere.toml", "--out", "out"], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("nowhere.toml"));
    assert!(files_under(&dir.join("out")).is_empty());
}

#[test]
fn a_bad_run_leaves_an_earlier_good_folder_whole() {
    let dir = scratch(SUITE, "stale");
    std::fs::write(dir.join("spec.toml"), seed001()).unwrap();
    assert!(bevelforge(&["generate", "spec.toml", "--out", "out"], &dir)
        .status
        .success());
    let before: Vec<_> = files_under(&dir.join("out"))
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    std::fs::write(dir.join("spec.toml"), with("module = 3.0", "module = -1")).unwrap();
    assert_eq!(
        bevelforge(&["generate", "spec.toml", "--out", "out"], &dir)
            .status
            .code(),
        Some(2)
    );
    let after: Vec<_> = files_under(&dir.join("out"))
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    assert!(before == after, "a refused run touched the earlier output");
}

#[test]
fn the_same_input_gives_the_same_bytes() {
    let dir = scratch(SUITE, "determinism");
    std::fs::write(dir.join("spec.toml"), seed001()).unwrap();
    for out in ["a", "b"] {
        let o = bevelforge(&["generate", "spec.toml", "--out", out], &dir);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let a = files_under(&dir.join("a"));
    let b = files_under(&dir.join("b"));
    assert_eq!(a.len(), 9, "{a:?}"); // 3 STEP, 2 STL, pair.3mf, report, 2 SVG
    for (pa, pb) in a.iter().zip(&b) {
        assert_eq!(pa.file_name(), pb.file_name());
        assert!(
            std::fs::read(pa).unwrap() == std::fs::read(pb).unwrap(),
            "{} differs between runs",
            pa.display()
        );
    }
}

#[test]
fn generate_without_a_file_builds_the_documented_default() {
    let dir = scratch(SUITE, "default");
    let o = bevelforge(&["generate", "--out", "out"], &dir);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "pinion.step",
        "gear.step",
        "pair.step",
        "pinion.stl",
        "gear.stl",
        "report.json",
        "pinion.svg",
        "gear.svg",
    ] {
        assert!(dir.join("out/seed001_17x35").join(f).exists(), "{f}");
    }
}

#[test]
fn ascii_stl_is_written_on_request() {
    let dir = scratch(SUITE, "ascii");
    let o = bevelforge(
        &[
            "generate",
            "--out",
            "out",
            "--ascii",
            "--stl-tolerance",
            "0.05",
        ],
        &dir,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stl = std::fs::read_to_string(dir.join("out/seed001_17x35/pinion.stl")).unwrap();
    assert!(stl.starts_with("solid "), "{}", &stl[..40]);
    assert!(
        stl.contains("facet normal") && stl.contains("outer loop"),
        "ascii STL facets"
    );
    assert!(
        stl.trim_end()
            .lines()
            .last()
            .unwrap()
            .starts_with("endsolid"),
        "ascii STL end"
    );
}

#[test]
fn a_bad_stl_tolerance_is_refused() {
    let dir = scratch(SUITE, "tol");
    let o = bevelforge(&["generate", "--out", "out", "--stl-tolerance", "0"], &dir);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--stl-tolerance"));
    assert!(files_under(&dir.join("out")).is_empty());
}

#[test]
fn a_keyway_through_the_hub_is_refused() {
    // Pinion bore 12, hub 24: a 4 mm slot 5 mm deep reaches radius
    // sqrt(11^2 + 2^2) = 11.18 mm, within half a module (1.5) of the hub's 12.
    let text = with(
        "bore = 12.0",
        "bore = 12.0\nkeyway_width = 4.0\nkeyway_depth = 5.0",
    );
    assert_refused("deep_keyway", &text, &["pinion.keyway_depth", "5", "hub"]);
}

#[test]
fn a_keyway_needs_both_width_and_depth() {
    assert_refused(
        "half_keyway",
        &with("bore = 12.0", "bore = 12.0\nkeyway_width = 4.0"),
        &["pinion.keyway_width", "pinion.keyway_depth"],
    );
}

#[test]
fn a_web_thicker_than_the_body_is_refused() {
    let text = with("bore = 25.0", "bore = 25.0\nweb_thickness = 30.0");
    assert_refused(
        "thick_web",
        &text,
        &["gear.web_thickness", "30", "axial length"],
    );
}

#[test]
fn a_pinion_at_the_undercut_limit_builds_with_a_certified_fit() {
    // 13:16 at 20 deg, virtual teeth 16.75 against the rack's limit 17.10.
    let text = seed001()
        .replace("teeth_pinion = 17", "teeth_pinion = 13")
        .replace("teeth_gear = 35", "teeth_gear = 16")
        .replace("pressure_angle = 25 ", "pressure_angle = 20 ")
        .replace("bore = 25.0                 # mm", "bore = 14.0")
        .replace("hub_diameter = 45.0\n", "");
    let dir = scratch(SUITE, "undercut_limit");
    std::fs::write(dir.join("spec.toml"), text).unwrap();
    let out = bevelforge(&["generate", "spec.toml", "--out", "out"], &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("out/seed001_17x35/report.json")).unwrap())
            .unwrap();
    let fit = report["members"][0]["fit"]["max_deviation"]
        .as_f64()
        .unwrap();
    assert!(fit <= 1e-4, "fit bound {fit} mm above 0.1 um");
}
