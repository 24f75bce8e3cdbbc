//! The `fe` job: validates the request, checks that CalculiX is there
//! (before any computation), builds the model of each roll position, runs
//! ccx on it ([`super::ccx`]), reads the results back and writes
//! `OUT/NAME/fe/` in one folder swap: fe.json, positions.csv,
//! mesh_stiffness.csv (the table the lumped model can read), path_pressure.svg,
//! flank_pressure.svg, report.md and model.vtu (the first position's mesh
//! with its contact pressure and displacement, for ParaView); `--keep` adds
//! each position's .inp, .frd and .dat.

use super::ccx::{check_solver, run_ccx};
use crate::design::stated::{design_spec, Trust};
use crate::drawing::chart::Chart;
use crate::drawing::svg::{Svg, P};
use crate::error::Error;
use crate::fe::gear::Level;
use crate::fe::pair::{pair_model, PairModel, PairSettings};
use crate::fe::results::{read_position, FePositionResult};
use crate::fe::{dat, frd};
use crate::kinematics::Mounting;
use crate::model::pair_models;
use crate::spec::{PairSpec, SpecError};
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// What the user asked for.
#[derive(Debug, Clone, Copy)]
pub struct FeRequest {
    /// Roll positions over one mesh cycle.
    pub positions: usize,
    /// One position at this pinion roll instead, degrees.
    pub roll_deg: Option<f64>,
    /// Teeth per member around the contact.
    pub teeth: usize,
    /// Mesh level.
    pub level: Level,
    /// Mounting errors (mm, rad).
    pub mounting: Mounting,
    /// Keep the .inp and the ccx output.
    pub keep: bool,
    /// Coulomb friction from `--friction`, overriding the file's
    /// `fe.friction`, 1; `None`: the file's.
    pub friction: Option<f64>,
    /// Also run the transient (`--dynamic`): the static step at the first
    /// position only, then one *DYNAMIC step over the positions.
    pub dynamic: bool,
    /// Increments of the transient at full speed (`--dynamic-increments`);
    /// `None`: the positions (one mesh cycle).
    pub dynamic_increments: Option<usize>,
}

/// Increments of the transient's smooth start (speed and load from 0 to
/// full), each one roll-position interval long.
pub const RAMP_INCREMENTS: usize = 2;

/// Most roll intervals per mesh cycle with `--dynamic`, where K only sets
/// the transient's output increment (one K-th of a mesh cycle at the
/// file's speed).
pub const MAX_DYNAMIC_POSITIONS: usize = 10_000;

fn bad(key: &str, value: String, allowed: &str) -> Error {
    Error::Spec(SpecError::OutOfRange {
        key: key.into(),
        value,
        allowed: allowed.into(),
    })
}

/// Parses `--mesh`.
pub fn parse_level(s: &str) -> Result<Level, Error> {
    match s {
        "coarse" => Ok(Level::Coarse),
        "medium" => Ok(Level::Medium),
        "fine" => Ok(Level::Fine),
        _ => Err(bad("--mesh", s.into(), "coarse, medium or fine")),
    }
}

/// The work budget in elements solved (positions x the elements of one
/// position's model); past it the run is refused. Checked twice: from the
/// plain teeth's counts before anything is built, then exactly on the
/// first position's mesh (its contact bands depend on the load) before
/// ccx runs. One ccx solve of 5 k elements takes about 3 minutes on 2
/// cores (README, FE), so the budget is some hours of solving.
pub const ELEMENT_BUDGET: usize = 200_000;

fn validate(r: &FeRequest) -> Result<(), Error> {
    // Static positions are solved one by one (at most 24); with --dynamic
    // only the first is, and K sets the transient's output increment.
    if r.dynamic {
        if !(1..=MAX_DYNAMIC_POSITIONS).contains(&r.positions) {
            return Err(bad(
                "--positions",
                r.positions.to_string(),
                &format!("1 to {MAX_DYNAMIC_POSITIONS} with --dynamic"),
            ));
        }
    } else if !(1..=24).contains(&r.positions) {
        return Err(bad("--positions", r.positions.to_string(), "1 to 24"));
    }
    if let Some(roll) = r.roll_deg {
        if !(roll.is_finite() && roll.abs() <= 360.0) {
            return Err(bad(
                "--roll",
                crate::spec::clip_number(roll),
                "a pinion roll of -360 to 360 degrees",
            ));
        }
    }
    if !(1..=7).contains(&r.teeth) {
        return Err(bad("--teeth", r.teeth.to_string(), "1 to 7"));
    }
    r.mounting.check_errors()?;
    if let Some(mu) = r.friction {
        if !(0.0..=0.5).contains(&mu) {
            return Err(bad("--friction", crate::spec::clip_number(mu), "0 to 0.5"));
        }
    }
    if let Some(n) = r.dynamic_increments {
        if !r.dynamic {
            return Err(bad(
                "--dynamic-increments",
                n.to_string(),
                "only with --dynamic",
            ));
        }
        if !(1..=240).contains(&n) {
            return Err(bad("--dynamic-increments", n.to_string(), "1 to 240"));
        }
    }
    let per_solve = 2 * r.teeth * r.level.elements_per_tooth();
    if r.dynamic {
        // A transient increment costs about what a static position does
        // (one contact solve of the same model), so the same budget holds
        // for increments x elements, the static first position included.
        let incs = RAMP_INCREMENTS + r.dynamic_increments.unwrap_or(r.positions);
        let work = (incs + 1) * per_solve;
        if work > ELEMENT_BUDGET {
            return Err(bad(
                "--dynamic",
                format!(
                    "({RAMP_INCREMENTS} start + {} increments + 1 static solve) x 2 x {} teeth x {} elements ({} mesh) = {work} elements",
                    incs - RAMP_INCREMENTS,
                    r.teeth,
                    r.level.elements_per_tooth(),
                    r.level.name()
                ),
                &format!("at most {ELEMENT_BUDGET} elements solved in one run"),
            ));
        }
        return Ok(());
    }
    let work = r.positions * per_solve;
    if work > ELEMENT_BUDGET {
        return Err(bad(
            "--positions x --teeth x --mesh",
            format!(
                "{} positions x 2 x {} teeth x {} elements ({} mesh) = {work} elements",
                r.positions,
                r.teeth,
                r.level.elements_per_tooth(),
                r.level.name()
            ),
            &format!("at most {ELEMENT_BUDGET} elements solved in one run"),
        ));
    }
    Ok(())
}

/// The analytic numbers beside the FE ones.
#[derive(Debug, Clone, Serialize)]
pub struct Analytic {
    /// Hertz p0 at mid-face, uniform load along the face, MPa.
    pub hertz_p0_mpa: f64,
    /// Hertz half-width b at mid-face with that load, mm.
    pub hertz_half_width_mm: f64,
    /// ISO 10300 sigma_H0, MPa.
    pub iso_sigma_h0_mpa: f64,
    /// ISO 10300 sigma_F0 (pinion, gear), MPa.
    pub iso_sigma_f0_mpa: [f64; 2],
    /// LTCA peak pressure at the same roll positions, MPa.
    pub ltca_peak_mpa: Vec<f64>,
    /// LTCA loaded TE at the same positions, rad (gear).
    pub ltca_loaded_te_rad: Vec<f64>,
    /// ISO 6336-1 single pair stiffness c', N/(mm um).
    pub iso_single_stiffness_n_mm_um: f64,
}

/// The whole run's report (fe.json).
#[derive(Debug, Clone, Serialize)]
pub struct FeReport {
    /// Pair name.
    pub name: String,
    /// Mesh level.
    pub mesh: Level,
    /// Elements and nodes of one position's model.
    pub elements: usize,
    /// Nodes of one position's model.
    pub nodes: usize,
    /// Teeth per member.
    pub teeth: usize,
    /// Pinion torque, N*mm.
    pub torque_pinion_nmm: f64,
    /// Penalty slope used, N/mm^3.
    pub penalty_n_per_mm3: f64,
    /// Coulomb friction coefficient of the contact, 1 (0: frictionless).
    pub friction: f64,
    /// Stick slope of the friction law, N/mm^3 (penalty / 100; unused
    /// without friction).
    pub stick_slope_n_per_mm3: f64,
    /// Largest contact pressure over the positions, MPa.
    pub peak_contact_pressure_mpa: f64,
    /// Largest root tensile stress over the positions and members, MPa.
    pub max_root_stress_mpa: f64,
    /// Mean mesh stiffness over the positions, N/um.
    pub mesh_stiffness_n_per_um: f64,
    /// Mean mesh stiffness per unit face width, N/(mm um).
    pub mesh_stiffness_n_mm_um: f64,
    /// Per position.
    pub positions: Vec<FePositionResult>,
    /// The analytic methods.
    pub analytic: Analytic,
    /// The transient run, with `--dynamic`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dynamic: Option<DynamicReport>,
}

/// The transient run (fe.json `dynamic`; the rows also in dynamic.csv).
#[derive(Debug, Clone, Serialize)]
pub struct DynamicReport {
    /// Pinion speed at full speed, rpm.
    pub speed_pinion_rpm: f64,
    /// Output (and maximum) time increment, s: one roll-position interval
    /// (ccx's own are smaller where its contact rules cap them).
    pub increment_s: f64,
    /// Length of the smooth start, s.
    pub ramp_s: f64,
    /// The step's period, s.
    pub period_s: f64,
    /// Mass densities of the pinion and the gear, t/mm^3 (= N s^2/mm^4).
    pub density_t_per_mm3: [f64; 2],
    /// Load torque on the gear, N*mm (T1 z2/z1).
    pub gear_load_torque_nmm: f64,
    /// Each whole member's mass (t), rotary inertia about its axis
    /// (t*mm^2) and centroid along the axis (mm): the model's totals (its
    /// flywheel carries these less the meshed sector's).
    pub flywheels: [crate::fe::dynamic::MemberInertia; 2],
    /// Mean pinion speed over the samples at full speed, rad/s.
    pub mean_pinion_speed_rad_s: f64,
    /// Mean of the contact moment on the gear about its axis over the
    /// samples at full speed, N*mm.
    pub mean_gear_contact_moment_nmm: f64,
    /// Largest contact pressure over the run, MPa.
    pub peak_contact_pressure_mpa: f64,
    /// Every output time.
    pub samples: Vec<crate::fe::dynamic::DynamicSample>,
}

/// Runs the FE analysis of `spec` and writes `OUT/NAME/fe/`.
pub fn fe_job(spec: &PairSpec, trust: Trust, req: &FeRequest, out: &Path) -> Result<String, Error> {
    validate(req)?;
    check_solver().map_err(Error::Fe)?;
    let rating = crate::stress::rate(spec, trust)?;
    let design = design_spec(spec, trust)?;
    let models = pair_models(&design, spec)?;
    let mats = &rating.materials;
    let e_star = crate::stress::hertz::contact_modulus(
        mats[0].elastic_modulus_mpa,
        mats[0].poisson_ratio,
        mats[1].elastic_modulus_mpa,
        mats[1].poisson_ratio,
    );
    let mu = req.friction.unwrap_or(spec.fe.friction);
    let t1 = rating.load.torque_pinion_nm * 1000.0;
    let t2 = rating.load.torque_gear_nm * 1000.0;
    let (p, g) = (&design.pinion, &design.gear);
    let hz = crate::fe::pair::nominal_contact(&design, t1, e_star);
    let settings = PairSettings {
        teeth: req.teeth,
        density: crate::fe::gear::for_crowning(
            req.level.density(),
            spec.pinion.crowning > 0.0 || spec.gear.crowning > 0.0,
        ),
        torque_pinion_nmm: t1,
        // Each member its own material (E* above combines them).
        materials: [0, 1].map(|i| crate::fe::inp::Elastic {
            young_mpa: mats[i].elastic_modulus_mpa,
            poisson: mats[i].poisson_ratio,
        }),
        e_star_mpa: e_star,
        hertz_half_width_mm: hz.half_width_mm,
        mounting: req.mounting,
        friction: (mu > 0.0).then_some(mu),
    };
    let pitch = models[0].tooth.pitch();
    let mut rolls: Vec<f64> = match req.roll_deg {
        Some(deg) => vec![deg.to_radians()],
        None => (0..req.positions)
            .map(|i| i as f64 * pitch / req.positions as f64)
            .collect(),
    };
    if req.dynamic {
        // The static step only at the start: the transient covers the rest.
        rolls.truncate(1);
    }
    // LTCA at the same positions, for the comparison.
    let lt_opts = crate::ltca::Options {
        positions: req.positions,
        mounting: req.mounting,
        ..crate::ltca::Options::default()
    };
    let setup = crate::ltca::LtcaSetup::new(&design, &models, lt_opts, t2, e_star);
    let lt: Vec<_> = rolls.iter().map(|&phi| setup.at(phi)).collect();
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let mut results = Vec::new();
    let mut first: Option<(PairModel, frd::Frd)> = None;
    let mut built = Some(pair_model(&design, &models, &settings, rolls[0]));
    let per_position = built.as_ref().map_or(0, |m| m.deck.mesh.elements.len());
    // Solves of this model: the positions, or the transient's increments
    // and its static start.
    let solves = if req.dynamic {
        RAMP_INCREMENTS + req.dynamic_increments.unwrap_or(req.positions) + 1
    } else {
        rolls.len()
    };
    if per_position * solves > ELEMENT_BUDGET {
        return Err(bad(
            if req.dynamic {
                "--dynamic"
            } else {
                "--positions x --teeth x --mesh"
            },
            format!(
                "{solves} solves x {per_position} elements ({} teeth, {} mesh, with the contact bands) = {} elements",
                req.teeth,
                req.level.name(),
                per_position * solves
            ),
            &format!("at most {ELEMENT_BUDGET} elements solved in one run"),
        ));
    }
    for (i, &phi) in rolls.iter().enumerate() {
        let model = built
            .take()
            .unwrap_or_else(|| pair_model(&design, &models, &settings, phi));
        let inp = model.deck.to_inp();
        let job = format!("pos{:02}", i + 1);
        let out_ccx = run_ccx(&inp, &job, req.keep).map_err(Error::Fe)?;
        let f = frd::parse(&out_ccx.frd).map_err(Error::Fe)?;
        let d = dat::parse(&out_ccx.dat).map_err(Error::Fe)?;
        let totals = dat::contact_totals(&out_ccx.dat);
        results.push(
            read_position(&model, &f, &d, totals.as_ref(), t1, [p.teeth, g.teeth])
                .map_err(Error::Fe)?,
        );
        if req.keep {
            files.push((format!("ccx-{job}.inp"), inp.into_bytes()));
            files.push((format!("ccx-{job}.frd"), out_ccx.frd.into_bytes()));
            files.push((format!("ccx-{job}.dat"), out_ccx.dat.into_bytes()));
        }
        if first.is_none() {
            first = Some((model, f));
        }
    }
    let (model0, frd0) = first.expect("at least one position");
    let dynamic = if req.dynamic {
        let incs = req.dynamic_increments.unwrap_or(req.positions);
        let omega = rating.load.speed_pinion_rpm * std::f64::consts::PI / 30.0;
        let ds = crate::fe::dynamic::DynamicSettings {
            speed_pinion_rad_s: omega,
            increment_s: pitch / req.positions as f64 / omega,
            ramp_increments: RAMP_INCREMENTS,
            run_increments: incs,
            // kg/m^3 to the mm-N-s system's t/mm^3 (= N s^2/mm^4): 1e-12;
            // steel's 7850 kg/m^3 is 7.85e-9.
            densities: [0, 1].map(|i| mats[i].density_kg_m3 * 1e-12),
            pinion_torque_nmm: t1,
            gear_torque_nmm: t1 * g.teeth as f64 / p.teeth as f64,
            ratio: g.teeth as f64 / p.teeth as f64,
            // The whole members' mass properties (the blanks' exact
            // solids), kg and kg*mm^2 to t and t*mm^2: 1e-3.
            members: [0, 1].map(|i| {
                let mp = crate::mass::mass_properties(&models[i], mats[i].density_kg_m3 * 1e-9);
                crate::fe::dynamic::MemberInertia {
                    mass_t: mp.mass * 1e-3,
                    inertia_t_mm2: mp.inertia[2][2] * 1e-3,
                    centroid_mm: mp.centroid[2],
                }
            }),
        };
        let deck = crate::fe::dynamic::dynamic_deck(&model0, &ds);
        let inp = deck.to_inp();
        let out_ccx = run_ccx(&inp, "dynamic", req.keep).map_err(Error::Fe)?;
        let f = frd::parse(&out_ccx.frd).map_err(Error::Fe)?;
        let d = dat::parse(&out_ccx.dat).map_err(Error::Fe)?;
        let samples = crate::fe::dynamic::read_dynamic(&model0, &ds, &f, &d, &out_ccx.dat)
            .map_err(Error::Fe)?;
        if req.keep {
            files.push(("ccx-dynamic.inp".into(), inp.into_bytes()));
            files.push(("ccx-dynamic.frd".into(), out_ccx.frd.into_bytes()));
            files.push(("ccx-dynamic.dat".into(), out_ccx.dat.into_bytes()));
        }
        files.push((
            "dynamic.csv".into(),
            crate::fe::dynamic::dynamic_csv(&samples).into_bytes(),
        ));
        // Means over the increments at full speed (after the start).
        let full: Vec<&crate::fe::dynamic::DynamicSample> = samples
            .iter()
            .filter(|x| x.time_s > ds.ramp_s() * (1.0 + 1e-9))
            .collect();
        let mean = |f: &dyn Fn(&crate::fe::dynamic::DynamicSample) -> f64| {
            full.iter().map(|x| f(x)).sum::<f64>() / full.len().max(1) as f64
        };
        Some(DynamicReport {
            speed_pinion_rpm: rating.load.speed_pinion_rpm,
            increment_s: ds.increment_s,
            ramp_s: ds.ramp_s(),
            period_s: ds.period_s(),
            density_t_per_mm3: ds.densities,
            gear_load_torque_nmm: ds.gear_torque_nmm,
            flywheels: ds.members,
            mean_pinion_speed_rad_s: mean(&|x| x.pinion_speed_rad_s),
            mean_gear_contact_moment_nmm: mean(&|x| x.gear_contact_moment_nmm),
            peak_contact_pressure_mpa: samples
                .iter()
                .map(|x| x.peak_pressure_mpa)
                .fold(0.0, f64::max),
            samples,
        })
    } else {
        None
    };
    let n = results.len() as f64;
    let k_mean = results
        .iter()
        .map(|r| r.mesh_stiffness_n_per_um)
        .sum::<f64>()
        / n;
    let x = [
        p.addendum / design.module - 1.0,
        g.addendum / design.module - 1.0,
    ];
    let hfp = 0.5 * (p.dedendum + g.dedendum) / design.module;
    let rep = FeReport {
        name: spec.name.clone(),
        mesh: req.level,
        elements: model0.deck.mesh.elements.len(),
        nodes: model0.deck.mesh.nodes.len(),
        teeth: req.teeth,
        torque_pinion_nmm: t1,
        penalty_n_per_mm3: crate::fe::pair::penalty(e_star, hz.half_width_mm),
        friction: mu,
        stick_slope_n_per_mm3: crate::fe::inp::stick_slope(crate::fe::pair::penalty(
            e_star,
            hz.half_width_mm,
        )),
        peak_contact_pressure_mpa: results
            .iter()
            .map(|r| r.peak_contact_pressure_mpa)
            .fold(0.0, f64::max),
        max_root_stress_mpa: results
            .iter()
            .map(|r| r.max_root_stress_mpa[0].max(r.max_root_stress_mpa[1]))
            .fold(0.0, f64::max),
        mesh_stiffness_n_per_um: k_mean,
        mesh_stiffness_n_mm_um: k_mean / design.face_width,
        positions: results,
        analytic: Analytic {
            hertz_p0_mpa: hz.peak_pressure_mpa,
            hertz_half_width_mm: hz.half_width_mm,
            iso_sigma_h0_mpa: rating.iso10300.sigma_h0_mpa,
            iso_sigma_f0_mpa: rating.iso10300.sigma_f0_mpa,
            ltca_peak_mpa: lt.iter().map(|r| r.max_pressure_mpa).collect(),
            ltca_loaded_te_rad: lt.iter().map(|r| r.loaded_te_rad).collect(),
            iso_single_stiffness_n_mm_um: crate::ltca::compliance::iso_single_stiffness(
                [p.virtual_teeth, g.virtual_teeth],
                x,
                hfp,
                design.pressure_angle,
            ),
        },
        dynamic,
    };
    let json = serde_json::to_string_pretty(&rep).expect("serializable") + "\n";
    files.push(("fe.json".into(), json.into_bytes()));
    files.push((
        "mesh_stiffness.csv".into(),
        stiffness_csv(&rep).into_bytes(),
    ));
    files.push(("path_pressure.svg".into(), path_svg(&rep).into_bytes()));
    files.push(("report.md".into(), report_md(&rep).into_bytes()));
    files.push(("flank_pressure.svg".into(), flank_svg(&rep).into_bytes()));
    files.push(("model.vtu".into(), vtu(&model0, &frd0).into_bytes()));
    let written = crate::export::folder::write_folder(&out.join(&spec.name).join("fe"), &files)?;
    let mut msg = summary_text(&rep);
    for p in written {
        let _ = writeln!(msg, "wrote {}", p.display());
    }
    Ok(msg)
}

/// `roll_deg,stiffness_n_per_um,stiffness_n_mm_um` per position: the
/// mesh stiffness against pinion roll over one mesh cycle.
pub fn stiffness_csv(r: &FeReport) -> String {
    let mut s = String::from("pinion_roll_deg,mesh_stiffness_n_per_um,loaded_te_urad\n");
    for p in &r.positions {
        let _ = writeln!(
            s,
            "{:.6},{:.6},{:.6}",
            p.pinion_roll_rad.to_degrees(),
            p.mesh_stiffness_n_per_um,
            p.loaded_te_rad * 1e6
        );
    }
    s
}

/// Pressure along the loaded pinion flanks, toe (0) to heel (1), one curve
/// per loaded flank and position (the seed's plot).
pub fn path_svg(r: &FeReport) -> String {
    const W: f64 = 760.0;
    const H: f64 = 440.0;
    let hi = r.peak_contact_pressure_mpa.max(1.0);
    let frame = Chart::new(
        [W, H],
        [80.0, 40.0, 40.0, 60.0],
        [0.0, 1.0],
        [0.0, 1.1 * hi],
    );
    let mut svg = Svg::new(W, H);
    frame.axes(
        &mut svg,
        "lengthwise fraction, toe 0 to heel 1",
        "largest contact pressure across the profile, MPa",
    );
    for pos in &r.positions {
        for path in &pos.paths {
            let pts: Vec<P> = path
                .t
                .iter()
                .zip(&path.pressure_mpa)
                .map(|(&t, &p)| frame.at(t, p))
                .collect();
            svg.path(&pts, "curve", false);
        }
    }
    svg.text(
        [W / 2.0, 24.0],
        0.0,
        &format!(
            "{}: FE contact pressure along the path ({} positions, peak {:.0} MPa)",
            r.name,
            r.positions.len(),
            r.peak_contact_pressure_mpa
        ),
        None,
        "middle",
    );
    svg.finish(&format!("{} FE path pressure", r.name))
}

/// A blue-to-red ramp for v in 0..1.
fn ramp(v: f64) -> String {
    let v = v.clamp(0.0, 1.0);
    let r = (255.0 * v).round() as u8;
    let b = (255.0 * (1.0 - v)).round() as u8;
    let g = (255.0 * (1.0 - (2.0 * v - 1.0).abs())).round() as u8;
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// Pressure on the loaded pinion drive flanks over the developed flank
/// (lengthwise fraction t across, height fraction h up, fillet top to
/// tip), one panel per position and loaded tooth side by side: every
/// flank node a cell coloured by its pressure (blue 0, red the peak).
pub fn flank_svg(r: &FeReport) -> String {
    let panels: Vec<(usize, i64)> = r
        .positions
        .iter()
        .enumerate()
        .flat_map(|(i, p)| p.paths.iter().map(move |q| (i, q.tooth)))
        .collect();
    let (pw, ph, gap) = (220.0, 200.0, 30.0);
    let w = 60.0 + panels.len().max(1) as f64 * (pw + gap);
    let h = ph + 110.0;
    let mut svg = Svg::new(w, h);
    let peak = r.peak_contact_pressure_mpa.max(1e-9);
    for (j, (i, tooth)) in panels.iter().enumerate() {
        let x0 = 40.0 + j as f64 * (pw + gap);
        let y0 = 60.0;
        let pos = &r.positions[*i];
        let pts: Vec<&(i64, f64, f64, f64)> =
            pos.flank_map.iter().filter(|c| c.0 == *tooth).collect();
        let hmin = pts.iter().map(|c| c.2).fold(f64::INFINITY, f64::min);
        let hspan = (1.0 - hmin).max(1e-9);
        svg.path(
            &[[x0, y0], [x0 + pw, y0], [x0 + pw, y0 + ph], [x0, y0 + ph]],
            "dim",
            true,
        );
        for c in pts {
            let x = x0 + c.1 * pw;
            let y = y0 + ph - (c.2 - hmin) / hspan * ph;
            let d = 3.0;
            svg.fill(
                &[
                    [x - d, y - d],
                    [x + d, y - d],
                    [x + d, y + d],
                    [x - d, y + d],
                ],
                &ramp(c.3 / peak),
            );
        }
        svg.text(
            [x0 + pw / 2.0, y0 - 10.0],
            0.0,
            &format!(
                "roll {:.2} deg, tooth {tooth}",
                pos.pinion_roll_rad.to_degrees()
            ),
            None,
            "middle",
        );
        svg.text([x0, y0 + ph + 18.0], 0.0, "toe", None, "start");
        svg.text([x0 + pw, y0 + ph + 18.0], 0.0, "heel", None, "end");
    }
    svg.text(
        [w / 2.0, 24.0],
        0.0,
        &format!(
            "{}: FE pressure on the pinion drive flanks (fillet top to tip upward), red = {:.0} MPa",
            r.name, peak
        ),
        None,
        "middle",
    );
    svg.finish(&format!("{} FE flank pressure", r.name))
}

/// The report people read: FE beside Hertz, ISO and LTCA.
pub fn report_md(r: &FeReport) -> String {
    let a = &r.analytic;
    let mut s = String::new();
    let _ = writeln!(s, "# FE contact analysis: {}\n", r.name);
    let _ = writeln!(
        s,
        "CalculiX, {} mesh ({} elements C3D20R, {} nodes per position), {} teeth per member, pinion torque {:.1} N*m, penalty {:.3e} N/mm^3, {}.\n",
        r.mesh.name(),
        r.elements,
        r.nodes,
        r.teeth,
        r.torque_pinion_nmm / 1000.0,
        r.penalty_n_per_mm3,
        if r.friction > 0.0 {
            format!(
                "Coulomb friction mu = {} (stick slope {:.3e} N/mm^3)",
                r.friction, r.stick_slope_n_per_mm3
            )
        } else {
            "frictionless (mu = 0)".to_string()
        }
    );
    s.push_str("| quantity | FE | LTCA | Hertz p0 | ISO 10300 |\n|---|---|---|---|---|\n");
    let lt_peak = a.ltca_peak_mpa.iter().copied().fold(0.0, f64::max);
    let _ = writeln!(
        s,
        "| peak contact pressure, MPa | {:.1} | {:.1} | {:.1} | sigma_H0 {:.1} |",
        r.peak_contact_pressure_mpa, lt_peak, a.hertz_p0_mpa, a.iso_sigma_h0_mpa
    );
    let _ = writeln!(
        s,
        "| root tensile stress, MPa | {:.1} | | | sigma_F0 {:.1} / {:.1} |",
        r.max_root_stress_mpa, a.iso_sigma_f0_mpa[0], a.iso_sigma_f0_mpa[1]
    );
    let _ = writeln!(
        s,
        "| mesh stiffness, N/(mm um) | {:.2} | | | c' {:.2} |\n",
        r.mesh_stiffness_n_mm_um, a.iso_single_stiffness_n_mm_um
    );
    s.push_str("| roll, deg | FE peak, MPa | LTCA peak, MPa | pairs (share) | root pinion / gear, MPa | LTE FE, urad | LTE LTCA, urad | k, N/um | gear torque FE / expected, N*m | contact force ccx / nodal CPRESS integral, N |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (i, p) in r.positions.iter().enumerate() {
        let shares: Vec<String> = p
            .pairs
            .iter()
            .map(|q| format!("{} ({:.2})", q.pinion_tooth, q.share))
            .collect();
        let _ = writeln!(
            s,
            "| {:.3} | {:.1} | {:.1} | {} | {:.1} / {:.1} | {:.2} | {:.2} | {:.1} | {:.3} / {:.3} | {:.1} / {:.1} |",
            p.pinion_roll_rad.to_degrees(),
            p.peak_contact_pressure_mpa,
            a.ltca_peak_mpa[i],
            shares.join(", "),
            p.max_root_stress_mpa[0],
            p.max_root_stress_mpa[1],
            p.loaded_te_rad * 1e6,
            a.ltca_loaded_te_rad[i] * 1e6,
            p.mesh_stiffness_n_per_um,
            p.gear_reaction_nmm / 1000.0,
            p.expected_gear_torque_nmm / 1000.0,
            p.ccx_contact_force_n,
            p.nodal_pressure_force_n
        );
    }
    s.push_str(
        "\nccx's contact force sums its integration points' forces and balances the load; \
         the nodal CPRESS field integrated over the flank faces exceeds it where the band's \
         elements are wider than about a third of the Hertz half-width (the strip is then \
         narrower than the spacing of the nodes that carry its overclosure).\n",
    );
    if r.friction > 0.0 {
        s.push_str(&friction_md(r));
    }
    s.push_str(&averaged_md(a.hertz_p0_mpa, a.hertz_half_width_mm));
    if let Some(d) = &r.dynamic {
        s.push_str(&dynamic_md(d));
    }
    s
}

/// The friction section of report.md: per position the tangential
/// traction against Coulomb's limit mu p at the loaded pinion flank nodes,
/// how many of them slide (slip past the elastic slip mu p / lambda of the
/// stick slope lambda, CalculiX 2.20 User's Manual, *FRICTION), and ccx's
/// friction force against its normal force.
pub fn friction_md(r: &FeReport) -> String {
    let mut s = format!(
        "\n## Friction (Coulomb, mu = {})\n\nAt each loaded pinion flank node the tangential traction (ccx's CSHEAR) is at most mu times the pressure; a node slides once its slip exceeds the elastic slip mu p / lambda (stick slope lambda = {:.3e} N/mm^3).\n\n",
        r.friction, r.stick_slope_n_per_mm3
    );
    s.push_str("| roll, deg | peak shear, MPa | largest shear / pressure | sliding / loaded nodes | ccx friction / normal force, N |\n|---|---|---|---|---|\n");
    for p in &r.positions {
        let sliding = p
            .contact_nodes
            .iter()
            .filter(|c| c.slip_mm > r.friction * c.pressure_mpa / r.stick_slope_n_per_mm3)
            .count();
        let _ = writeln!(
            s,
            "| {:.3} | {:.2} | {:.4} | {} / {} | {:.1} / {:.1} |",
            p.pinion_roll_rad.to_degrees(),
            p.peak_contact_shear_mpa,
            p.max_shear_over_pressure,
            sliding,
            p.contact_nodes.len(),
            p.ccx_shear_force_n,
            p.ccx_normal_force_n
        );
    }
    s
}

/// The transient run's section of report.md.
pub fn dynamic_md(d: &DynamicReport) -> String {
    let mut s = String::from("\n## Transient run (*DYNAMIC)\n\n");
    let _ = writeln!(
        s,
        "Pinion at {:.1} rpm ({:.3} rad/s) after a start from rest of {:.3e} s, increment {:.3e} s, period {:.3e} s; densities {:.3e} / {:.3e} t/mm^3; whole-member inertia (the flywheels plus the meshed sectors) {:.4} / {:.4} kg*mm^2; gear load {:.2} N*m. At full speed: mean pinion speed {:.3} rad/s, mean contact moment driving the gear {:.2} N*m; peak contact pressure {:.1} MPa.\n",
        d.speed_pinion_rpm,
        d.speed_pinion_rpm * std::f64::consts::PI / 30.0,
        d.ramp_s,
        d.increment_s,
        d.period_s,
        d.density_t_per_mm3[0],
        d.density_t_per_mm3[1],
        d.flywheels[0].inertia_t_mm2 * 1e3,
        d.flywheels[1].inertia_t_mm2 * 1e3,
        d.gear_load_torque_nmm / 1000.0,
        d.mean_pinion_speed_rad_s,
        d.mean_gear_contact_moment_nmm / 1000.0,
        d.peak_contact_pressure_mpa
    );
    s.push_str("| time, s | pinion roll, deg | pinion speed, rad/s | peak pressure, MPa | loaded TE, urad | gear contact moment / load, N*m | pinion torque, N*m |\n|---|---|---|---|---|---|---|\n");
    for x in &d.samples {
        let _ = writeln!(
            s,
            "| {:.4e} | {:.4} | {:.3} | {:.1} | {:.2} | {:.2} / {:.2} | {:.2} |",
            x.time_s,
            x.pinion_roll_deg,
            x.pinion_speed_rad_s,
            x.peak_pressure_mpa,
            x.loaded_te_urad,
            x.gear_contact_moment_nmm / 1000.0,
            x.gear_load_nmm / 1000.0,
            x.pinion_torque_nmm / 1000.0
        );
    }
    s
}

/// Seed 000 reports about 450 MPa where Hertz gives three times that: a
/// contact pressure taken as a nodal force over a nodal area (its C3D8R
/// mesh) averages the Hertz strip over one element width h
/// ([`crate::fe::post::strip_average`]). The table puts numbers on it for this
/// run's strip, and the width at which the average falls to 450 MPa.
pub fn averaged_md(p0: f64, b: f64) -> String {
    use crate::fe::post::strip_average;
    let mut s = String::from(
        "\n## Element-averaged pressure (seed 000's 450 MPa)\n\n\
         A mesh whose contact pressure is a nodal force over a nodal area of width h \
         across the strip reports the Hertz pressure averaged over h: \
         p_h = p0 [a sqrt(1 - a^2/b^2) + b asin(a/b)] / h with a = min(h/2, b) \
         (Johnson 1985, eq. 4.43), = w / h once h >= 2b.\n\n",
    );
    let _ = writeln!(s, "Hertz at mid-face here: p0 {p0:.1} MPa, b {b:.4} mm.\n");
    s.push_str("| element width h, mm | h / b | p_h, MPa | p_h / p0 |\n|---|---|---|---|\n");
    let mut widths = vec![b / 3.0, b, 2.0 * b];
    widths.extend([0.25, 0.5, 0.75, 1.0].iter().filter(|&&h| h > 2.0 * b));
    for h in widths {
        let ph = strip_average(p0, b, h);
        let _ = writeln!(s, "| {h:.4} | {:.2} | {ph:.1} | {:.3} |", h / b, ph / p0);
    }
    const SEED000_MPA: f64 = 450.0;
    let w = std::f64::consts::FRAC_PI_2 * p0 * b;
    if SEED000_MPA < p0 {
        // p_h is decreasing in h: w / h where that gives h >= 2b, else
        // bisection on [0, 2b].
        let h = if w / (2.0 * b) >= SEED000_MPA {
            w / SEED000_MPA
        } else {
            let (mut lo, mut hi) = (0.0, 2.0 * b);
            for _ in 0..100 {
                let m = 0.5 * (lo + hi);
                if strip_average(p0, b, m) > SEED000_MPA {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        };
        let _ = writeln!(
            s,
            "\nThe average falls to seed 000's {SEED000_MPA:.0} MPa at h = {h:.3} mm ({:.1} b): \
             an element about that wide across the contact reports it from this very strip. \
             (Seed 000 does not state its element size; p0 here puts the whole load on one \
             pair, and two pairs sharing it equally lower p0 and w by sqrt 2 and 2.)",
            h / b
        );
    }
    s
}

fn summary_text(r: &FeReport) -> String {
    format!(
        "{}: FE peak contact pressure {:.1} MPa (Hertz p0 {:.1}, ISO sigma_H0 {:.1}), root stress {:.1} MPa, mesh stiffness {:.2} N/(mm um) (ISO c' {:.2})\n",
        r.name,
        r.peak_contact_pressure_mpa,
        r.analytic.hertz_p0_mpa,
        r.analytic.iso_sigma_h0_mpa,
        r.max_root_stress_mpa,
        r.mesh_stiffness_n_mm_um,
        r.analytic.iso_single_stiffness_n_mm_um
    )
}

/// The first position's model as VTK XML unstructured grid (quadratic
/// hexahedra, VTK cell type 25, whose node order matches C3D20 for nodes
/// 1-16 and puts 17-20 as C3D20's 17-20: VTK File Formats, VTK 9), with
/// point data CPRESS (MPa) and U (mm).
pub fn vtu(m: &PairModel, f: &frd::Frd) -> String {
    let mesh = &m.deck.mesh;
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>");
    let _ = writeln!(
        s,
        "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        mesh.nodes.len(),
        mesh.elements.len()
    );
    s.push_str("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for p in &mesh.nodes {
        let _ = writeln!(s, "{:.6} {:.6} {:.6}", p[0], p[1], p[2]);
    }
    s.push_str("</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for e in &mesh.elements {
        let ids: Vec<String> = e.iter().map(|n| n.to_string()).collect();
        let _ = writeln!(s, "{}", ids.join(" "));
    }
    s.push_str("</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for i in 0..mesh.elements.len() {
        let _ = writeln!(s, "{}", 20 * (i + 1));
    }
    s.push_str("</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for _ in &mesh.elements {
        s.push_str("25\n");
    }
    s.push_str("</DataArray></Cells>\n<PointData>\n<DataArray type=\"Float64\" Name=\"CPRESS\" format=\"ascii\">\n");
    let c = f.last("CONTACT", 1);
    let k = c.and_then(|b| b.component("CPRESS"));
    for i in 0..mesh.nodes.len() {
        let v = match (c, k) {
            (Some(b), Some(k)) => b.values.get(&i).map(|v| v[k]).unwrap_or(0.0),
            _ => 0.0,
        };
        let _ = writeln!(s, "{v:.6}");
    }
    s.push_str("</DataArray>\n<DataArray type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    let d = f.last("DISP", 1);
    for i in 0..mesh.nodes.len() {
        let v = d
            .and_then(|b| b.values.get(&i))
            .map(|v| [v[0], v[1], v[2]])
            .unwrap_or([0.0; 3]);
        let _ = writeln!(s, "{:.9e} {:.9e} {:.9e}", v[0], v[1], v[2]);
    }
    s.push_str("</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    s
}

#[cfg(test)]
mod tests {
    /// Seed 000's pair at 100 N*m (`bevelforge stress
    /// templates/seed000_miter_stress.toml`: Fn 4033.67 N on b = 12 mm, p0
    /// 1377.71 MPa): w = 336.14 N/mm, b_H = 2 w / (pi p0) = 0.1553 mm, and
    /// the element average w / h falls to 450 MPa at h = 336.14 / 450 =
    /// 0.747 mm, by hand. With p0 = 500 MPa and b = 0.1 mm (w = 78.54 N/mm,
    /// w / 2b = 392.7 MPa < 450) the width lies below 2b: at h = b/2 ... 2b
    /// the closed form brackets it, between 0.1 and 0.2 mm.
    #[test]
    fn seed000_element_width_for_450_mpa() {
        let (p0, w) = (1377.71, 4033.67 / 12.0);
        let b = 2.0 * w / (std::f64::consts::PI * p0);
        let md = super::averaged_md(p0, b);
        assert!(md.contains("at h = 0.747 mm"), "{md}");
        let md = super::averaged_md(500.0, 0.1);
        let h: f64 = md
            .split("at h = ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|v| v.parse().ok())
            .unwrap();
        assert!(h > 0.1 && h < 0.2, "{h}");
        let p = crate::fe::post::strip_average(500.0, 0.1, h);
        assert!((p - 450.0).abs() < 0.5, "{p}");
    }
}
