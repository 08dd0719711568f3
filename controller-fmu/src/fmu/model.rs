//! The controller as an FMI model: reads its inputs and parameters from the variable table's
//! slots, recomputes the outputs lazily (direct feedthrough: after any fmi2Set* the next fmi2Get*
//! sees the new inputs) and integrates θ̂ over each communication step.

use super::variables::{vr, INFO, VARIABLES};
use fmi_shell::{Message, Model, ModelError, ModelResult, Status};
use region_control::allocation::{validate_f_max, AllocationStatus, Allocator, AllocatorKind};
use region_control::controller::{Controller, Inputs, ReferenceSource};
use region_control::law::{Gains, LawKind, RobustGains};
use region_control::reference::{Reference, ScenarioPath};
use region_control::robust;
mod checks;

use vehicle::{Odin, Theta, Thrust, Vec3, Vec6, N_THETA, N_THRUSTERS};

#[derive(Clone, Debug)]
pub struct ControllerModel {
    reals: Vec<f64>,
    reference: i32,
    allocator: i32,
    law: LawKind,
    allocation_status: i32,
    inside_region: bool,
    time: f64,
    /// Built from the parameters at exit_initialization (or on demand before, for initial outputs).
    controller: Option<Controller>,
    outputs_stale: bool,
    reported_status: AllocationStatus,
    messages: Vec<Message>,
}

fn block<const N: usize>(reals: &[f64], start: u32) -> [f64; N] {
    let mut out = [0.0; N];
    out.copy_from_slice(&reals[start as usize..start as usize + N]);
    out
}

impl ControllerModel {
    fn vec6(&self, start: u32) -> Vec6 {
        Vec6::from(block::<6>(&self.reals, start))
    }

    fn gains(&self) -> Gains {
        Gains {
            kappa_r: self.reals[vr::KAPPA_R as usize],
            k_p: self.reals[vr::K_P as usize],
            alpha: self.reals[vr::ALPHA as usize],
            k_v: self.vec6(vr::K_V),
            l_d: Theta::from(block::<N_THETA>(&self.reals, vr::L_D)),
            law: self.law,
            robust: RobustGains {
                fade_band: self.reals[vr::FADE_BAND as usize],
                region_error_max: self.reals[vr::REGION_ERROR_MAX as usize],
                theta_min: Theta::from(block::<N_THETA>(&self.reals, vr::THETA_MIN)),
                theta_max: Theta::from(block::<N_THETA>(&self.reals, vr::THETA_MAX)),
                disturbance_gain: Vec3::from(block::<3>(&self.reals, vr::DISTURBANCE_GAIN)),
                disturbance_max: self.reals[vr::DISTURBANCE_MAX as usize],
                disturbance_band: self.reals[vr::DISTURBANCE_BAND as usize],
                region_margin: self.reals[vr::REGION_MARGIN as usize],
                approach_deceleration: self.reals[vr::APPROACH_DECELERATION as usize],
            },
        }
    }

    fn inputs(&self) -> Inputs {
        Inputs {
            eta: self.vec6(vr::ETA),
            nu: self.vec6(vr::NU),
            reference: Reference {
                eta_d: self.vec6(vr::ETA_D),
                eta_d_dot: self.vec6(vr::ETA_D_DOT),
                eta_d_ddot: self.vec6(vr::ETA_D_DDOT),
                scale: self.vec6(vr::REGION_SCALE),
                scale_dot: self.vec6(vr::REGION_SCALE_DOT),
                scale_ddot: self.vec6(vr::REGION_SCALE_DDOT),
            },
            health: Thrust::from(block::<N_THRUSTERS>(&self.reals, vr::THRUSTER_HEALTH)),
        }
    }

    fn build_controller(&self) -> ModelResult<Controller> {
        let gains = self.gains();
        gains.validate().map_err(ModelError::error)?;
        let source = match self.reference {
            0 => ReferenceSource::Inputs,
            1 => ReferenceSource::Path(ScenarioPath::default()),
            other => {
                return Err(ModelError::error(format!(
                    "reference must be 0 (inputs) or 1 (scenario path), got {other}"
                )))
            }
        };
        let theta_hat = Theta::from(block::<N_THETA>(&self.reals, vr::THETA_HAT_START));
        gains.validate_law(&theta_hat).map_err(ModelError::error)?;
        let kind = AllocatorKind::from_i32(self.allocator).map_err(ModelError::error)?;
        Controller::new(gains, theta_hat, source, Odin::default().config)
            .with_allocator(kind, self.reals[vr::F_MAX as usize])
            .map_err(ModelError::error)
    }

    /// The controller, built from the current parameters if initialization has not ended.
    fn controller(&mut self) -> ModelResult<&mut Controller> {
        if self.controller.is_none() {
            self.controller = Some(self.build_controller()?);
        }
        Ok(self.controller.as_mut().expect("just built"))
    }

    fn refresh_outputs(&mut self) -> ModelResult<()> {
        if !self.outputs_stale {
            return Ok(());
        }
        let (time, inputs) = (self.time, self.inputs());
        let controller = self.controller()?;
        let out = controller.outputs(time, &inputs);
        let (theta_hat, w_hat) = (controller.theta_hat, controller.w_hat);
        let values = out
            .allocation
            .forces
            .iter()
            .chain(out.law.tau.iter())
            .chain(out.allocation.tau_delivered.iter());
        if values.clone().chain(theta_hat.iter()).chain(w_hat.iter()).any(|v| !v.is_finite())
            || !out.law.region.f.is_finite()
            || !out.allocation.wrench_error.is_finite()
        {
            return Err(checks::law_not_finite(time, &inputs, &self.reals));
        }
        for (slot, v) in
            self.reals[vr::F_TH as usize..vr::TAU_ALLOC as usize + 6].iter_mut().zip(values)
        {
            *slot = *v;
        }
        self.reals[vr::REGION_F as usize] = out.law.region.f;
        self.reals[vr::ALLOCATION_WRENCH_ERROR as usize] = out.allocation.wrench_error;
        self.reals[vr::THETA_HAT as usize..vr::THETA_HAT as usize + N_THETA]
            .copy_from_slice(theta_hat.as_slice());
        self.reals[vr::DISTURBANCE_HAT as usize..vr::DISTURBANCE_HAT as usize + 3]
            .copy_from_slice(w_hat.as_slice());
        self.inside_region = out.law.region.inside();
        let status = out.allocation.status;
        self.allocation_status = status as i32;
        if status != self.reported_status {
            self.report_allocation(status, &inputs.health);
        }
        self.outputs_stale = false;
        Ok(())
    }

    fn report_allocation(&mut self, status: AllocationStatus, health: &Thrust) {
        let rank = self.controller.as_ref().map_or(0, |c| c.allocator().rank());
        let failed: Vec<String> = health
            .iter()
            .enumerate()
            .filter(|(_, h)| **h < region_control::allocation::HEALTH_FAILED_BELOW)
            .map(|(i, _)| (i + 1).to_string())
            .collect();
        let (msg_status, category, text) = match status {
            AllocationStatus::Ok => (Status::Ok, "logEvents", format!("allocation: healthy thrusters span 6 DOF again (failed: [{}])", failed.join(", "))),
            AllocationStatus::RankDeficient => (
                Status::Warning,
                "logStatusWarning",
                format!("allocation: the healthy thrusters span only {rank} of 6 DOF (failed: [{}]); using the least-squares minimum-norm solution", failed.join(", ")),
            ),
            AllocationStatus::NoHealthyThruster => (Status::Warning, "logStatusWarning", "allocation: no healthy thruster left; all forces are 0".to_string()),
            AllocationStatus::Saturated => {
                (Status::Warning, "logStatusWarning", format!("allocation: a thruster command is at or beyond F_max = {} N", self.reals[vr::F_MAX as usize]))
            }
        };
        self.messages.push(Message { status: msg_status, category, text });
        self.reported_status = status;
    }
}

impl Model for ControllerModel {
    fmi_shell::model_statics!(INFO, VARIABLES);

    fn fmi3_time_value_reference() -> Option<u32> {
        Some(vr::FMI3_TIME)
    }

    fn new() -> Self {
        Self {
            // Indexed by value reference; the slots of the Integer and Boolean variables stay unused.
            reals: fmi_shell::table::real_starts(&VARIABLES, vr::N_VR),
            reference: 0,
            allocator: 0,
            law: LawKind::default(),
            allocation_status: 0,
            inside_region: false,
            time: 0.0,
            controller: None,
            outputs_stale: true,
            reported_status: AllocationStatus::Ok,
            messages: Vec::new(),
        }
    }

    fn get_real(&mut self, vr: u32) -> ModelResult<f64> {
        if vr::is_real_output(vr) {
            self.refresh_outputs()?;
        }
        Ok(self.reals[vr as usize])
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult<()> {
        self.check_real(vr, value)?;
        self.reals[vr as usize] = value;
        if vr::is_real_parameter(vr) {
            // A parameter (only settable before initialization ends): rebuild on demand.
            self.controller = None;
        }
        self.outputs_stale = true;
        Ok(())
    }

    fn check_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        // η, ν and η_d with its derivatives (the 30 values a master sets every step) may be any
        // finite number, which the shell has checked: skip the tests below for them.
        if vr < vr::REGION_SCALE {
            return Ok(());
        }
        let in_block = |start: u32, n: u32| (start..start + n).contains(&vr);
        if in_block(vr::REGION_SCALE, 6) && value <= 0.0 {
            return Err(ModelError::error(format!(
                "region_scale[{}] must be > 0 (B is nonsingular), got {value}",
                vr - vr::REGION_SCALE + 1
            )));
        }
        if vr == vr::F_MAX {
            validate_f_max(value).map_err(ModelError::error)?;
        }
        // Law 1's scalar parameters: the ranges RobustGains::validate applies (region_control::robust).
        let law1 = match vr {
            vr::FADE_BAND => Some((robust::FADE_BAND, "fade_band".to_string())),
            vr::REGION_ERROR_MAX => {
                Some((robust::REGION_ERROR_MAX, "region_error_max".to_string()))
            }
            vr::DISTURBANCE_MAX => Some((robust::DISTURBANCE_MAX, "disturbance_max".to_string())),
            vr::DISTURBANCE_BAND => {
                Some((robust::DISTURBANCE_BAND, "disturbance_band".to_string()))
            }
            vr::REGION_MARGIN => Some((robust::REGION_MARGIN, "region_margin".to_string())),
            vr::APPROACH_DECELERATION => {
                Some((robust::APPROACH_DECELERATION, "approach_deceleration".to_string()))
            }
            _ if in_block(vr::DISTURBANCE_GAIN, 3) => Some((
                robust::DISTURBANCE_GAIN,
                format!("disturbance_gain[{}]", vr - vr::DISTURBANCE_GAIN + 1),
            )),
            _ => None,
        };
        if let Some((admissible, name)) = law1 {
            admissible.check(&name, value).map_err(ModelError::error)?;
        }
        if in_block(vr::THRUSTER_HEALTH, 8) && !(0.0..=1.0).contains(&value) {
            return Err(ModelError::error(format!(
                "thruster_health[{}] must be in [0, 1], got {value}",
                vr - vr::THRUSTER_HEALTH + 1
            )));
        }
        Ok(())
    }

    fn check_integer(&self, vr: u32, value: i32) -> ModelResult<()> {
        fmi_shell::check_integer_on_copy(self, vr, value)
    }

    fn max_step_size(&self) -> f64 {
        region_control::controller::MAX_STEP
    }

    fn get_integer(&mut self, vr: u32) -> ModelResult<i32> {
        match vr {
            vr::REFERENCE => Ok(self.reference),
            vr::ALLOCATOR => Ok(self.allocator),
            vr::LAW => Ok(self.law.index()),
            vr::ALLOCATION_STATUS => {
                self.refresh_outputs()?;
                Ok(self.allocation_status)
            }
            _ => Err(ModelError::error(format!("no Integer variable with value reference {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult<()> {
        match vr {
            vr::REFERENCE if (0..=1).contains(&value) => {
                self.reference = value;
                self.controller = None;
                self.outputs_stale = true;
                Ok(())
            }
            vr::REFERENCE => Err(ModelError::error(format!(
                "reference must be 0 (inputs) or 1 (scenario path), got {value}"
            ))),
            vr::ALLOCATOR => {
                AllocatorKind::from_i32(value).map_err(ModelError::error)?;
                self.allocator = value;
                self.controller = None;
                self.outputs_stale = true;
                Ok(())
            }
            vr::LAW => {
                self.law = LawKind::from_i32(value).map_err(ModelError::error)?;
                self.controller = None;
                self.outputs_stale = true;
                Ok(())
            }
            _ => Err(ModelError::error(format!("Integer variable {vr} cannot be set"))),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> ModelResult<bool> {
        if vr != vr::INSIDE_REGION {
            return Err(ModelError::error(format!(
                "no Boolean variable with value reference {vr}"
            )));
        }
        self.refresh_outputs()?;
        Ok(self.inside_region)
    }

    fn exit_initialization(&mut self, start_time: f64) -> ModelResult<()> {
        self.time = start_time;
        self.controller = Some(self.build_controller()?);
        self.outputs_stale = true;
        self.refresh_outputs()
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        let inputs = self.inputs();
        let controller = self.controller()?;
        let before = controller.theta_hat;
        controller.advance(t, h, &inputs).map_err(ModelError::error)?;
        if controller.theta_hat.iter().any(|v| !v.is_finite()) {
            controller.theta_hat = before;
            return Err(ModelError::error(format!(
                "theta_hat diverged in the step from t = {t} with h = {h}"
            )));
        }
        self.time = t + h;
        // The outputs at t + h are computed when first read: a master sets new inputs before it
        // reads, so refreshing here would evaluate the law once more for nothing.
        self.outputs_stale = true;
        Ok(())
    }

    fn drain_messages(&mut self, sink: &mut dyn FnMut(Message)) {
        for m in self.messages.drain(..) {
            sink(m);
        }
    }

    fn serialize(&self) -> ModelResult<Vec<u8>> {
        let theta_hat = self.controller.as_ref().map(|c| c.theta_hat);
        let mut out = Vec::with_capacity(8 * (vr::N_VR + 16));
        for v in &self.reals {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.time.to_le_bytes());
        out.extend_from_slice(&self.reference.to_le_bytes());
        out.push(theta_hat.is_some() as u8);
        for v in theta_hat.unwrap_or_default().iter() {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&(self.reported_status as i32).to_le_bytes());
        out.extend_from_slice(&self.allocator.to_le_bytes());
        let memory = self.controller.as_ref().map(|c| c.allocator().memory()).unwrap_or_default();
        out.extend_from_slice(&(memory.len() as u32).to_le_bytes());
        for v in &memory {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.law.index().to_le_bytes());
        for v in self.controller.as_ref().map(|c| c.w_hat).unwrap_or_default().iter() {
            out.extend_from_slice(&v.to_le_bytes());
        }
        Ok(out)
    }

    fn deserialize(bytes: &[u8]) -> ModelResult<Self> {
        // Fixed part, then the allocator's memory: a u32 count and that many f64.
        // Fixed part, the allocator's memory (a u32 count and that many f64), then law 1's part:
        // the law (i32) and ŵ (3 f64).
        let fixed = 8 * vr::N_VR + 8 + 4 + 1 + 8 * N_THETA + 4 + 4 + 4;
        let count = if bytes.len() >= fixed {
            u32::from_le_bytes(bytes[fixed - 4..fixed].try_into().expect("4 bytes")) as usize
        } else {
            0
        };
        let expected = fixed + 8 * count + 4 + 8 * 3;
        if bytes.len() != expected {
            return Err(ModelError::error(format!(
                "serialized controller state has {} bytes, expected {expected}",
                bytes.len()
            )));
        }
        let f64_at = |i: usize| f64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
        let i32_at = |i: usize| i32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
        let mut m = Self::new();
        for (k, slot) in m.reals.iter_mut().enumerate() {
            *slot = f64_at(8 * k);
        }
        let mut at = 8 * vr::N_VR;
        m.time = f64_at(at);
        at += 8;
        m.reference = i32_at(at);
        at += 4;
        let initialized = bytes[at] == 1;
        at += 1;
        let theta_hat = Theta::from_fn(|i, _| f64_at(at + 8 * i));
        at += 8 * N_THETA;
        m.reported_status =
            AllocationStatus::from_i32(i32_at(at)).unwrap_or(AllocationStatus::NoHealthyThruster);
        at += 4;
        m.allocator = i32_at(at);
        at += 8;
        let memory: Vec<f64> = (0..count).map(|k| f64_at(at + 8 * k)).collect();
        at += 8 * count;
        m.law = LawKind::from_i32(i32_at(at)).map_err(ModelError::error)?;
        at += 4;
        let w_hat = Vec3::from_fn(|i, _| f64_at(at + 8 * i));
        checks::restored(
            &m,
            &[
                ("theta_hat", theta_hat.as_slice()),
                ("allocator memory", &memory),
                ("disturbance_hat", w_hat.as_slice()),
            ],
        )?;
        if initialized {
            let mut c = m.build_controller()?;
            c.theta_hat = theta_hat;
            c.w_hat = w_hat;
            c.allocator_mut().restore(&memory).map_err(ModelError::error)?;
            m.controller = Some(c);
        }
        Ok(m)
    }
}
