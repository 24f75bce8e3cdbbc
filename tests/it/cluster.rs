//! `--shard auto` through the real binary, as a cluster array runs it: a
//! Slurm array task's and a Kubernetes Indexed Job pod's variables pick the
//! shard `--shard I/N` would; inconsistent variables are refused (exit 2,
//! naming the variable) before anything is written. The cluster files
//! under tools/cluster/ are the ones the documentation shows.
//! (tools/cluster/slurm_test.sh runs them on a real single-node Slurm.)

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::helpers::repo;

/// The variables a cluster engine sets, cleared from this process's own
/// environment (the tests may themselves run inside a Slurm job).
const CLUSTER_VARIABLES: [&str; 7] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_COUNT",
    "SLURM_ARRAY_TASK_MIN",
    "SLURM_ARRAY_TASK_MAX",
    "SLURM_ARRAY_TASK_STEP",
    "JOB_COMPLETION_INDEX",
    "BEVELFORGE_SHARD_COUNT",
];

/// Runs `bevelforge ARGS` in `cwd` with exactly `vars` of the cluster's variables.
fn run_with(args: &[&str], cwd: &Path, vars: &[(&str, &str)]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_bevelforge"));
    for name in CLUSTER_VARIABLES {
        command.env_remove(name);
    }
    command
        .args(args)
        .envs(vars.iter().copied())
        .current_dir(cwd)
        .output()
        .unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A 5-row table of small pairs (17 to 21 pinion teeth, module 2 mm).
fn table(dir: &Path) {
    let mut t =
        String::from("name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\n");
    for (i, z1) in [17, 18, 19, 20, 21].iter().enumerate() {
        t.push_str(&format!("r{},{z1},{},2,8\n", i + 1, z1 + 15));
    }
    std::fs::write(dir.join("t.csv"), t).unwrap();
}

/// The table rows (1-based) a batch summary lists.
fn rows_of(summary: &Value) -> Vec<u64> {
    summary["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["row"].as_u64().unwrap())
        .collect()
}

fn scratch(tag: &str) -> PathBuf {
    crate::helpers::scratch("cluster-tests", tag)
}

const BATCH: [&str; 7] = [
    "batch", "t.csv", "--out", "out", "--write", "report", "--shard",
];

#[test]
fn a_slurm_array_task_runs_its_shard() {
    let dir = scratch("slurm");
    table(&dir);
    // `sbatch --array=0-2`, task 1: the second of three shards, i.e. the
    // rows at 0-based positions 1 and 4 (p % 3 == 1): rows 2 and 5.
    let vars = [
        ("SLURM_ARRAY_TASK_ID", "1"),
        ("SLURM_ARRAY_TASK_COUNT", "3"),
        ("SLURM_ARRAY_TASK_MIN", "0"),
        ("SLURM_ARRAY_TASK_MAX", "2"),
        ("SLURM_ARRAY_TASK_STEP", "1"),
    ];
    let out = run_with(&[&BATCH[..], &["auto"]].concat(), &dir, &vars);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = json(&dir.join("out/batch-summary.shard-2-of-3.json"));
    assert_eq!(rows_of(&s), [2, 5]);
    assert_eq!(
        (s["shard"]["index"].as_u64(), s["shard"]["count"].as_u64()),
        (Some(2), Some(3))
    );
}

#[test]
fn a_kubernetes_indexed_job_pod_runs_its_shard() {
    let dir = scratch("kubernetes");
    table(&dir);
    // Index 0 of 2 completions: positions 0, 2, 4, rows 1, 3 and 5.
    let vars = [
        ("JOB_COMPLETION_INDEX", "0"),
        ("BEVELFORGE_SHARD_COUNT", "2"),
    ];
    let out = run_with(&[&BATCH[..], &["auto"]].concat(), &dir, &vars);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let s = json(&dir.join("out/batch-summary.shard-1-of-2.json"));
    assert_eq!(rows_of(&s), [1, 3, 5]);
}

#[test]
fn a_sweep_takes_its_shard_from_the_array() {
    let dir = scratch("sweep");
    let file = repo().join("templates/seed002_sweep.toml");
    // `sbatch --array=1-16` (MIN 1, MAX 16), task 16: shard 16 of 16 of the
    // 49 points, i.e. positions 15, 31, 47: points 16, 32 and 48.
    let vars = [
        ("SLURM_ARRAY_TASK_ID", "16"),
        ("SLURM_ARRAY_TASK_MIN", "1"),
        ("SLURM_ARRAY_TASK_MAX", "16"),
    ];
    let args = [
        "sweep",
        file.to_str().unwrap(),
        "--out",
        "out",
        "--shard",
        "auto",
    ];
    let out = run_with(&args, &dir, &vars);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let found: Vec<PathBuf> = crate::helpers::files_under(&dir.join("out"))
        .into_iter()
        .filter(|p| p.ends_with("sweep/summary.shard-16-of-16.json"))
        .collect();
    assert_eq!(found.len(), 1, "{found:?}");
    let points: Vec<u64> = json(&found[0])["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["point"].as_u64().unwrap())
        .collect();
    assert_eq!(points, [16, 32, 48]);
}

/// Variables (NAME, VALUE), and the words their refusal must hold.
type Refusal = (
    &'static [(&'static str, &'static str)],
    &'static [&'static str],
);

#[test]
fn inconsistent_cluster_variables_are_refused_before_any_work() {
    let dir = scratch("refused");
    table(&dir);
    let sweep = repo().join("templates/seed002_sweep.toml");
    let sweep = sweep.to_str().unwrap();
    // Each case: the variables, and the words the refusal must hold.
    let cases: &[Refusal] = &[
        (&[], &["SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"]),
        (
            &[("JOB_COMPLETION_INDEX", "2")],
            &["BEVELFORGE_SHARD_COUNT"],
        ),
        (
            &[
                ("JOB_COMPLETION_INDEX", "2"),
                ("BEVELFORGE_SHARD_COUNT", "2"),
            ],
            &["JOB_COMPLETION_INDEX = 2", "0 to 1"],
        ),
        (
            // `sbatch --array=1,3,7`, as Slurm 22.05 sets it for task 3.
            &[
                ("SLURM_ARRAY_TASK_ID", "3"),
                ("SLURM_ARRAY_TASK_COUNT", "3"),
                ("SLURM_ARRAY_TASK_MIN", "1"),
                ("SLURM_ARRAY_TASK_MAX", "7"),
                ("SLURM_ARRAY_TASK_STEP", "1"),
            ],
            &["SLURM_ARRAY_TASK_COUNT = 3", "gaps"],
        ),
        (
            &[("SLURM_ARRAY_TASK_ID", "0"), ("JOB_COMPLETION_INDEX", "0")],
            &["both"],
        ),
    ];
    for (vars, words) in cases {
        for args in [
            &[&BATCH[..], &["auto"]].concat()[..],
            &["sweep", sweep, "--out", "out", "--shard", "auto"],
        ] {
            let out = run_with(args, &dir, vars);
            let err = stderr(&out);
            assert_eq!(out.status.code(), Some(2), "{vars:?} {args:?}: {err}");
            for word in *words {
                assert!(
                    err.contains(word),
                    "{vars:?} {args:?}: {err:?} lacks {word:?}"
                );
            }
            assert!(
                !dir.join("out").exists(),
                "{vars:?} {args:?} wrote something"
            );
        }
    }
}

/// Every file a text file under README.md or docs/ shows.
fn documentation() -> String {
    let mut text = std::fs::read_to_string(repo().join("README.md")).unwrap();
    for path in crate::helpers::files_under(&repo().join("docs")) {
        if path.extension().is_some_and(|e| e == "md") {
            text.push_str(&std::fs::read_to_string(path).unwrap());
        }
    }
    text
}

#[test]
fn the_documentation_shows_the_cluster_files_as_shipped() {
    let docs = documentation();
    let dir = repo().join("tools/cluster");
    let shown = [
        "slurm-submit.sh",
        "shard.sbatch",
        "merge.sbatch",
        "batch-indexed-job.yaml",
        "batch-merge-job.yaml",
    ];
    for name in shown {
        let body = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(
            docs.contains(&body),
            "the documentation does not show tools/cluster/{name} as shipped:\n{body}"
        );
    }
}
