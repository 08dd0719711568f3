//! One FMU instance: the model with its clock and state, plus what the environment handed
//! over at fmi2Instantiate (callbacks, name, logging switches).

use std::ffi::CString;

use super::state::{allowed, Call, State};
use super::types::*;
use crate::logging::{category_for, LogFilter};
use crate::{Message, Model, Status};

/// Tells a pointer to an instance of this shell from an arbitrary one (cheap sanity check,
/// it cannot make a dangling pointer safe).
pub(crate) const INSTANCE_TAG: u64 = 0x4f44_494e_464d_4932; // "ODINFMI2"

/// What fmi2GetFMUstate saves: everything that changes while simulating.
pub type Core<M> = crate::shared::Core<M, State>;

pub struct Instance<M> {
    pub(crate) tag: u64,
    pub core: Core<M>,
    pub(crate) name: CString,
    pub(crate) callbacks: fmi2CallbackFunctions,
    pub filter: LogFilter,
}

pub(crate) use crate::shared::refusal::c_string;
pub use crate::shared::refusal::{CallResult, Refusal};

impl<M: Model> Instance<M> {
    pub fn new(name: &str, callbacks: fmi2CallbackFunctions, logging_on: bool) -> Self {
        Self { tag: INSTANCE_TAG, core: Core::fresh(), name: c_string(name), callbacks, filter: LogFilter::new(logging_on) }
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
        logger(callbacks.componentEnvironment, name.as_ptr(), fmi2Status::from(status), category.as_ptr(), c"%s".as_ptr(), text.as_ptr());
    }
}

impl<M: Model> crate::shared::Guarded for Instance<M> {
    type State = State;
    fn state(&self) -> State {
        self.core.state
    }
    fn set_state(&mut self, state: State) {
        self.core.state = state;
    }
    fn filter(&self) -> &LogFilter {
        &self.filter
    }
    fn log(&self, status: Status, category: &str, text: &str) {
        Instance::log(self, status, category, text)
    }
    fn drain_model_messages(&mut self) {
        Instance::drain_model_messages(self)
    }
}
