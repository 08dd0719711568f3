//! Where `odin-sim` finds the controller FMU when neither `--fmu` nor `ODIN_CONTROLLER_FMU` names
//! one: the repository's build (`target/fmu`, from the working folder), else the FMU packaged in
//! the same Python environment as the `odin-sim` a wheel installed (its `odin_region/fmu/`), so
//! that `pip install` of the wheel and `odin-sim` run from any folder.

use anyhow::{bail, Result};
use std::path::{Path, PathBuf};

/// The repository's build of the controller FMU (`cargo xtask fmu`), from the working folder.
pub const BUILT: &str = "target/fmu/OdinRegionController.fmu";

/// The FMU's file name in the wheel's package data.
const PACKAGED: &str = "odin_region/fmu/OdinRegionController.fmu";

/// The controller FMU to load: `given` (the flag or the variable) as it is, else the first of
/// [`candidates`] that exists. An error names what was looked for and how to give it.
pub fn resolve(given: Option<&Path>) -> Result<PathBuf> {
    if let Some(p) = given {
        if !p.exists() {
            bail!("{} not found (given by --fmu or ODIN_CONTROLLER_FMU)", p.display());
        }
        return Ok(p.to_path_buf());
    }
    let exe = std::env::current_exe().ok();
    let tried = candidates(exe.as_deref());
    match tried.iter().find(|p| p.exists()) {
        Some(p) => Ok(p.clone()),
        None => bail!(
            "no controller FMU: looked for {}. Build it with `cargo xtask fmu` (or run the main job, `scripts/paper.sh`), or give one with --fmu or ODIN_CONTROLLER_FMU",
            tried.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// Where to look, in order: [`BUILT`], then for an executable in a Python environment's `bin/`
/// (`Scripts\` on Windows) the package data in its `lib/python3.X/site-packages/` (`Lib\site-packages\`).
fn candidates(exe: Option<&Path>) -> Vec<PathBuf> {
    let mut out = vec![PathBuf::from(BUILT)];
    let Some(env) = exe.and_then(Path::parent).and_then(Path::parent) else {
        return out;
    };
    let mut pythons: Vec<PathBuf> = std::fs::read_dir(env.join("lib"))
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("python")))
        .collect();
    // The newest Python first, where an environment holds several.
    pythons.sort();
    pythons.reverse();
    out.extend(pythons.into_iter().map(|p| p.join("site-packages").join(PACKAGED)));
    out.push(env.join("Lib").join("site-packages").join(PACKAGED));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wheels_odin_sim_finds_the_fmu_packaged_in_its_environment() {
        let env = tempfile::tempdir().unwrap();
        let packaged = env.path().join("lib/python3.11/site-packages").join(PACKAGED);
        std::fs::create_dir_all(packaged.parent().unwrap()).unwrap();
        std::fs::write(&packaged, b"fmu").unwrap();
        std::fs::create_dir_all(env.path().join("bin")).unwrap();
        let c = candidates(Some(&env.path().join("bin/odin-sim")));
        assert_eq!(c[0], PathBuf::from(BUILT));
        assert_eq!(c[1], packaged);
        assert_eq!(c.last().unwrap(), &env.path().join("Lib/site-packages").join(PACKAGED));
        // Outside an environment only the repository's build is looked for.
        assert_eq!(candidates(None), vec![PathBuf::from(BUILT)]);
    }

    #[test]
    fn a_given_fmu_that_is_missing_is_refused_by_its_path() {
        let e = resolve(Some(Path::new("/nonexistent/x.fmu"))).unwrap_err().to_string();
        assert!(e.contains("/nonexistent/x.fmu") && e.contains("--fmu"), "{e}");
    }
}
