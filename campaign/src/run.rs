//! One run of a campaign ([`Run`]): made from its axis values ([`Point`]) with every derived
//! value computed once, its id a hash of its parameters (so that it depends neither on the order
//! of the file nor on the other runs: `--resume` and the Dask runner key results by it), its
//! JSON as plan.json and `--run-json` hold it, and the master's spec of it.

use crate::fnv::fnv1a;
use crate::ocean::{Ocean, OceanRun};
use crate::point::{start_pose, FaultSet, Point};
use scenario::{Allocator, Case, ControllerKind, Law};
use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;
use sim::master::{Coupling, ReferenceMode, RunSpec};
use std::sync::{Arc, OnceLock};

/// One run, with everything either runner needs (the Python runner reads this as JSON). Its
/// JSON (`Serialize`) holds its ocean inline, as `--run-json` reads a run; in plan.json the
/// ocean is the index of the plan's `oceans` instead ([`crate::plan::Plan`]'s `Serialize`).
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
    /// The controller's `law` (its FMU number in JSON: 0 the paper's law, 1 the robust region law).
    pub law: Law,
    /// The start offset as canonical text ("0", "3m", "yaw90", "3m+yaw90"; point.rs).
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
pub(crate) enum OceanJson<'a> {
    Inline(&'a OceanRun),
    Index(usize),
}

impl Run {
    /// The run's keys in the order plan.json has always had them, the ocean last.
    pub(crate) fn serialize_with<S: Serializer>(
        &self, s: S, ocean: Option<OceanJson>,
    ) -> Result<S::Ok, S::Error> {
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
        self.serialize_with(s, self.ocean.as_deref().map(|o| OceanJson::Inline(o)))
    }
}

/// Whether the allocation loses rank with the thrusters of `set` (1-based) failed: E with their
/// columns zeroed has rank < 6. Every run of a plan asks it (75,460 in campaigns/montecarlo.toml),
/// and an SVD each was a third of expanding a plan; there are only 2^8 sets, so each is
/// decomposed once per process, the first time any is asked.
pub fn lost_rank(set: &FaultSet) -> bool {
    static LOST: OnceLock<[bool; 1 << vehicle::N_THRUSTERS]> = OnceLock::new();
    let lost = LOST.get_or_init(|| core::array::from_fn(rank_lost_by_svd));
    lost[set.iter().fold(0, |mask, &t| mask | 1 << (t - 1))]
}

/// [`lost_rank`] of the thrusters whose bits are set in `mask` (bit i: thruster i + 1).
fn rank_lost_by_svd(mask: usize) -> bool {
    let mut e = vehicle::thrusters::configuration_matrix(&vehicle::OdinParams::paper());
    for i in (0..vehicle::N_THRUSTERS).filter(|i| mask & 1 << i != 0) {
        e.column_mut(i).fill(0.0);
    }
    e.rank(1e-9) < 6
}

impl Run {
    /// Every parameter that changes the run, as text: the id is its hash.
    fn canonical(&self) -> String {
        let faults = match self.fault_time {
            None => "none".to_string(),
            Some(t) => {
                self.fault_set.iter().map(|n| format!("{n}@{t}")).collect::<Vec<_>>().join("+")
            }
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
        if self.law != Law::Paper {
            text.push_str(&format!(";law={}", self.law.index()));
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

impl Run {
    /// The run of these axis values, its id and every derived value included.
    pub fn from_point(a: &Point) -> Run {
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
            eta0: start_pose(&a.start_offset),
            theta_min,
            theta_max,
            duration: a.duration,
            step: a.step,
            lost_rank: lost_rank(&a.fault_set),
            ocean: a.ocean.clone(),
        };
        run.label = run.canonical();
        run.id = format!("{:016x}", fnv1a(&run.label));
        run
    }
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
            None => plant_rapier::PlantConfig {
                f_max: self.f_max,
                current_ned: self.current_ned.into(),
                eta0: self.eta0.into(),
                ..plant_rapier::PlantConfig::default()
            },
            Some(o) => o.plant(self.f_max, self.current_ned, self.eta0)?,
        };
        let faults = match self.fault_time {
            None => vec![],
            Some(time) => {
                self.fault_set.iter().map(|&thruster| scenario::Fault { thruster, time }).collect()
            }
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
            observer: self.ocean.as_ref().map(|o| o.observer()).transpose()?.unwrap_or_default(),
            controller_parameters: Vec::new(),
        })
    }
}
