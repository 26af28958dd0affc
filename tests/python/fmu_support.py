"""Helpers for driving the packaged BallScrew.fmu through fmpy's low-level FMI 2.0 API.

`Slave` wraps one `fmpy.fmi2.FMU2Slave` instance with a logger that records every message the
FMU sends (status, category, text), and name-based access to the variables.
"""

from __future__ import annotations

import atexit
import functools
import math
import shutil
import struct
import tempfile
import threading

import fmpy
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2LastSuccessfulTime,
)

from reference_model import INPUT_NAMES, LOAD_NAMES, STATE_NAMES

__all__ = [
    "FMICallException",
    "Slave",
    "extracted",
    "model_description",
    "STATE_NAMES",
    "INPUT_NAMES",
    "LOAD_NAMES",
    "OUTPUT_REALS",
    "bits",
]

FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR, FMI_FATAL = range(5)

#: Every Real the tests compare bit for bit: the ten states, the loads, Q_max, p_max.
OUTPUT_REALS = STATE_NAMES + LOAD_NAMES + ["Q_max", "p_max"]

_extract_lock = threading.Lock()


@functools.lru_cache(maxsize=None)
def model_description(fmu_path: str):
    return fmpy.read_model_description(fmu_path)


@functools.lru_cache(maxsize=None)
def extracted(fmu_path: str) -> str:
    """The FMU unzipped once per test process (removed at exit)."""
    with _extract_lock:
        unzipdir = fmpy.extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="ballscrew-fmu-"))
    atexit.register(shutil.rmtree, unzipdir, ignore_errors=True)
    return unzipdir


def bits(values) -> list[str]:
    """Exact bit patterns of floats, for messages when a bitwise comparison fails."""
    return [struct.pack("<d", v).hex() for v in values]


class Slave:
    """One co-simulation instance of the FMU, driven step by step."""

    def __init__(self, fmu_path: str, name: str = "bs", logging_on: bool = True):
        self.md = model_description(fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        self._fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extracted(fmu_path),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self._callbacks = self._make_callbacks()
        self._fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        self.time = 0.0
        self._freed = False

    def _make_callbacks(self):
        """Callbacks with a logger of this instance's own.

        Not fmpy's `addLoggerProxy`: its native proxy keeps ONE global Python logger (the last
        one registered), so with several instances every message goes to the newest one, and
        once that instance's callbacks are garbage-collected the next message from any other
        instance calls freed memory (a segfault in the threaded test). The FMU sends finished
        messages with `%` doubled and no variadic arguments, so the format string is the text."""
        messages = self.messages

        def logger(_env, _instance, status, category, message):
            text = (message or b"").decode("utf-8", "replace").replace("%%", "%")
            messages.append((int(status), (category or b"").decode("utf-8", "replace"), text))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        return cb

    # -- raw access ---------------------------------------------------------------------------

    @property
    def fmu(self) -> FMU2Slave:
        return self._fmu

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def get(self, *names: str) -> list:
        """Values of the named variables (any type), in order."""
        out = []
        for n in names:
            v = self.vars[n]
            if v.type == "Real":
                out.append(self._fmu.getReal([v.valueReference])[0])
            elif v.type in ("Integer", "Enumeration"):
                out.append(self._fmu.getInteger([v.valueReference])[0])
            elif v.type == "Boolean":
                out.append(self._fmu.getBoolean([v.valueReference])[0])
            else:
                out.append(self._fmu.getString([v.valueReference])[0])
        return out

    def reals(self, names=OUTPUT_REALS) -> list[float]:
        return self._fmu.getReal([self.vr(n) for n in names])

    def set(self, **values) -> None:
        for n, value in values.items():
            v = self.vars[n]
            if v.type == "Real":
                self._fmu.setReal([v.valueReference], [value])
            elif v.type in ("Integer", "Enumeration"):
                self._fmu.setInteger([v.valueReference], [value])
            elif v.type == "Boolean":
                self._fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self._fmu.setString([v.valueReference], [value])

    # -- lifecycle ------------------------------------------------------------------------------

    def initialize(self, start_time: float = 0.0, stop_time: float | None = None, **params) -> "Slave":
        """setupExperiment (no tolerance: the FMU's own rel_tol applies), set start values,
        enter and exit initialization mode."""
        self._fmu.setupExperiment(tolerance=None, startTime=start_time, stopTime=stop_time)
        self.set(**params)
        self._fmu.enterInitializationMode()
        self._fmu.exitInitializationMode()
        self.time = start_time
        self.t0 = start_time
        self.n_steps = 0
        return self

    def step(self, h: float) -> None:
        """One doStep from the current communication point; time kept as t0 + n·h like a master
        with a fixed step would (the FMU must accept both that and the accumulated sum)."""
        self._fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.n_steps += 1
        self.time = self.time + h

    def run(self, h: float, n: int, names=OUTPUT_REALS) -> list[list[float]]:
        """n steps of size h; the named reals after each step."""
        rows = []
        for _ in range(n):
            self.step(h)
            rows.append(self.reals(names))
        return rows

    def last_successful_time(self) -> float:
        return self._fmu.getRealStatus(fmi2LastSuccessfulTime)

    def errors(self) -> list[str]:
        return [m for (s, _c, m) in self.messages if s >= FMI_ERROR]

    def free(self) -> None:
        if not self._freed:
            self._freed = True
            try:
                self._fmu.terminate()
            except FMICallException:
                pass
            self._fmu.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()


def rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


def isfinite_all(values) -> bool:
    return all(math.isfinite(v) for v in values)
