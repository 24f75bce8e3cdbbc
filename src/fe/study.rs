//! An FE run set up: the request and its checks, the pair rated and
//! designed, the settings of every position's model, the roll positions,
//! LTCA at the same positions for the comparison, and the run's report
//! assembled from the positions' results. Everything but running the
//! solver, which the job layer does (`jobs::fe`). Pure: typed inputs in,
//! typed results out. Units: mm, N, N*mm, MPa, rad.

use super::convergence::richardson;
use super::dynamic::{DynamicSettings, MemberInertia};
use super::gear::Level;
use super::pair::{pair_model, PairModel, PairSettings};
use super::report::{Analytic, DynamicReport, FeReport, RootStudy, RootSummary};
use super::results::{FePositionResult, RootStress};
use crate::design::stated::{design_spec, Trust};
use crate::design::PairDesign;
use crate::kinematics::Mounting;
use crate::model::{pair_models, GearModel};
use crate::spec::{PairSpec, SpecError};
use crate::stress::hertz::LineContact;
use crate::stress::StressReport;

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
    /// Elements up each fillet as a multiple of the level's count
    /// (`--fillet-refine`), 1 to 4.
    pub fillet_refine: usize,
    /// Also solve the first position at 2 and 4 times the fillet's
    /// elements and extrapolate the root stress (`--root-study`).
    pub root_study: bool,
}

/// The fillet refinements of the root stress study, times the run's own.
pub const ROOT_STUDY_REFINEMENTS: [usize; 3] = [1, 2, 4];

/// Increments of the transient's smooth start (speed and load from 0 to
/// full), each one roll-position interval long.
pub const RAMP_INCREMENTS: usize = 2;

/// Most roll intervals per mesh cycle with `--dynamic`, where K only sets
/// the transient's output increment (one K-th of a mesh cycle at the
/// file's speed).
pub const MAX_DYNAMIC_POSITIONS: usize = 10_000;

/// Why an FE study cannot be set up: a bad option or parameter, a pair
/// that cannot be designed, or a tooth that cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// An option or parameter is out of range or contradicts another.
    #[error("{0}")]
    Spec(#[from] SpecError),
    /// The pair cannot be designed from these parameters.
    #[error("{0}")]
    Design(#[from] crate::design::DesignError),
    /// The tooth or blank cannot be built.
    #[error("{0}")]
    Model(#[from] crate::model::ModelError),
}

impl From<crate::stress::StressError> for StudyError {
    fn from(e: crate::stress::StressError) -> StudyError {
        use crate::stress::StressError as S;
        match e {
            S::Spec(e) => StudyError::Spec(e),
            S::Design(e) => StudyError::Design(e),
            S::Model(e) => StudyError::Model(e),
        }
    }
}

/// Parses `--mesh`.
pub fn parse_level(s: &str) -> Result<Level, SpecError> {
    match s {
        "coarse" => Ok(Level::Coarse),
        "medium" => Ok(Level::Medium),
        "fine" => Ok(Level::Fine),
        _ => Err(SpecError::out_of_range(
            "--mesh",
            s,
            "coarse, medium or fine",
        )),
    }
}

/// The work budget in elements solved (positions x the elements of one
/// position's model); past it the run is refused. Checked twice: from the
/// plain teeth's counts before anything is built, then exactly on the
/// first position's mesh (its contact bands depend on the load) before
/// ccx runs. One ccx solve of 5 k elements takes about 3 minutes on 2
/// cores (README, FE), so the budget is some hours of solving.
pub const ELEMENT_BUDGET: usize = 200_000;

/// Refuses a request outside its ranges or over the work budget, before
/// anything is built (the field, its value and what is allowed).
pub fn validate(r: &FeRequest) -> Result<(), SpecError> {
    // Static positions are solved one by one (at most 24); with --dynamic
    // only the first is, and K sets the transient's output increment.
    if r.dynamic {
        if !(1..=MAX_DYNAMIC_POSITIONS).contains(&r.positions) {
            return Err(SpecError::out_of_range(
                "--positions",
                r.positions.to_string(),
                &format!("1 to {MAX_DYNAMIC_POSITIONS} with --dynamic"),
            ));
        }
    } else if !(1..=24).contains(&r.positions) {
        return Err(SpecError::out_of_range(
            "--positions",
            r.positions.to_string(),
            "1 to 24",
        ));
    }
    if let Some(roll) = r.roll_deg {
        if !(roll.is_finite() && roll.abs() <= 360.0) {
            return Err(SpecError::out_of_range(
                "--roll",
                crate::spec::clip_number(roll),
                "a pinion roll of -360 to 360 degrees",
            ));
        }
    }
    if !(1..=4).contains(&r.fillet_refine) {
        return Err(SpecError::out_of_range(
            "--fillet-refine",
            r.fillet_refine.to_string(),
            "1 to 4",
        ));
    }
    if r.root_study && r.dynamic {
        return Err(SpecError::out_of_range(
            "--root-study",
            "with --dynamic",
            "a static run only",
        ));
    }
    if !(1..=7).contains(&r.teeth) {
        return Err(SpecError::out_of_range(
            "--teeth",
            r.teeth.to_string(),
            "1 to 7",
        ));
    }
    r.mounting.check_errors()?;
    if let Some(mu) = r.friction {
        if !(0.0..=0.5).contains(&mu) {
            return Err(SpecError::out_of_range(
                "--friction",
                crate::spec::clip_number(mu),
                "0 to 0.5",
            ));
        }
    }
    if let Some(n) = r.dynamic_increments {
        if !r.dynamic {
            return Err(SpecError::out_of_range(
                "--dynamic-increments",
                n.to_string(),
                "only with --dynamic",
            ));
        }
        if !(1..=240).contains(&n) {
            return Err(SpecError::out_of_range(
                "--dynamic-increments",
                n.to_string(),
                "1 to 240",
            ));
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
            return Err(SpecError::out_of_range(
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
        return Err(SpecError::out_of_range(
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

/// A run set up: what each position's model and the report need.
pub struct FeStudy {
    /// The request.
    pub req: FeRequest,
    /// The pair's name.
    pub name: String,
    /// The ISO 10300 / AGMA rating of the file's `[load]`.
    pub rating: StressReport,
    /// The pair's numbers.
    pub design: PairDesign,
    /// Pinion and gear models.
    pub models: [GearModel; 2],
    /// Settings of every position's model.
    pub settings: PairSettings,
    /// The nominal Hertz contact at mid-face (sizes the penalty and bands).
    pub hertz: LineContact,
    /// Coulomb friction, 1.
    pub friction: f64,
    /// Pinion rolls solved statically, rad.
    pub rolls: Vec<f64>,
    /// LTCA's peak pressure (MPa) and loaded TE (rad, gear) at the rolls.
    pub ltca: Vec<(f64, f64)>,
}

impl FeStudy {
    /// Checks the request (exit 2 on a bad one, before any computation),
    /// rates and designs the pair and sets up every position.
    pub fn new(spec: &PairSpec, trust: Trust, req: &FeRequest) -> Result<Self, StudyError> {
        validate(req)?;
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
        let hz = super::pair::nominal_contact(&design, t1, e_star);
        let settings = PairSettings {
            teeth: req.teeth,
            density: {
                let d = super::gear::for_crowning(
                    req.level.density(),
                    spec.pinion.crowning > 0.0 || spec.gear.crowning > 0.0,
                );
                super::gear::Density {
                    fillet: d.fillet * req.fillet_refine,
                    ..d
                }
            },
            torque_pinion_nmm: t1,
            // Each member its own material (E* above combines them).
            materials: [0, 1].map(|i| super::inp::Elastic {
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
        let ltca = rolls
            .iter()
            .map(|&phi| {
                let r = setup.at(phi);
                (r.max_pressure_mpa, r.loaded_te_rad)
            })
            .collect();
        Ok(FeStudy {
            req: *req,
            name: spec.name.clone(),
            rating,
            design,
            models,
            settings,
            hertz: hz,
            friction: mu,
            rolls,
            ltca,
        })
    }

    /// Pinion torque, N*mm.
    pub fn torque_pinion_nmm(&self) -> f64 {
        self.settings.torque_pinion_nmm
    }

    /// The model of the pair at pinion roll `phi`, rad.
    pub fn model_at(&self, phi: f64) -> PairModel {
        pair_model(&self.design, &self.models, &self.settings, phi)
    }

    /// The model at pinion roll `phi` with `factor` times this run's
    /// elements up each fillet (the root stress study).
    pub fn model_refined(&self, phi: f64, factor: usize) -> PairModel {
        let mut s = self.settings;
        s.density.fillet *= factor;
        pair_model(&self.design, &self.models, &s, phi)
    }

    /// Solves of one position's model in this run: the positions, or the
    /// transient's increments and its static start; the root study's two
    /// finer solves count as 2 and 4 (their fillets' elements grow, the
    /// rest does not: an upper bound).
    pub fn solves(&self) -> usize {
        if self.req.dynamic {
            RAMP_INCREMENTS + self.req.dynamic_increments.unwrap_or(self.req.positions) + 1
        } else {
            self.rolls.len() + if self.req.root_study { 6 } else { 0 }
        }
    }

    /// The exact budget check on the first position's mesh (its contact
    /// bands depend on the load), before the solver runs.
    pub fn check_budget(&self, first: &PairModel) -> Result<(), SpecError> {
        let per_position = first.deck.mesh.elements.len();
        let solves = self.solves();
        if per_position * solves > ELEMENT_BUDGET {
            return Err(SpecError::out_of_range(
                if self.req.dynamic {
                    "--dynamic"
                } else {
                    "--positions x --teeth x --mesh"
                },
                format!(
                    "{solves} solves x {per_position} elements ({} teeth, {} mesh, with the contact bands) = {} elements",
                    self.req.teeth,
                    self.req.level.name(),
                    per_position * solves
                ),
                &format!("at most {ELEMENT_BUDGET} elements solved in one run"),
            ));
        }
        Ok(())
    }

    /// The transient's settings (`--dynamic`).
    pub fn dynamic_settings(&self) -> DynamicSettings {
        let req = &self.req;
        let (p, g) = (&self.design.pinion, &self.design.gear);
        let mats = &self.rating.materials;
        let t1 = self.torque_pinion_nmm();
        let pitch = self.models[0].tooth.pitch();
        let incs = req.dynamic_increments.unwrap_or(req.positions);
        let omega = self.rating.load.speed_pinion_rpm * std::f64::consts::PI / 30.0;
        DynamicSettings {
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
                let mp =
                    crate::mass::mass_properties(&self.models[i], mats[i].density_kg_m3 * 1e-9);
                MemberInertia {
                    mass_t: mp.mass * 1e-3,
                    inertia_t_mm2: mp.inertia[2][2] * 1e-3,
                    centroid_mm: mp.centroid[2],
                }
            }),
        }
    }

    /// The run's report from the positions' results (in roll order), the
    /// first position's model, the transient's report and the root
    /// study's finer solves of the first position (2 and 4 times the
    /// fillet's elements).
    pub fn report(
        &self,
        model0: &PairModel,
        results: Vec<FePositionResult>,
        dynamic: Option<DynamicReport>,
        finer: Option<[[RootStress; 2]; 2]>,
    ) -> FeReport {
        let design = &self.design;
        let (p, g) = (&design.pinion, &design.gear);
        let n = results.len().max(1) as f64;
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
        let e_star = self.settings.e_star_mpa;
        let b = self.hertz.half_width_mm;
        let iso_f0 = self.rating.iso10300.sigma_f0_mpa;
        let agma_st = self.rating.agma2003.bending_stress_mpa;
        let position = [0, 1].map(|i| {
            (0..results.len())
                .max_by(|&a, &b| {
                    results[a].root[i]
                        .mid_face_mpa
                        .total_cmp(&results[b].root[i].mid_face_mpa)
                })
                .unwrap_or(0)
        });
        let members = [0, 1].map(|i| results[position[i]].root[i]);
        let root_stress = RootSummary {
            which: "maximum principal stress at the fillet surface nodes, tensile side (the loaded flank's fillet); mid-face is the t = 0.5 section (ISO 10300's virtual gear section), toe and heel the end thirds; the 30-degree tangent point is ISO 6336-3's critical section; the rigid rim surface and the reference nodes are not searched",
            position,
            members,
            fillet_elements: self.settings.density.fillet,
            over_iso_sigma_f0: [0, 1].map(|i| members[i].mid_face_mpa / iso_f0[i]),
            over_agma_st: [0, 1].map(|i| agma_st[i].map(|st| members[i].mid_face_mpa / st)),
        };
        let root_study = finer.map(|f| {
            let first = &results[0].root;
            let mid_face_mpa = [0, 1].map(|i| {
                [
                    first[i].mid_face_mpa,
                    f[0][i].mid_face_mpa,
                    f[1][i].mid_face_mpa,
                ]
            });
            let n = ROOT_STUDY_REFINEMENTS.map(|k| k * self.settings.density.fillet);
            // Element size up the fillet ~ 1 / count; fine first.
            let h = [1.0 / n[2] as f64, 1.0 / n[1] as f64, 1.0 / n[0] as f64];
            RootStudy {
                fillet_elements: n,
                mid_face_mpa,
                richardson: [0, 1].map(|i| {
                    let v = mid_face_mpa[i];
                    richardson([v[2], v[1], v[0]], h)
                }),
            }
        });
        let root_stress_gci = root_study.as_ref().map(|st| {
            st.richardson
                .map(|r| r.filter(|x| x.monotone).map(|x| x.gci_fine))
        });
        FeReport {
            root_stress,
            root_stress_gci,
            root_study,
            name: self.name.clone(),
            mesh: self.req.level,
            elements: model0.deck.mesh.elements.len(),
            nodes: model0.deck.mesh.nodes.len(),
            teeth: self.req.teeth,
            torque_pinion_nmm: self.torque_pinion_nmm(),
            penalty_n_per_mm3: super::pair::penalty(e_star, b),
            friction: self.friction,
            stick_slope_n_per_mm3: super::inp::stick_slope(super::pair::penalty(e_star, b)),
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
                hertz_p0_mpa: self.hertz.peak_pressure_mpa,
                hertz_half_width_mm: b,
                iso_sigma_h0_mpa: self.rating.iso10300.sigma_h0_mpa,
                iso_sigma_f0_mpa: self.rating.iso10300.sigma_f0_mpa,
                ltca_peak_mpa: self.ltca.iter().map(|l| l.0).collect(),
                ltca_loaded_te_rad: self.ltca.iter().map(|l| l.1).collect(),
                iso_single_stiffness_n_mm_um: crate::ltca::compliance::iso_single_stiffness(
                    [p.virtual_teeth, g.virtual_teeth],
                    x,
                    hfp,
                    design.pressure_angle,
                ),
                agma_st_mpa: agma_st,
            },
            dynamic,
        }
    }
}
