//! A small FMI 2.0 co-simulation importer, written from the standard as any importer would be:
//! unzip the .fmu, read modelDescription.xml, dlopen `binaries/linux64/<id>.so`, resolve all 34
//! functions, and call them. It shares no code with the exporter (`fmi-shell`), so an ABI
//! mismatch between the two cannot hide.

mod description;
mod library;
mod slave;

pub use description::{ModelDescription, ScalarVariable, VariableType};
pub use library::Fmu;
pub use slave::{LogRecord, Slave};
