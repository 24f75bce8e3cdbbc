//! The hexahedral mesh of one member's teeth, mapped from the analytic
//! tooth's own parameters (no geometric search, no STL): per tooth a block
//! across the tooth (right flank to left flank, graded toward both flanks)
//! x up the profile (generated fillet, then flank to the tip cone) x along
//! the face (toe to heel), on a rim block of one pitch below the root cone
//! (the root lands on its top). Adjacent teeth share their rim sides.
//!
//! A point of the tooth block at (u, h, t): the right side's point at
//! height h (fillet below, flank above) has polar angle g, azimuth -a and
//! distance rho from the apex; the block's point is at the same g and rho
//! and azimuth -a (1 - 2u), so u = 1 is the left (mirror) flank and h = 1
//! the exact top land. The rim block continues the root cone's polar angle
//! downward by the rim thickness (one mean whole depth). Units: mm, rad.

use super::mesh::{graded, graded_both, Block, BlockSide, Face, HexMesh};
use crate::geom::{azimuth, direction, polar, rotate_z, V3};
use crate::model::{GearModel, RingFace};

/// Element counts of one tooth and its rim (per member).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Density {
    /// Across the tooth, flank to flank.
    pub across: usize,
    /// Up the fillet.
    pub fillet: usize,
    /// Up the flank, fillet to tip: the whole flank of a tooth without a
    /// band; on a tooth with one, the elements on each side of the band
    /// (growing away from it at most 2 times an element).
    pub flank: usize,
    /// Elements per Hertz half-width b inside the contact band of a tooth
    /// in contact: across the profile (uniform, size b / n) and in the
    /// layers under the loaded flank (first layer b / n, growing 1.2 times
    /// a layer to 3 b deep). Teeth not in contact have no band.
    pub per_half_width: usize,
    /// Along the face, toe to heel.
    pub along: usize,
    /// Through the rim.
    pub rim: usize,
    /// Across each half root land.
    pub land: usize,
}

/// The `--mesh` levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Level {
    /// Quick (tests).
    Coarse,
    /// The default.
    Medium,
    /// For convergence checks.
    Fine,
}

impl Level {
    /// The element counts of the level.
    pub fn density(self) -> Density {
        match self {
            Level::Coarse => Density {
                across: 4,
                fillet: 2,
                flank: 6,
                per_half_width: 1,
                along: 8,
                rim: 2,
                land: 1,
            },
            Level::Medium => Density {
                across: 4,
                fillet: 3,
                flank: 6,
                per_half_width: 2,
                along: 10,
                rim: 2,
                land: 1,
            },
            Level::Fine => Density {
                across: 6,
                fillet: 3,
                flank: 8,
                per_half_width: 3,
                along: 12,
                rim: 2,
                land: 2,
            },
        }
    }

    /// Elements of a tooth without a contact band (tooth block plus its
    /// rim pitch).
    pub fn elements_per_tooth(self) -> usize {
        let d = self.density();
        d.across * (d.fillet + d.flank) * d.along + (d.across + 2 * d.land) * d.rim * d.along
    }

    /// Name as the option spells it.
    pub fn name(self) -> &'static str {
        match self {
            Level::Coarse => "coarse",
            Level::Medium => "medium",
            Level::Fine => "fine",
        }
    }
}

/// The density for a pair with or without lengthwise crowning: a crowned
/// pair carries its load on an ellipse whose pressure changes along the
/// face, and with the level's own count along the face an element at the
/// ellipse's end is partly in contact and its extrapolated nodal pressure
/// overshoots (coarse, Gleason 20:40 crowned 0.015 mm: 883 MPa at the toe
/// end against 869 mid-face). Twice the elements along the face put the
/// peak at mid-face (846 MPa at t 0.50; README, FE). An uncrowned line
/// contact is uniform along the face and keeps the level's count.
pub fn for_crowning(d: Density, crowned: bool) -> Density {
    if crowned {
        Density {
            along: 2 * d.along,
            ..d
        }
    } else {
        d
    }
}

/// Which flank.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Flank {
    /// Right (negative azimuth) flank: the coast side in the TCA.
    Right,
    /// Left flank: the drive side in the TCA (mirror of the right).
    Left,
}

/// A node on a tooth surface.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceNode {
    /// Mesh node, 0-based.
    pub node: usize,
    /// Tooth number k (0: the tooth at azimuth 0 of the member's frame).
    pub tooth: i64,
    /// Flank.
    pub flank: Flank,
    /// Lengthwise fraction, 0 toe, 1 heel.
    pub t: f64,
    /// Height fraction, 0 root land, 1 tip (fillet below `fillet_top`).
    pub h: f64,
}

/// One member's mesh in its own frame.
#[derive(Debug, Clone)]
pub struct MemberMesh {
    /// The mesh, member frame, mm.
    pub mesh: HexMesh,
    /// Element faces of the working flanks (both sides of every tooth).
    pub flank_faces: Vec<(usize, Face)>,
    /// Flank nodes (above the fillet).
    pub flank_nodes: Vec<SurfaceNode>,
    /// Fillet surface nodes (root stress).
    pub fillet_nodes: Vec<SurfaceNode>,
    /// Nodes of the rim's inner surface (tied to the axis).
    pub rim_nodes: Vec<usize>,
    /// Height fraction where the fillet ends and the flank begins.
    pub fillet_top: f64,
    /// The tooth of each element (a rim element: the tooth whose pitch of
    /// rim it lies under), in element order.
    pub element_tooth: Vec<i64>,
}

/// The finely meshed contact zone of a tooth in contact at this roll
/// position: a band up the flank (in the flank parameter s, 0 at the
/// fillet, 1 at the tip) where the contact line lies, meshed in uniform
/// cells, and layers under the loaded flank. Sizes are fractions of the
/// flank's length (s) and of the tooth's thickness (u) at mid-face, so they
/// scale with the cone distance as the Hertz strip does (w and rho both
/// grow as R, so b grows as R).
#[derive(Debug, Clone, Copy)]
pub struct Band {
    /// Lower end, 0..1.
    pub from: f64,
    /// Upper end, 0..1.
    pub to: f64,
    /// Cell size up the profile inside the band, s fraction.
    pub cell: f64,
    /// The loaded flank.
    pub flank: Flank,
    /// First layer under the loaded flank, fraction of the tooth thickness.
    pub layer: f64,
    /// Depth of the fine layers, fraction of the tooth thickness.
    pub depth: f64,
}

/// Growth factor of element sizes away from the band (up the profile).
const GROWTH_AWAY: f64 = 2.0;
/// Growth factor of the fine layers under the loaded flank.
const GROWTH_LAYERS: f64 = 1.2;

/// Sizes h g, h g^2, ..., h g^n summing to `len` (g found by bisection).
fn grow(h: f64, len: f64, n: usize) -> Vec<f64> {
    if n == 0 {
        return vec![];
    }
    let f = |g: f64| (1..=n).map(|i| h * g.powi(i as i32)).sum::<f64>() - len;
    let (mut a, mut c) = (1e-3, 20.0);
    for _ in 0..200 {
        let m = 0.5 * (a + c);
        if f(m) > 0.0 {
            c = m;
        } else {
            a = m;
        }
    }
    let g = 0.5 * (a + c);
    (1..=n).map(|i| h * g.powi(i as i32)).collect()
}

/// Elements that grow from size `h` by at most `g` each to fill `len`
/// (at least `min`).
fn count_to_fill(h: f64, len: f64, g: f64, min: usize) -> usize {
    if len <= 1e-12 {
        return 0;
    }
    // h g (g^n - 1) / (g - 1) >= len.
    let n = (1.0 + len * (g - 1.0) / (h * g)).ln() / g.ln();
    (n.ceil() as usize).max(min)
}

/// Node parameters (corners and mid-edge points, 2n + 1 values on [0, 1])
/// from element sizes.
fn params_of(sizes: &[f64]) -> Vec<f64> {
    let total: f64 = sizes.iter().sum();
    let mut out = vec![0.0];
    let mut s = 0.0;
    for e in sizes {
        out.push((s + 0.5 * e) / total);
        s += e;
        out.push(s / total);
    }
    *out.last_mut().unwrap() = 1.0;
    out
}

/// Flank node parameters on [0, 1]: with a band, uniform cells inside it
/// and elements growing geometrically away from it on either side (at
/// least `d.flank` a side where there is room, growth at most
/// [`GROWTH_AWAY`]); without, `d.flank` uniform elements.
fn flank_params(d: Density, band: Option<Band>) -> Vec<f64> {
    let Some(b) = band else {
        return graded(d.flank, 1.0);
    };
    let (lo, hi) = (b.from.clamp(0.0, 1.0), b.to.clamp(0.0, 1.0));
    // (The 1e-9 keeps a band of exactly k cells at k.)
    let n_band = ((hi - lo) / b.cell - 1e-9).ceil().max(1.0) as usize;
    let h = (hi - lo) / n_band as f64;
    // A side takes at least its share of d.flank (by length).
    let side = |len: f64| {
        let share = (d.flank as f64 * len).ceil() as usize;
        grow(h, len, count_to_fill(h, len, GROWTH_AWAY, share))
    };
    let mut sizes: Vec<f64> = side(lo).into_iter().rev().collect();
    sizes.extend(std::iter::repeat_n(h, n_band));
    sizes.extend(side(1.0 - hi));
    params_of(&sizes)
}

/// Across-the-tooth node parameters (u: 0 the right flank, 1 the left):
/// without a band, `d.across` elements graded toward both flanks (first
/// layer about 1/20 of the middle one); with one, fine layers under the
/// loaded flank (first `band.layer`, growing [`GROWTH_LAYERS`] to
/// `band.depth`), then elements growing toward the other flank.
fn across_params(d: Density, band: Option<Band>) -> Vec<f64> {
    let Some(b) = band else {
        return graded_both(d.across.max(2) & !1, 20.0);
    };
    // The first layer, then layers growing at most GROWTH_LAYERS to the depth.
    let rest = (b.depth - b.layer).max(0.0);
    let mut sizes = vec![b.layer];
    sizes.extend(
        grow(
            b.layer,
            rest,
            count_to_fill(b.layer, rest, GROWTH_LAYERS, 0),
        )
        .iter(),
    );
    let last = *sizes.last().unwrap();
    let used: f64 = sizes.iter().sum();
    sizes.extend(grow(last, (1.0 - used).max(0.0), d.across.max(2)));
    if b.flank == Flank::Right {
        params_of(&sizes)
    } else {
        sizes.reverse();
        params_of(&sizes)
    }
}

/// Meshes teeth `teeth` (tooth numbers, consecutive) of `model`; `band`
/// gives the finely meshed contact band of a tooth, if any.
pub fn member_mesh(
    model: &GearModel,
    teeth: &[i64],
    d: Density,
    band: &dyn Fn(i64) -> Option<Band>,
) -> MemberMesh {
    let tooth = &model.tooth;
    let pitch = tooth.pitch();
    // Heights: the fillet takes a share of the parameter h in proportion
    // to its element count on a tooth without a band (a parameter split
    // only: the sizes come from the parameter lists).
    let hf = d.fillet as f64 / (d.fillet + d.flank) as f64;
    // Along the face: finer toward toe and heel (the end peaks of an
    // uncrowned line contact lie within a few b of the ends).
    let ts = graded_both(d.along.max(2) & !1, 3.0);
    // The right side's point at height h.
    let side = |h: f64, t: f64| -> V3 {
        if h <= hf {
            model.ring_point(RingFace::RightFillet, (h / hf).clamp(0.0, 1.0), t)
        } else {
            model.ring_point(
                RingFace::RightFlank,
                ((h - hf) / (1.0 - hf)).clamp(0.0, 1.0),
                t,
            )
        }
    };
    // Rim thickness: one mean whole depth, as a polar angle at mid-face.
    let mid = side(0.0, 0.5);
    let whole = (model.ring_point(RingFace::Tip, 0.5, 0.5) - mid).norm();
    let rim_angle = whole / mid.norm();
    let land = graded(d.land, 1.0);
    let ws = graded(d.rim, 1.0);

    let mut mesh = HexMesh::default();
    let mut blocks: Vec<(i64, Block, Block, Vec<f64>)> = Vec::new();
    let mut element_tooth = Vec::new();
    for &k in teeth {
        let turn = k as f64 * pitch;
        let us = across_params(d, band(k));
        // Rim parameter across one pitch: right land, under the tooth, left
        // land (the lands' sides are shared with the neighbours' rims).
        let mut us_rim: Vec<f64> = land.clone();
        us_rim.extend(us.iter().skip(1).map(|u| 1.0 + u));
        us_rim.extend(land.iter().skip(1).map(|u| 2.0 + u));
        let mut hs: Vec<f64> = graded(d.fillet, 1.0).iter().map(|x| x * hf).collect();
        hs.extend(
            flank_params(d, band(k))
                .iter()
                .skip(1)
                .map(|x| hf + x * (1.0 - hf)),
        );
        let before = mesh.elements.len();
        let tb = mesh.add_block(&us, &hs, &ts, |u, h, t| {
            let p = side(h, t);
            let (g, a, rho) = (polar(&p), azimuth(&p), p.norm());
            let q = direction(g, a * (1.0 - 2.0 * u)) * rho;
            rotate_z(&q, turn).into()
        });
        let rb = mesh.add_block(&us_rim, &ws, &ts, |uu, w, t| {
            let p0 = side(0.0, t);
            let (g0, a0, rho0) = (polar(&p0), azimuth(&p0), p0.norm());
            let a = if uu <= 1.0 {
                -0.5 * pitch + uu * (a0 + 0.5 * pitch)
            } else if uu <= 2.0 {
                a0 * (1.0 - 2.0 * (uu - 1.0))
            } else {
                -a0 + (uu - 2.0) * (0.5 * pitch + a0)
            };
            let g = g0 - (1.0 - w) * rim_angle;
            let rho = rho0 * tooth.ends.along(g, t) / tooth.ends.along(g0, t);
            rotate_z(&(direction(g, a) * rho), turn).into()
        });
        element_tooth.extend(std::iter::repeat_n(k, mesh.elements.len() - before));
        blocks.push((k, tb, rb, hs));
    }
    let map = mesh.weld(1e-7 * mid.norm());
    let remap = |n: usize| map[n];
    let mut out = MemberMesh {
        mesh,
        flank_faces: vec![],
        flank_nodes: vec![],
        fillet_nodes: vec![],
        rim_nodes: vec![],
        fillet_top: hf,
        element_tooth,
    };
    let nt = ts.len() - 1;
    for (k, tb, rb, hs) in &blocks {
        for (s, flank) in [
            (BlockSide::UMin, Flank::Right),
            (BlockSide::UMax, Flank::Left),
        ] {
            // Faces above the fillet: h element index >= d.fillet.
            for (e, f) in tb.side(s) {
                let j = ((e - tb.first_element) / tb.n[0]) % tb.n[1];
                if j >= d.fillet {
                    out.flank_faces.push((e, f));
                }
            }
            let i = if s == BlockSide::UMin { 0 } else { 2 * tb.n[0] };
            for (j, &h) in hs.iter().enumerate() {
                for (l, &t) in ts.iter().enumerate().take(nt + 1) {
                    if let Some(n) = tb.node(i, j, l) {
                        let sn = SurfaceNode {
                            node: remap(n),
                            tooth: *k,
                            flank,
                            t,
                            h,
                        };
                        if j >= 2 * d.fillet {
                            out.flank_nodes.push(sn);
                        }
                        if j <= 2 * d.fillet {
                            out.fillet_nodes.push(sn);
                        }
                    }
                }
            }
        }
        out.rim_nodes
            .extend(rb.side_nodes(BlockSide::VMin).into_iter().map(remap));
    }
    out.rim_nodes.sort_unstable();
    out.rim_nodes.dedup();
    out
}

/// The height fraction h (0 at the root land, `fillet_top` where the
/// fillet meets the flank; the meshes' own h) of the point on the right
/// fillet at face fraction `t` where the fillet's tangent makes `angle`
/// (rad) with the tooth's centre line, in the tooth's transverse section
/// (the sphere through the point: polar-angle change against arc along
/// the azimuth). ISO 6336-3:2019, sec. 6.2 (external gears): the critical
/// section of the root lies at the 30-degree tangent point, where
/// sigma_F0 is rated. `None` where the fillet's tangent does not pass
/// through `angle`.
pub fn fillet_tangent_point(model: &GearModel, fillet_top: f64, t: f64, angle: f64) -> Option<f64> {
    // The tangent's angle to the centre line (the height direction) at s.
    let tilt = |s: f64| {
        let ds = 1e-5;
        let (a, b) = (
            model.ring_point(RingFace::RightFillet, (s - ds).max(0.0), t),
            model.ring_point(RingFace::RightFillet, (s + ds).min(1.0), t),
        );
        let along_height = (polar(&b) - polar(&a)).abs();
        let across = (azimuth(&b) - azimuth(&a)).abs() * polar(&a).sin();
        across.atan2(along_height)
    };
    let f = |s: f64| tilt(s) - angle;
    let (mut lo, mut hi) = (1e-4, 1.0 - 1e-4);
    if f(lo) * f(hi) > 0.0 {
        return None;
    }
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if f(m) * f(lo) > 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    Some(0.5 * (lo + hi) * fillet_top)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::stated::{design_spec, Trust};
    use crate::model::pair_models;
    use crate::spec::parse_toml;

    /// The template's text is compiled in, so the test reads no file.
    fn models(toml: &str) -> [GearModel; 2] {
        let spec = parse_toml(toml).unwrap();
        let design = design_spec(&spec, Trust::Primary).unwrap();
        pair_models(&design, &spec).unwrap()
    }

    /// Every element of three teeth of each 17:35 member is valid (positive
    /// Jacobian at nodes and Gauss points); the element count is the
    /// documented one; welding leaves the count a conforming structured
    /// mesh has; the flank nodes lie on the analytic flank.
    fn sizes(p: &[f64]) -> Vec<f64> {
        p.chunks(2)
            .zip(p.chunks(2).skip(1))
            .map(|(a, b)| b[0] - a[0])
            .collect()
    }

    const BAND: Band = Band {
        from: 0.3,
        to: 0.4,
        cell: 0.01,
        flank: Flank::Left,
        layer: 0.01,
        depth: 0.1,
    };

    /// The band is cut into cells of the size asked (0.1 / 0.01 = 10), no
    /// element is smaller, neighbours differ at most by the growth
    /// allowed, and the sizes fill the flank.
    #[test]
    fn flank_band_is_uniform_and_fine() {
        let d = Level::Medium.density();
        let e = sizes(&flank_params(d, Some(BAND)));
        let inside = e.iter().filter(|s| (**s - 0.01).abs() < 1e-9).count();
        assert_eq!(inside, 10, "{e:?}");
        assert!(e.iter().all(|s| *s >= 0.01 - 1e-9));
        for w in e.windows(2) {
            let r = w[1].max(w[0]) / w[1].min(w[0]);
            assert!(r <= GROWTH_AWAY + 1e-9, "{r} in {e:?}");
        }
        assert!((e.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // Without a band: d.flank uniform elements.
        let plain = sizes(&flank_params(d, None));
        assert_eq!(plain.len(), d.flank);
        assert!(plain
            .iter()
            .all(|s| (s - 1.0 / d.flank as f64).abs() < 1e-12));
    }

    /// Under the loaded (left, u = 1) flank: the first layer is the one
    /// asked, the layers grow at most 1.2 times to the depth asked, and the
    /// right flank takes the mirror image.
    #[test]
    fn layers_under_the_loaded_flank() {
        let d = Level::Medium.density();
        let e = sizes(&across_params(d, Some(BAND)));
        assert!((e.last().unwrap() - 0.01).abs() < 1e-12, "{e:?}");
        let mut depth = 0.0;
        for w in e.windows(2).rev() {
            depth += w[1];
            if depth >= 0.1 - 1e-12 {
                break;
            }
            assert!(w[0] / w[1] <= GROWTH_LAYERS + 1e-9, "{e:?}");
        }
        assert!((e.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let right = sizes(&across_params(
            d,
            Some(Band {
                flank: Flank::Right,
                ..BAND
            }),
        ));
        let mirrored: Vec<f64> = e.iter().rev().copied().collect();
        for (a, b) in right.iter().zip(&mirrored) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn seed001_teeth_mesh_validly() {
        let m = models(include_str!("../../templates/seed001_17x35.toml"));
        for model in &m {
            let band = |k: i64| {
                (k == 0).then_some(Band {
                    from: 0.4,
                    to: 0.5,
                    cell: 0.02,
                    ..BAND
                })
            };
            let mm = member_mesh(model, &[-1, 0, 1], Level::Coarse.density(), &band);
            // Two plain teeth and one with the band: 5 cells in the band,
            // layers: 0.01, then 6 growing at most 1.2 times to fill the
            // other 0.09 (0.01 (1.2 + ... + 1.2^5) = 0.089 falls short),
            // 7 in all, before the d.across others.
            let d = Level::Coarse.density();
            let band_tooth =
                (7 + d.across) * (d.fillet + flank_params(d, band(0)).len() / 2) * d.along
                    + (7 + d.across + 2 * d.land) * d.rim * d.along;
            assert_eq!(
                mm.mesh.elements.len(),
                2 * Level::Coarse.elements_per_tooth() + band_tooth
            );
            assert!(mm.mesh.min_jacobian() > 0.0);
            // Every node used by some element (welding left no orphan).
            let mut used = vec![false; mm.mesh.nodes.len()];
            for e in &mm.mesh.elements {
                for &n in e {
                    used[n] = true;
                }
            }
            assert!(used.iter().all(|u| *u));
            for sn in mm
                .flank_nodes
                .iter()
                .filter(|s| s.tooth == 0 && s.flank == Flank::Right)
            {
                let s = (sn.h - mm.fillet_top) / (1.0 - mm.fillet_top);
                let exact = model.ring_point(RingFace::RightFlank, s, sn.t);
                let p = mm.mesh.nodes[sn.node];
                let d = (V3::new(p[0], p[1], p[2]) - exact).norm();
                assert!(d < 1e-9, "{d}");
            }
        }
    }
}
