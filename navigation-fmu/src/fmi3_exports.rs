//! The FMU's FMI 3.0 interface: `fmi-shell`'s FMI 3.0 adapter over the same [`NavigationModel`]
//! as the FMI 2.0 functions of `crate::fmi2_exports`. The one shared library carries both symbol
//! sets; `cargo xtask fmu` ships it as `OdinNavigation.so` in the FMI 2.0 FMU and as
//! `OdinNavigation3.so` in the FMI 3.0 one.

use crate::fmu::NavigationModel;

fmi_shell::export_fmi3!(NavigationModel);
