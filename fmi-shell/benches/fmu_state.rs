//! What a master pays to save and restore the controller FMU's state (fmi2GetFMUstate into
//! an existing FMUstate, then fmi2SetFMUstate), through the C ABI of the shipped
//! `target/fmu/OdinRegionController.fmu` (built by `cargo xtask fmu`; this bench does not build it).

use std::ffi::{c_char, c_void, CString};
use std::io::Read;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_shell::fmi2::types::*;

unsafe extern "C" fn quiet(_: *mut c_void, _: *const c_char, _: fmi2Status, _: *const c_char, _: *const c_char, _: *const c_char) {}

fn bench(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu/OdinRegionController.fmu");
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{path}: {e}; run `cargo xtask fmu` first"));
    let mut zip = zip::ZipArchive::new(file).expect("a zip archive");
    let mut xml = String::new();
    zip.by_name("modelDescription.xml").unwrap().read_to_string(&mut xml).unwrap();
    let guid = CString::new(xml.split("guid=\"").nth(1).and_then(|s| s.split('"').next()).unwrap()).unwrap();
    let mut so = Vec::new();
    zip.by_name("binaries/linux64/OdinRegionController.so").unwrap().read_to_end(&mut so).unwrap();
    let so_path = std::env::temp_dir().join(format!("bench-fmu-state-{}.so", std::process::id()));
    std::fs::write(&so_path, so).unwrap();
    // SAFETY: our own FMU binary; the signatures are fmi2FunctionTypes.h's.
    unsafe {
        let lib = libloading::Library::new(&so_path).unwrap();
        type Inst = unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
        let instantiate: Inst = *lib.get(b"fmi2Instantiate\0").unwrap();
        let enter: unsafe extern "C" fn(fmi2Component) -> fmi2Status = *lib.get(b"fmi2EnterInitializationMode\0").unwrap();
        let exit: unsafe extern "C" fn(fmi2Component) -> fmi2Status = *lib.get(b"fmi2ExitInitializationMode\0").unwrap();
        let do_step: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status = *lib.get(b"fmi2DoStep\0").unwrap();
        let get: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status = *lib.get(b"fmi2GetFMUstate\0").unwrap();
        let set: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status = *lib.get(b"fmi2SetFMUstate\0").unwrap();
        let free_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status = *lib.get(b"fmi2FreeFMUstate\0").unwrap();
        let free: unsafe extern "C" fn(fmi2Component) = *lib.get(b"fmi2FreeInstance\0").unwrap();

        type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, *const c_char);
        let logger = std::mem::transmute::<Fixed, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>(quiet);
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let inst = instantiate(c"bench".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, fmi2False, fmi2False);
        assert!(!inst.is_null());
        assert_eq!(enter(inst), fmi2Status::fmi2OK);
        assert_eq!(exit(inst), fmi2Status::fmi2OK);
        for k in 0..10 {
            assert_eq!(do_step(inst, k as f64 * 0.01, 0.01, fmi2True), fmi2Status::fmi2OK);
        }
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(get(inst, &mut state), fmi2Status::fmi2OK); // allocated once; reused below
        c.bench_function("fmi2GetFMUstate (reused) + fmi2SetFMUstate, controller", |b| {
            b.iter(|| {
                assert_eq!(get(inst, black_box(&mut state)), fmi2Status::fmi2OK);
                assert_eq!(set(inst, black_box(state)), fmi2Status::fmi2OK);
            })
        });
        assert_eq!(free_state(inst, &mut state), fmi2Status::fmi2OK);
        free(inst);
        drop(lib);
    }
    let _ = std::fs::remove_file(so_path);
}

criterion_group!(benches, bench);
criterion_main!(benches);
