//! What the integration tests share: the repository, the templates, fresh
//! scratch folders under target/, running the real binary, and the one
//! check of a refusal (exit 2, the message naming what is wrong, no panic,
//! nothing written).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The repository root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The text of `templates/NAME`.
pub fn template(name: &str) -> String {
    std::fs::read_to_string(repo().join("templates").join(name)).unwrap()
}

/// An empty folder target/<suite>/<tag>, made afresh.
pub fn scratch(suite: &str, tag: &str) -> PathBuf {
    let dir = repo().join("target").join(suite).join(tag);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `bevelforge ARGS` in `cwd`.
pub fn bevelforge(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

/// Runs `bevelforge ARGS --out DIR` from the repository root; returns the
/// output and DIR.
pub fn run_into(dir: &Path, args: &[&str]) -> (Output, PathBuf) {
    let out = Command::new(env!("CARGO_BIN_EXE_bevelforge"))
        .args(args)
        .arg("--out")
        .arg(dir)
        .current_dir(repo())
        .output()
        .unwrap();
    (out, dir.to_path_buf())
}

/// Runs `bevelforge ARGS` in `dir` and asserts a refusal: exit code 2, a
/// message holding every one of `needles`, no panic, and nothing written
/// under `dir/out`. Returns the message.
pub fn refused(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let out = bevelforge(args, dir);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{args:?}: exit code; stderr: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "{args:?}: message lacks {n:?}: {err}");
    }
    assert!(!err.contains("panicked"), "{args:?}: panic: {err}");
    assert!(
        files_under(&dir.join("out")).is_empty(),
        "{args:?} wrote {:?}",
        files_under(&dir.join("out"))
    );
    err
}

/// Files under `dir`, recursively, sorted.
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = vec![];
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(files_under(&p));
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// A marked-partial time history: a header, more than ten rows, each row
/// with the header's column count, a final newline, and the last row at
/// time `t` (the first column), the time the run reached.
pub fn assert_whole_rows_ending_at(csv: &str, t: f64) {
    let mut lines = csv.lines();
    let columns = lines.next().unwrap().split(',').count();
    let rows: Vec<&str> = lines.collect();
    assert!(rows.len() > 10, "{} rows", rows.len());
    for row in &rows {
        assert_eq!(row.split(',').count(), columns, "{row}");
    }
    assert!(csv.ends_with('\n'));
    let last: f64 = rows
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(last, t);
}

/// The interop venv's python (OpenCascade, trimesh, lib3mf), created once
/// per test run by tools/ensure_venv.sh, which prints its path last.
pub fn venv_python() -> &'static Path {
    static PY: OnceLock<PathBuf> = OnceLock::new();
    PY.get_or_init(|| {
        let out = Command::new("bash")
            .arg(repo().join("tools/ensure_venv.sh"))
            .output()
            .expect("tools/ensure_venv.sh runs");
        assert!(
            out.status.success(),
            "ensure_venv failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        PathBuf::from(
            text.lines()
                .last()
                .expect("ensure_venv prints the python path")
                .trim(),
        )
    })
}
