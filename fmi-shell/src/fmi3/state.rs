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

crate::shared::machine::machine_states! {
    pub enum State {
        Instantiated => "Instantiated",
        InitializationMode => "InitializationMode",
        StepMode => "StepMode",
        StepDiscarded => "StepDiscarded",
        Terminated => "Terminated",
        Error => "Error",
        Fatal => "Fatal",
    }
    instantiated: Instantiated, initialization: InitializationMode, fatal: Fatal, tag: crate::shared::snapshot::TAG_FMI3,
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
