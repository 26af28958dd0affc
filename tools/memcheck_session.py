"""A short fmpy session of each FMU given on the command line, for `cargo xtask memcheck`
(run under valgrind memcheck): instantiate, initialise, step, read every Real, save, serialize,
deserialize and restore a state, provoke refused calls (out-of-range parameter, huge step,
non-finite input, a corrupted state), terminate, free. Exits 0 unless the FMU misbehaves."""

import sys

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave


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
    print(f"{md.modelName}: session ok")


if __name__ == "__main__":
    for fmu_path in sys.argv[1:]:
        session(fmu_path)
