//! FMI plumbing written once for every FMU of the project: a model implements [`Model`]
//! (its variable table and a few functions over its own data) and invokes
//! [`export_fmi2!`] in a cdylib crate; this crate supplies the C ABI, the standard's state
//! machine, argument checks, logging, FMU-state handling and `modelDescription.xml`.

pub mod fmi2;
pub mod logging;
pub mod model;
pub mod shared;
pub mod xml;

pub use model::*;
pub use xml::model_description;
