//! Writing files: STEP (parts, assembly, colours), STL, 3MF, CSV tables
//! and the JSON report, each written to a temporary file beside its target and renamed
//! into place, so a reader never sees a partial file and a failed run leaves
//! no stale one.

pub mod assembly;
pub mod folder;
pub mod orient;
pub mod part21;
pub mod step;
pub mod stl;
pub mod style;
pub mod table;
pub mod threemf;

pub use folder::WriteError;
pub use table::csv_text;

use std::io::Write;
use std::path::Path;

/// Output files by name, in memory: what a job computes before it writes a folder.
pub type Files = Vec<(String, Vec<u8>)>;

/// Writes `bytes` to `path` atomically (temporary file in the same folder, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    std::fs::create_dir_all(dir)?;
    let file_name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = dir.join(format!(".{file_name}.tmp{}", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
