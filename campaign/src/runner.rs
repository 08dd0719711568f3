//! Runs a plan on a rayon pool: the library is loaded once, each worker thread keeps one instance
//! of the controller FMU and resets it between its runs ([`Worker`]), each run's metrics are
//! folded in as its samples come ([`run_record::MetricsAccumulator`]: no time series is kept, so
//! memory grows neither with the number of runs nor with their duration) and written as a CSV
//! row when it ends.

use crate::metrics::Metrics;
use crate::plan::{Plan, Run};
use crate::results;
use anyhow::{Context, Result};
use rayon::prelude::*;
use run_record::MetricsAccumulator;
use sim::fmi2::{Fmu, Slave};
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Instant;

pub struct Options<'a> {
    pub fmu: &'a Path,
    pub out: &'a Path,
    pub resume: bool,
    /// With `resume`: run the failed runs of results.csv again (else they are kept as they are).
    pub retry_failed: bool,
    pub threads: Option<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub total: usize,
    pub skipped: usize,
    pub ran: usize,
    pub failed: usize,
    /// Failed runs of an earlier process kept as they are (`retry_failed` false).
    pub kept_failed: usize,
    /// Failed runs of an earlier process run again (part of `ran`).
    pub retried: usize,
    pub wall_s: f64,
}

impl Outcome {
    /// Runs of the plan whose row in results.csv is a failure, after this process.
    pub fn failed_total(&self) -> usize {
        self.failed + self.kept_failed
    }
}

/// The positions in [`Metrics::NAMES`] of the metrics a plan records, in its order.
pub fn pick(metrics: &[String]) -> Result<Vec<usize>> {
    metrics.iter().map(|m| crate::metrics::position(m).map_err(anyhow::Error::msg)).collect()
}

/// What one run gave: its results.csv row and the chosen metrics' values or its error.
#[derive(Debug, Clone)]
pub struct Done {
    pub row: Vec<String>,
    pub values: std::result::Result<Vec<f64>, String>,
    /// Wall time of the run (s), as its row's `wall_time_s` before rounding.
    pub wall_s: f64,
}

/// Whether a worker reuses its controller instance from run to run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Instances {
    /// One instance per worker, fmi2Reset before each run but its first: the same results as
    /// [`Instances::Fresh`] (fmi2Reset restores every start value), without the set-up.
    #[default]
    Reuse,
    /// A new instance for every run (what campaigns did before; kept to test the reuse against).
    Fresh,
}

/// What one worker thread keeps from run to run: the loaded FMU and its controller instance.
pub struct Worker {
    fmu: Arc<Fmu>,
    instances: Instances,
    /// The instance of the last run that ended well (None before the first and after a failure).
    slave: Option<Slave>,
}

impl Worker {
    pub fn new(fmu: Arc<Fmu>, instances: Instances) -> Worker {
        Worker { fmu, instances, slave: None }
    }

    /// An instance in the instantiated state for the run called `label`: the kept one reset,
    /// or a new one (the first run, [`Instances::Fresh`], or a reset the FMU refused).
    fn instance(&mut self, label: &str) -> Result<&mut Slave> {
        let kept = match (self.instances, self.slave.take()) {
            (Instances::Reuse, Some(mut s)) => s.reset().is_ok().then_some(s),
            _ => None,
        };
        let slave = match kept {
            Some(s) => s,
            None => Slave::instantiate(self.fmu.clone(), label)?,
        };
        Ok(self.slave.insert(slave))
    }

    /// The run's metrics, every sample folded in as it comes. A run that fails (or panics) drops
    /// its instance: whatever state it was left in, the next run starts on a new one.
    fn metrics(&mut self, run: &Run) -> Result<Metrics> {
        let spec = run.try_spec()?;
        let mut metrics = MetricsAccumulator::new(
            run.step,
            run.fault_time,
            spec.kappa_r,
            &run.theta_min,
            &run.theta_max,
        );
        let slave = self.instance(&spec.label)?;
        let ran = sim::master::run_on(slave, &spec, &mut metrics, |_, _| {});
        if ran.is_err() {
            self.slave = None;
        }
        ran.map(|_log| metrics.finish())
    }
}

/// Runs one run through the controller FMU and the rapier plant and computes its row. Both the
/// local runner and `--run-json` (the Dask runner's engine) go through here, so that their rows
/// are the same text for the same run. An FMU or plant error, or a panic in the master, fails
/// this run only (its row says why). No sample is kept: the metrics are computed as the run goes.
pub fn run_one(worker: &mut Worker, run: &Run, pick: &[usize]) -> Done {
    let t0 = Instant::now();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        worker.metrics(run).map(|m| {
            let all = m.values();
            pick.iter().map(|&i| all[i]).collect::<Vec<f64>>()
        })
    }));
    let wall_s = t0.elapsed().as_secs_f64();
    let values = match result {
        Ok(Ok(values)) => Ok(values),
        Ok(Err(e)) => Err(format!("{e:#}")),
        Err(panic) => {
            worker.slave = None;
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned());
            Err(format!("the run panicked: {}", what.unwrap_or_else(|| "(no message)".into())))
        }
    };
    let row = match &values {
        Ok(v) => results::row(run, Ok(v), pick.len(), wall_s),
        Err(e) => results::row(run, Err(e), pick.len(), wall_s),
    };
    Done { row, values, wall_s }
}

/// Runs `plan` into `o.out` (with `o.resume`, the runs results.csv does not hold yet, and the
/// failed ones unless `o.retry_failed` is off). `progress(done, total)`
/// is called once before the first run (done = 0) and after each run ends, in order, with
/// `total` the runs this call runs; the library draws nothing (`odin-sim campaign` makes a
/// progress bar of it).
pub fn execute(
    plan: &Plan, o: &Options, progress: impl FnMut(usize, usize) + Send,
) -> Result<Outcome> {
    execute_with(plan, o, Instances::Reuse, progress)
}

/// [`execute`], with each worker's controller instances as `instances` says.
pub fn execute_with(
    plan: &Plan, o: &Options, instances: Instances, progress: impl FnMut(usize, usize) + Send,
) -> Result<Outcome> {
    let started = Instant::now();
    // The folder's lock first: a second process on it fails here and writes nothing.
    let _lock = results::lock(o.out)?;
    let (writer, resumed) = results::open(o.out, plan, o.resume, o.retry_failed)?;
    let done = &resumed.done;
    let todo: Vec<_> = plan.runs.iter().filter(|r| !done.contains(&r.id)).collect();
    let skipped = plan.runs.len() - todo.len();
    let fmu = Arc::new(Fmu::load(o.fmu).with_context(|| format!("loading {}", o.fmu.display()))?);
    let pick = pick(&plan.metrics)?;
    let writer = Mutex::new(writer);
    // The count and the callback under one lock: the calls come in order, one at a time.
    let progress = Mutex::new((0usize, progress));
    {
        let (done, report) = &mut *progress.lock().expect("progress lock");
        report(*done, todo.len());
    }
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = o.threads {
        pool = pool.num_threads(n);
    }
    let pool = pool.build().context("thread pool")?;
    // One worker per thread of the pool, each used by its thread only (the lock is never
    // contended: it only makes the slots shareable).
    let workers: Vec<Mutex<Worker>> = (0..pool.current_num_threads())
        .map(|_| Mutex::new(Worker::new(fmu.clone(), instances)))
        .collect();
    let failed = pool.install(|| {
        todo.par_iter()
            .map(|run| -> Result<bool> {
                let thread = rayon::current_thread_index().expect("a thread of the pool");
                let done = run_one(&mut workers[thread].lock().expect("worker lock"), run, &pick);
                results::append(&mut writer.lock().expect("writer lock"), &done.row)?;
                let (count, report) = &mut *progress.lock().expect("progress lock");
                *count += 1;
                report(*count, todo.len());
                Ok(done.values.is_err())
            })
            .try_fold(|| 0usize, |n, f| f.map(|f| n + f as usize))
            .try_reduce(|| 0, |a, b| Ok(a + b))
    })?;
    Ok(Outcome {
        total: plan.runs.len(),
        skipped,
        ran: todo.len(),
        failed,
        kept_failed: resumed.kept_failed,
        retried: resumed.retried,
        wall_s: started.elapsed().as_secs_f64(),
    })
}
