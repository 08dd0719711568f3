//! Prints the closed-loop FMU's modelDescription.xml, generated from its variable table
//! (`cargo xtask fmu` packs it). With the argument `3`: the FMI 3.0 description of
//! OdinClosedLoop3.fmu.

use closed_loop_fmu::fmu::ClosedLoopModel;

fn main() {
    match std::env::args().nth(1).as_deref() {
        None => print!("{}", fmi_shell::model_description::<ClosedLoopModel>()),
        Some("3") => print!("{}", fmi_shell::model_description3::<ClosedLoopModel>()),
        Some(other) => {
            eprintln!("usage: closed-loop-fmu-model-description [3]   (got {other})");
            std::process::exit(2);
        }
    }
}
