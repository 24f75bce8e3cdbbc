//! Writing a job's folder so that a reader never sees it half written and a
//! failed or killed run leaves nothing behind.
//!
//! Every file is first written into a hidden staging folder beside the
//! target, `.NAME.new<PID>`. A new folder is then renamed into place whole.
//! An existing folder may also hold other jobs' files (`generate` writes
//! `NAME/`, `check` writes `NAME/check/` into it), so only the entries the
//! job owns are replaced: each staged file is renamed over its old copy and
//! the job's files it no longer writes are removed; everything else stays.
//! Marker files (names starting with `.`, such as batch's stamp) are
//! removed first and renamed in last, so a marker never vouches for a
//! folder whose files were not all replaced.
//!
//! On any failure the staging folder is removed. A run killed with
//! SIGKILL cannot clean up, so every run first removes the staging entries
//! (`.X.new<PID>`, `.X.old<PID>`, `.X.tmp<PID>`) of processes that no
//! longer run (no `/proc/PID`) from the folder it writes into.

use crate::error::io_reason;
use std::path::{Path, PathBuf};

/// Why a folder could not be written (exit code 2 when the path, a
/// permission or the disk is to blame, else 1).
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// A file or folder could not be read or written.
    #[error("{}: {}", .path.display(), io_reason(.source))]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// An output option names a place no output can go (checked before
    /// any computation).
    #[error("{option} {}: {reason}", .path.display())]
    Output {
        /// The option as the user wrote it (`--out`).
        option: String,
        /// Its value.
        path: PathBuf,
        /// Why it cannot take the output.
        reason: String,
    },
}

/// Which entries of an existing folder a job replaces.
#[derive(Debug, Clone, Copy)]
pub enum Owned<'a> {
    /// The whole folder is the job's (an analysis' own subfolder).
    Everything,
    /// Only these file names; any other entry is another job's and stays.
    Names(&'a [&'a str]),
}

fn io_at(path: &Path) -> impl FnOnce(std::io::Error) -> WriteError {
    let path = path.to_path_buf();
    move |source| WriteError::Io { path, source }
}

/// Writes `files` as the folder `dir`, replacing any earlier one whole;
/// returns the paths written.
pub fn write_folder(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<Vec<PathBuf>, WriteError> {
    write_folder_owning(dir, files, Owned::Everything)
}

/// Writes `files` into the folder `dir`, replacing only what `owned` names
/// (see the module documentation); returns the paths written. Errors name
/// `dir`, never the staging folder.
pub fn write_folder_owning(
    dir: &Path,
    files: &[(String, Vec<u8>)],
    owned: Owned,
) -> Result<Vec<PathBuf>, WriteError> {
    let parent = dir.parent().unwrap_or_else(|| Path::new("."));
    let leaf = dir.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let made = missing_ancestors(parent);
    if let Err(e) = std::fs::create_dir_all(parent) {
        remove_empty(&made);
        return Err(io_at(dir)(e));
    }
    remove_stale_staging(parent);
    let pid = std::process::id();
    let fresh = parent.join(format!(".{leaf}.new{pid}"));
    let _ = std::fs::remove_dir_all(&fresh);
    let staged = stage(&fresh, files).and_then(|()| match owned {
        Owned::Everything => swap_whole(dir, &fresh, &parent.join(format!(".{leaf}.old{pid}"))),
        Owned::Names(names) if dir.is_dir() => replace_owned(dir, &fresh, files, names),
        Owned::Names(_) => std::fs::rename(&fresh, dir),
    });
    // Gone on success (renamed or emptied) and removed on failure.
    let _ = std::fs::remove_dir_all(&fresh);
    if let Err(e) = staged {
        // Nor any folder this run made for it (OUT/NAME/ of OUT/NAME/check/).
        remove_empty(&made);
        return Err(io_at(dir)(e));
    }
    Ok(files.iter().map(|(n, _)| dir.join(n)).collect())
}

/// `dir` and its ancestors that do not exist yet, deepest first.
fn missing_ancestors(dir: &Path) -> Vec<PathBuf> {
    dir.ancestors()
        .take_while(|a| !a.as_os_str().is_empty() && !a.exists())
        .map(Path::to_path_buf)
        .collect()
}

/// Removes the folders `made` (deepest first) that are empty.
fn remove_empty(made: &[PathBuf]) {
    for d in made {
        if std::fs::remove_dir(d).is_err() {
            break;
        }
    }
}

fn stage(fresh: &Path, files: &[(String, Vec<u8>)]) -> std::io::Result<()> {
    std::fs::create_dir_all(fresh)?;
    for (name, bytes) in files {
        super::write_atomic(&fresh.join(name), bytes)?;
    }
    Ok(())
}

fn swap_whole(dir: &Path, fresh: &Path, old: &Path) -> std::io::Result<()> {
    if dir.exists() {
        std::fs::rename(dir, old)?;
    }
    if let Err(e) = std::fs::rename(fresh, dir) {
        // Put the earlier folder back rather than leave none.
        let _ = std::fs::rename(old, dir);
        return Err(e);
    }
    let _ = std::fs::remove_dir_all(old);
    Ok(())
}

fn is_marker(name: &str) -> bool {
    name.starts_with('.')
}

fn replace_owned(
    dir: &Path,
    fresh: &Path,
    files: &[(String, Vec<u8>)],
    owned: &[&str],
) -> std::io::Result<()> {
    let writes = |n: &str| files.iter().any(|(f, _)| f == n);
    // Markers first: no stamp may describe a folder being replaced.
    for name in owned.iter().filter(|n| is_marker(n)) {
        remove_if_present(&dir.join(name))?;
    }
    let (markers, plain): (Vec<_>, Vec<_>) = files.iter().partition(|(n, _)| is_marker(n));
    for (name, _) in plain.into_iter().chain(markers) {
        std::fs::rename(fresh.join(name), dir.join(name))?;
    }
    for name in owned.iter().filter(|n| !writes(n) && !is_marker(n)) {
        remove_if_present(&dir.join(name))?;
    }
    Ok(())
}

fn remove_if_present(path: &Path) -> std::io::Result<()> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

/// Removes from `dir` the files a job owns (`owned`), leaving other jobs'
/// entries; removes `dir` itself if that leaves it empty.
pub fn remove_owned(dir: &Path, owned: &[&str]) -> std::io::Result<()> {
    for name in owned {
        remove_if_present(&dir.join(name))?;
    }
    if std::fs::read_dir(dir)?.next().is_none() {
        std::fs::remove_dir(dir)?;
    }
    Ok(())
}

/// The PID a staging name `.X.new<PID>`, `.X.old<PID>` or `.X.tmp<PID>`
/// carries, if `name` is one.
fn staging_pid(name: &str) -> Option<u32> {
    if !name.starts_with('.') {
        return None;
    }
    ["new", "old", "tmp"].iter().find_map(|tag| {
        let (head, pid) = name.rsplit_once(&format!(".{tag}"))?;
        (head.len() > 1 && !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
            .then(|| pid.parse().ok())
            .flatten()
    })
}

/// Whether process `pid` runs (Linux: `/proc/PID` exists). Where `/proc`
/// is missing every process counts as running, so nothing is removed.
fn running(pid: u32) -> bool {
    !Path::new("/proc/self").exists() || Path::new(&format!("/proc/{pid}")).exists()
}

/// Removes the staging entries in `dir` left by processes that no longer
/// run (a run killed with SIGKILL); returns what was removed. A PID reused
/// by a new process keeps its entry until that process ends.
pub fn remove_stale_staging(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return vec![];
    };
    let mut removed = vec![];
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(staging_pid) else {
            continue;
        };
        if pid == std::process::id() || running(pid) {
            continue;
        }
        let path = entry.path();
        let gone = match entry.file_type() {
            Ok(t) if t.is_dir() => std::fs::remove_dir_all(&path),
            _ => std::fs::remove_file(&path),
        };
        if gone.is_ok() {
            removed.push(path);
        }
    }
    removed
}

/// Checks before any computation that `out`, given as the option `option`,
/// can take a job's folders: an existing folder, or a path whose nearest
/// existing ancestor is a folder, writable in either case (a probe file is
/// created and removed). Nothing is left behind.
pub fn check_out_dir(option: &str, out: &Path) -> Result<(), WriteError> {
    let refuse = |reason: String| WriteError::Output {
        option: option.to_string(),
        path: out.to_path_buf(),
        reason,
    };
    let mut existing = out;
    loop {
        match std::fs::metadata(existing) {
            Ok(m) if m.is_dir() => break,
            Ok(_) if existing == out => {
                return Err(refuse("is a file, not a folder".into()));
            }
            Ok(_) => {
                return Err(refuse(format!(
                    "{} is a file, so no folder can be made below it",
                    existing.display()
                )))
            }
            Err(_) => match existing.parent() {
                Some(p) if !p.as_os_str().is_empty() => existing = p,
                _ => {
                    existing = Path::new(".");
                    break;
                }
            },
        }
    }
    let probe = existing.join(format!(".bevelforge-probe.tmp{}", std::process::id()));
    match std::fs::File::create(&probe) {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(refuse(format!(
            "cannot write into {}: {}",
            existing.display(),
            io_reason(&e)
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staging_names_and_their_pids() {
        assert_eq!(staging_pid(".seed001_17x35.new7754"), Some(7754));
        assert_eq!(staging_pid(".check.old12"), Some(12));
        assert_eq!(staging_pid(".pinion.step.tmp99"), Some(99));
        assert_eq!(staging_pid("seed.new12"), None);
        assert_eq!(staging_pid(".new12"), None);
        assert_eq!(staging_pid(".a.new"), None);
        assert_eq!(staging_pid(".a.new1x"), None);
        assert_eq!(staging_pid(".bevelforge-batch.json"), None);
    }
}
