//! Penalty contact between the exact flanks, tabulated once per run.
//!
//! The unloaded tooth contact analysis (`kinematics::tca`) gives, for a
//! pinion tooth at roll phi and the gear at its nominal rotation, the gap of
//! each lengthwise row of the drive and coast flanks (the row's smallest,
//! along the profile, including the gear's tip edges) as the gear rotation
//! that closes it. A rotation of the gear about its own axis shifts every
//! such gap by exactly that rotation, so with the gear's lag behind nominal
//! lag = th1 z1/z2 - th2 the gaps at any rotations are
//!   drive: G_d(phi) - lag,   coast: G_c(phi) + lag,
//! and, the pair being periodic in one pinion pitch p1, tooth k at roll th1
//! sees what tooth 0 sees at phi = th1 + k p1. G is tabulated over a window
//! of rolls around the mesh and read by cubic Hermite interpolation
//! (Catmull-Rom tangents, so G and G' are continuous). The penetration of
//! a row is the rotation overlap times the gear's base-cone radius there,
//! rho sin delta_b2 (the spherical involute's normal makes sin db / sin g
//! with the circumferential direction; the project reference sec. 2, as
//! `check` computes the normal backlash):
//!   x_d = r (lag - G_d(phi)),   x_c = r (-lag - G_c(phi)),
//! and the generalised forces are the exact gradient of the penalty
//! potential, Q = -F dx/dq: on the drive side Q1 = -F r (z1/z2 - G_d'),
//! Q2 = F r (by virtual work the same as the normal force's moments).
//!
//! With compliant bearings (`bearings`) the centres move by u1, u2 (pair
//! frame), and a row's penetration grows by the relative displacement along
//! its contact normal n (out of the pinion tooth), tabulated per row and
//! roll beside the gaps (tooth k at roll th1 is, in space, tooth 0 at
//! th1 + k p1, so the table's normal applies as it stands):
//!   x = r (+-lag - G(phi)) + n(phi).(u1 - u2).
//! n is read by linear interpolation between the nodes (not renormalised:
//! the nodes are 1/160 pitch apart, so its length stays 1 within ~1e-7), so
//! that dx/dth1 gains the exact n'(phi).(u1 - u2), and the translations get
//! -F dx/du1 = -F n and -F dx/du2 = +F n: the potential's exact gradient
//! again.

use super::fe_stiffness::StiffnessScale;
use super::forces::ForceLaw;
use super::friction::Friction;
use crate::geom::V3;
use crate::kinematics::tca::{Side, TcaMesh, WarmStart};
use rayon::prelude::*;

/// Table nodes per pinion pitch.
pub const NODES_PER_PITCH: usize = 160;
/// Half-width of the tabulated roll window, pinion pitches.
pub const WINDOW_PITCHES: f64 = 1.6;

/// The tabulated gaps of pinion tooth 0 over its roll window.
#[derive(Debug, Clone)]
pub struct ContactTable {
    /// Pinion pitch, rad.
    pub pitch: f64,
    /// Pinion teeth.
    pub teeth: u32,
    /// z1 / z2.
    pub ratio: f64,
    /// First node's roll, rad.
    pub start: f64,
    /// Node spacing, rad.
    pub step: f64,
    /// Nodes.
    pub nodes: usize,
    /// Rows (slices) per flank.
    pub rows: usize,
    /// Lengthwise fraction of each row (0 toe, 1 heel).
    pub fractions: Vec<f64>,
    /// Gear base-cone radius rho sin delta_b2 of each row, m.
    pub radius: Vec<f64>,
    /// Share of the face of each row (trapezoidal weights, summing to 1).
    pub weight: Vec<f64>,
    /// Smallest of `radius`, m.
    pub min_radius: f64,
    /// Gap, rad of gear rotation, [side][node * rows + row]; infinite: cannot touch.
    gap: [Vec<f64>; 2],
    /// Contact point, pair frame, m.
    point: [Vec<V3>; 2],
    /// Pinion flank normal (out of the pinion tooth: the direction of the force on the gear), pair frame.
    normal: [Vec<V3>; 2],
    /// A lower bound of the interpolated gap over all rows on each node
    /// interval, [side][interval] (lets `eval` skip a tooth side quickly).
    floor: [Vec<f64>; 2],
}

impl ContactTable {
    /// Tabulates `mesh` (nominal mounting or not) for its pinion of `teeth` teeth; `base_sin` = sin delta_b2.
    pub fn build(
        mesh: &TcaMesh,
        teeth: u32,
        pinion_distance: &dyn Fn(f64) -> f64,
        base_sin: f64,
    ) -> ContactTable {
        let pitch = std::f64::consts::TAU / teeth as f64;
        let ratio = mesh.ratio();
        let fractions = mesh.row_fractions().to_vec();
        let rows = fractions.len();
        let step = pitch / NODES_PER_PITCH as f64;
        let half = (WINDOW_PITCHES * NODES_PER_PITCH as f64).round() as usize;
        let nodes = 2 * half + 1;
        let start = -(half as f64) * step;
        let chunk = 24;
        let per_node: Vec<[Vec<Option<crate::kinematics::tca::RowContact>>; 2]> = (0..nodes
            .div_ceil(chunk))
            .into_par_iter()
            .flat_map_iter(|c| {
                let mut warm = [WarmStart::default(), WarmStart::default()];
                (c * chunk..((c + 1) * chunk).min(nodes))
                    .map(|i| {
                        let phi = start + i as f64 * step;
                        let [wd, wc] = &mut warm;
                        [
                            mesh.tooth_rows_at(phi, -phi * ratio, 0, Side::Drive, &mut Some(wd)),
                            mesh.tooth_rows_at(phi, -phi * ratio, 0, Side::Coast, &mut Some(wc)),
                        ]
                    })
                    .collect::<Vec<_>>()
            })
            .collect();
        let mut gap = [
            vec![f64::INFINITY; nodes * rows],
            vec![f64::INFINITY; nodes * rows],
        ];
        let mut point = [
            vec![V3::zeros(); nodes * rows],
            vec![V3::zeros(); nodes * rows],
        ];
        let mut normal = [
            vec![V3::zeros(); nodes * rows],
            vec![V3::zeros(); nodes * rows],
        ];
        for (i, sides) in per_node.iter().enumerate() {
            for (s, side) in sides.iter().enumerate() {
                for (row, rc) in side.iter().enumerate() {
                    if let Some(rc) = rc {
                        let at = i * rows + row;
                        gap[s][at] = rc.gap;
                        point[s][at] = rc.point * 1e-3;
                        normal[s][at] = rc.normal;
                    }
                }
            }
        }
        let radius: Vec<f64> = fractions
            .iter()
            .map(|&t| pinion_distance(t) * base_sin * 1e-3)
            .collect();
        let min_radius = radius.iter().copied().fold(f64::INFINITY, f64::min);
        let weight = (0..rows)
            .map(|r| {
                let w = 1.0 / (rows - 1) as f64;
                if r == 0 || r == rows - 1 {
                    w / 2.0
                } else {
                    w
                }
            })
            .collect();
        let mut table = ContactTable {
            pitch,
            teeth,
            ratio,
            start,
            step,
            nodes,
            rows,
            fractions,
            radius,
            weight,
            min_radius,
            gap,
            point,
            normal,
            floor: [vec![], vec![]],
        };
        for side in 0..2 {
            table.floor[side] = (0..nodes - 1)
                .map(|i| {
                    (0..rows)
                        .map(|row| table.interval_floor(side, row, i))
                        .fold(f64::INFINITY, f64::min)
                })
                .collect();
        }
        table
    }

    /// A lower bound of the Hermite interpolant on node interval `i`: the
    /// basis functions of the tangents stay within 4/27 of zero, so the
    /// curve lies above min(g0, g1) - 0.15 (|m0| + |m1| + 2 |g1 - g0|).
    fn interval_floor(&self, side: usize, row: usize, i: usize) -> f64 {
        let Some((g0, g1, m0, m1)) = self.hermite(side, row, i) else {
            return f64::INFINITY;
        };
        g0.min(g1) - 0.15 * (m0.abs() + m1.abs() + 2.0 * (g1 - g0).abs())
    }

    /// Node values and Catmull-Rom tangents (per node spacing) of interval
    /// `i` of `side`, `row`: (g0, g1, m0, m1); one-sided at the table's ends
    /// or next to unreachable nodes; `None` if either node is unreachable.
    fn hermite(&self, side: usize, row: usize, i: usize) -> Option<(f64, f64, f64, f64)> {
        let g = |j: usize| self.gap[side][j * self.rows + row];
        let (g0, g1) = (g(i), g(i + 1));
        if !(g0.is_finite() && g1.is_finite()) {
            return None;
        }
        let gm = if i > 0 { g(i - 1) } else { f64::NAN };
        let g2 = if i + 2 < self.nodes {
            g(i + 2)
        } else {
            f64::NAN
        };
        let m0 = if gm.is_finite() {
            (g1 - gm) / 2.0
        } else {
            g1 - g0
        };
        let m1 = if g2.is_finite() {
            (g2 - g0) / 2.0
        } else {
            g1 - g0
        };
        Some((g0, g1, m0, m1))
    }

    /// The lower bound of all rows' gaps of `side` near roll `phi`.
    fn floor_at(&self, side: usize, phi: f64) -> f64 {
        let u = (phi - self.start) / self.step;
        if !(0.0..(self.nodes - 1) as f64).contains(&u) {
            return f64::INFINITY;
        }
        self.floor[side][u.floor() as usize]
    }

    /// Most teeth the window holds at once.
    pub fn slots(&self) -> usize {
        ((self.nodes - 1) as f64 * self.step / self.pitch).floor() as usize + 1
    }

    /// Gap and its derivative in roll (rad/rad) of `side` (0 drive, 1 coast), `row` at roll `phi`.
    fn gap_at(&self, side: usize, row: usize, phi: f64) -> (f64, f64) {
        match self.roll_at(phi) {
            Some(at) => self.gap_with(side, row, &at),
            None => (f64::INFINITY, 0.0),
        }
    }

    /// Where roll `phi` falls in the table and the cubic Hermite weights
    /// there, the same for every side and row (so found once per tooth);
    /// `None` outside the table.
    fn roll_at(&self, phi: f64) -> Option<RollAt> {
        let u = (phi - self.start) / self.step;
        if !(0.0..(self.nodes - 1) as f64).contains(&u) {
            return None;
        }
        let i = u.floor() as usize;
        let f = u - i as f64;
        // Cubic Hermite basis on [0, 1] and its derivative.
        let (f2, f3) = (f * f, f * f * f);
        Some(RollAt {
            interval: i,
            value: [
                2.0 * f3 - 3.0 * f2 + 1.0,
                f3 - 2.0 * f2 + f,
                -2.0 * f3 + 3.0 * f2,
                f3 - f2,
            ],
            slope: [
                6.0 * f2 - 6.0 * f,
                3.0 * f2 - 4.0 * f + 1.0,
                -6.0 * f2 + 6.0 * f,
                3.0 * f2 - 2.0 * f,
            ],
        })
    }

    /// [`ContactTable::gap_at`] at a roll found by [`ContactTable::roll_at`].
    fn gap_with(&self, side: usize, row: usize, at: &RollAt) -> (f64, f64) {
        let Some((g0, g1, m0, m1)) = self.hermite(side, row, at.interval) else {
            return (f64::INFINITY, 0.0);
        };
        let [a, b, c, d] = at.value;
        let v = a * g0 + b * m0 + c * g1 + d * m1;
        let [a, b, c, d] = at.slope;
        let dv = a * g0 + b * m0 + c * g1 + d * m1;
        (v, dv / self.step)
    }

    /// Node interval and fraction of roll `phi`, clamped to the table.
    fn interval(&self, phi: f64) -> (usize, f64) {
        let u = ((phi - self.start) / self.step).clamp(0.0, (self.nodes - 1) as f64);
        let i = (u.floor() as usize).min(self.nodes - 2);
        (i, u - i as f64)
    }

    /// Contact point of `side`, `row` at the roll of node interval `at`
    /// ([`ContactTable::interval`]), pair frame, m (linear interpolation).
    fn point_at(&self, side: usize, row: usize, at: (usize, f64)) -> V3 {
        let (i, f) = at;
        let a = i * self.rows + row;
        self.point[side][a] * (1.0 - f) + self.point[side][a + self.rows] * f
    }

    /// Contact normal of `side`, `row` at the roll of node interval `at` and
    /// its derivative in roll (per rad), pair frame: linear interpolation,
    /// not renormalised, so that the derivative is exact.
    fn normal_at(&self, side: usize, row: usize, at: (usize, f64)) -> (V3, V3) {
        let (i, f) = at;
        let a = i * self.rows + row;
        let (n0, n1) = (self.normal[side][a], self.normal[side][a + self.rows]);
        (n0 * (1.0 - f) + n1 * f, (n1 - n0) / self.step)
    }

    /// The smallest normal backlash over one pinion pitch, m: the gear's free
    /// rotation between drive and coast contact (each side's first touch over
    /// every row and tooth), times the base-cone radius `r_mean` (m) of the
    /// mean point, at 64 roll positions.
    pub fn normal_backlash(&self, r_mean: f64) -> f64 {
        (0..64)
            .map(|i| {
                let th = self.pitch * i as f64 / 64.0;
                self.first_touch(th, 0) + self.first_touch(th, 1)
            })
            .fold(f64::INFINITY, f64::min)
            * r_mean
    }

    /// Smallest drive gap over the window at pinion roll `th1` (rad of gear
    /// rotation): the lag at which the first row touches.
    pub fn first_touch(&self, th1: f64, side: usize) -> f64 {
        let mut best = f64::INFINITY;
        self.each_slot(th1, |_, phi| {
            for row in 0..self.rows {
                best = best.min(self.gap_at(side, row, phi).0);
            }
        });
        best
    }

    /// Calls `f(pinion tooth, phi)` for each tooth in the window at roll
    /// `th1` (tooth k sees phi = th1 + k p1), phi ascending.
    fn each_slot(&self, th1: f64, mut f: impl FnMut(u32, f64)) {
        let end = self.start + (self.nodes - 1) as f64 * self.step;
        let mut phi = self.start + (th1 - self.start).rem_euclid(self.pitch);
        let z = self.teeth as f64;
        while phi <= end {
            let k = ((phi - th1) / self.pitch).round().rem_euclid(z) as u32;
            f(k, phi);
            phi += self.pitch;
        }
    }
}

/// A roll's node interval in a [`ContactTable`] and the cubic Hermite
/// weights of (g0, m0, g1, m1) for the gap and its slope there.
#[derive(Debug, Clone, Copy)]
struct RollAt {
    interval: usize,
    value: [f64; 4],
    slope: [f64; 4],
}

/// The contact state at one instant.
#[derive(Debug, Clone, Default)]
pub struct ContactState {
    /// Generalised contact torques on th1 and th2 (normal and friction), N m.
    pub torque: [f64; 2],
    /// Of which friction, N m.
    pub friction_torque: [f64; 2],
    /// Total normal force, N.
    pub normal_force: f64,
    /// Total friction force magnitude, N.
    pub friction_force: f64,
    /// Per window slot (entering first): pinion tooth and its normal force, N (drive + coast).
    pub pairs: Vec<(u32, f64)>,
    /// Force of the pinion on the gear (normal and friction), pair frame, N.
    pub force_on_gear: V3,
    /// Largest penetration, um.
    pub max_penetration_um: f64,
    /// Penalty energy of the springs, J.
    pub energy: f64,
    /// Normal force per lengthwise slice (toe first), summed over teeth and
    /// both flanks, N (details only).
    pub slice_force: Vec<f64>,
}

impl ContactState {
    /// Where along the face the normal force acts: the slices' force-weighted
    /// mean fraction (0 toe, 1 heel); `None` without force.
    pub fn force_centroid(&self, fractions: &[f64]) -> Option<f64> {
        centroid(&self.slice_force, fractions)
    }
}

/// The `forces`-weighted mean of `fractions`; `None` when the forces sum to 0.
pub fn centroid(forces: &[f64], fractions: &[f64]) -> Option<f64> {
    let total: f64 = forces.iter().sum();
    (total > 0.0).then(|| {
        forces
            .iter()
            .zip(fractions)
            .map(|(f, t)| f * t)
            .sum::<f64>()
            / total
    })
}

/// Where the members are and how they move.
#[derive(Debug, Clone, Copy)]
pub struct Motion {
    /// Rotations th1 (pinion about +Z), th2 (gear about -a2), rad.
    pub th: [f64; 2],
    /// Their speeds, rad/s.
    pub w: [f64; 2],
    /// Centre displacements of pinion and gear, pair frame, m (zero on rigid joints).
    pub u: [V3; 2],
    /// Their velocities, pair frame, m/s.
    pub v: [V3; 2],
}

impl Motion {
    /// On rigid joints.
    pub fn rigid(th: [f64; 2], w: [f64; 2]) -> Motion {
        Motion {
            th,
            w,
            u: [V3::zeros(); 2],
            v: [V3::zeros(); 2],
        }
    }
}

/// What the contact needs to know of the pair.
#[derive(Clone, Copy)]
pub struct Contact<'a> {
    /// The table.
    pub table: &'a ContactTable,
    /// One slice's force law per row.
    pub laws: &'a [ForceLaw],
    /// Friction.
    pub friction: Friction,
    /// Gear axis (the direction th2 turns about is its negative), pair frame.
    pub gear_axis: V3,
    /// A point of the pinion axis (direction +Z), pair frame, m (the
    /// mounting offset and axial shift; the gear axis passes through the origin).
    pub pinion_axis_point: V3,
    /// Whether the centres move (compliant bearings).
    pub compliant: bool,
    /// Factor on every slice's spring against pinion roll (the FE mesh
    /// stiffness table, `fe_stiffness`); `None`: the laws as they are.
    pub scale: Option<&'a StiffnessScale>,
}

impl Contact<'_> {
    /// Contact forces in motion `m`; with `detail` also the energy, the
    /// pairs, the slices and the force vector.
    pub fn eval(&self, m: &Motion, detail: bool) -> ContactState {
        let t = self.table;
        let [w1, w2] = m.w;
        let lag = m.th[0] * t.ratio - m.th[1];
        let mut st = ContactState::default();
        if detail {
            st.slice_force = vec![0.0; t.rows];
        }
        let d = m.u[0] - m.u[1];
        let dv = m.v[0] - m.v[1];
        // A translation closes a gap by at most |d|: as a rotation, |d| over the smallest radius.
        let slack = if self.compliant {
            d.norm() / t.min_radius
        } else {
            0.0
        };
        let friction = self.friction.active();
        let axis1 = V3::z();
        let axis2 = -self.gear_axis;
        let stiffen = self.scale.map(|s| s.at(m.th[0]));
        t.each_slot(m.th[0], |k, phi| {
            let mut pair_force = 0.0;
            // Where phi falls between the nodes, for the points and normals
            // (found once per tooth, when a row first needs it).
            let mut interval = None;
            let mut at = || *interval.get_or_insert_with(|| t.interval(phi));
            let roll = t.roll_at(phi);
            // Energy needs every spring; otherwise skip a side that cannot touch.
            let reach = [
                detail || lag + slack > t.floor_at(0, phi),
                detail || -lag + slack > t.floor_at(1, phi),
            ];
            for row in 0..t.rows {
                let r = t.radius[row];
                for (side, &reaches) in reach.iter().enumerate() {
                    if !reaches {
                        continue;
                    }
                    let Some(roll) = &roll else { continue };
                    let (g, dg) = t.gap_with(side, row, roll);
                    if !g.is_finite() {
                        continue;
                    }
                    // sign: +1 drive (x = r (lag - G)), -1 coast (x = r (-lag - G)).
                    let s = if side == 0 { 1.0 } else { -1.0 };
                    let mut x = r * (s * lag - g);
                    let mut dx1 = r * (s * t.ratio - dg);
                    let dx2 = -s * r;
                    let mut normal = None;
                    let mut xdot_u = 0.0;
                    if self.compliant {
                        let (n, dn) = t.normal_at(side, row, at());
                        x += n.dot(&d);
                        dx1 += dn.dot(&d);
                        xdot_u = n.dot(&dv);
                        normal = Some(n);
                    }
                    if x <= 0.0 {
                        continue;
                    }
                    let xdot = dx1 * w1 + dx2 * w2 + xdot_u;
                    let law = &match stiffen {
                        Some(s) => self.laws[row].stiffened(s),
                        None => self.laws[row],
                    };
                    let f = law.force(x * 1e3, xdot * 1e3);
                    st.max_penetration_um = st.max_penetration_um.max(x * 1e6);
                    if detail {
                        st.energy += law.energy(x * 1e3) * 1e-3;
                    }
                    if f <= 0.0 {
                        continue;
                    }
                    st.torque[0] -= f * dx1;
                    st.torque[1] -= f * dx2;
                    st.normal_force += f;
                    pair_force += f;
                    if detail {
                        st.slice_force[row] += f;
                    }
                    if !(detail || friction || self.compliant) {
                        continue;
                    }
                    // With translations the force is -F dx/du = F n with the
                    // interpolated n itself (the potential's gradient); on
                    // rigid joints it is reported along the unit normal.
                    let n = normal.unwrap_or_else(|| t.normal_at(side, row, at()).0.normalize());
                    let mut fg = n * f;
                    if friction {
                        let unit = if self.compliant { n.normalize() } else { n };
                        let p = t.point_at(side, row, at());
                        let arm1 = p - self.pinion_axis_point;
                        let v1 = axis1.cross(&arm1) * w1 + m.v[0];
                        let v2 = axis2.cross(&p) * w2 + m.v[1];
                        let v = v1 - v2;
                        let vt = v - unit * v.dot(&unit);
                        let speed = vt.norm();
                        if speed > 0.0 {
                            let mu = self.friction.coefficient(speed * 1e3);
                            // On the gear along the pinion's slip over it.
                            let ff = vt * (mu * f / speed);
                            let t1 = -arm1.cross(&ff).dot(&axis1);
                            let t2 = p.cross(&ff).dot(&axis2);
                            st.torque[0] += t1;
                            st.torque[1] += t2;
                            st.friction_torque[0] += t1;
                            st.friction_torque[1] += t2;
                            st.friction_force += mu * f;
                            fg += ff;
                        }
                    }
                    st.force_on_gear += fg;
                }
            }
            if detail {
                st.pairs.push((k, pair_force));
            }
        });
        st
    }

    /// The gear lag th1 z1/z2 - th2 (rad) at pinion roll `th1`, the centres
    /// displaced by `u` (pair frame, m), at which the springs carry the gear
    /// torque `torque` (N m; negative: on the coast flanks), by bisection.
    pub fn static_lag(&self, th1: f64, torque: f64, u: [V3; 2]) -> f64 {
        let side = if torque >= 0.0 { 0 } else { 1 };
        let s = if side == 0 { 1.0 } else { -1.0 };
        let touch = self.table.first_touch(th1, side);
        if !touch.is_finite() {
            return 0.0;
        }
        let lag_at = |extra: f64| s * (touch + extra);
        let torque_of = |extra: f64| {
            let th2 = th1 * self.table.ratio - lag_at(extra);
            let m = Motion {
                u,
                ..Motion::rigid([th1, th2], [0.0, 0.0])
            };
            s * self.eval(&m, false).torque[1]
        };
        if torque == 0.0 {
            return lag_at(0.0);
        }
        // Below -|u1 - u2| / r_min no row can touch, whatever the translations.
        let slack = if self.compliant {
            (u[0] - u[1]).norm() / self.table.min_radius
        } else {
            0.0
        };
        let (mut lo, mut hi) = (-slack, 1e-6);
        let mut guard = 0;
        while torque_of(hi) < torque.abs() && guard < 60 {
            lo = hi;
            hi *= 2.0;
            guard += 1;
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if torque_of(mid) < torque.abs() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lag_at(0.5 * (lo + hi))
    }
}
