//! The navigation FMU's integration tests in one binary.

mod c_abi;
mod fuzz_navigation_abi;
mod observer_model;
mod variables;
