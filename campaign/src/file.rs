//! The campaign file (TOML). Unknown keys are refused by serde (`deny_unknown_fields`, whose
//! message names the line and the key); values are checked here with their spans, so that every
//! error names the line and the key before any run starts.

use crate::metrics::default_names;
use crate::ocean;
use crate::plan::Ocean;
use scenario::Allocator;
use serde::Deserialize;
use sim::experiment::ScenarioFile;
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;
use toml::Spanned;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignFile {
    /// Seed of the random draw (`sample`); the same seed draws the same runs.
    #[serde(default)]
    pub seed: u64,
    /// Simulated time of each run (s).
    pub duration: Spanned<f64>,
    /// Communication step (s).
    #[serde(default = "default_step")]
    pub step: Spanned<f64>,
    /// Draw this many of the combinations at random instead of running them all.
    #[serde(default)]
    pub sample: Option<Spanned<usize>>,
    pub faults: FaultAxes,
    #[serde(default)]
    pub parameters: ParameterAxes,
    /// Metrics to record, any of `run_record::Metrics::NAMES` (default: `metrics::default_names`).
    #[serde(default)]
    pub metrics: Option<Vec<Spanned<String>>>,
}

fn default_step() -> Spanned<f64> {
    Spanned::new(0..0, scenario::cases::STEP)
}

/// The fault sets and when their thrusters fail (every thruster of a set at the same time).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultAxes {
    /// "none", "singles" (the 8), "doubles" (the 28), "triples" (the 56), or one set such as
    /// "1+5" or "1+2+5".
    pub sets: Vec<Spanned<String>>,
    /// Fault times (s); a set with faults is run at each of them.
    #[serde(default)]
    pub times: Vec<Spanned<f64>>,
}

/// Every key is a list of values; the campaign runs their cross product.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterAxes {
    /// θ̂(0) as a fraction of the true θ.
    #[serde(default = "default_theta")]
    pub theta_hat_fraction: Vec<Spanned<f64>>,
    /// κ_r of the region (0.001 is the project's "conventional tracking").
    #[serde(default = "default_kappa")]
    pub kappa_r: Vec<Spanned<f64>>,
    /// Horizontal current speed (m/s).
    #[serde(default = "default_zero")]
    pub current_speed: Vec<Spanned<f64>>,
    /// Direction the current flows to, degrees clockwise from north (NED: 90 = east).
    #[serde(default = "default_zero")]
    pub current_direction_deg: Vec<Spanned<f64>>,
    /// Thruster limit (N): the plant saturates every thruster there and the controller's
    /// saturation-aware allocators (1-3) are told the same limit (the pseudoinverse ignores it).
    #[serde(default = "default_f_max")]
    pub f_max: Vec<Spanned<f64>>,
    /// The controller FMU's `allocator`, by number or name: 0 "pseudoinverse" (the paper's eq.
    /// 20), 1 "saturation_weighted" (eqs. 30-31), 2 "minimax" (ℓ∞, Remark 2), 3 "box"
    /// (box-constrained least squares). A bad value is refused by serde, with its line and key.
    #[serde(default = "default_allocator")]
    pub allocator: Vec<Spanned<Allocator>>,
    /// The controller FMU's `law`: 0 the paper's law (21)-(22), 1 the robust region law.
    #[serde(default = "default_law")]
    pub law: Vec<Spanned<i64>>,
    /// Start pose relative to the scenario's η(0) = [1.5, 0, -1.2, 0, 0, 0]: "0", "3m" (3 m along
    /// +x, radially outward from the path's centre), "yaw90" (ψ + 90°), or terms joined by '+'
    /// ("3m+yaw90").
    #[serde(default = "default_start_offset")]
    pub start_offset: Vec<Spanned<String>>,
    /// The ocean (docs/campaigns.md, "The ocean"): "calm" (no ocean model) or scenario files,
    /// relative to the campaign file, whose ocean tables ([current_process], [waves], [seabed],
    /// obstacles, sensors, [yoerger_thrusters]) apply to the run. Absent: calm.
    #[serde(default)]
    pub ocean: Option<Vec<Spanned<String>>>,
    /// "ideal" or "noisy" sensors (the plant's defaults, docs/ocean.md). Absent: the ocean's.
    #[serde(default)]
    pub sensors: Option<Vec<Spanned<String>>>,
    /// Seed of the sensor noise (with noisy sensors). Absent: the ocean's.
    #[serde(default)]
    pub sensor_seed: Option<Vec<Spanned<i64>>>,
    /// Significant wave height Hs (m); 0 removes the waves. Absent: the ocean's.
    #[serde(default)]
    pub wave_height: Option<Vec<Spanned<f64>>>,
    /// Peak period Tp of the waves (s). Absent: the ocean's, or 5 s.
    #[serde(default)]
    pub wave_period: Option<Vec<Spanned<f64>>>,
    /// Seed of the wave components (with waves). Absent: the ocean's.
    #[serde(default)]
    pub wave_seed: Option<Vec<Spanned<i64>>>,
    /// Stationary σ of the current speed's Gauss–Markov process (m/s; with a
    /// [current_process]). Absent: the ocean's.
    #[serde(default)]
    pub current_sigma: Option<Vec<Spanned<f64>>>,
    /// Seed of the current process (with a [current_process]). Absent: the ocean's.
    #[serde(default)]
    pub current_seed: Option<Vec<Spanned<i64>>>,
    /// What stands between the sensors and the controller: "none", "kf" or "wave_filter"
    /// (docs/navigation.md). Absent: the ocean's (none unless its file sets `observer`).
    #[serde(default)]
    pub observer: Option<Vec<Spanned<String>>>,
}

impl Default for ParameterAxes {
    fn default() -> Self {
        Self {
            theta_hat_fraction: default_theta(),
            kappa_r: default_kappa(),
            current_speed: default_zero(),
            current_direction_deg: default_zero(),
            f_max: default_f_max(),
            allocator: default_allocator(),
            law: default_law(),
            start_offset: default_start_offset(),
            ocean: None,
            sensors: None,
            sensor_seed: None,
            wave_height: None,
            wave_period: None,
            wave_seed: None,
            current_sigma: None,
            current_seed: None,
            observer: None,
        }
    }
}

fn one(v: f64) -> Vec<Spanned<f64>> {
    vec![Spanned::new(0..0, v)]
}
fn default_theta() -> Vec<Spanned<f64>> {
    one(0.85)
}
fn default_kappa() -> Vec<Spanned<f64>> {
    one(scenario::cases::KAPPA_REGION)
}
fn default_zero() -> Vec<Spanned<f64>> {
    one(0.0)
}
fn default_f_max() -> Vec<Spanned<f64>> {
    one(plant_rapier::config::DEFAULT_F_MAX)
}
fn default_allocator() -> Vec<Spanned<Allocator>> {
    vec![Spanned::new(0..0, Allocator::Pseudoinverse)]
}
fn default_law() -> Vec<Spanned<i64>> {
    vec![Spanned::new(0..0, 0)]
}
fn default_start_offset() -> Vec<Spanned<String>> {
    vec![Spanned::new(0..0, "0".into())]
}

/// The control laws the controller FMU knows (its `law` parameter's range).
pub const LAWS: std::ops::RangeInclusive<i64> = 0..=1;

/// The most runs a campaign may have: the product of its axes' lengths is checked against it
/// before anything is built (a plan of 1e6 runs is about 1 GB of JSON for the Dask runner).
pub const MAX_RUNS: u64 = 1_000_000;

/// The most bytes the distinct oceans of a campaign may hold together (their tables as JSON):
/// plan.json and the expander's memory hold each distinct ocean once, and an axis such as
/// `sensor_seed` makes one per value (the harbour's tables are 0.7 kB: 360 000 seeds fit).
pub const MAX_OCEAN_BYTES: usize = 256 << 20;

/// A start offset: `radial_m` along +x (radially outward at the path's start) and `yaw_deg` added
/// to ψ, relative to the scenario's η(0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartOffset {
    pub radial_m: f64,
    pub yaw_deg: f64,
}

impl StartOffset {
    /// The canonical text: "0", or the non-zero terms joined by '+' ("3m", "yaw90", "3m+yaw90").
    pub fn canonical(&self) -> String {
        let mut terms = Vec::new();
        if self.radial_m != 0.0 {
            terms.push(format!("{}m", self.radial_m));
        }
        if self.yaw_deg != 0.0 {
            terms.push(format!("yaw{}", self.yaw_deg));
        }
        if terms.is_empty() {
            "0".into()
        } else {
            terms.join("+")
        }
    }
}

/// "0", "<metres>m", "yaw<degrees>", or such terms joined by '+'; each kind at most once.
pub fn parse_start_offset(s: &str) -> Result<StartOffset, String> {
    let bad = |why: &str| format!("'{s}' is not a start offset ({why}; expected \"0\", \"3m\", \"yaw90\" or terms joined by '+' such as \"3m+yaw90\")");
    let mut o = StartOffset { radial_m: 0.0, yaw_deg: 0.0 };
    let (mut radial, mut yaw) = (false, false);
    for part in s.split('+') {
        let part = part.trim();
        let (value, is_yaw) = if let Some(v) = part.strip_prefix("yaw") {
            (v, true)
        } else if let Some(v) = part.strip_suffix('m') {
            (v, false)
        } else if part.parse::<f64>() == Ok(0.0) {
            continue;
        } else {
            return Err(bad(&format!("'{part}' has no unit: metres end in 'm', yaw starts with 'yaw'")));
        };
        let x: f64 = value.trim().parse().map_err(|_| bad(&format!("'{part}' is not a number")))?;
        if !x.is_finite() {
            return Err(bad(&format!("'{part}' is not finite")));
        }
        let seen = if is_yaw { &mut yaw } else { &mut radial };
        if *seen {
            return Err(bad(&format!("'{part}' repeats a term")));
        }
        *seen = true;
        if is_yaw {
            o.yaw_deg = x;
        } else {
            o.radial_m = x;
        }
    }
    Ok(o)
}

/// A fault set as thruster numbers (1-based, ascending).
pub type FaultSet = Vec<usize>;

/// The validated campaign: plain values, every one checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Campaign {
    pub seed: u64,
    pub duration: f64,
    pub step: f64,
    pub sample: Option<usize>,
    pub fault_sets: Vec<FaultSet>,
    pub fault_times: Vec<f64>,
    pub theta_hat_fraction: Vec<f64>,
    pub kappa_r: Vec<f64>,
    pub current_speed: Vec<f64>,
    pub current_direction_deg: Vec<f64>,
    pub f_max: Vec<f64>,
    pub allocator: Vec<Allocator>,
    pub law: Vec<i32>,
    pub start_offset: Vec<StartOffset>,
    /// The oceans of the ocean axes' cross product, each checked and each once (None: the file
    /// has no ocean axis, and every run is the calm one it always was).
    pub ocean: Option<Vec<Arc<Ocean>>>,
    pub metrics: Vec<String>,
}

/// A rejected campaign file: where and what.
#[derive(Debug, Clone, PartialEq)]
pub struct FileError {
    pub path: String,
    pub line: Option<usize>,
    pub key: String,
    pub message: String,
}

impl std::fmt::Display for FileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{l}: key `{}`: {}", self.path, self.key, self.message),
            None => write!(f, "{}: key `{}`: {}", self.path, self.key, self.message),
        }
    }
}

impl std::error::Error for FileError {}

/// Reads and checks a campaign file.
pub fn load(path: &Path) -> anyhow::Result<Campaign> {
    let text = std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))?;
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    Ok(parse_in(&text, &path.display().to_string(), dir)?)
}

/// Parses and checks campaign text; `name` is used in messages; ocean files are found relative
/// to the current folder.
pub fn parse(text: &str, name: &str) -> Result<Campaign, FileError> {
    parse_in(text, name, Path::new("."))
}

/// Parses and checks campaign text whose ocean files are relative to `dir` (the campaign file's
/// folder).
pub fn parse_in(text: &str, name: &str, dir: &Path) -> Result<Campaign, FileError> {
    let raw: CampaignFile = toml::from_str(text).map_err(|e| {
        let line = e.span().map(|s| line_of(text, s.start));
        // toml's message already quotes the line; keep its last line (the reason, with the key).
        let message = e.message().trim().to_string();
        // serde names the key in "unknown field `x`" / "missing field `y`"; any other message
        // quotes the value (`1.5`), so the key is read from the file at the error's position.
        let named = if message.starts_with("unknown field") || message.starts_with("missing field") { key_in(&message) } else { None };
        let key = named.or_else(|| e.span().and_then(|s| key_at(text, s.start))).unwrap_or_else(|| "?".into());
        FileError { path: name.into(), line, key, message }
    })?;
    Checker { text, name, dir }.check(raw)
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The dotted key (`parameters.allocator`) whose value is at `offset`: the last `key =` at or
/// before it, inside the last `[table]` header before that.
fn key_at(text: &str, offset: usize) -> Option<String> {
    let before = &text[..offset.min(text.len())];
    let mut key = None;
    let mut table = None;
    for line in before.lines().rev() {
        let line = line.trim();
        if key.is_none() {
            if let Some((k, _)) = line.split_once('=') {
                if !k.contains('"') && !k.trim().is_empty() && !k.trim_start().starts_with('#') {
                    key = Some(k.trim().to_string());
                }
            }
        } else if line.starts_with('[') && !line.starts_with("[[") {
            table = Some(line.trim_matches(|c| c == '[' || c == ']').trim().to_string());
            break;
        }
    }
    let key = key?;
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key,
    })
}

/// The key serde names in its message (`unknown field `x``, `missing field `y``).
fn key_in(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(message[start..start + len].to_string())
}

struct Checker<'a> {
    text: &'a str,
    name: &'a str,
    dir: &'a Path,
}

impl Checker<'_> {
    fn err<T>(&self, key: &str, span: std::ops::Range<usize>, message: String) -> Result<T, FileError> {
        let line = (span.end > 0).then(|| line_of(self.text, span.start));
        Err(FileError { path: self.name.into(), line, key: key.into(), message })
    }

    fn reals(&self, key: &str, v: &[Spanned<f64>], ok: impl Fn(f64) -> bool, rule: &str) -> Result<Vec<f64>, FileError> {
        if v.is_empty() {
            return self.err(key, 0..0, "needs at least one value".into());
        }
        v.iter()
            .map(|x| {
                let value = *x.get_ref();
                if value.is_finite() && ok(value) {
                    Ok(value)
                } else {
                    self.err(key, x.span(), format!("{} is not {rule}", plant_rapier::config::Num(value)))
                }
            })
            .collect()
    }

    fn check(&self, raw: CampaignFile) -> Result<Campaign, FileError> {
        let positive = |x: f64| x > 0.0;
        let duration = self.reals("duration", std::slice::from_ref(&raw.duration), positive, "a positive time")?[0];
        let step = self.reals("step", std::slice::from_ref(&raw.step), positive, "a positive step")?[0];
        // Shorter than a step, not a whole number of steps, or more samples than a run may keep
        // in memory: refused here, before any run is planned (odin-sim says the same).
        if let Err((key, message)) = sim::master::step_count(duration, step) {
            let span = if key == "step" { raw.step.span() } else { raw.duration.span() };
            return self.err(key, span, message);
        }
        let mut fault_sets = Vec::new();
        for s in &raw.faults.sets {
            match expand_sets(s.get_ref()) {
                Ok(sets) => fault_sets.extend(sets),
                Err(m) => return self.err("faults.sets", s.span(), m),
            }
        }
        if fault_sets.is_empty() {
            return self.err("faults.sets", 0..0, "needs at least one fault set (\"none\" runs without faults)".into());
        }
        let fault_times = if raw.faults.times.is_empty() {
            if fault_sets.iter().any(|s| !s.is_empty()) {
                return self.err("faults.times", 0..0, "needs at least one fault time when a set has faults".into());
            }
            vec![]
        } else {
            let t = self.reals("faults.times", &raw.faults.times, |t| t >= 0.0, "a time >= 0 s")?;
            if let Some(x) = raw.faults.times.iter().find(|x| *x.get_ref() > duration) {
                return self.err("faults.times", x.span(), format!("{} s is after the end of the run ({duration} s)", x.get_ref()));
            }
            t
        };
        let p = &raw.parameters;
        let theta_hat_fraction = self.reals("parameters.theta_hat_fraction", &p.theta_hat_fraction, positive, "a positive fraction")?;
        let kappa_r = self.reals("parameters.kappa_r", &p.kappa_r, positive, "a positive kappa_r")?;
        let current_speed = self.reals("parameters.current_speed", &p.current_speed, |v| v >= 0.0, "a speed >= 0")?;
        let current_direction_deg = self.reals("parameters.current_direction_deg", &p.current_direction_deg, |_| true, "finite")?;
        let f_max = self.reals("parameters.f_max", &p.f_max, positive, "a positive force")?;
        if p.allocator.is_empty() {
            return self.err("parameters.allocator", 0..0, "needs at least one value".into());
        }
        let allocator: Vec<Allocator> = p.allocator.iter().map(|a| *a.get_ref()).collect();
        if p.law.is_empty() {
            return self.err("parameters.law", 0..0, "needs at least one value".into());
        }
        let mut law = Vec::new();
        for l in &p.law {
            let v = *l.get_ref();
            if !LAWS.contains(&v) {
                return self.err("parameters.law", l.span(), format!("{v} is not a control law (0 the paper's law, 1 the robust region law)"));
            }
            law.push(v as i32);
        }
        if p.start_offset.is_empty() {
            return self.err("parameters.start_offset", 0..0, "needs at least one value (\"0\" starts at the scenario's start)".into());
        }
        let mut start_offset = Vec::new();
        for o in &p.start_offset {
            match parse_start_offset(o.get_ref()) {
                Ok(v) => start_offset.push(v),
                Err(m) => return self.err("parameters.start_offset", o.span(), m),
            }
        }
        let ocean = self.ocean(p, &start_offset)?;
        let metrics = match &raw.metrics {
            None => default_names(),
            Some(list) => {
                let mut names = Vec::new();
                for m in list {
                    if let Err(unknown) = crate::metrics::position(m.get_ref()) {
                        return self.err("metrics", m.span(), unknown);
                    }
                    if !names.contains(m.get_ref()) {
                        names.push(m.get_ref().clone());
                    }
                }
                names
            }
        };
        // The cross product's size, from the axes' lengths alone (checked multiplication), before
        // a single run is built: a few long lists must not ask for gigabytes.
        let fault_runs: u64 = fault_sets.iter().map(|s| if s.is_empty() { 1 } else { fault_times.len() as u64 }).sum();
        let ocean_span = p.ocean.as_ref().and_then(|v| v.first().map(|s| s.span()));
        let axes: [(&str, u64, Option<std::ops::Range<usize>>); 10] = [
            ("faults.sets x faults.times", fault_runs, raw.faults.sets.first().map(|s| s.span())),
            ("parameters.theta_hat_fraction", theta_hat_fraction.len() as u64, p.theta_hat_fraction.first().map(|s| s.span())),
            ("parameters.kappa_r", kappa_r.len() as u64, p.kappa_r.first().map(|s| s.span())),
            ("parameters.current_speed", current_speed.len() as u64, p.current_speed.first().map(|s| s.span())),
            ("parameters.current_direction_deg", current_direction_deg.len() as u64, p.current_direction_deg.first().map(|s| s.span())),
            ("parameters.f_max", f_max.len() as u64, p.f_max.first().map(|s| s.span())),
            ("parameters.allocator", allocator.len() as u64, p.allocator.first().map(|s| s.span())),
            ("parameters.law", law.len() as u64, p.law.first().map(|s| s.span())),
            ("parameters.start_offset", start_offset.len() as u64, p.start_offset.first().map(|s| s.span())),
            ("parameters.ocean x the ocean axes", ocean.as_ref().map_or(1, |o| o.len() as u64), ocean_span),
        ];
        let total = axes.iter().try_fold(1u64, |n, a| n.checked_mul(a.1));
        if total.is_none_or(|n| n > MAX_RUNS) {
            let (key, _, span) = axes.iter().max_by_key(|a| a.1).expect("axes");
            let sizes = axes.iter().map(|a| format!("{} {}", a.0, a.1)).collect::<Vec<_>>().join(" x ");
            let total = total.map_or("more than 2^64".to_string(), |n| n.to_string());
            return self.err(
                key,
                span.clone().unwrap_or(0..0),
                format!("the cross product is {total} runs ({sizes}), more than the {MAX_RUNS} a campaign may have: split it into several files"),
            );
        }
        let sample = match &raw.sample {
            Some(s) if *s.get_ref() == 0 => return self.err("sample", s.span(), "must be at least 1 (leave it out to run every combination)".into()),
            s => s.as_ref().map(|s| *s.get_ref()),
        };
        Ok(Campaign {
            seed: raw.seed,
            duration,
            step,
            sample,
            fault_sets,
            fault_times,
            theta_hat_fraction,
            kappa_r,
            current_speed,
            current_direction_deg,
            f_max,
            allocator,
            law,
            start_offset,
            ocean,
            metrics,
        })
    }

    fn list<T: Clone>(&self, key: &str, v: &Option<Vec<Spanned<T>>>) -> Result<Option<Vec<Spanned<T>>>, FileError> {
        match v {
            Some(v) if v.is_empty() => self.err(key, 0..0, "needs at least one value (leave the key out to keep the ocean's own)".into()),
            v => Ok(v.clone()),
        }
    }

    /// An optional axis of reals: `[None]` when absent (the ocean's own value).
    fn opt_reals(&self, key: &str, v: &Option<Vec<Spanned<f64>>>, ok: impl Fn(f64) -> bool, rule: &str) -> Result<Vec<Option<f64>>, FileError> {
        match self.list(key, v)? {
            None => Ok(vec![None]),
            Some(v) => Ok(self.reals(key, &v, ok, rule)?.into_iter().map(Some).collect()),
        }
    }

    fn opt_seeds(&self, key: &str, v: &Option<Vec<Spanned<i64>>>) -> Result<Vec<Option<u64>>, FileError> {
        match self.list(key, v)? {
            None => Ok(vec![None]),
            Some(v) => v
                .iter()
                .map(|s| match u64::try_from(*s.get_ref()) {
                    Ok(seed) => Ok(Some(seed)),
                    Err(_) => self.err(key, s.span(), format!("{} is not a seed (an integer >= 0)", s.get_ref())),
                })
                .collect(),
        }
    }

    /// The oceans of the ocean axes' cross product, each resolved and its plant checked at every
    /// start offset (a seabed above a start is refused here, not in the middle of a campaign).
    fn ocean(&self, p: &ParameterAxes, start_offset: &[StartOffset]) -> Result<Option<Vec<Arc<Ocean>>>, FileError> {
        let used = p.ocean.is_some()
            || p.sensors.is_some()
            || p.sensor_seed.is_some()
            || p.wave_height.is_some()
            || p.wave_period.is_some()
            || p.wave_seed.is_some()
            || p.current_sigma.is_some()
            || p.current_seed.is_some()
            || p.observer.is_some();
        if !used {
            return Ok(None);
        }
        let key = "parameters.ocean";
        let names = match self.list(key, &p.ocean)? {
            None => vec![Spanned::new(0..0, ocean::CALM.to_string())],
            Some(v) => v,
        };
        let mut files = Vec::new();
        for n in &names {
            let name = n.get_ref().trim();
            let base = if name == ocean::CALM {
                ScenarioFile::default()
            } else {
                let path = self.dir.join(name);
                if path.is_dir() {
                    return self.err(
                        key,
                        n.span(),
                        format!("{} is a folder, not a scenario file: an ocean is \"calm\" or a scenario file, relative to the campaign file", path.display()),
                    );
                }
                if !path.is_file() {
                    return self.err(key, n.span(), format!("{} not found: an ocean is \"calm\" or a scenario file, relative to the campaign file", path.display()));
                }
                match ocean::read(&path) {
                    Ok(s) => s,
                    Err(m) => return self.err(key, n.span(), m),
                }
            };
            files.push((name.to_string(), n.span(), base));
        }
        let sensors = match self.list("parameters.sensors", &p.sensors)? {
            None => vec![None],
            Some(v) => {
                let mut out = Vec::new();
                for s in &v {
                    match s.get_ref().as_str() {
                        "ideal" | "noisy" => out.push(Some(s.get_ref().clone())),
                        other => return self.err("parameters.sensors", s.span(), format!("'{other}' is not a sensor model (\"ideal\" or \"noisy\")")),
                    }
                }
                out
            }
        };
        let sensor_seed = self.opt_seeds("parameters.sensor_seed", &p.sensor_seed)?;
        let wave_height = self.opt_reals("parameters.wave_height", &p.wave_height, |h| h >= 0.0, "a height >= 0 m")?;
        let wave_period = self.opt_reals("parameters.wave_period", &p.wave_period, |t| t > 0.0, "a positive period")?;
        let wave_seed = self.opt_seeds("parameters.wave_seed", &p.wave_seed)?;
        let current_sigma = self.opt_reals("parameters.current_sigma", &p.current_sigma, |s| s >= 0.0, "a standard deviation >= 0 m/s")?;
        let current_seed = self.opt_seeds("parameters.current_seed", &p.current_seed)?;
        let observer = match self.list("parameters.observer", &p.observer)? {
            None => vec![None],
            Some(v) => {
                let mut out = Vec::new();
                for o in &v {
                    match o.get_ref().parse::<navigation::ObserverKind>() {
                        Ok(k) => out.push(Some(k)),
                        Err(m) => return self.err("parameters.observer", o.span(), m),
                    }
                }
                out
            }
        };
        let sizes = [files.len(), sensors.len(), sensor_seed.len(), wave_height.len(), wave_period.len(), wave_seed.len(), current_sigma.len(), current_seed.len(), observer.len()];
        if sizes.iter().try_fold(1u64, |n, &k| n.checked_mul(k as u64)).is_none_or(|n| n > MAX_RUNS) {
            return self.err(key, names[0].span(), format!("the ocean axes' cross product ({sizes:?}) is more than the {MAX_RUNS} runs a campaign may have"));
        }
        let mut out = Distinct::default();
        for (name, span, base) in &files {
            for s in &sensors {
                for &ss in &sensor_seed {
                    for &wh in &wave_height {
                        for &wp in &wave_period {
                            for &ws in &wave_seed {
                                for &cs in &current_sigma {
                                    for (&cseed, &obs) in current_seed.iter().flat_map(|c| observer.iter().map(move |o| (c, o))) {
                                        let o = ocean::Overrides {
                                            sensors: s.clone(),
                                            sensor_seed: ss,
                                            wave_height: wh,
                                            wave_period: wp,
                                            wave_seed: ws,
                                            current_sigma: cs,
                                            current_seed: cseed,
                                            observer: obs,
                                        };
                                        let run = ocean::resolve(name, base, &o).or_else(|m| self.err(key, span.clone(), format!("ocean {name} with {o:?}: {m}")))?;
                                        let Some(run) = out.add(run) else { continue };
                                        for offset in start_offset {
                                            if let Err(e) = run.plant(plant_rapier::config::DEFAULT_F_MAX, [0.0; 3], crate::plan::start_pose(offset)) {
                                                return self.err(key, span.clone(), format!("ocean {name} with start_offset \"{}\": {e:#}", offset.canonical()));
                                            }
                                        }
                                        if out.bytes > MAX_OCEAN_BYTES {
                                            return self.err(
                                                key,
                                                span.clone(),
                                                format!(
                                                    "the ocean axes give {} distinct oceans whose tables are {} bytes, more than the {MAX_OCEAN_BYTES} a campaign may hold (plan.json holds each distinct ocean once): fewer seeds or a smaller ocean file",
                                                    out.oceans.len(),
                                                    out.bytes
                                                ),
                                            );
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        Ok(Some(out.oceans))
    }
}

/// The distinct oceans of a campaign, in axis order: an ocean already there is found by its
/// name and tables' hash (then compared whole), not by a search of every earlier one, which made
/// the expansion quadratic in the number of oceans (20 s for 4000 sensor seeds).
#[derive(Default)]
struct Distinct {
    oceans: Vec<Arc<Ocean>>,
    by_hash: HashMap<(String, u64), Vec<usize>>,
    /// The tables' JSON, summed over the oceans ([`MAX_OCEAN_BYTES`]).
    bytes: usize,
}

impl Distinct {
    /// Adds `run` and returns it, or None when it is already there.
    fn add(&mut self, run: ocean::OceanRun) -> Option<Arc<Ocean>> {
        let o = Ocean::new(run);
        let same = self.by_hash.entry((o.name.clone(), o.tables_hash())).or_default();
        if same.iter().any(|&i| self.oceans[i].tables == o.tables) {
            return None;
        }
        same.push(self.oceans.len());
        self.bytes += o.tables_bytes();
        self.oceans.push(o.clone());
        Some(o)
    }
}

/// "none", "singles", "doubles", "triples", or explicit thrusters joined by '+'.
pub fn expand_sets(s: &str) -> Result<Vec<FaultSet>, String> {
    let n = vehicle::N_THRUSTERS;
    let all = |k: usize| -> Vec<FaultSet> {
        let mut out = Vec::new();
        let mut cur = Vec::new();
        fn rec(start: usize, n: usize, k: usize, cur: &mut Vec<usize>, out: &mut Vec<FaultSet>) {
            if cur.len() == k {
                out.push(cur.clone());
                return;
            }
            for i in start..=n {
                cur.push(i);
                rec(i + 1, n, k, cur, out);
                cur.pop();
            }
        }
        rec(1, n, k, &mut cur, &mut out);
        out
    };
    match s.trim() {
        "none" => Ok(vec![vec![]]),
        "singles" => Ok(all(1)),
        "doubles" => Ok(all(2)),
        "triples" => Ok(all(3)),
        explicit => {
            let mut set = Vec::new();
            for part in explicit.split('+') {
                let t: usize = part.trim().parse().map_err(|_| format!("'{s}' is not a fault set (none, singles, doubles, triples, or thrusters such as \"1+5\")"))?;
                if !(1..=n).contains(&t) {
                    return Err(format!("thruster {t} in '{s}' is not a thruster: ODIN has thrusters 1..={n}"));
                }
                if set.contains(&t) {
                    return Err(format!("thruster {t} appears twice in '{s}'"));
                }
                set.push(t);
            }
            set.sort_unstable();
            Ok(vec![set])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "duration = 30\n[faults]\nsets = [\"none\", \"singles\", \"doubles\", \"1+2+5\"]\ntimes = [10]\n";

    #[test]
    fn counts_of_the_named_sets() {
        let c = parse(GOOD, "t.toml").unwrap();
        // 1 + 8 + C(8,2) = 28 + 1 explicit triple.
        assert_eq!(c.fault_sets.len(), 1 + 8 + 28 + 1);
        assert_eq!(expand_sets("triples").unwrap().len(), 56);
        assert_eq!(c.fault_sets.last().unwrap(), &vec![1, 2, 5]);
        assert_eq!(c.step, 0.01);
    }

    /// `n` values 0.1, 0.2, ... for a list key.
    fn list(n: usize) -> String {
        (1..=n).map(|i| format!("{}.0", i)).collect::<Vec<_>>().join(", ")
    }

    #[test]
    fn a_huge_cross_product_is_refused_before_it_is_built() {
        // 37 fault sets x 5 lists of 10 (direction: 12) x 4 allocators: 1.8e7 runs, refused at once.
        let text = format!(
            "duration = 30\n[faults]\nsets = [\"none\", \"singles\", \"doubles\"]\ntimes = [1]\n[parameters]\ntheta_hat_fraction = [{l}]\nkappa_r = [{l}]\ncurrent_speed = [{l}]\ncurrent_direction_deg = [{d}]\nf_max = [{l}]\nallocator = [0, 1, 2, 3]\n",
            l = list(10),
            d = list(12)
        );
        let t0 = std::time::Instant::now();
        let e = parse(&text, "t.toml").unwrap_err();
        assert!(t0.elapsed().as_secs_f64() < 1.0);
        assert_eq!((e.line, e.key.as_str()), (Some(3), "faults.sets x faults.times"), "{e}");
        assert!(e.message.contains("17760000 runs"), "{e}");
        assert!(e.message.contains("parameters.kappa_r 10") && e.message.contains("parameters.current_direction_deg 12"), "{e}");
        assert!(e.message.contains(&MAX_RUNS.to_string()), "{e}");
        // Lists long enough to overflow u64 are refused the same way.
        let long = format!("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nkappa_r = [{l}]\ntheta_hat_fraction = [{l}]\nf_max = [{l}]\ncurrent_speed = [{l}]\ncurrent_direction_deg = [{l}]\n", l = list(9000));
        let e = parse(&long, "t.toml").unwrap_err();
        assert!(e.message.contains("more than 2^64 runs"), "{e}");
        assert!(e.key.starts_with("parameters."), "{e}");
    }

    #[test]
    fn a_cross_product_at_the_limit_is_accepted() {
        // 1 x 1000 x 1000 = MAX_RUNS exactly.
        let text = format!("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nkappa_r = [{l}]\nf_max = [{l}]\n", l = list(1000));
        assert!(parse(&text, "t.toml").is_ok());
    }

    #[test]
    fn unknown_key_is_named_with_its_line() {
        let e = parse("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nkapa_r = [0.1]\n", "t.toml").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(5), "kapa_r"), "{e}");
    }

    #[test]
    fn thruster_nine_is_named_with_its_line() {
        let e = parse("duration = 30\n[faults]\nsets = [\"none\",\n  \"1+9\"]\ntimes = [1]\n", "t.toml").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(4), "faults.sets"), "{e}");
        assert!(e.message.contains("thruster 9"), "{e}");
    }

    #[test]
    fn negative_time_is_named_with_its_line() {
        let e = parse("duration = 30\n\n[faults]\nsets = [\"1\"]\ntimes = [5, -2]\n", "t.toml").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(5), "faults.times"), "{e}");
        assert!(e.to_string().starts_with("t.toml:5: key `faults.times`"), "{e}");
    }

    #[test]
    fn allocator_outside_zero_to_three_is_named_with_its_line() {
        let e = parse("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [0,\n 4]\n", "t").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(6), "parameters.allocator"), "{e}");
        assert!(e.message.contains("got 4: it is not an allocator"), "{e}");
        let e = parse("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [\"boxed\"]\n", "t").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(5), "parameters.allocator"), "{e}");
        assert!(e.message.contains("\"boxed\"") && e.message.contains("3 (box)"), "{e}");
        // By number or by name, the same allocators.
        let c = parse("duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [3, 1, \"minimax\"]\n", "t").unwrap();
        assert_eq!(c.allocator, vec![Allocator::Box, Allocator::SaturationWeighted, Allocator::Minimax]);
        assert_eq!(parse(GOOD, "t").unwrap().allocator, vec![Allocator::Pseudoinverse]);
    }

    #[test]
    fn unknown_metric_and_missing_times_are_refused() {
        let e = parse("duration = 30\nmetrics = [\"fun\"]\n[faults]\nsets = [\"none\"]\n", "t").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(2), "metrics"));
        let e = parse("duration = 30\n[faults]\nsets = [\"2\"]\n", "t").unwrap_err();
        assert_eq!(e.key, "faults.times");
    }

    const AXES: &str = "duration = 30\n[faults]\nsets = [\"none\"]\n[parameters]\n";

    #[test]
    fn law_and_start_offset_are_read_and_default_to_the_old_runs() {
        let c = parse(GOOD, "t").unwrap();
        assert_eq!(c.law, vec![0]);
        assert_eq!(c.start_offset, vec![StartOffset { radial_m: 0.0, yaw_deg: 0.0 }]);
        let c = parse(&format!("{AXES}law = [0, 1]\nstart_offset = [\"0\", \"3m\", \"10 m\", \"yaw90\", \"3m + yaw-45\"]\n"), "t").unwrap();
        assert_eq!(c.law, vec![0, 1]);
        let texts: Vec<String> = c.start_offset.iter().map(|o| o.canonical()).collect();
        assert_eq!(texts, ["0", "3m", "10m", "yaw90", "3m+yaw-45"]);
        assert_eq!(c.start_offset[2], StartOffset { radial_m: 10.0, yaw_deg: 0.0 });
        assert_eq!(c.start_offset[4], StartOffset { radial_m: 3.0, yaw_deg: -45.0 });
    }

    #[test]
    fn bad_law_and_start_offset_are_named_with_line_and_key() {
        let e = parse(&format!("{AXES}law = [0,\n  2]\n"), "t.toml").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(6), "parameters.law"), "{e}");
        assert!(e.to_string().starts_with("t.toml:6: key `parameters.law`: 2 is not a control law"), "{e}");
        let e = parse(&format!("{AXES}law = []\n"), "t").unwrap_err();
        assert_eq!(e.key, "parameters.law", "{e}");
        for (bad, why) in [("3", "no unit"), ("3km", "not a number"), ("yawx", "not a number"), ("3m+4m", "repeats"), ("", "no unit"), ("infm", "not finite")] {
            let e = parse(&format!("{AXES}start_offset = [\"0\",\n\n  \"{bad}\"]\n"), "t.toml").unwrap_err();
            assert_eq!((e.line, e.key.as_str()), (Some(7), "parameters.start_offset"), "{bad}: {e}");
            assert!(e.message.contains(why) && e.message.contains(&format!("'{bad}'")), "{bad}: {e}");
        }
        let e = parse(&format!("{AXES}start_offset = []\n"), "t").unwrap_err();
        assert_eq!(e.key, "parameters.start_offset", "{e}");
        // A misspelt key is refused by serde with its line.
        let e = parse(&format!("{AXES}\nstart_ofset = [\"3m\"]\n"), "t").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (Some(6), "start_ofset"), "{e}");
    }
}
