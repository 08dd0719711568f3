//! The co-simulation state machine of FMI 2.0.x (section 4.2.4, the table of which function
//! may be called in which state). `stepInProgress` never occurs: every fmi2DoStep is
//! synchronous, so it is not represented.

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        })
    }
}

impl crate::shared::MachineState for State {
    const INSTANTIATED: Self = State::Instantiated;
    const FATAL: Self = State::Fatal;
    const SNAPSHOT_TAG: u64 = crate::shared::snapshot::TAG_FMI2;
    fn to_byte(self) -> u8 {
        self as u8
    }
    fn from_byte(b: u8) -> Option<State> {
        use State::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error, Fatal].get(b as usize).copied()
    }
}

/// The functions whose permission depends on the state (fmi2GetTypesPlatform and
/// fmi2GetVersion take no instance; fmi2Instantiate creates one).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

/// Whether the standard allows `call` in `state`.
///
/// Deviation: fmi2FreeInstance is also accepted in `fatal`, so that an environment can
/// release the memory after a caught panic (the instance is only dropped, no model code runs
/// beyond `Drop`).
pub fn allowed(call: Call, state: State) -> bool {
    use Call::*;
    use State::*;
    match call {
        SetDebugLogging => state != Fatal,
        FreeInstance => true,
        SetupExperiment | EnterInitializationMode => state == Instantiated,
        ExitInitializationMode => state == InitializationMode,
        Terminate => matches!(state, StepComplete | StepFailed),
        Reset | FmuState => state != Fatal,
        Get | GetDirectionalDerivative => !matches!(state, Instantiated | Fatal),
        // Which variables may be set in which of these states is decided per variable.
        Set | SetRealInputDerivatives => matches!(state, Instantiated | InitializationMode | StepComplete),
        GetRealOutputDerivatives => matches!(state, StepComplete | StepFailed | StepCanceled | Terminated | Error),
        DoStep => state == StepComplete,
        // Only in stepInProgress, which a synchronous FMU never enters.
        CancelStep => false,
        GetStatus => matches!(state, StepComplete | StepFailed | Terminated),
    }
}
