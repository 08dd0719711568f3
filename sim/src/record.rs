//! What a run leaves behind: one sample per communication point, and its CSV form.

use anyhow::Result;
use std::path::Path;

/// Everything known at one communication point.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub eta: [f64; 6],
    pub nu: [f64; 6],
    pub eta_d: [f64; 6],
    /// Commanded thruster forces (what the controller output and the plant was given).
    pub f_th: [f64; 8],
    pub tau: [f64; 6],
    pub region_f: f64,
    pub inside: bool,
    pub theta_hat: [f64; 8],
    pub health: [f64; 8],
    /// The controller's `disturbance_hat[1..3]` (law 1's estimate; 0 with law 0, and 0 for an FMU
    /// without that output). Kept in memory for the campaign metrics, not written by [`write_csv`].
    pub disturbance_hat: [f64; 3],
}

impl Sample {
    /// ‖η − η_d‖ over all six components (m and rad together, as the region (33) does).
    pub fn error(&self) -> f64 {
        self.eta.iter().zip(&self.eta_d).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt()
    }
}

fn header() -> Vec<String> {
    let mut h = vec!["t".to_string()];
    for (prefix, n) in [("eta", 6), ("nu", 6), ("eta_d", 6), ("F_th", 8), ("tau", 6)] {
        h.extend((1..=n).map(|i| format!("{prefix}_{i}")));
    }
    h.push("region_f".into());
    h.push("inside_region".into());
    for (prefix, n) in [("theta_hat", 8), ("health", 8)] {
        h.extend((1..=n).map(|i| format!("{prefix}_{i}")));
    }
    h
}

/// Writes the samples with the header the renderer and the docs expect (`t,eta_1,...`), to a
/// temporary name renamed into place ([`crate::atomic`]); an error names `path`.
pub fn write_csv(path: &Path, samples: &[Sample]) -> Result<()> {
    crate::atomic::write_with(path, |out| write_samples(out, samples))
}

/// The CSV text of [`write_csv`] into any writer.
pub fn write_samples(out: impl std::io::Write, samples: &[Sample]) -> Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(header())?;
    let mut row: Vec<String> = Vec::with_capacity(63);
    for s in samples {
        row.clear();
        row.push(s.t.to_string());
        for v in s.eta.iter().chain(&s.nu).chain(&s.eta_d).chain(&s.f_th).chain(&s.tau) {
            row.push(v.to_string());
        }
        row.push(s.region_f.to_string());
        row.push((s.inside as u8).to_string());
        for v in s.theta_hat.iter().chain(&s.health) {
            row.push(v.to_string());
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}
