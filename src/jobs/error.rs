//! The jobs' error (`crate::Error`): what stops a command, built from the
//! error each layer returns (the analyses' own types, converted here, so no
//! analysis names a job). Bad input (exit code 2: the user's input, paths,
//! permissions or a full disk) is told apart from failures (exit code 1: a
//! bug).

use crate::error::{io_reason, user_caused};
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
    /// Some rows of a batch failed, or shard summaries do not fit.
    #[error("{0}")]
    Batch(#[from] crate::batch::BatchError),
    /// A batch table cannot be read at all (exit code 2): nothing was run.
    #[error("{}: {message}", .path.display())]
    Table {
        /// The table file.
        path: PathBuf,
        /// What is wrong, naming the column or line.
        message: String,
    },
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

impl Error {
    /// A bad value of a key or option: [`SpecError::out_of_range`] as an
    /// [`Error`] (exit code 2).
    ///
    /// [`SpecError::out_of_range`]: crate::spec::SpecError::out_of_range
    pub fn out_of_range(key: &str, value: impl ToString, allowed: &str) -> Error {
        Error::Spec(crate::spec::SpecError::out_of_range(key, value, allowed))
    }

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
            Error::Output { .. } | Error::InputFile { .. } | Error::Table { .. } => 2,
        }
    }
}

impl From<crate::export::WriteError> for Error {
    fn from(e: crate::export::WriteError) -> Error {
        use crate::export::WriteError as W;
        match e {
            W::Io { path, source } => Error::Io { path, source },
            W::Output {
                option,
                path,
                reason,
            } => Error::Output {
                option,
                path,
                reason,
            },
            W::Name(e) => Error::Spec(e),
        }
    }
}

impl From<crate::input::InputError> for Error {
    fn from(e: crate::input::InputError) -> Error {
        use crate::input::InputError as I;
        match e {
            I::Io { path, source } => Error::Io { path, source },
            I::File { path, reason } => Error::InputFile { path, reason },
            I::Table { path, message } => Error::Table { path, message },
            I::Spec(e) => Error::Spec(e),
        }
    }
}

impl From<crate::pair::BuildError> for Error {
    fn from(e: crate::pair::BuildError) -> Error {
        use crate::pair::BuildError as B;
        match e {
            B::Spec(e) => Error::Spec(e),
            B::Design(e) => Error::Design(e),
            B::Model(e) => Error::Model(e),
            B::Brep(e) => Error::Brep(e),
        }
    }
}

/// The analyses' own errors for a bad parameter file, a pair that cannot be
/// designed or a tooth that cannot be built, mapped onto the same variants
/// (one message, one exit code, whichever analysis found it).
macro_rules! from_analysis_error {
    ($($t:path),*) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Error {
                use $t as E;
                match e {
                    E::Spec(e) => Error::Spec(e),
                    E::Design(e) => Error::Design(e),
                    E::Model(e) => Error::Model(e),
                }
            }
        }
    )*};
}
from_analysis_error!(
    crate::stress::StressError,
    crate::dynamics::SetupError,
    crate::multibody::SetupError,
    crate::fe::study::StudyError
);
