"""Serialized FMU states carry a CRC32 (docs/fmi.md, "FMU state"), checked through fmpy on every
FMU of the workspace, FMI 2.0 and FMI 3.0:

- the last four bytes are the CRC32 of the others (computed here by zlib, not by the FMU);
- every single-bit flip (every bit: the states are 141 to 1 981 bytes; a state past 2 500 bytes
  would get a sample of 20 000 bits, the header's all among them) is refused with fmi2Error / fmi3Error
  and a message naming the damage (the checksum; the magic or the format version for the first
  12 bytes, which are read before it), and changes nothing: the FMU state the bytes were
  deserialized into keeps what it held, the instance its outputs;
- the untouched bytes restore the state bit for bit (outputs, and the step after it);
- a state of the previous format (version 1, no checksum) is refused, saying so.
"""
import random
import struct
import zlib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from fmi_logging import collecting_callbacks, collecting_log_message

H = 0.01
ALL_BITS_UP_TO = 20_000
FMUS = ["Dahlquist", "OdinRegionController", "OdinRegionController3", "OdinPlant", "OdinPlant3",
        "OdinNavigation", "OdinNavigation3"]


class Instance:
    """An FMI 2.0 or 3.0 co-simulation instance, its Float64 outputs read whole, log collected."""

    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.messages = []
        kind = FMU3Slave if self.fmi3 else FMU2Slave
        self.fmu = kind(guid=self.md.guid, unzipDirectory=extract(str(path)),
                        modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        if self.fmi3:
            self.fmu.instantiate(logMessage=collecting_log_message(self.messages))
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.instantiate(callbacks=collecting_callbacks(self.messages), loggingOn=False)
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        outputs = [v for v in self.md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]
        self.vrs = [v.valueReference for v in outputs]
        self.n_values = sum(int(v.dimensions[0].start) if v.dimensions else 1 for v in outputs)
        self.t = 0.0

    def outputs(self):
        if self.fmi3:
            return np.array(self.fmu.getFloat64(self.vrs, self.n_values))
        return np.array(self.fmu.getReal(self.vrs))

    def step(self):
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=H)
        self.t += H

    def get_state(self):
        return self.fmu.getFMUState() if self.fmi3 else self.fmu.getFMUstate()

    def set_state(self, s):
        return self.fmu.setFMUState(s) if self.fmi3 else self.fmu.setFMUstate(s)

    def serialize(self, s):
        return bytes(self.fmu.serializeFMUState(s) if self.fmi3 else self.fmu.serializeFMUstate(s))

    def deserialize(self, blob, into=None):
        return self.fmu.deserializeFMUState(blob, into) if self.fmi3 else self.fmu.deSerializeFMUstate(blob, into)

    def last(self):
        return self.messages[-1][2] if self.messages else ""


def names_the_damage(byte, message):
    if byte < 8:
        return "magic" in message or "interface" in message
    if byte < 12:
        return "format version" in message
    return "serialized FMU state: checksum mismatch" in message


def bits_to_flip(n_bytes):
    if 8 * n_bytes <= ALL_BITS_UP_TO:
        return range(8 * n_bytes)
    header = list(range(8 * 64)) + list(range(8 * (n_bytes - 8), 8 * n_bytes))
    rest = random.Random(7).sample(range(8 * 64, 8 * (n_bytes - 8)), ALL_BITS_UP_TO - len(header))
    return header + rest


def same_bits(a, b):
    return np.array_equal(np.asarray(a).view(np.uint64), np.asarray(b).view(np.uint64))


@pytest.mark.parametrize("name", FMUS)
def test_every_flipped_bit_is_refused_and_the_untouched_state_restores_bit_for_bit(fmu_dir, name):
    path = fmu_dir / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask fmu` first", pytrace=False)
    a = Instance(path, "a")
    for _ in range(3):
        a.step()
    saved_out = a.outputs()
    state = a.get_state()
    blob = a.serialize(state)
    (version,) = struct.unpack_from("<I", blob, 8)
    assert version == 2
    assert struct.unpack("<I", blob[-4:])[0] == zlib.crc32(blob[:-4]), "the last 4 bytes are the CRC32 of the rest"
    a.step()
    moved = a.outputs()
    a.step()
    after_step = a.outputs()  # the step after `moved`, to compare a restored state's step with

    for bit in bits_to_flip(len(blob)):
        b = bytearray(blob)
        b[bit // 8] ^= 1 << (bit % 8)
        with pytest.raises(FMICallException):
            a.deserialize(bytes(b), state)
        assert names_the_damage(bit // 8, a.last()), (bit, a.last())
    assert same_bits(a.outputs(), after_step), "the refusals changed the instance"
    a.set_state(state)
    assert same_bits(a.outputs(), saved_out), "the refusals changed the FMU state they were given"

    old = blob[:8] + struct.pack("<I", 1) + blob[12:-4]
    with pytest.raises(FMICallException):
        a.deserialize(old)
    assert "format version 1" in a.last() and "checksum" in a.last(), a.last()

    b = Instance(path, "b")
    restored = b.deserialize(blob)
    b.set_state(restored)
    b.t = 3 * H
    assert same_bits(b.outputs(), saved_out)
    b.step()
    assert same_bits(b.outputs(), moved), "the restored state steps as the saved one did"
