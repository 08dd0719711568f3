"""Every array variable of every FMI 3.0 FMU (OdinPlant3, OdinRegionController3, OdinNavigation3,
OdinClosedLoop3) is one proper FMI 3.0 array, read from modelDescription.xml with ElementTree (not
fmpy's parser):

- declared with <Dimension start="n"/> and n > 1 (a 1-element array is a run split in pieces);
- no variable named like an element (`name[k]`) anywhere: the FMI 2.0 face's scalars have no
  place in the FMI 3.0 description (the plant's current_min was a 1-element array plus scalars
  current_min[2], current_min[3]: its elements' bounds differ);
- gettable with its full length through fmpy's FMI 3.0 API, and, where it is an input or a
  parameter, settable with its full length, reading back what was set;
- the plant's current_min takes 3 values, still refuses a negative speed limit (element 1's own
  bound, listed in its description), and its old element value references are refused by name.
"""
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

from fmi_logging import collecting_log_message

FMUS = ["OdinPlant3", "OdinRegionController3", "OdinNavigation3", "OdinClosedLoop3"]


def variables(path):
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return list(root.find("ModelVariables"))


def instance(path, messages):
    md = read_model_description(str(path))
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="arrays")
    fmu.instantiate(logMessage=collecting_log_message(messages))
    fmu.enterInitializationMode(startTime=0.0)
    return fmu


def fmu_path(fmu_dir, name):
    path = fmu_dir / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask fmu` first", pytrace=False)
    return path


@pytest.mark.parametrize("name", FMUS)
def test_every_array_is_one_fmi3_array_gettable_and_settable_whole(fmu_dir, name):
    path = fmu_path(fmu_dir, name)
    vs = variables(path)
    names = {v.get("name") for v in vs}
    element_named = sorted(n for n in names if n.endswith("]"))
    assert not element_named, f"scalars named like array elements: {element_named}"
    arrays = [v for v in vs if v.find("Dimension") is not None]
    assert arrays, "the FMU has arrays"
    messages = []
    fmu = instance(path, messages)
    get = {"Float64": fmu.getFloat64, "Int32": fmu.getInt32, "Boolean": fmu.getBoolean}
    set_ = {"Float64": fmu.setFloat64, "Int32": fmu.setInt32, "Boolean": fmu.setBoolean}
    for v in arrays:
        n = int(v.find("Dimension").get("start"))
        vr = int(v.get("valueReference"))
        assert n > 1, f"{v.get('name')}: a 1-element array"
        values = get[v.tag]([vr], n)
        assert len(values) == n, v.get("name")
        with pytest.raises(FMICallException):
            get[v.tag]([vr], n - 1)  # nValues must be the array's length
        if v.get("causality") in ("input", "parameter"):
            set_[v.tag]([vr], values)
            assert list(get[v.tag]([vr], n)) == list(values), v.get("name")
            with pytest.raises(FMICallException):
                set_[v.tag]([vr], values[:-1])
    fmu.freeInstance()


def test_current_min_is_one_array_of_three_with_its_elements_bounds(fmu_dir):
    path = fmu_path(fmu_dir, "OdinPlant3")
    (v,) = [v for v in variables(path) if v.get("name") == "current_min"]
    vr = int(v.get("valueReference"))
    assert (vr, v.find("Dimension").get("start")) == (57, "3"), "the value reference of current_min[1] is kept"
    assert v.get("min") is None and "[element bounds: [0.0, inf], [-inf, inf], [-inf, inf]]" in v.get("description")
    messages = []
    fmu = instance(path, messages)
    fmu.setFloat64([vr], [0.0, -3.0, -1.0])
    assert np.array_equal(fmu.getFloat64([vr], 3), [0.0, -3.0, -1.0])
    with pytest.raises(FMICallException):
        fmu.setFloat64([vr], [-0.1, -3.0, -1.0])
    assert "current_min[1]" in messages[-1][2], messages[-1]
    assert np.array_equal(fmu.getFloat64([vr], 3), [0.0, -3.0, -1.0]), "a refused call changes nothing"
    for element in (58, 59):  # current_min[2], current_min[3] were scalars of their own
        with pytest.raises(FMICallException):
            fmu.getFloat64([element], 1)
        assert f"is element {element - 56} of array current_min (value reference 57)" in messages[-1][2], messages[-1]
    fmu.freeInstance()
