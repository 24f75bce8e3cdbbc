//! The transverse outline of one tooth on the unit sphere about the apex:
//! generated root fillet, flank (spherical involute or octoid) and the polar
//! angles of root and tip. The right flank lies at negative azimuth, the left
//! flank is its mirror image (y -> -y), and the tooth is centred on +X.
//!
//! Thickness: the right flank's azimuth at polar angle g is
//! `-h(g)`, `h(g) = s / (2 Re sin d) + eta(d) - eta(g)` (ref sec. 2), with s the
//! outer circular thickness at the pitch cone.

use super::generator::{CrownMotion, Tool, ToolFlank};
use super::involute::SphericalInvolute;
use crate::design::{MemberDesign, PairDesign};
use crate::geom::{azimuth, bisect, polar, rotate_z, V3};
use crate::spec::ProfileKind;
use std::f64::consts::{FRAC_PI_2, PI};

/// What to change against an undercut: the computed shift when there is
/// one (the pinion gets +x, the gear -x, so the gear's cure lowers it).
fn undercut_cure(member: &str, shift: Option<f64>) -> String {
    let way = if member == "gear" { "lower" } else { "raise" };
    match shift {
        Some(x) => format!(
            "{way} pair.profile_shift to {x:.2} (the smallest change, in steps of 0.01, that clears it) or use more teeth"
        ),
        None => format!("{way} pair.profile_shift or use more teeth (no profile shift within -1 .. 1 clears it)"),
    }
}

/// Why a tooth outline cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// The generating tool cuts into the working flank.
    #[error("{member}: undercut: the generated fillet cuts {depth_um:.2} um into the flank; {}", undercut_cure(member, *clearing_shift))]
    Undercut {
        /// pinion or gear.
        member: &'static str,
        /// Largest depth of the cut at the heel, um.
        depth_um: f64,
        /// The smallest change of pair.profile_shift (in steps of 0.01) whose
        /// tooth builds without undercut: the value to give (unitless);
        /// None when no shift within the key's range clears it, or before
        /// the model layer has searched.
        clearing_shift: Option<f64>,
    },
    /// The tool's corners leave no root land.
    #[error("pair.tool_edge_radius = {value}: the {member}'s fillets overlap in the tooth space (no root land left); allowed up to about {limit:.3}")]
    FilletsOverlap {
        /// pinion or gear.
        member: &'static str,
        /// Edge radius coefficient given.
        value: f64,
        /// Rough limit for this member.
        limit: f64,
    },
    /// The flanks meet below the tip cone.
    #[error("{member}: pointed teeth: the flanks meet below the tip cone at the {end} (top land {land:.4} mm); lower pair.profile_shift or pair.thickness_change, or use more teeth")]
    PointedTip {
        /// pinion or gear.
        member: &'static str,
        /// heel or toe.
        end: &'static str,
        /// Top land width there (negative: the flanks cross), mm.
        land: f64,
    },
    /// The generation could not be solved for these inputs (the message
    /// names the keys that decide it).
    #[error("{member}: {what}")]
    Generation {
        /// pinion or gear.
        member: &'static str,
        /// What failed.
        what: String,
    },
}

/// The right flank's curve on the unit sphere.
#[derive(Debug, Clone, Copy)]
pub enum FlankCurve {
    /// `Rz(rotation) * inv.point(u)`, u the rolled arc (rad).
    Involute {
        /// The involute of the gear's base cone.
        inv: SphericalInvolute,
        /// Rotation about +Z that sets the tooth thickness, rad.
        rotation: f64,
    },
    /// Envelope of the plane-flank tool, u the generating roll (rad).
    Octoid {
        /// The plane-flank tool.
        tool: Tool,
        /// +1 or -1 orientation of the envelope line.
        sign: f64,
    },
}

impl FlankCurve {
    /// Point on the unit sphere at parameter `u`.
    pub fn point(&self, u: f64) -> V3 {
        match *self {
            FlankCurve::Involute { inv, rotation } => inv.point_turned(u, rotation),
            FlankCurve::Octoid { tool, sign } => {
                // The tool plane through the apex has normal N; its characteristic
                // line (where it touches its envelope) is N x dN/dphi.
                let n0 = tool.flank_normal();
                let n = tool.motion.carry(&n0, tool.phi_ref, u);
                let dn = tool.motion.velocity(&n, u);
                n.cross(&dn).normalize() * sign
            }
        }
    }
}

/// One tooth's outline on the unit sphere (right half; the left is its mirror).
#[derive(Debug, Clone)]
pub struct ToothProfile {
    /// Number of teeth.
    pub teeth: u32,
    /// Base cone angle, rad.
    pub base_angle: f64,
    /// Root cone polar angle, rad.
    pub root_polar: f64,
    /// The right flank curve.
    pub flank: FlankCurve,
    /// Flank parameter at the fillet junction.
    pub flank_start: f64,
    /// +1 when the flank parameter grows toward the tip, else -1.
    pub flank_direction: f64,
    /// The tool that generates the right fillet.
    pub tool: Tool,
    /// Roll where the fillet leaves the root cone, rad.
    pub fillet_root_roll: f64,
    /// Roll where the fillet meets the flank, rad.
    pub fillet_end_roll: f64,
    /// For the octoid: largest distance from the spherical involute over the
    /// flank at the heel sphere (Re), mm. None for the involute.
    pub octoid_deviation: Option<f64>,
    /// Undercut depth at the heel, mm (0 when the fillet meets the involute
    /// tangentially; at most [`UNDERCUT_LIMIT`]).
    pub undercut_depth: f64,
    /// Correction that closes the gap between the generated fillet's end and
    /// the flank start (unit sphere); zero for a clean generation.
    pub junction_fix: V3,
}

/// Largest undercut accepted, mm: below a micrometre it is far inside any
/// manufacturing tolerance; above it the outline needs trimming that this
/// version does not do, so the build is refused with advice.
pub const UNDERCUT_LIMIT: f64 = 1e-3;

impl ToothProfile {
    /// Builds the outline of `member` of `pair` with the chosen flank form.
    pub fn new(
        pair: &PairDesign,
        member: &MemberDesign,
        kind: ProfileKind,
    ) -> Result<Self, ProfileError> {
        let name = member.member.name();
        let delta = member.pitch_angle;
        let re = pair.outer_cone_distance;
        let alpha = pair.pressure_angle;
        let inv = SphericalInvolute::new(member.base_angle);
        // Half thickness angle at the outer pitch circle: s / (2 Re sin d).
        let h0 = member.circular_thickness / (2.0 * re * delta.sin());
        let involute = FlankCurve::Involute {
            inv,
            rotation: -(h0 + inv.eta(delta)),
        };
        let motion = CrownMotion { pitch_angle: delta };
        // The crown's pitch line sits at azimuth -phi; the right flank's pitch
        // point is at azimuth -h0.
        let phi_ref = h0;
        let pitch_point = motion.pitch_line(phi_ref);
        let psi_pitch = inv.roll_at_polar(delta);
        let flank_tangent = {
            let t = match involute {
                FlankCurve::Involute { inv, rotation } => {
                    rotate_z(&inv.tangent(psi_pitch), rotation)
                }
                _ => unreachable!(),
            };
            (t - pitch_point * t.dot(&pitch_point)).normalize()
        };
        let tool_flank = match kind {
            ProfileKind::SphericalInvolute => {
                crown_involute_flank(&motion, phi_ref, alpha, &flank_tangent)
            }
            ProfileKind::Octoid => ToolFlank::Plane {
                p: pitch_point,
                w: flank_tangent,
            },
        };
        let into_tool = -V3::z().cross(&pitch_point).normalize();
        let eps = member.tool_edge_radius / re;
        // The tool's motion has no solution for this member: say which
        // inputs decide it, as the user wrote them.
        let gen_err = |what: &str| {
            ProfileError::Generation {
            member: name,
            what: format!(
                "{what}: the generating tool cannot cut a {}-tooth {name} at a {:.4} deg pressure angle with a {:.4} mm edge radius (keys pair.teeth_{name}, pair.pressure_angle, pair.tool_edge_radius); use more teeth, a larger pressure angle or a smaller edge radius",
                member.teeth,
                pair.pressure_angle.to_degrees(),
                member.tool_edge_radius
            ),
        }
        };
        let tool = Tool::new(
            motion,
            phi_ref,
            tool_flank,
            eps,
            member.dedendum_angle,
            into_tool,
        )
        .ok_or_else(|| gen_err("the tool corner could not be placed"))?;
        let root_roll = tool.root_roll();
        let end_roll = tool
            .junction_roll()
            .ok_or_else(|| gen_err("the fillet does not reach the flank"))?;
        let junction = tool.fillet_point(end_roll);
        let theta_j = polar(&junction);

        let (flank, flank_start, flank_direction) = match kind {
            ProfileKind::SphericalInvolute => (involute, inv.roll_at_polar(theta_j), 1.0),
            ProfileKind::Octoid => {
                let probe = FlankCurve::Octoid { tool, sign: 1.0 };
                let sign = probe.point(phi_ref).dot(&pitch_point).signum();
                let octoid = FlankCurve::Octoid { tool, sign };
                let h = 1e-5;
                let dir = (polar(&octoid.point(end_roll + h)) - polar(&octoid.point(end_roll - h)))
                    .signum();
                (octoid, end_roll, dir)
            }
        };
        let profile = ToothProfile {
            teeth: member.teeth,
            base_angle: member.base_angle,
            root_polar: member.root_angle,
            flank,
            flank_start,
            flank_direction,
            tool,
            fillet_root_roll: root_roll,
            fillet_end_roll: end_roll,
            octoid_deviation: None,
            undercut_depth: 0.0,
            junction_fix: V3::zeros(),
        };
        let undercut = profile.check_undercut(name, re)?;
        let land = profile.root_half_azimuth() + PI / member.teeth as f64;
        if land <= 0.0 {
            return Err(ProfileError::FilletsOverlap {
                member: name,
                value: member.tool_edge_radius / pair.module,
                limit: crate::design::full_radius_of(pair, member) / pair.module,
            });
        }
        let mut profile = profile;
        profile.undercut_depth = undercut;
        // Near the undercut limit the generated fillet ends a hair off the
        // flank (the undercut check above has judged how far). Close that
        // gap by blending it into the fillet, so the outline is continuous.
        profile.junction_fix =
            profile.flank_point(profile.flank_start) - tool.fillet_point(end_roll);
        if kind == ProfileKind::Octoid {
            profile.octoid_deviation =
                Some(profile.deviation_from(&involute, member.face_angle, re));
        }
        Ok(profile)
    }

    /// Right flank point (unit sphere) at flank parameter `u`.
    pub fn flank_point(&self, u: f64) -> V3 {
        self.flank.point(u)
    }

    /// The flank parameter at polar angle `g` (between junction and tip).
    pub fn flank_param_at_polar(&self, g: f64) -> f64 {
        match self.flank {
            FlankCurve::Involute { inv, .. } => inv.roll_at_polar(g),
            FlankCurve::Octoid { .. } => {
                let f = |u: f64| polar(&self.flank.point(u)) - g;
                let mut hi = self.flank_start;
                let step = 0.02 * self.flank_direction;
                for _ in 0..500 {
                    if f(hi) >= 0.0 {
                        break;
                    }
                    hi += step;
                }
                let (a, b) = if hi > self.flank_start {
                    (self.flank_start, hi)
                } else {
                    (hi, self.flank_start)
                };
                bisect(f, a, b, 1e-15).unwrap_or(hi)
            }
        }
    }

    /// Right fillet point (unit sphere) at generating roll `phi`.
    pub fn fillet_point(&self, phi: f64) -> V3 {
        let x = self.tool.fillet_point(phi);
        if self.junction_fix == V3::zeros() {
            return x;
        }
        // Smoothstep 3 w^2 - 2 w^3 from the root (0, slope 0: the root point and
        // its tangency to the root cone stay) to the junction (1).
        let w = ((phi - self.fillet_root_roll) / (self.fillet_end_roll - self.fillet_root_roll))
            .clamp(0.0, 1.0);
        (x + self.junction_fix * (w * w * (3.0 - 2.0 * w))).normalize()
    }

    /// How far the generated fillet's end was moved onto the flank, on the
    /// unit sphere (rad; times the cone distance gives mm): zero unless the
    /// pair is close to undercut.
    pub fn junction_gap(&self) -> f64 {
        self.junction_fix.norm()
    }

    /// Polar angle of the fillet-flank junction, rad.
    pub fn junction_polar(&self) -> f64 {
        polar(&self.fillet_point(self.fillet_end_roll))
    }

    /// Azimuth (negative) of the right fillet's root point, rad.
    pub fn root_half_azimuth(&self) -> f64 {
        azimuth(&self.fillet_point(self.fillet_root_roll))
    }

    /// Azimuth of the right flank at polar angle `g`, rad.
    pub fn flank_azimuth(&self, g: f64) -> f64 {
        match self.flank {
            // The involute's azimuth at polar g is eta(g) (involute.rs), turned.
            FlankCurve::Involute { inv, rotation } => rotation + inv.eta(g),
            FlankCurve::Octoid { .. } => azimuth(&self.flank_point(self.flank_param_at_polar(g))),
        }
    }

    /// Depth of undercut at the heel, mm: how far the fillet cuts into the
    /// flank, or, where the tool's straight flank reaches below the
    /// interference point, how far the fillet's end misses the involute's
    /// first branch. Refuses more than [`UNDERCUT_LIMIT`].
    fn check_undercut(&self, member: &'static str, re: f64) -> Result<f64, ProfileError> {
        let n = 200;
        let g_j = self.junction_polar();
        let x_j = self.fillet_point(self.fillet_end_roll);
        let mut worst: f64 = ((azimuth(&x_j) - self.flank_azimuth(g_j)) * re * g_j.sin()).abs();
        for i in 0..=n {
            let phi = self.fillet_root_roll
                + (self.fillet_end_roll - self.fillet_root_roll) * i as f64 / n as f64;
            let x = self.fillet_point(phi);
            let g = polar(&x);
            if g <= self.base_angle || g >= self.junction_polar() {
                continue;
            }
            // Material of the right flank lies at larger azimuth: a fillet point
            // beyond the flank's azimuth has removed flank.
            let cut = (azimuth(&x) - self.flank_azimuth(g)) * re * g.sin();
            worst = worst.max(cut);
        }
        if worst > UNDERCUT_LIMIT {
            return Err(ProfileError::Undercut {
                member,
                depth_um: worst * 1e3,
                clearing_shift: None,
            });
        }
        Ok(worst)
    }

    /// Largest circumferential distance between this flank and `other` on the
    /// sphere of radius `re`, between the junction and polar angle `tip`, mm.
    fn deviation_from(&self, other: &FlankCurve, tip: f64, re: f64) -> f64 {
        let FlankCurve::Involute { inv, rotation } = *other else {
            return 0.0;
        };
        let g0 = self.junction_polar();
        (0..=100)
            .map(|i| {
                let g = g0 + (tip - g0) * i as f64 / 100.0;
                let a_inv = azimuth(&rotate_z(&inv.point(inv.roll_at_polar(g)), rotation));
                ((self.flank_azimuth(g) - a_inv) * re * g.sin()).abs()
            })
            .fold(0.0, f64::max)
    }
}

/// The crown's spherical-involute flank (base cone 90 deg - alpha about the
/// crown axis) through the pitch point, turned to match the gear flank there.
fn crown_involute_flank(
    motion: &CrownMotion,
    phi_ref: f64,
    alpha: f64,
    gear_tangent: &V3,
) -> ToolFlank {
    let k = motion.crown_axis(phi_ref);
    let e1 = motion.pitch_line(phi_ref);
    let e2 = k.cross(&e1);
    let inv = SphericalInvolute::new(FRAC_PI_2 - alpha);
    let offset = -azimuth(&inv.point(FRAC_PI_2));
    let candidate = |hand: f64| ToolFlank::CrownInvolute {
        inv,
        frame: [e1, e2, k],
        offset,
        hand,
    };
    let fit = |hand: f64| {
        candidate(hand)
            .tangent(0.0)
            .normalize()
            .dot(gear_tangent)
            .abs()
    };
    if fit(1.0) >= fit(-1.0) {
        candidate(1.0)
    } else {
        candidate(-1.0)
    }
}

#[cfg(test)]
mod tests;
