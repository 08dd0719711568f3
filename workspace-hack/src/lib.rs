//! No code: this crate only fixes the features of shared dependencies (see its Cargo.toml), so
//! that building one package reuses what building the workspace compiled.
