//! The `render` subcommand: figures and scenes for recorded runs.
//!
//! Exit codes: 0 all written; 1 a figure or frame failed; 2 bad input (unreadable or
//! malformed CSV, bad arguments); 3 no GPU adapter (the figures were still written, the
//! scenes were not).

use crate::scene::{Renderer, SceneOptions};
use crate::{RenderError, Trajectory};
use clap::Args;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

pub const EXIT_FAILED: u8 = 1;
pub const EXIT_BAD_INPUT: u8 = 2;
pub const EXIT_NO_ADAPTER: u8 = 3;

/// Draw figures and 3D scenes of recorded runs.
#[derive(Args, Clone, Debug)]
pub struct RenderArgs {
    /// Run CSVs written by the master (`out/<case>_<controller>.csv`).
    #[arg(required_unless_present = "synthetic")]
    pub inputs: Vec<PathBuf>,
    /// Output folder (created if needed).
    #[arg(short, long, default_value = "out/render")]
    pub out: PathBuf,
    /// Scene image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "1920x1080", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Camera yaw: viewing direction from north towards east (degrees).
    #[arg(long, default_value_t = 35.0, allow_negative_numbers = true)]
    pub yaw: f64,
    /// Camera pitch: positive looks down (degrees).
    #[arg(long, default_value_t = 28.0, allow_negative_numbers = true)]
    pub pitch: f64,
    /// Snapshot times in s (comma-separated); default: 10, 35, 60 and 85 % of the run.
    #[arg(long, value_delimiter = ',')]
    pub snapshot: Vec<f64>,
    /// Times in s at which the region sphere is drawn; default: 22.5, 47.5, 72.5, 97.5 %.
    #[arg(long, value_delimiter = ',')]
    pub region_times: Vec<f64>,
    /// Also write N animation frames (PNG sequence) spanning the run.
    #[arg(long, default_value_t = 0)]
    pub frames: usize,
    /// Region radius κ_r (m); default: from summary.json next to the CSV, else 0.25
    /// (0.001 when the file name contains "conventional").
    #[arg(long)]
    pub kappa_r: Option<f64>,
    /// Skip the 2D figures.
    #[arg(long)]
    pub no_plots: bool,
    /// Draw the built-in synthetic run (scenario path, fault at 120 s) instead of CSVs.
    #[arg(long)]
    pub synthetic: bool,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or("expected WIDTHxHEIGHT, e.g. 1920x1080")?;
    let w: u32 = w.trim().parse().map_err(|_| format!("bad width {w:?}"))?;
    let h: u32 = h.trim().parse().map_err(|_| format!("bad height {h:?}"))?;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err("width and height must be 1..=8192".into());
    }
    Ok((w, h))
}

/// κ_r of the run named `stem` in a summary.json: any object with matching `case` and
/// `controller` (so `<case>_<controller>` is the stem) and a numeric `kappa_r`.
fn kappa_from_summary(summary: &Path, stem: &str) -> Option<f64> {
    let text = std::fs::read_to_string(summary).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    fn walk(v: &serde_json::Value, stem: &str) -> Option<f64> {
        match v {
            serde_json::Value::Object(m) => {
                if let (Some(c), Some(k), Some(r)) = (m.get("case"), m.get("controller"), m.get("kappa_r")) {
                    if let (Some(c), Some(k), Some(r)) = (c.as_str(), k.as_str(), r.as_f64()) {
                        if format!("{c}_{k}") == stem {
                            return Some(r);
                        }
                    }
                }
                m.values().find_map(|x| walk(x, stem))
            }
            serde_json::Value::Array(a) => a.iter().find_map(|x| walk(x, stem)),
            _ => None,
        }
    }
    walk(&json, stem)
}

fn kappa_for(args: &RenderArgs, csv: Option<&Path>, stem: &str) -> f64 {
    if let Some(k) = args.kappa_r {
        return k;
    }
    if let Some(k) = csv.and_then(|p| kappa_from_summary(&p.with_file_name("summary.json"), stem)) {
        return k;
    }
    if stem.contains("conventional") {
        0.001
    } else {
        0.25
    }
}

/// Runs the subcommand; prints one line per file written and one line per error.
pub fn run(args: &RenderArgs) -> ExitCode {
    let mut runs: Vec<(String, Option<PathBuf>)> = args
        .inputs
        .iter()
        .map(|p| {
            let stem = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "run".into());
            (stem, Some(p.clone()))
        })
        .collect();
    if args.synthetic {
        runs.push(("synthetic".into(), None));
    }
    for a in args.snapshot.iter().chain(&args.region_times) {
        if !a.is_finite() {
            eprintln!("error: snapshot times must be finite");
            return ExitCode::from(EXIT_BAD_INPUT);
        }
    }
    let mut status = 0u8;
    let mut renderer: Option<Result<Renderer, ()>> = None;
    for (stem, path) in runs {
        let kappa_r = kappa_for(args, path.as_deref(), &stem);
        let traj = match &path {
            Some(p) => match Trajectory::from_csv(p) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("error: {e}");
                    return ExitCode::from(EXIT_BAD_INPUT);
                }
            },
            None => Trajectory::synthetic(300.0, 0.01, kappa_r),
        };
        if !args.no_plots {
            let theta = vehicle::OdinParams::paper().theta();
            let theta: [f64; 8] = std::array::from_fn(|i| theta[i]);
            match crate::plots::write_figures(&traj, Some(theta), kappa_r, &args.out, &stem) {
                Ok(files) => files.iter().for_each(|f| println!("wrote {}", f.display())),
                Err(e) => {
                    eprintln!("error: {e}");
                    status = status.max(EXIT_FAILED);
                }
            }
        }
        let r = renderer.get_or_insert_with(|| match Renderer::new() {
            Ok(r) => Ok(r),
            Err(e) => {
                eprintln!("error: {e}");
                if !matches!(e, RenderError::NoAdapter(_)) {
                    status = status.max(EXIT_FAILED);
                } else {
                    status = EXIT_NO_ADAPTER;
                }
                Err(())
            }
        });
        let Ok(r) = r else { continue };
        if let Err(e) = scenes(r, &traj, args, &stem, kappa_r) {
            eprintln!("error: {e}");
            status = status.max(EXIT_FAILED);
        }
    }
    ExitCode::from(status)
}

fn scenes(r: &mut Renderer, traj: &Trajectory, args: &RenderArgs, stem: &str, kappa_r: f64) -> Result<(), RenderError> {
    let (t0, t1) = traj.time_span();
    let snapshots = if args.snapshot.is_empty() { [0.10, 0.35, 0.60, 0.85].iter().map(|f| t0 + f * (t1 - t0)).collect() } else { args.snapshot.clone() };
    // The hull (0.31 m) hides a region of radius ≤ 0.31 m drawn where the vehicle is, so the
    // regions go between the snapshots unless asked for.
    let regions = if args.region_times.is_empty() { [0.225, 0.475, 0.725, 0.975].iter().map(|f| t0 + f * (t1 - t0)).collect() } else { args.region_times.clone() };
    let base = SceneOptions {
        width: args.size.0,
        height: args.size.1,
        yaw_deg: args.yaw,
        pitch_deg: args.pitch,
        region_times: Some(regions),
        snapshot_times: snapshots,
        kappa_r,
        title: Some(format!("{stem}: ODIN trajectory, region and thrust")),
        ..SceneOptions::default()
    };
    std::fs::create_dir_all(&args.out).map_err(|e| RenderError::Io { path: args.out.clone(), source: e })?;
    let save = |img: &image::RgbaImage, path: PathBuf| -> Result<(), RenderError> {
        img.save(&path).map_err(|e| RenderError::Io { path: path.clone(), source: std::io::Error::other(e) })?;
        println!("wrote {}", path.display());
        Ok(())
    };
    save(&r.render(traj, &base)?, args.out.join(format!("{stem}_scene.png")))?;
    if args.frames > 0 {
        let dir = args.out.join(format!("{stem}_frames"));
        std::fs::create_dir_all(&dir).map_err(|e| RenderError::Io { path: dir.clone(), source: e })?;
        for i in 0..args.frames {
            let t = if args.frames == 1 { t1 } else { t0 + (t1 - t0) * i as f64 / (args.frames - 1) as f64 };
            let opts = SceneOptions { snapshot_times: vec![t], until: Some(t), ..base.clone() };
            let img = r.render(traj, &opts)?;
            let path = dir.join(format!("frame_{i:04}.png"));
            img.save(&path).map_err(|e| RenderError::Io { path: path.clone(), source: std::io::Error::other(e) })?;
        }
        println!("wrote {} frames to {}", args.frames, dir.display());
    }
    Ok(())
}
