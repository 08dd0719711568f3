//! One FMU instance: the model with its clock and state, plus what the environment handed
//! over at fmi2Instantiate (callbacks, name, logging switches).

use std::ffi::CString;

use super::state::{allowed, Call, State};
use super::types::*;
use crate::logging::{category_for, LogFilter};
use crate::{Message, Model, ModelError, Status};

/// Tells a pointer to an instance of this shell from an arbitrary one (cheap sanity check,
/// it cannot make a dangling pointer safe).
pub(crate) const INSTANCE_TAG: u64 = 0x4f44_494e_464d_4932; // "ODINFMI2"

/// What fmi2GetFMUstate saves: everything that changes while simulating.
#[derive(Clone, Debug)]
pub struct Core<M> {
    pub model: M,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub state: State,
}

impl<M: Model> Core<M> {
    pub fn fresh() -> Self {
        let start = M::info().default_experiment.0;
        Self { model: M::new(), time: start, start_time: start, stop_time: None, state: State::Instantiated }
    }
}

pub struct Instance<M> {
    pub(crate) tag: u64,
    pub core: Core<M>,
    pub(crate) name: CString,
    pub(crate) callbacks: fmi2CallbackFunctions,
    pub filter: LogFilter,
}

/// Why a call was refused, with the status to return; logged by the entry point.
#[derive(Debug)]
pub struct Refusal {
    pub status: Status,
    pub message: String,
}

impl Refusal {
    pub fn error(message: impl Into<String>) -> Self {
        Self { status: Status::Error, message: message.into() }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self { status: Status::Discard, message: message.into() }
    }
}

impl From<ModelError> for Refusal {
    fn from(e: ModelError) -> Self {
        // A model "error" with status OK would make the call look successful.
        let status = if e.status == Status::Ok { Status::Error } else { e.status };
        Self { status, message: e.message }
    }
}

pub type CallResult<T = ()> = Result<T, Refusal>;

/// A C string without interior NULs (they would truncate the message).
pub(crate) fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

impl<M: Model> Instance<M> {
    pub fn new(name: &str, callbacks: fmi2CallbackFunctions, logging_on: bool) -> Self {
        Self {
            tag: INSTANCE_TAG,
            core: Core::fresh(),
            name: c_string(name),
            callbacks,
            filter: LogFilter::new(logging_on),
        }
    }

    pub fn state(&self) -> State {
        self.core.state
    }

    /// Refuses `call` if the state does not allow it (the entry point prefixes the
    /// function's name to the message).
    pub fn check_state(&self, call: Call) -> CallResult {
        if allowed(call, self.core.state) {
            Ok(())
        } else {
            Err(Refusal::error(format!("not allowed in state {}", self.core.state)))
        }
    }

    pub fn log(&self, status: Status, category: &str, text: &str) {
        if !self.filter.passes(status, category) {
            return;
        }
        log_raw(&self.callbacks, &self.name, status, category, text);
    }

    /// Logs what the model queued during the last call.
    pub fn drain_model_messages(&mut self) {
        let mut queued: Vec<Message> = Vec::new();
        self.core.model.drain_messages(&mut |m| queued.push(m));
        for m in queued {
            let category = if crate::logging::is_category(m.category) { m.category } else { category_for(m.status) };
            self.log(m.status, category, &m.text);
        }
    }
}

/// Calls the environment's logger with format `"%s"` and `text` as the vararg.
pub(crate) fn log_raw(callbacks: &fmi2CallbackFunctions, name: &CString, status: Status, category: &str, text: &str) {
    let Some(logger) = callbacks.logger else { return };
    let category = c_string(category);
    let text = c_string(text);
    // SAFETY: the logger was checked non-null at instantiate and the environment promises it
    // stays callable for the life of the instance; all strings outlive the call.
    unsafe {
        logger(
            callbacks.componentEnvironment,
            name.as_ptr(),
            fmi2Status::from(status),
            category.as_ptr(),
            c"%s".as_ptr(),
            text.as_ptr(),
        );
    }
}
