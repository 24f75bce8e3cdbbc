//! The job layer: one module per subcommand. A job reads its input files,
//! checks the options the analyses do not know about (the `--` names),
//! calls the analyses (pure functions over typed inputs), turns their typed
//! results into files (JSON, CSV through [`crate::export::csv_text`], SVG)
//! and writes them through the one output module, [`crate::export::folder`]
//! (a whole folder, swapped in atomically); it returns the text the command
//! line prints. Each job also offers its files in memory (`*_outputs`), as
//! the Python binding uses them.
//!
//! `batch` and `sweep` are jobs too (they live in their own modules,
//! `crate::batch` and `crate::sweep`, for their size); `fe` joins here when
//! its job moves out of `crate::fe`.

pub mod batch;
pub mod ccx;
pub mod check;
pub mod error;
pub mod explain;
pub mod fe;
pub mod generate;
pub mod keys;
pub mod ltca;
pub mod meshcheck;
pub mod sim_folder;
pub mod simulate;
pub mod simulate_multibody;
pub mod stress;
pub mod sweep;
