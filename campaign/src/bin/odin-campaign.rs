//! `odin-campaign FILE --out DIR [--resume [--skip-failed]] [--threads N]`; `odin-sim campaign` forwards here.

use clap::Parser;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "odin-campaign", version, about = "Fault campaigns through the controller FMU: many closed-loop runs, one CSV row each")]
struct Cli {
    #[command(flatten)]
    args: campaign::cli::CampaignArgs,
}

fn main() -> ExitCode {
    match campaign::cli::run(&Cli::parse().args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("odin-campaign: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
