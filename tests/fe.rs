//! The FE pipeline (mesh, deck, CalculiX, readers) against closed forms:
//! Hertz line contact of a cylinder on a block and the root stress of a
//! cantilever. These run the real `ccx` (tools/test.sh installs it).

use bevelforge::fe::cases::{cantilever, cylinder_on_block, CylinderSettings, STEEL};
use bevelforge::fe::inp::Elastic;
use bevelforge::fe::{dat, frd, post};
use bevelforge::jobs::ccx::run_ccx;
use bevelforge::stress::hertz::{contact_modulus, line_contact, LineContact};

/// Solves the cylinder (R 10 mm, 1000 N/mm) on the block with the
/// materials given and returns (FE peak pressure, FE half-width, Hertz
/// with E* of the two materials, the pressure integrated over half the
/// strip, N/mm, and whether the rigid body reports a reaction).
fn cylinder_case(materials: [Elastic; 2], job: &str) -> (f64, f64, LineContact, f64, bool) {
    let s = CylinderSettings {
        radius: 10.0,
        load_per_length: 1000.0,
        fine: 0.04,
        fine_len: 0.6,
        coarse: 12,
        penalty: 1e7,
        materials,
    };
    let case = cylinder_on_block(&s);
    let out = run_ccx(&case.deck.to_inp(), job, None).unwrap();
    let f = frd::parse(&out.frd).unwrap();
    let pts = post::contact_pressures(&f, 1, &case.slave_nodes, &case.deck.mesh.nodes);
    // The slab's front face (z = 0): distance from the contact line is -x.
    let mut line: Vec<(f64, f64)> = pts
        .iter()
        .filter(|(_, p, _)| p[2].abs() < 1e-9)
        .map(|(_, p, pr)| (-p[0], *pr))
        .collect();
    line.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    let [c, b] = materials;
    let e_star = contact_modulus(c.young_mpa, c.poisson, b.young_mpa, b.poisson);
    let hertz = line_contact(s.load_per_length, s.radius, e_star);
    let peak = line.iter().map(|p| p.1).fold(0.0, f64::max);
    let half = post::hertz_half_width(&line, 0.25).unwrap();
    eprintln!(
        "{job}: FE p0 {peak:.1} MPa b {half:.4} mm; Hertz p0 {:.1} b {:.4}",
        hertz.peak_pressure_mpa, hertz.half_width_mm
    );
    // Half the strip (x >= 0), trapezoid rule.
    let mut force = 0.0;
    for w in line.windows(2) {
        force += 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0);
    }
    let d = dat::parse(&out.dat).unwrap();
    let rf = dat::at_step_end(&d, "forces", "REF", 1).unwrap();
    (peak, half, hertz, force, rf.rows[0].1[1].abs() > 0.0)
}

/// A steel cylinder R 10 mm on a steel block, 1000 N/mm: Hertz gives
/// b = sqrt(4 w R / (pi E*)) = 0.3322 mm and p0 = 2 w / (pi b) = 1916 MPa
/// (Johnson, *Contact Mechanics*, 1985, eq. 4.43-4.45; E* = E / (2 (1 -
/// nu^2)) for two equal steels). FE peak pressure and half-width within
/// 5 %; the pressure integrates to the load within 2 %. Cost: one ccx
/// solve of ~10k nodes, ~10-20 s on 2 cores.
#[test]
fn cylinder_on_block_matches_hertz() {
    let (peak, b, hertz, force, reaction) = cylinder_case([STEEL, STEEL], "cylinder");
    assert!((peak / hertz.peak_pressure_mpa - 1.0).abs() < 0.05);
    assert!((b / hertz.half_width_mm - 1.0).abs() < 0.05);
    assert!((force / 500.0 - 1.0).abs() < 0.02, "{force}");
    // The rigid body's reaction is the applied load (ccx .dat).
    assert!(reaction);
}

/// Each body its own material: a steel cylinder (210 GPa, 0.3) on an
/// aluminium block (70 GPa, 0.33). Johnson's 1/E* = (1 - nu1^2)/E1 + (1 -
/// nu2^2)/E2 gives E* = 58 605 MPa, b = 0.4661 mm, p0 = 1366 MPa (a model
/// with the cylinder's steel in both would give the steel pair's 0.3322
/// mm and 1916 MPa). FE within 5 %. Cost: one more ccx solve, ~10-20 s.
#[test]
fn cylinder_on_a_softer_block_takes_both_materials() {
    let aluminium = Elastic {
        young_mpa: 70_000.0,
        poisson: 0.33,
    };
    let (peak, b, hertz, force, _) = cylinder_case([STEEL, aluminium], "cylinder-al");
    assert!(
        (hertz.half_width_mm - 0.4661).abs() < 5e-4,
        "{}",
        hertz.half_width_mm
    );
    assert!(
        (hertz.peak_pressure_mpa - 1365.8).abs() < 1.0,
        "{}",
        hertz.peak_pressure_mpa
    );
    assert!(
        (peak / hertz.peak_pressure_mpa - 1.0).abs() < 0.05,
        "{peak}"
    );
    assert!((b / hertz.half_width_mm - 1.0).abs() < 0.05, "{b}");
    assert!((force / 500.0 - 1.0).abs() < 0.02, "{force}");
}

/// A steel cantilever 50 x 5 x 2 mm, 100 N at the tip: beam theory gives
/// the root bending stress sigma = 6 F L / (b h^2) = 600 MPa (Timoshenko &
/// Gere, *Mechanics of Materials*, sec. 5.5; Roark 7th ed. Table 8.1 case
/// 1a), the tip deflection F L^3 / (3 E I) = 0.9524 mm plus the shear
/// deflection F L / (k G A) with k = 5/6 (Timoshenko's beam): 0.9598 mm.
/// FE max principal stress at the root's tension edge within 5 %, tip
/// deflection within 2 %. Cost: under a second.
#[test]
fn cantilever_root_stress_matches_beam_theory() {
    let (l, h, w, force) = (50.0, 5.0, 2.0, 100.0);
    let case = cantilever(l, h, w, force, [20, 4, 2]);
    let out = run_ccx(&case.deck.to_inp(), "cantilever", None).unwrap();
    let f = frd::parse(&out.frd).unwrap();
    let s = f.last("STRESS", 1).unwrap();
    let beam = 6.0 * force * l / (w * h * h);
    for n in &case.root_tension_nodes {
        let sigma = post::principal(&s.values[n])[0];
        assert!(
            (sigma / beam - 1.0).abs() < 0.05,
            "node {n}: {sigma} vs {beam}"
        );
    }
    let d = dat::parse(&out.dat).unwrap();
    let tip = dat::at_step_end(&d, "displacements", "REF", 1).unwrap();
    let i = w * h.powi(3) / 12.0;
    let g = STEEL.young_mpa / (2.0 * (1.0 + STEEL.poisson));
    let expect =
        force * l.powi(3) / (3.0 * STEEL.young_mpa * i) + force * l / (5.0 / 6.0 * g * w * h);
    let got = -tip.rows[0].1[1];
    assert!((got / expect - 1.0).abs() < 0.02, "{got} vs {expect}");
}

mod common;

use common::{bevelforge, files_under, repo};

/// The Gleason 20:40 template with 50 N*m on the pinion.
fn gleason_50nm(dir: &std::path::Path) {
    let text = std::fs::read_to_string(repo().join("templates/gleason_20x40.toml")).unwrap();
    let text = format!("{text}\n[load]\ntorque_pinion = 50.0\nspeed_pinion = 1000.0\n");
    std::fs::write(dir.join("g.toml"), text).unwrap();
}

/// Without ccx (CCX names a program that does not exist) the run stops
/// before any computation: exit 2, the install hint, nothing written.
#[test]
fn missing_solver_is_exit_2_with_the_install_hint() {
    let dir = common::scratch("fe-tests", "missing");
    gleason_50nm(&dir);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["fe", "g.toml", "--out", "out"])
        .env("CCX", "/nonexistent/ccx")
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("apt-get install calculix-ccx"), "{err}");
    assert!(files_under(&dir.join("out")).is_empty());
    // An --out no folder can go into (a file is in the way) is refused
    // first, as every job's: before the solver is even looked for.
    std::fs::write(dir.join("afile"), "").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["fe", "g.toml", "--out", "afile"])
        .env("CCX", "/nonexistent/ccx")
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--out afile") && !err.contains("calculix"),
        "{err}"
    );
    assert_eq!(std::fs::read(dir.join("afile")).unwrap(), b"");
    // A bad option is refused naming it, also before the solver is looked for.
    let out = bevelforge(&["fe", "g.toml", "--out", "out", "--mesh", "huge"], &dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--mesh") && err.contains("coarse, medium or fine"),
        "{err}"
    );
    // A roll past a turn, and work past the element budget (24 positions
    // x 2 members x 7 teeth x 1032 elements of a plain fine tooth =
    // 346 752 > 200 000), are refused naming the options and the numbers.
    for (args, says) in [
        (vec!["--roll", "400"], "--roll"),
        (
            vec!["--mesh", "fine", "--teeth", "7", "--positions", "24"],
            "346752 elements",
        ),
    ] {
        let mut all = vec!["fe", "g.toml"];
        all.extend(args);
        assert_refused(&dir, &all, &[says]);
    }
}

/// `args` (with `--out out`) exits 2 before any work, its message naming
/// every one of `says`, and writes nothing under out/.
fn assert_refused(dir: &std::path::Path, args: &[&str], says: &[&str]) {
    let mut all = args.to_vec();
    all.extend(["--out", "out"]);
    let out = bevelforge(&all, dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for s in says {
        assert!(err.contains(s), "{args:?}: `{s}` not in {err}");
    }
    assert!(files_under(&dir.join("out")).is_empty(), "{args:?}");
}

/// The Gleason 20:40 pair at 50 N*m, coarse mesh, one roll position: the
/// held gear's reaction about its axis equals the pinion torque times
/// z2/z1 = 100 N*m within 1 % (frictionless conjugate flanks: the normal
/// passes through the pitch line, so the moment arms are in the ratio of
/// the base cones; Litvin & Fuentes 2004, sec. 6.1), and the folder holds
/// every file. Cost: one ccx solve of ~11k nodes, about 30-70 s on 2 cores.
#[test]
fn gleason_pair_torque_balance_and_outputs() {
    let dir = common::scratch("fe-tests", "gleason");
    gleason_50nm(&dir);
    let out = bevelforge(
        &[
            "fe",
            "g.toml",
            "--out",
            "out",
            "--mesh",
            "coarse",
            "--positions",
            "1",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let fe = dir.join("out/gleason_20x40/fe");
    for f in [
        "fe.json",
        "mesh_stiffness.csv",
        "path_pressure.svg",
        "report.md",
        "model.vtu",
        "flank_pressure.svg",
    ] {
        assert!(fe.join(f).exists(), "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fe.join("fe.json")).unwrap()).unwrap();
    // Frictionless by default (fe.friction = 0), said in both reports.
    assert_eq!(json["friction"], 0.0);
    let md = std::fs::read_to_string(fe.join("report.md")).unwrap();
    assert!(md.contains("frictionless (mu = 0)"), "{md}");
    let p = &json["positions"][0];
    let reaction = p["gear_reaction_nmm"].as_f64().unwrap();
    assert!(
        (reaction.abs() / 100_000.0 - 1.0).abs() < 0.01,
        "{reaction}"
    );
    // ccx's own contact forces on the pinion balance its torque (50 N*m)
    // about its axis within 1 %.
    let m = p["ccx_pinion_moment_nmm"].as_f64().unwrap();
    assert!((m / 50_000.0 - 1.0).abs() < 0.01, "{m}");
    eprintln!(
        "ccx contact force {} N, nodal CPRESS integral {} N",
        p["ccx_contact_force_n"], p["nodal_pressure_force_n"]
    );
    for key in [
        "peak_contact_pressure_mpa",
        "max_root_stress_mpa",
        "mesh_stiffness_n_per_um",
    ] {
        assert!(json[key].as_f64().unwrap() > 0.0, "{key}");
    }
    // The mesh_stiffness.csv just written feeds the lumped model
    // (`simulation.mesh_stiffness = "fe:PATH"`, relative to the file): its
    // mean mesh stiffness is the FE one (one row: that value). Cost: 0.5 s.
    let k_fe = json["mesh_stiffness_n_per_um"].as_f64().unwrap();
    let text = std::fs::read_to_string(dir.join("g.toml")).unwrap();
    std::fs::create_dir_all(dir.join("sim")).unwrap();
    std::fs::write(
        dir.join("sim/s.toml"),
        format!("{text}\n[simulation]\nload_torque = \"100\"\nduration = 0.005\nmesh_stiffness = \"fe:../out/gleason_20x40/fe/mesh_stiffness.csv\"\n"),
    )
    .unwrap();
    let out = bevelforge(&["simulate", "sim/s.toml", "--out", "simout"], &dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let lumped: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("simout/gleason_20x40/simulate/lumped.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(lumped["setup"]["stiffness_source"], "fe-table");
    let k = lumped["setup"]["mean_mesh_stiffness_n_per_um"]
        .as_f64()
        .unwrap();
    // The csv keeps six decimals.
    assert!((k / k_fe - 1.0).abs() < 1e-6, "{k} vs {k_fe}");
}

/// A bad `simulation.mesh_stiffness = "fe:PATH"` stops `simulate` before any
/// computation: exit 2, the key, the value and what is wrong named, nothing
/// written. Cost: under a second.
#[test]
fn a_bad_fe_stiffness_table_is_exit_2() {
    let dir = common::scratch("fe-tests", "bad-table");
    gleason_50nm(&dir);
    let text = std::fs::read_to_string(dir.join("g.toml")).unwrap();
    std::fs::write(
        dir.join("s.toml"),
        format!("{text}\n[simulation]\nload_torque = \"100\"\nduration = 0.005\nmesh_stiffness = \"fe:k.csv\"\n"),
    )
    .unwrap();
    let header = "pinion_roll_deg,mesh_stiffness_n_per_um,loaded_te_urad\n";
    for (csv, says) in [
        (None, "no such file"),
        (Some("roll,k\n0,300\n".to_string()), "header"),
        (Some(format!("{header}0,-300,0\n")), "-300"),
        (Some(format!("{header}0,NaN,0\n")), "NaN"),
        (Some(format!("{header}0,abc,0\n")), "not a number"),
    ] {
        let _ = std::fs::remove_file(dir.join("k.csv"));
        if let Some(csv) = &csv {
            std::fs::write(dir.join("k.csv"), csv).unwrap();
        }
        let out = bevelforge(&["simulate", "s.toml", "--out", "out"], &dir);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{csv:?}: {err}");
        assert!(
            err.contains("simulation.mesh_stiffness")
                && err.contains("fe:k.csv")
                && err.contains(says),
            "{csv:?}: {err}"
        );
        assert!(files_under(&dir.join("out")).is_empty());
    }
}

/// Where the Gleason 20:40 pair at 50 N*m is in single-pair contact with
/// its contact line nearest the pitch cone: the pinion roll (deg, as
/// `--roll` takes it) and the Hertz line-contact p0 (MPa) at that point.
///
/// Hertz (Johnson 1985, eq. 4.43-4.45): p0 = sqrt(w E* / (pi rho)). The
/// flank is the cone from the apex over a spherical involute, so its
/// radius of curvature across the profile at cone distance R is R tan psi,
/// psi the arc from the point to its tangent point on the base circle, with
/// cos g = cos delta_b cos psi for a point at polar angle g (the right
/// spherical triangle axis - tangent point - point; at the pitch point this
/// is Tredgold's R tan(delta) sin(alpha) to first order, ISO 10300-1 annex
/// A's virtual gear). Along the line of action psi1 + psi2 stays that of
/// the pitch point. Load: with the whole torque on one pair and the load
/// per length growing as R (a rigid rotation approaches each section in
/// proportion to R), w at mid-face is T1 / (Rm sin delta_b1 b).
fn single_pair_position(toml: &str) -> (f64, f64) {
    use bevelforge::design::stated::{design_spec, Trust};
    use bevelforge::kinematics::{Mounting, TcaMesh};
    use bevelforge::model::pair_models;
    let spec = bevelforge::spec::parse_toml(toml).unwrap();
    let design = design_spec(&spec, Trust::Primary).unwrap();
    let models = pair_models(&design, &spec).unwrap();
    let (p, g) = (&models[0].tooth, &models[1].tooth);
    let tca = TcaMesh::new(p, g, design.shaft_angle, Mounting::default(), 8);
    let (d1, d2) = (design.pinion.pitch_angle, design.gear.pitch_angle);
    let (b1, b2) = (design.pinion.base_angle, design.gear.base_angle);
    let pitch = p.pitch();
    let mut best = (f64::INFINITY, 0.0, 0.0);
    for i in 0..=360 {
        let phi = (i as f64 / 360.0 - 0.5) * 2.0 * pitch;
        let s = tca.at(phi);
        if s.pairs_in_contact.len() != 1 {
            continue;
        }
        let c = s
            .contact
            .iter()
            .min_by(|a, b| (a.t - 0.5).abs().total_cmp(&(b.t - 0.5).abs()))
            .unwrap();
        if (c.polar - d1).abs() < best.0 {
            best = ((c.polar - d1).abs(), phi, c.polar);
        }
    }
    let (_, phi, g1) = best;
    let psi = |g: f64, db: f64| (g.cos() / db.cos()).acos();
    let psi1 = psi(g1, b1);
    let psi2 = psi(d1, b1) + psi(d2, b2) - psi1;
    let rm = design.mean_cone_distance;
    let (r1, r2) = (rm * psi1.tan(), rm * psi2.tan());
    let rho = r1 * r2 / (r1 + r2);
    // Two steels, E 206 GPa, nu 0.3 (the template's default material).
    let e_star = 0.5 * 206_000.0 / (1.0 - 0.09);
    let t1 = spec.load.torque_pinion.unwrap() * 1000.0;
    let w = t1 / (rm * b1.sin() * design.face_width);
    (
        phi.to_degrees(),
        (w * e_star / (std::f64::consts::PI * rho)).sqrt(),
    )
}

/// Runs `fe` on one position with the mesh level given, 1 tooth a member
/// (single-pair contact: the neighbours carry nothing), and returns fe.json.
fn fe_at(dir: &std::path::Path, file: &str, roll: f64, mesh: &str) -> serde_json::Value {
    fe_at_with(dir, file, roll, mesh, &[])
}

/// [`fe_at`] with more options (`extra`) on the command line.
fn fe_at_with(
    dir: &std::path::Path,
    file: &str,
    roll: f64,
    mesh: &str,
    extra: &[&str],
) -> serde_json::Value {
    let roll = format!("{roll}");
    let mut args = vec![
        "fe", file, "--out", "out", "--mesh", mesh, "--teeth", "1", "--roll", &roll,
    ];
    args.extend(extra);
    let out = bevelforge(&args, dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let path = dir.join("out/gleason_20x40/fe/fe.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// (t, pressure MPa) along the most loaded pinion flank, toe to heel.
fn path_of(json: &serde_json::Value) -> Vec<(f64, f64)> {
    let paths = json["positions"][0]["paths"].as_array().unwrap();
    let best = paths
        .iter()
        .max_by(|a, b| {
            let m = |p: &serde_json::Value| {
                p["pressure_mpa"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_f64().unwrap())
                    .fold(0.0, f64::max)
            };
            m(a).total_cmp(&m(b))
        })
        .unwrap();
    let t = best["t"].as_array().unwrap();
    let p = best["pressure_mpa"].as_array().unwrap();
    t.iter()
        .zip(p)
        .map(|(t, p)| (t.as_f64().unwrap(), p.as_f64().unwrap()))
        .collect()
}

/// Issue 11: the Gleason 20:40 pair at 50 N*m, coarse mesh (the level whose
/// peak is within 5 % of the fine one: README, FE, convergence), at the roll
/// of single-pair contact nearest the pitch point. The FE pressure at
/// mid-face is within 10 % of the Hertz line-contact p0 there (670 MPa,
/// [`single_pair_position`]), and without crowning the pressure rises
/// toward both ends of the face (the end peaks of a finite line contact:
/// Johnson 1985, sec. 5.9): the largest over each end's 15 % of the face
/// exceeds the mid-face value. Cost: one ccx solve of ~11 k nodes, 20-60 s.
#[test]
fn gleason_mid_face_pressure_matches_hertz_and_peaks_at_the_ends() {
    let dir = common::scratch("fe-tests", "gleason-hertz");
    gleason_50nm(&dir);
    let text = std::fs::read_to_string(dir.join("g.toml")).unwrap();
    let (roll, p0) = single_pair_position(&text);
    let json = fe_at(&dir, "g.toml", roll, "coarse");
    let path = path_of(&json);
    let mid = path
        .iter()
        .min_by(|a, b| (a.0 - 0.5).abs().total_cmp(&(b.0 - 0.5).abs()))
        .unwrap()
        .1;
    let end = |keep: &dyn Fn(f64) -> bool| {
        path.iter()
            .filter(|(t, _)| keep(*t))
            .map(|(_, p)| *p)
            .fold(0.0, f64::max)
    };
    let (toe, heel) = (end(&|t| t <= 0.15), end(&|t| t >= 0.85));
    eprintln!("roll {roll:.3} deg: Hertz p0 {p0:.1} MPa, FE mid-face {mid:.1}, toe {toe:.1}, heel {heel:.1}");
    assert!((mid / p0 - 1.0).abs() < 0.10, "{mid} vs {p0}");
    assert!(toe > mid && heel > mid, "{toe} {mid} {heel}");
}

/// The pinion's moment arm of the normal force summed over the face, and
/// the pressure angle, for the file's pair: the normal to a spherical
/// involute flank is tangent to the base cone, so a normal force at cone
/// distance R has the arm R sin delta_b1 about the pinion axis; with the
/// load per length growing as R (the rigid rotation approaches each
/// section in proportion to R, as in [`single_pair_position`]) the arm of
/// the whole force is R_w sin delta_b1, R_w = int R^2 dR / int R dR =
/// (2/3) (Re^3 - Ri^3) / (Re^2 - Ri^2). (mm, rad)
fn normal_force_arm(toml: &str) -> (f64, f64) {
    use bevelforge::design::stated::{design_spec, Trust};
    let spec = bevelforge::spec::parse_toml(toml).unwrap();
    let d = design_spec(&spec, Trust::Primary).unwrap();
    let (re, ri) = (d.outer_cone_distance, d.inner_cone_distance);
    let rw = 2.0 / 3.0 * (re.powi(3) - ri.powi(3)) / (re * re - ri * ri);
    (rw * d.pinion.base_angle.sin(), d.pressure_angle)
}

/// Issue 11, friction on the gear pair: the Gleason 20:40 pair at 50 N*m,
/// coarse mesh, one tooth a member, at the roll of single-pair contact
/// nearest the pitch point (as the frictionless test above), with Coulomb
/// friction mu = 0.1. Outside facts checked:
///
/// - Coulomb's law (Johnson, *Contact Mechanics*, 1985, ch. 7) as the
///   CalculiX 2.20 User's Manual's *FRICTION (sec. 7.60) regularises it:
///   the tangential traction grows as lambda times the slip (stick slope
///   lambda = penalty / 100, as that section advises) up to mu p, then the
///   surfaces slide at mu p. So at every loaded pinion flank node the
///   shear (ccx's CSHEAR) is at most mu p, and where the slip (CSLIP)
///   exceeds the elastic slip mu p / lambda (0.16 um at 600 MPa) it equals
///   mu p. Tolerance 1 %: ccx enforces the cap at the integration points
///   and writes both fields extrapolated to the nodes, and it converges to
///   its force residual tolerance (0.5 %, *CONTROLS default); measured:
///   largest shear / pressure 0.10020, smallest at a sliding node 0.09992.
///   With the gear held, the loaded teeth deform and their flanks slip on
///   each other by about 1 um at every loaded node (108 of 108 slide, all
///   the same way), so ccx's friction
///   force is mu times its normal force: measured 216.3 N against 0.1 x
///   2163.5 N (resultant: at most mu N by the triangle inequality; at least
///   0.95 mu N with every traction pointing one way).
/// - For elastically similar bodies (both steel) the tangential traction
///   does not change the pressure distribution (Johnson 1985, sec. 7.1): the
///   mid-face pressure stays within 10 % of the Hertz p0 there (computed
///   by [`single_pair_position`] as for the frictionless run). Measured
///   637.5 MPa against 634.0 frictionless at the same roll (-4.90 deg).
/// - Statics: a force at the pitch line has moments about the two axes in
///   the ratio of the angular speeds, z2/z1 (there the rolling pitch cones
///   have the same velocity, so a2 x P = (z2/z1) a1 x P for the velocity
///   arms; Litvin & Fuentes 2004, sec. 6.1), whether it is normal or
///   tangential. The contact line lies on the pitch cone at this roll and
///   the strip is centred on it, so the friction leaves the gear's
///   reaction at T1 z2/z1 = 100 N*m (within 1 %; measured 100.050 N*m).
///   The friction's moment about the pinion axis goes into the normal force
///   instead: the moment of a force F at x about the pinion axis a1 is
///   F . (a1 x x); at the pitch point a1 x x has the part R sin delta_b1 =
///   R sin delta_1 cos alpha along the normal and R sin delta_1 sin alpha
///   in the tangent plane, so a friction force of at most mu N moves the
///   moment by at most mu tan alpha of the normal force's and N lies
///   within T1 / (R_w sin delta_b1 (1 +- mu tan alpha))
///   ([`normal_force_arm`]; 1.5 % for the mesh: the frictionless run's N
///   is 0.5 % under T1 / (R_w sin delta_b1)). Measured 2163.5 N, +3.85 %
///   over the frictionless 2083.4 N (the bound's upper end is +3.78 %):
///   the friction on the pinion acts with its rotation.
/// - fe.json and report.md state mu and the shear figures.
///
/// Cost: one ccx solve of ~11.6 k nodes with an unsymmetric system
/// (friction), 84 s beside another ccx job on the 2 cores (the same model
/// frictionless: 49 s).
#[test]
fn gleason_pair_with_friction_obeys_coulomb_keeps_hertz_and_the_torque_balance() {
    let mu = 0.1;
    let dir = common::scratch("fe-tests", "gleason-friction");
    gleason_50nm(&dir);
    let text = std::fs::read_to_string(dir.join("g.toml")).unwrap();
    let (roll, p0) = single_pair_position(&text);
    let json = fe_at_with(&dir, "g.toml", roll, "coarse", &["--friction", "0.1"]);
    assert_eq!(json["friction"], mu);
    let num = |v: &serde_json::Value| v.as_f64().unwrap();
    let lambda = num(&json["stick_slope_n_per_mm3"]);
    assert!((lambda / num(&json["penalty_n_per_mm3"]) - 0.01).abs() < 1e-12);
    let p = &json["positions"][0];
    let nodes = p["contact_nodes"].as_array().unwrap();
    let (mut sliding, mut worst, mut least) = (0, 0.0f64, f64::INFINITY);
    for c in nodes {
        let (pr, tau, slip) = (
            num(&c["pressure_mpa"]),
            num(&c["shear_mpa"]),
            num(&c["slip_mm"]),
        );
        assert!(pr > 0.0, "{c}");
        assert!(tau <= 1.01 * mu * pr, "above Coulomb's mu p: {c}");
        worst = worst.max(tau / pr);
        if slip > mu * pr / lambda {
            sliding += 1;
            least = least.min(tau / pr);
            assert!(tau >= 0.99 * mu * pr, "sliding below mu p: {c}");
        }
    }
    let (fn_ccx, fs_ccx) = (num(&p["ccx_normal_force_n"]), num(&p["ccx_shear_force_n"]));
    eprintln!(
        "friction mu {mu}: {} loaded nodes, {sliding} sliding, shear/pressure max {worst:.5} min sliding {least:.5}; peak shear {} MPa; ccx friction {fs_ccx} N / normal {fn_ccx} N",
        nodes.len(),
        p["peak_contact_shear_mpa"]
    );
    assert!(
        nodes.len() >= 20 && 2 * sliding > nodes.len(),
        "{sliding} of {}",
        nodes.len()
    );
    assert!(
        fs_ccx <= 1.01 * mu * fn_ccx && fs_ccx >= 0.95 * mu * fn_ccx,
        "{fs_ccx} {fn_ccx}"
    );
    // The normal pressure is still Hertz's at mid-face.
    let mid = path_of(&json)
        .iter()
        .min_by(|a, b| (a.0 - 0.5).abs().total_cmp(&(b.0 - 0.5).abs()))
        .unwrap()
        .1;
    eprintln!("roll {roll:.3} deg: Hertz p0 {p0:.1} MPa, FE mid-face with friction {mid:.1}");
    assert!((mid / p0 - 1.0).abs() < 0.10, "{mid} vs {p0}");
    // Torque balance: the gear's reaction is T1 z2/z1; ccx's contact forces
    // (friction included) balance T1 about the pinion axis.
    let reaction = num(&p["gear_reaction_nmm"]);
    assert!(
        (reaction.abs() / 100_000.0 - 1.0).abs() < 0.01,
        "{reaction}"
    );
    let m = num(&p["ccx_pinion_moment_nmm"]);
    assert!((m / 50_000.0 - 1.0).abs() < 0.01, "{m}");
    // The friction's moment about the pinion axis moves the normal force
    // by at most mu tan(alpha).
    let (arm, alpha) = normal_force_arm(&text);
    let n0 = 50_000.0 / arm;
    let k = mu * alpha.tan();
    eprintln!(
        "normal force {fn_ccx} N; T1/(R_w sin delta_b1) {n0:.1} N, bounds {:.1} .. {:.1} N",
        n0 / (1.0 + k),
        n0 / (1.0 - k)
    );
    assert!(
        fn_ccx >= 0.985 * n0 / (1.0 + k) && fn_ccx <= 1.015 * n0 / (1.0 - k),
        "{fn_ccx} vs {n0} (1 -+ {k})"
    );
    // Both reports say the friction and the shear figure.
    let md = std::fs::read_to_string(dir.join("out/gleason_20x40/fe/report.md")).unwrap();
    assert!(md.contains("Coulomb friction mu = 0.1"), "{md}");
    assert!(md.contains("## Friction (Coulomb, mu = 0.1)"), "{md}");
    let row = format!(
        "| {:.2} | {:.4} | {sliding} / {} |",
        num(&p["peak_contact_shear_mpa"]),
        num(&p["max_shear_over_pressure"]),
        nodes.len()
    );
    assert!(md.contains(&row), "{row} not in {md}");
}

/// Issue 11, crowned teeth: the Gleason 20:40 pair at 50 N*m with 0.015 mm
/// of lengthwise crowning on the pinion, at roll 0, where LTCA puts the
/// whole load on one pair with its peak at mid-face (both checked here from
/// `bevelforge ltca`), coarse mesh, one tooth a member. The FE pressure at
/// mid-face is within 15 % of LTCA's peak, and neither end of the face
/// carries pressure (the crowned contact is an ellipse inside the face,
/// where the uncrowned line contact has its end peaks), and the FE peak
/// lies in the middle of the face (0.35 <= t <= 0.65) within 15 % of
/// LTCA's peak (the crowned pair's mesh has twice the elements along the
/// face: `fe::gear::for_crowning`). Cost: one ccx solve of ~20 k nodes,
/// 2-4 minutes, and LTCA at one position, about 2 s.
#[test]
fn crowned_gleason_mid_face_pressure_matches_ltca() {
    let dir = common::scratch("fe-tests", "gleason-crowned");
    gleason_50nm(&dir);
    let text = std::fs::read_to_string(dir.join("g.toml")).unwrap();
    assert!(text.contains("[pinion]\n"));
    let text = text.replace("[pinion]\n", "[pinion]\ncrowning = 0.015\n");
    std::fs::write(dir.join("g.toml"), text).unwrap();
    let out = bevelforge(&["ltca", "g.toml", "--out", "lt", "--positions", "1"], &dir);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lt: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("lt/gleason_20x40/ltca/ltca.json")).unwrap(),
    )
    .unwrap();
    let pos = &lt["positions"][0];
    let pairs = pos["pairs"].as_array().unwrap();
    let total: f64 = pairs.iter().map(|p| p["force_n"].as_f64().unwrap()).sum();
    let main = pairs
        .iter()
        .max_by(|a, b| {
            a["force_n"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["force_n"].as_f64().unwrap())
        })
        .unwrap();
    assert!(
        main["force_n"].as_f64().unwrap() / total > 0.99,
        "{pairs:?}"
    );
    let t_lt = main["max_at_t"].as_f64().unwrap();
    assert!((0.4..=0.6).contains(&t_lt), "{t_lt}");
    let p_lt = pos["max_pressure_mpa"].as_f64().unwrap();
    let json = fe_at(&dir, "g.toml", 0.0, "coarse");
    let path = path_of(&json);
    let mid = path
        .iter()
        .min_by(|a, b| (a.0 - 0.5).abs().total_cmp(&(b.0 - 0.5).abs()))
        .unwrap()
        .1;
    eprintln!("crowned, roll 0: LTCA peak {p_lt:.1} MPa at t {t_lt:.2}, FE mid-face {mid:.1}; path {path:?}");
    assert!((mid / p_lt - 1.0).abs() < 0.15, "{mid} vs {p_lt}");
    assert_eq!(path.first().unwrap().1, 0.0, "{path:?}");
    assert_eq!(path.last().unwrap().1, 0.0, "{path:?}");
    // The peak has moved to the middle of the face and agrees with LTCA's.
    let p = &json["positions"][0];
    let peak = p["peak_contact_pressure_mpa"].as_f64().unwrap();
    let t_peak = p["peak_at"]["t"].as_f64().unwrap();
    assert!((0.35..=0.65).contains(&t_peak), "{t_peak}");
    assert!((peak / p_lt - 1.0).abs() < 0.15, "{peak} vs {p_lt}");
}

/// A steel block 4 x 4 x 2 mm pressed with N = 1000 N on a steel base,
/// pushed sideways first 0.2 um (within the elastic slip before sliding,
/// mu p / lambda = 0.3 x 62.5 MPa / 1e4 N/mm^3 = 1.9 um: it sticks), then
/// 0.02 mm (ten times that: it slides). Coulomb's law (Johnson, *Contact
/// Mechanics*, 1985, sec. 7.1): while stuck the tangential force stays
/// below mu N = 300 N; sliding, it equals mu N within 2 %. Cost: one small
/// ccx solve (~600 nodes, three static steps), a few seconds.
#[test]
fn pushed_block_slides_at_mu_times_the_normal_force() {
    let mu = 0.3;
    let case = bevelforge::fe::cases::block_on_base(4.0, 1000.0, &[2e-4, 0.02], mu, 1e6, 2);
    let out = run_ccx(&case.deck.to_inp(), "friction", None).unwrap();
    let d = dat::parse(&out.dat).unwrap();
    let limit = mu * case.normal_force_n;
    let at = |step: usize| {
        dat::at_step_end(&d, "forces", "REF", step)
            .unwrap()
            .node(case.ref_node)
            .unwrap()
            .to_vec()
    };
    let (stuck, sliding) = (at(2), at(3));
    eprintln!("friction: stuck {stuck:?}, sliding {sliding:?}, mu N {limit}");
    assert!(
        stuck[0].abs() > 0.0 && stuck[0].abs() < 0.9 * limit,
        "{stuck:?}"
    );
    assert!((sliding[0].abs() / limit - 1.0).abs() < 0.02, "{sliding:?}");
    // The normal reaction is the pressing force in both.
    for f in [&stuck, &sliding] {
        assert!(
            (f[1].abs() / case.normal_force_n - 1.0).abs() < 0.01,
            "{f:?}"
        );
    }
}

/// The steel cantilever 50 x 5 x 2 mm (7.85e-9 t/mm^3), its 100 N tip load
/// applied suddenly in an undamped *DYNAMIC step: a single degree of
/// freedom under a step load swings between 0 and twice its static
/// deflection (Clough & Penzien, *Dynamics of Structures*, 1993, sec.
/// 4-2), here 2 x 0.9598 mm (the static value of the beam test above), and
/// does so at the first bending frequency f1 = (1.875^2 / (2 pi)) sqrt(E I
/// / (rho A L^4)) = 1671 Hz (Euler-Bernoulli; Clough & Penzien sec. 18-3).
/// Peak deflection and the time between the first two peaks within 5 %.
/// Checks the *DYNAMIC deck and the reading of every increment of the
/// .dat. Cost: 68 increments (3 Newton iterations each: the tip's rigid
/// body) of a 200-node model, a few seconds.
#[test]
fn suddenly_loaded_cantilever_swings_to_twice_static_at_f1() {
    let (l, h, w, force, rho): (f64, f64, f64, f64, f64) = (50.0, 5.0, 2.0, 100.0, 7.85e-9);
    let (e, i, a) = (STEEL.young_mpa, w * h.powi(3) / 12.0, w * h);
    let f1 =
        1.875f64.powi(2) / (2.0 * std::f64::consts::PI) * (e * i / (rho * a * l.powi(4))).sqrt();
    let period = 1.0 / f1;
    let case = bevelforge::fe::cases::suddenly_loaded(
        cantilever(l, h, w, force, [10, 2, 1]),
        rho,
        period / 40.0,
        1.7 * period,
    );
    let out = run_ccx(&case.deck.to_inp(), "cantilever-dyn", None).unwrap();
    let d = dat::parse(&out.dat).unwrap();
    let hist: Vec<(f64, f64)> = dat::series(&d, "displacements", "REF")
        .iter()
        .map(|b| (b.time, -b.rows[0].1[1]))
        .collect();
    assert!(hist.len() > 60, "{}", hist.len());
    let g = e / (2.0 * (1.0 + STEEL.poisson));
    let stat = force * l.powi(3) / (3.0 * e * i) + force * l / (5.0 / 6.0 * g * a);
    // Peaks: local maxima, refined by the parabola through the three points.
    let mut peaks = Vec::new();
    for k in 1..hist.len() - 1 {
        let (a0, a1, a2) = (hist[k - 1], hist[k], hist[k + 1]);
        if a1.1 > a0.1 && a1.1 >= a2.1 {
            let dt = a1.0 - a0.0;
            let den = a0.1 - 2.0 * a1.1 + a2.1;
            let s = 0.5 * (a0.1 - a2.1) / den;
            peaks.push((a1.0 + s * dt, a1.1 - 0.25 * (a0.1 - a2.1) * s));
        }
    }
    eprintln!("f1 {f1:.1} Hz, static {stat:.4} mm, peaks {peaks:?}");
    // Higher modes ripple on the first; the two largest peaks are the first mode's.
    peaks.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap());
    let (p1, p2) = (peaks[0], peaks[1]);
    assert!(
        (p1.1 / (2.0 * stat) - 1.0).abs() < 0.05,
        "{p1:?} vs {}",
        2.0 * stat
    );
    let t = (p1.0 - p2.0).abs();
    assert!((t / period - 1.0).abs() < 0.05, "{t} vs {period}");
}

/// `fe.friction` and `--friction` outside 0 to 0.5, and a transient past
/// the work budget, are refused before any computation: exit 2 naming the
/// key or option, the value and what is allowed, nothing written. Cost:
/// under a second.
#[test]
fn friction_and_dynamic_options_are_checked_first() {
    let dir = common::scratch("fe-tests", "options");
    gleason_50nm(&dir);
    let text = std::fs::read_to_string(dir.join("g.toml")).unwrap();
    std::fs::write(
        dir.join("f.toml"),
        format!("{text}\n[fe]\nfriction = 0.7\n"),
    )
    .unwrap();
    for (args, says) in [
        (vec!["fe", "f.toml"], vec!["fe.friction", "0.7", "0 to 0.5"]),
        (
            vec!["fe", "g.toml", "--friction", "0.6"],
            vec!["--friction", "0.6", "0 to 0.5"],
        ),
        (
            vec![
                "fe",
                "g.toml",
                "--dynamic",
                "--mesh",
                "fine",
                "--teeth",
                "5",
                "--positions",
                "24",
            ],
            vec!["--dynamic", "24 increments", "at most 200000 elements"],
        ),
        (
            vec!["fe", "g.toml", "--dynamic-increments", "3"],
            vec!["--dynamic-increments", "only with --dynamic"],
        ),
        (
            vec!["fe", "g.toml", "--positions", "300"],
            vec!["--positions", "300", "1 to 24"],
        ),
        (
            vec!["fe", "g.toml", "--dynamic", "--positions", "20000"],
            vec!["--positions", "20000", "1 to 10000 with --dynamic"],
        ),
    ] {
        assert_refused(&dir, &args, &says);
    }
}

/// The transient run of the Gleason 20:40 pair at 50 N*m and 1000 rpm,
/// coarse mesh, one tooth per member, 300 roll intervals a mesh cycle
/// (output increment (18 deg / 300) / 6000 deg/s = 10 us): the static
/// preload, the 2-increment start from rest and 3 increments at full speed
/// (50 us in all; ccx takes its own, smaller increments where its contact
/// rules say so). Outside numbers:
/// - Newton's second law of the rigid members: the feedforward torques
///   T1 + J1 alpha1 and T2 - J2 alpha2 on the model's whole inertia (the
///   blanks' J from their exact solids) make the pinion turn by the
///   start's integral, omega (t - ramp/2) at the end, within 2 % (the
///   elastic windup and the teeth's own vibration are the rest);
/// - the speed at full speed is omega = 104.72 rad/s within 3 %, from the
///   rotation over the increments at full speed;
/// - the mesh carries the load: the contact moment on the gear about its
///   axis, averaged over the samples at full speed, is T1 z2/z1 = 100 N*m
///   within 10 % (the gear's flywheel is sped up by the absorber, so the
///   mesh sees only its teeth's vibration about the load, which the
///   window of three increments does not average out fully);
/// - densities 7850 kg/m^3 = 7.85e-9 t/mm^3.
///
/// Cost: the static position, the two short static steps and the five
/// transient increments of a 12 k-node model (ccx keeps them at 10 us),
/// about 200 s on 2 cores.
#[test]
fn gleason_transient_reaches_speed_and_carries_the_load() {
    let dir = common::scratch("fe-tests", "gleason-dynamic");
    gleason_50nm(&dir);
    let out = bevelforge(
        &[
            "fe",
            "g.toml",
            "--out",
            "out",
            "--mesh",
            "coarse",
            "--teeth",
            "1",
            "--positions",
            "300",
            "--dynamic",
            "--dynamic-increments",
            "3",
        ],
        &dir,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let fe = dir.join("out/gleason_20x40/fe");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fe.join("fe.json")).unwrap()).unwrap();
    let d = &json["dynamic"];
    let omega = 1000.0 * std::f64::consts::PI / 30.0; // rad/s
    let dt = (18.0f64.to_radians() / 300.0) / omega;
    assert!((d["increment_s"].as_f64().unwrap() / dt - 1.0).abs() < 1e-9);
    assert!((d["density_t_per_mm3"][0].as_f64().unwrap() - 7.85e-9).abs() < 1e-15);
    let ramp = 2.0 * dt;
    let samples = d["samples"].as_array().unwrap();
    let csv = std::fs::read_to_string(fe.join("dynamic.csv")).unwrap();
    eprintln!("{csv}");
    let last = samples.last().unwrap();
    let t = last["time_s"].as_f64().unwrap();
    assert!((t / (5.0 * dt) - 1.0).abs() < 1e-4, "{t}");
    let roll0 = json["positions"][0]["pinion_roll_rad"].as_f64().unwrap();
    let turned = last["pinion_roll_deg"].as_f64().unwrap().to_radians() - roll0;
    let expect = omega * (t - 0.5 * ramp);
    assert!((turned / expect - 1.0).abs() < 0.02, "{turned} vs {expect}");
    // Speed at full speed: rotation over the increments after the start.
    let at_ramp = samples
        .iter()
        .rev()
        .find(|x| x["time_s"].as_f64().unwrap() <= ramp * (1.0 + 1e-6))
        .unwrap();
    let (t1, r1) = (
        at_ramp["time_s"].as_f64().unwrap(),
        at_ramp["pinion_roll_deg"].as_f64().unwrap().to_radians(),
    );
    let speed = (turned + roll0 - r1) / (t - t1);
    assert!((speed / omega - 1.0).abs() < 0.03, "{speed} vs {omega}");
    let mean = d["mean_gear_contact_moment_nmm"].as_f64().unwrap();
    assert!((mean / 100_000.0 - 1.0).abs() < 0.10, "{mean}");
    // The mesh stays loaded (every sample drives the gear), so every
    // sample's .frd block has pressure on the pinion's flank.
    for x in samples {
        assert!(x["gear_contact_moment_nmm"].as_f64().unwrap() > 0.0, "{x}");
        assert!(x["peak_pressure_mpa"].as_f64().unwrap() > 100.0, "{x}");
    }
    assert!(csv.starts_with("time_s,pinion_roll_deg,peak_pressure_mpa,loaded_te_urad,"));
    assert_eq!(csv.lines().count(), samples.len() + 1);
}
