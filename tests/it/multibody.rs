//! `bevelforge simulate --model multibody` from outside: the library API
//! and the command as a user runs it.

use bevelforge::design::stated::{design_spec, Trust};
use bevelforge::kinematics::Mounting;
use bevelforge::multibody::bearings::MultibodyState;
use bevelforge::multibody::forces::ForceLaw;
use bevelforge::multibody::friction::Friction;
use bevelforge::multibody::run::simulate;
use bevelforge::multibody::setup::{method, setup, setup_mounted};
use bevelforge::spec::{parse_toml, PairSpec};
use std::process::Command;

use crate::helpers::{repo, scratch};

/// Where this file's scratch folders go, under target/.
const SUITE: &str = "multibody-tests";

/// The seed 001 template with `[simulation]` lines replaced or added.
fn seed001_with(changes: &[(&str, &str)]) -> PairSpec {
    template_with("templates/seed001_multibody.toml", changes)
}

/// A template whose last section is `[simulation]`, lines replaced or
/// added; a `section.key` is added at the top of `[section]`.
fn template_with(file: &str, changes: &[(&str, &str)]) -> PairSpec {
    let text = std::fs::read_to_string(repo().join(file)).unwrap();
    parse_toml(&edited(&text, changes)).unwrap()
}

/// `text` with the changes of [`template_with`].
fn edited(text: &str, changes: &[(&str, &str)]) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for (key, value) in changes {
        if let Some((section, bare)) = key.split_once('.') {
            let at = lines
                .iter()
                .position(|l| l.trim() == format!("[{section}]"))
                .unwrap_or_else(|| panic!("no [{section}]"));
            lines.insert(at + 1, format!("{bare} = {value}"));
            continue;
        }
        let line = format!("{key} = {value}");
        match lines
            .iter()
            .position(|l| l.split('=').next().map(str::trim) == Some(*key))
        {
            Some(i) => lines[i] = line,
            None => lines.push(line),
        }
    }
    lines.join("\n")
}

#[test]
fn seed001_no_load_runs_at_the_ratio() {
    let spec = seed001_with(&[
        ("load_torque", "\"0\""),
        ("duration", "1.6"),
        ("measure_from", "1.1"),
    ]);
    let model = setup(&spec, Trust::Primary).unwrap();
    let m = method(&spec, &model);
    let r = simulate(&model, m, model.initial_state(), 1.6, 1e-3, 1.1, &|_| {}).unwrap();
    let want = 157.0 * 17.0 / 35.0;
    let got = r.stats.mean_speed_rad_s[1];
    assert!(
        (got / want - 1.0).abs() < 1e-3,
        "gear {got} rad/s, want {want}"
    );
    assert!((want - 76.257).abs() < 1e-3);
}

#[test]
fn free_spin_conserves_energy() {
    // No damping, no friction, no load, torque drive (both free), turning
    // slowly (0.5 rad/s, so the contact rolls through 1.35 pinion pitches
    // in the second) with the drive flanks pressed 20 um: the contact then
    // holds most of the energy, and a force that is not the penalty
    // potential's gradient would show as drift (at full speed the spin's
    // kinetic energy swamps it). Tolerances 1e-11: at 1e-9 the integrator's
    // own error is 1.4e-3 of the energy here, at 1e-11 3e-5.
    let spec = seed001_with(&[
        ("input_speed", "\"0.5\""),
        ("load_torque", "\"0\""),
        ("drive", "\"torque\""),
        ("contact_damping", "0"),
        ("friction_static", "0"),
        ("friction_dynamic", "0"),
        ("duration", "1.0"),
        ("rel_tolerance", "1e-11"),
        ("abs_tolerance", "1e-11"),
    ]);
    let model = setup(&spec, Trust::Primary).unwrap();
    let mut y0: MultibodyState = model.initial_state();
    let r_mean = model.table.radius[model.table.rows / 2];
    y0[1] -= 20e-6 / r_mean;
    let e0 = model.energy(0.0, &y0);
    let m = method(&spec, &model);
    let r = simulate(&model, m, y0, 1.0, 1e-3, 0.0, &|_| {}).unwrap();
    let (mut worst, mut elastic): (f64, f64) = (0.0, 0.0);
    for s in &r.samples {
        let e = model.energy(s.t, &s.state);
        let kinetic = 0.5 * model.inertia[0] * s.speed[0].powi(2)
            + 0.5 * model.inertia[1] * s.speed[1].powi(2);
        elastic = elastic.max((e - kinetic) / e);
        worst = worst.max((e / e0 - 1.0).abs());
    }
    assert!(
        elastic > 0.2,
        "the contact holds only {elastic} of the energy"
    );
    assert!(worst < 1e-3, "energy drift {worst}");
}

#[test]
fn quasi_static_load_gives_the_static_normal_force() {
    // 0.5 N*m on the gear, slow run (20 rad/s), damped contact, no friction.
    let spec = seed001_with(&[
        ("input_speed", "\"20\""),
        ("load_torque", "\"STEP(time, 0, 0, 0.2, 0.5)\""),
        ("contact_law", "\"impact\""),
        ("contact_damping", "0.5"),
        ("friction_static", "0"),
        ("friction_dynamic", "0"),
        ("duration", "0.5"),
        ("measure_from", "0.3"),
    ]);
    let model = setup(&spec, Trust::Primary).unwrap();
    let m = method(&spec, &model);
    let r = simulate(&model, m, model.initial_state(), 0.5, 1e-3, 0.3, &|_| {}).unwrap();
    let d = design_spec(&spec, Trust::Primary).unwrap();
    let want = 0.5 / (d.gear.mean_pitch_diameter / 2.0 * 1e-3 * d.pressure_angle.cos());
    let got = r.stats.mean_normal_force_n;
    assert!(
        (got / want - 1.0).abs() < 0.02,
        "mean normal force {got} N, want {want} N"
    );
}

#[test]
fn force_laws_match_their_definitions() {
    // ADAMS IMPACT, seed 000's constants: k 4.98e5 N/mm^2.2, e 2.2, cmax 100, d 0.1.
    let impact = ForceLaw::Impact {
        k: 4.98e5,
        e: 2.2,
        cmax: 100.0,
        d: 0.1,
    };
    // x = 0.01 mm: STEP(0.01, 0, 0, 0.1, 100) = 100 * 0.01 * 2.8 = 2.8 N s/mm.
    let x: f64 = 0.01;
    let want = 4.98e5 * x.powf(2.2) + 2.8 * 5.0;
    assert!((impact.force(x, 5.0) - want).abs() < 1e-9 * want);
    assert_eq!(impact.force(0.0, 5.0), 0.0);
    // RecurDyn, seed 001's constants: k 1e4, c 1, m1 1.6, m2 1, m3 2.
    let recurdyn = ForceLaw::Recurdyn {
        k: 1.0e4,
        c: 1.0,
        m1: 1.6,
        m2: 1.0,
        m3: 2.0,
    };
    let want = 1.0e4 * x.powf(1.6) + 20.0 * x * x;
    assert!((recurdyn.force(x, 20.0) - want).abs() < 1e-12);
    // Friction: seed 000's 0.08 / 0.05 with 100 and 1000 mm/s.
    let f = Friction {
        mu_static: 0.08,
        mu_dynamic: 0.05,
        stiction_velocity: 100.0,
        transition_velocity: 1000.0,
    };
    assert!((f.coefficient(100.0) - 0.08).abs() < 1e-15);
    assert!((f.coefficient(2000.0) - 0.05).abs() < 1e-15);
}

#[test]
fn bad_contact_parameters_exit_2_naming_the_key() {
    let dir = repo().join("target/multibody-tests");
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(repo().join("templates/seed001_multibody.toml")).unwrap();
    for (from, to, key) in [
        (
            "contact_exponent = 1.6",
            "contact_exponent = -1",
            "simulation.contact_exponent",
        ),
        (
            "contact_stiffness = 10000",
            "contact_stiffness = 0",
            "simulation.contact_stiffness",
        ),
        (
            "contact_slices = 7",
            "contact_slices = 6.5",
            "simulation.contact_slices",
        ),
        (
            "contact_law = \"recurdyn\"",
            "contact_law = \"adams\"",
            "simulation.contact_law",
        ),
    ] {
        assert!(text.contains(from), "{from}");
        let file = dir.join(format!("{}.toml", key.replace('.', "_")));
        std::fs::write(&file, text.replace(from, to)).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
            .args([
                "simulate",
                file.to_str().unwrap(),
                "--model",
                "multibody",
                "--out",
            ])
            .arg(&dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{to}: {err}");
        assert!(err.contains(key), "{to}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// The mean of `f` over the samples from `from` (s) on.
fn window_mean(
    samples: &[bevelforge::multibody::run::MultibodySample],
    from: f64,
    f: impl Fn(&bevelforge::multibody::run::MultibodySample) -> f64,
) -> f64 {
    let w: Vec<f64> = samples.iter().filter(|s| s.t >= from).map(f).collect();
    w.iter().sum::<f64>() / w.len() as f64
}

#[test]
fn compliant_bearings_carry_the_textbook_bevel_gear_forces() {
    // Quasi-static: 0.5 N*m on the gear ramped in over 0.2 s, the pinion
    // turning slowly (20 rad/s), seed 000's heavily damped IMPACT contact,
    // damped bearings, no friction; a different spring per direction so
    // that a mixed-up axis shows. The textbook puts the force at the pitch
    // point of the mean section; the test takes the pair where the model's
    // mean force is there too:
    // - seed 000's miter pair (35:35), whose path of contact is symmetric
    //   about the pitch point (approach = recess; on the 17:35 pair the
    //   approach is 12 % longer);
    // - spherical end faces: with the back and front cones the end rows
    //   reach the mate's face only on one side of the pitch point, which
    //   turns the pinion's axial force by ~3 % on this pair;
    // - a linear force law: the penetration then grows with the cone
    //   distance, and the force centroid lies sigma^2 / Rm beyond Rm
    //   (0.9 % here; the law's 2.2 would make it 2 %).
    let (kx, ky, kz) = (3.0e5, 4.0e5, 2.0e5); // N/mm
    let spec = template_with(
        "templates/seed000_multibody.toml",
        &[
            ("pair.end_faces", "\"sphere\""),
            ("contact_exponent", "1.0"),
            ("contact_stiffness", "2e3"),
            ("input_speed", "\"20\""),
            ("load_torque", "\"STEP(time, 0, 0, 0.2, 0.5)\""),
            ("friction_static", "0"),
            ("friction_dynamic", "0"),
            ("bearings", "\"compliant\""),
            ("bearing_stiffness_x", &kx.to_string()),
            ("bearing_stiffness_y", &ky.to_string()),
            ("bearing_stiffness_z", &kz.to_string()),
            ("bearing_damping_x", "2"),
            ("bearing_damping_y", "2"),
            ("bearing_damping_z", "2"),
            ("duration", "0.5"),
            ("measure_from", "0.3"),
        ],
    );
    let model = setup(&spec, Trust::Primary).unwrap();
    let m = method(&spec, &model);
    let r = simulate(&model, m, model.initial_state(), 0.5, 1e-3, 0.3, &|_| {}).unwrap();
    // Shigley, Mechanical Engineering Design (9th ed.), sec. 13-15, eqs.
    // 13-38 and 13-39 for straight bevel gears: the tangential force at the
    // mean pitch radius Wt = T / rm, the radial Wr = Wt tan a cos d and the
    // axial Wa = Wt tan a sin d on each member (d its own pitch angle). On a
    // member's own frame (its mesh point at +x for the pinion, -x for the
    // gear) the mesh pushes the pinion by (-Wr1, -Wt, +Wa1) and the gear by
    // (+Wr2, +Wt, +Wa2): radial toward its axis, axial away from the apex,
    // tangential against the pinion's turn; its bearing carries the same.
    let d = design_spec(&spec, Trust::Primary).unwrap();
    let a = d.pressure_angle;
    let wt = 0.5 / (d.gear.mean_pitch_diameter / 2.0 * 1e-3);
    let (d1, d2) = (d.pinion.pitch_angle, d.gear.pitch_angle);
    let want = [
        [-wt * a.tan() * d1.cos(), -wt, wt * a.tan() * d1.sin()],
        [wt * a.tan() * d2.cos(), wt, wt * a.tan() * d2.sin()],
    ];
    let got = r.stats.bearings.expect("compliant bearings report loads");
    let stiffness = [kx, ky, kz];
    let mut report = String::new();
    let mut worst: f64 = 0.0;
    for (i, member) in want.iter().enumerate() {
        for (k, &w) in member.iter().enumerate() {
            let g = got.mean_load_n[i][k];
            // The centres sit where the springs alone carry that force: u = W / k.
            let u_mm = window_mean(&r.samples, 0.3, |s| s.displacement[i][k]) * 1e3;
            let u_want = w / stiffness[k];
            worst = worst
                .max((g / w - 1.0).abs())
                .max((u_mm / u_want - 1.0).abs());
            report += &format!(
                "member {i} dir {k}: load {g:.4} N (Shigley {w:.4} N), displacement {u_mm:.4e} mm (W/k {u_want:.4e} mm)\n"
            );
        }
    }
    assert!(worst < 0.02, "worst {worst}\n{report}");
}

#[test]
fn free_spin_on_compliant_bearings_conserves_energy() {
    // No damping, no friction, no load, torque drive (both free), turning
    // slowly (0.5 rad/s: 1.35 pinion pitches in the second, so the contact
    // rolls through the mesh) with the drive flanks pressed 20 um and soft
    // bearings, so that contact and bearing springs hold a good part of the
    // energy and a force that is not the potential's gradient shows.
    let spec = seed001_with(&[
        ("input_speed", "\"0.5\""),
        ("load_torque", "\"0\""),
        ("drive", "\"torque\""),
        ("contact_damping", "0"),
        ("friction_static", "0"),
        ("friction_dynamic", "0"),
        ("bearings", "\"compliant\""),
        ("bearing_stiffness_x", "1000"),
        ("bearing_stiffness_y", "1500"),
        ("bearing_stiffness_z", "700"),
        ("bearing_damping_x", "0"),
        ("bearing_damping_y", "0"),
        ("bearing_damping_z", "0"),
        ("duration", "1.0"),
        ("rel_tolerance", "1e-9"),
        ("abs_tolerance", "1e-9"),
    ]);
    let model = setup(&spec, Trust::Primary).unwrap();
    let mut y0: MultibodyState = model.initial_state();
    let r_mean = model.table.radius[model.table.rows / 2];
    y0[1] -= 20e-6 / r_mean;
    let e0 = model.energy(0.0, &y0);
    let m = method(&spec, &model);
    let r = simulate(&model, m, y0, 1.0, 1e-3, 0.0, &|_| {}).unwrap();
    let (mut worst, mut moved, mut elastic): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for s in &r.samples {
        for u in &s.displacement {
            moved = moved.max(u.norm());
        }
        // Kinetic energy of the rotations alone: what the springs do not hold.
        let spin = 0.5 * model.inertia[0] * s.speed[0].powi(2)
            + 0.5 * model.inertia[1] * s.speed[1].powi(2);
        let e = model.energy(s.t, &s.state);
        elastic = elastic.max((e - spin) / e);
        worst = worst.max((e / e0 - 1.0).abs());
    }
    assert!(moved > 1e-7, "the centres never moved ({moved} m)");
    assert!(
        elastic > 0.2,
        "springs and translations hold only {elastic} of the energy"
    );
    assert!(worst < 1e-3, "energy drift {worst}");
}

#[test]
fn a_gear_shift_into_mesh_consumes_normal_backlash_at_the_hand_rate() {
    // Gleason 20:40 with jt = 0.08 mm at the outer pitch circle. Moving the
    // gear into mesh by dG closes each flank gap by dG sin a sin d2 (the
    // flank normal's component along the gear axis at the pitch line), so
    // jt loses 2 dG tan a sin d2 at every section while the design backlash
    // scales with the cone distance; the smallest, at the toe, in
    // outer-circle terms: jt = B - 2 dG tan a sin d2 Re / Ri (Gleason's
    // rule for axial movement; src/kinematics/tests.rs checks `check` on
    // it). The multibody model reports the normal backlash at the mean
    // point: jt cos a Rm / Re.
    let mut text = std::fs::read_to_string(repo().join("templates/gleason_20x40.toml")).unwrap();
    text.push_str("\n[simulation]\ncontact_law = \"impact\"\n");
    let spec = parse_toml(&text).unwrap();
    let d = design_spec(&spec, Trust::Primary).unwrap();
    let (a, d2) = (d.pressure_angle, d.gear.pitch_angle);
    let hand = |dg: f64| {
        let jt =
            0.08 - 2.0 * dg * a.tan() * d2.sin() * d.outer_cone_distance / d.inner_cone_distance;
        jt * a.cos() * d.mean_cone_distance / d.outer_cone_distance * 1e3
    };
    for dg in [0.0, 0.01, 0.02] {
        let m = Mounting {
            gear_axial: -dg,
            ..Mounting::default()
        };
        let model = setup_mounted(&spec, Trust::Primary, &m).unwrap();
        let got = model.info.normal_backlash_um;
        // The rule is first order at the pitch line; off it the normal's
        // axial component is larger (the model's rate is ~4 % above the
        // rule's), which 0.02 mm (a quarter of the backlash) keeps within 2 %.
        assert!(
            (got / hand(dg) - 1.0).abs() < 0.02,
            "dG {dg} mm into mesh: normal backlash {got} um, hand {} um",
            hand(dg)
        );
    }
}

#[test]
fn an_offset_moves_the_force_centroid_along_the_face_and_a_shaft_angle_error_does_not() {
    // Quasi-static 0.5 N*m on seed 001's pair (with 0.05 mm of backlash so
    // that the coast flanks stay clear), rigid joints.
    //
    // Hand argument: an offset V moves the pinion along +Y; the drive
    // flank's normal has the component cos a along Y at every section (the
    // flank is a cone through the apex: along the pitch line its normals
    // are parallel), so every row approaches the gear by the same V cos a.
    // The gear's rotation that takes that up opens the rows in proportion
    // to their cone distance, so the toe (the shortest) is left the most
    // pressed: V > 0 moves the force toward the toe, V < 0 toward the heel.
    // A shaft angle error J keeps the base cones tangent to the same
    // planes, so the spherical involutes stay conjugate (only the backlash
    // changes, as `check` finds): the force stays where it was.
    let spec = template_with(
        "templates/seed001_multibody.toml",
        &[
            ("pair.backlash", "0.05"),
            ("input_speed", "\"20\""),
            ("load_torque", "\"STEP(time, 0, 0, 0.2, 0.5)\""),
            ("contact_law", "\"impact\""),
            ("contact_damping", "0.5"),
            ("friction_static", "0"),
            ("friction_dynamic", "0"),
            ("duration", "0.5"),
            ("measure_from", "0.3"),
        ],
    );
    let centroid = |m: Mounting| {
        let model = setup_mounted(&spec, Trust::Primary, &m).unwrap();
        let me = method(&spec, &model);
        let r = simulate(&model, me, model.initial_state(), 0.5, 1e-3, 0.3, &|_| {}).unwrap();
        assert!(r.stats.mean_normal_force_n > 5.0, "{:?}", r.stats);
        r.stats.force_centroid.expect("loaded")
    };
    let nominal = centroid(Mounting::default());
    let offset = |v: f64| Mounting {
        offset: v,
        ..Mounting::default()
    };
    let (toe, heel) = (centroid(offset(0.03)), centroid(offset(-0.03)));
    assert!(
        toe < nominal - 0.03,
        "V = +0.03 mm: {toe}, nominal {nominal}"
    );
    assert!(
        heel > nominal + 0.03,
        "V = -0.03 mm: {heel}, nominal {nominal}"
    );
    let tilted = centroid(Mounting {
        shaft_angle_error: 0.05f64.to_radians(),
        ..Mounting::default()
    });
    assert!(
        (tilted - nominal).abs() < 0.005,
        "J = 0.05 deg: {tilted}, nominal {nominal}"
    );
}

/// `bevelforge simulate FILE --model multibody ARGS --out DIR`.
fn simulate_cli(
    file: &std::path::Path,
    args: &[&str],
    out: &std::path::Path,
) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["simulate", file.to_str().unwrap(), "--model", "multibody"])
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn a_run_that_cannot_converge_leaves_a_marked_partial_history() {
    let dir = scratch(SUITE, "partial");
    let text = std::fs::read_to_string(repo().join("templates/seed001_multibody.toml")).unwrap();
    let good = dir.join("good.toml");
    std::fs::write(&good, edited(&text, &[("duration", "0.05")])).unwrap();
    // A contact 1e5 times stiffer needs steps far below 5e-5 s at the first
    // impact: the error control cannot go on at min_step.
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        edited(
            &text,
            &[
                ("duration", "0.5"),
                ("contact_stiffness", "1e9"),
                ("min_step", "5e-5"),
            ],
        ),
    )
    .unwrap();
    let folder = dir.join("out/seed001_multibody/simulate");
    let out = simulate_cli(&good, &[], &dir.join("out"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(folder.join("multibody.csv").exists());

    let out = simulate_cli(&bad, &[], &dir.join("out"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(folder.join("multibody.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], false);
    let t = json["stopped_at_s"].as_f64().unwrap();
    assert!(t > 0.0 && t < 0.5, "{t}");
    assert!(json["stop_reason"]
        .as_str()
        .unwrap()
        .contains("simulation.min_step"));
    for key in ["pinion_angle_rad", "gear_speed_rad_s", "max_penetration_um"] {
        assert!(json["stop_state"][key].is_number(), "{key}: {json}");
    }
    // The message names the time, the state and the partial file.
    assert!(err.contains(&format!("stopped at t = {t} s")), "{err}");
    for word in [
        "gear_angle_rad = ",
        "pinion_speed_rad_s = ",
        "max_penetration_um = ",
        "multibody.partial.csv",
        "simulation.min_step",
    ] {
        assert!(err.contains(word), "{word}: {err}");
    }
    // Whole rows only, the last one at the time reached; no stale full history.
    let csv = std::fs::read_to_string(folder.join("multibody.partial.csv")).unwrap();
    crate::helpers::assert_whole_rows_ending_at(&csv, t);
    assert!(!folder.join("multibody.csv").exists());
    assert!(!folder.join("multibody.svg").exists());

    // A later complete run removes the partial history.
    let out = simulate_cli(&good, &[], &dir.join("out"));
    assert!(out.status.success());
    assert!(folder.join("multibody.csv").exists());
    assert!(!folder.join("multibody.partial.csv").exists());
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(folder.join("multibody.json")).unwrap()).unwrap();
    assert_eq!(json["complete"], true);
    assert!(json.get("stopped_at_s").is_none());
}

#[test]
fn mounting_options_reach_the_multibody_model_only() {
    let dir = scratch(SUITE, "mounting");
    let text = std::fs::read_to_string(repo().join("templates/seed001_multibody.toml")).unwrap();
    let file = dir.join("short.toml");
    std::fs::write(
        &file,
        edited(&text, &[("pair.backlash", "0.05"), ("duration", "0.05")]),
    )
    .unwrap();
    let out = simulate_cli(
        &file,
        &["--offset", "0.02", "--gear-axial", "-0.01"],
        &dir.join("out"),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(
        &std::fs::read(dir.join("out/seed001_multibody/simulate/multibody.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(json["setup"]["mounting"]["offset_mm"], 0.02);
    assert_eq!(json["setup"]["mounting"]["gear_axial_mm"], -0.01);
    assert!(json["results"]["force_centroid"].is_number());
    // Out of range, and the lumped model (nominal mounting only): exit 2 naming the option.
    let out = simulate_cli(&file, &["--offset", "9"], &dir.join("out"));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--offset"));
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args([
            "simulate",
            file.to_str().unwrap(),
            "--model",
            "lumped",
            "--offset",
            "0.02",
            "--out",
        ])
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--offset") && err.contains("multibody"),
        "{err}"
    );
}

/// Seed 001's pair by hand (shaft angle 90 deg, 17:35, m 3, b 12, a 25
/// deg): the mean pitch radii rm_i = (m z_i / 2)(1 - b / (2 Re)) with
/// Re = m z1 / (2 sin d1), tan d1 = z1/z2, m; and cos a.
fn seed001_by_hand() -> ([f64; 2], f64) {
    let (m, z1, z2, b) = (3.0f64, 17.0f64, 35.0f64, 12.0f64);
    let d1 = (z1 / z2).atan();
    let re = m * z1 / (2.0 * d1.sin());
    let rm = [z1, z2].map(|z| m * z / 2.0 * (1.0 - b / (2.0 * re)) * 1e-3);
    (rm, 25f64.to_radians().cos())
}

/// The seed 001 template's text with the `[simulation]` lines of the keys
/// in `drop` removed, then [`edited`] by `changes`.
fn seed001_text_without(drop: &[&str], changes: &[(&str, &str)]) -> String {
    let text = std::fs::read_to_string(repo().join("templates/seed001_multibody.toml")).unwrap();
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !drop.contains(&l.split('=').next().unwrap_or("").trim()))
        .collect();
    edited(&kept.join("\n"), changes)
}

/// Damped IMPACT contact without friction: the mesh follows the torques quasi-statically.
const QUIET_CONTACT: [(&str, &str); 4] = [
    ("contact_law", "\"impact\""),
    ("contact_damping", "0.5"),
    ("friction_static", "0"),
    ("friction_dynamic", "0"),
];

#[test]
fn a_speed_driven_gear_drives_a_torque_driven_pinion() {
    // A speed increaser: the gear runs up to 157 x 17/35 = 76.257 rad/s by
    // STEP over 1 s and drives the pinion, which resists with 0.02 N*m;
    // measured from 1.2 s, when the run-up has settled.
    let t1: f64 = -0.02;
    let mut changes = vec![
        ("drive", "\"torque\""),
        ("input_torque", "\"-0.02\""),
        ("load", "\"speed\""),
        ("output_speed", "\"157*17/35*STEP(time, 0, 0, 1, 1)\""),
        ("duration", "2.0"),
        ("measure_from", "1.2"),
    ];
    changes.extend(QUIET_CONTACT);
    let text = seed001_text_without(&["input_speed", "load_torque"], &changes);
    let spec = parse_toml(&text).unwrap();
    let model = setup(&spec, Trust::Primary).unwrap();
    let m = method(&spec, &model);
    let r = simulate(&model, m, model.initial_state(), 2.0, 1e-3, 1.2, &|_| {}).unwrap();
    // It starts at rest, in ratio with the gear's output_speed(0) = 0.
    assert_eq!(r.samples[0].speed, [0.0, 0.0]);
    let [w1, w2] = r.stats.mean_speed_rad_s;
    assert!((w2 / 76.257 - 1.0).abs() < 1e-5, "gear {w2} rad/s");
    let want_w1: f64 = 76.257 * 35.0 / 17.0;
    assert!((want_w1 - 157.0).abs() < 1e-3);
    assert!(
        (w1 / want_w1 - 1.0).abs() < 1e-3,
        "pinion {w1} rad/s, want {want_w1}"
    );
    let ([rm1, _], cos_a) = seed001_by_hand();
    let want_f = t1.abs() / (rm1 * cos_a);
    let f = r.stats.mean_normal_force_n;
    assert!(
        (f / want_f - 1.0).abs() < 0.02,
        "mean normal force {f} N, want {want_f} N"
    );
    // The gear's drive takes the pinion's torque times z2/z1 (against its
    // rotation: negative, it drives); the pinion's is what was given.
    let torques = r.stats.torques.expect("reported for a speed-driven gear");
    let want_t2 = t1 * 35.0 / 17.0;
    assert!(
        (torques.load_torque_n_m / want_t2 - 1.0).abs() < 0.02,
        "gear torque {} N*m, want {want_t2}",
        torques.load_torque_n_m
    );
    assert!((torques.drive_torque_n_m - t1).abs() < 1e-12);
    // Mid run-up the gear's drive also accelerates both members rigidly:
    // T_gear = T1 z2/z1 - w2' (J1 (z2/z1)^2 + J2), w2' = 76.257 x 6 a (1 - a)
    // at a = time / 1 s (the derivative of STEP).
    let [j1, j2] = model.inertia;
    let ratio = 17.0 / 35.0;
    let mid: Vec<_> = r
        .samples
        .iter()
        .filter(|s| (0.45..=0.55).contains(&s.t))
        .collect();
    let n = mid.len() as f64;
    let got = mid.iter().map(|s| s.load_torque).sum::<f64>() / n;
    let want_mid = mid
        .iter()
        .map(|s| t1 / ratio - 76.257 * 6.0 * s.t * (1.0 - s.t) * (j1 / (ratio * ratio) + j2))
        .sum::<f64>()
        / n;
    assert!(
        (got / want_mid - 1.0).abs() < 0.02,
        "gear torque mid run-up {got} N*m, want {want_mid}"
    );
    eprintln!("gear torque mid run-up {got:.6} N*m, want {want_mid:.6}");
    eprintln!(
        "pinion {w1:.4} rad/s, normal force {f:.4} N (want {want_f:.4}), gear torque {:.6} N*m (want {want_t2:.6})",
        torques.load_torque_n_m
    );
}

#[test]
fn an_input_torque_accelerates_both_members_at_the_rigid_body_rate() {
    // 0.05 N*m on the pinion against 0.02 N*m on the gear, from 20 rad/s:
    // a = (T1 - T_load z1/z2) / (J1 + J2 (z1/z2)^2) on the pinion.
    let (t1, t_load, r) = (0.05, 0.02, 17.0 / 35.0);
    let mut changes = vec![
        ("input_speed", "\"20\""),
        ("drive", "\"torque\""),
        ("input_torque", "\"0.05\""),
        ("load_torque", "\"0.02\""),
        ("duration", "0.5"),
    ];
    changes.extend(QUIET_CONTACT);
    let text = seed001_text_without(&[], &changes);
    let spec = parse_toml(&text).unwrap();
    let model = setup(&spec, Trust::Primary).unwrap();
    // The inertias are the solids' about their axes, as `generate` prints
    // their mass properties: I_zz about the centroid + m (cx^2 + cy^2).
    let dir = scratch(SUITE, "accelerate");
    let file = dir.join("accelerate.toml");
    std::fs::write(&file, &text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["generate", file.to_str().unwrap(), "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("seed001_multibody/report.json")).unwrap())
            .unwrap();
    for (i, member) in report["members"].as_array().unwrap().iter().enumerate() {
        let mass = &member["mass"];
        let kg = mass["mass"].as_f64().unwrap();
        let c: Vec<f64> = (0..2)
            .map(|k| mass["centroid"][k].as_f64().unwrap())
            .collect();
        let izz = mass["inertia"][2][2].as_f64().unwrap();
        let j = (izz + kg * (c[0] * c[0] + c[1] * c[1])) * 1e-6;
        assert!(
            (model.inertia[i] / j - 1.0).abs() < 1e-9,
            "member {i}: {} against {j} kg m^2",
            model.inertia[i]
        );
    }
    let [j1, j2] = model.inertia;
    let want = (t1 - t_load * r) / (j1 + j2 * r * r);
    let m = method(&spec, &model);
    let res = simulate(&model, m, model.initial_state(), 0.5, 1e-3, 0.0, &|_| {}).unwrap();
    // Least-squares slopes of the pinion speed and of the gear speed over z1/z2.
    let slope = |f: &dyn Fn(&bevelforge::multibody::run::MultibodySample) -> f64| {
        let n = res.samples.len() as f64;
        let mt = res.samples.iter().map(|s| s.t).sum::<f64>() / n;
        let mw = res.samples.iter().map(f).sum::<f64>() / n;
        let num: f64 = res.samples.iter().map(|s| (s.t - mt) * (f(s) - mw)).sum();
        let den: f64 = res.samples.iter().map(|s| (s.t - mt).powi(2)).sum();
        num / den
    };
    let a1 = slope(&|s| s.speed[0]);
    let a2 = slope(&|s| s.speed[1] / r);
    for (what, a) in [("pinion", a1), ("gear / (z1/z2)", a2)] {
        assert!(
            (a / want - 1.0).abs() < 0.01,
            "{what}: {a} rad/s^2, want {want}"
        );
    }
    // The mesh carries the gear's load plus what accelerates the gear,
    // Q2 = T_load + J2 r a, at the mean pitch point.
    let ([_, rm2], cos_a) = seed001_by_hand();
    let want_f = (t_load + j2 * r * want) / (rm2 * cos_a);
    let f = res.stats.mean_normal_force_n;
    assert!(
        (f / want_f - 1.0).abs() < 0.02,
        "mean normal force {f} N, want {want_f} N"
    );
    eprintln!(
        "acceleration {a1:.3} (pinion), {a2:.3} (gear) rad/s^2, want {want:.3}; normal force {f:.4} N, want {want_f:.4} N"
    );
}

#[test]
fn both_speeds_prescribed_make_a_stiffness_rig() {
    // The pinion at 20 rad/s, the gear prescribed 1e-4 slower than the
    // ratio: the contact closes at the rate the speeds impose and both
    // drives' torques are outputs, the gear's z2/z1 times the pinion's
    // (both constant speeds: no inertia torque).
    let mut changes = vec![
        ("input_speed", "\"20\""),
        ("load", "\"speed\""),
        ("output_speed", "\"20*17/35*(1 - 1e-4)\""),
        ("duration", "0.3"),
        ("measure_from", "0.2"),
    ];
    changes.extend(QUIET_CONTACT);
    let spec = parse_toml(&seed001_text_without(&["load_torque"], &changes)).unwrap();
    let model = setup(&spec, Trust::Primary).unwrap();
    let m = method(&spec, &model);
    let r = simulate(&model, m, model.initial_state(), 0.3, 1e-3, 0.2, &|_| {}).unwrap();
    let first = r.samples.first().unwrap().contact.normal_force;
    let last = r.samples.last().unwrap().contact.normal_force;
    assert!(first.abs() < 1e-9, "touching only at the start: {first} N");
    assert!(last > 0.5, "the imposed lag loads the mesh: {last} N");
    let t = r.stats.torques.expect("reported with load = speed");
    let ratio = t.load_torque_n_m / t.drive_torque_n_m;
    assert!(
        (ratio / (35.0 / 17.0) - 1.0).abs() < 0.01,
        "gear / pinion torque {ratio}"
    );
    eprintln!(
        "rig: normal force {first:.3e} N at the start, {last:.3} N at the end; gear / pinion torque {ratio:.5} (z2/z1 {:.5})",
        35.0 / 17.0
    );
}
