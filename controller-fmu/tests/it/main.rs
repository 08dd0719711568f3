//! The controller FMU's integration tests in one binary (each extra binary links the FMU and its
//! dependencies again, a cost on 2 cores).

mod allocators_fmu;
mod fmi3_matches_fmi2;
mod fuzz_controller_abi;
mod fuzz_controller_abi3;
mod model_description;
mod reset;
mod variables;
