//! The transient run of a pair (seed 000's ABAQUS/Explicit run, here one
//! implicit *DYNAMIC step of CalculiX 2.20, User's Manual sec. 7.37): the
//! position model of [`super::pair`] given mass, the pinion's rotation
//! prescribed through its rigid body's rotation node by an *AMPLITUDE
//! (constant speed after a smooth start, the cubic STEP seed 000's drive
//! used), the gear's rotation node free about the gear axis (its two other
//! rotations held by *EQUATION) and loaded by the gear torque against its
//! motion, preloaded in a static first step with the pinion held. Every
//! increment of the transient is an output
//! time; [`read_dynamic`] reads each one back: peak contact pressure, the
//! gear's rotation, the loaded transmission error, the contact moment about
//! the gear axis and the pinion's driving torque. Pure: model in, deck out;
//! parsed text in, typed samples out.
//!
//! Units: mm, N, N*mm, MPa, rad, s; mass density in t/mm^3 (= N s^2/mm^4,
//! the mm-N-s system's: steel 7850 kg/m^3 = 7.85e-9 t/mm^3).

use super::dat::{self, DatBlock};
use super::frd::Frd;
use super::inp::{Amplitude, ConcentratedLoad, Deck, Fix, Procedure, Step, Target};
use super::pair::{deck_nodes, PairModel};
use super::FeError;
use crate::geom::V3;
use serde::Serialize;

/// What the transient run needs beside the position model.
#[derive(Debug, Clone, Copy)]
pub struct DynamicSettings {
    /// Pinion speed after the start, rad/s (positive: the drive direction).
    pub speed_pinion_rad_s: f64,
    /// Output increment, s.
    pub increment_s: f64,
    /// Increments of the smooth start (speed from 0 to full).
    pub ramp_increments: usize,
    /// Increments at full speed after it.
    pub run_increments: usize,
    /// Mass density of the pinion and of the gear, t/mm^3.
    pub densities: [f64; 2],
    /// Load torque on the gear against its motion, N*mm (T1 z2/z1).
    pub gear_torque_nmm: f64,
    /// Gear teeth over pinion teeth, z2/z1.
    pub ratio: f64,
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

    /// Increments of the step.
    pub fn increments(&self) -> usize {
        self.ramp_increments + self.run_increments
    }
}

/// The cubic STEP from 0 at x = 0 to 1 at x = 1, flat outside: 3x^2 - 2x^3
/// (ADAMS's STEP function, which seed 000's drive used).
pub fn smooth_step(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The pinion's rotation at time `t` (s) whose speed rises as
/// [`smooth_step`] from 0 to `omega` (rad/s) over `ramp` (s) and stays
/// there: the speed's integral, omega ramp (x^3 - x^4/2) during the ramp
/// (x = t / ramp), omega (t - ramp/2) after it. rad.
pub fn smooth_start_angle(t: f64, omega: f64, ramp: f64) -> f64 {
    if ramp <= 0.0 {
        return omega * t;
    }
    if t >= ramp {
        return omega * (t - 0.5 * ramp);
    }
    let x = (t / ramp).max(0.0);
    omega * ramp * (x.powi(3) - 0.5 * x.powi(4))
}

/// The deck of the transient run of `m`.
pub fn dynamic_deck(m: &PairModel, s: &DynamicSettings) -> Deck {
    let mut deck = m.deck.clone();
    deck.title = format!("{} (transient)", deck.title);
    for (sec, rho) in deck.sections.iter_mut().zip(s.densities) {
        sec.density_t_per_mm3 = Some(rho);
    }
    let (p_rot, g_rot) = (m.ref_nodes[0].1, m.ref_nodes[1].1);
    // The gear's rotation vector stays along its axis a: its components
    // along two unit vectors normal to a are zero (*EQUATION), the one along
    // a is free. The pinion's rotation node keeps its static fixes about x
    // and y; its z rotation is prescribed below.
    deck.fixes
        .retain(|f| !matches!(f.target, Target::Node(n) if n == g_rot));
    let a = m.axes[1];
    let helper = if a.x.abs() < 0.9 { V3::x() } else { V3::y() };
    let e1 = a.cross(&helper).normalize();
    let e2 = a.cross(&e1).normalize();
    deck.equations = [e1, e2]
        .iter()
        .map(|e| {
            // The term with the largest coefficient first: it is the one ccx
            // eliminates, and must not be zero.
            let mut terms: Vec<(usize, u8, f64)> = (0..3)
                .map(|k| (g_rot, k as u8 + 1, e[k]))
                .filter(|t| t.2.abs() > 1e-12)
                .collect();
            terms.sort_by(|x, y| y.2.abs().partial_cmp(&x.2.abs()).unwrap());
            terms
        })
        .collect();
    // The first equation eliminates the largest component of e1; the second
    // must eliminate another dof: drop the first's dof to the back.
    if deck.equations[1][0].1 == deck.equations[0][0].1 && deck.equations[1].len() > 1 {
        deck.equations[1].swap(0, 1);
    }
    let dt = s.increment_s;
    let ramp = s.ramp_s();
    let end = s.period_s();
    let theta_end = smooth_start_angle(end, s.speed_pinion_rad_s, ramp);
    // Step time (the amplitude's default time base): the drive's angle
    // over its final value, ten points an increment during the ramp, then
    // linear to the end.
    let fine = 10 * s.ramp_increments.max(1);
    let mut points: Vec<(f64, f64)> = (0..=fine)
        .map(|k| {
            let t = ramp * k as f64 / fine as f64;
            (
                t,
                smooth_start_angle(t, s.speed_pinion_rad_s, ramp) / theta_end,
            )
        })
        .collect();
    points.push((end, 1.0));
    deck.amplitudes = vec![Amplitude {
        name: "DRIVE".into(),
        points,
    }];
    // The load torque T a on the gear against its motion: the gear turns
    // by -phi1 z1/z2 about its own axis (the placement), so the load acts
    // along +a.
    let loads: Vec<ConcentratedLoad> = (0..3)
        .map(|k| ConcentratedLoad {
            node: g_rot,
            dof: k as u8 + 1,
            value: s.gear_torque_nmm * a[k],
        })
        .filter(|l| l.value != 0.0)
        .collect();
    let pinion_at = |value: f64| Fix {
        target: Target::Node(p_rot),
        first: 3,
        last: 3,
        value,
    };
    deck.steps = vec![
        // Step 1, static: the pinion held, the gear pressed into it by its
        // load, so the transient starts loaded and at rest in persistent
        // contact. (Started unloaded, the light gear bounced off its
        // initial overclosure and ccx's impact rules for dynamic contact,
        // User's Manual 2.20 sec. 6.9.x "Dynamic calculations with
        // contact", cut the increment thirtyfold.)
        Step {
            loads: loads.clone(),
            fixes: vec![pinion_at(0.0)],
            energy_output: true,
            initial_increment: 1.0,
            ..Step::default()
        },
        // Step 2, dynamic: the pinion follows the drive, the load stays.
        Step {
            procedure: Procedure::Dynamic {
                increment_s: dt,
                period_s: end,
                // Automatic increments capped at dt: ccx's energy checks of
                // dynamic contact (impact rules, "energy residual in
                // persistent contact") stop a fixed-increment (DIRECT) run
                // of the pair after its first increment; free, ccx halves
                // the increment where they ask. Every increment is written.
                direct: false,
                alpha: -0.05,
            },
            fix_amplitude: Some("DRIVE".into()),
            loads,
            fixes: vec![pinion_at(theta_end)],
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
    /// Loaded transmission error: how far the gear lags the rigid
    /// kinematics, as gear rotation from first touch, urad (positive: lags).
    pub loaded_te_urad: f64,
    /// Moment of the contact forces on the gear about its axis, against
    /// its motion, N*mm (ccx's *CONTACT PRINT totals).
    pub gear_contact_moment_nmm: f64,
    /// The gear's applied load torque, N*mm (constant: preloaded).
    pub gear_load_nmm: f64,
    /// Driving torque on the pinion (the prescribed rotation's reaction
    /// moment about its axis), N*mm.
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
    // Step 1 (static preload) ends at total time 1; the transient's
    // increments follow at 1 + t.
    let dynamic = |t: f64| t > 1.0 + 1e-9;
    let disp: Vec<&DatBlock> = dat::series(dat_blocks, "displacements", "REFS")
        .into_iter()
        .filter(|b| dynamic(b.time))
        .collect();
    let forces: Vec<&DatBlock> = dat::series(dat_blocks, "forces", "REFS")
        .into_iter()
        .filter(|b| dynamic(b.time))
        .collect();
    let totals: Vec<(f64, dat::ContactTotals)> = dat::contact_totals_series(dat_text)
        .into_iter()
        .filter(|(t, _)| dynamic(*t))
        .collect();
    let contact = frd.series("CONTACT", 2);
    let pinion_flank = deck_nodes(m, 0, &m.members[0].flank_nodes);
    let over_gear = m.overclosure_pinion_rad / s.ratio;
    let mut out = Vec::new();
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
        // gear takes the opposite. Moment about the gear axis: (M_o - c x
        // F) . a on the pinion, negated.
        let moment = totals
            .iter()
            .find(|(tt, _)| near(*tt, t))
            .map(|(_, ct)| {
                let f = V3::from(ct.force);
                let mo = V3::from(ct.moment);
                -(mo - c.cross(&f)).dot(&a)
            })
            .unwrap_or(0.0);
        let torque = forces
            .iter()
            .find(|b| near(b.time, t))
            .and_then(|b| b.node(p_rot))
            .map(|v| v[2])
            .unwrap_or(0.0);
        out.push(DynamicSample {
            time_s: t - 1.0,
            pinion_roll_deg: (m.pinion_roll + theta1).to_degrees(),
            peak_pressure_mpa: peak,
            gear_rotation_rad: theta2,
            // Rigid kinematics: theta2 = -theta1 z1/z2; the gear's start
            // overlaps by the overclosure, taken out first.
            loaded_te_urad: (theta2 + theta1 / s.ratio + over_gear) * 1e6,
            gear_contact_moment_nmm: moment,
            gear_load_nmm: s.gear_torque_nmm,
            pinion_torque_nmm: torque,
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
        "time_s,pinion_roll_deg,peak_pressure_mpa,loaded_te_urad,gear_rotation_rad,gear_contact_moment_nm,gear_load_nm,pinion_torque_nm\n",
    );
    for x in samples {
        let _ = writeln!(
            s,
            "{:.9e},{:.6},{:.3},{:.4},{:.9e},{:.4},{:.4},{:.4}",
            x.time_s,
            x.pinion_roll_deg,
            x.peak_pressure_mpa,
            x.loaded_te_urad,
            x.gear_rotation_rad,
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

    /// The smooth start's angle is the integral of its speed: at the ramp's
    /// end omega ramp / 2 (the mean of the cubic STEP over [0, 1] is 1/2),
    /// and its slope there omega, by hand.
    #[test]
    fn smooth_start_integrates_the_step() {
        let (w, r) = (100.0, 0.01);
        assert!((smooth_start_angle(r, w, r) - 0.5).abs() < 1e-12);
        let h = 1e-7;
        let slope = (smooth_start_angle(r + h, w, r) - smooth_start_angle(r - h, w, r)) / (2.0 * h);
        assert!((slope - w).abs() < 1e-3, "{slope}");
        assert!((smooth_start_angle(2.0 * r, w, r) - 1.5).abs() < 1e-12);
        assert_eq!(smooth_start_angle(0.0, w, r), 0.0);
    }
}
