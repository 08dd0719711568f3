//! The FMU's C interface: the FMI 2.0 co-simulation functions of `fmi-shell`, over
//! [`NavigationModel`]. The shared library built from this crate is `OdinNavigation.so`.

use crate::fmu::NavigationModel;

fmi_shell::export_fmi2!(NavigationModel);
