//! The print pose of a member's mesh, chosen by the support it needs.
//!
//! In the CAD frame a member's apex is at the origin and its axis is +Z; the
//! teeth run from the toe (near the apex) to the heel. Every planar face of
//! the blank is perpendicular to the axis (back face, hub end, web floor,
//! front face), so a candidate pose lays one of them on the bed: its outward
//! normal pointing down. The part then rests on its lowest points in that
//! direction: the face itself when nothing stands out beyond it (`rests`),
//! otherwise whatever does (the toe tooth tips beyond the front face, the hub
//! beyond the back face).
//!
//! For each pose two areas are measured on the mesh:
//!
//! - **contact**: the triangles lying on the bed (z = 0), mm^2;
//! - **overhang**: the triangles not on the bed that face down more steeply
//!   than the printer's limit: tilted from the vertical by more than
//!   `limit` (the "45 degree rule" of fused-filament printing), i.e. unit
//!   normal n with n_z < -sin(limit). These are the areas a slicer props up.
//!
//! The pose chosen has the least overhang among the poses that stand on
//! their face (contact > 0); ties (within 1e-6 of the overhang, mm^2) go to
//! the larger contact. A pose is a proper rotation (a half turn about X for
//! an outward +Z face, none for an outward -Z face) and a lift, so the
//! triangles' winding and the volume stay as they are.

use crate::mesh::Mesh;
use crate::model::GearModel;
use nalgebra::Vector3;
use serde::Serialize;

/// Vertices closer than this to the bed plane lie on it, mm (the mesh is
/// built in f64 from exact planes, so they agree to rounding).
const ON_PLANE: f64 = 1e-9;

/// Overhangs equal to within this are a tie, mm^2.
const TIE: f64 = 1e-6;

/// A planar face of the blank, perpendicular to the axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RestFace {
    /// Its role: `back_face`, `hub_end`, `web_floor` or `front_face`.
    pub face: &'static str,
    /// Distance from the apex along the axis, mm.
    pub z_mm: f64,
    /// Its outward normal along the axis: +1 (away from the apex) or -1.
    pub outward: f64,
}

/// One candidate pose: a face on the bed and what it costs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PoseCandidate {
    /// The face laid on the bed.
    #[serde(flatten)]
    pub face: RestFace,
    /// Whether the face itself lies on the bed (nothing stands out beyond it).
    pub rests: bool,
    /// Area of the triangles on the bed, mm^2.
    pub contact_area_mm2: f64,
    /// Area of the triangles steeper than the overhang limit, not on the bed, mm^2.
    pub overhang_area_mm2: f64,
}

/// The print pose of one member: the chosen candidate and all of them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PrintPose {
    /// The chosen face's role.
    pub face: &'static str,
    /// Whether the face was forced (`output.print_face_*`) rather than chosen.
    pub forced: bool,
    /// The overhang limit used, deg from the vertical.
    pub overhang_limit_deg: f64,
    /// Contact area of the chosen pose, mm^2.
    pub contact_area_mm2: f64,
    /// Overhang area of the chosen pose, mm^2.
    pub overhang_area_mm2: f64,
    /// Every candidate, in section order (the chosen one included).
    pub candidates: Vec<PoseCandidate>,
    /// Index of the chosen candidate in `candidates`.
    #[serde(skip)]
    pub chosen: usize,
}

/// The planar faces of `model`'s blank, in section order.
pub fn rest_faces(model: &GearModel) -> Vec<RestFace> {
    let b = &model.blank;
    b.section
        .windows(2)
        .filter(|s| s[0][1] == s[1][1])
        .map(|s| {
            let (p, q) = (s[0], s[1]);
            // The section runs counter-clockwise in (r, z): a plane segment
            // running inward (r falling) faces away from the apex.
            let outward = if q[0] < p[0] { 1.0 } else { -1.0 };
            let face = if p[1] == b.back_z {
                "back_face"
            } else if p[1] == b.front_z {
                "front_face"
            } else if p[1] > b.back_z {
                "hub_end"
            } else {
                "web_floor"
            };
            RestFace {
                face,
                z_mm: p[1],
                outward,
            }
        })
        .collect()
}

/// The mesh laid with `face`'s outward normal down, its lowest point at
/// z = 0 (mm, as the input).
pub fn posed(mesh: &Mesh, face: &RestFace) -> Mesh {
    // Half a turn about X for a face facing +Z: (x, y, z) -> (x, -y, -z).
    let s = if face.outward > 0.0 { -1.0 } else { 1.0 };
    let low = mesh
        .vertices
        .iter()
        .map(|v| s * v.z)
        .fold(f64::INFINITY, f64::min);
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| {
            let z = s * v.z - low;
            // Points on the bed plane land exactly on it.
            let z = if z.abs() < ON_PLANE { 0.0 } else { z };
            Vector3::new(v.x, s * v.y, z)
        })
        .collect();
    Mesh {
        vertices,
        triangles: mesh.triangles.clone(),
    }
}

/// Contact and overhang areas of a posed mesh (see the module documentation),
/// mm^2; `limit` in rad from the vertical.
pub fn support_areas(mesh: &Mesh, limit: f64) -> (f64, f64) {
    let steep = -limit.sin();
    let (mut contact, mut overhang) = (0.0, 0.0);
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
        let n = (b - a).cross(&(c - a));
        let area = n.norm() / 2.0;
        if area == 0.0 {
            continue;
        }
        if a.z == 0.0 && b.z == 0.0 && c.z == 0.0 {
            contact += area;
        } else if n.z / (2.0 * area) < steep {
            overhang += area;
        }
    }
    (contact, overhang)
}

/// The print pose of `model`'s `mesh`: every planar blank face tried, the
/// least overhang chosen (or `force`d, by role); `limit_deg` from the
/// vertical. `None` when `force` names no face of this blank.
pub fn choose(
    model: &GearModel,
    mesh: &Mesh,
    limit_deg: f64,
    force: Option<&str>,
) -> Option<PrintPose> {
    let limit = limit_deg.to_radians();
    let candidates: Vec<PoseCandidate> = rest_faces(model)
        .into_iter()
        .map(|face| {
            let (contact, overhang) = support_areas(&posed(mesh, &face), limit);
            let beyond = mesh
                .vertices
                .iter()
                .map(|v| face.outward * (v.z - face.z_mm))
                .fold(f64::NEG_INFINITY, f64::max);
            PoseCandidate {
                rests: beyond < ON_PLANE,
                face,
                contact_area_mm2: contact,
                overhang_area_mm2: overhang,
            }
        })
        .collect();
    let chosen = match force {
        Some(name) => candidates.iter().position(|c| c.face.face == name)?,
        None => {
            let mut best: Option<usize> = None;
            for (k, c) in candidates.iter().enumerate() {
                if !c.rests || c.contact_area_mm2 <= 0.0 {
                    continue;
                }
                let better = match best.map(|b| &candidates[b]) {
                    None => true,
                    Some(b) if c.overhang_area_mm2 < b.overhang_area_mm2 - TIE => true,
                    Some(b) => {
                        c.overhang_area_mm2 <= b.overhang_area_mm2 + TIE
                            && c.contact_area_mm2 > b.contact_area_mm2
                    }
                };
                if better {
                    best = Some(k);
                }
            }
            // A blank always has its outermost plane on one side (the back
            // face or hub end): it rests.
            best.unwrap_or(0)
        }
    };
    let c = &candidates[chosen];
    Some(PrintPose {
        face: c.face.face,
        forced: force.is_some(),
        overhang_limit_deg: limit_deg,
        contact_area_mm2: c.contact_area_mm2,
        overhang_area_mm2: c.overhang_area_mm2,
        chosen,
        candidates,
    })
}

impl PrintPose {
    /// The chosen face.
    pub fn face(&self) -> &RestFace {
        &self.candidates[self.chosen].face
    }
}

/// Area of the triangles whose three vertices lie on z = 0, mm^2: the face a
/// posed mesh rests on.
pub fn bed_area(mesh: &Mesh) -> f64 {
    support_areas(mesh, std::f64::consts::FRAC_PI_2).0
}

/// Largest distance of a vertex from the Z axis, mm.
pub fn radius(mesh: &Mesh) -> f64 {
    mesh.vertices
        .iter()
        .map(|v| v.x.hypot(v.y))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A closed square frustum: base 4 x 4 at z = 1, top 2 x 2 at z = 3,
    /// triangles wound counter-clockwise seen from outside.
    fn frustum() -> Mesh {
        let v = |x: f64, y: f64, z: f64| Vector3::new(x, y, z);
        let vertices = vec![
            v(-2.0, -2.0, 1.0),
            v(2.0, -2.0, 1.0),
            v(2.0, 2.0, 1.0),
            v(-2.0, 2.0, 1.0),
            v(-1.0, -1.0, 3.0),
            v(1.0, -1.0, 3.0),
            v(1.0, 1.0, 3.0),
            v(-1.0, 1.0, 3.0),
        ];
        let mut triangles = vec![[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7]];
        for k in 0..4u32 {
            let (a, b) = (k, (k + 1) % 4);
            triangles.push([a, b, b + 4]);
            triangles.push([a, b + 4, a + 4]);
        }
        Mesh {
            vertices,
            triangles,
        }
    }

    const TOP: RestFace = RestFace {
        face: "back_face",
        z_mm: 3.0,
        outward: 1.0,
    };
    const BASE: RestFace = RestFace {
        face: "front_face",
        z_mm: 1.0,
        outward: -1.0,
    };

    #[test]
    fn the_top_plane_lands_on_the_bed_and_the_volume_is_kept() {
        let m = frustum();
        // Frustum volume h/3 (A1 + A2 + sqrt(A1 A2)) with h = 2, A1 = 16, A2 = 4.
        let v = 2.0 / 3.0 * (16.0 + 4.0 + 8.0);
        assert!((m.volume() - v).abs() < 1e-12, "{}", m.volume());
        let p = posed(&m, &TOP);
        assert!(
            (p.volume() - v).abs() < 1e-12,
            "winding kept: {}",
            p.volume()
        );
        // The 2 x 2 top is now the bottom, at z = 0, and nothing is below it.
        assert_eq!(bed_area(&p), 4.0);
        assert!(p.vertices.iter().all(|v| v.z >= 0.0));
        let zmax = p.vertices.iter().map(|v| v.z).fold(0.0, f64::max);
        assert_eq!(zmax, 2.0);
        assert_eq!(p.open_edges(), 0);
    }

    #[test]
    fn overhang_counts_the_faces_past_the_limit() {
        let m = frustum();
        // Each side rises 2 over a run of 1: tilted atan(1/2) = 26.57 deg
        // from the vertical, area 4 sides x (4 + 2)/2 x sqrt(5).
        let sides = 4.0 * 3.0 * 5f64.sqrt();
        // On its base the sides lean in (facing up) and the top faces up:
        // nothing overhangs.
        let (contact, over) = support_areas(&posed(&m, &BASE), 45f64.to_radians());
        assert_eq!((contact, over), (16.0, 0.0));
        // Stood on its small top, the sides face down at 26.57 deg from the
        // vertical (under 45: printable) and the 4 x 4 base faces up.
        let on_top = posed(&m, &TOP);
        let (contact, over) = support_areas(&on_top, 45f64.to_radians());
        assert_eq!((contact, over), (4.0, 0.0));
        // A 20 deg limit counts the sides.
        let (_, over) = support_areas(&on_top, 20f64.to_radians());
        assert!((over - sides).abs() < 1e-9, "{over}");
    }
}
