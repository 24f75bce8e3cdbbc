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

/// What kind of thing `meta` describes, for a refusal ("a FIFO").
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = meta.file_type();
    if t.is_dir() {
        "a folder"
    } else if t.is_fifo() {
        "a FIFO (named pipe)"
    } else if t.is_socket() {
        "a socket"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else {
        "not a regular file"
    }
}

/// Reads an input file's bytes, the one reader every input goes through
/// (parameter files, tables, summaries, `fe:` tables, STEP files): what
/// is not a regular file (a folder, a device such as `/dev/zero`, a FIFO,
/// a socket) is refused before it is read, and so is a file above `limit`
/// bytes, naming the file.
///
/// The kind is checked twice: on the path (`stat`) before opening, and on
/// the opened handle (`fstat`), since the path may be swapped between the
/// two. The open is non-blocking, so a FIFO swapped in cannot block it, and
/// the read stops after `limit + 1` bytes whatever the size said.
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, InputError> {
    use std::io::Read;
    use std::os::unix::fs::OpenOptionsExt;
    let io = |source| InputError::Io {
        path: path.to_path_buf(),
        source,
    };
    let refuse = |reason: String| InputError::File {
        path: path.to_path_buf(),
        reason,
    };
    let not_regular = |meta: &std::fs::Metadata| {
        refuse(if meta.is_dir() {
            "is a folder; give a file".into()
        } else {
            format!("is {}; give a regular file", kind_of(meta))
        })
    };
    let too_big = |len: u64| {
        refuse(format!(
            "is {len} bytes; parameter files and tables are at most {limit} bytes"
        ))
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    if meta.len() > limit {
        return Err(too_big(meta.len()));
    }
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(nix::fcntl::OFlag::O_NONBLOCK.bits())
        .open(path)
        .map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    let mut bytes = Vec::with_capacity(meta.len().min(limit) as usize);
    file.take(limit + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(refuse(format!(
            "grew past {limit} bytes while it was read; parameter files and tables are at most {limit} bytes"
        )));
    }
    Ok(bytes)
}

/// Reads an input file's bytes through [`read_bounded`] with the limit
/// [`MAX_INPUT_BYTES`].
pub fn read_input_bytes(path: &Path) -> Result<Vec<u8>, InputError> {
    read_bounded(path, MAX_INPUT_BYTES)
}

/// Where a path written inside a parameter file or table may lead.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Paths {
    /// Into the file's own folder or below it (the default).
    #[default]
    Below,
    /// Anywhere (`--allow-outside-paths`).
    Anywhere,
}

/// Checks that `path`, written inside a file whose folder is `base`, stays
/// in `base` or below it: not absolute, no `..` that climbs out, and, once
/// symbolic links are followed, still below `base`. Returns why not; never
/// echoes what the file holds. A path that does not exist passes (the
/// read names it).
pub fn confine(base: &Path, path: &Path, paths: Paths) -> Result<(), String> {
    use std::path::Component;
    if paths == Paths::Anywhere {
        return Ok(());
    }
    if path.is_absolute() {
        return Err("an absolute path; give one relative to the file's folder".into());
    }
    let mut depth = 0usize;
    for c in path.components() {
        match c {
            Component::ParentDir if depth == 0 => {
                return Err("the path climbs out of the file's folder (`..`)".into())
            }
            Component::ParentDir => depth -= 1,
            Component::Normal(_) => depth += 1,
            _ => {}
        }
    }
    let folder = if base.as_os_str().is_empty() {
        Path::new(".")
    } else {
        base
    };
    if let (Ok(real), Ok(root)) = (folder.join(path).canonicalize(), folder.canonicalize()) {
        if !real.starts_with(&root) {
            return Err("a symbolic link on the path leads out of the file's folder".into());
        }
    }
    Ok(())
}

/// Why reading an input failed, without the path (the caller names it).
pub fn reason(e: &InputError) -> String {
    match e {
        InputError::File { reason, .. } => reason.clone(),
        InputError::Io { source, .. } => crate::error::io_reason(source),
        other => other.to_string(),
    }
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
        key: match section {
            "load" => format!("[load] (`{command}` takes its torque and speed from it; see templates/seed000_miter_stress.toml)"),
            _ => format!("[{section}] (`{command}` takes its drives, load and duration from it; see templates/seed002_lumped.toml)"),
        },
    }
    .into())
}

/// Reads the FE stiffness table `simulation.mesh_stiffness = "fe:PATH"`
/// names (PATH relative to the folder of `input`, the parameter file) into
/// `spec`; any other value passes unchanged. A missing or unreadable file,
/// bad columns, or a stiffness out of range is an error naming the key, the
/// value and the path looked at (exit code 2), before any computation.
///
/// PATH must stay in the parameter file's folder or below it, symbolic
/// links followed, unless `paths` is [`Paths::Anywhere`]
/// (`--allow-outside-paths`): a parameter file or table from elsewhere
/// could otherwise make the run read any file of the machine. No refusal
/// echoes what the file holds.
pub fn read_fe_stiffness(
    mut spec: PairSpec,
    input: &Path,
    paths: Paths,
) -> Result<PairSpec, InputError> {
    if let Some(crate::spec::MeshStiffness::Fe { path, table }) =
        &mut spec.simulation.mesh_stiffness
    {
        let base = input.parent().unwrap_or(Path::new(""));
        let file = base.join(&*path);
        let shown = format!(
            "\"fe:{}\" ({})",
            crate::spec::clip(path),
            crate::spec::clip(&file.display().to_string())
        );
        let refuse = |why: String| {
            crate::spec::SpecError::OutOfRange {
            key: "simulation.mesh_stiffness".into(),
            value: format!("{shown}: {why}"),
            allowed: "the path of a readable FE mesh_stiffness.csv (from `bevelforge fe`), relative to the parameter file and inside its folder (--allow-outside-paths lifts the folder rule)".into(),
        }
        };
        confine(base, Path::new(&*path), paths).map_err(refuse)?;
        let text = read_text(&file).map_err(|e| refuse(reason(&e)))?;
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
