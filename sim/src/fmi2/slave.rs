//! One instance of a co-simulation FMU, with the standard's calls as safe methods.

use super::library::Fmu;
use anyhow::{bail, Result};
use fmi_shell::fmi2::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2Status, fmi2String, fmi2True, fmi2Type,
};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::{Arc, Mutex};

/// A message the FMU logged.
#[derive(Clone, Debug, PartialEq)]
pub struct LogRecord {
    pub status: i32,
    pub category: String,
    pub message: String,
}

extern "C" {
    fn odin_sim_logger(
        env: *mut c_void, instance: fmi2String, status: fmi2Status, category: fmi2String,
        message: fmi2String, ...
    );
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// Called by the C shim with the formatted message; `env` is the instance's log.
#[no_mangle]
extern "C" fn odin_sim_log_sink(
    env: *mut c_void, _instance: *const c_char, status: c_int, category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    if env.is_null() {
        return;
    }
    // SAFETY: env is the `Mutex<Vec<LogRecord>>` boxed by the Slave, alive until fmi2FreeInstance.
    let log = unsafe { &*(env as *const Mutex<Vec<LogRecord>>) };
    if let Ok(mut log) = log.lock() {
        log.push(LogRecord { status, category: text(category), message: text(message) });
    }
}

pub struct Slave {
    fmu: Arc<Fmu>,
    component: fmi2Component,
    log: Box<Mutex<Vec<LogRecord>>>,
    _callbacks: Box<fmi2CallbackFunctions>,
    _name: CString,
}

// SAFETY: an FMI component may be used from another thread as long as calls are not concurrent,
// which `&mut self` guarantees.
unsafe impl Send for Slave {}

impl Slave {
    pub fn instantiate(fmu: Arc<Fmu>, name: &str) -> Result<Self> {
        let log: Box<Mutex<Vec<LogRecord>>> = Box::default();
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(odin_sim_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: &*log as *const Mutex<Vec<LogRecord>> as *mut c_void,
        });
        let name = CString::new(name)?;
        let guid = CString::new(fmu.description.guid.clone())?;
        let location = CString::new(format!("file://{}/resources", fmu.unpacked.display()))?;
        // SAFETY: all pointers outlive the instance (boxed in the Slave).
        let component = unsafe {
            (fmu.functions.instantiate)(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                location.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        let slave = Self { fmu, component, log, _callbacks: callbacks, _name: name };
        if slave.component.is_null() {
            bail!("fmi2Instantiate failed: {}", slave.messages());
        }
        Ok(slave)
    }

    pub fn fmu(&self) -> &Fmu {
        &self.fmu
    }

    /// Messages logged so far, joined, for error reports.
    pub fn messages(&self) -> String {
        self.log
            .lock()
            .map(|l| l.iter().map(|r| r.message.clone()).collect::<Vec<_>>().join("; "))
            .unwrap_or_default()
    }

    /// Takes the messages logged since the last call.
    pub fn take_log(&mut self) -> Vec<LogRecord> {
        self.log.lock().map(|mut l| std::mem::take(&mut *l)).unwrap_or_default()
    }

    fn check(&self, call: &str, status: fmi2Status) -> Result<()> {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            fmi2Status::fmi2Discard => bail!("{call} returned fmi2Discard: {}", self.messages()),
            fmi2Status(s) => bail!("{call} returned status {s}: {}", self.messages()),
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        let s = unsafe {
            (self.fmu.functions.setup_experiment)(
                self.component,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let s = unsafe { (self.fmu.functions.enter_init)(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let s = unsafe { (self.fmu.functions.exit_init)(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            (self.fmu.functions.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", s)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            (self.fmu.functions.get_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", s)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        let s = unsafe {
            (self.fmu.functions.set_integer)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_integer(&mut self, vr: u32) -> Result<i32> {
        let mut v = 0;
        let s = unsafe { (self.fmu.functions.get_integer)(self.component, &vr, 1, &mut v) };
        self.check("fmi2GetInteger", s)?;
        Ok(v)
    }

    pub fn get_boolean(&mut self, vr: u32) -> Result<bool> {
        let mut v = 0;
        let s = unsafe { (self.fmu.functions.get_boolean)(self.component, &vr, 1, &mut v) };
        self.check("fmi2GetBoolean", s)?;
        Ok(v != 0)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        let s = unsafe { (self.fmu.functions.do_step)(self.component, t, h, fmi2True) };
        self.check("fmi2DoStep", s)
    }

    /// fmi2Reset: back to the instantiated state with every start value, as a new instance would
    /// be (a campaign's worker reuses one instance for its runs). The messages logged before are
    /// dropped with the run they belonged to.
    pub fn reset(&mut self) -> Result<()> {
        self.take_log();
        let s = unsafe { (self.fmu.functions.reset)(self.component) };
        self.check("fmi2Reset", s)
    }

    pub fn terminate(&mut self) -> Result<()> {
        let s = unsafe { (self.fmu.functions.terminate)(self.component) };
        self.check("fmi2Terminate", s)
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate and is freed once.
        unsafe { (self.fmu.functions.free_instance)(self.component) };
    }
}
