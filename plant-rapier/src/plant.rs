//! ODIN as one rapier3d-f64 dynamic body, with Fossen's hydrodynamics as external forces.
//!
//! What rapier integrates is a rigid body of mass m + X_u̇ whose centre of mass is the
//! composite of the dry mass at r_G and the sphere's added mass as a point mass at the origin;
//! docs/plant.md shows that this body has exactly Fossen's M (and therefore his C(ν)). Gravity is
//! off; weight, buoyancy, damping and thrust are summed into one world-frame force at the centre
//! of mass and one torque, set afresh every rapier step.

use crate::config::{PlantConfig, PlantError};
use crate::frames::{euler_continuous, nu_from_rapier, quaternion_from_euler, rapier_from_nu};
use crate::ocean::CurrentProcess;
use crate::sensors::{specific_force, truth, unaccelerated_specific_force, Sensors};
use crate::terrain;
use crate::thrusters::ThrusterBank;
use crate::waves::Waves;
use nalgebra::UnitQuaternion;
use rapier3d_f64::math::{Pose, Vector};
use rapier3d_f64::prelude::{
    CoefficientCombineRule, ColliderBuilder, ColliderHandle, IntegrationParameters, MassProperties,
    PhysicsWorld, RigidBodyBuilder, RigidBodyHandle, SharedShape,
};
use vehicle::{Mat3, Odin, Thrust, Vec3, Vec6};

/// Refuse steps that would need more rapier steps than this (a caller's unit mistake, e.g. ms
/// passed as s, rather than a simulation anyone wants): 1e5 sub-steps block a call for about
/// 0.2 s (release), and with the default sub-step of 2.5 ms allow steps up to 250 s.
pub const MAX_SUBSTEPS_PER_CALL: f64 = 1.0e5;

pub use crate::limits::{MAX_POSITION, MAX_RATE, MAX_SPEED};

const ETA_NAMES: [&str; 6] =
    ["eta[1] (x)", "eta[2] (y)", "eta[3] (z)", "eta[4] (phi)", "eta[5] (theta)", "eta[6] (psi)"];
const NU_NAMES: [&str; 6] =
    ["nu[1] (u)", "nu[2] (v)", "nu[3] (w)", "nu[4] (p)", "nu[5] (q)", "nu[6] (r)"];

pub struct RapierPlant {
    config: PlantConfig,
    odin: Odin,
    world: PhysicsWorld,
    body: RigidBodyHandle,
    /// The hull's collider, with a seabed or obstacles.
    hull: Option<ColliderHandle>,
    /// Where the fixed colliders are, with a seabed or obstacles: the hull's collider is switched
    /// off for a sub-step that starts farther than [`terrain::CONTACT_REACH`] from all of them.
    clearance: Option<terrain::Clearance>,
    /// Whether that switch is used (always but in the test that shows it changes nothing).
    cull_contacts: bool,
    /// Centre of mass of the rapier body in the body frame.
    r_c: Vec3,
    thrusters: ThrusterBank,
    current: Vec3,
    /// The varying part of the current, if the configuration has one.
    current_process: Option<CurrentProcess>,
    /// The normal force every fixed collider (the seabed and the obstacles) put on the hull over
    /// the last sub-step (N, earth frame; 0 without contact or without colliders).
    contact_force: Vec3,
    /// The sensors, if the configuration has them.
    sensors: Option<Sensors>,
    /// The wave field, if the configuration has one (its components, drawn once from the seed).
    waves: Option<Waves>,
    time: f64,
    /// Sub-steps taken since the start: with ideal sensors, every one is a new reading.
    substeps: u64,
    /// The true specific force at the body origin over the last sub-step (m/s², body frame,
    /// [`specific_force`]); before the first, the unaccelerated vehicle's −R(Θ₀)ᵀ gⁿ.
    specific_force: Vec3,
    /// η and ν at `time`; the Euler angles continued without jumps (θ may leave ±90°), see [`crate::frames::euler_continuous`].
    eta: Vec6,
    nu: Vec6,
}

mod loads;
mod world;
use world::{build_world, mass_properties};

impl RapierPlant {
    pub fn new(config: PlantConfig) -> Result<Self, PlantError> {
        config.validate()?;
        let (_, r_c, _) = mass_properties(&config);
        let (phi, theta, psi) = (config.eta0[3], config.eta0[4], config.eta0[5]);
        let q = quaternion_from_euler(phi, theta, psi);
        let r = *q.to_rotation_matrix().matrix();
        let (v_com, omega) = rapier_from_nu(&r, &r_c, &config.nu0);
        let translation = Vec3::new(config.eta0[0], config.eta0[1], config.eta0[2]);
        let pose = Pose::from_parts(translation.into(), q.into());
        let (world, body, hull) = build_world(&config, pose, v_com.into(), omega.into());
        let f0 = unaccelerated_specific_force(&config.eta0, config.params.gravity);
        Ok(Self {
            odin: Odin::new(config.params),
            world,
            body,
            hull,
            clearance: config.has_colliders().then(|| terrain::Clearance::new(&config)),
            cull_contacts: true,
            r_c,
            thrusters: ThrusterBank::with_dynamics(
                config.f_max,
                config.time_constant,
                config.thruster_dynamics,
            ),
            current: config.current_ned,
            current_process: config.current_process.map(CurrentProcess::new).transpose()?,
            contact_force: Vec3::zeros(),
            sensors: match config.sensors {
                Some(c) => Some(Sensors::new(c, &truth(&config.eta0, &config.nu0), &f0)?),
                None => None,
            },
            waves: config.waves.map(Waves::new).transpose()?,
            time: 0.0,
            substeps: 0,
            specific_force: f0.into(),
            eta: config.eta0,
            nu: config.nu0,
            config,
        })
    }

    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// Commanded forces (N), held until the next call. Non-finite entries are read as 0; use
    /// [`Self::try_set_thrust_command`] to have them refused instead.
    pub fn set_thrust_command(&mut self, f: &Thrust) {
        self.thrusters.set_command(f);
    }

    pub fn try_set_thrust_command(&mut self, f: &Thrust) -> Result<(), PlantError> {
        if f.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("thrust command"));
        }
        self.thrusters.set_command(f);
        Ok(())
    }

    /// Health of each thruster: 1 healthy, 0 failed, between them an efficiency. Values outside
    /// [0, 1] are clamped and NaN reads as failed; [`Self::try_set_health`] refuses them.
    pub fn set_health(&mut self, h: &Thrust) {
        self.thrusters.set_health(h);
    }

    pub fn try_set_health(&mut self, h: &Thrust) -> Result<(), PlantError> {
        for &x in h.iter() {
            if !(0.0..=1.0).contains(&x) {
                return Err(PlantError::OutOfRange {
                    what: "thruster health",
                    value: x,
                    expected: "in [0, 1]",
                });
            }
        }
        self.thrusters.set_health(h);
        Ok(())
    }

    /// Constant ocean current in the earth frame (m/s), from now on.
    pub fn try_set_current(&mut self, current_ned: &Vec3) -> Result<(), PlantError> {
        if current_ned.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("current"));
        }
        crate::ocean::check_current_speed("|current| (the current's speed)", current_ned.norm())?;
        self.current = *current_ned;
        Ok(())
    }

    pub fn current(&self) -> Vec3 {
        self.current
    }

    /// Advances by `dt` with the command held. A `dt` that is not finite and positive does
    /// nothing; [`Self::try_step`] says why.
    pub fn step(&mut self, dt: f64) {
        let _ = self.try_step(dt);
    }

    pub fn try_step(&mut self, dt: f64) -> Result<(), PlantError> {
        if !dt.is_finite() {
            return Err(PlantError::NotFinite("dt"));
        }
        // A step an ulp longer than a multiple of max_substep (libcosim's nanosecond clock gives
        // 0.010000000000000002) must not add a sub-step: relative slack of 1e-9.
        let ratio = dt / self.config.max_substep;
        let n = (ratio - 1e-9 * ratio.max(1.0)).ceil().max(1.0);
        if dt <= 0.0 || n > MAX_SUBSTEPS_PER_CALL {
            return Err(PlantError::OutOfRange {
                what: "dt",
                value: dt,
                expected: "> 0 and at most 1e5 sub-steps",
            });
        }
        let n = (n as usize).max(1);
        let h = dt / n as f64;
        self.world.integration_parameters.dt = h;
        let t0 = self.time;
        if let Some(w) = &mut self.waves {
            // The wave field is expanded afresh about each step's start (a step from a snapshot repeats bit for bit).
            w.start_step();
        }
        // A refused step changes nothing: what the sub-steps change is put back on an error.
        let start = self.step_start();
        if let Err(e) = self.substeps_from(t0, n, h) {
            self.restore(start);
            return Err(e);
        }
        self.time = t0 + dt;
        Ok(())
    }

    /// The n sub-steps of h of a step from t0, each checked ([`Self::substep`], [`Self::check_state`]).
    fn substeps_from(&mut self, t0: f64, n: usize, h: f64) -> Result<(), PlantError> {
        for k in 0..n {
            let start = self.sensors.is_some().then(|| (self.time, truth(&self.eta, &self.nu)));
            let before = (self.rotation_matrix(), self.nu);
            let sub_start = self.time;
            self.substep(h)?;
            self.time = t0 + (k + 1) as f64 * h;
            if let Some(p) = &mut self.current_process {
                p.advance_over(sub_start, self.time);
            }
            self.substeps += 1;
            self.specific_force = self.specific_force_since(&before, h);
            if let (Some(s), Some((t_start, start))) = (&mut self.sensors, start) {
                // Readings at their own instants inside the sub-step, from the state interpolated
                // between its start and end (the accelerometers from the sub-step's mean).
                s.update(t_start, &start, self.time, &truth(&self.eta, &self.nu));
                s.update_accelerometer(self.time, &self.specific_force.into());
            }
            self.check_state()?;
        }
        Ok(())
    }

    /// What a step changes, as it is now: rapier's pose and velocities, the thrusters, the
    /// varying current, the sensors, the contact force, the clock, η, ν and the specific force.
    /// The wave field needs nothing: it is expanded afresh at every step's start.
    fn step_start(&self) -> StepStart {
        let rb = &self.world.bodies[self.body];
        StepStart {
            body: (*rb.position(), rb.linvel(), rb.angvel()),
            thrusters: self.thrusters.clone(),
            current_process: self.current_process.clone(),
            sensors: self.sensors.clone(),
            contact_force: self.contact_force,
            time: self.time,
            substeps: self.substeps,
            specific_force: self.specific_force,
            eta: self.eta,
            nu: self.nu,
        }
    }

    /// Puts back what [`Self::step_start`] saved, in a fresh rapier world (as [`Clone`] builds
    /// one): rapier disables a body whose motion turned non-finite, and the pose and velocities
    /// are all the state a lone body has.
    fn restore(&mut self, s: StepStart) {
        let (pose, linvel, angvel) = s.body;
        (self.world, self.body, self.hull) = self.world_at(pose, linvel, angvel);
        self.thrusters = s.thrusters;
        self.current_process = s.current_process;
        self.sensors = s.sensors;
        self.contact_force = s.contact_force;
        self.time = s.time;
        self.substeps = s.substeps;
        self.specific_force = s.specific_force;
        self.eta = s.eta;
        self.nu = s.nu;
    }

    /// A fresh rapier world of this plant's configuration and integration parameters with the
    /// body at `pose` moving with `linvel`, `angvel`.
    fn world_at(
        &self, pose: Pose, linvel: Vector, angvel: Vector,
    ) -> (PhysicsWorld, RigidBodyHandle, Option<ColliderHandle>) {
        let (mut world, body, hull) = build_world(&self.config, pose, linvel, angvel);
        world.integration_parameters = self.world.integration_parameters;
        (world, body, hull)
    }

    /// The specific force over the sub-step of `h` just taken, which started with the rotation
    /// and velocity `before` ([`specific_force`]).
    fn specific_force_since(&self, before: &(Mat3, Vec6), h: f64) -> Vec3 {
        let linear = |nu: &Vec6| Vec3::new(nu[0], nu[1], nu[2]);
        let (r0, nu0) = before;
        specific_force(
            r0,
            &linear(nu0),
            &self.rotation_matrix(),
            &linear(&self.nu),
            h,
            self.config.params.gravity,
        )
        .into()
    }

    /// The state after a sub-step: finite and within [`MAX_POSITION`], [`MAX_SPEED`],
    /// [`MAX_RATE`]; else the error names the first variable outside and the time.
    // `!(x <= bound)` on purpose: NaN fails the check too.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    fn check_state(&self) -> Result<(), PlantError> {
        let bounds =
            [MAX_POSITION, MAX_POSITION, MAX_POSITION, MAX_POSITION, MAX_POSITION, MAX_POSITION];
        let limits = [MAX_SPEED, MAX_SPEED, MAX_SPEED, MAX_RATE, MAX_RATE, MAX_RATE];
        for (values, bounds, names) in
            [(&self.eta, bounds, ETA_NAMES), (&self.nu, limits, NU_NAMES)]
        {
            for i in 0..6 {
                let x = values[i];
                if !(x.abs() <= bounds[i]) {
                    return Err(PlantError::Diverged {
                        what: names[i],
                        value: x,
                        bound: bounds[i],
                        time: self.time,
                    });
                }
            }
        }
        Ok(())
    }

    /// One rapier step of h. The forces and torques are checked finite before rapier sees them,
    /// and rapier's verdict on the body after it: rapier disables a body whose motion turns
    /// non-finite and zeroes its velocity, which would freeze the plant under a step that says OK.
    fn substep(&mut self, h: f64) -> Result<(), PlantError> {
        let (force, torque) = self.loads(h)?;
        let rb = &mut self.world.bodies[self.body];
        rb.reset_forces(false);
        rb.reset_torques(false);
        rb.add_force(force.into(), true);
        rb.add_torque(torque.into(), true);
        let touching = self.switch_hull_collider();
        self.world.step();
        if !self.world.quarantine().is_empty() {
            return Err(self.failed(format!("rapier found the body's motion not finite under the force {:?} N and torque {:?} N m", force.as_slice(), torque.as_slice())));
        }
        if self.config.has_colliders() {
            self.contact_force = if touching { self.hull_contact_force(h) } else { Vec3::zeros() };
        }
        self.read_state();
        Ok(())
    }

    fn failed(&self, what: String) -> PlantError {
        PlantError::StepFailed { what, time: self.time }
    }

    /// Switches the hull's collider on for a sub-step that starts within [`terrain::CONTACT_REACH`]
    /// of a fixed collider and off otherwise, and says whether it is on. Rapier's narrow phase
    /// runs at the start of its step, on the pose the sub-step starts from, and makes contact
    /// points only within its prediction distance (2 mm, well inside the reach): so off, the
    /// hull has no contact to lose, and the sub-step computes the same numbers as with it on
    /// (the test `switching_the_hull_collider_off_far_from_everything_changes_no_bit` runs both),
    /// without rapier's collision pipeline on a pair that cannot touch.
    fn switch_hull_collider(&mut self) -> bool {
        let (Some(hull), Some(clearance)) = (self.hull, &self.clearance) else { return false };
        let near = !self.cull_contacts
            || !clearance.is_clear(
                &Vec3::new(self.eta[0], self.eta[1], self.eta[2]),
                self.config.params.radius,
                terrain::CONTACT_REACH,
            );
        // get_mut marks the collider modified (rapier then revisits it), so only on a change.
        if self.world.colliders.get(hull).is_some_and(|c| c.is_enabled() != near) {
            if let Some(c) = self.world.colliders.get_mut(hull) {
                c.set_enabled(near);
            }
        }
        near
    }

    /// Keeps the hull's collider on at every sub-step (the plant otherwise switches it off far
    /// from every fixed collider): for the test that shows the switch changes nothing.
    #[doc(hidden)]
    pub fn keep_hull_collider_on(&mut self) {
        self.cull_contacts = false;
    }

    /// rapier's integration parameters, for the bench and the test that measure what each of
    /// them buys (docs/performance.md, "Rapier settings"): not a supported setting, since the
    /// defaults are the paper's plant. `dt` is overwritten at every step (from `max_substep`);
    /// the rest is kept by [`Clone`] and by the fresh world after a refused step, but not by
    /// [`Self::from_snapshot`], which starts from the defaults like every new plant.
    #[doc(hidden)]
    pub fn integration_parameters_mut(&mut self) -> &mut IntegrationParameters {
        &mut self.world.integration_parameters
    }

    /// Whether the hull's collider is on now (None without a seabed or obstacles).
    #[doc(hidden)]
    pub fn hull_collider_on(&self) -> Option<bool> {
        self.hull.and_then(|h| self.world.colliders.get(h)).map(|c| c.is_enabled())
    }

    /// The normal force the colliders in contact with the hull put on it over the last
    /// sub-step of length h, summed over every contact: rapier's normal contact impulses
    /// divided by h (friction is not part of it).
    fn hull_contact_force(&self, h: f64) -> Vec3 {
        let mut impulse = Vec3::zeros();
        for &c in self.world.bodies[self.body].colliders() {
            for pair in self.world.narrow_phase.contact_pairs_with(c) {
                // The impulse pushes the two apart along the normal from collider1 to collider2.
                let j: Vec3 = pair.total_impulse().into();
                impulse += if pair.collider1 == c { -j } else { j };
            }
        }
        impulse / h
    }

    /// What the sensors report (η_m, ν_m): the held noisy readings with sensors, the true state
    /// without.
    pub fn measured(&self) -> (Vec6, Vec6) {
        self.sensors.as_ref().map_or((self.eta, self.nu), Sensors::measured)
    }

    /// How many readings each sensor group (in the order of [`crate::sensors::GROUPS`]) has
    /// delivered, the one at t = 0 included: a count that has not moved since the last look means
    /// the held reading is the same one. Without sensors the measured state is the true one,
    /// new after every rapier sub-step: every group then counts 1 + the sub-steps taken.
    pub fn sensor_counts(&self) -> [u64; 5] {
        self.sensors.as_ref().map_or([self.substeps + 1; 5], Sensors::counts)
    }

    /// The true specific force at the body origin over the last sub-step (m/s², body frame:
    /// R(Θ)ᵀ (dvⁿ/dt − gⁿ), [`specific_force`]); before the first, the unaccelerated −R(Θ₀)ᵀ gⁿ.
    pub fn specific_force(&self) -> Vec3 {
        self.specific_force
    }

    /// What the accelerometers report (m/s², body frame): the held noisy reading with sensors,
    /// the true specific force without.
    pub fn measured_specific_force(&self) -> Vec3 {
        self.sensors.as_ref().map_or(self.specific_force, |s| s.accelerometer().into())
    }

    /// How many readings the accelerometers have delivered, the one at t = 0 included; without
    /// sensors, as [`Self::sensor_counts`], 1 + the sub-steps taken.
    pub fn accelerometer_count(&self) -> u64 {
        self.sensors.as_ref().map_or(self.substeps + 1, Sensors::accelerometer_count)
    }

    /// The normal force of everything the hull touches (the seabed, its height field, the
    /// obstacles) over the last sub-step (N, earth frame, NED, the sum over every contact; no
    /// friction), and whether it touches anything.
    pub fn contact(&self) -> (bool, Vec3) {
        (self.contact_force != Vec3::zeros(), self.contact_force)
    }

    fn rotation_matrix(&self) -> Mat3 {
        let q: UnitQuaternion<f64> = (*self.world.bodies[self.body].rotation()).into();
        *q.to_rotation_matrix().matrix()
    }

    /// Refreshes the cached η, ν from rapier.
    fn read_state(&mut self) {
        let rb = &self.world.bodies[self.body];
        let position: Vec3 = rb.translation().into();
        let v_com: Vec3 = rb.linvel().into();
        let omega: Vec3 = rb.angvel().into();
        let r = self.rotation_matrix();
        let (phi, theta, psi) = euler_continuous(&r, (self.eta[3], self.eta[4], self.eta[5]));
        self.eta = Vec6::new(position.x, position.y, position.z, phi, theta, psi);
        self.nu = nu_from_rapier(&r, &self.r_c, &v_com, &omega);
    }

    /// Pose η = [x, y, z, φ, θ, ψ]; φ and ψ continuous (not wrapped to ±π).
    pub fn eta(&self) -> Vec6 {
        self.eta
    }

    /// Body-frame velocity ν = [u, v, w, p, q, r] of the body origin.
    pub fn nu(&self) -> Vec6 {
        self.nu
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// Force each thruster delivers now (N): after saturation, lag and health.
    pub fn delivered_thrust(&self) -> Thrust {
        self.thrusters.delivered()
    }

    /// Centre of mass of the rapier body in the body frame (m): (0, 0, m z_G / (m + X_u̇)).
    pub fn center_of_mass(&self) -> Vec3 {
        self.r_c
    }

    /// Mass rapier integrates (kg), read back from rapier (0 before the first step).
    pub fn rapier_mass(&self) -> f64 {
        self.world.bodies[self.body].mass()
    }

    /// How many rapier colliders the world holds: 0 in open water, else the hull, the seabed's
    /// half-space and height field, and one per obstacle.
    pub fn collider_count(&self) -> usize {
        self.world.colliders.len()
    }
}

/// What a step changes, saved at its start ([`RapierPlant::step_start`]).
struct StepStart {
    /// Rapier's pose, linear and angular velocity of the body.
    body: (Pose, Vector, Vector),
    thrusters: ThrusterBank,
    current_process: Option<CurrentProcess>,
    sensors: Option<Sensors>,
    contact_force: Vec3,
    time: f64,
    substeps: u64,
    specific_force: Vec3,
    eta: Vec6,
    nu: Vec6,
}

mod snapshot;
pub use snapshot::{snapshot_len, SNAPSHOT_LEN};

/// A fresh rapier world holding the same body state: rapier's pipeline is not `Clone`, and for
/// one free body the pose and velocities are all the state there is.
impl Clone for RapierPlant {
    fn clone(&self) -> Self {
        let rb = &self.world.bodies[self.body];
        let (world, body, hull) = self.world_at(*rb.position(), rb.linvel(), rb.angvel());
        Self {
            config: self.config.clone(),
            odin: self.odin.clone(),
            world,
            body,
            hull,
            clearance: self.clearance.clone(),
            cull_contacts: self.cull_contacts,
            r_c: self.r_c,
            thrusters: self.thrusters.clone(),
            current: self.current,
            current_process: self.current_process.clone(),
            contact_force: self.contact_force,
            sensors: self.sensors.clone(),
            waves: self.waves.clone(),
            time: self.time,
            substeps: self.substeps,
            specific_force: self.specific_force,
            eta: self.eta,
            nu: self.nu,
        }
    }
}

impl std::fmt::Debug for RapierPlant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RapierPlant")
            .field("time", &self.time)
            .field("eta", &self.eta)
            .field("nu", &self.nu)
            .field("delivered", &self.thrusters.delivered())
            .finish_non_exhaustive()
    }
}
