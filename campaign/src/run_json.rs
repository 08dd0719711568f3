//! `odin-sim campaign --run-json [--fmu CONTROLLER.fmu] [--metrics a,b,...]`: runs the runs given on
//! stdin natively and prints their results, one JSON line each. It is the engine of the Dask
//! runner (python/odin_campaign): a task hands a few runs of a plan to one such process, so that
//! each run goes through [`runner::run_one`], the local runner's code, and its row is the local
//! runner's row by construction.
//!
//! Input: one run object per line, as `--plan` / plan.json's `runs` array holds them but with its
//! `ocean` the object of the plan's `oceans` it indexes (a run's own JSON, `Run`'s `Serialize`).
//! Every line is read and checked before anything runs (a refused call runs nothing): unknown or
//! missing keys, wrong types, values a campaign file could not give, and a run whose id or
//! derived values (`label`, `eta0`, `current_ned`, ...) are not what the plan gives for its
//! parameters are refused with the line and the key, exit status 2.
//!
//! Output: one line per run, in input order, written and flushed as each run ends:
//! `{"line": N, "id": ..., "ok": bool, "metrics": {name: value} | null, "row": [...],
//! "wall_time_s": s, "error": null | "..."}`. `row` is the run's results.csv row as text (the
//! local runner's cells); `metrics` holds the chosen metrics' doubles, finite ones as JSON numbers
//! (serde_json writes the shortest text that reads back to the same double) and the others, which
//! JSON cannot hold, as the strings "NaN", "inf" and "-inf". A failed run (an FMU or plant error,
//! a panic in the master) is a line with `ok` false and its `error`; the others still run.
//! Exit status: 0 every run answered (ok or failed), 2 bad input or flags, 1 another error (the
//! FMU cannot be loaded, stdout is closed).

use crate::plan::Run;
use crate::point::{law_of, parse_start_offset, Point};
use crate::runner;
use anyhow::{Context, Result};
use plant_rapier::config::Num;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};
use sim::fmi2::Fmu;
use std::io::{BufRead, Write};
use std::path::Path;
use std::sync::Arc;

/// A refused input line: which line (1-based), which key, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub line: usize,
    pub key: String,
    pub message: String,
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "stdin line {}: key `{}`: {}", self.line, self.key, self.message)
    }
}

impl std::error::Error for InputError {}

/// The keys of a run object, taken one by one (with its key in every message); what is left at
/// the end is an unknown key.
struct Fields {
    map: Map<String, Value>,
}

impl Fields {
    fn take<T: DeserializeOwned>(&mut self, key: &str) -> Result<T, (String, String)> {
        let value = self.map.remove(key).ok_or_else(|| {
            (
                key.to_string(),
                "missing (a run object holds every key of the plan's runs)".to_string(),
            )
        })?;
        let shown = value.to_string();
        serde_json::from_value(value)
            .map_err(|e| (key.to_string(), format!("{shown} is not valid here: {e}")))
    }
}

fn check(ok: bool, key: &str, message: impl FnOnce() -> String) -> Result<(), (String, String)> {
    if ok {
        Ok(())
    } else {
        Err((key.to_string(), message()))
    }
}

/// Parses and checks one input line (`line` is its number, for messages).
pub fn parse_run(text: &str, line: usize) -> Result<Run, InputError> {
    parse_fields(text).map_err(|(key, message)| InputError { line, key, message })
}

fn parse_fields(text: &str) -> Result<Run, (String, String)> {
    let value: Value =
        serde_json::from_str(text).map_err(|e| ("-".to_string(), format!("not JSON: {e}")))?;
    let Value::Object(map) = value else {
        return Err((
            "-".into(),
            "not a JSON object: a line holds one run object of the plan's `runs`".into(),
        ));
    };
    let mut f = Fields { map };
    let given = Run {
        id: f.take("id")?,
        label: f.take("label")?,
        fault_set: f.take("fault_set")?,
        fault_time: f.take("fault_time")?,
        kappa_r: f.take("kappa_r")?,
        theta_hat_fraction: f.take("theta_hat_fraction")?,
        theta_hat_start: f.take("theta_hat_start")?,
        current_speed: f.take("current_speed")?,
        current_direction_deg: f.take("current_direction_deg")?,
        current_ned: f.take("current_ned")?,
        f_max: f.take("f_max")?,
        allocator: f.take("allocator")?,
        law: law_of(f.take("law")?).map_err(|m| ("law".to_string(), m))?,
        start_offset: f.take("start_offset")?,
        eta0: f.take("eta0")?,
        theta_min: f.take("theta_min")?,
        theta_max: f.take("theta_max")?,
        duration: f.take("duration")?,
        step: f.take("step")?,
        lost_rank: f.take("lost_rank")?,
        // Only a campaign with ocean axes gives its runs an ocean.
        ocean: match f.map.contains_key("ocean") {
            true => Some(crate::plan::Ocean::new(f.take("ocean")?)),
            false => None,
        },
    };
    if let Some(key) = f.map.keys().next() {
        return Err((
            key.clone(),
            "unknown key (a run object holds exactly the keys of the plan's runs)".into(),
        ));
    }
    // The axis values, with the rules of a campaign file (axes.rs): a run that file could not give
    // is refused here rather than failing (or panicking) inside the loop.
    let n = vehicle::N_THRUSTERS;
    let set = &given.fault_set;
    check(set.iter().all(|t| (1..=n).contains(t)), "fault_set", || {
        format!("{set:?} names a thruster outside 1..={n}")
    })?;
    check(set.windows(2).all(|w| w[0] < w[1]), "fault_set", || {
        format!("{set:?} is not in ascending order without repeats")
    })?;
    match given.fault_time {
        None => {
            check(set.is_empty(), "fault_time", || format!("null, but the set {set:?} has faults"))?
        }
        Some(t) => {
            check(!set.is_empty(), "fault_time", || {
                format!("{} for a run without faults (the plan gives null)", Num(t))
            })?;
            check((0.0..=given.duration).contains(&t), "fault_time", || {
                format!("{} s is not within the run (0 to {} s)", Num(t), Num(given.duration))
            })?;
        }
    }
    let positive =
        |key: &str, x: f64| check(x > 0.0, key, || format!("{} is not positive", Num(x)));
    positive("kappa_r", given.kappa_r)?;
    positive("theta_hat_fraction", given.theta_hat_fraction)?;
    positive("f_max", given.f_max)?;
    check(given.current_speed >= 0.0, "current_speed", || {
        format!("{} is negative", given.current_speed)
    })?;
    sim::master::step_count(given.duration, given.step).map_err(|(key, m)| (key.to_string(), m))?;
    let offset =
        parse_start_offset(&given.start_offset).map_err(|m| ("start_offset".to_string(), m))?;
    // The ocean's tables are resolved again with the values it shows: a run whose tables are not
    // a valid ocean, or do not say what its values say, is refused (the id then checks the rest).
    let ocean = match &given.ocean {
        None => None,
        Some(o) => {
            let o: &crate::ocean::OceanRun = o;
            let base = crate::ocean::scenario(&o.tables)
                .map_err(|m| ("ocean".to_string(), format!("tables: {m}")))?;
            let again = crate::resolve::resolve(&o.name, &base, &o.overrides())
                .map_err(|m| ("ocean".to_string(), format!("tables: {m}")))?;
            check(&again == o, "ocean", || {
                format!("{} is not what its tables give ({})", to_value(o), to_value(&again))
            })?;
            o.plant(given.f_max, given.current_ned, given.eta0)
                .map_err(|e| ("ocean".to_string(), format!("{e:#}")))?;
            Some(crate::plan::Ocean::new(again))
        }
    };
    // Everything else follows from the axis values: the run is refused unless it is exactly the
    // run the expander makes of them, so that an id in results.csv always means the same run.
    let expected = Run::from_point(&Point {
        fault_set: given.fault_set.clone(),
        fault_time: given.fault_time,
        kappa_r: given.kappa_r,
        theta_hat_fraction: given.theta_hat_fraction,
        current_speed: given.current_speed,
        current_direction_deg: given.current_direction_deg,
        f_max: given.f_max,
        allocator: given.allocator,
        law: given.law,
        start_offset: offset,
        ocean,
        ..Point::new(given.duration, given.step)
    });
    if expected != given {
        let (want, got) = (to_map(&expected), to_map(&given));
        let differ: Vec<&String> = want.keys().filter(|k| want.get(*k) != got.get(*k)).collect();
        if let Some(first) = differ.first() {
            let others = if differ.len() > 1 {
                format!(
                    " (also {})",
                    differ[1..].iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
                )
            } else {
                String::new()
            };
            return Err((
                first.to_string(),
                format!(
                    "{} is not what the plan gives for this run's parameters ({}){others}: pass the runs of `odin-sim campaign FILE --plan` unchanged",
                    got.get(*first).unwrap_or(&Value::Null),
                    want.get(*first).unwrap_or(&Value::Null)
                ),
            ));
        }
    }
    Ok(given)
}

fn to_value(x: &impl serde::Serialize) -> Value {
    serde_json::to_value(x).unwrap_or(Value::Null)
}

fn to_map(run: &Run) -> Map<String, Value> {
    match serde_json::to_value(run) {
        Ok(Value::Object(m)) => m,
        _ => Map::new(),
    }
}

/// A metric as JSON: a number when finite (it reads back to the same double), else the text
/// Rust's Display gives it ("NaN", "inf", "-inf"), which Python's `float()` reads back.
pub fn metric_value(v: f64) -> Value {
    serde_json::Number::from_f64(v)
        .map(Value::Number)
        .unwrap_or_else(|| Value::String(v.to_string()))
}

/// The answer line of one run.
pub fn answer(line: usize, run: &Run, metrics: &[String], done: &runner::Done) -> Value {
    let (ok, values, error) = match &done.values {
        Ok(v) => (
            true,
            Value::Object(
                metrics.iter().cloned().zip(v.iter().map(|&x| metric_value(x))).collect(),
            ),
            Value::Null,
        ),
        Err(e) => (false, Value::Null, Value::String(e.clone())),
    };
    serde_json::json!({
        "line": line,
        "id": run.id,
        "ok": ok,
        "metrics": values,
        "row": done.row,
        "wall_time_s": done.wall_s,
        "error": error,
    })
}

/// Reads every line of `input` and checks it; blank lines are skipped (their numbers still count).
pub fn read_runs(input: impl BufRead) -> Result<Vec<(usize, Run)>, InputError> {
    let mut runs: Vec<(usize, Run)> = Vec::new();
    let mut seen = std::collections::HashMap::new();
    for (i, text) in input.lines().enumerate() {
        let line = i + 1;
        let text = text.map_err(|e| InputError {
            line,
            key: "-".into(),
            message: format!("cannot read: {e}"),
        })?;
        if text.trim().is_empty() {
            continue;
        }
        let run = parse_run(&text, line)?;
        if let Some(first) = seen.insert(run.id.clone(), line) {
            return Err(InputError {
                line,
                key: "id".into(),
                message: format!("{} is also on line {first}: a run is given once", run.id),
            });
        }
        runs.push((line, run));
    }
    Ok(runs)
}

/// What [`serve`] did with its input.
#[derive(Debug, Clone, PartialEq)]
pub enum Served {
    /// Every run was answered (ok or failed): exit status 0.
    Answered,
    /// A bad `--metrics` name or input line: nothing ran. The message says which; exit status 2.
    Refused(String),
}

/// The whole mode: checks the flags and every input line, loads the FMU, then runs the runs one
/// after the other, writing each answer line as it ends.
pub fn serve(
    fmu_path: &Path, metrics: &[String], input: impl BufRead, mut out: impl Write,
) -> Result<Served> {
    let pick = match runner::pick(metrics) {
        Ok(p) => p,
        Err(e) => return Ok(Served::Refused(format!("--metrics: {e:#}"))),
    };
    let runs = match read_runs(input) {
        Ok(r) => r,
        Err(e) => return Ok(Served::Refused(format!("{e}; nothing was run"))),
    };
    if !fmu_path.exists() {
        anyhow::bail!("{} not found: build it with `cargo xtask fmu`", fmu_path.display());
    }
    let fmu =
        Arc::new(Fmu::load(fmu_path).with_context(|| format!("loading {}", fmu_path.display()))?);
    // One instance for every run, reset between them (runner::Worker).
    let mut worker = runner::Worker::new(fmu, runner::Instances::Reuse);
    for (line, run) in &runs {
        let done = runner::run_one(&mut worker, run, &pick);
        let text = serde_json::to_string(&answer(*line, run, metrics, &done))?;
        // A closed stdout (the reader died) ends the process at once: nobody reads the rest.
        writeln!(out, "{text}").and_then(|()| out.flush()).context("cannot write to stdout")?;
    }
    Ok(Served::Answered)
}

/// Makes the kernel kill this process when its parent dies (Linux): a Dask worker killed with
/// SIGKILL cannot clean up its children, and a run left going would take a core from the runs
/// the scheduler gives its replacement. The parent may have died before this call (between fork
/// and here): then the process is already orphaned, which `getppid() == 1` shows for a plain
/// orphan; otherwise it ends at its next write, to the pipe nobody reads.
pub fn die_with_parent() {
    #[cfg(target_os = "linux")]
    {
        // SAFETY: prctl(PR_SET_PDEATHSIG, sig) only sets this process's parent-death signal;
        // getppid and _exit have no preconditions.
        unsafe {
            if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL as libc::c_ulong, 0, 0, 0) == 0
                && libc::getppid() == 1
            {
                libc::_exit(1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::Metrics;
    const METRICS: [&str; Metrics::NAMES.len()] = Metrics::NAMES;

    fn plan() -> crate::plan::Plan {
        let text = "duration = 2\n[faults]\nsets = [\"none\", \"1+5\"]\ntimes = [1]\n[parameters]\ncurrent_speed = [0, 0.1]\ncurrent_direction_deg = [30]\nlaw = [0, 1]\nstart_offset = [\"0\", \"3m+yaw90\"]\n";
        crate::plan::expand(&crate::file::parse(text, "t.toml").unwrap())
    }

    fn line(run: &Run) -> String {
        serde_json::to_string(run).unwrap()
    }

    #[test]
    fn every_run_of_a_plan_reads_back_as_itself() {
        let p = plan();
        assert_eq!(p.runs.len(), 2 * 2 * 2 * 2);
        for r in &p.runs {
            assert_eq!(&parse_run(&line(r), 1).unwrap(), r);
        }
        let text: String = p.runs.iter().map(|r| line(r) + "\n\n").collect();
        let read = read_runs(text.as_bytes()).unwrap();
        assert_eq!(read.iter().map(|(_, r)| r.clone()).collect::<Vec<_>>(), p.runs);
        // Blank lines are skipped but counted.
        assert_eq!(read[1].0, 3);
    }

    /// The line of the plan's first faulted run with `key` replaced by `value` (or removed).
    fn edited(key: &str, value: Option<Value>) -> String {
        let run = plan()
            .runs
            .into_iter()
            .find(|r| r.fault_time.is_some() && r.current_speed > 0.0)
            .unwrap();
        let Value::Object(mut m) = serde_json::to_value(&run).unwrap() else { unreachable!() };
        match value {
            Some(v) => m.insert(key.to_string(), v),
            None => m.remove(key),
        };
        Value::Object(m).to_string()
    }

    fn refused(text: &str) -> InputError {
        parse_run(text, 7).unwrap_err()
    }

    #[test]
    fn bad_lines_are_refused_with_their_line_and_key() {
        use serde_json::json;
        for (key, value, why) in [
            ("kappa_r", Some(json!("fast")), "is not valid here"),
            ("kappa_r", None, "missing"),
            ("kapa_r", Some(json!(0.2)), "unknown key"),
            ("fault_set", Some(json!([1, 9])), "outside 1..=8"),
            ("fault_set", Some(json!([5, 1])), "ascending"),
            ("fault_time", Some(json!(-1.0)), "not within the run"),
            ("fault_time", Some(Value::Null), "has faults"),
            ("allocator", Some(json!(4)), "not an allocator"),
            ("law", Some(json!(2)), "not a control law"),
            ("f_max", Some(json!(0.0)), "not positive"),
            ("start_offset", Some(json!("3")), "no unit"),
            ("eta0", Some(json!([0.0, 0.0, 0.0, 0.0, 0.0, 0.0])), "not what the plan gives"),
            ("current_ned", Some(json!([0.1, 0.0, 0.0])), "not what the plan gives"),
            ("lost_rank", Some(json!(true)), "not what the plan gives"),
        ] {
            let e = refused(&edited(key, value.clone()));
            assert_eq!((e.line, e.key.as_str()), (7, key), "{key} = {value:?}: {e}");
            assert!(e.message.contains(why), "{key} = {value:?}: {e}");
            assert!(e.to_string().starts_with(&format!("stdin line 7: key `{key}`: ")), "{e}");
        }
        // A changed parameter without its id: the id is named, with the one the plan gives.
        let e = refused(&edited("kappa_r", Some(json!(0.3))));
        assert_eq!(e.key, "id", "{e}");
        assert!(e.message.contains("`label`"), "{e}");
        // The duration's rules are the campaign file's.
        let e = refused(&edited("duration", Some(json!(1.005))));
        assert_eq!(e.key, "duration", "{e}");
        assert_eq!(refused("{\"id\": ").key, "-");
        assert!(refused("[1, 2]").message.contains("not a JSON object"));
    }

    #[test]
    fn a_repeated_run_is_refused_naming_both_lines() {
        let r = plan().runs[0].clone();
        let e = read_runs(format!("{}\n{}\n", line(&r), line(&r)).as_bytes()).unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (2, "id"));
        assert!(e.message.contains("line 1"), "{e}");
    }

    #[test]
    fn metrics_are_json_numbers_that_read_back_exactly_and_non_finite_ones_are_strings() {
        for v in [0.1, 1.0 / 3.0, 809.0, -2.5e-300, 1.7976931348623157e308, f64::MIN_POSITIVE] {
            let text = metric_value(v).to_string();
            assert_eq!(text.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{text}");
        }
        assert_eq!(metric_value(f64::NAN), Value::String("NaN".into()));
        assert_eq!(metric_value(f64::INFINITY), Value::String("inf".into()));
        assert_eq!(metric_value(f64::NEG_INFINITY), Value::String("-inf".into()));
    }

    #[test]
    fn a_bad_line_runs_nothing_and_is_refused() {
        let p = plan();
        let text = format!("{}\n{}\n", line(&p.runs[0]), "{\"id\": 1}");
        let mut out = Vec::new();
        // The FMU path is never reached: the input is refused first.
        let served = serve(
            Path::new("/nonexistent.fmu"),
            &[METRICS[0].to_string()],
            text.as_bytes(),
            &mut out,
        )
        .unwrap();
        assert!(
            matches!(&served, Served::Refused(m) if m.starts_with("stdin line 2: key `") && m.ends_with("; nothing was run")),
            "{served:?}"
        );
        assert!(out.is_empty());
        let served =
            serve(Path::new("/nonexistent.fmu"), &["nope".to_string()], "".as_bytes(), &mut out)
                .unwrap();
        assert!(
            matches!(&served, Served::Refused(m) if m.starts_with("--metrics: unknown metric 'nope'")),
            "{served:?}"
        );
        assert!(serve(
            Path::new("/nonexistent.fmu"),
            &[METRICS[0].to_string()],
            line(&p.runs[0]).as_bytes(),
            &mut out
        )
        .is_err());
        assert!(out.is_empty());
    }
}
