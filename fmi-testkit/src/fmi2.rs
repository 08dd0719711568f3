//! The FMI 2.0 functions of a packaged FMU, resolved once, and the callbacks an importer
//! passes to fmi2Instantiate.

use std::ffi::{c_char, c_void, CString};

use fmi_shell::fmi2::types::*;

use crate::fmu::{attr, Platform, Unpacked};

type S = fmi2Status;
type C = fmi2Component;
type Vr = fmi2ValueReference;

/// Every fmi2 function of the co-simulation interface, with the signatures of
/// `fmi2FunctionTypes.h` (the exports are checked against it by `tests/test_fmi_header.py`).
pub struct Api {
    pub fmu: Unpacked,
    pub guid: CString,
    pub instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C,
    pub free_instance: unsafe extern "C" fn(C),
    pub set_debug_logging: unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> S,
    pub setup_experiment: unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> S,
    pub enter_init: unsafe extern "C" fn(C) -> S,
    pub exit_init: unsafe extern "C" fn(C) -> S,
    pub terminate: unsafe extern "C" fn(C) -> S,
    pub reset: unsafe extern "C" fn(C) -> S,
    pub get_real: unsafe extern "C" fn(C, *const Vr, usize, *mut f64) -> S,
    pub get_integer: unsafe extern "C" fn(C, *const Vr, usize, *mut i32) -> S,
    pub get_boolean: unsafe extern "C" fn(C, *const Vr, usize, *mut i32) -> S,
    pub get_string: unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2String) -> S,
    pub set_real: unsafe extern "C" fn(C, *const Vr, usize, *const f64) -> S,
    pub set_integer: unsafe extern "C" fn(C, *const Vr, usize, *const i32) -> S,
    pub set_boolean: unsafe extern "C" fn(C, *const Vr, usize, *const i32) -> S,
    pub set_string: unsafe extern "C" fn(C, *const Vr, usize, *const fmi2String) -> S,
    pub get_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> S,
    pub set_state: unsafe extern "C" fn(C, fmi2FMUstate) -> S,
    pub free_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> S,
    pub state_size: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> S,
    pub serialize: unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> S,
    pub deserialize: unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> S,
    pub directional: unsafe extern "C" fn(C, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> S,
    pub set_input_der: unsafe extern "C" fn(C, *const Vr, usize, *const i32, *const f64) -> S,
    pub get_output_der: unsafe extern "C" fn(C, *const Vr, usize, *const i32, *mut f64) -> S,
    pub do_step: unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> S,
    pub cancel_step: unsafe extern "C" fn(C) -> S,
    pub get_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut S) -> S,
    pub get_real_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> S,
    pub get_integer_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> S,
    pub get_boolean_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> S,
    pub get_string_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> S,
}

impl Api {
    /// The FMI 2.0 FMU at `path` (see [`crate::fmu::fmu_path`]).
    pub fn load(path: impl Into<std::path::PathBuf>) -> Api {
        let fmu = Unpacked::open(path, Platform::Linux64);
        let guid = CString::new(attr(&fmu.xml, "guid").expect("a guid attribute")).expect("no NUL in the GUID");
        // SAFETY: the signatures are those of fmi2FunctionTypes.h.
        unsafe {
            Api {
                guid,
                instantiate: fmu.symbol("fmi2Instantiate"),
                free_instance: fmu.symbol("fmi2FreeInstance"),
                set_debug_logging: fmu.symbol("fmi2SetDebugLogging"),
                setup_experiment: fmu.symbol("fmi2SetupExperiment"),
                enter_init: fmu.symbol("fmi2EnterInitializationMode"),
                exit_init: fmu.symbol("fmi2ExitInitializationMode"),
                terminate: fmu.symbol("fmi2Terminate"),
                reset: fmu.symbol("fmi2Reset"),
                get_real: fmu.symbol("fmi2GetReal"),
                get_integer: fmu.symbol("fmi2GetInteger"),
                get_boolean: fmu.symbol("fmi2GetBoolean"),
                get_string: fmu.symbol("fmi2GetString"),
                set_real: fmu.symbol("fmi2SetReal"),
                set_integer: fmu.symbol("fmi2SetInteger"),
                set_boolean: fmu.symbol("fmi2SetBoolean"),
                set_string: fmu.symbol("fmi2SetString"),
                get_state: fmu.symbol("fmi2GetFMUstate"),
                set_state: fmu.symbol("fmi2SetFMUstate"),
                free_state: fmu.symbol("fmi2FreeFMUstate"),
                state_size: fmu.symbol("fmi2SerializedFMUstateSize"),
                serialize: fmu.symbol("fmi2SerializeFMUstate"),
                deserialize: fmu.symbol("fmi2DeSerializeFMUstate"),
                directional: fmu.symbol("fmi2GetDirectionalDerivative"),
                set_input_der: fmu.symbol("fmi2SetRealInputDerivatives"),
                get_output_der: fmu.symbol("fmi2GetRealOutputDerivatives"),
                do_step: fmu.symbol("fmi2DoStep"),
                cancel_step: fmu.symbol("fmi2CancelStep"),
                get_status: fmu.symbol("fmi2GetStatus"),
                get_real_status: fmu.symbol("fmi2GetRealStatus"),
                get_integer_status: fmu.symbol("fmi2GetIntegerStatus"),
                get_boolean_status: fmu.symbol("fmi2GetBooleanStatus"),
                get_string_status: fmu.symbol("fmi2GetStringStatus"),
                fmu,
            }
        }
    }

    /// A co-simulation instance that logs nothing, through setup (start 0), initialization
    /// and its end: ready to step. Panics if a call fails.
    pub fn initialized(&self, name: &std::ffi::CStr) -> C {
        // The callbacks must outlive the instance: the shell keeps a copy, and the logger they
        // point to is a static function.
        let cb = Box::leak(Box::new(quiet_callbacks()));
        // SAFETY: the arguments are valid C strings and callbacks; the instance is ours.
        unsafe {
            let c = (self.instantiate)(name.as_ptr(), fmi2Type::fmi2CoSimulation, self.guid.as_ptr(), std::ptr::null(), cb, fmi2False, fmi2False);
            assert!(!c.is_null(), "{}: fmi2Instantiate failed", self.fmu.model_identifier);
            assert_eq!((self.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), S::fmi2OK);
            assert_eq!((self.enter_init)(c), S::fmi2OK);
            assert_eq!((self.exit_init)(c), S::fmi2OK);
            c
        }
    }
}

/// A logger with the fixed arguments of `fmi2CallbackLogger` and the one vararg the shell
/// passes (the message, after the format "%s").
pub type FixedLogger = unsafe extern "C" fn(*mut c_void, *const c_char, S, *const c_char, *const c_char, *const c_char);

/// `fmi2CallbackFunctions` around `logger`, with `environment` as componentEnvironment.
pub fn callbacks(logger: FixedLogger, environment: *mut c_void) -> fmi2CallbackFunctions {
    // SAFETY: on the SysV x86-64 ABI a pointer vararg travels like a fixed argument; the shell
    // always passes exactly one, the message.
    let logger = unsafe { std::mem::transmute::<FixedLogger, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, S, fmi2String, fmi2String, ...)>(logger) };
    fmi2CallbackFunctions { logger: Some(logger), allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: environment }
}

unsafe extern "C" fn quiet(_: *mut c_void, _: *const c_char, _: S, _: *const c_char, _: *const c_char, _: *const c_char) {}

/// Callbacks whose logger drops every message (benches).
pub fn quiet_callbacks() -> fmi2CallbackFunctions {
    callbacks(quiet, std::ptr::null_mut())
}
