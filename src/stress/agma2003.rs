//! ANSI/AGMA 2003-B97 (C10 keeps the formulas) for straight bevel gears, in
//! US customary units as the standard writes them, with the equations as
//! Shigley's *Mechanical Engineering Design*, 9th ed., sec. 15-3 and 15-4
//! (eqs. 15-1 to 15-23), reproduces them:
//!
//! - contact stress number s_c = C_p sqrt(Wt / (F d_P I) K_o K_v K_m C_s C_xc) (15-1)
//! - bending stress number s_t = Wt / F P_d K_o K_v K_s K_m / (K_x J) (15-3)
//! - allowables s_wc = s_ac C_L C_H / (S_H K_T C_R), s_wt = s_at K_L / (S_F K_T K_R)
//!
//! The geometry factors I and J are computed from the pair's geometry
//! (AGMA 2003 annex C, [`super::agma_geometry`], [`super::agma_bending`]);
//! `load.agma_geometry_i` and `load.agma_geometry_j_*`, chart values (AGMA
//! 2003 annex D; Shigley Figs. 15-6, 15-7), override them, and the report
//! says which was used.

use super::agma_bending::{bending_geometry_factors_with, BendingGeometry, CHART_EDGE_RADIUS};
use super::agma_geometry::{pitting_geometry_factor, PittingGeometry};
use super::materials::{Material, PSI_MPA};
use crate::design::PairDesign;
use crate::spec::{BearingMounting, LoadSpec};
use serde::Serialize;
use std::f64::consts::PI;

/// 1 N*m in lbf*in.
pub const NM_LBFIN: f64 = 8.850_746;

/// One factor, with its source.
#[derive(Debug, Clone, Serialize)]
pub struct AgmaFactor {
    /// Symbol as AGMA writes it.
    pub symbol: &'static str,
    /// Pinion value (unit in the symbol when not unitless).
    pub pinion: f64,
    /// Gear value.
    pub gear: f64,
    /// Equation and source.
    pub source: &'static str,
}

/// The AGMA rating (stresses in psi and MPa).
#[derive(Debug, Clone, Serialize)]
pub struct AgmaRating {
    /// Transmitted load at the outer pitch diameter Wt = 2 T / d, lbf.
    pub transmitted_load_lbf: f64,
    /// Pitch line velocity at the outer pitch diameter, ft/min.
    pub pitch_line_velocity_ft_min: f64,
    /// Highest pitch line velocity of Kv's range, [A + (Qv - 3)]^2, ft/min.
    pub max_pitch_line_velocity_ft_min: f64,
    /// Outer transverse diametral pitch Pd, 1/in.
    pub diametral_pitch_per_in: f64,
    /// Face width F, in.
    pub face_width_in: f64,
    /// Pinion outer pitch diameter d_P, in.
    pub pitch_diameter_in: f64,
    /// Stress cycles (pinion, gear).
    pub load_cycles: [f64; 2],
    /// Every factor.
    pub factors: Vec<AgmaFactor>,
    /// I as computed from the geometry (AGMA 2003 annex C), with the numbers
    /// it comes from; None with the reason in `notes` when it cannot be.
    pub computed_geometry_i: Option<PittingGeometry>,
    /// Which I the contact stress used: "computed" (AGMA 2003 annex C),
    /// "given" (`load.agma_geometry_i`, overriding the computed one) or "none".
    pub geometry_i_used: &'static str,
    /// J of the pinion and the gear as computed from the geometry (AGMA 2003
    /// annex C), with the numbers they come from; None with the reason in
    /// `notes` when they cannot be.
    pub computed_geometry_j: Option<[BendingGeometry; 2]>,
    /// Which J each member's bending stress used (pinion, gear): "computed",
    /// "given" (`load.agma_geometry_j_*`, overriding the computed one) or "none".
    pub geometry_j_used: [&'static str; 2],
    /// The tool edge radius the computed J is taken on and J's
    /// sensitivity to it; None when J is not computed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub geometry_j_edge_radius: Option<JEdgeRadius>,
    /// Contact stress number s_c, psi (None: I neither computed nor given).
    pub contact_stress_psi: Option<f64>,
    /// Contact stress number s_c, MPa.
    pub contact_stress_mpa: Option<f64>,
    /// Permissible contact stress s_wc (pinion, gear), psi (None: no s_ac).
    pub permissible_contact_psi: [Option<f64>; 2],
    /// Safety factor S_H = s_ac C_L C_H / (K_T C_R s_c).
    pub safety_pitting: [Option<f64>; 2],
    /// Bending stress number s_t (pinion, gear), psi (None: J neither computed nor given).
    pub bending_stress_psi: [Option<f64>; 2],
    /// Bending stress number s_t, MPa.
    pub bending_stress_mpa: [Option<f64>; 2],
    /// Permissible bending stress s_wt, psi (None: no s_at).
    pub permissible_bending_psi: [Option<f64>; 2],
    /// Safety factor S_F = s_at K_L / (K_T K_R s_t).
    pub safety_bending: [Option<f64>; 2],
    /// What could not be rated, and why.
    pub notes: Vec<String>,
}

/// Dynamic factor Kv = ((A + sqrt(vt)) / A)^B, B = 0.25 (12 - Qv)^(2/3),
/// A = 50 + 56 (1 - B) (Shigley eq. 15-5/15-6); returns (Kv, vt_max).
pub fn dynamic_factor(qv: f64, vt_ft_min: f64) -> (f64, f64) {
    let b = 0.25 * (12.0 - qv).powf(2.0 / 3.0);
    let a = 50.0 + 56.0 * (1.0 - b);
    (
        ((a + vt_ft_min.sqrt()) / a).powf(b),
        (a + (qv - 3.0)).powi(2),
    )
}

/// Size factor for bending Ks = 0.4867 + 0.2132 / Pd (0.5 <= Pd <= 16),
/// 0.5 above (Shigley eq. 15-10).
pub fn size_factor_bending(pd: f64) -> f64 {
    if pd > 16.0 {
        0.5
    } else {
        0.4867 + 0.2132 / pd
    }
}

/// Size factor for pitting Cs = 0.125 F + 0.4375 (0.5 <= F <= 4.5 in), 0.5
/// below, 1 above (Shigley eq. 15-9).
pub fn size_factor_pitting(f_in: f64) -> f64 {
    if f_in < 0.5 {
        0.5
    } else if f_in > 4.5 {
        1.0
    } else {
        0.125 * f_in + 0.4375
    }
}

/// Stress cycle factor for pitting C_L = 2 (1e3 <= N < 1e4),
/// 3.4822 N^-0.0602 (1e4 <= N <= 1e10) (Shigley eq. 15-14).
pub fn cycle_factor_pitting(n: f64) -> f64 {
    if n < 1e4 {
        2.0
    } else {
        3.4822 * n.powf(-0.0602)
    }
}

/// Stress cycle factor for bending, critical applications: K_L = 2.7
/// (1e2 <= N < 1e3), 6.1514 N^-0.1192 (1e3 <= N < 3e6),
/// 1.683 N^-0.0323 (3e6 <= N <= 1e10) (Shigley eq. 15-15).
pub fn cycle_factor_bending(n: f64) -> f64 {
    if n < 1e3 {
        2.7
    } else if n < 3e6 {
        6.1514 * n.powf(-0.1192)
    } else {
        1.683 * n.powf(-0.0323)
    }
}

/// Reliability factor K_R = 0.50 - 0.25 log10(1 - R) (0.99 <= R <= 0.999),
/// 0.70 - 0.15 log10(1 - R) (0.90 <= R < 0.99) (Shigley eq. 15-20); C_R = sqrt(K_R).
pub fn reliability_factor(r: f64) -> f64 {
    let l = (1.0 - r).log10();
    if r >= 0.99 {
        0.50 - 0.25 * l
    } else {
        0.70 - 0.15 * l
    }
}

/// On which tool edge radius the computed J stands, and how much it moves
/// with it: the level of J for a given radius has one outside reference
/// only (the chart point J is calibrated on, [`CHART_EDGE_RADIUS`]).
#[derive(Debug, Clone, Serialize)]
pub struct JEdgeRadius {
    /// "chart" (no `pair.tool_edge_radius`: J on the chart's calibrated
    /// radius, 0.12 m) or "given" (J on the file's `pair.tool_edge_radius`).
    pub basis: &'static str,
    /// The edge radius J is computed on, at the heel, mm (pinion, gear).
    pub edge_radius_mm: [f64; 2],
    /// The tooth geometry's own edge radius at the heel, mm (pinion, gear):
    /// the one the solids (and the FE model) are cut with.
    pub geometry_edge_radius_mm: [f64; 2],
    /// J at half the basis radius (pinion, gear); NaN where that fillet
    /// cannot be constructed.
    pub j_at_half: [f64; 2],
    /// J at the basis radius (pinion, gear): the J used.
    pub j: [f64; 2],
    /// J at 1.5 times the basis radius (pinion, gear); NaN where the radius
    /// reaches the mean dedendum.
    pub j_at_one_and_a_half: [f64; 2],
    /// J at the geometry's own edge radius (pinion, gear); NaN where it
    /// cannot be computed.
    pub j_at_geometry: [f64; 2],
    /// What the reader must know about the basis.
    pub note: String,
}

/// Rates the pair; `torque_pinion_lbfin` in lbf*in, `speed` in rpm;
/// `edge_radius_given`: the file gives `pair.tool_edge_radius` (J is then
/// computed on the geometry's radius, else on the chart's,
/// [`CHART_EDGE_RADIUS`]).
pub fn rate(
    d: &PairDesign,
    load: &LoadSpec,
    torque_pinion_lbfin: f64,
    speed: f64,
    mat: [&Material; 2],
    edge_radius_given: bool,
) -> AgmaRating {
    let mut notes = Vec::new();
    let u = d.gear.teeth as f64 / d.pinion.teeth as f64;
    let dp = d.pinion.pitch_diameter / 25.4;
    let f = d.face_width / 25.4;
    let pd = 25.4 / d.module;
    // Wt = 2 T / d at the outer pitch diameter (AGMA 2003 sec. 6).
    let wt = 2.0 * torque_pinion_lbfin / dp;
    let vt = PI * dp * speed / 12.0;
    let (kv, vt_max) = dynamic_factor(load.agma_quality, vt);
    if vt > vt_max {
        notes.push(format!(
            "pitch line velocity {vt:.0} ft/min is above Kv's range {vt_max:.0} ft/min for Qv {}",
            load.agma_quality
        ));
    }
    let ko = load.application_factor;
    let ks = size_factor_bending(pd);
    // Km = Kmb + 0.0036 F^2 (Shigley eq. 15-11), Kmb 1.00 / 1.10 / 1.25.
    let kmb = match load.mounting {
        BearingMounting::BothStraddle => 1.0,
        BearingMounting::OneStraddle => 1.1,
        BearingMounting::NeitherStraddle => 1.25,
    };
    let km = kmb + 0.0036 * f * f;
    let cs = size_factor_pitting(f);
    // Cxc = 1.5 properly crowned, 2.0 uncrowned (Shigley eq. 15-12).
    let cxc = if load.crowned { 1.5 } else { 2.0 };
    let kx = 1.0; // straight teeth (Shigley eq. 15-13)
    let kt = 1.0; // temperature factor, below 250 deg F (Shigley eq. 15-18)
    let ch = 1.0; // hardness ratio factor: 1 (no credit for a harder pinion)
    let cycles = [60.0 * load.life * speed, 60.0 * load.life * speed / u];
    let cl = cycles.map(cycle_factor_pitting);
    let kl = cycles.map(cycle_factor_bending);
    for n in cycles {
        if !(1e3..=1e10).contains(&n) {
            notes.push(format!(
                "{n:.3e} stress cycles are outside the life factors' range 1e3 to 1e10"
            ));
        }
    }
    let kr = reliability_factor(load.reliability);
    let cr = kr.sqrt();
    // Cp = sqrt(1 / (pi ((1 - nu_P^2)/E_P + (1 - nu_G^2)/E_G))), E in psi (Shigley eq. 14-13).
    let e_psi = |m: &Material| m.elastic_modulus_mpa / PSI_MPA;
    let cp = (1.0
        / (PI
            * ((1.0 - mat[0].poisson_ratio.powi(2)) / e_psi(mat[0])
                + (1.0 - mat[1].poisson_ratio.powi(2)) / e_psi(mat[1]))))
    .sqrt();
    let sh = load.min_safety_pitting;
    let sf = load.min_safety_bending;
    // I: the given chart value wins over the computed one (AGMA 2003 annex C).
    let computed_i = match pitting_geometry_factor(d) {
        Ok(g) => Some(g),
        Err(e) => {
            notes.push(format!("I not computed: {e}"));
            None
        }
    };
    let (geometry_i, geometry_i_used, i_source) = match (load.agma_geometry_i, &computed_i) {
        (Some(i), _) => (Some(i), "given", "pitting geometry factor, given (load.agma_geometry_i; AGMA 2003 annex D chart), overriding the computed value"),
        (None, Some(g)) => (Some(g.i), "computed", "pitting geometry factor, computed: Z_I = g_c rho_yo cos(alpha) / (b d_P Z_i eps_NI) (m_mt/m_et) (AGMA 2003 annex C(M), eqs. C.1M-C.42M, straight bevel)"),
        (None, None) => (None, "none", "pitting geometry factor: not computed, not given"),
    };
    let contact = geometry_i.map(|i| cp * (wt / (f * dp * i) * ko * kv * km * cs * cxc).sqrt());
    if geometry_i.is_none() {
        notes.push("pitting not rated: give load.agma_geometry_i (AGMA 2003 annex D chart; Shigley Fig. 15-6)".into());
    }
    let sac = [mat[0].agma_sac_mpa, mat[1].agma_sac_mpa].map(|s| s.map(|v| v / PSI_MPA));
    let sat = [mat[0].agma_sat_mpa, mat[1].agma_sat_mpa].map(|s| s.map(|v| v / PSI_MPA));
    for (i, m) in mat.iter().enumerate() {
        if sac[i].is_none() || sat[i].is_none() {
            notes.push(format!(
                "{}: material {} has no AGMA allowable stress numbers; give {}.agma_sac / {}.agma_sat",
                ["pinion", "gear"][i],
                m.name,
                ["pinion", "gear"][i],
                ["pinion", "gear"][i]
            ));
        }
    }
    let swc = [0, 1].map(|i| sac[i].map(|s| s * cl[i] * ch / (sh * kt * cr)));
    let safety_pitting = [0, 1].map(|i| match (sac[i], contact) {
        (Some(s), Some(c)) => Some(s * cl[i] * ch / (kt * cr * c)),
        _ => None,
    });
    // J: a given chart value wins over the computed one, member by member.
    let geometry_edge = [d.pinion.tool_edge_radius, d.gear.tool_edge_radius];
    let basis_edge = if edge_radius_given {
        geometry_edge
    } else {
        [CHART_EDGE_RADIUS * d.module; 2]
    };
    let computed_j = match bending_geometry_factors_with(d, basis_edge) {
        Ok(g) => Some(g),
        Err(e) => {
            notes.push(format!("J not computed: {e}"));
            None
        }
    };
    let j_at = |scale: f64, edge: [f64; 2]| -> [f64; 2] {
        match bending_geometry_factors_with(d, edge.map(|e| e * scale)) {
            Ok(g) => [g[0].j, g[1].j],
            Err(_) => [f64::NAN; 2],
        }
    };
    let geometry_j_edge_radius = computed_j.as_ref().map(|g| JEdgeRadius {
        basis: if edge_radius_given { "given" } else { "chart" },
        edge_radius_mm: basis_edge,
        geometry_edge_radius_mm: geometry_edge,
        j_at_half: j_at(0.5, basis_edge),
        j: [g[0].j, g[1].j],
        j_at_one_and_a_half: j_at(1.5, basis_edge),
        j_at_geometry: j_at(1.0, geometry_edge),
        note: format!(
            "J is calibrated on one chart point (AGMA 2003 annex D chart, Shigley Fig. 15-7, Example 15-1's 25:25 at a tool edge radius of {CHART_EDGE_RADIUS} m; docs/agma-bending-factor-j.md); {}",
            if edge_radius_given {
                "here on the file's pair.tool_edge_radius, whose level no chart point checks"
            } else {
                "no pair.tool_edge_radius given, so J is on that chart basis, not on the geometry's derived edge radius (which gives a higher, non-conservative J)"
            }
        ),
    });
    let given_j = [load.agma_geometry_j_pinion, load.agma_geometry_j_gear];
    let mut j = [None; 2];
    let mut geometry_j_used = ["none"; 2];
    for i in 0..2 {
        (j[i], geometry_j_used[i]) = match (given_j[i], &computed_j) {
            (Some(v), _) => (Some(v), "given"),
            (None, Some(g)) => (Some(g[i].j), "computed"),
            (None, None) => (None, "none"),
        };
        if j[i].is_none() {
            notes.push(format!(
                "{} bending not rated: give load.agma_geometry_j_{} (AGMA 2003 annex D chart; Shigley Fig. 15-7)",
                ["pinion", "gear"][i],
                ["pinion", "gear"][i]
            ));
        }
    }
    let j_source = match geometry_j_used {
        ["given", "given"] => "bending geometry factor, given (load.agma_geometry_j_*; AGMA 2003 annex D chart), overriding the computed value",
        ["computed", "computed"] => "bending geometry factor, computed: Y_J = Y_K / (eps_NJ Y_i) (r_myo/r_mpt) (b'/b) (m_mt/m_et), Lewis parabola in the generated fillet (AGMA 2003 annex C(M), eqs. C.43M-C.116M, straight bevel; s_N and h_N as in src/stress/agma_bending.rs)",
        ["none", "none"] => "bending geometry factor: not computed, not given",
        _ => "bending geometry factor: see geometry_j_used (given: load.agma_geometry_j_*, AGMA 2003 annex D chart; computed: AGMA 2003 annex C(M), eqs. C.43M-C.116M)",
    };
    let st = j.map(|ji| ji.map(|j| wt / f * pd * ko * kv * ks * km / (kx * j)));
    let swt = [0, 1].map(|i| sat[i].map(|s| s * kl[i] / (sf * kt * kr)));
    let safety_bending = [0, 1].map(|i| match (sat[i], st[i]) {
        (Some(s), Some(t)) => Some(s * kl[i] / (kt * kr * t)),
        _ => None,
    });
    let both = |symbol, v: f64, source| AgmaFactor {
        symbol,
        pinion: v,
        gear: v,
        source,
    };
    let each = |symbol, v: [f64; 2], source| AgmaFactor {
        symbol,
        pinion: v[0],
        gear: v[1],
        source,
    };
    let factors = vec![
        both("Ko", ko, "overload factor, given (load.application_factor; AGMA 2003 annex A)"),
        both("Kv", kv, "Kv = ((A + sqrt(vt))/A)^B, B = 0.25 (12 - Qv)^(2/3), A = 50 + 56 (1 - B) (Shigley eq. 15-5, 15-6)"),
        both("Ks", ks, "Ks = 0.4867 + 0.2132/Pd, 0.5 for Pd > 16 (Shigley eq. 15-10)"),
        both("Kmb", kmb, "mounting factor 1.00 / 1.10 / 1.25 (both / one / neither straddle; Shigley eq. 15-11)"),
        both("Km", km, "Km = Kmb + 0.0036 F^2 (Shigley eq. 15-11)"),
        both("Cs", cs, "Cs = 0.125 F + 0.4375 for 0.5 <= F <= 4.5 in (Shigley eq. 15-9)"),
        both("Cxc", cxc, "crowning factor 1.5 crowned, 2.0 uncrowned (Shigley eq. 15-12)"),
        both("Kx", kx, "lengthwise curvature factor, 1 for straight teeth (Shigley eq. 15-13)"),
        both("Cp (sqrt psi)", cp, "Cp = sqrt(1/(pi ((1-nu_P^2)/E_P + (1-nu_G^2)/E_G))) (AGMA 2003 sec. 20; Shigley eq. 14-13)"),
        both("I", geometry_i.unwrap_or(f64::NAN), i_source),
        each("J", j.map(|x| x.unwrap_or(f64::NAN)), j_source),
        each("C_L", cl, "C_L = 3.4822 N^-0.0602 for 1e4 <= N <= 1e10, 2 below (Shigley eq. 15-14)"),
        each("K_L", kl, "K_L = 1.683 N^-0.0323 (3e6..1e10), 6.1514 N^-0.1192 (1e3..3e6), critical (Shigley eq. 15-15)"),
        both("C_H", ch, "hardness ratio factor 1 (no credit taken; Shigley eq. 15-16/15-17)"),
        both("K_T", kt, "temperature factor 1 below 250 deg F (Shigley eq. 15-18)"),
        both("K_R", kr, "K_R = 0.50 - 0.25 log10(1 - R) (0.99..0.999), 0.70 - 0.15 log10(1 - R) (0.90..0.99) (Shigley eq. 15-20)"),
        both("C_R", cr, "C_R = sqrt(K_R) (Shigley eq. 15-20)"),
        each("s_ac (psi)", sac.map(|x| x.unwrap_or(f64::NAN)), "material (src/stress/materials.rs or *.agma_sac)"),
        each("s_at (psi)", sat.map(|x| x.unwrap_or(f64::NAN)), "material (src/stress/materials.rs or *.agma_sat)"),
        both("S_H", sh, "load.min_safety_pitting (the verdict says whether from the file or the default)"),
        both("S_F", sf, "load.min_safety_bending (the verdict says whether from the file or the default)"),
    ];
    AgmaRating {
        transmitted_load_lbf: wt,
        pitch_line_velocity_ft_min: vt,
        max_pitch_line_velocity_ft_min: vt_max,
        diametral_pitch_per_in: pd,
        face_width_in: f,
        pitch_diameter_in: dp,
        load_cycles: cycles,
        factors,
        computed_geometry_i: computed_i,
        geometry_i_used,
        computed_geometry_j: computed_j,
        geometry_j_used,
        geometry_j_edge_radius,
        contact_stress_psi: contact,
        contact_stress_mpa: contact.map(|c| c * PSI_MPA),
        permissible_contact_psi: swc,
        safety_pitting,
        bending_stress_psi: st,
        bending_stress_mpa: st.map(|s| s.map(|v| v * PSI_MPA)),
        permissible_bending_psi: swt,
        safety_bending,
        notes,
    }
}
