//! Reading the inputs every job starts from, below the jobs: parameter
//! files, batch tables ([`table`]) and the FE stiffness table a parameter
//! file names ([`read_fe_stiffness`]), refused with the file named when they
//! are folders, too big or not UTF-8.

pub mod table;

/// Why an input could not be read (exit code 2, except an I/O failure that
/// is not the path's, a permission's or the disk's, which is 1).
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// A file could not be read.
    #[error("{}: {}", .path.display(), io_reason(.source))]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// A file that cannot be taken: a folder, too large, or not UTF-8.
    #[error("{}: {reason}", .path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// Why (where the first bad byte is).
        reason: String,
    },
    /// A batch table that cannot be read at all: nothing was run.
    #[error("{}: {message}", .path.display())]
    Table {
        /// The table file.
        path: PathBuf,
        /// What is wrong, naming the column or line.
        message: String,
    },
    /// The parameter file is malformed or out of range.
    #[error("{0}")]
    Spec(#[from] crate::spec::SpecError),
}

use crate::error::io_reason;
use crate::spec::PairSpec;
use std::path::{Path, PathBuf};

/// Reads and parses a parameter file.
pub fn read_spec(path: &Path) -> Result<PairSpec, InputError> {
    let text = read_text(path)?;
    Ok(crate::spec::parse_toml(&text)?)
}

/// Largest parameter file or table read, bytes (a bigger one is refused
/// before it is read).
pub const MAX_INPUT_BYTES: u64 = 16 << 20;

/// Reads a parameter file or table as UTF-8 text: a folder, a file above
/// [`MAX_INPUT_BYTES`] or a byte that is not UTF-8 is refused, naming the
/// file (and the line and column of the bad byte).
pub fn read_text(path: &Path) -> Result<String, InputError> {
    let bytes = read_input_bytes(path)?;
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let column = String::from_utf8_lossy(&good[line_start..]).chars().count() + 1;
        InputError::File {
            path: path.to_path_buf(),
            reason: format!(
                "not UTF-8 text: byte 0x{:02X} at line {line}, column {column} (save the file as UTF-8)",
                e.as_bytes()[good.len()]
            ),
        }
    })
}

/// Reads an input file's bytes: a folder or a file above
/// [`MAX_INPUT_BYTES`] is refused, naming the file.
pub fn read_input_bytes(path: &Path) -> Result<Vec<u8>, InputError> {
    let io = |source| InputError::Io {
        path: path.to_path_buf(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if meta.is_dir() {
        return Err(InputError::File {
            path: path.to_path_buf(),
            reason: "is a folder; give a file".into(),
        });
    }
    if meta.len() > MAX_INPUT_BYTES {
        return Err(InputError::File {
            path: path.to_path_buf(),
            reason: format!(
                "is {} bytes; parameter files and tables are at most {MAX_INPUT_BYTES} bytes",
                meta.len()
            ),
        });
    }
    std::fs::read(path).map_err(io)
}

/// Refuses a file without `[section]` for a subcommand that needs it (the
/// defaults alone would run with made-up drives and no load).
pub fn require_section(file: &Path, section: &str, command: &str) -> Result<(), InputError> {
    let text = read_text(file)?;
    let has = text
        .parse::<toml::Table>()
        .map(|t| t.contains_key(section))
        .unwrap_or(true);
    if has {
        return Ok(());
    }
    Err(crate::spec::SpecError::Missing {
        key: format!("[{section}] (`{command}` takes its drives, load and duration from it; see templates/seed002_lumped.toml)"),
    }
    .into())
}

/// Reads the FE stiffness table `simulation.mesh_stiffness = "fe:PATH"`
/// names (PATH relative to the folder of `input`, the parameter file) into
/// `spec`; any other value passes unchanged. A missing or unreadable file,
/// bad columns, or a stiffness that is not finite and positive is an error
/// naming the key, the value and the path looked at (exit code 2), before
/// any computation.
pub fn read_fe_stiffness(mut spec: PairSpec, input: &Path) -> Result<PairSpec, InputError> {
    if let Some(crate::spec::MeshStiffness::Fe { path, table }) =
        &mut spec.simulation.mesh_stiffness
    {
        let file = input.parent().unwrap_or(Path::new("")).join(&*path);
        let shown = format!("\"fe:{path}\" ({})", file.display());
        let text = read_text(&file).map_err(|e| crate::spec::SpecError::OutOfRange {
            key: "simulation.mesh_stiffness".into(),
            value: format!("{shown}: {e}"),
            allowed: "the path of a readable FE mesh_stiffness.csv (from `bevelforge fe`), relative to the parameter file".into(),
        })?;
        *table = Some(crate::spec::parse_fe_stiffness(&shown, &text)?);
    }
    Ok(spec)
}

/// Lowercase hex of a SHA-256 digest of `bytes`.
pub(crate) fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}
