//! `bevelforge stress` on the real binary: the seed 000 load case prints a
//! table and writes OUT/NAME/stress.json; bad load values exit 2 naming the key.

use crate::helpers::{bevelforge, repo, scratch};

/// Where this file's scratch folders go, under target/.
const SUITE: &str = "cli-tests";

#[test]
fn stress_rates_the_seed000_load_and_writes_json() {
    let dir = scratch(SUITE, "stress-seed000");
    let template = repo().join("templates/seed000_miter_stress.toml");
    let t = template.to_str().unwrap();
    let out = bevelforge(&["stress", t, "--out", "out"], &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for part in [
        "ISO 10300:2014 method B1",
        "AGMA 2003",
        "Hertz on the exact flanks",
        "ZNT",
        "YFa",
    ] {
        assert!(text.contains(part), "{part} missing");
    }
    let path = dir.join("out/seed000_miter_stress/stress.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert!((json["load"]["torque_gear_nm"].as_f64().unwrap() - 100.0).abs() < 1e-9);
    let p0 = json["hertz"]["virtual_spur_peak_pressure_mpa"]
        .as_f64()
        .unwrap();
    let exact = json["hertz"]["mean_peak_pressure_uniform_mpa"]
        .as_f64()
        .unwrap();
    assert!((p0 - exact).abs() < 1e-9 * p0);
    // Same input, same bytes.
    let again = bevelforge(&["stress", t, "--json"], &dir);
    assert!(again.status.success());
    assert_eq!(again.stdout, std::fs::read(&path).unwrap());
}

#[test]
fn bad_load_values_exit_2_naming_the_key() {
    let dir = scratch(SUITE, "stress-bad");
    let base = std::fs::read_to_string(repo().join("templates/seed000_miter_stress.toml")).unwrap();
    let cases = [
        (
            "torque_gear = 100.0",
            "torque_gear = -5",
            "load.torque_gear",
        ),
        (
            "speed_pinion = 300.0",
            "speed_pinion = 0",
            "load.speed_pinion",
        ),
        (
            "application_factor = 1.0",
            "application_factor = 0.5",
            "load.application_factor",
        ),
        (
            "mounting = \"one-straddle\"",
            "mounting = \"floating\"",
            "load.mounting",
        ),
        (
            "torque_gear = 100.0",
            "torque_gear = 100.0\ntorque_pinion = 100.0",
            "load.torque_pinion, load.torque_gear",
        ),
        ("speed_pinion = 300.0", "", "load.speed_pinion"),
        (
            "material = \"18CrNiMo7-6\"\n\n[gear]",
            "material = \"unobtainium\"\n\n[gear]",
            "pinion.material",
        ),
    ];
    for (i, (from, to, key)) in cases.iter().enumerate() {
        assert!(base.contains(from), "{from}");
        let file = dir.join(format!("bad{i}.toml"));
        std::fs::write(&file, base.replacen(from, to, 1)).unwrap();
        let out = bevelforge(&["stress", file.to_str().unwrap(), "--out", "out"], &dir);
        assert_eq!(out.status.code(), Some(2), "case {i}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(key), "case {i}: {err}");
        assert!(!dir.join("out").exists(), "case {i} wrote output");
    }
    // Without a [load] section the message names the torque keys.
    let plain = repo().join("templates/seed000_miter_35x35.toml");
    let out = bevelforge(&["stress", plain.to_str().unwrap()], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("load.torque_pinion"));
}
