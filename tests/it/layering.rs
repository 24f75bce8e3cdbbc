//! The layering, checked: every `crate::` path in src/ must point to the
//! module's own layer or one below it, and no module outside the layers
//! tagged (I/O) may touch the file system, print or exit. The layer order
//! is read from ARCHITECTURE.md (between `<!-- layers -->` and
//! `<!-- /layers -->`, top layer first), so it lives in one place.
//!
//! Arrows between files are checked too: no two files may use each other
//! (a circle, through `crate::` or `super::` paths), even inside one layer.
//!
//! What is scanned: every .rs file under src/ except test modules (files
//! named tests.rs or inside a `tests/` folder, and everything after a
//! file's first `#[cfg(test)]` line), with `//` comments removed.

use crate::helpers::repo;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Modules every layer may use, which are not in the order themselves; they
/// may use no layer at all (an arrow from them into any layer points up).
const BESIDE: &[&str] = &["error"];

/// Items the crate root re-exports, with the module they live in (an arrow
/// to `crate::Error` is an arrow to `jobs`).
const ROOT_ITEMS: &[(&str, &str)] = &[("Error", "jobs")];

/// Documented exceptions (see ARCHITECTURE.md), as (file under src/, what
/// it may do). None today: the FE job and its `ccx` runner moved into
/// `jobs/`; a new entry needs its reason beside it.
const ALLOWED_IO: &[&str] = &[];
const ALLOWED_ARROWS: &[(&str, &str)] = &[];

/// Circles between two files still to be untangled, each with its reason.
/// `fe/report.rs` assembles the FE files and calls `fe/plot.rs`, which
/// reads `FeReport` from it: landed by issue 22 while this check was
/// written; the fix is the files' assembly in a third file (`fe/files.rs`).
const ALLOWED_CIRCLES: &[(&str, &str)] = &[("fe/plot.rs", "fe/report.rs")];

/// What an analysis (or geometry) module may not contain.
const FORBIDDEN: &[&str] = &[
    "std::fs",
    "fs::",
    "File::",
    "println!",
    "eprintln!",
    "print!",
    "eprint!",
    "std::process",
    "stdout()",
    "stderr()",
];

struct Layers {
    /// Module -> layer rank (0 is the bottom).
    rank: BTreeMap<String, usize>,
    /// Modules of the layers tagged (I/O).
    io: Vec<String>,
}

fn parse_layers(md: &str) -> Layers {
    let start = md
        .find("<!-- layers -->")
        .expect("ARCHITECTURE.md has <!-- layers -->");
    let end = md
        .find("<!-- /layers -->")
        .expect("ARCHITECTURE.md has <!-- /layers -->");
    let lines: Vec<&str> = md[start..end]
        .lines()
        .skip(1)
        .filter(|l| l.starts_with("- "))
        .collect();
    let n = lines.len();
    let mut rank = BTreeMap::new();
    let mut io = vec![];
    for (i, line) in lines.iter().enumerate() {
        let head = line.split(':').next().unwrap();
        let tagged = head.contains("(I/O)");
        for (k, part) in head.split('`').enumerate() {
            if k % 2 == 1 {
                rank.insert(part.to_string(), n - 1 - i);
                if tagged {
                    io.push(part.to_string());
                }
            }
        }
    }
    Layers { rank, io }
}

/// The source files of src/, relative paths, test modules left out.
fn sources(dir: &Path, base: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "tests") {
                sources(&p, base, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs")
            && p.file_name().is_some_and(|n| n != "tests.rs")
        {
            out.push(p.strip_prefix(base).unwrap().to_path_buf());
        }
    }
}

/// The code of a file: up to its first `#[cfg(test)]`, comments removed.
fn code(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let code = match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        };
        out.push_str(code);
        out.push('\n');
    }
    out
}

fn ident(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The top-level modules a file's code names through `crate::`, including
/// `use crate::{a, b::c}` groups.
fn used_modules(code: &str) -> Vec<String> {
    let mut out = vec![];
    for (i, _) in code.match_indices("crate::") {
        if i > 0 {
            let before = code[..i].chars().next_back().unwrap();
            if before.is_ascii_alphanumeric() || before == '_' {
                continue; // e.g. `bevelforge_crate::`
            }
        }
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 0usize;
            let mut item_start = true;
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        item_start = true;
                        continue;
                    }
                    _ => {}
                }
                if item_start && depth == 0 && (c.is_ascii_alphabetic() || c == '_') {
                    out.push(ident(&group[k..]).to_string());
                    item_start = false;
                }
            }
        } else {
            out.push(ident(rest).to_string());
        }
    }
    out
}

/// The module a `crate::NAME` names: NAME itself, or the home of a root
/// re-export ([`ROOT_ITEMS`]).
fn root_item(name: &str) -> &str {
    ROOT_ITEMS
        .iter()
        .find(|(item, _)| *item == name)
        .map_or(name, |(_, home)| home)
}

fn module_of(rel: &Path) -> String {
    let first = rel
        .components()
        .next()
        .unwrap()
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

/// Every violation in src/ under `layers`.
fn violations(layers: &Layers, src: &Path) -> Vec<String> {
    let mut files = vec![];
    sources(src, src, &mut files);
    files.sort();
    let mut bad = vec![];
    for rel in files {
        let key = rel.to_string_lossy().replace('\\', "/");
        if key == "lib.rs" || key == "main.rs" {
            continue;
        }
        let module = module_of(&rel);
        if BESIDE.contains(&module.as_str()) {
            let code = code(&std::fs::read_to_string(src.join(&rel)).unwrap());
            for used in used_modules(&code) {
                let used = root_item(&used);
                if used != module && layers.rank.contains_key(used) {
                    bad.push(format!(
                        "src/{key}: `{module}` stands beside the layers (every module uses it) and may use none of them, but uses `crate::{used}` (an arrow from `{module}` points up)"
                    ));
                }
            }
            continue;
        }
        let Some(&own) = layers.rank.get(&module) else {
            bad.push(format!(
                "src/{key}: module `{module}` is in no layer of ARCHITECTURE.md"
            ));
            continue;
        };
        let code = code(&std::fs::read_to_string(src.join(&rel)).unwrap());
        for used in used_modules(&code) {
            let used = root_item(&used).to_string();
            if used == module || BESIDE.contains(&used.as_str()) {
                continue;
            }
            if ALLOWED_ARROWS.contains(&(key.as_str(), used.as_str())) {
                continue;
            }
            match layers.rank.get(&used) {
                Some(&r) if r <= own => {}
                Some(_) => bad.push(format!(
                    "src/{key}: `{module}` uses `crate::{used}`, a layer above it (an arrow only points down)"
                )),
                None => bad.push(format!(
                    "src/{key}: uses `crate::{used}`, which is in no layer of ARCHITECTURE.md"
                )),
            }
        }
        if !layers.io.contains(&module) && !ALLOWED_IO.contains(&key.as_str()) {
            for f in FORBIDDEN {
                if code.contains(f) {
                    bad.push(format!(
                        "src/{key}: `{module}` is not an (I/O) layer but contains `{f}` (analyses do no file system, printing or exit; the job layer does)"
                    ));
                }
            }
        }
    }
    bad
}

/// The module path of a source file: `jobs/simulate.rs` is
/// `["jobs", "simulate"]`, `pair/mod.rs` is `["pair"]`.
fn module_path(rel: &str) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .trim_end_matches(".rs")
        .split('/')
        .map(str::to_string)
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// The paths a file's code names from the crate root, each as its
/// segments: `crate::a::b::C` and `super::b` (resolved against the file's
/// own module), with `{..}` groups expanded one level.
fn used_paths(code: &str, own: &[String]) -> Vec<Vec<String>> {
    let segments = |s: &str| -> Vec<String> {
        let mut out = vec![];
        let mut rest = s;
        loop {
            let id = ident(rest);
            if id.is_empty() {
                break;
            }
            out.push(id.to_string());
            match rest[id.len()..].strip_prefix("::") {
                Some(r) => rest = r,
                None => break,
            }
        }
        out
    };
    let mut out = vec![];
    for (root, prefix) in [
        (vec![], "crate::"),
        (own[..own.len() - 1].to_vec(), "super::"),
    ] {
        for (i, _) in code.match_indices(prefix) {
            if i > 0 {
                let before = code[..i].chars().next_back().unwrap();
                if before.is_ascii_alphanumeric() || before == '_' || before == ':' {
                    continue;
                }
            }
            let rest = &code[i + prefix.len()..];
            let mut base = root.clone();
            let head = segments(rest);
            let after = &rest[head.iter().map(|h| h.len() + 2).sum::<usize>()..];
            base.extend(head.iter().cloned());
            if let Some(group) = after.strip_prefix('{').or(rest.strip_prefix('{')) {
                let inner = &group[..group.find('}').unwrap_or(group.len())];
                for item in inner.split(',') {
                    let mut p = base.clone();
                    p.extend(segments(item.trim()));
                    out.push(p);
                }
            } else {
                out.push(base);
            }
        }
    }
    out
}

/// Every pair of files under `src` that use each other, as
/// "src/a.rs <-> src/b.rs" lines.
fn file_circles(src: &Path) -> Vec<String> {
    let mut files = vec![];
    sources(src, src, &mut files);
    let keys: Vec<String> = files
        .iter()
        .map(|f| f.to_string_lossy().replace('\\', "/"))
        .collect();
    let by_path: BTreeMap<Vec<String>, String> =
        keys.iter().map(|k| (module_path(k), k.clone())).collect();
    let mut arrows = std::collections::BTreeSet::new();
    for key in &keys {
        let own = module_path(key);
        if own.is_empty() {
            continue; // lib.rs, main.rs
        }
        let code = code(&std::fs::read_to_string(src.join(key)).unwrap());
        for path in used_paths(&code, &own) {
            // The longest prefix of the path that is a file is the file used.
            let target = (1..=path.len()).rev().find_map(|n| by_path.get(&path[..n]));
            if let Some(t) = target {
                if t != key {
                    arrows.insert((key.clone(), t.clone()));
                }
            }
        }
    }
    arrows
        .iter()
        .filter(|(a, b)| a < b && arrows.contains(&(b.clone(), a.clone())))
        .filter(|(a, b)| !ALLOWED_CIRCLES.contains(&(a.as_str(), b.as_str())))
        .map(|(a, b)| format!("src/{a} <-> src/{b}: the two files use each other (move what both need into a third, lower file)"))
        .collect()
}

#[test]
fn no_two_files_use_each_other() {
    let circles = file_circles(&repo().join("src"));
    assert!(
        circles.is_empty(),
        "circles between files:\n{}",
        circles.join("\n")
    );
}

// The circle finder on made-up sources: `a` and `b` use each other through
// `crate::` and `super::` (one in a group); `c` uses `a` one way only.
#[test]
fn the_checker_finds_a_circle_between_two_files() {
    let dir = std::env::temp_dir().join(format!("layering-circle-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("jobs")).unwrap();
    std::fs::write(
        dir.join("jobs/mod.rs"),
        "pub mod a;\npub mod b;\npub mod c;\n",
    )
    .unwrap();
    std::fs::write(dir.join("jobs/a.rs"), "use crate::jobs::b::Thing;\n").unwrap();
    std::fs::write(dir.join("jobs/b.rs"), "use super::{c, a::helper};\n").unwrap();
    std::fs::write(dir.join("jobs/c.rs"), "use super::a::helper;\n").unwrap();
    let circles = file_circles(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(circles.len(), 1, "{circles:#?}");
    assert!(
        circles[0].starts_with("src/jobs/a.rs <-> src/jobs/b.rs"),
        "{}",
        circles[0]
    );
}

#[test]
fn every_arrow_points_down_and_analyses_do_no_io() {
    let md = std::fs::read_to_string(repo().join("ARCHITECTURE.md")).unwrap();
    let layers = parse_layers(&md);
    let bad = violations(&layers, &repo().join("src"));
    assert!(bad.is_empty(), "layering violations:\n{}", bad.join("\n"));
}

#[test]
fn every_module_of_lib_rs_has_a_layer() {
    let md = std::fs::read_to_string(repo().join("ARCHITECTURE.md")).unwrap();
    let layers = parse_layers(&md);
    let lib = std::fs::read_to_string(repo().join("src/lib.rs")).unwrap();
    let missing: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';').trim())
        .filter(|m| !layers.rank.contains_key(*m) && !BESIDE.contains(m) && !m.contains('{'))
        .collect();
    assert!(missing.is_empty(), "modules without a layer: {missing:?}");
}

// The checker itself, on made-up sources: an upward arrow and I/O in an
// analysis are found, a downward arrow and a grouped use are read right.
#[test]
fn the_checker_finds_an_upward_arrow_and_io() {
    let md = "<!-- layers -->\n- `jobs` **(I/O)**: top\n- `stress`: analysis\n- `spec`: bottom\n<!-- /layers -->\n";
    let layers = parse_layers(md);
    let dir = std::env::temp_dir().join(format!("layering-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("stress")).unwrap();
    std::fs::create_dir_all(dir.join("jobs")).unwrap();
    std::fs::write(
        dir.join("stress/mod.rs"),
        "use crate::{spec::PairSpec, jobs::x};\n// crate::jobs in a comment is fine\nfn f() { println!(\"x\"); }\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("jobs/mod.rs"),
        "use crate::stress::rate;\nfn g() { std::fs::read(\"a\"); }\n",
    )
    .unwrap();
    // `error` beside the layers naming an analysis's type, and an analysis
    // returning the jobs' `crate::Error`: both point up.
    std::fs::write(
        dir.join("error.rs"),
        "pub enum E { Stress(crate::stress::StressError) }\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("stress/rate.rs"),
        "fn r() -> Result<(), crate::Error> { Ok(()) }\n",
    )
    .unwrap();
    let bad = violations(&layers, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(bad.len(), 4, "{bad:#?}");
    assert!(
        bad[0].contains("src/error.rs") && bad[0].contains("an arrow from `error` points up"),
        "{}",
        bad[0]
    );
    assert!(
        bad[3].contains("src/stress/rate.rs") && bad[3].contains("`stress` uses `crate::jobs`"),
        "{}",
        bad[3]
    );
    let bad = bad[1..3].to_vec();
    assert!(bad[0].contains("`stress` uses `crate::jobs`"), "{}", bad[0]);
    assert!(
        bad[1].contains("src/stress/mod.rs") && bad[1].contains("println!"),
        "{}",
        bad[1]
    );
}
