//! The campaign file (TOML). Unknown keys are refused (serde's `deny_unknown_fields` outside
//! `[parameters]`, the axis list there), with the line and the key; values are checked by their
//! axes (axes.rs) with their spans, so that every error names the line and the key before any
//! run starts.

use crate::axes::{Axis, Ctx, Group, Raw, AXES};
use crate::metrics::default_names;
use crate::ocean::{self, Ocean};
use crate::point::{product, Level, OceanFile, Point, StartOffset};
use serde::Deserialize;
use sim::experiment::ScenarioFile;
use std::collections::{BTreeMap, HashMap};
use std::ops::Range;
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
    /// Every key is a list of values, one of the axes of [`AXES`]; the campaign runs their cross
    /// product (docs/campaigns.md says what each one means).
    #[serde(default)]
    pub parameters: BTreeMap<String, Spanned<Vec<Raw>>>,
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

/// The most runs a campaign may have: the product of its axes' lengths is checked against it
/// before anything is built (a plan of 1e6 runs is about 1 GB of JSON for the Dask runner).
pub const MAX_RUNS: u64 = 1_000_000;

/// The most bytes the distinct oceans of a campaign may hold together (their tables as JSON):
/// plan.json and the expander's memory hold each distinct ocean once, and an axis such as
/// `sensor_seed` makes one per value (the harbour's tables are 0.7 kB: 360 000 seeds fit).
pub const MAX_OCEAN_BYTES: usize = 256 << 20;

/// The validated campaign: every value checked, each axis as its levels.
#[derive(Clone, Debug)]
pub struct Campaign {
    pub seed: u64,
    pub duration: f64,
    pub step: f64,
    pub sample: Option<usize>,
    /// The run product's axes, in [`AXES`] order; with ocean axes, the last is the distinct
    /// oceans their product resolves to.
    pub axes: Vec<Vec<Level>>,
    /// Those oceans, each checked and each once (None: the file has no ocean axis, and every run
    /// is the calm one it always was).
    pub ocean: Option<Vec<Arc<Ocean>>>,
    pub metrics: Vec<String>,
}

impl Campaign {
    /// The points of the axes' product, in plan order (the first axis varying slowest).
    pub fn points(&self) -> impl Iterator<Item = Point> + '_ {
        product(&self.axes, Point::new(self.duration, self.step))
    }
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
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))?;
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
        let named = if message.starts_with("unknown field") || message.starts_with("missing field")
        {
            key_in(&message)
        } else {
            None
        };
        let key = named
            .or_else(|| e.span().and_then(|s| key_at(text, s.start)))
            .unwrap_or_else(|| "?".into());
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

/// An axis as checked: its levels, how the size check names it, and where its first value is.
struct Checked {
    levels: Vec<Level>,
    name: String,
    span: Range<usize>,
}

impl Checker<'_> {
    fn err<T>(&self, key: &str, span: Range<usize>, message: String) -> Result<T, FileError> {
        let line = (span.end > 0).then(|| line_of(self.text, span.start));
        Err(FileError { path: self.name.into(), line, key: key.into(), message })
    }

    fn positive(&self, key: &str, x: &Spanned<f64>, rule: &str) -> Result<f64, FileError> {
        let v = *x.get_ref();
        if v.is_finite() && v > 0.0 {
            return Ok(v);
        }
        self.err(key, x.span(), format!("{} is not {rule}", plant_rapier::config::Num(v)))
    }

    fn check(&self, raw: CampaignFile) -> Result<Campaign, FileError> {
        self.known_keys(&raw.parameters)?;
        let duration = self.positive("duration", &raw.duration, "a positive time")?;
        let step = self.positive("step", &raw.step, "a positive step")?;
        // Shorter than a step, not a whole number of steps, or more samples than a run may keep
        // in memory: refused here, before any run is planned (odin-sim says the same).
        if let Err((key, message)) = sim::master::step_count(duration, step) {
            let span = if key == "step" { raw.step.span() } else { raw.duration.span() };
            return self.err(key, span, message);
        }
        let ctx = Ctx {
            key: "",
            dir: self.dir,
            duration,
            fault_sets: &raw.faults.sets,
            fault_times: &raw.faults.times,
        };
        // The ocean's axes only where the file names one: the others' runs stay the calm ones
        // (no ocean in their ids, no ocean columns).
        let has_ocean =
            AXES.iter().any(|a| a.group == Group::Ocean && raw.parameters.contains_key(a.key));
        let (mut run_axes, mut ocean_axes) = (Vec::new(), Vec::new());
        for axis in AXES {
            match axis.group {
                Group::Ocean if !has_ocean => {}
                Group::Ocean => {
                    ocean_axes.push(self.axis(axis, &ctx, raw.parameters.get(axis.key))?)
                }
                _ => run_axes.push(self.axis(axis, &ctx, raw.parameters.get(axis.key))?),
            }
        }
        let ocean = if has_ocean {
            Some(self.oceans(&ocean_axes, &start_offsets(&run_axes), duration, step)?)
        } else {
            None
        };
        let metrics = self.metrics(&raw.metrics)?;
        // The run product's last axis: the distinct oceans, or (no ocean axes) the one calm run
        // each point always was.
        let levels = match &ocean {
            Some(oceans) => oceans.iter().map(|o| ocean_level(o.clone())).collect(),
            None => vec![Level::new(ocean::CALM, |_| {})],
        };
        let span = ocean_axes.first().map_or(0..0, |a| a.span.clone());
        let mut axes = run_axes;
        axes.push(Checked { levels, name: "parameters.ocean x the ocean axes".into(), span });
        self.size(&axes)?;
        let sample = match &raw.sample {
            Some(s) if *s.get_ref() == 0 => {
                return self.err(
                    "sample",
                    s.span(),
                    "must be at least 1 (leave it out to run every combination)".into(),
                )
            }
            s => s.as_ref().map(|s| *s.get_ref()),
        };
        let axes = axes.into_iter().map(|a| a.levels).collect();
        Ok(Campaign { seed: raw.seed, duration, step, sample, axes, ocean, metrics })
    }

    /// Refuses a `[parameters]` key that is no axis, naming it and the axes there are.
    fn known_keys(
        &self, parameters: &BTreeMap<String, Spanned<Vec<Raw>>>,
    ) -> Result<(), FileError> {
        let known = |k: &str| AXES.iter().any(|a| a.group != Group::Faults && a.key == k);
        // The first unknown key of the file, as serde would name it.
        let Some((key, v)) =
            parameters.iter().filter(|(k, _)| !known(k)).min_by_key(|(_, v)| v.span().start)
        else {
            return Ok(());
        };
        let names: Vec<String> = AXES
            .iter()
            .filter(|a| a.group != Group::Faults)
            .map(|a| format!("`{}`", a.key))
            .collect();
        self.err(
            key,
            v.span(),
            format!("unknown field `{key}`, expected one of {}", names.join(", ")),
        )
    }

    /// The levels of one axis: its values in the file, else its default (an ocean axis without
    /// one: a single level that keeps the ocean file's own value).
    fn axis(
        &self, axis: &Axis, ctx: &Ctx, given: Option<&Spanned<Vec<Raw>>>,
    ) -> Result<Checked, FileError> {
        let name = axis.name();
        let default: Vec<Raw> =
            axis.default.map(|d| vec![Spanned::new(0..0, d())]).unwrap_or_default();
        let values: &[Raw] = match given {
            Some(v) if v.get_ref().is_empty() => {
                let why = if axis.group == Group::Ocean {
                    "needs at least one value (leave the key out to keep the ocean's own)"
                } else {
                    "needs at least one value"
                };
                return self.err(&name, 0..0, why.into());
            }
            Some(v) => v.get_ref(),
            None => &default,
        };
        // Where the size check points: the axis's first value (the faults: the first set).
        let span = match axis.group {
            Group::Faults => ctx.fault_sets.first().map_or(0..0, |s| s.span()),
            _ => values.first().map_or(0..0, |v| v.span()),
        };
        if values.is_empty() && axis.group == Group::Ocean {
            return Ok(Checked { levels: vec![Level::new("(the ocean's)", |_| {})], name, span });
        }
        match (axis.parse)(&Ctx { key: axis.key, ..*ctx }, values) {
            Ok(levels) => Ok(Checked { levels, name, span }),
            Err(r) => self.err(r.key.unwrap_or(&name), r.span, r.message),
        }
    }

    fn metrics(&self, list: &Option<Vec<Spanned<String>>>) -> Result<Vec<String>, FileError> {
        let Some(list) = list else { return Ok(default_names()) };
        let mut names = Vec::new();
        for m in list {
            if let Err(unknown) = crate::metrics::position(m.get_ref()) {
                return self.err("metrics", m.span(), unknown);
            }
            if !names.contains(m.get_ref()) {
                names.push(m.get_ref().clone());
            }
        }
        Ok(names)
    }

    /// The cross product's size, from the axes' lengths alone (checked multiplication), before a
    /// single run is built: a few long lists must not ask for gigabytes.
    fn size(&self, axes: &[Checked]) -> Result<(), FileError> {
        let total = axes.iter().try_fold(1u64, |n, a| n.checked_mul(a.levels.len() as u64));
        if total.is_some_and(|n| n <= MAX_RUNS) {
            return Ok(());
        }
        let widest = axes.iter().max_by_key(|a| a.levels.len()).expect("axes");
        let sizes = axes
            .iter()
            .map(|a| format!("{} {}", a.name, a.levels.len()))
            .collect::<Vec<_>>()
            .join(" x ");
        let total = total.map_or("more than 2^64".to_string(), |n| n.to_string());
        self.err(
            &widest.name,
            widest.span.clone(),
            format!("the cross product is {total} runs ({sizes}), more than the {MAX_RUNS} a campaign may have: split it into several files"),
        )
    }

    /// The distinct oceans of the ocean axes' product, each resolved and its plant checked at
    /// every start offset (a seabed above a start is refused here, not in the middle of a
    /// campaign).
    fn oceans(
        &self, axes: &[Checked], starts: &[StartOffset], duration: f64, step: f64,
    ) -> Result<Vec<Arc<Ocean>>, FileError> {
        let key = "parameters.ocean";
        let sizes: Vec<usize> = axes.iter().map(|a| a.levels.len()).collect();
        if sizes.iter().try_fold(1u64, |n, &k| n.checked_mul(k as u64)).is_none_or(|n| n > MAX_RUNS)
        {
            return self.err(key, axes[0].span.clone(), format!("the ocean axes' cross product ({sizes:?}) is more than the {MAX_RUNS} runs a campaign may have"));
        }
        let calm =
            OceanFile { name: ocean::CALM.into(), span: 0..0, base: ScenarioFile::default() };
        let levels: Vec<Vec<Level>> = axes.iter().map(|a| a.levels.clone()).collect();
        let mut out = Distinct::default();
        for p in product(&levels, Point::new(duration, step)) {
            let file = p.ocean_file.as_deref().unwrap_or(&calm);
            let (name, span) = (&file.name, file.span.clone());
            let o = &p.overrides;
            let run = crate::resolve::resolve(name, &file.base, o).or_else(|m| {
                self.err(key, span.clone(), format!("ocean {name} with {o:?}: {m}"))
            })?;
            let Some(run) = out.add(run) else { continue };
            for offset in starts {
                if let Err(e) = run.plant(
                    plant_rapier::config::DEFAULT_F_MAX,
                    [0.0; 3],
                    crate::point::start_pose(offset),
                ) {
                    return self.err(
                        key,
                        span,
                        format!("ocean {name} with start_offset \"{}\": {e:#}", offset.canonical()),
                    );
                }
            }
            if out.bytes > MAX_OCEAN_BYTES {
                let message = format!(
                    "the ocean axes give {} distinct oceans whose tables are {} bytes, more than the {MAX_OCEAN_BYTES} a campaign may hold (plan.json holds each distinct ocean once): fewer seeds or a smaller ocean file",
                    out.oceans.len(),
                    out.bytes
                );
                return self.err(key, span, message);
            }
        }
        Ok(out.oceans)
    }
}

/// Every start offset a level of a run axis gives, each once: an ocean's plant is checked at
/// each of them.
fn start_offsets(axes: &[Checked]) -> Vec<StartOffset> {
    let mut starts: Vec<StartOffset> = Vec::new();
    for level in axes.iter().flat_map(|a| &a.levels) {
        let mut p = Point::new(f64::NAN, f64::NAN);
        level.apply(&mut p);
        if !starts.contains(&p.start_offset) {
            starts.push(p.start_offset);
        }
    }
    starts
}

/// The level of the run product's ocean axis that gives a run this ocean.
fn ocean_level(o: Arc<Ocean>) -> Level {
    Level::new(o.name.clone(), move |p| p.ocean = Some(o.clone()))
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

#[cfg(test)]
mod tests;
