//! `odin-sim`, the workspace's one binary: `run` (the default, no arguments needed) is the paper's
//! experiment end to end, `render` draws images of recorded runs, and `campaign` runs fault
//! campaigns (and serves the Dask runner: `--plan`, `--run-json`); `report` writes one
//! interactive HTML page of a run folder. The argument parsing and the progress bars are here;
//! the libraries below (`sim`, `campaign`, `render`, `report`) have neither.

mod campaign_cmd;
mod controller_fmu;
mod progress;
mod render_cmd;
mod report_cmd;
mod run_cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "odin-sim",
    version,
    about = "Fault-tolerant region control of the ODIN AUV: the paper's co-simulation through the real controller FMU"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: run_cmd::RunArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Run both cases x region and conventional control (the default).
    Run(run_cmd::RunArgs),
    /// Render images from existing CSVs.
    Render(render_cmd::RenderArgs),
    /// Fault campaigns through the controller FMU: many closed-loop runs, one CSV row each.
    #[command(version)]
    Campaign(campaign_cmd::CampaignArgs),
    /// An interactive HTML report of a run folder (FOLDER/report.html): 3D path, region, thrust, Table 1.
    Report(report_cmd::ReportArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (who, result) = match &cli.command {
        Some(Command::Render(r)) => ("odin-sim", Ok(render_cmd::run(r))),
        Some(Command::Run(r)) => ("odin-sim", run_cmd::run(r)),
        Some(Command::Campaign(c)) => ("odin-sim campaign", campaign_cmd::run(c)),
        Some(Command::Report(r)) => ("odin-sim report", report_cmd::run(r)),
        None => ("odin-sim", run_cmd::run(&cli.run)),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{who}: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }
}
