//! A campaign expanded into runs. Each run's id is a hash of its parameters, so it does not depend
//! on the order of the file or on the other runs: `--resume` and the Dask runner key results by it.

use crate::file::{Campaign, FaultSet};
use crate::ocean::OceanRun;
use scenario::{Allocator, Case, ControllerKind};
use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;
use sim::master::{Coupling, ReferenceMode, RunSpec};
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

/// An ocean of a plan, shared by every run in it: the runs hold an [`Arc`] of it and plan.json
/// holds it once (`oceans`), so that its tables are neither copied nor hashed once per run (a
/// 5 MB ocean file in a 10-run campaign made a 220 MB plan.json when each run carried its copy).
#[derive(Debug, PartialEq)]
pub struct Ocean {
    run: OceanRun,
    /// FNV-1a of the tables' canonical text: what a run id hashes (computed here, once).
    tables_hash: u64,
    /// The length of that text (bytes).
    tables_bytes: usize,
}

impl Ocean {
    pub fn new(run: OceanRun) -> Arc<Ocean> {
        let text = run.tables_text();
        Arc::new(Ocean { run, tables_hash: fnv1a(&text), tables_bytes: text.len() })
    }

    pub fn tables_hash(&self) -> u64 {
        self.tables_hash
    }

    pub fn tables_bytes(&self) -> usize {
        self.tables_bytes
    }
}

impl std::ops::Deref for Ocean {
    type Target = OceanRun;
    fn deref(&self) -> &OceanRun {
        &self.run
    }
}

/// One run, with everything either runner needs (the Python runner reads this as JSON). Its
/// JSON (`Serialize`) holds its ocean inline, as `--run-json` reads a run; in plan.json the
/// ocean is the index of the plan's `oceans` instead ([`Plan`]'s `Serialize`).
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub id: String,
    pub label: String,
    pub fault_set: FaultSet,
    /// None for the fault-free run.
    pub fault_time: Option<f64>,
    pub kappa_r: f64,
    pub theta_hat_fraction: f64,
    /// θ̂(0) = fraction × θ, computed once here so that both runners set the same doubles.
    pub theta_hat_start: [f64; 8],
    pub current_speed: f64,
    pub current_direction_deg: f64,
    pub current_ned: [f64; 3],
    /// Thruster limit: the plant's saturation and the controller's `F_max`.
    pub f_max: f64,
    /// The controller's `allocator` (its FMU number in JSON: 0..=3).
    pub allocator: Allocator,
    /// The controller's `law` (0 the paper's law, 1 the robust region law).
    pub law: i32,
    /// The start offset as canonical text ("0", "3m", "yaw90", "3m+yaw90"; file.rs).
    pub start_offset: String,
    /// The plant's η(0): the scenario's start with the offset added (computed here once).
    pub eta0: [f64; 6],
    /// Law 1's default projection bounds of θ̂ (the controller FMU's `theta_min`, `theta_max`
    /// defaults: 0.5 θ and 1.5 θ), against which both laws' θ̂ are measured (metrics.rs).
    pub theta_min: [f64; 8],
    pub theta_max: [f64; 8],
    pub duration: f64,
    pub step: f64,
    /// The healthy thrusters left after the faults no longer span the 6 DOF.
    pub lost_rank: bool,
    /// The ocean (ocean.rs), in a campaign with ocean axes only: absent from the plan of a
    /// campaign without them, whose runs stay what they were.
    pub ocean: Option<Arc<Ocean>>,
}

/// How a run's JSON holds its ocean.
enum OceanJson<'a> {
    Inline(&'a OceanRun),
    Index(usize),
}

impl Run {
    /// The run's keys in the order plan.json has always had them, the ocean last.
    fn serialize_with<S: Serializer>(&self, s: S, ocean: Option<OceanJson>) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("Run", 21)?;
        m.serialize_field("id", &self.id)?;
        m.serialize_field("label", &self.label)?;
        m.serialize_field("fault_set", &self.fault_set)?;
        m.serialize_field("fault_time", &self.fault_time)?;
        m.serialize_field("kappa_r", &self.kappa_r)?;
        m.serialize_field("theta_hat_fraction", &self.theta_hat_fraction)?;
        m.serialize_field("theta_hat_start", &self.theta_hat_start)?;
        m.serialize_field("current_speed", &self.current_speed)?;
        m.serialize_field("current_direction_deg", &self.current_direction_deg)?;
        m.serialize_field("current_ned", &self.current_ned)?;
        m.serialize_field("f_max", &self.f_max)?;
        m.serialize_field("allocator", &self.allocator)?;
        m.serialize_field("law", &self.law)?;
        m.serialize_field("start_offset", &self.start_offset)?;
        m.serialize_field("eta0", &self.eta0)?;
        m.serialize_field("theta_min", &self.theta_min)?;
        m.serialize_field("theta_max", &self.theta_max)?;
        m.serialize_field("duration", &self.duration)?;
        m.serialize_field("step", &self.step)?;
        m.serialize_field("lost_rank", &self.lost_rank)?;
        match ocean {
            None => m.skip_field("ocean")?,
            Some(OceanJson::Inline(o)) => m.serialize_field("ocean", o)?,
            Some(OceanJson::Index(i)) => m.serialize_field("ocean", &i)?,
        }
        m.end()
    }
}

impl Serialize for Run {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.serialize_with(s, self.ocean.as_deref().map(|o| OceanJson::Inline(&o.run)))
    }
}

/// The runs of a campaign and what to record of them.
#[derive(Clone, Debug)]
pub struct Plan {
    pub metrics: Vec<String>,
    /// Hash of every run id and the metrics: a results folder belongs to one plan.
    pub fingerprint: String,
    /// The campaign has ocean axes: every run has an `ocean` and results.csv its columns
    /// ([`crate::ocean::COLUMNS`]). Absent (false) otherwise, so that older plans stay as they were.
    pub ocean: bool,
    /// The oceans the runs have, each once, in the order of their first run (empty without
    /// ocean axes): plan.json's `oceans`, which its runs' `ocean` indexes.
    pub oceans: Vec<Arc<Ocean>>,
    /// Which slice of a whole plan this is (`odin-sim campaign FILE --shard I/N`; shard.rs).
    pub shard: Option<crate::shard::Shard>,
    pub runs: Vec<Run>,
}

impl Plan {
    /// A plan of these runs, its `oceans` collected from them.
    pub fn new(metrics: Vec<String>, fingerprint: String, ocean: bool, runs: Vec<Run>) -> Plan {
        let mut seen = HashSet::new();
        let oceans = runs.iter().filter_map(|r| r.ocean.clone()).filter(|o| seen.insert(Arc::as_ptr(o))).collect();
        Plan { metrics, fingerprint, ocean, oceans, shard: None, runs }
    }
}

/// The runs of a plan as plan.json holds them: each ocean as its index in `oceans`.
struct IndexedRuns<'a>(&'a Plan);

/// One run of [`IndexedRuns`].
struct IndexedRun<'a>(&'a Run, Option<usize>);

impl Serialize for IndexedRun<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize_with(s, self.1.map(OceanJson::Index))
    }
}

impl Serialize for IndexedRuns<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let index: HashMap<*const Ocean, usize> = self.0.oceans.iter().enumerate().map(|(i, o)| (Arc::as_ptr(o), i)).collect();
        s.collect_seq(self.0.runs.iter().map(|r| {
            // Plan::new collects every run's ocean, so that each has its index.
            IndexedRun(r, r.ocean.as_ref().map(|o| index[&Arc::as_ptr(o)]))
        }))
    }
}

impl Serialize for Plan {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("Plan", 6)?;
        m.serialize_field("metrics", &self.metrics)?;
        m.serialize_field("fingerprint", &self.fingerprint)?;
        // The keys added later are absent where they do not apply, so that older plans stay
        // as they were.
        if self.ocean {
            m.serialize_field("ocean", &true)?;
            m.serialize_field("oceans", &self.oceans.iter().map(|o| &o.run).collect::<Vec<_>>())?;
        } else {
            m.skip_field("ocean")?;
            m.skip_field("oceans")?;
        }
        match &self.shard {
            Some(shard) => m.serialize_field("shard", shard)?,
            None => m.skip_field("shard")?,
        }
        m.serialize_field("runs", &IndexedRuns(self))?;
        m.end()
    }
}

/// FNV-1a 64: small, stable across platforms and versions (std's hasher is not).
pub fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// SplitMix64: the campaign's random draw, reproducible from the seed alone.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

pub fn lost_rank(set: &FaultSet) -> bool {
    let mut e = vehicle::thrusters::configuration_matrix(&vehicle::OdinParams::paper());
    for &t in set {
        e.column_mut(t - 1).fill(0.0);
    }
    e.rank(1e-9) < 6
}

impl Run {
    /// Every parameter that changes the run, as text: the id is its hash.
    fn canonical(&self) -> String {
        let faults = match self.fault_time {
            None => "none".to_string(),
            Some(t) => self.fault_set.iter().map(|n| format!("{n}@{t}")).collect::<Vec<_>>().join("+"),
        };
        let mut text = format!(
            "faults={faults};kappa_r={};theta={};current={}@{};f_max={};allocator={};T={};h={}",
            self.kappa_r,
            self.theta_hat_fraction,
            self.current_speed,
            self.current_direction_deg,
            self.f_max,
            self.allocator.index(),
            self.duration,
            self.step
        );
        // The axes added later appear only when they differ from the old behaviour, so that
        // every earlier campaign keeps its run ids.
        if self.law != 0 {
            text.push_str(&format!(";law={}", self.law));
        }
        if self.start_offset != "0" {
            text.push_str(&format!(";start={}", self.start_offset));
        }
        // A calm run is the run it always was, ocean axes or not; any other ocean is named and
        // its tables hashed, so that an edited ocean file gives new ids (and a resume of the old
        // results folder is refused by the plan's fingerprint).
        if let Some(o) = self.ocean.as_ref().filter(|o| !o.is_calm()) {
            text.push_str(&format!(";ocean={}#{:016x}", o.name, o.tables_hash()));
        }
        text
    }
}

/// Law 1's default projection bounds [0.5 θ, 1.5 θ] (controller-fmu's `RobustGains::default`).
pub fn theta_bounds() -> ([f64; 8], [f64; 8]) {
    run_record::metrics::theta_bounds(&vehicle::OdinParams::paper().theta().into())
}

/// The plant's η(0) for a start offset: the scenario's start, `radial_m` added to x (radially
/// outward: the path starts at (1.5, 0) on a circle about the origin) and `yaw_deg` to ψ.
pub fn start_pose(o: &crate::file::StartOffset) -> [f64; 6] {
    let mut eta0: [f64; 6] = plant_rapier::PlantConfig::default().eta0.into();
    eta0[0] += o.radial_m;
    eta0[5] += o.yaw_deg.to_radians();
    eta0
}

/// The axis values of one run: everything else in a [`Run`] is computed from them
/// ([`Run::from_axes`]), by the expander and when `--run-json` checks a run it is given.
#[derive(Clone, Copy, Debug)]
pub struct Axes<'a> {
    pub fault_set: &'a FaultSet,
    pub fault_time: Option<f64>,
    pub kappa_r: f64,
    pub theta_hat_fraction: f64,
    pub current_speed: f64,
    pub current_direction_deg: f64,
    pub f_max: f64,
    pub allocator: Allocator,
    pub law: i32,
    pub start_offset: &'a crate::file::StartOffset,
    pub duration: f64,
    pub step: f64,
    /// None: a campaign without ocean axes.
    pub ocean: Option<&'a Arc<Ocean>>,
}

impl Run {
    /// The run of these axis values, its id and every derived value included.
    pub fn from_axes(a: &Axes) -> Run {
        let theta = vehicle::OdinParams::paper().theta();
        let (theta_min, theta_max) = theta_bounds();
        // Without current its direction means nothing: one run, not one per direction.
        let dir = if a.current_speed == 0.0 { 0.0 } else { a.current_direction_deg };
        let rad = dir.to_radians();
        let mut start = [0.0; 8];
        for (s, t) in start.iter_mut().zip(theta.iter()) {
            *s = t * a.theta_hat_fraction;
        }
        let mut run = Run {
            id: String::new(),
            label: String::new(),
            fault_set: a.fault_set.clone(),
            fault_time: a.fault_time,
            kappa_r: a.kappa_r,
            theta_hat_fraction: a.theta_hat_fraction,
            theta_hat_start: start,
            current_speed: a.current_speed,
            current_direction_deg: dir,
            current_ned: [a.current_speed * rad.cos(), a.current_speed * rad.sin(), 0.0],
            f_max: a.f_max,
            allocator: a.allocator,
            law: a.law,
            start_offset: a.start_offset.canonical(),
            eta0: start_pose(a.start_offset),
            theta_min,
            theta_max,
            duration: a.duration,
            step: a.step,
            lost_rank: lost_rank(a.fault_set),
            ocean: a.ocean.cloned(),
        };
        run.label = run.canonical();
        run.id = format!("{:016x}", fnv1a(&run.label));
        run
    }
}

pub fn expand(c: &Campaign) -> Plan {
    let mut faults: Vec<(FaultSet, Option<f64>)> = Vec::new();
    for set in &c.fault_sets {
        if set.is_empty() {
            faults.push((vec![], None));
        } else {
            faults.extend(c.fault_times.iter().map(|&t| (set.clone(), Some(t))));
        }
    }
    let oceans: Vec<Option<&Arc<Ocean>>> = match &c.ocean {
        None => vec![None],
        Some(o) => o.iter().map(Some).collect(),
    };
    let mut runs = Vec::new();
    let mut seen = HashSet::new();
    for (set, time) in &faults {
        for &k in &c.kappa_r {
            for &th in &c.theta_hat_fraction {
                for &speed in &c.current_speed {
                    for &dir in &c.current_direction_deg {
                        for (&f_max, &allocator) in c.f_max.iter().flat_map(|f| c.allocator.iter().map(move |a| (f, a))) {
                            for ((&law, offset), ocean) in
                                c.law.iter().flat_map(|l| c.start_offset.iter().map(move |o| (l, o))).flat_map(|lo| oceans.iter().map(move |oc| (lo, oc)))
                            {
                                let run = Run::from_axes(&Axes {
                                    fault_set: set,
                                    fault_time: *time,
                                    kappa_r: k,
                                    theta_hat_fraction: th,
                                    current_speed: speed,
                                    current_direction_deg: dir,
                                    f_max,
                                    allocator,
                                    law,
                                    start_offset: offset,
                                    duration: c.duration,
                                    step: c.step,
                                    ocean: *ocean,
                                });
                                if seen.insert(run.id.clone()) {
                                    runs.push(run);
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    if let Some(n) = c.sample {
        // Partial Fisher–Yates: the first n of a seeded shuffle, then back in file order.
        let mut rng = SplitMix(c.seed);
        let mut idx: Vec<usize> = (0..runs.len()).collect();
        let n = n.min(runs.len());
        for i in 0..n {
            let j = i + rng.below(idx.len() - i);
            idx.swap(i, j);
        }
        let mut keep = idx[..n].to_vec();
        keep.sort_unstable();
        runs = keep.into_iter().map(|i| runs[i].clone()).collect();
    }
    let ocean = c.ocean.is_some();
    Plan::new(c.metrics.clone(), fingerprint(&c.metrics, runs.iter().map(|r| r.id.as_str()), ocean), ocean, runs)
}

/// The fingerprint of a plan of these metrics and run ids (in order), with or without ocean axes.
pub fn fingerprint<'a>(metrics: &[String], ids: impl Iterator<Item = &'a str>, ocean: bool) -> String {
    let mut all = metrics.join(",");
    for id in ids {
        all.push_str(id);
    }
    if ocean {
        // Its results have the ocean columns: not a folder of the same runs without them.
        all.push_str(";ocean");
    }
    format!("{:016x}", fnv1a(&all))
}

impl Run {
    /// The master's spec of this run. Panics where [`Run::try_spec`] fails: an ocean whose plant
    /// is refused, which the file check and `--run-json` refuse before a run is made.
    pub fn spec(&self) -> RunSpec {
        self.try_spec().expect("the run's ocean was checked when it was planned")
    }

    /// The master's spec of this run, or why its ocean makes no valid plant.
    pub fn try_spec(&self) -> anyhow::Result<RunSpec> {
        let plant = match self.ocean.as_ref().filter(|o| !o.is_calm()) {
            // Calm: the plant campaigns have always built.
            None => plant_rapier::PlantConfig { f_max: self.f_max, current_ned: self.current_ned.into(), eta0: self.eta0.into(), ..plant_rapier::PlantConfig::default() },
            Some(o) => o.plant(self.f_max, self.current_ned, self.eta0)?,
        };
        let faults = match self.fault_time {
            None => vec![],
            Some(time) => self.fault_set.iter().map(|&thruster| scenario::Fault { thruster, time }).collect(),
        };
        Ok(RunSpec {
            // What the run is follows from its parameters: a fault case when a thruster fails,
            // conventional tracking at the point-sized κ_r (scenario::ControllerKind::of_kappa_r).
            case: Case::of_faults(&faults),
            controller: ControllerKind::of_kappa_r(self.kappa_r),
            label: self.id.clone(),
            kappa_r: self.kappa_r,
            faults,
            duration: self.duration,
            step: self.step,
            plant,
            coupling: Coupling::Sequential,
            reference: ReferenceMode::Inputs,
            l_d_scale: 1.0,
            theta_hat_fraction: Some(self.theta_hat_fraction),
            allocator: self.allocator,
            // The allocators are told the plant's true limit.
            controller_f_max: Some(self.f_max),
            law: self.law,
            // The ocean's observer (none without ocean axes: the readings as they are).
            observer: self.ocean.as_ref().map(|o| o.observer).unwrap_or_default(),
            controller_parameters: Vec::new(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::file::parse;

    fn plan(text: &str) -> Plan {
        expand(&parse(text, "t").unwrap())
    }

    #[test]
    fn cross_product_counts_and_zero_current_collapses() {
        let p = plan("duration = 10\n[faults]\nsets = [\"none\", \"singles\"]\ntimes = [1, 2]\n[parameters]\nkappa_r = [0.1, 0.2]\ncurrent_speed = [0, 0.1]\ncurrent_direction_deg = [0, 90]\n");
        // (1 + 8×2) fault cases × 2 κ × (1 + 2) currents.
        assert_eq!(p.runs.len(), 17 * 2 * 3);
        let east = p.runs.iter().find(|r| r.current_direction_deg == 90.0).unwrap();
        assert!(east.current_ned[0].abs() < 1e-17 && east.current_ned[1] == 0.1);
    }

    #[test]
    fn allocator_and_f_max_reach_the_run_spec() {
        let p = plan("duration = 10\n[faults]\nsets = [\"none\"]\n[parameters]\nallocator = [0, 2]\nf_max = [5, 100]\n");
        assert_eq!(p.runs.len(), 4);
        let r = p.runs.iter().find(|r| r.allocator == Allocator::Minimax && r.f_max == 5.0).unwrap();
        let spec = r.spec();
        assert_eq!((spec.allocator, spec.controller_f_max, spec.plant.f_max), (Allocator::Minimax, Some(5.0), 5.0));
        // In plan.json (the Dask runner's input) the allocator is the FMU's number.
        assert_eq!(serde_json::to_value(r).unwrap()["allocator"], serde_json::json!(2));
        let ids: HashSet<_> = p.runs.iter().map(|r| r.id.clone()).collect();
        assert_eq!(ids.len(), 4, "the allocator is part of the id");
    }

    #[test]
    fn law_and_start_offset_reach_the_run_spec_and_old_ids_stay() {
        let old = plan("duration = 10\n[faults]\nsets = [\"none\"]\n");
        // The id of the default run is the one earlier versions gave it (no law, no offset in
        // its text), so that existing results folders keep their ids.
        assert_eq!(old.runs[0].label, "faults=none;kappa_r=0.25;theta=0.85;current=0@0;f_max=100;allocator=0;T=10;h=0.01");
        let p = plan("duration = 10\n[faults]\nsets = [\"none\"]\n[parameters]\nlaw = [0, 1]\nstart_offset = [\"0\", \"3m\", \"yaw90\", \"3.0m\"]\n");
        // "3.0m" is "3m": 2 laws x 3 offsets.
        assert_eq!(p.runs.len(), 6);
        assert_eq!(p.runs[0].id, old.runs[0].id);
        let r = p.runs.iter().find(|r| r.law == 1 && r.start_offset == "3m").unwrap();
        assert!(r.label.ends_with(";law=1;start=3m"), "{}", r.label);
        let spec = r.spec();
        assert_eq!(spec.law, 1);
        assert_eq!(spec.plant.eta0.as_slice(), &[4.5, 0.0, -1.2, 0.0, 0.0, 0.0]);
        let y = p.runs.iter().find(|r| r.law == 0 && r.start_offset == "yaw90").unwrap();
        assert_eq!(y.eta0, [1.5, 0.0, -1.2, 0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        assert_eq!(y.spec().law, 0);
        let ids: HashSet<_> = p.runs.iter().map(|r| r.id.clone()).collect();
        assert_eq!(ids.len(), 6);
        // θ̂ is measured against [0.5 θ, 1.5 θ].
        let theta = vehicle::OdinParams::paper().theta();
        assert_eq!((r.theta_min[0], r.theta_max[7]), (0.5 * theta[0], 1.5 * theta[7]));
    }

    #[test]
    fn ids_do_not_depend_on_order_and_sampling_is_seeded() {
        let a = plan("duration = 10\n[faults]\nsets = [\"doubles\", \"none\"]\ntimes = [1]\n");
        let b = plan("duration = 10\n[faults]\nsets = [\"none\", \"doubles\"]\ntimes = [1]\n");
        let mut ia: Vec<_> = a.runs.iter().map(|r| r.id.clone()).collect();
        let mut ib: Vec<_> = b.runs.iter().map(|r| r.id.clone()).collect();
        ia.sort();
        ib.sort();
        assert_eq!(ia, ib);
        let s1 = plan("seed = 3\nsample = 5\nduration = 10\n[faults]\nsets = [\"doubles\"]\ntimes = [1]\n");
        let s2 = plan("seed = 3\nsample = 5\nduration = 10\n[faults]\nsets = [\"doubles\"]\ntimes = [1]\n");
        let s3 = plan("seed = 4\nsample = 5\nduration = 10\n[faults]\nsets = [\"doubles\"]\ntimes = [1]\n");
        assert_eq!(s1.runs, s2.runs);
        assert_eq!(s1.runs.len(), 5);
        assert_ne!(s1.runs, s3.runs);
    }

    #[test]
    fn rank_is_lost_exactly_when_a_group_keeps_fewer_than_three() {
        // 4 horizontal thrusters act in 3 DOF (surge, sway, yaw), 4 vertical in 3 (heave, roll,
        // pitch): a group survives one failure, not two.
        for set in crate::file::expand_sets("doubles").unwrap() {
            let same_group = (set[0] <= 4) == (set[1] <= 4);
            assert_eq!(lost_rank(&set), same_group, "{set:?}");
        }
        assert!(!lost_rank(&vec![]));
    }
}
