//! bevelforge: exact straight bevel gear solids and their analysis.
//!
//! Layers, top first; an arrow only points down (a module uses its own
//! layer and those below it, never one above). The order is ARCHITECTURE.md's
//! and `tests/it/layering.rs` checks it; only the (I/O) layers read files, write
//! files or print.
//!
//! - `cli` (I/O): the command line; hands each subcommand to its job.
//! - `jobs`, `batch`, `sweep` (I/O): the job layer, one module per subcommand.
//! - `input` (I/O): reading parameter files and tables (batch, FE stiffness).
//! - `pair`: the built pair (`build_pair`) and its files' bytes, in memory.
//! - `fe`, `multibody`: FE contact analysis (CalculiX); the multibody model.
//! - `ltca`, `dynamics`: loaded tooth contact analysis; the lumped model.
//! - `simcore`: the simulation core both dynamic models run on (integrators, run loop, drives).
//! - `stress`: ISO 10300, AGMA 2003 and Hertz ratings, materials.
//! - `kinematics`, `meshcheck`: the rolled pair (unloaded TCA); the mesh cross-check.
//! - `drawing`: axial-section drawings and SVG chart primitives, in memory.
//! - `export` (I/O): STEP, STL, 3MF, CSV bytes; atomic file and folder writes.
//! - `brep`, `mesh`, `mass`: certified B-rep, watertight STL mesh, mass properties.
//! - `model`: the faces of a whole gear, exact maps.
//! - `tooth`: analytic tooth outline and flank surfaces.
//! - `design`: the pair's numbers from its parameters.
//! - `spec`: parameter files.
//! - `geom`, `numfmt`: numerics (quadrature, roots); the one number formatter of printed text.
//!
//! `error` (the reading of an I/O error) stands beside them: every module
//! may use it and it uses none. Each analysis returns its own error type;
//! `crate::Error` (`jobs::error`), what stops a command, is the jobs'.
//! Units inside: mm, rad, kg.

#![warn(missing_docs)]

pub mod batch;
pub mod brep;
pub mod cli;
pub mod design;
pub mod drawing;
pub mod dynamics;
pub mod error;
pub mod export;
pub mod fe;
pub mod geom;
pub mod input;
pub mod jobs;
pub mod kinematics;
pub mod ltca;
pub mod mass;
pub mod mesh;
pub mod meshcheck;
pub mod model;
pub mod multibody;
pub mod numfmt;
pub mod pair;
pub mod simcore;
pub mod spec;
pub mod stress;
pub mod sweep;
pub mod tooth;

pub use jobs::error::Error;
