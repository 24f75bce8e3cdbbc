//! Over-specified tables on the command line: seed 001's Table 1 as the
//! paper prints it is refused (exit 2, every contradiction named with both
//! values and what it implies) unless `--trust stated`, which builds it.

use crate::helpers::{bevelforge, repo, scratch};

/// Where this file's scratch folders go, under target/.
const SUITE: &str = "cli-tests/stated";

fn as_stated_path() -> String {
    repo()
        .join("templates/seed001_table1_as_stated.toml")
        .display()
        .to_string()
}

const KEYS: [&str; 7] = [
    "stated.pitch_angle_pinion",
    "stated.pitch_angle_gear",
    "stated.face_angle_pinion",
    "stated.face_angle_gear",
    "stated.root_angle_pinion",
    "stated.root_angle_gear",
    "stated.outer_cone_distance",
];

fn assert_every_contradiction_named(err: &str) {
    for key in KEYS {
        assert!(err.contains(&format!("{key} = ")), "{key} not named: {err}");
    }
    // Both values and the implication: the seed's pitch angle, ours, 21:34.
    for needle in [
        "31°41'59.0\"",
        "25°54'23.4\"",
        "21:34",
        "51.1700 mm",
        "58.3652 mm",
        "--trust stated",
    ] {
        assert!(err.contains(needle), "lacks {needle:?}: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn generate_refuses_the_table_and_writes_nothing() {
    let dir = scratch(SUITE, "refuse");
    let out = bevelforge(&["generate", &as_stated_path(), "--out", "out"], &dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_every_contradiction_named(&err);
    assert!(
        !dir.join("out").exists() || std::fs::read_dir(dir.join("out")).unwrap().next().is_none()
    );
}

#[test]
fn explain_refuses_the_table_too() {
    let dir = scratch(SUITE, "explain_refuse");
    let out = bevelforge(&["explain", &as_stated_path()], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert_every_contradiction_named(&String::from_utf8_lossy(&out.stderr));
}

#[test]
fn trust_stated_builds_the_table_as_printed() {
    let dir = scratch(SUITE, "trust");
    let out = bevelforge(
        &[
            "generate",
            &as_stated_path(),
            "--out",
            "out",
            "--trust",
            "stated",
        ],
        &dir,
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("warning: --trust stated: built from"),
        "{text}"
    );
    for key in KEYS {
        assert!(text.contains(key), "override {key} not listed: {text}");
    }
    let folder = dir.join("out/seed001_table1_as_stated");
    for f in [
        "pinion.step",
        "gear.step",
        "pair.step",
        "report.json",
        "pinion.svg",
        "gear.svg",
    ] {
        assert!(folder.join(f).exists(), "{f}");
    }
    // explain --json --trust stated: the stated cones, in radians.
    let out = bevelforge(
        &["explain", &as_stated_path(), "--json", "--trust", "stated"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d1 = v["pinion"]["pitch_angle_rad"].as_f64().unwrap();
    assert!((d1 - (31.0 + 41.0 / 60.0 + 59.0 / 3600.0f64).to_radians()).abs() < 1e-12);
    assert!((v["outer_cone_distance_mm"].as_f64().unwrap() - 51.17).abs() < 1e-12);
}

#[test]
fn explain_prints_every_number_with_units_and_draws() {
    let dir = scratch(SUITE, "explain");
    let file = repo()
        .join("templates/gleason_20x40.toml")
        .display()
        .to_string();
    let out = bevelforge(&["explain", &file, "--drawing", "dwg"], &dir);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for row in [
        "outer cone distance Re                      67.0820 mm",
        "face cone angle                             30°29'13.2\" (30.486989°)",
        "inner outside diameter di (toe tip)         44.8425 mm",
        "undercut margin zv - zv_min",
        "top land, virtual spur (toe)",
    ] {
        assert!(text.contains(row), "lacks {row:?}:\n{text}");
    }
    assert!(dir.join("dwg/pinion.svg").exists() && dir.join("dwg/gear.svg").exists());
    let json = bevelforge(&["explain", &file, "--json"], &dir);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert!((v["gear"]["outside_diameter_mm"].as_f64().unwrap() - 121.7575).abs() < 1e-4);
}
