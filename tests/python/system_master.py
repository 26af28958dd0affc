"""A plain fixed-step co-simulation master for the shaker rig, on fmpy's FMU2Slave.

Everything about the system comes from the SSP file (systems/shaker_rig.ssd): the components
and their FMUs, the connections, the parameter values and the default step and stop time, so
the libcosim run and this one cannot drift apart.

Coupling: Jacobi with zero-order hold, the same order as libcosim's fixed-step algorithm.
At each communication point t_n = t0 + n*h (time as t0 + n*h, never accumulated):
  1. every FMU does fmi2DoStep(t_n, h), all with the inputs set at t_n;
  2. then all outputs are read (and recorded), and every connected input is set from them.
Initialisation: parameters are set in initialization mode, then the connections are
propagated once (outputs read, inputs set) before fmi2ExitInitializationMode, so the first
step already sees consistent inputs. Row n holds the values at t_n as read in step 2, before
the inputs are set: the values that were transferred (libcosim's observers see the same).
"""

from __future__ import annotations

import os
import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}


@dataclass
class Component:
    name: str
    fmu: str  # absolute path of the .fmu
    connectors: dict[str, str]  # name -> kind
    parameters: dict[str, tuple[str, float | int | bool]]  # name -> (type, value)


@dataclass
class System:
    path: str
    components: dict[str, Component]
    connections: list[tuple[str, str, str, str]]  # (start element, start connector, end element, end connector)
    start_time: float = 0.0
    stop_time: float | None = None
    step: float | None = None
    extra: dict = field(default_factory=dict)


def _value(kind: str, text: str):
    if kind == "Real":
        return float(text)
    if kind == "Integer":
        return int(text)
    if kind == "Boolean":
        if text.lower() in ("true", "1"):
            return True
        if text.lower() in ("false", "0"):
            return False
    raise ValueError(f"unsupported parameter {kind} = {text!r}")


def read_ssd(path: str) -> System:
    """Parses an SSP 1.0 .ssd: components (FMU paths resolved against the .ssd's folder, as
    libcosim does), connectors, inline parameter sets, connections, default experiment."""
    root = ET.parse(path).getroot()
    base = os.path.dirname(os.path.abspath(path))
    system = root.find("ssd:System", NS)
    comps = {}
    for c in system.find("ssd:Elements", NS).findall("ssd:Component", NS):
        connectors = {k.get("name"): k.get("kind") for k in c.findall("ssd:Connectors/ssd:Connector", NS)}
        params = {}
        for p in c.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
            (typed,) = list(p)
            kind = typed.tag.split("}")[1]
            params[p.get("name")] = (kind, _value(kind, typed.get("value")))
        comps[c.get("name")] = Component(
            name=c.get("name"),
            fmu=os.path.normpath(os.path.join(base, c.get("source"))),
            connectors=connectors,
            parameters=params,
        )
    connections = [
        (k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
        for k in system.findall("ssd:Connections/ssd:Connection", NS)
    ]
    sysd = System(path=os.path.abspath(path), components=comps, connections=connections)
    exp = root.find("ssd:DefaultExperiment", NS)
    if exp is not None:
        sysd.start_time = float(exp.get("startTime", "0"))
        if exp.get("stopTime") is not None:
            sysd.stop_time = float(exp.get("stopTime"))
        fixed = exp.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
        if fixed is not None:
            sysd.step = float(fixed.get("baseStepSize"))
    return sysd


class _Slave:
    """One FMU instance with name-based access."""

    def __init__(self, comp: Component, start_time: float):
        self.comp = comp
        self.md = read_model_description(comp.fmu)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(comp.fmu)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=comp.name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=start_time)
        self.fmu.enterInitializationMode()
        for name, (kind, value) in comp.parameters.items():
            self.set(name, value, kind)

    def vr(self, name: str) -> int:
        if name not in self.vars:
            raise KeyError(f"{self.comp.name}.fmu has no variable {name!r}")
        return self.vars[name].valueReference

    def set(self, name: str, value, kind: str = "Real"):
        vr = self.vr(name)
        t = self.vars[name].type
        if t == "Real":
            self.fmu.setReal([vr], [float(value)])
        elif t == "Integer":
            self.fmu.setInteger([vr], [int(value)])
        elif t == "Boolean":
            self.fmu.setBoolean([vr], [bool(value)])
        else:
            raise TypeError(f"{self.comp.name}.{name}: type {t}")

    def get_real(self, name: str) -> float:
        return self.fmu.getReal([self.vr(name)])[0]

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.dir, ignore_errors=True)


def run(
    ssd_path: str,
    step: float | None = None,
    stop_time: float | None = None,
    record: list[str] | None = None,
) -> dict[str, np.ndarray]:
    """Runs the system of `ssd_path` with a fixed communication step (default: the .ssd's
    baseStepSize) to `stop_time` (default: its stopTime). Returns arrays keyed "time" and
    "Component.variable" for every recorded variable (default: every connector)."""
    sysd = read_ssd(ssd_path)
    h = step if step is not None else sysd.step
    t_stop = stop_time if stop_time is not None else sysd.stop_time
    if h is None or t_stop is None:
        raise ValueError("no step or stop time given and none in the .ssd")
    t0 = sysd.start_time
    n_steps = int(round((t_stop - t0) / h))
    if record is None:
        record = [f"{c.name}.{k}" for c in sysd.components.values() for k in c.connectors]
    slaves = {}
    try:
        for name, comp in sysd.components.items():
            slaves[name] = _Slave(comp, t0)

        targets = [(key, *key.split(".", 1)) for key in record]

        def transfer():
            values = [slaves[a].get_real(ca) for a, ca, _, _ in sysd.connections]
            for (_, _, b, cb), v in zip(sysd.connections, values):
                slaves[b].set(cb, v)

        def sample_and_transfer():
            # Recorded before the inputs are set: the values recorded are those transferred
            # (an output with direct feedthrough, like Shaker.F, changes once they are set).
            row = [slaves[c].get_real(v) for _, c, v in targets]
            transfer()
            return row

        transfer()
        for s in slaves.values():
            s.fmu.exitInitializationMode()
        rows = np.empty((n_steps + 1, len(targets)))
        # Initialization may have changed outputs (e.g. the screw's equilibrium): propagate
        # once more so the first step runs on the values at t0.
        rows[0] = sample_and_transfer()
        for n in range(n_steps):
            t = t0 + n * h
            for s in slaves.values():
                status = s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                if status not in (0, None):
                    raise RuntimeError(f"{s.comp.name}: fmi2DoStep returned {status} at t = {t}")
            rows[n + 1] = sample_and_transfer()
    finally:
        for s in slaves.values():
            s.close()
    out = {"time": t0 + h * np.arange(n_steps + 1)}
    for j, (key, _, _) in enumerate(targets):
        out[key] = rows[:, j]
    return out


def sine_amplitude(t: np.ndarray, y: np.ndarray, f: float) -> float:
    """Least-squares amplitude of y ≈ a·sin(2πft) + b·cos(2πft) + c."""
    basis = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(np.hypot(a, b))


if __name__ == "__main__":
    import sys

    here = os.path.dirname(os.path.abspath(__file__))
    ssd = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "systems", "shaker_rig.ssd")
    res = run(ssd)
    for k, v in res.items():
        print(f"{k:32s} last = {v[-1]: .6e}")
