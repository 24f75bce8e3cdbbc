//! The AGMA 2003 bending strength geometry factor J (Y_J) of each member of
//! a straight bevel pair, computed from the pair's geometry instead of read
//! off a chart.
//!
//! Source: ANSI/AGMA 2003-D19, annex C(M), eqs. C.43M to C.116M, the
//! straight-bevel branch (beta_m = 0), read from the same public
//! transcription as I (the C# program `AGMA2003D19Calc`, class
//! `GeometryFactors`; the standard itself was not reachable). On the mean
//! section's virtual spur pair ([`super::agma_geometry`]) the load acts at
//! the member's highest point of single tooth contact (contact ratio up to
//! 2, eq. C.47M); a Lewis parabola from where the load line crosses the
//! tooth's centre line is inscribed in the fillet that the tool's rounded
//! corner generates (eqs. C.70M-C.80M); the form factor Y (C.82M) is divided
//! by a Dolan-Broghamer stress correction (C.96M-C.100M) and by the load
//! sharing and inertia factors, and scaled by the load radius, the effective
//! face width and the mean-to-outer module (C.43M).
//!
//! Two readings differ from the transcription, both from the construction
//! the equations describe (docs/src/theory/agma-bending-factor-j.md gives the
//! derivation and the numbers):
//!
//! - the critical section's half thickness is s_N = r sin(zeta) - g_zb -
//!   rho cos(v): the transcription drops the tool corner centre's lateral
//!   offset g_zb, which puts the critical section outside the tooth (s_N =
//!   8.5 mm where the tooth's half thickness at the root is 5.3 mm, Shigley's Example 15-1)
//!   and triples J;
//! - the parabola's height h_N is measured from the critical section to the
//!   load line's crossing of the centre line (its vertex, as in AGMA 908-B89's
//!   h_F), i.e. the transcribed depth below the pitch circle plus Delta r_yo
//!   of eq. C.64M.
//!
//! All lengths in mm, angles in rad; the factors are dimensionless.

use super::agma_geometry::{load_sharing_ratio, mean_section, GeometryError, MeanSection};
use crate::design::PairDesign;
use serde::Serialize;

/// The computed bending geometry factor of one member and the numbers it
/// comes from.
#[derive(Debug, Clone, Serialize)]
pub struct BendingGeometry {
    /// Bending strength geometry factor J (Y_J), dimensionless (eqs. C.43M, C.44M).
    pub j: f64,
    /// Tooth form factor Y, without stress concentration, dimensionless (eq. C.82M).
    pub tooth_form_factor: f64,
    /// Stress correction factor Y_f (Dolan-Broghamer), dimensionless (eq. C.96M).
    pub stress_correction_factor: f64,
    /// Tooth form factor with stress concentration Y_K = Y / Y_f, dimensionless (eq. C.101M).
    pub form_factor_with_concentration: f64,
    /// Load sharing ratio eps_NJ, dimensionless (eq. C.104M).
    pub load_sharing_ratio: f64,
    /// Inertia factor Y_i = Z_i, dimensionless (eq. C.105M).
    pub inertia_factor: f64,
    /// Load angle at the tooth centre line alpha_h, rad (eqs. C.62M, C.63M).
    pub load_angle_rad: f64,
    /// Half thickness of the critical section s_N, mm (eq. C.77M, corrected).
    pub critical_half_thickness_mm: f64,
    /// Height h_N from the critical section to where the load line crosses the centre line, mm.
    pub load_height_mm: f64,
    /// Distance from the pitch circle to that crossing, Delta r_yo, mm (eqs. C.64M, C.65M; negative below).
    pub load_point_above_pitch_mm: f64,
    /// Smallest fillet radius r_mf, mm (eqs. C.68M, C.69M).
    pub fillet_radius_mm: f64,
    /// Tool edge radius at the mean section rho_ao, mm (the design's heel value x Rm / Re).
    pub tool_edge_radius_mm: f64,
    /// Load radius over pitch radius r_myo / r_mpt, dimensionless (eqs. C.66M, C.67M).
    pub load_radius_ratio: f64,
    /// Effective face width b', mm (eqs. C.106M-C.116M).
    pub effective_face_width_mm: f64,
}

/// The tool edge radius, as a coefficient of the outer module, on which
/// the computed J matches AGMA 2003's chart (annex D; Shigley Fig. 15-7):
/// the one chart point it is calibrated on, Shigley's Example 15-1 (25:25,
/// chart J 0.216, computed 0.2167 at F = 0.3 Re), with the other eleven
/// chart points then predicted within 2 % up to 60 teeth
/// (docs/agma-bending-factor-j.md, section 4). The design's own default
/// (c / (1 - sin alpha), 0.286 m for Gleason teeth) gives a J 12-15 %
/// higher, which no chart point supports, so J is computed on this radius
/// unless the file gives `pair.tool_edge_radius`.
pub const CHART_EDGE_RADIUS: f64 = 0.12;

/// J of the pinion and the gear (AGMA 2003 annex C(M), straight-bevel
/// branch) for the design's own tool edge radius.
pub fn bending_geometry_factors(d: &PairDesign) -> Result<[BendingGeometry; 2], GeometryError> {
    bending_geometry_factors_with(d, [d.pinion.tool_edge_radius, d.gear.tool_edge_radius])
}

/// J of the pinion and the gear with the tool edge radius at the heel
/// `edge_heel_mm` (pinion, gear) in place of the design's: the fillet J
/// assumes (the Lewis parabola inscribed in it), the rest of the geometry
/// unchanged.
pub fn bending_geometry_factors_with(
    d: &PairDesign,
    edge_heel_mm: [f64; 2],
) -> Result<[BendingGeometry; 2], GeometryError> {
    let ms = mean_section(d)?;
    let MeanSection {
        rm,
        k,
        pmbn,
        rp,
        rb,
        ro,
        gan,
        eps,
        zi,
        ..
    } = ms;
    let alpha = d.pressure_angle;
    let b = d.face_width;
    let met = d.module;
    // C.47M, C.48M: the load's place on the path, y_J from the path's middle:
    // one base pitch from the start (highest point of single tooth contact)
    // up to eps_o = 2, the middle above.
    let y_j = if eps <= 2.0 { pmbn - 0.5 * gan } else { 0.0 };
    // C.49M, C.50M (g_eta = g_alpha_n for beta_mb = 0): length of action within
    // the contact ellipse at the load point.
    let g_eta_j = (gan * gan - 4.0 * y_j * y_j).max(0.0).sqrt();
    // C.51M: the load point's distance from the start of the path.
    let y3 = 0.5 * gan + y_j;
    // C.7M, C.54M: its lengthwise place from the mean section.
    let z = [d.pinion.teeth as f64, d.gear.teeth as f64];
    let k_loc = (z[1] - z[0]) / (3.2 * z[1] + 4.0 * z[0]);
    let g_o2 = b * g_eta_j * k_loc / gan;
    // C.104M: one pair carries the load of a straight bevel up to eps_o = 2.
    let eps_nj = if eps <= 2.0 {
        1.0
    } else {
        load_sharing_ratio(g_eta_j, pmbn, y_j)
    };
    // C.106M: projected length of the instantaneous line of contact.
    let g_k = b * g_eta_j / gan;
    let sum_r = rp[0] + rp[1];
    let members = [&d.pinion, &d.gear];
    let names = ["pinion", "gear"];
    let one = |i: usize| -> Result<BendingGeometry, GeometryError> {
        let m = members[i];
        let mate = 1 - i;
        let r = rp[i];
        // C.58M, C.59M: pressure angle at the load point, on the member's own involute.
        let mate_tip = (ro[mate] * ro[mate] - rb[mate] * rb[mate]).max(0.0).sqrt();
        let alpha_l = ((y3 + sum_r * alpha.sin() - mate_tip) / rb[i]).atan();
        // C.60M-C.63M: the load point's angle from the centre line and the
        // load angle there (the annex writes zeta in degrees; radians here).
        let s = m.mean_circular_thickness;
        let zeta_h = 0.5 * s / r - involute(alpha_l) + involute(alpha);
        let alpha_h = alpha_l - zeta_h;
        // C.64M, C.65M: the load line crosses the centre line at r_b / cos(alpha_h).
        let dr = rb[i] / alpha_h.cos() - r;
        // C.66M, C.67M: radius of that crossing, moved lengthwise by g_o''.
        let load_radius_ratio = (rm + g_o2) / rm + dr / r;
        // C.45M, C.46M: mean dedendum.
        let hfm = m.dedendum - 0.5 * b * m.dedendum_angle.tan();
        // The design scales the tool's edge radius with the cone distance.
        let rho = edge_heel_mm[i] * k;
        if rho >= hfm {
            return Err(GeometryError::ToothForm(
                names[i],
                "the tool edge radius is not below the mean dedendum",
            ));
        }
        // C.68M, C.69M: the trochoid's smallest radius of curvature plus the edge radius.
        let r_mf = (hfm - rho).powi(2) / (r + hfm - rho) + rho;
        let cs = critical_section(r, s, hfm, rho, alpha, dr, k * met)
            .map_err(|why| GeometryError::ToothForm(names[i], why))?;
        // C.81M, C.82M: X_N = s_N^2 / h_N; Y = (2/3) / (m_et (1/X_N - tan(alpha_h) / (3 s_N))).
        let x_n = cs.s_n * cs.s_n / cs.h_n;
        let y = (2.0 / 3.0) / (met * (1.0 / x_n - alpha_h.tan() / (3.0 * cs.s_n)));
        // C.96M-C.100M: Y_f = H + (2 s_N / r_mf)^L (2 s_N / h_N)^M, alpha in degrees.
        let a_deg = alpha.to_degrees();
        let h = 0.3254545 - 0.0072727 * a_deg;
        let l = 0.3318182 - 0.0090909 * a_deg;
        let mm = 0.2681818 + 0.0090909 * a_deg;
        let y_f = h + (2.0 * cs.s_n / r_mf).powf(l) * (2.0 * cs.s_n / cs.h_n).powf(mm);
        // C.101M.
        let y_k = y / y_f;
        let b_eff = effective_face_width(b, g_k, g_o2, cs.h_n);
        // C.43M, C.44M: Y_J = Y_K / (eps_NJ Y_i) (r_myo / r_mpt) (b' / b) (m_mt / m_et).
        let j = y_k / (eps_nj * zi) * load_radius_ratio * (b_eff / b) * k;
        Ok(BendingGeometry {
            j,
            tooth_form_factor: y,
            stress_correction_factor: y_f,
            form_factor_with_concentration: y_k,
            load_sharing_ratio: eps_nj,
            inertia_factor: zi,
            load_angle_rad: alpha_h,
            critical_half_thickness_mm: cs.s_n,
            load_height_mm: cs.h_n,
            load_point_above_pitch_mm: dr,
            fillet_radius_mm: r_mf,
            tool_edge_radius_mm: rho,
            load_radius_ratio,
            effective_face_width_mm: b_eff,
        })
    };
    Ok([one(0)?, one(1)?])
}

/// inv(a) = tan(a) - a.
fn involute(a: f64) -> f64 {
    a.tan() - a
}

/// The critical section: half thickness s_N and parabola height h_N, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CriticalSection {
    /// Half thickness s_N, mm.
    pub s_n: f64,
    /// Height h_N from the section to the load line's crossing of the centre line, mm.
    pub h_n: f64,
    /// Roll distance g_fo of the tool at the tangency, mm.
    pub g_fo: f64,
}

/// The fillet point generated when the tool has rolled `g_fo` (eqs.
/// C.71M-C.78M): (s_N, h_N, v), with h_N from the pitch circle. The tool
/// corner's centre lies g_yb = h_fm - rho below the pitch line and g_o from
/// the tooth's centre line; rolled by zeta = g_fo / r it sits at (g_zb,
/// g_za) from the pitch point, seen from the tooth; the fillet point lies
/// rho beyond it on the line from the pitch point (the cutting normal
/// passes through the instantaneous centre), so its distance from the
/// centre line is r sin(zeta) - g_zb - rho cos(v) (the transcription drops
/// g_zb) and its depth below the pitch circle on the centre line
/// r (1 - cos(zeta)) + g_za + rho sin(v).
pub(crate) fn fillet_point(
    r: f64,
    s: f64,
    hfm: f64,
    rho: f64,
    alpha: f64,
    g_fo: f64,
) -> (f64, f64, f64) {
    let g_yb = hfm - rho;
    let g_o = 0.5 * s + hfm * alpha.tan() + rho * (1.0 / alpha.cos() - alpha.tan());
    let zeta = g_fo / r;
    let g_x = g_fo - g_o;
    let g_za = g_yb * zeta.cos() - g_x * zeta.sin();
    let g_zb = g_yb * zeta.sin() + g_x * zeta.cos();
    let v = g_za.atan2(g_zb);
    let s_n = r * zeta.sin() - g_zb - rho * v.cos();
    let h_n = r * (1.0 - zeta.cos()) + g_za + rho * v.sin();
    (s_n, h_n, v)
}

/// Solves the tangency of the Lewis parabola with the fillet, s_N cot(v) /
/// h_N = 2 (eqs. C.79M, C.80M), h_N measured to the load line's crossing
/// `dr` above the pitch circle. The annex starts a secant iteration at g_o +
/// g_yb; here the root is bracketed by stepping the roll distance from g_o
/// (corner centre below the pitch point, where the ratio is near 0) in
/// steps of m_mt / 20 and then bisected, which cannot jump to another
/// branch. `m` (the mean module, mm) only sets the step.
pub(crate) fn critical_section(
    r: f64,
    s: f64,
    hfm: f64,
    rho: f64,
    alpha: f64,
    dr: f64,
    m: f64,
) -> Result<CriticalSection, &'static str> {
    let g_o = 0.5 * s + hfm * alpha.tan() + rho * (1.0 / alpha.cos() - alpha.tan());
    // Residual of the tangency condition; None where the point is not on
    // the fillet's working part (v outside (0, 90 deg), s_N or h_N <= 0).
    let f = |g: f64| -> Option<f64> {
        let (s_n, h_n, v) = fillet_point(r, s, hfm, rho, alpha, g);
        let h = h_n + dr;
        (v > 0.0 && v < std::f64::consts::FRAC_PI_2 && s_n > 0.0 && h > 0.0)
            .then(|| s_n / v.tan() / h - 2.0)
    };
    let step = 0.05 * m;
    let mut lo = g_o;
    let mut f_lo = f(lo).unwrap_or(-2.0);
    // 200 steps: ten mean modules of roll, beyond any fillet.
    let mut hi = None;
    for i in 1..=200 {
        let g = g_o + i as f64 * step;
        match f(g) {
            Some(v) if v >= 0.0 => {
                hi = Some(g);
                break;
            }
            Some(v) => {
                lo = g;
                f_lo = v;
            }
            None => {}
        }
    }
    let mut hi = hi.ok_or("the Lewis parabola touches no point of the fillet")?;
    if f_lo >= 0.0 {
        return Err("the Lewis parabola touches no point of the fillet");
    }
    // Bisection to the last bit (the bracket halves each time).
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        match f(mid) {
            Some(v) if v < 0.0 => lo = mid,
            Some(_) => hi = mid,
            None => return Err("the fillet point left the working fillet during the search"),
        }
    }
    let g_fo = 0.5 * (lo + hi);
    let (s_n, h_n, _) = fillet_point(r, s, hfm, rho, alpha, g_fo);
    Ok(CriticalSection {
        s_n,
        h_n: h_n + dr,
        g_fo,
    })
}

/// Effective face width b' (eqs. C.107M-C.111M, beta_m = 0): the contact
/// line's projected length g_K plus the toe and heel increments Delta b',
/// each spread over the parabola height as h_N atan(Delta b' / h_N); an
/// increment that comes out negative moves all of b - g_K to the other end.
fn effective_face_width(b: f64, g_k: f64, g_o2: f64, h_n: f64) -> f64 {
    let toe = 0.5 * (b - g_k) + g_o2;
    let heel = 0.5 * (b - g_k) - g_o2;
    let (toe, heel) = match (toe >= 0.0, heel >= 0.0) {
        (true, true) => (toe, heel),
        (true, false) => (b - g_k, 0.0),
        (false, true) => (0.0, b - g_k),
        (false, false) => (0.0, 0.0),
    };
    h_n * ((toe / h_n).atan() + (heel / h_n).atan()) + g_k
}
