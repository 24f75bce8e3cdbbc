//! The `fe` job: checks the request and that CalculiX is there (before any
//! computation), runs ccx ([`super::ccx`]) on each roll position's model
//! (and on the transient's with `--dynamic`) that the analysis
//! ([`crate::fe::study`]) builds, and writes the files the analysis makes
//! from the results ([`crate::fe::report::outputs`]) into `OUT/NAME/fe/`
//! in one folder swap: fe.json, mesh_stiffness.csv (the table the lumped
//! model can read), path_pressure.svg, flank_pressure.svg, report.md and
//! model.vtu; `--keep` adds each position's .inp, .frd and .dat.

use super::ccx::{check_solver, run_ccx, CcxOutput};
use crate::design::stated::Trust;
use crate::error::Error;
use crate::export::Files;
use crate::fe::report::{outputs, DynamicReport};
use crate::fe::results::read_position;
use crate::fe::study::FeStudy;
use crate::fe::{dat, frd};
use crate::spec::PairSpec;
use std::path::Path;

pub use crate::fe::study::{
    parse_level, FeRequest, ELEMENT_BUDGET, MAX_DYNAMIC_POSITIONS, RAMP_INCREMENTS,
};

/// Runs ccx on one deck; with `keep`, its deck and results join `files`.
fn solve(inp: String, job: &str, keep: bool, files: &mut Files) -> Result<CcxOutput, Error> {
    let out = run_ccx(&inp, job, None).map_err(Error::Fe)?;
    if keep {
        files.push((format!("ccx-{job}.inp"), inp.into_bytes()));
        files.push((format!("ccx-{job}.frd"), out.frd.clone().into_bytes()));
        files.push((format!("ccx-{job}.dat"), out.dat.clone().into_bytes()));
    }
    Ok(out)
}

/// The FE analysis of `spec` in memory: the files of `NAME/fe/` by name
/// and the summary to print. Runs the solver; writes no file.
pub fn fe_outputs(
    spec: &PairSpec,
    trust: Trust,
    req: &FeRequest,
) -> Result<(Files, String), Error> {
    crate::fe::study::validate(req)?;
    check_solver().map_err(Error::Fe)?;
    let study = FeStudy::new(spec, trust, req)?;
    let (t1, teeth) = (
        study.torque_pinion_nmm(),
        [study.design.pinion.teeth, study.design.gear.teeth],
    );
    let mut kept: Files = Vec::new();
    let mut results = Vec::new();
    let mut first: Option<(crate::fe::pair::PairModel, frd::Frd)> = None;
    for (i, &phi) in study.rolls.iter().enumerate() {
        let model = study.model_at(phi);
        if i == 0 {
            study.check_budget(&model)?;
        }
        let out = solve(
            model.deck.to_inp(),
            &format!("pos{:02}", i + 1),
            req.keep,
            &mut kept,
        )?;
        let f = frd::parse(&out.frd).map_err(Error::Fe)?;
        let d = dat::parse(&out.dat).map_err(Error::Fe)?;
        let totals = dat::contact_totals(&out.dat);
        results.push(read_position(&model, &f, &d, totals.as_ref(), t1, teeth).map_err(Error::Fe)?);
        if first.is_none() {
            first = Some((model, f));
        }
    }
    let (model0, frd0) = first.expect("at least one position");
    let dynamic = if req.dynamic {
        let ds = study.dynamic_settings();
        let deck = crate::fe::dynamic::dynamic_deck(&model0, &ds);
        let out = solve(deck.to_inp(), "dynamic", req.keep, &mut kept)?;
        let f = frd::parse(&out.frd).map_err(Error::Fe)?;
        let d = dat::parse(&out.dat).map_err(Error::Fe)?;
        let samples =
            crate::fe::dynamic::read_dynamic(&model0, &ds, &f, &d, &out.dat).map_err(Error::Fe)?;
        Some(DynamicReport::new(
            study.rating.load.speed_pinion_rpm,
            &ds,
            samples,
        ))
    } else {
        None
    };
    let rep = study.report(&model0, results, dynamic);
    let (mut files, msg) = outputs(&rep, &model0, &frd0);
    kept.append(&mut files);
    Ok((kept, msg))
}

/// `bevelforge fe`: runs the FE analysis of `spec` and writes
/// `OUT/NAME/fe/`; returns the summary to print.
pub fn fe_job(spec: &PairSpec, trust: Trust, req: &FeRequest, out: &Path) -> Result<String, Error> {
    let (files, mut msg) = fe_outputs(spec, trust, req)?;
    let written = crate::export::folder::write_folder(&out.join(&spec.name).join("fe"), &files)?;
    for p in written {
        msg.push_str(&format!("wrote {}\n", p.display()));
    }
    Ok(msg)
}
