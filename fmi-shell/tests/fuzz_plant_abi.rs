//! The FMI 2.0 C-ABI fuzzer of `fuzz_controller_abi.rs` (same calls, same properties: no
//! crash, every status fmi2OK..fmi2Error, every fmi2Error on a live instance with a message),
//! on the plant FMU `target/fmu/OdinPlant.fmu`: random and bit-flipped serialized states, NaN
//! and huge inputs (thrust, health, current), huge and bad steps, calls out of order.
//!
//! Needs `cargo xtask fmu`.

const FMU: &str = "OdinPlant";
/// F_th[8], thruster_health[8], current[3].
const MIN_INPUTS: usize = 19;
/// A plant step of h takes h / max_substep (1 ms) rapier sub-steps: 1 s is a thousand.
const H_MAX: f64 = 1.0;
/// Fewer cases than the controller's: each plant step is a rapier world step.
const CASES: u32 = 2_000;

include!("fuzz_fmi2/body.rs");
