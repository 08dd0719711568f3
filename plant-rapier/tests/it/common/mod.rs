//! Open-loop runs of the rapier plant next to `vehicle::Rk4Integrator`, fed the same held thrust.
//! The RK4 side applies saturation and health itself, written out here, so that nothing of the
//! plant's thruster model is shared with its check.

#![allow(dead_code)]

use plant_rapier::{PlantConfig, RapierPlant, Thrust, Vec3, Vec6};
use rapier3d_f64::prelude::IntegrationParameters;
use std::f64::consts::PI;
use vehicle::{Odin, Rk4Integrator, State};

/// Communication step of the co-simulation (s).
pub const COMM_STEP: f64 = 0.01;
/// RK4 sub-steps per communication step: 1 ms, far finer than the plant's error.
pub const RK4_SUBSTEPS: usize = 10;

/// Commanded thrust and health at time t.
pub type Profile = fn(f64) -> (Thrust, Thrust);

pub fn healthy() -> Thrust {
    Thrust::repeat(1.0)
}

/// Enough vertical thrust to hold the 2 N heavy vehicle up, plus a slow turn.
pub fn constant(_t: f64) -> (Thrust, Thrust) {
    (Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]), healthy())
}

/// Piecewise constant, changing every 10 s, with signs flipping.
pub fn steps(t: f64) -> (Thrust, Thrust) {
    let k = (t / 10.0).floor() as i32;
    let s = if k % 2 == 0 { 1.0 } else { -1.0 };
    let a = 1.0 + 0.5 * k as f64;
    (Thrust::from([a * s, 2.0, -a, 1.0 * s, 0.5 + s, 1.0, -0.5 * s, a * 0.5]), healthy())
}

/// Like the controller's output on the scenario path: sinusoids of a few newtons with the
/// path's 100 s period, and thrusters 1 and 5 failing at 30 s.
pub fn controller_like(t: f64) -> (Thrust, Thrust) {
    let w = 2.0 * PI / 100.0;
    let mut f = Thrust::zeros();
    for i in 0..8 {
        let phase = i as f64 * PI / 4.0;
        let amp = if i < 4 { 3.0 } else { 1.5 };
        f[i] = amp * (w * t + phase).sin() + if i >= 4 { 0.5 } else { 0.0 };
    }
    let mut h = healthy();
    if t >= 30.0 {
        h[0] = 0.0;
        h[4] = 0.0;
    }
    (f, h)
}

/// Large and yawing: ψ passes ±π several times, exercising the unwrapping and the frames.
pub fn spin(_t: f64) -> (Thrust, Thrust) {
    (Thrust::from([40.0, -40.0, 40.0, -40.0, 5.0, 0.0, -3.0, 2.0]), healthy())
}

/// What the RK4 side gets as τ: saturation and health written out independently.
pub fn delivered_by_hand(f: &Thrust, h: &Thrust, f_max: f64) -> Thrust {
    Thrust::from_fn(|i, _| f[i].max(-f_max).min(f_max) * h[i])
}

#[derive(Debug, Clone, Copy, Default)]
pub struct Agreement {
    /// max over time of ‖p_rapier − p_rk4‖ (m).
    pub max_position: f64,
    /// max over time and over φ, θ, ψ of |angle difference| (rad).
    pub max_attitude: f64,
    /// max over time of ‖ν_rapier − ν_rk4‖.
    pub max_velocity: f64,
}

/// Runs both for `duration` s from `config`'s initial state and returns the largest differences.
pub fn compare(
    config: PlantConfig, profile: Profile, duration: f64,
) -> (Agreement, RapierPlant, State) {
    compare_tuned(config, profile, duration, |_| {})
}

/// [`compare`] with the plant changed by `tune` before the first step (rapier's integration
/// parameters, for the settings the bench `settings` and `agreement.rs` measure).
pub fn compare_tuned(
    config: PlantConfig, profile: Profile, duration: f64, tune: impl Fn(&mut RapierPlant),
) -> (Agreement, RapierPlant, State) {
    let mut plant = RapierPlant::new(config.clone()).expect("valid config");
    tune(&mut plant);
    let mut rk = Rk4Integrator::new(Odin::new(config.params));
    rk.current_ned = config.current_ned;
    let mut s = State { eta: config.eta0, nu: config.nu0 };
    let e = rk.model.config;
    let mut a = Agreement::default();
    let n = (duration / COMM_STEP).round() as usize;
    for k in 0..n {
        let t = k as f64 * COMM_STEP;
        let (f, h) = profile(t);
        plant.set_thrust_command(&f);
        plant.set_health(&h);
        plant.step(COMM_STEP);
        let tau = e * delivered_by_hand(&f, &h, config.f_max);
        for _ in 0..RK4_SUBSTEPS {
            s = rk.step(&s, &tau, COMM_STEP / RK4_SUBSTEPS as f64);
        }
        let d = plant.eta() - s.eta;
        a.max_position = a.max_position.max(d.fixed_rows::<3>(0).norm());
        for i in 3..6 {
            a.max_attitude = a.max_attitude.max(d[i].abs());
        }
        a.max_velocity = a.max_velocity.max((plant.nu() - s.nu).norm());
    }
    (a, plant, s)
}

pub fn config_with_substep(max_substep: f64) -> PlantConfig {
    PlantConfig { max_substep, ..PlantConfig::default() }
}

pub fn current() -> Vec3 {
    Vec3::new(0.1, -0.05, 0.02)
}

pub fn moving_start() -> Vec6 {
    Vec6::new(0.2, -0.1, 0.05, 0.1, -0.05, 0.2)
}

/// One choice of rapier's settings for the plant: the sub-step, and what `tune` changes in
/// rapier's integration parameters (docs/performance.md, "Rapier settings").
#[derive(Clone, Copy)]
pub struct RapierSetting {
    pub name: &'static str,
    pub max_substep: f64,
    pub tune: fn(&mut IntegrationParameters),
}

impl RapierSetting {
    pub fn config(&self, base: &PlantConfig) -> PlantConfig {
        PlantConfig { max_substep: self.max_substep, ..base.clone() }
    }

    /// Applies `tune` to a plant built from [`Self::config`].
    pub fn apply(&self, plant: &mut RapierPlant) {
        (self.tune)(plant.integration_parameters_mut());
    }
}

/// rapier's defaults but for the least it allows of each iteration count: one solver iteration
/// (rapier's TGS sub-steps: each integrates the body once, so 0 would divide the step by 0), no
/// internal PGS or stabilization iteration, and CCD off.
pub fn least_iterations(p: &mut IntegrationParameters) {
    p.num_solver_iterations = 1;
    p.num_internal_pgs_iterations = 0;
    p.num_internal_stabilization_iterations = 0;
    p.max_ccd_substeps = 0;
}

/// The settings the bench `settings` times and checks against RK4, the default first.
pub fn rapier_settings() -> Vec<RapierSetting> {
    let d = plant_rapier::DEFAULT_MAX_SUBSTEP;
    let s = |name, max_substep, tune| RapierSetting { name, max_substep, tune };
    vec![
        s("default", d, |_| {}),
        s("max_substep 0.005", 0.005, |_| {}),
        s("max_substep 0.01", 0.01, |_| {}),
        s("2 solver iterations", d, |p| p.num_solver_iterations = 2),
        s("1 solver iteration", d, |p| p.num_solver_iterations = 1),
        s("no internal PGS iteration", d, |p| p.num_internal_pgs_iterations = 0),
        s("no stabilization iteration", d, |p| p.num_internal_stabilization_iterations = 0),
        s("CCD off (max_ccd_substeps 0)", d, |p| p.max_ccd_substeps = 0),
        s("no PGS, no stabilization, CCD off", d, |p| {
            p.num_internal_pgs_iterations = 0;
            p.num_internal_stabilization_iterations = 0;
            p.max_ccd_substeps = 0;
        }),
        s("least iterations", d, least_iterations),
        s("least iterations, max_substep 0.005", 0.005, least_iterations),
        s("least iterations, max_substep 0.01", 0.01, least_iterations),
    ]
}

/// The six open-loop profiles of `agreement.rs` (the varying current and the waves have their
/// own reference runs there), each with its starting configuration.
pub fn agreement_profiles() -> [(&'static str, PlantConfig, Profile); 6] {
    let d = PlantConfig::default();
    [
        ("constant", d.clone(), constant),
        ("steps", d.clone(), steps),
        ("controller-like + fault", d.clone(), controller_like),
        ("moving start", PlantConfig { nu0: moving_start(), ..d.clone() }, steps),
        ("spin", d.clone(), spin),
        ("current", PlantConfig { current_ned: current(), ..d }, constant),
    ]
}
