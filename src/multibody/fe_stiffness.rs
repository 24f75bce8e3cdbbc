//! The FE mesh stiffness table (`simulation.mesh_stiffness = "fe:PATH"`,
//! the `mesh_stiffness.csv` of `bevelforge fe`) in the multibody model.
//!
//! The multibody contact is penalty contact on the real flanks: which
//! pairs touch, where, and how the load shares between them follow from
//! the tabulated gaps of the exact teeth (`contact`), and each slice's
//! spring is a force law (`forces`). The geometry must stay the model's own
//! (it is what makes the multibody model more than the lumped one: the
//! gaps, the mounting errors, the coast side, the backlash), so the table
//! does not replace the contact; it sets the springs' stiffness. The FE
//! mesh stiffness k_fe(phi) = T1 / (rb1^2 theta1) (`fe::results`; N/um
//! along the line of action, rb1 the pinion's mean base radius) is the
//! whole mesh's, every pair in contact. Here every slice's spring force is
//! multiplied by one factor s(th1) of the pinion roll, so that at each
//! roll the contact's linearised mesh stiffness
//!   k_mb(th1) = (dQ2 / d lag) / rb2^2
//! (the gear's contact torque against its lag behind nominal at the static
//! lag of the reference torque, over the gear's mean base radius squared;
//! rb1 / rb2 = z1 / z2, so this is the FE's T1 / (rb1^2 theta1) with the
//! gear held) equals the table's. The contact damping is left as given.
//!
//! - Reference torque: the run's largest mesh torque on the gear
//!   (`Drives::mesh_gear_torque`, the torque the contact frequency and the
//!   penetration check use); the table is linearised there, as the lumped
//!   model's linear spring is at any load. Other loads keep the force
//!   law's own load dependence (the line law's flattening). A run without
//!   load is refused: there is no load to linearise at.
//! - s(th1) at fitted rolls, linear between them, periodic over the pitch
//!   (the contact is: tooth k at th1 is tooth 0 at th1 + k p1): first
//!   [`SCALE_NODES`] equally spaced, then every interval split whose
//!   mid-roll factor its ends miss by more than [`REFINE_TOLERANCE`]. The
//!   contact's own stiffness is nearly constant while the same pairs touch
//!   and jumps where a pair leaves over the tip edge (seed 001: 284 N/um
//!   with two pairs, 149 with one); the splits bracket each jump to
//!   [`NARROWEST`] of a pitch. At a node the fit is exact (to 1e-6), but
//!   inside such a bracket, where the pair leaves depends on the
//!   factor itself, it may not be.
//! - The roll origin is the same nominal pair's in both: the FE rolls the
//!   pinion from the position where `kinematics` and the contact table put
//!   roll 0 (`jobs::fe`, `dynamics::setup` reads the same table the same way).
//! - A factor that depends on th1 makes the spring force parametric, as
//!   the lumped model's k(phi) delta is: the contact torque on the pinion
//!   lacks the term -s'(th1) E of the scaled springs' energy E, of relative
//!   size (x / rb) |s'/s| (x the penetration, some um, over tens of mm:
//!   about 1e-4), so a run with a varying table is not energy-conserving
//!   to better than that.
//! - The table is the stiffness of the mounting it was computed in; the
//!   factor makes the contact match it in the mounting being simulated.

use super::contact::{Contact, Motion, StiffnessScale};
use crate::geom::V3;
use crate::spec::FeStiffnessTable;
use rayon::prelude::*;
use serde::Serialize;

/// Rolls per pinion pitch at which the factor is first fitted.
pub const SCALE_NODES: usize = 48;

/// An interval whose mid-roll factor differs from the linear interpolation
/// of its ends by more than this (relative) is split.
pub const REFINE_TOLERANCE: f64 = 2e-3;

/// Narrowest interval split, pinion pitches (a jump in the contact's own
/// stiffness, where a pair leaves over the tip edge, is bracketed this
/// closely).
pub const NARROWEST: f64 = 1e-7;

/// Most fitted rolls per pitch (the refinement stops there).
pub const MOST_NODES: usize = 4096;

/// What the fit found, for the summary.
#[derive(Debug, Clone, Serialize)]
pub struct FeStiffnessInfo {
    /// The table as the file gives it (`fe:PATH`, relative to the parameter file).
    pub table: String,
    /// Rows of the table.
    pub rows: usize,
    /// Gear torque the stiffness is linearised at, N m.
    pub reference_torque_n_m: f64,
    /// The table's mesh stiffness, mean over the first, equally spaced
    /// fitted rolls, N/um.
    pub table_mean_n_per_um: f64,
    /// The contact's own linearised mesh stiffness (factor 1), mean over
    /// the same rolls, N/um.
    pub own_mean_n_per_um: f64,
    /// Smallest and largest factor s (unitless).
    pub factor_range: [f64; 2],
    /// Largest |k_mb / k_fe - 1| at the equally spaced fitted rolls after
    /// the fit (unitless). Rolls inside a jump's bracket (narrower than
    /// [`NARROWEST`] of a pitch) may not fit: where the pair leaves depends
    /// on the factor itself.
    pub fit_error: f64,
    /// Fitted rolls per pinion pitch (after refinement).
    pub nodes: usize,
}

/// The contact's linearised mesh stiffness at pinion roll `th1` (rad) under
/// gear torque `torque` (N m; negative: coast), the centres fixed: the
/// central difference of the gear's contact torque in its lag at the
/// static lag, over `arm`^2 (`arm` the gear's mean base radius, m), N/m.
pub fn linearised_mesh_stiffness(c: &Contact, th1: f64, torque: f64, arm: f64) -> f64 {
    let side = if torque >= 0.0 { 0 } else { 1 };
    let lag = c.static_lag(th1, torque, [V3::zeros(); 2]);
    let touch = c.table.first_touch(th1, side);
    let closed = if side == 0 { lag - touch } else { -lag - touch };
    let h = 1e-3 * closed.abs().max(1e-12);
    let q = |l: f64| {
        let th2 = th1 * c.table.ratio - l;
        c.eval(&Motion::rigid([th1, th2], [0.0, 0.0]), false).torque[1]
    };
    ((q(lag + h) - q(lag - h)) / (2.0 * h)).abs() / (arm * arm)
}

/// One fitted roll: the factor, the contact's own stiffness (N/m), the
/// table's (N/m) and the relative error left.
#[derive(Debug, Clone, Copy)]
struct Node {
    roll: f64,
    factor: f64,
    own: f64,
    target: f64,
    error: f64,
}

/// The factor at roll `th1` that gives `base` the table's stiffness: a
/// secant iteration on log k against log s (k grows as a power of s:
/// exactly 1 for a linear spring, 2/3 for Hertz's x^1.5 at a fixed load).
fn fit_node(
    base: &Contact,
    table: &FeStiffnessTable,
    pitch: f64,
    th1: f64,
    torque: f64,
    arm: f64,
) -> Node {
    let target = table.at(th1, pitch) * 1e3; // N/mm -> N/m
    let k_of = |s: f64| {
        let scale = StiffnessScale::constant(pitch, s);
        let c = Contact {
            scale: Some(&scale),
            ..*base
        };
        linearised_mesh_stiffness(&c, th1, torque, arm)
    };
    let own = k_of(1.0);
    let (mut s, mut k) = (1.0, own);
    let mut power = 1.0;
    for _ in 0..12 {
        if (k / target - 1.0).abs() < 1e-6 || k.is_nan() || k <= 0.0 {
            break;
        }
        let next = s * (target / k).powf(1.0 / power);
        let k_next = k_of(next);
        let p = (k_next / k).ln() / (next / s).ln();
        if p.is_finite() && p > 0.1 {
            power = p;
        }
        (s, k) = (next, k_next);
    }
    Node {
        roll: th1,
        factor: s,
        own,
        target,
        error: (k / target - 1.0).abs(),
    }
}

/// Fits the factor so that the contact `base` (its own factor ignored) has
/// the mesh stiffness of `table` (N/mm against pinion roll) at gear torque
/// `torque` (N m, not 0), `arm` the gear's mean base radius (m), `shown`
/// the table's `fe:PATH`: at [`SCALE_NODES`] equally spaced rolls, then
/// splitting every interval whose mid-roll factor the ends' interpolation
/// misses by more than [`REFINE_TOLERANCE`] (the contact's own stiffness
/// jumps where a pair leaves; the split brackets the jump).
pub fn fit(
    base: &Contact,
    table: &FeStiffnessTable,
    pitch: f64,
    torque: f64,
    arm: f64,
    shown: &str,
) -> (StiffnessScale, FeStiffnessInfo) {
    let node = |th1: f64| fit_node(base, table, pitch, th1, torque, arm);
    let first: Vec<Node> = (0..SCALE_NODES)
        .into_par_iter()
        .map(|i| node(pitch * i as f64 / SCALE_NODES as f64))
        .collect();
    let n = SCALE_NODES as f64;
    let table_mean = first.iter().map(|r| r.target).sum::<f64>() / n;
    let own_mean = first.iter().map(|r| r.own).sum::<f64>() / n;
    let fit_error = first.iter().map(|r| r.error).fold(0.0, f64::max);
    let mut nodes = first;
    // Intervals to check, by their left node's roll (the last wraps to the first + pitch).
    let mut check: Vec<f64> = nodes.iter().map(|r| r.roll).collect();
    while !check.is_empty() && nodes.len() < MOST_NODES {
        let ends = |left: f64, nodes: &[Node]| {
            let i = nodes.partition_point(|r| r.roll < left);
            let a = nodes[i];
            let b = match nodes.get(i + 1) {
                Some(b) => *b,
                None => Node {
                    roll: nodes[0].roll + pitch,
                    ..nodes[0]
                },
            };
            (a, b)
        };
        let mids: Vec<(f64, Node)> = check
            .par_iter()
            .filter_map(|&left| {
                let (a, b) = ends(left, &nodes);
                if b.roll - a.roll <= NARROWEST * pitch {
                    return None;
                }
                let mid = node(0.5 * (a.roll + b.roll));
                let guess = 0.5 * (a.factor + b.factor);
                ((mid.factor / guess - 1.0).abs() > REFINE_TOLERANCE).then_some((a.roll, mid))
            })
            .collect();
        check.clear();
        for (left, mid) in mids {
            check.push(left);
            check.push(mid.roll);
            nodes.push(Node {
                roll: mid.roll.rem_euclid(pitch),
                ..mid
            });
        }
        nodes.sort_by(|a, b| a.roll.total_cmp(&b.roll));
        nodes.dedup_by(|a, b| a.roll == b.roll);
        check = check.iter().map(|r| r.rem_euclid(pitch)).collect();
    }
    let factor: Vec<f64> = nodes.iter().map(|r| r.factor).collect();
    let info = FeStiffnessInfo {
        table: shown.to_string(),
        rows: table.roll_rad.len(),
        reference_torque_n_m: torque,
        table_mean_n_per_um: table_mean * 1e-6,
        own_mean_n_per_um: own_mean * 1e-6,
        factor_range: [
            factor.iter().copied().fold(f64::INFINITY, f64::min),
            factor.iter().copied().fold(0.0, f64::max),
        ],
        fit_error,
        nodes: nodes.len(),
    };
    let scale = StiffnessScale {
        pitch,
        roll: nodes.iter().map(|r| r.roll).collect(),
        factor,
    };
    (scale, info)
}
