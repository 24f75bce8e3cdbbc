//! `bevelforge check FILE`: design the pair, build its analytic teeth, run
//! the unloaded mesh (kinematics) and write OUT/NAME/check/{check.json,
//! steps.csv, contact.csv, transmission_error.svg, contact_path.svg}.

use crate::design::stated::{design_spec, Trust};
use crate::export::csv_text;
use crate::export::folder::write_folder;
use crate::kinematics::check::{check_budget, run, CheckOptions, CheckReport};
use crate::kinematics::mounting::Mounting;
use crate::kinematics::plot::{contact_path_svg, transmission_error_svg};
use crate::model::pair_models;
use crate::numfmt::{ANGLE_DEG, FRACTION, LENGTH_MM, RATIO, TE_UM, TE_URAD};
use crate::spec::PairSpec;
use crate::Error;
use std::fmt::Write;
use std::path::Path;

/// What the user asked for, in file units (deg, mm).
#[derive(Debug, Clone, Copy)]
pub struct CheckRequest {
    /// Pinion roll step, deg.
    pub step_deg: f64,
    /// Pinion roll range, deg; `None`: one gear revolution.
    pub range_deg: Option<f64>,
    /// Lengthwise rows per flank.
    pub rows: usize,
    /// Mounting errors (mm, rad).
    pub mounting: Mounting,
}

/// Validates the request; every refusal names the option.
fn validate(r: &CheckRequest) -> Result<(), Error> {
    if !(r.step_deg.is_finite() && r.step_deg > 0.0 && r.step_deg <= 10.0) {
        return Err(Error::out_of_range(
            "--step-deg",
            format!("{} deg", r.step_deg),
            "above 0 and at most 10 deg",
        ));
    }
    if let Some(range) = r.range_deg {
        if !(range.is_finite() && range >= r.step_deg && range <= 36_000.0) {
            return Err(Error::out_of_range(
                "--range-deg",
                format!("{range} deg"),
                "at least one step and at most 36000 deg",
            ));
        }
    }
    if !(2..=41).contains(&r.rows) {
        return Err(Error::out_of_range("--rows", r.rows.to_string(), "2 to 41"));
    }
    r.mounting.check_errors()?;
    let phase = r.mounting.phase.to_degrees();
    if !(phase.is_finite() && phase.abs() <= 360.0) {
        return Err(Error::out_of_range(
            "--phase",
            format!("{phase} deg"),
            "-360 to 360 deg",
        ));
    }
    Ok(())
}

/// The check of `spec` in memory: the files of `NAME/check/` by name, and
/// the summary to print. No file is read or written.
pub fn check_outputs(
    spec: &PairSpec,
    trust: Trust,
    req: &CheckRequest,
) -> Result<(crate::export::Files, String), Error> {
    validate(req)?;
    let design = design_spec(spec, trust)?;
    let models = pair_models(&design, spec)?;
    let mut opts = CheckOptions::gear_revolution(&design, req.step_deg);
    if let Some(range) = req.range_deg {
        opts.range = range.to_radians();
    }
    opts.rows = req.rows;
    check_budget(opts.range, opts.step, opts.rows, req.range_deg.is_some())?;
    let report = run(&design, &models, req.mounting, opts);
    let files = vec![
        ("check.json".to_string(), summary_json(&report).into_bytes()),
        ("steps.csv".to_string(), steps_csv(&report).into_bytes()),
        ("contact.csv".to_string(), contact_csv(&report).into_bytes()),
        (
            "transmission_error.svg".to_string(),
            transmission_error_svg(&report, &spec.name).into_bytes(),
        ),
        (
            "contact_path.svg".to_string(),
            contact_path_svg(&report, &models[0], &spec.name).into_bytes(),
        ),
    ];
    let msg = summary_text(&report, &design.gear.pitch_diameter);
    Ok((files, msg))
}

/// Runs the check of `spec` and writes its folder under `out`; returns the
/// summary to print.
pub fn check_job(
    spec: &PairSpec,
    trust: Trust,
    req: &CheckRequest,
    out: &Path,
) -> Result<String, Error> {
    let (files, mut msg) = check_outputs(spec, trust, req)?;
    let written = write_folder(&out.join(&spec.name).join("check"), &files)?;
    for p in written {
        let _ = writeln!(msg, "wrote {}", p.display());
    }
    Ok(msg)
}

fn summary_json(r: &CheckReport) -> String {
    #[derive(serde::Serialize)]
    struct Out<'a> {
        units: &'static str,
        mounting: &'a Mounting,
        options: &'a CheckOptions,
        steps: usize,
        summary: &'a crate::kinematics::check::CheckSummary,
    }
    let mut s = serde_json::to_string_pretty(&Out {
        units: "mm, rad (transmission error and backlash angle: rad of gear rotation)",
        mounting: &r.mounting,
        options: &r.options,
        steps: r.steps.len(),
        summary: &r.summary,
    })
    .expect("check summary serialises");
    s.push('\n');
    s
}

fn steps_csv(r: &CheckReport) -> String {
    csv_text(
        "pinion_roll_rad,transmission_error_rad,backlash_angle_rad,normal_backlash_mm,flank_clearance_mm,pairs_in_contact,pinion_tip_to_gear_root_mm,gear_tip_to_pinion_root_mm",
        r.steps.iter().map(|st| {
            vec![
                format!("{:.9}", st.pinion_roll),
                format!("{:.6e}", st.transmission_error),
                format!("{:.6e}", st.backlash_angle),
                format!("{:.6e}", st.normal_backlash),
                format!("{:.6e}", st.flank_clearance),
                st.pairs_in_contact.len().to_string(),
                format!("{:.6}", st.tip_root_clearance[0]),
                format!("{:.6}", st.tip_root_clearance[1]),
            ]
        }),
    )
}

fn contact_csv(r: &CheckReport) -> String {
    csv_text(
        "pinion_roll_rad,pinion_tooth,t,distance_mm,polar_rad",
        r.steps.iter().flat_map(|st| {
            st.contact.iter().map(move |c| {
                vec![
                    format!("{:.9}", st.pinion_roll),
                    (c.pinion_tooth + 1).to_string(),
                    format!("{:.4}", c.t),
                    format!("{:.6}", c.distance),
                    format!("{:.9}", c.polar),
                ]
            })
        }),
    )
}

fn summary_text(r: &CheckReport, gear_pitch_diameter: &f64) -> String {
    let s = &r.summary;
    let mut m = String::new();
    let _ = writeln!(
        m,
        "{} roll positions over {} deg of pinion roll ({} rows per flank)",
        r.steps.len(),
        ANGLE_DEG.of(r.options.range.to_degrees()),
        r.options.rows
    );
    for (k, v) in r.mounting.active() {
        let _ = writeln!(m, "mounting: {k} = {v}");
    }
    let _ = writeln!(
        m,
        "contact ratio (measured)        {}",
        RATIO.of(s.contact_ratio)
    );
    let _ = writeln!(
        m,
        "transmission error p-p         {} urad ({} um at the gear's outer pitch circle)",
        TE_URAD.of(s.transmission_error_peak_to_peak * 1e6),
        TE_UM.of(s.transmission_error_peak_to_peak * gear_pitch_diameter / 2.0 * 1e3)
    );
    let _ = writeln!(
        m,
        "backlash (outer pitch circle)   {} .. {} mm",
        LENGTH_MM.of(s.backlash_min),
        LENGTH_MM.of(s.backlash_max)
    );
    let _ = writeln!(
        m,
        "normal backlash, min            {} mm",
        LENGTH_MM.of(s.normal_backlash_min)
    );
    let _ = writeln!(
        m,
        "tip-root clearance, min         pinion tip {} mm, gear tip {} mm",
        LENGTH_MM.of(s.tip_root_clearance_min[0]),
        LENGTH_MM.of(s.tip_root_clearance_min[1])
    );
    let _ = writeln!(
        m,
        "contact along the face          rows {} .. {} (0 toe, 1 heel)",
        FRACTION.of(s.contact_lengthwise[0]),
        FRACTION.of(s.contact_lengthwise[1])
    );
    if s.interference.is_empty() {
        let _ = writeln!(m, "interference                    none");
    }
    for i in &s.interference {
        let _ = writeln!(
            m,
            "INTERFERENCE: {} at pinion roll {} deg, {} tooth {}, row {}, point ({}, {}, {}) mm, {} mm deep; cause: {}",
            i.surfaces,
            ANGLE_DEG.of(i.pinion_roll.to_degrees()),
            i.member,
            i.tooth,
            FRACTION.of(i.t),
            LENGTH_MM.of(i.point[0]),
            LENGTH_MM.of(i.point[1]),
            LENGTH_MM.of(i.point[2]),
            LENGTH_MM.of(i.depth),
            i.cause
        );
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seed 000's miter pair as designed is exact (conjugate flanks, no
    /// backlash, no mounting error): its transmission error and backlash
    /// are zero up to rounding (1e-16 rad, 1e-17 mm). The summary prints
    /// them as 0, never `-0.0000`, and the TE plot is drawn flat with the
    /// resolution in its title instead of auto-scaled onto the noise.
    #[test]
    fn the_exact_pair_prints_no_negative_zero_and_plots_flat_te() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/templates/seed000_miter_35x35.toml"
        );
        let spec = crate::spec::parse_toml(&std::fs::read_to_string(path).unwrap()).unwrap();
        let req = CheckRequest {
            step_deg: 0.5,
            range_deg: Some(30.0),
            rows: 5,
            mounting: Mounting::default(),
        };
        let (files, text) = check_outputs(&spec, Trust::Primary, &req).unwrap();
        assert!(!text.contains("-0"), "{text}");
        assert!(
            text.contains("transmission error p-p         0 urad"),
            "{text}"
        );
        assert!(
            text.contains("backlash (outer pitch circle)   0 .. 0 mm"),
            "{text}"
        );
        let svg = files
            .iter()
            .find(|(n, _)| n == "transmission_error.svg")
            .map(|(_, b)| String::from_utf8(b.clone()).unwrap())
            .unwrap();
        assert!(svg.contains("constant (within 0.001 urad)"), "{svg}");
        let curve = svg.split("class=\"curve\" points=\"").nth(1).unwrap();
        let ys: Vec<&str> = curve
            .split('"')
            .next()
            .unwrap()
            .split_whitespace()
            .map(|p| p.split(',').nth(1).unwrap())
            .collect();
        assert!(ys.len() > 2 && ys.iter().all(|y| *y == ys[0]), "{ys:?}");
    }
}
