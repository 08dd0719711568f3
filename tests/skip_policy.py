"""Which skips a run of the suite expects, and the one way a test skips.

A test skips only through `skip(need, why)` (or `module(need)`, which imports or skips), with
`need` a key of NEEDS: its reason then starts with "<need>: ". conftest.py registers `Plugin`,
which collects every skip of the session and, at its end, fails the run (exit status 1, the
unexpected skips listed) for any skip whose need is not expected, and for any skip that names no
need (a bare `pytest.skip`, an `importorskip`): a package that vanished from the test venv or a
tool that vanished from CI must not turn tests into silent skips.

Expected are OPTIONAL (what a run cannot be asked to have, everywhere), the platform checks
unless ODIN_REQUIRE_PLATFORMS=1 (scripts/test.sh sets it), and what ODIN_ALLOW_SKIPS names
(comma-separated keys of NEEDS, for a developer's machine without, say, Ecos).
"""
import importlib
import os

import pytest

ALLOW_VAR = "ODIN_ALLOW_SKIPS"
REQUIRE_PLATFORMS_VAR = "ODIN_REQUIRE_PLATFORMS"
_VENV = "pip install -r tests/requirements.txt"

# Everything a test may skip for: need -> how to get it (printed with the skip).
NEEDS = {
    "libcosimpy": _VENV,
    "ecospy": f"{_VENV}; its runtime libtbb12 comes from scripts/system-packages.sh",
    "rerun-sdk": _VENV,
    "fmus": "cargo xtask fmu",
    "platform-fmus": "cargo xtask fmu --platforms all --out target/fmu-platforms"
                     " --packages controller-fmu,plant-fmu,dahlquist-fmu",
    "binutils": "Debian binutils: scripts/system-packages.sh",
    "wine": "Debian wine: scripts/system-packages.sh",
    "mingw": "Debian gcc-mingw-w64-x86-64: scripts/system-packages.sh",
    "qemu-user": "Debian qemu-user: scripts/system-packages.sh",
    "aarch64-libc": "Debian libc6-arm64-cross: scripts/system-packages.sh",
    "ziglang": "scripts/cross-toolchains.sh",
    "chromium": "Debian chromium: scripts/system-packages.sh",
    "run-count": "write 'N runs' in the campaign file's header comments",
}

# Skips every run expects, with why no machine can be asked to avoid them.
OPTIONAL = {
    "run-count": "a campaign file that states no run count has none to check",
}

# The cross-platform checks (tests/test_platforms.py): their FMUs take 12-15 minutes to build and
# the emulators are Debian packages, so a developer's run may skip them; the test command may not.
PLATFORMS = ("platform-fmus", "binutils", "wine", "mingw", "qemu-user", "aarch64-libc", "ziglang")


def skip(need, why):
    """Skips the calling test for `need`, saying what is missing and how to get it."""
    if need not in NEEDS:
        raise KeyError(f"skip: unknown need {need!r} (tests/skip_policy.py NEEDS: {', '.join(NEEDS)})")
    pytest.skip(f"{need}: {why} ({NEEDS[need]})")


def module(need, name=None):
    """The module `name` (default: `need`), or a skip for `need` when it cannot be imported.
    OSError too: a package whose shared library lacks its runtime (ecospy without libtbb12)."""
    name = name or need
    try:
        return importlib.import_module(name)
    except (ImportError, OSError) as e:
        skip(need, f"cannot import {name}: {e}")


def allowed(environ):
    """The needs ODIN_ALLOW_SKIPS names; an unknown one is an error naming the variable."""
    names = {n.strip() for n in environ.get(ALLOW_VAR, "").split(",") if n.strip()}
    unknown = sorted(names - NEEDS.keys())
    if unknown:
        raise ValueError(f"{ALLOW_VAR}: unknown need {', '.join(unknown)}; known: {', '.join(NEEDS)}")
    return names


def expected(environ=os.environ):
    """The needs whose skips this run accepts."""
    platforms = set() if environ.get(REQUIRE_PLATFORMS_VAR) == "1" else set(PLATFORMS)
    return set(OPTIONAL) | platforms | allowed(environ)


def need_of(reason):
    """The need a skip's reason starts with (see `skip`), None for a skip made another way."""
    need, sep, _ = reason.removeprefix("Skipped: ").partition(": ")
    return need if sep and need in NEEDS else None


def _reason(report):
    # A skip's longrepr is (path, line, "Skipped: reason"); anything else is shown as it is.
    reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
    return reason.removeprefix("Skipped: ")


class Plugin:
    """Collects the session's skips (tests and whole modules) and fails the run on unexpected ones."""

    def __init__(self, expected_needs):
        self.expected = expected_needs
        self.unexpected = []  # (node id, reason)

    @pytest.hookimpl(wrapper=True)
    def pytest_runtest_makereport(self, item):
        # pytest places a skip where it was raised, which for skip() is always this file: -rs then
        # shows one line for all of them. The test's own place says which test it was.
        report = yield
        if report.skipped and isinstance(report.longrepr, tuple) and report.longrepr[0] == __file__:
            report.longrepr = (str(item.path), item.location[1] + 1, report.longrepr[2])
        return report

    def _record(self, report):
        # An xfail is reported as skipped too, but it is a declared outcome, not a skip.
        if report.skipped and not hasattr(report, "wasxfail"):
            reason = _reason(report)
            if need_of(reason) not in self.expected:
                self.unexpected.append((report.nodeid, reason))

    def pytest_runtest_logreport(self, report):
        self._record(report)

    def pytest_collectreport(self, report):
        self._record(report)

    def pytest_sessionfinish(self, session):
        # Not over an interruption or a usage error; "no tests ran" is what a module skip leaves.
        if self.unexpected and session.exitstatus in (pytest.ExitCode.OK, pytest.ExitCode.NO_TESTS_COLLECTED):
            session.exitstatus = pytest.ExitCode.TESTS_FAILED

    def pytest_terminal_summary(self, terminalreporter):
        if not self.unexpected:
            return
        tr = terminalreporter
        tr.section("unexpected skips", red=True, bold=True)
        tr.line(f"{len(self.unexpected)} skip(s) this run does not expect, so it fails. Install what is "
                f"missing, or allow a need on this machine with {ALLOW_VAR}=need,... "
                f"(needs: {', '.join(NEEDS)}; tests/skip_policy.py)")
        for nodeid, reason in self.unexpected:
            named = "" if need_of(reason) else "  [names no need: skip through skip_policy.skip()]"
            tr.line(f"  {nodeid}: {reason}{named}", red=True)
