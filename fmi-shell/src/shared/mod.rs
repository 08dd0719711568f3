//! What the FMI 2.0 and FMI 3.0 adapters have in common, written once: the refusal type
//! every entry point returns, the instance core that FMU states copy, the FMU-state byte
//! format, the checks a value goes through before the model sees it, and reading C arrays.
//! Each adapter keeps only what its standard spells differently (C types, state names,
//! which call is allowed where).

pub mod checks;
pub mod ffi;
pub(crate) mod guard;
pub mod machine;
pub mod refusal;
pub mod snapshot;

pub(crate) use guard::{guarded, Guarded};
pub use machine::{transition, Core, MachineState, Outcomes};
pub use refusal::{c_string, panic_text, CallResult, Refusal};
