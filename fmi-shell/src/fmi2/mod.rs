//! FMI 2.0 co-simulation over a [`crate::Model`].

pub mod export;
pub mod functions;
pub mod instance;
pub mod snapshot;
pub mod state;
pub mod types;
