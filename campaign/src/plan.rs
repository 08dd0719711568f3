//! A campaign expanded into its runs ([`crate::run`]), and the plan they make: what plan.json
//! holds and its fingerprint.

use crate::file::Campaign;
use crate::run::OceanJson;
use serde::ser::{SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

// Where these lived before the run had its own module; shard.rs and the tests use them here.
pub use crate::fnv::fnv1a;
pub use crate::ocean::Ocean;
pub use crate::run::{lost_rank, theta_bounds, Run};

/// The runs of a campaign and what to record of them.
#[derive(Clone, Debug)]
pub struct Plan {
    pub metrics: Vec<String>,
    /// Hash of every run id and the metrics: a results folder belongs to one plan.
    pub fingerprint: String,
    /// The campaign has ocean axes: every run has an `ocean` and results.csv its columns
    /// ([`crate::axes::OCEAN_COLUMNS`]). Absent (false) otherwise, so that older plans stay as they were.
    pub ocean: bool,
    /// The oceans the runs have, each once, in the order of their first run (empty without
    /// ocean axes): plan.json's `oceans`, which its runs' `ocean` indexes.
    pub oceans: Vec<Arc<Ocean>>,
    /// Which slice of a whole plan this is (`odin-sim campaign FILE --shard I/N`; shard.rs).
    pub shard: Option<Shard>,
    pub runs: Vec<Run>,
}

impl Plan {
    /// A plan of these runs, its `oceans` collected from them.
    pub fn new(metrics: Vec<String>, fingerprint: String, ocean: bool, runs: Vec<Run>) -> Plan {
        let mut seen = HashSet::new();
        let oceans = runs
            .iter()
            .filter_map(|r| r.ocean.clone())
            .filter(|o| seen.insert(Arc::as_ptr(o)))
            .collect();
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
        let index: HashMap<*const Ocean, usize> =
            self.0.oceans.iter().enumerate().map(|(i, o)| (Arc::as_ptr(o), i)).collect();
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
            m.serialize_field("oceans", &self.oceans.iter().map(|o| &***o).collect::<Vec<_>>())?;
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

/// The runs of a campaign: the points of its axes' product, in order ([`Campaign::points`]);
/// points that make the same run (a current's direction at zero speed, ...) are one run, the
/// first; then the seeded draw of `sample` of them, if the file asks for one.
pub fn expand(c: &Campaign) -> Plan {
    let mut seen = HashSet::new();
    let mut runs: Vec<Run> =
        c.points().map(|p| Run::from_point(&p)).filter(|r| seen.insert(r.id.clone())).collect();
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
    Plan::new(
        c.metrics.clone(),
        fingerprint(&c.metrics, runs.iter().map(|r| r.id.as_str()), ocean),
        ocean,
        runs,
    )
}

/// The fingerprint of a plan of these metrics and run ids (in order), with or without ocean axes.
pub fn fingerprint<'a>(
    metrics: &[String], ids: impl Iterator<Item = &'a str>, ocean: bool,
) -> String {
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

/// Which slice of a whole plan a plan is (plan.json's `shard`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shard {
    /// 1..=count.
    pub index: usize,
    pub count: usize,
    /// The whole plan's fingerprint: the shards of one plan share it.
    pub plan_fingerprint: String,
    /// The whole plan's number of runs, and where this slice starts in it (0-based).
    pub plan_runs: usize,
    pub first_run: usize,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::file::parse;
    use scenario::{Allocator, Law};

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
        let r =
            p.runs.iter().find(|r| r.allocator == Allocator::Minimax && r.f_max == 5.0).unwrap();
        let spec = r.spec();
        assert_eq!(
            (spec.allocator, spec.controller_f_max, spec.plant.f_max),
            (Allocator::Minimax, Some(5.0), 5.0)
        );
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
        assert_eq!(
            old.runs[0].label,
            "faults=none;kappa_r=0.25;theta=0.85;current=0@0;f_max=100;allocator=0;T=10;h=0.01"
        );
        let p = plan("duration = 10\n[faults]\nsets = [\"none\"]\n[parameters]\nlaw = [0, 1]\nstart_offset = [\"0\", \"3m\", \"yaw90\", \"3.0m\"]\n");
        // "3.0m" is "3m": 2 laws x 3 offsets.
        assert_eq!(p.runs.len(), 6);
        assert_eq!(p.runs[0].id, old.runs[0].id);
        let r = p.runs.iter().find(|r| r.law == Law::Robust && r.start_offset == "3m").unwrap();
        assert!(r.label.ends_with(";law=1;start=3m"), "{}", r.label);
        let spec = r.spec();
        assert_eq!(spec.law, Law::Robust);
        assert_eq!(spec.plant.eta0.as_slice(), &[4.5, 0.0, -1.2, 0.0, 0.0, 0.0]);
        let y = p.runs.iter().find(|r| r.law == Law::Paper && r.start_offset == "yaw90").unwrap();
        assert_eq!(y.eta0, [1.5, 0.0, -1.2, 0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        assert_eq!(y.spec().law, Law::Paper);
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
        let s1 = plan(
            "seed = 3\nsample = 5\nduration = 10\n[faults]\nsets = [\"doubles\"]\ntimes = [1]\n",
        );
        let s2 = plan(
            "seed = 3\nsample = 5\nduration = 10\n[faults]\nsets = [\"doubles\"]\ntimes = [1]\n",
        );
        let s3 = plan(
            "seed = 4\nsample = 5\nduration = 10\n[faults]\nsets = [\"doubles\"]\ntimes = [1]\n",
        );
        assert_eq!(s1.runs, s2.runs);
        assert_eq!(s1.runs.len(), 5);
        assert_ne!(s1.runs, s3.runs);
    }

    #[test]
    fn rank_is_lost_exactly_when_a_group_keeps_fewer_than_three() {
        // 4 horizontal thrusters act in 3 DOF (surge, sway, yaw), 4 vertical in 3 (heave, roll,
        // pitch): a group survives one failure, not two.
        for set in crate::point::expand_sets("doubles").unwrap() {
            let same_group = (set[0] <= 4) == (set[1] <= 4);
            assert_eq!(lost_rank(&set), same_group, "{set:?}");
        }
        assert!(!lost_rank(&vec![]));
    }

    /// The table `lost_rank` reads agrees with an SVD of E with the set's columns zeroed, for
    /// every one of the 256 sets, whichever order the set lists its thrusters in.
    #[test]
    fn the_rank_table_is_the_svd_of_every_fault_set() {
        let e = vehicle::thrusters::configuration_matrix(&vehicle::OdinParams::paper());
        let mut lost = 0;
        for mask in 0..1usize << 8 {
            let set: Vec<usize> = (1..=8).filter(|t| mask & 1 << (t - 1) != 0).collect();
            let mut faulted = e;
            for &t in &set {
                faulted.column_mut(t - 1).fill(0.0);
            }
            let svd = faulted.svd(false, false).singular_values;
            let expected = svd.iter().filter(|s| **s > 1e-9).count() < 6;
            assert_eq!(lost_rank(&set), expected, "{set:?}");
            let reversed: Vec<usize> = set.iter().rev().copied().collect();
            assert_eq!(lost_rank(&reversed), expected, "{reversed:?}");
            lost += expected as usize;
        }
        // Not every set, not none: both branches of the table are read.
        assert!(lost > 8 && lost < 256 - 8, "{lost} of 256 sets lose rank");
    }

    /// The published FNV-1a 64 vectors of "", "a" and "foobar" (fnv.rs): the fingerprint is
    /// the hash of the metrics joined by ',' and the ids, nothing else.
    #[test]
    fn the_plan_fingerprint_is_fnv1a_64_of_the_metrics_and_ids() {
        let fp = |metrics: &[&str], ids: &[&str]| {
            fingerprint(
                &metrics.iter().map(|m| m.to_string()).collect::<Vec<_>>(),
                ids.iter().copied(),
                false,
            )
        };
        // Nothing at all hashes the empty text; one metric "a" (or one id "a") the text "a".
        assert_eq!(fp(&[], &[]), "cbf29ce484222325");
        assert_eq!(fp(&["a"], &[]), "af63dc4c8601ec8c");
        assert_eq!(fp(&[], &["a"]), "af63dc4c8601ec8c");
        assert_eq!(fp(&["foo"], &["bar"]), "85944171f73967e8");
    }
}
