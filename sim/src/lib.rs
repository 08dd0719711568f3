//! The co-simulation of the paper's experiment: a small FMI 2.0 importer ([`fmi2`]), the
//! master coupling the controller FMU to the rapier plant ([`master`]), the recorder
//! ([`record`]), Table 1 ([`metrics`]), the experiment as the CLI runs it ([`experiment`]), and
//! outputs written atomically under a manifest ([`atomic`]).

pub mod atomic;
pub mod experiment;
pub mod fmi2;
pub mod master;
pub mod metrics;
pub mod record;
