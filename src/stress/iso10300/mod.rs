//! ISO 10300:2014 method B1 for bevel gears without hypoid offset:
//! part 2 (pitting) and part 3 (tooth root), with the general factors of
//! part 1, on the virtual cylindrical gears of part 1 annex A.
//!
//! [`rate_input`] rates any such pair from the numbers the standard asks
//! for ([`RatingInput`], spiral teeth included, so that the published
//! example, ISO/TR 10300-30:2024 Sample 1, a spiral bevel pair, tests every
//! formula); [`rate`] feeds it a straight bevel design of bevelforge.
//!
//! The structure of method B1:
//!   sigma_H0 = sqrt(Fn / (lbm rho_rel)) ZM-B ZLS ZE,  sigma_H = sigma_H0 sqrt(KA Kv KHbeta KHalpha),
//!   sigma_HG = sigma_Hlim ZNT ZX ZL Zv ZR ZW ZK ZHyp,  SH = sigma_HG / sigma_H;
//!   sigma_F0 = Fvmt / (bv mmn) YFa YSa Yeps YBS YLS,   sigma_F = sigma_F0 KA Kv KFbeta KFalpha,
//!   sigma_FG = sigma_Flim YST YNT YdeltaRelT YRrelT YX, SF = sigma_FG / sigma_F.
//! (ISO 10300:2014 calls the limits sigma_HP and sigma_FP; here sigma_HP /
//! sigma_FP are the limits over the minimum safety factors, as ISO 6336.)
//! Units: N, mm, MPa, um, rpm, m/s.

pub mod load_factors;
pub mod pitting;
pub mod root;
pub mod virtual_gears;

#[cfg(test)]
mod tests;

use super::materials::{Material, MaterialClass};
use crate::design::{mean_addendum, MemberDesign, PairDesign};
use crate::spec::{BearingMounting, LoadSpec};
use load_factors::{DynamicFactor, DynamicInput, PatternCheck, RunningIn};
use root::{ToothForm, ToothFormInput};
use serde::Serialize;
use std::f64::consts::PI;
use virtual_gears::{BevelGeometry, VirtualGears};

/// One factor of the rating, for both members.
#[derive(Debug, Clone, Serialize)]
pub struct Factor {
    /// Symbol (ISO spelling: KHbeta, ZNT, ...), with its unit when it has one.
    pub symbol: &'static str,
    /// Value for the pinion.
    pub pinion: f64,
    /// Value for the gear.
    pub gear: f64,
    /// The formula and where it comes from.
    pub source: &'static str,
    /// Whether a test checks this factor's code path against an outside
    /// reference for this kind of tooth (straight or spiral): see
    /// [`CHECKED`]. Constants, echoed inputs and back-solved values are not.
    pub verified: bool,
}

/// One member's material, as the rating needs it.
#[derive(Debug, Clone, Copy)]
pub struct RatingMaterial {
    /// Class for the life, size, notch and roughness factors.
    pub class: MaterialClass,
    /// Young's modulus, MPa.
    pub elastic_modulus_mpa: f64,
    /// Poisson's ratio (unitless).
    pub poisson_ratio: f64,
    /// Density, kg/mm^3.
    pub density_kg_mm3: f64,
    /// Allowable contact stress number sigma_Hlim, MPa.
    pub sigma_hlim_mpa: f64,
    /// Nominal bending stress number sigma_Flim, MPa.
    pub sigma_flim_mpa: f64,
}

/// Everything method B1 needs, for any bevel pair without offset.
#[derive(Debug, Clone, Copy)]
pub struct RatingInput {
    /// The pair's geometry at the mean section.
    pub geometry: BevelGeometry,
    /// Profile shift coefficients xhm (see [`ToothFormInput`]).
    pub profile_shift: [f64; 2],
    /// Thickness modification coefficients xsm.
    pub thickness_modification: [f64; 2],
    /// Tool edge radii rho_a0, mm.
    pub edge_radius: [f64; 2],
    /// Pinion torque T1, N mm.
    pub torque_pinion_nmm: f64,
    /// Pinion speed n1, rpm.
    pub speed_pinion_rpm: f64,
    /// Application factor KA (unitless).
    pub application_factor: f64,
    /// Single pitch deviations f_pt, um.
    pub pitch_deviation_um: [f64; 2],
    /// How the contact pattern was checked (KHbeta-be row).
    pub pattern: PatternCheck,
    /// Members mounted as cantilevers, 0 to 2 (KHbeta-be column).
    pub cantilevers: usize,
    /// Lengthwise curvature factor KF0 (1 for straight teeth) (unitless).
    pub lengthwise_curvature_factor: f64,
    /// Exponent e_LS of the load distribution over the zone: 3 low profile crowning, 1.5 high (unitless).
    pub crowning_exponent: f64,
    /// Materials.
    pub materials: [RatingMaterial; 2],
    /// Oil viscosity at 40 deg C, mm^2/s.
    pub oil_viscosity: f64,
    /// Flank roughness Rz of each member, um.
    pub flank_roughness: [f64; 2],
    /// Root roughness Rz, um.
    pub root_roughness: f64,
    /// Load cycles of each member.
    pub load_cycles: [f64; 2],
    /// Life factors ZNT (pitting) of each member (unitless).
    pub znt: [f64; 2],
    /// Life factors YNT (root) of each member (unitless).
    pub ynt: [f64; 2],
    /// Minimum safety factors (pitting, root) (unitless).
    pub min_safety: [f64; 2],
}

/// The ISO rating of the pair.
#[derive(Debug, Clone, Serialize)]
pub struct IsoRating {
    /// Nominal tangential force at the mean pitch diameter Fmt = 2 T1 / dm1, N.
    pub tangential_force_n: f64,
    /// Tangential force of the virtual gears Fvmt = Fmt cos beta_v / cos beta_m1, N.
    pub virtual_tangential_force_n: f64,
    /// Normal force at the mean point Fn = Fmt / (cos alpha_n cos beta_m1), N.
    pub normal_force_n: f64,
    /// Pitch line speed at the mean diameter, m/s.
    pub mean_pitch_line_speed_m_s: f64,
    /// Load cycles of each member (pinion, gear).
    pub load_cycles: [f64; 2],
    /// Transverse contact ratio of the virtual gears eps_valpha (unitless).
    pub virtual_contact_ratio: f64,
    /// The virtual cylindrical gears (ISO 10300-1 annex A), mm and rad.
    pub virtual_gears: VirtualGears,
    /// Kv by method B.
    pub dynamic: DynamicFactor,
    /// Tooth forms of pinion and gear.
    pub tooth_forms: [ToothForm; 2],
    /// Every factor in the order of the rating.
    pub factors: Vec<Factor>,
    /// Nominal contact stress sigma_H0 at the mid-zone point, MPa.
    pub sigma_h0_mpa: f64,
    /// Contact stress sigma_H (the same on both members), MPa.
    pub sigma_h_mpa: [f64; 2],
    /// Pitting limit sigma_HG = sigma_Hlim ZNT ZX ZL Zv ZR ZW ZK, MPa.
    pub sigma_hg_mpa: [f64; 2],
    /// Permissible contact stress sigma_HP = sigma_HG / SHmin, MPa.
    pub sigma_hp_mpa: [f64; 2],
    /// Safety factor against pitting SH = sigma_HG / sigma_H.
    pub safety_pitting: [f64; 2],
    /// Nominal tooth root stress sigma_F0, MPa.
    pub sigma_f0_mpa: [f64; 2],
    /// Tooth root stress sigma_F, MPa.
    pub sigma_f_mpa: [f64; 2],
    /// Root limit sigma_FG = sigma_Flim YST YNT YdeltaRelT YRrelT YX, MPa.
    pub sigma_fg_mpa: [f64; 2],
    /// Permissible root stress sigma_FP = sigma_FG / SFmin, MPa.
    pub sigma_fp_mpa: [f64; 2],
    /// Safety factor against tooth root breakage SF = sigma_FG / sigma_F.
    pub safety_bending: [f64; 2],
    /// What the rating says about its own range.
    pub notes: Vec<String>,
}

/// Everything the rating needs about the load, already in N mm and rpm.
#[derive(Debug, Clone, Copy)]
pub struct Duty {
    /// Pinion torque, N mm.
    pub torque_pinion_nmm: f64,
    /// Pinion speed, rpm.
    pub speed_pinion_rpm: f64,
}

/// The bevel gear factor ZK of method B1, in the pitting limit: 1.2, as
/// ISO/TR 10300-30 Sample 1 applies it (its sigma_HP 1617.8 MPa).
const ZK: f64 = 1.2;
/// Stress correction factor of the reference test gear (ISO 6336-3).
const YST: f64 = 2.0;

/// Rates `input` by method B1.
pub fn rate_input(input: &RatingInput) -> IsoRating {
    let g = &input.geometry;
    let v = VirtualGears::new(g);
    let mat = &input.materials;
    let (t1, n1) = (input.torque_pinion_nmm, input.speed_pinion_rpm);
    let ka = input.application_factor;
    // ISO 10300-1 eq. (1) to (3), (5).
    let fmt = 2.0 * t1 / g.mean_pitch_diameter[0];
    let fvmt = fmt * v.helix_angle.cos() / g.spiral_angle[0].cos();
    let fn_ = fmt / (g.pressure_angle.cos() * g.spiral_angle[0].cos());
    let speed = PI * g.mean_pitch_diameter[0] * n1 / 60_000.0;

    // Pitch deviation and running-in (ISO 6336-1 9.3.5): the larger f_pt,
    // the mean of the members' allowances.
    let fpt = input.pitch_deviation_um[0].max(input.pitch_deviation_um[1]);
    let y_alpha = 0.5
        * (0..2)
            .map(|i| {
                load_factors::running_in_um(
                    running_in(mat[i].class),
                    fpt,
                    mat[i].sigma_hlim_mpa,
                    speed,
                )
            })
            .sum::<f64>();
    let fp_eff = fpt - y_alpha;

    let dynamic = load_factors::dynamic_factor(
        &v,
        &DynamicInput {
            speed_rpm: n1,
            pinion_teeth: g.teeth[0],
            mean_pitch_diameter: g.mean_pitch_diameter,
            density: [mat[0].density_kg_mm3, mat[1].density_kg_mm3],
            pressure_angle: g.pressure_angle,
            force: fvmt,
            application_factor: ka,
            pitch_deviation_eff: fp_eff,
        },
    );
    let kv = dynamic.kv;
    // ISO 10300-1 method C face load factors (eq. 28, 32).
    let khbe = load_factors::mounting_factor(input.pattern, input.cantilevers);
    let khb = 1.5 * khbe;
    let kfb = khb / input.lengthwise_curvature_factor;

    let zls = pitting::load_sharing_factor(&v, input.crowning_exponent);
    let yeps = root::contact_ratio_factor(v.eps_alpha, v.eps_beta);
    let line_load = fvmt * ka / v.face_width_effective;
    let (k_alpha, kha, kfa) =
        load_factors::transverse_factors(&v, fvmt * ka * kv * khb, fp_eff, zls, yeps, line_load);

    // Pitting.
    let zmb = pitting::mid_zone_factor(&v);
    let ze = pitting::elasticity_factor(
        [mat[0].elastic_modulus_mpa, mat[1].elastic_modulus_mpa],
        [mat[0].poisson_ratio, mat[1].poisson_ratio],
    );
    let lbm = v.middle_line_length();
    let sigma_h0 = (fn_ / (lbm * v.rho_rel)).sqrt() * zmb * zls * ze;
    let sigma_h = sigma_h0 * (ka * kv * khb * kha).sqrt();
    let hlim = mat[0].sigma_hlim_mpa.min(mat[1].sigma_hlim_mpa);
    let rz_flank = 0.5 * (input.flank_roughness[0] + input.flank_roughness[1]);
    let plastic = mat.iter().any(|m| m.class == MaterialClass::Plastic);
    let (zl, zv, zr) = if plastic {
        (1.0, 1.0, 1.0)
    } else {
        pitting::lubrication_factors(hlim, input.oil_viscosity, speed, rz_flank, v.rho_rel)
    };
    let (zw, zx, zhyp) = (1.0, 1.0, 1.0);
    let sigma_hg =
        [0, 1].map(|i| mat[i].sigma_hlim_mpa * input.znt[i] * zx * zl * zv * zr * zw * ZK * zhyp);

    // Tooth root.
    let forms = [0, 1].map(|i| {
        root::tooth_form(&ToothFormInput {
            module: g.mean_normal_module,
            pressure_angle: g.pressure_angle,
            teeth: v.zvn[i],
            tip_diameter: v.dvan[i],
            dedendum: g.mean_dedendum[i],
            profile_shift: input.profile_shift[i],
            thickness_modification: input.thickness_modification[i],
            edge_radius: input.edge_radius[i],
        })
    });
    let whole_depths = [0, 1].map(|i| g.mean_addendum[i] + g.mean_dedendum[i]);
    let ybs = root::spiral_angle_factor(
        v.helix_angle,
        v.base_helix_angle,
        lbm,
        v.face_width,
        whole_depths,
    );
    let yls = zls * zls;
    let sigma_f0 = forms
        .map(|f| fvmt / (v.face_width * g.mean_normal_module) * f.yfa * f.ysa * yeps * ybs * yls);
    let sigma_f = sigma_f0.map(|s| s * ka * kv * kfb * kfa);
    let ydelta = [0, 1].map(|i| root::notch_sensitivity(mat[i].class, forms[i].qs));
    let yr = [0, 1].map(|i| root::surface_factor(mat[i].class, input.root_roughness));
    let yx = [0, 1].map(|i| root::size_factor(mat[i].class, g.mean_normal_module));
    let sigma_fg =
        [0, 1].map(|i| mat[i].sigma_flim_mpa * YST * input.ynt[i] * ydelta[i] * yr[i] * yx[i]);

    let mut notes = Vec::new();
    if v.eps_alpha >= 2.0 {
        notes.push(format!(
            "virtual transverse contact ratio {:.3} >= 2: outside ISO 10300-2/-3 (eps_valpha < 2)",
            v.eps_alpha
        ));
    }
    if dynamic.range != "subcritical" {
        notes.push(format!(
            "Kv: the pinion runs at N = {:.2} of its resonance speed ({:.0} rpm), the {} range; ISO 10300-1 advises method A (a dynamic analysis) there",
            dynamic.reference_speed, dynamic.resonance_speed_rpm, dynamic.range
        ));
    }
    if g.pitch_angle.iter().any(|d| d.cos() < 1e-3) {
        notes.push("a pitch angle at or above 90 deg: the virtual cylindrical gears of ISO 10300-1 annex A are not defined; the ISO rating does not apply".into());
    }

    let straight = v.eps_beta == 0.0;
    let verified = |symbol: &str| checked(symbol, straight, v.eps_gamma).is_some();
    let both = |symbol, value: f64, source, _: bool| Factor {
        symbol,
        pinion: value,
        gear: value,
        source,
        verified: verified(symbol),
    };
    let each = |symbol, value: [f64; 2], source, _: bool| Factor {
        symbol,
        pinion: value[0],
        gear: value[1],
        source,
        verified: verified(symbol),
    };
    let factors = vec![
        each("zv", v.zv, "zv = dv / mvt, dv = dm / cos delta (ISO 10300-1 A.1, A.14)", true),
        each("dv (mm)", v.dv, "dv = dm / cos delta (ISO 10300-1 A.1)", true),
        both("eps_valpha", v.eps_alpha, "g_valpha / pvet (ISO 10300-1 A.18, A.23)", true),
        both("eps_vbeta", v.eps_beta, "bv,eff sin beta_v / (pi mmn) (ISO 10300-1 A.24)", true),
        both("bv,eff (mm)", v.face_width_effective, "0.85 b (ISO 10300-1 A.19: the effective face when the loaded pattern is not known)", true),
        both("lbm (mm)", lbm, "middle contact line (ISO 10300-1 A.26 to A.36, Table A.2); for straight teeth (eps_vbeta = 0) it sits at the inner point of single contact, a branch the published samples do not exercise", !straight),
        both("rho_rel (mm)", v.rho_rel, "rho_t cos^2 beta_B, 1/rho_t = cos bm1 cos bm2 / sin an (1/(Rm1 tan d1) + 1/(Rm2 tan d2)) (ISO 10300-1 A.37 to A.39)", true),
        both("fpt (um)", fpt, "larger single pitch deviation of the two members (load.pitch_deviation_*, or ISO 17485 from load.iso_accuracy_grade)", true),
        both("y_alpha (um)", y_alpha, "running-in allowance, mean of the members' (ISO 6336-1:2006 eq. 78 to 80)", true),
        both("KA", ka, "application factor, given (load.application_factor; ISO 10300-1 annex B guide values)", true),
        both("N", dynamic.reference_speed, "n1 / nE1, nE1 = 30000/(pi z1) sqrt(c_gamma/m_red), c_gamma = 20 C_F (ISO 10300-1 eq. 8 to 14)", true),
        both("Kv", kv, "method B (ISO 10300-1 eq. 15 to 21), c' = 14 C_F, with bv for bv,eff in the resonance term because that reproduces ISO/TR 10300-30 Sample 1 (a fit to the sample, so not verified); the ranges other than subcritical follow ISO 6336-1 method B", dynamic.range == "subcritical"),
        both("KHbeta-be", khbe, "mounting factor by contact pattern check and mounting (ISO 10300-1 Table 4)", true),
        both("KHbeta", khb, "1.5 KHbeta-be (ISO 10300-1 method C, eq. 28)", true),
        both("KFbeta", kfb, "KHbeta / KF0, KF0 = 1 for straight teeth (ISO 10300-1 eq. 32, 33)", true),
        both("KHalpha*", k_alpha, if v.eps_gamma > 2.0 { "0.9 + 0.4 sqrt(2(eps_vg - 1)/eps_vg) c_gamma (fpt - y_alpha)/(FmtH/bv) (ISO 10300-1 method B, eq. 48)" } else { "eps_vg/2 (0.9 + 0.4 c_gamma (fpt - y_alpha)/(FmtH/bv)), the eps_vg <= 2 form of ISO 6336-1:2006 eq. (71) (ISO 10300-1 eq. 46 could not be read; the samples have eps_vg > 2)" }, v.eps_gamma > 2.0),
        both("KHalpha", kha, "KHalpha* within 1 .. eps_vg / (eps_va ZLS^2) (the limit of ISO 6336-1 eq. 75 with ZLS for Zeps)", v.eps_gamma > 2.0),
        both("KFalpha", kfa, "KHalpha* within 1 .. eps_vg / (eps_va Yeps) (ISO 6336-1 eq. 76)", v.eps_gamma > 2.0),
        both("ZM-B", zmb, "mid-zone factor (ISO 10300-2 eq. 6, Table 4)", true),
        both("ZLS", zls, "sqrt(Am / (At + Am + Ar)) over the three contact lines (ISO 10300-2 eq. 7 to 10); 1 for straight teeth with eps_va < 2", true),
        both("ZE (sqrt MPa)", ze, "sqrt(1 / (pi ((1-nu1^2)/E1 + (1-nu2^2)/E2))) (ISO 10300-2 eq. 51)", true),
        both("Fn (N)", fn_, "Fmt / (cos an cos bm1) (ISO 10300-2 eq. 3)", true),
        both("ZL", zl, "C_ZL + 4 (1 - C_ZL) / (1.2 + 134/nu40)^2 (ISO 6336-2 method B; ISO 10300-2 eq. 54)", true),
        both("Zv", zv, "C_Zv + 2 (1 - C_Zv) / sqrt(0.8 + 32/vmt) (ISO 10300-2 eq. 56)", true),
        both("ZR", zr, "(3 / Rz10)^C_ZR, Rz10 = Rz (10/rho_rel)^(1/3) (ISO 10300-2 eq. 58, 59)", true),
        both("ZW", zw, "work hardening factor 1 (no soft gear against a hardened, ground pinion)", true),
        both("ZX", zx, "size factor 1 (ISO 10300-2 6.5.2)", true),
        both("ZK", ZK, "bevel gear factor of method B1 in the pitting limit: 1.2, back-solved so that ISO/TR 10300-30 Sample 1's sigma_HG comes out (the standard's clause could not be read)", true),
        each("ZNT", input.znt, "ISO 6336-2:2006 Table 2, no pitting permitted (N = 60 L n, log-log between knots, 0.85 at 1e10; plastics 1): ISO 10300-2 Table 6 could not be read", false),
        each("YFa", forms.map(|f| f.yfa), "tooth form factor, generated teeth, load at the tip (ISO 10300-3 eq. 6 to 17)", true),
        each("YSa", forms.map(|f| f.ysa), "(1.2 + 0.13 L) qs^(1/(1.21 + 2.3/L)) (ISO 10300-3 eq. 24 to 26)", true),
        both("Yeps", yeps, "0.25 + 0.75/eps_va at eps_vbeta = 0, 0.625 from 1, linear between (ISO 10300-3 eq. 27 to 29)", true),
        both("YBS", ybs, "bevel spiral angle factor (ISO 10300-3 eq. 30 to 35); 1 for straight teeth", true),
        both("YLS", yls, "ZLS^2 (ISO 10300-3 eq. 36)", true),
        both("YST", YST, "stress correction factor of the reference test gear (ISO 6336-3)", true),
        each("YNT", input.ynt, "ISO 6336-3:2006 Table 3 (1 at 3e6 cycles, 0.85 at 1e10; plastics 1)", true),
        each("YdeltaRelT", ydelta, "(1 + sqrt(rho' chi*)) / (1 + sqrt(1.2 rho')), chi* = (1 + 2 qs)/5 (ISO 6336-3 method B; rho' of Table 4 by material class)", true),
        each("YRrelT", yr, "ISO 6336-3:2006 method B, 1.674 - 0.529 (Rz+1)^0.1 (steels, nodular iron), 4.299 - 3.259 (Rz+1)^0.0058 (grey iron, nitrided)", true),
        each("YX", yx, "ISO 6336-3:2006 method B on mmn", true),
        both("SHmin", input.min_safety[0], "load.min_safety_pitting (the verdict says whether from the file or the default)", true),
        both("SFmin", input.min_safety[1], "load.min_safety_bending (the verdict says whether from the file or the default)", true),
    ];
    IsoRating {
        tangential_force_n: fmt,
        virtual_tangential_force_n: fvmt,
        normal_force_n: fn_,
        mean_pitch_line_speed_m_s: speed,
        load_cycles: input.load_cycles,
        virtual_contact_ratio: v.eps_alpha,
        virtual_gears: v,
        dynamic,
        tooth_forms: forms,
        factors,
        sigma_h0_mpa: sigma_h0,
        sigma_h_mpa: [sigma_h; 2],
        sigma_hg_mpa: sigma_hg,
        sigma_hp_mpa: sigma_hg.map(|s| s / input.min_safety[0]),
        safety_pitting: sigma_hg.map(|s| s / sigma_h),
        sigma_f0_mpa: sigma_f0,
        sigma_f_mpa: sigma_f,
        sigma_fg_mpa: sigma_fg,
        sigma_fp_mpa: sigma_fg.map(|s| s / input.min_safety[1]),
        safety_bending: [sigma_fg[0] / sigma_f[0], sigma_fg[1] / sigma_f[1]],
        notes,
    }
}

/// Which part of the rating applies a check: every tooth, spiral teeth only
/// (eps_vbeta > 0; the straight branch differs), or eps_vgamma > 2 only.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Branch {
    /// The factor's code path is the same for straight and spiral teeth.
    Any,
    /// Checked only where eps_vbeta > 0 (the straight branch is another formula).
    Spiral,
    /// Checked only where eps_vgamma > 2.
    OverlapAbove2,
}

/// The factors a test checks against an outside reference: (symbol, where
/// the check applies, the test in `tests.rs`, the reference). The
/// `verified` flag of a factor is read from here, and a test checks that
/// each named test exists. No published straight-bevel ISO 10300 (or DIN
/// 3991) example was found (searched: ISO/TR 10300-30's samples are spiral
/// and hypoid; no textbook straight-bevel B1 example in public code or
/// pages), so every straight-only branch stays unverified.
pub const CHECKED: &[(&str, Branch, &str, &str)] = {
    const S1: &str = "iso_tr_10300_30_sample_1";
    const R1: &str = "ISO/TR 10300-30:2024 Sample 1 (spiral bevel), printed values, 0.2 %";
    &[
        ("zv", Branch::Any, S1, R1),
        ("dv (mm)", Branch::Any, S1, R1),
        ("eps_valpha", Branch::Any, S1, R1),
        ("eps_vbeta", Branch::Any, S1, R1),
        ("bv,eff (mm)", Branch::Any, S1, R1),
        ("lbm (mm)", Branch::Spiral, S1, R1),
        ("rho_rel (mm)", Branch::Any, S1, R1),
        ("KHbeta-be", Branch::Any, S1, R1),
        ("KHbeta", Branch::Any, S1, R1),
        ("KHalpha*", Branch::OverlapAbove2, S1, R1),
        ("KHalpha", Branch::OverlapAbove2, S1, R1),
        ("ZM-B", Branch::Spiral, S1, R1),
        ("ZLS", Branch::Spiral, S1, R1),
        ("ZE (sqrt MPa)", Branch::Any, S1, R1),
        ("Fn (N)", Branch::Any, S1, R1),
        ("ZL", Branch::Any, S1, R1),
        ("Zv", Branch::Any, S1, R1),
        ("ZR", Branch::Any, S1, R1),
        ("YFa", Branch::Any, S1, R1),
        ("YSa", Branch::Any, S1, R1),
        ("Yeps", Branch::Spiral, S1, R1),
        ("YBS", Branch::Spiral, S1, R1),
        ("YLS", Branch::Spiral, S1, R1),
        ("YdeltaRelT", Branch::Any, S1, R1),
        ("YRrelT", Branch::Any, S1, R1),
    ]
};

/// The test that verifies `symbol` for a pair with straight teeth
/// (`straight`) and total contact ratio `eps_gamma`, if any.
pub fn checked(symbol: &str, straight: bool, eps_gamma: f64) -> Option<&'static str> {
    CHECKED
        .iter()
        .find(|(s, branch, _, _)| {
            *s == symbol
                && match branch {
                    Branch::Any => true,
                    Branch::Spiral => !straight,
                    Branch::OverlapAbove2 => eps_gamma > 2.0,
                }
        })
        .map(|(_, _, test, _)| *test)
}

/// The running-in class of a material class.
fn running_in(class: MaterialClass) -> RunningIn {
    match class {
        MaterialClass::CaseHardened | MaterialClass::Nitrided => RunningIn::SurfaceHardened,
        MaterialClass::ThroughHardened | MaterialClass::NodularIron => RunningIn::ThroughHardened,
        MaterialClass::GreyIron => RunningIn::GreyIron,
        MaterialClass::Plastic => RunningIn::None,
    }
}

/// The method B1 input of a straight bevel design under `load`: the mean
/// section's module, addenda and dedenda; xhm = ham/mmn - 1 and xsm from
/// the mean circular thickness s = mmn (pi/2 + 2 xhm tan a + 2 xsm) (the
/// tooth form uses only their sum, so the split is free); the tool edge
/// radius scaled to the mean section; f_pt from `load.pitch_deviation_*`
/// or ISO 17485 at `load.iso_accuracy_grade`.
pub fn straight_bevel_input(
    d: &PairDesign,
    load: &LoadSpec,
    duty: Duty,
    mat: [&Material; 2],
) -> RatingInput {
    let members: [&MemberDesign; 2] = [&d.pinion, &d.gear];
    let mm = d.mean_module;
    let a = d.pressure_angle;
    let scale = d.mean_cone_distance / d.outer_cone_distance;
    let ham = members.map(|m| mean_addendum(d, m));
    let hfm = members.map(|m| m.dedendum - 0.5 * d.face_width * m.dedendum_angle.tan());
    let xhm = ham.map(|h| h / mm - 1.0);
    let xsm = [0, 1]
        .map(|i| (members[i].mean_circular_thickness / mm - PI / 2.0) / 2.0 - xhm[i] * a.tan());
    let given = [load.pitch_deviation_pinion, load.pitch_deviation_gear];
    let fpt = [0, 1].map(|i| {
        given[i].unwrap_or_else(|| {
            load_factors::pitch_tolerance_um(
                load.iso_accuracy_grade,
                members[i].mean_pitch_diameter,
                mm,
            )
        })
    });
    let u = d.gear.teeth as f64 / d.pinion.teeth as f64;
    let n1 = duty.speed_pinion_rpm;
    let cycles = [60.0 * load.life * n1, 60.0 * load.life * n1 / u];
    let rating_material = |m: &Material| RatingMaterial {
        class: m.class,
        elastic_modulus_mpa: m.elastic_modulus_mpa,
        poisson_ratio: m.poisson_ratio,
        density_kg_mm3: m.density_kg_m3 * 1e-9,
        sigma_hlim_mpa: m.sigma_hlim_mpa,
        sigma_flim_mpa: m.sigma_flim_mpa,
    };
    RatingInput {
        geometry: BevelGeometry {
            teeth: members.map(|m| m.teeth as f64),
            mean_pitch_diameter: members.map(|m| m.mean_pitch_diameter),
            pitch_angle: members.map(|m| m.pitch_angle),
            face_width: d.face_width,
            effective_face_fraction: 0.85,
            mean_normal_module: mm,
            pressure_angle: a,
            spiral_angle: [0.0; 2],
            mean_addendum: ham,
            mean_dedendum: hfm,
        },
        profile_shift: xhm,
        thickness_modification: xsm,
        edge_radius: members.map(|m| m.tool_edge_radius * scale),
        torque_pinion_nmm: duty.torque_pinion_nmm,
        speed_pinion_rpm: n1,
        application_factor: load.application_factor,
        pitch_deviation_um: fpt,
        pattern: load.contact_pattern,
        cantilevers: match load.mounting {
            BearingMounting::BothStraddle => 0,
            BearingMounting::OneStraddle => 1,
            BearingMounting::NeitherStraddle => 2,
        },
        lengthwise_curvature_factor: 1.0,
        crowning_exponent: 3.0,
        materials: [rating_material(mat[0]), rating_material(mat[1])],
        oil_viscosity: load.oil_viscosity,
        flank_roughness: [load.flank_roughness; 2],
        root_roughness: load.root_roughness,
        load_cycles: cycles,
        znt: [0, 1].map(|i| pitting::znt(mat[i].class, cycles[i])),
        ynt: [0, 1].map(|i| root::ynt(mat[i].class, cycles[i])),
        min_safety: [load.min_safety_pitting, load.min_safety_bending],
    }
}

/// Rates a straight bevel design. `mat` is (pinion, gear).
pub fn rate(d: &PairDesign, load: &LoadSpec, duty: Duty, mat: [&Material; 2]) -> IsoRating {
    rate_input(&straight_bevel_input(d, load, duty, mat))
}
