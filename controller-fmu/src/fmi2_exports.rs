//! The FMU's C interface: the 34 FMI 2.0 co-simulation functions of `fmi-shell`, over
//! [`ControllerModel`]. The shared library built from this crate is `OdinRegionController.so`.

use crate::fmu::ControllerModel;

fmi_shell::export_fmi2!(ControllerModel);
