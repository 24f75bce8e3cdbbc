//! Setting up the multibody model and its equations of motion: the ODE in
//! (th1, th2, w1, w2) and, with compliant bearings, the two centres'
//! translations (the state layout of `bearings`); the drives as the lumped
//! model has them (`simcore::drives::Drives`: a speed-driven member
//! follows its expression exactly, `input_speed` or `output_speed`, and its
//! torque is an output; a torque-driven pinion gets `input_torque`, or
//! without it `load_torque` z1/z2; a torque-loaded gear `load_torque`):
//!
//!   J1 w1' = T1 + Q1,   J2 w2' = Q2 - T_load,
//!   m_i u_i'' = f_i - K u_i - C u_i'     (compliant bearings)
//!
//! with Q the contact's generalised torques (normal and friction) and f_i
//! its force on member i (on the gear the pinion's push, on the pinion the
//! opposite). A prescribed rotation's equation gives its torque instead:
//! T1 = J1 w1' - Q1, T_load = Q2 - J2 w2'. The contact table is built on the mesh in the given mounting
//! (V, H, G, J of `kinematics::mounting`). Running it is `run`.

use super::bearings::{BearingInfo, Bearings, MultibodyState, STATE_LEN, U, V};
use super::bodies::Bodies;
use super::contact::StiffnessScale;
use super::contact::{Contact, ContactState, ContactTable, Motion};
use super::fe_stiffness::FeStiffnessInfo;
use super::forces::{hertz_stiffness, ForceLaw};
use super::friction::Friction;
use crate::design::stated::{design_spec, Trust};
use crate::geom::V3;
use crate::kinematics::{Mounting, TcaMesh};
use crate::model::pair_models;
use crate::simcore::drives::{max_abs, rate, Drives};
use crate::simcore::ode::Method;
use crate::spec::{
    BearingsKind, ContactLawKind, IntegratorKind, MeshStiffness, PairSpec, SpecError,
};
use crate::stress::hertz::{contact_modulus, flank_radius};
use serde::Serialize;
use std::f64::consts::TAU;

/// The mounting errors the model was built with, for the summary.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct MountingInfo {
    /// Shaft offset V (pinion axis along +Y), mm.
    pub offset_mm: f64,
    /// Pinion axial shift H (+: away from the crossing point), mm.
    pub pinion_axial_mm: f64,
    /// Gear axial shift G (+: away from the crossing point), mm.
    pub gear_axial_mm: f64,
    /// Shaft angle error J, deg.
    pub shaft_angle_error_deg: f64,
}

impl From<&Mounting> for MountingInfo {
    fn from(m: &Mounting) -> MountingInfo {
        MountingInfo {
            offset_mm: m.offset,
            pinion_axial_mm: m.pinion_axial,
            gear_axial_mm: m.gear_axial,
            shaft_angle_error_deg: m.shaft_angle_error.to_degrees(),
        }
    }
}

/// Where the model's numbers came from, for the summary.
#[derive(Debug, Clone, Serialize)]
pub struct ModelInfo {
    /// The bodies.
    pub bodies: Bodies,
    /// `rigid` or `compliant`.
    pub bearings: BearingsKind,
    /// The bearings' constants and frequencies (compliant only).
    pub bearing: Option<BearingInfo>,
    /// Mounting errors (all zero: the nominal mounting).
    pub mounting: MountingInfo,
    /// The whole tooth pair's force law (N, mm, s), before the split over slices.
    pub force_law: ForceLaw,
    /// `given` or `hertz` (4/3 E* sqrt(R)).
    pub stiffness_source: &'static str,
    /// Contact modulus E*, MPa.
    pub contact_modulus_mpa: f64,
    /// Relative radius of curvature of the flanks at the mean pitch point, mm.
    pub relative_radius_mm: f64,
    /// Friction.
    pub friction: Friction,
    /// Slices per flank.
    pub slices: usize,
    /// Lengthwise fraction of each slice (0 toe, 1 heel).
    pub slice_fractions: Vec<f64>,
    /// Table nodes over the roll window.
    pub table_nodes: usize,
    /// Half-width of the tabulated window, pinion pitches.
    pub window_pitches: f64,
    /// Smallest normal backlash over one pinion pitch at the mean point, um
    /// (the gear's free rotation between drive and coast contact, in the
    /// mounting given, times the mean base-cone radius Rm sin db2).
    pub normal_backlash_um: f64,
    /// The FE mesh stiffness table's fit (`simulation.mesh_stiffness =
    /// "fe:PATH"`, `fe_stiffness`); absent without one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fe_stiffness: Option<FeStiffnessInfo>,
    /// Linearised contact frequency at the largest mesh load
    /// (`Drives::mesh_gear_torque`; torsional, pinion held, rigid joints), Hz.
    pub contact_frequency_hz: f64,
}

/// A ready model.
pub struct MultibodyModel {
    /// Inertias, kg m^2.
    pub inertia: [f64; 2],
    /// Masses, kg.
    pub mass: [f64; 2],
    /// The contact table.
    pub table: ContactTable,
    /// One slice's law per row.
    pub laws: Vec<ForceLaw>,
    /// Factor on the springs against pinion roll from an FE mesh stiffness
    /// table (`fe_stiffness`); `None`: the laws as they are.
    pub stiffness_scale: Option<StiffnessScale>,
    /// The gear's mean base radius rm2 cos a (the mesh-force arm the FE
    /// and lumped stiffness refer to), m.
    pub mesh_arm: f64,
    /// Friction.
    pub friction: Friction,
    /// Gear axis, pair frame.
    pub gear_axis: V3,
    /// A point of the pinion axis, pair frame, m.
    pub pinion_axis_point: V3,
    /// Compliant bearings; `None`: rigid joints.
    pub bearings: Option<Bearings>,
    /// Drives.
    pub drives: Drives,
    /// For the summary.
    pub info: ModelInfo,
    /// Rate at which the contact damping alone brings the gear's speed to
    /// the pinion's at the largest torque, 1/s: c / J of the linearised
    /// torque-speed slope (a real eigenvalue; the explicit step must stay
    /// below 3.3 over it as below 3.3 over the contact frequency).
    pub damping_rate: f64,
}

/// Why the multibody model cannot be set up: a parameter out of range or inconsistent, a pair that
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

/// Builds the model of `spec` in the nominal mounting.
pub fn setup(spec: &PairSpec, trust: Trust) -> Result<MultibodyModel, SetupError> {
    setup_mounted(spec, trust, &Mounting::default())
}

/// Builds the model of `spec` in `mounting` (V, H, G, J; the phase is not
/// used: the run starts from the static equilibrium, whatever the gear's turn).
pub fn setup_mounted(
    spec: &PairSpec,
    trust: Trust,
    mounting: &Mounting,
) -> Result<MultibodyModel, SetupError> {
    let sim = &spec.simulation;
    let drives = crate::simcore::drives::drives(sim)?;
    if sim.contact_slices.fract() != 0.0 {
        return Err(SpecError::out_of_range(
            "simulation.contact_slices",
            sim.contact_slices.to_string(),
            "a whole number from 2 to 41",
        )
        .into());
    }
    if sim.friction_transition_velocity <= sim.stiction_velocity {
        return Err(SpecError::Inconsistent {
            keys: "simulation.stiction_velocity, simulation.friction_transition_velocity".into(),
            message: format!(
                "the transition velocity ({} mm/s) must be above the stiction velocity ({} mm/s)",
                sim.friction_transition_velocity, sim.stiction_velocity
            ),
        }
        .into());
    }
    let mounting = Mounting {
        phase: 0.0,
        ..*mounting
    };
    let design = design_spec(spec, trust)?;
    let models = pair_models(&design, spec)?;
    let bodies = Bodies::new(
        &design,
        &models,
        crate::stress::materials::member_densities(spec),
        &mounting,
    );
    let slices = sim.contact_slices as usize;
    let mesh = TcaMesh::new(
        &models[0].tooth,
        &models[1].tooth,
        design.shaft_angle,
        mounting,
        slices,
    );
    let ends = models[0].tooth.ends;
    let d1 = design.pinion.pitch_angle;
    let base_sin = models[1].tooth.profile.base_angle.sin();
    let table = ContactTable::build(&mesh, design.pinion.teeth, &|t| ends.along(d1, t), base_sin);

    // Hertz: E* of the two materials, R from the flank radii at the mean pitch point.
    let m1 = crate::stress::materials::resolve(&spec.pinion_material);
    let m2 = crate::stress::materials::resolve(&spec.gear_material);
    let e_star = contact_modulus(
        m1.elastic_modulus_mpa,
        m1.poisson_ratio,
        m2.elastic_modulus_mpa,
        m2.poisson_ratio,
    );
    let rm = design.mean_cone_distance;
    let radius =
        |tooth: &crate::tooth::Tooth, d: f64| flank_radius(rm, d, tooth.profile.base_angle);
    let (r1, r2) = (
        radius(&models[0].tooth, d1),
        radius(&models[1].tooth, design.gear.pitch_angle),
    );
    let r_rel = r1 * r2 / (r1 + r2);
    let (k, source) = match sim.contact_stiffness {
        Some(k) => (k, "given"),
        None => (hertz_stiffness(e_star, r_rel), "hertz"),
    };
    let law = match sim.contact_law {
        ContactLawKind::Impact => ForceLaw::Impact {
            k,
            e: sim.contact_exponent,
            cmax: sim.contact_damping,
            d: sim.contact_penetration,
        },
        ContactLawKind::Hertz => ForceLaw::Impact {
            k,
            e: 1.5,
            cmax: sim.contact_damping,
            d: sim.contact_penetration,
        },
        ContactLawKind::Line => {
            // One pair's stiffness averaged over its path of contact: ISO
            // 6336-1's mean mesh stiffness c_ga = c' (0.75 e + 0.25) is the
            // mean over the path with e pairs in mesh on average (9.4), so a
            // pair's mean is c_ga / e (c' itself is the single-contact peak;
            // the slices' law is the same all along the profile). From the
            // virtual gears and actual addenda; or the file's whole-pair
            // stiffness k (N/mm) as that mean times b.
            let c_pair = match sim.contact_stiffness {
                Some(k) => k * 1e-3 / design.face_width,
                None => {
                    let eps = crate::design::virtual_contact_ratio(&design);
                    crate::dynamics::stiffness::iso_stiffness(&design, eps).mesh / eps
                }
            };
            ForceLaw::line(
                design.face_width,
                c_pair,
                e_star,
                [r1, r2],
                sim.contact_damping,
                sim.contact_penetration,
            )
        }
        ContactLawKind::Recurdyn => ForceLaw::Recurdyn {
            k,
            c: sim.contact_damping,
            m1: sim.contact_exponent,
            m2: sim.contact_damping_exponent,
            m3: sim.contact_indentation_exponent,
        },
    };
    let source = match (sim.contact_law, sim.contact_stiffness) {
        (ContactLawKind::Line, None) => "iso 6336-1 c' with line contact",
        _ => source,
    };
    let laws: Vec<ForceLaw> = table.weight.iter().map(|&w| law.scaled(w)).collect();
    let friction = Friction {
        mu_static: sim.friction_static,
        mu_dynamic: sim.friction_dynamic,
        stiction_velocity: sim.stiction_velocity,
        transition_velocity: sim.friction_transition_velocity,
    };
    let bearings = match sim.bearings {
        BearingsKind::Rigid => None,
        BearingsKind::Compliant => Some(Bearings::new(
            sim.bearing_stiffness,
            sim.bearing_damping,
            bodies.gear_tilt_rad,
        )),
    };
    let mass = bodies.mass_kg;
    let r_mean = rm * base_sin * 1e-3;
    let backlash = table.normal_backlash(r_mean) * 1e6;
    let mut model = MultibodyModel {
        inertia: bodies.inertia_kg_m2,
        mass,
        laws,
        stiffness_scale: None,
        mesh_arm: design.gear.mean_pitch_diameter / 2.0 * design.pressure_angle.cos() * 1e-3,
        friction,
        gear_axis: V3::from(bodies.gear_axis),
        pinion_axis_point: V3::from(bodies.pinion_axis_point_mm) * 1e-3,
        damping_rate: 0.0,
        info: ModelInfo {
            bodies,
            bearings: sim.bearings,
            bearing: bearings.as_ref().map(|b| b.info(mass)),
            mounting: MountingInfo::from(&mounting),
            force_law: law,
            stiffness_source: source,
            contact_modulus_mpa: e_star,
            relative_radius_mm: r_rel,
            friction,
            slices,
            slice_fractions: table.fractions.clone(),
            table_nodes: table.nodes,
            window_pitches: super::contact::WINDOW_PITCHES,
            normal_backlash_um: backlash,
            fe_stiffness: None,
            contact_frequency_hz: 0.0,
        },
        table,
        bearings,
        drives,
    };
    let (ratio, inertia) = (model.table.ratio, model.inertia);
    let largest = largest(sim.duration, |t| {
        model.drives.mesh_gear_torque(t, ratio, inertia)
    });
    fe_table(&mut model, sim, largest)?;
    model.info.contact_frequency_hz = model.contact_frequency(largest);
    model.damping_rate = model.contact_damping_rate(largest);
    // A contact so soft that the largest torque presses the teeth deeper
    // than a tenth of a module into each other lets them pass through one
    // another (the penalty law stands for small penetrations only).
    let depth_mm = model.static_penetration_m(largest) * 1e3;
    let most_mm = 0.1 * spec.pair.module;
    if depth_mm.is_nan() || depth_mm > most_mm {
        let (key, value) = match (&model.info.fe_stiffness, sim.contact_stiffness) {
            // The table set the springs: it is what is too soft.
            (Some(fe), _) => ("simulation.mesh_stiffness", fe.table.clone()),
            (None, Some(k)) => ("simulation.contact_stiffness", format!("{k:e}")),
            (None, None) => (
                "simulation.contact_stiffness",
                "the Hertz value".to_string(),
            ),
        };
        return Err(SpecError::out_of_range(
            key,
            value,
            &format!(
                "stiff enough that the largest torque ({} N*m on the gear) presses the teeth at most 0.1 m = {} mm into each other (here {} mm)",
                crate::spec::shown(largest),
                crate::spec::shown(most_mm),
                crate::spec::shown(depth_mm)
            ),
        )
        .into());
    }
    Ok(model)
}

/// With `simulation.mesh_stiffness = "fe:PATH"` (its table read by the job
/// layer), fits the springs' factor so the contact's linearised mesh
/// stiffness at the gear torque `largest` (N m) follows the table against
/// roll (`fe_stiffness`). A number there is the lumped model's pair
/// stiffness and is not used here (`simulation.contact_stiffness` is this
/// model's).
fn fe_table(
    model: &mut MultibodyModel,
    sim: &crate::spec::SimulationSpec,
    largest: f64,
) -> Result<(), SpecError> {
    let Some(MeshStiffness::Fe { path, table }) = &sim.mesh_stiffness else {
        return Ok(());
    };
    let shown = format!("\"fe:{path}\"");
    let Some(table) = table else {
        return Err(SpecError::Inconsistent {
            keys: "simulation.mesh_stiffness".into(),
            message: format!(
                "{shown}: this command does not read FE stiffness tables; `bevelforge simulate` and `sweep` do"
            ),
        });
    };
    if largest <= 0.0 {
        return Err(SpecError::out_of_range(
            "simulation.mesh_stiffness",
            format!("{shown} with no load on the mesh (simulation.load_torque is 0 all through the run)"),
            "a run with a load: the multibody contact's stiffness depends on the load, and the FE table sets it at the run's largest mesh torque; give simulation.load_torque, or drop mesh_stiffness",
        ));
    }
    let pitch = model.table.pitch;
    let (scale, info) = super::fe_stiffness::fit(
        &model.contact(),
        table,
        pitch,
        largest,
        model.mesh_arm,
        &shown,
    );
    model.stiffness_scale = Some(scale);
    model.info.fe_stiffness = Some(info);
    Ok(())
}

/// Largest |f(time)| over 2001 samples of [0, duration].
fn largest(duration: f64, f: impl Fn(f64) -> f64) -> f64 {
    (0..=2000)
        .map(|i| f(duration * i as f64 / 2000.0).abs())
        .fold(0.0, f64::max)
}

impl MultibodyModel {
    /// The contact evaluator.
    pub fn contact(&self) -> Contact<'_> {
        Contact {
            table: &self.table,
            laws: &self.laws,
            friction: self.friction,
            gear_axis: self.gear_axis,
            pinion_axis_point: self.pinion_axis_point,
            compliant: self.bearings.is_some(),
            scale: self.stiffness_scale.as_ref(),
        }
    }

    /// Linearised torsional frequency of the contact at gear torque `torque`
    /// (N m; at least 1e-3 N m) with the pinion held and the centres fixed, Hz.
    pub fn contact_frequency(&self, torque: f64) -> f64 {
        let c = self.contact();
        let t = torque.abs().max(1e-3);
        let lag = c.static_lag(0.0, t, [V3::zeros(); 2]);
        let h = 1e-3 * (lag - self.table.first_touch(0.0, 0)).abs().max(1e-12);
        let q = |l: f64| c.eval(&Motion::rigid([0.0, -l], [0.0, 0.0]), false).torque[1];
        let k = (q(lag + h) - q(lag - h)) / (2.0 * h);
        (k.max(0.0) / self.inertia[1]).sqrt() / TAU
    }

    /// Penetration of the static contact at gear torque `torque` (N m; at
    /// least 1e-3 N m) along the mean row's base radius, m.
    pub fn static_penetration_m(&self, torque: f64) -> f64 {
        let c = self.contact();
        let t = torque.abs().max(1e-3);
        let lag = c.static_lag(0.0, t, [V3::zeros(); 2]);
        let r = self.table.radius[self.table.rows / 2];
        (lag - self.table.first_touch(0.0, 0)).abs() * r
    }

    /// [`MultibodyModel::damping_rate`] at gear torque `torque` (N m; at least
    /// 1e-3 N m): the slope of the contact torque against the gear's speed
    /// at the static lag, over the gear's inertia, 1/s.
    pub fn contact_damping_rate(&self, torque: f64) -> f64 {
        let c = self.contact();
        let t = torque.abs().max(1e-3);
        let lag = c.static_lag(0.0, t, [V3::zeros(); 2]);
        // A small relative speed, rad/s.
        let dw = 1e-6;
        let q = |w: f64| c.eval(&Motion::rigid([0.0, -lag], [0.0, w]), false).torque[1];
        let slope = ((q(dw) - q(-dw)) / (2.0 * dw)).abs();
        if slope.is_finite() {
            slope / self.inertia[1]
        } else {
            f64::INFINITY
        }
    }

    /// Speeds of pinion and gear at `t` in state `y`, rad/s: a speed-driven
    /// member's from its expression, a free one's from the state.
    pub fn speeds(&self, t: f64, y: &MultibodyState) -> [f64; 2] {
        let d = &self.drives;
        [
            d.pinion_motion().map_or(y[2], |e| e.eval(&[t])),
            d.gear_motion().map_or(y[3], |e| e.eval(&[t])),
        ]
    }

    /// Pinion speed at `t`, rad/s.
    pub fn pinion_speed(&self, t: f64, y: &MultibodyState) -> f64 {
        self.speeds(t, y)[0]
    }

    /// Torque on a torque-driven pinion at `t`, N m: the input torque, or
    /// the load reflected, T_load z1/z2.
    fn free_pinion_torque(&self, t: f64) -> f64 {
        match &self.drives.input_torque {
            Some(e) => e.eval(&[t]),
            None => self.drives.load_torque.eval(&[t]) * self.table.ratio,
        }
    }

    /// The members' motion in state `y` with the speeds `w` (pinion, gear, rad/s).
    pub fn motion(&self, y: &MultibodyState, w: [f64; 2]) -> Motion {
        let mut m = Motion::rigid([y[0], y[1]], w);
        if let Some(b) = &self.bearings {
            for i in 0..2 {
                let (u, v) = Bearings::centre(y, i);
                m.u[i] = b.to_pair(i, &u);
                m.v[i] = b.to_pair(i, &v);
            }
        }
        m
    }

    /// The contact at `t` in state `y`, with details.
    pub fn contact_at(&self, t: f64, y: &MultibodyState) -> ContactState {
        self.contact()
            .eval(&self.motion(y, self.speeds(t, y)), true)
    }

    /// The contact's force on member `i` (0 pinion, 1 gear) in its own
    /// frame, N: on the gear the pinion's push, on the pinion its reverse.
    fn contact_force_own(&self, b: &Bearings, c: &ContactState, i: usize) -> V3 {
        let f = if i == 0 {
            -c.force_on_gear
        } else {
            c.force_on_gear
        };
        b.to_own(i, &f)
    }

    /// What each member's bearing carries, K u + C u' (own frame, N), and
    /// each centre's displacement (own frame, m); zero on rigid joints.
    pub fn bearing_loads(&self, y: &MultibodyState) -> ([V3; 2], [V3; 2]) {
        match &self.bearings {
            None => ([V3::zeros(); 2], [V3::zeros(); 2]),
            Some(b) => {
                let at = |i| Bearings::centre(y, i);
                let (c0, c1) = (at(0), at(1));
                ([b.load(&c0.0, &c0.1), b.load(&c1.0, &c1.1)], [c0.0, c1.0])
            }
        }
    }

    /// Speeds at time 0 (rad/s): each prescribed member at its expression's
    /// value, a free gear in ratio with the pinion, a free pinion against a
    /// speed-driven gear at output_speed(0) z2/z1.
    fn start_speeds(&self) -> [f64; 2] {
        let d = &self.drives;
        let ratio = self.table.ratio;
        match (d.pinion_motion(), d.gear_motion()) {
            (Some(s1), Some(s2)) => [s1.eval(&[0.0]), s2.eval(&[0.0])],
            (None, Some(s2)) => {
                let w2 = s2.eval(&[0.0]);
                [w2 / ratio, w2]
            }
            (_, None) => {
                let w1 = d.input_speed.eval(&[0.0]);
                [w1, w1 * ratio]
            }
        }
    }

    /// Start: pinion at roll 0, both at their start speeds, the gear at the
    /// static lag of the mesh load at time 0 (`Drives::mesh_gear_torque`:
    /// the load torque, or the pinion's torque reflected against a
    /// speed-driven gear; just touching without load); with compliant
    /// bearings the centres where their springs carry the contact force of
    /// that lag (a fixed-point iteration: the lag for the displaced
    /// centres, then the centres for the lag's force).
    pub fn initial_state(&self) -> MultibodyState {
        let mut y = [0.0; STATE_LEN];
        let [w1, w2] = self.start_speeds();
        let load = self
            .drives
            .mesh_gear_torque(0.0, self.table.ratio, self.inertia);
        let c = self.contact();
        y[2] = w1;
        y[3] = w2;
        let w = [w1, w2];
        let mut lag = c.static_lag(0.0, load, [V3::zeros(); 2]);
        y[1] = -lag;
        if let Some(b) = &self.bearings {
            for _ in 0..50 {
                let m = self.motion(&y, w);
                lag = c.static_lag(0.0, load, m.u);
                y[1] = -lag;
                let still = Motion {
                    w: [0.0; 2],
                    v: [V3::zeros(); 2],
                    ..self.motion(&y, w)
                };
                let st = c.eval(&still, true);
                let mut moved: f64 = 0.0;
                for i in 0..2 {
                    let u = b.displacement_for(&self.contact_force_own(b, &st, i));
                    for r in 0..3 {
                        moved = moved.max((y[U[i] + r] - u[r]).abs());
                        y[U[i] + r] = u[r];
                    }
                }
                if moved < 1e-13 {
                    break;
                }
            }
            y[1] = -c.static_lag(0.0, load, self.motion(&y, w).u);
        }
        y
    }

    /// Kinetic energy (rotations and, with bearings, translations) plus the
    /// penalty springs' and the bearing springs' energy, J.
    pub fn energy(&self, t: f64, y: &MultibodyState) -> f64 {
        let [w1, w2] = self.speeds(t, y);
        let mut e = 0.5 * self.inertia[0] * w1 * w1
            + 0.5 * self.inertia[1] * w2 * w2
            + self.contact_at(t, y).energy;
        if let Some(b) = &self.bearings {
            e += Bearings::kinetic_energy(y, self.mass) + b.energy(y);
        }
        e
    }

    /// Torque on the pinion (N m, in its rotation direction): in speed
    /// drive the joint's J1 w1' - Q1 (w1' by central difference of the
    /// expression), with `c` the contact at (t, y).
    pub fn drive_torque(&self, t: f64, c: &ContactState) -> f64 {
        match self.drives.pinion_motion() {
            None => self.free_pinion_torque(t),
            Some(s) => self.inertia[0] * rate(s, t) - c.torque[0],
        }
    }

    /// Torque on the gear (N m, against its rotation): the load torque, or
    /// in speed drive the joint's Q2 - J2 w2', with `c` the contact at (t, y).
    pub fn load_torque(&self, t: f64, c: &ContactState) -> f64 {
        match self.drives.gear_motion() {
            None => self.drives.load_torque.eval(&[t]),
            Some(s) => c.torque[1] - self.inertia[1] * rate(s, t),
        }
    }
}

impl MultibodyModel {
    /// The equations of motion: y'(t) into `dy` (the run loop's
    /// `simcore::run::Dynamic` impl is in `run`).
    pub fn derivative(&self, t: f64, y: &MultibodyState, dy: &mut MultibodyState) {
        *dy = [0.0; STATE_LEN];
        let w = self.speeds(t, y);
        let c = self.contact().eval(&self.motion(y, w), false);
        dy[0] = w[0];
        dy[1] = w[1];
        // A prescribed rotation's speed slot stays at its start value, unused.
        if self.drives.pinion_motion().is_none() {
            dy[2] = (self.free_pinion_torque(t) + c.torque[0]) / self.inertia[0];
        }
        if self.drives.gear_motion().is_none() {
            dy[3] = (c.torque[1] - self.drives.load_torque.eval(&[t])) / self.inertia[1];
        }
        if let Some(b) = &self.bearings {
            for i in 0..2 {
                let (u, v) = Bearings::centre(y, i);
                let f = self.contact_force_own(b, &c, i) - b.load(&u, &v);
                for r in 0..3 {
                    dy[U[i] + r] = v[r];
                    dy[V[i] + r] = f[r] / self.mass[i];
                }
            }
        }
    }
}

/// The pinion's fastest speed for the step bound, rad/s: a speed-driven
/// pinion's largest, a free pinion against a speed-driven gear the gear's
/// largest over z1/z2, two free members their start (the reflected load
/// holds it) or, under an input torque, the rigid-body bound.
fn fastest_pinion(model: &MultibodyModel, duration: f64) -> f64 {
    let d = &model.drives;
    match (d.pinion_motion(), d.gear_motion()) {
        (Some(s1), _) => max_abs(s1, duration),
        (None, Some(s2)) => max_abs(s2, duration) / model.table.ratio,
        (None, None) => {
            let w0 = d.input_speed.eval(&[0.0]).abs();
            d.free_speed_bound(duration, model.table.ratio, model.inertia)
                .map_or(w0, |b| w0.max(b))
        }
    }
}

/// Rate of the fastest motion an explicit step must follow: the fastest
/// oscillation or the contact damping's rate, rad/s (or 1/s).
pub fn fastest_mode(model: &MultibodyModel) -> f64 {
    fastest_oscillation(model).max(model.damping_rate)
}

/// Angular frequency of the fastest oscillation: the contact's, or a
/// centre on its stiffest bearing spring (at least 1), rad/s.
fn fastest_oscillation(model: &MultibodyModel) -> f64 {
    let mut w_nat = (TAU * model.info.contact_frequency_hz).max(1.0);
    if let Some(b) = &model.bearings {
        w_nat = w_nat.max(b.highest_frequency(model.mass));
    }
    w_nat
}

/// The integration method of `spec` for `model`.
pub fn method(spec: &PairSpec, model: &MultibodyModel) -> Method {
    let sim = &spec.simulation;
    let w_max = fastest_pinion(model, sim.duration);
    let mesh_period = if w_max > 0.0 {
        TAU / (model.table.teeth as f64 * w_max)
    } else {
        f64::INFINITY
    };
    let max_step = (mesh_period / sim.steps_per_mesh).min(sim.duration / 10.0);
    let w_nat = fastest_oscillation(model);
    let max_steps = crate::simcore::budget::MULTIBODY_MAX_STEPS;
    let r = model.table.radius[model.table.rows / 2];
    match sim.integrator {
        IntegratorKind::Rk4 => Method::Rk4 {
            step: sim.rk4_step.unwrap_or((0.1 / w_nat).min(max_step)),
            max_steps,
        },
        IntegratorKind::Dopri5 => {
            // Angles as penetration over the base radius; translations in m.
            let x = sim.abs_tolerance * 1e-3 / r;
            let mut atol = vec![1.0; STATE_LEN];
            let mut rtol = vec![0.0; STATE_LEN];
            atol[0] = x;
            atol[1] = x;
            atol[2] = x * w_nat;
            atol[3] = x * w_nat;
            rtol[2] = sim.rel_tolerance;
            rtol[3] = sim.rel_tolerance;
            if model.bearings.is_some() {
                let u = sim.abs_tolerance * 1e-3;
                for i in 0..2 {
                    for k in 0..3 {
                        atol[U[i] + k] = u;
                        atol[V[i] + k] = u * w_nat;
                    }
                }
            }
            Method::Dopri5 {
                rtol,
                atol,
                max_step,
                initial_step: (0.01 / w_nat).min(max_step).max(sim.min_step),
                min_step: sim.min_step,
                max_steps,
            }
        }
    }
}
