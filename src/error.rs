//! The library's error: one variant per layer, each wrapping that layer's own
//! error. Bad input (exit code 2: the user's input, paths, permissions or a
//! full disk) is told apart from failures (exit code 1: a bug).

use std::path::PathBuf;

/// Anything that stops a bevelforge job.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The parameter file is malformed or out of range.
    #[error("{0}")]
    Spec(#[from] crate::spec::SpecError),
    /// The pair cannot be designed from these parameters.
    #[error("{0}")]
    Design(#[from] crate::design::DesignError),
    /// The tooth or blank cannot be built.
    #[error("{0}")]
    Model(#[from] crate::model::ModelError),
    /// The B-rep could not be made (an internal failure).
    #[error("{0}")]
    Brep(#[from] crate::brep::BrepError),
    /// A batch table could not be read, or some of its rows failed.
    #[error("{0}")]
    Batch(#[from] crate::batch::BatchError),
    /// A simulation could not go on with the integrator settings given; what
    /// it computed up to then has been written, marked partial (the message
    /// says where, when and in what state it stopped).
    #[error("{0}")]
    Stopped(String),
    /// The finite-element solver is missing or failed.
    #[error("{0}")]
    Fe(crate::fe::FeError),
    /// A file could not be read or written.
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
    /// A parameter file or table that cannot be taken: a folder, too
    /// large, or not UTF-8 text.
    #[error("{}: {reason}", .path.display())]
    InputFile {
        /// The file.
        path: PathBuf,
        /// Where the first bad byte is.
        reason: String,
    },
}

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
fn user_caused(e: &std::io::Error) -> bool {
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

impl Error {
    /// Process exit code: 2 for bad input, 1 for a failure.
    pub fn exit_code(&self) -> i32 {
        match self {
            // A run that cannot converge is the settings' fault (tolerances,
            // minimum step, stiffness): bad input.
            Error::Spec(_) | Error::Design(_) | Error::Model(_) | Error::Stopped(_) => 2,
            Error::Brep(_) => 1,
            Error::Batch(e) => e.exit_code(),
            Error::Fe(e) => e.exit_code(),
            Error::Io { source, .. } if user_caused(source) => 2,
            Error::Io { .. } => 1,
            Error::Output { .. } | Error::InputFile { .. } => 2,
        }
    }
}
