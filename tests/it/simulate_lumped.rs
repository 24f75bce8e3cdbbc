//! `bevelforge simulate --model lumped` as a user runs it.

use crate::helpers::repo;
use std::path::PathBuf;

fn run(tag: &str, args: &[&str]) -> (std::process::Output, PathBuf) {
    crate::helpers::run_into(&crate::helpers::scratch("simulate-tests", tag), args)
}

fn read(path: PathBuf) -> Vec<u8> {
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn the_template_runs_and_repeats_byte_for_byte() {
    let args = [
        "simulate",
        "templates/seed002_lumped.toml",
        "--model",
        "lumped",
        "--sweep",
        "6000:30000:5",
    ];
    let (out, dir) = run("template-a", &args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let folder = dir.join("seed002_lumped/simulate");
    let json: serde_json::Value =
        serde_json::from_slice(&read(folder.join("lumped.json"))).unwrap();
    let kv = json["run"]["dynamic_factor"].as_f64().unwrap();
    assert!(kv > 1.0 && kv < 1.1, "{kv}");
    let mean = json["run"]["peaks"]["mean_force_n"].as_f64().unwrap();
    let stat = json["run"]["static_mesh_force_n"].as_f64().unwrap();
    assert!((mean - stat).abs() / stat < 0.01, "{mean} {stat}");
    let csv = String::from_utf8(read(folder.join("lumped.csv"))).unwrap();
    assert!(csv.starts_with("time_s,pinion_roll_deg,"));
    assert_eq!(csv.lines().count(), 4002);
    let sweep = String::from_utf8(read(folder.join("sweep.csv"))).unwrap();
    assert_eq!(sweep.lines().count(), 6);
    assert!(String::from_utf8(read(folder.join("sweep.svg")))
        .unwrap()
        .contains("<svg"));
    assert!(String::from_utf8(read(folder.join("mesh_force.svg")))
        .unwrap()
        .contains("<polyline"));
    // Same input, same bytes.
    let (again, dir2) = run("template-b", &args);
    assert!(again.status.success());
    let folder2 = dir2.join("seed002_lumped/simulate");
    for f in [
        "lumped.json",
        "lumped.csv",
        "mesh_force.svg",
        "sweep.csv",
        "sweep.svg",
    ] {
        assert!(read(folder.join(f)) == read(folder2.join(f)), "{f} differs");
    }
}

#[test]
fn a_bad_expression_exits_2_naming_key_and_column() {
    let dir = repo().join("target/simulate-tests/bad-expr");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let template = std::fs::read_to_string(repo().join("templates/seed002_lumped.toml")).unwrap();
    let bad = template.replace(
        "input_speed = \"STEP(time, 0, 0, 0.5, 60*6d)\"",
        "input_speed = \"STEP(time, 0, 0, 0.5 60*6d)\"",
    );
    assert_ne!(bad, template);
    let file = dir.join("bad.toml");
    std::fs::write(&file, bad).unwrap();
    let (out, outdir) = run("bad-expr-out", &["simulate", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("simulation.input_speed")
            && err.contains("column 22")
            && err.contains("expected `,` or `)`"),
        "{err}"
    );
    assert!(
        !outdir.join("seed002_lumped").exists(),
        "nothing is written"
    );
}

#[test]
fn bad_options_exit_2() {
    for args in [
        vec![
            "simulate",
            "templates/seed002_lumped.toml",
            "--sweep",
            "100:200",
        ],
        vec![
            "simulate",
            "templates/seed002_lumped.toml",
            "--sweep",
            "-5:200:3",
        ],
        vec![
            "simulate",
            "templates/seed002_lumped.toml",
            "--model",
            "finite-elements",
        ],
    ] {
        let (out, _) = run("bad-options", &args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
    // A sweep needs a load to divide by.
    let dir = repo().join("target/simulate-tests/no-load");
    std::fs::create_dir_all(&dir).unwrap();
    let template = std::fs::read_to_string(repo().join("templates/seed002_lumped.toml")).unwrap();
    let file = dir.join("no_load.toml");
    std::fs::write(
        &file,
        template.replace("load_torque = \"50\"", "load_torque = \"0\""),
    )
    .unwrap();
    let (out, _) = run(
        "no-load-out",
        &["simulate", file.to_str().unwrap(), "--sweep", "100:200:2"],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("simulation.load_torque"));
}

#[test]
fn a_run_that_cannot_converge_leaves_a_marked_partial_history() {
    // RK4 at 5e-5 s (the output step): the highest mode of the linearised
    // model (10.7 kHz, the mesh coupled with the bearings) has h w = 3.4,
    // beyond RK4's stability limit on the imaginary axis (2.8), so the
    // state grows until it overflows.
    let dir = crate::helpers::scratch("simulate-tests", "partial");
    let template = std::fs::read_to_string(repo().join("templates/seed002_lumped.toml")).unwrap();
    let short = template.replace("duration = 1.0", "duration = 0.2");
    assert_ne!(short, template);
    let good = dir.join("good.toml");
    std::fs::write(&good, &short).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        format!("{short}integrator = \"rk4\"\nrk4_step = 5e-5\n"),
    )
    .unwrap();
    let folder = dir.join("out/seed002_lumped/simulate");
    let (out, _) =
        crate::helpers::run_into(&dir.join("out"), &["simulate", good.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(folder.join("lumped.csv").exists());

    let (out, _) = crate::helpers::run_into(&dir.join("out"), &["simulate", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let json: serde_json::Value =
        serde_json::from_slice(&read(folder.join("lumped.json"))).unwrap();
    assert_eq!(json["complete"], false);
    let t = json["stopped_at_s"].as_f64().unwrap();
    assert!(t > 0.0 && t < 0.2, "{t}");
    assert!(json["stop_reason"].as_str().unwrap().contains("infinite"));
    assert!(json["stop_state"]["gear_speed_rad_s"].is_number(), "{json}");
    assert!(err.contains(&format!("stopped at t = {t} s")), "{err}");
    for word in [
        "pinion_roll_deg = ",
        "mesh_force_n = ",
        "gear_speed_rad_s = ",
        "lumped.partial.csv",
        "simulation.rk4_step",
    ] {
        assert!(err.contains(word), "{word}: {err}");
    }
    let csv = String::from_utf8(read(folder.join("lumped.partial.csv"))).unwrap();
    crate::helpers::assert_whole_rows_ending_at(&csv, t);
    assert!(
        !folder.join("lumped.csv").exists(),
        "a stale full history remains"
    );
    assert!(!folder.join("mesh_force.svg").exists());

    let (out, _) =
        crate::helpers::run_into(&dir.join("out"), &["simulate", good.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(folder.join("lumped.csv").exists());
    assert!(!folder.join("lumped.partial.csv").exists());
}

/// Seed 001's pair (17:35, m 3, b 12, a 25 deg) named `name` with `sim` as
/// its `[simulation]`, written to `dir`.
fn seed001_lumped(dir: &std::path::Path, name: &str, sim: &str) -> PathBuf {
    let text = std::fs::read_to_string(repo().join("templates/seed001_17x35.toml"))
        .unwrap()
        .replace("name = \"seed001_17x35\"", &format!("name = \"{name}\""));
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, format!("{text}\n[simulation]\n{sim}")).unwrap();
    file
}

/// Seed 001's mean base radii by hand, l_i = (m z_i / 2)(1 - b / (2 Re)) cos a
/// with Re = m z1 / (2 sin d1), tan d1 = z1/z2 (shaft angle 90 deg), m.
fn seed001_base_radii() -> [f64; 2] {
    let (m, z1, z2, b) = (3.0f64, 17.0f64, 35.0f64, 12.0f64);
    let re = m * z1 / (2.0 * (z1 / z2).atan().sin());
    [z1, z2].map(|z| m * z / 2.0 * (1.0 - b / (2.0 * re)) * 25f64.to_radians().cos() * 1e-3)
}

/// The columns `names` of a history CSV.
fn columns(csv: &str, names: &[&str]) -> Vec<Vec<f64>> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at: Vec<usize> = names
        .iter()
        .map(|n| {
            header
                .iter()
                .position(|h| h == n)
                .unwrap_or_else(|| panic!("{n}"))
        })
        .collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    at.iter()
        .map(|&i| rows.iter().map(|r| r[i].parse().unwrap()).collect())
        .collect()
}

#[test]
fn a_speed_driven_gear_loads_the_mesh_with_the_pinion_torque() {
    // The gear at a constant 20 rad/s, the pinion resisting with 10 N*m:
    // from the start in equilibrium the mean mesh force is |T1| / l1, on
    // the coast flanks (the gear drives), and the gear's drive takes T1 z2/z1.
    let dir = crate::helpers::scratch("simulate-tests", "gear-driven");
    let file = seed001_lumped(
        &dir,
        "gear_driven",
        "drive = \"torque\"\ninput_torque = \"-10\"\nload = \"speed\"\noutput_speed = \"20\"\nduration = 0.2\n",
    );
    let (out, _) =
        crate::helpers::run_into(&dir.join("out"), &["simulate", file.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let folder = dir.join("out/gear_driven/simulate");
    let json: serde_json::Value =
        serde_json::from_slice(&read(folder.join("lumped.json"))).unwrap();
    let run = &json["run"];
    assert_eq!(run["load"], "speed");
    assert_eq!(run["output_speed"], "20");
    assert_eq!(run["input_torque"], "-10");
    let l1 = seed001_base_radii()[0];
    let want = 10.0 / l1;
    let mean = run["peaks"]["mean_force_n"].as_f64().unwrap();
    assert!(mean < 0.0, "coast flanks: {mean}");
    assert!(
        (mean.abs() / want - 1.0).abs() < 0.02,
        "mean mesh force {mean} N, want -{want} N"
    );
    let t2 = run["mean_torques"]["load_torque_n_m"].as_f64().unwrap();
    let want_t2 = -10.0 * 35.0 / 17.0;
    assert!(
        (t2 / want_t2 - 1.0).abs() < 0.02,
        "gear torque {t2}, want {want_t2}"
    );
    // The pinion starts at output_speed(0) z2/z1 and stays there on average.
    let csv = String::from_utf8(read(folder.join("lumped.csv"))).unwrap();
    let c = columns(
        &csv,
        &["pinion_speed_rad_s", "gear_speed_rad_s", "load_torque_n_m"],
    );
    assert!((c[0][0] - 20.0 * 35.0 / 17.0).abs() < 1e-9, "{}", c[0][0]);
    assert!(c[1].iter().all(|&w| w == 20.0));
    let w1 = c[0].iter().sum::<f64>() / c[0].len() as f64;
    assert!((w1 / (20.0 * 35.0 / 17.0) - 1.0).abs() < 1e-3, "{w1}");
    eprintln!("mean mesh force {mean:.3} N (want -{want:.3}), gear torque {t2:.5} N*m (want {want_t2:.5})");

    // Ramping the gear at 2000 rad/s^2 its drive also accelerates both
    // members rigidly: T_gear = T1 z2/z1 - w2' (J1 (z2/z1)^2 + J2).
    let file = seed001_lumped(
        &dir,
        "gear_ramp",
        "drive = \"torque\"\ninput_torque = \"-10\"\nload = \"speed\"\noutput_speed = \"20 + 2000*time\"\nduration = 0.2\n",
    );
    let (out, _) =
        crate::helpers::run_into(&dir.join("out"), &["simulate", file.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_slice(&read(dir.join("out/gear_ramp/simulate/lumped.json"))).unwrap();
    let j = |i: usize| json["setup"]["inertia_kg_mm2"][i].as_f64().unwrap() * 1e-6;
    let r = 17.0 / 35.0;
    let want = -10.0 / r - 2000.0 * (j(0) / (r * r) + j(1));
    let got = json["run"]["mean_torques"]["load_torque_n_m"]
        .as_f64()
        .unwrap();
    assert!(
        (got / want - 1.0).abs() < 0.01,
        "gear torque {got} N*m, want {want}"
    );
    eprintln!("ramped: gear torque {got:.4} N*m, want {want:.4}");
}

#[test]
fn an_input_torque_accelerates_the_lumped_pair_at_the_rigid_body_rate() {
    // 0.5 N*m on the pinion against 0.2 N*m on the gear from 20 rad/s:
    // a = (T1 - T_load z1/z2) / (J1 + J2 (z1/z2)^2), J from the summary,
    // checked against the mass properties `generate` prints.
    let dir = crate::helpers::scratch("simulate-tests", "accelerate");
    let file = seed001_lumped(
        &dir,
        "accelerate",
        "drive = \"torque\"\ninput_speed = \"20\"\ninput_torque = \"0.5\"\nload_torque = \"0.2\"\nduration = 0.2\n",
    );
    let (out, _) =
        crate::helpers::run_into(&dir.join("out"), &["simulate", file.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (out, _) =
        crate::helpers::run_into(&dir.join("gen"), &["generate", file.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let folder = dir.join("out/accelerate/simulate");
    let json: serde_json::Value =
        serde_json::from_slice(&read(folder.join("lumped.json"))).unwrap();
    let report: serde_json::Value =
        serde_json::from_slice(&read(dir.join("gen/accelerate/report.json"))).unwrap();
    let mut j = [0.0; 2];
    for (i, ji) in j.iter_mut().enumerate() {
        let m = &report["members"][i]["mass"];
        let (cx, cy) = (
            m["centroid"][0].as_f64().unwrap(),
            m["centroid"][1].as_f64().unwrap(),
        );
        let about_axis = m["inertia"][2][2].as_f64().unwrap()
            + m["mass"].as_f64().unwrap() * (cx * cx + cy * cy);
        *ji = json["setup"]["inertia_kg_mm2"][i].as_f64().unwrap();
        assert!(
            (*ji / about_axis - 1.0).abs() < 1e-9,
            "member {i}: {ji} vs {about_axis}"
        );
    }
    let [j1, j2] = j.map(|x| x * 1e-6);
    let r = 17.0 / 35.0;
    let want = (0.5 - 0.2 * r) / (j1 + j2 * r * r);
    let csv = String::from_utf8(read(folder.join("lumped.csv"))).unwrap();
    let c = columns(&csv, &["time_s", "pinion_speed_rad_s", "gear_speed_rad_s"]);
    let slope = |w: &[f64]| {
        let n = w.len() as f64;
        let mt = c[0].iter().sum::<f64>() / n;
        let mw = w.iter().sum::<f64>() / n;
        let num: f64 = c[0].iter().zip(w).map(|(t, w)| (t - mt) * (w - mw)).sum();
        num / c[0].iter().map(|t| (t - mt).powi(2)).sum::<f64>()
    };
    let a1 = slope(&c[1]);
    let a2 = slope(&c[2].iter().map(|w| w / r).collect::<Vec<_>>());
    for (what, a) in [("pinion", a1), ("gear / (z1/z2)", a2)] {
        assert!(
            (a / want - 1.0).abs() < 0.01,
            "{what}: {a} rad/s^2, want {want}"
        );
    }
    eprintln!("acceleration {a1:.3} (pinion), {a2:.3} (gear) rad/s^2, want {want:.3}");
}

#[test]
fn drive_keys_that_do_not_apply_or_do_not_parse_exit_2_naming_them() {
    let dir = crate::helpers::scratch("simulate-tests", "drive-keys");
    for (tag, sim, keys) in [
        (
            "no-output-speed",
            "load = \"speed\"\n",
            &["simulation.output_speed", "simulation.load"][..],
        ),
        (
            "bad-input-torque",
            "drive = \"torque\"\ninput_torque = \"STEP(time, 0, 0, 0.5 2)\"\n",
            &["simulation.input_torque", "column 22"][..],
        ),
        (
            "infinite-input-torque",
            "drive = \"torque\"\ninput_torque = \"sqrt(time - 0.5)\"\n",
            &["simulation.input_torque", "finite"][..],
        ),
        (
            "bad-output-speed",
            "load = \"speed\"\noutput_speed = \"20 *\"\n",
            &["simulation.output_speed", "column"][..],
        ),
        (
            "input-torque-with-speed-drive",
            "drive = \"speed\"\ninput_torque = \"1\"\n",
            &["simulation.input_torque", "simulation.drive"][..],
        ),
        (
            "output-speed-with-torque-load",
            "output_speed = \"20\"\n",
            &["simulation.output_speed", "simulation.load"][..],
        ),
        (
            "load-torque-with-speed-load",
            "load = \"speed\"\noutput_speed = \"20\"\nload_torque = \"5\"\n",
            &["simulation.load_torque", "simulation.load"][..],
        ),
        (
            "free-pinion-without-torque",
            "drive = \"torque\"\nload = \"speed\"\noutput_speed = \"20\"\n",
            &["simulation.input_torque", "simulation.drive", "simulation.load"][..],
        ),
        (
            "input-speed-with-free-pinion-and-speed-load",
            "drive = \"torque\"\ninput_torque = \"1\"\nload = \"speed\"\noutput_speed = \"20\"\ninput_speed = \"5\"\n",
            &["simulation.input_speed", "simulation.drive", "simulation.load"][..],
        ),
    ] {
        let file = seed001_lumped(&dir, tag, &format!("{sim}duration = 0.1\n"));
        for model in ["lumped", "multibody"] {
            let (out, outdir) = crate::helpers::run_into(
                &dir.join("out"),
                &["simulate", file.to_str().unwrap(), "--model", model],
            );
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{tag} ({model}): {err}");
            for key in keys {
                assert!(err.contains(key), "{tag} ({model}): {key} not in {err}");
            }
            assert!(!err.contains("panicked"), "{err}");
            assert!(!outdir.join(tag).exists(), "{tag}: nothing is written");
        }
    }
    // The speed sweep holds a torque-loaded gear: refused with load = speed.
    let file = seed001_lumped(
        &dir,
        "sweep",
        "drive = \"torque\"\ninput_torque = \"1\"\nload = \"speed\"\noutput_speed = \"20\"\n",
    );
    let (out, _) = crate::helpers::run_into(
        &dir.join("out"),
        &["simulate", file.to_str().unwrap(), "--sweep", "100:200:2"],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--sweep") && err.contains("simulation.load"),
        "{err}"
    );
}
