//! Prints `modelDescription.xml` of the Dahlquist FMU (used by `cargo xtask fmu`).
fn main() {
    print!("{}", fmi_shell::model_description::<dahlquist_fmu::Dahlquist>());
}
