//! The paper's closed loop stepped in process: plant-rapier's plant, the navigation observer
//! (sim's `Navigator`), region-control's controller, the scenario's path and fault schedule,
//! called in the order of odin-sim's master (`sim::master::run`, sequential coupling, the
//! reference as inputs). That loop drives the controller through the C ABI of its FMU, so it
//! cannot be called here; [`Run`] is its step written against the libraries, and each call below
//! is the one the controller FMU makes for the master's (its `ControllerModel`), so that the
//! outputs are odin-sim's bit for bit. What the master decides besides (the scenario's plant,
//! the observer's configuration, the region margin, the sea tuning) is sim's own code, called.

use crate::scenarios::Scenario;
use navigation::{ObserverConfig, ObserverKind};
use plant_rapier::RapierPlant;
use region_control::allocation::F_MAX_DEFAULT;
use region_control::controller::{Controller, Inputs, ReferenceSource};
use region_control::law::{default_theta_hat_start, Gains};
use region_control::{Reference, ScenarioPath};
use scenario::cases::{health_at, STEP};
use scenario::{Allocator, Fault, Law};
use sim::master::RunSpec;
use sim::navigate::{self, Navigator};
use vehicle::{Odin, Thrust, Vec6};

/// What a run is: odin-sim's settings that the FMU exposes, on top of a scenario (scenarios/
/// and docs/scenario.md), as odin-sim's flags apply on top of its `--scenario` file.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// κ_r the run is scored with (odin-sim's `kappa_region`, or `kappa_conventional` for
    /// tracking); the controller is given it less the wave filter's margin in a sea.
    pub kappa_r: f64,
    pub law: Law,
    pub allocator: Allocator,
    /// Thrusters that fail completely, each at its time (odin-sim's `--fault N@T`).
    pub faults: Vec<Fault>,
    /// The plant, sensors and sea, and the scenario's controller settings.
    pub scenario: Scenario,
    /// What stands between the sensors and the controller (odin-sim's `--observer`).
    pub observer: ObserverKind,
}

/// The run odin-sim makes of the settings' scenario with the settings as its flags (`--law`,
/// `--allocator`, `--observer`, `--kappa-r`) and their faults.
fn run_spec(settings: &Settings) -> Result<RunSpec, String> {
    let mut file = settings.scenario.file()?;
    file.law = settings.law;
    file.allocator = settings.allocator;
    file.observer = settings.observer;
    file.kappa_region = settings.kappa_r;
    let scenario = settings.scenario.index();
    let mut runs = file.runs().map_err(|e| format!("scenario {scenario}: {e:#}"))?;
    // The first run is case 1 under region control: κ_r as given, no fault.
    Ok(RunSpec { faults: settings.faults.clone(), ..runs.swap_remove(0) })
}

/// The loop at one sample time t_k = k·h: the plant's state, what the controller was given and
/// what it commands, as odin-sim records the sample of t_k.
#[derive(Clone, Debug)]
pub struct Run {
    plant: RapierPlant,
    /// The observer, when there is one: the controller is given its estimate.
    nav: Option<Navigator>,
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
/// Sets one of the controller FMU's Real parameters by its name in that FMU's model
/// description, as the master sets a scenario's `[controller]` table and the sea tuning: the
/// names those use. Another name is refused, naming it.
fn set_parameter(gains: &mut Gains, name: &str, values: &[f64]) -> Result<(), String> {
    use std::slice::from_mut;
    let target: &mut [f64] = match name {
        "fade_band" => from_mut(&mut gains.robust.fade_band),
        "K_v" => gains.k_v.as_mut_slice(),
        "disturbance_gain" => gains.robust.disturbance_gain.as_mut_slice(),
        "K_p" => from_mut(&mut gains.k_p),
        "alpha" => from_mut(&mut gains.alpha),
        "L_d" => gains.l_d.as_mut_slice(),
        _ => return Err(format!("controller parameter `{name}`: not one the closed-loop FMU sets (fade_band, K_v, disturbance_gain, K_p, alpha, L_d)")),
    };
    if target.len() != values.len() {
        return Err(format!(
            "controller parameter `{name}`: {} values, it has {}",
            values.len(),
            target.len()
        ));
    }
    target.copy_from_slice(values);
    Ok(())
}

/// The controller of the controller FMU's defaults with the parameters the master sets for
/// `spec` (its `initialize`: the region the controller aims for, L_d scaled, the sea tuning and
/// the scenario's own, the allocator and its F_max), built as that FMU's `build_controller` does.
fn controller(spec: &RunSpec, observer: Option<&ObserverConfig>) -> Result<Controller, String> {
    let kappa_r = navigate::controller_kappa(spec.kappa_r, observer);
    let mut gains = Gains { kappa_r, law: spec.law, ..Gains::default() };
    if spec.l_d_scale != 1.0 {
        gains.l_d *= spec.l_d_scale;
    }
    for (name, values) in
        navigate::controller_parameters(spec.law, observer, &spec.controller_parameters)
    {
        set_parameter(&mut gains, &name, &values)?;
    }
    gains.validate()?;
    let theta_hat = default_theta_hat_start();
    gains.validate_law(&theta_hat)?;
    let f_max = spec.controller_f_max.unwrap_or(F_MAX_DEFAULT);
    Controller::new(gains, theta_hat, ReferenceSource::Inputs, Odin::default().config)
        .with_allocator(spec.allocator, f_max)
}

impl Run {
    /// The communication step (s): odin-sim's default.
    pub const STEP: f64 = STEP;

    /// The loop at t = 0, after the controller's initialization.
    pub fn start(settings: &Settings) -> Result<Run, String> {
        let spec = run_spec(settings)?;
        if spec.step != Self::STEP {
            return Err(format!(
                "scenario {}: step {} s is not the FMU's {} s",
                settings.scenario.index(),
                spec.step,
                Self::STEP
            ));
        }
        let plant = RapierPlant::new(spec.plant.clone()).map_err(|e| format!("plant: {e}"))?;
        let observer = navigate::observer_config(spec.observer, spec.step, &spec.plant);
        let controller = controller(&spec, observer.as_ref())?;
        let nav = match observer {
            Some(config) => Some(Navigator::new(config, &plant).map_err(|e| format!("{e:#}"))?),
            None => None,
        };
        let mut run = Run {
            plant,
            nav,
            controller,
            path: ScenarioPath::default(),
            faults: spec.faults,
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

    /// What the controller acts on: the observer's estimate when there is one, else what the
    /// sensors report (the true state when the plant has no sensors), as the master's
    /// `controller_state`.
    fn state(&self) -> (Vec6, Vec6) {
        match &self.nav {
            Some(n) => {
                let e = n.estimate();
                (e.eta.into(), e.nu.into())
            }
            None => self.plant.measured(),
        }
    }

    /// The controller's inputs at t: the pose and velocity it acts on, the path, the health.
    fn inputs_at(&self, t: f64) -> Inputs {
        let (eta, nu) = self.state();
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
        let [h, v] = run_record::thruster_group_norms(&forces);
        self.sums = [self.sums[0] + h, self.sums[1] + v];
        Ok(())
    }

    /// One communication step from t_k to t_{k+1}: the plant with the command and the health of
    /// t_k, the observer on the readings at its end, the controller's θ̂ over the step, then the
    /// sample of t_{k+1}.
    pub fn step(&mut self) -> Result<(), String> {
        let (t, h) = (self.time(), Self::STEP);
        self.plant.set_health(&self.inputs.health);
        self.plant.set_thrust_command(&Thrust::from(self.f_th));
        self.plant.try_step(h).map_err(|e| format!("plant step from t = {t} s: {e}"))?;
        if let Some(n) = &mut self.nav {
            n.step(&self.plant, &self.f_th, &self.inputs.health.into());
        }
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

    /// The pose the controller was given: the observer's estimate, or the sensors' reading.
    pub fn eta_given(&self) -> Vec6 {
        self.inputs.eta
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
            scenario: Scenario::Default,
            observer: ObserverKind::None,
        }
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

    fn harbour(law: Law, observer: ObserverKind) -> Settings {
        Settings { law, observer, scenario: Scenario::Harbour, ..paper(vec![]) }
    }

    #[test]
    fn the_wave_filter_in_the_harbour_gives_law_1_its_sea_tuning_and_a_smaller_region() {
        let run = Run::start(&harbour(Law::Robust, ObserverKind::WaveFilter)).unwrap();
        let g = &run.controller.gains;
        // docs/navigation.md's "Law 1 in a sea": a 10 cm fade, K_v 200 on the translations, ŵ at 150.
        assert_eq!((g.robust.fade_band, g.k_v[0], g.k_v[5]), (0.1, 200.0, 1.1));
        assert_eq!(g.robust.disturbance_gain.as_slice(), [150.0; 3]);
        // The margin: a 0.3 m sea moves ODIN by centimetres at the path's depth.
        assert!(g.kappa_r < 0.25 && g.kappa_r > 0.1, "{}", g.kappa_r);
        // The paper's law keeps its gains; calm water (no wave model) keeps the region.
        let paper_law = Run::start(&harbour(Law::Paper, ObserverKind::WaveFilter)).unwrap();
        assert_eq!(paper_law.controller.gains.k_v, Gains::default().k_v);
        let calm = Settings {
            scenario: Scenario::Default,
            ..harbour(Law::Robust, ObserverKind::WaveFilter)
        };
        assert_eq!(Run::start(&calm).unwrap().controller.gains.kappa_r, 0.25);
    }

    #[test]
    fn the_controller_is_given_the_readings_or_the_estimate() {
        let mut raw = Run::start(&harbour(Law::Robust, ObserverKind::None)).unwrap();
        let mut filtered = Run::start(&harbour(Law::Robust, ObserverKind::WaveFilter)).unwrap();
        for _ in 0..200 {
            raw.step().unwrap();
            filtered.step().unwrap();
        }
        // Without an observer, the noisy sensors' reading, not the truth.
        assert_eq!(raw.eta_given(), raw.plant.measured().0);
        assert!(raw.eta_given() != raw.eta());
        // With one, its estimate: neither the reading nor the truth. Two seconds in, the filter
        // is still settling on its first fixes (0.28 m from the truth when this was written).
        let e = filtered.eta_given();
        assert!(e != filtered.plant.measured().0 && e != filtered.eta());
        assert!((e - filtered.eta()).fixed_rows::<3>(0).norm() < 0.5, "{e} vs {}", filtered.eta());
        let mut copy = filtered.clone();
        for _ in 0..50 {
            filtered.step().unwrap();
            copy.step().unwrap();
        }
        assert_eq!((filtered.eta(), filtered.eta_given()), (copy.eta(), copy.eta_given()));
    }

    #[test]
    fn the_harbour_has_its_sea_and_the_flags_apply_on_top() {
        let settings = Settings {
            kappa_r: 0.3,
            allocator: Allocator::Minimax,
            faults: vec![Fault::new(2, 10.0).unwrap()],
            ..harbour(Law::Robust, ObserverKind::Kf)
        };
        let spec = run_spec(&settings).unwrap();
        let p = &spec.plant;
        assert!(p.waves.is_some() && p.sensors.is_some() && p.seabed.is_some());
        assert!(p.current_process.is_some() && p.obstacles.len() == 1);
        assert_eq!(
            (spec.kappa_r, spec.law, spec.allocator),
            (0.3, Law::Robust, Allocator::Minimax)
        );
        assert_eq!((spec.observer, &spec.faults), (ObserverKind::Kf, &settings.faults));
        let calm = run_spec(&Settings { scenario: Scenario::Default, ..settings }).unwrap().plant;
        assert!(calm.waves.is_none() && calm.sensors.is_none() && calm.seabed.is_none());
    }

    #[test]
    fn controller_parameters_are_set_by_their_fmu_names() {
        let mut g = Gains::default();
        set_parameter(&mut g, "K_v", &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
        set_parameter(&mut g, "fade_band", &[0.3]).unwrap();
        assert_eq!((g.k_v[0], g.k_v[5], g.robust.fade_band), (1.0, 6.0, 0.3));
        let e = set_parameter(&mut g, "K_v", &[1.0]).unwrap_err();
        assert!(e.contains("`K_v`") && e.contains("1 values"), "{e}");
        assert!(set_parameter(&mut g, "nonsense", &[1.0]).unwrap_err().contains("`nonsense`"));
    }

    #[test]
    fn a_setting_the_controller_refuses_is_an_error_naming_it() {
        let e = Run::start(&Settings { kappa_r: -1.0, ..paper(vec![]) }).unwrap_err();
        assert!(e.contains("kappa_r"), "{e}");
    }
}
