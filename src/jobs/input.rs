//! Reading the inputs every job starts from: parameter files and tables,
//! refused with the file named when they are folders, too big or not UTF-8.

use crate::error::Error;
use crate::spec::PairSpec;
use std::path::Path;

/// Reads and parses a parameter file. Every section is validated, also
/// those the command does not use: a `[sweep]` with a bad value is refused
/// by `generate` too (exit 2, naming the key), so a file is right or wrong
/// whatever it is run with.
pub fn read_spec(path: &Path) -> Result<PairSpec, Error> {
    let text = read_text(path)?;
    let spec = crate::spec::parse_toml(&text)?;
    // parse_toml has read the TOML, so this parse cannot fail on syntax.
    if let Ok(document) = text.parse::<toml::Table>() {
        crate::sweep::config::read(&document)?;
    }
    Ok(spec)
}

/// Largest parameter file or table read, bytes (a bigger one is refused
/// before it is read).
pub const MAX_INPUT_BYTES: u64 = 16 << 20;

/// Reads a parameter file or table as UTF-8 text: a folder, a file above
/// [`MAX_INPUT_BYTES`] or a byte that is not UTF-8 is refused, naming the
/// file (and the line and column of the bad byte).
pub fn read_text(path: &Path) -> Result<String, Error> {
    let bytes = read_input_bytes(path)?;
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let column = String::from_utf8_lossy(&good[line_start..]).chars().count() + 1;
        Error::InputFile {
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
pub fn read_input_bytes(path: &Path) -> Result<Vec<u8>, Error> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if meta.is_dir() {
        return Err(Error::InputFile {
            path: path.to_path_buf(),
            reason: "is a folder; give a file".into(),
        });
    }
    if meta.len() > MAX_INPUT_BYTES {
        return Err(Error::InputFile {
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
pub fn require_section(file: &Path, section: &str, command: &str) -> Result<(), Error> {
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

#[cfg(test)]
mod tests {
    /// A `[sweep]` value out of range (degree 9; allowed 1 to 4) is refused
    /// by every command that reads the file, naming the key.
    #[test]
    fn a_bad_sweep_section_is_refused_by_every_command() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/input-tests");
        std::fs::create_dir_all(&dir).unwrap();
        let template = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("templates/seed002_sweep.toml"),
        )
        .unwrap();
        let file = dir.join("bad_sweep.toml");
        std::fs::write(&file, template.replace("degree = 3", "degree = 9")).unwrap();
        let e = super::read_spec(&file).unwrap_err().to_string();
        assert!(e.contains("sweep.degree"), "{e}");
        std::fs::write(&file, &template).unwrap();
        assert!(super::read_spec(&file).is_ok());
    }
}
