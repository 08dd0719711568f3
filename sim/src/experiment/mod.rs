//! The paper's experiment: both cases × region and conventional control, run in parallel
//! through the real FMU, written to CSV + summary.json, and Table 1 beside the paper's numbers.

mod file;
mod summary;
mod table1;

pub use crate::record::RecordFormat;
pub use file::{ParameterValue, ScenarioFile, MAX_SCENARIO_BYTES, MAX_SUBSTEP_LIMIT};
pub use summary::{write_outputs, write_outputs_as, write_outputs_every, RunSummary};
pub use table1::{table1, table1_against, table1_cell, PAPER_TABLE1, TABLE1_DIVERGED_NS};

use crate::fmi2::Fmu;
use crate::master::{run, RunResult, RunSpec};
use anyhow::{Context, Result};
use rayon::prelude::*;
use std::path::Path;
use std::sync::Arc;

/// Runs the specs in parallel (one FMU instance each, sharing the loaded library). When a run
/// starts, `progress(spec)` gives the callback its steps report to, `(done, total)` as
/// [`crate::master::run`] calls it; the callback is dropped when the run ends. The library draws
/// nothing: `odin-sim` makes a progress bar of each; [`quiet`] reports nowhere.
pub fn run_all<P: FnMut(usize, usize)>(
    fmu_path: &Path, specs: &[RunSpec], progress: impl Fn(&RunSpec) -> P + Sync,
) -> Result<Vec<RunResult>> {
    run_each(fmu_path, specs, progress)?.into_iter().collect()
}

/// [`run_all`] with each run's outcome of its own: a run that fails (a law that diverges, say)
/// leaves the others' results. Only loading the FMU fails the whole.
pub fn run_each<P: FnMut(usize, usize)>(
    fmu_path: &Path, specs: &[RunSpec], progress: impl Fn(&RunSpec) -> P + Sync,
) -> Result<Vec<Result<RunResult>>> {
    let fmu = Arc::new(Fmu::load(fmu_path)?);
    Ok(specs
        .par_iter()
        .map(|spec| {
            let result = run(fmu.clone(), spec, progress(spec));
            result.with_context(|| format!("run {}", spec.label))
        })
        .collect())
}

/// The `progress` of [`run_all`] that reports nowhere.
pub fn quiet(_: &RunSpec) -> impl FnMut(usize, usize) {
    |_, _| {}
}
