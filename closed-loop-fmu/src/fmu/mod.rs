//! The FMI face of the closed loop: the variable table and the `Model` over [`crate::run::Run`].
//! The C ABI itself is `fmi-shell`'s, emitted in `crate::fmi2_exports` and `crate::fmi3_exports`.

pub mod model;
pub mod variables;

pub use model::ClosedLoopModel;
