//! Prints the navigation FMU's modelDescription.xml, generated from its variable table
//! (`cargo xtask fmu` packs it). With the argument `3`: the FMI 3.0 description of
//! OdinNavigation3.fmu.

use navigation_fmu::fmu::NavigationModel;

fn main() {
    match std::env::args().nth(1).as_deref() {
        None => print!("{}", fmi_shell::model_description::<NavigationModel>()),
        Some("3") => print!("{}", fmi_shell::model_description3::<NavigationModel>()),
        Some(other) => {
            eprintln!("usage: navigation-fmu-model-description [3]   (got {other})");
            std::process::exit(2);
        }
    }
}
