"""A short fmpy session of each FMU given on the command line, for `cargo xtask memcheck`
(run under valgrind memcheck): instantiate, initialise, step, read every Real, save, serialize,
deserialize and restore a state, provoke refused calls (out-of-range parameter, huge step,
non-finite input, a corrupted state), terminate, free; then the same FMU through Model Exchange
(states, derivatives, time events, a refused event update after a jump far past the events).
Exits 0 unless the FMU misbehaves."""

import ctypes
import sys

import numpy as np

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave


def refused(call, *args):
    try:
        call(*args)
    except FMICallException:
        return True
    return False


def session(path):
    md = read_model_description(path)
    unzipdir = extract(path)
    reals = [v for v in md.modelVariables if v.type == "Real"]
    inputs = [v.valueReference for v in reals if v.causality == "input"]
    params = [v for v in reals if v.causality == "parameter" and v.variability == "fixed"]
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="memcheck",
    )
    fmu.instantiate(loggingOn=True)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    assert refused(fmu.setReal, [params[0].valueReference], [float("nan")])
    assert refused(fmu.setReal, [params[0].valueReference], [-1e300])
    fmu.exitInitializationMode()
    h = 1e-4
    t = 0.0
    for k in range(20):
        if inputs:
            fmu.setReal([inputs[0]], [0.1 * k])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        values = fmu.getReal([v.valueReference for v in reals])
        assert all(abs(x) < float("inf") for x in values), values
    state = fmu.getFMUstate()
    data = fmu.serializeFMUstate(state)
    again = fmu.deSerializeFMUstate(data)
    fmu.setFMUstate(again)
    fmu.freeFMUstate(again)
    corrupted = bytearray(data)
    corrupted[len(corrupted) // 2] ^= 0xFF
    assert refused(fmu.deSerializeFMUstate, bytes(corrupted))
    fmu.setFMUstate(state)
    fmu.freeFMUstate(state)
    # A refused step (over the work budget), then back to a saved state and on.
    saved = fmu.getFMUstate()
    assert refused(fmu.doStep, t, 1e300)
    fmu.setFMUstate(saved)
    fmu.freeFMUstate(saved)
    fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    fmu.terminate()
    fmu.freeInstance()
    if md.modelExchange is not None:
        model_exchange(md, unzipdir, inputs)
    print(f"{md.modelName}: session ok")


def model_exchange(md, unzipdir, inputs):
    fmu = FMU2Model(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.modelExchange.modelIdentifier,
        instanceName="memcheck-me",
    )
    fmu.instantiate(loggingOn=True)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    nx = md.numberOfContinuousStates
    x, dx = np.zeros(nx), np.zeros(nx)
    px = x.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    pdx = dx.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    info = fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    t, h = 0.0, 1e-5
    for k in range(30):
        t_next = t + h
        if info[4] and info[5] <= t_next:  # a time event first
            t_next = info[5]
        if nx:
            fmu.getContinuousStates(px, nx)
            fmu.getDerivatives(pdx, nx)
            assert np.all(np.isfinite(dx)), dx
            fmu.setTime(t_next)
            x[:] += (t_next - t) * dx
            fmu.setContinuousStates(px, nx)
        else:
            fmu.setTime(t_next)
        t = t_next
        if inputs:
            fmu.setReal([inputs[0]], [0.1 * k])
        fmu.completedIntegratorStep()
        if info[4] and t >= info[5]:
            fmu.enterEventMode()
            info = fmu.newDiscreteStates()
            fmu.enterContinuousTimeMode()
    # A host that jumps far past the controller's events: the update is refused (budget).
    if nx == 0:
        fmu.setTime(1e6)
        fmu.enterEventMode()
        assert refused(fmu.newDiscreteStates)
    fmu.terminate()
    fmu.freeInstance()


if __name__ == "__main__":
    for fmu_path in sys.argv[1:]:
        session(fmu_path)
