//! results.csv: one row per finished run, appended and flushed as each run ends, so that a killed
//! campaign keeps every finished run; `done_ids` reads it back for `--resume`.

use crate::plan::{Plan, Run};
use anyhow::{bail, Context, Result};
use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

pub const RESULTS: &str = "results.csv";
pub const PLAN: &str = "plan.json";

/// The columns: what the run was, then the chosen metrics, then how it went.
pub fn header(plan: &Plan) -> Vec<String> {
    let mut h: Vec<String> = ["id", "faults", "fault_time", "kappa_r", "theta_hat_fraction", "current_speed", "current_direction_deg", "f_max", "allocator", "law", "start_offset", "lost_rank"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    h.extend(plan.metrics.iter().cloned());
    h.extend(["status", "wall_time_s"].iter().map(|s| s.to_string()));
    h
}

/// The row of a run: `metrics` holds the chosen metrics' values, or the error of a failed run
/// (whose `n_metrics` cells stay empty).
pub fn row(run: &Run, metrics: Result<&[f64], &str>, n_metrics: usize, wall: f64) -> Vec<String> {
    let faults = if run.fault_set.is_empty() { "none".to_string() } else { run.fault_set.iter().map(|t| t.to_string()).collect::<Vec<_>>().join("+") };
    let mut r = vec![
        run.id.clone(),
        faults,
        run.fault_time.map(|t| t.to_string()).unwrap_or_default(),
        run.kappa_r.to_string(),
        run.theta_hat_fraction.to_string(),
        run.current_speed.to_string(),
        run.current_direction_deg.to_string(),
        run.f_max.to_string(),
        run.allocator.to_string(),
        run.law.to_string(),
        run.start_offset.clone(),
        run.lost_rank.to_string(),
    ];
    match metrics {
        // `{:?}` prints the shortest text that reads back to the same double.
        Ok(values) => {
            r.extend(values.iter().map(|v| format!("{v:?}")));
            r.push("ok".into());
        }
        Err(e) => {
            r.extend(std::iter::repeat_n(String::new(), n_metrics));
            r.push(format!("error: {}", e.replace(['\n', '\r'], " ")));
        }
    }
    r.push(format!("{wall:.3}"));
    r
}

/// Opens the results for appending. Without `resume`, an existing results folder is refused (its
/// runs would be mixed with new ones); with it, the folder must hold the same plan, a torn last
/// line (killed mid-write) is cut off, and the ids already there are returned.
pub fn open(out: &Path, plan: &Plan, resume: bool) -> Result<(csv::Writer<File>, HashSet<String>)> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let path = out.join(RESULTS);
    let plan_path = out.join(PLAN);
    let exists = path.exists();
    if exists && !resume {
        bail!("{} exists: pass --resume to continue that campaign, or choose another --out", path.display());
    }
    if exists {
        let old: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&plan_path).with_context(|| format!("cannot read {}", plan_path.display()))?)
            .with_context(|| format!("{} is not JSON", plan_path.display()))?;
        if old["fingerprint"] != plan.fingerprint.as_str() {
            bail!("{} holds the results of another campaign (plan fingerprint {} here, {} in the file)", out.display(), old["fingerprint"], plan.fingerprint);
        }
    } else {
        std::fs::write(&plan_path, serde_json::to_string_pretty(plan)? + "\n")?;
    }
    let mut file = OpenOptions::new().read(true).append(true).create(true).open(&path)?;
    let done = if exists { cut_torn_line(&mut file, &path)?; done_ids(&path, &header(plan))? } else { HashSet::new() };
    let mut w = csv::WriterBuilder::new().has_headers(false).from_writer(file);
    if !exists {
        w.write_record(header(plan))?;
        w.flush()?;
    }
    Ok((w, done))
}

fn cut_torn_line(file: &mut File, path: &Path) -> Result<()> {
    let mut text = Vec::new();
    file.seek(SeekFrom::Start(0))?;
    file.read_to_end(&mut text)?;
    if let Some(last) = text.iter().rposition(|&b| b == b'\n') {
        if last + 1 < text.len() {
            file.set_len(last as u64 + 1).with_context(|| format!("cannot cut the torn last row of {}", path.display()))?;
        }
    }
    Ok(())
}

/// Ids of the rows already in a results file with this header.
pub fn done_ids(path: &Path, header: &[String]) -> Result<HashSet<String>> {
    let mut r = csv::Reader::from_path(path).with_context(|| format!("cannot read {}", path.display()))?;
    let found: Vec<String> = r.headers()?.iter().map(String::from).collect();
    if found != header {
        bail!("{} has other columns than this campaign records", path.display());
    }
    let mut ids = HashSet::new();
    for rec in r.records() {
        let rec = rec.with_context(|| format!("a row of {}", path.display()))?;
        ids.insert(rec[0].to_string());
    }
    Ok(ids)
}

/// Writes one row and flushes it to the file at once.
pub fn append(w: &mut csv::Writer<File>, row: &[String]) -> Result<()> {
    w.write_record(row)?;
    w.flush()?;
    Ok(())
}

