//! The record of one closed-loop run, defined once for every crate that writes or reads it:
//!
//! - [`Sample`]: everything known at one communication point;
//! - [`columns`]: the per-run CSV's columns (`t,eta_1,...`), a table of groups in their order,
//!   the writer (`sim` writes `out/<case>_<controller>.csv` with it) and a reader by header name
//!   (`render` draws from it);
//! - [`parquet_file`]: the same columns as an Apache Parquet file (`odin-sim run --format parquet`);
//! - [`metrics`]: the figures computed from a run's samples, one struct with the names that
//!   summary.json, Table 1 and the campaign results use.
//!
//! No FMI and no command line: `sim`, `render` and `campaign` sit on it, and the Python side reads
//! the same names from `python/odin_campaign/schema.json` (`campaign::schema` writes it
//! and its test fails when the checked-in copy differs).

pub mod columns;
pub mod decimal;
pub mod metrics;
#[cfg(feature = "parquet")]
pub mod parquet_file;

pub use columns::{read_samples, write_samples, Field, ReadError, Row, COLUMN_GROUPS};
pub use metrics::{thruster_group_norms, Metrics, MetricsAccumulator, SETTLED_AFTER_S};
#[cfg(feature = "parquet")]
pub use parquet_file::write_samples_parquet;

/// Everything known at one communication point.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    /// The plant's true pose and velocity (what the metrics score by default).
    pub eta: [f64; 6],
    pub nu: [f64; 6],
    /// What the controller was given as its `eta` / `nu` inputs at this point: the sensor
    /// readings (the true state with ideal sensors), or an estimate of it. Kept in memory for the
    /// `*_measured` metrics, not a CSV column (the default CSVs keep their columns).
    pub eta_measured: [f64; 6],
    pub nu_measured: [f64; 6],
    pub eta_d: [f64; 6],
    /// Commanded thruster forces (what the controller output and the plant was given).
    pub f_th: [f64; 8],
    pub tau: [f64; 6],
    /// The controller's `region_f` and `inside_region` outputs: the region as judged from what
    /// it was given ([`Sample::eta_measured`]), not from the true pose.
    pub region_f: f64,
    pub inside: bool,
    pub theta_hat: [f64; 8],
    pub health: [f64; 8],
    /// The controller's `disturbance_hat[1..3]` (law 1's estimate; 0 with law 0, and 0 for an FMU
    /// without that output). Kept in memory for the campaign metrics, not a CSV column.
    pub disturbance_hat: [f64; 3],
}

impl Sample {
    /// ‖η − η_d‖ over all six components (m and rad together, as the region (33) does), of the
    /// true pose.
    pub fn error(&self) -> f64 {
        distance(&self.eta, &self.eta_d)
    }

    /// ‖η_measured − η_d‖: the error the controller saw.
    pub fn error_measured(&self) -> f64 {
        distance(&self.eta_measured, &self.eta_d)
    }

    /// The region function of the true pose, f = Σᵢ sᵢ (ηᵢ − η_d,ᵢ)² − κ_r², with the operations
    /// of the controller's own `region_f` (region_control::region::region_error: δ = η − η_d,
    /// (s ∘ δ) · δ summed in index order from 0, then − κ_r κ_r), so that with ideal sensors it
    /// is the controller's output bit for bit. No angle is wrapped, as in the controller.
    pub fn region_f_true(&self, kappa_r: f64, scale: &[f64; 6]) -> f64 {
        let mut sum = 0.0;
        for ((eta, eta_d), s) in self.eta.iter().zip(&self.eta_d).zip(scale) {
            let d = eta - eta_d;
            sum += s * d * d;
        }
        sum - kappa_r * kappa_r
    }
}

fn distance(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter().zip(b).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt()
}
