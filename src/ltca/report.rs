//! The LTCA report: per position and over the cycle, as JSON, CSV and text.
//!
//! **Root stress estimate.** ISO 10300-3's nominal root stress is
//! sigma_F0 = Fmt / (b mmn) YFa YSa Yeps (stress module, load at the tip,
//! Yeps for the sharing of the load between pairs). The LTCA gives the load
//! sharing and the distribution along the face explicitly, so here the
//! nominal line load Fmt / b and Yeps are replaced by the largest local
//! tangential line load w_n cos alpha, scaled to the mean section by Rm / R
//! (the section at R is the mean section scaled by R / Rm, its module with
//! it): sigma_F,LTCA = sigma_F0 / Yeps x max(w_n cos alpha Rm / R) / (Fmt / b).
//! YFa and YSa stay those of the load at the tip, which is conservative
//! where the largest line load sits lower on the flank. No KA, Kv, KFbeta:
//! the LTCA runs at the nominal torque.

use super::{Constants, LtcaSetup, Options, PositionResult};
use crate::design::PairDesign;
use crate::stress::StressReport;
use serde::Serialize;
use std::fmt::Write;

/// The numbers over the cycle.
#[derive(Debug, Clone, Serialize)]
pub struct CycleSummary {
    /// Largest pressure over the cycle, MPa.
    pub max_pressure_mpa: f64,
    /// Index of the position where it is.
    pub max_at_position: usize,
    /// Pinion roll there, rad.
    pub max_at_roll_rad: f64,
    /// Pinion tooth there.
    pub max_at_tooth: u32,
    /// Lengthwise fraction there (0 toe, 1 heel).
    pub max_at_t: f64,
    /// Distance from the pinion apex there, mm.
    pub max_at_distance_mm: f64,
    /// Polar angle on the pinion there, rad.
    pub max_at_polar_rad: f64,
    /// Loaded transmission error, peak to peak, rad of gear rotation.
    pub loaded_te_peak_to_peak_rad: f64,
    /// Loaded transmission error, mean, rad of gear rotation.
    pub loaded_te_mean_rad: f64,
    /// Unloaded transmission error, peak to peak, rad of gear rotation.
    pub unloaded_te_peak_to_peak_rad: f64,
    /// Largest share of the torque on one pair, 0..1.
    pub max_load_share: f64,
    /// Mean number of pairs carrying load.
    pub loaded_contact_ratio: f64,
    /// Root stress estimate (module docs), pinion and gear, MPa.
    pub root_stress_mpa: [f64; 2],
    /// ISO 10300 sigma_F0 for comparison, pinion and gear, MPa.
    pub iso_sigma_f0_mpa: [f64; 2],
    /// Exact-flank Hertz p0 at the mean point, load proportional to R (stress module), MPa.
    pub hertz_line_p0_mpa: f64,
    /// Worst torque balance error over the positions (relative).
    pub torque_balance_error_max: f64,
    /// Worst complementarity residual over the positions, mm.
    pub complementarity_max_mm: f64,
}

/// Everything `ltca` computes.
#[derive(Debug, Clone, Serialize)]
pub struct LtcaReport {
    /// Units of the fields.
    pub units: &'static str,
    /// Options.
    pub options: Options,
    /// Constants of the model.
    pub constants: Constants,
    /// Summary over the cycle.
    pub summary: CycleSummary,
    /// Every position.
    pub positions: Vec<PositionResult>,
}

impl LtcaReport {
    /// Collects the summary.
    pub fn new(
        setup: &LtcaSetup,
        rating: &StressReport,
        positions: Vec<PositionResult>,
    ) -> LtcaReport {
        let mut best = (0.0, 0usize, 0usize);
        for (i, p) in positions.iter().enumerate() {
            for (k, pr) in p.pairs.iter().enumerate() {
                if pr.max_pressure_mpa > best.0 {
                    best = (pr.max_pressure_mpa, i, k);
                }
            }
        }
        let n = positions.len().max(1) as f64;
        let te: Vec<f64> = positions.iter().map(|p| p.loaded_te_rad).collect();
        let ute: Vec<f64> = positions.iter().map(|p| p.unloaded_te_rad).collect();
        let span = |v: &[f64]| {
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                - v.iter().copied().fold(f64::INFINITY, f64::min)
        };
        let iso = &rating.iso10300;
        let yeps = iso
            .factors
            .iter()
            .find(|f| f.symbol == "Yeps")
            .map_or(1.0, |f| f.pinion);
        let b = setup.design.face_width;
        let ca = setup.design.pressure_angle.cos();
        let w_scaled = positions
            .iter()
            .flat_map(|p| p.pairs.iter().map(|q| q.max_scaled_line_load_n_mm))
            .fold(0.0, f64::max);
        let ratio = w_scaled * ca / (iso.tangential_force_n / b);
        let root = iso.sigma_f0_mpa.map(|s| s / yeps * ratio);
        let (pos, pair) = (best.1, best.2);
        let at = positions.get(pos).and_then(|p| p.pairs.get(pair));
        let summary = CycleSummary {
            max_pressure_mpa: best.0,
            max_at_position: pos,
            max_at_roll_rad: positions.get(pos).map_or(0.0, |p| p.pinion_roll_rad),
            max_at_tooth: at.map_or(0, |q| q.pinion_tooth),
            max_at_t: at.map_or(f64::NAN, |q| q.max_at_t),
            max_at_distance_mm: at.map_or(f64::NAN, |q| q.max_at_distance_mm),
            max_at_polar_rad: at.map_or(f64::NAN, |q| q.max_at_polar_rad),
            loaded_te_peak_to_peak_rad: span(&te),
            loaded_te_mean_rad: te.iter().sum::<f64>() / n,
            unloaded_te_peak_to_peak_rad: span(&ute),
            max_load_share: positions
                .iter()
                .flat_map(|p| p.pairs.iter().map(|q| q.load_share))
                .fold(0.0, f64::max),
            loaded_contact_ratio: positions
                .iter()
                .map(|p| p.pairs.iter().filter(|q| q.force_n > 0.0).count() as f64)
                .sum::<f64>()
                / n,
            root_stress_mpa: root,
            iso_sigma_f0_mpa: iso.sigma_f0_mpa,
            hertz_line_p0_mpa: rating.hertz.peak_pressure_proportional_mpa,
            torque_balance_error_max: positions
                .iter()
                .map(|p| p.torque_balance_error)
                .fold(0.0, f64::max),
            complementarity_max_mm: positions
                .iter()
                .map(|p| p.complementarity_mm)
                .fold(0.0, f64::max),
        };
        LtcaReport {
            units: "mm, N, MPa, rad (transmission errors: rad of gear rotation)",
            options: setup.opts,
            constants: setup.c.clone(),
            summary,
            positions,
        }
    }
}

/// Pretty JSON with a final newline.
pub fn json(r: &LtcaReport) -> String {
    let mut s = serde_json::to_string_pretty(r).expect("LTCA report serialises");
    s.push('\n');
    s
}

/// The summary as printed.
pub fn text(r: &LtcaReport, d: &PairDesign) -> String {
    let s = &r.summary;
    let c = &r.constants;
    let r2 = d.gear.pitch_diameter / 2.0;
    let mut m = String::new();
    let _ = writeln!(
        m,
        "LTCA: {} roll positions over one mesh cycle, {}x{} cells per pair, {}",
        r.options.positions,
        r.options.cells_along,
        r.options.cells_across,
        if r.options.bending {
            "half-space + tooth bending"
        } else {
            "half-space only"
        }
    );
    for (k, v) in r.options.mounting.active() {
        let _ = writeln!(m, "mounting: {k} = {v}");
    }
    let _ = writeln!(
        m,
        "gear torque {:.2} N*m, E* {:.0} MPa, c' {:.3} N/(mm um), bending length {:.3} mm",
        c.torque_gear_nmm / 1000.0,
        c.contact_modulus_mpa,
        c.single_stiffness_n_mm_um,
        c.bending_length_mm
    );
    let _ = writeln!(
        m,
        "max pressure                  {:.1} MPa at position {} (roll {:.4} deg), tooth {}, t {:.3}, R {:.3} mm",
        s.max_pressure_mpa,
        s.max_at_position,
        s.max_at_roll_rad.to_degrees(),
        s.max_at_tooth + 1,
        s.max_at_t,
        s.max_at_distance_mm
    );
    let _ = writeln!(
        m,
        "Hertz line p0 (stress module)  {:.1} MPa",
        s.hertz_line_p0_mpa
    );
    let _ = writeln!(
        m,
        "loaded TE p-p                  {:.4} urad ({:.4} um at the gear's outer pitch circle); unloaded {:.4} urad (loaded TE from nominal: unloaded TE at first touch, backlash offset included, plus the loaded approach; FE measures it the same way)",
        s.loaded_te_peak_to_peak_rad * 1e6,
        s.loaded_te_peak_to_peak_rad * r2 * 1e3,
        s.unloaded_te_peak_to_peak_rad * 1e6
    );
    let _ = writeln!(
        m,
        "loaded contact ratio           {:.3}, max load share {:.3}",
        s.loaded_contact_ratio, s.max_load_share
    );
    let _ = writeln!(
        m,
        "root stress (estimate)         pinion {:.1} MPa, gear {:.1} MPa (ISO sigma_F0 {:.1} / {:.1})",
        s.root_stress_mpa[0], s.root_stress_mpa[1], s.iso_sigma_f0_mpa[0], s.iso_sigma_f0_mpa[1]
    );
    let _ = writeln!(
        m,
        "checks                         torque balance {:.1e}, complementarity {:.1e} mm",
        s.torque_balance_error_max, s.complementarity_max_mm
    );
    m
}
