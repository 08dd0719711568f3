//! What the FMI 2.0 and FMI 3.0 adapters have in common, written once: the instance and its
//! core that FMU states copy (`instance`, `machine`), the calls that create, set up, move and
//! free it (`lifecycle`), Get/Set (`values`), the communication step (`stepping`), FMU states
//! and their byte format (`fmu_state`, `snapshot`), the value checks (`checks`), reading C
//! arrays (`ffi`), the guarded call every entry point with an instance goes through (`guard`),
//! the refusal type every entry point returns, and the parts of `modelDescription.xml` both
//! versions write alike (`xml`). Each adapter keeps only what its standard spells differently:
//! C types and signatures, state names, which call is allowed where, how a value reference
//! resolves ([`Fmi`]), the description's version-specific elements.

pub mod checks;
mod exports;
pub mod ffi;
pub(crate) mod fmu_state;
pub(crate) mod guard;
pub mod instance;
pub(crate) mod lifecycle;
pub mod machine;
pub mod refusal;
pub mod snapshot;
pub mod stepping;
pub(crate) mod values;
pub mod xml;

pub use instance::{Fmi, Instance, Resolved};
pub use machine::{transition, Core, MachineState, Outcomes};
pub use refusal::{c_string, panic_text, CallResult, Refusal};
