//! The integration tests, one crate with a module per capability (one
//! build, one binary; `cargo test --release --locked --test it MODULE::`
//! runs one of them). They run the real binary or the library's public API
//! and share [`helpers`].

mod helpers;

// The command line as a whole: refusals, determinism, hostile inputs.
mod cli;
mod hostile_corpus;
mod refusals;

// One module per command.
mod batch;
mod check;
mod cluster;
mod fe;
mod fe_stiffness_tables;
mod multibody;
mod simulate_lumped;
mod stated;
mod stress;
mod sweep;

// Files read back by other readers (OpenCascade, lib3mf, trimesh).
mod exchange;
mod interop;

// Guards over the whole repository.
mod layering;
mod outputs_unchanged;
mod readme;
