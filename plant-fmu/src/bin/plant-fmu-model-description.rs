//! Prints `modelDescription.xml` of the OdinPlant FMU (used by `cargo xtask fmu`); with the
//! argument `3`, the FMI 3.0 description of OdinPlant3.fmu.
fn main() {
    match std::env::args().nth(1).as_deref() {
        None => print!("{}", fmi_shell::model_description::<plant_fmu::PlantModel>()),
        Some("3") => print!("{}", fmi_shell::model_description3::<plant_fmu::PlantModel>()),
        Some(other) => {
            eprintln!("usage: plant-fmu-model-description [3]   (got {other})");
            std::process::exit(2);
        }
    }
}
