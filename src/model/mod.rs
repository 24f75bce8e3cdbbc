//! The faces of one whole gear, each an exact map from the unit square.
//!
//! Tooth `k` (centred at azimuth `k * 2 pi / z`) contributes six ring faces in
//! order of increasing azimuth ([`RingFace`]), each parametrised by `s` across
//! the profile and `t` along the face width (0 toe, 1 heel); below each ring
//! face, the heel and toe faces run down to the rim (`w` = 0 at the rim, 1 at
//! the tooth outline). The blank's faces revolve the segments of its section.
//! Every consumer (B-rep fit, mesh, mass properties) samples these same maps,
//! so they cannot disagree about the shape.

pub mod blank;

use crate::design::{Member, PairDesign};
use crate::geom::{azimuth, direction, mirror_y, polar, rotate_z, V3};
use crate::spec::PairSpec;
use crate::tooth::{ProfileError, Tooth};
pub use blank::{BlankError, BlankSection, KeywaySlot, LoopPiece};

/// The faces of one tooth pitch, in order of increasing azimuth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RingFace {
    /// Generated fillet below the right flank.
    RightFillet,
    /// Right (negative azimuth) flank.
    RightFlank,
    /// Top land on the tip cone.
    Tip,
    /// Left flank.
    LeftFlank,
    /// Fillet below the left flank.
    LeftFillet,
    /// Root land from this tooth's left fillet to the next tooth's right fillet.
    RootLand,
}

/// The ring faces in order of increasing azimuth.
pub const RING: [RingFace; 6] = [
    RingFace::RightFillet,
    RingFace::RightFlank,
    RingFace::Tip,
    RingFace::LeftFlank,
    RingFace::LeftFillet,
    RingFace::RootLand,
];

impl RingFace {
    /// Name used in STEP face names and reports.
    pub fn name(self) -> &'static str {
        match self {
            RingFace::RightFillet => "fillet_right",
            RingFace::RightFlank => "flank_right",
            RingFace::Tip => "tip",
            RingFace::LeftFlank => "flank_left",
            RingFace::LeftFillet => "fillet_left",
            RingFace::RootLand => "root",
        }
    }
}

/// Which end of the face width.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    /// Inner end (front cone or inner sphere), t = 0.
    Toe,
    /// Outer end (back cone or outer sphere), t = 1.
    Heel,
}

impl End {
    /// Lengthwise fraction of this end.
    pub fn t(self) -> f64 {
        match self {
            End::Toe => 0.0,
            End::Heel => 1.0,
        }
    }
    /// Name used in STEP face names.
    pub fn name(self) -> &'static str {
        match self {
            End::Toe => "toe",
            End::Heel => "heel",
        }
    }
}

/// Why a gear model cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The tooth outline failed.
    #[error(transparent)]
    Profile(#[from] ProfileError),
    /// The blank does not fit.
    #[error(transparent)]
    Blank(#[from] BlankError),
}

/// One member's exact model.
#[derive(Debug, Clone)]
pub struct GearModel {
    /// Pinion or gear.
    pub member: Member,
    /// The analytic tooth.
    pub tooth: Tooth,
    /// The blank.
    pub blank: BlankSection,
}

impl GearModel {
    /// Builds the model of `member` from the pair's design and spec.
    pub fn new(pair: &PairDesign, spec: &PairSpec, member: Member) -> Result<Self, ModelError> {
        let md = pair.member(member);
        let blank_spec = match member {
            Member::Pinion => &spec.pinion,
            Member::Gear => &spec.gear,
        };
        let tooth = Tooth::new(pair, md, spec.pair.profile, spec.pair.end_faces)?;
        let tooth = if blank_spec.crowning > 0.0 || blank_spec.profile_relief > 0.0 {
            // The relief runs from relief_start of the addendum above the pitch
            // cone to the tip (taken at mid-face).
            let d = md.pitch_angle;
            let tip = tooth.tip_at(0.5).polar;
            let mods = crate::tooth::FlankMods {
                crowning: blank_spec.crowning,
                relief: blank_spec.profile_relief,
                relief_from: d + blank_spec.relief_start * (tip - d),
                relief_to: tip,
            };
            tooth.with_mods(mods, member.name())?
        } else {
            tooth
        };
        let blank = BlankSection::new(pair, md, &tooth, blank_spec)?;
        Ok(GearModel {
            member,
            tooth,
            blank,
        })
    }

    /// Number of teeth.
    pub fn teeth(&self) -> usize {
        self.tooth.teeth as usize
    }

    /// Rotation of tooth `k` about +Z, rad.
    pub fn tooth_angle(&self, k: usize) -> f64 {
        k as f64 * self.tooth.pitch()
    }

    /// Point of ring face `face` of tooth 0, mm.
    pub fn ring_point(&self, face: RingFace, s: f64, t: f64) -> V3 {
        let tooth = &self.tooth;
        let prof = &tooth.profile;
        match face {
            RingFace::RightFillet => {
                let phi =
                    prof.fillet_root_roll + s * (prof.fillet_end_roll - prof.fillet_root_roll);
                tooth.right_fillet(phi, t)
            }
            RingFace::RightFlank => {
                let tip = tooth.tip_at(t);
                let u = prof.flank_start + s * (tip.flank_param - prof.flank_start);
                tooth.right_flank(u, t)
            }
            RingFace::Tip => {
                let tip = tooth.tip_at(t);
                let a = azimuth(&prof.flank_point(tip.flank_param))
                    + tooth.mod_angle(tip.polar, t, true);
                direction(tip.polar, a * (1.0 - 2.0 * s)) * tip.distance
            }
            RingFace::LeftFlank => mirror_y(&self.ring_point(RingFace::RightFlank, 1.0 - s, t)),
            RingFace::LeftFillet => mirror_y(&self.ring_point(RingFace::RightFillet, 1.0 - s, t)),
            RingFace::RootLand => {
                let a_r = -prof.root_half_azimuth() - tooth.mod_angle(prof.root_polar, t, false);
                let a = a_r + s * (tooth.pitch() - 2.0 * a_r);
                let g = prof.root_polar;
                direction(g, a) * tooth.ends.along(g, t)
            }
        }
    }

    /// Unit outward normal of ring face `face` of tooth 0 at (s, t), by
    /// central differences of the exact map (one-sided at the borders); the
    /// step 1e-6 leaves an error near 1e-10 rad on these smooth maps.
    pub fn ring_normal(&self, face: RingFace, s: f64, t: f64) -> V3 {
        let h = 1e-6;
        let span = |x: f64| ((x - h).max(0.0), (x + h).min(1.0));
        let (s0, s1) = span(s);
        let (t0, t1) = span(t);
        let ds = (self.ring_point(face, s1, t) - self.ring_point(face, s0, t)) / (s1 - s0);
        let dt = (self.ring_point(face, s, t1) - self.ring_point(face, s, t0)) / (t1 - t0);
        ds.cross(&dt).normalize() * self.ring_orientation(face)
    }

    /// Point of the end face below ring face `face` of tooth 0: at `w` = 1 the
    /// ring face's end point, at `w` = 0 the rim, along the end face's meridian.
    pub fn end_point(&self, end: End, face: RingFace, s: f64, w: f64) -> V3 {
        let top = self.ring_point(face, s, end.t());
        if w == 1.0 {
            return top;
        }
        let a = azimuth(&top);
        let r_top = top.xy().norm();
        let r_rim = match end {
            End::Heel => self.blank.heel_rim_radius,
            End::Toe => self.blank.toe_rim_radius,
        };
        let r = r_rim + w * (r_top - r_rim);
        let z = self.tooth.ends.z_at_radius(end.t(), r);
        V3::new(r * a.cos(), r * a.sin(), z)
    }

    /// Point of the blank face revolved from section segment `seg` (from
    /// point `seg` to `seg + 1`), at azimuth `a` (rad) and fraction `w` along it.
    pub fn blank_point(&self, seg: usize, a: f64, w: f64) -> V3 {
        let p = self.blank.section[seg];
        let q = self.blank.section[seg + 1];
        let r = p[0] + w * (q[0] - p[0]);
        let z = p[1] + w * (q[1] - p[1]);
        V3::new(r * a.cos(), r * a.sin(), z)
    }

    /// Number of segments of the blank section.
    pub fn blank_segments(&self) -> usize {
        self.blank.section.len() - 1
    }

    /// Whether blank segment `seg` is perpendicular to the axis (a plane annulus).
    pub fn blank_segment_is_plane(&self, seg: usize) -> bool {
        self.blank.section[seg][1] == self.blank.section[seg + 1][1]
    }

    /// +1 if the blank segment's revolved face, parametrised by (azimuth, w),
    /// has its natural normal d/da x d/dw pointing out of the material, else -1.
    pub fn blank_orientation(&self, seg: usize) -> f64 {
        let n = self.blank_natural_normal(seg);
        let p = self.blank.section[seg];
        let q = self.blank.section[seg + 1];
        // The section runs counter-clockwise in (r, z): outward is (dz, -dr).
        let out = V3::new(q[1] - p[1], 0.0, -(q[0] - p[0]));
        n.dot(&out).signum()
    }

    fn blank_natural_normal(&self, seg: usize) -> V3 {
        let h = 1e-6;
        let du = (self.blank_point(seg, h, 0.5) - self.blank_point(seg, -h, 0.5)) / (2.0 * h);
        let dw =
            (self.blank_point(seg, 0.0, 0.5 + h) - self.blank_point(seg, 0.0, 0.5 - h)) / (2.0 * h);
        du.cross(&dw)
    }

    /// +1 if ring face `face` has its natural normal d/ds x d/dt pointing out
    /// of the material, else -1.
    pub fn ring_orientation(&self, face: RingFace) -> f64 {
        let h = 1e-6;
        let p = self.ring_point(face, 0.5, 0.5);
        let ds =
            (self.ring_point(face, 0.5 + h, 0.5) - self.ring_point(face, 0.5 - h, 0.5)) / (2.0 * h);
        let dt =
            (self.ring_point(face, 0.5, 0.5 + h) - self.ring_point(face, 0.5, 0.5 - h)) / (2.0 * h);
        let n = ds.cross(&dt);
        let e_az = V3::z().cross(&p).normalize();
        let g = polar(&p);
        let e_polar = rotate_z(&V3::new(g.cos(), 0.0, -g.sin()), azimuth(&p));
        let out = match face {
            RingFace::RightFillet | RingFace::RightFlank => -e_az,
            RingFace::LeftFlank | RingFace::LeftFillet => e_az,
            RingFace::Tip | RingFace::RootLand => e_polar,
        };
        n.dot(&out).signum()
    }

    /// +1 if the end face below `face`, parametrised by (s, w), has its natural
    /// normal pointing out of the material (away from the apex at the heel,
    /// toward it at the toe), else -1.
    pub fn end_orientation(&self, end: End, face: RingFace) -> f64 {
        let h = 1e-6;
        let p = self.end_point(end, face, 0.5, 0.5);
        let ds = (self.end_point(end, face, 0.5 + h, 0.5)
            - self.end_point(end, face, 0.5 - h, 0.5))
            / (2.0 * h);
        let dw = (self.end_point(end, face, 0.5, 0.5 + h)
            - self.end_point(end, face, 0.5, 0.5 - h))
            / (2.0 * h);
        let sign = match end {
            End::Heel => 1.0,
            End::Toe => -1.0,
        };
        ds.cross(&dw).dot(&p).signum() * sign
    }
}

/// Both members' models of a pair. An undercut refusal carries the
/// smallest profile shift that clears it ([`clearing_shift`]).
pub fn pair_models(pair: &PairDesign, spec: &PairSpec) -> Result<[GearModel; 2], ModelError> {
    let build = |member| {
        GearModel::new(pair, spec, member).map_err(|e| match e {
            ModelError::Profile(ProfileError::Undercut {
                member: name,
                depth_um,
                ..
            }) => ModelError::Profile(ProfileError::Undercut {
                member: name,
                depth_um,
                clearing_shift: clearing_shift(spec, member),
            }),
            e => e,
        })
    };
    Ok([build(Member::Pinion)?, build(Member::Gear)?])
}

/// The smallest change of `pair.profile_shift`, in steps of 0.01 within
/// the key's range -1 .. 1, at which `member`'s tooth builds without
/// undercut: raised for the pinion (x1), lowered for the gear (which gets
/// -x1). Each candidate is designed from the primary parameters and its
/// outline generated, so the answer is the tooth generator's own, not the
/// rack limit's estimate. None when no shift in the range clears it (or
/// the design refuses the shift, e.g. pointed teeth, first).
pub fn clearing_shift(spec: &PairSpec, member: Member) -> Option<f64> {
    let sign = match member {
        Member::Pinion => 1.0,
        Member::Gear => -1.0,
    };
    let start = (spec.pair.profile_shift * 100.0).round() as i32;
    (1..=200).find_map(|k| {
        let x = f64::from(start) / 100.0 + sign * f64::from(k) / 100.0;
        if x.abs() > 1.0 + 1e-9 {
            return None;
        }
        let mut s = spec.clone();
        s.pair.profile_shift = x;
        let d =
            crate::design::stated::design_spec(&s, crate::design::stated::Trust::Primary).ok()?;
        Tooth::new(&d, d.member(member), s.pair.profile, s.pair.end_faces)
            .ok()
            .map(|_| x)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An 8:8 miter pinion (m 3, 20 deg) has zv = 8 / cos 45 = 11.31 virtual
    /// teeth, below the rack limit 2 / sin^2 20 = 17.1: it undercuts. The
    /// rack limit zv >= 2 (1 - x) / sin^2 a (KHK, "undercut") puts the
    /// cure near x = 1 - 11.31 sin^2 20 / 2 = 0.34; the generator's own
    /// answer is within a few hundredths of it, the shift 0.01 below still
    /// undercuts, and the refusal names the value.
    #[test]
    fn the_undercut_refusal_gives_the_shift_that_clears_it() {
        let toml = "name = \"u\"\n[pair]\nteeth_pinion = 8\nteeth_gear = 8\nmodule = 3\npressure_angle = 20\nface_width = 6\nshaft_angle = 90\n";
        let spec = crate::spec::parse_toml(toml).unwrap();
        let d = crate::design::stated::design_spec(&spec, crate::design::stated::Trust::Primary)
            .unwrap();
        let e = pair_models(&d, &spec).unwrap_err().to_string();
        let x = clearing_shift(&spec, Member::Pinion).unwrap();
        let rack = 1.0 - (8.0 / 45f64.to_radians().cos()) * 20f64.to_radians().sin().powi(2) / 2.0;
        assert!((x - rack).abs() < 0.06, "x {x}, rack limit {rack}");
        assert!(
            e.contains(&format!("raise pair.profile_shift to {x:.2}")),
            "{e}"
        );
        let build = |x: f64| {
            let mut s = spec.clone();
            s.pair.profile_shift = x;
            let d = crate::design::stated::design_spec(&s, crate::design::stated::Trust::Primary)
                .unwrap();
            Tooth::new(&d, &d.pinion, s.pair.profile, s.pair.end_faces).is_ok()
        };
        assert!(build(x) && !build(x - 0.01));
    }
}
