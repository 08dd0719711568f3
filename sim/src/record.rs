//! A run's CSV (or Parquet file) written as an output file. The columns, the [`Sample`] type,
//! the CSV text and the Parquet encoding are `run_record`'s (defined once for the writer here,
//! the renderer and the Python side); this module only writes them under a temporary name renamed
//! into place ([`crate::atomic`]).

pub use run_record::Sample;
use std::path::Path;

/// Writes the samples (`run_record::write_samples`: the header `t,eta_1,...` and one row per
/// sample) to a temporary name renamed into place; an error names `path`.
pub fn write_csv(path: &Path, samples: &[Sample]) -> anyhow::Result<()> {
    crate::atomic::write_with(path, |out| Ok(run_record::write_samples(out, samples)?))
}

/// The samples a CSV written every `every`-th sample holds: t = 0, every·h, 2·every·h, … and
/// always the last one (the run's end), in order. `every` = 1 is every sample.
pub fn every_nth(samples: &[Sample], every: usize) -> Vec<Sample> {
    assert!(every >= 1, "record_every is at least 1");
    let last = samples.len().saturating_sub(1);
    samples
        .iter()
        .enumerate()
        .filter(|(k, _)| k % every == 0 || *k == last)
        .map(|(_, s)| s.clone())
        .collect()
}

/// How each run's samples are written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RecordFormat {
    /// `<case>_<controller>.csv`: [`run_record::write_samples`], shortest round-trip decimal text.
    #[default]
    Csv,
    /// `<case>_<controller>.parquet`: [`run_record::write_samples_parquet`], the same columns as
    /// binary doubles (less than half the CSV's size, 41 MB against 91 for the main job, and no
    /// float formatting).
    Parquet,
}

impl RecordFormat {
    pub fn extension(self) -> &'static str {
        match self {
            RecordFormat::Csv => "csv",
            RecordFormat::Parquet => "parquet",
        }
    }
}

/// Every `every`-th sample ([`every_nth`]) written to `path` in `format`, under a temporary name
/// renamed into place; an error names `path`. With `every` = 1 the samples are written as they
/// are (no copy), so the default CSV is [`write_csv`]'s bytes as ever. Only the file is thinned:
/// the metrics are computed from every sample in memory.
pub fn write_every(
    path: &Path, samples: &[Sample], every: usize, format: RecordFormat,
) -> anyhow::Result<()> {
    let thinned;
    let samples = if every == 1 {
        samples
    } else {
        thinned = every_nth(samples, every);
        &thinned
    };
    match format {
        RecordFormat::Csv => write_csv(path, samples),
        #[cfg(feature = "parquet")]
        RecordFormat::Parquet => crate::atomic::write_with(path, |out| {
            Ok(run_record::write_samples_parquet(out, samples)?)
        }),
        #[cfg(not(feature = "parquet"))]
        RecordFormat::Parquet => {
            anyhow::bail!(
                "{}: this build has no Parquet writer (sim's feature parquet)",
                path.display()
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t: f64) -> Sample {
        Sample {
            t,
            eta: [0.0; 6],
            nu: [0.0; 6],
            eta_measured: [0.0; 6],
            nu_measured: [0.0; 6],
            eta_d: [0.0; 6],
            f_th: [0.0; 8],
            tau: [0.0; 6],
            region_f: 0.0,
            inside: false,
            theta_hat: [0.0; 8],
            health: [1.0; 8],
            disturbance_hat: [0.0; 3],
        }
    }

    #[test]
    fn every_nth_keeps_the_multiples_and_the_last_sample() {
        let samples: Vec<Sample> = (0..=23).map(|k| at(k as f64)).collect();
        let times = |every| every_nth(&samples, every).iter().map(|s| s.t).collect::<Vec<_>>();
        assert_eq!(times(10), [0.0, 10.0, 20.0, 23.0]);
        // The last sample on a multiple is not written twice.
        assert_eq!(times(23), [0.0, 23.0]);
        assert_eq!(times(1).len(), 24);
        assert_eq!(times(100), [0.0, 23.0]);
        assert!(every_nth(&[], 5).is_empty());
    }
}
