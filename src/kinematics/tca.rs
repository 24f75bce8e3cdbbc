//! Unloaded tooth contact analysis on the exact analytic flanks.
//!
//! At each pinion roll, the gear is turned from its nominal position
//! (phi2 = -phi1 z1 / z2) until the first point of its drive flank touches the
//! pinion (the gear "lags" by the transmission error), and the free play to
//! the coast flanks is the backlash. Gaps are measured as rotations: a point
//! of one member, seen in the other's frame, keeps its distance from the
//! apex and its polar angle under that member's rotation, so the rotation
//! that brings it onto a flank is its azimuth less the tooth outline's half
//! angle there ([`Outline`]). The pinion's drive and coast flanks are sampled
//! along lengthwise rows, and on each row the smallest gap is found along the
//! profile (a coarse scan, then golden-section search); the gear's flanks
//! likewise against the pinion, so tip-edge contact on either member is seen.
//!
//! Conventions: the pinion turns positively about +Z and drives with its +
//! (left, mirror) flank; the gear's flank on its + side receives. Angles in
//! rad, lengths in mm.

use super::mounting::{Mounting, Placement};
use super::outline::{Outline, Place};
use crate::geom::{azimuth, minimize_brent, minimize_scanned, mirror_y, polar, rotate_z, V3};
use crate::tooth::Tooth;
use serde::Serialize;

/// One flank of one member, sampled as rows along the face width.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The flank that transmits the drive (the + side of either member).
    Drive,
    /// The opposite flank, where the backlash is.
    Coast,
}

/// Where the first contact of a step is.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ContactPoint {
    /// Pinion tooth (0-based, in the pinion's own numbering).
    pub pinion_tooth: u32,
    /// Lengthwise fraction of the row (0 toe, 1 heel).
    pub t: f64,
    /// Distance of the contact point from the pinion apex, mm.
    pub distance: f64,
    /// Polar angle of the contact point on the pinion (from its axis), rad.
    pub polar: f64,
}

/// Results of one pinion roll position.
#[derive(Debug, Clone, Serialize)]
pub struct StepResult {
    /// Pinion roll, rad.
    pub pinion_roll: f64,
    /// Gear lag behind its nominal position at drive contact, rad of gear
    /// rotation (the unloaded transmission error).
    pub transmission_error: f64,
    /// Free rotation of the gear between drive and coast contact, rad.
    pub backlash_angle: f64,
    /// Smallest normal distance between the coast flanks at drive contact, mm.
    pub normal_backlash: f64,
    /// Smallest normal distance between any facing flanks with the gear at
    /// its nominal position (before closing the drive gap), mm: what a
    /// distance query between the two solids in mesh position measures.
    pub flank_clearance: f64,
    /// Pinion teeth whose drive gap is within the contact tolerance.
    pub pairs_in_contact: Vec<u32>,
    /// Contact points on the pinion's drive flank (one per row in contact).
    pub contact: Vec<ContactPoint>,
    /// Smallest clearance between the pinion's tip and the gear's root, and
    /// the gear's tip and the pinion's root, mm (negative: interference).
    pub tip_root_clearance: [f64; 2],
    /// Where the drive gap is smallest.
    pub drive_at: Extreme,
    /// Where the coast gap is smallest.
    pub coast_at: Extreme,
}

/// Gap of a point (seen in the other member's frame) to that member's
/// flanks, as the other member's rotation that closes it, rad: for the +
/// rotation (its + flank) and the - rotation (its - flank).
fn gaps(outline: &Outline, x: &V3) -> Option<(f64, f64)> {
    match outline.place(x) {
        Place::Clear => None,
        Place::Inside { depth } => {
            let r = (x.x * x.x + x.y * x.y).sqrt().max(1e-9);
            Some((-depth / r, -depth / r))
        }
        Place::Space { rel, h, .. } => {
            let p = outline.pitch;
            Some(if rel > 0.0 {
                (rel - h, p - h - rel)
            } else {
                (rel + p - h, -rel - h)
            })
        }
    }
}

/// Where each row's smallest gap lay at the previous roll position, keyed
/// by (of gear, drive side, tooth, row): the flank parameter.
#[derive(Debug, Default)]
pub struct WarmStart {
    // Looked up, never iterated: the hasher cannot change a result.
    last: rustc_hash::FxHashMap<(bool, bool, u32, usize), f64>,
}

/// A row's smallest gap and its flank parameter, if any point of the row can touch.
type RowMin = Option<(f64, f64)>;

/// The two members with their outlines.
pub struct TcaMesh<'a> {
    /// Lengthwise fractions of the sampled rows, toe (0) to heel (1).
    rows: Vec<f64>,
    /// Flank parameter range [start, tip] of each row, per member.
    ranges: [Vec<(f64, f64)>; 2],
    pinion: &'a Tooth,
    gear: &'a Tooth,
    outlines: [Outline; 2],
    shaft_angle: f64,
    mounting: Mounting,
    ratio: f64,
    /// (sin, cos) of k times the pitch, per member and tooth k.
    turns: [Vec<(f64, f64)>; 2],
}

/// Contact tolerance: a pair carries when its gap is within this of the
/// smallest, rad (far below any modification a user would apply).
const CONTACT_TOL: f64 = 1e-8;

impl<'a> TcaMesh<'a> {
    /// The pair of teeth in the given mounting, sampled on `rows` (>= 2)
    /// lengthwise rows per flank.
    pub fn new(
        pinion: &'a Tooth,
        gear: &'a Tooth,
        shaft_angle: f64,
        mounting: Mounting,
        rows: usize,
    ) -> TcaMesh<'a> {
        let rows: Vec<f64> = (0..rows.max(2))
            .map(|i| i as f64 / (rows.max(2) - 1) as f64)
            .collect();
        let range = |t: &Tooth| {
            rows.iter()
                .map(|&r| (t.profile.flank_start, t.tip_at(r).flank_param))
                .collect()
        };
        TcaMesh {
            ranges: [range(pinion), range(gear)],
            rows,
            pinion,
            gear,
            outlines: [Outline::new(pinion), Outline::new(gear)],
            shaft_angle,
            mounting,
            ratio: pinion.teeth as f64 / gear.teeth as f64,
            turns: [pinion, gear].map(|t| {
                (0..t.teeth)
                    .map(|k| (k as f64 * t.pitch()).sin_cos())
                    .collect()
            }),
        }
    }

    fn placement(&self, phi1: f64, phi2: f64) -> Placement {
        Placement::new(
            self.shaft_angle,
            self.gear.teeth,
            &self.mounting,
            phi1,
            phi2,
        )
    }

    /// Flank point of `tooth` of a member: drive flank = + side (mirror of the
    /// right flank), coast = right flank, at flank parameter u, row t.
    fn flank_point(tooth: &Tooth, side: Side, k: u32, u: f64, t: f64) -> V3 {
        let x = tooth.right_flank(u, t);
        let x = if side == Side::Drive { mirror_y(&x) } else { x };
        if k == 0 {
            x
        } else {
            rotate_z(&x, k as f64 * tooth.pitch())
        }
    }

    /// Gap of one flank point, as a gear rotation (rad); `None` if no rotation reaches it.
    fn point_gap(
        &self,
        pl: &Placement,
        of_gear: bool,
        side: Side,
        k: u32,
        u: f64,
        t: f64,
    ) -> Option<f64> {
        let tooth = if of_gear { self.gear } else { self.pinion };
        let other = &self.outlines[if of_gear { 0 } else { 1 }];
        let scale = if of_gear { self.ratio } else { 1.0 };
        // Self::flank_point, with the tooth's turn from the table.
        let x = tooth.right_flank(u, t);
        let x = if side == Side::Drive { mirror_y(&x) } else { x };
        let (sk, ck) = self.turns[of_gear as usize][k as usize];
        let x = V3::new(ck * x.x - sk * x.y, sk * x.x + ck * x.y, x.z);
        let y = if of_gear {
            pl.gear_to_pinion(&x)
        } else {
            pl.pinion_to_gear(&x)
        };
        gaps(other, &y).map(|(plus, minus)| scale * if side == Side::Drive { plus } else { minus })
    }

    /// Smallest gap along one row of one flank of one tooth, with its flank
    /// parameter: the other member's rotation that closes it, expressed as a
    /// gear rotation (rad).
    fn row_gap(
        &self,
        pl: &Placement,
        of_gear: bool,
        side: Side,
        k: u32,
        row: usize,
        warm: &mut Option<&mut WarmStart>,
    ) -> Option<(f64, f64)> {
        let t = self.rows[row];
        let (u0, u1) = self.ranges[of_gear as usize][row];
        let f = |u: f64| {
            self.point_gap(pl, of_gear, side, k, u, t)
                .unwrap_or(f64::INFINITY)
        };
        // Near a minimum the gap is quadratic in u: 1e-7 of the range in u is
        // ~1e-14 of it in the gap.
        let tol = 1e-7 * (u1 - u0).abs().max(1e-12);
        let key = (of_gear, side == Side::Drive, k, row);
        // From the previous roll position the minimum moves little: search a
        // narrow bracket around it, and the range's ends (where it jumps when
        // the contact reaches an edge); fall back to the full search when the
        // result sits on the bracket's side.
        if let Some(&u_prev) = warm.as_ref().and_then(|w| w.last.get(&key)) {
            let w = 0.06 * (u1 - u0);
            let (lo, hi) = ((u_prev - w).max(u0.min(u1)), (u_prev + w).min(u0.max(u1)));
            let (u, v) = minimize_brent(f, lo, hi, tol);
            let inside = (u - lo).abs() > 10.0 * tol || lo == u0.min(u1);
            let inside = inside && ((hi - u).abs() > 10.0 * tol || hi == u0.max(u1));
            if v.is_finite() && inside {
                let (fa, fb) = (f(u0), f(u1));
                let best = [(v, u), (fa, u0), (fb, u1)]
                    .into_iter()
                    .fold((f64::INFINITY, u), |a, b| if b.0 < a.0 { b } else { a });
                if let Some(w) = warm.as_mut() {
                    w.last.insert(key, best.1);
                }
                return Some(best);
            }
        }
        let (u, v) = minimize_scanned(f, u0, u1, 6, tol)?;
        let found = (v, u);
        if let Some(w) = warm.as_mut() {
            w.last.insert(key, found.1);
        }
        Some(found)
    }

    /// The drive-side gap of one row of pinion tooth `k` at pinion roll `phi1`
    /// (gear nominal), as gear rotation, rad.
    pub fn drive_row_gap(&self, phi1: f64, k: u32, row: usize) -> Option<f64> {
        let pl = self.placement(phi1, -phi1 * self.ratio);
        self.row_gap(&pl, false, Side::Drive, k, row, &mut None)
            .map(|(v, _)| v)
    }

    /// The unloaded separation of one point of pinion tooth `k`'s drive flank
    /// (flank parameter `u`, lengthwise fraction `t`) from the gear's drive
    /// flank at pinion roll `phi1` (gear at nominal, -phi1 z1/z2), as the gear
    /// rotation that closes it, rad (negative: overlap); `None` when no gear
    /// rotation reaches the point (beyond the gear's tip cone or face). Times
    /// rho sin db (the base-cone radius at the point) it is the normal gap, mm.
    pub fn drive_point_gap(&self, phi1: f64, k: u32, u: f64, t: f64) -> Option<f64> {
        let pl = self.placement(phi1, -phi1 * self.ratio);
        self.point_gap(&pl, false, Side::Drive, k, u, t)
    }

    /// Teeth of a member within `zone` (rad) of the mesh plane (+X of the
    /// pair frame), judged by the azimuth of each tooth's mean pitch point.
    fn teeth_in_zone(&self, pl: &Placement, of_gear: bool) -> Vec<u32> {
        let tooth = if of_gear { self.gear } else { self.pinion };
        let d = tooth.ends.pitch_angle;
        let centre = V3::new(d.sin(), 0.0, d.cos()) * tooth.ends.along(d, 0.5);
        // The contact zone spans about the contact ratio in pitches; 1.3 pitches
        // either side of the mesh plane keeps every tooth that can touch.
        let zone = 1.3 * self.pinion.pitch();
        (0..tooth.teeth)
            .filter(|&k| {
                let c = rotate_z(&centre, k as f64 * tooth.pitch());
                let w = if of_gear {
                    pl.gear_to_world(&c)
                } else {
                    pl.pinion_to_world(&c)
                };
                azimuth(&w).abs() < zone
            })
            .collect()
    }

    /// The contact state at pinion roll `phi1`.
    pub fn at(&self, phi1: f64) -> StepResult {
        self.at_warm(phi1, &mut None)
    }

    /// [`TcaMesh::at`], starting each row's search where `warm` (the previous
    /// roll position's results) says the minimum was; updates `warm`.
    pub fn at_warm(&self, phi1: f64, warm: &mut Option<&mut WarmStart>) -> StepResult {
        let phi2n = -phi1 * self.ratio;
        let pl = self.placement(phi1, phi2n);
        let ts = &self.rows;
        let pinion_teeth = self.teeth_in_zone(&pl, false);
        let gear_teeth = self.teeth_in_zone(&pl, true);

        let mut drive = Extreme::none();
        let mut coast = Extreme::none();
        // Pinion drive rows, kept per tooth for the contact pattern.
        let mut pinion_rows: Vec<(u32, Vec<RowMin>)> = vec![];
        // Coast rows: (gap, distance of the row's closest point from the apex).
        let mut coast_rows: Vec<(f64, f64)> = vec![];
        for &k in &pinion_teeth {
            let mut rows_at = vec![];
            for (row, &t) in ts.iter().enumerate() {
                let r = self.row_gap(&pl, false, Side::Drive, k, row, warm);
                if let Some((v, u)) = r {
                    drive.offer(v, false, k, Side::Drive, t, u);
                }
                rows_at.push(r);
                if let Some((v, u)) = self.row_gap(&pl, false, Side::Coast, k, row, warm) {
                    coast.offer(v, false, k, Side::Coast, t, u);
                    coast_rows.push((v, self.pinion.right_flank(u, t).norm()));
                }
            }
            pinion_rows.push((k, rows_at));
        }
        // The gear's flanks against the pinion: interior contacts are found from
        // the pinion side; what only the gear side sees is its tip edge.
        for &j in &gear_teeth {
            for (row, &t) in ts.iter().enumerate() {
                let u = self.ranges[1][row].1;
                for side in [Side::Drive, Side::Coast] {
                    if let Some(v) = self.point_gap(&pl, true, side, j, u, t) {
                        match side {
                            Side::Drive => drive.offer(v, true, j, side, t, u),
                            Side::Coast => coast.offer(v, true, j, side, t, u),
                        }
                    }
                }
            }
        }
        let mut contact = vec![];
        let mut pairs = vec![];
        for (k, rows_at) in &pinion_rows {
            let mut carries = false;
            for (i, r) in rows_at.iter().enumerate() {
                if let Some((v, u)) = r {
                    if *v - drive.value <= CONTACT_TOL {
                        carries = true;
                        let x = self.pinion.right_flank(*u, ts[i]);
                        contact.push(ContactPoint {
                            pinion_tooth: *k,
                            t: ts[i],
                            distance: x.norm(),
                            polar: polar(&x),
                        });
                    }
                }
            }
            if carries {
                pairs.push(*k);
            }
        }
        // Contact made by the gear's tip edge: name the pinion tooth it meets
        // (the nearest tooth centre below the point's azimuth in the pinion frame).
        if drive.of_gear {
            let x = Self::flank_point(self.gear, Side::Drive, drive.tooth, drive.u, drive.t);
            let y = pl.gear_to_pinion(&x);
            let p1 = self.pinion.pitch();
            let k = (azimuth(&y) / p1)
                .floor()
                .rem_euclid(self.pinion.teeth as f64) as u32;
            if !pairs.contains(&k) {
                pairs.push(k);
                pairs.sort_unstable();
            }
        }
        let backlash_angle = drive.value + coast.value;
        // Normal backlash: rotation gap times the base-cone radius at the
        // point, rho sin db (the spherical involute's normal makes sin db /
        // sin g with the circumferential direction; ref sec. 2).
        let sb = self.gear.profile.base_angle.sin();
        let flank_clearance = {
            let mut worst = f64::INFINITY;
            for (_, rows_at) in &pinion_rows {
                for (i, r) in rows_at.iter().enumerate() {
                    if let Some((v, u)) = r {
                        worst = worst.min(v * self.pinion.right_flank(*u, ts[i]).norm() * sb);
                    }
                }
            }
            for (v, rho) in &coast_rows {
                worst = worst.min(v * rho * sb);
            }
            worst
        };
        let normal_backlash = coast_rows
            .iter()
            .map(|(v, rho)| (v + drive.value) * rho * sb)
            .fold(f64::INFINITY, f64::min);
        let tip_root_clearance = [
            self.tip_root(&pl, false, &pinion_teeth),
            self.tip_root(&pl, true, &gear_teeth),
        ];
        StepResult {
            pinion_roll: phi1,
            transmission_error: drive.value,
            backlash_angle,
            normal_backlash,
            flank_clearance,
            pairs_in_contact: pairs,
            contact,
            tip_root_clearance,
            drive_at: drive,
            coast_at: coast,
        }
    }

    /// Smallest distance from a member's tip line (mid tip land, every row)
    /// to the other member's root cone, mm; negative when below it.
    fn tip_root(&self, pl: &Placement, of_gear: bool, teeth: &[u32]) -> f64 {
        let tooth = if of_gear { self.gear } else { self.pinion };
        let other = if of_gear { self.pinion } else { self.gear };
        let root = other.profile.root_polar;
        let mut worst = f64::INFINITY;
        for &k in teeth {
            for &t in &self.rows {
                let tip = tooth.tip_at(t);
                let x = rotate_z(
                    &(crate::geom::direction(tip.polar, 0.0) * tip.distance),
                    k as f64 * tooth.pitch(),
                );
                let y = if of_gear {
                    pl.gear_to_pinion(&x)
                } else {
                    pl.pinion_to_gear(&x)
                };
                let rho = y.norm();
                let g = polar(&y);
                let ends = &other.ends;
                if rho < ends.toe(g) - 1e-7 || rho > ends.heel(g) + 1e-7 {
                    continue;
                }
                worst = worst.min(rho * (g - root));
            }
        }
        worst
    }
}

/// The smallest gap of a kind in one step, and where it is.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Extreme {
    /// The gap, rad of gear rotation (negative: overlap).
    pub value: f64,
    /// Whether the point is on the gear (else on the pinion).
    pub of_gear: bool,
    /// Tooth of that member.
    pub tooth: u32,
    /// Flank of that member.
    pub side: Side,
    /// Lengthwise fraction of the row.
    pub t: f64,
    /// Flank parameter along the profile.
    pub u: f64,
}

impl Extreme {
    fn none() -> Extreme {
        Extreme {
            value: f64::INFINITY,
            of_gear: false,
            tooth: 0,
            side: Side::Drive,
            t: 0.0,
            u: 0.0,
        }
    }

    fn offer(&mut self, value: f64, of_gear: bool, tooth: u32, side: Side, t: f64, u: f64) {
        if value < self.value {
            *self = Extreme {
                value,
                of_gear,
                tooth,
                side,
                t,
                u,
            };
        }
    }
}

/// One lengthwise row's closest approach at given rotations
/// ([`TcaMesh::tooth_rows_at`]).
#[derive(Debug, Clone, Copy)]
pub struct RowContact {
    /// Gap, as the gear rotation that closes it, rad (negative: overlap).
    pub gap: f64,
    /// The pinion's point of closest approach, pair frame, mm (for a gear
    /// tip-edge contact: the gear's tip point).
    pub point: V3,
    /// Unit normal of the pinion flank there, pair frame, out of the pinion tooth.
    pub normal: V3,
}

impl TcaMesh<'_> {
    /// Lengthwise fractions of the sampled rows, toe (0) to heel (1).
    pub fn row_fractions(&self) -> &[f64] {
        &self.rows
    }

    /// Pinion teeth over gear teeth.
    pub fn ratio(&self) -> f64 {
        self.ratio
    }

    /// Per row of pinion tooth `k`'s flank `side`, with the pinion at roll
    /// `phi1` and the gear at its own rotation `phi2` (as [`Placement::new`]
    /// takes them; nominal is -phi1 z1/z2), the smallest gap of that row and
    /// of the gear tip edges on the same row that meet tooth `k` (the tooth
    /// nearest the tip point's azimuth in the pinion frame). `None`: nothing
    /// of the row can touch.
    pub fn tooth_rows_at(
        &self,
        phi1: f64,
        phi2: f64,
        k: u32,
        side: Side,
        warm: &mut Option<&mut WarmStart>,
    ) -> Vec<Option<RowContact>> {
        let pl = self.placement(phi1, phi2);
        let p1 = self.pinion.pitch();
        let normal_at = |u: f64| {
            let n = self.pinion.right_flank_normal(u);
            let n = if side == Side::Drive { mirror_y(&n) } else { n };
            pl.pinion_to_world(&rotate_z(&n, k as f64 * p1)) - pl.pinion_to_world(&V3::zeros())
        };
        let mut out: Vec<Option<RowContact>> = (0..self.rows.len())
            .map(|row| {
                self.row_gap(&pl, false, side, k, row, warm)
                    .map(|(gap, u)| {
                        let x = Self::flank_point(self.pinion, side, k, u, self.rows[row]);
                        RowContact {
                            gap,
                            point: pl.pinion_to_world(&x),
                            normal: normal_at(u),
                        }
                    })
            })
            .collect();
        // Gear tip edges near tooth k: the gear teeth whose mean pitch point
        // lies within 2.5 pinion pitches of tooth k's azimuth.
        let d = self.gear.ends.pitch_angle;
        let centre = V3::new(d.sin(), 0.0, d.cos()) * self.gear.ends.along(d, 0.5);
        let own = azimuth(&pl.pinion_to_world(&rotate_z(&V3::x(), k as f64 * p1)));
        for j in 0..self.gear.teeth {
            let c = pl.gear_to_world(&rotate_z(&centre, j as f64 * self.gear.pitch()));
            let da = (azimuth(&c) - own + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            if da.abs() > 2.5 * p1 {
                continue;
            }
            for (row, &t) in self.rows.iter().enumerate() {
                let u = self.ranges[1][row].1;
                let Some(v) = self.point_gap(&pl, true, side, j, u, t) else {
                    continue;
                };
                let x = Self::flank_point(self.gear, side, j, u, t);
                let y = pl.gear_to_pinion(&x);
                let meets = (azimuth(&y) / p1)
                    .round()
                    .rem_euclid(self.pinion.teeth as f64) as u32;
                if meets != k {
                    continue;
                }
                let better = out[row].is_none_or(|r| v < r.gap);
                if better {
                    let n = out[row]
                        .map_or_else(|| normal_at(self.pinion.profile.flank_start), |r| r.normal);
                    out[row] = Some(RowContact {
                        gap: v,
                        point: pl.gear_to_world(&x),
                        normal: n,
                    });
                }
            }
        }
        out
    }
}
