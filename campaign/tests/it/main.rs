//! The campaign crate's integration tests in one binary.

mod ocean;
mod robustness;
mod streaming;
