//! The FMI face of the controller: the variable table and the `Model` over [`region_control::Controller`].
//! The C ABI itself is `fmi-shell`'s, emitted in `crate::fmi2_exports`.

pub mod model;
pub mod variables;

pub use model::ControllerModel;
