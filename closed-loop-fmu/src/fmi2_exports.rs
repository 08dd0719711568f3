//! The FMU's C interface: the FMI 2.0 co-simulation functions of `fmi-shell`, over
//! [`ClosedLoopModel`]. The shared library built from this crate is `OdinClosedLoop.so`.

use crate::fmu::ClosedLoopModel;

fmi_shell::export_fmi2!(ClosedLoopModel);
