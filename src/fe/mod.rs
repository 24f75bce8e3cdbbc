//! Finite-element contact analysis, solved by CalculiX (`ccx` 2.20; its
//! User's Manual is the reference for every keyword written). The parts are
//! pure: [`mesh`] builds structured C3D20R hexahedral meshes from parameter
//! maps, [`inp`] writes the input deck as text, [`frd`] and [`dat`] read the
//! solver's result text into typed values, [`cases`] holds the models with
//! closed-form answers the pipeline is checked against, [`study`] sets a
//! run up and assembles its report, [`report`], [`plot`] and [`vtu`] make
//! the output files' bytes. Running `ccx` in a scratch folder and writing
//! the files are the job layer's work (`jobs::ccx`, `jobs::fe`).
//!
//! Units: mm, N, MPa, rad.

pub mod cases;
pub mod dat;
pub mod dynamic;
pub mod frd;
pub mod gear;
pub mod inp;
pub mod mesh;
pub mod pair;
pub mod plot;
pub mod post;
pub mod report;
pub mod results;
pub mod study;
pub mod vtu;

/// Why an FE run could not be done.
#[derive(Debug, thiserror::Error)]
pub enum FeError {
    /// The solver is not installed (bad set-up: exit 2).
    #[error("CalculiX solver `{program}` not found ({why}); install it (Debian/Ubuntu: `apt-get install calculix-ccx`) or set CCX to the ccx executable")]
    MissingSolver {
        /// The program looked for.
        program: String,
        /// What the system said.
        why: String,
    },
    /// ccx ran but failed (exit 1).
    #[error("CalculiX failed on {job} (exit status {status}): {tail}")]
    SolverFailed {
        /// The job name.
        job: String,
        /// Its exit status.
        status: String,
        /// The last lines of its output.
        tail: String,
    },
    /// The solver's output could not be read (exit 1).
    #[error("CalculiX output {file}: {why}")]
    Read {
        /// Which file.
        file: String,
        /// What is wrong, with the line.
        why: String,
    },
}

impl FeError {
    /// Process exit code: 2 for a missing solver (set-up), 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            FeError::MissingSolver { .. } => 2,
            _ => 1,
        }
    }
}
