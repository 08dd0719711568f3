//! ODIN's plant for the co-simulation: one `rapier3d-f64` rigid body driven by Fossen's
//! hydrodynamic, restoring and thruster forces (docs/plant.md), as a library
//! ([`RapierPlant`]) and as the FMI 2.0 co-simulation FMU `OdinPlant` ([`fmu::PlantModel`]).
//!
//! It exists so that the controller is checked against a physics engine it shares no code
//! with beyond the vehicle's parameters; `vehicle::Rk4Integrator` is the check on the plant.

pub mod config;
pub mod fmu;
pub mod frames;
pub mod ocean;
pub mod plant;
pub mod sensors;
pub mod thrusters;
pub mod waves;

pub use config::{PlantConfig, PlantError, DEFAULT_F_MAX, DEFAULT_MAX_SUBSTEP};
pub use fmu::PlantModel;
pub use plant::{RapierPlant, SNAPSHOT_LEN};
pub use vehicle::{Thrust, Vec3, Vec6};

// The release binaries for other platforms define the C math functions themselves (portable-math):
// one FMU, the same bits on every platform.
#[cfg(feature = "portable-math")]
portable_math::define_c_math!();
