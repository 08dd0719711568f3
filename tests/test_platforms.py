"""The FMUs for other platforms (`cargo xtask fmu --platforms all`), checked as far as this x86-64
Linux machine can: every binary where it can run (the Windows DLL under wine, the aarch64 library
under qemu-user, the glibc-2.17 library natively) drives the same scripted closed loop — the paper's
fault case, thrusters 1 and 5 failing at 120 s, 150 s at 0.01 s — through one C program compiled
for each platform (tests/platforms/closed_loop.c), which prints a hash over the bits of every value
passed between the FMUs. The runs must print the same bits. For macOS, which cannot run here, the
static checks: architectures, minimum OS, exports, linked libraries.

The FMUs come from `target/fmu-platforms/` (scripts/test.sh builds them there with
`cargo xtask fmu --platforms all --out target/fmu-platforms`), or from $ODIN_PLATFORM_FMUS.
Without them (or a tool) the tests skip, and such skips are expected unless
ODIN_REQUIRE_PLATFORMS=1 (the test command sets it): then they fail the run (tests/skip_policy.py).
docs/fmi.md has the platform table and what each check costs.
"""
import os
import pathlib
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import fmpy.validation
import pytest

from skip_policy import skip

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = pathlib.Path(os.environ.get("ODIN_PLATFORM_FMUS", ROOT / "target" / "fmu-platforms"))
HOST_FMU_DIR = ROOT / "target" / "fmu"
DRIVER = ROOT / "tests" / "platforms" / "closed_loop.c"
PRNG_SHIM = ROOT / "tests" / "platforms" / "process_prng.c"

FMI2 = {"linux64": "so", "win64": "dll", "darwin64": "dylib"}
FMI3 = {"x86_64-linux": "so", "aarch64-linux": "so", "x86_64-windows": "dll",
        "x86_64-darwin": "dylib", "aarch64-darwin": "dylib"}
FMUS = {"OdinRegionController": FMI2, "OdinPlant": FMI2, "Dahlquist": FMI2,
        "OdinRegionController3": FMI3, "OdinPlant3": FMI3}
# The C math functions: the portable build defines them itself (portable-math), so no binary may
# take them from the platform's C library.
C_MATH = {"sin", "cos", "tan", "sincos", "sincosf", "__sincos_stret", "__sincosf_stret", "asin", "acos", "atan", "atan2", "exp",
          "exp2", "expm1", "log", "log2", "log10", "log1p", "pow", "hypot", "_hypot", "cbrt", "sinh",
          "cosh", "tanh", "sinf", "cosf", "acosf", "asinf", "atan2f", "expf", "logf", "powf"}


def _fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.exists():
        skip("platform-fmus", f"{path} not built")
    return path


def _tool(cmd, need):
    if shutil.which(cmd) is None:
        skip(need, f"{cmd} not found")
    return cmd


@pytest.fixture(scope="module")
def extracted(tmp_path_factory):
    out = {}
    base = tmp_path_factory.mktemp("fmus")
    for name in FMUS:
        d = base / name
        with zipfile.ZipFile(_fmu(name)) as z:
            z.extractall(d)
        out[name] = d
    return out


def _guid(fmu_dir):
    root = ET.parse(fmu_dir / "modelDescription.xml").getroot()
    return root.get("guid") or root.get("instantiationToken")


def _variables(fmu_dir):
    root = ET.parse(fmu_dir / "modelDescription.xml").getroot()
    return {v.get("name"): int(v.get("valueReference")) for v in root.iter("ScalarVariable")}


# --- every FMU lists every platform -------------------------------------------------------------

@pytest.mark.parametrize("name", list(FMUS))
def test_every_fmu_ships_every_platform(name):
    with zipfile.ZipFile(_fmu(name)) as z:
        names = set(z.namelist())
    for platform, ext in FMUS[name].items():
        assert f"binaries/{platform}/{name}.{ext}" in names, f"{name}: no {platform} binary"
    if FMUS[name] is FMI2:
        # fmpy's own reading of the zip (what it tells a user whose platform is missing).
        assert set(fmpy.supported_platforms(str(_fmu(name)))) >= {"linux64", "win64", "darwin64"}


def test_the_fmi3_fmus_ship_the_same_libraries_as_the_fmi2_ones(extracted):
    # One library per platform carries both interfaces; a second build would be a second thing
    # to test.
    for two, three in [("OdinPlant", "OdinPlant3"), ("OdinRegionController", "OdinRegionController3")]:
        for fmi2_dir, fmi3_dir, ext in [("linux64", "x86_64-linux", "so"), ("win64", "x86_64-windows", "dll")]:
            a = (extracted[two] / "binaries" / fmi2_dir / f"{two}.{ext}").read_bytes()
            b = (extracted[three] / "binaries" / fmi3_dir / f"{three}.{ext}").read_bytes()
            assert a == b, f"{three}/{fmi3_dir} differs from {two}/{fmi2_dir}"


# --- ELF: the glibc floor, and no C math imported ------------------------------------------------

def _elf_libraries(extracted):
    for name, table in FMUS.items():
        for platform, ext in table.items():
            if ext == "so":
                yield name, platform, extracted[name] / "binaries" / platform / f"{name}.{ext}"


def test_linux_binaries_need_at_most_glibc_2_17_and_no_libgcc(extracted):
    readelf = _tool("readelf", "binutils")
    for name, platform, lib in _elf_libraries(extracted):
        versions = subprocess.run([readelf, "-V", "-W", str(lib)], capture_output=True, text=True, check=True).stdout
        needed = {tuple(int(x) for x in v.split("_")[1].split(".")) for v in
                  (w.strip("()") for w in versions.split()) if v.startswith("GLIBC_") and v[6:7].isdigit()}
        assert needed, f"{name} {platform}: no GLIBC version needs found (readelf output changed?)"
        assert max(needed) <= (2, 17), f"{name} {platform} needs GLIBC_{'.'.join(map(str, max(needed)))}"
        dynamic = subprocess.run([readelf, "-d", "-W", str(lib)], capture_output=True, text=True, check=True).stdout
        assert "libgcc_s" not in dynamic, f"{name} {platform} needs libgcc_s (not on every system)"


def test_no_binary_takes_its_math_from_the_c_library(extracted):
    readelf = _tool("readelf", "binutils")
    objdump = _tool("objdump", "binutils")
    for name, platform, lib in _elf_libraries(extracted):
        syms = subprocess.run([readelf, "--dyn-syms", "-W", str(lib)], capture_output=True, text=True, check=True).stdout
        undefined = {line.split()[7].split("@")[0] for line in syms.splitlines()
                     if len(line.split()) >= 8 and line.split()[6] == "UND"}
        assert not undefined & C_MATH, f"{name} {platform} imports {sorted(undefined & C_MATH)}"
    for name, table in FMUS.items():
        for platform, ext in table.items():
            lib = extracted[name] / "binaries" / platform / f"{name}.{ext}"
            if ext == "dll":
                dump = subprocess.run([objdump, "-p", str(lib)], capture_output=True, text=True, check=True).stdout
                # The import tables only (the export table lists what portable-math defines).
                imports = dump.split("The Import Tables", 1)[1].split("Export Table", 1)[0]
                imported = {line.split()[-1] for line in imports.splitlines() if line.startswith("\t") and line.split()}
                assert "vfprintf" in imported, f"{name} {platform}: the import table was not read"
                assert not imported & C_MATH, f"{name} {platform} imports {sorted(imported & C_MATH)}"
            elif ext == "dylib":
                for arch, macho in _slices(lib.read_bytes()):
                    undefined = {s[1:] for s in _macho(macho)["undefined"]}
                    assert not undefined & C_MATH, f"{name} {platform} {arch} imports {sorted(undefined & C_MATH)}"


# --- Mach-O: what can be checked without a Mac ---------------------------------------------------

CPU = {0x01000007: "x86_64", 0x0100000C: "arm64"}


def _slices(data):
    """(architecture, thin Mach-O bytes) of a thin or universal binary."""
    if data[:4] == b"\xca\xfe\xba\xbe":
        n = struct.unpack(">I", data[4:8])[0]
        out = []
        for k in range(n):
            cputype, _sub, offset, size, _align = struct.unpack(">5I", data[8 + 20 * k:28 + 20 * k])
            out.append((CPU.get(cputype, hex(cputype)), data[offset:offset + size]))
        return out
    cputype = struct.unpack("<I", data[4:8])[0]
    return [(CPU.get(cputype, hex(cputype)), data)]


def _macho(data):
    """The load commands a loader looks at: file type, minimum macOS, linked dylibs, exported and
    undefined symbols (from LC_SYMTAB)."""
    magic, cputype, _sub, filetype, ncmds, _size, _flags, _res = struct.unpack("<8I", data[:32])
    assert magic == 0xFEEDFACF, "not a 64-bit Mach-O"
    info = {"filetype": filetype, "cpu": CPU.get(cputype), "dylibs": [], "minos": None,
            "exported": set(), "undefined": set()}  # exported: from the export trie
    at = 32
    for _ in range(ncmds):
        cmd, size = struct.unpack("<2I", data[at:at + 8])
        if cmd == 0x32:  # LC_BUILD_VERSION: platform, minos (xxxx.yy.zz)
            platform, minos = struct.unpack("<2I", data[at + 8:at + 16])
            info["minos"] = (platform, minos >> 16, (minos >> 8) & 0xFF)
        elif cmd == 0x24:  # LC_VERSION_MIN_MACOSX
            minos = struct.unpack("<I", data[at + 8:at + 12])[0]
            info["minos"] = (1, minos >> 16, (minos >> 8) & 0xFF)
        elif cmd in (0xC, 0x80000018):  # LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB
            off = struct.unpack("<I", data[at + 8:at + 12])[0]
            info["dylibs"].append(data[at + off:at + size].split(b"\0")[0].decode())
        elif cmd in (0x80000033, 0x80000022):  # LC_DYLD_EXPORTS_TRIE, LC_DYLD_INFO_ONLY
            off, size_ = struct.unpack("<2I", data[at + 8:at + 16]) if cmd == 0x80000033 else \
                struct.unpack("<2I", data[at + 40:at + 48])
            info["exported"] |= _export_trie(data[off:off + size_])
        elif cmd == 0x2:  # LC_SYMTAB
            symoff, nsyms, stroff, _strsize = struct.unpack("<4I", data[at + 8:at + 24])
            for k in range(nsyms):
                strx, ntype, _sect, _desc, _value = struct.unpack("<IBBHQ", data[symoff + 16 * k:symoff + 16 * k + 16])
                name = data[stroff + strx:data.index(b"\0", stroff + strx)].decode()
                if ntype & 0xE0:  # a debugging symbol
                    continue
                if ntype & 0x01 and (ntype & 0x0E) == 0:  # N_EXT, N_UNDF
                    info["undefined"].add(name)
        at += size
    return info


def _uleb(data, at):
    value = shift = 0
    while True:
        byte = data[at]
        at += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return value, at


def _export_trie(trie):
    """The names dyld can look up: the export trie's terminal nodes (what `nm -gU` lists)."""
    names, stack = set(), [(0, "")]
    while stack:
        node, prefix = stack.pop()
        terminal, at = _uleb(trie, node)
        if terminal:
            names.add(prefix)
        at += terminal
        for _ in range(trie[at]):
            at += 1
            end = trie.index(b"\0", at)
            edge = trie[at:end].decode()
            child, at = _uleb(trie, end + 1)
            at -= 1
            stack.append((child, prefix + edge))
    return names


@pytest.mark.parametrize("name", list(FMUS))
def test_macos_binaries_load_on_macos_11_and_export_their_interface(name, extracted):
    version = "3" if FMUS[name] is FMI3 else "2"
    symbol = "_fmi3InstantiateCoSimulation" if version == "3" else "_fmi2Instantiate"
    dirs = ["x86_64-darwin", "aarch64-darwin"] if version == "3" else ["darwin64"]
    seen = set()
    for d in dirs:
        slices = _slices((extracted[name] / "binaries" / d / f"{name}.dylib").read_bytes())
        if d == "darwin64":
            # FMI 2.0 has one macOS folder for both machines: a universal binary.
            assert sorted(a for a, _ in slices) == ["arm64", "x86_64"], f"{name} darwin64: {[a for a, _ in slices]}"
        for arch, macho in slices:
            info = _macho(macho)
            seen.add(arch)
            assert info["filetype"] == 6, f"{name} {d} {arch}: not a dylib (MH_DYLIB)"
            assert info["minos"] is not None and info["minos"][0] == 1, f"{name} {d} {arch}: no macOS minimum"
            assert info["minos"][1:] <= (11, 0), f"{name} {d} {arch} needs macOS {info['minos'][1:]}"
            assert symbol in info["exported"], f"{name} {d} {arch} does not export {symbol}"
            outside = [p for p in info["dylibs"] if not p.startswith(("/usr/lib/", "/System/Library/"))]
            assert not outside, f"{name} {d} {arch} links {outside}"
    assert seen == {"x86_64", "arm64"}


# --- one closed loop on every platform this machine can run -------------------------------------

def _zig_cc(target, source, out, *extra):
    try:
        import ziglang  # noqa: F401  (pip, by scripts/cross-toolchains.sh)
    except ImportError:
        skip("ziglang", "the ziglang package is not installed")
    subprocess.run([sys.executable, "-m", "ziglang", "cc", "-target", target, "-O2", "-o", str(out), str(source), *extra],
                   check=True, capture_output=True, cwd=out.parent)
    return out


def _mingw_cc(source, out, *extra):
    # The Windows programs come from Debian's mingw-w64 gcc (the DLLs' linker, already installed),
    # not zig: zig builds the whole mingw-w64 C runtime from source on its first Windows target,
    # about 160 s of a fresh machine's suite.
    gcc = _tool("x86_64-w64-mingw32-gcc", "mingw")
    # mingw-w64's own C99 printf, not msvcrt's: the driver prints %llx.
    subprocess.run([gcc, "-O2", "-D__USE_MINGW_ANSI_STDIO=1", "-o", str(out), str(source), *extra], check=True,
                   capture_output=True, cwd=out.parent)
    return out


def _script(path, plant_vars, controller_vars):
    lines = ["steps 15000", "h 0.01", f"controller_int {controller_vars['reference']} 1"]
    for i in range(1, 7):
        for s in ("eta", "nu"):
            lines.append(f"p2c {plant_vars[f'{s}[{i}]']} {controller_vars[f'{s}[{i}]']}")
    for i in range(1, 9):
        lines.append(f"c2p {controller_vars[f'F_th[{i}]']} {plant_vars[f'F_th[{i}]']}")
    for i in (1, 5):  # the paper's fault: thrusters 1 and 5 at 120 s
        lines.append(f"event 12000 {plant_vars[f'thruster_health[{i}]']} {controller_vars[f'thruster_health[{i}]']} 0")
    path.write_text("\n".join(lines) + "\n")
    return path


def _bits(stdout):
    """The hash and the final state's bits: the lines a platform must reproduce exactly."""
    lines = [line.split(" value ")[0] for line in stdout.replace("\r", "").splitlines() if line]
    assert lines and lines[0].startswith("steps 15000"), stdout
    return lines


def _values(stdout):
    return [float(line.split(" value ")[1]) for line in stdout.replace("\r", "").splitlines() if " value " in line]


@pytest.fixture(scope="module")
def loop(extracted, tmp_path_factory):
    work = tmp_path_factory.mktemp("loop")
    plant, controller = extracted["OdinPlant"], extracted["OdinRegionController"]
    script = _script(work / "script.txt", _variables(plant), _variables(controller))
    guids = (_guid(plant), _guid(controller))

    def run(cmd_prefix, exe, plant_lib, controller_lib, cwd, env=None):
        cmd = [*cmd_prefix, str(exe), str(plant_lib), guids[0], str(controller_lib), guids[1], str(script)]
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, env=env, timeout=300)
        assert r.returncode == 0, f"{' '.join(cmd)}: {r.stderr[-2000:]}"
        return r.stdout

    return work, run


@pytest.fixture(scope="module")
def native(loop, extracted):
    work, run = loop
    exe = _zig_cc("x86_64-linux-gnu.2.17", DRIVER, work / "closed_loop_x86_64")
    b = "binaries/linux64"
    return run([], exe, extracted["OdinPlant"] / b / "OdinPlant.so",
               extracted["OdinRegionController"] / b / "OdinRegionController.so", work)


def test_the_windows_dll_under_wine_gives_the_linux_bits(loop, native, extracted):
    work, run = loop
    wine = _tool("wine", "wine")
    win = work / "win"
    win.mkdir(exist_ok=True)
    exe = _mingw_cc(DRIVER, win / "closed_loop.exe")
    # Only the test prefix gets ProcessPrng (wine 8.0 lacks it; Rust's std links it): the DLLs
    # are copied unchanged from the FMUs.
    _mingw_cc(PRNG_SHIM, win / "bcryptprimitives.dll", "-shared", "-ladvapi32")
    for name in ("OdinPlant", "OdinRegionController"):
        shutil.copy(extracted[name] / "binaries" / "win64" / f"{name}.dll", win / f"{name}.dll")
    env = dict(os.environ, WINEPREFIX=str(work / "wineprefix"), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    subprocess.run([wine, "wineboot", "-i"], env=env, capture_output=True, timeout=300)
    out = run([wine], exe.name, "OdinPlant.dll", "OdinRegionController.dll", win, env)
    assert _bits(out) == _bits(native)


def test_the_aarch64_library_under_qemu_gives_the_linux_bits(loop, native, extracted):
    work, run = loop
    qemu = _tool("qemu-aarch64", "qemu-user")
    sysroot = pathlib.Path("/usr/aarch64-linux-gnu")
    if not (sysroot / "lib" / "ld-linux-aarch64.so.1").exists():
        skip("aarch64-libc", f"no {sysroot / 'lib' / 'ld-linux-aarch64.so.1'}")
    exe = _zig_cc("aarch64-linux-gnu.2.17", DRIVER, work / "closed_loop_aarch64")
    # The aarch64 library is in the FMI 3.0 FMUs (FMI 2.0 has no ARM name); it carries the FMI 2.0
    # symbols too, which the driver calls, against the FMI 2.0 description's GUID.
    b = "binaries/aarch64-linux"
    out = run([qemu, "-L", str(sysroot)], exe, extracted["OdinPlant3"] / b / "OdinPlant3.so",
              extracted["OdinRegionController3"] / b / "OdinRegionController3.so", work)
    assert _bits(out) == _bits(native)


def test_the_portable_build_stays_close_to_the_host_build(loop, native):
    # The host build (target/fmu, the platform's libm) and the portable one (portable-math) differ
    # in the last bits of sin, exp, ...; over the whole closed loop that must stay far below
    # anything a user sees (docs/fmi.md has the measured number).
    work, run = loop
    host_plant = HOST_FMU_DIR / "OdinPlant.fmu"
    host_controller = HOST_FMU_DIR / "OdinRegionController.fmu"
    if not (host_plant.exists() and host_controller.exists()):
        skip("fmus", "no host build in target/fmu")
    d = work / "host"
    for f in (host_plant, host_controller):
        with zipfile.ZipFile(f) as z:
            z.extractall(d / f.stem)
    exe = work / "closed_loop_x86_64"
    b = "binaries/linux64"
    host = run([], exe, d / "OdinPlant" / b / "OdinPlant.so", d / "OdinRegionController" / b / "OdinRegionController.so", work)
    deviation = max(abs(a - b) for a, b in zip(_values(host), _values(native)))
    print(f"portable vs host libm, final state after 150 s: max |difference| = {deviation:.3g}")
    assert deviation < 1e-9


# --- the importers' own checks on the multi-platform FMUs -----------------------------------------

@pytest.mark.parametrize("name", list(FMUS))
def test_fmpy_validate_and_fmutool_check_pass(name, tmp_path):
    fmu = _fmu(name)
    problems = fmpy.validation.validate_fmu(str(fmu))
    assert not problems, f"{name}: {problems}"
    fmutool = shutil.which("fmutool", path=str(pathlib.Path(sys.executable).parent))
    assert fmutool, "fmutool is missing: pip install -r tests/requirements.txt"
    r = subprocess.run([fmutool, "-input", str(fmu), "-check"], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "ERROR" not in out and "No semantic error" in out, out[-3000:]
