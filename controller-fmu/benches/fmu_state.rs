//! What a master pays to save and restore the controller FMU's state (fmi2GetFMUstate into
//! an existing FMUstate, then fmi2SetFMUstate), through the C ABI of the shipped
//! `target/fmu/OdinRegionController.fmu` (built by `cargo xtask fmu`; this bench does not build it).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_shell::fmi2::types::*;
use fmi_testkit::fmi2::Api;
use fmi_testkit::fmu::fmu_path;

fn bench(c: &mut Criterion) {
    let api = Api::load(fmu_path("OdinRegionController.fmu"));
    let inst = api.initialized(c"bench");
    // SAFETY: our own FMU and instance; the state pointer is the FMU's own.
    unsafe {
        for k in 0..10 {
            assert_eq!((api.do_step)(inst, k as f64 * 0.01, 0.01, fmi2True), fmi2Status::fmi2OK);
        }
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!((api.get_state)(inst, &mut state), fmi2Status::fmi2OK); // allocated once; reused below
        c.bench_function("fmi2GetFMUstate (reused) + fmi2SetFMUstate, controller", |b| {
            b.iter(|| {
                assert_eq!((api.get_state)(inst, black_box(&mut state)), fmi2Status::fmi2OK);
                assert_eq!((api.set_state)(inst, black_box(state)), fmi2Status::fmi2OK);
            })
        });
        assert_eq!((api.free_state)(inst, &mut state), fmi2Status::fmi2OK);
        (api.free_instance)(inst);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
