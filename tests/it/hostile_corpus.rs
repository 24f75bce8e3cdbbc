//! The hostile-input corpus of issue 12: every numeric key of every
//! template mutated to 0, -1, 1e-300, 1e300, nan, inf, a string, an array
//! and just outside each end of its documented range (`bevelforge keys
//! --json`), plus non-UTF-8, empty, huge and deeply nested files and
//! malformed CSV over every subcommand. Each case must end within 10 s with
//! exit 0 and its complete output, or exit 2 with the key (or the file)
//! named and nothing written. Never a signal, never exit 1.
//!
//! The full corpus is about 2000 cases; CI runs a sample drawn with a fixed
//! seed (`BEVELFORGE_CORPUS_SAMPLE` mutations, default 120, besides the 73
//! odd files; 0 runs them all)
//! on two threads, under a minute on two cores.

use crate::helpers::{files_under, repo};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Mutation cases CI runs (the odd-file cases all run besides).
const DEFAULT_SAMPLE: usize = 120;

/// The longest a case may take.
const CASE_LIMIT: Duration = Duration::from_secs(10);

/// One input and the command to run on it.
#[derive(Clone)]
struct Case {
    /// What it is, for the report.
    label: String,
    /// File name and bytes of the input.
    file: (String, Vec<u8>),
    /// Arguments; `FILE` stands for the input, `OUT` for the output folder.
    args: Vec<String>,
    /// Texts one of which a refusal must hold (the key or the file).
    names: Vec<String>,
    /// Files a success must have written (relative to OUT).
    outputs: Vec<String>,
    /// Whether a refusal may still write (a batch writes its summary and
    /// the rows that built).
    partial_ok: bool,
    /// Whether the input is made a FIFO (named pipe) instead of a file.
    fifo: bool,
}

/// A numeric leaf of a template: its dotted path and the key it sets.
struct Leaf {
    path: Vec<PathPart>,
    key: String,
}

#[derive(Clone)]
enum PathPart {
    Key(String),
    Index(usize),
}

fn numeric_leaves(t: &toml::Table) -> Vec<Leaf> {
    fn walk(
        v: &toml::Value,
        path: &mut Vec<PathPart>,
        names: &mut Vec<String>,
        out: &mut Vec<Leaf>,
    ) {
        match v {
            toml::Value::Integer(_) | toml::Value::Float(_) => out.push(Leaf {
                path: path.clone(),
                key: names.join("."),
            }),
            toml::Value::Table(t) => {
                for (k, v) in t {
                    path.push(PathPart::Key(k.clone()));
                    names.push(k.clone());
                    walk(v, path, names, out);
                    names.pop();
                    path.pop();
                }
            }
            // Arrays of tables ([[row]], [[sweep.parameter]]): each
            // element's keys; arrays of numbers are left whole.
            toml::Value::Array(a) if a.iter().all(|x| x.is_table()) => {
                for (i, x) in a.iter().enumerate() {
                    path.push(PathPart::Index(i));
                    walk(x, path, names, out);
                    path.pop();
                }
            }
            _ => {}
        }
    }
    let mut out = vec![];
    walk(
        &toml::Value::Table(t.clone()),
        &mut vec![],
        &mut vec![],
        &mut out,
    );
    out
}

fn set_at(t: &mut toml::Value, path: &[PathPart], value: toml::Value) {
    match path.split_first() {
        None => *t = value,
        Some((PathPart::Key(k), rest)) => set_at(t.get_mut(k.as_str()).unwrap(), rest, value),
        Some((PathPart::Index(i), rest)) => set_at(t.get_mut(*i).unwrap(), rest, value),
    }
}

/// Values just outside a documented range ("> a", ">= a", "a to b",
/// "< b", "integers from a to b"), in the file's units.
fn outside(range: &str) -> Vec<f64> {
    let nums: Vec<f64> = range
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter_map(|s| s.parse().ok())
        .collect();
    let below = |a: f64| a - (a.abs() * 1e-3).max(1e-6);
    let above = |b: f64| b + (b.abs() * 1e-3).max(1e-6);
    let mut v = vec![];
    if range.starts_with("> ") || range.starts_with(">= ") {
        if let Some(&a) = nums.first() {
            v.push(if range.starts_with("> ") { a } else { below(a) });
        }
        if range.contains(" and < ") {
            if let Some(&b) = nums.get(1) {
                v.push(b);
            }
        }
    } else if range.contains(" to ") && nums.len() >= 2 {
        v.push(below(nums[0]));
        v.push(above(nums[1]));
    }
    v
}

/// `bevelforge keys --json`: key -> range text.
fn ranges() -> std::collections::HashMap<String, String> {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["keys", "--json"])
        .output()
        .unwrap();
    let keys: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    keys.as_array()
        .unwrap()
        .iter()
        .map(|k| {
            (
                k["key"].as_str().unwrap().to_string(),
                k["range"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

/// The command a template is run with, and the files it writes on success.
fn command_for(name: &str, t: &toml::Table, variant: usize) -> (Vec<&'static str>, Vec<String>) {
    let pair = t
        .get("name")
        .and_then(|n| n.as_str())
        .unwrap_or("bevel_pair")
        .to_string();
    if name.starts_with("batch") {
        return (
            vec![
                "batch", "FILE", "--out", "OUT", "--jobs", "1", "--write", "report",
            ],
            vec!["batch-summary.csv".into()],
        );
    }
    if t.contains_key("sweep") {
        // One shard of eight keeps a valid sweep to a few points.
        return (
            vec![
                "sweep", "FILE", "--out", "OUT", "--jobs", "1", "--shard", "1/8",
            ],
            vec![format!("{pair}/sweep/summary.shard-1-of-8.json")],
        );
    }
    if t.contains_key("simulation") {
        let multibody = name.contains("multibody");
        let mut args = vec!["simulate", "FILE", "--out", "OUT"];
        if multibody {
            args.extend(["--model", "multibody"]);
        }
        let file = if multibody {
            "multibody.json"
        } else {
            "lumped.json"
        };
        return (args, vec![format!("{pair}/simulate/{file}")]);
    }
    if t.contains_key("load") {
        return match variant % 2 {
            0 => (
                vec!["stress", "FILE", "--out", "OUT"],
                vec![format!("{pair}/stress.json")],
            ),
            _ => (
                vec![
                    "ltca",
                    "FILE",
                    "--out",
                    "OUT",
                    "--positions",
                    "4",
                    "--grid",
                    "10x5",
                ],
                vec![format!("{pair}/ltca/ltca.json")],
            ),
        };
    }
    let trust = if t.contains_key("stated") {
        vec!["--trust", "stated"]
    } else {
        vec![]
    };
    let (mut args, outputs) = match variant % 3 {
        0 => (
            vec!["generate", "FILE", "--out", "OUT"],
            vec![format!("{pair}/report.json"), format!("{pair}/pair.step")],
        ),
        1 => (
            vec!["check", "FILE", "--out", "OUT", "--step-deg", "1"],
            vec![format!("{pair}/check/check.json")],
        ),
        _ => (vec!["explain", "FILE"], vec![]),
    };
    args.extend(trust);
    (args, outputs)
}

fn mutation_cases() -> Vec<Case> {
    let ranges = ranges();
    let mut cases = vec![];
    let mut templates: Vec<PathBuf> = std::fs::read_dir(repo().join("templates"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    templates.sort();
    for path in templates {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        let table: toml::Table = text.parse().unwrap();
        for (li, leaf) in numeric_leaves(&table).into_iter().enumerate() {
            // Batch rows name keys without the `row.` prefix.
            let key = leaf
                .key
                .strip_prefix("row.")
                .unwrap_or(&leaf.key)
                .to_string();
            let mut values: Vec<(String, toml::Value)> = vec![
                ("0".into(), toml::Value::Integer(0)),
                ("-1".into(), toml::Value::Integer(-1)),
                ("1e-300".into(), toml::Value::Float(1e-300)),
                ("1e300".into(), toml::Value::Float(1e300)),
                ("nan".into(), toml::Value::Float(f64::NAN)),
                ("inf".into(), toml::Value::Float(f64::INFINITY)),
                ("string".into(), toml::Value::String("abc".into())),
                (
                    "array".into(),
                    toml::Value::Array(vec![toml::Value::Integer(1)]),
                ),
            ];
            if let Some(r) = ranges.get(&key) {
                for v in outside(r) {
                    values.push((format!("outside {r}: {v}"), toml::Value::Float(v)));
                }
            }
            for (vi, (what, value)) in values.into_iter().enumerate() {
                let mut doc = toml::Value::Table(table.clone());
                set_at(&mut doc, &leaf.path, value);
                let body = toml::to_string(&doc).unwrap();
                let (args, outputs) = command_for(&name, &table, li + vi);
                let leaf_name = key.rsplit('.').next().unwrap().to_string();
                cases.push(Case {
                    label: format!("{name}: {} = {what} ({})", leaf.key, args[0]),
                    file: (name.clone(), body.into_bytes()),
                    args: args.into_iter().map(String::from).collect(),
                    names: vec![key.clone(), leaf_name],
                    outputs,
                    partial_ok: name.starts_with("batch"),
                    fifo: false,
                });
            }
        }
    }
    cases
}

/// Odd files over every subcommand: not UTF-8, empty, huge, deeply nested.
fn file_cases() -> Vec<Case> {
    let seed = std::fs::read(repo().join("templates/seed001_17x35.toml")).unwrap();
    let mut latin = seed.clone();
    latin.extend(b"# caf\xe9\n");
    let deep_array = format!(
        "name = \"x\"\na = {}{}\n",
        "[".repeat(100_000),
        "]".repeat(100_000)
    );
    let deep_table = format!("name = \"x\"\n[{}]\n", vec!["a"; 100_000].join("."));
    let deep_inline = format!(
        "name = \"x\"\na = {}1{}\n",
        "{b=".repeat(10_000),
        "}".repeat(10_000)
    );
    let huge = vec![b'#'; 17 << 20];
    let files: Vec<(&str, Vec<u8>, &str)> = vec![
        ("latin1", latin, "not UTF-8"),
        ("empty", vec![], ""),
        ("huge", huge, "at most 16777216 bytes"),
        ("deep-array", deep_array.into_bytes(), "TOML syntax error"),
        ("deep-table", deep_table.into_bytes(), "TOML syntax error"),
        ("deep-inline", deep_inline.into_bytes(), "TOML syntax error"),
        (
            "binary",
            (0..=255u8).cycle().take(4096).collect(),
            "not UTF-8",
        ),
    ];
    let commands: Vec<Vec<&str>> = vec![
        vec!["generate", "FILE", "--out", "OUT"],
        vec!["explain", "FILE"],
        vec!["check", "FILE", "--out", "OUT"],
        vec!["simulate", "FILE", "--out", "OUT"],
        vec!["simulate", "FILE", "--model", "multibody", "--out", "OUT"],
        vec!["stress", "FILE", "--out", "OUT"],
        vec!["ltca", "FILE", "--out", "OUT"],
        vec!["sweep", "FILE", "--out", "OUT"],
    ];
    let mut cases = vec![];
    for (what, bytes, needle) in &files {
        for args in commands
            .iter()
            .chain([&vec!["batch", "FILE", "--out", "OUT"]])
        {
            let ext = if args[0] == "batch" && what.starts_with("latin") {
                "csv"
            } else {
                "toml"
            };
            let mut names = vec![format!("input.{ext}")];
            if !needle.is_empty() {
                names.push(needle.to_string());
            }
            if what == &"empty" {
                // An empty file: the first required key (or "no rows").
                names.extend([
                    "pair.teeth_pinion".to_string(),
                    "no rows".to_string(),
                    "[simulation]".to_string(),
                    "sweep".to_string(),
                ]);
            }
            cases.push(Case {
                label: format!("{what} file ({})", args[0]),
                file: (format!("input.{ext}"), bytes.clone()),
                args: args.iter().map(|s| s.to_string()).collect(),
                names,
                outputs: vec![],
                partial_ok: false,
                fifo: false,
            });
        }
    }
    // Malformed CSV tables.
    let csvs: Vec<(&str, &str)> = vec![
        ("unclosed quote", "name,pair.module\n\"a,3\n"),
        ("ragged row", "name,pair.module,pair.teeth_pinion\na,3\n"),
        ("header only", "name,pair.module\n"),
        ("unknown column", "name,pair.modul\na,3\n"),
        ("section column", "name,pair\na,3\n"),
        ("duplicate column", "name,pair.module,pair.module\na,3,3\n"),
        ("bom only", "\u{feff}"),
        ("text in a number", "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\na,x,35,3,12\n"),
        ("1e300 module", "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\na,17,35,1e300,12\n"),
        ("nan face", "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\na,17,35,3,nan\n"),
    ];
    for (what, text) in csvs {
        cases.push(Case {
            label: format!("csv: {what}"),
            file: ("t.csv".into(), text.as_bytes().to_vec()),
            args: ["batch", "FILE", "--out", "OUT", "--jobs", "1"]
                .map(String::from)
                .to_vec(),
            names: [
                "t.csv",
                "pair.module",
                "pair.teeth_pinion",
                "pair.face_width",
                "pair",
            ]
            .map(String::from)
            .to_vec(),
            outputs: vec!["batch-summary.csv".into()],
            partial_ok: true,
            fifo: false,
        });
    }
    cases.extend(hardening_ii_cases());
    cases
}

/// Issue 23's cases: FIFOs and devices as inputs and as `fe:` tables,
/// table paths leading out of the file's folder, names shaped like staging
/// entries or past NAME_MAX, formula names in a batch.
fn hardening_ii_cases() -> Vec<Case> {
    let mut cases = vec![];
    let case =
        |label: String, file: (&str, Vec<u8>), args: &[&str], names: &[&str], fifo: bool| Case {
            label,
            file: (file.0.to_string(), file.1),
            args: args.iter().map(|s| s.to_string()).collect(),
            names: names.iter().map(|s| s.to_string()).collect(),
            outputs: vec![],
            partial_ok: args[0] == "batch" && args.get(1) != Some(&"merge"),
            fifo,
        };
    let commands: Vec<Vec<&str>> = vec![
        vec!["generate", "FILE", "--out", "OUT"],
        vec!["explain", "FILE"],
        vec!["stress", "FILE", "--out", "OUT"],
        vec!["simulate", "FILE", "--out", "OUT"],
        vec!["batch", "FILE", "--out", "OUT"],
        vec!["batch", "merge", "FILE", "--out", "OUT/m.json"],
        vec!["sweep", "merge", "FILE", "--out", "OUT"],
        vec![
            "check",
            "--step",
            "FILE",
            "FILE",
            "--shaft-angle",
            "90",
            "--teeth",
            "17:35",
        ],
    ];
    for args in &commands {
        cases.push(case(
            format!("fifo ({})", args.join(" ")),
            ("input.toml", vec![]),
            args,
            &["a FIFO"],
            true,
        ));
        let dev: Vec<&str> = args
            .iter()
            .map(|a| if *a == "FILE" { "/dev/zero" } else { a })
            .collect();
        cases.push(case(
            format!("/dev/zero ({})", args.join(" ")),
            ("unused.toml", vec![]),
            &dev,
            &["a character device"],
            false,
        ));
    }
    let lumped = std::fs::read_to_string(repo().join("templates/seed002_lumped.toml")).unwrap();
    for path in [
        "/dev/zero",
        "/etc/passwd",
        "../../../etc/passwd",
        "fifo.csv",
        &"d".repeat(5000),
    ] {
        let text = lumped.replace(
            "[simulation]\n",
            &format!("[simulation]\nmesh_stiffness = \"fe:{path}\"\n"),
        );
        cases.push(case(
            format!("fe:{} (simulate)", &path[..path.len().min(20)]),
            ("p.toml", text.into_bytes()),
            &["simulate", "FILE", "--out", "OUT"],
            &["simulation.mesh_stiffness"],
            false,
        ));
    }
    let seed = std::fs::read_to_string(repo().join("templates/seed001_17x35.toml")).unwrap();
    for name in [
        ".x.new123",
        ".hidden",
        &"n".repeat(241),
        &"n".repeat(10_000),
    ] {
        let text = seed.replace("name = \"seed001_17x35\"", &format!("name = \"{name}\""));
        cases.push(case(
            format!("name {} (generate)", &name[..name.len().min(12)]),
            ("p.toml", text.into_bytes()),
            &["generate", "FILE", "--out", "OUT"],
            &["name ="],
            false,
        ));
    }
    let mut table =
        String::from("name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\n");
    for n in ["=cmd|' /C calc'!A0", "@SUM(1+1)", "+1+1", ".x.new1"] {
        table.push_str(&format!("\"{n}\",17,35,3,10\n"));
    }
    cases.push(case(
        "formula and staging names (batch)".into(),
        ("t.csv", table.into_bytes()),
        &["batch", "FILE", "--out", "OUT", "--write", "report"],
        &["name"],
        false,
    ));
    cases
}

/// A fixed-seed sample of `n` cases (all when `n` is 0 or larger).
fn sample(mut cases: Vec<Case>, n: usize) -> Vec<Case> {
    if n == 0 || n >= cases.len() {
        return cases;
    }
    // xorshift64*, seed 12 (the issue): the same cases every run.
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15 ^ 12;
    let mut next = || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        state.wrapping_mul(0x2545_F491_4F6C_DD1D)
    };
    for i in (1..cases.len()).rev() {
        let j = (next() % (i as u64 + 1)) as usize;
        cases.swap(i, j);
    }
    cases.truncate(n);
    cases
}

/// What went wrong with a case, if anything.
fn run_case(i: usize, c: &Case) -> (Option<String>, Duration, Option<i32>) {
    let dir = crate::helpers::scratch("corpus-tests", &format!("{i:05}"));
    if c.fifo {
        let made = std::process::Command::new("mkfifo")
            .arg(dir.join(&c.file.0))
            .status()
            .is_ok_and(|s| s.success());
        assert!(made, "mkfifo");
    } else {
        std::fs::write(dir.join(&c.file.0), &c.file.1).unwrap();
    }
    // The fe: table cases name a FIFO beside the file.
    let _ = std::process::Command::new("mkfifo")
        .arg(dir.join("fifo.csv"))
        .status();
    let args: Vec<String> = c
        .args
        .iter()
        .map(|a| match a.as_str() {
            "FILE" => c.file.0.clone(),
            "OUT" => "out".into(),
            _ => a.clone(),
        })
        .collect();
    let start = Instant::now();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(&args)
        .current_dir(&dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::fs::File::create(dir.join("stderr.txt")).unwrap())
        .spawn()
        .unwrap();
    // Past the limit the case counts as a hang and is stopped.
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if start.elapsed() > CASE_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let took = start.elapsed();
    let err = std::fs::read_to_string(dir.join("stderr.txt")).unwrap_or_default();
    let out = dir.join("out");
    let problem = match status.map(|s| s.code()) {
        None => Some(format!("hang: over {CASE_LIMIT:?}")),
        Some(None) => Some(format!("killed by a signal (abort): {err}")),
        Some(Some(0)) => c
            .outputs
            .iter()
            .find(|f| !out.join(f).is_file())
            .map(|f| format!("exit 0 without {f}")),
        Some(Some(2)) => {
            let summary =
                std::fs::read_to_string(out.join("batch-summary.csv")).unwrap_or_default();
            if !c
                .names
                .iter()
                .any(|n| err.contains(n.as_str()) || summary.contains(n.as_str()))
            {
                Some(format!("exit 2 without naming {:?}: {err}", c.names))
            } else if !c.partial_ok && !files_under(&out).is_empty() {
                Some(format!("exit 2 but wrote {:?}", files_under(&out)))
            } else {
                None
            }
        }
        Some(Some(code)) => Some(format!("exit {code}: {err}")),
    };
    // No refusal echoes a file it was pointed at (fe:/etc/passwd).
    if err.contains("root:x:0:0") {
        return (
            Some(format!("echoed a file's content: {err}")),
            took,
            status.and_then(|s| s.code()),
        );
    }
    if err.contains("panicked") {
        return (
            Some(format!("panic: {err}")),
            took,
            status.and_then(|s| s.code()),
        );
    }
    if problem.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
    (problem, took, status.and_then(|s| s.code()))
}

#[test]
fn every_hostile_input_is_refused_or_done_within_10_s() {
    let n: usize = std::env::var("BEVELFORGE_CORPUS_SAMPLE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_SAMPLE);
    let mutations = mutation_cases();
    // Every odd-file case runs; the mutations are sampled.
    let mut cases = file_cases();
    let full = mutations.len() + cases.len();
    cases.extend(sample(mutations, n));
    let next = AtomicUsize::new(0);
    let results = Mutex::new(vec![]);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(c) = cases.get(i) else { break };
                let r = run_case(i, c);
                results.lock().unwrap().push((i, r));
            });
        }
    });
    let results = results.into_inner().unwrap();
    let mut counts = [0usize; 5]; // ok, refused, hang, abort, other exit
    let mut problems = vec![];
    let mut slowest = (Duration::ZERO, String::new());
    for (i, (problem, took, code)) in &results {
        let c = &cases[*i];
        if *took > slowest.0 {
            slowest = (*took, c.label.clone());
        }
        match (problem.as_deref(), code) {
            (Some(p), _) if p.starts_with("hang") => counts[2] += 1,
            (Some(p), _) if p.starts_with("killed") || p.starts_with("panic") => counts[3] += 1,
            (_, Some(0)) => counts[0] += 1,
            (_, Some(2)) => counts[1] += 1,
            _ => counts[4] += 1,
        }
        if let Some(p) = problem {
            problems.push(format!(
                "{}: {}",
                c.label,
                p.chars().take(400).collect::<String>()
            ));
        }
    }
    eprintln!(
        "corpus: {} of {full} cases run: {} done (exit 0), {} refused (exit 2), {} hangs, {} aborts, {} other exits; slowest {:.2?} ({})",
        results.len(),
        counts[0],
        counts[1],
        counts[2],
        counts[3],
        counts[4],
        slowest.0,
        slowest.1
    );
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}
