//! The co-simulation of the paper's experiment: a small FMI 2.0 importer ([`fmi2`]), the
//! master coupling the controller FMU to the rapier plant ([`master`]), the run CSVs written
//! atomically ([`record`]; the columns and the metrics are `run_record`'s), the experiment and
//! Table 1 as `odin-sim run` runs it ([`experiment`]),
//! and outputs written atomically under a manifest ([`atomic`]). A library: the command line and
//! the progress bars are the `odin-sim` binary's (progress comes out through callbacks).

pub mod atomic;
pub mod experiment;
pub mod fmi2;
pub mod master;
pub mod navigate;
pub mod record;
