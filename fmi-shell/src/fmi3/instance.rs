//! One FMI 3.0 instance: the shared [`Core`] with this adapter's states, plus what the
//! importer handed over at fmi3InstantiateCoSimulation (environment, logMessage, logging
//! switches) and the model's FMI 3.0 variable view. The instance name is not kept: FMI 3.0's
//! logMessage has no name argument (the environment pointer identifies the instance).

use super::arrays::View;
use super::state::{allowed, Call, State};
use super::types::*;
use crate::logging::{category_for, LogFilter};
use crate::shared::refusal::c_string;
use crate::shared::{CallResult, Refusal};
use crate::{Message, Model, Status};

/// Tells a pointer to an FMI 3.0 instance of this shell from an arbitrary one (and from an
/// FMI 2.0 instance of the same library, whose tag is "ODINFMI2").
pub(crate) const INSTANCE_TAG: u64 = 0x4f44_494e_464d_4933; // "ODINFMI3"

pub type Core<M> = crate::shared::Core<M, State>;

pub struct Instance<M: 'static> {
    pub(crate) tag: u64,
    pub core: Core<M>,
    pub(crate) environment: fmi3InstanceEnvironment,
    pub(crate) log_message: fmi3LogMessageCallback,
    pub filter: LogFilter,
    pub view: &'static View,
}

impl<M: Model> Instance<M> {
    pub fn new(environment: fmi3InstanceEnvironment, log_message: fmi3LogMessageCallback, logging_on: bool) -> Self {
        Self {
            tag: INSTANCE_TAG,
            core: Core::fresh(),
            environment,
            log_message,
            filter: LogFilter::new(logging_on),
            view: View::of::<M>(),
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
        if self.filter.passes(status, category) {
            log_raw(self.log_message, self.environment, status, category, text);
        }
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

/// Calls the importer's logMessage (not variadic in FMI 3.0: the text is passed as is).
/// A NULL logMessage means the importer does not want messages.
pub(crate) fn log_raw(log_message: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment, status: Status, category: &str, text: &str) {
    let Some(log) = log_message else { return };
    let category = c_string(category);
    let text = c_string(text);
    // SAFETY: the importer promises logMessage stays callable for the life of the
    // instance; both strings outlive the call.
    unsafe { log(environment, fmi3Status::from(status), category.as_ptr(), text.as_ptr()) }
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
