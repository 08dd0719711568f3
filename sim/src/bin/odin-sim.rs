//! `odin-sim`: the paper's experiment end to end (the default, no arguments needed), and the
//! `render` subcommand that draws images from recorded CSVs.

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use scenario::Fault;
use sim::experiment::{run_all, table1, write_outputs, ScenarioFile};
use sim::master::{Coupling, ReferenceMode};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "odin-sim", version, about = "Fault-tolerant region control of the ODIN AUV: the paper's co-simulation through the real controller FMU")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Run both cases x region and conventional control (the default).
    Run(RunArgs),
    /// Render images from existing CSVs.
    Render(render::cli::RenderArgs),
    /// Fault campaigns: runs the odin-campaign binary beside this one (`cargo build -p campaign`;
    /// a dependency on the campaign crate would be a cycle, campaign depends on sim).
    #[command(disable_help_flag = true)]
    Campaign {
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<std::ffi::OsString>,
    },
}

#[derive(Args, Clone)]
struct RunArgs {
    /// Scenario file (TOML; keys: duration, step, kappa_region, kappa_conventional, faults, eta0, f_max, thruster_time_constant, current, l_d_scale, allocator, controller_f_max, law).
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
    /// Thrust allocator of the controller: 0 pseudoinverse (paper), 1 saturation-weighted, 2 l-infinity, 3 box-constrained.
    #[arg(long)]
    allocator: Option<i32>,
    /// The controller's thruster limit F_max (N) used by allocators 1-3 (the plant's is the scenario's f_max).
    #[arg(long)]
    controller_f_max: Option<f64>,
    /// Control law of every run: 0 the paper's (21)-(22), 1 the robust region law (docs/controller.md).
    #[arg(long)]
    law: Option<i32>,
    /// Output folder.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// The controller FMU.
    #[arg(long, default_value = "target/fmu/OdinRegionController.fmu", env = "ODIN_CONTROLLER_FMU")]
    fmu: PathBuf,
    /// Skip the images (plots and 3D scenes).
    #[arg(long)]
    no_images: bool,
    /// No progress bars.
    #[arg(long)]
    quiet: bool,
    /// Order of calls per step: sequential (feedthrough-aware, the default) or jacobi (libcosim's).
    #[arg(long, value_enum, default_value_t = Coupling::Sequential)]
    coupling: Coupling,
    /// Reference: the master sets the eta_d inputs (inputs), or the FMU's built-in path (built-in).
    #[arg(long, value_enum, default_value_t = ReferenceMode::Inputs)]
    reference: ReferenceMode,
}

/// The render subcommand's arguments, parsed on their own for the main job's default images.
#[derive(Parser)]
struct RenderOnly {
    #[command(flatten)]
    args: render::cli::RenderArgs,
}

fn parse_fault(s: &str) -> Result<Fault, String> {
    s.parse()
}

fn run(args: &RunArgs) -> Result<ExitCode> {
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
    if let Some(k) = args.kappa_r {
        scenario.kappa_region = k;
    }
    if !args.faults.is_empty() {
        scenario.faults = args.faults.iter().map(|f| f.to_string()).collect();
    }
    if !args.fmu.exists() {
        anyhow::bail!("{} not found: build it with `cargo xtask fmu` (or run the main job, `scripts/paper.sh`)", args.fmu.display());
    }
    let specs = scenario.runs_with(args.coupling, args.reference)?;
    let results = run_all(&args.fmu, &specs, !args.quiet)?;
    let summaries = write_outputs(&args.out, &results)?;
    for r in &results {
        for m in r.log.iter().filter(|m| m.status >= 1) {
            eprintln!("{}_{}: FMU {}: {}", r.spec.case, r.spec.controller, m.category, m.message);
        }
    }
    println!("{}", table1(&summaries));
    println!("wrote {} (CSV per run, summary.json)", args.out.display());
    if args.no_images {
        return Ok(ExitCode::SUCCESS);
    }
    let mut render_args = vec!["render".to_string(), "--out".into(), args.out.display().to_string()];
    render_args.extend(summaries.iter().map(|s| args.out.join(&s.csv).display().to_string()));
    let render_args = RenderOnly::try_parse_from(render_args).context("render arguments")?;
    Ok(render::cli::run(&render_args.args))
}

fn campaign(args: &[std::ffi::OsString]) -> Result<ExitCode> {
    let exe = std::env::current_exe()?.with_file_name("odin-campaign");
    let status = std::process::Command::new(&exe)
        .args(args)
        .status()
        .with_context(|| format!("cannot start {} (build it with `cargo build -p campaign`)", exe.display()))?;
    Ok(ExitCode::from(status.code().map_or(1, |c| c.clamp(0, 255) as u8)))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Some(Command::Render(r)) => Ok(render::cli::run(r)),
        Some(Command::Run(r)) => run(r),
        Some(Command::Campaign { args }) => campaign(args),
        None => run(&cli.run),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("odin-sim: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
