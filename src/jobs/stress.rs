//! `bevelforge stress FILE`: rates the pair (crate::stress), prints the
//! report as people read it (a table) or as JSON, and with `--out` writes
//! OUT/NAME/stress.json.

use crate::design::stated::Trust;
use crate::numfmt::{
    Quantity, CYCLES, FACTOR, FORCE_LBF, FORCE_N, FRACTION, LENGTH_IN, LENGTH_MM, LIFE_H, POWER_KW,
    SAFETY, SPEED, SPEED_RPM, STRESS_MPA, STRESS_PSI, TORQUE_NM,
};
use crate::spec::PairSpec;
use crate::stress::verdict::Verdict;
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

fn opt(v: Option<f64>, q: Quantity) -> String {
    v.map_or_else(|| "not rated".to_string(), |x| q.show(x))
}

/// The verdict block: PASS/FAIL overall, then each check, governing first.
fn verdict_text(s: &mut String, v: &Verdict) {
    let overall = if v.pass { "PASS" } else { "FAIL" };
    let _ = writeln!(s, "\n## Verdict: {overall}\n");
    let _ = writeln!(
        s,
        "| check | member | safety | minimum | result | minimum from |\n|---|---|---|---|---|---|"
    );
    for c in &v.checks {
        let _ = writeln!(
            s,
            "| {} {} | {} | {} | {} | {} | {} |",
            c.standard,
            c.mode,
            c.member,
            SAFETY.of(c.safety),
            SAFETY.of(c.minimum),
            if c.pass { "PASS" } else { "FAIL" },
            c.minimum_source
        );
    }
    for n in &v.not_rated {
        let _ = writeln!(s, "| {n} | - | not rated | - | - | - |");
    }
}

/// The human-readable table.
pub fn table(r: &StressReport) -> String {
    let mut s = String::new();
    let l = &r.load;
    let _ = writeln!(s, "# {}: strength rating", r.name);
    let _ = writeln!(
        s,
        "load: pinion {} N*m at {} rpm, gear {} N*m at {} rpm, {} kW, life {} h",
        TORQUE_NM.of(l.torque_pinion_nm),
        SPEED_RPM.of(l.speed_pinion_rpm),
        TORQUE_NM.of(l.torque_gear_nm),
        SPEED_RPM.of(l.speed_gear_rpm),
        POWER_KW.of(l.power_kw),
        LIFE_H.of(l.life_h)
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
    verdict_text(&mut s, &r.verdict);
    let i = &r.iso10300;
    let _ = writeln!(
        s,
        "\n## ISO 10300:2014 method B1 (virtual cylindrical gears)\nFmt {} N, vmt {} m/s, cycles pinion {} gear {}; Kv {} (N = {}, pinion resonance {} rpm)\n",
        FORCE_N.of(i.tangential_force_n), SPEED.of(i.mean_pitch_line_speed_m_s), CYCLES.of(i.load_cycles[0]), CYCLES.of(i.load_cycles[1]),
        i.dynamic.range, FACTOR.of(i.dynamic.reference_speed), SPEED_RPM.of(i.dynamic.resonance_speed_rpm)
    );
    let _ = writeln!(s, "| factor | pinion | gear | source |\n|---|---|---|---|");
    for f in &i.factors {
        let mark = if f.verified { "" } else { " (not verified)" };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {}{mark} |",
            f.symbol,
            FACTOR.of(f.pinion),
            FACTOR.of(f.gear),
            f.source
        );
    }
    let _ = writeln!(s, "\n| result | pinion | gear |\n|---|---|---|");
    let row = |s: &mut String, name: &str, v: [f64; 2], q: Quantity| {
        let _ = writeln!(s, "| {name} | {} | {} |", q.of(v[0]), q.of(v[1]));
    };
    row(&mut s, "sigma_H0 (MPa)", [i.sigma_h0_mpa; 2], STRESS_MPA);
    row(&mut s, "sigma_H (MPa)", i.sigma_h_mpa, STRESS_MPA);
    row(&mut s, "sigma_HG limit (MPa)", i.sigma_hg_mpa, STRESS_MPA);
    row(
        &mut s,
        "sigma_HP = HG/SHmin (MPa)",
        i.sigma_hp_mpa,
        STRESS_MPA,
    );
    row(&mut s, "SH", i.safety_pitting, SAFETY);
    row(&mut s, "sigma_F0 (MPa)", i.sigma_f0_mpa, STRESS_MPA);
    row(&mut s, "sigma_F (MPa)", i.sigma_f_mpa, STRESS_MPA);
    row(&mut s, "sigma_FG limit (MPa)", i.sigma_fg_mpa, STRESS_MPA);
    row(
        &mut s,
        "sigma_FP = FG/SFmin (MPa)",
        i.sigma_fp_mpa,
        STRESS_MPA,
    );
    row(&mut s, "SF", i.safety_bending, SAFETY);

    let a = &r.agma2003;
    let _ = writeln!(
        s,
        "\n## AGMA 2003 (US units)\nWt {} lbf, vt {} ft/min (Kv range to {}), Pd {} 1/in, F {} in, d_P {} in\n",
        FORCE_LBF.of(a.transmitted_load_lbf), SPEED.of(a.pitch_line_velocity_ft_min), SPEED.of(a.max_pitch_line_velocity_ft_min),
        FACTOR.of(a.diametral_pitch_per_in), LENGTH_IN.of(a.face_width_in), LENGTH_IN.of(a.pitch_diameter_in)
    );
    let _ = writeln!(s, "| factor | pinion | gear | source |\n|---|---|---|---|");
    let num = |x: f64| {
        if x.is_nan() {
            "not given".to_string()
        } else {
            FACTOR.show(x)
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
                "\nI (pitting geometry factor): the {used} value is used; computed by AGMA 2003 annex C: I {} (eps_alpha {}, Z_i {}, eps_NI {}, rho_yo {} mm, g_c {} mm)",
                FACTOR.of(g.i), FACTOR.of(g.contact_ratio), FACTOR.of(g.inertia_factor), FACTOR.of(g.load_sharing_ratio),
                LENGTH_MM.of(g.relative_curvature_radius_mm), LENGTH_MM.of(g.contact_line_length_mm)
            );
        }
        (None, used) => {
            let _ = writeln!(
                s,
                "\nI (pitting geometry factor): {used} used; not computed (see the warnings)"
            );
        }
    }
    let [ju1, ju2] = a.geometry_j_used;
    match &a.computed_geometry_j {
        Some(g) => {
            for (name, used, g) in [("pinion", ju1, &g[0]), ("gear", ju2, &g[1])] {
                let _ = writeln!(
                    s,
                    "J ({name}, bending geometry factor): the {used} value is used; computed by AGMA 2003 annex C: J {} (Y {}, Y_f {}, Y_K {}, eps_NJ {}, Y_i {}, s_N {} mm, h_N {} mm, r_mf {} mm, tool edge radius {} mm, r_myo/r_mpt {}, b' {} mm)",
                    FACTOR.of(g.j), FACTOR.of(g.tooth_form_factor), FACTOR.of(g.stress_correction_factor),
                    FACTOR.of(g.form_factor_with_concentration), FACTOR.of(g.load_sharing_ratio), FACTOR.of(g.inertia_factor),
                    LENGTH_MM.of(g.critical_half_thickness_mm), LENGTH_MM.of(g.load_height_mm), LENGTH_MM.of(g.fillet_radius_mm),
                    LENGTH_MM.of(g.tool_edge_radius_mm), FACTOR.of(g.load_radius_ratio), LENGTH_MM.of(g.effective_face_width_mm)
                );
            }
        }
        None => {
            let _ = writeln!(
                s,
                "J (bending geometry factor): pinion {ju1}, gear {ju2} used; not computed (see the warnings)"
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
        opt(a.contact_stress_psi, STRESS_PSI),
        opt(a.contact_stress_psi, STRESS_PSI)
    );
    let pair = |s: &mut String, name: &str, v: [Option<f64>; 2], q: Quantity| {
        let _ = writeln!(s, "| {name} | {} | {} |", opt(v[0], q), opt(v[1], q));
    };
    pair(&mut s, "s_wc (psi)", a.permissible_contact_psi, STRESS_PSI);
    pair(&mut s, "S_H", a.safety_pitting, SAFETY);
    pair(&mut s, "s_t (psi)", a.bending_stress_psi, STRESS_PSI);
    pair(&mut s, "s_wt (psi)", a.permissible_bending_psi, STRESS_PSI);
    pair(&mut s, "S_F", a.safety_bending, SAFETY);

    let h = &r.hertz;
    let _ = writeln!(
        s,
        "\n## Hertz on the exact flanks (pitch cone, toe to heel)\nE* {} MPa, Fn {} N; virtual spur p0 {} MPa, exact uniform-load p0 at Rm {} MPa, load proportional to R: p0 {} MPa all along\n",
        STRESS_MPA.of(h.contact_modulus_mpa), FORCE_N.of(h.normal_force_n), STRESS_MPA.of(h.virtual_spur_peak_pressure_mpa),
        STRESS_MPA.of(h.mean_peak_pressure_uniform_mpa), STRESS_MPA.of(h.peak_pressure_proportional_mpa)
    );
    let _ = writeln!(
        s,
        "| t | R (mm) | rho1 (mm) | rho2 (mm) | rho_rel (mm) | w prop (N/mm) | p0 prop (MPa) | b prop (mm) | w unif (N/mm) | p0 unif (MPa) |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for st in &h.stations {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            FRACTION.of(st.fraction),
            LENGTH_MM.of(st.cone_distance_mm),
            LENGTH_MM.of(st.radius_pinion_mm),
            LENGTH_MM.of(st.radius_gear_mm),
            LENGTH_MM.of(st.relative_radius_mm),
            FORCE_N.of(st.line_load_proportional_n_mm),
            STRESS_MPA.of(st.peak_pressure_proportional_mpa),
            LENGTH_MM.of(st.half_width_proportional_mm),
            FORCE_N.of(st.line_load_uniform_n_mm),
            STRESS_MPA.of(st.peak_pressure_uniform_mpa)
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
