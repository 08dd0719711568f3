//! The checked-in top-level modelDescription.xml is the one the variable table generates.

#[test]
fn checked_in_model_description_matches_the_table() {
    let generated = fmi_shell::model_description::<controller_fmu::fmu::ControllerModel>();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription.xml");
    let checked_in = std::fs::read_to_string(path).expect("modelDescription.xml at the repository root");
    assert!(generated == checked_in, "modelDescription.xml is out of date: run `cargo xtask fmu` (it rewrites the top-level copy)");
}
