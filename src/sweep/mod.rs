//! `bevelforge sweep`: a grid over one to three parameters of a pair file
//! (`[sweep]`), each point analysed in parallel (check, stress, simulate),
//! with response surfaces fitted to the metrics, the weighted optimum, the
//! Pareto front, SVG plots and a Markdown report.
//!
//! Modules: [`config`] reads `[sweep]`, [`points`] builds and analyses one
//! point, [`fit`] fits the polynomial surfaces, [`pareto`] the front and
//! the score, [`analysis`] puts them together, [`plot`] draws, [`output`]
//! writes the summary, the surfaces and the report. Parallel points,
//! progress and `--shard` reuse `crate::batch`.

pub mod analysis;
pub mod config;
pub mod fit;
pub mod output;
pub mod pareto;
pub mod plot;
pub mod points;

use crate::batch::progress::Progress;
use crate::batch::{BatchError, Shard};
use crate::spec::SpecError;
use crate::Error;
use output::SweepSummary;
use points::{PointLine, PointStatus};
use rayon::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What `bevelforge sweep FILE` was asked to do.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The parameter file with a `[sweep]` section.
    pub file: PathBuf,
    /// Folder that receives NAME/sweep/.
    pub out: PathBuf,
    /// Worker threads; `None`: one per core.
    pub jobs: Option<usize>,
    /// Run only this shard's points.
    pub shard: Option<Shard>,
    /// Where the base file's `fe:` path may lead (`--allow-outside-paths`).
    pub paths: crate::input::Paths,
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> Error + '_ {
    move |source| Error::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Runs the sweep; returns the text to print.
pub fn run_sweep(o: &SweepOptions) -> Result<String, Error> {
    let started = Instant::now();
    let text = crate::input::read_text(&o.file)?;
    // The base pair (errors with their line), then [sweep] itself.
    let base_spec = crate::spec::parse_toml(&text)?;
    let document: toml::Table = toml::from_str(&text).map_err(|e| SpecError::Syntax {
        line: 0,
        column: 0,
        message: e.message().to_string(),
    })?;
    let config = config::read(&document)?.ok_or_else(|| SpecError::Missing {
        key: "sweep".into(),
    })?;
    let speed_swept = config
        .parameters
        .iter()
        .any(|p| p.key == "load.speed_pinion");
    if config.metrics.contains(&config::Metric::MeshingDuration)
        && base_spec.load.speed_pinion.is_none()
        && !speed_swept
    {
        return Err(SpecError::Missing {
            key: "load.speed_pinion (the meshing_duration metric needs the pinion speed, rpm)"
                .into(),
        }
        .into());
    }
    let fe = fe_table(&base_spec, &config, &o.file, o.paths)?;
    let total = config.point_count();
    let chosen: Vec<usize> = (0..total)
        .filter(|p| o.shard.is_none_or(|s| s.holds(*p)))
        .collect();
    check_budget(&document, &config, &chosen)?;
    let jobs = o.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| BatchError::Threads {
            jobs,
            message: e.to_string(),
        })?;
    let progress = Progress::new(chosen.len());
    let results: Vec<(PointLine, Vec<u8>)> = pool.install(|| {
        chosen
            .par_iter()
            .map(|&p| {
                let r = run_point(&document, &config, p, fe.as_ref());
                let outcome =
                    r.0.error
                        .as_deref()
                        .map_or("ok".to_string(), |e| format!("error: {e}"));
                progress.done(
                    &format!("point {}", p + 1),
                    &outcome,
                    r.0.status == PointStatus::Error,
                );
                r
            })
            .collect()
    });
    progress.finish();
    let summary = SweepSummary::new(
        &o.file,
        &text,
        &base_spec.name,
        &config,
        o.shard,
        results.iter().map(|r| r.0.clone()).collect(),
    );
    let dir = o.out.join(&base_spec.name).join("sweep");
    let mut files: Vec<(String, Vec<u8>)> = results
        .into_iter()
        .map(|(line, json)| (format!("points/{:04}.json", line.point), json))
        .collect();
    let failed = summary.counts.error;
    let points = files.len();
    let mut warnings = vec![];
    let written = match o.shard {
        Some(s) => {
            files.push((
                format!("summary.shard-{}-of-{}.json", s.index, s.count),
                summary.json().into_bytes(),
            ));
            for (name, bytes) in &files {
                let path = dir.join(name);
                crate::export::write_atomic(&path, bytes).map_err(io(&path))?;
            }
            vec![dir.join(&files[files.len() - 1].0)]
        }
        None => {
            let (finals, notes) = output::final_files(&summary);
            warnings = notes;
            let names: Vec<PathBuf> = finals.iter().map(|(n, _)| dir.join(n)).collect();
            files.extend(finals);
            crate::export::folder::write_folder(&dir, &files)?;
            names
        }
    };
    let mut msg = format!(
        "{} points{}: {} ok, {} failed in {:.1} s\n",
        summary.points.len(),
        o.shard
            .map_or_else(String::new, |s| format!(" (shard {s} of {total})")),
        summary.counts.ok,
        failed,
        started.elapsed().as_secs_f64()
    );
    for w in &warnings {
        msg.push_str(&format!("warning: {w}\n"));
    }
    if points > 0 {
        msg.push_str(&format!(
            "wrote {} ({points} point files)\n",
            dir.join("points").display()
        ));
    }
    for p in written {
        msg.push_str(&format!("wrote {}\n", p.display()));
    }
    Ok(msg)
}

/// Refuses, before any point runs, a sweep whose check would sample more
/// than the check's budget at some point (its range is
/// `check_mesh_periods` pinion pitches, so it depends on the point's
/// pinion teeth). A point whose spec fails is left to fail on its own.
fn check_budget(
    document: &toml::Table,
    config: &config::SweepConfig,
    chosen: &[usize],
) -> Result<(), Error> {
    if !config.analyses.check {
        return Ok(());
    }
    for &p in chosen {
        let Ok(spec) = points::point_spec(document, config, &config.point_values(p)) else {
            continue;
        };
        let range = config.check_mesh_periods as f64 * std::f64::consts::TAU
            / spec.pair.teeth_pinion as f64;
        let step = config.check_step_deg.to_radians();
        if crate::kinematics::check::check_budget(range, step, points::CHECK_ROWS, true).is_err() {
            let positions = (range / step).floor() + 1.0;
            return Err(SpecError::OverBudget {
                driver: "sweep.check_step_deg, sweep.check_mesh_periods".into(),
                estimate: format!(
                    "point {} rolls {positions:.4e} positions ({} mesh periods in steps of {:e} deg) x {} rows",
                    p + 1,
                    config.check_mesh_periods,
                    config.check_step_deg,
                    points::CHECK_ROWS
                ),
                limit: format!(
                    "{:e} positions x rows per point",
                    crate::kinematics::check::MAX_SAMPLES
                ),
                advice: "take a coarser sweep.check_step_deg or fewer sweep.check_mesh_periods"
                    .into(),
            }
            .into());
        }
    }
    Ok(())
}

/// The FE mesh stiffness table the points' simulations use: with
/// `simulation.mesh_stiffness = "fe:PATH"` in the base file and a
/// simulation among the analyses (`simulate`, `multibody`), the table read
/// once, PATH relative to the parameter file `file`, as `bevelforge
/// simulate` reads it (`input::read_fe_stiffness`: a missing or
/// bad table is exit 2 naming key, value and path). Refused before any
/// point runs when a swept parameter changes the geometry
/// ([`config::keeps_geometry`]): the table is the base design's FE
/// solution and does not hold for another design. A sweep of
/// `simulation.mesh_stiffness` itself replaces the table at every point.
fn fe_table(
    base: &crate::spec::PairSpec,
    config: &config::SweepConfig,
    file: &Path,
    paths: crate::input::Paths,
) -> Result<Option<crate::spec::FeStiffnessTable>, Error> {
    let Some(crate::spec::MeshStiffness::Fe { path, .. }) = &base.simulation.mesh_stiffness else {
        return Ok(None);
    };
    let simulated = config.analyses.simulate || config.analyses.multibody;
    let swept = |key: &str| config.parameters.iter().any(|p| p.key == key);
    if !simulated || swept("simulation.mesh_stiffness") {
        return Ok(None);
    }
    if let Some(p) = config
        .parameters
        .iter()
        .find(|p| !config::keeps_geometry(&p.key))
    {
        return Err(SpecError::Inconsistent {
            keys: format!("simulation.mesh_stiffness, sweep.parameter.key = \"{}\"", p.key),
            message: format!(
                "\"fe:{path}\" is the FE mesh stiffness of the base design, and sweeping {} changes the teeth (or their blanks or material), so the table does not hold at the other points; sweep only simulation.*, load.*, output.* keys or load_torque with an FE table, or drop simulation.mesh_stiffness (ISO 6336-1 at every point), or run `bevelforge fe` and `simulate` per design",
                p.key
            ),
        }
        .into());
    }
    let spec = crate::input::read_fe_stiffness(base.clone(), file, paths)?;
    Ok(match spec.simulation.mesh_stiffness {
        Some(crate::spec::MeshStiffness::Fe { table, .. }) => table,
        _ => None,
    })
}

/// One point, a panic (a bug) recorded as its failure; `fe` the FE
/// stiffness table its simulations read ([`fe_table`]).
fn run_point(
    document: &toml::Table,
    config: &config::SweepConfig,
    position: usize,
    fe: Option<&crate::spec::FeStiffnessTable>,
) -> (PointLine, Vec<u8>) {
    let values = config.point_values(position);
    let point = position + 1;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let mut spec = points::point_spec(document, config, &values).map_err(Error::from)?;
        if let (Some(crate::spec::MeshStiffness::Fe { table, .. }), Some(fe)) =
            (&mut spec.simulation.mesh_stiffness, fe)
        {
            *table = Some(fe.clone());
        }
        points::evaluate(&spec, config)
    }))
    .unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        Err(Error::Spec(SpecError::Inconsistent {
            keys: "sweep".into(),
            message: format!("internal failure (a bug, please report it): {what}"),
        }))
    });
    let params: serde_json::Map<String, serde_json::Value> = config
        .parameters
        .iter()
        .zip(&values)
        .map(|(p, v)| (p.key.clone(), serde_json::json!(v)))
        .collect();
    let (line, mut json) = match outcome {
        Ok(e) => (
            PointLine {
                point,
                values: values.clone(),
                status: PointStatus::Ok,
                error: None,
                metrics: e.metrics,
            },
            e.json,
        ),
        Err(e) => {
            let message = e.to_string();
            (
                PointLine {
                    point,
                    values: values.clone(),
                    status: PointStatus::Error,
                    error: Some(message.clone()),
                    metrics: vec![],
                },
                serde_json::json!({ "error": message }),
            )
        }
    };
    json["point"] = serde_json::json!(point);
    json["parameters"] = serde_json::Value::Object(params);
    json["status"] = serde_json::to_value(line.status).expect("serialises");
    let mut text = serde_json::to_string_pretty(&json).expect("point results serialise");
    text.push('\n');
    (line, text.into_bytes())
}

/// `bevelforge sweep merge SUMMARY.json... --out DIR`: joins shard
/// summaries (every point once) and writes the final summary, surfaces,
/// plots and report into DIR (default: the first summary's folder).
pub fn merge(inputs: &[PathBuf], out: Option<&Path>) -> Result<String, Error> {
    let refuse = |m: String| Error::Batch(BatchError::Merge(m));
    let mut all: Vec<(PathBuf, SweepSummary)> = vec![];
    for path in inputs {
        let text = crate::input::read_text(path)?;
        let s: SweepSummary = serde_json::from_str(&text).map_err(|e| {
            refuse(format!(
                "{}: not a sweep summary (summary.shard-I-of-N.json): {e}",
                path.display()
            ))
        })?;
        all.push((path.clone(), s));
    }
    let Some((first_path, first)) = all.first() else {
        return Err(refuse("give at least one summary to merge".into()));
    };
    for (path, s) in &all[1..] {
        if s.file_sha256 != first.file_sha256
            || s.bevelforge != first.bevelforge
            || s.config != first.config
        {
            return Err(refuse(format!(
                "{} and {} do not belong together (different parameter file, [sweep] or bevelforge version)",
                first_path.display(),
                path.display()
            )));
        }
    }
    let total = first.config.point_count();
    let mut by_point = std::collections::BTreeMap::new();
    for (path, s) in &all {
        for line in &s.points {
            if line.point == 0 || line.point > total {
                return Err(refuse(format!(
                    "{}: point {} is outside 1 to {total}",
                    path.display(),
                    line.point
                )));
            }
            if by_point.insert(line.point, line.clone()).is_some() {
                return Err(refuse(format!(
                    "point {} is in two summaries; give each shard's summary once",
                    line.point
                )));
            }
        }
    }
    let missing: Vec<String> = (1..=total)
        .filter(|p| !by_point.contains_key(p))
        .map(|p| p.to_string())
        .collect();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().take(10).map(String::as_str).collect();
        return Err(refuse(format!(
            "{} of the {total} points are in no summary: {}{} (give every shard's summary)",
            missing.len(),
            shown.join(", "),
            if missing.len() > 10 { ", ..." } else { "" }
        )));
    }
    let merged = SweepSummary::rebuilt(first, by_point.into_values().collect());
    let dir = out.map(Path::to_path_buf).unwrap_or_else(|| {
        first_path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf()
    });
    let mut msg = format!(
        "merged {} summaries: {total} points, {} ok, {} failed\n",
        all.len(),
        merged.counts.ok,
        merged.counts.error
    );
    let (finals, warnings) = output::final_files(&merged);
    for w in &warnings {
        msg.push_str(&format!("warning: {w}\n"));
    }
    for (name, bytes) in finals {
        let path = dir.join(&name);
        crate::export::write_atomic(&path, &bytes).map_err(io(&path))?;
        msg.push_str(&format!("wrote {}\n", path.display()));
    }
    Ok(msg)
}
