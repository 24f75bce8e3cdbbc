//! The blank of one member as an axial half-section in the (r, z) plane:
//! the rim below the teeth (heel and toe faces run down to the back and front
//! faces), the back face, hub, bore and front face. Every face of the blank is
//! a surface of revolution of one segment of this section.

use crate::design::{MemberDesign, PairDesign};
use crate::spec::BlankSpec;
use crate::tooth::Tooth;
use std::f64::consts::PI;

/// Why a blank cannot be made; names the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BlankError {
    /// A blank parameter does not fit this member.
    #[error("{key} = {value}: {allowed}")]
    Parameter {
        /// Dotted key, e.g. `pinion.bore`.
        key: String,
        /// Value with unit.
        value: String,
        /// What fits, with the reason.
        allowed: String,
    },
}

/// One member's blank: radii and axial positions, mm.
#[derive(Debug, Clone)]
pub struct BlankSection {
    /// Radius where the heel face meets the back face, mm.
    pub heel_rim_radius: f64,
    /// Radius where the toe face meets the front face, mm.
    pub toe_rim_radius: f64,
    /// The section from the back face's outer point (heel_rim_radius, back z)
    /// around the hub and bore to the front face's outer point, (r, z) in mm.
    /// Consecutive points are joined by straight segments; the polygon closed
    /// by the toe face, the teeth and the heel face runs counter-clockwise in
    /// the (r, z) plane.
    pub section: Vec<[f64; 2]>,
    /// Bore diameter, mm.
    pub bore: f64,
    /// Apex to back face (mounting distance), mm.
    pub back_z: f64,
    /// Apex to front face, mm.
    pub front_z: f64,
    /// The keyway slot, if any.
    pub keyway: Option<KeywaySlot>,
}

/// A keyway: a slot of rectangular section cut along the whole bore, centred
/// on +X (under tooth 0), from the bore out to the plane x = `bottom`.
#[derive(Debug, Clone, Copy)]
pub struct KeywaySlot {
    /// Half the slot width, mm.
    pub half_width: f64,
    /// Distance from the axis to the slot's bottom face (bore radius + depth), mm.
    pub bottom: f64,
    /// Index of the section point where the bore segment starts (the bore
    /// runs from this point to the next).
    pub bore_start: usize,
}

/// One piece of the closed loop in which a plane of the blank meets the
/// blank's inner faces, counter-clockwise about +Z; (x, y) in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoopPiece {
    /// Circular arc of the section radius, azimuth from `a0` to `a1` (rad).
    Arc {
        /// Start azimuth, rad.
        a0: f64,
        /// End azimuth, rad.
        a1: f64,
    },
    /// Straight segment between two points of the plane.
    Line {
        /// Start point (x, y), mm.
        from: [f64; 2],
        /// End point (x, y), mm.
        to: [f64; 2],
    },
}

impl BlankSection {
    /// The loop at interior section point `c`: a circle of four quarter arcs,
    /// or, at the ends of a keyed bore, the bore arc with the slot's three sides.
    pub fn loop_at(&self, c: usize) -> Vec<LoopPiece> {
        use std::f64::consts::FRAC_PI_2;
        match self.keyway {
            Some(k) if c == k.bore_start || c == k.bore_start + 1 => {
                let r = self.bore / 2.0;
                let beta = (k.half_width / r).asin();
                let xb = r * beta.cos();
                let (h, b) = (k.half_width, k.bottom);
                let tau = std::f64::consts::TAU;
                vec![
                    LoopPiece::Arc {
                        a0: beta,
                        a1: FRAC_PI_2,
                    },
                    LoopPiece::Arc {
                        a0: FRAC_PI_2,
                        a1: PI,
                    },
                    LoopPiece::Arc {
                        a0: PI,
                        a1: 1.5 * PI,
                    },
                    LoopPiece::Arc {
                        a0: 1.5 * PI,
                        a1: tau - beta,
                    },
                    LoopPiece::Line {
                        from: [xb, -h],
                        to: [b, -h],
                    },
                    LoopPiece::Line {
                        from: [b, -h],
                        to: [b, h],
                    },
                    LoopPiece::Line {
                        from: [b, h],
                        to: [xb, h],
                    },
                ]
            }
            _ => (0..4)
                .map(|q| LoopPiece::Arc {
                    a0: q as f64 * FRAC_PI_2,
                    a1: (q + 1) as f64 * FRAC_PI_2,
                })
                .collect(),
        }
    }

    /// The mounting distance: apex to the locating face along the axis, mm.
    /// The locating face is the blank's outermost plane on the back side,
    /// the one a mounting shoulder bears on: the hub end where a hub stands
    /// out behind the back face, else the back face itself.
    pub fn mounting_distance(&self) -> f64 {
        self.section
            .iter()
            .map(|p| p[1])
            .fold(self.back_z, f64::max)
    }

    /// The locating face's role: `hub_end` or `back_face`.
    pub fn locating_face(&self) -> &'static str {
        if self.mounting_distance() > self.back_z {
            "hub_end"
        } else {
            "back_face"
        }
    }

    /// Volume of the keyway slot: its section's area times the bore length, mm^3.
    pub fn keyway_volume(&self) -> f64 {
        self.keyway_moments().0
    }

    /// Moments of the slot's solid: (volume, first moments [x, y, z], second
    /// moments [[xx, xy, xz], ..]) in mm^3, mm^4, mm^5; zero without a keyway.
    /// The slot section is {|y| <= h, sqrt(r^2 - y^2) <= x <= bottom}; its
    /// moments are integrated over y by Gauss-Legendre (the integrands are
    /// smooth for |y| < r) and exactly in x and z.
    pub fn keyway_moments(&self) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        let Some(k) = self.keyway else {
            return (0.0, [0.0; 3], [[0.0; 3]; 3]);
        };
        let r = self.bore / 2.0;
        let (z0, z1) = {
            let a = self.section[k.bore_start][1];
            let b = self.section[k.bore_start + 1][1];
            (a.min(b), a.max(b))
        };
        let len = z1 - z0;
        let (mz, mzz) = ((z1 * z1 - z0 * z0) / 2.0, (z1.powi(3) - z0.powi(3)) / 3.0);
        let (mut a, mut ax, mut axx, mut ay2) = (0.0, 0.0, 0.0, 0.0);
        for (u, w) in crate::geom::gauss_legendre(16) {
            let y = -k.half_width + 2.0 * k.half_width * u;
            let wy = w * 2.0 * k.half_width;
            let x0 = (r * r - y * y).sqrt();
            let x1 = k.bottom;
            a += wy * (x1 - x0);
            ax += wy * (x1 * x1 - x0 * x0) / 2.0;
            axx += wy * (x1.powi(3) - x0.powi(3)) / 3.0;
            ay2 += wy * y * y * (x1 - x0);
        }
        let v = a * len;
        let first = [ax * len, 0.0, a * mz];
        let second = [
            [axx * len, 0.0, ax * mz],
            [0.0, ay2 * len, 0.0],
            [ax * mz, 0.0, a * mzz],
        ];
        (v, first, second)
    }
}

fn err(key: String, value: f64, allowed: String) -> BlankError {
    BlankError::Parameter {
        key,
        value: format!("{} mm", crate::spec::shown(value)),
        allowed,
    }
}

impl BlankSection {
    /// Lays out the blank of `member` from the user's `spec` and defaults:
    /// a rim one module deep below the root at heel and toe, bore 0.3 de, no hub.
    pub fn new(
        pair: &PairDesign,
        member: &MemberDesign,
        tooth: &Tooth,
        spec: &BlankSpec,
    ) -> Result<Self, BlankError> {
        let name = member.member.name();
        let m = pair.module;
        let ends = &tooth.ends;
        let root = member.root_angle;
        let root_heel_r = ends.heel(root) * root.sin();
        let root_toe_r = ends.toe(root) * root.sin();
        let bore = spec.bore.unwrap_or(0.3 * member.pitch_diameter);
        let r_bore = bore / 2.0;
        if r_bore >= root_toe_r {
            return Err(err(
                format!("{name}.bore"),
                bore,
                format!(
                    "must be below the toe root diameter {} mm (the root cone's diameter at the inner end: pair.face_width = {} mm of the cone distance {} mm leaves the toe this small; a narrower face or a smaller bore)",
                    crate::spec::shown(2.0 * root_toe_r),
                    crate::spec::shown(pair.face_width),
                    crate::spec::shown(pair.outer_cone_distance)
                ),
            ));
        }
        // The rim radius where an end face meets its plane face: from the user's
        // axial position, or one module below the root.
        let rim = |t: f64,
                   given: Option<f64>,
                   root_r: f64,
                   key: &str|
         -> Result<(f64, f64), BlankError> {
            let r = match given {
                Some(z) => radius_at_z(ends, t, z).ok_or_else(|| {
                    err(
                        format!("{name}.{key}"),
                        z,
                        "the plane does not cut the end face".into(),
                    )
                })?,
                None => (root_r - m).max(r_bore + 0.25 * (root_r - r_bore)),
            };
            let z = ends.z_at_radius(t, r);
            if !(r > r_bore && r < root_r) {
                return Err(err(
                    format!("{name}.{key}"),
                    z,
                    format!(
                        "the face must meet the end face between the bore and the root, i.e. radius {:.4}..{:.4} mm (here {:.4} mm)",
                        r_bore, root_r, r
                    ),
                ));
            }
            Ok((r, z))
        };
        let (r_bc, back_z) = rim(
            1.0,
            spec.mounting_distance,
            root_heel_r,
            "mounting_distance",
        )?;
        let (r_fc, front_z) = rim(0.0, spec.front_face, root_toe_r, "front_face")?;
        if front_z >= back_z {
            return Err(err(
                format!("{name}.front_face"),
                front_z,
                format!("must be nearer the apex than the back face at {back_z:.4} mm"),
            ));
        }
        let hub_d = spec
            .hub_diameter
            .unwrap_or(bore + (2.0 * r_bc.min(r_fc) - bore) / 2.0);
        let r_hub = hub_d / 2.0;
        // A hub is modelled from a hundredth of a module (shorter, its
        // faces coincide and the shell cannot close) to ten outer cone
        // distances (longer, the mass and inertia lose all meaning).
        let (hub_min, hub_max) = (0.01 * m, 10.0 * pair.outer_cone_distance);
        if spec.hub_length > 0.0 && !(hub_min..=hub_max).contains(&spec.hub_length) {
            return Err(err(
                format!("{name}.hub_length"),
                spec.hub_length,
                format!(
                    "0 (no hub) or {} to {} mm (0.01 m to 10 Re)",
                    crate::spec::shown(hub_min),
                    crate::spec::shown(hub_max)
                ),
            ));
        }
        let needs_hub = spec.hub_length > 0.0 || spec.web_thickness.is_some();
        if needs_hub && !(r_hub > r_bore && r_hub < r_bc) {
            return Err(err(
                format!("{name}.hub_diameter"),
                hub_d,
                format!(
                    "must lie between the bore {bore:.4} mm and the back rim {:.4} mm",
                    2.0 * r_bc
                ),
            ));
        }
        let mut section = vec![[r_bc, back_z]];
        // The web: a recess into the back face between the rim and the hub,
        // leaving `web_thickness` of material above the front face.
        let mut recess = None;
        if let Some(web) = spec.web_thickness {
            let rim_t = spec.rim_thickness.unwrap_or(2.0 * m);
            let r_in = r_bc.min(r_fc) - rim_t;
            if r_in <= r_hub + 0.5 * m {
                return Err(err(
                    format!("{name}.rim_thickness"),
                    rim_t,
                    format!(
                        "leaves no recess: the rim's inner radius {r_in:.4} mm must exceed the hub radius {r_hub:.4} mm by half a module; allowed below {:.4} mm",
                        r_bc.min(r_fc) - r_hub - 0.5 * m
                    ),
                ));
            }
            let z_bottom = front_z + web;
            if z_bottom >= back_z - 0.5 * m {
                return Err(err(
                    format!("{name}.web_thickness"),
                    web,
                    format!(
                        "must be below the body's axial length {:.4} mm less half a module (front face at {front_z:.4} mm, back face at {back_z:.4} mm)",
                        back_z - front_z - 0.5 * m
                    ),
                ));
            }
            section.push([r_in, back_z]);
            section.push([r_in, z_bottom]);
            section.push([r_hub, z_bottom]);
            recess = Some(z_bottom);
        }
        if spec.hub_length > 0.0 {
            if recess.is_none() {
                section.push([r_hub, back_z]);
            }
            section.push([r_hub, back_z + spec.hub_length]);
            section.push([r_bore, back_z + spec.hub_length]);
        } else if recess.is_some() {
            section.push([r_hub, back_z]);
            section.push([r_bore, back_z]);
        } else {
            section.push([r_bore, back_z]);
        }
        section.push([r_bore, front_z]);
        section.push([r_fc, front_z]);
        let bore_end = section.len() - 2;
        let keyway = match &spec.keyway {
            None => None,
            Some(k) => {
                // The nearest other section radius along the bore bounds the slot.
                let wall = section[1..bore_end]
                    .iter()
                    .chain([&[r_fc, front_z]])
                    .map(|p| p[0])
                    .filter(|&r| r > r_bore)
                    .fold(f64::INFINITY, f64::min);
                if k.width >= 1.6 * r_bore {
                    return Err(err(
                        format!("{name}.keyway_width"),
                        k.width,
                        format!(
                            "must be below 0.8 of the bore diameter ({:.4} mm)",
                            1.6 * r_bore
                        ),
                    ));
                }
                let bottom = r_bore + k.depth;
                // The slot's corners at (bottom, +-w/2) must keep half a module of wall.
                let corner = (bottom * bottom + k.width * k.width / 4.0).sqrt();
                if corner >= wall - 0.5 * m {
                    return Err(err(
                        format!("{name}.keyway_depth"),
                        k.depth,
                        format!(
                            "cuts through the hub: the slot's corner radius {corner:.4} mm must stay half a module inside the nearest face at radius {wall:.4} mm"
                        ),
                    ));
                }
                Some(KeywaySlot {
                    half_width: k.width / 2.0,
                    bottom,
                    bore_start: bore_end - 1,
                })
            }
        };
        Ok(BlankSection {
            keyway,
            heel_rim_radius: r_bc,
            toe_rim_radius: r_fc,
            section,
            bore,
            back_z,
            front_z,
        })
    }
}

/// Radius at which the end face (t = 0 toe, 1 heel) reaches height z.
fn radius_at_z(ends: &crate::tooth::Ends, t: f64, z: f64) -> Option<f64> {
    let cd = if t < 0.5 { ends.inner } else { ends.outer };
    let d = ends.pitch_angle;
    let r = match ends.kind {
        crate::spec::EndFaces::Cone => (cd - z * d.cos()) / d.sin(),
        crate::spec::EndFaces::Sphere => (cd * cd - z * z).sqrt(),
    };
    (r.is_finite() && r > 0.0).then_some(r)
}
