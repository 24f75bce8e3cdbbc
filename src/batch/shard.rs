//! `--shard i/n`: one machine's share of a table, so a big table can be split
//! across machines (a Slurm array, say) and the summaries merged afterwards.
//! `--shard auto` takes i and n from a cluster engine's environment: a Slurm
//! job array's `SLURM_ARRAY_TASK_*` variables or a Kubernetes Indexed Job's
//! `JOB_COMPLETION_INDEX` with the count in [`COUNT_VARIABLE`].

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Shard `index` of `count` (1-based): the rows whose 0-based position `p`
/// in the table has `p % count == index - 1`, i.e. every `count`-th row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// Which shard, 1 to `count`.
    pub index: usize,
    /// How many shards the table is split into (>= 1).
    pub count: usize,
}

impl Shard {
    /// Whether the row at 0-based table position `position` belongs to this shard.
    pub fn holds(&self, position: usize) -> bool {
        position % self.count == self.index - 1
    }

    /// The summary file stem: `batch-summary.shard-2-of-4`.
    pub fn summary_stem(&self) -> String {
        format!("batch-summary.shard-{}-of-{}", self.index, self.count)
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;

    /// Reads `I/N` with 1 <= I <= N.
    fn from_str(text: &str) -> Result<Self, String> {
        let bad = || format!("{text:?}: allowed I/N with 1 <= I <= N, e.g. 2/4");
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

/// The variable that gives `--shard auto` the shard count on Kubernetes,
/// whose Indexed Job sets only `JOB_COMPLETION_INDEX` (the manifest sets this
/// one to the Job's `completions`). Under Slurm it is optional and, when set,
/// must agree with the array's size.
pub const COUNT_VARIABLE: &str = "BEVELFORGE_SHARD_COUNT";

/// What `--shard` was given: `I/N`, or `auto` (read from the environment).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShardChoice {
    /// `--shard I/N`.
    Given(Shard),
    /// `--shard auto`.
    Auto,
}

impl FromStr for ShardChoice {
    type Err = String;

    /// Reads `auto` or `I/N` with 1 <= I <= N.
    fn from_str(text: &str) -> Result<Self, String> {
        if text.trim() == "auto" {
            return Ok(ShardChoice::Auto);
        }
        text.parse()
            .map(ShardChoice::Given)
            .map_err(|e| format!("{e}, or auto (from a Slurm array or a Kubernetes Indexed Job)"))
    }
}

impl ShardChoice {
    /// The shard, `auto` resolved by [`shard_from_env`] with `lookup`
    /// reading a variable (`std::env::var(name).ok()` in the binary).
    pub fn resolve(self, lookup: impl Fn(&str) -> Option<String>) -> Result<Shard, String> {
        match self {
            ShardChoice::Given(s) => Ok(s),
            ShardChoice::Auto => shard_from_env(lookup),
        }
    }
}

/// `--shard auto`: this task's shard from the cluster engine's variables.
///
/// - Slurm (`sbatch --array=MIN-MAX[:STEP]`, sbatch(1) "OUTPUT ENVIRONMENT
///   VARIABLES"): task `SLURM_ARRAY_TASK_ID` is shard
///   (ID - MIN) / STEP + 1 of `SLURM_ARRAY_TASK_COUNT`; MIN defaults to 0 and
///   STEP to 1, and the count may come from MIN and MAX instead,
///   (MAX - MIN) / STEP + 1. An array with gaps (`--array=1,3,7`) is refused:
///   its ids do not number the shards.
/// - Kubernetes (Indexed Job, `completionMode: Indexed`): the pod's
///   `JOB_COMPLETION_INDEX` (0-based) is shard index + 1 of
///   [`COUNT_VARIABLE`].
///
/// Every refusal names the variable and its value; nothing has run yet.
pub fn shard_from_env(lookup: impl Fn(&str) -> Option<String>) -> Result<Shard, String> {
    let get = |name: &str| lookup(name).filter(|v| !v.trim().is_empty());
    let number = |name: &str| -> Result<Option<usize>, String> {
        get(name)
            .map(|v| {
                v.trim()
                    .parse::<usize>()
                    .map_err(|_| format!("--shard auto: {name} = {v:?} is not a whole number >= 0"))
            })
            .transpose()
    };
    let given_count = number(COUNT_VARIABLE)?;
    if given_count == Some(0) {
        return Err(format!(
            "--shard auto: {COUNT_VARIABLE} = 0; allowed a shard count >= 1"
        ));
    }
    let slurm = number("SLURM_ARRAY_TASK_ID")?;
    let kubernetes = number("JOB_COMPLETION_INDEX")?;
    let shard = match (slurm, kubernetes) {
        (Some(_), Some(_)) => {
            return Err(
                "--shard auto: both SLURM_ARRAY_TASK_ID and JOB_COMPLETION_INDEX are set; \
                 unset the one that does not belong to this run, or give --shard I/N"
                    .into(),
            )
        }
        (None, None) => {
            return Err(format!(
                "--shard auto: neither SLURM_ARRAY_TASK_ID (a Slurm job array, sbatch --array) \
                 nor JOB_COMPLETION_INDEX (a Kubernetes Indexed Job, with {COUNT_VARIABLE}) is \
                 set; give --shard I/N outside a cluster array"
            ))
        }
        (Some(id), None) => slurm_shard(id, &number)?,
        (None, Some(index)) => {
            let count = given_count.ok_or_else(|| {
                format!(
                    "--shard auto: JOB_COMPLETION_INDEX = {index} is set but {COUNT_VARIABLE} is \
                     not; set it to the Job's completions (spec.completions)"
                )
            })?;
            if index >= count {
                return Err(format!(
                    "--shard auto: JOB_COMPLETION_INDEX = {index} is not below \
                     {COUNT_VARIABLE} = {count}; allowed 0 to {}",
                    count - 1
                ));
            }
            Shard {
                index: index + 1,
                count,
            }
        }
    };
    if slurm.is_some() {
        if let Some(count) = given_count.filter(|&c| c != shard.count) {
            return Err(format!(
                "--shard auto: {COUNT_VARIABLE} = {count} but the Slurm array has {} tasks; \
                 unset {COUNT_VARIABLE} or make them agree",
                shard.count
            ));
        }
    }
    Ok(shard)
}

/// Slurm's task `id` as a shard, from the array's MIN, MAX, STEP and COUNT.
fn slurm_shard(
    id: usize,
    number: &dyn Fn(&str) -> Result<Option<usize>, String>,
) -> Result<Shard, String> {
    let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
    let step = number("SLURM_ARRAY_TASK_STEP")?.unwrap_or(1);
    if step == 0 {
        return Err("--shard auto: SLURM_ARRAY_TASK_STEP = 0; allowed >= 1".into());
    }
    let max = number("SLURM_ARRAY_TASK_MAX")?;
    let count = number("SLURM_ARRAY_TASK_COUNT")?;
    if let Some(max) = max.filter(|&m| m < min) {
        return Err(format!(
            "--shard auto: SLURM_ARRAY_TASK_MAX = {max} is below SLURM_ARRAY_TASK_MIN = {min}"
        ));
    }
    // The ids MIN, MIN + STEP, ..., MAX, if MAX is known.
    let span = max.map(|m| (m - min) / step + 1);
    let count = match (count, span) {
        (Some(c), Some(s)) if c != s => {
            return Err(format!(
                "--shard auto: SLURM_ARRAY_TASK_COUNT = {c} but SLURM_ARRAY_TASK_MIN..MAX \
                 ({min} to {}, step {step}) holds {s} ids: the array has gaps \
                 (--array=1,3,7); give it as a range, e.g. --array=0-{}",
                max.unwrap_or(0),
                c - 1
            ))
        }
        (Some(c), _) | (None, Some(c)) => c,
        (None, None) => {
            return Err(format!(
                "--shard auto: SLURM_ARRAY_TASK_ID = {id} is set but neither \
                 SLURM_ARRAY_TASK_COUNT nor SLURM_ARRAY_TASK_MAX is; run inside sbatch --array"
            ))
        }
    };
    if count == 0 {
        return Err("--shard auto: SLURM_ARRAY_TASK_COUNT = 0; allowed >= 1".into());
    }
    let offset = id
        .checked_sub(min)
        .filter(|o| o % step == 0 && o / step < count);
    let Some(offset) = offset else {
        return Err(format!(
            "--shard auto: SLURM_ARRAY_TASK_ID = {id} is not one of the array's ids \
             ({min}, {}, ... {count} of them, SLURM_ARRAY_TASK_MIN = {min}, step {step})",
            min + step
        ));
    };
    Ok(Shard {
        index: offset / step + 1,
        count,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_rows_round_robin() {
        let shards: Vec<Shard> = (1..=3).map(|i| Shard { index: i, count: 3 }).collect();
        for position in 0..10 {
            let owners = shards.iter().filter(|s| s.holds(position)).count();
            assert_eq!(owners, 1, "position {position}");
        }
        assert!(shards[0].holds(0) && shards[0].holds(3));
        assert!(shards[1].holds(1) && shards[2].holds(5));
    }

    #[test]
    fn shard_text_is_checked() {
        assert_eq!("2/4".parse::<Shard>(), Ok(Shard { index: 2, count: 4 }));
        for bad in ["0/4", "5/4", "2", "a/b", "1/0", ""] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }

    /// Variables (NAME, VALUE), and the words their refusal must hold.
    type Refusal = (
        &'static [(&'static str, &'static str)],
        &'static [&'static str],
    );

    /// `--shard auto` under `vars` (NAME=VALUE), as the cluster would set them.
    fn auto(vars: &[(&str, &str)]) -> Result<Shard, String> {
        let map: std::collections::HashMap<String, String> = vars
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        ShardChoice::Auto.resolve(|name| map.get(name).cloned())
    }

    fn shard(index: usize, count: usize) -> Result<Shard, String> {
        Ok(Shard { index, count })
    }

    #[test]
    fn auto_reads_a_slurm_array() {
        // `sbatch --array=0-3`, task 2: Slurm sets ID, COUNT, MIN, MAX, STEP.
        let full = |id: &str| {
            auto(&[
                ("SLURM_ARRAY_TASK_ID", id),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
                ("SLURM_ARRAY_TASK_MIN", "0"),
                ("SLURM_ARRAY_TASK_MAX", "3"),
                ("SLURM_ARRAY_TASK_STEP", "1"),
            ])
        };
        assert_eq!(full("0"), shard(1, 4));
        assert_eq!(full("2"), shard(3, 4));
        assert_eq!(full("3"), shard(4, 4));
        // ID and COUNT alone: a 0-based array.
        let bare = [
            ("SLURM_ARRAY_TASK_ID", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ];
        assert_eq!(auto(&bare), shard(2, 3));
        // `--array=1-4`, known by MIN and MAX only: task 1 is the first shard.
        let one_based = [
            ("SLURM_ARRAY_TASK_ID", "1"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_MAX", "4"),
        ];
        assert_eq!(auto(&one_based), shard(1, 4));
        // `--array=0-15:4`: ids 0, 4, 8, 12; id 8 is the third of four.
        let stepped = [
            ("SLURM_ARRAY_TASK_ID", "8"),
            ("SLURM_ARRAY_TASK_MIN", "0"),
            ("SLURM_ARRAY_TASK_MAX", "12"),
            ("SLURM_ARRAY_TASK_STEP", "4"),
        ];
        assert_eq!(auto(&stepped), shard(3, 4));
        // A count variable that agrees is accepted.
        let agreed = [
            ("SLURM_ARRAY_TASK_ID", "0"),
            ("SLURM_ARRAY_TASK_COUNT", "2"),
            (COUNT_VARIABLE, "2"),
        ];
        assert_eq!(auto(&agreed), shard(1, 2));
    }

    #[test]
    fn auto_reads_a_kubernetes_indexed_job() {
        let job = |index: &str| auto(&[("JOB_COMPLETION_INDEX", index), (COUNT_VARIABLE, "4")]);
        assert_eq!(job("0"), shard(1, 4));
        assert_eq!(job("3"), shard(4, 4));
        // `--shard I/N` is taken as given, whatever the environment holds.
        let given = ShardChoice::Given(Shard { index: 2, count: 5 });
        assert_eq!(given.resolve(|_| Some("7".into())), shard(2, 5));
    }

    #[test]
    fn auto_refuses_inconsistent_variables_by_name() {
        // Each case: the variables, and the words the refusal must hold.
        let cases: &[Refusal] = &[
            (
                &[],
                &["SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX", "--shard I/N"],
            ),
            (
                &[("JOB_COMPLETION_INDEX", "1")],
                &["JOB_COMPLETION_INDEX = 1", COUNT_VARIABLE],
            ),
            (
                &[("JOB_COMPLETION_INDEX", "4"), (COUNT_VARIABLE, "4")],
                &["JOB_COMPLETION_INDEX = 4", "0 to 3"],
            ),
            (
                &[("JOB_COMPLETION_INDEX", "x"), (COUNT_VARIABLE, "4")],
                &["JOB_COMPLETION_INDEX = \"x\"", "whole number"],
            ),
            (
                &[("JOB_COMPLETION_INDEX", "0"), (COUNT_VARIABLE, "0")],
                &[COUNT_VARIABLE, ">= 1"],
            ),
            (
                &[("JOB_COMPLETION_INDEX", "0"), ("SLURM_ARRAY_TASK_ID", "0")],
                &["both", "SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"],
            ),
            (
                &[("SLURM_ARRAY_TASK_ID", "2")],
                &[
                    "SLURM_ARRAY_TASK_ID = 2",
                    "SLURM_ARRAY_TASK_COUNT",
                    "SLURM_ARRAY_TASK_MAX",
                ],
            ),
            (
                &[
                    ("SLURM_ARRAY_TASK_ID", "4"),
                    ("SLURM_ARRAY_TASK_COUNT", "4"),
                ],
                &["SLURM_ARRAY_TASK_ID = 4", "not one of"],
            ),
            // `--array=1,3,7`: three tasks, but MIN..MAX spans seven ids.
            (
                &[
                    ("SLURM_ARRAY_TASK_ID", "3"),
                    ("SLURM_ARRAY_TASK_COUNT", "3"),
                    ("SLURM_ARRAY_TASK_MIN", "1"),
                    ("SLURM_ARRAY_TASK_MAX", "7"),
                ],
                &["SLURM_ARRAY_TASK_COUNT = 3", "gaps"],
            ),
            (
                &[
                    ("SLURM_ARRAY_TASK_ID", "0"),
                    ("SLURM_ARRAY_TASK_MIN", "5"),
                    ("SLURM_ARRAY_TASK_MAX", "2"),
                ],
                &["SLURM_ARRAY_TASK_MAX = 2", "SLURM_ARRAY_TASK_MIN = 5"],
            ),
            (
                &[
                    ("SLURM_ARRAY_TASK_ID", "0"),
                    ("SLURM_ARRAY_TASK_COUNT", "4"),
                    (COUNT_VARIABLE, "3"),
                ],
                &["BEVELFORGE_SHARD_COUNT = 3", "4 tasks"],
            ),
            (
                &[
                    ("SLURM_ARRAY_TASK_ID", "0"),
                    ("SLURM_ARRAY_TASK_COUNT", "-1"),
                ],
                &["SLURM_ARRAY_TASK_COUNT = \"-1\""],
            ),
        ];
        for (vars, words) in cases {
            let message = auto(vars).expect_err(&format!("{vars:?} should be refused"));
            for word in *words {
                assert!(
                    message.contains(word),
                    "{vars:?}: {message:?} lacks {word:?}"
                );
            }
        }
    }

    #[test]
    fn shard_choice_reads_auto_or_i_of_n() {
        assert_eq!("auto".parse::<ShardChoice>(), Ok(ShardChoice::Auto));
        assert_eq!(
            "1/2".parse::<ShardChoice>(),
            Ok(ShardChoice::Given(Shard { index: 1, count: 2 }))
        );
        let bad = "automatic".parse::<ShardChoice>().unwrap_err();
        assert!(bad.contains("or auto"), "{bad}");
    }
}
