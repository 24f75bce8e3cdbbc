//! Issue 11: the FE mesh stiffness table (`simulation.mesh_stiffness =
//! "fe:PATH"`, the mesh_stiffness.csv `bevelforge fe` writes) read by every
//! command that can carry it, PATH relative to the file that names it: the
//! multibody model, `sweep` (refused where a swept key changes the
//! geometry) and `batch` (a bad row fails alone). Small tables written
//! here, no ccx solve. Cost: about 3 s in all on the 2-core machine (the
//! multibody runs are 4 ms of simulated time, the lumped sweep two 5 ms
//! runs, the batch three report-only rows). The files that name `../fe/k.csv`
//! run with `--allow-outside-paths`, since `..` climbs out of their folder
//! (issue 23 confines table paths to it by default).

use crate::helpers::{bevelforge, files_under, scratch};
use serde_json::Value;
use std::path::Path;

const HEADER: &str = "pinion_roll_deg,mesh_stiffness_n_per_um,loaded_te_urad\n";

/// The rows `rows` (N/um) equally spaced over one pitch of a `z1`-tooth
/// pinion from roll 0, written to `path`.
fn write_table(path: &Path, z1: u32, rows: &[f64]) {
    let pitch = 360.0 / z1 as f64;
    let mut csv = HEADER.to_string();
    for (i, k) in rows.iter().enumerate() {
        csv.push_str(&format!("{},{k},0\n", pitch * i as f64 / rows.len() as f64));
    }
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, csv).unwrap();
}

fn mean(rows: &[f64]) -> f64 {
    rows.iter().sum::<f64>() / rows.len() as f64
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Seed 001's multibody pair with the line law, the pinion held, the gear
/// stepped from 10 to 11 N*m (as `multibody::tests`), 4 ms, and `extra` in
/// `[simulation]`.
fn held_pinion(extra: &str) -> String {
    std::fs::read_to_string(crate::helpers::repo().join("templates/seed001_multibody.toml"))
        .unwrap()
        .replace("contact_law = \"recurdyn\"", "contact_law = \"line\"")
        .replace(
            "contact_stiffness = 10000         # N/mm^m1, the whole tooth pair",
            extra,
        )
        .replace("\"157*STEP(time, 0, 0, 1, 1)\"", "\"0\"")
        .replace(
            "\"0.05*STEP(time, 0, 0, 1, 1)\"",
            "\"10 + STEP(time, 0, 0, 1e-5, 1)\"",
        )
        .replace("duration = 5.0", "duration = 0.004")
}

/// `simulate --model multibody` reads the table relative to the parameter
/// file (run from another folder) and reports its fit: the table's mean
/// over the 48 equally spaced fitted rolls is the six rows' mean (rows
/// equally spaced, linear between them, on every eighth roll: the mean of
/// the periodic interpolation, exactly), within 1e-9.
/// A missing table is exit 2 naming key, value and path, nothing written.
#[test]
fn multibody_reads_the_table_relative_to_the_file() {
    let dir = scratch("fe-tables", "multibody");
    let rows = [150.0, 190.0, 240.0, 210.0, 160.0, 170.0];
    write_table(&dir.join("fe/k.csv"), 17, &rows);
    std::fs::create_dir_all(dir.join("sim")).unwrap();
    std::fs::write(
        dir.join("sim/mb.toml"),
        held_pinion("mesh_stiffness = \"fe:../fe/k.csv\""),
    )
    .unwrap();
    let out = bevelforge(
        &[
            "simulate",
            "sim/mb.toml",
            "--model",
            "multibody",
            "--out",
            "out",
            // `..` climbs out of sim/, which the option allows (issue 23).
            "--allow-outside-paths",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("mesh stiffness from the FE table"), "{text}");
    let j = json(&dir.join("out/seed001_multibody/simulate/multibody.json"));
    let fe = &j["setup"]["fe_stiffness"];
    let k = fe["table_mean_n_per_um"].as_f64().unwrap();
    assert!((k / mean(&rows) - 1.0).abs() < 1e-9, "{k}");
    assert_eq!(fe["reference_torque_n_m"].as_f64(), Some(11.0));
    assert!(fe["fit_error"].as_f64().unwrap() < 1e-4, "{fe}");

    std::fs::write(
        dir.join("sim/bad.toml"),
        held_pinion("mesh_stiffness = \"fe:missing.csv\""),
    )
    .unwrap();
    let out = bevelforge(
        &[
            "simulate",
            "sim/bad.toml",
            "--model",
            "multibody",
            "--out",
            "bad",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("simulation.mesh_stiffness")
            && err.contains("fe:missing.csv")
            && err.contains("sim/missing.csv"),
        "{err}"
    );
    assert!(files_under(&dir.join("bad")).is_empty());
}

/// Seed 002's pair (12:12 at 120 deg) with a lumped `[simulation]` of 5 ms
/// under 50 N*m and the FE table `fe:../fe/k.csv`, swept over `key`.
fn sweep_file(key: &str, values: &str, analyses: &str, metric: &str) -> String {
    let base =
        std::fs::read_to_string(crate::helpers::repo().join("templates/seed002_12x12_120deg.toml"))
            .unwrap();
    format!(
        "{base}\n[simulation]\nload_torque = \"50\"\nduration = 0.005\nmesh_stiffness = \"fe:../fe/k.csv\"\n\n[sweep]\nanalyses = [{analyses}]\nmetrics = [\"{metric}\"]\ndegree = 1\n[[sweep.parameter]]\nkey = \"{key}\"\nvalues = [{values}]\n"
    )
}

/// A sweep of a key that leaves the teeth alone (the mesh damping ratio)
/// reads the table once, relative to the parameter file, and every point's
/// lumped model runs on it: its mean mesh stiffness is the rows' mean (five
/// rows equally spaced from roll 0: 240 samples hit the rows, so exact to
/// 1e-9). Sweeping a geometry key (pair.module, face_width_fraction) with
/// the table is exit 2 before any point runs, naming the key, the value
/// and why, nothing written; a missing table too. Without a simulation
/// among the analyses the table is not used and a geometry sweep runs.
#[test]
fn sweep_reads_the_table_or_refuses_a_geometry_sweep() {
    let dir = scratch("fe-tables", "sweep");
    let rows = [150.0, 190.0, 240.0, 210.0, 160.0];
    write_table(&dir.join("fe/k.csv"), 12, &rows);
    std::fs::create_dir_all(dir.join("s")).unwrap();
    std::fs::write(
        dir.join("s/damping.toml"),
        sweep_file(
            "simulation.mesh_damping_ratio",
            "0.05, 0.1",
            "\"simulate\"",
            "contact_force",
        ),
    )
    .unwrap();
    let out = bevelforge(
        &[
            "sweep",
            "--allow-outside-paths",
            "s/damping.toml",
            "--out",
            "out",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    for p in ["0001", "0002"] {
        let j = json(&dir.join(format!("out/seed002_12x12_120deg/sweep/points/{p}.json")));
        let k = &j["simulate"]["mesh_stiffness"];
        assert_eq!(k["source"], "fe-table", "{j}");
        let kmean = k["mean_mesh_stiffness_n_per_um"].as_f64().unwrap();
        assert!((kmean / mean(&rows) - 1.0).abs() < 1e-9, "{kmean}");
    }

    for (key, values) in [
        ("pair.module", "4, 5"),
        ("face_width_fraction", "0.2, 0.25"),
    ] {
        let name = key.replace('.', "_");
        std::fs::write(
            dir.join(format!("s/{name}.toml")),
            sweep_file(key, values, "\"simulate\"", "contact_force"),
        )
        .unwrap();
        let out = bevelforge(
            &[
                "sweep",
                "--allow-outside-paths",
                &format!("s/{name}.toml"),
                "--out",
                &format!("out-{name}"),
            ],
            &dir,
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{key}: {err}");
        assert!(
            err.contains("simulation.mesh_stiffness")
                && err.contains("fe:../fe/k.csv")
                && err.contains(key)
                && err.contains("changes the teeth"),
            "{key}: {err}"
        );
        assert!(files_under(&dir.join(format!("out-{name}"))).is_empty());
    }

    // Only the check: the table is not used, the module sweep runs.
    std::fs::write(
        dir.join("s/check.toml"),
        sweep_file("pair.module", "4, 5", "\"check\"", "transmission_error").replace(
            "degree = 1",
            "degree = 1\ncheck_mesh_periods = 1\ncheck_step_deg = 1",
        ),
    )
    .unwrap();
    let out = bevelforge(
        &[
            "sweep",
            "--allow-outside-paths",
            "s/check.toml",
            "--out",
            "out-check",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");

    std::fs::remove_file(dir.join("fe/k.csv")).unwrap();
    let out = bevelforge(
        &[
            "sweep",
            "--allow-outside-paths",
            "s/damping.toml",
            "--out",
            "out-missing",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("simulation.mesh_stiffness") && err.contains("fe/k.csv"),
        "{err}"
    );
    assert!(files_under(&dir.join("out-missing")).is_empty());
}

/// A multibody sweep over the load (`load_torque`, which keeps the teeth)
/// reads the table relative to the sweep file and fits the springs at each
/// point's own load: the reference torque is the swept value (the base
/// load's shape scaled to end there), the table's mean the rows' mean.
#[test]
fn a_multibody_sweep_over_the_load_fits_each_point() {
    let dir = scratch("fe-tables", "multibody-sweep");
    let rows = [150.0, 190.0, 240.0, 210.0, 160.0, 170.0];
    write_table(&dir.join("fe/k.csv"), 17, &rows);
    std::fs::create_dir_all(dir.join("s")).unwrap();
    std::fs::write(
        dir.join("s/load.toml"),
        format!(
            "{}\n[sweep]\nanalyses = [\"multibody\"]\nmetrics = [\"mean_contact_force\"]\ndegree = 1\n[[sweep.parameter]]\nkey = \"load_torque\"\nvalues = [11, 22]\n",
            held_pinion("mesh_stiffness = \"fe:../fe/k.csv\"")
        ),
    )
    .unwrap();
    let out = bevelforge(
        &[
            "sweep",
            "--allow-outside-paths",
            "s/load.toml",
            "--out",
            "out",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    for (p, torque) in [("0001", 11.0), ("0002", 22.0)] {
        let j = json(&dir.join(format!("out/seed001_multibody/sweep/points/{p}.json")));
        let fe = &j["multibody"]["fe_stiffness"];
        let t = fe["reference_torque_n_m"].as_f64().unwrap();
        assert!((t / torque - 1.0).abs() < 1e-9, "{p}: {t}");
        let k = fe["table_mean_n_per_um"].as_f64().unwrap();
        assert!((k / mean(&rows) - 1.0).abs() < 1e-9, "{p}: {k}");
    }
}

/// A batch row naming an FE table resolves it relative to the table file
/// (the batch run from another folder): a good table builds, a missing one
/// fails that row only (key, value and the path looked at in the summary),
/// and every other row is written; exit 2 for the failed row.
#[test]
fn batch_resolves_the_table_relative_to_the_table_file() {
    let dir = scratch("fe-tables", "batch");
    write_table(&dir.join("tables/fe/k.csv"), 12, &[150.0, 190.0]);
    let header = "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width,pair.pressure_angle,simulation.mesh_stiffness\n";
    std::fs::write(
        dir.join("tables/t.csv"),
        format!(
            "{header}good,12,24,3,10,25,fe:fe/k.csv\nmissing,12,24,3,10,25,fe:fe/none.csv\nplain,12,24,3,10,25,\n"
        ),
    )
    .unwrap();
    let out = bevelforge(
        &["batch", "tables/t.csv", "--out", "out", "--write", "report"],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    let summary = json(&dir.join("out/batch-summary.json"));
    let rows = summary["rows"].as_array().unwrap();
    let status: Vec<&str> = rows.iter().map(|r| r["status"].as_str().unwrap()).collect();
    assert_eq!(status, ["ok", "error", "ok"], "{summary}");
    let e = rows[1]["error"].as_str().unwrap();
    assert!(
        e.contains("simulation.mesh_stiffness")
            && e.contains("fe:fe/none.csv")
            && e.contains("tables/fe/none.csv"),
        "{e}"
    );
    assert!(dir.join("out/good/report.json").is_file());
    assert!(dir.join("out/plain/report.json").is_file());
    assert!(!dir.join("out/missing").exists());
}
