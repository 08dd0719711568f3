//! `odin-sim [run]`: the paper's experiment end to end, both cases x region and conventional
//! control, through the controller FMU; the CSVs, summary.json and Table 1, then the images of
//! the runs, drawn from the master's results in memory.

use crate::progress::RunBars;
use anyhow::Result;
use clap::{Args, ValueEnum};
use render::draw::{Options, Run};
use render::{RenderError, Trajectory};
use run_record::Sample;
use scenario::{Allocator, ControllerKind, Fault, Law};
use sim::experiment::{run_each, table1_against, write_outputs_as, RecordFormat, ScenarioFile};
use sim::fmi2::LogRecord;
use sim::master::{Coupling, ReferenceMode, RunResult, RunSpec};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args, Clone)]
pub struct RunArgs {
    /// Scenario file (TOML; keys: duration, step, kappa_region, kappa_conventional, faults, eta0, f_max, thruster_time_constant, current, l_d_scale, allocator, controller_f_max, law, sensors ("ideal" | "noisy"), sensor_seed, usbl_latency, usbl_outlier_probability, usbl_outlier_sigma, dvl_noise_per_speed (docs/ocean.md), record_every, max_substep (the plant's longest rapier step, s: 0.0025 by default, at most 0.01), observer ("none" | "kf" | "wave_filter": docs/navigation.md), and the tables [current_process], [yoerger_thrusters], [seabed], [[obstacles]] and [waves]: docs/ocean.md).
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Duration of each run (s).
    #[arg(long)]
    duration: Option<f64>,
    /// Communication step (s).
    #[arg(long)]
    step: Option<f64>,
    /// Fault of case 2 as THRUSTER@TIME; repeat for several (default: 1@120 and 5@120).
    #[arg(long = "fault", value_parser = parse_fault)]
    faults: Vec<Fault>,
    /// kappa_r of region control.
    #[arg(long)]
    kappa_r: Option<f64>,
    /// Multiply the controller's default adaptation gain L_d = diag(θ̂(0))².
    #[arg(long)]
    l_d_scale: Option<f64>,
    /// Thrust allocator of the controller, by number or name: 0 pseudoinverse (paper), 1 saturation_weighted, 2 minimax (l-infinity), 3 box (box-constrained).
    #[arg(long)]
    allocator: Option<Allocator>,
    /// The controller's thruster limit F_max (N) used by allocators 1-3 (the plant's is the scenario's f_max).
    #[arg(long)]
    controller_f_max: Option<f64>,
    /// Control law of every run, by number or name: 0 paper (the paper's (21)-(22)), 1 robust (the robust region law, docs/controller.md). With law 1 the paper's tracking of each case (law 0) runs alongside, written nowhere, for Table 1 to compare region control with it too.
    #[arg(long)]
    law: Option<Law>,
    /// What stands between the sensors and the controller (docs/navigation.md): none (the readings as they are, the default), kf (an EKF that filters noise), wave_filter (the DP observer: the controller acts on the low-frequency motion only). Also the scenario key `observer`.
    #[arg(long)]
    observer: Option<navigation::ObserverKind>,
    /// Write every N-th sample of each run to its CSV (t = 0, N·h, 2N·h, … and the last sample), N ≥ 1; the default 1 writes every sample. summary.json's metrics and the images use every sample regardless. Also the scenario key `record_every`.
    #[arg(long, value_name = "N", value_parser = parse_record_every, allow_hyphen_values = true)]
    record_every: Option<usize>,
    /// How each run's samples are written: csv (the default, `<case>_<controller>.csv`) or parquet (`<case>_<controller>.parquet`: the same columns as binary doubles, for pandas, polars, Arrow or DuckDB; `odin-sim render` reads only CSVs, the images of this command are drawn either way).
    #[arg(long, value_enum, default_value_t = FormatArg::Csv)]
    format: FormatArg,
    /// Output folder.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// The controller FMU [default: target/fmu/OdinRegionController.fmu, or the one installed
    /// with this odin-sim by the Python wheel]
    #[arg(long, env = "ODIN_CONTROLLER_FMU")]
    fmu: Option<PathBuf>,
    /// Skip the images (plots and 3D scenes).
    #[arg(long)]
    no_images: bool,
    /// No progress bars.
    #[arg(long)]
    quiet: bool,
    /// Order of calls per step: sequential (feedthrough-aware, the default) or jacobi (libcosim's).
    #[arg(long, value_enum, default_value_t = CouplingArg::Sequential)]
    coupling: CouplingArg,
    /// Reference: the master sets the eta_d inputs (inputs), or the FMU's built-in path (built-in).
    #[arg(long, value_enum, default_value_t = ReferenceArg::Inputs)]
    reference: ReferenceArg,
}

/// `sim::master::Coupling` on the command line (the help shows these lines).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum CouplingArg {
    /// Plant state at t → controller inputs → controller outputs at t (direct feedthrough) →
    /// plant and controller step. No delay: what a feedthrough-aware master does.
    Sequential,
    /// Every FMU steps on the values exchanged after the previous step, as libcosim's fixed-step
    /// algorithm does: the thrust applied over [t, t+h] is the controller's output after its
    /// previous step. Used to compare with system-level engines call for call.
    Jacobi,
}

impl From<CouplingArg> for Coupling {
    fn from(c: CouplingArg) -> Self {
        match c {
            CouplingArg::Sequential => Coupling::Sequential,
            CouplingArg::Jacobi => Coupling::Jacobi,
        }
    }
}

/// `sim::experiment::RecordFormat` on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum FormatArg {
    Csv,
    Parquet,
}

impl From<FormatArg> for RecordFormat {
    fn from(f: FormatArg) -> Self {
        match f {
            FormatArg::Csv => RecordFormat::Csv,
            FormatArg::Parquet => RecordFormat::Parquet,
        }
    }
}

/// `sim::master::ReferenceMode` on the command line (the help shows these lines).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum ReferenceArg {
    /// The master evaluates the path and sets the `eta_d*` inputs each step (held over the step).
    Inputs,
    /// The controller's built-in scenario path (`reference = 1`), as a system structure file uses it.
    BuiltIn,
}

impl From<ReferenceArg> for ReferenceMode {
    fn from(r: ReferenceArg) -> Self {
        match r {
            ReferenceArg::Inputs => ReferenceMode::Inputs,
            ReferenceArg::BuiltIn => ReferenceMode::BuiltIn,
        }
    }
}

fn parse_fault(s: &str) -> Result<Fault, String> {
    s.parse()
}

/// N of `--record-every`: a whole number ≥ 1 (clap names the flag in front of the message).
fn parse_record_every(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(0) => Err("0 is not a sample interval (1 writes every sample, N every N-th)".into()),
        Ok(n) => Ok(n),
        Err(_) => Err(format!("{s:?} is not a whole number of samples ≥ 1")),
    }
}

pub fn run(args: &RunArgs) -> Result<ExitCode> {
    let scenario = scenario(args)?;
    let fmu = crate::controller_fmu::resolve(args.fmu.as_deref())?;
    check_fault_times(&scenario, args)?;
    let specs = scenario.runs_with(args.coupling.into(), args.reference.into())?;
    let bars = RunBars::new(!args.quiet);
    // The paper's tracking runs alongside the four, in the same pool, and is written nowhere. It
    // is only a baseline: where it fails (the paper's law can diverge on an observer's estimate
    // in a sea) Table 1 says so and the four runs stand.
    let mut outcomes =
        run_each(&fmu, &[specs.clone(), paper_tracking(&specs)].concat(), |spec| bars.start(spec))?;
    let (paper, paper_failed): (Vec<_>, Vec<_>) =
        outcomes.split_off(specs.len()).into_iter().partition(|r| r.is_ok());
    let results = outcomes.into_iter().collect::<Result<Vec<_>>>()?;
    let paper: Vec<_> = paper.into_iter().filter_map(|r| r.ok()).collect();
    let format = RecordFormat::from(args.format);
    let summaries = write_outputs_as(&args.out, &results, scenario.record_every, format)?;
    for r in results.iter().chain(&paper) {
        for line in log_lines(&r.spec.label, &r.log) {
            eprintln!("{line}");
        }
    }
    println!("{}", table1_against(&summaries, &paper));
    for e in paper_failed.into_iter().filter_map(|r| r.err()) {
        println!("no comparison with the paper's tracking (law 0, same scenario): {e:#}");
    }
    drop(paper);
    let kind = if format == RecordFormat::Parquet { "Parquet" } else { "CSV" };
    println!("wrote {} ({kind} per run, summary.json)", args.out.display());
    if args.no_images {
        return Ok(ExitCode::SUCCESS);
    }
    // The images of the runs just made, from the results in memory (each run's samples are
    // dropped once it is drawn), into the output folder, with the render defaults and the
    // scenario's seabed and obstacles (none by default: open water).
    let solids = specs.first().map(|s| crate::render_cmd::solids(&s.plant)).unwrap_or_default();
    Ok(crate::render_cmd::draw(
        results.into_iter().map(drawable),
        &Options { solids, ..Options::new(&args.out) },
    ))
}

/// The scenario of the run: the file's (or the defaults) with the flags given on top.
fn scenario(args: &RunArgs) -> Result<ScenarioFile> {
    let mut scenario = match &args.scenario {
        Some(p) => ScenarioFile::load(p)?,
        None => ScenarioFile::default(),
    };
    if let Some(d) = args.duration {
        scenario.duration = d;
    }
    if let Some(s) = args.step {
        scenario.step = s;
    }
    if let Some(l) = args.l_d_scale {
        scenario.l_d_scale = l;
    }
    if let Some(a) = args.allocator {
        scenario.allocator = a;
    }
    if let Some(f) = args.controller_f_max {
        scenario.controller_f_max = Some(f);
    }
    if let Some(l) = args.law {
        scenario.law = l;
    }
    if let Some(o) = args.observer {
        scenario.observer = o;
    }
    if let Some(k) = args.kappa_r {
        scenario.kappa_region = k;
    }
    if let Some(n) = args.record_every {
        scenario.record_every = n;
    }
    if !args.faults.is_empty() {
        scenario.faults = args.faults.iter().map(|f| f.to_string()).collect();
    }
    Ok(scenario)
}

/// Refuses a fault of case 2 after the end of the run in the words of the command line: which
/// faults, where they came from (the defaults, `--fault` or the scenario's key `faults`), and the
/// two ways out. The library refuses the same runs (`ScenarioFile::runs_with`) in the words of
/// a scenario file, which know no flags.
fn check_fault_times(scenario: &ScenarioFile, args: &RunArgs) -> Result<()> {
    let end = scenario.duration;
    // A duration or step the run cannot have is refused by the library, naming its key.
    if sim::master::step_count(end, scenario.step).is_err() {
        return Ok(());
    }
    let faults = scenario.fault_list()?;
    // The library's words first (a scenario file's and a campaign's), then the command line's.
    let Err((key, why)) = sim::master::check_fault_times(&faults, end) else {
        return Ok(());
    };
    let late: Vec<String> = faults.iter().filter(|f| f.time > end).map(Fault::to_string).collect();
    let latest = faults.iter().map(|f| f.time).fold(end, f64::max);
    let source = if !args.faults.is_empty() {
        "given with --fault".to_string()
    } else if scenario.faults == ScenarioFile::default().faults {
        "the defaults, as no --fault is given".to_string()
    } else {
        format!(
            "key `faults` of {}",
            args.scenario.as_deref().unwrap_or(Path::new("the scenario")).display()
        )
    };
    let (what, verb) = if late.len() == 1 { ("fault", "is") } else { ("faults", "are") };
    anyhow::bail!(
        "key `{key}`: {why}: case 2's {what} {} ({source}) {verb} after the end of the run at {end} s: give --fault THRUSTER@TIME with TIME within the run (at most {end} s; repeat the flag for several faults), or a --duration of at least {latest} s",
        late.join(", ")
    )
}

/// For a law other than the paper's, the paper's conventional tracking of each case under the
/// same scenario (law 0, the scenario's κ_r of conventional control): Table 1 compares region
/// control against it as well as against that law's own tracking. None for the paper's law,
/// whose tracking is already one of the four runs.
fn paper_tracking(specs: &[RunSpec]) -> Vec<RunSpec> {
    specs
        .iter()
        .filter(|s| s.controller == ControllerKind::Conventional && s.law != Law::Paper)
        .map(|s| RunSpec { law: Law::Paper, label: format!("{}_law0", s.label), ..s.clone() })
        .collect()
}

/// How many copies of one FMU message a run prints before it counts the rest.
const LOG_REPEATS_SHOWN: usize = 3;

/// The lines of a run's FMU log records of status ≥ 1 (warnings and errors), `<run>: FMU
/// <category>: <message>`: the first [`LOG_REPEATS_SHOWN`] of each distinct (category, message)
/// in order, then one line per message that came more often, counting the copies left out (a
/// saturated allocator reports each time it saturates again: 54 times in a harbour run).
fn log_lines(run: &str, log: &[LogRecord]) -> Vec<String> {
    let mut counts: Vec<(&str, &str, usize)> = Vec::new();
    let mut lines = Vec::new();
    for m in log.iter().filter(|m| m.status >= 1) {
        let k = counts
            .iter()
            .position(|(c, t, _)| *c == m.category && *t == m.message)
            .unwrap_or_else(|| {
                counts.push((&m.category, &m.message, 0));
                counts.len() - 1
            });
        counts[k].2 += 1;
        if counts[k].2 <= LOG_REPEATS_SHOWN {
            lines.push(format!("{run}: FMU {}: {}", m.category, m.message));
        }
    }
    for (category, message, n) in counts.into_iter().filter(|(_, _, n)| *n > LOG_REPEATS_SHOWN) {
        lines.push(format!(
            "{run}: FMU {category}: … {} more like this: {message}",
            n - LOG_REPEATS_SHOWN
        ));
    }
    lines
}

/// A run of the master as the renderer draws it: named as its CSV (`<case>_<controller>`), with
/// its own κ_r.
fn drawable(r: RunResult) -> Result<Run, RenderError> {
    Ok(Run {
        stem: format!("{}_{}", r.spec.case, r.spec.controller),
        trajectory: trajectory(&r.samples)?,
        kappa_r: r.spec.kappa_r,
    })
}

/// The columns of the samples the renderer draws, as `Trajectory::from_csv` reads them from the
/// run's CSV (whose numbers read back to the same doubles): inside_region and health as
/// `> 0.5`, checked the same way.
pub fn trajectory(samples: &[Sample]) -> Result<Trajectory, RenderError> {
    let t = Trajectory {
        t: samples.iter().map(|s| s.t).collect(),
        eta: samples.iter().map(|s| s.eta).collect(),
        eta_d: samples.iter().map(|s| s.eta_d).collect(),
        thrust: samples.iter().map(|s| s.f_th).collect(),
        inside_region: samples.iter().map(|s| s.inside).collect(),
        theta_hat: samples.iter().map(|s| s.theta_hat).collect(),
        healthy: samples.iter().map(|s| s.health.map(|h| h > 0.5)).collect(),
    };
    t.validate()?;
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every variant of the library's enums has its command-line value, and the defaults agree.
    #[test]
    fn the_enums_mirror_the_librarys() {
        for c in CouplingArg::value_variants() {
            let back = match Coupling::from(*c) {
                Coupling::Sequential => CouplingArg::Sequential,
                Coupling::Jacobi => CouplingArg::Jacobi,
            };
            assert_eq!(back, *c);
        }
        for r in ReferenceArg::value_variants() {
            let back = match ReferenceMode::from(*r) {
                ReferenceMode::Inputs => ReferenceArg::Inputs,
                ReferenceMode::BuiltIn => ReferenceArg::BuiltIn,
            };
            assert_eq!(back, *r);
        }
        assert_eq!(Coupling::from(CouplingArg::Sequential), Coupling::default());
        assert_eq!(ReferenceMode::from(ReferenceArg::Inputs), ReferenceMode::default());
    }

    /// Each distinct (category, message) of status ≥ 1 is printed at most three times, in the
    /// order they came, and the copies left out are counted once per message.
    #[test]
    fn repeated_fmu_messages_are_counted_not_repeated() {
        let record = |status, category: &str, message: &str| LogRecord {
            status,
            category: category.into(),
            message: message.into(),
        };
        let mut log = Vec::new();
        for k in 0..5 {
            log.push(record(1, "logStatusWarning", "saturated"));
            log.push(record(0, "logEvents", "healthy again"));
            if k == 1 {
                log.push(record(3, "logStatusError", "once"));
            }
            if k < 4 {
                // The same text in another category is another message.
                log.push(record(1, "logEvents", "saturated"));
            }
        }
        let expected = [
            "r: FMU logStatusWarning: saturated",
            "r: FMU logEvents: saturated",
            "r: FMU logStatusWarning: saturated",
            "r: FMU logStatusError: once",
            "r: FMU logEvents: saturated",
            "r: FMU logStatusWarning: saturated",
            "r: FMU logEvents: saturated",
            "r: FMU logStatusWarning: … 2 more like this: saturated",
            "r: FMU logEvents: … 1 more like this: saturated",
        ];
        assert_eq!(log_lines("r", &log), expected);
        assert!(log_lines("r", &[record(0, "logEvents", "fine")]).is_empty());
    }

    /// The paper's tracking runs alongside only for another law, as law 0 with the rest of the
    /// conventional run's spec.
    #[test]
    fn the_papers_tracking_runs_alongside_another_law_only() {
        let specs = ScenarioFile::default().runs().unwrap();
        assert!(paper_tracking(&specs).is_empty());
        let law1 = ScenarioFile { law: Law::Robust, ..ScenarioFile::default() }.runs().unwrap();
        let extra = paper_tracking(&law1);
        assert_eq!(extra.len(), 2);
        for (e, conv) in
            extra.iter().zip(law1.iter().filter(|s| s.controller == ControllerKind::Conventional))
        {
            assert_eq!(
                (e.law, e.case, e.controller, e.kappa_r, &e.faults),
                (Law::Paper, conv.case, conv.controller, conv.kappa_r, &conv.faults)
            );
            assert_eq!(e.label, format!("{}_conventional_law0", conv.case));
        }
        assert_eq!(extra[0].kappa_r, ScenarioFile::default().kappa_conventional);
    }

    /// The samples in memory give the trajectory their CSV gives.
    #[test]
    fn a_run_in_memory_is_the_run_its_csv_holds() {
        let samples: Vec<Sample> = (0..50)
            .map(|k| {
                let x = k as f64 * 0.1 + 1.0 / 3.0;
                let eta = [x, -x, 0.1 * x, 1e-3, -2e-3, 0.7];
                Sample {
                    t: k as f64 * 0.01,
                    eta,
                    nu: [0.0; 6],
                    eta_measured: eta,
                    nu_measured: [0.0; 6],
                    eta_d: [x + 0.05, -x, 0.1 * x, 0.0, 0.0, 0.7],
                    f_th: std::array::from_fn(|i| i as f64 * x - 3.0),
                    tau: [0.0; 6],
                    region_f: -0.1,
                    inside: k % 3 == 0,
                    theta_hat: std::array::from_fn(|i| 0.85 * (i + 1) as f64 + x * 1e-7),
                    health: std::array::from_fn(|i| if i == 4 && k > 20 { 0.0 } else { 1.0 }),
                    disturbance_hat: [0.0; 3],
                }
            })
            .collect();
        let mut csv = Vec::new();
        run_record::write_samples(&mut csv, &samples).unwrap();
        let read = Trajectory::from_reader(csv.as_slice()).unwrap();
        let mem = trajectory(&samples).unwrap();
        assert_eq!(
            (&mem.t, &mem.eta, &mem.eta_d, &mem.thrust),
            (&read.t, &read.eta, &read.eta_d, &read.thrust)
        );
        assert_eq!(
            (&mem.inside_region, &mem.theta_hat, &mem.healthy),
            (&read.inside_region, &read.theta_hat, &read.healthy)
        );
    }
}
