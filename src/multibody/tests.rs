use crate::design::stated::{design_spec, Trust};
use crate::kinematics::tca::{Side, TcaMesh};
use crate::kinematics::Mounting;
use crate::model::pair_models;

/// The premise of `contact`: turning the gear by e about its own axis
/// (Placement's phi2) shifts every drive gap by -e and every coast gap by +e.
#[test]
fn a_gear_rotation_shifts_the_gaps_exactly() {
    let spec =
        crate::spec::parse_toml(include_str!("../../templates/seed001_multibody.toml")).unwrap();
    let design = design_spec(&spec, Trust::Primary).unwrap();
    let models = pair_models(&design, &spec).unwrap();
    let mesh = TcaMesh::new(
        &models[0].tooth,
        &models[1].tooth,
        design.shaft_angle,
        Mounting::default(),
        5,
    );
    let phi = 0.1;
    let n = -phi * mesh.ratio();
    let e = 1e-4;
    for (side, sign) in [(Side::Drive, -1.0), (Side::Coast, 1.0)] {
        let a = mesh.tooth_rows_at(phi, n, 0, side, &mut None);
        let b = mesh.tooth_rows_at(phi, n + e, 0, side, &mut None);
        for (x, y) in a.iter().zip(&b) {
            let (x, y) = (x.unwrap().gap, y.unwrap().gap);
            assert!((y - x - sign * e).abs() < 1e-9, "{side:?}: {x} -> {y}");
        }
    }
}

/// The premise of the normals' table: pinion tooth k at roll phi is, in
/// space, tooth 0 at roll phi + k p1 (gear turned in ratio), so tooth 0's
/// tabulated contact point, normal and gap serve every tooth.
#[test]
fn tooth_k_is_tooth_0_a_pitch_on() {
    let spec =
        crate::spec::parse_toml(include_str!("../../templates/seed001_multibody.toml")).unwrap();
    let design = design_spec(&spec, Trust::Primary).unwrap();
    let models = pair_models(&design, &spec).unwrap();
    let m = Mounting {
        offset: 0.02,
        gear_axial: -0.01,
        ..Mounting::default()
    };
    let mesh = TcaMesh::new(&models[0].tooth, &models[1].tooth, design.shaft_angle, m, 5);
    let p1 = std::f64::consts::TAU / design.pinion.teeth as f64;
    let (phi, k) = (-0.05, 1u32);
    let a = mesh.tooth_rows_at(phi, -phi * mesh.ratio(), k, Side::Drive, &mut None);
    let phi0 = phi + k as f64 * p1;
    let b = mesh.tooth_rows_at(phi0, -phi0 * mesh.ratio(), 0, Side::Drive, &mut None);
    for (x, y) in a.iter().zip(&b) {
        let (x, y) = (x.unwrap(), y.unwrap());
        assert!((x.gap - y.gap).abs() < 1e-9, "{} vs {}", x.gap, y.gap);
        assert!(
            (x.point - y.point).norm() < 1e-6,
            "{:?} vs {:?}",
            x.point,
            y.point
        );
        assert!(
            (x.normal - y.normal).norm() < 1e-6,
            "{:?} vs {:?}",
            x.normal,
            y.normal
        );
    }
}

/// Issue 13: a POM pinion weighs its volume times POM's density (1420
/// kg/m^3, the Delrin 100 datasheet, ISO 1183), in the multibody model as in
/// the mass properties; its inertia about the axis scales by the density
/// ratio to steel (7850 kg/m^3), since the shape is the same.
#[test]
fn a_pom_pinion_has_pom_mass_and_inertia() {
    let text = include_str!("../../templates/seed001_multibody.toml");
    let steel = crate::spec::parse_toml(text).unwrap();
    let pom =
        crate::spec::parse_toml(&text.replace("[pinion]", "[pinion]\nmaterial = \"POM\"")).unwrap();
    let (s, p) = (
        super::setup::setup(&steel, Trust::Primary).unwrap(),
        super::setup::setup(&pom, Trust::Primary).unwrap(),
    );
    let design = design_spec(&pom, Trust::Primary).unwrap();
    let models = pair_models(&design, &pom).unwrap();
    let volume_mm3 = crate::mass::mass_properties(&models[0], 1.0).volume;
    let (sb, pb) = (&s.info.bodies, &p.info.bodies);
    let pom_mass = volume_mm3 * 1420.0e-9;
    assert!(
        (pb.mass_kg[0] - pom_mass).abs() < 1e-9 * pom_mass,
        "{} vs {pom_mass}",
        pb.mass_kg[0]
    );
    let steel_mass = volume_mm3 * 7850.0e-9;
    assert!((sb.mass_kg[0] - steel_mass).abs() < 1e-9 * steel_mass);
    let ratio = 1420.0 / 7850.0;
    let j = sb.inertia_kg_m2[0] * ratio;
    assert!((pb.inertia_kg_m2[0] - j).abs() < 1e-9 * j);
    assert!((p.inertia[0] - j).abs() < 1e-9 * j);
    // The gear stays steel; both densities are reported.
    assert_eq!(pb.mass_kg[1], sb.mass_kg[1]);
    assert!(
        (pb.density_kg_m3[0] - 1420.0).abs() < 1e-9 && (pb.density_kg_m3[1] - 7850.0).abs() < 1e-9
    );
}

/// Seed 001's pair with the default line law and no given stiffness.
fn seed001_line() -> crate::spec::PairSpec {
    let text = include_str!("../../templates/seed001_multibody.toml")
        .replace("contact_law = \"recurdyn\"", "contact_law = \"line\"")
        .replace(
            "contact_stiffness = 10000         # N/mm^m1, the whole tooth pair",
            "",
        );
    crate::spec::parse_toml(&text).unwrap()
}

/// The multibody contact's torsional stiffness at the gear, N m/rad, mean
/// over one pinion pitch (20 rolls), at gear torque `torque` (N m), by
/// central differences of the contact torque in the gear lag.
fn mean_torsional_stiffness(model: &super::setup::MultibodyModel, torque: f64, z1: f64) -> f64 {
    use crate::geom::V3;
    let c = model.contact();
    let n = 20;
    let mut sum = 0.0;
    for i in 0..n {
        let th1 = std::f64::consts::TAU / z1 * (i as f64 + 0.5) / n as f64;
        let lag = c.static_lag(th1, torque, [V3::zeros(); 2]);
        let h = 1e-3 * (lag - model.table.first_touch(th1, 0)).abs().max(1e-12);
        let q = |l: f64| {
            let th2 = th1 * model.table.ratio - l;
            c.eval(
                &super::contact::Motion::rigid([th1, th2], [0.0, 0.0]),
                false,
            )
            .torque[1]
        };
        sum += (q(lag + h) - q(lag - h)) / (2.0 * h);
    }
    sum / n as f64
}

/// Issue 13: with the line law (Johnson's line contact in series with ISO
/// 6336-1's c'), the multibody mesh stiffness is ISO's c_ga b within 10 %,
/// and the pair's torsional natural frequency sqrt(k_t ((z1/z2)^2 / J1 +
/// 1/J2)) / 2 pi is the lumped model's sqrt(k / m_e) / 2 pi within 5 %.
/// The load: 1 kN along the line of action (83 N/mm over the 12 mm face).
#[test]
fn line_law_matches_iso_and_the_lumped_model() {
    let spec = seed001_line();
    let model = super::setup::setup(&spec, Trust::Primary).unwrap();
    let design = design_spec(&spec, Trust::Primary).unwrap();
    let rb2 = design.gear.mean_pitch_diameter / 2.0 * design.pressure_angle.cos() * 1e-3;
    let z1 = design.pinion.teeth as f64;
    let kt = mean_torsional_stiffness(&model, 1000.0 * rb2, z1);
    let k_mb = kt / (rb2 * rb2); // N/m along the line of action
    let iso = crate::dynamics::stiffness::iso_stiffness(
        &design,
        crate::design::virtual_contact_ratio(&design),
    );
    let k_iso = iso.mesh * design.face_width * 1e6;
    eprintln!(
        "multibody mesh stiffness {:.4e} N/m, ISO c_ga b {:.4e} N/m ({:+.1} %)",
        k_mb,
        k_iso,
        100.0 * (k_mb / k_iso - 1.0)
    );
    assert!((k_mb - k_iso).abs() < 0.10 * k_iso, "{k_mb} vs {k_iso}");

    let lumped = crate::dynamics::setup::setup(&spec, Trust::Primary).unwrap();
    let k_l = lumped.info.mean_mesh_stiffness_n_per_um * 1e6;
    let f_l = (k_l / lumped.pair.equivalent_mass()).sqrt() / std::f64::consts::TAU;
    let [j1, j2] = model.inertia;
    let u = z1 / design.gear.teeth as f64;
    let f_mb = (kt * (u * u / j1 + 1.0 / j2)).sqrt() / std::f64::consts::TAU;
    eprintln!("torsional mode: multibody {f_mb:.1} Hz, lumped {f_l:.1} Hz");
    assert!((f_mb - f_l).abs() < 0.05 * f_l, "{f_mb} vs {f_l}");
}

/// Seed 001's pair (line law) with the pinion held (`input_speed = "0"`,
/// speed drive), no contact damping and no friction, the gear under 10 N*m
/// stepped to 11 N*m in 10 us: a free torsional oscillation of the gear on
/// the mesh about the new static lag. `extra` goes into `[simulation]`.
fn held_pinion_step(extra: &str) -> crate::spec::PairSpec {
    let text = include_str!("../../templates/seed001_multibody.toml")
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
        .replace("duration = 5.0", "duration = 0.004\noutput_step = 2e-6")
        .replace(
            "contact_damping = 1.0             # c, N*s/mm^3 with m2 = 1, m3 = 2",
            "contact_damping = 0.0",
        )
        .replace("friction_static = 0.1", "friction_static = 0.0")
        .replace("friction_dynamic = 0.1", "friction_dynamic = 0.0");
    crate::spec::parse_toml(&text).unwrap()
}

/// An FE table of `rows` (N/um) at rolls equally spaced over one pinion
/// pitch of seed 001's 17-tooth pinion from roll 0, read into `spec` as the
/// job layer does (`input::read_fe_stiffness` reads the file).
fn with_fe_table(mut spec: crate::spec::PairSpec, rows: &[f64]) -> crate::spec::PairSpec {
    let pitch_deg = 360.0 / 17.0;
    let mut csv = String::from("pinion_roll_deg,mesh_stiffness_n_per_um,loaded_te_urad\n");
    for (i, k) in rows.iter().enumerate() {
        csv.push_str(&format!(
            "{},{k},0\n",
            pitch_deg * i as f64 / rows.len() as f64
        ));
    }
    spec.simulation.mesh_stiffness = Some(crate::spec::MeshStiffness::Fe {
        path: "fe/mesh_stiffness.csv".into(),
        table: Some(crate::spec::parse_fe_stiffness("test", &csv).unwrap()),
    });
    spec
}

/// The gear's oscillation frequency in a run of `model`: upward zero
/// crossings of its speed (linear between samples), Hz.
fn free_frequency(spec: &crate::spec::PairSpec, model: &super::setup::MultibodyModel) -> f64 {
    let (step, from, m) = super::run::run_settings(spec, model).unwrap();
    let sim = &spec.simulation;
    let r = super::run::simulate(
        model,
        m,
        model.initial_state(),
        sim.duration,
        step,
        from,
        &|_| {},
    )
    .unwrap();
    let crossings: Vec<f64> = r
        .samples
        .windows(2)
        .filter(|w| w[0].t > 2e-5 && w[0].speed[1] < 0.0 && w[1].speed[1] >= 0.0)
        .map(|w| {
            let (a, b) = (w[0].speed[1], w[1].speed[1]);
            w[0].t + (w[1].t - w[0].t) * (-a) / (b - a)
        })
        .collect();
    assert!(crossings.len() >= 5, "{} crossings", crossings.len());
    (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0])
}

/// Issue 11: with an FE mesh stiffness table the multibody contact's
/// linearised mesh stiffness (dQ2/dlag / rb2^2 at the run's largest gear
/// torque, 11 N*m) is the table's at every roll, between the rows' rolls
/// too, and where the contact's own stiffness jumps (a pair leaving):
/// within 1 % at 200 rolls over the pitch, 0.01 % at the 48 first fitted ones. The
/// table's numbers are the outside ones: five rows equally spaced over the
/// pitch, varying from 150 to 240 N/um (the contact's own is 143 to 294).
#[test]
fn an_fe_table_sets_the_linearised_mesh_stiffness_at_each_roll() {
    let rows = [150.0, 190.0, 240.0, 210.0, 160.0];
    let spec = with_fe_table(held_pinion_step(""), &rows);
    let model = super::setup::setup(&spec, Trust::Primary).unwrap();
    let info = model.info.fe_stiffness.as_ref().unwrap();
    assert!(info.fit_error < 1e-4, "{info:?}");
    assert_eq!(info.reference_torque_n_m, 11.0);
    let table = match &spec.simulation.mesh_stiffness {
        Some(crate::spec::MeshStiffness::Fe { table: Some(t), .. }) => t,
        other => panic!("{other:?}"),
    };
    let pitch = std::f64::consts::TAU / 17.0;
    let c = model.contact();
    for i in 0..200 {
        let th1 = pitch * (i as f64 + 0.37) / 200.0;
        let k = super::fe_stiffness::linearised_mesh_stiffness(&c, th1, 11.0, model.mesh_arm);
        let want = table.at(th1, pitch) * 1e3;
        assert!(
            (k / want - 1.0).abs() < 0.01,
            "roll {:.3} deg: {:.2} vs table {:.2} N/um",
            th1.to_degrees(),
            k * 1e-6,
            want * 1e-6
        );
    }
    eprintln!("{info:?}");
}

/// Issue 11: the FE table changes the multibody model's free torsional
/// oscillation as sqrt(k_fe / k_own) predicts. The pinion is held at roll
/// 0, so the gear is a one-degree-of-freedom oscillator on the mesh,
/// f = sqrt(k rb2^2 / J2) / 2 pi: with the table k is its row at roll 0,
/// 150 N/um; without it the contact's own linearised stiffness there.
/// Measured from the zero crossings of the gear's speed after a 10 -> 11
/// N*m step, both within 2 % of the prediction, and their ratio within 2
/// % of sqrt(k_fe / k_own).
#[test]
fn an_fe_table_sets_the_free_oscillation_frequency() {
    let own_spec = held_pinion_step("");
    let own = super::setup::setup(&own_spec, Trust::Primary).unwrap();
    let fe_spec = with_fe_table(held_pinion_step(""), &[150.0, 170.0, 200.0, 180.0, 160.0]);
    let fe = super::setup::setup(&fe_spec, Trust::Primary).unwrap();
    let j2 = own.inertia[1];
    let rb2 = own.mesh_arm;
    let predict = |k: f64| (k * rb2 * rb2 / j2).sqrt() / std::f64::consts::TAU;
    let k_own = super::fe_stiffness::linearised_mesh_stiffness(&own.contact(), 0.0, 10.5, rb2);
    let k_fe = 150.0e6;
    let (f_own, f_fe) = (
        free_frequency(&own_spec, &own),
        free_frequency(&fe_spec, &fe),
    );
    eprintln!(
        "own: k {:.1} N/um, {f_own:.1} Hz (predicted {:.1}); FE table: {f_fe:.1} Hz (predicted {:.1})",
        k_own * 1e-6,
        predict(k_own),
        predict(k_fe)
    );
    assert!((f_own / predict(k_own) - 1.0).abs() < 0.02);
    assert!((f_fe / predict(k_fe) - 1.0).abs() < 0.02);
    let ratio = (k_fe / k_own).sqrt();
    assert!(
        (f_fe / f_own / ratio - 1.0).abs() < 0.02,
        "{} vs {ratio}",
        f_fe / f_own
    );
}

/// Issue 11: the FE table is refused, naming the key and the value, when
/// the run has no load to linearise the contact at, when the job layer did
/// not read it, and when it is so soft that the largest torque (11 N*m)
/// presses the teeth more than 0.1 m into each other (0.01 N/um).
#[test]
fn an_fe_table_is_refused_without_load_unread_or_too_soft() {
    let mut no_load = with_fe_table(held_pinion_step(""), &[150.0]);
    no_load.simulation.load_torque = "0".into();
    let e = super::setup::setup(&no_load, Trust::Primary)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("simulation.mesh_stiffness") && e.contains("fe:") && e.contains("no load"),
        "{e}"
    );
    let mut unread = held_pinion_step("");
    unread.simulation.mesh_stiffness = Some(crate::spec::MeshStiffness::Fe {
        path: "k.csv".into(),
        table: None,
    });
    let e = super::setup::setup(&unread, Trust::Primary)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("simulation.mesh_stiffness") && e.contains("fe:k.csv"),
        "{e}"
    );
    let soft = with_fe_table(held_pinion_step(""), &[0.01]);
    let e = super::setup::setup(&soft, Trust::Primary)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("simulation.mesh_stiffness") && e.contains("0.1 m"),
        "{e}"
    );
}
