//! FMI 3.0 doStep against FMI 2.0 doStep of the shipped controller FMUs, in one process:
//! `target/fmu/OdinRegionController.fmu` (fmi2DoStep) and `OdinRegionController3.fmu`
//! (fmi3DoStep), both built by `cargo xtask fmu` (this bench does not build them). Each round
//! times a block of steps of one instance, then the same block of the other, with the same
//! inputs, and alternates which goes first, so that a change of machine load hits both; the
//! medians over the rounds and their ratio are printed (docs/performance.md).
//!
//! `cargo bench -p fmi-shell --bench fmi3_do_step` (environment: ROUNDS, STEPS, and FMU_DIR
//! for FMUs elsewhere than `target/fmu`).

use std::ffi::{c_char, c_void, CString};
use std::io::Read;
use std::time::Instant;

use fmi_shell::fmi2::types::*;
use fmi_shell::fmi3::types::*;

unsafe extern "C" fn quiet(_: *mut c_void, _: *const c_char, _: fmi2Status, _: *const c_char, _: *const c_char, _: *const c_char) {}

/// The library and the GUID of a shipped FMU, the library written to a temporary file.
fn unpack(fmu: &str, so: &str) -> (std::path::PathBuf, CString) {
    let dir = std::env::var("FMU_DIR").unwrap_or_else(|_| format!("{}/../target/fmu", env!("CARGO_MANIFEST_DIR")));
    let path = format!("{dir}/{fmu}");
    let file = std::fs::File::open(&path).unwrap_or_else(|e| panic!("{path}: {e}; run `cargo xtask fmu` first"));
    let mut zip = zip::ZipArchive::new(file).expect("a zip archive");
    let mut xml = String::new();
    zip.by_name("modelDescription.xml").unwrap().read_to_string(&mut xml).unwrap();
    let token = xml.split("guid=\"").nth(1).or_else(|| xml.split("instantiationToken=\"").nth(1)).and_then(|s| s.split('"').next()).unwrap();
    let mut bytes = Vec::new();
    zip.by_name(so).unwrap().read_to_end(&mut bytes).unwrap();
    let out = std::env::temp_dir().join(format!("bench-{}-{fmu}.so", std::process::id()));
    std::fs::write(&out, bytes).unwrap();
    (out, CString::new(token).unwrap())
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn env(name: &str, default: usize) -> usize {
    std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --benches` passes nothing: run briefly then.
    let quick = !std::env::args().any(|a| a == "--bench");
    let rounds = if quick { 2 } else { env("ROUNDS", 30) };
    let steps = if quick { 50 } else { env("STEPS", 2000) };
    let (so2, guid) = unpack("OdinRegionController.fmu", "binaries/linux64/OdinRegionController.so");
    let (so3, token) = unpack("OdinRegionController3.fmu", "binaries/x86_64-linux/OdinRegionController3.so");
    // SAFETY: our own FMU binaries; the signatures are those of the official headers.
    unsafe {
        let lib2 = libloading::Library::new(&so2).unwrap();
        let lib3 = libloading::Library::new(&so3).unwrap();
        std::fs::remove_file(&so2).ok();
        std::fs::remove_file(&so3).ok();
        type Inst2 = unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
        let inst2: Inst2 = *lib2.get(b"fmi2Instantiate\0").unwrap();
        let setup2: unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status = *lib2.get(b"fmi2SetupExperiment\0").unwrap();
        let enter2: unsafe extern "C" fn(fmi2Component) -> fmi2Status = *lib2.get(b"fmi2EnterInitializationMode\0").unwrap();
        let exit2: unsafe extern "C" fn(fmi2Component) -> fmi2Status = *lib2.get(b"fmi2ExitInitializationMode\0").unwrap();
        let set2: unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status = *lib2.get(b"fmi2SetReal\0").unwrap();
        let step2: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status = *lib2.get(b"fmi2DoStep\0").unwrap();
        let get2: unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status = *lib2.get(b"fmi2GetReal\0").unwrap();
        let free2: unsafe extern "C" fn(fmi2Component) = *lib2.get(b"fmi2FreeInstance\0").unwrap();
        type Inst3 = unsafe extern "C" fn(
            fmi3String,
            fmi3String,
            fmi3String,
            fmi3Boolean,
            fmi3Boolean,
            fmi3Boolean,
            fmi3Boolean,
            *const u32,
            usize,
            fmi3InstanceEnvironment,
            fmi3LogMessageCallback,
            fmi3IntermediateUpdateCallback,
        ) -> fmi3Instance;
        let inst3: Inst3 = *lib3.get(b"fmi3InstantiateCoSimulation\0").unwrap();
        let enter3: unsafe extern "C" fn(fmi3Instance, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> fmi3Status = *lib3.get(b"fmi3EnterInitializationMode\0").unwrap();
        let exit3: unsafe extern "C" fn(fmi3Instance) -> fmi3Status = *lib3.get(b"fmi3ExitInitializationMode\0").unwrap();
        let set3: unsafe extern "C" fn(fmi3Instance, *const u32, usize, *const f64, usize) -> fmi3Status = *lib3.get(b"fmi3SetFloat64\0").unwrap();
        type Step3 = unsafe extern "C" fn(fmi3Instance, f64, f64, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut f64) -> fmi3Status;
        let step3: Step3 = *lib3.get(b"fmi3DoStep\0").unwrap();
        let get3: unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut f64, usize) -> fmi3Status = *lib3.get(b"fmi3GetFloat64\0").unwrap();
        let free3: unsafe extern "C" fn(fmi3Instance) = *lib3.get(b"fmi3FreeInstance\0").unwrap();

        type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, *const c_char);
        let logger = std::mem::transmute::<Fixed, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(quiet);
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let c2 = inst2(c"bench2".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        let c3 = inst3(c"bench3".as_ptr(), token.as_ptr(), std::ptr::null(), 0, 0, 0, 0, std::ptr::null(), 0, std::ptr::null_mut(), None, None);
        assert!(!c2.is_null() && !c3.is_null());
        assert_eq!(setup2(c2, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(enter2(c2), fmi2Status::fmi2OK);
        assert_eq!(exit2(c2), fmi2Status::fmi2OK);
        assert_eq!(enter3(c3, 0, 0.0, 0.0, 0, 0.0), fmi3Status::fmi3OK);
        assert_eq!(exit3(c3), fmi3Status::fmi3OK);
        // The same inputs in both: eta, nu (vr 0..12), outside the region so the law works.
        let vrs: Vec<u32> = (0..12).collect();
        let x: Vec<f64> = (0..12).map(|i| 0.1 * (i as f64 + 1.0)).collect();
        assert_eq!(set2(c2, vrs.as_ptr(), 12, x.as_ptr()), fmi2Status::fmi2OK);
        assert_eq!(set3(c3, [0u32, 6].as_ptr(), 2, x.as_ptr(), 12), fmi3Status::fmi3OK);

        // `master`: a whole master step (set eta and nu, step, get F_th) instead of the step alone.
        let h = 0.01;
        let f_th2: Vec<u32> = (82..90).collect();
        let mut y = [0.0f64; 8];
        let (mut k2, mut k3) = (0u64, 0u64);
        let mut block2 = |n: usize, master: bool| {
            let t0 = Instant::now();
            for _ in 0..n {
                if master {
                    assert_eq!(set2(c2, vrs.as_ptr(), 12, x.as_ptr()), fmi2Status::fmi2OK);
                }
                assert_eq!(step2(c2, k2 as f64 * h, h, 0), fmi2Status::fmi2OK);
                if master {
                    assert_eq!(get2(c2, f_th2.as_ptr(), 8, y.as_mut_ptr()), fmi2Status::fmi2OK);
                }
                k2 += 1;
            }
            t0.elapsed().as_secs_f64() / n as f64
        };
        let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        let mut z = [0.0f64; 8];
        let mut block3 = |n: usize, master: bool| {
            let t0 = Instant::now();
            for _ in 0..n {
                if master {
                    assert_eq!(set3(c3, [0u32, 6].as_ptr(), 2, x.as_ptr(), 12), fmi3Status::fmi3OK);
                }
                assert_eq!(step3(c3, k3 as f64 * h, h, 0, &mut e, &mut term, &mut early, &mut last), fmi3Status::fmi3OK);
                if master {
                    assert_eq!(get3(c3, &82, 1, z.as_mut_ptr(), 8), fmi3Status::fmi3OK);
                }
                k3 += 1;
            }
            t0.elapsed().as_secs_f64() / n as f64
        };
        for (master, what) in [(false, "doStep alone"), (true, "master step (set eta, nu; doStep; get F_th)")] {
            block2(steps, master);
            block3(steps, master);
            let (mut t2, mut t3, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
            for r in 0..rounds {
                let (a, b) = if r % 2 == 0 {
                    let a = block2(steps, master);
                    (a, block3(steps, master))
                } else {
                    let b = block3(steps, master);
                    (block2(steps, master), b)
                };
                t2.push(a);
                t3.push(b);
                ratios.push(b / a);
            }
            let (m2, m3) = (median(t2), median(t3));
            println!("{what}: FMI 2.0 {:.3} µs, FMI 3.0 {:.3} µs (medians of {rounds} rounds of {steps} steps)", m2 * 1e6, m3 * 1e6);
            println!("{what}: fmi3/fmi2 ratio of medians {:.3}, median of per-round ratios {:.3}", m3 / m2, median(ratios));
        }
        assert_eq!(y.map(f64::to_bits), z.map(f64::to_bits), "both instances saw the same inputs and steps");
        free2(c2);
        free3(c3);
    }
}
