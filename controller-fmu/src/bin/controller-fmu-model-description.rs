//! Prints the controller FMU's modelDescription.xml, generated from its variable table
//! (`cargo xtask fmu` packs it; the top-level copy is checked against it by a test).

fn main() {
    print!("{}", fmi_shell::model_description::<controller_fmu::fmu::ControllerModel>());
}
