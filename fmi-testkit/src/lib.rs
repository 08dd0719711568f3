//! What the tests and benches of the FMU crates need to use a packaged FMU the way an
//! importer does: [`fmu`] unpacks `target/fmu/<name>.fmu` and dlopens its binary, [`fmi2`] and
//! [`fmi3`] resolve the C functions, and [`fuzz2`] / [`fuzz3`] are the C-ABI fuzzers (random
//! call sequences with random arguments: no crash, no fmiFatal, every error logged); [`bench`]
//! is what the FMU benches share; [`reset`] checks fmi2Reset against a new instance.
//!
//! A dev-dependency of `controller-fmu`, `plant-fmu` and `navigation-fmu` only: the FMUs never
//! link it, and `fmi-shell` (the layer below them) does not load anything built above it. The
//! FMUs are built by `cargo xtask fmu`; a test that finds none says so.

pub mod bench;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod fuzz2;
pub mod fuzz3;
pub mod reset;
mod sequence;

/// The two tests of a fuzzer ([`fuzz2::Fuzz2`] or [`fuzz3::Fuzz3`]) in the test file that
/// invokes it: `seed_sequences` (the kept corpus) and `$random` (the random sequences, with
/// proptest's regression file beside that test file).
#[macro_export]
macro_rules! fuzz_tests {
    ($fuzz:expr, $random:ident) => {
        #[test]
        fn seed_sequences() {
            $fuzz.seed_sequences();
        }

        #[test]
        fn $random() {
            $fuzz.random_sequences(file!());
        }
    };
}
