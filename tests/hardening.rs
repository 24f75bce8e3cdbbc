//! Issue 12's hostile inputs, one regression test each: every one was a
//! crash (SIGABRT), a hang, a wrong exit code, a leftover or a misleading
//! message. Each now exits 2 within seconds, naming the key or option as
//! written, its value and what is allowed (or the budget and what drives
//! the cost), and leaves nothing behind. Expected texts come from the
//! issue's report and from the limits the README documents.

mod common;

use common::{bevelforge, files_under, repo};
use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::{Duration, Instant};

fn scratch(tag: &str) -> PathBuf {
    common::scratch("hardening-tests", tag)
}

fn template(name: &str) -> String {
    std::fs::read_to_string(repo().join("templates").join(name)).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `text` with the line starting `key =` replaced by `key = value`.
fn set(text: &str, key: &str, value: &str) -> String {
    let mut found = false;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            let t = l.trim_start();
            if !found && t.starts_with(key) && t[key.len()..].trim_start().starts_with('=') {
                found = true;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(found, "no line `{key} =`");
    out.join("\n") + "\n"
}

/// Runs ARGS in `dir`; asserts exit 2 within `limit`, a message holding
/// every needle and no panic, and nothing under `dir/out`.
fn refused(dir: &Path, args: &[&str], needles: &[&str], limit: Duration) -> String {
    let start = Instant::now();
    let out = bevelforge(args, dir);
    let took = start.elapsed();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(took < limit, "{args:?} took {took:?}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: message lacks {n:?}: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        files_under(&dir.join("out")).is_empty(),
        "{args:?} wrote {:?}",
        files_under(&dir.join("out"))
    );
    err
}

const QUICK: Duration = Duration::from_secs(10);

/// Seed 002's lumped run with `input_speed` replaced by `expr`.
fn lumped_with_speed(dir: &Path, expr: &str) {
    let text = set(
        &template("seed002_lumped.toml"),
        "input_speed",
        &format!("\"{expr}\""),
    );
    std::fs::write(dir.join("p.toml"), text).unwrap();
}

#[test]
fn deeply_nested_and_huge_expressions_are_refused_not_crashed() {
    let dir = scratch("expressions");
    let cases = [
        format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000)),
        vec!["1"; 60_000].join("+"),
        format!("{}1", "-".repeat(100_000)),
        format!("{}time{}", "SIN(".repeat(20_000), ")".repeat(20_000)),
        vec!["time"; 200_000].join("+"),
    ];
    for expr in &cases {
        lumped_with_speed(&dir, expr);
        let err = refused(
            &dir,
            &["simulate", "p.toml", "--out", "out"],
            &["simulation.input_speed", "at most 4096"],
            QUICK,
        );
        // The 1 MB text is not echoed back whole.
        assert!(err.len() < 1000, "{} bytes of message", err.len());
    }
    // Within the length, past the depth.
    lumped_with_speed(&dir, &format!("{}1{}", "(".repeat(300), ")".repeat(300)));
    refused(
        &dir,
        &["simulate", "p.toml", "--out", "out"],
        &["simulation.input_speed", "more than 200 levels"],
        QUICK,
    );
}

#[test]
fn check_step_below_the_budget_is_refused_before_any_work() {
    let dir = scratch("check-step");
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    for step in ["1e-9", "1e-6"] {
        refused(
            &dir,
            &["check", "p.toml", "--step-deg", step, "--out", "out"],
            &["--step-deg", "above the budget of 1e6 positions x rows"],
            QUICK,
        );
    }
    // A negative step reaches the range check (clap used to take it for an option).
    refused(
        &dir,
        &["check", "p.toml", "--step-deg", "-0.1", "--out", "out"],
        &["--step-deg = -0.1 deg", "above 0 and at most 10 deg"],
        QUICK,
    );
}

#[test]
fn sweep_check_step_below_the_budget_is_refused_before_any_point() {
    let dir = scratch("sweep-check-step");
    let text = template("seed002_sweep.toml");
    let text = if text.contains("check_step_deg") {
        set(&text, "check_step_deg", "1e-9")
    } else {
        text.replace("[sweep]\n", "[sweep]\ncheck_step_deg = 1e-9\n")
    };
    std::fs::write(dir.join("p.toml"), text).unwrap();
    refused(
        &dir,
        &["sweep", "p.toml", "--out", "out"],
        &["sweep.check_step_deg", "above the budget"],
        QUICK,
    );
}

#[test]
fn tooth_counts_past_400_are_refused_as_keys_documents() {
    let dir = scratch("teeth");
    let base = template("seed001_17x35.toml");
    let text = set(&set(&base, "teeth_pinion", "5000"), "teeth_gear", "5000");
    std::fs::write(dir.join("p.toml"), set(&text, "module", "1.0")).unwrap();
    refused(
        &dir,
        &["generate", "p.toml", "--out", "out"],
        &["pair.teeth_pinion = 5000", "integers from 5 to 400"],
        QUICK,
    );
    std::fs::write(dir.join("q.toml"), set(&base, "teeth_gear", "2147483648")).unwrap();
    refused(
        &dir,
        &["generate", "q.toml", "--out", "out"],
        &["pair.teeth_gear = 2147483648", "integers from 5 to 400"],
        QUICK,
    );
    // `keys` states the same range the error does.
    let keys = bevelforge(&["keys"], &dir);
    let table = String::from_utf8_lossy(&keys.stdout);
    assert!(
        table.contains("| `pair.teeth_gear` |  | required | integers from 5 to 400 |"),
        "{table}"
    );
}

#[test]
fn stiff_or_fast_multibody_runs_are_refused_up_front() {
    let dir = scratch("multibody-budget");
    let base = template("seed001_multibody.toml");
    let cases = [
        (
            set(&base, "contact_stiffness", "1e15"),
            "simulation.contact_stiffness",
        ),
        (
            set(&base, "input_speed", "\"1e6\""),
            "simulation.input_speed",
        ),
        (set(&base, "duration", "9999"), "simulation.duration"),
        (
            set(&base, "contact_stiffness", "10000")
                + "bearings = \"compliant\"\nbearing_stiffness_x = 1e12\n",
            "simulation.bearing_stiffness_*",
        ),
    ];
    for (text, key) in cases {
        std::fs::write(dir.join("p.toml"), text).unwrap();
        refused(
            &dir,
            &["simulate", "p.toml", "--model", "multibody", "--out", "out"],
            &[key, "above the budget of 200000 steps"],
            QUICK,
        );
    }
}

#[test]
fn fast_or_long_lumped_runs_are_refused_up_front() {
    let dir = scratch("lumped-budget");
    lumped_with_speed(&dir, "1e9");
    refused(
        &dir,
        &["simulate", "p.toml", "--out", "out"],
        &[
            "simulation.input_speed",
            "above the budget of 3000000 steps",
        ],
        QUICK,
    );
    let text =
        set(&template("seed002_lumped.toml"), "duration", "9999") + "steps_per_mesh = 10000\n";
    std::fs::write(dir.join("p.toml"), text).unwrap();
    refused(
        &dir,
        &["simulate", "p.toml", "--out", "out"],
        &[
            "simulation.steps_per_mesh",
            "simulation.duration",
            "above the budget",
        ],
        QUICK,
    );
    // tan(PI/2) is a speed of 1.6e16 rad/s: blamed on input_speed, not on
    // min_step (a key not in the file).
    lumped_with_speed(&dir, "tan(PI/2)");
    let err = refused(
        &dir,
        &["simulate", "p.toml", "--out", "out"],
        &["simulation.input_speed"],
        QUICK,
    );
    assert!(!err.starts_with("error: simulation.min_step"), "{err}");
    // Raising the budget is an option: simulation.max_steps is a key.
    let speed_sweep = bevelforge(
        &[
            "simulate",
            "p.toml",
            "--sweep",
            "60000:1000:10",
            "--out",
            "out",
        ],
        &dir,
    );
    assert_eq!(speed_sweep.status.code(), Some(2));
    assert!(stderr(&speed_sweep).contains("RPM_FROM below RPM_TO"));
}

#[test]
fn a_megabyte_unknown_key_is_refused_at_once_and_not_echoed() {
    let dir = scratch("long-key");
    let text = format!(
        "{}{} = 1\n",
        template("seed001_17x35.toml"),
        "k".repeat(1 << 20)
    );
    std::fs::write(dir.join("p.toml"), text).unwrap();
    let err = refused(
        &dir,
        &["explain", "p.toml"],
        &["unknown key `output.kkkk", "... (1048583 characters)`"],
        Duration::from_secs(3),
    );
    assert!(err.len() < 300, "{} bytes", err.len());
}

#[test]
fn unreadable_inputs_exit_2_naming_the_file() {
    let dir = scratch("inputs");
    let mut latin = template("seed001_17x35.toml").into_bytes();
    latin.extend(b"# caf\xe9\n");
    std::fs::write(dir.join("latin.toml"), latin).unwrap();
    let lines = template("seed001_17x35.toml").lines().count() + 1;
    refused(
        &dir,
        &["generate", "latin.toml", "--out", "out"],
        &[
            "latin.toml",
            "not UTF-8",
            &format!("byte 0xE9 at line {lines}, column 6"),
        ],
        QUICK,
    );
    std::fs::create_dir_all(dir.join("folder.toml")).unwrap();
    refused(
        &dir,
        &["explain", "folder.toml"],
        &["folder.toml: is a folder"],
        QUICK,
    );
    let huge = vec![b'#'; 17 << 20];
    std::fs::write(dir.join("huge.toml"), huge).unwrap();
    refused(
        &dir,
        &["explain", "huge.toml"],
        &["huge.toml", "at most 16777216 bytes"],
        QUICK,
    );
    std::fs::remove_file(dir.join("huge.toml")).unwrap();
}

#[test]
fn a_module_of_1e9_is_refused_by_its_range() {
    let dir = scratch("module");
    std::fs::write(
        dir.join("p.toml"),
        set(&template("seed001_17x35.toml"), "module", "1e9"),
    )
    .unwrap();
    refused(
        &dir,
        &["generate", "p.toml", "--out", "out"],
        &["pair.module = 1e9 mm", "0.05 to 100 mm"],
        QUICK,
    );
}

#[test]
fn an_out_that_is_a_file_is_refused_before_any_work() {
    let dir = scratch("out-file");
    std::fs::write(dir.join("afile"), "").unwrap();
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    std::fs::write(dir.join("s.toml"), template("seed002_sweep.toml")).unwrap();
    for args in [
        vec!["generate", "p.toml", "--out", "afile"],
        vec!["check", "p.toml", "--out", "afile"],
        vec!["sweep", "s.toml", "--out", "afile"],
        vec!["check", "p.toml", "--out", "afile/below"],
    ] {
        let err = refused(&dir, &args, &["--out afile"], Duration::from_secs(2));
        assert!(!err.contains(".new"), "names the staging folder: {err}");
    }
    assert_eq!(std::fs::read(dir.join("afile")).unwrap(), b"");
}

fn is_root() -> bool {
    std::fs::read_to_string("/proc/self/status").is_ok_and(|s| {
        s.lines()
            .any(|l| l.starts_with("Uid:") && l.split_whitespace().nth(1) == Some("0"))
    })
}

/// A tmpfs of `size` (`ro` for read-only) at `dir`, unmounted on drop;
/// `None` (and a note) when not root.
struct Tmpfs(PathBuf);

impl Tmpfs {
    fn mount(dir: &Path, options: &str) -> Option<Tmpfs> {
        if !is_root() {
            eprintln!("skipped: mounting a tmpfs needs root");
            return None;
        }
        std::fs::create_dir_all(dir).unwrap();
        let ok = std::process::Command::new("mount")
            .args(["-t", "tmpfs", "-o", options, "tmpfs"])
            .arg(dir)
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            eprintln!("skipped: mount -t tmpfs failed");
            return None;
        }
        Some(Tmpfs(dir.to_path_buf()))
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = std::process::Command::new("umount").arg(&self.0).status();
    }
}

#[test]
fn a_read_only_out_is_refused_before_any_work() {
    let dir = scratch("read-only");
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    let Some(_fs) = Tmpfs::mount(&dir.join("ro"), "ro,size=1m") else {
        return;
    };
    let start = Instant::now();
    let out = bevelforge(&["generate", "p.toml", "--out", "ro"], &dir);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--out ro") && err.contains("read-only"),
        "{err}"
    );
    assert!(start.elapsed() < Duration::from_secs(2));
}

/// Every staging name a run can leave: `.X.new<PID>`, `.X.old<PID>`, `.X.tmp<PID>`.
fn staging_entries(dir: &Path) -> Vec<String> {
    let mut found = vec![];
    for f in files_under(dir) {
        for part in f.strip_prefix(dir).unwrap().iter() {
            let s = part.to_string_lossy();
            if s.starts_with('.')
                && (s.contains(".new") || s.contains(".old") || s.contains(".tmp"))
            {
                found.push(f.display().to_string());
            }
        }
    }
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let s = e.file_name().to_string_lossy().into_owned();
            if e.path().is_dir() {
                if s.starts_with('.') && (s.contains(".new") || s.contains(".old")) {
                    found.push(e.path().display().to_string());
                }
                dirs.push(e.path());
            }
        }
    }
    found.sort();
    found.dedup();
    found
}

#[test]
fn a_full_disk_is_named_and_leaves_nothing() {
    let dir = scratch("full-disk");
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    std::fs::write(dir.join("s.toml"), template("seed002_sweep.toml")).unwrap();
    std::fs::copy(
        repo().join("templates/batch_example.csv"),
        dir.join("t.csv"),
    )
    .unwrap();
    let Some(_fs) = Tmpfs::mount(&dir.join("full"), "size=1m") else {
        return;
    };
    for args in [
        vec!["generate", "p.toml", "--out", "full"],
        vec!["batch", "t.csv", "--out", "full", "--jobs", "2"],
        vec!["sweep", "s.toml", "--out", "full", "--jobs", "2"],
    ] {
        let out = bevelforge(&args, &dir);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("the disk is full"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            staging_entries(&dir.join("full")).is_empty(),
            "{:?}",
            staging_entries(&dir.join("full"))
        );
        // Only the batch summary (which lists every row's error) may stay.
        let left: Vec<PathBuf> = files_under(&dir.join("full"))
            .into_iter()
            .filter(|p| !p.to_string_lossy().contains("batch-summary"))
            .collect();
        assert!(left.is_empty(), "{args:?} left {left:?}");
        let folders: Vec<_> = std::fs::read_dir(dir.join("full"))
            .unwrap()
            .flatten()
            .filter(|e| e.path().is_dir())
            .map(|e| e.path())
            .collect();
        assert!(folders.is_empty(), "{args:?} left {folders:?}");
        for f in files_under(&dir.join("full")) {
            std::fs::remove_file(f).unwrap();
        }
    }
}

#[test]
fn stale_staging_of_dead_processes_is_removed_by_the_next_run() {
    let dir = scratch("stale");
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    // PIDs above the kernel's pid_max (at most 2^22) belong to no process.
    let dead = 999_999_999u32;
    let out_dir = dir.join("out");
    std::fs::create_dir_all(out_dir.join(format!(".seed001_17x35.new{dead}"))).unwrap();
    std::fs::write(
        out_dir.join(format!(".seed001_17x35.new{dead}/.pinion.step.tmp{dead}")),
        "partial",
    )
    .unwrap();
    std::fs::create_dir_all(out_dir.join(format!(".other.old{dead}"))).unwrap();
    std::fs::write(out_dir.join(format!(".batch-summary.csv.tmp{dead}")), "x").unwrap();
    // A live process's staging (this test's own PID) is left alone.
    let live = out_dir.join(format!(".busy.new{}", std::process::id()));
    std::fs::create_dir_all(&live).unwrap();
    let out = bevelforge(&["generate", "p.toml", "--out", "out"], &dir);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let names: Vec<String> = std::fs::read_dir(&out_dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    let mut names = names;
    names.sort();
    assert_eq!(
        names,
        vec![
            format!(".busy.new{}", std::process::id()),
            "seed001_17x35".to_string()
        ]
    );
}

#[test]
fn regenerating_keeps_the_other_jobs_folders() {
    let dir = scratch("regenerate");
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    let run = |args: &[&str]| {
        let out = bevelforge(args, &dir);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    };
    run(&["generate", "p.toml", "--out", "out"]);
    run(&["check", "p.toml", "--step-deg", "1", "--out", "out"]);
    let check = dir.join("out/seed001_17x35/check/check.json");
    let before = std::fs::read(&check).unwrap();
    std::fs::write(dir.join("out/seed001_17x35/notes.txt"), "mine").unwrap();
    run(&["generate", "p.toml", "--out", "out"]);
    assert_eq!(std::fs::read(&check).unwrap(), before);
    assert_eq!(
        std::fs::read_to_string(dir.join("out/seed001_17x35/notes.txt")).unwrap(),
        "mine"
    );
    assert!(dir.join("out/seed001_17x35/pinion.step").is_file());
    assert!(staging_entries(&dir.join("out")).is_empty());
}

#[test]
fn pressure_angles_whose_tooth_space_closes_above_the_root_are_refused() {
    let dir = scratch("pressure-angle");
    let base = template("seed001_17x35.toml");
    for a in ["33", "34", "35"] {
        std::fs::write(dir.join("p.toml"), set(&base, "pressure_angle", a)).unwrap();
        for args in [
            vec!["generate", "p.toml", "--out", "out"],
            vec!["explain", "p.toml"],
        ] {
            let err = refused(
                &dir,
                &args,
                &[
                    &format!("pair.pressure_angle = {a}.0000 deg"),
                    "closes to a point",
                    "below about 32.14 deg",
                ],
                QUICK,
            );
            assert!(!err.contains("undercut"), "{err}");
        }
    }
    // Just below the limit the pair builds, with a positive edge radius:
    // the full radius 0.5 w cos a / (1 - sin a) of the tool's tip width
    // w = pi m - s - 2 hf tan a (Litvin & Fuentes, sec. 11.6), by hand for
    // m = 3, s = pi m / 2, hf = 3.75 mm at 32 deg: w = 0.04583 mm,
    // 0.9 of it 0.0210 mm.
    std::fs::write(dir.join("p.toml"), set(&base, "pressure_angle", "32")).unwrap();
    let out = bevelforge(&["explain", "p.toml", "--json"], &dir);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let r = json["pinion"]["tool_edge_radius_mm"].as_f64().unwrap();
    let a = 32f64.to_radians();
    let w = std::f64::consts::PI * 3.0 / 2.0 - 2.0 * 3.75 * a.tan();
    let full = 0.5 * w * a.cos() / (1.0 - a.sin());
    assert!((r - 0.9 * full).abs() < 1e-4, "{r} vs {}", 0.9 * full);
}

#[test]
fn unclear_messages_of_item_7_now_name_the_cause() {
    let dir = scratch("messages");
    let base = template("seed001_17x35.toml");
    let case = |name: &str, text: String, args: &[&str], needles: &[&str]| {
        std::fs::write(dir.join(name), text).unwrap();
        refused(&dir, args, needles, QUICK)
    };
    // A face nearly as wide as the cone: the toe is named as the reason.
    case(
        "fw.toml",
        set(&base, "face_width", "58.3"),
        &["generate", "fw.toml", "--out", "out"],
        &["pinion.bore", "pair.face_width = 58.3000 mm"],
    );
    // 5:5 teeth at 14.5 deg: the keys that decide the generation.
    let t55 = set(&set(&base, "teeth_pinion", "5"), "teeth_gear", "5");
    case(
        "t55.toml",
        set(&set(&t55, "pressure_angle", "14.5"), "face_width", "3"),
        &["generate", "t55.toml", "--out", "out"],
        &["pair.teeth_pinion", "pair.pressure_angle", "use more teeth"],
    );
    // A duplicate key is named.
    case(
        "dup.toml",
        base.replace("module = 3.0", "module = 3.0\nmodule = 4.0"),
        &["explain", "dup.toml"],
        &["duplicate key `module`"],
    );
    // A tiny value is not printed as 0.0000.
    case(
        "hub.toml",
        set(&base, "hub_diameter", "1e-9"),
        &["generate", "hub.toml", "--out", "out"],
        &["pinion.hub_diameter = 1.000000e-9 mm"],
    );
    // ltca without [load]: not blamed on `stress`.
    let err = case(
        "noload.toml",
        base.clone(),
        &["ltca", "noload.toml", "--out", "out"],
        &["load.torque_pinion"],
    );
    assert!(!err.contains("`stress` needs"), "{err}");
    // simulate without [simulation] is refused, as its help says.
    case(
        "nosim.toml",
        base.clone(),
        &["simulate", "nosim.toml", "--out", "out"],
        &["[simulation]", "is required"],
    );
    // A sweep over a key that takes a name.
    let sweep = format!(
        "{base}\n[sweep]\nanalyses = [\"stress\"]\n[[sweep.parameter]]\nkey = \"pair.tooth_system\"\nvalues = [1, 2]\n"
    );
    case(
        "sweep.toml",
        sweep,
        &["sweep", "sweep.toml", "--out", "out"],
        &[
            "sweep.parameter.key = \"pair.tooth_system\"",
            "takes a number",
        ],
    );
    // A CSV column named by a section.
    case(
        "t.csv",
        "name,pair\na,1\n".into(),
        &["batch", "t.csv", "--out", "out"],
        &["column 2: pair: is a section, not a key"],
    );
}

/// Generates the Gleason 20:40 pair into `dir/solids` and returns its folder.
fn gleason_solids(dir: &Path) -> PathBuf {
    std::fs::write(dir.join("g.toml"), template("gleason_20x40.toml")).unwrap();
    let out = bevelforge(&["generate", "g.toml", "--out", "solids"], dir);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    std::fs::read_dir(dir.join("solids"))
        .unwrap()
        .flatten()
        .find(|e| e.path().is_dir())
        .unwrap()
        .path()
}

#[test]
fn mesh_check_refuses_a_pair_file_and_a_wrong_tooth_count() {
    let dir = scratch("meshcheck");
    let solids = gleason_solids(&dir);
    let p = solids.join("pinion.step");
    let g = solids.join("gear.step");
    let pair = solids.join("pair.step");
    let (p, g, pair) = (
        p.to_str().unwrap(),
        g.to_str().unwrap(),
        pair.to_str().unwrap(),
    );
    // pair.step holds both members: not one solid.
    refused(
        &dir,
        &[
            "check",
            "--step",
            pair,
            g,
            "--shaft-angle",
            "90",
            "--teeth",
            "20:40",
            "--out",
            "out",
        ],
        &["holds 2 solids"],
        Duration::from_secs(30),
    );
    // The issue's 20:41 on a 20:40 pair ran and reported 0 mm; a divisor
    // (20:20) is a symmetry of the gear too.
    for (teeth, needle) in [("20:41", "360/41"), ("20:20", "at least 40 teeth")] {
        refused(
            &dir,
            &[
                "check",
                "--step",
                p,
                g,
                "--shaft-angle",
                "90",
                "--teeth",
                teeth,
                "--out",
                "out",
            ],
            &["--teeth", needle],
            Duration::from_secs(30),
        );
    }
    // A STEP file without a solid.
    std::fs::write(
        dir.join("empty.step"),
        "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n",
    )
    .unwrap();
    refused(
        &dir,
        &[
            "check",
            "--step",
            "empty.step",
            g,
            "--shaft-angle",
            "90",
            "--teeth",
            "20:40",
            "--out",
            "out",
        ],
        &["--step", "empty.step"],
        Duration::from_secs(30),
    );
}

#[test]
fn kill_9_mid_batch_leaves_no_incomplete_folder_and_the_next_run_cleans_up() {
    let dir = scratch("kill9");
    let mut table =
        String::from("name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\n");
    for i in 0..12 {
        table.push_str(&format!("r{i:02},{},{},3,10\n", 15 + i, 40 + i));
    }
    std::fs::write(dir.join("t.csv"), &table).unwrap();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(["batch", "t.csv", "--out", "out", "--jobs", "2"])
        .current_dir(&dir)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Kill it once the first row is in and others are being written.
    let start = Instant::now();
    while !dir.join("out/r00/report.json").exists() && !dir.join("out/r01/report.json").exists() {
        assert!(start.elapsed() < Duration::from_secs(60), "no row finished");
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(150));
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    // Every visible row folder is whole: every file of --write and the stamp.
    let expected = [
        "pinion.step",
        "gear.step",
        "pair.step",
        "pinion.stl",
        "gear.stl",
        "report.json",
        "pinion.svg",
        "gear.svg",
        ".bevelforge-batch.json",
    ];
    for e in std::fs::read_dir(dir.join("out")).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if e.path().is_dir() && !name.starts_with('.') {
            for f in expected {
                assert!(e.path().join(f).is_file(), "{name} lacks {f}");
            }
        }
    }
    // The next run (--resume) finishes the table and leaves no staging.
    let out = bevelforge(
        &["batch", "t.csv", "--out", "out", "--resume", "--jobs", "2"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        staging_entries(&dir.join("out")).is_empty(),
        "{:?}",
        staging_entries(&dir.join("out"))
    );
    let hidden: Vec<String> = std::fs::read_dir(dir.join("out"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(hidden.is_empty(), "{hidden:?}");
}

#[test]
fn ltca_grids_past_the_budget_are_refused_before_any_work() {
    let dir = scratch("ltca-budget");
    std::fs::write(dir.join("p.toml"), template("seed000_miter_stress.toml")).unwrap();
    refused(
        &dir,
        &["ltca", "p.toml", "--grid", "200x100", "--out", "out"],
        &["--grid = 200x100 (20000 cells)", "at most 2500 cells"],
        QUICK,
    );
    refused(
        &dir,
        &[
            "ltca",
            "p.toml",
            "--positions",
            "720",
            "--grid",
            "50x50",
            "--out",
            "out",
        ],
        &["--positions, --grid", "above the budget of 4e8"],
        QUICK,
    );
}

// ---------------------------------------------------------------------
// Issue 23 (Hardening II): bounded reads of any file kind, table paths
// confined, nothing left running, no mixed folders, cut echoes.
// ---------------------------------------------------------------------

/// The output of a run with a time limit and a memory limit (`ulimit -v`
/// through `sh`), so a regression that reads `/dev/zero` or blocks on a
/// FIFO fails the test instead of hurting the machine; `None` past
/// `limit` (the run is killed).
fn bounded_run(dir: &Path, args: &[&str], limit: Duration) -> Option<Output> {
    let mut child = std::process::Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 4000000; exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_bevelforge"))
        .args(args)
        .current_dir(dir)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    Some(child.wait_with_output().unwrap())
}

/// Asserts a bounded run of ARGS exits 2 within 10 s naming every needle,
/// without a panic; returns stderr.
fn refused_bounded(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let out = bounded_run(dir, args, QUICK).unwrap_or_else(|| panic!("{args:?}: hung past 10 s"));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: message lacks {n:?}: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    err
}

fn mkfifo(path: &Path) {
    let ok = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .is_ok_and(|s| s.success());
    assert!(ok, "mkfifo {}", path.display());
}

#[test]
fn devices_and_fifos_are_refused_before_they_are_read() {
    let dir = scratch("devices");
    mkfifo(&dir.join("fifo"));
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    for (input, says) in [("/dev/zero", "a character device"), ("fifo", "a FIFO")] {
        for args in [
            vec!["explain", input],
            vec!["generate", input, "--out", "out"],
            vec!["stress", input],
            vec!["simulate", input, "--out", "out"],
            vec!["batch", input, "--out", "out"],
            vec!["batch", "merge", input, "--out", "out/m.json"],
            vec!["sweep", "merge", input, "--out", "out"],
            vec![
                "check",
                "--step",
                input,
                input,
                "--shaft-angle",
                "90",
                "--teeth",
                "17:35",
                "--out",
                "out",
            ],
        ] {
            refused_bounded(&dir, &args, &[input, says, "give a regular file"]);
        }
    }
    assert!(files_under(&dir.join("out")).is_empty());
}

/// Seed 002's lumped run with `simulation.mesh_stiffness = "fe:PATH"`.
fn lumped_with_table(dir: &Path, file: &str, path: &str) {
    let text = template("seed002_lumped.toml").replace(
        "[simulation]\n",
        &format!("[simulation]\nmesh_stiffness = \"fe:{path}\"\n"),
    );
    assert!(text.contains("fe:"));
    std::fs::write(dir.join(file), text).unwrap();
}

#[test]
fn fe_tables_on_fifos_and_devices_are_refused_and_a_batch_still_writes_its_summary() {
    let dir = scratch("fe-fifo");
    mkfifo(&dir.join("fifo.csv"));
    lumped_with_table(&dir, "p.toml", "fifo.csv");
    refused_bounded(
        &dir,
        &["simulate", "p.toml", "--out", "out"],
        &["simulation.mesh_stiffness", "fe:fifo.csv", "a FIFO"],
    );
    lumped_with_table(&dir, "z.toml", "/dev/zero");
    refused_bounded(
        &dir,
        &[
            "simulate",
            "z.toml",
            "--out",
            "out",
            "--allow-outside-paths",
        ],
        &["simulation.mesh_stiffness", "a character device"],
    );
    // A batch row naming the FIFO fails alone; the good row and the
    // summary are written.
    std::fs::write(
        dir.join("t.csv"),
        "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width,simulation.mesh_stiffness\n\
         good,17,35,3,10,\n\
         piped,17,35,3,10,fe:fifo.csv\n",
    )
    .unwrap();
    let out = bounded_run(
        &dir,
        &[
            "batch", "t.csv", "--out", "out", "--write", "report", "--jobs", "2",
        ],
        Duration::from_secs(60),
    )
    .expect("the batch ends");
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let summary = std::fs::read_to_string(dir.join("out/batch-summary.csv")).unwrap();
    let piped = summary.lines().find(|l| l.contains("piped")).unwrap();
    assert!(
        piped.contains("error") && piped.contains("a FIFO"),
        "{piped}"
    );
    assert!(dir.join("out/good/report.json").is_file());
}

#[test]
fn fe_paths_stay_below_the_parameter_file_and_no_refusal_echoes_a_file() {
    let dir = scratch("fe-confined");
    std::fs::create_dir_all(dir.join("job")).unwrap();
    // A file a table path could point at: its text must never be echoed.
    let secret = "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1::/usr/sbin:/usr/sbin/nologin\n";
    std::fs::write(dir.join("secret.txt"), secret).unwrap();
    std::fs::write(dir.join("job/inside.txt"), secret).unwrap();
    std::os::unix::fs::symlink("../secret.txt", dir.join("job/link.csv")).unwrap();
    let absolute = dir.join("secret.txt").display().to_string();
    for (path, says) in [
        ("../secret.txt", "climbs out"),
        (absolute.as_str(), "absolute path"),
        ("link.csv", "symbolic link"),
    ] {
        lumped_with_table(&dir.join("job"), "p.toml", path);
        let err = refused_bounded(
            &dir,
            &["simulate", "job/p.toml", "--out", "out"],
            &["simulation.mesh_stiffness", says, "--allow-outside-paths"],
        );
        assert!(!err.contains("root:x"), "{err}");
        // Allowed outside, the file is read, refused as no table, and
        // still not echoed.
        let err = refused_bounded(
            &dir,
            &[
                "simulate",
                "job/p.toml",
                "--out",
                "out",
                "--allow-outside-paths",
            ],
            &["simulation.mesh_stiffness", "line 1 is not the header"],
        );
        assert!(!err.contains("root:x"), "{err}");
    }
    // Inside the folder, a bad table is refused without its text either.
    lumped_with_table(&dir.join("job"), "p.toml", "inside.txt");
    let err = refused_bounded(
        &dir,
        &["simulate", "job/p.toml", "--out", "out"],
        &["line 1 is not the header pinion_roll_deg,mesh_stiffness_n_per_um"],
    );
    assert!(!err.contains("root:x"), "{err}");
    assert!(files_under(&dir.join("out")).is_empty());
}

#[test]
fn fe_tables_of_absurd_stiffness_are_refused_naming_the_key() {
    let dir = scratch("fe-stiffness-range");
    for (k, shown) in [("1e308", "1e308"), ("1e-300", "1e-300"), ("0", "0")] {
        std::fs::write(
            dir.join("k.csv"),
            format!("pinion_roll_deg,mesh_stiffness_n_per_um\n0,{k}\n10,{k}\n"),
        )
        .unwrap();
        lumped_with_table(&dir, "p.toml", "k.csv");
        refused_bounded(
            &dir,
            &["simulate", "p.toml", "--out", "out"],
            &[
                "simulation.mesh_stiffness",
                &format!("mesh_stiffness_n_per_um is {shown}"),
                "0.01 to 1000000 N/um",
            ],
        );
    }
}

#[test]
fn batch_summary_csv_cells_cannot_be_spreadsheet_formulas() {
    let dir = scratch("csv-injection");
    let names = ["=cmd|' /C calc'!A0", "@SUM(1+1)", "+1+1", "-2+3"];
    let mut table =
        String::from("name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\n");
    for n in names {
        table.push_str(&format!("\"{n}\",17,35,3,10\n"));
    }
    std::fs::write(dir.join("t.csv"), table).unwrap();
    let out = bevelforge(
        &["batch", "t.csv", "--out", "out", "--write", "report"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let mut reader = csv::Reader::from_path(dir.join("out/batch-summary.csv")).unwrap();
    let header = reader.headers().unwrap().clone();
    let col = |h: &str| header.iter().position(|x| x == h).unwrap();
    let mut rows = 0;
    for record in reader.records() {
        let record = record.unwrap();
        rows += 1;
        for cell in record.iter() {
            assert!(
                !cell.starts_with(['=', '+', '-', '@', '\t', '\r']) || cell.parse::<f64>().is_ok(),
                "formula cell {cell:?}"
            );
        }
        // OWASP's neutralisation: the text behind a single quote.
        let name = &record[col("name")];
        assert!(
            names.contains(&&name[1..]) && name.starts_with('\''),
            "{name}"
        );
    }
    assert_eq!(rows, names.len());
    // The JSON keeps the names as given.
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("out/batch-summary.json")).unwrap())
            .unwrap();
    let given: Vec<&str> = json["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["name"].as_str().unwrap())
        .collect();
    assert_eq!(given, names);
}

#[test]
fn names_shaped_like_staging_or_hidden_entries_are_refused() {
    let dir = scratch("dot-names");
    for name in [".x.new123", ".hidden", "..", "."] {
        let text = set(
            &template("seed001_17x35.toml"),
            "name",
            &format!("\"{name}\""),
        );
        std::fs::write(dir.join("p.toml"), text).unwrap();
        refused(
            &dir,
            &["generate", "p.toml", "--out", "out"],
            &["name = \"", "not starting with ."],
            QUICK,
        );
    }
    // In a batch the row fails, named, and the other rows are written.
    std::fs::write(
        dir.join("t.csv"),
        "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\n\
         .ok.new12,17,35,3,10\n\
         ok,17,35,3,10\n",
    )
    .unwrap();
    let out = bevelforge(
        &["batch", "t.csv", "--out", "out", "--write", "report"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let summary = std::fs::read_to_string(dir.join("out/batch-summary.csv")).unwrap();
    let bad = summary.lines().find(|l| l.contains(".ok.new12")).unwrap();
    assert!(
        bad.contains("error") && bad.contains("not starting with ."),
        "{bad}"
    );
    assert!(dir.join("out/ok/report.json").is_file());
}

#[test]
fn names_past_name_max_less_the_staging_suffix_are_refused_before_the_build() {
    let dir = scratch("name-max");
    // NAME_MAX 255 (ext4, tmpfs) less `.`, `.new` and a 10-digit PID.
    for n in [241, 255] {
        let text = set(
            &template("seed001_17x35.toml"),
            "name",
            &format!("\"{}\"", "n".repeat(n)),
        );
        std::fs::write(dir.join("p.toml"), text).unwrap();
        refused(
            &dir,
            &["generate", "p.toml", "--out", "out"],
            &["name = \"nnnn", &format!("({n} characters)"), "1 to 240"],
            Duration::from_secs(2),
        );
    }
    let text = set(
        &template("seed001_17x35.toml"),
        "name",
        &format!("\"{}\"", "n".repeat(240)),
    );
    std::fs::write(dir.join("p.toml"), text).unwrap();
    let out = bevelforge(
        &["generate", "p.toml", "--out", "out", "--write", "report"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(dir
        .join("out")
        .join("n".repeat(240))
        .join("report.json")
        .is_file());
}

#[test]
fn echoed_values_are_cut_to_60_characters_and_numbers_to_their_shortest_form() {
    let dir = scratch("echo-cut");
    let huge = "x".repeat(10 << 20);
    let text = set(
        &template("seed001_17x35.toml"),
        "name",
        &format!("\"{huge}\""),
    );
    std::fs::write(dir.join("p.toml"), text).unwrap();
    let err = refused(
        &dir,
        &["generate", "p.toml", "--out", "out"],
        &["name", "(10485760 characters)"],
        QUICK,
    );
    assert!(err.len() < 1000, "{} bytes", err.len());
    let long_path = format!("{}.csv", "d".repeat(5000));
    lumped_with_table(&dir, "l.toml", &long_path);
    let err = refused(
        &dir,
        &["simulate", "l.toml", "--out", "out"],
        &["simulation.mesh_stiffness", "(5004 characters)"],
        QUICK,
    );
    assert!(err.len() < 1000, "{} bytes: {err}", err.len());
    std::fs::write(dir.join("s.toml"), template("seed000_miter_stress.toml")).unwrap();
    let err = refused(
        &dir,
        &["fe", "s.toml", "--roll", "1e300", "--out", "out"],
        &["--roll = 1e300"],
        QUICK,
    );
    assert!(!err.contains("0000000000"), "{err}");
    let write = "w".repeat(3000);
    let out = bevelforge(&["generate", "p.toml", "--write", &write], &dir);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("(3000 characters)") && err.len() < 1000,
        "{} bytes: {err}",
        err.len()
    );
}

#[test]
fn crowning_and_relief_of_a_module_or_more_are_refused_naming_the_key() {
    let dir = scratch("below-module");
    let base = template("seed001_17x35.toml");
    // seed 001's pair.module, mm.
    let module = 3.0;
    assert!(base.contains("module = 3.0"));
    for key in ["crowning", "profile_relief"] {
        for (section, v) in [("pinion", module), ("gear", 1e9)] {
            let text = base.replace(
                &format!("[{section}]\n"),
                &format!("[{section}]\n{key} = {v}\n"),
            );
            std::fs::write(dir.join("p.toml"), text).unwrap();
            for args in [
                vec!["explain", "p.toml"],
                vec!["generate", "p.toml", "--out", "out"],
            ] {
                refused(
                    &dir,
                    &args,
                    &[&format!("{section}.{key} = "), "< pair.module"],
                    QUICK,
                );
            }
        }
    }
}

/// The Gleason 20:40 template with a `[load]`, the FE tests' pair.
fn gleason_loaded(dir: &Path) {
    let text = format!(
        "{}\n[load]\ntorque_pinion = 50.0\nspeed_pinion = 1000.0\n",
        template("gleason_20x40.toml")
    );
    std::fs::write(dir.join("g.toml"), text).unwrap();
}

/// A fake `ccx` (a shell script) in `dir`: `-v` answers at once, a solve
/// runs `body` in the scratch folder (`$2` is the job name), after writing
/// its PID to `dir/ccx.pid`.
fn fake_ccx(dir: &Path, body: &str) -> PathBuf {
    use std::os::unix::fs::PermissionsExt;
    let path = dir.join("ccx");
    std::fs::write(
        &path,
        format!(
            "#!/bin/sh\n[ \"$1\" = -v ] && {{ echo 'This is Version 2.20 (fake)'; exit 0; }}\necho $$ > {}/ccx.pid\n{body}\n",
            dir.display()
        ),
    )
    .unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    path
}

/// `bevelforge fe` on the Gleason pair with the fake solver `ccx` and
/// TMPDIR `tmp` (the scratch folders), one position, coarse, one tooth.
fn fe_command(dir: &Path, ccx: &Path, extra: &[&str]) -> std::process::Command {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_bevelforge"));
    c.args([
        "fe",
        "g.toml",
        "--out",
        "out",
        "--mesh",
        "coarse",
        "--teeth",
        "1",
        "--positions",
        "1",
    ])
    .args(extra)
    .env("CCX", ccx)
    .env("TMPDIR", dir.join("tmp"))
    .current_dir(dir)
    .stdin(std::process::Stdio::null());
    c
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn process_runs(pid: &str) -> bool {
    // A zombie has been reaped by nobody yet; it counts as gone only once
    // /proc/PID is gone, and its state is Z before that.
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .is_ok_and(|s| !s.rsplit(") ").next().unwrap_or("").starts_with('Z'))
}

#[test]
fn every_ccx_failure_is_exit_2_naming_the_deck_with_its_last_lines() {
    let dir = scratch("ccx-fails");
    gleason_loaded(&dir);
    std::fs::create_dir_all(dir.join("tmp")).unwrap();
    for (what, body, says) in [
        (
            "exit 0 without results",
            "echo 'Job finished'\nexit 0",
            "exited with status 0",
        ),
        (
            "exit 1 without results",
            "echo ' *ERROR in xxx: no convergence'\nexit 1",
            "exited with status 1",
        ),
        (
            "garbage",
            "head -c 3000 /dev/urandom | tr -dc 'a-z \\n' ; echo; echo LASTGARBAGELINE; exit 0",
            "LASTGARBAGELINE",
        ),
    ] {
        let ccx = fake_ccx(&dir, body);
        let out = fe_command(&dir, &ccx, &[]).output().unwrap();
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{what}: {err}");
        for n in [
            "CalculiX failed on the deck pos01.inp",
            says,
            "wrote no pos01.frd",
            "--keep",
        ] {
            assert!(err.contains(n), "{what}: lacks {n:?}: {err}");
        }
        assert!(
            entries(&dir.join("tmp")).is_empty(),
            "{what}: {:?}",
            entries(&dir.join("tmp"))
        );
        assert!(files_under(&dir.join("out")).is_empty());
    }
    // With --keep the failed deck stays, named.
    let ccx = fake_ccx(&dir, "exit 1");
    let out = fe_command(&dir, &ccx, &["--keep"]).output().unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    let kept = entries(&dir.join("tmp"));
    assert_eq!(kept.len(), 1, "{kept:?}");
    assert!(
        kept[0].starts_with("bevelforge-fe-kept-") && err.contains(&kept[0]),
        "{err}"
    );
    assert!(dir.join("tmp").join(&kept[0]).join("pos01.inp").is_file());
}

#[test]
fn sigterm_and_sigint_stop_ccx_and_remove_the_scratch_and_kill_9_leftovers_go_next_run() {
    let dir = scratch("ccx-signals");
    gleason_loaded(&dir);
    std::fs::create_dir_all(dir.join("tmp")).unwrap();
    let hang = fake_ccx(&dir, "sleep 20 & wait");
    for signal in ["TERM", "INT", "KILL"] {
        let _ = std::fs::remove_file(dir.join("ccx.pid"));
        let mut child = fe_command(&dir, &hang, &[])
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // The fake's PID once it is written whole (a number and a newline).
        let start = Instant::now();
        let ccx_pid: u32 = loop {
            let text = std::fs::read_to_string(dir.join("ccx.pid")).unwrap_or_default();
            if let Some(pid) = text.strip_suffix('\n').and_then(|t| t.parse().ok()) {
                break pid;
            }
            assert!(
                start.elapsed() < Duration::from_secs(120),
                "ccx never started"
            );
            std::thread::sleep(Duration::from_millis(20));
        };
        assert!(ccx_pid > 1);
        let ccx_pid = ccx_pid.to_string();
        let status = std::process::Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let stop = Instant::now();
        let status = child.wait().unwrap();
        assert!(
            stop.elapsed() < Duration::from_secs(5),
            "{signal}: took {:?}",
            stop.elapsed()
        );
        assert_eq!(status.code(), None, "{signal}: ended by the signal");
        if signal == "KILL" {
            // Nothing can clean up after SIGKILL: the scratch stays until
            // the next run (the fake's `sleep 20` ends by itself; nothing
            // here signals a process group).
            assert_eq!(
                entries(&dir.join("tmp")).len(),
                1,
                "{:?}",
                entries(&dir.join("tmp"))
            );
            let quick = fake_ccx(&dir, "exit 1");
            let out = fe_command(&dir, &quick, &[]).output().unwrap();
            assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        } else {
            std::thread::sleep(Duration::from_millis(100));
            assert!(
                !process_runs(&ccx_pid),
                "{signal}: ccx {ccx_pid} still runs"
            );
        }
        assert!(
            entries(&dir.join("tmp")).is_empty(),
            "{signal}: {:?}",
            entries(&dir.join("tmp"))
        );
        assert!(files_under(&dir.join("out")).is_empty());
    }
}

/// SHA-256 of every file of `dir`, by name.
fn digests(dir: &Path) -> Vec<(String, String)> {
    use sha2::Digest;
    let mut v: Vec<(String, String)> = files_under(dir)
        .into_iter()
        .map(|p| {
            let h = sha2::Sha256::digest(std::fs::read(&p).unwrap());
            (
                p.strip_prefix(dir).unwrap().display().to_string(),
                format!("{h:x}"),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn two_writers_of_different_pairs_into_one_name_never_mix_a_folder() {
    let dir = scratch("one-writer");
    let a = template("seed001_17x35.toml");
    let b = a
        .replace("teeth_pinion = 17", "teeth_pinion = 15")
        .replace("teeth_gear = 35", "teeth_gear = 33");
    assert_ne!(a, b);
    std::fs::write(dir.join("a.toml"), &a).unwrap();
    std::fs::write(dir.join("b.toml"), &b).unwrap();
    let write = ["--write", "report,stl"];
    // Each pair alone: the two sets a folder may hold.
    let mut alone = vec![];
    for f in ["a", "b"] {
        let (file, out_dir) = (format!("{f}.toml"), format!("alone-{f}"));
        let out = bevelforge(
            &[&["generate", &file, "--out", &out_dir][..], &write].concat(),
            &dir,
        );
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        alone.push(digests(&dir.join(out_dir).join("seed001_17x35")));
    }
    assert_ne!(alone[0], alone[1]);
    let bin = env!("CARGO_BIN_EXE_bevelforge");
    for round in 0..50 {
        let kids: Vec<_> = ["a.toml", "b.toml"]
            .iter()
            .map(|f| {
                std::process::Command::new(bin)
                    .args(["generate", f, "--out", "out"])
                    .args(write)
                    .current_dir(&dir)
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::null())
                    .spawn()
                    .unwrap()
            })
            .collect();
        for mut k in kids {
            assert!(k.wait().unwrap().success(), "round {round}");
        }
        let now = digests(&dir.join("out/seed001_17x35"));
        assert!(
            now == alone[0] || now == alone[1],
            "round {round}: a mixed folder {now:?}"
        );
        assert_eq!(entries(&dir.join("out")), vec!["seed001_17x35".to_string()]);
    }
}

/// Fills the file system at `dir` until a write fails (a full disk).
fn fill(dir: &Path) {
    use std::io::Write;
    let mut f = std::fs::File::create(dir.join("filler")).unwrap();
    let chunk = vec![0u8; 4096];
    while f.write_all(&chunk).and_then(|()| f.flush()).is_ok() {}
}

#[test]
fn a_full_disk_leaves_no_folder_from_stress_explain_drawing_or_batch() {
    let dir = scratch("full-disk-2");
    std::fs::write(dir.join("s.toml"), template("seed000_miter_stress.toml")).unwrap();
    std::fs::write(dir.join("p.toml"), template("seed001_17x35.toml")).unwrap();
    std::fs::write(
        dir.join("t.csv"),
        "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width\nr1,17,35,3,10\n",
    )
    .unwrap();
    let Some(_fs) = Tmpfs::mount(&dir.join("full"), "size=256k") else {
        return;
    };
    fill(&dir.join("full"));
    for (args, made) in [
        (vec!["stress", "s.toml", "--out", "full/a"], "full/a"),
        (vec!["explain", "p.toml", "--drawing", "full/b/c"], "full/b"),
        (
            vec!["batch", "t.csv", "--out", "full/d", "--write", "report"],
            "full/d",
        ),
    ] {
        let out = bevelforge(&args, &dir);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("the disk is full"), "{args:?}: {err}");
        assert!(!dir.join(made).exists(), "{args:?} left {made}");
        assert_eq!(entries(&dir.join("full")), vec!["filler".to_string()]);
    }
}

#[test]
fn unclear_messages_of_issue_23_name_the_key_as_written() {
    let dir = scratch("messages-23");
    let seed = template("seed001_17x35.toml");
    let write = |name: &str, text: &str| std::fs::write(dir.join(name), text).unwrap();
    // An empty entry in output.formats: the value as written.
    write(
        "f.toml",
        &seed.replace("[output]\n", "[output]\nformats = \"report,\"\n"),
    );
    refused(
        &dir,
        &["generate", "f.toml", "--out", "out"],
        &["output.formats = \"report,\"", "without empty entries"],
        QUICK,
    );
    // A quoted dotted key is one name, not pair.module given twice.
    write("q.toml", &format!("\"pair.module\" = 3\n{seed}"));
    let err = refused(
        &dir,
        &["explain", "q.toml"],
        &["\"pair.module\"", "quoted key"],
        QUICK,
    );
    assert!(!err.contains("two columns"), "{err}");
    // --out on a dangling symbolic link, refused before the build.
    std::os::unix::fs::symlink("nowhere/at/all", dir.join("dangling")).unwrap();
    let err = refused(
        &dir,
        &["generate", "p.toml", "--out", "dangling"],
        &["--out dangling", "symbolic link", "does not exist"],
        Duration::from_secs(2),
    );
    assert!(!err.contains("os error"), "{err}");
    // --out on a virtual file system.
    write("p.toml", &seed);
    refused(
        &dir,
        &["generate", "p.toml", "--out", "/proc/self"],
        &["--out /proc/self", "virtual file system"],
        Duration::from_secs(2),
    );
    // NAME/pair.3mf being a folder names it, not NAME/.
    std::fs::create_dir_all(dir.join("o3/seed001_17x35/pair.3mf/x")).unwrap();
    let out = bevelforge(
        &["generate", "p.toml", "--out", "o3", "--write", "3mf,report"],
        &dir,
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("seed001_17x35/pair.3mf: a folder is in the way"),
        "{err}"
    );
    // fe without [load] says what fe needs, not "the rating (stress, ltca)".
    write("nl.toml", &template("gleason_20x40.toml"));
    let err = refused(
        &dir,
        &["fe", "nl.toml", "--out", "out"],
        &["[load]", "`fe` takes its torque"],
        QUICK,
    );
    assert!(!err.contains("stress, ltca"), "{err}");
    // A batch does not read output.formats, so a bad one fails no row.
    write(
        "t.csv",
        "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width,output.formats\nr1,17,35,3,10,nonsense\n",
    );
    let out = bevelforge(
        &["batch", "t.csv", "--out", "ob", "--write", "report"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(dir.join("ob/r1/report.json").is_file());
    // web_thickness alone (the default rim of 2 modules leaves no recess
    // on seed 001's pinion: the rim's inner radius 8.58 mm is inside the
    // hub's 12 mm) is named as written, not as pinion.rim_thickness.
    write(
        "w.toml",
        &seed.replace("[pinion]\n", "[pinion]\nweb_thickness = 1.0\n"),
    );
    refused(
        &dir,
        &["generate", "w.toml", "--out", "out"],
        &[
            "pinion.web_thickness (with the default pinion.rim_thickness",
            "leaves no recess",
        ],
        QUICK,
    );
}

#[test]
fn a_tiny_stiction_velocity_budget_refusal_names_it() {
    let dir = scratch("stiction");
    let text = template("seed000_multibody.toml").replace(
        "friction_dynamic = 0.05\n",
        "friction_dynamic = 0.05\nstiction_velocity = 1e-9\nfriction_transition_velocity = 1e-8\n",
    );
    std::fs::write(dir.join("m.toml"), text).unwrap();
    refused(
        &dir,
        &["simulate", "m.toml", "--model", "multibody", "--out", "out"],
        &[
            "simulation.stiction_velocity",
            "above the budget of 200000 steps",
        ],
        QUICK,
    );
}
