//! The rating against numbers from outside the code.

use super::agma2003::{
    cycle_factor_bending, cycle_factor_pitting, dynamic_factor, reliability_factor,
    size_factor_bending, size_factor_pitting,
};
use super::*;
use crate::spec::parse_toml;

fn template(name: &str) -> PairSpec {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/templates/");
    parse_toml(&std::fs::read_to_string(format!("{path}{name}")).unwrap()).unwrap()
}

/// Relative agreement to the digits a book prints: |a - b| <= rel |b|.
fn near(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

fn factor(r: &agma2003::AgmaRating, symbol: &str) -> f64 {
    r.factors
        .iter()
        .find(|f| f.symbol == symbol)
        .unwrap()
        .pinion
}

/// Shigley, *Mechanical Engineering Design*, 9th ed., Example 15-1
/// (straight miter gears, Pd 5, 25 teeth, F 1.10 in, 600 rev/min, Qv 7,
/// grade 1 through-hardened 180 HB, uncrowned, neither straddle, 1e7
/// cycles, R 0.99, SF = SH = 1), printed values as reproduced in the test of
/// r3kste/pydome (tests/gears/test_bevel.py): vt 785.4 ft/min, Kv 1.299,
/// vt,max 4769 ft/min, Ks 0.529, Kmb 1.25, Km 1.254, I 0.065, J 0.216,
/// K_L 1, C_L 1.32, K_R = C_R = 1, s_at 10 020 psi, s_ac 85 000 psi,
/// s_wc 112 200 psi, Cs 0.575, Cxc 2, Cp 2290; bending-limited
/// Wt = 552.6 lbf (s_t = s_wt = 10 020 psi) and wear-limited
/// Wt = 458.1 lbf (s_c = s_wc = 112 200 psi).
#[test]
fn agma_matches_shigley_example_15_1() {
    let spec = template("shigley_ex15_1_miter.toml");
    let r = rate(&spec, Trust::Primary).unwrap();
    let a = &r.agma2003;
    assert!(near(a.pitch_diameter_in, 5.0, 1e-9));
    assert!(near(a.pitch_line_velocity_ft_min, 785.4, 5e-5));
    // Printed 4769 ft/min; [65.064 + 4]^2 = 4769.8 (the book drops the decimals).
    assert!(near(a.max_pitch_line_velocity_ft_min, 4769.0, 5e-4));
    assert!(near(factor(a, "Kv"), 1.299, 5e-4));
    assert!(near(factor(a, "Ks"), 0.529, 1e-3));
    assert_eq!(factor(a, "Kmb"), 1.25);
    assert!(near(factor(a, "Km"), 1.254, 5e-4));
    assert!(near(factor(a, "Cs"), 0.575, 1e-3));
    assert_eq!(factor(a, "Cxc"), 2.0);
    assert!(near(factor(a, "Cp (sqrt psi)"), 2290.0, 5e-4));
    assert!(near(factor(a, "K_L"), 1.0, 1e-3));
    assert!(near(factor(a, "C_L"), 1.32, 5e-3));
    assert!(near(factor(a, "K_R"), 1.0, 1e-12));
    // (The template's torque is the printed Wt = 552.6 lbf times rp = 2.5 in,
    // so Wt itself is an input here, not checked.)
    // s_t at the printed Wt is the printed allowable. The book solved for Wt
    // with its factors rounded to 4 digits (Kv 1.299, Ks 0.529, Km 1.254);
    // the unrounded 1.2993, 0.52934, 1.25436 are 0.12 % larger together, so
    // s_t = 10 032 psi: the printed 10 020 to 1.5e-3.
    let st = a.bending_stress_psi[0].unwrap();
    assert!(near(st, 10_020.0, 1.5e-3), "s_t {st}");
    assert!(near(a.permissible_bending_psi[0].unwrap(), 10_020.0, 1e-3));
    assert!(
        near(a.safety_bending[0].unwrap(), 1.0, 2e-3),
        "{:?}",
        a.safety_bending
    );
    assert!(near(a.permissible_contact_psi[0].unwrap(), 112_200.0, 1e-3));

    // The wear-limited load: 458.1 lbf gives s_c = s_wc = 112 200 psi.
    let mut wear = spec.clone();
    wear.load.torque_pinion = Some(458.1 * 2.5);
    let w = rate(&wear, Trust::Primary).unwrap().agma2003;
    let sc = w.contact_stress_psi.unwrap();
    assert!(near(sc, 112_200.0, 1e-3), "s_c {sc}");
    assert!(near(w.safety_pitting[0].unwrap(), 1.0, 2e-3));
}

/// The second part of Example 15-1 (1e9 cycles, R = 0.995, SF = SH = 1.5)
/// prints K_L 0.8618, K_R 1.075, C_R 1.037, C_L 1, s_wt 5355 psi,
/// Wt 295.4 lbf, s_wc 54 640 psi.
#[test]
fn agma_factors_of_example_15_1_second_part() {
    assert!(near(cycle_factor_bending(1e9), 0.8618, 1e-4));
    assert!(near(reliability_factor(0.995), 1.075, 1e-3));
    assert!(near(reliability_factor(0.995).sqrt(), 1.037, 1e-3));
    assert!(near(cycle_factor_pitting(1e9), 1.0, 5e-3));
    let swt = 10_020.0 * cycle_factor_bending(1e9) / (1.5 * reliability_factor(0.995));
    assert!(near(swt, 5355.0, 1e-3));
    let swc = 85_000.0 * cycle_factor_pitting(1e9) / (1.5 * reliability_factor(0.995).sqrt());
    assert!(near(swc, 54_640.0, 2e-3));
    let (kv, _) = dynamic_factor(7.0, 785.4);
    let wt = swt * 1.1 * 0.216 / (5.0 * kv * size_factor_bending(5.0) * (1.25 + 0.0036 * 1.21));
    assert!(near(wt, 295.4, 2e-3));
    assert!(near(size_factor_pitting(1.1), 0.575, 1e-3));
}

/// ISO 10300 method B1 on seed 001 (17:35, m 3, 25 deg, b 12, 100 N*m on
/// the gear, 1500 rpm, case-hardened steel E 206 000, nu 0.3) by hand:
/// ZE = sqrt(206000 / (2 pi 0.91)) = 189.812 sqrt(MPa); KHbeta = 1.5 x 1.10
/// = 1.65 (one member cantilever, pattern checked under light load, ISO
/// 10300-1 Table 4); YST 2; and sigma_H0 = sqrt(Fn / (lbm rho_rel)) ZM-B
/// ZLS ZE is the Hertz line-contact pressure (Johnson, sec. 4.2) of the
/// virtual spur pair at the line load Fn / lbm, times ZM-B ZLS: with the
/// Hertz module's pressure at Fn / b that is sqrt(b / lbm) ZM-B ZLS p0.
#[test]
fn iso_factors_by_hand_on_seed001() {
    let mut spec = template("seed001_17x35.toml");
    spec.load.torque_gear = Some(100.0);
    spec.load.speed_pinion = Some(1500.0);
    let r = rate(&spec, Trust::Primary).unwrap();
    let i = &r.iso10300;
    let f = |s: &str| i.factors.iter().find(|x| x.symbol == s).unwrap().pinion;
    assert!(near(f("ZE (sqrt MPa)"), 189.812, 1e-5));
    assert!(near(f("KHbeta"), 1.65, 1e-12));
    assert!(near(f("YST"), 2.0, 1e-12));
    assert_eq!(f("ZLS"), 1.0);
    let lbm = f("lbm (mm)");
    let b = 12.0;
    assert!(near(
        i.sigma_h0_mpa,
        (b / lbm).sqrt() * f("ZM-B") * r.hertz.virtual_spur_peak_pressure_mpa,
        1e-9
    ));
    // Fn = Fmt / cos a for straight teeth.
    assert!(near(
        i.normal_force_n,
        i.tangential_force_n / 25f64.to_radians().cos(),
        1e-12
    ));
    // Torque on the gear 100 N*m -> pinion 100 x 17/35 N*m.
    assert!(near(r.load.torque_pinion_nm, 100.0 * 17.0 / 35.0, 1e-12));
    // Cycles: 60 x 20000 h x 1500 rpm = 1.8e9 (pinion), x 17/35 (gear).
    assert!(near(i.load_cycles[0], 1.8e9, 1e-12));
    // The pinion, with fewer teeth, has the larger form factor.
    let yfa = i.factors.iter().find(|x| x.symbol == "YFa").unwrap();
    assert!(yfa.pinion > yfa.gear);
}

/// The torque keys: neither is an error naming both keys; US units convert
/// lbf*in to N*m (1 N*m = 8.850746 lbf*in).
#[test]
fn load_keys_are_checked() {
    let spec = template("seed000_miter_35x35.toml");
    let e = rate(&spec, Trust::Primary).unwrap_err();
    assert!(matches!(e, super::StressError::Spec(_)), "{e}"); // exit code 2
    assert!(e.to_string().contains("load.torque_pinion"));
    let mut us = template("seed000_miter_stress.toml");
    us.load.units = LoadUnits::Us;
    us.load.torque_gear = Some(885.0746);
    let r = rate(&us, Trust::Primary).unwrap();
    assert!(near(r.load.torque_gear_nm, 100.0, 1e-9));
    let both = parse_toml(
        "[pair]\nteeth_pinion = 17\nteeth_gear = 35\nmodule = 3\nface_width = 12\n[load]\ntorque_pinion = 1\ntorque_gear = 2\n",
    )
    .unwrap_err();
    assert!(both
        .to_string()
        .contains("load.torque_pinion, load.torque_gear"));
}

/// AGMA 2003's I computed from the geometry (annex C, straight bevel)
/// against Shigley Example 15-1's chart value I = 0.065 (Fig. 15-6, AGMA
/// 2003 annex D; 25:25 miter, Pd 5, 20 deg, F = 1.10 in). The chart's
/// curves are read to about half a minor division, 0.0025 on its 0.005
/// grid, so +-0.003 is the reading accuracy (4.6 % of 0.065). The chart
/// also folds in Gleason's tooth proportions, which the template's
/// standard-system addenda (1.0 m, equal for a miter) match.
#[test]
fn agma_i_computed_matches_shigley_chart() {
    let mut spec = template("shigley_ex15_1_miter.toml");
    spec.load.agma_geometry_i = None;
    let a = rate(&spec, Trust::Primary).unwrap().agma2003;
    assert_eq!(a.geometry_i_used, "computed");
    let g = a.computed_geometry_i.as_ref().unwrap();
    assert!((g.i - 0.065).abs() <= 0.003, "I {}", g.i);
    assert!((factor(&a, "I") - g.i).abs() == 0.0);
    // The mean-section contact ratio is the one the design reports for the
    // virtual spur pair (ISO 10300-1 annex A form, computed elsewhere).
    let d = crate::design::stated::design_spec(&spec, Trust::Primary).unwrap();
    assert!(near(g.contact_ratio, d.virtual_contact_ratio, 1e-9));
    // Contact ratio 1.69 < 2: Z_i = 2 / eps (eq. C.40M); and only one pair
    // carries the load at the lowest point of single contact: eps_NI = 1.
    assert!(near(g.inertia_factor, 2.0 / g.contact_ratio, 1e-12));
    assert!(near(g.load_sharing_ratio, 1.0, 1e-6));

    // The chart value, when given, overrides the computed one.
    let given = rate(&template("shigley_ex15_1_miter.toml"), Trust::Primary)
        .unwrap()
        .agma2003;
    assert_eq!(given.geometry_i_used, "given");
    assert_eq!(factor(&given, "I"), 0.065);
    assert!(given.computed_geometry_i.is_some());
}

/// The load sharing ratio's analytic limits (AGMA 2003 eq. C.41M): when
/// the neighbouring contact lines lie outside the path (g < 2 p at the
/// middle, y = 0), one pair carries everything, eps_N = 1; with
/// neighbours inside the path the share lies in (0, 1) and is the same at
/// +y and -y (the path is symmetric about its middle).
#[test]
fn load_sharing_ratio_limits() {
    use super::agma_geometry::load_sharing_ratio;
    assert_eq!(load_sharing_ratio(1.9, 1.0, 0.0), 1.0);
    assert_eq!(load_sharing_ratio(0.9, 1.0, 0.05), 1.0);
    // Symmetric about the middle: +y and -y give the same share.
    let (a, b) = (
        load_sharing_ratio(6.0, 2.0, 0.7),
        load_sharing_ratio(6.0, 2.0, -0.7),
    );
    assert!(near(a, b, 1e-12) && a < 1.0 && a > 0.0);
}

/// I computed for Gleason-system pairs (20 deg, 90 deg shaft, F = 0.3 Re,
/// the chart's basis) against AGMA 2003's chart (Shigley Fig. 15-6) as
/// digitized in r3kste/pydome (pydome/gears/bevel.py, `_arr_I`, the point
/// nearest each tooth pair): 13:25 0.0649, 15:25 0.0676, 20:20 0.0619,
/// 20:40 0.0781, 25:50 0.0829. Tolerance +-0.003, the chart's reading
/// accuracy (measured: +0.0004 to +0.0018).
#[test]
fn agma_i_computed_matches_the_chart_for_gleason_pairs() {
    for (z1, z2, chart) in [
        (13, 25, 0.0649),
        (15, 25, 0.0676),
        (20, 20, 0.0619),
        (20, 40, 0.0781),
        (25, 50, 0.0829),
    ] {
        let re = 5.08 * f64::hypot(z1 as f64, z2 as f64) / 2.0;
        let spec = parse_toml(&format!(
            "[pair]\nteeth_pinion = {z1}\nteeth_gear = {z2}\nmodule = 5.08\npressure_angle = 20\nface_width = {}\ntooth_system = \"gleason\"\n[load]\nunits = \"us\"\ntorque_pinion = 1000\nspeed_pinion = 600\n",
            0.3 * re
        ))
        .unwrap();
        let a = rate(&spec, Trust::Primary).unwrap().agma2003;
        assert_eq!(a.geometry_i_used, "computed");
        let i = a.computed_geometry_i.unwrap().i;
        assert!(
            (i - chart).abs() <= 0.003,
            "{z1}:{z2}: I {i} vs chart {chart}"
        );
    }
}

/// A Gleason-system pair on AGMA 2003's chart basis (20 deg, 90 deg shaft,
/// F = 0.3 Re up to 10 m), Pd 5, with the tool edge radius `rt` (x m).
fn gleason_pair(z1: u32, z2: u32, rt: f64) -> PairSpec {
    let m = 5.08;
    let re = m * f64::hypot(z1 as f64, z2 as f64) / 2.0;
    let b = (0.3 * re).min(10.0 * m);
    parse_toml(&format!(
        "[pair]\nteeth_pinion = {z1}\nteeth_gear = {z2}\nmodule = {m}\npressure_angle = 20\nface_width = {b}\ntooth_system = \"gleason\"\ntool_edge_radius = {rt}\n[load]\nunits = \"us\"\ntorque_pinion = 1000\nspeed_pinion = 600\n"
    ))
    .unwrap()
}

/// AGMA 2003's J computed (annex C(M), straight bevel) against the chart
/// (Shigley Fig. 15-7, AGMA 2003 annex D) as digitized in r3kste/pydome
/// (pydome/gears/bevel.py, `_arr_J`: one curve per mate's tooth number, its
/// points (teeth of the member rated, J); read here by linear interpolation
/// between the two nearest points). No source found states the chart's
/// tool edge radius; 0.12 m is the value that makes the 25:25 point
/// (Shigley Example 15-1, chart 0.216) come out, so that point calibrates
/// the one free input and the other eleven test the method: how J depends
/// on tooth number and ratio. Tolerance +-0.005 (2 % of J), taken as the
/// chart's reading accuracy, from 20 to 60 teeth and for the ratio pairs
/// (measured -0.0021 to +0.0026); at 80 and 100 teeth the computed J is
/// 2.6 and 3.1 % below the chart (measured -0.0089, -0.0117), tested to
/// +-0.013. The transcription as written gives 0.650 at 25:25; with s_N
/// corrected but h_N measured to the pitch circle, -0.008 at 20 teeth
/// drifting to -0.062 at 100, and +0.026 to +0.034 (pinions), -0.014 to
/// -0.028 (gears) on the ratio pairs (docs/src/theory/agma-bending-factor-j.md).
#[test]
fn agma_j_computed_follows_the_chart_for_gleason_pairs() {
    // (pinion, gear, chart J of the pinion, chart J of the gear, tolerance).
    let cases = [
        (20, 20, 0.1998, 0.1998, 0.005),
        (25, 25, 0.2167, 0.2167, 0.005),
        (30, 30, 0.2309, 0.2309, 0.005),
        (40, 40, 0.2492, 0.2492, 0.005),
        (50, 50, 0.2697, 0.2697, 0.005),
        (60, 60, 0.3002, 0.3002, 0.005),
        (80, 80, 0.3471, 0.3471, 0.013),
        (100, 100, 0.3768, 0.3768, 0.013),
        (15, 25, 0.2106, 0.1785, 0.005),
        (20, 40, 0.2404, 0.2012, 0.005),
        (25, 50, 0.2577, 0.2165, 0.005),
    ];
    for (z1, z2, c1, c2, tol) in cases {
        let a = rate(&gleason_pair(z1, z2, 0.12), Trust::Primary)
            .unwrap()
            .agma2003;
        assert_eq!(a.geometry_j_used, ["computed", "computed"]);
        let g = a.computed_geometry_j.unwrap();
        for (j, c) in [(g[0].j, c1), (g[1].j, c2)] {
            assert!((j - c).abs() <= tol, "{z1}:{z2}: J {j:.4} vs chart {c}");
        }
    }
}

/// Without `pair.tool_edge_radius` in the file J stands on the chart's
/// basis (issue 22 item 6): the chart values (Shigley Fig. 15-7 as
/// digitized in r3kste/pydome, the test above) at 25:25 (the calibration
/// point), 40:40 and 20:40 are met within the same +-0.005, though the
/// geometry's own derived edge radius (c / (1 - sin 20 deg) = 0.286 m)
/// would give a J 12-15 % higher. The report says which basis and gives J
/// at 0.5 and 1.5 times the radius, which bracket it (J grows with the
/// edge radius: docs/agma-bending-factor-j.md section 4, 0.1865 at rT -> 0
/// to 0.2313 at 0.20 m for 25:25).
#[test]
fn agma_j_default_is_on_the_chart_basis() {
    for (z1, z2, c1, c2) in [
        (25, 25, 0.2167, 0.2167),
        (40, 40, 0.2492, 0.2492),
        (20, 40, 0.2404, 0.2012),
    ] {
        let m = 5.08;
        let re = m * f64::hypot(z1 as f64, z2 as f64) / 2.0;
        let b = (0.3 * re).min(10.0 * m);
        let spec = parse_toml(&format!(
            "[pair]\nteeth_pinion = {z1}\nteeth_gear = {z2}\nmodule = {m}\npressure_angle = 20\nface_width = {b}\ntooth_system = \"gleason\"\n[load]\nunits = \"us\"\ntorque_pinion = 1000\nspeed_pinion = 600\n"
        ))
        .unwrap();
        let a = rate(&spec, Trust::Primary).unwrap().agma2003;
        let e = a.geometry_j_edge_radius.as_ref().unwrap();
        assert_eq!(e.basis, "chart");
        assert!((e.edge_radius_mm[0] - 0.12 * m).abs() < 1e-12);
        assert!(
            (e.geometry_edge_radius_mm[0] / m - 0.286).abs() < 0.001,
            "{:?}",
            e.geometry_edge_radius_mm
        );
        assert!(e.note.contains("one chart point"), "{}", e.note);
        let g = a.computed_geometry_j.unwrap();
        for i in 0..2 {
            let c = [c1, c2][i];
            assert!(
                (g[i].j - c).abs() <= 0.005,
                "{z1}:{z2}: J {} vs chart {c}",
                g[i].j
            );
            assert!(e.j_at_half[i] < g[i].j && g[i].j < e.j_at_one_and_a_half[i]);
            // The geometry's own radius: 12-15 % above the chart basis
            // (issue 22's measurement), here 10-16 %.
            let up = e.j_at_geometry[i] / g[i].j - 1.0;
            assert!((0.10..0.16).contains(&up), "{z1}:{z2}: +{up}");
        }
    }
}

/// The tooth form factor's fillet point (annex C(M) eqs. C.71M-C.78M as
/// corrected) against a direct construction: the tool corner's centre
/// carried through the generating roll by a rotation matrix, the fillet
/// point rho beyond it on the line from the instantaneous centre (the
/// pitch point); and the critical section against the Lewis parabola's
/// defining property: the tangency point is where s^2 / h is smallest
/// along the fillet. The transcription's s_N (without g_zb) fails both.
#[test]
fn agma_j_fillet_and_critical_section_match_a_direct_construction() {
    use super::agma_bending::{critical_section, fillet_point};
    // Shigley Example 15-1's mean section: r_mpn 75.8326 mm, m_mt 4.2897 mm,
    // s 6.7383 mm, h_fm 5.3622 mm, rho 1.6299 mm, 20 deg.
    let (r, s, hfm, rho, a) = (75.8326, 6.7383, 5.3622, 1.6299, 20f64.to_radians());
    let g_yb = hfm - rho;
    let g_o = 0.5 * s + hfm * a.tan() + rho * (1.0 / a.cos() - a.tan());
    let rot = |t: f64, p: [f64; 2]| {
        [
            t.cos() * p[0] - t.sin() * p[1],
            t.sin() * p[0] + t.cos() * p[1],
        ]
    };
    for g in [8.0, 9.8, 11.0, 12.0, 14.0] {
        // Gear fixed, tooth centre line along +y; the tool rolls by g: it
        // turns by -g/r about the gear axis after sliding back by g.
        let t = -g / r;
        let c = rot(t, [g_o - g, r - g_yb]);
        let p = rot(t, [0.0, r]);
        let (dx, dy) = (c[0] - p[0], c[1] - p[1]);
        let l = dx.hypot(dy);
        let f = [c[0] + rho * dx / l, c[1] + rho * dy / l];
        let (s_n, h_n, _) = fillet_point(r, s, hfm, rho, a, g);
        assert!((s_n - f[0]).abs() < 1e-9, "s_N {s_n} vs {}", f[0]);
        assert!((h_n - (r - f[1])).abs() < 1e-9, "h_N {h_n} vs {}", r - f[1]);
    }
    let dr = -0.4495; // load line's crossing below the pitch circle, mm
    let cs = critical_section(r, s, hfm, rho, a, dr, 4.2897).unwrap();
    let x = |g: f64| {
        let (s_n, h_n, _) = fillet_point(r, s, hfm, rho, a, g);
        s_n * s_n / (h_n + dr)
    };
    let x_min = (0..=4000)
        .map(|i| x(g_o + 1.0 + i as f64 * 0.002))
        .fold(f64::INFINITY, f64::min);
    let x_cs = cs.s_n * cs.s_n / cs.h_n;
    assert!(
        x_cs <= x_min + 1e-9 && x_cs >= x_min - 1e-6,
        "{x_cs} vs {x_min}"
    );
    // The section lies inside the tooth: thinner than at the pitch line
    // plus the flank's widening over the dedendum.
    assert!(cs.s_n < 0.5 * s + hfm * a.tan());
}

/// Without `load.agma_geometry_j_*` the bending stress uses the computed J;
/// with them, the given chart values (s_t = Wt Pd / (F J) ...: s_t scales as
/// 1 / J, Shigley eq. 15-3).
#[test]
fn agma_j_computed_unless_given() {
    let given = rate(&template("shigley_ex15_1_miter.toml"), Trust::Primary)
        .unwrap()
        .agma2003;
    assert_eq!(given.geometry_j_used, ["given", "given"]);
    assert_eq!(factor(&given, "J"), 0.216);
    let mut spec = template("shigley_ex15_1_miter.toml");
    spec.load.agma_geometry_j_pinion = None;
    let a = rate(&spec, Trust::Primary).unwrap().agma2003;
    assert_eq!(a.geometry_j_used, ["computed", "given"]);
    let j = a.computed_geometry_j.as_ref().unwrap()[0].j;
    assert_eq!(factor(&a, "J"), j);
    let ratio = a.bending_stress_psi[0].unwrap() / given.bending_stress_psi[0].unwrap();
    assert!(near(ratio, 0.216 / j, 1e-12));
}

/// Seed 000's miter pair at 100 N*m (issue 28): S_H 0.712 against the
/// default SHmin 1.0, S_F 0.902 and AGMA S_F 0.570 against the default
/// SFmin 1.3: the verdict is FAIL, governed by AGMA bending (0.570 / 1.3 is
/// the smallest margin), and says the minimums are the keys' defaults.
#[test]
fn seed000_verdict_fails_pitting_and_bending() {
    let r = rate(&template("seed000_miter_stress.toml"), Trust::Primary).unwrap();
    let v = &r.verdict;
    assert!(!v.pass);
    let find = |standard: &str, mode: &str| {
        v.checks
            .iter()
            .find(|c| c.standard.starts_with(standard) && c.mode == mode)
            .unwrap()
    };
    for (standard, mode, safety, minimum) in [
        ("ISO", "pitting", 0.712, 1.0),
        ("ISO", "tooth root", 0.902, 1.3),
        // AGMA J on the chart basis (0.12 m tool edge radius, issue 22 item 6);
        // the geometry's own 0.286 m gave the 0.570.
        ("AGMA", "bending", 0.475, 1.3),
    ] {
        let c = find(standard, mode);
        assert!(
            near(c.safety, safety, 1e-3),
            "{standard} {mode}: {}",
            c.safety
        );
        assert_eq!(c.minimum, minimum);
        assert!(!c.pass, "{standard} {mode}");
        assert!(c.minimum_source.contains("default"), "{}", c.minimum_source);
    }
    assert_eq!(
        (v.checks[0].standard, v.checks[0].mode),
        ("AGMA 2003", "bending")
    );
    let text = crate::jobs::stress::table(&r);
    assert!(text.contains("## Verdict: FAIL"), "{text}");
    assert!(text.contains("life 20000 h"), "{text}");
    assert!(
        !text.contains("(not verified) (not verified)")
            && !text.contains("not verified (not verified)")
    );
}

/// The same pair at a tenth of the torque passes every check (root
/// stress falls about with the load, contact stress with its square root,
/// both well clear of the minimums); with SHmin given in the file the
/// source says so.
#[test]
fn seed000_at_a_tenth_of_the_torque_passes() {
    let mut spec = template("seed000_miter_stress.toml");
    spec.load.torque_gear = Some(10.0);
    spec.load.min_safety_pitting = 1.2;
    spec.given.push("load.min_safety_pitting");
    let r = rate(&spec, Trust::Primary).unwrap();
    assert!(r.verdict.pass, "{:?}", r.verdict);
    assert!(r
        .verdict
        .checks
        .iter()
        .all(|c| c.pass && c.safety > c.minimum));
    assert_eq!(r.verdict.checks.len(), 4);
    let pit = r
        .verdict
        .checks
        .iter()
        .find(|c| c.mode == "pitting")
        .unwrap();
    assert_eq!(pit.minimum_source, "load.min_safety_pitting in the file");
    assert!(crate::jobs::stress::table(&r).contains("## Verdict: PASS"));
}
