//! The FMU's FMI 3.0 interface: `fmi-shell`'s FMI 3.0 adapter over the same [`ClosedLoopModel`]
//! as the FMI 2.0 functions of `crate::fmi2_exports`. The one shared library carries both symbol
//! sets; `cargo xtask fmu` ships it as `OdinClosedLoop.so` in the FMI 2.0 FMU and as
//! `OdinClosedLoop3.so` in the FMI 3.0 one.

use crate::fmu::ClosedLoopModel;

fmi_shell::export_fmi3!(ClosedLoopModel);
