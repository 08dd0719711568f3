//! The paper's experiment: both cases × region and conventional control, run in parallel
//! through the real FMU, written to CSV + summary.json, and Table 1 beside the paper's numbers.

use crate::fmi2::Fmu;
use crate::master::{run, Coupling, ReferenceMode, RunResult, RunSpec};
use crate::record::write_csv;
use anyhow::{bail, Context, Result};
use plant_rapier::PlantConfig;
use rayon::prelude::*;
use run_record::Metrics;
use scenario::cases::{self, Allocator, Case, ControllerKind, Fault};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// A scenario file (TOML). Every key is optional; the defaults are scenario.md's. Unknown keys are
/// refused, so a typo cannot silently fall back to a default.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ScenarioFile {
    pub duration: f64,
    pub step: f64,
    pub kappa_region: f64,
    pub kappa_conventional: f64,
    /// Faults of case 2, as "THRUSTER@TIME".
    pub faults: Vec<String>,
    pub eta0: [f64; 6],
    /// Thruster saturation of the plant (N).
    pub f_max: f64,
    /// Thruster time constant of the plant (s, 0 = no lag).
    pub thruster_time_constant: f64,
    /// Ocean current in the earth frame (m/s).
    pub current: [f64; 3],
    /// Multiplies the controller's default L_d = diag(θ̂(0))² (the paper gives no L_d).
    pub l_d_scale: f64,
    /// The controller's thrust allocator: its number (0 pseudoinverse, 1 saturation-weighted,
    /// 2 ℓ∞, 3 box) or its name (`"box"`).
    pub allocator: Allocator,
    /// The controller's thruster limit F_max (N) for allocators 1–3; unset keeps the FMU default.
    pub controller_f_max: Option<f64>,
    /// The control law of every run: 0 the paper's (21)–(22), 1 the robust region law.
    pub law: i32,
    /// A varying current on top of `current` (docs/ocean.md): a `[current_process]` table.
    /// Absent, the default: none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub current_process: Option<CurrentProcessFile>,
    /// Yoerger's rotor for every thruster instead of the lag (docs/ocean.md): a
    /// `[yoerger_thrusters]` table. Absent, the default: the lag of `thruster_time_constant`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yoerger_thrusters: Option<YoergerFile>,
    /// A flat seabed, the hull a rapier ball collider (docs/ocean.md): a `[seabed]` table.
    /// Absent, the default: open water.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seabed: Option<SeabedFile>,
    /// What the controller is given: "ideal" (the true η, ν; the default) or "noisy" (the
    /// plant's sensors with the defaults of docs/ocean.md, seeded by `sensor_seed`).
    #[serde(skip_serializing_if = "is_ideal")]
    pub sensors: String,
    #[serde(skip_serializing_if = "is_zero")]
    pub sensor_seed: u64,
    /// Linear waves from a JONSWAP spectrum (docs/ocean.md): a `[waves]` table. Absent: a flat sea.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub waves: Option<WavesFile>,
}

/// `[waves]` of a scenario file; every key but `height` and `period` optional.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WavesFile {
    /// Significant height Hs (m) and peak period Tp (s).
    pub height: f64,
    pub period: f64,
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// Direction the waves travel to (rad, from north towards east).
    #[serde(default)]
    pub direction: f64,
    #[serde(default)]
    pub spreading: f64,
    #[serde(default = "default_components")]
    pub components: usize,
    /// NED z of the mean surface (m); the default puts the paper's path 1.2 m deep.
    #[serde(default = "default_surface_z")]
    pub surface_z: f64,
    #[serde(default)]
    pub seed: u64,
}

fn default_gamma() -> f64 {
    3.3
}

fn default_components() -> usize {
    100
}

fn default_surface_z() -> f64 {
    -2.4
}

fn is_ideal(s: &str) -> bool {
    s == "ideal"
}

fn is_zero(x: &u64) -> bool {
    *x == 0
}

/// `[seabed]` of a scenario file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SeabedFile {
    /// Depth (m, NED z, positive down).
    pub depth: f64,
    #[serde(default = "default_friction")]
    pub friction: f64,
    #[serde(default)]
    pub restitution: f64,
}

fn default_friction() -> f64 {
    0.5
}

/// `[yoerger_thrusters]` of a scenario file (`plant_rapier::thrusters::Yoerger`).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct YoergerFile {
    /// α (1/rad).
    pub alpha: f64,
    /// Thrust per Ω|Ω| forward and in reverse (N s²/rad²).
    pub k_forward: f64,
    pub k_reverse: f64,
    /// |Ω| below which there is no thrust (rad/s).
    #[serde(default)]
    pub dead_zone: f64,
}

/// `[current_process]` of a scenario file: Gauss–Markov processes on the current's speed and
/// directions (`plant_rapier::ocean`), each `{ mean, sigma, time_constant, min, max }`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct CurrentProcessFile {
    /// Speed (m/s); its limits default to [0, ∞).
    pub speed: ProcessFile,
    /// Direction the water moves to (rad, from north towards east).
    pub direction: ProcessFile,
    /// Vertical direction (rad, positive down).
    pub vertical_direction: ProcessFile,
    /// The speed is scaled by max(0, 1 − depth_gradient · z) at depth z (1/m).
    pub depth_gradient: f64,
    pub seed: u64,
}

/// One Gauss–Markov process of a scenario file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ProcessFile {
    pub mean: f64,
    /// Stationary standard deviation.
    pub sigma: f64,
    /// Time constant (s).
    pub time_constant: f64,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Default for ProcessFile {
    fn default() -> Self {
        Self { mean: 0.0, sigma: 0.0, time_constant: 60.0, min: None, max: None }
    }
}

impl ProcessFile {
    fn process(&self, min: f64) -> plant_rapier::ocean::GaussMarkov {
        plant_rapier::ocean::GaussMarkov {
            mean: self.mean,
            sigma: self.sigma,
            time_constant: self.time_constant,
            min: self.min.unwrap_or(min),
            max: self.max.unwrap_or(f64::INFINITY),
        }
    }
}

impl CurrentProcessFile {
    pub fn config(&self) -> plant_rapier::ocean::CurrentProcessConfig {
        plant_rapier::ocean::CurrentProcessConfig {
            speed: self.speed.process(0.0),
            direction: self.direction.process(f64::NEG_INFINITY),
            vertical_direction: self.vertical_direction.process(f64::NEG_INFINITY),
            depth_gradient: self.depth_gradient,
            seed: self.seed,
        }
    }
}

impl Default for ScenarioFile {
    fn default() -> Self {
        Self {
            duration: cases::DURATION,
            step: cases::STEP,
            kappa_region: cases::KAPPA_REGION,
            kappa_conventional: cases::KAPPA_CONVENTIONAL,
            faults: Case::Fault.faults().iter().map(|f| f.to_string()).collect(),
            eta0: cases::ETA0,
            f_max: PlantConfig::default().f_max,
            thruster_time_constant: 0.0,
            current: [0.0; 3],
            l_d_scale: 1.0,
            allocator: Allocator::Pseudoinverse,
            controller_f_max: None,
            law: 0,
            current_process: None,
            yoerger_thrusters: None,
            seabed: None,
            sensors: "ideal".into(),
            sensor_seed: 0,
            waves: None,
        }
    }
}

impl ScenarioFile {
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let s: Self = toml::from_str(&text).with_context(|| format!("{} is not a valid scenario file", path.display()))?;
        s.fault_list()?;
        Ok(s)
    }

    pub fn fault_list(&self) -> Result<Vec<Fault>> {
        self.faults.iter().map(|f| f.parse::<Fault>().map_err(anyhow::Error::msg)).collect()
    }

    /// The four runs of the paper, with the master's default call order and reference.
    pub fn runs(&self) -> Result<Vec<RunSpec>> {
        self.runs_with(Coupling::Sequential, ReferenceMode::Inputs)
    }

    /// The four runs with a chosen call order and reference source (to compare with engines).
    pub fn runs_with(&self, coupling: Coupling, reference: ReferenceMode) -> Result<Vec<RunSpec>> {
        let sensors = match self.sensors.as_str() {
            "ideal" => None,
            "noisy" => Some(plant_rapier::sensors::SensorsConfig { seed: self.sensor_seed, ..plant_rapier::sensors::SensorsConfig::default() }),
            other => bail!("sensors must be \"ideal\" or \"noisy\", got {other:?}"),
        };
        if !(0..=1).contains(&self.law) {
            bail!("law must be 0 (the paper's law) or 1 (the robust region law), got {}", self.law);
        }
        if !(self.l_d_scale > 0.0 && self.l_d_scale.is_finite()) {
            bail!("l_d_scale must be positive, got {}", self.l_d_scale);
        }
        if !(self.step > 0.0 && self.step.is_finite() && self.duration > 0.0 && self.duration.is_finite()) {
            bail!("duration and step must be positive (got {} and {})", self.duration, self.step);
        }
        let plant = PlantConfig {
            eta0: self.eta0.into(),
            f_max: self.f_max,
            time_constant: self.thruster_time_constant,
            current_ned: self.current.into(),
            current_process: self.current_process.as_ref().map(CurrentProcessFile::config),
            thruster_dynamics: match &self.yoerger_thrusters {
                None => plant_rapier::thrusters::ThrusterDynamics::Lag,
                Some(y) => plant_rapier::thrusters::ThrusterDynamics::Yoerger(plant_rapier::thrusters::Yoerger {
                    alpha: y.alpha,
                    k_forward: y.k_forward,
                    k_reverse: y.k_reverse,
                    dead_zone: y.dead_zone,
                }),
            },
            seabed: self.seabed.as_ref().map(|b| plant_rapier::config::Seabed { depth: b.depth, friction: b.friction, restitution: b.restitution }),
            sensors,
            waves: self.waves.as_ref().map(|w| plant_rapier::waves::WaveConfig {
                significant_height: w.height,
                peak_period: w.period,
                gamma: w.gamma,
                direction: w.direction,
                spreading: w.spreading,
                components: w.components,
                surface_z: w.surface_z,
                seed: w.seed,
            }),
            ..PlantConfig::default()
        };
        plant.validate().context("plant parameters of the scenario")?;
        let faults = self.fault_list()?;
        // The same checks and words as a campaign file's (sim::master::step_count).
        crate::master::step_count(self.duration, self.step).map_err(|(key, m)| anyhow::anyhow!("key `{key}`: {m}"))?;
        crate::master::check_fault_times(&faults, self.duration).map_err(|(key, m)| anyhow::anyhow!("key `{key}`: {m}"))?;
        let mut runs = Vec::new();
        for case in [Case::NoFault, Case::Fault] {
            for kind in [ControllerKind::Region, ControllerKind::Conventional] {
                runs.push(RunSpec {
                    case,
                    controller: kind,
                    label: format!("{case}_{kind}"),
                    kappa_r: if kind == ControllerKind::Region { self.kappa_region } else { self.kappa_conventional },
                    faults: if case == Case::Fault { faults.clone() } else { vec![] },
                    duration: self.duration,
                    step: self.step,
                    plant,
                    coupling,
                    reference,
                    l_d_scale: self.l_d_scale,
                    theta_hat_fraction: None,
                    allocator: self.allocator,
                    controller_f_max: self.controller_f_max,
                    law: self.law,
                });
            }
        }
        Ok(runs)
    }
}

/// One run's line of summary.json (field names fixed by the project, units in the name): what the
/// run was, then every metric of [`run_record::Metrics`] under its name.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    pub case: Case,
    pub controller: ControllerKind,
    pub kappa_r: f64,
    /// Written only for law 1, so that the paper's summary.json stays as it was.
    #[serde(skip_serializing_if = "is_paper_law")]
    pub law: i32,
    pub faults: Vec<String>,
    #[serde(flatten)]
    pub metrics: Metrics,
    pub sample_interval_s: f64,
    pub samples: usize,
    pub wall_time_s: f64,
    pub csv: String,
}

fn is_paper_law(law: &i32) -> bool {
    *law == 0
}

fn summarize(r: &RunResult, csv: &str) -> RunSummary {
    // θ̂ measured against law 1's default bounds [0.5 θ, 1.5 θ], as a campaign measures it.
    let theta: [f64; 8] = vehicle::OdinParams::paper().theta().into();
    let (theta_min, theta_max) = run_record::metrics::theta_bounds(&theta);
    let fault_time = r.spec.faults.iter().map(|f| f.time).reduce(f64::min);
    RunSummary {
        case: r.spec.case,
        controller: r.spec.controller,
        kappa_r: r.spec.kappa_r,
        law: r.spec.law,
        faults: r.spec.faults.iter().map(|f| f.to_string()).collect(),
        metrics: Metrics::compute(&r.samples, r.spec.step, fault_time, &theta_min, &theta_max),
        sample_interval_s: r.spec.step,
        samples: r.samples.len(),
        wall_time_s: r.wall_time_s,
        csv: csv.to_string(),
    }
}

/// Runs the specs in parallel (one FMU instance each, sharing the loaded library). When a run
/// starts, `progress(spec)` gives the callback its steps report to, `(done, total)` as
/// [`crate::master::run`] calls it; the callback is dropped when the run ends. The library draws
/// nothing: `odin-sim` makes a progress bar of each; [`quiet`] reports nowhere.
pub fn run_all<P: FnMut(usize, usize)>(fmu_path: &Path, specs: &[RunSpec], progress: impl Fn(&RunSpec) -> P + Sync) -> Result<Vec<RunResult>> {
    let fmu = Arc::new(Fmu::load(fmu_path)?);
    specs
        .par_iter()
        .map(|spec| {
            let result = run(fmu.clone(), spec, progress(spec));
            result.with_context(|| format!("run {}", spec.label))
        })
        .collect()
}

/// The `progress` of [`run_all`] that reports nowhere.
pub fn quiet(_: &RunSpec) -> impl FnMut(usize, usize) {
    |_, _| {}
}

/// Writes `<case>_<controller>.csv` and summary.json; returns the summaries. The folder is marked
/// incomplete first (manifest.json `complete: false`, the old summary.json removed), every file is
/// written under a temporary name and renamed into place, and the complete manifest (files and
/// sizes) comes last: a folder is either consistent or visibly incomplete ([`crate::atomic`]).
pub fn write_outputs(out: &Path, results: &[RunResult]) -> Result<Vec<RunSummary>> {
    use crate::atomic::{self, Manifest};
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    atomic::remove_stale_temps(out);
    Manifest::begin(out, "odin-sim")?;
    let summary_path = out.join("summary.json");
    match std::fs::remove_file(&summary_path) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(e).with_context(|| format!("cannot remove the old {}", summary_path.display())),
    }
    // A 300 s run is a 23 MB CSV: formatting them one after another was a third of the wall time.
    let summaries = results
        .par_iter()
        .map(|r| {
            let name = format!("{}_{}.csv", r.spec.case, r.spec.controller);
            write_csv(&out.join(&name), &r.samples)?;
            Ok(summarize(r, &name))
        })
        .collect::<Result<Vec<_>>>()?;
    let json = serde_json::to_string_pretty(&summaries)?;
    atomic::write(&summary_path, (json + "\n").as_bytes())?;
    let mut names: Vec<String> = summaries.iter().map(|s| s.csv.clone()).collect();
    names.push("summary.json".into());
    Manifest::finish(out, "odin-sim", &names)?;
    Ok(summaries)
}

/// The paper's Table 1 (conventional vs proposed): horizontal, vertical, total.
pub const PAPER_TABLE1: [(f64, f64); 3] = [(487.42, 483.29), (229.53, 218.43), (716.95, 701.72)];

/// Table 1 as the paper lays it out, per case, with the paper's numbers beside.
pub fn table1(summaries: &[RunSummary]) -> String {
    let mut s = String::new();
    for case in Case::ALL {
        let pick = |c: ControllerKind| summaries.iter().find(|r| r.case == case && r.controller == c);
        let (Some(conv), Some(region)) = (pick(ControllerKind::Conventional), pick(ControllerKind::Region)) else { continue };
        let (conv_m, region_m) = (&conv.metrics, &region.metrics);
        s += &format!("\nTable 1, case {case}: total input = sum over the {} samples of ||F||_2, times dt = {} s\n", conv.samples, conv.sample_interval_s);
        s += &format!("{:<24}{:>26}{:>26}{:>20}\n", "", "Conventional tracking", "Proposed (region)", "paper (conv / reg)");
        s += &format!("{:<24}{:>13}{:>13}{:>13}{:>13}\n", "", "N*s", "sum N", "N*s", "sum N");
        let rows = [
            (
                "Horizontal thrusters",
                conv_m.total_input_horizontal_ns,
                conv_m.total_input_horizontal_sum_n,
                region_m.total_input_horizontal_ns,
                region_m.total_input_horizontal_sum_n,
            ),
            ("Vertical thrusters", conv_m.total_input_vertical_ns, conv_m.total_input_vertical_sum_n, region_m.total_input_vertical_ns, region_m.total_input_vertical_sum_n),
            ("Total input", conv_m.total_input_ns, conv_m.total_input_sum_n, region_m.total_input_ns, region_m.total_input_sum_n),
        ];
        for ((label, a, b, c, d), (pc, pr)) in rows.iter().zip(PAPER_TABLE1) {
            s += &format!("{label:<24}{a:>13.2}{b:>13.1}{c:>13.2}{d:>13.1}{:>20}\n", format!("{pc:.2} / {pr:.2}"));
        }
        let change = 100.0 * (region_m.total_input_ns - conv_m.total_input_ns) / conv_m.total_input_ns;
        s += &format!(
            "region vs conventional total input: {change:+.1} % (paper: {:+.1} %); rms error after 60 s: {:.4} vs {:.4}\n",
            100.0 * (PAPER_TABLE1[2].1 - PAPER_TABLE1[2].0) / PAPER_TABLE1[2].0,
            region_m.rms_error_after_60s,
            conv_m.rms_error_after_60s
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_current_process_table_reaches_the_plant_and_its_keys_are_checked() {
        let text = "[current_process]\nseed = 7\ndepth_gradient = 0.1\n\
                    speed = { mean = 0.2, sigma = 0.05, time_constant = 30.0, max = 0.5 }\n\
                    direction = { mean = 1.0, sigma = 0.2 }\n";
        let s: ScenarioFile = toml::from_str(text).unwrap();
        let runs = s.runs().unwrap();
        let c = runs[0].plant.current_process.expect("the plant gets the process");
        assert_eq!((c.seed, c.depth_gradient), (7, 0.1));
        assert_eq!((c.speed.mean, c.speed.sigma, c.speed.time_constant, c.speed.min, c.speed.max), (0.2, 0.05, 30.0, 0.0, 0.5));
        assert_eq!((c.direction.mean, c.direction.sigma, c.direction.time_constant), (1.0, 0.2, 60.0));
        assert_eq!(c.vertical_direction.sigma, 0.0);
        assert!(runs.iter().all(|r| r.plant.current_process == Some(c)), "every run of the scenario");
        // Without the table: none (the default scenario is unchanged).
        assert!(ScenarioFile::default().runs().unwrap()[0].plant.current_process.is_none());
        // A typo is refused by name, and so is a bad number.
        let typo = toml::from_str::<ScenarioFile>("[current_process]\nspeed = { mean = 0.2, sigam = 0.1 }\n").unwrap_err().to_string();
        assert!(typo.contains("sigam"), "{typo}");
        let bad: ScenarioFile = toml::from_str("[current_process]\nspeed = { mean = 0.2, sigma = -0.1 }\n").unwrap();
        let e = format!("{:#}", bad.runs().unwrap_err());
        assert!(e.contains("current speed") && e.contains("sigma"), "{e}");
    }

    #[test]
    fn a_yoerger_table_gives_every_thruster_the_rotor_and_bad_numbers_are_refused() {
        let s: ScenarioFile = toml::from_str("[yoerger_thrusters]\nalpha = 0.05\nk_forward = 1e-3\nk_reverse = 5e-4\n").unwrap();
        let expected = plant_rapier::thrusters::Yoerger { alpha: 0.05, k_forward: 1e-3, k_reverse: 5e-4, dead_zone: 0.0 };
        assert!(s.runs().unwrap().iter().all(|r| r.plant.thruster_dynamics == plant_rapier::thrusters::ThrusterDynamics::Yoerger(expected)));
        assert_eq!(ScenarioFile::default().runs().unwrap()[0].plant.thruster_dynamics, plant_rapier::thrusters::ThrusterDynamics::Lag);
        assert!(toml::from_str::<ScenarioFile>("[yoerger_thrusters]\nalpha = 0.05\n").unwrap_err().to_string().contains("k_forward"));
        let bad: ScenarioFile = toml::from_str("[yoerger_thrusters]\nalpha = -1\nk_forward = 1e-3\nk_reverse = 5e-4\n").unwrap();
        assert!(format!("{:#}", bad.runs().unwrap_err()).contains("thruster alpha"));
    }

    #[test]
    fn a_waves_table_reaches_the_plant_with_its_defaults_and_is_checked() {
        let s: ScenarioFile = toml::from_str("[waves]\nheight = 0.5\nperiod = 5.0\nseed = 3\n").unwrap();
        let w = s.runs().unwrap()[0].plant.waves.expect("waves");
        assert_eq!((w.significant_height, w.peak_period, w.gamma, w.components, w.surface_z, w.seed), (0.5, 5.0, 3.3, 100, -2.4, 3));
        assert!(ScenarioFile::default().runs().unwrap()[0].plant.waves.is_none());
        let bad: ScenarioFile = toml::from_str("[waves]\nheight = 0.5\nperiod = -1.0\n").unwrap();
        assert!(format!("{:#}", bad.runs().unwrap_err()).contains("wave peak period"));
    }

    #[test]
    fn sensors_are_ideal_unless_asked_and_a_typo_is_named() {
        assert!(ScenarioFile::default().runs().unwrap()[0].plant.sensors.is_none());
        let s: ScenarioFile = toml::from_str("sensors = \"noisy\"\nsensor_seed = 5\n").unwrap();
        let c = s.runs().unwrap()[0].plant.sensors.expect("noisy sensors");
        assert_eq!(c.seed, 5);
        let typo: ScenarioFile = toml::from_str("sensors = \"noisey\"\n").unwrap();
        let e = format!("{:#}", typo.runs().unwrap_err());
        assert!(e.contains("sensors") && e.contains("noisey"), "{e}");
    }

    #[test]
    fn a_seabed_table_reaches_the_plant_and_one_above_the_start_is_refused() {
        let s: ScenarioFile = toml::from_str("[seabed]\ndepth = 3.0\n").unwrap();
        let b = s.runs().unwrap()[0].plant.seabed.expect("a seabed");
        assert_eq!((b.depth, b.friction, b.restitution), (3.0, 0.5, 0.0));
        assert!(ScenarioFile::default().runs().unwrap()[0].plant.seabed.is_none());
        // The paper's start is at z = -1.2 m: a seabed at -1.3 m would hold the hull inside it.
        let above: ScenarioFile = toml::from_str("[seabed]\ndepth = -1.3\n").unwrap();
        assert!(format!("{:#}", above.runs().unwrap_err()).contains("seabed depth"));
    }
}
