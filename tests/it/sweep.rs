//! `bevelforge sweep` as a user runs it: a failing point is recorded and
//! the others complete; the same input gives the same summary bytes; shards
//! merge into the unsharded result.

use crate::helpers::repo;
use std::path::PathBuf;

/// Runs `bevelforge ARGS` from the repository root.
fn bevelforge(args: &[&str]) -> std::process::Output {
    crate::helpers::bevelforge(args, &repo())
}

/// Shaft angle 50 deg (pitch cones 25 deg: 12 teeth at 20 deg are undercut)
/// and 120 deg (sound), two sizes: points 1 and 3 fail, 2 and 4 run.
const FILE: &str = r#"name = "sweep_test"
[pair]
teeth_pinion = 12
teeth_gear = 12
module = 4
pressure_angle = 20
face_width = 8
[load]
torque_gear = 20
speed_pinion = 60
[sweep]
analyses = ["check", "stress"]
degree = 1
face_width_fraction = 0.25
check_mesh_periods = 1
check_step_deg = 0.5
[[sweep.parameter]]
key = "pitch_diameter_pinion"
values = [48, 60]
[[sweep.parameter]]
key = "pair.shaft_angle"
values = [50, 120]
"#;

fn setup(tag: &str) -> (PathBuf, PathBuf) {
    let dir = repo().join("target/sweep-tests").join(tag);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("sweep_test.toml");
    std::fs::write(&file, FILE).unwrap();
    (dir, file)
}

#[test]
fn a_failing_point_is_recorded_and_the_others_complete_with_the_same_bytes() {
    let (dir, file) = setup("failing");
    let out = dir.join("out");
    let run = || {
        let o = bevelforge(&[
            "sweep",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            "2",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out.join("sweep_test/sweep/summary.json")).unwrap()
    };
    let first = run();
    let summary: serde_json::Value = serde_json::from_slice(&first).unwrap();
    let points = summary["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    for (i, p) in points.iter().enumerate() {
        let failed = i % 2 == 0;
        assert_eq!(p["status"], if failed { "error" } else { "ok" }, "{p}");
        if failed {
            assert!(p["error"].as_str().unwrap().contains("undercut"), "{p}");
        } else {
            assert!(p["metrics"][0].as_f64().is_some(), "{p}");
        }
    }
    let point1 = std::fs::read_to_string(out.join("sweep_test/sweep/points/0001.json")).unwrap();
    assert!(point1.contains("undercut"));
    for f in [
        "summary.csv",
        "surfaces.json",
        "report.md",
        "pareto.svg",
        "points/0004.json",
    ] {
        assert!(out.join("sweep_test/sweep").join(f).is_file(), "{f}");
    }
    assert_eq!(run(), first, "same input, same summary bytes");
    let report = std::fs::read(out.join("sweep_test/sweep/report.md")).unwrap();
    run();
    assert_eq!(
        std::fs::read(out.join("sweep_test/sweep/report.md")).unwrap(),
        report
    );
}

#[test]
fn shards_merge_into_the_unsharded_summary() {
    let (dir, file) = setup("shards");
    let (whole, parts) = (dir.join("whole"), dir.join("parts"));
    let f = file.to_str().unwrap();
    assert!(bevelforge(&["sweep", f, "--out", whole.to_str().unwrap()])
        .status
        .success());
    for s in ["1/2", "2/2"] {
        let o = bevelforge(&["sweep", f, "--out", parts.to_str().unwrap(), "--shard", s]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let sd = parts.join("sweep_test/sweep");
    let one = sd.join("summary.shard-1-of-2.json");
    let o = bevelforge(&["sweep", "merge", one.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "a missing shard is refused");
    assert!(String::from_utf8_lossy(&o.stderr).contains("in no summary"));
    let two = sd.join("summary.shard-2-of-2.json");
    let o = bevelforge(&[
        "sweep",
        "merge",
        one.to_str().unwrap(),
        two.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for name in ["summary.json", "surfaces.json", "report.md"] {
        assert_eq!(
            std::fs::read(sd.join(name)).unwrap(),
            std::fs::read(whole.join("sweep_test/sweep").join(name)).unwrap(),
            "{name}"
        );
    }
}

#[test]
fn a_bad_sweep_section_names_the_key_and_exits_2() {
    let (dir, _) = setup("bad");
    for (text, want) in [
        (
            FILE.replace("degree = 1", "degree = 7"),
            "sweep.degree = 7: allowed a whole number 1 to 4",
        ),
        (
            FILE.replace("key = \"pair.shaft_angle\"", "key = \"pair.shaft_angel\""),
            "sweep.parameter.key",
        ),
        (
            FILE.replace("check_step_deg", "check_stepdeg"),
            "did you mean `sweep.check_step_deg`",
        ),
    ] {
        let file = dir.join("bad.toml");
        std::fs::write(&file, text).unwrap();
        let o = bevelforge(&[
            "sweep",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "{err}");
    }
}

/// Seed 001's four RecurDyn load cases (0, 50, 250, 500 N*mm on the gear)
/// as one multibody sweep: every case runs, and after the run-up the gear
/// turns at 157 x 17/35 = 76.257 rad/s within 0.1 % (seed 001's no-load
/// check, at every load); the 50 N*mm case keeps the template's STEP ramp
/// (the derived load_torque scales the file's expression to end at the
/// swept value), so it is the plain `simulate` run of the template.
#[test]
fn seed001_load_cases_run_as_a_multibody_sweep() {
    let (out, _) = setup("seed001-loads");
    let o = bevelforge(&[
        "sweep",
        "templates/seed001_multibody_loads.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv =
        std::fs::read_to_string(out.join("seed001_multibody_loads/sweep/summary.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 4);
    let want = 157.0 * 17.0 / 35.0;
    for (row, load) in rows.iter().zip(["0", "0.05", "0.25", "0.5"]) {
        assert_eq!(row[1], load);
        assert_eq!(row[2], "ok", "{row:?}");
        let speed: f64 = row[3].parse().unwrap();
        assert!(
            (speed / want - 1.0).abs() < 1e-3,
            "{load} N*m: {speed} rad/s"
        );
    }
    let point: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("seed001_multibody_loads/sweep/points/0002.json"))
            .unwrap(),
    )
    .unwrap();
    assert_eq!(
        point["input"]["simulation"]["load_torque"],
        "1*(0.05*STEP(time, 0, 0, 1, 1))"
    );
}

/// Seed 002's sweep: its pairs are exact, so the transmission error over
/// the grid is rounding noise (about 1e-14 deg, far below the check's
/// 1 nrad = 5.7e-8 deg): it is left out of the weighted optimum with a
/// warning naming it, both optima score on the report's 0 (best) to 1
/// scale, and the command names every file it wrote (the points folder
/// with its count).
#[test]
fn seed002_leaves_noise_out_of_the_optimum_and_lists_its_files() {
    let dir = repo().join("target/sweep-tests/seed002");
    let _ = std::fs::remove_dir_all(&dir);
    let o = bevelforge(&[
        "sweep",
        "templates/seed002_sweep.toml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(
        text.matches("warning: objective left out of the weighted optimum: transmission_error")
            .count(),
        1,
        "{text}"
    );
    let sweep = dir.join("seed002_sweep/sweep");
    let a: serde_json::Value =
        serde_json::from_slice(&std::fs::read(sweep.join("surfaces.json")).unwrap()).unwrap();
    let left: Vec<&str> = a["left_out"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l[0].as_str().unwrap())
        .collect();
    assert_eq!(left, ["transmission_error"]);
    for which in ["grid_optimum", "surface_optimum"] {
        let s = a[which]["score"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&s), "{which} scores {s}");
    }
    let report = std::fs::read_to_string(sweep.join("report.md")).unwrap();
    assert!(report.contains("0 is best, 1 worst"));
    assert!(report.contains("Left out of the optimum (weight 0): transmission_error"));
    // Every file at the folder's top is named once; the points by count.
    let top: Vec<String> = std::fs::read_dir(&sweep)
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    for f in &top {
        assert_eq!(text.matches(&format!("/{f}\n")).count(), 1, "{f}: {text}");
    }
    let points = std::fs::read_dir(sweep.join("points")).unwrap().count();
    assert_eq!(points, 49);
    assert!(
        text.contains(&format!("points ({points} point files)")),
        "{text}"
    );
    assert_eq!(text.matches("wrote ").count(), top.len() + 1, "{text}");
}
