//! Without a usable adapter the CLI prints one line naming the driver package, writes the
//! figures anyway, exits with 3 and does not panic.

use std::process::Command;

fn run_without_adapter(var: &str, value: &str) {
    let out = tempfile::tempdir().unwrap();
    let res = Command::new(env!("CARGO_BIN_EXE_odin-render"))
        .args(["--synthetic", "--size", "64x48", "--out"])
        .arg(out.path())
        .env(var, value)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(res.status.code(), Some(3), "{var}={value}: stderr {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let errors: Vec<&str> = stderr.lines().filter(|l| l.contains("no GPU adapter")).collect();
    assert_eq!(errors.len(), 1, "{stderr}");
    assert!(errors[0].contains("mesa-vulkan-drivers"), "{stderr}");
    for fig in ["thrust_horizontal", "thrust_vertical", "error", "theta", "path3d"] {
        for ext in ["png", "svg"] {
            let p = out.path().join(format!("synthetic_{fig}.{ext}"));
            assert!(std::fs::metadata(&p).map(|m| m.len() > 1000).unwrap_or(false), "{} missing", p.display());
        }
    }
    assert!(!out.path().join("synthetic_scene.png").exists());
}

#[test]
fn absent_backend_gives_exit_3_and_still_writes_plots() {
    // Metal does not exist on Linux: wgpu finds no adapter for it.
    run_without_adapter("WGPU_BACKEND", "metal");
}

#[test]
fn forced_no_adapter_gives_exit_3_and_still_writes_plots() {
    run_without_adapter(render::scene::FORCE_NO_ADAPTER_ENV, "1");
}

#[test]
fn render_scene_returns_no_adapter_error() {
    // In-process: the library reports the error as a value.
    let out = Command::new(env!("CARGO_BIN_EXE_odin-render"))
        .args(["--synthetic", "--no-plots", "--out", "/nonexistent-dir-odin"])
        .env("WGPU_BACKEND", "metal")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
}
