//! Writing a simulation's folder, shared by the lumped and the multibody
//! job (`simulate.rs` and `simulate_multibody.rs`), so neither imports the
//! other's file for it.

use crate::export::folder::write_folder;
use crate::simcore::partial::SimOutputs;
use crate::Error;
use std::fmt::Write;
use std::path::Path;

/// Writes a simulation's files as `folder` (one folder swap) and returns its
/// text with the paths written, or, for a run that stopped, the error that
/// says why and where its partial files are.
pub fn write_sim_outputs(outputs: SimOutputs, folder: &Path) -> Result<String, Error> {
    let written = write_folder(folder, &outputs.files)?;
    match outputs.outcome {
        Ok(mut msg) => {
            for p in written {
                let _ = writeln!(msg, "wrote {}", p.display());
            }
            Ok(msg)
        }
        Err(note) => Err(Error::Stopped(note.message(folder))),
    }
}
