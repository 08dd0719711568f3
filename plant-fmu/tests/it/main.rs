//! The plant FMU's integration tests in one binary.

mod fmu_model;
mod fuzz_plant_abi;
mod fuzz_plant_families;
mod reset;
