//! Dynamics of the pair: the ISO mesh stiffness (`stiffness`) and the 8-DOF
//! lumped-parameter model of seed 002 (`lumped`, set up from the generated
//! geometry by `setup`, run on the shared core of `simcore`, with its
//! drives and expressions, by `run`, swept over speed by `sweep`), written
//! by the job layer's `jobs::simulate` (`bevelforge simulate --model
//! lumped`). Units inside: SI (m, kg, s, N, rad).

pub mod lumped;
pub mod plot;
pub mod run;
pub mod setup;
pub mod stiffness;
pub mod sweep;

pub use setup::SetupError;

#[cfg(test)]
mod tests;
