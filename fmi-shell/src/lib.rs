//! FMI plumbing written once for every FMU of the project: a model implements [`Model`]
//! (its variable table and a few functions over its own data) and invokes
//! [`export_fmi2!`] (and/or [`export_fmi3!`]) in a cdylib crate; this crate supplies the C
//! ABI, the standard's state machine, argument checks, logging, FMU-state handling and
//! `modelDescription.xml` for FMI 2.0 and 3.0.

pub mod compat;
pub mod fmi2;
pub mod fmi3;
pub mod logging;
pub mod model;
pub mod shared;
pub mod table;
pub mod xml;
pub mod xml3;

pub use model::*;
pub use table::{Element, Table};
pub use xml::model_description;
pub use xml3::model_description3;
