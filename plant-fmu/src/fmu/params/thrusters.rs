//! The thrusters' dynamics (docs/ocean.md): `thruster_model` (0 the lag, 1 Yoerger's rotor, 2
//! Bessa's thruster) and the rotors' numbers. Bessa's came after the first serialized layout:
//! their block is in the state's extension.

use super::{integer, real, Block, Param};
use crate::fmu::variables::*;
use fmi_shell::{ModelError, ModelResult};
use plant_rapier::thrusters::{Bessa, ThrusterDynamics, Yoerger, THRUST_COEFFICIENT};

/// The thrusters' dynamics as the FMU holds them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterParams {
    pub model: i32,
    pub alpha: f64,
    pub k_forward: f64,
    pub k_reverse: f64,
    pub dead_zone: f64,
    /// Bessa's (model 2): J_msp, K_v1, K_v2, δ_r, δ_l; k_forward, k_reverse are its k_r, k_l.
    pub inertia: f64,
    pub k_v1: f64,
    pub k_v2: f64,
    pub delta_forward: f64,
    pub delta_reverse: f64,
}

impl Default for ThrusterParams {
    /// Illustrative numbers (ODIN's rotors are not published): 100 N at Ω = 316 rad/s forward,
    /// half the thrust per Ω² in reverse, a 0.1 s time constant at 10 N. Bessa's: the same
    /// thrust coefficients behind a dead zone of |Ω| < 10 rad/s, and 0.12 s about 5 N.
    fn default() -> Self {
        Self {
            model: 0,
            alpha: 0.05,
            k_forward: 1e-3,
            k_reverse: 5e-4,
            dead_zone: 0.0,
            inertia: 0.01,
            k_v1: 0.01,
            k_v2: 5e-4,
            delta_forward: 100.0,
            delta_reverse: -100.0,
        }
    }
}

pub(super) const BLOCK: Block = Block {
    rows: &[
        Param::choice(
            "thruster_model",
            VR_THRUSTER_MODEL,
            1,
            integer!(|p, _| p.thrusters.model),
            (0, 2),
            "0 (lag), 1 (Yoerger's rotor) or 2 (Bessa's thruster)",
            |_| {
                "0: the force follows the command through the first-order lag thruster_time_constant; 1: Yoerger's rotor; 2: Bessa's motor and propeller (docs/ocean.md)".into()
            },
        ),
        Param::real(
            "thruster_alpha",
            VR_THRUSTER_ALPHA,
            1,
            real!(|p, _| p.thrusters.alpha),
            |_| "Yoerger's rotor: d(Omega)/dt = alpha (F/k - Omega |Omega|); > 0".into(),
        )
        .units(&["rad-1"])
        .plant_bound(Yoerger::ALPHA)
        .at(1),
        Param::real(
            "thruster_k_forward",
            VR_THRUSTER_K_FORWARD,
            1,
            real!(|p, _| p.thrusters.k_forward),
            |_| "thrust k Omega |Omega| for Omega >= 0; > 0".into(),
        )
        .units(&["N.s2/rad2"])
        .plant_bound(THRUST_COEFFICIENT)
        .at(2),
        Param::real(
            "thruster_k_reverse",
            VR_THRUSTER_K_REVERSE,
            1,
            real!(|p, _| p.thrusters.k_reverse),
            |_| "thrust k Omega |Omega| for Omega < 0; > 0".into(),
        )
        .units(&["N.s2/rad2"])
        .plant_bound(THRUST_COEFFICIENT)
        .at(3),
        Param::real(
            "thruster_dead_zone",
            VR_THRUSTER_DEAD_ZONE,
            1,
            real!(|p, _| p.thrusters.dead_zone),
            |_| "no thrust while |Omega| is below this; >= 0".into(),
        )
        .units(&["rad/s"])
        .plant_bound(Yoerger::DEAD_ZONE)
        .at(4),
    ],
    refusal: Some("thruster_model is not 0, 1 or 2, or a thruster parameter is NaN"),
    choices: &[VR_THRUSTER_MODEL],
};

pub(super) const BESSA: Block = Block {
    rows: &[
        Param::real("thruster_inertia", VR_THRUSTER_INERTIA, 1, real!(|p, _| p.thrusters.inertia), |_| {
            "Bessa's thruster (thruster_model = 2): J_msp, the motor, shaft and propeller's inertia in J dOmega/dt = (K_t/R_m) V - K_v1 Omega - K_v2 Omega |Omega|; > 0".into()
        })
        .units(&["kg.m2"])
        .plant_bound(Bessa::INERTIA),
        Param::real("thruster_k_v1", VR_THRUSTER_K_V1, 1, real!(|p, _| p.thrusters.k_v1), |_| {
            "Bessa's thruster: K_v1, the motor's linear friction; >= 0 (thruster_k_v1 + thruster_k_v2 > 0)".into()
        })
        .units(&["N.m.s/rad"])
        .plant_bound(Bessa::FRICTION)
        .at(1),
        Param::real("thruster_k_v2", VR_THRUSTER_K_V2, 1, real!(|p, _| p.thrusters.k_v2), |_| "Bessa's thruster: K_v2, the propeller's quadratic drag; >= 0".into())
            .units(&["N.m.s2/rad2"])
            .plant_bound(Bessa::FRICTION)
            .at(2),
        Param::real("thruster_delta_forward", VR_THRUSTER_DELTA_FORWARD, 1, real!(|p, _| p.thrusters.delta_forward), |_| {
            "Bessa's thruster: delta_r, the dead zone's forward edge: thrust thruster_k_forward (Omega |Omega| - delta_r) above it; >= 0".into()
        })
        .units(&["rad2/s2"])
        .plant_bound(Bessa::DELTA_FORWARD)
        .at(3),
        Param::real("thruster_delta_reverse", VR_THRUSTER_DELTA_REVERSE, 1, real!(|p, _| p.thrusters.delta_reverse), |_| {
            "Bessa's thruster: delta_l, the dead zone's reverse edge: thrust thruster_k_reverse (Omega |Omega| - delta_l) below it, 0 between the edges; <= 0".into()
        })
        .units(&["rad2/s2"])
        .plant_bound(Bessa::DELTA_REVERSE)
        .at(4),
    ],
    refusal: Some("a parameter of Bessa's thruster is NaN"),
    choices: &[],
};

impl ThrusterParams {
    /// The dynamics of `thruster_model`, Bessa's checked with the FMU's names (its numbers may
    /// come from a serialized state, which no set check has seen).
    pub(crate) fn dynamics(&self) -> ModelResult<ThrusterDynamics> {
        Ok(match self.model {
            0 => ThrusterDynamics::Lag,
            1 => ThrusterDynamics::Yoerger(Yoerger {
                alpha: self.alpha,
                k_forward: self.k_forward,
                k_reverse: self.k_reverse,
                dead_zone: self.dead_zone,
            }),
            _ => {
                let p = super::Params { thrusters: *self, ..Default::default() };
                for vr in [
                    VR_THRUSTER_K_FORWARD,
                    VR_THRUSTER_K_REVERSE,
                    VR_THRUSTER_INERTIA,
                    VR_THRUSTER_K_V1,
                    VR_THRUSTER_K_V2,
                    VR_THRUSTER_DELTA_FORWARD,
                    VR_THRUSTER_DELTA_REVERSE,
                ] {
                    p.check_real(vr, p.real(vr).unwrap_or(f64::NAN))?;
                }
                if !Bessa::drags(self.k_v1, self.k_v2) {
                    return Err(ModelError::error(format!(
                        "thruster_k_v1 + thruster_k_v2 must be > 0 for Bessa's thruster (without drag its rotor never settles), got {} + {}",
                        self.k_v1, self.k_v2
                    )));
                }
                let b = Bessa {
                    inertia: self.inertia,
                    k_v1: self.k_v1,
                    k_v2: self.k_v2,
                    k_forward: self.k_forward,
                    k_reverse: self.k_reverse,
                    delta_forward: self.delta_forward,
                    delta_reverse: self.delta_reverse,
                };
                b.validate().map_err(crate::fmu::model::plant_error)?;
                ThrusterDynamics::Bessa(b)
            }
        })
    }
}
