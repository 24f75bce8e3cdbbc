//! The FE run's report: the typed result written as fe.json, the text of
//! report.md (FE beside Hertz, ISO 10300 and LTCA; friction, the
//! transient, the element-averaged pressure of seed 000), the stiffness
//! table mesh_stiffness.csv and the line printed at the end. Pure: the
//! report in, text out. Units: mm, N, N*mm, MPa, rad (as each field says).

use super::gear::Level;
use super::results::FePositionResult;
use serde::Serialize;
use std::fmt::Write;

/// The analytic numbers beside the FE ones.
#[derive(Debug, Clone, Serialize)]
pub struct Analytic {
    /// Hertz p0 at mid-face, uniform load along the face, MPa.
    pub hertz_p0_mpa: f64,
    /// Hertz half-width b at mid-face with that load, mm.
    pub hertz_half_width_mm: f64,
    /// ISO 10300 sigma_H0, MPa.
    pub iso_sigma_h0_mpa: f64,
    /// ISO 10300 sigma_F0 (pinion, gear), MPa.
    pub iso_sigma_f0_mpa: [f64; 2],
    /// LTCA peak pressure at the same roll positions, MPa.
    pub ltca_peak_mpa: Vec<f64>,
    /// LTCA loaded TE at the same positions, rad (gear).
    pub ltca_loaded_te_rad: Vec<f64>,
    /// ISO 6336-1 single pair stiffness c', N/(mm um).
    pub iso_single_stiffness_n_mm_um: f64,
}

/// The whole run's report (fe.json).
#[derive(Debug, Clone, Serialize)]
pub struct FeReport {
    /// Pair name.
    pub name: String,
    /// Mesh level.
    pub mesh: Level,
    /// Elements and nodes of one position's model.
    pub elements: usize,
    /// Nodes of one position's model.
    pub nodes: usize,
    /// Teeth per member.
    pub teeth: usize,
    /// Pinion torque, N*mm.
    pub torque_pinion_nmm: f64,
    /// Penalty slope used, N/mm^3.
    pub penalty_n_per_mm3: f64,
    /// Coulomb friction coefficient of the contact, 1 (0: frictionless).
    pub friction: f64,
    /// Stick slope of the friction law, N/mm^3 (penalty / 100; unused
    /// without friction).
    pub stick_slope_n_per_mm3: f64,
    /// Largest contact pressure over the positions, MPa.
    pub peak_contact_pressure_mpa: f64,
    /// Largest root tensile stress over the positions and members, MPa.
    pub max_root_stress_mpa: f64,
    /// Mean mesh stiffness over the positions, N/um.
    pub mesh_stiffness_n_per_um: f64,
    /// Mean mesh stiffness per unit face width, N/(mm um).
    pub mesh_stiffness_n_mm_um: f64,
    /// Per position.
    pub positions: Vec<FePositionResult>,
    /// The analytic methods.
    pub analytic: Analytic,
    /// The transient run, with `--dynamic`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dynamic: Option<DynamicReport>,
}

/// The transient run (fe.json `dynamic`; the rows also in dynamic.csv).
#[derive(Debug, Clone, Serialize)]
pub struct DynamicReport {
    /// Pinion speed at full speed, rpm.
    pub speed_pinion_rpm: f64,
    /// Output (and maximum) time increment, s: one roll-position interval
    /// (ccx's own are smaller where its contact rules cap them).
    pub increment_s: f64,
    /// Length of the smooth start, s.
    pub ramp_s: f64,
    /// The step's period, s.
    pub period_s: f64,
    /// Mass densities of the pinion and the gear, t/mm^3 (= N s^2/mm^4).
    pub density_t_per_mm3: [f64; 2],
    /// Load torque on the gear, N*mm (T1 z2/z1).
    pub gear_load_torque_nmm: f64,
    /// Each whole member's mass (t), rotary inertia about its axis
    /// (t*mm^2) and centroid along the axis (mm): the model's totals (its
    /// flywheel carries these less the meshed sector's).
    pub flywheels: [crate::fe::dynamic::MemberInertia; 2],
    /// Mean pinion speed over the samples at full speed, rad/s.
    pub mean_pinion_speed_rad_s: f64,
    /// Mean of the contact moment on the gear about its axis over the
    /// samples at full speed, N*mm.
    pub mean_gear_contact_moment_nmm: f64,
    /// Largest contact pressure over the run, MPa.
    pub peak_contact_pressure_mpa: f64,
    /// Every output time.
    pub samples: Vec<crate::fe::dynamic::DynamicSample>,
}

/// `roll_deg,stiffness_n_per_um,stiffness_n_mm_um` per position: the
/// mesh stiffness against pinion roll over one mesh cycle.
pub fn stiffness_csv(r: &FeReport) -> String {
    let mut s = String::from("pinion_roll_deg,mesh_stiffness_n_per_um,loaded_te_urad\n");
    for p in &r.positions {
        let _ = writeln!(
            s,
            "{:.6},{:.6},{:.6}",
            p.pinion_roll_rad.to_degrees(),
            p.mesh_stiffness_n_per_um,
            p.loaded_te_rad * 1e6
        );
    }
    s
}

/// The report people read: FE beside Hertz, ISO and LTCA.
pub fn report_md(r: &FeReport) -> String {
    let a = &r.analytic;
    let mut s = String::new();
    let _ = writeln!(s, "# FE contact analysis: {}\n", r.name);
    let _ = writeln!(
        s,
        "CalculiX, {} mesh ({} elements C3D20R, {} nodes per position), {} teeth per member, pinion torque {:.1} N*m, penalty {:.3e} N/mm^3, {}.\n",
        r.mesh.name(),
        r.elements,
        r.nodes,
        r.teeth,
        r.torque_pinion_nmm / 1000.0,
        r.penalty_n_per_mm3,
        if r.friction > 0.0 {
            format!(
                "Coulomb friction mu = {} (stick slope {:.3e} N/mm^3)",
                r.friction, r.stick_slope_n_per_mm3
            )
        } else {
            "frictionless (mu = 0)".to_string()
        }
    );
    s.push_str("| quantity | FE | LTCA | Hertz p0 | ISO 10300 |\n|---|---|---|---|---|\n");
    let lt_peak = a.ltca_peak_mpa.iter().copied().fold(0.0, f64::max);
    let _ = writeln!(
        s,
        "| peak contact pressure, MPa | {:.1} | {:.1} | {:.1} | sigma_H0 {:.1} |",
        r.peak_contact_pressure_mpa, lt_peak, a.hertz_p0_mpa, a.iso_sigma_h0_mpa
    );
    let _ = writeln!(
        s,
        "| root tensile stress, MPa | {:.1} | | | sigma_F0 {:.1} / {:.1} |",
        r.max_root_stress_mpa, a.iso_sigma_f0_mpa[0], a.iso_sigma_f0_mpa[1]
    );
    let _ = writeln!(
        s,
        "| mesh stiffness, N/(mm um) | {:.2} | | | c' {:.2} |\n",
        r.mesh_stiffness_n_mm_um, a.iso_single_stiffness_n_mm_um
    );
    s.push_str("| roll, deg | FE peak, MPa | LTCA peak, MPa | pairs (share) | root pinion / gear, MPa | LTE FE, urad | LTE LTCA, urad | k, N/um | gear torque FE / expected, N*m | contact force ccx / nodal CPRESS integral, N |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (i, p) in r.positions.iter().enumerate() {
        let shares: Vec<String> = p
            .pairs
            .iter()
            .map(|q| format!("{} ({:.2})", q.pinion_tooth, q.share))
            .collect();
        let _ = writeln!(
            s,
            "| {:.3} | {:.1} | {:.1} | {} | {:.1} / {:.1} | {:.2} | {:.2} | {:.1} | {:.3} / {:.3} | {:.1} / {:.1} |",
            p.pinion_roll_rad.to_degrees(),
            p.peak_contact_pressure_mpa,
            a.ltca_peak_mpa[i],
            shares.join(", "),
            p.max_root_stress_mpa[0],
            p.max_root_stress_mpa[1],
            p.loaded_te_rad * 1e6,
            a.ltca_loaded_te_rad[i] * 1e6,
            p.mesh_stiffness_n_per_um,
            p.gear_reaction_nmm / 1000.0,
            p.expected_gear_torque_nmm / 1000.0,
            p.ccx_contact_force_n,
            p.nodal_pressure_force_n
        );
    }
    s.push_str(
        "\nccx's contact force sums its integration points' forces and balances the load; \
         the nodal CPRESS field integrated over the flank faces exceeds it where the band's \
         elements are wider than about a third of the Hertz half-width (the strip is then \
         narrower than the spacing of the nodes that carry its overclosure).\n",
    );
    if r.friction > 0.0 {
        s.push_str(&friction_md(r));
    }
    s.push_str(&averaged_md(a.hertz_p0_mpa, a.hertz_half_width_mm));
    if let Some(d) = &r.dynamic {
        s.push_str(&dynamic_md(d));
    }
    s
}

/// The friction section of report.md: per position the tangential
/// traction against Coulomb's limit mu p at the loaded pinion flank nodes,
/// how many of them slide (slip past the elastic slip mu p / lambda of the
/// stick slope lambda, CalculiX 2.20 User's Manual, *FRICTION), and ccx's
/// friction force against its normal force.
pub fn friction_md(r: &FeReport) -> String {
    let mut s = format!(
        "\n## Friction (Coulomb, mu = {})\n\nAt each loaded pinion flank node the tangential traction (ccx's CSHEAR) is at most mu times the pressure; a node slides once its slip exceeds the elastic slip mu p / lambda (stick slope lambda = {:.3e} N/mm^3).\n\n",
        r.friction, r.stick_slope_n_per_mm3
    );
    s.push_str("| roll, deg | peak shear, MPa | largest shear / pressure | sliding / loaded nodes | ccx friction / normal force, N |\n|---|---|---|---|---|\n");
    for p in &r.positions {
        let sliding = p
            .contact_nodes
            .iter()
            .filter(|c| c.slip_mm > r.friction * c.pressure_mpa / r.stick_slope_n_per_mm3)
            .count();
        let _ = writeln!(
            s,
            "| {:.3} | {:.2} | {:.4} | {} / {} | {:.1} / {:.1} |",
            p.pinion_roll_rad.to_degrees(),
            p.peak_contact_shear_mpa,
            p.max_shear_over_pressure,
            sliding,
            p.contact_nodes.len(),
            p.ccx_shear_force_n,
            p.ccx_normal_force_n
        );
    }
    s
}

/// The transient run's section of report.md.
pub fn dynamic_md(d: &DynamicReport) -> String {
    let mut s = String::from("\n## Transient run (*DYNAMIC)\n\n");
    let _ = writeln!(
        s,
        "Pinion at {:.1} rpm ({:.3} rad/s) after a start from rest of {:.3e} s, increment {:.3e} s, period {:.3e} s; densities {:.3e} / {:.3e} t/mm^3; whole-member inertia (the flywheels plus the meshed sectors) {:.4} / {:.4} kg*mm^2; gear load {:.2} N*m. At full speed: mean pinion speed {:.3} rad/s, mean contact moment driving the gear {:.2} N*m; peak contact pressure {:.1} MPa.\n",
        d.speed_pinion_rpm,
        d.speed_pinion_rpm * std::f64::consts::PI / 30.0,
        d.ramp_s,
        d.increment_s,
        d.period_s,
        d.density_t_per_mm3[0],
        d.density_t_per_mm3[1],
        d.flywheels[0].inertia_t_mm2 * 1e3,
        d.flywheels[1].inertia_t_mm2 * 1e3,
        d.gear_load_torque_nmm / 1000.0,
        d.mean_pinion_speed_rad_s,
        d.mean_gear_contact_moment_nmm / 1000.0,
        d.peak_contact_pressure_mpa
    );
    s.push_str("| time, s | pinion roll, deg | pinion speed, rad/s | peak pressure, MPa | loaded TE, urad | gear contact moment / load, N*m | pinion torque, N*m |\n|---|---|---|---|---|---|---|\n");
    for x in &d.samples {
        let _ = writeln!(
            s,
            "| {:.4e} | {:.4} | {:.3} | {:.1} | {:.2} | {:.2} / {:.2} | {:.2} |",
            x.time_s,
            x.pinion_roll_deg,
            x.pinion_speed_rad_s,
            x.peak_pressure_mpa,
            x.loaded_te_urad,
            x.gear_contact_moment_nmm / 1000.0,
            x.gear_load_nmm / 1000.0,
            x.pinion_torque_nmm / 1000.0
        );
    }
    s
}

/// Seed 000 reports about 450 MPa where Hertz gives three times that: a
/// contact pressure taken as a nodal force over a nodal area (its C3D8R
/// mesh) averages the Hertz strip over one element width h
/// ([`crate::fe::post::strip_average`]). The table puts numbers on it for this
/// run's strip, and the width at which the average falls to 450 MPa.
pub fn averaged_md(p0: f64, b: f64) -> String {
    use crate::fe::post::strip_average;
    let mut s = String::from(
        "\n## Element-averaged pressure (seed 000's 450 MPa)\n\n\
         A mesh whose contact pressure is a nodal force over a nodal area of width h \
         across the strip reports the Hertz pressure averaged over h: \
         p_h = p0 [a sqrt(1 - a^2/b^2) + b asin(a/b)] / h with a = min(h/2, b) \
         (Johnson 1985, eq. 4.43), = w / h once h >= 2b.\n\n",
    );
    let _ = writeln!(s, "Hertz at mid-face here: p0 {p0:.1} MPa, b {b:.4} mm.\n");
    s.push_str("| element width h, mm | h / b | p_h, MPa | p_h / p0 |\n|---|---|---|---|\n");
    let mut widths = vec![b / 3.0, b, 2.0 * b];
    widths.extend([0.25, 0.5, 0.75, 1.0].iter().filter(|&&h| h > 2.0 * b));
    for h in widths {
        let ph = strip_average(p0, b, h);
        let _ = writeln!(s, "| {h:.4} | {:.2} | {ph:.1} | {:.3} |", h / b, ph / p0);
    }
    const SEED000_MPA: f64 = 450.0;
    let w = std::f64::consts::FRAC_PI_2 * p0 * b;
    if SEED000_MPA < p0 {
        // p_h is decreasing in h: w / h where that gives h >= 2b, else
        // bisection on [0, 2b].
        let h = if w / (2.0 * b) >= SEED000_MPA {
            w / SEED000_MPA
        } else {
            let (mut lo, mut hi) = (0.0, 2.0 * b);
            for _ in 0..100 {
                let m = 0.5 * (lo + hi);
                if strip_average(p0, b, m) > SEED000_MPA {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        };
        let _ = writeln!(
            s,
            "\nThe average falls to seed 000's {SEED000_MPA:.0} MPa at h = {h:.3} mm ({:.1} b): \
             an element about that wide across the contact reports it from this very strip. \
             (Seed 000 does not state its element size; p0 here puts the whole load on one \
             pair, and two pairs sharing it equally lower p0 and w by sqrt 2 and 2.)",
            h / b
        );
    }
    s
}

fn summary_text(r: &FeReport) -> String {
    format!(
        "{}: FE peak contact pressure {:.1} MPa (Hertz p0 {:.1}, ISO sigma_H0 {:.1}), root stress {:.1} MPa, mesh stiffness {:.2} N/(mm um) (ISO c' {:.2})\n",
        r.name,
        r.peak_contact_pressure_mpa,
        r.analytic.hertz_p0_mpa,
        r.analytic.iso_sigma_h0_mpa,
        r.max_root_stress_mpa,
        r.mesh_stiffness_n_mm_um,
        r.analytic.iso_single_stiffness_n_mm_um
    )
}

/// The transient's report from its settings and samples: means over the
/// samples at full speed (after the start).
impl DynamicReport {
    /// `speed_pinion_rpm` is the file's pinion speed, rpm.
    pub fn new(
        speed_pinion_rpm: f64,
        ds: &super::dynamic::DynamicSettings,
        samples: Vec<super::dynamic::DynamicSample>,
    ) -> Self {
        let full: Vec<&super::dynamic::DynamicSample> = samples
            .iter()
            .filter(|x| x.time_s > ds.ramp_s() * (1.0 + 1e-9))
            .collect();
        let mean = |f: &dyn Fn(&super::dynamic::DynamicSample) -> f64| {
            full.iter().map(|x| f(x)).sum::<f64>() / full.len().max(1) as f64
        };
        DynamicReport {
            speed_pinion_rpm,
            increment_s: ds.increment_s,
            ramp_s: ds.ramp_s(),
            period_s: ds.period_s(),
            density_t_per_mm3: ds.densities,
            gear_load_torque_nmm: ds.gear_torque_nmm,
            flywheels: ds.members,
            mean_pinion_speed_rad_s: mean(&|x| x.pinion_speed_rad_s),
            mean_gear_contact_moment_nmm: mean(&|x| x.gear_contact_moment_nmm),
            peak_contact_pressure_mpa: samples
                .iter()
                .map(|x| x.peak_pressure_mpa)
                .fold(0.0, f64::max),
            samples,
        }
    }
}

/// The files of `NAME/fe/` built from the report, by name: fe.json,
/// mesh_stiffness.csv, path_pressure.svg, report.md, flank_pressure.svg
/// and model.vtu (the first position's model `m0` with its results
/// `frd0`), and dynamic.csv with the transient; the summary line to print.
pub fn outputs(
    r: &FeReport,
    m0: &super::pair::PairModel,
    frd0: &super::frd::Frd,
) -> (crate::export::Files, String) {
    let json = serde_json::to_string_pretty(r).expect("serializable") + "\n";
    let mut files: crate::export::Files = Vec::new();
    if let Some(d) = &r.dynamic {
        files.push((
            "dynamic.csv".into(),
            super::dynamic::dynamic_csv(&d.samples).into_bytes(),
        ));
    }
    files.push(("fe.json".into(), json.into_bytes()));
    files.push(("mesh_stiffness.csv".into(), stiffness_csv(r).into_bytes()));
    files.push((
        "path_pressure.svg".into(),
        super::plot::path_svg(r).into_bytes(),
    ));
    files.push(("report.md".into(), report_md(r).into_bytes()));
    files.push((
        "flank_pressure.svg".into(),
        super::plot::flank_svg(r).into_bytes(),
    ));
    files.push(("model.vtu".into(), super::vtu::vtu(m0, frd0).into_bytes()));
    (files, summary_text(r))
}

#[cfg(test)]
mod tests {
    /// Seed 000's pair at 100 N*m (`bevelforge stress
    /// templates/seed000_miter_stress.toml`: Fn 4033.67 N on b = 12 mm, p0
    /// 1377.71 MPa): w = 336.14 N/mm, b_H = 2 w / (pi p0) = 0.1553 mm, and
    /// the element average w / h falls to 450 MPa at h = 336.14 / 450 =
    /// 0.747 mm, by hand. With p0 = 500 MPa and b = 0.1 mm (w = 78.54 N/mm,
    /// w / 2b = 392.7 MPa < 450) the width lies below 2b: at h = b/2 ... 2b
    /// the closed form brackets it, between 0.1 and 0.2 mm.
    #[test]
    fn seed000_element_width_for_450_mpa() {
        let (p0, w) = (1377.71, 4033.67 / 12.0);
        let b = 2.0 * w / (std::f64::consts::PI * p0);
        let md = super::averaged_md(p0, b);
        assert!(md.contains("at h = 0.747 mm"), "{md}");
        let md = super::averaged_md(500.0, 0.1);
        let h: f64 = md
            .split("at h = ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|v| v.parse().ok())
            .unwrap();
        assert!(h > 0.1 && h < 0.2, "{h}");
        let p = crate::fe::post::strip_average(500.0, 0.1, h);
        assert!((p - 450.0).abs() < 0.5, "{p}");
    }
}
