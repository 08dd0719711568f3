//! `cargo xtask fmu [--debug]` and `cargo xtask header [--debug]`: turn the FMU packages of
//! the workspace into `target/fmu/<ModelName>.fmu` and `target/fmu/include/<id>.h`.

mod build;
mod docs;
mod fmus;
mod header;
mod package;
mod ssp;

use std::path::PathBuf;
use std::process::ExitCode;

pub type Result<T> = std::result::Result<T, String>;

/// Where the workspace and its target directory are.
pub struct Paths {
    pub root: PathBuf,
    pub target: PathBuf,
}

impl Paths {
    fn new() -> Self {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_path_buf();
        let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
        Self { root, target }
    }
    pub fn fmu_dir(&self) -> PathBuf {
        self.target.join("fmu")
    }
}

const USAGE: &str = "usage: cargo xtask fmu [--debug]     build, package target/fmu/*.fmu and the headers
       cargo xtask header [--debug]  build, generate target/fmu/include/*.h";

fn run(args: &[String]) -> Result<()> {
    let (command, flags) = args.split_first().ok_or_else(|| USAGE.to_string())?;
    let mut release = true;
    for f in flags {
        match f.as_str() {
            "--debug" => release = false,
            "--release" => release = true,
            other => return Err(format!("unknown option {other}\n{USAGE}")),
        }
    }
    let paths = Paths::new();
    match command.as_str() {
        "fmu" => {
            let ready = build::build_ready(&paths, release)?;
            for fmu in &ready {
                package::package(&paths, fmu, release)?;
            }
            header::headers(&paths, &ready)?;
            ssp::write(&paths)
        }
        "header" => {
            let ready = build::build_ready(&paths, release)?;
            header::headers(&paths, &ready)
        }
        "-h" | "--help" | "help" => {
            println!("{USAGE}");
            Ok(())
        }
        other => Err(format!("unknown command {other}\n{USAGE}")),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
