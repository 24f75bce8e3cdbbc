//! The files of a sweep: `summary.json` and `summary.csv` (every point with
//! its metrics or error), `surfaces.json` (fits, optimum, front), the SVG
//! plots and `report.md`. No clock time anywhere: the same input gives the
//! same bytes.

use super::analysis::{analyse, Analysis};
use super::config::{Metric, SweepConfig};
use super::points::{PointLine, PointStatus};
use crate::batch::Shard;
use crate::drawing::chart::Bound;
use serde::{Deserialize, Serialize};
use std::fmt::Write;
use std::path::Path;

/// Point counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct PointCounts {
    /// Points that ran.
    pub ok: usize,
    /// Points that failed.
    pub error: usize,
}

/// `summary.json` (and a shard's `summary.shard-I-of-N.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepSummary {
    /// bevelforge version.
    pub bevelforge: String,
    /// The parameter file as given.
    pub file: String,
    /// SHA-256 of the file's bytes.
    pub file_sha256: String,
    /// The pair's name.
    pub name: String,
    /// The `[sweep]` section as read.
    pub config: SweepConfig,
    /// Metric names and units, the order of every point's `metrics`.
    pub metrics: Vec<[String; 2]>,
    /// The shard run, if any.
    pub shard: Option<Shard>,
    /// Counts.
    pub counts: PointCounts,
    /// The points run, by number.
    pub points: Vec<PointLine>,
}

fn counts(points: &[PointLine]) -> PointCounts {
    let error = points
        .iter()
        .filter(|p| p.status == PointStatus::Error)
        .count();
    PointCounts {
        ok: points.len() - error,
        error,
    }
}

impl SweepSummary {
    /// The summary of a run.
    pub fn new(
        file: &Path,
        text: &str,
        name: &str,
        config: &SweepConfig,
        shard: Option<Shard>,
        mut points: Vec<PointLine>,
    ) -> Self {
        points.sort_by_key(|p| p.point);
        SweepSummary {
            bevelforge: env!("CARGO_PKG_VERSION").into(),
            file: file.display().to_string(),
            file_sha256: crate::input::sha256_hex(text.as_bytes()),
            name: name.into(),
            config: config.clone(),
            metrics: config
                .metrics
                .iter()
                .map(|m| [m.name().to_string(), m.unit().to_string()])
                .collect(),
            shard,
            counts: counts(&points),
            points,
        }
    }

    /// A merged summary: `first`'s header, all points, no shard.
    pub fn rebuilt(first: &SweepSummary, points: Vec<PointLine>) -> Self {
        SweepSummary {
            shard: None,
            counts: counts(&points),
            points,
            ..first.clone()
        }
    }

    /// Pretty JSON with a final newline.
    pub fn json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("summaries serialise");
        s.push('\n');
        s
    }

    /// One CSV line per point: point, parameters, status, metrics, error.
    pub fn csv(&self) -> String {
        let mut w = csv::Writer::from_writer(vec![]);
        let mut head = vec!["point".to_string()];
        head.extend(self.config.parameters.iter().map(|p| p.key.clone()));
        head.push("status".into());
        head.extend(
            self.config
                .metrics
                .iter()
                .map(|m| format!("{}_{}", m.name(), super::points::unit_suffix(*m))),
        );
        head.push("error".into());
        let _ = w.write_record(&head);
        for p in &self.points {
            let mut row = vec![p.point.to_string()];
            row.extend(p.values.iter().map(|v| v.to_string()));
            row.push(
                if p.status == PointStatus::Ok {
                    "ok"
                } else {
                    "error"
                }
                .into(),
            );
            row.extend((0..self.config.metrics.len()).map(|k| {
                p.metrics
                    .get(k)
                    .copied()
                    .flatten()
                    .map_or(String::new(), |v| v.to_string())
            }));
            row.push(p.error.clone().unwrap_or_default());
            // Text cells (the error) neutralised against spreadsheet formulas.
            let _ = w.write_record(
                row.iter()
                    .map(|c| crate::export::table::neutralise(c).into_owned()),
            );
        }
        String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
    }
}

fn g(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e6) {
        format!("{v:.6e}")
    } else {
        format!("{v:.6}")
    }
}

/// summary.json/csv, surfaces.json, the plots and report.md of a complete sweep.
/// The files of a finished sweep, and its warnings (an objective left out
/// of the optimum, naming it and why).
pub fn final_files(s: &SweepSummary) -> (Vec<(String, Vec<u8>)>, Vec<String>) {
    let a = analyse(&s.config, &s.points);
    let warnings = a
        .left_out
        .iter()
        .map(|(_, why)| format!("objective left out of the weighted optimum: {why}"))
        .collect();
    let mut files = vec![
        ("summary.json".to_string(), s.json().into_bytes()),
        ("summary.csv".to_string(), s.csv().into_bytes()),
    ];
    let mut surfaces = serde_json::to_string_pretty(&a).expect("analyses serialise");
    surfaces.push('\n');
    files.push(("surfaces.json".into(), surfaces.into_bytes()));
    let plots = plots(s, &a);
    let report = report(s, &a, &plots);
    files.extend(plots);
    files.push(("report.md".into(), report.into_bytes()));
    (files, warnings)
}

fn label(s: &SweepSummary, k: usize) -> String {
    let key = &s.config.parameters[k].key;
    let unit = match key.as_str() {
        "pitch_diameter_pinion" => " (mm)",
        "face_width_fraction" => " (b / Re)",
        "load_torque" => " (N*m)",
        "shaft_angle_supplement" => " (deg, 180 - shaft angle)",
        k if k.ends_with("angle") => " (deg)",
        _ => "",
    };
    format!("{key}{unit}")
}

/// Whether a metric's plot axis may go below zero: only the mean gear
/// speed has a sign; the others are magnitudes, ratios, times or masses.
fn bound(m: Metric) -> Bound {
    match m {
        Metric::MeanGearSpeed => Bound::Free,
        _ => Bound::NonNegative,
    }
}

fn plots(s: &SweepSummary, a: &Analysis) -> Vec<(String, Vec<u8>)> {
    let c = &s.config;
    let mut out = vec![];
    let vars = c.parameters.len();
    let column = |m: Metric| c.metrics.iter().position(|x| *x == m).unwrap_or(0);
    for (k, &m) in c.metrics.iter().enumerate() {
        let unit = format!("{} ({})", m.name(), m.unit());
        let fit = a.surfaces[k].fit.as_ref();
        if vars == 1 {
            let pts: Vec<[f64; 2]> = s
                .points
                .iter()
                .filter_map(|p| {
                    p.metrics
                        .get(k)
                        .copied()
                        .flatten()
                        .map(|v| [p.values[0], v])
                })
                .collect();
            let r = c.parameters[0].range();
            let curve: Vec<[f64; 2]> = fit.map_or(vec![], |f| {
                (0..=200)
                    .map(|i| {
                        let x = r[0] + (r[1] - r[0]) * i as f64 / 200.0;
                        [x, f.predict(&[x])]
                    })
                    .collect()
            });
            out.push((
                format!("{}.svg", m.name()),
                super::plot::line(
                    &format!("{}: {}", s.name, m.name()),
                    [&label(s, 0), &unit],
                    &pts,
                    &curve,
                    bound(m),
                    m.resolution(),
                    m.unit(),
                )
                .into_bytes(),
            ));
            continue;
        }
        // Two or three parameters: the first two, the third at its middle grid value.
        let (xs, ys) = (&c.parameters[0].values, &c.parameters[1].values);
        let third = (vars == 3).then(|| c.parameters[2].values[c.parameters[2].values.len() / 2]);
        let at = |i: usize, j: usize| -> Option<f64> {
            s.points
                .iter()
                .find(|p| {
                    p.values[0] == xs[i]
                        && p.values[1] == ys[j]
                        && third.is_none_or(|t| p.values[2] == t)
                })
                .and_then(|p| p.metrics.get(k).copied().flatten())
        };
        let z: Vec<Vec<Option<f64>>> = (0..xs.len())
            .map(|i| (0..ys.len()).map(|j| at(i, j)).collect())
            .collect();
        let slice = third.map_or(String::new(), |t| {
            format!(", {} = {t}", c.parameters[2].key)
        });
        let labels = [label(s, 0), label(s, 1)];
        out.push((
            format!("map_{}.svg", m.name()),
            super::plot::heatmap(
                &format!("{}: {} at the grid points{slice}", s.name, m.name()),
                [&labels[0], &labels[1], &unit],
                xs,
                ys,
                &z,
                &[],
                m.resolution(),
                m.unit(),
            )
            .into_bytes(),
        ));
        if let Some(f) = fit {
            let n = 41;
            let (rx, ry) = (c.parameters[0].range(), c.parameters[1].range());
            let fx: Vec<f64> = (0..n)
                .map(|i| rx[0] + (rx[1] - rx[0]) * i as f64 / (n - 1) as f64)
                .collect();
            let fy: Vec<f64> = (0..n)
                .map(|i| ry[0] + (ry[1] - ry[0]) * i as f64 / (n - 1) as f64)
                .collect();
            let z: Vec<Vec<Option<f64>>> = fx
                .iter()
                .map(|x| {
                    fy.iter()
                        .map(|y| {
                            let mut p = vec![*x, *y];
                            p.extend(third);
                            Some(f.predict(&p))
                        })
                        .collect()
                })
                .collect();
            let marks: Vec<[f64; 2]> = a
                .surface_optimum
                .iter()
                .map(|o| [o.values[0], o.values[1]])
                .collect();
            out.push((
                format!("surface_{}.svg", m.name()),
                super::plot::heatmap(
                    &format!(
                        "{}: fitted {} (degree {}, R^2 {:.4}){slice}",
                        s.name,
                        m.name(),
                        c.degree,
                        f.r_squared
                    ),
                    [&labels[0], &labels[1], &unit],
                    &fx,
                    &fy,
                    &z,
                    &marks,
                    m.resolution(),
                    m.unit(),
                )
                .into_bytes(),
            ));
        }
    }
    if c.pareto.len() >= 2 {
        let (m0, m1) = (c.pareto[0], c.pareto[1]);
        let (k0, k1) = (column(m0), column(m1));
        let pt = |p: &PointLine| {
            Some([
                p.metrics.get(k0).copied().flatten()?,
                p.metrics.get(k1).copied().flatten()?,
            ])
        };
        let all: Vec<[f64; 2]> = s.points.iter().filter_map(pt).collect();
        let front: Vec<[f64; 2]> = s
            .points
            .iter()
            .filter(|p| a.pareto_front.contains(&p.point))
            .filter_map(pt)
            .collect();
        let l0 = format!("{} ({}, {})", m0.name(), m0.unit(), c.goal(m0).name());
        let l1 = format!("{} ({}, {})", m1.name(), m1.unit(), c.goal(m1).name());
        out.push((
            "pareto.svg".into(),
            super::plot::pareto(
                &format!("{}: Pareto front", s.name),
                [&l0, &l1],
                &all,
                &front,
                // A front compares points with each other: both axes span
                // the data, not zero to the data.
                [Bound::Free, Bound::Free],
            )
            .into_bytes(),
        ));
    }
    out
}

fn report(s: &SweepSummary, a: &Analysis, plots: &[(String, Vec<u8>)]) -> String {
    let c = &s.config;
    let mut r = String::new();
    let _ = writeln!(r, "# Sweep of {}\n", s.name);
    let _ = writeln!(
        r,
        "File `{}` (SHA-256 {}), bevelforge {}.\n",
        s.file, s.file_sha256, s.bevelforge
    );
    let _ = writeln!(r, "| parameter | values |\n|---|---|");
    for (k, p) in c.parameters.iter().enumerate() {
        let v: Vec<String> = p.values.iter().map(|v| v.to_string()).collect();
        let _ = writeln!(r, "| x{} = {} | {} |", k + 1, label(s, k), v.join(", "));
    }
    let an = &c.analyses;
    let _ = writeln!(
        r,
        "\nAnalyses: check {} (over {} mesh periods at {} deg), stress {}, simulate {}, multibody {}. Points: {} ok, {} failed.\n",
        an.check, c.check_mesh_periods, c.check_step_deg, an.stress, an.simulate, an.multibody, s.counts.ok, s.counts.error
    );
    let _ = writeln!(r, "## Points\n");
    let mut head = vec!["point".to_string()];
    head.extend((1..=c.parameters.len()).map(|k| format!("x{k}")));
    head.extend(
        c.metrics
            .iter()
            .map(|m| format!("{} ({})", m.name(), m.unit())),
    );
    head.push("error".into());
    let _ = writeln!(
        r,
        "| {} |\n|{}",
        head.join(" | "),
        "---|".repeat(head.len())
    );
    for p in &s.points {
        let mut row = vec![p.point.to_string()];
        row.extend(p.values.iter().map(|v| v.to_string()));
        row.extend(
            (0..c.metrics.len()).map(|k| p.metrics.get(k).copied().flatten().map_or("-".into(), g)),
        );
        row.push(p.error.clone().unwrap_or_default().replace('|', "/"));
        let _ = writeln!(r, "| {} |", row.join(" | "));
    }
    let _ = writeln!(r, "\n## Response surfaces\n");
    let _ = writeln!(
        r,
        "Full polynomial of total degree {} fitted by least squares (SVD) on the variables scaled to [-1, 1], s = (x - c) / h; coefficients below on the **original** variables (x in the file's units) and on the scaled ones. LOO: leave-one-out (PRESS) RMS error.\n",
        c.degree
    );
    let _ = writeln!(r, "| metric | points | R^2 | RMS residual | LOO RMS | predicted R^2 |\n|---|---|---|---|---|---|");
    for sf in &a.surfaces {
        match &sf.fit {
            Some(f) => {
                let _ = writeln!(
                    r,
                    "| {} ({}) | {} | {:.6} | {} | {} | {} |",
                    sf.metric.name(),
                    sf.unit,
                    f.n,
                    f.r_squared,
                    g(f.rms_residual),
                    f.loo_rms.map_or("-".into(), g),
                    f.r_squared_prediction
                        .map_or("-".into(), |v| format!("{v:.6}"))
                );
            }
            None => {
                let _ = writeln!(
                    r,
                    "| {} ({}) | - | - | - | - | no fit: {} |",
                    sf.metric.name(),
                    sf.unit,
                    sf.error.as_deref().unwrap_or("")
                );
            }
        }
    }
    for sf in &a.surfaces {
        let Some(f) = &sf.fit else { continue };
        let _ = writeln!(r, "\n### {} ({})\n\n| term | coefficient (original x) | coefficient (scaled s) |\n|---|---|---|", sf.metric.name(), sf.unit);
        for ((t, o), sc) in sf.terms.iter().zip(&f.original).zip(&f.scaled) {
            let _ = writeln!(r, "| {t} | {} | {} |", g(*o), g(*sc));
        }
        let cs: Vec<String> = f
            .centre
            .iter()
            .zip(&f.half_width)
            .enumerate()
            .map(|(k, (c, h))| format!("s{} = (x{} - {}) / {}", k + 1, k + 1, g(*c), g(*h)))
            .collect();
        let _ = writeln!(r, "\nScaling: {}.", cs.join(", "));
    }
    let _ = writeln!(r, "\n## Optimum\n");
    let obj: Vec<String> = a
        .objectives
        .iter()
        .map(|(m, goal, w)| format!("{} {} (weight {w})", goal.name(), m.name()))
        .collect();
    let _ = writeln!(r, "Objectives: {}. Score = sum w n / sum w over the objectives kept, with each metric normalised to [0, 1] over the grid's points (a surface's prediction beyond them counts as their end; n = 1 - n for a maximised one): 0 is best, 1 worst.\n", obj.join(", "));
    for (_, why) in &a.left_out {
        let _ = writeln!(r, "Left out of the optimum (weight 0): {why}.\n");
    }
    let _ = writeln!(
        r,
        "| search | point | parameters | objectives | score |\n|---|---|---|---|---|"
    );
    for (what, o) in [
        ("grid", &a.grid_optimum),
        (
            &*format!("fitted surfaces ({} per axis)", a.surface_grid),
            &a.surface_optimum,
        ),
    ] {
        match o {
            Some(o) => {
                let v: Vec<String> = o.values.iter().map(|v| g(*v)).collect();
                let m: Vec<String> = o.objectives.iter().map(|v| g(*v)).collect();
                let _ = writeln!(
                    r,
                    "| {what} | {} | {} | {} | {} |",
                    o.point.map_or("-".into(), |p| p.to_string()),
                    v.join(", "),
                    m.join(", "),
                    crate::numfmt::FRACTION.show(o.score)
                );
            }
            None => {
                let _ = writeln!(r, "| {what} | - | - | - | - |");
            }
        }
    }
    let pm: Vec<String> = a
        .pareto_metrics
        .iter()
        .map(|(m, goal)| format!("{} ({})", m.name(), goal.name()))
        .collect();
    let _ = writeln!(
        r,
        "\n## Pareto front\n\nMetrics: {}. Non-dominated points: {}.\n",
        pm.join(", "),
        a.pareto_front
            .iter()
            .map(|p| p.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(r, "## Plots\n");
    for (name, _) in plots {
        let _ = writeln!(r, "![{name}]({name})\n");
    }
    r
}
