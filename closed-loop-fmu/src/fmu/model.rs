//! The closed loop as an FMI model: the parameters are the [`Settings`] of a [`Run`] started at
//! exit_initialization; a doStep of n communication steps (0.01 s each, odin-sim's step) runs n
//! steps of the loop, and the outputs are the loop's sample at the step's end.

use super::variables::{vr, INFO, VARIABLES};
use crate::run::{Run, Settings};
use crate::scenarios::{observer_from_i32, observer_index, Scenario};
use navigation::ObserverKind;
use std::borrow::Cow;

use fmi_shell::{Model, ModelError, ModelInfo, ModelResult, Start, Variable};
use region_control::law::Gains;
use scenario::{Allocator, Fault, Law};

/// How far a doStep's h may be from a whole number of steps (relative) and still be one: a
/// master that steps by t_{k+1} − t_k rounds it in the last bits.
const STEP_TOLERANCE: f64 = 1e-9;

/// The longest doStep (s): region-control's bound on a controller step, about 1e6 loop steps.
const MAX_DO_STEP: f64 = region_control::controller::MAX_STEP;

#[derive(Clone, Debug)]
pub struct ClosedLoopModel {
    /// The Real parameters, indexed by value reference (the output slots are unused: the
    /// outputs are read from the run).
    reals: Vec<f64>,
    law: Law,
    allocator: Allocator,
    fails: [bool; 8],
    scenario: Scenario,
    observer: ObserverKind,
    /// Started at exit_initialization.
    run: Option<Run>,
}

fn error(e: String) -> ModelError {
    ModelError::error(e)
}

impl ClosedLoopModel {
    fn settings(&self) -> Settings {
        let time = self.reals[vr::FAULT_TIME as usize];
        let faults = (1..=8)
            .filter(|i| self.fails[i - 1])
            .map(|thruster| Fault { thruster, time })
            .collect();
        Settings {
            kappa_r: self.reals[vr::KAPPA_R as usize],
            law: self.law,
            allocator: self.allocator,
            faults,
            scenario: self.scenario,
            observer: self.observer,
        }
    }

    /// The running loop, or in initialization mode the loop as it would start.
    fn run(&self) -> ModelResult<Cow<'_, Run>> {
        match &self.run {
            Some(run) => Ok(Cow::Borrowed(run)),
            None => Run::start(&self.settings()).map(Cow::Owned).map_err(error),
        }
    }

    fn output(run: &Run, vr: u32) -> f64 {
        let in_block = |start: u32, n: u32| (start..start + n).contains(&vr);
        let at = |start: u32| (vr - start) as usize;
        let reference = run.reference();
        match vr {
            _ if in_block(vr::ETA, 6) => run.eta()[at(vr::ETA)],
            _ if in_block(vr::NU, 6) => run.nu()[at(vr::NU)],
            _ if in_block(vr::ETA_D, 6) => reference.eta_d[at(vr::ETA_D)],
            _ if in_block(vr::ETA_D_DOT, 6) => reference.eta_d_dot[at(vr::ETA_D_DOT)],
            _ if in_block(vr::ETA_D_DDOT, 6) => reference.eta_d_ddot[at(vr::ETA_D_DDOT)],
            _ if in_block(vr::F_TH, 8) => run.f_th()[at(vr::F_TH)],
            _ if in_block(vr::THRUSTER_HEALTH, 8) => run.health()[at(vr::THRUSTER_HEALTH)],
            _ if in_block(vr::ETA_HAT, 6) => run.eta_given()[at(vr::ETA_HAT)],
            _ => run.total_input(),
        }
    }

    fn check_input(vr: u32, value: f64) -> ModelResult<()> {
        match vr {
            vr::KAPPA_R => Gains { kappa_r: value, ..Gains::default() }.validate().map_err(error),
            vr::FAULT_TIME if value < 0.0 => {
                Err(error(format!("fault_time must be >= 0 s, got {value}")))
            }
            vr::FAULT_TIME => Ok(()),
            _ => Err(error(format!("Real variable {vr} cannot be set (an output)"))),
        }
    }

    /// The number of loop steps in a doStep of `h` s: a whole number, at least one.
    fn steps_in(h: f64) -> ModelResult<usize> {
        let ratio = h / Run::STEP;
        let n = ratio.round();
        if n < 1.0 || (ratio - n).abs() > STEP_TOLERANCE * n {
            return Err(error(format!(
                "step (the communication step) = {h} s is not a whole number of the loop's {} s steps (odin-sim's step)",
                Run::STEP
            )));
        }
        Ok(n as usize)
    }
}

impl Model for ClosedLoopModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        &VARIABLES
    }

    fn fmi3_time_value_reference() -> Option<u32> {
        Some(vr::FMI3_TIME)
    }

    fn new() -> Self {
        let mut reals = vec![0.0; vr::N_REAL];
        for v in VARIABLES.iter() {
            if let Start::Real(Some(s)) = v.start {
                reals[v.value_reference as usize] = s;
            }
        }
        Self {
            reals,
            law: Law::default(),
            allocator: Allocator::default(),
            fails: [false; 8],
            scenario: Scenario::default(),
            observer: ObserverKind::None,
            run: None,
        }
    }

    fn get_real(&mut self, vr: u32) -> ModelResult<f64> {
        if vr::is_real_output(vr) {
            return Ok(Self::output(&*self.run()?, vr));
        }
        Ok(self.reals[vr as usize])
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult<()> {
        Self::check_input(vr, value)?;
        self.reals[vr as usize] = value;
        Ok(())
    }

    fn check_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        Self::check_input(vr, value)
    }

    fn check_integer(&self, vr: u32, value: i32) -> ModelResult<()> {
        self.clone().set_integer(vr, value)
    }

    fn max_step_size(&self) -> f64 {
        MAX_DO_STEP
    }

    fn get_integer(&mut self, vr: u32) -> ModelResult<i32> {
        match vr {
            vr::LAW => Ok(self.law.index()),
            vr::ALLOCATOR => Ok(self.allocator.index()),
            vr::SCENARIO => Ok(self.scenario.index()),
            vr::OBSERVER => Ok(observer_index(self.observer)),
            _ => Err(error(format!("no Integer variable with value reference {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult<()> {
        match vr {
            vr::LAW => self.law = Law::from_i32(value).map_err(error)?,
            vr::ALLOCATOR => self.allocator = Allocator::from_i32(value).map_err(error)?,
            vr::SCENARIO => self.scenario = Scenario::from_i32(value).map_err(error)?,
            vr::OBSERVER => self.observer = observer_from_i32(value).map_err(error)?,
            _ => return Err(error(format!("Integer variable {vr} cannot be set"))),
        }
        Ok(())
    }

    fn get_boolean(&mut self, vr: u32) -> ModelResult<bool> {
        match vr {
            vr::INSIDE_REGION => Ok(self.run()?.inside()),
            _ if (vr::THRUSTER_FAILS..vr::THRUSTER_FAILS + 8).contains(&vr) => {
                Ok(self.fails[(vr - vr::THRUSTER_FAILS) as usize])
            }
            _ => Err(error(format!("no Boolean variable with value reference {vr}"))),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> ModelResult<()> {
        if !(vr::THRUSTER_FAILS..vr::THRUSTER_FAILS + 8).contains(&vr) {
            return Err(error(format!("Boolean variable {vr} cannot be set")));
        }
        self.fails[(vr - vr::THRUSTER_FAILS) as usize] = value;
        Ok(())
    }

    fn exit_initialization(&mut self, _start_time: f64) -> ModelResult<()> {
        self.run = Some(Run::start(&self.settings()).map_err(error)?);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        let n = Self::steps_in(h)?;
        let run = self.run.as_mut().ok_or_else(|| error("doStep before initialization".into()))?;
        for _ in 0..n {
            run.step().map_err(error)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_do_step_is_a_whole_number_of_loop_steps() {
        assert_eq!(ClosedLoopModel::steps_in(0.01).unwrap(), 1);
        assert_eq!(ClosedLoopModel::steps_in(0.3).unwrap(), 30);
        assert_eq!(ClosedLoopModel::steps_in(0.1 + 0.2).unwrap(), 30);
        for h in [0.005, 0.015, 1e-9] {
            let e = ClosedLoopModel::steps_in(h).unwrap_err().message;
            assert!(e.contains("step") && e.contains("0.01"), "{e}");
        }
    }

    #[test]
    fn refused_parameters_name_themselves_and_change_nothing() {
        let mut m = ClosedLoopModel::new();
        let e = m.set_integer(vr::LAW, 7).unwrap_err().message;
        assert!(e.starts_with("law"), "{e}");
        let e = m.set_integer(vr::ALLOCATOR, -1).unwrap_err().message;
        assert!(e.starts_with("allocator"), "{e}");
        let e = m.set_integer(vr::SCENARIO, 9).unwrap_err().message;
        assert!(e.starts_with("scenario"), "{e}");
        let e = m.set_integer(vr::OBSERVER, 5).unwrap_err().message;
        assert!(e.starts_with("observer"), "{e}");
        let e = m.set_real(vr::ETA_HAT, 1.0).unwrap_err().message;
        assert!(e.contains("output"), "{e}");
        let e = m.set_real(vr::KAPPA_R, -0.1).unwrap_err().message;
        assert!(e.contains("kappa_r"), "{e}");
        let e = m.set_real(vr::FAULT_TIME, -1.0).unwrap_err().message;
        assert!(e.contains("fault_time"), "{e}");
        assert_eq!((m.law, m.allocator), (Law::Paper, Allocator::Pseudoinverse));
        assert_eq!((m.scenario, m.observer), (Scenario::Default, ObserverKind::None));
        assert_eq!(m.reals[vr::KAPPA_R as usize], scenario::cases::KAPPA_REGION);
        assert_eq!(m.reals[vr::FAULT_TIME as usize], 120.0);
    }

    #[test]
    fn the_faults_are_the_failing_thrusters_at_fault_time() {
        let mut m = ClosedLoopModel::new();
        assert!(m.settings().faults.is_empty(), "no fault by default");
        m.set_boolean(vr::THRUSTER_FAILS, true).unwrap();
        m.set_boolean(vr::THRUSTER_FAILS + 4, true).unwrap();
        m.set_real(vr::FAULT_TIME, 0.02).unwrap();
        assert_eq!(
            m.settings().faults,
            scenario::Case::Fault
                .faults()
                .iter()
                .map(|f| Fault { time: 0.02, ..*f })
                .collect::<Vec<_>>()
        );
        m.exit_initialization(0.0).unwrap();
        m.do_step(0.0, 0.02).unwrap();
        let health: Vec<f64> =
            (0..8).map(|i| m.get_real(vr::THRUSTER_HEALTH + i).unwrap()).collect();
        assert_eq!(health, [0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0]);
        assert_eq!((m.get_real(vr::F_TH).unwrap(), m.get_real(vr::F_TH + 4).unwrap()), (0.0, 0.0));
    }
}
