//! The platforms an FMU can ship binaries for, how each is built on this (x86-64 Linux) machine,
//! and where its library goes in the zip.
//!
//! FMI 2.0 names only `linux64`, `win64` and `darwin64` for 64-bit machines, and importers use the
//! same folder on ARM (fmpy loads `binaries/linux64` on aarch64 Linux and `binaries/darwin64` on
//! Apple silicon). So the FMI 2.0 FMUs ship x86-64 Linux and Windows, and a universal (x86-64 +
//! arm64) Mach-O in `darwin64`; aarch64 Linux is in the FMI 3.0 FMUs only, whose platform tuples
//! name the architecture (`aarch64-linux`, `aarch64-darwin`, ...).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::build::{cargo, run_checked};
use crate::{Paths, Result};

/// How a platform's libraries are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builder {
    /// `cargo build --target <triple>` (Windows: Debian's mingw-w64 linker).
    Cargo,
    /// `cargo zigbuild --target <zig_target>`: zig links against a glibc floor (Linux) or
    /// without an SDK (macOS).
    Zig(&'static str),
}

#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 3.0 platform tuple, also the name on the command line.
    pub name: &'static str,
    pub triple: &'static str,
    pub builder: Builder,
    /// The FMI 2.0 `binaries/` folder, where FMI 2.0 has a name for this machine.
    pub fmi2_dir: Option<&'static str>,
    /// File name of a cdylib: prefix and extension.
    pub lib_prefix: &'static str,
    pub lib_ext: &'static str,
}

/// The oldest macOS the binaries load on (the Mach-O LC_BUILD_VERSION minos). Without it zig
/// stamps the newest it knows, and macOS refuses the library on every older system.
pub const MACOSX_DEPLOYMENT_TARGET: &str = "11.0";

pub const PLATFORMS: &[Platform] = &[
    // glibc 2.17 (CentOS 7, Ubuntu 14.04 and later); the host toolchain's default needs 2.35.
    Platform {
        name: "x86_64-linux",
        triple: "x86_64-unknown-linux-gnu",
        builder: Builder::Zig("x86_64-unknown-linux-gnu.2.17"),
        fmi2_dir: Some("linux64"),
        lib_prefix: "lib",
        lib_ext: "so",
    },
    Platform {
        name: "x86_64-windows",
        triple: "x86_64-pc-windows-gnu",
        builder: Builder::Cargo,
        fmi2_dir: Some("win64"),
        lib_prefix: "",
        lib_ext: "dll",
    },
    Platform {
        name: "x86_64-darwin",
        triple: "x86_64-apple-darwin",
        builder: Builder::Zig("x86_64-apple-darwin"),
        fmi2_dir: Some("darwin64"),
        lib_prefix: "lib",
        lib_ext: "dylib",
    },
    Platform {
        name: "aarch64-darwin",
        triple: "aarch64-apple-darwin",
        builder: Builder::Zig("aarch64-apple-darwin"),
        // Joins x86_64-darwin in FMI 2.0's darwin64 as a universal binary.
        fmi2_dir: Some("darwin64"),
        lib_prefix: "lib",
        lib_ext: "dylib",
    },
    Platform {
        name: "aarch64-linux",
        triple: "aarch64-unknown-linux-gnu",
        builder: Builder::Zig("aarch64-unknown-linux-gnu.2.17"),
        fmi2_dir: None,
        lib_prefix: "lib",
        lib_ext: "so",
    },
];

/// What `--platforms` selects: the host's own build (fast, what the paper's job and the test
/// suite load), or cross builds from [`PLATFORMS`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Selection {
    Host,
    Cross(Vec<&'static Platform>),
}

/// `host`, `all`, or a comma-separated list of platform tuples.
pub fn parse(list: &str) -> Result<Selection> {
    match list {
        "host" => return Ok(Selection::Host),
        "all" => return Ok(Selection::Cross(PLATFORMS.iter().collect())),
        _ => {}
    }
    let mut chosen: Vec<&'static Platform> = Vec::new();
    for name in list.split(',').map(str::trim) {
        let p = PLATFORMS.iter().find(|p| p.name == name).ok_or_else(|| {
            let known: Vec<&str> = PLATFORMS.iter().map(|p| p.name).collect();
            format!(
                "--platforms: unknown platform {name:?} (known: host, all, {})",
                known.join(", ")
            )
        })?;
        if !chosen.contains(&p) {
            chosen.push(p);
        }
    }
    // Keep the table's order, so the zip's entries do not depend on how the list was typed.
    chosen.sort_by_key(|p| PLATFORMS.iter().position(|q| q == *p));
    Ok(Selection::Cross(chosen))
}

impl Platform {
    pub fn library_file(&self, package: &str) -> String {
        format!("{}{}.{}", self.lib_prefix, package.replace('-', "_"), self.lib_ext)
    }
    /// Where cargo writes the release library (zig's glibc suffix is not part of the folder).
    pub fn library_path(&self, paths: &Paths, package: &str) -> PathBuf {
        paths.target.join(self.triple).join("release").join(self.library_file(package))
    }
}

/// Prepends the project's venv to PATH, where `scripts/release.sh` installs cargo-zigbuild and zig.
fn with_venv(cmd: &mut Command, root: &Path) {
    let venv = root.join(".venv").join("bin");
    if venv.is_dir() {
        let path = std::env::var_os("PATH").unwrap_or_default();
        let mut dirs = vec![venv];
        dirs.extend(std::env::split_paths(&path));
        if let Ok(joined) = std::env::join_paths(dirs) {
            cmd.env("PATH", joined);
        }
    }
}

/// Builds the release libraries of `packages` for `platforms`: the zig ones in one cargo
/// invocation with a `--target` each, so that the two cores build one platform's rapier while the
/// other's links (built one by one, each spent half its time on the rapier → plant-fmu chain
/// alone); the others (Windows: Debian's mingw-w64 linker) one invocation each.
pub fn build(paths: &Paths, platforms: &[&Platform], packages: &[&str]) -> Result<()> {
    let zig: Vec<&Platform> =
        platforms.iter().copied().filter(|p| matches!(p.builder, Builder::Zig(_))).collect();
    for p in platforms.iter().filter(|p| p.builder == Builder::Cargo) {
        build_one_invocation(paths, &[p], packages)?;
    }
    if !zig.is_empty() {
        build_one_invocation(paths, &zig, packages)?;
    }
    Ok(())
}

/// One `cargo build` (or `cargo zigbuild`) for `platforms`, which share a builder.
fn build_one_invocation(paths: &Paths, platforms: &[&Platform], packages: &[&str]) -> Result<()> {
    let mut cmd = cargo();
    cmd.current_dir(&paths.root);
    with_venv(&mut cmd, &paths.root);
    cmd.arg(match platforms[0].builder {
        Builder::Cargo => "build",
        Builder::Zig(_) => "zigbuild",
    });
    cmd.args(["--release", "--lib"]);
    for platform in platforms {
        let target = match platform.builder {
            Builder::Cargo => platform.triple,
            Builder::Zig(t) => t,
        };
        cmd.args(["--target", target]);
        if platform.triple.contains("linux") {
            // portable-math's definitions of sin, exp, ... must bind inside the library: without
            // this the dynamic loader resolves them to the host process's libm, loaded first.
            let var = format!("CARGO_TARGET_{}_RUSTFLAGS", platform.triple.replace('-', "_"));
            cmd.env(var.to_uppercase(), "-C link-arg=-Wl,-Bsymbolic");
            // A RUSTFLAGS (or its encoded form) in the caller's environment would take the place
            // of the per-target flags and drop -Bsymbolic silently; as when this build set
            // RUSTFLAGS itself, the caller's do not reach it.
            cmd.env_remove("RUSTFLAGS").env_remove("CARGO_ENCODED_RUSTFLAGS");
        }
        if platform.triple.ends_with("apple-darwin") {
            cmd.env("MACOSX_DEPLOYMENT_TARGET", MACOSX_DEPLOYMENT_TARGET);
        }
    }
    for p in packages {
        cmd.args(["-p", p, "--features", &format!("{p}/portable-math")]);
    }
    let names: Vec<&str> = platforms.iter().map(|p| p.name).collect();
    println!("building {}", names.join(", "));
    run_checked(
        &mut cmd,
        &format!("the {} build (scripts/release.sh installs its toolchain)", names.join(", ")),
    )
}

/// A universal ("fat") Mach-O of thin ones: big-endian header, one record per architecture, each
/// slice aligned to 2^14 (arm64's page; x86-64 needs only 2^12). What `lipo -create` writes; done
/// here because no lipo ships with the toolchains on this machine.
pub fn universal_macho(slices: &[&[u8]]) -> Result<Vec<u8>> {
    const ALIGN_LOG2: u32 = 14;
    const ALIGN: usize = 1 << ALIGN_LOG2;
    let mut out = Vec::new();
    out.extend_from_slice(&0xcafe_babe_u32.to_be_bytes());
    out.extend_from_slice(&(slices.len() as u32).to_be_bytes());
    let mut offset = ALIGN;
    let mut records = Vec::new();
    for s in slices {
        if s.len() < 12 || s[..4] != 0xfeed_facf_u32.to_le_bytes() {
            return Err("universal Mach-O: a slice is not a 64-bit little-endian Mach-O".into());
        }
        let cputype = u32::from_le_bytes(s[4..8].try_into().expect("4 bytes"));
        // The capability bits (top byte) belong to the slice's own header, not the fat record.
        let cpusubtype = u32::from_le_bytes(s[8..12].try_into().expect("4 bytes")) & 0x00ff_ffff;
        for v in [cputype, cpusubtype, offset as u32, s.len() as u32, ALIGN_LOG2] {
            records.extend_from_slice(&v.to_be_bytes());
        }
        offset += s.len().div_ceil(ALIGN) * ALIGN;
    }
    out.extend_from_slice(&records);
    for s in slices {
        out.resize(out.len().div_ceil(ALIGN) * ALIGN, 0);
        out.extend_from_slice(s);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_keep_the_table_order_and_name_unknown_platforms() {
        let Selection::Cross(p) = parse("aarch64-linux, x86_64-linux,aarch64-linux").unwrap()
        else {
            panic!("host")
        };
        assert_eq!(p.iter().map(|p| p.name).collect::<Vec<_>>(), ["x86_64-linux", "aarch64-linux"]);
        let e = parse("x86_64-linux,win32").unwrap_err();
        assert!(e.contains("\"win32\"") && e.contains("x86_64-windows"), "{e}");
        assert_eq!(parse("host").unwrap(), Selection::Host);
        let Selection::Cross(all) = parse("all").unwrap() else { panic!("host") };
        assert_eq!(all.len(), PLATFORMS.len());
    }

    #[test]
    fn a_universal_macho_holds_each_slice_at_its_recorded_offset() {
        let mut x86 = vec![0u8; 5000];
        x86[..4].copy_from_slice(&0xfeed_facf_u32.to_le_bytes());
        x86[4..8].copy_from_slice(&0x0100_0007_u32.to_le_bytes()); // CPU_TYPE_X86_64
        x86[8..12].copy_from_slice(&0x8000_0003_u32.to_le_bytes()); // ALL, with a capability bit
        let mut arm = vec![7u8; 20000];
        arm[..4].copy_from_slice(&0xfeed_facf_u32.to_le_bytes());
        arm[4..8].copy_from_slice(&0x0100_000c_u32.to_le_bytes()); // CPU_TYPE_ARM64
        arm[8..12].copy_from_slice(&0u32.to_le_bytes());
        let fat = universal_macho(&[&x86, &arm]).unwrap();
        let be = |at: usize| u32::from_be_bytes(fat[at..at + 4].try_into().unwrap());
        assert_eq!((be(0), be(4)), (0xcafe_babe, 2));
        for (k, slice) in [&x86, &arm].into_iter().enumerate() {
            let rec = 8 + 20 * k;
            let (off, size, align) = (be(rec + 8) as usize, be(rec + 12) as usize, be(rec + 16));
            assert_eq!(&fat[off..off + size], slice.as_slice());
            assert_eq!(off % (1 << align), 0);
            assert_eq!(be(rec), u32::from_le_bytes(slice[4..8].try_into().unwrap()));
        }
        assert_eq!(be(8 + 4), 3, "capability bits stay in the slice");
        assert!(universal_macho(&[&[0u8; 16][..]]).is_err());
    }
}
