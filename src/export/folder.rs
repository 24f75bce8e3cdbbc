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
//!
//! One writer at a time: a run holds an advisory lock (`flock`) on the
//! file `.NAME.lock` beside `NAME/` while it swaps its files in, so two
//! runs into the same `--out` and name cannot interleave their renames
//! (a report of one pair beside the STL of another). The second run waits,
//! saying so on stderr. Names starting with `.` are refused as pair names
//! (`spec::is_valid_name`), so no staging, lock or marker entry can be
//! taken for a job's folder.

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
    /// The folder's name does not fit the file system (checked before
    /// anything is written; names the key `name`).
    #[error("{0}")]
    Name(#[from] crate::spec::SpecError),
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
    check_name_fits(parent, leaf)?;
    let made = missing_ancestors(parent);
    if let Err(e) = std::fs::create_dir_all(parent) {
        remove_empty(&made);
        return Err(io_at(dir)(e));
    }
    remove_stale_staging(parent);
    let lock = match FolderLock::take(dir) {
        Ok(lock) => lock,
        Err(e) => {
            remove_empty(&made);
            return Err(io_at(dir)(e));
        }
    };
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
    drop(lock);
    if let Err(e) = staged {
        // Nor any folder this run made for it (OUT/NAME/ of OUT/NAME/check/).
        remove_empty(&made);
        return Err(io_at(dir)(e));
    }
    Ok(files.iter().map(|(n, _)| dir.join(n)).collect())
}

/// Writes `files` into the folder `dir` (made if missing), each file
/// atomically, for the jobs that add single files to a shared folder
/// (`stress.json` in `NAME/`, `explain --drawing`, batch's summary). On a
/// failure the files written by this call and the folders it made are
/// removed, so a full disk leaves nothing; the error names the file.
pub fn write_files(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<Vec<PathBuf>, WriteError> {
    let made = missing_ancestors(dir);
    let mut written = Vec::new();
    let result = std::fs::create_dir_all(dir)
        .map_err(io_at(dir))
        .and_then(|()| {
            for (name, bytes) in files {
                let path = dir.join(name);
                super::write_atomic(&path, bytes).map_err(io_at(&path))?;
                written.push(path);
            }
            Ok(())
        });
    if let Err(e) = result {
        for path in &written {
            let _ = std::fs::remove_file(path);
        }
        remove_empty(&made);
        return Err(e);
    }
    Ok(written)
}

/// Removes the folders in `made` (deepest first, from
/// [`missing_ancestors`]) that are empty: what a failed run made.
pub fn remove_made(made: &[PathBuf]) {
    remove_empty(made)
}

/// `dir` and its ancestors that do not exist yet, deepest first.
pub fn missing_ancestors(dir: &Path) -> Vec<PathBuf> {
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
        let target = dir.join(name);
        // Named in the error: a folder where NAME/pair.3mf belongs is
        // that entry's fault, not NAME/'s.
        std::fs::rename(fresh.join(name), &target).map_err(|e| {
            let why = match e.kind() {
                std::io::ErrorKind::IsADirectory | std::io::ErrorKind::DirectoryNotEmpty => {
                    "a folder is in the way where this file belongs".to_string()
                }
                _ => crate::error::io_reason(&e),
            };
            std::io::Error::new(e.kind(), format!("{}: {why}", target.display()))
        })?;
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

/// The advisory lock on one output folder (see the module documentation):
/// an exclusive `flock` on `.NAME.lock` beside `NAME/`, the file removed
/// when the lock is dropped.
struct FolderLock {
    file: std::fs::File,
    path: PathBuf,
}

impl FolderLock {
    /// Takes the lock on `dir`, waiting (with a note on stderr) while
    /// another run holds it.
    fn take(dir: &Path) -> std::io::Result<FolderLock> {
        let path = lock_path(dir);
        let mut told = false;
        loop {
            let file = std::fs::OpenOptions::new()
                .create(true)
                .truncate(false)
                .write(true)
                .open(&path)?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    if !told {
                        eprintln!(
                            "waiting for another bevelforge run writing {} (lock {})",
                            dir.display(),
                            path.display()
                        );
                        told = true;
                    }
                    file.lock()?;
                }
                Err(std::fs::TryLockError::Error(e)) => return Err(e),
            }
            // The run before may have removed the file it held: only a
            // lock on the file now at `path` counts, else take it anew.
            if same_file(&file, &path) {
                return Ok(FolderLock { file, path });
            }
        }
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        // Removed while still held, so no run can lock the old file after
        // this one let go of it and think it holds the folder.
        let _ = std::fs::remove_file(&self.path);
        let _ = self.file.unlock();
    }
}

/// `.NAME.lock` beside the folder `dir`.
fn lock_path(dir: &Path) -> PathBuf {
    let parent = dir.parent().unwrap_or_else(|| Path::new("."));
    let leaf = dir.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    parent.join(format!(".{leaf}.lock"))
}

/// Whether the open `file` is the one at `path` now.
fn same_file(file: &std::fs::File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::symlink_metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// Removes `path`, a `.NAME.lock` a killed run left, if no run holds it.
fn remove_unheld_lock(path: &Path) -> bool {
    let Ok(file) = std::fs::OpenOptions::new().write(true).open(path) else {
        return false;
    };
    if file.try_lock().is_err() || !same_file(&file, path) {
        return false;
    }
    std::fs::remove_file(path).is_ok()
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
pub fn process_runs(pid: u32) -> bool {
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
        let is_lock = name
            .to_str()
            .is_some_and(|n| n.starts_with('.') && n.len() > 6 && n.ends_with(".lock"));
        if is_lock && entry.file_type().is_ok_and(|t| t.is_file()) {
            if remove_unheld_lock(&entry.path()) {
                removed.push(entry.path());
            }
            continue;
        }
        let Some(pid) = name.to_str().and_then(staging_pid) else {
            continue;
        };
        if pid == std::process::id() || process_runs(pid) {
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

/// Checks before any computation that a job's folder `name` fits the file
/// system `out` is on: `name` plus the bytes its staging folder
/// `.NAME.new<PID>` adds ([`crate::spec::NAME_SUFFIX_BYTES`]) within that
/// file system's NAME_MAX in bytes (`statvfs`, at the nearest existing
/// ancestor of `out`). Refused naming the key `name`.
pub fn check_name_fits(out: &Path, name: &str) -> Result<(), crate::spec::SpecError> {
    let mut existing = out;
    while !existing.exists() {
        match existing.parent() {
            Some(p) if !p.as_os_str().is_empty() => existing = p,
            _ => {
                existing = Path::new(".");
                break;
            }
        }
    }
    let name_max = nix::sys::statvfs::statvfs(existing).map_or(255, |s| s.name_max() as usize);
    let suffix = crate::spec::NAME_SUFFIX_BYTES;
    if name.len() + suffix <= name_max {
        return Ok(());
    }
    Err(crate::spec::SpecError::OutOfRange {
        key: "name".into(),
        value: format!("\"{}\" ({} bytes)", crate::spec::clip(name), name.len()),
        allowed: format!(
            "at most {} bytes here: the file system of {} takes names of {name_max} bytes, less the {suffix} bytes the staging folder .NAME.new<PID> adds",
            name_max.saturating_sub(suffix),
            crate::spec::clip(&existing.display().to_string())
        ),
    })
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
            // A symbolic link to nothing: a folder cannot be made there
            // (mkdir says "File exists" after all the work).
            Err(_) if std::fs::symlink_metadata(existing).is_ok() => {
                let target = std::fs::read_link(existing).unwrap_or_default();
                return Err(refuse(format!(
                    "{} is a symbolic link to {}, which does not exist; remove the link or create its target",
                    crate::spec::clip(&existing.display().to_string()),
                    crate::spec::clip(&target.display().to_string())
                )));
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
        // A folder that exists but takes no new file with "not found"
        // is a virtual file system (/proc, /sys).
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(refuse(format!(
            "{} takes no new files (a virtual file system such as /proc or /sys); give a folder on a disk",
            existing.display()
        ))),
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
