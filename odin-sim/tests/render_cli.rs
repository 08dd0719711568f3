//! `odin-sim render` from recorded CSVs: bad input is exit status 2 with the reason, κ_r comes
//! from summary.json next to the CSV, and a folder of the master's stands for the runs it lists.

use run_record::{write_samples, Sample};
use std::path::Path;
use std::process::{Command, Output};

/// A short run as the master writes it (`rows` samples at 0.1 s).
fn write_run(path: &Path, rows: usize) {
    let samples: Vec<Sample> = (0..rows)
        .map(|k| {
            let t = k as f64 * 0.1;
            let eta = [4.0 + 0.1 * t, 0.2 * t, 0.5, 0.0, 0.0, 0.05 * t];
            Sample {
                t,
                eta,
                nu: [0.0; 6],
                eta_measured: eta,
                nu_measured: [0.0; 6],
                eta_d: [4.0 + 0.1 * t, 0.2 * t + 0.1, 0.5, 0.0, 0.0, 0.05 * t],
                f_th: std::array::from_fn(|i| i as f64 - 3.5),
                tau: [0.0; 6],
                region_f: -0.1,
                inside: k % 4 != 0,
                theta_hat: std::array::from_fn(|i| (i + 1) as f64),
                health: [1.0; 8],
                disturbance_hat: [0.0; 3],
            }
        })
        .collect();
    write_samples(std::fs::File::create(path).unwrap(), &samples).unwrap();
}

fn render(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_odin-sim")).arg("render").args(args).output().unwrap()
}

fn png_width(path: &Path) -> u32 {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(&bytes[1..4], b"PNG", "{} is not a PNG", path.display());
    u32::from_be_bytes(bytes[16..20].try_into().unwrap())
}

#[test]
fn a_bad_csv_is_exit_2_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("fault_region.csv");
    std::fs::write(&p, "t,eta_1\n0,1\n").unwrap();
    let out = render(&[p.as_os_str(), "--out".as_ref(), dir.path().as_os_str()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("missing column") && !stderr.contains("panicked"), "{stderr}");
    let out = render(&[dir.path().join("absent.csv").as_os_str()]);
    assert_eq!(out.status.code(), Some(2));
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let out = render(&[empty.as_os_str()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("no run CSV"), "{stderr}");
}

#[test]
fn a_csv_is_drawn_with_kappa_from_summary_json() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("fault_region.csv");
    write_run(&p, 50);
    std::fs::write(
        dir.path().join("summary.json"),
        r#"{"runs": [{"case": "fault", "controller": "conventional", "kappa_r": 0.001},
                     {"case": "fault", "controller": "region", "kappa_r": 0.375}]}"#,
    )
    .unwrap();
    let out = render(&[p.as_os_str(), "--size".as_ref(), "160x90".as_ref(), "--out".as_ref(), dir.path().as_os_str()]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(dir.path().join("fault_region_error.svg")).unwrap();
    assert!(svg.contains("0.375"), "κ_r from summary.json not used");
    assert_eq!(png_width(&dir.path().join("fault_region_scene.png")), 160);
}

#[test]
fn a_folder_stands_for_the_runs_its_summary_lists() {
    let dir = tempfile::tempdir().unwrap();
    let runs = dir.path().join("out");
    std::fs::create_dir(&runs).unwrap();
    write_run(&runs.join("no_fault_conventional.csv"), 30);
    write_run(&runs.join("no_fault_region.csv"), 30);
    write_run(&runs.join("not_listed.csv"), 30);
    // The master's summary.json: an array of runs, each naming its CSV.
    std::fs::write(
        runs.join("summary.json"),
        r#"[{"case": "no_fault", "controller": "region", "kappa_r": 0.375, "csv": "no_fault_region.csv"},
            {"case": "no_fault", "controller": "conventional", "kappa_r": 0.002, "csv": "no_fault_conventional.csv"}]"#,
    )
    .unwrap();
    let images = dir.path().join("images");
    let out = render(&[runs.as_os_str(), "--size".as_ref(), "64x48".as_ref(), "--out".as_ref(), images.as_os_str()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let scenes: Vec<&str> = stdout.lines().filter(|l| l.ends_with("_scene.png")).collect();
    assert_eq!(scenes.len(), 2, "{stdout}");
    assert!(scenes[0].ends_with("no_fault_region_scene.png") && scenes[1].ends_with("no_fault_conventional_scene.png"), "{stdout}");
    assert!(!images.join("not_listed_scene.png").exists());
    assert!(std::fs::read_to_string(images.join("no_fault_region_error.svg")).unwrap().contains("0.375"));
    assert!(std::fs::read_to_string(images.join("no_fault_conventional_error.svg")).unwrap().contains("0.002"));
}
