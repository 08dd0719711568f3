//! The co-simulation master: the controller FMU (through its C ABI) and the rapier plant,
//! coupled at a fixed communication step, with the path and the fault schedule driven here.

use crate::fmi2::{Fmu, LogRecord, Slave, VariableType};
use crate::navigate::{self, Navigator};
use crate::record::Sample;
use anyhow::{Context, Result};
use navigation::ObserverKind;
use plant_rapier::config::Num;
use plant_rapier::{PlantConfig, RapierPlant};
use scenario::{cases::health_at, Allocator, Case, ControllerKind, Fault, Law, ScenarioPath};
use std::sync::Arc;
use std::time::Instant;
use vehicle::Thrust;

/// Order of the calls in one communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Coupling {
    /// Plant state at t → controller inputs → controller outputs at t (direct feedthrough) →
    /// plant and controller step. No delay: what a feedthrough-aware master does.
    #[default]
    Sequential,
    /// Every FMU steps on the values exchanged after the previous step, as libcosim's fixed-step
    /// algorithm does: the thrust applied over [t, t+h] is the controller's output after its
    /// previous step. Used to compare with system-level engines call for call.
    Jacobi,
}

/// Where the controller takes η_d from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ReferenceMode {
    /// The master evaluates the path and sets the `eta_d*` inputs each step (held over the step).
    #[default]
    Inputs,
    /// The controller's built-in scenario path (`reference = 1`), as a system structure file uses it.
    BuiltIn,
}

#[derive(Clone, Debug)]
pub struct RunSpec {
    /// What the run is: the paper's case (by its faults) and the kind of controller (by κ_r),
    /// which name its CSV (`<case>_<controller>.csv`) and its line of summary.json.
    pub case: Case,
    pub controller: ControllerKind,
    /// What messages and errors call the run: `<case>_<controller>` for the paper's runs, the
    /// run id for a campaign's.
    pub label: String,
    pub kappa_r: f64,
    pub faults: Vec<Fault>,
    pub duration: f64,
    pub step: f64,
    pub plant: PlantConfig,
    pub coupling: Coupling,
    pub reference: ReferenceMode,
    /// Multiplies the FMU's default adaptation gain L_d (the paper gives no L_d).
    pub l_d_scale: f64,
    /// θ̂(0) as this fraction of the true θ (`None`: the FMU's default, 0.85 θ). L_d is left at
    /// the FMU's value (scaled by `l_d_scale`), so that only the initial estimate changes.
    pub theta_hat_fraction: Option<f64>,
    /// The controller FMU's `allocator` (the paper's pseudoinverse by default; docs/allocation.md).
    pub allocator: Allocator,
    /// The controller FMU's `F_max` (the allocators' thruster limit); None keeps its default.
    pub controller_f_max: Option<f64>,
    /// The controller FMU's `law` (set as its number, [`Law::index`]).
    pub law: Law,
    /// What stands between the sensors and the controller (docs/navigation.md): none (the
    /// readings as they are, the default), an EKF, or the wave-filtering observer.
    pub observer: ObserverKind,
    /// Further Real parameters of the controller FMU, set by name at initialization after the
    /// ones above: (`fade_band`, [0.1]) for a scalar, (`K_v`, [6 values]) for `K_v[1..6]`.
    pub controller_parameters: Vec<(String, Vec<f64>)>,
}

pub struct RunResult {
    pub spec: RunSpec,
    pub samples: Vec<Sample>,
    /// With an observer, the sensors' pose readings at each sample (what the observer was given,
    /// where `Sample::eta_measured` holds the estimate the controller was given); empty without
    /// one, where the two are the same.
    pub readings: Vec<[f64; 6]>,
    pub wall_time_s: f64,
    pub log: Vec<LogRecord>,
}

/// Value references of the controller's variables, looked up by name once.
struct Ports {
    eta: Vec<u32>,
    nu: Vec<u32>,
    eta_d: Vec<u32>,
    health: Vec<u32>,
    f_th: Vec<u32>,
    tau: Vec<u32>,
    theta_hat: Vec<u32>,
    /// `disturbance_hat[1..3]`, empty for an FMU without it (read as zeros).
    disturbance_hat: Vec<u32>,
    region_f: u32,
    inside: u32,
    kappa_r: u32,
    reference: u32,
    l_d: Vec<u32>,
    theta_hat_start: Vec<u32>,
}

impl Ports {
    fn new(fmu: &Fmu) -> Result<Self> {
        let md = &fmu.description;
        let real = VariableType::Real;
        let mut eta_d = md.array("eta_d", 6, real)?;
        eta_d.extend(md.array("eta_d_dot", 6, real)?);
        eta_d.extend(md.array("eta_d_ddot", 6, real)?);
        Ok(Self {
            eta: md.array("eta", 6, real)?,
            nu: md.array("nu", 6, real)?,
            eta_d,
            health: md.array("thruster_health", 8, real)?,
            f_th: md.array("F_th", 8, real)?,
            tau: md.array("tau", 6, real)?,
            theta_hat: md.array("theta_hat", 8, real)?,
            disturbance_hat: md.array("disturbance_hat", 3, real).unwrap_or_default(),
            region_f: md.scalar("region_f", real)?,
            inside: md.scalar("inside_region", VariableType::Boolean)?,
            kappa_r: md.scalar("kappa_r", real)?,
            reference: md.scalar("reference", VariableType::Integer)?,
            l_d: md.array("L_d", 8, real)?,
            theta_hat_start: md.array("theta_hat_start", 8, real)?,
        })
    }
}

struct Controller<'a> {
    slave: &'a mut Slave,
    ports: Ports,
    path: ScenarioPath,
    reference: ReferenceMode,
}

/// The controller's outputs read at one point.
#[derive(Clone)]
struct Command {
    f_th: [f64; 8],
    tau: [f64; 6],
    theta_hat: [f64; 8],
    disturbance_hat: [f64; 3],
    region_f: f64,
    inside: bool,
}

/// What the controller was given at one point: its `eta`, `nu` and `eta_d` inputs, recorded as
/// they were set (the metrics score the region the controller saw from these).
#[derive(Clone, Copy)]
struct Given {
    eta: [f64; 6],
    nu: [f64; 6],
    eta_d: [f64; 6],
}

impl Controller<'_> {
    /// Sets the controller's inputs at time t: the pose and velocity `state` it acts on (the
    /// readings or the observer's estimate, [`controller_state`]), the health and the path.
    fn set_inputs(
        &mut self, t: f64, state: ([f64; 6], [f64; 6]), health: &Thrust,
    ) -> Result<Given> {
        let (eta_d, eta_d_dot, eta_d_ddot) = self.path.at(t);
        let given = Given { eta: state.0, nu: state.1, eta_d: eta_d.into() };
        self.slave.set_real(&self.ports.eta, &given.eta)?;
        self.slave.set_real(&self.ports.nu, &given.nu)?;
        self.slave.set_real(&self.ports.health, health.as_slice())?;
        if self.reference == ReferenceMode::Inputs {
            let mut r = [0.0; 18];
            r[..6].copy_from_slice(eta_d.as_slice());
            r[6..12].copy_from_slice(eta_d_dot.as_slice());
            r[12..].copy_from_slice(eta_d_ddot.as_slice());
            self.slave.set_real(&self.ports.eta_d, &r)?;
        }
        Ok(given)
    }

    fn read(&mut self) -> Result<Command> {
        let mut c = Command {
            f_th: [0.0; 8],
            tau: [0.0; 6],
            theta_hat: [0.0; 8],
            disturbance_hat: [0.0; 3],
            region_f: 0.0,
            inside: false,
        };
        self.slave.get_real(&self.ports.f_th, &mut c.f_th)?;
        self.slave.get_real(&self.ports.tau, &mut c.tau)?;
        self.slave.get_real(&self.ports.theta_hat, &mut c.theta_hat)?;
        if !self.ports.disturbance_hat.is_empty() {
            self.slave.get_real(&self.ports.disturbance_hat, &mut c.disturbance_hat)?;
        }
        let mut f = [0.0];
        self.slave.get_real(&[self.ports.region_f], &mut f)?;
        c.region_f = f[0];
        c.inside = self.slave.get_boolean(self.ports.inside)?;
        Ok(c)
    }
}

/// What the controller acts on: the observer's estimate when there is one, else what the
/// sensors report (the true state when the plant has no sensors).
fn controller_state(plant: &RapierPlant, nav: Option<&Navigator>) -> ([f64; 6], [f64; 6]) {
    match nav {
        Some(n) => {
            let e = n.estimate();
            (e.eta, e.nu)
        }
        None => {
            let (eta, nu) = plant.measured();
            (eta.into(), nu.into())
        }
    }
}

fn sample(t: f64, plant: &RapierPlant, given: &Given, c: &Command, health: &Thrust) -> Sample {
    Sample {
        t,
        eta: plant.eta().into(),
        nu: plant.nu().into(),
        eta_measured: given.eta,
        nu_measured: given.nu,
        eta_d: given.eta_d,
        f_th: c.f_th,
        tau: c.tau,
        region_f: c.region_f,
        inside: c.inside,
        theta_hat: c.theta_hat,
        health: (*health).into(),
        disturbance_hat: c.disturbance_hat,
    }
}

/// Most samples one run keeps in memory: a [`Sample`] is about 530 bytes, so 1e6 samples are
/// about 0.5 GB (300 s at 0.3 ms). Checked before anything is allocated.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The number of communication steps of a run of `duration` s at `step` s: the duration must be
/// at least one step and a whole number of steps (within 1e-9 relative; a run ends exactly at
/// `duration`), and the run at most [`MAX_SAMPLES`] samples. The error is `(key, message)`, the
/// key being `duration` or `step`; odin-sim and the campaign files report it with the same words.
// `!(x <= bound)` on purpose: NaN fails the check too.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn step_count(duration: f64, step: f64) -> std::result::Result<usize, (&'static str, String)> {
    if !(step.is_finite() && step > 0.0) {
        return Err(("step", format!("{} is not a positive step", Num(step))));
    }
    if !(duration.is_finite() && duration > 0.0) {
        return Err(("duration", format!("{} is not a positive time", Num(duration))));
    }
    if duration < step {
        return Err((
            "duration",
            format!("{} s is shorter than one step ({} s)", Num(duration), Num(step)),
        ));
    }
    let ratio = duration / step;
    if !(ratio < MAX_SAMPLES as f64) {
        return Err(("duration", format!("{} s at {} s is {ratio:.3e} samples, more than the {MAX_SAMPLES} a run may keep in memory (about 0.5 GB)", Num(duration), Num(step))));
    }
    let n = ratio.round();
    if (ratio - n).abs() > 1e-9 * n {
        return Err((
            "duration",
            format!(
                "{} s is not a whole number of steps of {} s ({} steps): the run would end at {} s",
                Num(duration),
                Num(step),
                Num(ratio),
                Num(n * step)
            ),
        ));
    }
    Ok(n as usize)
}

/// A fault after the end of the run never happens: refused, with the campaign file's message.
pub fn check_fault_times(
    faults: &[Fault], duration: f64,
) -> std::result::Result<(), (&'static str, String)> {
    match faults.iter().find(|f| f.time > duration) {
        Some(f) => Err((
            "faults",
            format!("{} s is after the end of the run ({} s)", Num(f.time), Num(duration)),
        )),
        None => Ok(()),
    }
}

/// Where a run's samples go, one at a time as the run makes them: kept ([`Recording`], what
/// odin-sim writes as files), or folded into the metrics as they come
/// ([`run_record::MetricsAccumulator`], a campaign's run, whose memory then does not grow with
/// its duration).
pub trait Recorder {
    /// Called once before the first sample with the run's number of samples and whether it has
    /// readings (an observer stands between the sensors and the controller).
    fn reserve(&mut self, _samples: usize, _readings: bool) {}
    /// The next sample, and with an observer the sensors' pose reading at it.
    fn record(&mut self, sample: Sample, reading: Option<[f64; 6]>);
}

/// Every sample and every reading of a run, kept in memory.
#[derive(Default)]
pub struct Recording {
    pub samples: Vec<Sample>,
    pub readings: Vec<[f64; 6]>,
}

impl Recorder for Recording {
    fn reserve(&mut self, samples: usize, readings: bool) {
        self.samples.reserve_exact(samples);
        self.readings.reserve_exact(if readings { samples } else { 0 });
    }

    fn record(&mut self, sample: Sample, reading: Option<[f64; 6]>) {
        self.samples.push(sample);
        self.readings.extend(reading);
    }
}

impl Recorder for run_record::MetricsAccumulator {
    fn record(&mut self, sample: Sample, _reading: Option<[f64; 6]>) {
        self.push(&sample);
    }
}

/// Runs one case on a new instance of the controller and keeps every sample; `progress(k, n)`
/// is called every few hundred steps (k of n steps done) and once at the end with k = n. The
/// library draws nothing: `odin-sim` turns the calls into progress bars.
pub fn run(fmu: Arc<Fmu>, spec: &RunSpec, progress: impl FnMut(usize, usize)) -> Result<RunResult> {
    let started = Instant::now();
    let mut slave = Slave::instantiate(fmu, &spec.label)?;
    let mut recording = Recording::default();
    let log = run_on(&mut slave, spec, &mut recording, progress)?;
    Ok(RunResult {
        spec: spec.clone(),
        samples: recording.samples,
        readings: recording.readings,
        wall_time_s: started.elapsed().as_secs_f64(),
        log,
    })
}

/// Runs one case on `slave`, an instance of the controller FMU just instantiated or reset (the
/// parameters are set here as for a fresh instance), giving each sample to `recorder`; returns
/// the messages the FMU logged. `progress` as for [`run`].
pub fn run_on(
    slave: &mut Slave, spec: &RunSpec, recorder: &mut impl Recorder,
    mut progress: impl FnMut(usize, usize),
) -> Result<Vec<LogRecord>> {
    let ports = Ports::new(slave.fmu())?;
    let mut ctrl =
        Controller { slave, ports, path: ScenarioPath::default(), reference: spec.reference };
    let mut plant = RapierPlant::new(spec.plant.clone()).context("plant configuration")?;
    // Before anything is allocated: a run that cannot be done is an error, not an abort.
    let steps =
        step_count(spec.duration, spec.step).map_err(|(key, m)| anyhow::anyhow!("{key}: {m}"))?;
    check_fault_times(&spec.faults, spec.duration)
        .map_err(|(key, m)| anyhow::anyhow!("{key}: {m}"))?;
    let time = |k: usize| k as f64 * spec.step;
    let mut nav = initialize(&mut ctrl, spec, &plant)?;

    recorder.reserve(steps + 1, nav.is_some());
    let mut applied = ctrl.read()?; // Jacobi: the command exchanged after initialization.
    for k in 0..=steps {
        let t = time(k);
        let health = health_at(&spec.faults, t);
        let given = ctrl.set_inputs(t, controller_state(&plant, nav.as_ref()), &health)?;
        let command = match spec.coupling {
            Coupling::Sequential => ctrl.read()?,
            // The outputs read after the previous step (inputs set since are seen next step).
            Coupling::Jacobi => applied.clone(),
        };
        let reading = nav.as_ref().map(|_| plant.measured().0.into());
        recorder.record(sample(t, &plant, &given, &command, &health), reading);
        if k == steps {
            break;
        }
        plant.set_health(&health);
        plant.set_thrust_command(&Thrust::from(command.f_th));
        // A plant whose state left its physical bounds fails the run (it used to freeze and say OK).
        plant.try_step(spec.step).with_context(|| format!("plant step from t = {t} s"))?;
        if let Some(n) = &mut nav {
            // The thrust the plant was given over the step, with the health it applied.
            n.step(&plant, &command.f_th, &health.into());
        }
        ctrl.slave.do_step(t, spec.step)?;
        if spec.coupling == Coupling::Jacobi {
            applied = ctrl.read()?;
        }
        if k % 500 == 0 {
            progress(k, steps);
        }
    }
    progress(steps, steps);
    ctrl.slave.terminate()?;
    Ok(ctrl.slave.take_log())
}

/// Sets up the experiment, the run's parameters and the inputs at t = 0, and leaves
/// initialization; returns the observer's navigator, if the run has one.
fn initialize(
    ctrl: &mut Controller, spec: &RunSpec, plant: &RapierPlant,
) -> Result<Option<Navigator>> {
    let law = spec.law;
    ctrl.slave.setup_experiment(0.0, Some(spec.duration))?;
    ctrl.slave.enter_initialization_mode()?;
    let observer = navigate::observer_config(spec.observer, spec.step, &spec.plant);
    // The region the controller aims for; the run is scored against spec.kappa_r.
    ctrl.slave.set_real(
        &[ctrl.ports.kappa_r],
        &[navigate::controller_kappa(spec.kappa_r, observer.as_ref())],
    )?;
    if spec.allocator != Allocator::Pseudoinverse {
        // An Integer at the FMI boundary: the FMU's number of the allocator.
        let vr = ctrl.slave.fmu().description.scalar("allocator", VariableType::Integer)?;
        ctrl.slave.set_integer(&[vr], &[spec.allocator.index()])?;
    }
    if law != Law::Paper {
        // An Integer at the FMI boundary: the FMU's number of the law.
        let vr = ctrl.slave.fmu().description.scalar("law", VariableType::Integer)?;
        ctrl.slave.set_integer(&[vr], &[law.index()])?;
    }
    if let Some(f_max) = spec.controller_f_max {
        let vr = ctrl.slave.fmu().description.scalar("F_max", VariableType::Real)?;
        ctrl.slave.set_real(&[vr], &[f_max])?;
    }
    if spec.l_d_scale != 1.0 {
        let mut l_d = [0.0; 8];
        ctrl.slave.get_real(&ctrl.ports.l_d, &mut l_d)?;
        let scaled: Vec<f64> = l_d.iter().map(|l| l * spec.l_d_scale).collect();
        ctrl.slave.set_real(&ctrl.ports.l_d, &scaled)?;
    }
    if let Some(fraction) = spec.theta_hat_fraction {
        let theta = vehicle::OdinParams::paper().theta();
        let start: Vec<f64> = theta.iter().map(|t| t * fraction).collect();
        ctrl.slave.set_real(&ctrl.ports.theta_hat_start, &start)?;
    }
    for (name, values) in
        &navigate::controller_parameters(law, observer.as_ref(), &spec.controller_parameters)
    {
        let md = &ctrl.slave.fmu().description;
        let vrs = match values.len() {
            1 => md.scalar(name, VariableType::Real).map(|v| vec![v]),
            n => md.array(name, n, VariableType::Real),
        }
        .with_context(|| format!("controller parameter `{name}` ({} values)", values.len()))?;
        ctrl.slave
            .set_real(&vrs, values)
            .with_context(|| format!("controller parameter `{name}` = {values:?}"))?;
    }
    let reference = (spec.reference == ReferenceMode::BuiltIn) as i32;
    ctrl.slave.set_integer(&[ctrl.ports.reference], &[reference])?;
    let health0 = health_at(&spec.faults, 0.0);
    let nav = match observer {
        Some(config) => Some(Navigator::new(config, plant)?),
        None => None,
    };
    ctrl.set_inputs(0.0, controller_state(plant, nav.as_ref()), &health0)?;
    ctrl.slave.exit_initialization_mode()?;
    Ok(nav)
}
