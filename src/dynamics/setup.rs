//! The lumped model of a generated pair: masses and inertias from the exact
//! solids (`mass`), arms and line of action from the design, the mesh
//! stiffness over a mesh period from the pairs in contact that the unloaded
//! tooth contact analysis finds on the real teeth (`kinematics::run`), the
//! transmission-error excitation from the same run, and the drives parsed
//! from `[simulation]`.

use super::lumped::{MeshTable, Pair};
use super::stiffness::{iso_stiffness, IsoStiffness};
use crate::design::stated::{design_spec, Trust};
use crate::design::PairDesign;
use crate::kinematics::{CheckOptions, Mounting};
use crate::mass::mass_properties;
use crate::model::pair_models;
use crate::simcore::drives::{drives, Drives};
use crate::spec::{MeshStiffness, PairSpec, SpecError};
use crate::stress::materials::member_densities;
use serde::Serialize;

/// Roll positions sampled over one mesh period.
pub const MESH_SAMPLES: usize = 240;

/// Where the numbers of the model came from, for the summary.
#[derive(Debug, Clone, Serialize)]
pub struct SetupInfo {
    /// Densities the masses were taken at (each member's material), kg/m^3.
    pub density_kg_m3: [f64; 2],
    /// Masses, kg.
    pub mass_kg: [f64; 2],
    /// Moments of inertia about the own axes, kg mm^2.
    pub inertia_kg_mm2: [f64; 2],
    /// Mean base radii rm cos a (the mesh-force arms), mm.
    pub mean_base_radius_mm: [f64; 2],
    /// Unit line of action in the pair frame.
    pub line_of_action: [f64; 3],
    /// Torsional equivalent mass J1 J2 / (J1 l2^2 + J2 l1^2), kg.
    pub equivalent_mass_kg: f64,
    /// Mean pairs in contact over a mesh period on the real teeth.
    pub contact_ratio_measured: f64,
    /// ISO 10300-1 virtual contact ratio of the design.
    pub contact_ratio_virtual: f64,
    /// `iso-6336-1-method-b`, `given` or `fe-table` (simulation.mesh_stiffness).
    pub stiffness_source: &'static str,
    /// ISO numbers (also when a stiffness is given, for comparison).
    pub iso: IsoStiffness,
    /// Stiffness of one tooth pair, N/um (with an FE table: its mean over
    /// the measured pairs in contact, for comparison only).
    pub pair_stiffness_n_per_um: f64,
    /// Mean mesh stiffness over a period, N/um.
    pub mean_mesh_stiffness_n_per_um: f64,
    /// Mesh damping coefficient, N s/mm.
    pub mesh_damping_n_s_per_mm: f64,
    /// Normal backlash on the line of action at the mean point, um.
    pub normal_backlash_um: f64,
    /// Peak-to-peak transmission-error excitation, um along the line of action.
    pub excitation_peak_to_peak_um: f64,
    /// Undamped natural frequencies at the mean stiffness, Hz (a speed-driven member's rotation held).
    pub natural_frequencies_hz: Vec<f64>,
    /// sqrt(k_mean / m_e) / 2 pi, Hz: the torsional mode on rigid bearings.
    pub torsional_frequency_hz: f64,
}

/// A ready model.
pub struct LumpedSetup {
    /// The physical model.
    pub pair: Pair,
    /// The drives.
    pub drives: Drives,
    /// Where its numbers came from.
    pub info: SetupInfo,
    /// The design.
    pub design: PairDesign,
}

/// Why the lumped model cannot be set up: a parameter out of range or inconsistent, a pair that
/// cannot be designed, or a tooth that cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    /// A parameter (or option) is out of range or contradicts another.
    #[error("{0}")]
    Spec(#[from] crate::spec::SpecError),
    /// The pair cannot be designed from these parameters.
    #[error("{0}")]
    Design(#[from] crate::design::DesignError),
    /// The tooth or blank cannot be built.
    #[error("{0}")]
    Model(#[from] crate::model::ModelError),
}

/// Builds the model of `spec`.
pub fn setup(spec: &PairSpec, trust: Trust) -> Result<LumpedSetup, SetupError> {
    let sim = &spec.simulation;
    let drives = drives(sim)?;
    let design = design_spec(spec, trust)?;
    let models = pair_models(&design, spec)?;
    let density = member_densities(spec);
    let mass = [0, 1].map(|i| mass_properties(&models[i], density[i]));
    // Inertia about the own axis: about the centroid plus m (cx^2 + cy^2), kg mm^2.
    let inertia_mm = [0, 1].map(|i| {
        let m = &mass[i];
        m.inertia[2][2] + m.mass * (m.centroid[0].powi(2) + m.centroid[1].powi(2))
    });
    let alpha = design.pressure_angle;
    let arm_mm = [
        design.pinion.mean_pitch_diameter,
        design.gear.mean_pitch_diameter,
    ]
    .map(|d| d / 2.0 * alpha.cos());
    let d1 = design.pinion.pitch_angle;
    // n = cos a y + sin a h, h = (cos d1, 0, -sin d1) (see lumped.rs).
    let normal = [alpha.sin() * d1.cos(), alpha.cos(), -alpha.sin() * d1.sin()];

    // One mesh period of the unloaded mesh on the real teeth.
    let period = std::f64::consts::TAU / design.pinion.teeth as f64;
    let opts = CheckOptions {
        step: period / MESH_SAMPLES as f64,
        range: period,
        rows: 5,
    };
    let report = crate::kinematics::run(&design, &models, Mounting::default(), opts);
    let counts: Vec<f64> = report
        .steps
        .iter()
        .map(|s| s.pairs_in_contact.len() as f64)
        .collect();
    let contact_ratio = counts.iter().sum::<f64>() / counts.len().max(1) as f64;
    let te_mean = report.summary.transmission_error_mean;
    let arm = arm_mm.map(|l| l * 1e-3);
    let error: Vec<f64> = report
        .steps
        .iter()
        .map(|s| (s.transmission_error - te_mean) * arm[1])
        .collect();

    let iso = iso_stiffness(&design, contact_ratio.max(1.0));
    let sample_roll = |i: usize| period * i as f64 / counts.len() as f64;
    // The ISO mean mesh stiffness c_ga b spread over the measured pairs in
    // contact, so that the period's mean is ISO's mean; or the given pair
    // stiffness times the pairs in contact; or the FE mesh stiffness (the
    // whole mesh, every pair in it) interpolated periodically at each
    // sample's roll (`FeStiffnessTable::at`; the FE roll origin is the same
    // nominal pair's, `jobs::fe`).
    let (source, k_pair, stiffness): (_, f64, Vec<f64>) = match &sim.mesh_stiffness {
        Some(MeshStiffness::Given(k)) => {
            let k_pair = k * 1e3;
            ("given", k_pair, counts.iter().map(|c| c * k_pair).collect())
        }
        Some(MeshStiffness::Fe { table: Some(t), .. }) => {
            let k: Vec<f64> = (0..counts.len())
                .map(|i| t.at(sample_roll(i), period) * 1e3)
                .collect();
            let mean = k.iter().sum::<f64>() / k.len().max(1) as f64;
            ("fe-table", mean / contact_ratio.max(1.0), k)
        }
        Some(MeshStiffness::Fe { path, table: None }) => {
            return Err(SpecError::Inconsistent {
                keys: "simulation.mesh_stiffness".into(),
                message: format!(
                    "\"fe:{path}\": this command does not read FE stiffness tables; `bevelforge simulate` and `sweep` do"
                ),
            }
            .into())
        }
        None => {
            let k_pair = iso.mesh * design.face_width * 1e6 / contact_ratio.max(1.0);
            (
                "iso-6336-1-method-b",
                k_pair,
                counts.iter().map(|c| c * k_pair).collect(),
            )
        }
    };
    let mesh = MeshTable {
        period,
        stiffness,
        error,
    };
    let [j1, j2] = inertia_mm.map(|j| j * 1e-6);
    let me = j1 * j2 / (j1 * arm[1] * arm[1] + j2 * arm[0] * arm[0]);
    let k_mean = mesh.mean_stiffness();
    let mesh_damping = 2.0 * sim.mesh_damping_ratio * (k_mean * me).sqrt();
    // Normal backlash at the mean point: jt cos a Rm / Re (the circumferential
    // allowance at the outer pitch circle, on the mean base circle).
    let backlash = spec.pair.backlash * alpha.cos() * design.mean_cone_distance
        / design.outer_cone_distance
        * 1e-3;
    let shaft = design.shaft_angle;
    let bk = sim.bearing_stiffness.map(|k| k * 1e3);
    let bc = sim.bearing_damping.map(|c| c * 1e3);
    let pair = Pair {
        mass: [mass[0].mass, mass[1].mass],
        inertia: [j1, j2],
        arm,
        normal,
        bearing_k: [0, 1].map(|i| Pair::bearing_matrix(shaft, i, bk)),
        bearing_c: [0, 1].map(|i| Pair::bearing_matrix(shaft, i, bc)),
        mesh,
        mesh_damping,
        backlash,
        pinion_teeth: design.pinion.teeth,
    };
    let (lo, hi) = pair
        .mesh
        .error
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &e| {
            (a.min(e), b.max(e))
        });
    let info = SetupInfo {
        density_kg_m3: density.map(|d| d * 1e9),
        mass_kg: pair.mass,
        inertia_kg_mm2: inertia_mm,
        mean_base_radius_mm: arm_mm,
        line_of_action: normal,
        equivalent_mass_kg: me,
        contact_ratio_measured: contact_ratio,
        contact_ratio_virtual: design.virtual_contact_ratio,
        stiffness_source: source,
        iso,
        pair_stiffness_n_per_um: k_pair * 1e-6,
        mean_mesh_stiffness_n_per_um: k_mean * 1e-6,
        mesh_damping_n_s_per_mm: mesh_damping * 1e-3,
        normal_backlash_um: backlash * 1e6,
        excitation_peak_to_peak_um: (hi - lo).max(0.0) * 1e6,
        natural_frequencies_hz: pair.natural_frequencies(k_mean, drives.held()),
        torsional_frequency_hz: (k_mean / me).sqrt() / std::f64::consts::TAU,
    };
    Ok(LumpedSetup {
        pair,
        drives,
        info,
        design,
    })
}
