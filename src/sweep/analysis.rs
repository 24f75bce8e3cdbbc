//! What a finished sweep says: a response surface per metric, the weighted
//! optimum over the grid and over the fitted surfaces (a fine grid search
//! on them), and the Pareto front of the chosen metrics.

use super::config::{Goal, Metric, SweepConfig};
use super::fit::{fit, term_name, Fit};
use super::pareto::{front, Scorer};
use super::points::{PointLine, PointStatus};
use serde::{Deserialize, Serialize};

/// The surface of one metric, or why there is none.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Surface {
    /// The metric.
    pub metric: Metric,
    /// Its unit.
    pub unit: String,
    /// The term names on the original variables (x1 = first parameter ...).
    pub terms: Vec<String>,
    /// The fit.
    pub fit: Option<Fit>,
    /// Why no fit.
    pub error: Option<String>,
}

/// A point of the optimum search.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Optimum {
    /// The grid point number (grid search only).
    pub point: Option<usize>,
    /// The parameter values, file units.
    pub values: Vec<f64>,
    /// The objectives' values there (measured on the grid, predicted on the surface).
    pub objectives: Vec<f64>,
    /// The weighted normalised score (0 best).
    pub score: f64,
}

/// Everything `surfaces.json` holds.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Analysis {
    /// The parameters (x1, x2, x3).
    pub variables: Vec<String>,
    /// One per metric.
    pub surfaces: Vec<Surface>,
    /// The objectives' metrics, goals and weights.
    pub objectives: Vec<(Metric, Goal, f64)>,
    /// Objectives left out of the weighted optimum (weight 0 in its score),
    /// each with why: its fit does not predict (predicted R^2 below
    /// [`MIN_PREDICTED_R2`]) or its range over the grid is below the
    /// metric's resolution. Empty in summaries written before it existed.
    #[serde(default)]
    pub left_out: Vec<(Metric, String)>,
    /// Best grid point.
    pub grid_optimum: Option<Optimum>,
    /// Best point of the fitted surfaces (fine grid over the parameter box).
    pub surface_optimum: Option<Optimum>,
    /// Points per axis of the fine grid.
    pub surface_grid: usize,
    /// The Pareto metrics and their goals.
    pub pareto_metrics: Vec<(Metric, Goal)>,
    /// The non-dominated points (point numbers).
    pub pareto_front: Vec<usize>,
}

fn column(config: &SweepConfig, m: Metric) -> usize {
    config
        .metrics
        .iter()
        .position(|x| *x == m)
        .expect("metric validated")
}

/// Points whose every metric in `cols` is finite: (line, values).
fn complete<'a>(lines: &'a [PointLine], cols: &[usize]) -> Vec<(&'a PointLine, Vec<f64>)> {
    lines
        .iter()
        .filter(|l| l.status == PointStatus::Ok)
        .filter_map(|l| {
            let v: Option<Vec<f64>> = cols
                .iter()
                .map(|&c| {
                    l.metrics
                        .get(c)
                        .copied()
                        .flatten()
                        .filter(|x| x.is_finite())
                })
                .collect();
            v.map(|v| (l, v))
        })
        .collect()
}

/// An objective whose fit's predicted R^2 (leave-one-out) is below this
/// is left out of the optimum: its surface predicts new points worse than
/// half as well as their mean would, so optimising it chases noise.
pub const MIN_PREDICTED_R2: f64 = 0.5;

/// Why objective `metric` should not steer the optimum, if it should not:
/// its range over the points `values` below its resolution, or its fit's
/// predicted R^2 below [`MIN_PREDICTED_R2`] (or none computable).
fn leave_out(metric: Metric, values: &[f64], fit: Option<&Fit>) -> Option<String> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let unit = metric.unit();
    if values.is_empty() || hi - lo < metric.resolution() {
        return Some(format!(
            "{}: its range over the grid ({:.2e} {unit}) is below its resolution ({:.2e} {unit}), so it is constant as far as the sweep can tell",
            metric.name(),
            (hi - lo).max(0.0),
            metric.resolution()
        ));
    }
    match fit.and_then(|f| f.r_squared_prediction) {
        Some(q) if q >= MIN_PREDICTED_R2 => None,
        Some(q) => Some(format!(
            "{}: its surface's predicted R^2 is {} (below {MIN_PREDICTED_R2}), so it predicts new points no better than noise",
            metric.name(),
            crate::numfmt::RATIO.show(q)
        )),
        None => Some(format!(
            "{}: its surface has no predicted R^2 (no fit, or as many terms as points)",
            metric.name()
        )),
    }
}

/// Points per axis of the surface search: 1001, 101 or 31 for 1, 2, 3 variables.
pub fn fine_grid(vars: usize) -> usize {
    match vars {
        1 => 1001,
        2 => 101,
        _ => 31,
    }
}

/// Fits, optimum and front of the points `lines` (sorted by point).
pub fn analyse(config: &SweepConfig, lines: &[PointLine]) -> Analysis {
    let vars = config.parameters.len();
    let names: Vec<String> = (1..=vars).map(|k| format!("x{k}")).collect();
    let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let surfaces: Vec<Surface> = config
        .metrics
        .iter()
        .map(|&m| {
            let pts = complete(lines, &[column(config, m)]);
            let x: Vec<Vec<f64>> = pts.iter().map(|(l, _)| l.values.clone()).collect();
            let y: Vec<f64> = pts.iter().map(|(_, v)| v[0]).collect();
            let terms = super::fit::exponents(vars, config.degree)
                .iter()
                .map(|e| term_name(e, &name_refs))
                .collect();
            let (fit, error) = match fit(&x, &y, config.degree) {
                Ok(f) => (Some(f), None),
                Err(e) => (None, Some(e)),
            };
            Surface {
                metric: m,
                unit: m.unit().into(),
                terms,
                fit,
                error,
            }
        })
        .collect();

    let obj_cols: Vec<usize> = config
        .objectives
        .iter()
        .map(|o| column(config, o.metric))
        .collect();
    let goals: Vec<Goal> = config.objectives.iter().map(|o| o.goal).collect();
    let done = complete(lines, &obj_cols);
    let fit_of = |m: Metric| {
        surfaces
            .iter()
            .find(|s| s.metric == m)
            .and_then(|s| s.fit.as_ref())
    };
    let mut left_out = vec![];
    let weights: Vec<f64> = config
        .objectives
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let values: Vec<f64> = done.iter().map(|(_, v)| v[k]).collect();
            match leave_out(o.metric, &values, fit_of(o.metric)) {
                Some(why) => {
                    left_out.push((o.metric, why));
                    0.0
                }
                None => o.weight,
            }
        })
        .collect();
    let (mut grid_optimum, mut surface_optimum) = (None, None);
    let n_fine = fine_grid(vars);
    if !done.is_empty() && weights.iter().any(|&w| w > 0.0) {
        let rows: Vec<Vec<f64>> = done.iter().map(|(_, v)| v.clone()).collect();
        let scorer = Scorer::new(&rows, &goals, &weights);
        let best = done
            .iter()
            .map(|(l, v)| (scorer.score(v), l, v))
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.point.cmp(&b.1.point)));
        grid_optimum = best.map(|(s, l, v)| Optimum {
            point: Some(l.point),
            values: l.values.clone(),
            objectives: v.clone(),
            score: s,
        });
        // A left-out objective (weight 0) needs no surface: it is not scored.
        let fits: Option<Vec<Option<&Fit>>> = config
            .objectives
            .iter()
            .zip(&weights)
            .map(|(o, &w)| match fit_of(o.metric) {
                Some(f) => Some(Some(f)),
                None if w == 0.0 => Some(None),
                None => None,
            })
            .collect();
        if let Some(fits) = fits {
            let ranges: Vec<[f64; 2]> = config.parameters.iter().map(|p| p.range()).collect();
            let total = n_fine.pow(vars as u32);
            let mut best: Option<Optimum> = None;
            for k in 0..total {
                let mut rest = k;
                let mut x = vec![0.0; vars];
                for d in (0..vars).rev() {
                    let i = rest % n_fine;
                    rest /= n_fine;
                    x[d] = ranges[d][0]
                        + (ranges[d][1] - ranges[d][0]) * i as f64 / (n_fine - 1) as f64;
                }
                let v: Vec<f64> = fits
                    .iter()
                    .map(|f| f.map_or(f64::NAN, |f| f.predict(&x)))
                    .collect();
                let s = scorer.score(&v);
                if best.as_ref().is_none_or(|b| s < b.score) {
                    best = Some(Optimum {
                        point: None,
                        values: x,
                        objectives: v,
                        score: s,
                    });
                }
            }
            surface_optimum = best;
        }
    }

    let p_cols: Vec<usize> = config.pareto.iter().map(|m| column(config, *m)).collect();
    let p_goals: Vec<Goal> = config.pareto.iter().map(|m| config.goal(*m)).collect();
    let pts = complete(lines, &p_cols);
    let rows: Vec<Vec<f64>> = pts.iter().map(|(_, v)| v.clone()).collect();
    let pareto_front = front(&rows, &p_goals)
        .into_iter()
        .map(|i| pts[i].0.point)
        .collect();
    Analysis {
        variables: config.parameters.iter().map(|p| p.key.clone()).collect(),
        surfaces,
        objectives: config
            .objectives
            .iter()
            .map(|o| (o.metric, o.goal, o.weight))
            .collect(),
        left_out,
        grid_optimum,
        surface_optimum,
        surface_grid: n_fine,
        pareto_metrics: config
            .pareto
            .iter()
            .map(|m| (*m, config.goal(*m)))
            .collect(),
        pareto_front,
    }
}
