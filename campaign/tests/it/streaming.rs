//! A campaign run keeps no time series: its metrics are folded in as the samples come
//! (`run_record::MetricsAccumulator`, on which `Metrics::compute` is built) and each worker
//! resets one controller instance between its runs (`runner::Worker`). Checked here through the
//! real controller FMU (built by `cargo xtask fmu`) and the rapier plant: the metrics equal a
//! straightforward collect-then-compute over the recorded samples, written out below apart from
//! the accumulator, bit for bit; and a campaign run on reused instances writes the results.csv
//! of one run on new instances, but for the wall times.

use campaign::runner::{self, Instances, Options, Worker};
use campaign::{file, plan};
use run_record::metrics::{Metrics, REGION_SCALE, SETTLED_AFTER_S};
use run_record::Sample;
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn fmu_path() -> PathBuf {
    let p = std::env::var_os("ODIN_CONTROLLER_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/fmu/OdinRegionController.fmu"));
    assert!(p.exists(), "{} is missing: run `cargo xtask fmu` first", p.display());
    p
}

/// Runs of 61 s (so that the settled figures have samples) that differ in what the metrics see:
/// a fault, both laws and regions, two initial estimates, noisy sensors with two seeds, the
/// harbour's ocean (its seabed, current, waves and sensors) with and without the wave-filtering
/// observer.
const CAMPAIGN: &str = r#"
duration = 61.0
step = 0.01
[faults]
sets = ["none", "1+5"]
times = [20.0]
[parameters]
kappa_r = [0.25, 0.001]
"#;

/// Law 1 with the box-constrained allocator, as under noise campaigns run it.
const LAW1: &str = "law = [1]\nallocator = [3]\n";

fn plan_of(extra: &str) -> plan::Plan {
    let text = format!("{CAMPAIGN}{extra}");
    plan::expand(&file::parse_in(&text, "streaming.toml", &root().join("campaigns")).unwrap())
}

/// The plans the tests run: the calm paper runs with either law, noisy sensors, the harbour.
fn plans() -> Vec<plan::Plan> {
    [
        "theta_hat_fraction = [0.85, 0.6]\n".to_string(),
        format!("{LAW1}theta_hat_fraction = [0.85, 0.6]\n"),
        format!("{LAW1}sensors = [\"noisy\"]\nsensor_seed = [3, 4]\n"),
        format!("{LAW1}ocean = [\"../scenarios/harbour.toml\"]\nobserver = [\"none\", \"wave_filter\"]\n"),
    ]
    .iter()
    .map(|extra| plan_of(extra))
    .collect()
}

/// The figures of the true or the given pose: (t, f, inside, error) per sample.
type Scored = (f64, f64, bool, f64);

/// The twelve figures of one pose in their [`Metrics`] order, from the whole series at once.
fn tracking(s: &[Scored], fault_time: Option<f64>) -> [f64; 12] {
    let n = s.len() as f64;
    let outside = |v: &[&Scored]| v.iter().filter(|x| !x.2).count() as f64;
    let all: Vec<&Scored> = s.iter().collect();
    let after: Vec<&Scored> = s.iter().filter(|x| fault_time.is_some_and(|tf| x.0 >= tf)).collect();
    let late: Vec<&Scored> = s.iter().filter(|x| x.0 >= SETTLED_AFTER_S).collect();
    let max = |v: &[&Scored], pick: fn(&Scored) -> f64, start: f64| {
        v.iter().map(|x| pick(x)).fold(start, f64::max)
    };
    let rms = |v: &[&Scored]| (v.iter().map(|x| x.3 * x.3).sum::<f64>() / v.len() as f64).sqrt();
    let (fault_max, fault_out) = match fault_time {
        None => (f64::NAN, f64::NAN),
        Some(_) => (
            max(&after, |x| x.2 as u8 as f64 * 0.0 + x.1, f64::NEG_INFINITY),
            outside(&after) / after.len() as f64,
        ),
    };
    assert!(!late.is_empty() && (fault_time.is_none() || !after.is_empty()));
    [
        max(&all, |x| x.1, f64::NEG_INFINITY),
        max(&all, |x| x.3, 0.0),
        rms(&all),
        s.last().unwrap().3,
        outside(&all) / n,
        fault_max,
        fault_out,
        late.iter().filter(|x| x.2).count() as f64 / late.len() as f64,
        s.iter().find(|x| x.2).map_or(f64::NAN, |x| x.0),
        rms(&late),
        max(&late, |x| x.3, 0.0),
        outside(&late) / late.len() as f64,
    ]
}

/// Every metric, in [`Metrics::NAMES`] order, computed from the recorded samples.
fn reference(samples: &[Sample], run: &plan::Run) -> Vec<f64> {
    let norm = |f: &[f64]| f.iter().map(|x| x * x).sum::<f64>().sqrt();
    let h: f64 = samples.iter().map(|s| norm(&s.f_th[..4])).sum();
    let v: f64 = samples.iter().map(|s| norm(&s.f_th[4..])).sum();
    let dist =
        |a: &[f64; 6], b: &[f64; 6]| norm(&std::array::from_fn::<f64, 6, _>(|i| a[i] - b[i]));
    let truth: Vec<Scored> = samples
        .iter()
        .map(|s| {
            let f = s.region_f_true(run.kappa_r, &REGION_SCALE);
            (s.t, f, f <= 0.0, dist(&s.eta, &s.eta_d))
        })
        .collect();
    let seen: Vec<Scored> = samples
        .iter()
        .map(|s| (s.t, s.region_f, s.inside, dist(&s.eta_measured, &s.eta_d)))
        .collect();
    let (t, g) = (tracking(&truth, run.fault_time), tracking(&seen, run.fault_time));
    let rel: Vec<f64> = samples
        .iter()
        .flat_map(|s| {
            (0..8).map(|i| {
                (s.theta_hat[i] - run.theta_min[i]) / (run.theta_max[i] - run.theta_min[i])
            })
        })
        .collect();
    let abs_max = |v: &mut dyn Iterator<Item = f64>| v.map(f64::abs).fold(0.0, f64::max);
    let step = run.step;
    let mut m = vec![(h + v) * step, h * step, v * step];
    m.extend_from_slice(&t[..5]);
    m.push(abs_max(&mut samples.iter().flat_map(|s| s.f_th)));
    m.extend_from_slice(&t[5..9]);
    m.push(rel.iter().copied().fold(f64::INFINITY, f64::min));
    m.push(rel.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    m.push(abs_max(&mut samples.iter().flat_map(|s| s.disturbance_hat)));
    m.extend([h, v, h + v]);
    m.extend_from_slice(&t[9..]);
    m.extend_from_slice(&g);
    m
}

fn assert_same_bits(name: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len());
    for ((metric, g), w) in Metrics::NAMES.iter().zip(got).zip(want) {
        assert_eq!(g.to_bits(), w.to_bits(), "{name}: {metric} = {g}, the reference {w}");
    }
}

#[test]
fn metrics_as_the_run_goes_equal_a_computation_over_the_recorded_samples() {
    let fmu = Arc::new(sim::fmi2::Fmu::load(&fmu_path()).unwrap());
    let all: Vec<usize> = (0..Metrics::NAMES.len()).collect();
    let mut worker = Worker::new(fmu.clone(), Instances::Reuse);
    let mut runs = 0;
    for p in plans() {
        for run in &p.runs {
            let recorded = sim::master::run(fmu.clone(), &run.spec(), |_, _| {}).unwrap();
            let want = reference(&recorded.samples, run);
            let computed = Metrics::compute(
                &recorded.samples,
                run.step,
                run.fault_time,
                run.kappa_r,
                &run.theta_min,
                &run.theta_max,
            );
            assert_same_bits(&run.label, &computed.values(), &want);
            // The campaign's path: no samples kept, the instance reused from the run before.
            let streamed = runner::run_one(&mut worker, run, &all);
            assert_same_bits(&run.label, &streamed.values.unwrap(), &want);
            runs += 1;
        }
    }
    assert_eq!(runs, 4 * 8);
}

/// results.csv without its last column (`wall_time_s`), row by row.
fn rows_without_wall_time(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join(campaign::results::RESULTS)).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.ends_with(",wall_time_s"), "{header}");
    let mut rows: Vec<String> =
        text.lines().map(|l| l.rsplit_once(',').unwrap().0.to_string()).collect();
    rows.sort();
    rows
}

#[test]
fn reused_instances_write_the_results_of_new_instances() {
    let fmu = fmu_path();
    let dir = tempfile::tempdir().unwrap();
    let mut plan = plan_of(&format!("{LAW1}theta_hat_fraction = [0.85, 0.6]\n"));
    // Every metric, so that any state a reset missed shows in some column.
    plan.metrics = Metrics::NAMES.iter().map(|m| m.to_string()).collect();
    let mut rows = Vec::new();
    for (name, instances, threads) in [
        ("fresh", Instances::Fresh, 1),
        ("reused", Instances::Reuse, 1),
        ("reused2", Instances::Reuse, 2),
    ] {
        let out = dir.path().join(name);
        let o = Options {
            fmu: &fmu,
            out: &out,
            resume: false,
            retry_failed: true,
            threads: Some(threads),
        };
        let done = runner::execute_with(&plan, &o, instances, |_, _| {}).unwrap();
        assert_eq!((done.ran, done.failed), (8, 0), "{name}");
        rows.push(rows_without_wall_time(&out));
    }
    assert_eq!(rows[0].len(), 9);
    assert_eq!(rows[1], rows[0], "one thread, one instance reset between the 8 runs");
    assert_eq!(rows[2], rows[0], "two threads");
}
