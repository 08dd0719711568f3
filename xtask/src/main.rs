//! `cargo xtask fmu [--debug] [--platforms LIST] [--out DIR]` and `cargo xtask header [--debug]`:
//! turn the FMU packages of the workspace into `target/fmu/<ModelName>.fmu` and
//! `target/fmu/include/<id>.h`; `cargo xtask ssp` rewrites the SSP package from the packaged FMUs.

mod build;
mod docs;
mod fmus;
mod header;
mod icons;
mod package;
mod platforms;
mod ssp;
mod terminals;

use std::path::PathBuf;
use std::process::ExitCode;

pub type Result<T> = std::result::Result<T, String>;

/// Where the workspace and its target directory are.
pub struct Paths {
    pub root: PathBuf,
    pub target: PathBuf,
    /// Where the .fmu files, headers and the SSP go (`target/fmu` unless `--out`).
    fmu: PathBuf,
}

impl Paths {
    fn new() -> Self {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .expect("xtask lives in the workspace")
            .to_path_buf();
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target"));
        let fmu = target.join("fmu");
        Self { root, target, fmu }
    }
    pub fn fmu_dir(&self) -> PathBuf {
        self.fmu.clone()
    }
}

const USAGE: &str =
    "usage: cargo xtask fmu [--debug] [--platforms host|all|LIST] [--out DIR] [--packages PKGS]
           build, package target/fmu/*.fmu (or DIR/*.fmu) and the headers. LIST: comma-separated
           x86_64-linux, x86_64-windows, x86_64-darwin, aarch64-darwin, aarch64-linux; their
           libraries are always release builds (scripts/release.sh installs the toolchains and
           builds --platforms all); --debug builds the host in the test profile (its libraries
           ship only without --platforms; its description binaries write modelDescription.xml).
           PKGS: comma-separated FMU packages (controller-fmu, plant-fmu, ...), the only ones
           built for the platforms and packaged; the SSP package needs them all and is left out
       cargo xtask header [--debug]  build, generate target/fmu/include/*.h
       cargo xtask ssp [--out DIR]   write the SSP package and ssp/ from the FMUs already packaged
           in target/fmu (or DIR), as `fmu` does last";

fn run(args: &[String]) -> Result<()> {
    let (command, flags) = args.split_first().ok_or_else(|| USAGE.to_string())?;
    let mut release = true;
    let mut selection = platforms::Selection::Host;
    let mut paths = Paths::new();
    let mut only: Option<Vec<String>> = None;
    let mut flags = flags.iter();
    while let Some(f) = flags.next() {
        match f.as_str() {
            "--debug" => release = false,
            "--release" => release = true,
            "--platforms" => {
                let list =
                    flags.next().ok_or_else(|| format!("--platforms needs a value\n{USAGE}"))?;
                selection = platforms::parse(list)?;
            }
            "--out" => {
                let dir = flags.next().ok_or_else(|| format!("--out needs a folder\n{USAGE}"))?;
                paths.fmu = std::env::current_dir().map_err(|e| format!("--out: {e}"))?.join(dir);
            }
            "--packages" => {
                let list = flags
                    .next()
                    .ok_or_else(|| format!("--packages needs a comma-separated list\n{USAGE}"))?;
                only = Some(fmus::packages(list)?);
            }
            other => return Err(format!("unknown option {other}\n{USAGE}")),
        }
    }
    match command.as_str() {
        "fmu" => {
            let mut ready = build::build_ready(&paths, release)?;
            if let Some(only) = &only {
                ready.retain(|f| only.iter().any(|p| p == f.package));
            }
            let binaries = package::Binaries::build(&paths, &ready, &selection)?;
            for fmu in &ready {
                package::package(&paths, fmu, release, &binaries)?;
            }
            header::headers(&paths, &ready)?;
            if only.is_some() {
                println!("--packages: no SSP package (it needs every FMU)");
                return Ok(());
            }
            ssp::write(&paths)
        }
        "ssp" => ssp::write(&paths),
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
