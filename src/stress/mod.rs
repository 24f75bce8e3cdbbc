//! Strength rating of a straight bevel pair under a load case (`[load]`):
//! ISO 10300-2/-3:2014 method B1 on the virtual cylindrical gears ([`iso10300`]),
//! ANSI/AGMA 2003 in US units ([`agma2003`]), and Hertz along the contact
//! line on the exact spherical-involute flanks ([`hertz`]); materials from
//! a small table with sources ([`materials`]); the report as a table and
//! JSON ([`report`]).
//!
//! Units: N, mm, MPa, N*m, rpm inside and in the JSON (each field named
//! with its unit); the AGMA part also in lbf, in, psi.

pub mod agma2003;
pub mod agma_bending;
pub mod agma_geometry;
pub mod hertz;
pub mod iso10300;
pub mod materials;
pub mod verdict;

use crate::design::stated::{design_spec, Trust};
use crate::spec::{LoadUnits, PairSpec, SpecError};
use serde::Serialize;

/// The load case as rated, in SI.
#[derive(Debug, Clone, Serialize)]
pub struct LoadSummary {
    /// Units the file gave the torque in.
    pub units: LoadUnits,
    /// Pinion torque, N*m.
    pub torque_pinion_nm: f64,
    /// Gear torque, N*m (torque_pinion z2/z1, no losses).
    pub torque_gear_nm: f64,
    /// Pinion speed, rpm.
    pub speed_pinion_rpm: f64,
    /// Gear speed, rpm.
    pub speed_gear_rpm: f64,
    /// Power, kW.
    pub power_kw: f64,
    /// Required life, h.
    pub life_h: f64,
}

/// Everything `bevelforge stress` reports.
#[derive(Debug, Clone, Serialize)]
pub struct StressReport {
    /// The pair's name.
    pub name: String,
    /// The load case.
    pub load: LoadSummary,
    /// Pinion and gear materials after overrides.
    pub materials: [materials::Material; 2],
    /// ISO 10300 method B1.
    pub iso10300: iso10300::IsoRating,
    /// AGMA 2003.
    pub agma2003: agma2003::AgmaRating,
    /// Hertz on the exact flanks, toe to heel.
    pub hertz: hertz::FaceContact,
    /// PASS or FAIL: every check's safety factor against its minimum,
    /// the governing one first.
    pub verdict: verdict::Verdict,
    /// Warnings: the design's and the rating's (ranges left, unverified factors).
    pub warnings: Vec<String>,
}

/// Why a pair cannot be rated: a parameter out of range or inconsistent, a pair that
/// cannot be designed, or a tooth that cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum StressError {
    /// A parameter (or option) is out of range or contradicts another.
    #[error("{0}")]
    Spec(#[from] crate::spec::SpecError),
    /// The pair cannot be designed from these parameters.
    #[error("{0}")]
    Design(#[from] crate::design::DesignError),
    /// The tooth or blank cannot be built.
    #[error("{0}")]
    Model(#[from] crate::model::ModelError),
}

/// Rates `spec` under its `[load]`; errors name the missing key (exit 2).
pub fn rate(spec: &PairSpec, trust: Trust) -> Result<StressReport, StressError> {
    let d = design_spec(spec, trust)?;
    let load = &spec.load;
    let ratio = d.gear.teeth as f64 / d.pinion.teeth as f64;
    // Torques as given: N*m, or lbf*in with units = us.
    let to_nm = match load.units {
        LoadUnits::Si => 1.0,
        LoadUnits::Us => 1.0 / agma2003::NM_LBFIN,
    };
    let t1_nm = match (load.torque_pinion, load.torque_gear) {
        (Some(t), None) => t * to_nm,
        (None, Some(t)) => t * to_nm / ratio,
        _ => {
            return Err(SpecError::Inconsistent {
                keys: "load.torque_pinion, load.torque_gear".into(),
                message: "the rating (stress, ltca) needs the torque on one member: give load.torque_pinion or load.torque_gear (N*m; lbf*in with load.units = \"us\")".into(),
            }
            .into())
        }
    };
    let n1 = load.speed_pinion.ok_or_else(|| SpecError::Missing {
        key: "load.speed_pinion".into(),
    })?;
    let mats = [
        materials::resolve(&spec.pinion_material),
        materials::resolve(&spec.gear_material),
    ];
    let iso = iso10300::rate(
        &d,
        load,
        iso10300::Duty {
            torque_pinion_nmm: t1_nm * 1000.0,
            speed_pinion_rpm: n1,
        },
        [&mats[0], &mats[1]],
    );
    let agma = agma2003::rate(
        &d,
        load,
        t1_nm * agma2003::NM_LBFIN,
        n1,
        [&mats[0], &mats[1]],
        spec.pair.tool_edge_radius.is_some(),
    );
    let e_star = hertz::contact_modulus(
        mats[0].elastic_modulus_mpa,
        mats[0].poisson_ratio,
        mats[1].elastic_modulus_mpa,
        mats[1].poisson_ratio,
    );
    let geometry = hertz::FaceGeometry {
        inner: d.inner_cone_distance,
        outer: d.outer_cone_distance,
        pressure_angle: d.pressure_angle,
        pitch_angles: [d.pinion.pitch_angle, d.gear.pitch_angle],
        base_angles: [d.pinion.base_angle, d.gear.base_angle],
    };
    let hertz = hertz::face_contact(&geometry, t1_nm * 1000.0, e_star, 7);
    let mut warnings = d.warnings.clone();
    warnings.extend(iso.notes.iter().cloned());
    warnings.extend(agma.notes.iter().cloned());
    let unverified: Vec<&str> = iso
        .factors
        .iter()
        .filter(|f| !f.verified)
        .map(|f| f.symbol)
        .collect();
    warnings.push(format!(
        "ISO 10300 values not checked against the published example or a formula in full: {}",
        unverified.join(", ")
    ));
    if mats
        .iter()
        .any(|m| m.class == materials::MaterialClass::Plastic)
    {
        warnings.push(
            "plastic member: ISO 10300 / AGMA 2003 are for metals; use VDI 2736 for the rating, these numbers are indicative".into(),
        );
    }
    let verdict = rating_verdict(spec, &iso, &agma);
    Ok(StressReport {
        name: spec.name.clone(),
        load: LoadSummary {
            units: load.units,
            torque_pinion_nm: t1_nm,
            torque_gear_nm: t1_nm * ratio,
            speed_pinion_rpm: n1,
            speed_gear_rpm: n1 / ratio,
            power_kw: t1_nm * n1 * std::f64::consts::PI / 30.0 / 1000.0,
            life_h: load.life,
        },
        materials: mats,
        iso10300: iso,
        agma2003: agma,
        hertz,
        verdict,
        warnings,
    })
}

/// Where a minimum safety factor came from: the file, or the key's default.
fn minimum_source(spec: &PairSpec, key: &str) -> String {
    if spec.gave(key) {
        format!("{key} in the file")
    } else {
        format!("{key} not in the file: its default")
    }
}

/// The four checks (ISO and AGMA, pitting and root) against the file's minimums.
fn rating_verdict(
    spec: &PairSpec,
    iso: &iso10300::IsoRating,
    agma: &agma2003::AgmaRating,
) -> verdict::Verdict {
    let (pit, root) = ("load.min_safety_pitting", "load.min_safety_bending");
    let (pit_src, root_src) = (minimum_source(spec, pit), minimum_source(spec, root));
    let (sh, sf) = (spec.load.min_safety_pitting, spec.load.min_safety_bending);
    verdict::verdict(&[
        verdict::Input {
            mode: "pitting",
            standard: "ISO 10300 method B1",
            safety: iso.safety_pitting.map(Some),
            minimum: sh,
            minimum_source: &pit_src,
        },
        verdict::Input {
            mode: "tooth root",
            standard: "ISO 10300 method B1",
            safety: iso.safety_bending.map(Some),
            minimum: sf,
            minimum_source: &root_src,
        },
        verdict::Input {
            mode: "pitting",
            standard: "AGMA 2003",
            safety: agma.safety_pitting,
            minimum: sh,
            minimum_source: &pit_src,
        },
        verdict::Input {
            mode: "bending",
            standard: "AGMA 2003",
            safety: agma.safety_bending,
            minimum: sf,
            minimum_source: &root_src,
        },
    ])
}

#[cfg(test)]
mod tests;
