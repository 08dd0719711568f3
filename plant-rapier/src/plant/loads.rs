//! The forces of one sub-step: thrust, the relative-velocity damping, weight and buoyancy, and
//! the waves' Froude–Krylov and added-mass force, checked finite.

use super::RapierPlant;
use crate::config::PlantError;
use vehicle::dynamics::relative_velocity;
use vehicle::Vec3;

impl RapierPlant {
    /// The sub-step's force and torque on the body (world frame, at the centre of mass), with
    /// the thrusters advanced by h; an error names the first that is not finite of the
    /// thrusters' state, their thrust, the water's velocity, the wave force and the total, with
    /// the water's velocity and ν that led there.
    pub(super) fn loads(&mut self, h: f64) -> Result<(Vec3, Vec3), PlantError> {
        let thrust = self.thrusters.advance(h);
        let r = self.rotation_matrix();
        let (eta, nu) = (self.eta, self.nu);
        let p = &self.config.params;

        // Body frame, about the origin: thrust E·F and damping −D(ν_r)ν_r.
        // The water's velocity over this sub-step: the constant current, plus the varying part
        // at the vehicle's depth as it is at the sub-step's start (it moves on after the
        // sub-step, on its own sample grid: `substeps_from`).
        let current = match &self.current_process {
            None => self.current,
            Some(p) => self.current + p.velocity_at(eta[2]),
        };
        // Waves: the orbital velocity adds to the current, and the water's acceleration (Dv/Dt,
        // waves.rs) pushes with the Froude–Krylov and added-mass force (ρ∇ + X_u̇) a_w at the origin.
        let (current, wave_force) = match &mut self.waves {
            None => (current, Vec3::zeros()),
            Some(w) => {
                let (v, a) = w.kinematics_in_step(&Vec3::new(eta[0], eta[1], eta[2]), self.time);
                (current + v, a * (p.buoyancy() / p.gravity + p.added_mass()))
            }
        };
        let nu_r = relative_velocity(&eta, &nu, &current);
        let tau =
            self.odin.config * thrust - self.odin.damping_diagonal(&nu_r).component_mul(&nu_r);
        let f_b = Vec3::new(tau[0], tau[1], tau[2]);
        let m_o = Vec3::new(tau[3], tau[4], tau[5]);
        // Moved to the centre of mass and into the world frame.
        let mut force = r * f_b;
        let mut torque = r * (m_o - self.r_c.cross(&f_b));
        // Weight at the centre of gravity, buoyancy at the origin (NED: +z is down).
        let weight = Vec3::new(0.0, 0.0, p.weight());
        let buoyancy = Vec3::new(0.0, 0.0, -p.buoyancy());
        let r_g = Vec3::new(0.0, 0.0, p.z_g);
        force += weight + buoyancy + wave_force;
        torque += (r * (r_g - self.r_c)).cross(&weight)
            + (r * (-self.r_c)).cross(&(buoyancy + wave_force));

        let finite = |x: &[f64]| x.iter().all(|v| v.is_finite());
        let checks: [(&str, bool); 5] = [
            (
                "the thrusters' state (rotor speeds or lagged force)",
                finite(self.thrusters.motor().as_slice()),
            ),
            ("the thrust", finite(thrust.as_slice())),
            ("the water's velocity (current and waves)", finite(current.as_slice())),
            ("the wave force", finite(wave_force.as_slice())),
            (
                "the hydrodynamic force or torque",
                finite(force.as_slice()) && finite(torque.as_slice()),
            ),
        ];
        if let Some((what, _)) = checks.iter().find(|(_, ok)| !ok) {
            return Err(self.failed(format!(
                "{what} is not finite (water velocity {:?} m/s, nu {:?})",
                current.as_slice(),
                nu.as_slice()
            )));
        }
        Ok((force, torque))
    }
}
