//! The paper's closed loop stepped in process: plant-rapier's plant, region-control's controller,
//! the scenario's path and fault schedule, called in the order of odin-sim's master
//! (`sim::master::run`, sequential coupling, the reference as inputs, ideal sensors, no
//! observer). That loop drives the controller through the C ABI of its FMU, so it cannot be
//! called here; [`Run`] is its step written against the libraries, and each call below is the
//! one the controller FMU makes for the master's (its `ControllerModel`), so that the outputs are
//! odin-sim's bit for bit.

use plant_rapier::{PlantConfig, RapierPlant};
use region_control::allocation::F_MAX_DEFAULT;
use region_control::controller::{Controller, Inputs, ReferenceSource};
use region_control::law::{default_theta_hat_start, Gains};
use region_control::{Reference, ScenarioPath};
use scenario::cases::{health_at, ETA0, STEP};
use scenario::{Allocator, Fault, Law};
use vehicle::{Odin, Thrust, Vec6};

/// What a run is: odin-sim's settings that the FMU exposes; everything else is odin-sim's
/// default scenario (scenarios/ and docs/scenario.md: calm water, ideal sensors, the plant's
/// defaults, η(0) on the path).
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// κ_r of the controller (odin-sim's `kappa_region`, or `kappa_conventional` for tracking).
    pub kappa_r: f64,
    pub law: Law,
    pub allocator: Allocator,
    /// Thrusters that fail completely, each at its time (odin-sim's `--fault N@T`).
    pub faults: Vec<Fault>,
}

/// The loop at one sample time t_k = k·h: the plant's state, what the controller was given and
/// what it commands, as odin-sim records the sample of t_k.
#[derive(Clone, Debug)]
pub struct Run {
    plant: RapierPlant,
    controller: Controller,
    path: ScenarioPath,
    faults: Vec<Fault>,
    /// Samples taken after the first: the time is k·h, as the master computes it.
    k: usize,
    /// The controller FMU's own clock: the start time, then t + h after each doStep(t, h) (not
    /// always k·h in the last bit), the time its outputs are evaluated at.
    controller_time: f64,
    /// The controller's inputs at t_k (held over the step that starts there).
    inputs: Inputs,
    /// The command at t_k.
    f_th: [f64; 8],
    inside: bool,
    /// Running Σ‖F_horizontal‖₂ and Σ‖F_vertical‖₂ over the samples so far.
    sums: [f64; 2],
}

/// Table 1's per-sample figures: ‖(F_1..F_4)‖₂ and ‖(F_5..F_8)‖₂, as run_record's metrics
/// compute them (their sums times h are the horizontal and vertical total inputs).
fn group_norms(f: &[f64; 8]) -> [f64; 2] {
    let norm = |g: &[f64]| g.iter().map(|x| x * x).sum::<f64>().sqrt();
    [norm(&f[..4]), norm(&f[4..])]
}

/// The controller of the controller FMU's defaults with `settings` (its `build_controller` with
/// every other parameter at its start value).
fn controller(settings: &Settings) -> Result<Controller, String> {
    let gains = Gains { kappa_r: settings.kappa_r, law: settings.law, ..Gains::default() };
    gains.validate()?;
    let theta_hat = default_theta_hat_start();
    gains.validate_law(&theta_hat)?;
    Controller::new(gains, theta_hat, ReferenceSource::Inputs, Odin::default().config)
        .with_allocator(settings.allocator, F_MAX_DEFAULT)
}

impl Run {
    /// The communication step (s): odin-sim's default.
    pub const STEP: f64 = STEP;

    /// The loop at t = 0, after the controller's initialization.
    pub fn start(settings: &Settings) -> Result<Run, String> {
        let config = PlantConfig { eta0: ETA0.into(), ..PlantConfig::default() };
        let plant = RapierPlant::new(config).map_err(|e| format!("plant: {e}"))?;
        let mut run = Run {
            plant,
            controller: controller(settings)?,
            path: ScenarioPath::default(),
            faults: settings.faults.clone(),
            k: 0,
            controller_time: 0.0,
            inputs: Inputs::default(),
            f_th: [0.0; 8],
            inside: false,
            sums: [-0.0; 2],
        };
        run.inputs = run.inputs_at(0.0);
        // The controller FMU evaluates its outputs once when initialization ends, on the inputs
        // the master set in initialization mode (those of t = 0), before the first sample reads
        // them again.
        let _ = run.controller.outputs(0.0, &run.inputs);
        run.sample()?;
        Ok(run)
    }

    pub fn time(&self) -> f64 {
        self.k as f64 * Self::STEP
    }

    /// The controller's inputs at t: the plant's pose and velocity, the path, the health.
    fn inputs_at(&self, t: f64) -> Inputs {
        let (eta, nu) = self.plant.measured();
        let (eta_d, eta_d_dot, eta_d_ddot) = self.path.at(t);
        let reference = Reference { eta_d, eta_d_dot, eta_d_ddot, ..Reference::default() };
        Inputs { eta, nu, reference, health: health_at(&self.faults, t) }
    }

    /// The master's sample of t_k: the inputs set, the command read, Table 1's sums updated.
    fn sample(&mut self) -> Result<(), String> {
        let t = self.time();
        self.inputs = self.inputs_at(t);
        let out = self.controller.outputs(self.controller_time, &self.inputs);
        let forces: [f64; 8] = out.allocation.forces.into();
        if forces.iter().chain(out.law.tau.iter()).any(|v| !v.is_finite()) {
            return Err(format!("the controller's command is not finite at t = {t} s"));
        }
        self.f_th = forces;
        self.inside = out.law.region.inside();
        let [h, v] = group_norms(&forces);
        self.sums = [self.sums[0] + h, self.sums[1] + v];
        Ok(())
    }

    /// One communication step from t_k to t_{k+1}: the plant with the command and the health of
    /// t_k, the controller's θ̂ over the step, then the sample of t_{k+1}.
    pub fn step(&mut self) -> Result<(), String> {
        let (t, h) = (self.time(), Self::STEP);
        self.plant.set_health(&self.inputs.health);
        self.plant.set_thrust_command(&Thrust::from(self.f_th));
        self.plant.try_step(h).map_err(|e| format!("plant step from t = {t} s: {e}"))?;
        self.controller.advance(t, h, &self.inputs)?;
        if self.controller.theta_hat.iter().any(|v| !v.is_finite()) {
            return Err(format!("theta_hat diverged in the step from t = {t} s"));
        }
        self.k += 1;
        self.controller_time = t + h;
        self.sample()
    }

    /// The true pose and body velocity.
    pub fn eta(&self) -> Vec6 {
        self.plant.eta()
    }

    pub fn nu(&self) -> Vec6 {
        self.plant.nu()
    }

    /// The region's reference point and its derivatives the controller was given.
    pub fn reference(&self) -> &Reference {
        &self.inputs.reference
    }

    pub fn f_th(&self) -> &[f64; 8] {
        &self.f_th
    }

    pub fn health(&self) -> &Thrust {
        &self.inputs.health
    }

    /// Whether the controller judged the vehicle inside its region (f ≤ 0).
    pub fn inside(&self) -> bool {
        self.inside
    }

    /// Table 1's total input up to t_k (N·s): h Σ (‖F_horizontal‖₂ + ‖F_vertical‖₂) over the
    /// samples t_0..t_k, both ends included; at the run's end, summary.json's `total_input_Ns`.
    pub fn total_input(&self) -> f64 {
        (self.sums[0] + self.sums[1]) * Self::STEP
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper(faults: Vec<Fault>) -> Settings {
        Settings {
            kappa_r: scenario::cases::KAPPA_REGION,
            law: Law::Paper,
            allocator: Allocator::Pseudoinverse,
            faults,
        }
    }

    #[test]
    fn group_norms_are_the_two_groups_euclidean_norms() {
        let [h, v] = group_norms(&[3.0, 0.0, -4.0, 0.0, 1.0, 2.0, 2.0, -4.0]);
        assert_eq!((h, v), (5.0, 5.0));
    }

    #[test]
    fn a_failed_thruster_gets_no_command_from_its_fault_on() {
        let mut run = Run::start(&paper(vec![Fault::new(1, 0.05).unwrap()])).unwrap();
        let first = run.f_th()[0];
        assert!(first != 0.0, "healthy at t = 0: {first}");
        for _ in 0..5 {
            run.step().unwrap();
        }
        assert!((run.time() - 0.05).abs() < 1e-12);
        assert_eq!((run.f_th()[0], run.health()[0], run.health()[1]), (0.0, 0.0, 1.0));
    }

    #[test]
    fn the_total_input_adds_each_samples_norms_times_the_step() {
        let mut run = Run::start(&paper(vec![])).unwrap();
        let mut by_hand = 0.0;
        for k in 0..20 {
            let f = run.f_th();
            let h = (f[..4].iter().map(|x| x * x).sum::<f64>()).sqrt();
            let v = (f[4..].iter().map(|x| x * x).sum::<f64>()).sqrt();
            by_hand += (h + v) * Run::STEP;
            assert!((run.total_input() - by_hand).abs() <= 1e-12 * by_hand, "sample {k}");
            run.step().unwrap();
        }
        // The path starts where the vehicle is (docs/scenario.md): the reference of t = 0.2 s.
        let (eta_d, ..) = ScenarioPath::default().at(0.2);
        assert_eq!(run.reference().eta_d, eta_d);
    }

    #[test]
    fn a_clone_goes_on_as_the_original() {
        // What fmi2GetFMUstate / fmi2SetFMUstate rely on: the plant's clone is a new rapier world.
        let mut run = Run::start(&paper(vec![Fault::new(3, 1.5).unwrap()])).unwrap();
        for _ in 0..100 {
            run.step().unwrap();
        }
        let mut copy = run.clone();
        for _ in 0..100 {
            run.step().unwrap();
            copy.step().unwrap();
        }
        assert_eq!((run.eta(), run.nu(), run.f_th()), (copy.eta(), copy.nu(), copy.f_th()));
        assert_eq!(run.total_input(), copy.total_input());
    }

    #[test]
    fn a_setting_the_controller_refuses_is_an_error_naming_it() {
        let e = Run::start(&Settings { kappa_r: -1.0, ..paper(vec![]) }).unwrap_err();
        assert!(e.contains("kappa_r"), "{e}");
    }
}
