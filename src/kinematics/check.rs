//! `bevelforge check`: the unloaded mesh over a roll range, summarised.

use super::mounting::Mounting;
use super::tca::{Extreme, Side, StepResult, TcaMesh, WarmStart};
use crate::design::PairDesign;
use crate::model::GearModel;
use rayon::prelude::*;
use serde::Serialize;

/// Roll range and resolution of a check.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CheckOptions {
    /// Pinion roll step, rad.
    pub step: f64,
    /// Pinion roll range from 0, rad.
    pub range: f64,
    /// Lengthwise rows sampled per flank (>= 2).
    pub rows: usize,
}

impl CheckOptions {
    /// One full gear revolution (z2 / z1 pinion turns) at `step_deg` degrees.
    pub fn gear_revolution(design: &PairDesign, step_deg: f64) -> CheckOptions {
        CheckOptions {
            step: step_deg.to_radians(),
            range: std::f64::consts::TAU * design.gear.teeth as f64 / design.pinion.teeth as f64,
            rows: 5,
        }
    }
}

/// An overlap of the two members.
#[derive(Debug, Clone, Serialize)]
pub struct Interference {
    /// Pinion roll where it was found, rad.
    pub pinion_roll: f64,
    /// What overlaps: "coast flanks" (no backlash left), "drive flank", or
    /// "pinion tip into gear root" / "gear tip into pinion root".
    pub surfaces: String,
    /// The member, tooth (1-based as in the STEP face names), flank and
    /// lengthwise fraction where the deepest point lies.
    pub member: &'static str,
    /// Tooth number, 1-based.
    pub tooth: u32,
    /// Lengthwise fraction, 0 toe .. 1 heel.
    pub t: f64,
    /// Depth of the overlap, mm.
    pub depth: f64,
    /// The deepest point, in that member's own frame (tooth 1 on +X), mm;
    /// NaN where the overlap is radial (tip into root).
    pub point: [f64; 3],
    /// What causes it: the mounting errors set, or the design itself.
    pub cause: String,
}

/// The numbers a user reads first.
#[derive(Debug, Clone, Serialize)]
pub struct CheckSummary {
    /// Mean number of tooth pairs in contact (the measured contact ratio).
    pub contact_ratio: f64,
    /// Largest minus smallest transmission error, rad of gear rotation.
    pub transmission_error_peak_to_peak: f64,
    /// Mean transmission error (the drive-side free play at nominal), rad.
    pub transmission_error_mean: f64,
    /// Smallest circumferential backlash at the gear's outer pitch circle, mm.
    pub backlash_min: f64,
    /// Largest circumferential backlash at the gear's outer pitch circle, mm.
    pub backlash_max: f64,
    /// Smallest normal backlash between the coast flanks, mm.
    pub normal_backlash_min: f64,
    /// Smallest tip-to-root clearance: pinion tip / gear root, gear tip / pinion root, mm.
    pub tip_root_clearance_min: [f64; 2],
    /// Lengthwise extent of the contact on the pinion flank, fractions toe..heel.
    pub contact_lengthwise: [f64; 2],
    /// Extent of the contact up the pinion profile, polar angles from the
    /// pinion axis, rad (root side first).
    pub contact_profile: [f64; 2],
    /// Overlaps found (the first of each kind and place).
    pub interference: Vec<Interference>,
}

/// Everything `check` computes.
#[derive(Debug, Clone, Serialize)]
pub struct CheckReport {
    /// The mounting checked.
    pub mounting: Mounting,
    /// Roll range and step.
    pub options: CheckOptions,
    /// Summary numbers.
    pub summary: CheckSummary,
    /// Every roll position.
    pub steps: Vec<StepResult>,
}

/// Overlap tolerance: below this (rad of gear rotation) a negative gap is
/// rounding, not interference.
const OVERLAP_TOL: f64 = 1e-10;

/// Runs the check of `pinion` and `gear` mounted as `mounting`.
pub fn run(
    design: &PairDesign,
    models: &[GearModel; 2],
    mounting: Mounting,
    opts: CheckOptions,
) -> CheckReport {
    let mesh = TcaMesh::new(
        &models[0].tooth,
        &models[1].tooth,
        design.shaft_angle,
        mounting,
        opts.rows,
    );
    let nominal = TcaMesh::new(
        &models[0].tooth,
        &models[1].tooth,
        design.shaft_angle,
        Mounting {
            phase: mounting.phase,
            ..Mounting::default()
        },
        opts.rows,
    );
    let n = (opts.range / opts.step).round().max(1.0) as usize;
    // Contiguous chunks, each searched from the previous roll position's
    // minima (warm start); chunks run in parallel.
    let chunk = n.div_ceil(64).max(1);
    let steps: Vec<StepResult> = (0..n.div_ceil(chunk))
        .into_par_iter()
        .flat_map_iter(|c| {
            let mut warm = WarmStart::default();
            let range = c * chunk..((c + 1) * chunk).min(n);
            range
                .map(|i| mesh.at_warm(i as f64 * opts.step, &mut Some(&mut warm)))
                .collect::<Vec<_>>()
        })
        .collect();
    let r2 = design.gear.pitch_diameter / 2.0;
    let fold = |f: &dyn Fn(&StepResult) -> f64, init: f64, pick: fn(f64, f64) -> f64| {
        steps.iter().map(f).fold(init, pick)
    };
    let te_max = fold(&|s| s.transmission_error, f64::NEG_INFINITY, f64::max);
    let te_min = fold(&|s| s.transmission_error, f64::INFINITY, f64::min);
    let te_mean = steps.iter().map(|s| s.transmission_error).sum::<f64>() / n as f64;
    let mut lengthwise = [f64::INFINITY, f64::NEG_INFINITY];
    let mut profile = [f64::INFINITY, f64::NEG_INFINITY];
    for c in steps.iter().flat_map(|s| &s.contact) {
        lengthwise = [lengthwise[0].min(c.t), lengthwise[1].max(c.t)];
        profile = [profile[0].min(c.polar), profile[1].max(c.polar)];
    }
    let cause = |phi: f64, bad: &dyn Fn(&StepResult) -> bool| -> String {
        let errors = mounting.active();
        if errors.is_empty() {
            return "the design itself (nominal mounting)".into();
        }
        if bad(&nominal.at(phi)) {
            "the design itself: it interferes at nominal mounting too".into()
        } else {
            let list: Vec<String> = errors
                .iter()
                .map(|(k, v)| format!("mounting.{k} = {v}"))
                .collect();
            format!("the mounting errors {}", list.join(", "))
        }
    };
    let sb = models[1].tooth.profile.base_angle.sin();
    // One entry per kind and place (member, tooth, row), at its deepest.
    let mut interference: Vec<Interference> = vec![];
    let mut seen: std::collections::BTreeMap<(String, bool, u32, i64), usize> = Default::default();
    let mut record = |key: (String, bool, u32, i64), item: Interference| match seen.get(&key) {
        Some(&i) if interference[i].depth >= item.depth => {}
        Some(&i) => interference[i] = item,
        None => {
            seen.insert(key, interference.len());
            interference.push(item);
        }
    };
    for s in &steps {
        let flank_overlap = s.backlash_angle < -OVERLAP_TOL;
        if flank_overlap {
            let at: &Extreme = &s.coast_at;
            let key = (
                "flanks".to_string(),
                at.of_gear,
                at.tooth,
                (at.t * 100.0).round() as i64,
            );
            {
                let tooth = if at.of_gear {
                    &models[1].tooth
                } else {
                    &models[0].tooth
                };
                let x = tooth.right_flank(at.u, at.t);
                let x = if at.side == Side::Drive {
                    crate::geom::mirror_y(&x)
                } else {
                    x
                };
                let x = crate::geom::rotate_z(&x, at.tooth as f64 * tooth.pitch());
                let rho = x.norm();
                record(
                    key,
                    Interference {
                        pinion_roll: s.pinion_roll,
                        surfaces: format!(
                            "{} flanks (no backlash left)",
                            if at.side == Side::Coast {
                                "coast"
                            } else {
                                "drive"
                            }
                        ),
                        member: if at.of_gear { "gear" } else { "pinion" },
                        tooth: at.tooth + 1,
                        t: at.t,
                        depth: -s.backlash_angle * rho * sb,
                        point: [x.x, x.y, x.z],
                        cause: String::new(),
                    },
                );
            }
        }
        for (i, what) in ["pinion tip into gear root", "gear tip into pinion root"]
            .iter()
            .enumerate()
        {
            if s.tip_root_clearance[i] < 0.0 {
                record(
                    (what.to_string(), i == 1, 0, 0),
                    Interference {
                        pinion_roll: s.pinion_roll,
                        surfaces: what.to_string(),
                        member: if i == 0 { "pinion" } else { "gear" },
                        tooth: 0,
                        t: f64::NAN,
                        depth: -s.tip_root_clearance[i],
                        point: [f64::NAN; 3],
                        cause: String::new(),
                    },
                );
            }
        }
    }
    // What causes each overlap: rerun its roll position at nominal mounting.
    for item in interference.iter_mut() {
        let tip_root = item.surfaces.contains("root");
        let gear_tip = item.surfaces.starts_with("gear tip");
        item.cause = cause(item.pinion_roll, &|r: &StepResult| {
            if tip_root {
                r.tip_root_clearance[gear_tip as usize] < 0.0
            } else {
                r.backlash_angle < -OVERLAP_TOL
            }
        });
    }
    let summary = CheckSummary {
        contact_ratio: steps
            .iter()
            .map(|s| s.pairs_in_contact.len() as f64)
            .sum::<f64>()
            / n as f64,
        transmission_error_peak_to_peak: te_max - te_min,
        transmission_error_mean: te_mean,
        backlash_min: fold(&|s| s.backlash_angle, f64::INFINITY, f64::min) * r2,
        backlash_max: fold(&|s| s.backlash_angle, f64::NEG_INFINITY, f64::max) * r2,
        normal_backlash_min: fold(&|s| s.normal_backlash, f64::INFINITY, f64::min),
        tip_root_clearance_min: [
            fold(&|s| s.tip_root_clearance[0], f64::INFINITY, f64::min),
            fold(&|s| s.tip_root_clearance[1], f64::INFINITY, f64::min),
        ],
        contact_lengthwise: lengthwise,
        contact_profile: profile,
        interference,
    };
    CheckReport {
        mounting,
        options: opts,
        summary,
        steps,
    }
}

/// Most roll positions times rows one check may sample (about 20 s of
/// work on seed 001; the default, 0.05 deg over a gear revolution on 5
/// rows, is about 74 000).
pub const MAX_SAMPLES: f64 = 1.0e6;

/// Refuses a check whose roll positions times rows exceed [`MAX_SAMPLES`],
/// before it runs; `range` and `step` in rad.
pub fn check_budget(
    range: f64,
    step: f64,
    rows: usize,
    range_given: bool,
) -> Result<(), crate::spec::SpecError> {
    let positions = (range / step).floor() + 1.0;
    let samples = positions * rows as f64;
    if samples.is_finite() && samples <= MAX_SAMPLES {
        return Ok(());
    }
    let driver = if range_given {
        "--step-deg, --range-deg, --rows"
    } else {
        "--step-deg, --rows (the range is one gear revolution)"
    };
    Err(crate::spec::SpecError::OverBudget {
        driver: driver.into(),
        estimate: format!(
            "{positions:.4e} roll positions ({:.4} deg in steps of {:.4e} deg) x {rows} rows",
            range.to_degrees(),
            step.to_degrees()
        ),
        limit: format!("{MAX_SAMPLES:e} positions x rows"),
        advice: "take a coarser --step-deg, a shorter --range-deg or fewer --rows".into(),
    })
}
