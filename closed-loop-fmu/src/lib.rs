//! The paper's closed loop as one FMU: `OdinClosedLoop` (FMI 2.0) and `OdinClosedLoop3` (FMI
//! 3.0), one library over `fmi-shell`. Nothing here is new physics or control: [`run`] steps
//! plant-rapier's plant, sim's navigation observer and region-control's controller in process,
//! in the order of odin-sim's master (`sim::master::run`), with the scenario's path and fault
//! schedule; [`scenarios`] are odin-sim's scenario files built in; [`fmu`] is its FMI face (the
//! variable table, the model) and the exports are the shell's.

pub mod fmi2_exports;
pub mod fmi3_exports;
pub mod fmu;
pub mod run;
pub mod scenarios;

// The release binaries for other platforms define the C math functions themselves (portable-math):
// one FMU, the same bits on every platform.
#[cfg(feature = "portable-math")]
portable_math::define_c_math!();
