//! Prints `modelDescription.xml` of the OdinPlant FMU (used by `cargo xtask fmu`).
fn main() {
    print!("{}", fmi_shell::model_description::<plant_rapier::PlantModel>());
}
