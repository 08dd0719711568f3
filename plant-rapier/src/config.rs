//! What a plant is built from, and the checks that turn a bad configuration into an error.

use std::fmt;
use vehicle::{OdinParams, Vec3, Vec6};

/// Everything [`crate::RapierPlant::new`] needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantConfig {
    pub params: OdinParams,
    /// Initial pose η(0) = [x, y, z, φ, θ, ψ] (m, rad), NED, ZYX Euler angles.
    pub eta0: Vec6,
    /// Initial body velocity ν(0) = [u, v, w, p, q, r] of the body origin (m/s, rad/s).
    pub nu0: Vec6,
    /// Saturation of every thruster, |F| ≤ f_max (N).
    pub f_max: f64,
    /// First-order lag of the thrusters (s); 0 delivers the command at once.
    pub time_constant: f64,
    /// Constant ocean current in the earth frame (m/s).
    pub current_ned: Vec3,
    /// Largest rapier step (s): `step(dt)` cuts dt into equal sub-steps no longer than this.
    pub max_substep: f64,
    /// A varying current on top of `current_ned` (Gauss–Markov speed and direction, a depth
    /// profile: [`crate::ocean`]); None, the default, leaves the constant current alone.
    pub current_process: Option<crate::ocean::CurrentProcessConfig>,
    /// How the thrusters' motors follow their commands: the first-order lag of `time_constant`
    /// (the default) or Yoerger's rotor ([`crate::thrusters::Yoerger`]).
    pub thruster_dynamics: crate::thrusters::ThrusterDynamics,
    /// A flat seabed at this depth, with ODIN's hull as a ball collider of its radius: rapier's
    /// contact solver then gives the contact force. None, the default: open water, no colliders.
    pub seabed: Option<Seabed>,
    /// Noisy sensors ([`crate::sensors`]): the plant then also reports a measured η and ν.
    /// None, the default: the measured state is the true one.
    pub sensors: Option<crate::sensors::SensorsConfig>,
    /// Linear waves from a JONSWAP spectrum ([`crate::waves`]). None, the default: a flat sea.
    pub waves: Option<crate::waves::WaveConfig>,
}

/// A horizontal seabed (a rapier half-space) and the contact's material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seabed {
    /// Depth of the seabed (m, NED z, positive down).
    pub depth: f64,
    /// Coulomb friction coefficient (≥ 0).
    pub friction: f64,
    /// Restitution in [0, 1].
    pub restitution: f64,
}

/// Default saturation (N). The paper gives none; the reference scenario asks a few newtons of
/// each thruster (Table 1: about 1.6 N mean horizontal-group norm), so 100 N never saturates it.
pub const DEFAULT_F_MAX: f64 = 100.0;

/// Default rapier step: a quarter of the 0.01 s communication step. The fast roll/pitch pole
/// (I/|d_r2| ≈ 0.02 s) is what sets it; docs/plant.md has the measured errors.
pub const DEFAULT_MAX_SUBSTEP: f64 = 0.0025;

impl Default for PlantConfig {
    /// The reference scenario (`docs/scenario.md`): η(0) = [1.5, 0, −1.2, 0, 0, 0], at rest.
    fn default() -> Self {
        Self {
            params: OdinParams::paper(),
            eta0: Vec6::new(1.5, 0.0, -1.2, 0.0, 0.0, 0.0),
            nu0: Vec6::zeros(),
            f_max: DEFAULT_F_MAX,
            time_constant: 0.0,
            current_ned: Vec3::zeros(),
            max_substep: DEFAULT_MAX_SUBSTEP,
            current_process: None,
            thruster_dynamics: crate::thrusters::ThrusterDynamics::Lag,
            seabed: None,
            sensors: None,
            waves: None,
        }
    }
}

/// Why a plant could not be built or an input was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum PlantError {
    /// A number that must be finite is not.
    NotFinite(&'static str),
    /// A number outside the range it must lie in.
    OutOfRange { what: &'static str, value: f64, expected: &'static str },
    /// The state left its physical bounds (or is not finite) in a step: the integration blew up.
    Diverged { what: &'static str, value: f64, bound: f64, time: f64 },
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantError::NotFinite(what) => write!(f, "{what} is not finite"),
            PlantError::OutOfRange { what, value, expected } => {
                write!(f, "{what} = {value} is out of range: expected {expected}")
            }
            PlantError::Diverged { what, value, bound, time } => write!(
                f,
                "the state diverged at t = {time}: {what} = {value} is beyond its physical bound ±{bound} (the integration blew up; the step is refused and the state is no longer valid)"
            ),
        }
    }
}

impl std::error::Error for PlantError {}

fn finite(what: &'static str, x: f64) -> Result<f64, PlantError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(PlantError::NotFinite(what))
    }
}

fn positive(what: &'static str, x: f64) -> Result<(), PlantError> {
    if finite(what, x)? > 0.0 {
        Ok(())
    } else {
        Err(PlantError::OutOfRange { what, value: x, expected: "> 0" })
    }
}

impl PlantConfig {
    /// Every check `RapierPlant::new` makes; also usable on its own (the FMU calls it when it
    /// leaves initialization mode).
    pub fn validate(&self) -> Result<(), PlantError> {
        let p = &self.params;
        positive("params.radius", p.radius)?;
        positive("params.mass", p.mass)?;
        positive("params.rho_vehicle", p.rho_vehicle)?;
        positive("params.rho_water", p.rho_water)?;
        positive("params.gravity", p.gravity)?;
        for (what, x) in [
            ("params.z_g", p.z_g),
            ("params.d_t1", p.d_t1),
            ("params.d_r1", p.d_r1),
            ("params.d_r2", p.d_r2),
            ("params.thruster_r", p.thruster_r),
            ("params.thruster_rz", p.thruster_rz),
        ] {
            finite(what, x)?;
        }
        // Non-dissipative damping would let the plant run away; the paper's are negative.
        for (what, x) in [("params.d_t1", p.d_t1), ("params.d_r1", p.d_r1), ("params.d_r2", p.d_r2)] {
            if x > 0.0 {
                return Err(PlantError::OutOfRange { what, value: x, expected: "<= 0 (dissipative)" });
            }
        }
        if self.eta0.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("eta0"));
        }
        if self.nu0.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("nu0"));
        }
        if self.current_ned.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::NotFinite("current_ned"));
        }
        // ZYX Euler angles are singular at θ = ±90°: ν(0) cannot be given there.
        if self.eta0[4].cos().abs() < 1e-6 {
            return Err(PlantError::OutOfRange { what: "eta0[5] (pitch)", value: self.eta0[4], expected: "away from ±π/2" });
        }
        positive("f_max", self.f_max)?;
        if finite("time_constant", self.time_constant)? < 0.0 {
            return Err(PlantError::OutOfRange { what: "time_constant", value: self.time_constant, expected: ">= 0" });
        }
        positive("max_substep", self.max_substep)?;
        if let Some(c) = &self.current_process {
            c.validate()?;
        }
        if let Some(s) = &self.sensors {
            s.validate()?;
        }
        if let Some(w) = &self.waves {
            w.validate()?;
        }
        if let Some(b) = &self.seabed {
            finite("seabed depth", b.depth)?;
            if finite("seabed friction", b.friction)? < 0.0 {
                return Err(PlantError::OutOfRange { what: "seabed friction", value: b.friction, expected: ">= 0" });
            }
            if !(0.0..=1.0).contains(&finite("seabed restitution", b.restitution)?) {
                return Err(PlantError::OutOfRange { what: "seabed restitution", value: b.restitution, expected: "in [0, 1]" });
            }
            // The hull must start above the seabed, not in it.
            if self.eta0[2] + p.radius > b.depth {
                return Err(PlantError::OutOfRange {
                    what: "eta0[3] (the start depth) + radius",
                    value: self.eta0[2] + p.radius,
                    expected: "<= seabed depth (the hull starts above the seabed)",
                });
            }
        }
        if let crate::thrusters::ThrusterDynamics::Yoerger(y) = &self.thruster_dynamics {
            positive("thruster alpha", y.alpha)?;
            positive("thruster k_forward", y.k_forward)?;
            positive("thruster k_reverse", y.k_reverse)?;
            if finite("thruster dead_zone", y.dead_zone)? < 0.0 {
                return Err(PlantError::OutOfRange { what: "thruster dead_zone", value: y.dead_zone, expected: ">= 0" });
            }
        }
        // The added mass folded in at the origin moves the centre of mass up; the inertia about
        // it must stay positive (it does for any sane vehicle, not for any numbers).
        let m_total = p.mass + p.added_mass();
        let shift = (p.mass * p.z_g).powi(2) / m_total;
        if p.inertia() - shift <= 0.0 {
            return Err(PlantError::OutOfRange { what: "params (inertia about the centre of mass)", value: p.inertia() - shift, expected: "> 0" });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_valid_and_bad_numbers_are_refused() {
        assert_eq!(PlantConfig::default().validate(), Ok(()));
        let bad = [
            PlantConfig { f_max: 0.0, ..Default::default() },
            PlantConfig { f_max: f64::NAN, ..Default::default() },
            PlantConfig { time_constant: -1.0, ..Default::default() },
            PlantConfig { max_substep: 0.0, ..Default::default() },
            PlantConfig { max_substep: f64::INFINITY, ..Default::default() },
            PlantConfig { eta0: Vec6::new(0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0), ..Default::default() },
            PlantConfig { eta0: Vec6::new(0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0), ..Default::default() },
            PlantConfig { nu0: Vec6::repeat(f64::INFINITY), ..Default::default() },
            PlantConfig { current_ned: Vec3::new(f64::NAN, 0.0, 0.0), ..Default::default() },
            PlantConfig { params: OdinParams { mass: -1.0, ..OdinParams::paper() }, ..Default::default() },
            PlantConfig { params: OdinParams { d_t1: 248.0, ..OdinParams::paper() }, ..Default::default() },
            PlantConfig { params: OdinParams { z_g: 10.0, ..OdinParams::paper() }, ..Default::default() },
        ];
        for (k, c) in bad.iter().enumerate() {
            assert!(c.validate().is_err(), "case {k} accepted");
        }
    }
}
