//! An unpacked FMU and its loaded shared library with the 34 FMI 2.0 co-simulation functions.

use super::description::ModelDescription;
use anyhow::{Context, Result};
use libloading::{Library, Symbol};
use std::ffi::{c_char, c_int, c_void};
use std::path::{Path, PathBuf};

pub type Component = *mut c_void;
pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...),
    pub allocate_memory: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    pub free_memory: unsafe extern "C" fn(*mut c_void),
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// The function table. Every one of the 34 is resolved at load, as fmpy does, so an FMU with a
/// missing export fails here rather than in the middle of a run.
pub struct Functions {
    pub instantiate: unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const CallbackFunctions, c_int, c_int) -> Component,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    pub enter_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    pub exit_initialization_mode: unsafe extern "C" fn(Component) -> Status,
    pub terminate: unsafe extern "C" fn(Component) -> Status,
    pub get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status,
    pub set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status,
    pub get_integer: unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> Status,
    pub set_integer: unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status,
    pub get_boolean: unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> Status,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
}

const ALL_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The unpacked FMUs live in `$TMPDIR/odin-sim-fmu-PID-XXXXXX`, removed when the [`Fmu`] is
/// dropped; a process killed with -9 cannot, so every load removes the folders of dead PIDs.
pub const UNPACK_PREFIX: &str = "odin-sim-fmu-";

/// Removes the `odin-sim-fmu-PID-*` folders in `tmp` whose process is no longer alive (folders
/// of live processes, and any without a PID in the name, stay). Returns how many were removed.
pub fn remove_stale_unpacked(tmp: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(tmp) else { return 0 };
    let mut n = 0;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = name.strip_prefix(UNPACK_PREFIX).and_then(|s| s.split_once('-')).and_then(|(p, _)| p.parse::<u32>().ok()) else { continue };
        if !crate::atomic::pid_alive(pid) && e.file_type().is_ok_and(|t| t.is_dir()) && std::fs::remove_dir_all(e.path()).is_ok() {
            n += 1;
        }
    }
    n
}

/// A loaded FMU. Instances ([`super::Slave`]) borrow it through an `Arc`; the library and the
/// unpacked folder live as long as the last instance.
pub struct Fmu {
    pub description: ModelDescription,
    pub functions: Functions,
    pub unpacked: PathBuf,
    _library: Library,
    _dir: tempfile::TempDir,
}

impl Fmu {
    pub fn load(path: &Path) -> Result<Self> {
        let file = std::fs::File::open(path).with_context(|| format!("cannot open FMU {}", path.display()))?;
        let mut archive = zip::ZipArchive::new(file).with_context(|| format!("{} is not a zip archive", path.display()))?;
        remove_stale_unpacked(&std::env::temp_dir());
        let prefix = format!("{UNPACK_PREFIX}{}-", std::process::id());
        let dir = tempfile::Builder::new()
            .prefix(&prefix)
            .tempdir()
            .with_context(|| format!("cannot create a folder {}* in {}", prefix, std::env::temp_dir().display()))?;
        archive.extract(dir.path()).with_context(|| format!("cannot unpack {}", path.display()))?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).context("the FMU has no modelDescription.xml")?;
        let description = ModelDescription::parse(&xml)?;
        let so = dir.path().join("binaries").join("linux64").join(format!("{}.so", description.model_identifier));
        // SAFETY: loading a shared library runs its initialisers; an FMU is trusted code by design.
        let library = unsafe { Library::new(&so) }.with_context(|| format!("cannot load {}", so.display()))?;
        for name in ALL_FUNCTIONS {
            // SAFETY: only checks that the symbol exists.
            unsafe { library.get::<*const c_void>(name.as_bytes()) }.with_context(|| format!("{} does not export {name}", so.display()))?;
        }
        fn get<T: Copy>(lib: &Library, name: &str) -> Result<T> {
            // SAFETY: T is the signature of fmi2FunctionTypes.h for this name.
            let s: Symbol<T> = unsafe { lib.get(name.as_bytes()) }?;
            Ok(*s)
        }
        let functions = {
            Functions {
                instantiate: get(&library, "fmi2Instantiate")?,
                free_instance: get(&library, "fmi2FreeInstance")?,
                setup_experiment: get(&library, "fmi2SetupExperiment")?,
                enter_initialization_mode: get(&library, "fmi2EnterInitializationMode")?,
                exit_initialization_mode: get(&library, "fmi2ExitInitializationMode")?,
                terminate: get(&library, "fmi2Terminate")?,
                get_real: get(&library, "fmi2GetReal")?,
                set_real: get(&library, "fmi2SetReal")?,
                get_integer: get(&library, "fmi2GetInteger")?,
                set_integer: get(&library, "fmi2SetInteger")?,
                get_boolean: get(&library, "fmi2GetBoolean")?,
                do_step: get(&library, "fmi2DoStep")?,
            }
        };
        Ok(Self { description, functions, unpacked: dir.path().to_path_buf(), _library: library, _dir: dir })
    }
}
