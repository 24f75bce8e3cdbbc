//! Unloaded TCA against analytic limits and hand-derived mounting effects.

use super::*;
use crate::design::design_pair;
use crate::model::pair_models;
use crate::spec::parse_toml;

fn pair(text: &str) -> (crate::design::PairDesign, [crate::model::GearModel; 2]) {
    let spec = parse_toml(text).unwrap();
    let d = design_pair(&spec.pair).unwrap();
    let models = pair_models(&d, &spec).unwrap();
    (d, models)
}

const SEED001: &str = include_str!("../../templates/seed001_17x35.toml");
const GLEASON: &str = include_str!("../../templates/gleason_20x40.toml");

/// Two pinion pitches in 400 steps.
fn two_pitches(d: &crate::design::PairDesign) -> CheckOptions {
    let p = std::f64::consts::TAU / d.pinion.teeth as f64;
    CheckOptions {
        step: 2.0 * p / 400.0,
        range: 2.0 * p,
        rows: 5,
    }
}

#[test]
fn a_perfect_pair_transmits_uniformly_with_the_virtual_contact_ratio() {
    // Conjugate spherical involutes, apexes together: no transmission error;
    // the share of roll positions with two pairs in contact gives the contact
    // ratio, which Tredgold's virtual spur gears approximate (ISO 10300-1 annex A).
    let (d, models) = pair(SEED001);
    let r = run(&d, &models, Mounting::default(), two_pitches(&d));
    assert!(
        r.summary.transmission_error_peak_to_peak < 1e-9,
        "{}",
        r.summary.transmission_error_peak_to_peak
    );
    assert!(r.summary.transmission_error_mean.abs() < 1e-9);
    let eps = r.summary.contact_ratio;
    assert!(
        (eps / d.virtual_contact_ratio - 1.0).abs() < 0.02,
        "{eps} vs {}",
        d.virtual_contact_ratio
    );
    // Line contact: every row carries, toe to heel.
    assert_eq!(r.summary.contact_lengthwise, [0.0, 1.0]);
    assert!(r.summary.interference.is_empty());
    // Standard taper: the pinion's tip cone and the gear's root cone both pass
    // through the apex, (atan(hf/Re) - atan(ha/Re)) apart; at the toe the tip
    // lies at Ri / cos(atan(ha/Re)) from it (front cone).
    let (re, ri) = (d.outer_cone_distance, d.inner_cone_distance);
    let (ta, tf) = ((3.0 / re).atan(), (3.75 / re).atan());
    let toe = (tf - ta) * ri / ta.cos();
    for c in r.summary.tip_root_clearance_min {
        assert!((c - toe).abs() < 1e-3, "tip-root clearance {c} vs {toe}");
    }
}

#[test]
fn the_backlash_allowance_is_the_measured_backlash() {
    // Gleason 20:40 with jt = 0.08 mm at the outer pitch circle; the normal
    // backlash jt cos a scales to the toe, Ri / Re = 45.082 / 67.082.
    let (d, models) = pair(GLEASON);
    let r = run(&d, &models, Mounting::default(), two_pitches(&d));
    assert!(
        (r.summary.backlash_min - 0.08).abs() < 1e-6,
        "{}",
        r.summary.backlash_min
    );
    assert!((r.summary.backlash_max - 0.08).abs() < 1e-6);
    let jn = 0.08 * 20f64.to_radians().cos() * d.inner_cone_distance / d.outer_cone_distance;
    assert!(
        (r.summary.normal_backlash_min - jn).abs() < 1e-6,
        "{} vs {jn}",
        r.summary.normal_backlash_min
    );
    assert!(r.summary.transmission_error_peak_to_peak < 1e-9);
}

/// Backlash left after moving the gear into mesh by `dg` (mm): at a section
/// at cone distance R the flank gap closes by dg sin a sin d2 on each side
/// (the flank normal at the pitch line has that component along the gear
/// axis), i.e. jt loses 2 dg tan a sin d2 there (Gleason's backlash-change
/// rule for axial movement), while the designed jt scales with R; the
/// outer-pitch-circle equivalent is smallest at the toe:
/// jt_min = B - 2 dg tan a sin d2 Re / Ri.
fn backlash_after_gear_shift(d: &crate::design::PairDesign, b: f64, dg: f64) -> f64 {
    let (a, d2) = (d.pressure_angle, d.gear.pitch_angle);
    b - 2.0 * dg * a.tan() * d2.sin() * d.outer_cone_distance / d.inner_cone_distance
}

#[test]
fn a_gear_shift_into_mesh_consumes_backlash_and_then_interferes() {
    let (d, models) = pair(GLEASON);
    // Safe: 0.05 mm into mesh leaves 0.0316 mm.
    let safe = Mounting {
        gear_axial: -0.05,
        ..Mounting::default()
    };
    let r = run(&d, &models, safe, two_pitches(&d));
    // The rule is first order at the pitch line; the coast gap is smallest
    // off it, where the flank normal has a larger axial component: the change
    // is 3.9 % above the rule's (0.0503 against 0.0484 mm), tested within 5 %.
    let expected = backlash_after_gear_shift(&d, 0.08, 0.05);
    eprintln!(
        "gear shift: backlash {} vs rule {expected} (change {} vs {})",
        r.summary.backlash_min,
        0.08 - r.summary.backlash_min,
        0.08 - expected
    );
    assert!(
        (r.summary.backlash_min - expected).abs() < 0.05 * (0.08 - expected),
        "{} vs {expected}",
        r.summary.backlash_min
    );
    assert!(
        r.summary.interference.is_empty(),
        "{:?}",
        r.summary.interference
    );
    // The limit is B Ri / (2 tan a sin d2 Re) = 0.0826 mm; 0.10 mm must jam the
    // coast flanks at the toe, and the mounting error is named as the cause.
    let limit = 0.08 * d.inner_cone_distance
        / (2.0 * d.pressure_angle.tan() * d.gear.pitch_angle.sin() * d.outer_cone_distance);
    assert!((limit - 0.0826).abs() < 5e-4);
    let bad = Mounting {
        gear_axial: -0.10,
        ..Mounting::default()
    };
    let r = run(&d, &models, bad, two_pitches(&d));
    let first = r
        .summary
        .interference
        .first()
        .expect("interference reported");
    assert!(first.surfaces.starts_with("coast flanks"), "{first:?}");
    assert!(first.t < 0.3, "at the toe: t = {}", first.t);
    let rho = first.point.iter().map(|c| c * c).sum::<f64>().sqrt();
    assert!(
        rho < d.mean_cone_distance,
        "point {:?} not toward the toe",
        first.point
    );
    assert!(
        first.cause.contains("mounting.gear_axial = -0.1"),
        "{}",
        first.cause
    );
    let depth_expected =
        -backlash_after_gear_shift(&d, 0.08, 0.10) * d.pressure_angle.cos() * d.inner_cone_distance
            / d.outer_cone_distance;
    // First order again, and at the toe's end where the rule is least exact:
    // measured 0.0129 against the rule's 0.0107 mm (21 %), tested within 25 %.
    eprintln!("interference depth {} vs {depth_expected}", first.depth);
    assert!(
        (first.depth - depth_expected).abs() < 0.25 * depth_expected,
        "depth {} vs {depth_expected}",
        first.depth
    );
}

#[test]
fn a_shaft_angle_error_only_changes_the_backlash() {
    // Base cones with one apex always share their tangent planes, so
    // spherical involutes stay conjugate when the shaft angle changes (as a
    // spur involute pair does with centre distance): no transmission error.
    // The pitch cones part by J at every section, the bevel analogue of a
    // centre-distance change R J, so jt at the outer pitch circle grows by
    // 2 Re J tan a (the spur rule jt' = jt + 2 da tan a, e.g. Dudley).
    let (d, models) = pair(GLEASON);
    let j = 0.05f64.to_radians();
    let m = Mounting {
        shaft_angle_error: j,
        ..Mounting::default()
    };
    let r = run(&d, &models, m, two_pitches(&d));
    assert!(
        r.summary.transmission_error_peak_to_peak < 1e-9,
        "{}",
        r.summary.transmission_error_peak_to_peak
    );
    let expected = 0.08 + 2.0 * d.outer_cone_distance * j * d.pressure_angle.tan();
    // First order in J: within 1 % of the change.
    assert!(
        (r.summary.backlash_min - expected).abs() < 0.01 * (expected - 0.08),
        "{} vs {expected}",
        r.summary.backlash_min
    );
}

#[test]
fn a_pinion_shift_localises_the_contact_and_makes_transmission_error() {
    // Moving the pinion along its axis parts the apexes: the flanks no
    // longer meet along a line, one row of the face carries, and the motion
    // is no longer uniform.
    let (d, models) = pair(GLEASON);
    let m = Mounting {
        pinion_axial: 0.05,
        ..Mounting::default()
    };
    let r = run(&d, &models, m, two_pitches(&d));
    let [lo, hi] = r.summary.contact_lengthwise;
    assert_eq!(lo, hi, "contact rows {lo}..{hi}");
    assert!(r.summary.transmission_error_peak_to_peak > 1e-6);
    // Unloaded, a single pair carries at every instant.
    assert!(
        (r.summary.contact_ratio - 1.0).abs() < 0.05,
        "{}",
        r.summary.contact_ratio
    );
}

fn crowned(c: f64) -> String {
    GLEASON
        .replace("bore = 14.0", &format!("bore = 14.0\ncrowning = {c}"))
        .replace("bore = 30.0", &format!("bore = 30.0\ncrowning = {c}"))
}

#[test]
fn crowning_centres_the_contact_and_keeps_the_mean_backlash() {
    // Crowning is zero at mid-face, so the nominal pair still carries there
    // without transmission error and with the designed backlash; every other
    // row stands off by the two crownings (2 c (2t - 1)^2 along the pitch
    // circle, c / r2 of gear rotation each at the heel).
    let (d, models) = pair(&crowned(0.02));
    let opts = CheckOptions {
        rows: 9,
        ..two_pitches(&d)
    };
    let r = run(&d, &models, Mounting::default(), opts);
    assert_eq!(r.summary.contact_lengthwise, [0.5, 0.5]);
    assert!(r.summary.transmission_error_peak_to_peak < 1e-9);
    assert!(
        (r.summary.backlash_min - 0.08).abs() < 1e-6,
        "{}",
        r.summary.backlash_min
    );
    // Row 7 of 9 (t = 0.875) and the toe row stand off by both crownings,
    // 2 c (2t - 1)^2, over the gear's pitch radius at that section,
    // r2 (Ri + t b) / Re (exact at the pitch point; the contact lies near it).
    let mesh = tca::TcaMesh::new(
        &models[0].tooth,
        &models[1].tooth,
        d.shaft_angle,
        Mounting::default(),
        9,
    );
    let s = mesh.at(0.0);
    for (row, t) in [(7, 0.875), (0, 0.0)] {
        let gap =
            mesh.drive_row_gap(0.0, s.pairs_in_contact[0], row).unwrap() - s.transmission_error;
        let r2 = d.gear.pitch_diameter / 2.0 * (d.inner_cone_distance + t * d.face_width)
            / d.outer_cone_distance;
        let expected = 2.0 * 0.02 * (2.0 * t - 1.0f64).powi(2) / r2;
        assert!(
            (gap / expected - 1.0).abs() < 0.03,
            "row {row}: {gap} vs {expected}"
        );
    }
}

#[test]
fn crowning_keeps_a_misaligned_contact_off_the_ends() {
    // Moving the pinion 0.05 mm out runs the plain pair's contact to the end
    // of the face (above); 0.02 mm of crowning on each member holds it inside.
    let m = Mounting {
        pinion_axial: 0.05,
        ..Mounting::default()
    };
    let (d, plain) = pair(GLEASON);
    let opts = CheckOptions {
        rows: 9,
        ..two_pitches(&d)
    };
    let r_plain = run(&d, &plain, m, opts);
    let (_, crowned_models) = pair(&crowned(0.02));
    let r_crowned = run(&d, &crowned_models, m, opts);
    let [lo, hi] = r_crowned.summary.contact_lengthwise;
    assert!(lo > 0.2 && hi < 0.8, "crowned contact rows {lo}..{hi}");
    let [plo, phi] = r_plain.summary.contact_lengthwise;
    assert!(
        plo >= 0.75 || phi <= 0.25,
        "plain contact rows {plo}..{phi}"
    );
}
