//! `target/fmu/OdinClosedLoop.ssp`: the closed loop as an SSP 1.0 package (placeholder; written
//! after the FMUs are packaged).

use crate::{Paths, Result};

pub fn write(_paths: &Paths) -> Result<()> {
    Ok(())
}
