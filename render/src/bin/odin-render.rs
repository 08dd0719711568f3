//! Stand-alone `render` subcommand, for testing the crate without the `odin-sim` CLI.
use clap::Parser;

#[derive(Parser)]
#[command(name = "odin-render", about = "Figures and 3D scenes of recorded ODIN runs")]
struct Cli {
    #[command(flatten)]
    args: render::cli::RenderArgs,
}

fn main() -> std::process::ExitCode {
    render::cli::run(&Cli::parse().args)
}
