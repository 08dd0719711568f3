//! The navigation observer FMUs: `OdinNavigation` (FMI 2.0) and `OdinNavigation3` (FMI 3.0), one
//! library over `fmi-shell`. The observer is the `navigation` crate; this crate holds only its
//! FMU face: the variable table (the single source of modelDescription.xml), the model that maps
//! value references onto `navigation::Observer`, and the exports.

pub mod fmi2_exports;
pub mod fmi3_exports;
pub mod fmu;

// The release binaries for other platforms define the C math functions themselves (portable-math):
// one FMU, the same bits on every platform.
#[cfg(feature = "portable-math")]
portable_math::define_c_math!();
