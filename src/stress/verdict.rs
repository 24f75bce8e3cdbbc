//! The verdict of a rating: each check's safety factor against its
//! minimum, PASS or FAIL, the governing check (the smallest safety over
//! minimum) first, with where each minimum came from.

use serde::Serialize;

/// One check: a failure mode under one standard, on the member with the
/// smaller safety factor.
#[derive(Debug, Clone, Serialize)]
pub struct Check {
    /// What is checked ("pitting", "tooth root").
    pub mode: &'static str,
    /// The standard ("ISO 10300 method B1", "AGMA 2003").
    pub standard: &'static str,
    /// The member whose safety factor is the smaller ("pinion", "gear").
    pub member: &'static str,
    /// Its safety factor (unitless).
    pub safety: f64,
    /// The minimum it is held to (unitless).
    pub minimum: f64,
    /// Where the minimum came from: the file's key, or the key's default.
    pub minimum_source: String,
    /// Whether `safety >= minimum`.
    pub pass: bool,
}

/// Every check of the rating, governing first.
#[derive(Debug, Clone, Serialize)]
pub struct Verdict {
    /// True when every check passes.
    pub pass: bool,
    /// The checks, in rising order of safety / minimum (the governing one first).
    pub checks: Vec<Check>,
    /// Checks not made, with why (an AGMA factor neither computed nor given).
    pub not_rated: Vec<String>,
}

/// A check's inputs: mode, standard, the two members' safety factors
/// (None: not rated), the minimum and its source.
pub struct Input<'a> {
    /// What is checked.
    pub mode: &'static str,
    /// The standard.
    pub standard: &'static str,
    /// Pinion and gear safety factors (unitless).
    pub safety: [Option<f64>; 2],
    /// The minimum (unitless).
    pub minimum: f64,
    /// Where the minimum came from.
    pub minimum_source: &'a str,
}

/// The verdict of `inputs`: each check on its weaker member, sorted by
/// safety / minimum (ties keep the input order).
pub fn verdict(inputs: &[Input]) -> Verdict {
    let mut checks = vec![];
    let mut not_rated = vec![];
    for c in inputs {
        let rated: Vec<(usize, f64)> = c
            .safety
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.map(|s| (i, s)))
            .collect();
        let Some(&(i, safety)) = rated.iter().min_by(|a, b| a.1.total_cmp(&b.1)) else {
            not_rated.push(format!("{} {}", c.standard, c.mode));
            continue;
        };
        checks.push(Check {
            mode: c.mode,
            standard: c.standard,
            member: ["pinion", "gear"][i],
            safety,
            minimum: c.minimum,
            minimum_source: c.minimum_source.to_string(),
            pass: safety >= c.minimum,
        });
    }
    checks.sort_by(|a, b| (a.safety / a.minimum).total_cmp(&(b.safety / b.minimum)));
    Verdict {
        pass: checks.iter().all(|c| c.pass),
        checks,
        not_rated,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smallest_margin_governs_and_one_failure_fails() {
        let v = verdict(&[
            Input {
                mode: "pitting",
                standard: "A",
                safety: [Some(1.2), Some(1.1)],
                minimum: 1.0,
                minimum_source: "file",
            },
            Input {
                mode: "root",
                standard: "A",
                safety: [Some(1.2), Some(1.5)],
                minimum: 1.3,
                minimum_source: "default",
            },
            Input {
                mode: "pitting",
                standard: "B",
                safety: [None, None],
                minimum: 1.0,
                minimum_source: "file",
            },
        ]);
        // 1.2/1.3 = 0.923 < 1.1/1.0: the root check governs and fails.
        assert!(!v.pass);
        assert_eq!(v.checks[0].mode, "root");
        assert_eq!(v.checks[0].member, "pinion");
        assert!(!v.checks[0].pass);
        assert_eq!(v.checks[1].member, "gear");
        assert!(v.checks[1].pass);
        assert_eq!(v.not_rated, ["B pitting"]);
    }
}
