"""A plain fixed-step co-simulation master for the shaker rig, on fmpy's FMU2Slave, and the
same system run in libcosim and in Ecos, for comparison.

Everything about the system comes from the SSP file (systems/shaker_rig.ssd, or the package
target/system/shaker_rig.ssp that `cargo xtask system` makes from it): the components and
their FMUs, the connections, the parameter values and the default step and stop time, so the
masters cannot drift apart.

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

import contextlib
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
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


#: The system structure description inside an .ssp package.
SSD_IN_SSP = "SystemStructure.ssd"


def is_ssp(path: str) -> bool:
    return path.lower().endswith(".ssp")


@contextlib.contextmanager
def unpacked(path: str):
    """Yields a .ssd path for `path`: the file itself, or for an .ssp package its
    SystemStructure.ssd unpacked (with the resources) into a temporary folder."""
    if not is_ssp(path):
        yield path
        return
    with tempfile.TemporaryDirectory(prefix="ssp-") as folder:
        with zipfile.ZipFile(path) as z:
            if SSD_IN_SSP not in z.namelist():
                raise ValueError(f"{path}: no {SSD_IN_SSP} in the package")
            z.extractall(folder)
        yield os.path.join(folder, SSD_IN_SSP)


def read_ssd(path: str) -> System:
    """Parses an SSP 1.0 .ssd: components (FMU paths resolved against the .ssd's folder, as
    libcosim does), connectors, inline parameter sets, connections, default experiment.
    For an .ssp package, reads its SystemStructure.ssd without unpacking: the FMU paths then
    name the resources inside the package (`<package>/resources/X.fmu`), not files."""
    if is_ssp(path):
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read(SSD_IN_SSP))
        base = os.path.abspath(path)
    else:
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
    parameters: dict[str, float | int | bool] | None = None,
) -> dict[str, np.ndarray]:
    """Runs the system of `ssd_path` (an .ssd, or an .ssp package) with a fixed communication
    step (default: the .ssd's baseStepSize) to `stop_time` (default: its stopTime).
    `parameters` ("Component.name" -> value) override or add to the .ssd's parameter values.
    Returns arrays keyed "time" and "Component.variable" for every recorded variable (default:
    every connector)."""
    if is_ssp(ssd_path):
        with unpacked(ssd_path) as ssd:
            return run(ssd, step, stop_time, record, parameters)
    sysd = read_ssd(ssd_path)
    for key, value in (parameters or {}).items():
        comp, name = key.split(".", 1)
        sysd.components[comp].parameters[name] = (type(value).__name__, value)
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


def period_amplitudes(t: np.ndarray, y: np.ndarray, f: float) -> tuple[np.ndarray, np.ndarray]:
    """Sine-fit amplitude of y over each whole period 1/f: (period end times, amplitudes)."""
    n = int(np.floor((t[-1] - t[0]) * f + 1e-9))
    ends, amps = [], []
    for k in range(n):
        sel = (t >= t[0] + k / f - 1e-12) & (t < t[0] + (k + 1) / f - 1e-12)
        if sel.sum() >= 4:
            ends.append(t[0] + (k + 1) / f)
            amps.append(sine_amplitude(t[sel], y[sel], f))
    return np.array(ends), np.array(amps)


def run_libcosim(ssd_path: str, signals: list[str]) -> dict[str, np.ndarray]:
    """The same system in libcosim (CosimExecution.from_ssp_file, which opens an .ssd or an
    .ssp and applies the .ssd's parameter values), with a last-value observer read after
    every step; keyed like run() without its row 0. Signals are Real variables."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)  # libcosim's default is a debug line per call

    sysd = read_ssd(ssd_path)
    execution = CosimExecution.from_ssp_file(ssd_path)
    index = {name: execution.slave_index_from_instance_name(name) for name in sysd.components}
    refs = {}
    for name, idx in index.items():
        for v in execution.slave_variables(idx):
            refs[(name, v.name.decode())] = v.reference
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    targets = [tuple(s.split(".", 1)) for s in signals]
    n_steps = int(round((sysd.stop_time - sysd.start_time) / sysd.step))
    rows = []
    for _ in range(n_steps):
        if not execution.step():
            raise RuntimeError("libcosim step failed")
        rows.append([observer.last_real_values(slave_index=index[c], variable_references=[refs[(c, v)]])[0] for c, v in targets])
    rows = np.array(rows)
    out = {"time": sysd.start_time + sysd.step * np.arange(1, n_steps + 1)}
    for j, key in enumerate(signals):
        out[key] = rows[:, j]
    return out


def run_ecos(ssp_path: str, signals: list[str], parameter_set: str | None = "rig") -> dict[str, np.ndarray]:
    """The same system in Ecos (ecospy.EcosSimulation from the .ssp package, fixed step = the
    .ssd's baseStepSize, to its stopTime); keyed like run() without its row 0.

    Ecos applies a parameter set of the .ssd only when it is named in init(): with
    parameter_set=None every FMU runs on its own defaults (the .ssd's values are dropped).
    Values are read in Ecos's post-step callback, which runs after Ecos has transferred the
    connections: an output with direct feedthrough (Shaker.F) then already reflects the new
    inputs, unlike the rows of run() and run_libcosim(); the input it fed (BallScrew.F_z)
    holds the value transferred. Signals are Real variables."""
    from ecospy import EcosLib, EcosSimulation, SimulationListener

    EcosLib.set_log_level("warn")
    sysd = read_ssd(ssp_path)
    n_steps = int(round((sysd.stop_time - sysd.start_time) / sysd.step))
    names = [s.replace(".", "::", 1) for s in signals]
    rows, times = [], []
    sim = EcosSimulation(ssp_path=ssp_path, step_size=sysd.step)
    try:

        class Recorder(SimulationListener):
            def post(self, info):
                times.append(info.time)
                rows.append([sim.get_real(n) for n in names])

        sim.add_listener("recorder", Recorder())
        if not sim.init(start_time=sysd.start_time, parameter_set=parameter_set):
            raise RuntimeError(f"Ecos could not initialise {ssp_path}: {EcosLib.get_last_error()}")
        sim.step(n_steps)
        sim.terminate()
    finally:
        sim.free()
    if len(rows) != n_steps:
        raise RuntimeError(f"Ecos made {len(rows)} steps, not {n_steps}")
    grid = sysd.start_time + sysd.step * np.arange(1, n_steps + 1)
    # Ecos accumulates its clock (t += h): it drifts from the grid only in the last bits.
    drift = np.max(np.abs(np.array(times) - grid))
    if drift > 1e-9 * sysd.step * n_steps:
        raise RuntimeError(f"Ecos's clock is {drift} s off the grid t0 + n*h")
    rows = np.array(rows)
    out = {"time": grid}
    for j, key in enumerate(signals):
        out[key] = rows[:, j]
    return out


def _polyline(xs, ys, x0, x1, y0, y1, box, color):
    """SVG polyline of (xs, ys) mapped from [x0, x1] x [y0, y1] into box = (left, top, w, h)."""
    left, top, w, h = box
    pts = " ".join(
        f"{left + (x - x0) / (x1 - x0) * w:.2f},{top + h - (y - y0) / (y1 - y0) * h:.2f}" for x, y in zip(xs, ys)
    )
    return f'<polyline fill="none" stroke="{color}" stroke-width="1.2" points="{pts}"/>'


def write_svg(path: str, panels: list[dict], title: str) -> None:
    """A small hand-written SVG: one panel per dict(x, series=[(y, color, label)], ylabel,
    hline=(value, label) or None), stacked, with a shared time axis."""
    width, panel_h, left, right, top = 900, 260, 90, 30, 40
    height = top + len(panels) * (panel_h + 50) + 20
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
        '<rect width="100%" height="100%" fill="white"/>',
        f'<text x="{width / 2}" y="22" text-anchor="middle" font-size="15">{title}</text>',
    ]
    for k, p in enumerate(panels):
        box = (left, top + k * (panel_h + 50), width - left - right, panel_h)
        x = p["x"]
        ys = [s[0] for s in p["series"]] + ([np.array([p["hline"][0]])] if p.get("hline") else [])
        y0 = min(float(np.min(y)) for y in ys)
        y1 = max(float(np.max(y)) for y in ys)
        pad = 0.05 * (y1 - y0 or 1.0)
        y0, y1 = y0 - pad, y1 + pad
        x0, x1 = float(x[0]), float(x[-1])
        l, t, w, h = box
        parts.append(f'<rect x="{l}" y="{t}" width="{w}" height="{h}" fill="none" stroke="#444"/>')
        for i in range(6):
            yv = y0 + (y1 - y0) * i / 5
            yy = t + h - h * i / 5
            parts.append(f'<line x1="{l - 4}" y1="{yy:.1f}" x2="{l}" y2="{yy:.1f}" stroke="#444"/>')
            parts.append(f'<text x="{l - 6}" y="{yy + 4:.1f}" text-anchor="end">{yv:.3g}</text>')
            xv = x0 + (x1 - x0) * i / 5
            xx = l + w * i / 5
            parts.append(f'<line x1="{xx:.1f}" y1="{t + h}" x2="{xx:.1f}" y2="{t + h + 4}" stroke="#444"/>')
            parts.append(f'<text x="{xx:.1f}" y="{t + h + 17}" text-anchor="middle">{xv:.3g}</text>')
        parts.append(f'<text x="{l + w / 2}" y="{t + h + 34}" text-anchor="middle">time (s)</text>')
        parts.append(f'<text x="18" y="{t + h / 2}" transform="rotate(-90 18 {t + h / 2})" text-anchor="middle">{p["ylabel"]}</text>')
        if p.get("hline"):
            v, label = p["hline"]
            parts.append(_polyline([x0, x1], [v, v], x0, x1, y0, y1, box, "#999"))
            parts.append(f'<text x="{l + w - 4}" y="{t + h - (v - y0) / (y1 - y0) * h - 4:.1f}" text-anchor="end" fill="#666">{label}</text>')
        for j, (y, color, label) in enumerate(p["series"]):
            parts.append(_polyline(x, y, x0, x1, y0, y1, box, color))
            parts.append(f'<text x="{l + 8}" y="{t + 16 + 15 * j}" fill="{color}">{label}</text>')
    parts.append("</svg>")
    with open(path, "w") as fh:
        fh.write("\n".join(parts) + "\n")


SIGNALS = ["Shaker.F", "BallScrew.z", "BallScrew.v_z", "Controller.u", "Controller.amplitude_measured", "Shaker.i"]


def main(argv: list[str]) -> int:
    import argparse

    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description="Run the shaker rig from its .ssd and write a CSV and an SVG plot.")
    ap.add_argument("ssd", nargs="?", default=os.path.join(here, "..", "systems", "shaker_rig.ssd"))
    ap.add_argument("--out", default=None, help="folder for rig.csv and rig.svg (default: only print)")
    ap.add_argument("--libcosim", action="store_true", help="also run libcosim and compare")
    ap.add_argument("--ssp", default=None, help="also run this .ssp package in libcosim and in Ecos and compare")
    args = ap.parse_args(argv)
    sysd = read_ssd(args.ssd)
    res = run(args.ssd, record=SIGNALS)
    t = res["time"]
    ctrl = sysd.components["Controller"].parameters
    f = ctrl["f_sine"][1]
    target = ctrl["amplitude_target"][1]
    ends, amps = period_amplitudes(t, res["Shaker.F"], f)
    _, z_amps = period_amplitudes(t, res["BallScrew.z"], f)
    print(f"fmpy master: {len(t) - 1} steps of {sysd.step} s to {t[-1]} s")
    print(f"force amplitude over the last period {amps[-1]:.4f} N (target {target} N, {100 * (amps[-1] / target - 1):+.3f} %)")
    print(f"screw axial amplitude over the last period {z_amps[-1]:.4e} m")
    if args.libcosim:
        cos = run_libcosim(args.ssd, SIGNALS)
        for key in SIGNALS:
            d = np.max(np.abs(cos[key] - res[key][1:]))
            print(f"libcosim vs fmpy  {key:32s} max |diff| = {d:.3e}  (span {np.ptp(res[key]):.3e})")
    if args.ssp:
        cos = run_libcosim(args.ssp, SIGNALS)
        # Ecos reads Shaker.F after the transfer (direct feedthrough): compare the force it
        # transferred, BallScrew.F_z.
        ecos_signals = ["BallScrew.F_z" if k == "Shaker.F" else k for k in SIGNALS]
        try:
            eco = run_ecos(args.ssp, ecos_signals)
        except (ImportError, OSError) as e:  # ecospy missing, or its libtbb.so.12
            eco = None
            print(f"Ecos not run: {e}")
        for key, ekey in zip(SIGNALS, ecos_signals):
            d = np.max(np.abs(cos[key] - res[key][1:]))
            line = f"{os.path.basename(args.ssp)}: libcosim vs fmpy {key:30s} max |diff| = {d:.3e}"
            if eco is not None:
                line += f", Ecos vs fmpy {np.max(np.abs(eco[ekey] - res[key][1:])):.3e}"
            print(line)
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        csv = os.path.join(args.out, "rig.csv")
        amp_at = np.interp(t, ends, amps, left=np.nan, right=amps[-1]) if len(ends) else np.full_like(t, np.nan)
        cols = ["time"] + SIGNALS + ["force_amplitude"]
        data = np.column_stack([t] + [res[k] for k in SIGNALS] + [amp_at])
        np.savetxt(csv, data, delimiter=",", header=",".join(cols), comments="", fmt="%.10g")
        svg = os.path.join(args.out, "rig.svg")
        write_svg(
            svg,
            [
                dict(x=ends, series=[(amps, "#c0392b", "force amplitude per period (N)")], ylabel="force amplitude (N)",
                     hline=(target, f"target {target} N")),
                dict(x=t, series=[(1e6 * res["BallScrew.z"], "#2c3e50", "ball screw z (um)")], ylabel="axial displacement z (um)"),
            ],
            f"Shaker rig ({os.path.basename(args.ssd)}): sine-amplitude control at {f} Hz",
        )
        print(f"wrote {csv} and {svg}")
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main(sys.argv[1:]))
