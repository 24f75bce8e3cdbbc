//! `bevelforge stress FILE`: rates the pair (crate::stress), prints the
//! report as people read it (a table) or as JSON, and with `--out` writes
//! OUT/NAME/stress.json.

use crate::design::stated::Trust;
use crate::spec::PairSpec;
use crate::stress::{rate, StressReport};
use crate::Error;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Pretty JSON with a final newline.
pub fn json(r: &StressReport) -> String {
    let mut s = serde_json::to_string_pretty(r).expect("reports serialise");
    s.push('\n');
    s
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "not rated".to_string(), |x| format!("{x:.digits$}"))
}

/// The human-readable table.
pub fn table(r: &StressReport) -> String {
    let mut s = String::new();
    let l = &r.load;
    let _ = writeln!(s, "# {}: strength rating", r.name);
    let _ = writeln!(
        s,
        "load: pinion {:.4} N*m at {:.2} rpm, gear {:.4} N*m at {:.2} rpm, {:.4} kW, life {} h",
        l.torque_pinion_nm,
        l.speed_pinion_rpm,
        l.torque_gear_nm,
        l.speed_gear_rpm,
        l.power_kw,
        l.life_h
    );
    for (m, who) in r.materials.iter().zip(["pinion", "gear"]) {
        let _ = writeln!(
            s,
            "{who}: {} (E {} MPa, nu {}, {} kg/m^3, sigma_Hlim {} MPa, sigma_Flim {} MPa)",
            m.name,
            m.elastic_modulus_mpa,
            m.poisson_ratio,
            m.density_kg_m3,
            m.sigma_hlim_mpa,
            m.sigma_flim_mpa
        );
    }
    let i = &r.iso10300;
    let _ = writeln!(
        s,
        "\n## ISO 10300:2014 method B1 (virtual cylindrical gears)\nFmt {:.2} N, vmt {:.3} m/s, cycles pinion {:.4e} gear {:.4e}; Kv {} (N = {:.3}, pinion resonance {:.0} rpm)\n",
        i.tangential_force_n, i.mean_pitch_line_speed_m_s, i.load_cycles[0], i.load_cycles[1],
        i.dynamic.range, i.dynamic.reference_speed, i.dynamic.resonance_speed_rpm
    );
    let _ = writeln!(s, "| factor | pinion | gear | source |\n|---|---|---|---|");
    for f in &i.factors {
        let mark = if f.verified { "" } else { " (not verified)" };
        let _ = writeln!(
            s,
            "| {} | {:.4} | {:.4} | {}{mark} |",
            f.symbol, f.pinion, f.gear, f.source
        );
    }
    let _ = writeln!(s, "\n| result | pinion | gear |\n|---|---|---|");
    let row = |s: &mut String, name: &str, v: [f64; 2], d: usize| {
        let _ = writeln!(s, "| {name} | {:.d$} | {:.d$} |", v[0], v[1]);
    };
    row(&mut s, "sigma_H0 (MPa)", [i.sigma_h0_mpa; 2], 1);
    row(&mut s, "sigma_H (MPa)", i.sigma_h_mpa, 1);
    row(&mut s, "sigma_HG limit (MPa)", i.sigma_hg_mpa, 1);
    row(&mut s, "sigma_HP = HG/SHmin (MPa)", i.sigma_hp_mpa, 1);
    row(&mut s, "SH", i.safety_pitting, 3);
    row(&mut s, "sigma_F0 (MPa)", i.sigma_f0_mpa, 1);
    row(&mut s, "sigma_F (MPa)", i.sigma_f_mpa, 1);
    row(&mut s, "sigma_FG limit (MPa)", i.sigma_fg_mpa, 1);
    row(&mut s, "sigma_FP = FG/SFmin (MPa)", i.sigma_fp_mpa, 1);
    row(&mut s, "SF", i.safety_bending, 3);

    let a = &r.agma2003;
    let _ = writeln!(
        s,
        "\n## AGMA 2003 (US units)\nWt {:.2} lbf, vt {:.1} ft/min (Kv range to {:.0}), Pd {:.4} 1/in, F {:.4} in, d_P {:.4} in\n",
        a.transmitted_load_lbf, a.pitch_line_velocity_ft_min, a.max_pitch_line_velocity_ft_min,
        a.diametral_pitch_per_in, a.face_width_in, a.pitch_diameter_in
    );
    let _ = writeln!(s, "| factor | pinion | gear | source |\n|---|---|---|---|");
    let num = |x: f64| {
        if x.is_nan() {
            "not given".to_string()
        } else {
            format!("{x:.4}")
        }
    };
    for f in &a.factors {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            f.symbol,
            num(f.pinion),
            num(f.gear),
            f.source
        );
    }
    match (&a.computed_geometry_i, a.geometry_i_used) {
        (Some(g), used) => {
            let _ = writeln!(
                s,
                "\nI used: {used}; computed (AGMA 2003 annex C) I {:.4}: eps_alpha {:.4}, Z_i {:.4}, eps_NI {:.4}, rho_yo {:.4} mm, g_c {:.4} mm",
                g.i, g.contact_ratio, g.inertia_factor, g.load_sharing_ratio,
                g.relative_curvature_radius_mm, g.contact_line_length_mm
            );
        }
        (None, used) => {
            let _ = writeln!(s, "\nI used: {used}; not computed (see the warnings)");
        }
    }
    let [ju1, ju2] = a.geometry_j_used;
    match &a.computed_geometry_j {
        Some(g) => {
            for (name, used, g) in [("pinion", ju1, &g[0]), ("gear", ju2, &g[1])] {
                let _ = writeln!(
                    s,
                    "J ({name}) used: {used}; computed (AGMA 2003 annex C) J {:.4}: Y {:.4}, Y_f {:.4}, Y_K {:.4}, eps_NJ {:.4}, Y_i {:.4}, s_N {:.4} mm, h_N {:.4} mm, r_mf {:.4} mm, tool edge radius {:.4} mm, r_myo/r_mpt {:.4}, b' {:.4} mm",
                    g.j, g.tooth_form_factor, g.stress_correction_factor,
                    g.form_factor_with_concentration, g.load_sharing_ratio, g.inertia_factor,
                    g.critical_half_thickness_mm, g.load_height_mm, g.fillet_radius_mm,
                    g.tool_edge_radius_mm, g.load_radius_ratio, g.effective_face_width_mm
                );
            }
        }
        None => {
            let _ = writeln!(
                s,
                "J used: pinion {ju1}, gear {ju2}; not computed (see the warnings)"
            );
        }
    }
    if let Some(e) = &a.geometry_j_edge_radius {
        let _ = writeln!(
            s,
            "J's tool edge radius ({} basis): {:.4} / {:.4} mm at the heel (geometry's own {:.4} / {:.4} mm). {}.",
            e.basis,
            e.edge_radius_mm[0],
            e.edge_radius_mm[1],
            e.geometry_edge_radius_mm[0],
            e.geometry_edge_radius_mm[1],
            e.note
        );
        let _ = writeln!(
            s,
            "J pinion / gear at 0.5x that radius {:.4} / {:.4}, at it {:.4} / {:.4}, at 1.5x {:.4} / {:.4}, at the geometry's {:.4} / {:.4}",
            e.j_at_half[0],
            e.j_at_half[1],
            e.j[0],
            e.j[1],
            e.j_at_one_and_a_half[0],
            e.j_at_one_and_a_half[1],
            e.j_at_geometry[0],
            e.j_at_geometry[1]
        );
    }
    let _ = writeln!(s, "\n| result | pinion | gear |\n|---|---|---|");
    let _ = writeln!(
        s,
        "| s_c (psi) | {} | {} |",
        opt(a.contact_stress_psi, 0),
        opt(a.contact_stress_psi, 0)
    );
    let pair = |s: &mut String, name: &str, v: [Option<f64>; 2], d: usize| {
        let _ = writeln!(s, "| {name} | {} | {} |", opt(v[0], d), opt(v[1], d));
    };
    pair(&mut s, "s_wc (psi)", a.permissible_contact_psi, 0);
    pair(&mut s, "S_H", a.safety_pitting, 3);
    pair(&mut s, "s_t (psi)", a.bending_stress_psi, 0);
    pair(&mut s, "s_wt (psi)", a.permissible_bending_psi, 0);
    pair(&mut s, "S_F", a.safety_bending, 3);

    let h = &r.hertz;
    let _ = writeln!(
        s,
        "\n## Hertz on the exact flanks (pitch cone, toe to heel)\nE* {:.1} MPa, Fn {:.2} N; virtual spur p0 {:.1} MPa, exact uniform-load p0 at Rm {:.1} MPa, load proportional to R: p0 {:.1} MPa all along\n",
        h.contact_modulus_mpa, h.normal_force_n, h.virtual_spur_peak_pressure_mpa,
        h.mean_peak_pressure_uniform_mpa, h.peak_pressure_proportional_mpa
    );
    let _ = writeln!(
        s,
        "| t | R (mm) | rho1 (mm) | rho2 (mm) | rho_rel (mm) | w prop (N/mm) | p0 prop (MPa) | b prop (mm) | w unif (N/mm) | p0 unif (MPa) |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for st in &h.stations {
        let _ = writeln!(
            s,
            "| {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.2} | {:.1} | {:.4} | {:.2} | {:.1} |",
            st.fraction,
            st.cone_distance_mm,
            st.radius_pinion_mm,
            st.radius_gear_mm,
            st.relative_radius_mm,
            st.line_load_proportional_n_mm,
            st.peak_pressure_proportional_mpa,
            st.half_width_proportional_mm,
            st.line_load_uniform_n_mm,
            st.peak_pressure_uniform_mpa
        );
    }
    if !r.warnings.is_empty() {
        s.push('\n');
        for w in &r.warnings {
            let _ = writeln!(s, "warning: {w}");
        }
    }
    s
}

/// `bevelforge stress`: rates FILE, prints a table (or JSON), and writes
/// `OUT/NAME/stress.json` atomically when `out` is given.
pub fn stress_job(
    spec: &PairSpec,
    trust: Trust,
    json: bool,
    out: Option<&Path>,
) -> Result<String, Error> {
    let r = rate(spec, trust)?;
    let text = self::json(&r);
    let mut msg = if json { text.clone() } else { table(&r) };
    if let Some(dir) = out {
        let path: PathBuf = dir.join(&spec.name).join("stress.json");
        // A failure (a full disk) leaves no folder this run made.
        crate::export::folder::write_files(
            &dir.join(&spec.name),
            &[("stress.json".to_string(), text.clone().into_bytes())],
        )?;
        if !json {
            msg.push_str(&format!("wrote {}\n", path.display()));
        }
    }
    Ok(msg)
}
