// The body of the FMI 2.0 C-ABI fuzzer, shared by the controller's and the plant's test
// (`include!`d after each defines FMU, MIN_INPUTS, H_MAX and CASES).
use std::ffi::{c_char, c_void, CStr, CString};
use std::io::Read;
use std::path::PathBuf;
use std::sync::OnceLock;

use fmi_shell::fmi2::types::*;
use proptest::prelude::*;

type Status = fmi2Status;
type C = fmi2Component;
type Vr = fmi2ValueReference;

struct Api {
    _lib: libloading::Library,
    guid: CString,
    n_vars: u32,
    /// Value references of the inputs: the calls most likely to pass and change the model.
    inputs: Vec<u32>,
    instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C,
    free_instance: unsafe extern "C" fn(C),
    set_debug_logging: unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> Status,
    setup_experiment: unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> Status,
    enter_init: unsafe extern "C" fn(C) -> Status,
    exit_init: unsafe extern "C" fn(C) -> Status,
    terminate: unsafe extern "C" fn(C) -> Status,
    reset: unsafe extern "C" fn(C) -> Status,
    get_real: unsafe extern "C" fn(C, *const Vr, usize, *mut f64) -> Status,
    get_integer: unsafe extern "C" fn(C, *const Vr, usize, *mut i32) -> Status,
    get_boolean: unsafe extern "C" fn(C, *const Vr, usize, *mut i32) -> Status,
    get_string: unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2String) -> Status,
    set_real: unsafe extern "C" fn(C, *const Vr, usize, *const f64) -> Status,
    set_integer: unsafe extern "C" fn(C, *const Vr, usize, *const i32) -> Status,
    set_boolean: unsafe extern "C" fn(C, *const Vr, usize, *const i32) -> Status,
    set_string: unsafe extern "C" fn(C, *const Vr, usize, *const fmi2String) -> Status,
    get_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> Status,
    set_state: unsafe extern "C" fn(C, fmi2FMUstate) -> Status,
    free_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> Status,
    state_size: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> Status,
    serialize: unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> Status,
    deserialize: unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> Status,
    directional: unsafe extern "C" fn(C, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> Status,
    set_input_der: unsafe extern "C" fn(C, *const Vr, usize, *const i32, *const f64) -> Status,
    get_output_der: unsafe extern "C" fn(C, *const Vr, usize, *const i32, *mut f64) -> Status,
    do_step: unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> Status,
    cancel_step: unsafe extern "C" fn(C) -> Status,
    get_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut Status) -> Status,
    get_real_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> Status,
    get_integer_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> Status,
    get_boolean_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> Status,
    get_string_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> Status,
}

fn fmu_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../target/fmu/{FMU}.fmu"))
}

fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| {
        let path = fmu_path();
        let file = std::fs::File::open(&path).unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask fmu` first", path.display()));
        let mut zip = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
        let mut xml = String::new();
        zip.by_name("modelDescription.xml").expect("modelDescription.xml").read_to_string(&mut xml).unwrap();
        let guid = xml.split("guid=\"").nth(1).and_then(|s| s.split('"').next()).expect("a guid attribute");
        let n_vars = xml.matches("valueReference=\"").count() as u32;
        let attr = |line: &str, name: &str| line.split(&format!("{name}=\"")).nth(1).and_then(|s| s.split('"').next()).map(str::to_owned);
        let inputs: Vec<u32> = xml
            .lines()
            .filter(|l| l.contains("<ScalarVariable") && attr(l, "causality").as_deref() == Some("input"))
            .filter_map(|l| attr(l, "valueReference")?.parse().ok())
            .collect();
        assert!(inputs.len() >= MIN_INPUTS, "{FMU} has {MIN_INPUTS}+ inputs, found {}", inputs.len());
        let mut so = Vec::new();
        zip.by_name(&format!("binaries/linux64/{FMU}.so")).expect("the linux64 binary").read_to_end(&mut so).unwrap();
        let dir = std::env::temp_dir().join(format!("fuzz-fmi-{FMU}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let so_path = dir.join(format!("{FMU}.so"));
        std::fs::write(&so_path, so).unwrap();
        // SAFETY: the library is our own FMU; its initialisers do nothing unusual.
        let lib = unsafe { libloading::Library::new(&so_path) }.expect("dlopen the FMU binary");
        // Once mapped, the file is no longer needed (Linux keeps the mapping).
        let _ = std::fs::remove_dir_all(&dir);
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the signatures are those of fmi2FunctionTypes.h (checked by test_fmi_header.py).
                unsafe { *lib.get(concat!($name, "\0").as_bytes()).expect($name) }
            };
        }
        Api {
            guid: CString::new(guid).unwrap(),
            n_vars,
            inputs,
            instantiate: sym!("fmi2Instantiate"),
            free_instance: sym!("fmi2FreeInstance"),
            set_debug_logging: sym!("fmi2SetDebugLogging"),
            setup_experiment: sym!("fmi2SetupExperiment"),
            enter_init: sym!("fmi2EnterInitializationMode"),
            exit_init: sym!("fmi2ExitInitializationMode"),
            terminate: sym!("fmi2Terminate"),
            reset: sym!("fmi2Reset"),
            get_real: sym!("fmi2GetReal"),
            get_integer: sym!("fmi2GetInteger"),
            get_boolean: sym!("fmi2GetBoolean"),
            get_string: sym!("fmi2GetString"),
            set_real: sym!("fmi2SetReal"),
            set_integer: sym!("fmi2SetInteger"),
            set_boolean: sym!("fmi2SetBoolean"),
            set_string: sym!("fmi2SetString"),
            get_state: sym!("fmi2GetFMUstate"),
            set_state: sym!("fmi2SetFMUstate"),
            free_state: sym!("fmi2FreeFMUstate"),
            state_size: sym!("fmi2SerializedFMUstateSize"),
            serialize: sym!("fmi2SerializeFMUstate"),
            deserialize: sym!("fmi2DeSerializeFMUstate"),
            directional: sym!("fmi2GetDirectionalDerivative"),
            set_input_der: sym!("fmi2SetRealInputDerivatives"),
            get_output_der: sym!("fmi2GetRealOutputDerivatives"),
            do_step: sym!("fmi2DoStep"),
            cancel_step: sym!("fmi2CancelStep"),
            get_status: sym!("fmi2GetStatus"),
            get_real_status: sym!("fmi2GetRealStatus"),
            get_integer_status: sym!("fmi2GetIntegerStatus"),
            get_boolean_status: sym!("fmi2GetBooleanStatus"),
            get_string_status: sym!("fmi2GetStringStatus"),
            _lib: lib,
        }
    })
}

/// Counts logged errors and checks each message is a "%s" format with a readable text.
#[derive(Default)]
struct Log {
    errors: usize,
}

unsafe extern "C" fn record(env: *mut c_void, _name: *const c_char, status: Status, _category: *const c_char, format: *const c_char, message: *const c_char) {
    let log = &mut *(env as *mut Log);
    assert_eq!(CStr::from_ptr(format).to_bytes(), b"%s");
    assert!(!CStr::from_ptr(message).to_bytes().is_empty(), "empty log message");
    if status == Status::fmi2Error {
        log.errors += 1;
    }
}

fn callbacks(log: &mut Log) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, *const c_char);
    // SAFETY: on the SysV x86-64 ABI a pointer vararg travels like a fixed argument (see
    // tests/common/mod.rs); the shell always passes exactly one, the message.
    let logger = unsafe { std::mem::transmute::<Fixed, unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, Status, fmi2String, fmi2String, ...)>(record) };
    fmi2CallbackFunctions { logger: Some(logger), allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: log as *mut Log as *mut c_void }
}

/// A Real worth trying: ordinary, boundary and non-finite.
fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::MAX),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(std::f64::consts::FRAC_PI_2), // pitch pi/2: the Euler Jacobian's singularity
        1 => any::<f64>(),
    ]
}

fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => Just(0.01),
        2 => 1e-6..0.5,
        1 => 0.5..H_MAX,
        1 => Just(0.0),
        1 => -1.0..0.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(1e-300),
    ]
}

/// Value references: mostly real ones, some just outside the table, some wild.
fn vr(n_vars: u32) -> impl Strategy<Value = u32> {
    prop_oneof![30 => 0..n_vars, 1 => n_vars..n_vars + 8, 1 => any::<u32>()]
}

fn input_vr() -> impl Strategy<Value = u32> {
    prop_oneof![8 => prop::sample::select(api().inputs.clone()), 1 => vr(api().n_vars)]
}

/// Mostly ordinary values, sometimes a bad one.
fn mostly_ordinary() -> impl Strategy<Value = f64> {
    prop_oneof![12 => -2.0..2.0f64, 1 => real()]
}

/// How to pass an array argument: valid, NULL with its length, or a length of 0 with NULL.
#[derive(Clone, Copy, Debug)]
enum Ptr {
    Valid,
    Null,
    EmptyNull,
}

fn ptr() -> impl Strategy<Value = Ptr> {
    prop_oneof![8 => Just(Ptr::Valid), 1 => Just(Ptr::Null), 1 => Just(Ptr::EmptyNull)]
}

#[derive(Clone, Debug)]
enum Op {
    Instantiate { guid_ok: bool, kind: i32, null_name: bool, null_callbacks: bool, logging: bool },
    Free,
    SetDebugLogging { on: bool, categories: Vec<u8>, null: bool },
    Setup { tol: Option<f64>, start: f64, stop: Option<f64> },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    SetReal(Vec<(u32, f64)>, Ptr, Ptr),
    SetInteger(Vec<(u32, i32)>, Ptr),
    SetBoolean(Vec<(u32, i32)>, Ptr),
    SetString(Vec<u32>, Ptr),
    Get(u8, Vec<u32>, Ptr, Ptr),
    DoStep { time_offset: f64, h: f64, exact_time: bool },
    GetState { slot: usize, null_slot: bool },
    SetState { slot: usize },
    FreeState { slot: usize },
    Serialize { slot: usize, short_by: usize },
    Deserialize { slot: usize, cut: usize, flip: Option<(usize, u8)> },
    DeserializeGarbage(Vec<u8>),
    Derivatives(u8),
    CancelStep,
    Status { which: u8, kind: i32, null_out: bool },
}

fn op(n: u32) -> impl Strategy<Value = Op> {
    prop_oneof![
        6 => (prop::bool::weighted(0.9), prop_oneof![8 => Just(1), 1 => Just(0), 1 => any::<i32>()], prop::bool::weighted(0.1), prop::bool::weighted(0.1), any::<bool>())
            .prop_map(|(guid_ok, kind, null_name, null_callbacks, logging)| Op::Instantiate { guid_ok, kind, null_name, null_callbacks, logging }),
        1 => Just(Op::Free),
        1 => (any::<bool>(), prop::collection::vec(0..8u8, 0..4), any::<bool>()).prop_map(|(on, categories, null)| Op::SetDebugLogging { on, categories, null }),
        3 => (prop::option::of(real()), prop_oneof![4 => Just(0.0), 1 => real()], prop::option::of(real()))
            .prop_map(|(tol, start, stop)| Op::Setup { tol, start, stop }),
        4 => Just(Op::EnterInit),
        4 => Just(Op::ExitInit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        20 => (prop::collection::vec((input_vr(), mostly_ordinary()), 0..10), ptr(), ptr()).prop_map(|(v, a, b)| Op::SetReal(v, a, b)),
        1 => (prop::collection::vec((vr(n), real()), 0..40), ptr(), ptr()).prop_map(|(v, a, b)| Op::SetReal(v, a, b)),
        2 => (prop::collection::vec((vr(n), prop_oneof![-2..5i32, any::<i32>()]), 0..4), ptr()).prop_map(|(v, a)| Op::SetInteger(v, a)),
        1 => (prop::collection::vec((vr(n), any::<i32>()), 0..4), ptr()).prop_map(|(v, a)| Op::SetBoolean(v, a)),
        1 => (prop::collection::vec(vr(n), 0..3), ptr()).prop_map(|(v, a)| Op::SetString(v, a)),
        6 => (0..4u8, prop::collection::vec(vr(n), 0..6), ptr(), ptr()).prop_map(|(t, v, a, b)| Op::Get(t, v, a, b)),
        1 => (0..4u8, prop::collection::vec(vr(n), 0..40), ptr(), ptr()).prop_map(|(t, v, a, b)| Op::Get(t, v, a, b)),
        30 => (prop_oneof![8 => Just(0.0), 1 => real()], step_size(), prop::bool::weighted(0.9))
            .prop_map(|(time_offset, h, exact_time)| Op::DoStep { time_offset, h, exact_time }),
        2 => (0..3usize, prop::bool::weighted(0.1)).prop_map(|(slot, null_slot)| Op::GetState { slot, null_slot }),
        2 => (0..3usize).prop_map(|slot| Op::SetState { slot }),
        1 => (0..3usize).prop_map(|slot| Op::FreeState { slot }),
        1 => (0..3usize, prop_oneof![3 => Just(0usize), 1 => 1..64usize]).prop_map(|(slot, short_by)| Op::Serialize { slot, short_by }),
        2 => (0..3usize, prop_oneof![3 => Just(0usize), 1 => 1..2000usize], prop::option::of((any::<usize>(), 1..=255u8)))
            .prop_map(|(slot, cut, flip)| Op::Deserialize { slot, cut, flip }),
        1 => prop::collection::vec(any::<u8>(), 0..200).prop_map(Op::DeserializeGarbage),
        1 => (0..3u8).prop_map(Op::Derivatives),
        1 => Just(Op::CancelStep),
        1 => (0..5u8, -1..5i32, prop::bool::weighted(0.1)).prop_map(|(which, kind, null_out)| Op::Status { which, kind, null_out }),
    ]
}

/// The environment's side of one fuzz run: the live instance (at most one), its FMU states and
/// the last serialized bytes.
struct Env {
    c: C,
    log: Box<Log>,
    states: [fmi2FMUstate; 3],
    blob: Vec<u8>,
    /// The environment's clock: where the last fmi2DoStep that returned OK or Warning ended.
    time: f64,
}

fn ptr_of<T>(v: &[T], p: Ptr) -> (*const T, usize) {
    match p {
        Ptr::Valid => (if v.is_empty() { std::ptr::null() } else { v.as_ptr() }, v.len()),
        Ptr::Null => (std::ptr::null(), v.len()),
        Ptr::EmptyNull => (std::ptr::null(), 0),
    }
}

fn mut_of<T>(v: &mut [T], p: Ptr) -> (*mut T, usize) {
    match p {
        Ptr::Valid => (if v.is_empty() { std::ptr::null_mut() } else { v.as_mut_ptr() }, v.len()),
        Ptr::Null => (std::ptr::null_mut(), v.len()),
        Ptr::EmptyNull => (std::ptr::null_mut(), 0),
    }
}

impl Env {
    fn new() -> Self {
        Self { c: std::ptr::null_mut(), log: Box::default(), states: [std::ptr::null_mut(); 3], blob: Vec::new(), time: 0.0 }
    }

    fn free(&mut self, a: &Api) {
        if self.c.is_null() {
            return;
        }
        unsafe {
            for s in &mut self.states {
                if !s.is_null() {
                    assert_eq!((a.free_state)(self.c, s), Status::fmi2OK);
                }
            }
            (a.free_instance)(self.c);
        }
        self.c = std::ptr::null_mut();
    }

    /// Runs one call; returns its status (None for calls without one).
    unsafe fn run(&mut self, a: &Api, op: &Op) -> Option<Status> {
        let c = self.c;
        let vrs_real = |v: &[(u32, f64)]| v.iter().map(|p| p.0).collect::<Vec<_>>();
        Some(match op {
            Op::Instantiate { guid_ok, kind, null_name, null_callbacks, logging } => {
                if !c.is_null() {
                    return None; // one instance at a time keeps the bookkeeping simple
                }
                let wrong = CString::new("{not-the-guid}").unwrap();
                let guid = if *guid_ok { a.guid.as_ptr() } else { wrong.as_ptr() };
                let cb = callbacks(&mut self.log);
                let name = c"fuzz";
                let inst = (a.instantiate)(
                    if *null_name { std::ptr::null() } else { name.as_ptr() },
                    fmi2Type(*kind),
                    guid,
                    std::ptr::null(),
                    if *null_callbacks { std::ptr::null() } else { &cb },
                    fmi2False,
                    *logging as i32,
                );
                // Only a correct call may give an instance; a refused one gives NULL.
                let ok = *guid_ok && *kind == 1 && !*null_name && !*null_callbacks;
                assert_eq!(!inst.is_null(), ok, "fmi2Instantiate {op:?}");
                self.c = inst;
                self.time = 0.0;
                self.states = [std::ptr::null_mut(); 3];
                return None;
            }
            Op::Free => {
                self.free(a);
                return None;
            }
            Op::SetDebugLogging { on, categories, null } => {
                let names = ["logEvents", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal", "logAll", "nonsense", ""];
                let owned: Vec<CString> = categories.iter().map(|&i| CString::new(names[i as usize]).unwrap()).collect();
                let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
                let p = if *null { std::ptr::null() } else { ptrs.as_ptr() };
                (a.set_debug_logging)(c, *on as i32, ptrs.len(), p)
            }
            Op::Setup { tol, start, stop } => {
                let s = (a.setup_experiment)(c, tol.is_some() as i32, tol.unwrap_or(0.0), *start, stop.is_some() as i32, stop.unwrap_or(0.0));
                if s == Status::fmi2OK {
                    self.time = *start;
                }
                s
            }
            Op::EnterInit => (a.enter_init)(c),
            Op::ExitInit => (a.exit_init)(c),
            Op::Terminate => (a.terminate)(c),
            Op::Reset => {
                let s = (a.reset)(c);
                if s == Status::fmi2OK {
                    self.time = 0.0;
                }
                s
            }
            Op::SetReal(v, pv, px) => {
                let vrs = vrs_real(v);
                let xs: Vec<f64> = v.iter().map(|p| p.1).collect();
                let (vp, n) = ptr_of(&vrs, *pv);
                let (xp, _) = ptr_of(&xs, *px);
                (a.set_real)(c, vp, n, xp)
            }
            Op::SetInteger(v, p) => {
                let vrs: Vec<u32> = v.iter().map(|p| p.0).collect();
                let xs: Vec<i32> = v.iter().map(|p| p.1).collect();
                let (vp, n) = ptr_of(&vrs, *p);
                (a.set_integer)(c, vp, n, xs.as_ptr())
            }
            Op::SetBoolean(v, p) => {
                let vrs: Vec<u32> = v.iter().map(|p| p.0).collect();
                let xs: Vec<i32> = v.iter().map(|p| p.1).collect();
                let (vp, n) = ptr_of(&vrs, *p);
                (a.set_boolean)(c, vp, n, xs.as_ptr())
            }
            Op::SetString(v, p) => {
                let s = c"x";
                let xs: Vec<fmi2String> = v.iter().map(|_| s.as_ptr()).collect();
                let (vp, n) = ptr_of(v, *p);
                (a.set_string)(c, vp, n, xs.as_ptr())
            }
            Op::Get(t, v, pv, px) => {
                let (vp, n) = ptr_of(v, *pv);
                match t {
                    0 => {
                        let mut out = vec![0.0; v.len()];
                        (a.get_real)(c, vp, n, mut_of(&mut out, *px).0)
                    }
                    1 => {
                        let mut out = vec![0; v.len()];
                        (a.get_integer)(c, vp, n, mut_of(&mut out, *px).0)
                    }
                    2 => {
                        let mut out = vec![0; v.len()];
                        (a.get_boolean)(c, vp, n, mut_of(&mut out, *px).0)
                    }
                    _ => {
                        let mut out = vec![std::ptr::null(); v.len()];
                        (a.get_string)(c, vp, n, mut_of(&mut out, *px).0)
                    }
                }
            }
            Op::DoStep { time_offset, h, exact_time } => {
                let t = if *exact_time { self.time } else { self.time + time_offset };
                let s = (a.do_step)(c, t, *h, fmi2True);
                if matches!(s, Status::fmi2OK | Status::fmi2Warning) {
                    self.time = t + h;
                }
                s
            }
            Op::GetState { slot, null_slot } => {
                let p = if *null_slot { std::ptr::null_mut() } else { &mut self.states[*slot] as *mut fmi2FMUstate };
                (a.get_state)(c, p)
            }
            Op::SetState { slot } => {
                let s = (a.set_state)(c, self.states[*slot]);
                if s == Status::fmi2OK {
                    // The restored time is the FMU's; ask it, as a master would.
                    let mut t = 0.0;
                    if (a.get_real_status)(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t) == Status::fmi2OK {
                        self.time = t;
                    }
                }
                s
            }
            Op::FreeState { slot } => (a.free_state)(c, &mut self.states[*slot]),
            Op::Serialize { slot, short_by } => {
                let mut size = 0usize;
                let s = (a.state_size)(c, self.states[*slot], &mut size);
                check(s);
                if s != Status::fmi2OK {
                    return Some(s);
                }
                let mut buf = vec![0u8; size];
                let n = size.saturating_sub(*short_by);
                let s = (a.serialize)(c, self.states[*slot], buf.as_mut_ptr() as *mut fmi2Byte, n);
                if s == Status::fmi2OK {
                    assert_eq!(*short_by, 0, "a too small buffer was accepted");
                    self.blob = buf;
                }
                s
            }
            Op::Deserialize { slot, cut, flip } => {
                let mut bytes = self.blob.clone();
                bytes.truncate(bytes.len().saturating_sub(*cut));
                if let Some((at, x)) = flip {
                    if !bytes.is_empty() {
                        let i = at % bytes.len();
                        bytes[i] ^= x;
                    }
                }
                (a.deserialize)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut self.states[*slot])
            }
            Op::DeserializeGarbage(bytes) => {
                let mut tmp = std::ptr::null_mut();
                let s = (a.deserialize)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut tmp);
                if !tmp.is_null() {
                    (a.free_state)(c, &mut tmp);
                }
                s
            }
            Op::Derivatives(which) => {
                let vrs = [0u32, 1];
                let mut out = [0.0; 2];
                let orders = [1i32, 1];
                match which {
                    0 => (a.directional)(c, vrs.as_ptr(), 2, vrs.as_ptr(), 2, out.as_ptr(), out.as_mut_ptr()),
                    1 => (a.set_input_der)(c, vrs.as_ptr(), 2, orders.as_ptr(), out.as_ptr()),
                    _ => (a.get_output_der)(c, vrs.as_ptr(), 2, orders.as_ptr(), out.as_mut_ptr()),
                }
            }
            Op::CancelStep => (a.cancel_step)(c),
            Op::Status { which, kind, null_out } => {
                let kind = fmi2StatusKind(*kind);
                let nul = *null_out;
                match which {
                    0 => {
                        let mut v = Status::fmi2OK;
                        let s = (a.get_status)(c, kind, if nul { std::ptr::null_mut() } else { &mut v });
                        check(v);
                        s
                    }
                    1 => {
                        let mut v = 0.0;
                        (a.get_real_status)(c, kind, if nul { std::ptr::null_mut() } else { &mut v })
                    }
                    2 => {
                        let mut v = 0;
                        (a.get_integer_status)(c, kind, if nul { std::ptr::null_mut() } else { &mut v })
                    }
                    3 => {
                        let mut v = 0;
                        let s = (a.get_boolean_status)(c, kind, if nul { std::ptr::null_mut() } else { &mut v });
                        assert!(v == fmi2False || v == fmi2True);
                        s
                    }
                    _ => {
                        let mut v = std::ptr::null();
                        (a.get_string_status)(c, kind, if nul { std::ptr::null_mut() } else { &mut v })
                    }
                }
            }
        })
    }
}

/// A status a synchronous FMU may return, other than fmi2Fatal (which here would mean a
/// caught panic, i.e. a bug).
fn check(s: Status) {
    assert!((0..=3).contains(&s.0), "status {} is not fmi2OK..fmi2Error", s.0);
}

/// Calls per status (OK, Warning, Discard, Error) and OK steps, printed with `FUZZ_STATS=1`
/// to see that the random sequences do reach deep states.
static TALLY: [std::sync::atomic::AtomicUsize; 5] = [const { std::sync::atomic::AtomicUsize::new(0) }; 5];

fn run_sequence(ops: &[Op]) {
    let a = api();
    let mut env = Env::new();
    for (i, op) in ops.iter().enumerate() {
        let errors_before = env.log.errors;
        let live = !env.c.is_null();
        // SAFETY: every pointer passed is NULL, owned by `env`, or a local that outlives the call.
        if let Some(s) = unsafe { env.run(a, op) } {
            check(s);
            TALLY[s.0 as usize].fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            if s == Status::fmi2OK && matches!(op, Op::DoStep { .. }) {
                TALLY[4].fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            if live && s == Status::fmi2Error {
                assert!(env.log.errors > errors_before, "call {i} {op:?} returned fmi2Error without a message");
            }
        }
    }
    env.free(a);
    if std::env::var_os("FUZZ_STATS").is_some() {
        eprintln!("tally ok/warning/discard/error/ok-steps: {:?}", TALLY.each_ref().map(|t| t.load(std::sync::atomic::Ordering::Relaxed)));
    }
}

/// Sequences kept from fuzzing and from hand: replayed on every run.
#[test]
fn seed_sequences() {
    let inst = Op::Instantiate { guid_ok: true, kind: 1, null_name: false, null_callbacks: false, logging: false };
    let setup = Op::Setup { tol: None, start: 0.0, stop: None };
    let step = |h| Op::DoStep { time_offset: 0.0, h, exact_time: true };
    let n = api().n_vars;
    let seeds: Vec<Vec<Op>> = vec![
        // The ordinary life of an instance, rollback and a reload of the serialized state.
        vec![inst.clone(), setup.clone(), Op::EnterInit, Op::ExitInit, step(0.01), Op::GetState { slot: 0, null_slot: false },
             step(0.01), Op::Serialize { slot: 0, short_by: 0 }, Op::SetState { slot: 0 }, step(0.01),
             Op::Deserialize { slot: 1, cut: 0, flip: None }, Op::SetState { slot: 1 }, Op::Terminate, Op::Reset, Op::Free],
        // Everything before instantiation and after free: no instance, no crash.
        vec![Op::ExitInit, step(f64::NAN), Op::Get(0, vec![0], Ptr::Valid, Ptr::Valid), Op::Free, Op::Reset],
        // The pitch singularity of the Euler Jacobian, then a NaN and huge steps.
        vec![inst.clone(), setup.clone(), Op::EnterInit, Op::ExitInit, Op::SetReal(vec![(4, std::f64::consts::FRAC_PI_2)], Ptr::Valid, Ptr::Valid),
             step(0.01), Op::Get(0, (0..n).collect(), Ptr::Valid, Ptr::Valid), step(f64::NAN), step(-0.01), step(H_MAX), step(0.0)],
        // NULL arrays with a length, unknown value references, a too small buffer.
        vec![inst.clone(), Op::SetReal(vec![(0, 1.0); 3], Ptr::Null, Ptr::Valid), Op::SetReal(vec![(0, 1.0); 3], Ptr::Valid, Ptr::Null),
             Op::Get(1, vec![u32::MAX], Ptr::Valid, Ptr::Valid), Op::GetState { slot: 2, null_slot: false }, Op::Serialize { slot: 2, short_by: 1 },
             Op::DeserializeGarbage(b"FMISHELL\x01\x00".to_vec()), Op::Status { which: 0, kind: 1, null_out: true }],
        // A corrupt copy of a real state: refused, the instance still runs.
        vec![inst, setup, Op::EnterInit, Op::ExitInit, Op::GetState { slot: 0, null_slot: false }, Op::Serialize { slot: 0, short_by: 0 },
             Op::Deserialize { slot: 1, cut: 8, flip: None }, Op::Deserialize { slot: 1, cut: 0, flip: Some((9, 0xff)) }, step(0.01)],
    ];
    for s in &seeds {
        run_sequence(s);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, max_shrink_iters: 2000, ..ProptestConfig::default() })]
    #[test]
    fn random_call_sequences_never_crash(initialized in prop::bool::weighted(0.7), ops in prop::collection::vec(op(api().n_vars), 1..100)) {
        // Every sequence starts with a live instance, most in stepComplete, so that the random
        // calls reach the deep states instead of bouncing off "not allowed in state".
        let mut all = vec![Op::Instantiate { guid_ok: true, kind: 1, null_name: false, null_callbacks: false, logging: false }];
        if initialized {
            all.extend([Op::Setup { tol: None, start: 0.0, stop: None }, Op::EnterInit, Op::ExitInit]);
        }
        all.extend(ops);
        run_sequence(&all);
    }
}
