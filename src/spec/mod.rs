//! Reading a bevel pair's parameter file.
//!
//! # Format
//!
//! A TOML file (or one CSV row whose headers are the same dotted keys):
//!
//! ```toml
//! name = "seed001_17x35"      # output folder name
//! [pair]                      # shaft_angle, teeth_pinion, teeth_gear, module, face_width, ...
//! [pinion]                    # the pinion blank: bore, hub, mounting distance, keyway
//! [gear]                      # the gear blank, same keys as [pinion]
//! [output]                    # stl_tolerance, stl_ascii
//! [stated]                    # optional values a drawing lists, kept for checking
//! [load]                      # the load case of `bevelforge stress` (torque, speed, life, factors)
//! ```
//!
//! Every key, its unit, default, allowed range and meaning is in one table
//! (`keys.rs`); [`known_keys`] and [`markdown_table`] show it. Required:
//! `pair.teeth_pinion`, `pair.teeth_gear`, `pair.module`, `pair.face_width`.
//!
//! # Units
//!
//! Files use mm and degrees. An angle is a number (decimal degrees) or a
//! string: decimal degrees or DMS as drawings write it (`"31°41'59\""`,
//! `"31d41m59s"`, `"-2d30m"`, `"120d"`). Inside [`PairSpec`] lengths are mm
//! and angles are radians. Coefficients (profile shift, ...) are multiples
//! of the module.
//!
//! # Errors
//!
//! Parsing stops at the first problem, in file order (then missing keys in
//! table order, then rules spanning several keys), so the same input always
//! gives the same error. Each [`SpecError`] names the full dotted key, the
//! value given and what is allowed, and suggests the nearest key for a typo.
//! No input makes these functions panic.

mod angle;
mod build;
mod docs;
mod error;
mod flat;
mod keys;
mod simulation;
mod toml_input;
mod types;

#[cfg(test)]
mod tests;

pub use docs::{known_keys, markdown_table, KeyDoc};
pub use error::SpecError;
pub use simulation::{
    parse_fe_stiffness, BearingsKind, ContactLawKind, DriveKind, FeStiffnessTable, IntegratorKind,
    LoadKind, MeshStiffness, SimulationSpec, FE_STIFFNESS_COLUMNS,
};
pub use types::{
    BearingMounting, BlankSpec, ContactPattern, EndFaces, FeSpec, FileFormats, Keyway, LoadSpec,
    LoadUnits, MaterialId, MaterialSpec, Orientation, OutputSpec, PairParams, PairSpec, PrintFace,
    ProfileKind, StatedValues, ToothSystem,
};

/// Reads a TOML parameter file.
pub fn parse_toml(text: &str) -> Result<PairSpec, SpecError> {
    toml_input::parse(text)
}

/// Reads one CSV row given as (header, cell) pairs; an empty cell means the default.
pub fn parse_flat(row: &[(String, String)]) -> Result<PairSpec, SpecError> {
    flat::parse(row)
}

pub(crate) use keys::is_valid_name;
pub use toml_input::{TomlList, TomlListItem};

/// Reads a TOML file holding a list of parameter sets, one `[[list_key]]`
/// table per set, each laid out like a whole parameter file (`name`,
/// `[pair]`, `[pinion]`, ...). Errors: syntax, or `list_key` not an array
/// of tables; each element carries its own result.
pub fn parse_toml_list(text: &str, list_key: &str) -> Result<TomlList, SpecError> {
    toml_input::parse_list(text, list_key)
}

/// Whether `name` is a key that takes a number (a length, angle, factor or
/// tooth count), as a sweep may vary it.
pub fn is_numeric_key(name: &str) -> bool {
    matches!(
        keys::find(name).map(|(_, k)| &k.kind),
        Some(
            keys::Kind::Real { .. }
                | keys::Kind::MaybeReal { .. }
                | keys::Kind::MaybeStiffness { .. }
                | keys::Kind::Count { .. }
        )
    )
}

/// A number as messages print it: four decimals where that shows it
/// (0.001 up), else six significant digits, so 1e-9 is not "0.0000".
pub fn shown(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-3..1e7).contains(&v.abs()) {
        let s = format!("{v:.4}");
        s
    } else {
        format!("{v:.6e}")
    }
}

/// Checks that `name` (a CSV header; a leading byte-order mark and spaces
/// are ignored) is a parameter key; the error suggests the nearest key.
pub fn check_key(name: &str) -> Result<(), SpecError> {
    let key = name.trim_start_matches('\u{feff}').trim();
    match keys::find(key) {
        Some(_) => Ok(()),
        None if keys::is_section(key) => Err(SpecError::Inconsistent {
            keys: key.to_string(),
            message: format!(
                "is a section, not a key; a column is named by a whole key such as `{}`",
                keys::KEYS
                    .iter()
                    .find(|k| k.section() == Some(key))
                    .map_or("pair.module", |k| k.name)
            ),
        }),
        None => Err(SpecError::UnknownKey {
            key: key.to_string(),
            suggestion: keys::suggest(key),
        }),
    }
}
