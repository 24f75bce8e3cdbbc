//! Enums written in the parameter file by name (`"standard"`, `"rigid"`):
//! the one trait the types of `types.rs` and `simulation.rs` share.

/// An enum written in the file as one of a fixed set of names.
pub(crate) trait FileName: Sized {
    /// The names accepted in the file; the same strings serde writes.
    const NAMES: &'static [&'static str];
    fn from_name(name: &str) -> Option<Self>;
}
