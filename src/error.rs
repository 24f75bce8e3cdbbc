//! What every layer's error shares: the reading of an I/O error for the
//! user. It stands beside the layers (every module may use it) and uses
//! none of them; the jobs' error, `crate::Error`, lives in `jobs::error`.

/// What an I/O error means to the user, naming a full disk as such.
pub fn io_reason(e: &std::io::Error) -> String {
    use std::io::ErrorKind as K;
    // An error that says its own words (the entry at fault, already
    // explained) is shown as it is.
    if e.raw_os_error().is_none() && e.get_ref().is_some() {
        return e.to_string();
    }
    let what = match e.kind() {
        K::StorageFull => "the disk is full (no space left on device)",
        K::QuotaExceeded => "the disk quota is exceeded",
        K::ReadOnlyFilesystem => "the file system is read-only",
        K::PermissionDenied => "permission denied",
        K::NotFound => "no such file or folder",
        K::IsADirectory => "is a folder, not a file",
        K::NotADirectory => "a file is in the way where a folder belongs",
        K::InvalidData => "not UTF-8 text",
        K::FileTooLarge => "the file is too large for the file system",
        _ => return e.to_string(),
    };
    what.to_string()
}

/// Whether an I/O error is the user's or the machine's to fix (a path,
/// a permission, a full disk) rather than a bug.
pub fn user_caused(e: &std::io::Error) -> bool {
    use std::io::ErrorKind as K;
    matches!(
        e.kind(),
        K::NotFound
            | K::PermissionDenied
            | K::AlreadyExists
            | K::StorageFull
            | K::QuotaExceeded
            | K::ReadOnlyFilesystem
            | K::IsADirectory
            | K::NotADirectory
            | K::DirectoryNotEmpty
            | K::InvalidData
            | K::InvalidFilename
            | K::FileTooLarge
            | K::CrossesDevices
    )
}
