//! The refactoring guard: every template through every subcommand that
//! applies to it, and a SHA-256 of every non-plot output file (and of the
//! printed report) compared with tests/data/output_hashes.txt, the list made
//! from main before the job layer was split out. A refactor must leave these
//! bytes alone; a change that means to alter them regenerates the list with
//!
//!     BEVELFORGE_UPDATE_HASHES=1 cargo test --release --locked --test it outputs_unchanged::
//!
//! and says why in its commit message.
//!
//! Plots and drawings (.svg) are left out: they are meant to change with the
//! chart work. `check` runs at a 0.25 deg roll step instead of the default
//! 0.05 deg (a fifth of the positions, the same code) to keep the guard's CI
//! cost small.

use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const LIST: &str = "tests/data/output_hashes.txt";

/// The subcommand runs that apply to a template, from the sections it has.
fn runs(text: &str, name: &str) -> Vec<(&'static str, Vec<String>)> {
    let table: toml::Table = text.parse().expect("templates parse");
    let has = |s: &str| table.contains_key(s);
    let mut runs: Vec<(&'static str, Vec<String>)> = vec![
        ("generate", vec!["generate".into()]),
        (
            "check",
            vec!["check".into(), "--step-deg".into(), "0.25".into()],
        ),
    ];
    if has("load") {
        runs.push(("stress", vec!["stress".into()]));
        runs.push(("ltca", vec!["ltca".into()]));
    }
    if has("simulation") {
        let model = if name.contains("multibody") {
            "multibody"
        } else {
            "lumped"
        };
        runs.push((
            "simulate",
            vec!["simulate".into(), "--model".into(), model.into()],
        ));
    }
    if has("stated") {
        // Refused as written (its contradictions); built as the README says.
        for (_, args) in &mut runs {
            args.push("--trust".into());
            args.push("stated".into());
        }
    }
    runs
}

fn sha256(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .fold(String::new(), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

/// Every pair template (batch tables have no [pair]).
fn templates() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(crate::helpers::repo().join("templates"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .filter(|p| {
            std::fs::read_to_string(p)
                .unwrap()
                .parse::<toml::Table>()
                .is_ok_and(|t| t.contains_key("pair"))
        })
        .collect();
    out.sort();
    out
}

/// Where `text` shows Rust's Debug form of a struct (issue 28: the
/// multibody header printed `Recurdyn { k: 10000.0, ...}`): a `{`, maybe
/// whitespace, a field name and a `:` (not `::`). JSON's keys are quoted
/// and SVG style rules are left out, so neither matches.
fn debug_text(text: &str) -> Option<String> {
    let mut text = text.to_string();
    while let (Some(a), Some(b)) = (text.find("<style"), text.find("</style>")) {
        if b < a {
            break;
        }
        text.replace_range(a..b + "</style>".len(), "");
    }
    let bytes = text.as_bytes();
    for (i, _) in text.match_indices('{') {
        let mut j = i + 1;
        while j < bytes.len() && bytes[j].is_ascii_whitespace() {
            j += 1;
        }
        let start = j;
        while j < bytes.len() && (bytes[j].is_ascii_alphanumeric() || bytes[j] == b'_') {
            j += 1;
        }
        let named = j > start && !bytes[start].is_ascii_digit();
        if named && bytes.get(j) == Some(&b':') && bytes.get(j + 1) != Some(&b':') {
            let end = (j + 40).min(text.len());
            let end = (end..=text.len())
                .find(|&e| text.is_char_boundary(e))
                .unwrap();
            return Some(text[i..end].to_string());
        }
    }
    None
}

#[test]
fn debug_text_is_recognised() {
    assert!(debug_text("law Recurdyn { k: 10000.0, c: 1.0 }").is_some());
    assert!(debug_text("Foo {\n    bar: 1,\n}").is_some());
    assert!(debug_text("{\n  \"k\": 1.0\n}").is_none());
    assert!(debug_text("<style>.a { stroke: #000; }</style><text>0</text>").is_none());
    assert!(debug_text("OUT/NAME/{pinion,gear}.step and {crate::x}").is_none());
}

/// The list's lines for one template: exit code, printed report (with the
/// scratch folder written as OUT) and one line per non-plot file. Every
/// output (plots included) is also searched for Debug text; what is found
/// goes to `debug`.
fn hash_lines(template: &Path, root: &Path, debug: &mut Vec<String>) -> Vec<String> {
    let name = template.file_stem().unwrap().to_string_lossy().to_string();
    let text = std::fs::read_to_string(template).unwrap();
    let rel = format!("templates/{name}.toml");
    let mut lines = vec![];
    for (command, args) in runs(&text, &name) {
        let dir = root.join(&name).join(command);
        std::fs::create_dir_all(&dir).unwrap();
        let mut full: Vec<&str> = vec![args[0].as_str(), rel.as_str()];
        full.extend(args[1..].iter().map(String::as_str));
        let (out, dir) = crate::helpers::run_into(&dir, &full);
        let key = format!("{name}/{command}");
        lines.push(format!("{key} exit {}", out.status.code().unwrap_or(-1)));
        let stdout = String::from_utf8_lossy(&out.stdout).replace(&*dir.to_string_lossy(), "OUT");
        lines.push(format!("{key}/stdout {}", sha256(stdout.as_bytes())));
        let stderr = String::from_utf8_lossy(&out.stderr);
        for (what, text) in [("stdout", &*stdout), ("stderr", &*stderr)] {
            if let Some(d) = debug_text(text) {
                debug.push(format!("{key} {what}: {d}"));
            }
        }
        for file in crate::helpers::files_under(&dir) {
            if let Ok(text) = std::fs::read_to_string(&file) {
                if let Some(d) = debug_text(&text) {
                    debug.push(format!("{key} {}: {d}", file.display()));
                }
            }
            if file.extension().is_some_and(|e| e == "svg") {
                continue;
            }
            let rel = file
                .strip_prefix(&dir)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            lines.push(format!(
                "{key}/{rel} {}",
                sha256(&std::fs::read(&file).unwrap())
            ));
        }
    }
    lines
}

#[test]
fn every_templates_outputs_are_byte_for_byte_the_listed_ones() {
    let root = crate::helpers::scratch("outputs-unchanged", "all");
    let mut lines = vec![];
    let mut debug = vec![];
    for t in templates() {
        lines.extend(hash_lines(&t, &root, &mut debug));
    }
    assert!(
        debug.is_empty(),
        "Debug text of an internal type in the outputs:\n{}",
        debug.join("\n")
    );
    let now = lines.join("\n") + "\n";
    let list = crate::helpers::repo().join(LIST);
    if std::env::var_os("BEVELFORGE_UPDATE_HASHES").is_some() {
        std::fs::write(&list, &now).unwrap();
        return;
    }
    let before = std::fs::read_to_string(&list).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (make it with BEVELFORGE_UPDATE_HASHES=1)",
            list.display()
        )
    });
    let old: Vec<&str> = before.lines().collect();
    let new: Vec<&str> = now.lines().collect();
    let gone: Vec<&&str> = old.iter().filter(|l| !new.contains(l)).collect();
    let added: Vec<&&str> = new.iter().filter(|l| !old.contains(l)).collect();
    assert!(
        gone.is_empty() && added.is_empty(),
        "outputs differ from {LIST}\nlisted, not produced now:\n{}\nproduced now, not listed:\n{}",
        gone.iter()
            .map(|l| format!("  {l}"))
            .collect::<Vec<_>>()
            .join("\n"),
        added
            .iter()
            .map(|l| format!("  {l}"))
            .collect::<Vec<_>>()
            .join("\n"),
    );
}
