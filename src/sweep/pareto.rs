//! Pareto front and weighted optimum of the sweep's metrics.

use super::config::Goal;

/// The indices of the non-dominated rows of `values` (each row one point's
/// metrics, `goals` their directions), in input order. A point dominates
/// another if it is at least as good in every metric and better in one;
/// points with equal metrics do not dominate each other (both stay).
pub fn front(values: &[Vec<f64>], goals: &[Goal]) -> Vec<usize> {
    let better_eq = |a: f64, b: f64, g: Goal| match g {
        Goal::Min => a <= b,
        Goal::Max => a >= b,
    };
    let dominates = |a: &[f64], b: &[f64]| {
        let all = a
            .iter()
            .zip(b)
            .zip(goals)
            .all(|((x, y), g)| better_eq(*x, *y, *g));
        let one = a
            .iter()
            .zip(b)
            .zip(goals)
            .any(|((x, y), g)| better_eq(*x, *y, *g) && x != y);
        all && one
    };
    (0..values.len())
        .filter(|&i| !values.iter().any(|other| dominates(other, &values[i])))
        .collect()
}

/// Min-max normalisation of each objective over the grid: n = (v - lo) /
/// (hi - lo) (0 when hi - lo is at rounding level, below 1e-12 (1 + |v|max)),
/// clamped to [0, 1] (a surface's prediction beyond the grid's range counts
/// as its end), turned to 1 - n for a maximised metric, and
/// the weighted mean sum w n / sum w: 0 is best in every objective at once.
#[derive(Debug, Clone)]
pub struct Scorer {
    /// Per objective: lo, hi, goal, weight.
    pub terms: Vec<([f64; 2], Goal, f64)>,
}

impl Scorer {
    /// Normalisation from the rows `values` (one per point, one column per objective).
    pub fn new(values: &[Vec<f64>], goals: &[Goal], weights: &[f64]) -> Scorer {
        let terms = (0..goals.len())
            .map(|k| {
                let lo = values.iter().map(|r| r[k]).fold(f64::INFINITY, f64::min);
                let hi = values
                    .iter()
                    .map(|r| r[k])
                    .fold(f64::NEG_INFINITY, f64::max);
                ([lo, hi], goals[k], weights[k])
            })
            .collect();
        Scorer { terms }
    }

    /// The score of one point's objective values (lower is better).
    pub fn score(&self, v: &[f64]) -> f64 {
        let mut total = 0.0;
        let mut weights = 0.0;
        for (x, ([lo, hi], goal, w)) in v.iter().zip(&self.terms) {
            if *w == 0.0 {
                // Left out of the optimum: its value (maybe NaN) is not scored.
                continue;
            }
            // A spread at rounding level (e.g. the TE of error-free flanks,
            // ~1e-13 deg) is no information: the metric counts as constant.
            let spread = hi - lo;
            // A surface's prediction may leave the grid's range: it counts
            // as the range's end, so every score stays on [0, 1].
            let n = if spread > 1e-12 * (1.0 + hi.abs().max(lo.abs())) {
                ((x - lo) / spread).clamp(0.0, 1.0)
            } else {
                0.0
            };
            total += w * if *goal == Goal::Min { n } else { 1.0 - n };
            weights += w;
        }
        if weights > 0.0 {
            total / weights
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_front_of_a_hand_made_set() {
        // Minimise both: (1,5) (2,3) (4,1) are the front; (3,4) is
        // dominated by (2,3), (5,5) by all, (2,3) twice stays twice.
        let pts = vec![
            vec![1.0, 5.0],
            vec![3.0, 4.0],
            vec![2.0, 3.0],
            vec![5.0, 5.0],
            vec![4.0, 1.0],
            vec![2.0, 3.0],
            vec![4.0, 2.0],
        ];
        assert_eq!(front(&pts, &[Goal::Min, Goal::Min]), vec![0, 2, 4, 5]);
        // Minimise the first, maximise the second: (1,5) dominates all but
        // (5,5)? no: (5,5) is worse in the first, equal in the second.
        assert_eq!(front(&pts, &[Goal::Min, Goal::Max]), vec![0]);
        assert_eq!(front(&pts, &[Goal::Max, Goal::Max]), vec![3]);
    }

    #[test]
    fn the_score_weights_normalised_objectives() {
        let rows = vec![vec![0.0, 10.0], vec![1.0, 20.0]];
        let s = Scorer::new(&rows, &[Goal::Min, Goal::Max], &[1.0, 3.0]);
        assert_eq!(s.score(&rows[0]), 0.75);
        assert_eq!(s.score(&rows[1]), 0.25);
    }
}
