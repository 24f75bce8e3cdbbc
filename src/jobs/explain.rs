//! `bevelforge explain FILE`: every derived number of the pair as a table
//! or JSON (`design::explain`), and with `--drawing DIR` the axial-section
//! drawings DIR/pinion.svg and DIR/gear.svg.

use crate::design::stated::{design_spec, Trust};
use crate::design::PairDesign;
use crate::drawing::drawing_files;
use crate::spec::PairSpec;
use crate::Error;
use std::path::{Path, PathBuf};

/// Explains `spec`; returns the text to print (the table, or JSON).
pub fn explain_job(
    spec: &PairSpec,
    trust: Trust,
    json: bool,
    drawing: Option<&Path>,
) -> Result<String, Error> {
    let d = design_spec(spec, trust)?;
    let mut msg = String::new();
    if let Some(dir) = drawing {
        for path in write_drawings(spec, &d, dir)? {
            msg.push_str(&format!("wrote {}\n", path.display()));
        }
    }
    let numbers = crate::design::numbers::pair_numbers(&d);
    let mut s = if json {
        let mut s = serde_json::to_string_pretty(&numbers).expect("numbers serialise");
        s.push('\n');
        s
    } else {
        crate::design::explain::table(&spec.name, &numbers)
    };
    if !json {
        s.push_str(&msg);
    }
    Ok(s)
}

/// Builds the models of `spec`'s pair with `design` and writes
/// `dir/pinion.svg` and `dir/gear.svg`; returns the paths written.
pub fn write_drawings(
    spec: &PairSpec,
    design: &PairDesign,
    dir: &Path,
) -> Result<Vec<PathBuf>, Error> {
    let [p, g] = crate::model::pair_models(design, spec)?;
    let files = drawing_files(design, [&p, &g], &spec.name);
    // A failure (a full disk) removes what this call wrote and made.
    Ok(crate::export::folder::write_files(dir, &files)?)
}
