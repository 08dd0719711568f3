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
pub mod metrics;
pub mod parquet_file;

pub use columns::{read_samples, write_samples, Field, ReadError, Row, COLUMN_GROUPS};
pub use metrics::{Metrics, SETTLED_AFTER_S};
pub use parquet_file::write_samples_parquet;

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
    /// without that output). Kept in memory for the campaign metrics, not a CSV column.
    pub disturbance_hat: [f64; 3],
}

impl Sample {
    /// ‖η − η_d‖ over all six components (m and rad together, as the region (33) does).
    pub fn error(&self) -> f64 {
        self.eta.iter().zip(&self.eta_d).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt()
    }
}
