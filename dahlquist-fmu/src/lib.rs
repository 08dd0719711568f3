//! The Dahlquist test equation x' = -k x + u as an FMU, after the Reference FMUs' model of
//! the same name: small enough that every FMI call can be checked against the closed form,
//! so the shell is tested end to end independently of the vehicle physics.

use fmi_shell::{
    Causality, Initial, Model, ModelError, ModelInfo, ModelResult, Start, Unit, Variability,
    Variable,
};
use std::sync::OnceLock;

pub const VR_X: u32 = 0;
pub const VR_Y: u32 = 1;
pub const VR_U: u32 = 2;
pub const VR_K: u32 = 3;
pub const VR_X0: u32 = 4;
pub const VR_N_SUBSTEPS: u32 = 5;
pub const VR_POSITIVE: u32 = 6;

static INFO: ModelInfo = ModelInfo {
    model_name: "Dahlquist",
    model_identifier: "Dahlquist",
    guid: "{8c4e810f-3df3-4a00-8276-176fa3c9f000}",
    description:
        "Dahlquist test equation x' = -k x + u, integrated exactly with u held over each step",
    version: "0.1.0",
    units: &[Unit { name: "1/s", kg: 0, m: 0, s: -1, rad: 0, display: None }],
    default_experiment: (0.0, 10.0, 0.1),
    ..ModelInfo::WORKSPACE
};

fn var(
    name: &str, vr: u32, causality: Causality, variability: Variability, initial: Option<Initial>,
    start: Start, description: &str,
) -> Variable {
    Variable {
        name: name.into(),
        value_reference: vr,
        causality,
        variability,
        initial,
        start,
        unit: None,
        min: None,
        max: None,
        description: description.into(),
        feedthrough: false,
    }
}

fn variables() -> Vec<Variable> {
    use Causality::*;
    use Variability::*;
    vec![
        var(
            "x",
            VR_X,
            Output,
            Continuous,
            Some(Initial::Calculated),
            Start::Real(None),
            "state, x(start) = x0",
        ),
        Variable {
            feedthrough: true,
            ..var(
                "y",
                VR_Y,
                Output,
                Continuous,
                Some(Initial::Calculated),
                Start::Real(None),
                "y = x + u",
            )
        },
        var("u", VR_U, Input, Continuous, None, Start::Real(Some(0.0)), "input, held over a step"),
        Variable {
            unit: Some("1/s"),
            ..var(
                "k",
                VR_K,
                Parameter,
                Fixed,
                Some(Initial::Exact),
                Start::Real(Some(1.0)),
                "decay rate",
            )
        },
        var(
            "x0",
            VR_X0,
            Parameter,
            Fixed,
            Some(Initial::Exact),
            Start::Real(Some(1.0)),
            "initial state",
        ),
        Variable {
            min: Some(1.0),
            max: Some(1_000_000.0),
            ..var(
                "n_substeps",
                VR_N_SUBSTEPS,
                Parameter,
                Fixed,
                Some(Initial::Exact),
                Start::Integer(Some(10)),
                "sub-steps per communication step",
            )
        },
        var(
            "positive",
            VR_POSITIVE,
            Output,
            Discrete,
            Some(Initial::Calculated),
            Start::Boolean(None),
            "x > 0",
        ),
    ]
}

#[derive(Clone, Debug, PartialEq)]
pub struct Dahlquist {
    pub x: f64,
    pub u: f64,
    pub k: f64,
    pub x0: f64,
    pub n_substeps: i32,
}

/// x(t + h) for x' = -k x + u with u constant: the closed form, with k = 0 as its limit.
pub fn advance(x: f64, k: f64, u: f64, h: f64) -> f64 {
    if k == 0.0 {
        return x + u * h;
    }
    // -expm1(-kh)/k = (1 - e^{-kh})/k without cancellation for small kh.
    x * (-k * h).exp() - u * (-k * h).exp_m1() / k
}

impl Dahlquist {
    const BYTES: usize = 8 * 4 + 4;
}

impl Model for Dahlquist {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        static VARS: OnceLock<Vec<Variable>> = OnceLock::new();
        VARS.get_or_init(variables)
    }

    fn new() -> Self {
        Self { x: 1.0, u: 0.0, k: 1.0, x0: 1.0, n_substeps: 10 }
    }

    fn get_real(&mut self, vr: u32) -> ModelResult<f64> {
        match vr {
            VR_X => Ok(self.x),
            VR_Y => Ok(self.x + self.u),
            VR_U => Ok(self.u),
            VR_K => Ok(self.k),
            VR_X0 => Ok(self.x0),
            _ => Err(ModelError::error(format!("no Real variable with value reference {vr}"))),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult<()> {
        match vr {
            VR_U => self.u = value,
            VR_K => self.k = value,
            // x follows x0 until the first step: x is calculated from it at initialization.
            VR_X0 => {
                self.x0 = value;
                self.x = value;
            }
            _ => return Err(ModelError::error(format!("Real value reference {vr} cannot be set"))),
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> ModelResult<i32> {
        match vr {
            VR_N_SUBSTEPS => Ok(self.n_substeps),
            _ => Err(ModelError::error(format!("no Integer variable with value reference {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult<()> {
        match vr {
            VR_N_SUBSTEPS => self.n_substeps = value,
            _ => {
                return Err(ModelError::error(format!(
                    "Integer value reference {vr} cannot be set"
                )))
            }
        }
        Ok(())
    }

    fn get_boolean(&mut self, vr: u32) -> ModelResult<bool> {
        match vr {
            VR_POSITIVE => Ok(self.x > 0.0),
            _ => Err(ModelError::error(format!("no Boolean variable with value reference {vr}"))),
        }
    }

    fn exit_initialization(&mut self, _start_time: f64) -> ModelResult<()> {
        self.x = self.x0;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let n = self.n_substeps.max(1);
        let dh = h / f64::from(n);
        for _ in 0..n {
            self.x = advance(self.x, self.k, self.u, dh);
        }
        if !self.x.is_finite() {
            return Err(ModelError::error(format!(
                "x overflowed to {} (k = {}, h = {h})",
                self.x, self.k
            )));
        }
        Ok(())
    }

    fn serialize(&self) -> ModelResult<Vec<u8>> {
        let mut out = Vec::with_capacity(Self::BYTES);
        for v in [self.x, self.u, self.k, self.x0] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.n_substeps.to_le_bytes());
        Ok(out)
    }

    fn deserialize(bytes: &[u8]) -> ModelResult<Self> {
        if bytes.len() != Self::BYTES {
            return Err(ModelError::error(format!(
                "Dahlquist state is {} bytes, got {}",
                Self::BYTES,
                bytes.len()
            )));
        }
        let f = |i: usize| f64::from_le_bytes(bytes[8 * i..8 * i + 8].try_into().expect("8 bytes"));
        let n = i32::from_le_bytes(bytes[32..36].try_into().expect("4 bytes"));
        Ok(Self { x: f(0), u: f(1), k: f(2), x0: f(3), n_substeps: n })
    }
}

fmi_shell::export_fmi2!(Dahlquist);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substeps_compose_to_the_closed_form() {
        // x(t) = u/k + (x0 - u/k) e^{-kt}, computed independently of `advance`.
        let (k, u, x0, t) = (2.0, 0.5, 1.0, 0.7);
        let mut m = Dahlquist { x: x0, u, k, x0, n_substeps: 7 };
        m.do_step(0.0, t).unwrap();
        let exact = u / k + (x0 - u / k) * (-k * t).exp();
        assert!((m.x - exact).abs() < 1e-14, "{} vs {exact}", m.x);
    }

    #[test]
    fn zero_rate_integrates_the_input() {
        let mut m = Dahlquist { x: 1.0, u: 2.0, k: 0.0, x0: 1.0, n_substeps: 3 };
        m.do_step(0.0, 0.5).unwrap();
        assert!((m.x - 2.0).abs() < 1e-15);
    }

    #[test]
    fn serialization_round_trips_and_checks_length() {
        let m = Dahlquist { x: 0.25, u: -1.5, k: 3.0, x0: 2.0, n_substeps: 4 };
        let b = m.serialize().unwrap();
        assert_eq!(Dahlquist::deserialize(&b).unwrap(), m);
        assert!(Dahlquist::deserialize(&b[1..]).is_err());
    }
}

// The release binaries for other platforms define the C math functions themselves (portable-math):
// one FMU, the same bits on every platform.
#[cfg(feature = "portable-math")]
portable_math::define_c_math!();
