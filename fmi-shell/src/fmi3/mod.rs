//! FMI 3.0 co-simulation over the same [`crate::Model`] as the FMI 2.0 adapter: the C types
//! and the state machine are FMI 3.0's, the instance core, FMU-state format, value checks
//! and logging filter are shared ([`crate::shared`], [`crate::logging`]), and arrays are a
//! view of the scalar table ([`arrays`]).

pub mod arrays;
pub mod export;
pub mod functions;
pub mod instance;
pub mod state;
pub mod types;
