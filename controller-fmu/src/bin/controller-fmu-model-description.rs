//! Prints the controller FMU's modelDescription.xml, generated from its variable table
//! (`cargo xtask fmu` packs it; the top-level copy is checked against it by a test).
//! With the argument `3`: the FMI 3.0 description of OdinRegionController3.fmu.

use controller_fmu::fmu::ControllerModel;

fn main() {
    match std::env::args().nth(1).as_deref() {
        None => print!("{}", fmi_shell::model_description::<ControllerModel>()),
        Some("3") => print!("{}", fmi_shell::model_description3::<ControllerModel>()),
        Some(other) => {
            eprintln!("usage: controller-fmu-model-description [3]   (got {other})");
            std::process::exit(2);
        }
    }
}
