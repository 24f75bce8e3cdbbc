//! The FE model of a pair at one roll position: N teeth of each member
//! around the mesh plane ([`super::gear`]), placed by the kinematics'
//! placement (mounting errors included) at the pinion roll asked and the
//! gear where the unloaded TCA puts it in drive contact, plus a small
//! overclosure so the contact is closed in the first increment. Each rim's
//! inner surface is a rigid body on a reference node on its axis; the
//! gear's is fixed, the pinion's turns about its axis under the torque.
//!
//! Units: mm, N, MPa, rad.

use super::gear::{member_mesh, Band, Density, Flank, MemberMesh, SurfaceNode};
use super::inp::{
    ConcentratedLoad, ContactLaw, ContactPair, Deck, Elastic, Fix, RigidBody, SolidSection, Step,
    Target,
};
use super::mesh::HexMesh;
use crate::design::PairDesign;
use crate::geom::{rotate_z, V3};
use crate::kinematics::mounting::Placement;
use crate::kinematics::{Mounting, TcaMesh};
use crate::model::{GearModel, RingFace};

/// What one position's model needs.
#[derive(Debug, Clone, Copy)]
pub struct PairSettings {
    /// Teeth per member around the contact (odd counts centre on the mesh plane).
    pub teeth: usize,
    /// Element counts.
    pub density: Density,
    /// Pinion torque, N*mm (positive drives).
    pub torque_pinion_nmm: f64,
    /// Materials of the pinion and of the gear.
    pub materials: [Elastic; 2],
    /// Contact modulus E* of the two, MPa (for the penalty).
    pub e_star_mpa: f64,
    /// Nominal Hertz half-width at mid-face, mm: sizes the penalty and the
    /// contact bands (sizing the bands from LTCA's pressure instead, for a
    /// crowned pair's wider ellipse, was tried and made the uncrowned
    /// mid-face reading worse: README, FE).
    pub hertz_half_width_mm: f64,
    /// Mounting errors (mm, rad).
    pub mounting: Mounting,
    /// Coulomb friction, 1; `None` frictionless.
    pub friction: Option<f64>,
}

/// Penalty slope of the contact: 30 E* / b, so the penalty layer's
/// compliance 1/K is about 1/30 of the half-space's over the Hertz strip
/// (b / E*, Johnson 1985 sec. 4.2) and the pressure and the mesh stiffness
/// carry a few percent of penalty error at most, while the slope stays low
/// enough for ccx's contact iterations to converge on coarse flanks.
pub fn penalty(e_star: f64, b: f64) -> f64 {
    30.0 * e_star / b
}

/// The Hertz line contact at mid-face with the pinion torque `t1` (N*mm)
/// on one pair spread uniformly over the face: normal force T1 / (Rm sin
/// delta_b1), the flanks' radii at the pitch point (Tredgold's virtual
/// spur gear, `stress::hertz::flank_radius`), contact modulus `e_star`
/// (MPa). Its half-width sizes the penalty and the contact bands.
pub fn nominal_contact(
    design: &PairDesign,
    t1: f64,
    e_star: f64,
) -> crate::stress::hertz::LineContact {
    let rm = design.mean_cone_distance;
    let fn_nom = t1 / (rm * design.pinion.base_angle.sin());
    let rho = |m: &crate::design::MemberDesign| {
        crate::stress::hertz::flank_radius(rm, m.pitch_angle, m.base_angle)
    };
    let (r1, r2) = (rho(&design.pinion), rho(&design.gear));
    crate::stress::hertz::line_contact(fn_nom / design.face_width, r1 * r2 / (r1 + r2), e_star)
}

/// Initial overclosure of the drive contact, as a gear rotation times the
/// base radius, mm: 0.5 um, below the loaded approach (several um).
pub const OVERCLOSURE_MM: f64 = 0.5e-3;

/// One position's model.
#[derive(Debug, Clone)]
pub struct PairModel {
    /// The deck.
    pub deck: Deck,
    /// Pinion roll, rad.
    pub pinion_roll: f64,
    /// The gear's rotation beyond nominal, rad (unloaded TE plus the
    /// overclosure).
    pub gear_offset: f64,
    /// The overclosure as pinion rotation, rad.
    pub overclosure_pinion_rad: f64,
    /// Nodes of the pinion (first) and gear meshes in the deck: offset of
    /// the gear's nodes.
    pub gear_node_offset: usize,
    /// Pinion and gear element meshes (member frames) and bookkeeping;
    /// gear node indices are member-local (add `gear_node_offset`).
    pub members: [MemberMesh; 2],
    /// Reference and rotation nodes, pinion and gear.
    pub ref_nodes: [(usize, usize); 2],
    /// Pinion axis and gear axis in the pair frame (unit).
    pub axes: [V3; 2],
    /// Points on the axes (reference node positions), mm.
    pub axis_points: [V3; 2],
    /// Pinion teeth meshed (numbers in the pinion's frame).
    pub pinion_teeth: Vec<i64>,
    /// Gear teeth meshed.
    pub gear_teeth: Vec<i64>,
    /// Pinion base-cone radius at mid-face Rm sin(delta_b1), mm.
    pub base_radius_pinion: f64,
}

/// `n` consecutive tooth numbers whose mid-face pitch points lie nearest
/// `target` (the pinion's mid-face pitch point on the mesh plane, pair frame).
fn teeth_near_mesh(
    model: &GearModel,
    to_world: &dyn Fn(&V3) -> V3,
    target: &V3,
    n: usize,
) -> Vec<i64> {
    let tooth = &model.tooth;
    let d = tooth.ends.pitch_angle;
    let centre = V3::new(d.sin(), 0.0, d.cos()) * tooth.ends.along(d, 0.5);
    let z = tooth.teeth as i64;
    let f = |k: i64| (to_world(&rotate_z(&centre, k as f64 * tooth.pitch())) - target).norm();
    let best = (0..z).min_by(|&a, &b| f(a).total_cmp(&f(b))).unwrap_or(0);
    // For even n the extra tooth goes to the nearer neighbour's side.
    let lo = if n.is_multiple_of(2) && f(best + 1) < f(best - 1) {
        best - (n as i64 - 2) / 2
    } else {
        best - (n as i64 - 1) / 2
    };
    (lo..lo + n as i64).collect()
}

fn to_world(mesh: &HexMesh, f: &dyn Fn(&V3) -> V3) -> Vec<[f64; 3]> {
    mesh.nodes
        .iter()
        .map(|p| f(&V3::new(p[0], p[1], p[2])).into())
        .collect()
}

/// Half the extra height of a contact band beyond the unloaded contact
/// points, in Hertz half-widths b: the loaded strip spans 2 b around the
/// line; 3 b a side also covers its drift under load.
pub const BAND_MARGIN_B: f64 = 3.0;

/// Depth of the fine layers under a loaded flank, in b: the Hertz stress
/// field has its largest shear at 0.78 b and has decayed to a tenth of p0
/// by about 3 b (Johnson 1985, sec. 4.3, fig. 4.5).
pub const LAYER_DEPTH_B: f64 = 3.0;

/// The contact band of each tooth in unloaded contact, per member: the
/// TCA's contact points on the pinion's drive flank carried into the
/// gear's frame, their range of the flank parameter s widened by
/// [`BAND_MARGIN_B`] a side, cells of b / `per_b` up the profile, layers of
/// b / `per_b` under the loaded flank to [`LAYER_DEPTH_B`] deep.
fn contact_bands(
    models: &[GearModel; 2],
    state: &crate::kinematics::StepResult,
    pl: &Placement,
    b: f64,
    per_b: usize,
) -> [Vec<(i64, Band)>; 2] {
    // Per member: (tooth, range of s, loaded flank).
    type Seen = Vec<(i64, (f64, f64), Flank)>;
    let mut out: [Seen; 2] = [vec![], vec![]];
    let s_of = |model: &GearModel, x: &V3| -> (i64, f64, Flank) {
        let tooth = &model.tooth;
        let prof = &tooth.profile;
        let a = crate::geom::azimuth(x);
        let k = (a / tooth.pitch()).round() as i64;
        // The right flank lies at negative azimuth from the tooth's centre.
        let flank = if a - k as f64 * tooth.pitch() < 0.0 {
            Flank::Right
        } else {
            Flank::Left
        };
        let t = tooth.ends.along_dir(&x.normalize(), 0.0);
        let t = ((x.norm() - t) / (tooth.ends.along_dir(&x.normalize(), 1.0) - t)).clamp(0.0, 1.0);
        let u = prof.flank_param_at_polar(crate::geom::polar(x));
        let tip = tooth.tip_at(t).flank_param;
        (k, (u - prof.flank_start) / (tip - prof.flank_start), flank)
    };
    for c in &state.contact {
        let tooth = &models[0].tooth;
        let u = tooth.profile.flank_param_at_polar(c.polar);
        let x = crate::geom::mirror_y(&tooth.right_flank(u, c.t));
        let x = rotate_z(&x, c.pinion_tooth as f64 * tooth.pitch());
        let xg = pl.pinion_to_gear(&x);
        for (member, point) in [(0usize, x), (1, xg)] {
            let (k, sv, flank) = s_of(&models[member], &point);
            match out[member].iter_mut().find(|(j, _, _)| *j == k) {
                Some((_, r, _)) => *r = (r.0.min(sv), r.1.max(sv)),
                None => out[member].push((k, (sv, sv), flank)),
            }
        }
    }
    let band = |model: &GearModel, (lo, hi): (f64, f64), flank: Flank| {
        let len = (model.ring_point(RingFace::RightFlank, 1.0, 0.5)
            - model.ring_point(RingFace::RightFlank, 0.0, 0.5))
        .norm();
        let w = BAND_MARGIN_B * b / len;
        // Tooth thickness at mid-face at the band's middle height.
        let s = (0.5 * (lo + hi)).clamp(0.0, 1.0);
        let right = model.ring_point(RingFace::RightFlank, s, 0.5);
        let thickness = 2.0
            * right.norm()
            * (crate::geom::azimuth(&right).abs()).sin()
            * crate::geom::polar(&right).sin();
        let cell = b / per_b as f64;
        Band {
            from: (lo - w).max(0.0),
            to: (hi + w).min(1.0),
            cell: cell / len,
            flank,
            layer: cell / thickness,
            depth: (LAYER_DEPTH_B * b / thickness).min(0.5),
        }
    };
    [0, 1].map(|m| {
        out[m]
            .iter()
            .map(|(k, r, f)| (*k, band(&models[m], *r, *f)))
            .collect()
    })
}

/// Builds the model at pinion roll `phi1` (rad).
pub fn pair_model(
    design: &PairDesign,
    models: &[GearModel; 2],
    s: &PairSettings,
    phi1: f64,
) -> PairModel {
    let (p, g) = (&models[0].tooth, &models[1].tooth);
    let tca = TcaMesh::new(p, g, design.shaft_angle, s.mounting, 8);
    let state = tca.at(phi1);
    let ratio = p.teeth as f64 / g.teeth as f64;
    let rm = design.mean_cone_distance;
    let rb1 = rm * design.pinion.base_angle.sin();
    let rb2 = rm * design.gear.base_angle.sin();
    let over = OVERCLOSURE_MM / rb2;
    let gear_offset = state.transmission_error + over;
    let pl = Placement::new(
        design.shaft_angle,
        g.teeth,
        &s.mounting,
        phi1,
        -phi1 * ratio + gear_offset,
    );
    let d1 = design.pinion.pitch_angle;
    let target = V3::new(d1.sin(), 0.0, d1.cos()) * rm;
    let pinion_teeth = teeth_near_mesh(&models[0], &|x| pl.pinion_to_world(x), &target, s.teeth);
    let gear_teeth = teeth_near_mesh(&models[1], &|x| pl.gear_to_world(x), &target, s.teeth);
    let bands = contact_bands(
        models,
        &state,
        &pl,
        s.hertz_half_width_mm,
        s.density.per_half_width,
    );
    let zs = [p.teeth as i64, g.teeth as i64];
    let band_of = |member: usize, k: i64| {
        bands[member]
            .iter()
            .find(|(j, _)| (j - k).rem_euclid(zs[member]) == 0)
            .map(|(_, b)| *b)
    };
    let pm = member_mesh(&models[0], &pinion_teeth, s.density, &|k| band_of(0, k));
    let gm = member_mesh(&models[1], &gear_teeth, s.density, &|k| band_of(1, k));
    let mut mesh = HexMesh {
        nodes: to_world(&pm.mesh, &|x| pl.pinion_to_world(x)),
        elements: pm.mesh.elements.clone(),
    };
    let off = mesh.nodes.len();
    let eoff = mesh.elements.len();
    mesh.nodes
        .extend(to_world(&gm.mesh, &|x| pl.gear_to_world(x)));
    mesh.elements
        .extend(gm.mesh.elements.iter().map(|e| e.map(|n| n + off)));
    let origin = V3::zeros();
    let axis_points = [pl.pinion_to_world(&origin), pl.gear_to_world(&origin)];
    let axes = [
        (pl.pinion_to_world(&V3::z()) - axis_points[0]).normalize(),
        (pl.gear_to_world(&V3::z()) - axis_points[1]).normalize(),
    ];
    let p_ref = mesh.add_node(axis_points[0].into());
    let p_rot = mesh.add_node(axis_points[0].into());
    let g_ref = mesh.add_node(axis_points[1].into());
    let g_rot = mesh.add_node(axis_points[1].into());
    let fix = |n: usize, first: u8, last: u8| Fix {
        target: Target::Node(n),
        first,
        last,
        value: 0.0,
    };
    let law = ContactLaw {
        penalty_n_per_mm3: penalty(s.e_star_mpa, s.hertz_half_width_mm),
        friction: s.friction,
        stick_slope_n_per_mm3: super::inp::stick_slope(penalty(
            s.e_star_mpa,
            s.hertz_half_width_mm,
        )),
    };
    let deck = Deck {
        title: format!("bevelforge fe: pinion roll {:.6} rad", phi1),
        node_sets: vec![
            ("PRIM".into(), pm.rim_nodes.clone()),
            (
                "GRIM".into(),
                gm.rim_nodes.iter().map(|n| n + off).collect(),
            ),
            ("REFS".into(), vec![p_ref, p_rot, g_ref, g_rot]),
        ],
        surfaces: vec![
            ("PFLANK".into(), pm.flank_faces.clone()),
            (
                "GFLANK".into(),
                gm.flank_faces.iter().map(|(e, f)| (e + eoff, *f)).collect(),
            ),
        ],
        mesh,
        sections: vec![
            SolidSection {
                elastic: s.materials[0],
                elements: 0..eoff,
                density_t_per_mm3: None,
            },
            SolidSection {
                elastic: s.materials[1],
                elements: eoff..eoff + gm.mesh.elements.len(),
                density_t_per_mm3: None,
            },
        ],
        contacts: vec![ContactPair {
            slave: "PFLANK".into(),
            master: "GFLANK".into(),
            law,
        }],
        rigid_bodies: vec![
            RigidBody {
                nset: "PRIM".into(),
                ref_node: p_ref,
                rot_node: p_rot,
            },
            RigidBody {
                nset: "GRIM".into(),
                ref_node: g_ref,
                rot_node: g_rot,
            },
        ],
        // Pinion: on its bearings (no translation, no tilt; the pinion axis
        // is the pair frame's z); gear: held.
        fixes: vec![
            fix(p_ref, 1, 3),
            fix(p_rot, 1, 2),
            fix(g_ref, 1, 3),
            fix(g_rot, 1, 3),
        ],
        printed_sets: vec!["REFS".into()],
        amplitudes: vec![],
        equations: vec![],
        bricks: Vec::new(),
        steps: vec![Step {
            loads: vec![ConcentratedLoad {
                node: p_rot,
                dof: 3,
                value: s.torque_pinion_nmm,
            }],
            initial_increment: 1.0,
            ..Step::default()
        }],
    };
    PairModel {
        deck,
        pinion_roll: phi1,
        gear_offset,
        overclosure_pinion_rad: over * rb2 / rb1,
        gear_node_offset: off,
        members: [pm, gm],
        ref_nodes: [(p_ref, p_rot), (g_ref, g_rot)],
        axes,
        axis_points,
        pinion_teeth,
        gear_teeth,
        base_radius_pinion: rb1,
    }
}

/// Flank nodes of a member with their deck node numbers.
pub fn deck_nodes(m: &PairModel, member: usize, nodes: &[SurfaceNode]) -> Vec<SurfaceNode> {
    let off = if member == 0 { 0 } else { m.gear_node_offset };
    nodes
        .iter()
        .map(|s| SurfaceNode {
            node: s.node + off,
            ..*s
        })
        .collect()
}
