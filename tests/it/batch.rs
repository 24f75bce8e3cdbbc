//! `bevelforge batch` as a user meets it, through the real binary: a table
//! with bad rows writes every good row and reports the bad ones by field;
//! the TOML list form; `--resume` skips what is up to date and rewrites
//! nothing; shards cover every row once and merge into the unsharded
//! summary; an unreadable table exits 2 naming the column.

use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Output;

use crate::helpers::{bevelforge, repo, scratch};

use std::time::SystemTime;

/// Where this file's scratch folders go, under target/.
const SUITE: &str = "batch-tests";

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn summary(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn rows(summary: &Value) -> &Vec<Value> {
    summary["rows"].as_array().unwrap()
}

/// The names in a folder, sorted (hidden files included).
fn names_in(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

fn set(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

const STAMP: &str = ".bevelforge-batch.json";

/// Pitch angles (deg) and outer cone distance (mm) of a 90-degree pair by
/// the textbook formulas: tan d1 = z1/z2, Re = m z2 / (2 sin d2).
fn hand_cone(z1: u32, z2: u32, m: f64) -> (f64, f64, f64) {
    let d1 = (z1 as f64 / z2 as f64).atan();
    let d2 = std::f64::consts::FRAC_PI_2 - d1;
    let re = m * z2 as f64 / (2.0 * d2.sin());
    (d1.to_degrees(), d2.to_degrees(), re)
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * b.abs().max(1.0),
        "{what}: {a} vs hand value {b}"
    );
}

const HEADER: &str = "name,pair.teeth_pinion,pair.teeth_gear,pair.module,pair.face_width,pair.pressure_angle,pair.tooth_system,pinion.bore\n";

/// A good, cheap row: small tooth counts (free of undercut at 25 deg
/// pressure angle from 12 pinion teeth), face width a quarter of Re.
fn good_row(name: &str, z1: u32, z2: u32, m: f64) -> String {
    let (_, _, re) = hand_cone(z1, z2, m);
    let b = (re / 4.0 * 10.0).floor() / 10.0;
    format!("{name},{z1},{z2},{m},{b},25,,\n")
}

#[test]
fn fifty_rows_with_five_bad_ones() {
    let dir = scratch(SUITE, "fifty");
    let mut table = String::from(HEADER);
    // 1-based row number -> (field the error must name)
    let bad: [(usize, &str, &str); 5] = [
        (4, "bad_module,12,24,-2,5,25,,\n", "pair.module"),
        (13, "", "pair.face_width"), // filled in below: b beyond Re
        (22, "bad_system,12,24,2,5,25,hypoid,\n", "pair.tooth_system"),
        (31, "bad_teeth,4,24,2,5,25,,\n", "pair.teeth_pinion"),
        (47, "bad_bore,12,24,2,5,25,,100\n", "pinion.bore"),
    ];
    let (_, _, re_wide) = hand_cone(12, 24, 2.0);
    let mut expected = Vec::new(); // (row, name, z1, z2, m)
    for row in 1..=50usize {
        if let Some((_, line, _)) = bad.iter().find(|(r, _, _)| *r == row) {
            if line.is_empty() {
                table.push_str(&format!("bad_face,12,24,2,{},25,,\n", re_wide + 1.0));
            } else {
                table.push_str(line);
            }
            continue;
        }
        let z1 = 12 + (row % 5) as u32;
        let z2 = z1 + 3 + (row % 7) as u32;
        let m = [1.5, 2.0, 2.5][row % 3];
        // Every tenth row leaves its name empty: it gets row-NNNN.
        let name = if row % 10 == 0 {
            String::new()
        } else {
            format!("p{row:02}_{z1}x{z2}")
        };
        table.push_str(&good_row(&name, z1, z2, m));
        let folder = if name.is_empty() {
            format!("row-{row:04}")
        } else {
            name
        };
        expected.push((row, folder, z1, z2, m));
    }
    std::fs::write(dir.join("family.csv"), table).unwrap();

    let out = bevelforge(
        &["batch", "family.csv", "--out", "out", "--jobs", "2"],
        &dir,
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "exit code; stderr: {err}");
    assert!(err.contains("5 of 50 rows failed"), "{err}");
    assert!(!err.contains("panicked"), "{err}");

    let s = summary(&dir.join("out/batch-summary.json"));
    assert_eq!(rows(&s).len(), 50);
    assert_eq!(s["table_rows"], 50);
    assert_eq!(s["counts"]["ok"], 45);
    assert_eq!(s["counts"]["error"], 5);
    let all_files = set(&[
        "pinion.step",
        "gear.step",
        "pair.step",
        "pair.3mf",
        "pinion.stl",
        "gear.stl",
        "report.json",
        "pinion.svg",
        "gear.svg",
        STAMP,
    ]);
    for (row, folder, z1, z2, m) in &expected {
        let line = &rows(&s)[row - 1];
        assert_eq!(line["row"], *row as u64);
        assert_eq!(line["name"], folder.as_str());
        assert_eq!(line["status"], "ok", "row {row}: {line}");
        let (d1, d2, re) = hand_cone(*z1, *z2, *m);
        close(line["pitch_angle_pinion_deg"].as_f64().unwrap(), d1, "d1");
        close(line["pitch_angle_gear_deg"].as_f64().unwrap(), d2, "d2");
        close(line["outer_cone_distance_mm"].as_f64().unwrap(), re, "Re");
        let fit = line["fit_bound_um"].as_f64().unwrap();
        assert!(fit > 0.0 && fit <= 0.1, "row {row}: fit {fit} um");
        let path = dir.join("out").join(folder);
        assert_eq!(names_in(&path), all_files, "row {row}");
        // Binary STL: 84 header bytes and 50 per triangle.
        for member in ["pinion", "gear"] {
            let triangles = line[format!("triangles_{member}")].as_u64().unwrap();
            let bytes = std::fs::metadata(path.join(format!("{member}.stl")))
                .unwrap()
                .len();
            assert_eq!(bytes, 84 + 50 * triangles, "row {row} {member}.stl");
        }
    }
    for (row, _, field) in bad {
        let line = &rows(&s)[row - 1];
        assert_eq!(line["status"], "error", "row {row}");
        let message = line["error"].as_str().unwrap();
        assert!(
            message.contains(field),
            "row {row}: {message} lacks {field}"
        );
        assert!(line["folder"].is_null());
        assert!(!dir
            .join("out")
            .join(line["name"].as_str().unwrap())
            .exists());
    }
    // 45 folders and the two summaries, nothing else (no temporary folder).
    let listing = names_in(&dir.join("out"));
    assert_eq!(listing.len(), 47, "{listing:?}");

    // The CSV summary holds the same rows.
    let mut reader = csv::Reader::from_path(dir.join("out/batch-summary.csv")).unwrap();
    let header = reader.headers().unwrap().clone();
    let status = header.iter().position(|h| h == "status").unwrap();
    let error = header.iter().position(|h| h == "error").unwrap();
    let records: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(records.len(), 50);
    assert_eq!(&records[3][status], "error");
    assert!(records[3][error].contains("pair.module"));
    assert_eq!(&records[0][status], "ok");
}

#[test]
fn the_toml_list_form() {
    let dir = scratch(SUITE, "toml");
    let table = r#"
[[row]]
name = "first"
[row.pair]
teeth_pinion = 16
teeth_gear = 23
module = 2.0
face_width = 6.0
pressure_angle = "22d30m"

[[row]]                 # no name: the folder is row-0002
[row.pair]
teeth_pinion = 12
teeth_gear = 12
module = 2.5
face_width = 5.0
pressure_angle = 25
[row.gear]
bore = 8.0

[[row]]
name = "too_few_teeth"
[row.pair]
teeth_pinion = 3
teeth_gear = 12
module = 2.5
face_width = 5.0

[[row]]
name = "First"          # the folder of row 1 (names are compared ignoring case)
[row.pair]
teeth_pinion = 16
teeth_gear = 23
module = 2.0
face_width = 6.0
"#;
    std::fs::write(dir.join("family.toml"), table).unwrap();
    let out = bevelforge(
        &["batch", "family.toml", "--out", "out", "--write", "report"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let s = summary(&dir.join("out/batch-summary.json"));
    let names: Vec<&str> = rows(&s)
        .iter()
        .map(|l| l["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["first", "row-0002", "too_few_teeth", "First"]);
    assert_eq!(s["write"], "report");
    for (index, (z1, z2, m)) in [(16, 23, 2.0), (12, 12, 2.5)].into_iter().enumerate() {
        let line = &rows(&s)[index];
        assert_eq!(line["status"], "ok", "{line}");
        let (_, _, re) = hand_cone(z1, z2, m);
        close(line["outer_cone_distance_mm"].as_f64().unwrap(), re, "Re");
        let folder = dir.join("out").join(names[index]);
        assert_eq!(names_in(&folder), set(&["report.json", STAMP]));
        let report = summary(&folder.join("report.json"));
        assert_eq!(report["name"], names[index]);
    }
    // 22d30m read as 22.5 degrees.
    let report = summary(&dir.join("out/first/report.json"));
    close(
        report["design"]["pressure_angle"].as_f64().unwrap(),
        22.5f64.to_radians(),
        "pressure angle",
    );
    assert_eq!(rows(&s)[1]["teeth_gear"], 12);
    let error = rows(&s)[2]["error"].as_str().unwrap();
    assert!(error.contains("pair.teeth_pinion = 3"), "{error}");
    assert!(!dir.join("out/too_few_teeth").exists());
    let duplicate = rows(&s)[3]["error"].as_str().unwrap();
    assert!(duplicate.contains("already used by row 1"), "{duplicate}");
    // Row 1's folder is still row 1's.
    assert_eq!(
        summary(&dir.join("out/first/report.json"))["input"]["pair"]["teeth_pinion"],
        16
    );
}

fn mtimes_and_bytes(dir: &Path) -> Vec<(PathBuf, SystemTime, Vec<u8>)> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files.extend(mtimes_and_bytes(&path));
        } else {
            let modified = std::fs::metadata(&path).unwrap().modified().unwrap();
            let bytes = std::fs::read(&path).unwrap();
            files.push((path, modified, bytes));
        }
    }
    files.sort_by(|a, b| a.0.cmp(&b.0));
    files
}

#[test]
fn resume_skips_what_is_up_to_date() {
    let dir = scratch(SUITE, "resume");
    let mut table = String::from(HEADER);
    for (i, (z1, z2)) in [(12, 15), (13, 17), (14, 19), (15, 21)]
        .into_iter()
        .enumerate()
    {
        table.push_str(&good_row(&format!("r{i}"), z1, z2, 2.0));
    }
    std::fs::write(dir.join("t.csv"), &table).unwrap();
    let args = [
        "batch",
        "t.csv",
        "--out",
        "out",
        "--write",
        "stl,report",
        "--resume",
    ];
    let first = bevelforge(&args, &dir);
    assert_eq!(first.status.code(), Some(0), "{}", stderr(&first));
    let first_summary = summary(&dir.join("out/batch-summary.json"));
    let folders: Vec<PathBuf> = (0..4).map(|i| dir.join(format!("out/r{i}"))).collect();
    let before: Vec<_> = folders.iter().map(|f| mtimes_and_bytes(f)).collect();
    assert_eq!(
        names_in(&folders[0]),
        set(&["pinion.stl", "gear.stl", "report.json", STAMP])
    );

    let second = bevelforge(&args, &dir);
    assert_eq!(second.status.code(), Some(0), "{}", stderr(&second));
    let s = summary(&dir.join("out/batch-summary.json"));
    assert_eq!(s["counts"]["skipped"], 4);
    for (line, old) in rows(&s).iter().zip(rows(&first_summary)) {
        assert_eq!(line["status"], "skipped");
        // A skipped row still reports every number of the run that built it.
        let mut as_built = line.clone();
        as_built["status"] = "ok".into();
        assert_eq!(&as_built, old);
    }
    for (folder, old) in folders.iter().zip(&before) {
        assert_eq!(&mtimes_and_bytes(folder), old, "{folder:?} rewritten");
    }

    // Change row 3's module (r2): only that row runs again.
    let changed = table.replacen("r2,14,19,2,", "r2,14,19,2.5,", 1);
    assert_ne!(changed, table);
    std::fs::write(dir.join("t.csv"), &changed).unwrap();
    let third = bevelforge(&args, &dir);
    assert_eq!(third.status.code(), Some(0), "{}", stderr(&third));
    let s = summary(&dir.join("out/batch-summary.json"));
    let statuses: Vec<&str> = rows(&s)
        .iter()
        .map(|l| l["status"].as_str().unwrap())
        .collect();
    assert_eq!(statuses, ["skipped", "skipped", "ok", "skipped"]);
    let (_, _, re) = hand_cone(14, 19, 2.5);
    close(
        rows(&s)[2]["outer_cone_distance_mm"].as_f64().unwrap(),
        re,
        "Re",
    );
    for (i, (folder, old)) in folders.iter().zip(&before).enumerate() {
        let same = &mtimes_and_bytes(folder) == old;
        assert_eq!(same, i != 2, "{folder:?}");
    }

    // Other --write options are other outputs: every row runs again.
    let fourth = bevelforge(
        &[
            "batch", "t.csv", "--out", "out", "--write", "report", "--resume",
        ],
        &dir,
    );
    assert_eq!(fourth.status.code(), Some(0), "{}", stderr(&fourth));
    let s = summary(&dir.join("out/batch-summary.json"));
    assert_eq!(s["counts"]["ok"], 4);
    assert_eq!(names_in(&folders[0]), set(&["report.json", STAMP]));

    // A row that now fails loses its old folder (no stale output).
    std::fs::write(
        dir.join("t.csv"),
        changed.replacen("r1,13,17,2,", "r1,13,17,-2,", 1),
    )
    .unwrap();
    let fifth = bevelforge(
        &[
            "batch", "t.csv", "--out", "out", "--write", "report", "--resume",
        ],
        &dir,
    );
    assert_eq!(fifth.status.code(), Some(2), "{}", stderr(&fifth));
    assert!(!folders[1].exists());
}

#[test]
fn shards_cover_every_row_once_and_merge_into_the_whole() {
    let dir = scratch(SUITE, "shard");
    let mut table = String::from(HEADER);
    for row in 1..=8u32 {
        table.push_str(&good_row(&format!("s{row}"), 12 + row % 4, 14 + row, 1.5));
    }
    std::fs::write(dir.join("t.csv"), &table).unwrap();
    let whole = bevelforge(
        &["batch", "t.csv", "--out", "out", "--write", "report"],
        &dir,
    );
    assert_eq!(whole.status.code(), Some(0), "{}", stderr(&whole));
    let whole_json = std::fs::read_to_string(dir.join("out/batch-summary.json")).unwrap();
    let whole_csv = std::fs::read_to_string(dir.join("out/batch-summary.csv")).unwrap();

    let mut seen = Vec::new();
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let out = bevelforge(
            &[
                "batch", "t.csv", "--out", "out", "--write", "report", "--shard", &shard,
            ],
            &dir,
        );
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let s = summary(&dir.join(format!("out/batch-summary.shard-{i}-of-3.json")));
        assert_eq!(s["shard"]["index"], i);
        for line in rows(&s) {
            let row = line["row"].as_u64().unwrap() as usize;
            assert_eq!((row - 1) % 3, i - 1, "row {row} in shard {i}");
            seen.push(row);
        }
    }
    seen.sort();
    assert_eq!(seen, (1..=8).collect::<Vec<_>>());

    let shards: Vec<String> = (1..=3)
        .map(|i| format!("out/batch-summary.shard-{i}-of-3.json"))
        .collect();
    let mut args = vec!["batch", "merge"];
    args.extend(shards.iter().map(String::as_str));
    args.extend(["--out", "merged/batch-summary.json"]);
    let merged = bevelforge(&args, &dir);
    assert_eq!(merged.status.code(), Some(0), "{}", stderr(&merged));
    // Same bytes: every number survives the JSON round trip exactly.
    let text = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    assert_eq!(text("merged/batch-summary.json"), whole_json);
    assert_eq!(text("merged/batch-summary.csv"), whole_csv);

    // A missing shard and a shard given twice are refused, nothing written.
    let missing = bevelforge(
        &[
            "batch",
            "merge",
            &shards[0],
            &shards[2],
            "--out",
            "m2/s.json",
        ],
        &dir,
    );
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("rows 2, 5, 8"),
        "{}",
        stderr(&missing)
    );
    let twice = bevelforge(
        &[
            "batch",
            "merge",
            &shards[0],
            &shards[1],
            &shards[2],
            &shards[1],
            "--out",
            "m3/s.json",
        ],
        &dir,
    );
    assert_eq!(twice.status.code(), Some(2));
    assert!(stderr(&twice).contains("given twice"), "{}", stderr(&twice));
    assert!(!dir.join("m2").exists() && !dir.join("m3").exists());
}

#[test]
fn an_unreadable_table_exits_2_naming_the_column() {
    let dir = scratch(SUITE, "unreadable");
    std::fs::write(
        dir.join("t.csv"),
        "name,pair.teeth_pinion,pair.teeth_gear,pair.modul,pair.face_width\na,17,35,3,12\n",
    )
    .unwrap();
    let out = bevelforge(&["batch", "t.csv", "--out", "out"], &dir);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("column 4"), "{err}");
    assert!(
        err.contains("`pair.modul`") && err.contains("did you mean `pair.module`"),
        "{err}"
    );
    assert!(!dir.join("out").exists());

    let missing = bevelforge(&["batch", "no-such-table.csv", "--out", "out"], &dir);
    assert_eq!(missing.status.code(), Some(2));
    assert!(stderr(&missing).contains("no-such-table.csv"));

    std::fs::write(
        dir.join("single.toml"),
        "name = \"x\"\n[pair]\nmodule = 3\n",
    )
    .unwrap();
    let single = bevelforge(&["batch", "single.toml", "--out", "out"], &dir);
    assert_eq!(single.status.code(), Some(2));
    assert!(stderr(&single).contains("[[row]]"), "{}", stderr(&single));
}

#[test]
fn the_example_tables_build() {
    let dir = scratch(SUITE, "examples");
    for (table, rows_expected) in [("batch_example.csv", 6), ("batch_example.toml", 4)] {
        let path = repo().join("templates").join(table);
        let out_dir = format!("out-{table}");
        let out = bevelforge(
            &[
                "batch",
                path.to_str().unwrap(),
                "--out",
                &out_dir,
                "--write",
                "report",
            ],
            &dir,
        );
        assert_eq!(out.status.code(), Some(0), "{table}: {}", stderr(&out));
        let s = summary(&dir.join(&out_dir).join("batch-summary.json"));
        assert_eq!(rows(&s).len(), rows_expected, "{table}");
    }
    // The CSV's first row is seed 001: at 90 deg, Re = m z2 / (2 sin d2)
    // = (m/2) sqrt(z1^2 + z2^2) = 1.5 sqrt(1514) = 58.3652 mm.
    let s = summary(&dir.join("out-batch_example.csv/batch-summary.json"));
    let (_, _, re) = hand_cone(17, 35, 3.0);
    close(
        rows(&s)[0]["outer_cone_distance_mm"].as_f64().unwrap(),
        re,
        "Re",
    );
    close(re, 1.5 * 1514f64.sqrt(), "Re by Pythagoras");
}
