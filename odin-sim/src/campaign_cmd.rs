//! `odin-sim campaign FILE --out DIR [--resume [--skip-failed]] [--threads N] [--shard I/N]` (and
//! `--plan` and `--run-json` for the Dask runner), and `odin-sim campaign merge DIR... --out DIR`
//! for the folders of `--shard` (campaign/src/shard.rs). Exit status: 0 every run of the plan ok,
//! 2 some run failed, 1 an error; with `--run-json` (campaign/src/run_json.rs): 0 every run
//! answered, 2 bad input, 1 an error.

use anyhow::Result;
use campaign::run_json::Served;
use campaign::{file, plan, run_json, runner, shard};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Clone, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct CampaignArgs {
    #[command(subcommand)]
    pub action: Option<Action>,
    /// Campaign file (TOML; docs/campaigns.md).
    #[arg(required_unless_present = "run_json")]
    pub file: Option<PathBuf>,
    /// Output folder: results.csv (one row per run) and plan.json.
    #[arg(long, default_value = "out/campaign")]
    pub out: PathBuf,
    /// Continue a campaign in --out: skip the runs finished in results.csv and run the failed ones again.
    #[arg(long)]
    pub resume: bool,
    /// With --resume: keep the failed runs of results.csv as they are instead of running them again.
    #[arg(long, requires = "resume")]
    pub skip_failed: bool,
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only the I-th of N even, contiguous slices of the plan (I from 1 to N, as a Slurm job
    /// array `--array=1-N` numbers its tasks), into --out/shard-I-of-N; `odin-sim campaign merge`
    /// joins the N folders.
    #[arg(long, value_name = "I/N", value_parser = shard::parse)]
    pub shard: Option<(usize, usize)>,
    /// Print the expanded plan as JSON and run nothing.
    #[arg(long)]
    pub plan: bool,
    /// Only check the file and print the number of runs.
    #[arg(long)]
    pub check: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Run the runs given on stdin (one run object of `--plan`'s "runs" per line) one after the
    /// other and print one JSON line per run: id, metrics, results.csv row, wall time, error.
    /// The Dask runner's engine (docs/campaigns.md).
    #[arg(long, conflicts_with_all = ["file", "resume", "threads", "plan", "check", "shard"])]
    pub run_json: bool,
    /// With --run-json: the metrics to compute, comma-separated, in column order (a plan's
    /// "metrics"; default: all).
    #[arg(long, requires = "run_json", value_delimiter = ',')]
    pub metrics: Option<Vec<String>>,
    /// The controller FMU [default: target/fmu/OdinRegionController.fmu, or the one installed
    /// with this odin-sim by the Python wheel]
    #[arg(long, env = "ODIN_CONTROLLER_FMU")]
    pub fmu: Option<PathBuf>,
}

#[derive(Subcommand, Clone, Debug)]
pub enum Action {
    /// Merge the folders of `odin-sim campaign FILE --shard I/N` (every I of one N) into one
    /// folder: results.csv with every run's row in plan order, and the whole plan's plan.json.
    Merge(MergeArgs),
}

#[derive(Args, Clone, Debug)]
pub struct MergeArgs {
    /// The shard folders (OUT/shard-I-of-N), in any order.
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// The merged folder (must not hold a results.csv).
    #[arg(long)]
    pub out: PathBuf,
}

fn merge(m: &MergeArgs) -> Result<ExitCode> {
    let r = shard::merge(&m.dirs, &m.out)?;
    let verdict = match r.failed {
        0 => "every run ok".to_string(),
        n => format!("{n} of {} runs failed: exit status 2", r.runs),
    };
    println!(
        "merged {} shards, {} runs into {}; {verdict}",
        r.shards,
        r.runs,
        m.out.join(campaign::results::RESULTS).display()
    );
    Ok(if r.failed > 0 { ExitCode::from(2) } else { ExitCode::SUCCESS })
}

pub fn run(a: &CampaignArgs) -> Result<ExitCode> {
    if let Some(Action::Merge(m)) = &a.action {
        return merge(m);
    }
    if a.run_json {
        run_json::die_with_parent();
        let all: Vec<String> = campaign::metrics::default_names();
        let metrics = a.metrics.as_ref().unwrap_or(&all);
        return Ok(
            match run_json::serve(
                &crate::controller_fmu::resolve(a.fmu.as_deref())?,
                metrics,
                std::io::stdin().lock(),
                std::io::stdout().lock(),
            )? {
                Served::Answered => ExitCode::SUCCESS,
                Served::Refused(why) => {
                    eprintln!("odin-sim campaign: error: {why}");
                    ExitCode::from(2)
                }
            },
        );
    }
    let Some(path) = &a.file else {
        anyhow::bail!("a campaign FILE is needed (or --run-json)");
    };
    let campaign = file::load(path)?;
    let mut plan = plan::expand(&campaign);
    let mut out = a.out.clone();
    if let Some((i, n)) = a.shard {
        let whole = plan.runs.len();
        plan = plan.shard(i, n);
        out = shard::folder(&a.out, i, n);
        if a.check {
            println!("{}: shard {i}/{n}: {} of {whole} runs", path.display(), plan.runs.len());
            return Ok(ExitCode::SUCCESS);
        }
    }
    if a.plan {
        println!("{}", serde_json::to_string(&plan)?);
        return Ok(ExitCode::SUCCESS);
    }
    if a.check {
        println!("{}: {} runs", path.display(), plan.runs.len());
        return Ok(ExitCode::SUCCESS);
    }
    if a.threads == Some(0) {
        anyhow::bail!("--threads must be at least 1");
    }
    let fmu = crate::controller_fmu::resolve(a.fmu.as_deref())?;
    let o = runner::Options {
        fmu: &fmu,
        out: &out,
        resume: a.resume,
        retry_failed: !a.skip_failed,
        threads: a.threads,
    };
    let bar = crate::progress::campaign_bar(!a.quiet);
    let r = runner::execute(&plan, &o, |done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    });
    bar.finish_and_clear();
    let r = r?;
    let rate = r.ran as f64 / r.wall_s;
    let retried = if r.retried > 0 {
        format!(", {} of them failed before", r.retried)
    } else {
        String::new()
    };
    let kept = if r.kept_failed > 0 {
        format!(" ({} failed, kept by --skip-failed)", r.kept_failed)
    } else {
        String::new()
    };
    let verdict = match r.failed_total() {
        0 => "every run ok".to_string(),
        n => format!("{n} of {} runs failed: exit status 2", r.total),
    };
    println!(
        "{} runs: {} ran ({} failed{retried}), {} already done{kept}; {:.1} s, {rate:.2} runs/s; wrote {}; {verdict}",
        r.total,
        r.ran,
        r.failed,
        r.skipped,
        r.wall_s,
        out.join(campaign::results::RESULTS).display()
    );
    Ok(if r.failed_total() > 0 { ExitCode::from(2) } else { ExitCode::SUCCESS })
}
