//! fmi2Reset of a packaged FMU against a new instance: an instance that has been given
//! parameters and inputs and has stepped is reset, and from then on it must be a new instance of
//! the same library in every value and every step (a campaign's worker reuses one instance for
//! its runs on that promise).

use fmi_shell::fmi2::types::*;
use fmi_shell::{Causality, Start, Variable};

use crate::fmi2::{quiet_callbacks, Api};

type C = fmi2Component;

/// One value of an instance, as the FMU returned it (status and bits), for a bit-for-bit
/// comparison that tells −0.0 from 0.0 and compares NaN.
#[derive(Debug, PartialEq, Eq)]
enum Read {
    Real(fmi2Status, u64),
    Integer(fmi2Status, i32),
    Boolean(fmi2Status, fmi2Boolean),
}

/// What an FMU's reset test gives: its variable table and how to drive an instance.
pub struct ResetCase<'a> {
    pub api: &'a Api,
    /// The FMU's variable table (its model's `Model::variables`, the table its description
    /// was written from).
    pub variables: &'a [Variable],
    /// In initialization mode, before the run that the reset must undo: parameters and inputs
    /// away from their start values.
    pub perturb: &'a dyn Fn(&Api, C),
    /// In initialization mode, before the run compared step by step: the inputs both
    /// instances are given (the same calls on each).
    pub drive: &'a dyn Fn(&Api, C),
    /// Variables whose value the perturbed run must have moved from its start (so that a reset
    /// that restores nothing fails).
    pub moved: &'a [&'a str],
    pub steps: usize,
    pub h: f64,
}

/// A new instance, instantiated only.
fn instantiate(api: &Api, name: &std::ffi::CStr) -> C {
    // The callbacks must outlive the instance: the shell keeps a copy.
    let cb = Box::leak(Box::new(quiet_callbacks()));
    // SAFETY: valid C strings and callbacks; the instance is ours.
    let c = unsafe {
        (api.instantiate)(
            name.as_ptr(),
            fmi2Type::fmi2CoSimulation,
            api.guid.as_ptr(),
            std::ptr::null(),
            cb,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null(), "{}: fmi2Instantiate failed", api.fmu.model_identifier);
    c
}

fn ok(what: &str, s: fmi2Status) {
    assert_eq!(s, fmi2Status::fmi2OK, "{what}");
}

/// setupExperiment (start 0, no stop) and enterInitializationMode.
fn enter_initialization(api: &Api, c: C) {
    // SAFETY: a live instance in the instantiated state.
    unsafe {
        ok("fmi2SetupExperiment", (api.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        ok("fmi2EnterInitializationMode", (api.enter_init)(c));
    }
}

/// Every variable's value as the FMU returns it now.
fn read_all(api: &Api, c: C, variables: &[Variable]) -> Vec<Read> {
    variables
        .iter()
        .map(|v| {
            let vr = v.value_reference;
            // SAFETY: one value reference, one value.
            unsafe {
                match v.start {
                    Start::Real(_) => {
                        let mut x = 0.0;
                        let s = (api.get_real)(c, &vr, 1, &mut x);
                        Read::Real(s, x.to_bits())
                    }
                    Start::Integer(_) => {
                        let mut x = 0;
                        let s = (api.get_integer)(c, &vr, 1, &mut x);
                        Read::Integer(s, x)
                    }
                    Start::Boolean(_) => {
                        let mut x = 0;
                        let s = (api.get_boolean)(c, &vr, 1, &mut x);
                        Read::Boolean(s, x)
                    }
                }
            }
        })
        .collect()
}

/// The start value a parameter or an input declares, as [`read_all`] reads it when nothing was
/// set (an output's start may be computed over by initialization mode).
fn declared(v: &Variable) -> Option<Read> {
    let ok = fmi2Status::fmi2OK;
    if !matches!(v.causality, Causality::Parameter | Causality::Input) {
        return None;
    }
    match v.start {
        Start::Real(Some(x)) => Some(Read::Real(ok, x.to_bits())),
        Start::Integer(Some(x)) => Some(Read::Integer(ok, x)),
        Start::Boolean(Some(x)) => Some(Read::Boolean(ok, x as fmi2Boolean)),
        _ => None,
    }
}

fn step(api: &Api, c: C, t: f64, h: f64) {
    // SAFETY: a live, initialized instance.
    ok("fmi2DoStep", unsafe { (api.do_step)(c, t, h, fmi2True) });
}

fn names_of_differences(variables: &[Variable], a: &[Read], b: &[Read]) -> Vec<String> {
    variables
        .iter()
        .zip(a.iter().zip(b))
        .filter(|(_, (x, y))| x != y)
        .map(|(v, (x, y))| format!("{}: {x:?} against {y:?}", v.name))
        .collect()
}

impl ResetCase<'_> {
    /// The check: after `perturb`, a run of `steps` steps, fmi2Terminate and fmi2Reset, the
    /// instance reads every declared start value in initialization mode, as a new instance
    /// does, and then gives the new instance's values at every one of `steps` steps of `drive`.
    pub fn check(&self) {
        let (api, vars) = (self.api, self.variables);
        let reused = instantiate(api, c"reused");
        enter_initialization(api, reused);
        let at_start = read_all(api, reused, vars);
        (self.perturb)(api, reused);
        // SAFETY: a live instance in initialization mode.
        ok("fmi2ExitInitializationMode", unsafe { (api.exit_init)(reused) });
        for k in 0..self.steps {
            step(api, reused, k as f64 * self.h, self.h);
        }
        let moved = read_all(api, reused, vars);
        for name in self.moved {
            let i = vars.iter().position(|v| v.name == *name).expect(name);
            assert_ne!(moved[i], at_start[i], "{name} did not move in the run before the reset");
        }
        // SAFETY: a live instance after its steps.
        unsafe {
            ok("fmi2Terminate", (api.terminate)(reused));
            ok("fmi2Reset", (api.reset)(reused));
        }
        let fresh = instantiate(api, c"fresh");
        for c in [reused, fresh] {
            enter_initialization(api, c);
        }
        let (r, f) = (read_all(api, reused, vars), read_all(api, fresh, vars));
        let diff = names_of_differences(vars, &r, &f);
        assert!(diff.is_empty(), "after fmi2Reset, unlike a new instance: {diff:#?}");
        for (v, got) in vars.iter().zip(&r) {
            if let Some(start) = declared(v) {
                assert_eq!(got, &start, "{} after fmi2Reset: not its declared start", v.name);
            }
        }
        for c in [reused, fresh] {
            (self.drive)(api, c);
            // SAFETY: a live instance in initialization mode.
            ok("fmi2ExitInitializationMode", unsafe { (api.exit_init)(c) });
        }
        for k in 0..self.steps {
            for c in [reused, fresh] {
                step(api, c, k as f64 * self.h, self.h);
            }
            let (r, f) = (read_all(api, reused, vars), read_all(api, fresh, vars));
            let diff = names_of_differences(vars, &r, &f);
            assert!(diff.is_empty(), "step {k} after fmi2Reset, unlike a new instance: {diff:#?}");
        }
        // SAFETY: both instances are ours and freed once.
        unsafe {
            (api.free_instance)(reused);
            (api.free_instance)(fresh);
        }
    }
}
