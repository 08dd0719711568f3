//! Two builds of the same FMU, one step recipe, one process: how much slower (or faster) is the
//! `AFTER` build than the `BEFORE` build? For the controller a whole master step (set η, ν, the
//! health and η_d with its two derivatives; get F_th; fmi2DoStep 0.01 s), for the plant a whole
//! plant step (set F_th; fmi2DoStep 0.01 s; get η and ν). The inputs drift from step to step as
//! in a closed loop, so no cache makes a step free. Each round times a block of steps of one
//! build, then the same block of the other, alternating which goes first, so a change of machine
//! load hits both; the medians and the median of the per-round ratios are printed
//! (docs/performance.md, "Before and after").
//!
//! `BEFORE_CONTROLLER=old.fmu AFTER_CONTROLLER=new.fmu BEFORE_PLANT=old.fmu AFTER_PLANT=new.fmu
//! cargo bench -p fmi-shell --bench fmu_before_after` (also ROUNDS, STEPS). Each path defaults
//! to the build in `target/fmu/` (a ratio of 1 then, up to noise). Value references are looked
//! up by name in each FMU's own modelDescription.xml, so builds whose tables differ compare.

use std::collections::HashMap;
use std::ffi::{c_char, c_void, CString};
use std::io::Read;
use std::time::Instant;

use fmi_shell::fmi2::types::*;

unsafe extern "C" fn quiet(_: *mut c_void, _: *const c_char, _: fmi2Status, _: *const c_char, _: *const c_char, _: *const c_char) {}

type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;

/// One initialised instance of one build, with its value references by name.
struct Instance {
    _lib: libloading::Library,
    c: fmi2Component,
    vr: HashMap<String, u32>,
    set: SetReal,
    get: GetReal,
    step: DoStep,
    time: f64,
}

impl Instance {
    /// Unzips `fmu`, dlopens its linux64 binary and takes an instance to stepComplete.
    fn new(fmu: &str) -> Instance {
        let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{fmu}: {e}; run `cargo xtask fmu` first"));
        let mut zip = zip::ZipArchive::new(file).expect("a zip archive");
        let mut xml = String::new();
        zip.by_name("modelDescription.xml").unwrap().read_to_string(&mut xml).unwrap();
        let attr = |s: &str, name: &str| s.split(&format!("{name}=\"")).nth(1).and_then(|s| s.split('"').next()).map(str::to_owned);
        let guid = CString::new(attr(&xml, "guid").expect("a guid")).unwrap();
        let id = attr(&xml, "modelIdentifier").expect("a modelIdentifier");
        let vr = xml.split("<ScalarVariable").skip(1).filter_map(|v| Some((attr(v, "name")?, attr(v, "valueReference")?.parse().ok()?))).collect();
        let mut bytes = Vec::new();
        zip.by_name(&format!("binaries/linux64/{id}.so")).unwrap().read_to_end(&mut bytes).unwrap();
        // A name per build: dlopen would hand back the first library for a second equal path.
        static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let so = std::env::temp_dir().join(format!("before-after-{}-{n}-{id}.so", std::process::id()));
        std::fs::write(&so, bytes).unwrap();
        // SAFETY: our own FMU binaries; the signatures are those of the official FMI 2.0 headers.
        unsafe {
            let lib = libloading::Library::new(&so).unwrap();
            // KEEP_UNPACKED=1 leaves the library on disk, for a profiler to read its symbols.
            if std::env::var_os("KEEP_UNPACKED").is_none() {
                std::fs::remove_file(&so).ok();
            }
            type Inst = unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
            let inst: Inst = *lib.get(b"fmi2Instantiate\0").unwrap();
            let setup: unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status = *lib.get(b"fmi2SetupExperiment\0").unwrap();
            let enter: unsafe extern "C" fn(fmi2Component) -> fmi2Status = *lib.get(b"fmi2EnterInitializationMode\0").unwrap();
            let exit: unsafe extern "C" fn(fmi2Component) -> fmi2Status = *lib.get(b"fmi2ExitInitializationMode\0").unwrap();
            type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, *const c_char);
            let logger = std::mem::transmute::<Fixed, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(quiet);
            let cb = Box::leak(Box::new(fmi2CallbackFunctions {
                logger: Some(logger),
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: std::ptr::null_mut(),
            }));
            let c = inst(c"bench".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), cb, 0, 0);
            assert!(!c.is_null(), "{fmu}: fmi2Instantiate failed");
            assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
            assert_eq!(enter(c), fmi2Status::fmi2OK);
            assert_eq!(exit(c), fmi2Status::fmi2OK);
            let set: SetReal = *lib.get(b"fmi2SetReal\0").unwrap();
            let get: GetReal = *lib.get(b"fmi2GetReal\0").unwrap();
            let step: DoStep = *lib.get(b"fmi2DoStep\0").unwrap();
            Instance { _lib: lib, c, vr, set, get, step, time: 0.0 }
        }
    }

    /// The value references of `name[1..=n]`.
    fn vrs(&self, name: &str, n: usize) -> Vec<u32> {
        (1..=n).map(|i| *self.vr.get(&format!("{name}[{i}]")).unwrap_or_else(|| panic!("no variable {name}[{i}]"))).collect()
    }
}

/// The work of one step, given the step's index (for the drifting inputs).
trait Recipe {
    fn step(&mut self, k: usize);
}

/// A master step of the controller: 38 inputs set, F_th read, the step taken.
struct ControllerStep {
    i: Instance,
    inputs: Vec<u32>,
    f_th: Vec<u32>,
}

impl ControllerStep {
    fn new(fmu: &str) -> Self {
        let i = Instance::new(fmu);
        let mut inputs = i.vrs("eta", 6);
        for (name, n) in [("nu", 6), ("thruster_health", 8), ("eta_d", 6), ("eta_d_dot", 6), ("eta_d_ddot", 6)] {
            inputs.extend(i.vrs(name, n));
        }
        let f_th = i.vrs("F_th", 8);
        ControllerStep { i, inputs, f_th }
    }
}

impl Recipe for ControllerStep {
    fn step(&mut self, k: usize) {
        // Off the path (the region error works) and moving, healthy thrusters, a moving reference.
        let s = (k as f64 * 0.01).sin();
        let mut x = [0.0f64; 38];
        for (j, v) in x.iter_mut().enumerate().take(12) {
            *v = 0.05 * (j as f64 + 1.0) * (1.0 + 0.1 * s);
        }
        x[12..20].fill(1.0);
        x[20] = 1.5 + 0.1 * s;
        x[22] = -1.2;
        x[26] = 0.05;
        let y = &mut [0.0f64; 8];
        let i = &mut self.i;
        // SAFETY: the arrays outlive the calls and have the lengths passed.
        unsafe {
            assert_eq!((i.set)(i.c, self.inputs.as_ptr(), 38, x.as_ptr()), fmi2Status::fmi2OK);
            assert_eq!((i.get)(i.c, self.f_th.as_ptr(), 8, y.as_mut_ptr()), fmi2Status::fmi2OK);
            assert_eq!((i.step)(i.c, i.time, 0.01, 1), fmi2Status::fmi2OK);
        }
        i.time += 0.01;
    }
}

/// A plant step: 8 thrust commands set, the step taken, η and ν read.
struct PlantStep {
    i: Instance,
    f_th: Vec<u32>,
    outputs: Vec<u32>,
}

impl PlantStep {
    fn new(fmu: &str) -> Self {
        let i = Instance::new(fmu);
        let f_th = i.vrs("F_th", 8);
        let mut outputs = i.vrs("eta", 6);
        outputs.extend(i.vrs("nu", 6));
        PlantStep { i, f_th, outputs }
    }
}

impl Recipe for PlantStep {
    fn step(&mut self, k: usize) {
        // Small alternating commands: the vehicle wanders about its start, never far.
        let s = (k as f64 * 0.05).sin();
        let f: [f64; 8] = std::array::from_fn(|j| 2.0 * s * if j % 2 == 0 { 1.0 } else { -1.0 });
        let y = &mut [0.0f64; 12];
        let i = &mut self.i;
        // SAFETY: as above.
        unsafe {
            assert_eq!((i.set)(i.c, self.f_th.as_ptr(), 8, f.as_ptr()), fmi2Status::fmi2OK);
            assert_eq!((i.step)(i.c, i.time, 0.01, 1), fmi2Status::fmi2OK);
            assert_eq!((i.get)(i.c, self.outputs.as_ptr(), 12, y.as_mut_ptr()), fmi2Status::fmi2OK);
        }
        i.time += 0.01;
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Mean seconds per step over a block of `n` steps starting at step `k`.
fn block(r: &mut dyn Recipe, k: &mut usize, n: usize) -> f64 {
    let t0 = Instant::now();
    for _ in 0..n {
        r.step(*k);
        *k += 1;
    }
    t0.elapsed().as_secs_f64() / n as f64
}

fn compare(what: &str, before: &mut dyn Recipe, after: &mut dyn Recipe, rounds: usize, steps: usize) {
    let (mut kb, mut ka) = (0, 0);
    block(before, &mut kb, steps);
    block(after, &mut ka, steps);
    let (mut tb, mut ta, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for r in 0..rounds {
        let (b, a) = if r % 2 == 0 {
            let b = block(before, &mut kb, steps);
            (b, block(after, &mut ka, steps))
        } else {
            let a = block(after, &mut ka, steps);
            (block(before, &mut kb, steps), a)
        };
        tb.push(b);
        ta.push(a);
        ratios.push(a / b);
    }
    println!(
        "{what}: before {:.3} µs, after {:.3} µs per step (medians of {rounds} rounds of {steps}); after / before {:.3} (per-round ratios {:.3}..{:.3})",
        median(tb) * 1e6,
        median(ta) * 1e6,
        median(ratios.clone()),
        ratios.iter().cloned().fold(f64::INFINITY, f64::min),
        ratios.iter().cloned().fold(0.0, f64::max),
    );
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --benches` passes nothing: run briefly then.
    let quick = !std::env::args().any(|a| a == "--bench");
    let env = |name: &str, default: usize| std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default);
    let (rounds, steps) = if quick { (2, 20) } else { (env("ROUNDS", 30), env("STEPS", 1000)) };
    let dir = format!("{}/../target/fmu", env!("CARGO_MANIFEST_DIR"));
    let path = |var: &str, file: &str| std::env::var(var).unwrap_or_else(|_| format!("{dir}/{file}"));
    let (cb, ca) = (path("BEFORE_CONTROLLER", "OdinRegionController.fmu"), path("AFTER_CONTROLLER", "OdinRegionController.fmu"));
    let (pb, pa) = (path("BEFORE_PLANT", "OdinPlant.fmu"), path("AFTER_PLANT", "OdinPlant.fmu"));
    println!("controller: before {cb}, after {ca}\nplant: before {pb}, after {pa}");
    compare("controller master step", &mut ControllerStep::new(&cb), &mut ControllerStep::new(&ca), rounds, steps);
    compare("plant step", &mut PlantStep::new(&pb), &mut PlantStep::new(&pa), rounds, steps);
}
