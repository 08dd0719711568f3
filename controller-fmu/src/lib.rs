//! The paper's controller: adaptive region tracking (eqs. 5–22, derived so that V of (26) really
//! decreases: docs/controller.md) and fault-tolerant thrust allocation (eq. 20), as a library, and
//! as the FMI 2.0 co-simulation FMU `OdinRegionController` and the FMI 3.0 one
//! `OdinRegionController3` (the same library) over `fmi-shell`.

pub mod allocation;
pub mod controller;
pub mod law;
pub use scenario::reference;
pub mod region;
pub mod regressor;
pub mod robust;

pub use allocation::{Allocation, AllocationStatus, Allocator, AllocatorKind, AnyAllocator, PseudoinverseAllocator};
pub use controller::Controller;
pub use law::{evaluate, Gains, LawOutput};
pub use reference::{Reference, ScenarioPath};
pub mod fmi2_exports;
pub mod fmi3_exports;
pub mod fmu;
