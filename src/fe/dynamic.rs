//! The transient run of a pair (seed 000's ABAQUS/Explicit run, here one
//! implicit *DYNAMIC step of CalculiX 2.20, User's Manual sec. 7.37): the
//! position model of [`super::pair`] given mass, each member's rigid body
//! given the member's whole rotary inertia by a flywheel, preloaded
//! statically, then spun up from rest to the file's speed with the cubic
//! STEP of seed 000's drive and run at that speed. [`read_dynamic`] reads
//! every increment back: peak contact pressure, the rotations, the loaded
//! transmission error and the contact moment about the gear axis. Pure:
//! model in, deck out; parsed text in, typed samples out.
//!
//! How the deck avoids CalculiX 2.20's stops (found on this pair, reading
//! ccx's source; each is a fact about ccx 2.20, not about gears):
//! - Both members are driven by torques, none by a prescribed rotation:
//!   ccx's energy balance counts the work of loads only (worparll.c sums
//!   f_ext du), so a prescribed drive's work looks like energy created,
//!   and the impact rules of dynamic contact (checkimpacts.f) cut the
//!   increment until "too many cutbacks". The torques are feedforward: the
//!   pinion's T1 + J1 alpha1(t), the gear's load T2 - J2 alpha2(t), so the
//!   flywheels follow the STEP speed profile and the mesh carries the load
//!   T2 throughout the start (a rig with a drive motor and an absorber).
//! - A static step with a free, loaded rotation node leaves ccx's velocity
//!   field wrong (kinetic energy 1e31 N*mm at the first transient
//!   increment); a second static step holding the gear's rotation
//!   (*BOUNDARY, FIXED) resets it before the transient.
//! - The flywheels are solid bricks (C3D8 with a density), not *MASS
//!   points: ccx's energy sums skip MASS elements (resultsmech.f), so
//!   their kinetic energy would look lost.
//! - ccx caps each increment of surface-to-surface penalty contact near the
//!   contact's own oscillation period (temax in storecontactprop.f, about
//!   7 to 14 us on the coarse Gleason mesh); it writes every increment.
//!
//! Units: mm, N, N*mm, MPa, rad, s; mass t (= 1000 kg), rotary inertia
//! t*mm^2 (= 1000 kg*mm^2); mass density in t/mm^3 (= N s^2/mm^4, the
//! mm-N-s system's: steel 7850 kg/m^3 = 7.85e-9 t/mm^3).

use super::dat::{self, DatBlock};
use super::frd::Frd;
use super::inp::{Amplitude, Bricks, ConcentratedLoad, Deck, Fix, Procedure, Step, Target};
use super::pair::{deck_nodes, PairModel};
use super::FeError;
use crate::geom::V3;
use serde::Serialize;

/// Static steps before the transient (preload, hold).
pub const STATIC_STEPS: usize = 2;

/// Period of each static step, s: short, so that the transient's step time
/// starts at total time 2e-9 s and ccx's .dat, which prints total times to
/// seven digits, keeps them for the transient (after static steps of the
/// default period 1 its times would be 2.00001 s and so on: 1 us digits,
/// against increments of about 1 us).
pub const STATIC_PERIOD_S: f64 = 1e-9;

/// Edge of a flywheel brick, mm.
const BRICK_EDGE_MM: f64 = 2.0;

/// One member's whole-gear mass properties (the blank's, [`crate::mass`]),
/// which its flywheel carries.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct MemberInertia {
    /// Mass, t.
    pub mass_t: f64,
    /// Rotary inertia about the member's axis, t*mm^2.
    pub inertia_t_mm2: f64,
    /// Centroid's distance along the member's axis from its axis point
    /// (the reference node), mm.
    pub centroid_mm: f64,
}

/// What the transient run needs beside the position model.
#[derive(Debug, Clone, Copy)]
pub struct DynamicSettings {
    /// Pinion speed after the start, rad/s (positive: the drive direction).
    pub speed_pinion_rad_s: f64,
    /// Output increment, s (ccx's own increments are smaller where its
    /// contact rules say so; every one is written).
    pub increment_s: f64,
    /// Increments of the smooth start (speed from 0 to full).
    pub ramp_increments: usize,
    /// Increments at full speed after it.
    pub run_increments: usize,
    /// Mass density of the pinion and of the gear, t/mm^3.
    pub densities: [f64; 2],
    /// Pinion torque T1, N*mm.
    pub pinion_torque_nmm: f64,
    /// Load torque on the gear against its motion, N*mm (T1 z2/z1).
    pub gear_torque_nmm: f64,
    /// Gear teeth over pinion teeth, z2/z1.
    pub ratio: f64,
    /// Pinion and gear: what their flywheels carry.
    pub members: [MemberInertia; 2],
}

impl DynamicSettings {
    /// Length of the smooth start, s.
    pub fn ramp_s(&self) -> f64 {
        self.ramp_increments as f64 * self.increment_s
    }

    /// The step's period, s.
    pub fn period_s(&self) -> f64 {
        (self.ramp_increments + self.run_increments) as f64 * self.increment_s
    }

    /// The pinion's angular acceleration at step time `t` (s): a triangle
    /// over the start, rising linearly to 2 omega / ramp at its middle and
    /// back to 0 at its end (its integral, the speed, is omega). rad/s^2.
    ///
    /// Why a triangle and not ADAMS's cubic STEP (seed 000's drive): the
    /// implicit integrator sees a load only at its increments' ends, and
    /// integrates the acceleration by the trapezoidal rule (HHT-alpha's
    /// velocity update, gamma = 1/2 - alpha, sums to it where the
    /// acceleration starts and ends at 0). The STEP's parabola 6x(1 - x)
    /// over n increments integrates to 1 - 1/n^2 of its speed (25 % short
    /// over the 2 start increments: the first runs showed it); a triangle
    /// whose corners are increment ends integrates exactly.
    pub fn pinion_acceleration(&self, t: f64) -> f64 {
        let ramp = self.ramp_s();
        if ramp <= 0.0 || t <= 0.0 || t >= ramp {
            return 0.0;
        }
        let x = t / ramp;
        4.0 * self.speed_pinion_rad_s * x.min(1.0 - x) / ramp
    }

    /// The torque driving the pinion at step time `t`: T1 + J1 alpha1(t)
    /// (Newton's second law of the pinion's flywheel). N*mm.
    pub fn pinion_drive_nmm(&self, t: f64) -> f64 {
        self.pinion_torque_nmm + self.members[0].inertia_t_mm2 * self.pinion_acceleration(t)
    }

    /// The absorber's torque on the gear against its motion at step time
    /// `t`: T2 - J2 alpha1(t) z1/z2 (it helps the gear's flywheel speed
    /// up, so the mesh carries T2). N*mm.
    pub fn gear_load_nmm(&self, t: f64) -> f64 {
        self.gear_torque_nmm
            - self.members[1].inertia_t_mm2 * self.pinion_acceleration(t) / self.ratio
    }
}

/// Two unit vectors normal to the unit vector `a` and to each other, with
/// (e1, e2, a) right-handed.
fn normals(a: V3) -> (V3, V3) {
    let helper = if a.x.abs() < 0.9 { V3::x() } else { V3::y() };
    let e1 = a.cross(&helper).normalize();
    let e2 = a.cross(&e1).normalize();
    (e1, e2)
}

/// A flywheel of mass `m.mass_t` and rotary inertia `m.inertia_t_mm2`
/// about the axis through `c` along `a`: four cubes of edge
/// [`BRICK_EDGE_MM`] a quarter turn apart around the axis at the
/// centroid, at the radius r where 4 (m/4) (r^2 + a^2/6) is the inertia (a
/// cube's own inertia about an axis through its centre parallel to an edge
/// is m a^2/6, plus m r^2 by the parallel-axis theorem). Corner points,
/// eight a cube in C3D8 order, and the cubes' density (t/mm^3).
pub fn flywheel(a: V3, c: V3, m: &MemberInertia) -> (Vec<V3>, f64) {
    let edge = BRICK_EDGE_MM;
    let r = (m.inertia_t_mm2 / m.mass_t - edge * edge / 6.0)
        .max(edge * edge)
        .sqrt();
    let (e1, e2) = normals(a);
    let centre = c + a * m.centroid_mm;
    let mut points = Vec::with_capacity(32);
    for k in 0..4 {
        let ang = k as f64 * std::f64::consts::FRAC_PI_2;
        let u = e1 * ang.cos() + e2 * ang.sin();
        let w = a.cross(&u);
        let mid = centre + u * r;
        for dz in [-1.0, 1.0] {
            // Counter-clockwise about a, seen from +a.
            for (du, dw) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                points.push(mid + (u * du + w * dw + a * dz) * (0.5 * edge));
            }
        }
    }
    // The inertia of the four cubes is exactly the member's at this r
    // (when J/m exceeds 7 a^2/6; a real gear's radius of gyration does).
    let density = m.mass_t / 4.0 / edge.powi(3);
    (points, density)
}

/// What member `i`'s flywheel carries: the whole member's mass and rotary
/// inertia less the meshed sector's (its elements' volume and second
/// moment about the axis, [`super::mesh::HexMesh::axial_moments`], times
/// the density); at least a thousandth of the member's.
pub fn flywheel_share(m: &PairModel, s: &DynamicSettings, i: usize) -> MemberInertia {
    let a = m.axes[i];
    let c = m.axis_points[i];
    let (v, j) = m.deck.mesh.axial_moments(
        m.deck.sections[i].elements.clone(),
        [c.x, c.y, c.z],
        [a.x, a.y, a.z],
    );
    let whole = s.members[i];
    let rho = s.densities[i];
    MemberInertia {
        mass_t: (whole.mass_t - rho * v).max(1e-3 * whole.mass_t),
        inertia_t_mm2: (whole.inertia_t_mm2 - rho * j).max(1e-3 * whole.inertia_t_mm2),
        centroid_mm: whole.centroid_mm,
    }
}

/// The deck of the transient run of `m`.
pub fn dynamic_deck(m: &PairModel, s: &DynamicSettings) -> Deck {
    let mut deck = m.deck.clone();
    deck.title = format!("{} (transient)", deck.title);
    for (sec, rho) in deck.sections.iter_mut().zip(s.densities) {
        sec.density_t_per_mm3 = Some(rho);
    }
    let (p_rot, g_rot) = (m.ref_nodes[0].1, m.ref_nodes[1].1);
    // Flywheels: bricks whose nodes join each member's rigid body, carrying
    // what the meshed sector does not of the whole member's mass and
    // inertia, so the model's total is the member's.
    for (i, set) in ["PRIM", "GRIM"].iter().enumerate() {
        let fw = flywheel_share(m, s, i);
        let (points, density) = flywheel(m.axes[i], m.axis_points[i], &fw);
        let first = deck.mesh.nodes.len();
        deck.mesh
            .nodes
            .extend(points.iter().map(|p| [p.x, p.y, p.z]));
        let ids: Vec<usize> = (first..first + points.len()).collect();
        if let Some((_, nodes)) = deck.node_sets.iter_mut().find(|(n, _)| n == set) {
            nodes.extend(&ids);
        }
        deck.bricks.push(Bricks {
            elements: ids
                .chunks(8)
                .map(|c| std::array::from_fn(|j| c[j]))
                .collect(),
            density_t_per_mm3: density,
            elastic: deck.sections[i].elastic,
        });
    }
    // The gear's rotation vector stays along its axis a: its components
    // along two unit vectors normal to a are zero (*EQUATION), the one along
    // a is free. The pinion's rotation node keeps its fixes about x and y.
    deck.fixes
        .retain(|f| !matches!(f.target, Target::Node(n) if n == g_rot));
    let a = m.axes[1];
    let (e1, e2) = normals(a);
    deck.equations = [e1, e2]
        .iter()
        .map(|e| {
            // The term with the largest coefficient first: it is the one ccx
            // eliminates, and must not be zero.
            let mut terms: Vec<(usize, u8, f64)> = (0..3)
                .map(|k| (g_rot, k as u8 + 1, e[k]))
                .filter(|t| t.2.abs() > 1e-12)
                .collect();
            terms.sort_by(|x, y| y.2.abs().total_cmp(&x.2.abs()));
            terms
        })
        .collect();
    // The first equation eliminates the largest component of e1; the second
    // must eliminate another dof: drop the first's dof to the back.
    if deck.equations[1][0].1 == deck.equations[0][0].1 && deck.equations[1].len() > 1 {
        deck.equations[1].swap(0, 1);
    }
    // The gear dof no equation eliminates: holding it holds the rotation.
    let free_dof = (1..=3u8)
        .find(|d| deck.equations.iter().all(|eq| eq[0].1 != *d))
        .expect("two equations eliminate two of three dofs");
    let dt = s.increment_s;
    let ramp = s.ramp_s();
    let end = s.period_s();
    // The torques' time histories (step time): linear between the
    // triangle's corners, then flat to the end.
    let times = [0.0, 0.5 * ramp, ramp, end];
    let drive_ref = s.pinion_drive_nmm(0.5 * ramp);
    let history = |f: &dyn Fn(f64) -> f64, scale: f64| -> Vec<(f64, f64)> {
        times.iter().map(|&t| (t, f(t) / scale)).collect()
    };
    deck.amplitudes = vec![
        Amplitude {
            name: "DRIVE".into(),
            points: history(&|t| s.pinion_drive_nmm(t), drive_ref),
        },
        Amplitude {
            name: "ABSORB".into(),
            points: history(&|t| s.gear_load_nmm(t), s.gear_torque_nmm),
        },
    ];
    // The load torque T a on the gear against its motion: the gear turns
    // by -phi1 z1/z2 about its own axis (the placement), so the load acts
    // along +a; the drive along the pinion's +z.
    let gear_load = |value: f64| -> Vec<ConcentratedLoad> {
        (0..3)
            .map(|k| ConcentratedLoad {
                node: g_rot,
                dof: k as u8 + 1,
                value: value * a[k],
            })
            .filter(|l| l.value != 0.0)
            .collect()
    };
    let pinion_held = Fix {
        target: Target::Node(p_rot),
        first: 3,
        last: 3,
        value: 0.0,
    };
    deck.steps = vec![
        // Step 1, static: the pinion held, the gear pressed into it by its
        // load, so the transient starts loaded and at rest in persistent
        // contact.
        Step {
            loads: gear_load(s.gear_torque_nmm),
            fixes: vec![pinion_held.clone()],
            energy_output: true,
            initial_increment: 1.0,
            static_period_s: Some(STATIC_PERIOD_S),
            ..Step::default()
        },
        // Step 2, static: the same state with the gear's rotation held too
        // (the velocity reset, module doc).
        Step {
            loads: gear_load(s.gear_torque_nmm),
            fixes: vec![pinion_held],
            hold: vec![(g_rot, free_dof)],
            initial_increment: 1.0,
            static_period_s: Some(STATIC_PERIOD_S),
            ..Step::default()
        },
        // Step 3, dynamic: both free, driven and loaded by their torques.
        Step {
            procedure: Procedure::Dynamic {
                increment_s: dt,
                period_s: end,
                direct: false,
                alpha: 0.0,
            },
            amplitude_loads: vec![
                (
                    "DRIVE".into(),
                    vec![ConcentratedLoad {
                        node: p_rot,
                        dof: 3,
                        value: drive_ref,
                    }],
                ),
                ("ABSORB".into(), gear_load(s.gear_torque_nmm)),
            ],
            initial_increment: dt / end,
            ..Step::default()
        },
    ];
    deck
}

/// One output time of the transient run.
#[derive(Debug, Clone, Serialize)]
pub struct DynamicSample {
    /// Time from the start, s.
    pub time_s: f64,
    /// Pinion roll (the model's start plus the prescribed rotation), deg.
    pub pinion_roll_deg: f64,
    /// Largest contact pressure on the pinion's flanks, MPa.
    pub peak_pressure_mpa: f64,
    /// The gear's rotation about its axis from the start, rad.
    pub gear_rotation_rad: f64,
    /// Loaded transmission error as the static positions and LTCA measure
    /// it: how far the gear lags its nominal (rigid, conjugate) position,
    /// urad (positive: lags): the start position's unloaded TE (first
    /// touch, the backlash offset included; not re-evaluated along the
    /// transient, which for conjugate flanks keep it constant) plus the
    /// lag from first touch.
    pub loaded_te_urad: f64,
    /// Pinion speed over the increment ending here (rotation change over
    /// time change), rad/s.
    pub pinion_speed_rad_s: f64,
    /// Moment of the contact forces on the gear about its axis, driving
    /// it along its motion, N*mm (ccx's *CONTACT PRINT totals); at steady
    /// speed it balances the absorber's load.
    pub gear_contact_moment_nmm: f64,
    /// The absorber's torque on the gear against its motion, N*mm
    /// ([`DynamicSettings::gear_load_nmm`]).
    pub gear_load_nmm: f64,
    /// Torque driving the pinion, N*mm ([`DynamicSettings::pinion_drive_nmm`]).
    pub pinion_torque_nmm: f64,
}

/// Same output time: the .frd header and the .dat write 7 to 10 digits,
/// and fixed increments are far apart.
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-4 * a.abs().max(b.abs()).max(1e-30)
}

/// Reads every output time of the transient run of `m` from the parsed
/// .frd, the parsed .dat and the .dat text (the contact totals).
pub fn read_dynamic(
    m: &PairModel,
    s: &DynamicSettings,
    frd: &Frd,
    dat_blocks: &[DatBlock],
    dat_text: &str,
) -> Result<Vec<DynamicSample>, FeError> {
    let missing = |what: String| FeError::Read {
        file: ".frd/.dat".into(),
        why: what,
    };
    let (p_rot, g_rot) = (m.ref_nodes[0].1, m.ref_nodes[1].1);
    let a = m.axes[1];
    let c = m.axis_points[1];
    // The static steps end at total time STATIC_STEPS; the transient's
    // increments follow at STATIC_STEPS + t.
    let t0 = STATIC_STEPS as f64 * STATIC_PERIOD_S;
    let dynamic = |t: f64| t > t0 * (1.0 + 1e-6);
    let disp: Vec<&DatBlock> = dat::series(dat_blocks, "displacements", "REFS")
        .into_iter()
        .filter(|b| dynamic(b.time))
        .collect();
    let totals: Vec<(f64, dat::ContactTotals)> = dat::contact_totals_series(dat_text)
        .into_iter()
        .filter(|(t, _)| dynamic(*t))
        .collect();
    // By time, not by the header's step number: ccx 2.20 numbers each
    // written increment there (3, 4, 5, ... through the transient).
    let contact: Vec<_> = frd
        .blocks
        .iter()
        .filter(|b| b.name == "CONTACT" && dynamic(b.time))
        .collect();
    let pinion_flank = deck_nodes(m, 0, &m.members[0].flank_nodes);
    let over_gear = m.overclosure_pinion_rad / s.ratio;
    let mut out: Vec<DynamicSample> = Vec::new();
    let mut prev = (0.0, 0.0);
    for d in &disp {
        let t = d.time;
        let u = |n: usize| {
            d.node(n)
                .map(|v| V3::new(v[0], v[1], v[2]))
                .ok_or_else(|| missing(format!("no rotation of node {} at time {t}", n + 1)))
        };
        let theta1 = u(p_rot)?.z;
        let theta2 = u(g_rot)?.dot(&a);
        let peak = contact
            .iter()
            .find(|b| near(b.time, t))
            .and_then(|b| b.component("CPRESS").map(|k| (b, k)))
            .map(|(b, k)| {
                pinion_flank
                    .iter()
                    .filter_map(|sn| b.values.get(&sn.node).map(|v| v[k]))
                    .fold(0.0, f64::max)
            })
            .unwrap_or(0.0);
        // ccx's totals are the forces on the slave (pinion) surface; the
        // gear takes the opposite. The moment on the pinion about the gear
        // axis, (M_o - c x F) . a, is the gear's about -a: the moment
        // driving the gear along its motion (the gear turns about -a).
        let moment = totals
            .iter()
            .find(|(tt, _)| near(*tt, t))
            .map(|(_, ct)| {
                let f = V3::from(ct.force);
                let mo = V3::from(ct.moment);
                (mo - c.cross(&f)).dot(&a)
            })
            .unwrap_or(0.0);
        let time = t - t0;
        // The transient starts at rest with the pinion at 0.
        let speed = (theta1 - prev.1) / (time - prev.0);
        prev = (time, theta1);
        out.push(DynamicSample {
            time_s: time,
            pinion_roll_deg: (m.pinion_roll + theta1).to_degrees(),
            peak_pressure_mpa: peak,
            gear_rotation_rad: theta2,
            // Rigid kinematics: theta2 = -theta1 z1/z2; the gear's start
            // overlaps by the overclosure, taken out first.
            loaded_te_urad: (m.unloaded_te_rad + theta2 + theta1 / s.ratio + over_gear) * 1e6,
            pinion_speed_rad_s: speed,
            gear_contact_moment_nmm: moment,
            gear_load_nmm: s.gear_load_nmm(time),
            pinion_torque_nmm: s.pinion_drive_nmm(time),
        });
    }
    if out.is_empty() {
        return Err(missing(
            "no printed displacements of REFS in the .dat".into(),
        ));
    }
    Ok(out)
}

/// The time history as CSV: one row per output time.
pub fn dynamic_csv(samples: &[DynamicSample]) -> String {
    use std::fmt::Write;
    let mut s = String::from(
        "time_s,pinion_roll_deg,peak_pressure_mpa,loaded_te_urad,gear_rotation_rad,pinion_speed_rad_s,gear_contact_moment_nm,gear_load_nm,pinion_torque_nm\n",
    );
    for x in samples {
        let _ = writeln!(
            s,
            "{:.9e},{:.6},{:.3},{:.4},{:.9e},{:.6},{:.4},{:.4},{:.4}",
            x.time_s,
            x.pinion_roll_deg,
            x.peak_pressure_mpa,
            x.loaded_te_urad,
            x.gear_rotation_rad,
            x.pinion_speed_rad_s,
            x.gear_contact_moment_nmm / 1000.0,
            x.gear_load_nmm / 1000.0,
            x.pinion_torque_nmm / 1000.0
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The start's acceleration integrates (Simpson's rule, nested for the
    /// angle) to the speeds and angles worked by hand: speed omega at the
    /// end, angle omega ramp / 2 there; and the feedforward torques are
    /// Newton's second law of each flywheel.
    #[test]
    fn start_integrates_the_triangle() {
        let (w, r) = (100.0, 0.01);
        let s = DynamicSettings {
            speed_pinion_rad_s: w,
            increment_s: r / 2.0,
            ramp_increments: 2,
            run_increments: 1,
            densities: [7.85e-9; 2],
            pinion_torque_nmm: 1.0,
            gear_torque_nmm: 2.0,
            ratio: 2.0,
            members: [MemberInertia {
                mass_t: 1.0,
                inertia_t_mm2: 1.0,
                centroid_mm: 0.0,
            }; 2],
        };
        let simpson = |f: &dyn Fn(f64) -> f64, b: f64| {
            let n = 400;
            let h = b / n as f64;
            (0..=n)
                .map(|k| {
                    let c = if k == 0 || k == n {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    c * f(k as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0
        };
        let speed = |t: f64| simpson(&|u| s.pinion_acceleration(u), t);
        // The triangle's integral by hand: 2 x^2 omega up to x = 1/2,
        // (1 - 2 (1 - x)^2) omega after, omega from the end on.
        for (x, f) in [(0.2, 0.08), (0.5, 0.5), (0.7, 0.82), (1.0, 1.0), (1.5, 1.0)] {
            assert!((speed(x * r) - f * w).abs() < 1e-4 * w, "{x}");
        }
        // The angle: omega ramp / 2 at the end of the symmetric start (the
        // mean speed is half), omega (t - ramp / 2) after it, which the
        // gear-pair test checks ccx against.
        for t in [r, 2.0 * r] {
            let angle = simpson(&speed, t);
            assert!((angle - w * (t - 0.5 * r)).abs() < 1e-4 * w * r, "{t}");
        }
        // Newton's second law of each flywheel: the drive is T1 + J1 alpha,
        // the absorber T2 - J2 alpha z1/z2.
        assert!((s.pinion_drive_nmm(0.005) - (1.0 + 2.0 * w / r)).abs() < 1e-9);
        assert!((s.gear_load_nmm(0.005) - (2.0 - w / r)).abs() < 1e-9);
    }

    /// A flywheel's four cubes carry the member's mass and rotary inertia:
    /// summed over the 32 corners with an eighth of a cube's mass each, the
    /// inertia about the axis is m (r^2 + a^2 / 2) for cubes of edge a (the
    /// corners sit a/2 off the centre in the two directions normal to the
    /// axis), which with r from the flywheel's rule is J + m a^2 / 3.
    #[test]
    fn flywheel_carries_the_inertia() {
        let m = MemberInertia {
            mass_t: 3e-4,
            inertia_t_mm2: 0.13,
            centroid_mm: 50.0,
        };
        let a = V3::new(1.0, 2.0, 2.0) / 3.0;
        let c = V3::new(1.0, -2.0, 0.5);
        let (points, density) = flywheel(a, c, &m);
        assert_eq!(points.len(), 32);
        let edge = BRICK_EDGE_MM;
        assert!((density * 4.0 * edge.powi(3) - m.mass_t).abs() < 1e-15);
        let r2 = |p: &V3| {
            let d = p - c;
            d.norm_squared() - d.dot(&a).powi(2)
        };
        let corners: f64 = points.iter().map(|p| m.mass_t / 32.0 * r2(p)).sum();
        let want = m.inertia_t_mm2 + m.mass_t * edge * edge / 3.0;
        assert!((corners - want).abs() < 1e-9 * want, "{corners} vs {want}");
        // The centroid sits on the axis at the member's centroid.
        let mean = points.iter().fold(V3::zeros(), |s, p| s + p) / 32.0;
        assert!((mean - (c + a * m.centroid_mm)).norm() < 1e-9);
    }
}
