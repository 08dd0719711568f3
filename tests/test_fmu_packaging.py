"""What every FMU of target/fmu carries besides its binary, checked with tools we did not write:

- `fmutool -check` (fmu-manipulation-toolbox: the FMI 2.0 / 3.0 schemas and semantics) passes on
  each FMU, and fails on a copy with one broken attribute (so the check can fail);
- documentation/index.html lists every variable of the description (read by fmpy) with its unit
  and range, and documentation/licenses/ holds the licence;
- one generationTool, a generationDateAndTime in UTC;
- angles are shown in degrees (DisplayUnit factor 180/pi) and every declared range is one the FMU
  enforces: a value beyond it is refused by the FMU itself;
- OdinPlant3.fmu (FMI 3.0, arrays) gives the same states as OdinPlant.fmu bit for bit.
"""
import datetime
import html.parser
import math
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

ALL = ("Dahlquist", "OdinRegionController", "OdinRegionController3", "OdinPlant", "OdinPlant3", "OdinNavigation", "OdinNavigation3")
ANGLE_UNITS = {"rad": "deg", "rad/s": "deg/s", "rad/s2": "deg/s2"}


@pytest.fixture(scope="module")
def fmus(fmu_dir):
    paths = {n: fmu_dir / f"{n}.fmu" for n in ALL}
    missing = [str(p) for p in paths.values() if not p.exists()]
    if missing:
        pytest.fail(f"missing {missing}: run `cargo xtask fmu` first", pytrace=False)
    return paths


def fmutool():
    exe = shutil.which("fmutool", path=str(pathlib.Path(sys.executable).parent))
    if exe is None:
        pytest.fail("fmutool is missing: pip install -r tests/requirements.txt", pytrace=False)
    return exe


@pytest.mark.parametrize("name", ALL)
def test_fmutool_check_passes(fmus, name, tmp_path):
    r = subprocess.run([fmutool(), "-input", str(fmus[name]), "-check"], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "ERROR" not in out, out
    assert "No semantic error" in out, out


def test_fmutool_check_finds_a_broken_description(fmus, tmp_path):
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(fmus["Dahlquist"]) as z, zipfile.ZipFile(broken, "w") as out:
        for item in z.infolist():
            data = z.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'causality="parameter"', b'causality="bogus"', 1)
            out.writestr(item, data)
    r = subprocess.run([fmutool(), "-input", str(broken), "-check"], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert r.returncode != 0 and "bogus" in r.stdout + r.stderr


class _Cells(html.parser.HTMLParser):
    """The rows of the page's variable table, as lists of cell texts."""

    def __init__(self):
        super().__init__()
        self.rows, self._row, self._cell = [], None, None

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self._row = []
        elif tag in ("td", "th") and self._row is not None:
            self._cell = ""

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self._row.append(self._cell)
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data


@pytest.mark.parametrize("name", ALL)
def test_documentation_lists_every_variable_with_unit_and_range(fmus, name):
    md = read_model_description(str(fmus[name]))
    with zipfile.ZipFile(fmus[name]) as z:
        names = z.namelist()
        assert "documentation/index.html" in names and "documentation/licenses/license.txt" in names, names
        page = z.read("documentation/index.html").decode("utf-8")
        assert "MIT OR Apache-2.0" in z.read("documentation/licenses/license.txt").decode() or "Apache" in page
    parser = _Cells()
    parser.feed(page)
    header = parser.rows[0]
    rows = {r[0]: dict(zip(header, r)) for r in parser.rows[1:]}
    assert len(rows) == len(md.modelVariables), (len(rows), len(md.modelVariables))
    for v in md.modelVariables:
        row = rows.get(v.name)
        assert row is not None, f"{name}: {v.name} is not on the page"
        assert row["value reference"] == str(v.valueReference), v.name
        assert row["causality"] == v.causality, v.name
        if v.unit:
            assert row["unit"].split(" ")[0] == v.unit, (v.name, row["unit"], v.unit)
        declared = [float(b) for b in (v.min, v.max) if b is not None]
        shown = [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", row["range"])]
        assert shown == declared, (v.name, row["range"], declared)
    assert "Ismail" in page and "Fault-Tolerant Region-Based Control" in page


def test_one_generation_tool_and_a_utc_generation_time(fmus):
    mds = {n: read_model_description(str(p)) for n, p in fmus.items()}
    assert len({md.generationTool for md in mds.values()}) == 1, {n: md.generationTool for n, md in mds.items()}
    stamps = set()
    for n, md in mds.items():
        when = md.generationDateAndTime
        assert when and when.endswith("Z"), (n, when)
        t = datetime.datetime.strptime(when, "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc)
        assert datetime.datetime(2026, 1, 1, tzinfo=datetime.timezone.utc) < t <= datetime.datetime.now(datetime.timezone.utc)
        stamps.add(when)
    assert len(stamps) == 1, "one build stamps every FMU alike"


@pytest.mark.parametrize("name", ["OdinRegionController", "OdinRegionController3", "OdinPlant", "OdinPlant3", "OdinNavigation", "OdinNavigation3"])
def test_angles_are_shown_in_degrees(fmus, name):
    md = read_model_description(str(fmus[name]))
    units = {u.name: u for u in md.unitDefinitions}
    for unit, display in ANGLE_UNITS.items():
        if unit in units:
            shown = {d.name: d.factor for d in units[unit].displayUnits}
            assert math.isclose(shown[display], 180.0 / math.pi, rel_tol=1e-15), (unit, shown)
    angles = [v for v in md.modelVariables if v.unit in ANGLE_UNITS]
    if md.fmiVersion == "2.0":
        assert angles, "the FMI 2.0 tables have angle variables"
    for v in angles:
        assert v.displayUnit == ANGLE_UNITS[v.unit], (v.name, v.displayUnit)


@pytest.mark.parametrize("name", ["OdinRegionController", "OdinPlant", "Dahlquist", "OdinNavigation"])
def test_every_declared_range_is_enforced_by_the_fmu(fmus, name):
    md = read_model_description(str(fmus[name]))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmus[name])), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="r")
    fmu.instantiate(loggingOn=False)
    fmu.setupExperiment(startTime=0.0)
    ranged = [v for v in md.modelVariables if v.causality in ("input", "parameter") and (v.min is not None or v.max is not None)]
    assert ranged, f"{name} declares ranges"
    try:
        for v in ranged:
            setter = {"Real": fmu.setReal, "Integer": fmu.setInteger}[v.type]
            cast = float if v.type == "Real" else int
            for bound, beyond in ((v.min, -1), (v.max, +1)):
                if bound is None:
                    continue
                with pytest.raises(FMICallException):
                    setter([v.valueReference], [cast(float(bound)) + beyond])
            # The start value lies in the range and is accepted (the refused calls changed nothing).
            setter([v.valueReference], [cast(float(v.start))])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    finally:
        fmu.terminate()
        fmu.freeInstance()


def _plant(path, fmi3):
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    cls = FMU3Slave if fmi3 else FMU2Slave
    fmu = cls(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="p")
    fmu.instantiate() if fmi3 else fmu.instantiate(loggingOn=False)
    return md, vr, fmu


def test_fmi3_plant_gives_the_fmi2_plants_states_bit_for_bit(fmus):
    md2, vr2, p2 = _plant(fmus["OdinPlant"], False)
    md3, vr3, p3 = _plant(fmus["OdinPlant3"], True)
    assert md3.fmiVersion == "3.0" and [int(d.start) for d in next(v for v in md3.modelVariables if v.name == "F_th").dimensions] == [8]
    s2 = lambda name, n: [vr2[f"{name}[{i}]"] for i in range(1, n + 1)]
    p2.setupExperiment(startTime=0.0)
    p2.enterInitializationMode()
    p2.setReal(s2("eta_start", 6), [1.5, 0.0, -1.2, 0.0, 0.0, 0.3])
    p2.exitInitializationMode()
    p3.enterInitializationMode(startTime=0.0)
    p3.setFloat64([vr3["eta_start"]], [1.5, 0.0, -1.2, 0.0, 0.0, 0.3])
    p3.exitInitializationMode()
    rng = np.random.default_rng(11)
    out2, out3 = [], []
    for k in range(400):
        f = rng.normal(0.0, 20.0, 8)
        health = np.ones(8)
        if k >= 200:
            health[[0, 4]] = 0.0
        current = [0.2, -0.1, 0.0]
        p2.setReal(s2("F_th", 8) + s2("thruster_health", 8) + s2("current", 3), [*f, *health, *current])
        p3.setFloat64([vr3["F_th"], vr3["thruster_health"], vr3["current"]], [*f, *health, *current])
        p2.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        p3.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        out2.append(p2.getReal(s2("eta", 6) + s2("nu", 6)))
        out3.append(list(p3.getFloat64([vr3["eta"]], 6)) + list(p3.getFloat64([vr3["nu"]], 6)))
    out2, out3 = np.array(out2), np.array(out3)
    assert np.ptp(out2[:, :3], axis=0).max() > 0.05, "the commands move the vehicle"
    assert np.array_equal(out2, out3), np.max(np.abs(out2 - out3))
    for p in (p2, p3):
        p.terminate()
        p.freeInstance()
