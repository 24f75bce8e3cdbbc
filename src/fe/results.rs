//! What one roll position's FE solution says about the pair: contact
//! pressure on the pinion's flanks (ccx's CPRESS at the slave nodes), the
//! pressure along the path toe to heel, each tooth pair's contact force and
//! share of the load (pressure integrated over the flank faces), the largest
//! root tensile stress, the loaded transmission error from the pinion's
//! reference rotation, the mesh stiffness, and the torque balance about the
//! gear axis, and with friction the tangential traction (ccx's CSHEAR) and
//! slip (CSLIP) at every loaded flank node beside its pressure. Pure: the
//! model and the parsed results in, typed values out.
//! Units: mm, N, N*mm, MPa, rad.

use super::dat::{self, DatBlock};
use super::frd::Frd;
use super::gear::{Flank, SurfaceNode};
use super::pair::{deck_nodes, PairModel};
use super::post::principal;
use super::FeError;
use crate::geom::V3;
use serde::Serialize;
use std::collections::{BTreeMap, HashMap};

/// Where on a flank.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FlankSpot {
    /// Member: "pinion" or "gear".
    pub member: &'static str,
    /// Tooth number in the member's frame.
    pub tooth: i64,
    /// Flank.
    pub flank: Flank,
    /// Lengthwise fraction, 0 toe, 1 heel.
    pub t: f64,
    /// Height fraction, 0 root land, 1 tip.
    pub h: f64,
}

/// Pressure along one pinion flank, toe to heel.
#[derive(Debug, Clone, Serialize)]
pub struct FlankPath {
    /// Pinion tooth.
    pub tooth: i64,
    /// Flank.
    pub flank: Flank,
    /// Lengthwise fractions of the node rows, 0 toe .. 1 heel.
    pub t: Vec<f64>,
    /// Largest pressure across the profile at each row, MPa.
    pub pressure_mpa: Vec<f64>,
}

/// One pair of teeth (by the pinion tooth) in contact.
#[derive(Debug, Clone, Serialize)]
pub struct PairLoad {
    /// Pinion tooth.
    pub pinion_tooth: i64,
    /// Contact force magnitude, N.
    pub force_n: f64,
    /// Its moment about the gear axis, N*mm.
    pub gear_moment_nmm: f64,
    /// Share of the total moment about the gear axis, 0..1.
    pub share: f64,
    /// Largest pressure on this pair, MPa.
    pub max_pressure_mpa: f64,
}

/// The contact traction at one loaded pinion flank node, as ccx writes it
/// at the slave nodes (*CONTACT FILE CSTR): what Coulomb's law is checked
/// on.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ContactNode {
    /// Pinion tooth.
    pub tooth: i64,
    /// Flank.
    pub flank: Flank,
    /// Lengthwise fraction, 0 toe, 1 heel.
    pub t: f64,
    /// Height fraction, 0 root land, 1 tip.
    pub h: f64,
    /// Contact pressure (CPRESS), MPa.
    pub pressure_mpa: f64,
    /// Size of the tangential traction (CSHEAR1, CSHEAR2), MPa.
    pub shear_mpa: f64,
    /// Size of the relative tangential displacement accumulated since the
    /// analysis started (one static step here), elastic and sliding parts
    /// together (CSLIP1, CSLIP2), mm.
    pub slip_mm: f64,
}

/// Results of one position.
#[derive(Debug, Clone, Serialize)]
pub struct FePositionResult {
    /// Pinion roll, rad.
    pub pinion_roll_rad: f64,
    /// Largest contact pressure, MPa.
    pub peak_contact_pressure_mpa: f64,
    /// Where.
    pub peak_at: FlankSpot,
    /// Pressure along the loaded pinion flanks.
    pub paths: Vec<FlankPath>,
    /// Every loaded pinion flank node: (tooth, t, h, pressure MPa), for
    /// the flank maps.
    pub flank_map: Vec<(i64, f64, f64, f64)>,
    /// Load per tooth pair.
    pub pairs: Vec<PairLoad>,
    /// Largest maximum principal stress on the fillets, per member, MPa.
    pub max_root_stress_mpa: [f64; 2],
    /// Where, per member.
    pub root_at: [FlankSpot; 2],
    /// Pinion rotation under load from first touch (the solver's rotation
    /// plus the initial overclosure), rad.
    pub pinion_rotation_rad: f64,
    /// Loaded transmission error as gear rotation (z1/z2 of the pinion's), rad.
    pub loaded_te_rad: f64,
    /// Mesh stiffness T1 / (rb1^2 theta1), N/um.
    pub mesh_stiffness_n_per_um: f64,
    /// Reaction moment of the held gear about its axis, N*mm.
    pub gear_reaction_nmm: f64,
    /// Moment of the integrated contact pressure about the gear axis, N*mm.
    pub contact_moment_nmm: f64,
    /// |force| of the nodal CPRESS field integrated over the pinion flanks, N.
    pub nodal_pressure_force_n: f64,
    /// ccx's own total contact force (*CONTACT PRINT CF, the integration
    /// points' forces), N.
    pub ccx_contact_force_n: f64,
    /// ccx's contact area, mm^2.
    pub ccx_contact_area_mm2: f64,
    /// Moment of ccx's contact forces on the pinion about its axis, N*mm
    /// (equals the pinion torque in equilibrium).
    pub ccx_pinion_moment_nmm: f64,
    /// Applied pinion torque times z2/z1, N*mm.
    pub expected_gear_torque_nmm: f64,
    /// Size of ccx's normal contact force (*CONTACT PRINT CF), N.
    pub ccx_normal_force_n: f64,
    /// Size of ccx's summed tangential (friction) contact force, N; round-off
    /// (about 0.01 N) frictionless.
    pub ccx_shear_force_n: f64,
    /// Largest tangential traction over the pinion flank nodes, MPa; 0
    /// frictionless.
    pub peak_contact_shear_mpa: f64,
    /// Largest ratio of tangential traction to pressure over the loaded
    /// pinion flank nodes, 1 (Coulomb: at most mu); 0 frictionless.
    pub max_shear_over_pressure: f64,
    /// Every pinion flank node with pressure above 0.
    pub contact_nodes: Vec<ContactNode>,
}

fn spot(member: &'static str, s: &SurfaceNode) -> FlankSpot {
    FlankSpot {
        member,
        tooth: s.tooth,
        flank: s.flank,
        t: s.t,
        h: s.h,
    }
}

fn v3(p: [f64; 3]) -> V3 {
    V3::new(p[0], p[1], p[2])
}

/// Reads one position from the solver's text.
pub fn read_position(
    m: &PairModel,
    frd: &Frd,
    dat_blocks: &[DatBlock],
    totals: Option<&dat::ContactTotals>,
    torque_pinion_nmm: f64,
    teeth: [u32; 2],
) -> Result<FePositionResult, FeError> {
    let missing = |what: &str| FeError::Read {
        file: ".frd/.dat".into(),
        why: format!("no {what} at the end of the step"),
    };
    let contact = frd
        .last("CONTACT", 1)
        .ok_or_else(|| missing("CONTACT block"))?;
    let kp = contact
        .component("CPRESS")
        .ok_or_else(|| missing("CPRESS component"))?;
    let pressure: HashMap<usize, f64> = contact
        .values
        .iter()
        .map(|(n, v)| (*n, v[kp].max(0.0)))
        .collect();
    let p_at = |n: usize| pressure.get(&n).copied().unwrap_or(0.0);
    let pinion_flank = deck_nodes(m, 0, &m.members[0].flank_nodes);
    // Tangential traction and slip: sizes of the two components in ccx's
    // local tangent directions (ccx 2.20 writes them with every CSTR).
    let pair_of = |a: &str, b: &str| -> Result<(usize, usize), FeError> {
        Ok((
            contact
                .component(a)
                .ok_or_else(|| missing(&format!("{a} component")))?,
            contact
                .component(b)
                .ok_or_else(|| missing(&format!("{b} component")))?,
        ))
    };
    let (ks1, ks2) = pair_of("CSHEAR1", "CSHEAR2")?;
    let (kl1, kl2) = pair_of("CSLIP1", "CSLIP2")?;
    let size =
        |n: usize, (i, j): (usize, usize)| contact.values.get(&n).map_or(0.0, |v| v[i].hypot(v[j]));
    let contact_nodes: Vec<ContactNode> = pinion_flank
        .iter()
        .filter(|s| p_at(s.node) > 0.0)
        .map(|s| ContactNode {
            tooth: s.tooth,
            flank: s.flank,
            t: s.t,
            h: s.h,
            pressure_mpa: p_at(s.node),
            shear_mpa: size(s.node, (ks1, ks2)),
            slip_mm: size(s.node, (kl1, kl2)),
        })
        .collect();
    let peak_shear = pinion_flank
        .iter()
        .map(|s| size(s.node, (ks1, ks2)))
        .fold(0.0, f64::max);
    let max_ratio = contact_nodes
        .iter()
        .map(|c| c.shear_mpa / c.pressure_mpa)
        .fold(0.0, f64::max);
    let peak = pinion_flank
        .iter()
        .max_by(|a, b| p_at(a.node).total_cmp(&p_at(b.node)))
        .ok_or_else(|| missing("pinion flank node"))?;
    // Paths: per (tooth, flank) with any pressure, the largest over the
    // profile at each row t.
    let mut rows: BTreeMap<(i64, bool), BTreeMap<u64, f64>> = BTreeMap::new();
    for s in &pinion_flank {
        let e = rows
            .entry((s.tooth, s.flank == Flank::Left))
            .or_default()
            .entry((s.t * 1e9).round() as u64)
            .or_insert(0.0);
        *e = e.max(p_at(s.node));
    }
    let paths: Vec<FlankPath> = rows
        .into_iter()
        .filter(|(_, r)| r.values().any(|p| *p > 0.0))
        .map(|((tooth, left), r)| FlankPath {
            tooth,
            flank: if left { Flank::Left } else { Flank::Right },
            t: r.keys().map(|k| *k as f64 * 1e-9).collect(),
            pressure_mpa: r.values().copied().collect(),
        })
        .collect();
    // Contact force per pinion tooth: pressure over the slave faces. The
    // pinion flank faces are the deck's first surface, element indices as
    // in the deck; tooth of a face from its first node's bookkeeping.
    let tooth_of: HashMap<usize, i64> = pinion_flank.iter().map(|s| (s.node, s.tooth)).collect();
    let mesh = &m.deck.mesh;
    let (ag, axg) = (m.axis_points[1], m.axes[1]);
    let mut per_tooth: BTreeMap<i64, (V3, f64, f64)> = BTreeMap::new();
    for (e, f) in &m.members[0].flank_faces {
        let nodes = f.nodes().map(|l| mesh.elements[*e][l]);
        let Some(&k) = nodes.iter().find_map(|n| tooth_of.get(n)) else {
            continue;
        };
        // Force on the gear = + p times the pinion's outward area vector.
        let fv = v3(mesh.face_integral(*e, *f, &p_at));
        // Moment about the gear axis with the face centre as lever point.
        let c = nodes
            .iter()
            .fold(V3::zeros(), |a, n| a + v3(mesh.nodes[*n]))
            / 8.0;
        let mom = (c - ag).cross(&fv).dot(&axg);
        let pmax = nodes.iter().map(|n| p_at(*n)).fold(0.0, f64::max);
        let entry = per_tooth.entry(k).or_insert((V3::zeros(), 0.0, 0.0));
        entry.0 += fv;
        entry.1 += mom;
        entry.2 = entry.2.max(pmax);
    }
    let total: f64 = per_tooth.values().map(|v| v.1).sum();
    let nodal_force = per_tooth.values().fold(V3::zeros(), |a, v| a + v.0).norm();
    let totals = totals.ok_or_else(|| missing("contact statistics (*CONTACT PRINT CF)"))?;
    // Moment of ccx's slave-side forces about the pinion axis: M_O - P x F
    // about the axis point P, along the axis. The force on the slave (the
    // pinion) opposes the drive torque, hence the sign.
    let (ap, axp) = (m.axis_points[0], m.axes[0]);
    let ccx_moment = -(v3(totals.moment) - ap.cross(&v3(totals.force))).dot(&axp);
    let pairs: Vec<PairLoad> = per_tooth
        .iter()
        .filter(|(_, v)| v.0.norm() > 0.0)
        .map(|(k, v)| PairLoad {
            pinion_tooth: *k,
            force_n: v.0.norm(),
            gear_moment_nmm: v.1,
            share: if total != 0.0 { v.1 / total } else { 0.0 },
            max_pressure_mpa: v.2,
        })
        .collect();
    // Root stress: the largest max principal stress at fillet nodes.
    let stress = frd
        .last("STRESS", 1)
        .ok_or_else(|| missing("STRESS block"))?;
    let mut root = [0.0f64; 2];
    let mut root_at = [spot("pinion", peak), spot("gear", peak)];
    for (i, name) in [(0usize, "pinion"), (1, "gear")] {
        for s in deck_nodes(m, i, &m.members[i].fillet_nodes) {
            if let Some(v) = stress.values.get(&s.node) {
                let p1 = principal(v)[0];
                if p1 > root[i] {
                    root[i] = p1;
                    root_at[i] = spot(name, &s);
                }
            }
        }
    }
    let (_, p_rot) = m.ref_nodes[0];
    let (_, g_rot) = m.ref_nodes[1];
    let disp = dat::at_step_end(dat_blocks, "displacements", "REFS", 1)
        .ok_or_else(|| missing("printed displacements"))?;
    let forces = dat::at_step_end(dat_blocks, "forces", "REFS", 1)
        .ok_or_else(|| missing("printed forces"))?;
    let theta = disp.node(p_rot).ok_or_else(|| missing("pinion rotation"))?[2];
    let rg = forces.node(g_rot).ok_or_else(|| missing("gear reaction"))?;
    let gear_reaction = V3::new(rg[0], rg[1], rg[2]).dot(&axg);
    let theta1 = theta + m.overclosure_pinion_rad;
    let ratio = teeth[0] as f64 / teeth[1] as f64;
    let rb1 = m.base_radius_pinion;
    let loaded: Vec<i64> = paths.iter().map(|p| p.tooth).collect();
    let flank_map = pinion_flank
        .iter()
        .filter(|s| s.flank == Flank::Left && loaded.contains(&s.tooth))
        .map(|s| (s.tooth, s.t, s.h, p_at(s.node)))
        .collect();
    Ok(FePositionResult {
        flank_map,
        pinion_roll_rad: m.pinion_roll,
        peak_contact_pressure_mpa: p_at(peak.node),
        peak_at: spot("pinion", peak),
        paths,
        pairs,
        max_root_stress_mpa: root,
        root_at,
        pinion_rotation_rad: theta1,
        loaded_te_rad: theta1 * ratio,
        // N/mm -> N/um.
        mesh_stiffness_n_per_um: torque_pinion_nmm / (rb1 * rb1 * theta1) * 1e-3,
        gear_reaction_nmm: gear_reaction,
        contact_moment_nmm: total,
        nodal_pressure_force_n: nodal_force,
        ccx_contact_force_n: v3(totals.force).norm(),
        ccx_contact_area_mm2: totals.area_mm2,
        ccx_pinion_moment_nmm: ccx_moment,
        expected_gear_torque_nmm: torque_pinion_nmm / ratio,
        ccx_normal_force_n: totals.normal_force_n.abs(),
        ccx_shear_force_n: totals.shear_force_n,
        peak_contact_shear_mpa: peak_shear,
        max_shear_over_pressure: max_ratio,
        contact_nodes,
    })
}
