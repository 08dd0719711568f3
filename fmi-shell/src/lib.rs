//! FMI plumbing written once for every FMU of the project: a model implements [`Model`]
//! (its variable table and a few functions over its own data) and invokes
//! [`export_fmi2!`] (and/or [`export_fmi3!`]) in a cdylib crate; this crate supplies the C
//! ABI, the standard's state machine, argument checks, logging, FMU-state handling and
//! `modelDescription.xml` for FMI 2.0 and 3.0. With the feature `import`, the importer's side
//! that the co-simulation master and `fmi-testkit` share: `import` opens a packaged FMU and
//! [`fmi2::types::Fmi2Api`] is the FMI 2.0 function table both load and every export matches.

pub mod compat;
pub mod fmi2;
pub mod fmi3;
#[cfg(feature = "import")]
pub mod import;
pub mod logging;
pub mod model;
pub mod shared;
pub mod table;
pub mod units;
pub mod xml;
pub mod xml3;

pub use model::*;
pub use table::{Element, Table};
pub use xml::model_description;
pub use xml3::model_description3;
