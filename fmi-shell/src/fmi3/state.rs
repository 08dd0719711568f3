//! The co-simulation state machine of FMI 3.0 (section 4.2, the states this FMU can be in
//! and which function may be called in each).
//!
//! The FMU declares `hasEventMode="false"`, `providesIntermediateUpdate="false"` and has no
//! structural parameters, so Configuration Mode, Reconfiguration Mode, Event Mode and
//! Intermediate Update Mode are never entered: the functions that would enter them are
//! refused in every state, and the states are not represented. `StepDiscarded` is where a
//! step the model discarded leaves the instance (time not advanced, `lastSuccessfulTime`
//! says where it is); `Error` and `Fatal` are where fmi3Error and fmi3Fatal of a model call
//! leave it, with what the standard still allows there.

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepMode,
    StepDiscarded,
    Terminated,
    Error,
    Fatal,
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepMode => "StepMode",
            State::StepDiscarded => "StepDiscarded",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        })
    }
}

impl crate::shared::MachineState for State {
    const INSTANTIATED: Self = State::Instantiated;
    const FATAL: Self = State::Fatal;
    const SNAPSHOT_TAG: u64 = crate::shared::snapshot::TAG_FMI3;
    fn to_byte(self) -> u8 {
        self as u8
    }
    fn from_byte(b: u8) -> Option<State> {
        use State::*;
        [Instantiated, InitializationMode, StepMode, StepDiscarded, Terminated, Error, Fatal].get(b as usize).copied()
    }
}

/// The functions whose permission depends on the state (fmi3GetVersion takes no instance,
/// the three fmi3Instantiate* create one).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    /// fmi3SetFMUState, fmi3FreeFMUState and the serialization functions.
    UseFmuState,
    DoStep,
    /// fmi3EnterStepMode: only from Event Mode, which this FMU never enters.
    EnterStepMode,
    /// Functions of features this FMU declares it does not have (derivatives, dependencies,
    /// clocks, Event Mode, Configuration Mode, Model Exchange): refused with the reason in
    /// every state, checked against the state first so that a call in Fatal says so.
    NotProvided,
}

/// Whether the standard allows `call` in `state`.
///
/// Deviation (as in the FMI 2.0 adapter): fmi3FreeInstance is also accepted in `Fatal`, so
/// that an importer can release the memory after a caught panic.
pub fn allowed(call: Call, state: State) -> bool {
    use Call::*;
    use State::*;
    match call {
        SetDebugLogging | Reset | UseFmuState | NotProvided => state != Fatal,
        FreeInstance => true,
        EnterInitializationMode => state == Instantiated,
        ExitInitializationMode => state == InitializationMode,
        Terminate => matches!(state, StepMode | StepDiscarded),
        Get => matches!(state, InitializationMode | StepMode | StepDiscarded | Terminated | Error),
        // Which variables may be set in which of these states is decided per variable.
        Set => matches!(state, Instantiated | InitializationMode | StepMode),
        // "fmi3GetFMUState must not be called" after fmi3Error (FMI 3.0, 2.2.3).
        GetFmuState => !matches!(state, Error | Fatal),
        DoStep => state == StepMode,
        EnterStepMode => false,
    }
}
