//! A packaged FMU, opened as an importer opens it: the description read from the zip, the
//! binary for this platform written to a temporary file and dlopened.

use std::io::Read;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Where `cargo xtask fmu` puts the FMUs: `FMU_DIR` if set, else the workspace's `target/fmu`.
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("FMU_DIR").map(PathBuf::from).unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")))
}

/// The path of `target/fmu/<file>` (see [`fmu_dir`]).
pub fn fmu_path(file: &str) -> PathBuf {
    fmu_dir().join(file)
}

/// The value of attribute `name` in `text` (its first occurrence), without XML parsing: the
/// descriptions are our own, one attribute spelling each.
pub fn attr(text: &str, name: &str) -> Option<String> {
    text.split(&format!(" {name}=\"")).nth(1).and_then(|s| s.split('"').next()).map(str::to_owned)
}

/// The binary folder of this platform in an FMU of either version.
#[derive(Clone, Copy, Debug)]
pub enum Platform {
    /// FMI 2.0: `binaries/linux64/`.
    Linux64,
    /// FMI 3.0: `binaries/x86_64-linux/`.
    X86_64Linux,
}

/// An FMU's description and its loaded binary.
pub struct Unpacked {
    pub xml: String,
    pub model_identifier: String,
    pub lib: libloading::Library,
}

impl Unpacked {
    /// Opens the FMU at `path` and dlopens the binary of its `modelIdentifier`. Panics with
    /// the instruction to build the FMUs when the file is missing. The temporary copy of the
    /// binary is removed once mapped, unless `KEEP_UNPACKED` is set (for a profiler to read
    /// its symbols).
    pub fn open(path: impl Into<PathBuf>, platform: Platform) -> Unpacked {
        let path = path.into();
        let file = std::fs::File::open(&path).unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask fmu` first", path.display()));
        let mut zip = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
        let mut xml = String::new();
        zip.by_name("modelDescription.xml").expect("modelDescription.xml").read_to_string(&mut xml).expect("a UTF-8 description");
        let model_identifier = attr(&xml, "modelIdentifier").expect("a modelIdentifier");
        let dir = match platform {
            Platform::Linux64 => "linux64",
            Platform::X86_64Linux => "x86_64-linux",
        };
        let mut so = Vec::new();
        zip.by_name(&format!("binaries/{dir}/{model_identifier}.so")).expect("the binary of this platform").read_to_end(&mut so).expect("readable");
        // A name per load: dlopen hands back the library already loaded for an equal path, and
        // a before/after comparison loads two builds of one FMU.
        static N: AtomicUsize = AtomicUsize::new(0);
        let n = N.fetch_add(1, Ordering::Relaxed);
        let so_path = std::env::temp_dir().join(format!("fmi-testkit-{}-{n}-{model_identifier}.so", std::process::id()));
        std::fs::write(&so_path, so).expect("a writable temporary folder");
        // SAFETY: the library is one of our FMUs; its initialisers do nothing unusual.
        let lib = unsafe { libloading::Library::new(&so_path) }.expect("dlopen the FMU binary");
        // Once mapped, the file is no longer needed (Linux keeps the mapping).
        if std::env::var_os("KEEP_UNPACKED").is_none() {
            let _ = std::fs::remove_file(&so_path);
        }
        Unpacked { xml, model_identifier, lib }
    }

    /// The function `name` of the binary.
    ///
    /// # Safety
    /// `T` must be the function's C signature.
    pub unsafe fn symbol<T: Copy>(&self, name: &str) -> T {
        let mut c_name = name.as_bytes().to_vec();
        c_name.push(0);
        *self.lib.get::<T>(&c_name).unwrap_or_else(|e| panic!("{}: {name}: {e}", self.model_identifier))
    }
}
