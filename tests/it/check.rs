//! `bevelforge check` as a user runs it.

use crate::helpers::repo;
use std::path::PathBuf;

fn run(tag: &str, args: &[&str]) -> (std::process::Output, PathBuf) {
    crate::helpers::run_into(&crate::helpers::scratch("check-tests", tag), args)
}

#[test]
fn check_writes_its_folder_and_finds_a_uniform_mesh() {
    let (out, dir) = run(
        "seed001",
        &[
            "check",
            "templates/seed001_17x35.toml",
            "--range-deg",
            "45",
            "--step-deg",
            "0.1",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let folder = dir.join("seed001_17x35/check");
    for f in [
        "check.json",
        "steps.csv",
        "contact.csv",
        "transmission_error.svg",
        "contact_path.svg",
    ] {
        assert!(folder.join(f).exists(), "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(folder.join("check.json")).unwrap()).unwrap();
    let s = &json["summary"];
    assert!(s["transmission_error_peak_to_peak"].as_f64().unwrap() < 1e-9);
    // 45 deg at 0.1 deg: 450 roll positions, one line each plus the header.
    let steps = std::fs::read_to_string(folder.join("steps.csv")).unwrap();
    assert_eq!(steps.lines().count(), 451);
    assert!(String::from_utf8_lossy(&out.stdout).contains("interference                    none"));
}

#[test]
fn check_names_an_interfering_mounting_error() {
    // Gleason 20:40, backlash 0.08 mm: 0.1 mm of gear shift into mesh is more
    // than the 0.08 Ri / (2 tan 20 sin 63.43 Re) = 0.083 mm it can take.
    let (out, _) = run(
        "shift",
        &[
            "check",
            "templates/gleason_20x40.toml",
            "--range-deg",
            "20",
            "--step-deg",
            "0.2",
            "--gear-axial",
            "-0.1",
        ],
    );
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("INTERFERENCE: coast flanks"), "{text}");
    assert!(
        text.contains("cause: the mounting errors mounting.gear_axial = -0.1"),
        "{text}"
    );
}

#[test]
fn bad_check_options_are_refused_with_the_option_named() {
    for (args, needle) in [
        (vec!["--step-deg", "0"], "--step-deg"),
        (vec!["--rows", "1"], "--rows"),
        (vec!["--shaft-angle-error", "20"], "--shaft-angle-error"),
        (vec!["--range-deg", "nan"], "--range-deg"),
    ] {
        let mut a = vec!["check", "templates/seed001_17x35.toml"];
        a.extend(args.iter());
        let (out, dir) = run("bad", &a);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(needle),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            !dir.join("seed001_17x35").exists(),
            "{args:?}: output written"
        );
    }
}

#[test]
fn the_mesh_check_of_the_step_files_agrees_with_the_analytic_check() {
    // Gleason 20:40 with 0.08 mm backlash: at the nominal (centred) position
    // the flanks are jt/2 cos a Ri/Re = 0.0253 mm apart. The analytic check
    // measures that on the exact teeth; the mesh check on truck's
    // tessellation of the STEP files, whose chords lie within the 0.002 mm
    // tolerance of each face, so the two distances differ by at most twice
    // that (0.004 mm, 16 % of the gap), plus the fit bound.
    let (gen, dir) = run("mesh_gen", &["generate", "templates/gleason_20x40.toml"]);
    assert!(
        gen.status.success(),
        "{}",
        String::from_utf8_lossy(&gen.stderr)
    );
    let pair = dir.join("gleason_20x40");
    let (an, _) = run(
        "mesh_analytic",
        &[
            "check",
            "templates/gleason_20x40.toml",
            "--range-deg",
            "18",
            "--step-deg",
            "4.5",
        ],
    );
    assert!(an.status.success());
    let steps = std::fs::read_to_string(
        repo().join("target/check-tests/mesh_analytic/gleason_20x40/check/steps.csv"),
    )
    .unwrap();
    let analytic: Vec<f64> = steps
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(4).unwrap().parse().unwrap())
        .collect();
    let (pinion, gear) = (pair.join("pinion.step"), pair.join("gear.step"));
    let (mc, mdir) = run(
        "mesh_check",
        &[
            "check",
            "--step",
            pinion.to_str().unwrap(),
            gear.to_str().unwrap(),
            "--shaft-angle",
            "90",
            "--teeth",
            "20:40",
            "--positions",
            "5",
            "--tolerance",
            "0.002",
        ],
    );
    assert!(
        mc.status.success(),
        "{}",
        String::from_utf8_lossy(&mc.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(mdir.join("mesh_check/mesh_check.json")).unwrap())
            .unwrap();
    let mesh: Vec<f64> = json["positions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["distance"].as_f64().unwrap())
        .collect();
    assert_eq!(analytic.len(), 4);
    eprintln!("analytic {analytic:?}, mesh {mesh:?}");
    for (i, a) in analytic.iter().enumerate() {
        assert!((a - 0.0253).abs() < 1e-3, "analytic clearance {a}");
        assert!(
            (mesh[i] - a).abs() < 0.004,
            "roll {i}: mesh {} vs analytic {a}",
            mesh[i]
        );
    }
}
