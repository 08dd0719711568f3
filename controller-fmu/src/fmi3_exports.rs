//! The FMU's FMI 3.0 interface: the 75 functions of `fmi-shell`'s FMI 3.0 adapter over the
//! same [`ControllerModel`] as the FMI 2.0 functions of `crate::fmi2_exports`. The one shared
//! library carries both symbol sets; `cargo xtask fmu` ships it as `OdinRegionController.so`
//! in the FMI 2.0 FMU and as `OdinRegionController3.so` in the FMI 3.0 one.

use crate::fmu::ControllerModel;

fmi_shell::export_fmi3!(ControllerModel);
