//! ODIN, the omnidirectional AUV of Ismail, Faudzi & Dunnigan (2014), as plain numbers and
//! matrices: everything the controller, the rapier plant and the checks agree on lives here,
//! so that no two crates can disagree about a sign.
//!
//! Conventions (SNAME / Fossen, `docs/scenario.md`): earth frame North-East-Down, body frame
//! x forward, y starboard, z down; η = [x, y, z, φ, θ, ψ] with ZYX Euler angles,
//! ν = [u, v, w, p, q, r]; SI units, radians. The body origin is the geometric centre, which is
//! also the centre of buoyancy; the centre of gravity sits z_G below it.

pub mod dynamics;
pub mod integrator;
pub mod kinematics;
pub mod params;
pub mod thrusters;

pub use dynamics::Odin;
pub use integrator::{Rk4Integrator, State};
pub use params::OdinParams;

use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector3, Vector6};

/// A 6-vector: a pose η, a velocity ν or a generalized force τ.
pub type Vec6 = Vector6<f64>;
/// A 6×6 matrix: M, C(ν), D(ν), J(η).
pub type Mat6 = Matrix6<f64>;
pub type Vec3 = Vector3<f64>;
pub type Mat3 = Matrix3<f64>;
/// Number of thrusters on ODIN.
pub const N_THRUSTERS: usize = 8;
/// One force per thruster, in the column order of E (A.4).
pub type Thrust = SVector<f64, N_THRUSTERS>;
/// The thruster configuration matrix E (A.4): τ = E F.
pub type ConfigMatrix = SMatrix<f64, 6, N_THRUSTERS>;
/// Number of parameters of the adaptive law (scenario.md's θ).
pub const N_THETA: usize = 8;
/// The parameter vector θ of the adaptive law, in scenario.md's order.
pub type Theta = SVector<f64, N_THETA>;
