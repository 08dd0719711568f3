//! A run's CSV written as an output file. The columns, the [`Sample`] type and the CSV text are
//! `run_record`'s (defined once for the writer here, the renderer and the Python side); this
//! module only writes that text under a temporary name renamed into place ([`crate::atomic`]).

pub use run_record::Sample;
use std::path::Path;

/// Writes the samples (`run_record::write_samples`: the header `t,eta_1,...` and one row per
/// sample) to a temporary name renamed into place; an error names `path`.
pub fn write_csv(path: &Path, samples: &[Sample]) -> anyhow::Result<()> {
    crate::atomic::write_with(path, |out| Ok(run_record::write_samples(out, samples)?))
}
