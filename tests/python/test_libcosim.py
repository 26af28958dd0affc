"""The FMU in the Open Simulation Platform's libcosim (FMI Library underneath), at a fixed
communication step, against fmpy driving the same FMU with the same steps."""

import numpy as np
import pytest
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from fmu_support import STATE_NAMES, Slave

COMPARED = ["x", "y", "z", "phi_x", "phi_y", "v_z", "F_Nx", "F_Nz", "M_Ny", "p_max"]
PARAMS = {"exc_F0": 3000.0, "exc_omega": 1000.0}
NS = 1_000_000_000

log_output_level(CosimLogLevel.WARNING)  # libcosim's default is a debug line per call


def libcosim_run(fmu_path, step_ns, n_steps, params):
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave = CosimLocalSlave(fmu_path=fmu_path, instance_name="bs")
    idx = execution.add_local_slave(local_slave=slave)
    assert idx >= 0, "libcosim could not load the FMU"
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(idx)}
    missing = [n for n in COMPARED + list(params) + ["n_contact"] if n not in refs]
    assert missing == [], missing
    for name, value in params.items():
        assert execution.real_initial_value(idx, refs[name], value)
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    vrs = [refs[n] for n in COMPARED]
    rows, contacts = [], []
    for _ in range(n_steps):
        assert execution.step(), "libcosim step failed"
        rows.append(observer.last_real_values(slave_index=idx, variable_references=vrs))
        contacts.append(observer.last_integer_values(slave_index=idx, variable_references=[refs["n_contact"]])[0])
    status = execution.status()
    return np.array(rows), contacts, status


def fmpy_run(fmu_path, step_ns, n_steps, params, like_libcosim=True):
    """fmpy with the communication points libcosim uses: its clock counts integer nanoseconds,
    so it calls doStep(t_k, t_{k+1} − t_k) with t_k = k·step_ns/1e9; those step sizes differ
    from step_ns/1e9 in the last bits, and the adaptive solver's step sequence (hence its
    result at the tolerance level) follows every bit of the span. like_libcosim=False uses
    the uniform k·h a fixed-step master like fmpy's simulate_fmu uses."""
    with Slave(fmu_path, name="fmpy") as s:
        s.initialize(**params)
        rows, contacts = [], []
        for k in range(n_steps):
            if like_libcosim:
                t, t_next = k * step_ns / NS, (k + 1) * step_ns / NS
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
            else:
                s.step(step_ns / NS)
            rows.append(s.reals(COMPARED))
            contacts.append(s.get("n_contact")[0])
    return np.array(rows), contacts


@pytest.mark.parametrize("step_ns,n_steps", [(100_000, 200), (10_000_000, 20)], ids=["1e-4 s", "1e-2 s"])
def test_libcosim_agrees_with_fmpy(fmu_path, step_ns, n_steps):
    cosim, cosim_contacts, status = libcosim_run(fmu_path, step_ns, n_steps, PARAMS)
    # libcosim's clock is integer nanoseconds: the run ended where it should.
    assert status.current_time == step_ns * n_steps
    ref, ref_contacts = fmpy_run(fmu_path, step_ns, n_steps, PARAMS)
    span = np.ptp(ref, axis=0)
    assert np.all(span > 0), dict(zip(COMPARED, span))
    err = np.max(np.abs(cosim - ref), axis=0) / span
    bad = {n: e for n, e in zip(COMPARED, err) if not e <= 1e-12}
    assert bad == {}, f"libcosim and fmpy disagree (error / range): {bad}"
    assert cosim_contacts == ref_contacts
    # Against fmpy's uniform steps the difference is the adaptive solver's tolerance (rel_tol
    # 1e-8), accumulated over the run: small, but not zero.
    uniform, _ = fmpy_run(fmu_path, step_ns, n_steps, PARAMS, like_libcosim=False)
    err_uniform = np.max(np.abs(cosim - uniform), axis=0) / span
    assert np.all(err_uniform < 1e-5), dict(zip(COMPARED, err_uniform))
    # The excitation is on: the shaft moves by far more than the comparison tolerance.
    assert span[COMPARED.index("phi_y")] > 1e-4


def test_libcosim_start_values_and_calculated_parameters(fmu_path):
    execution = CosimExecution.from_step_size(step_size=100_000)
    idx = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name="bs"))
    variables = {v.name.decode(): v for v in execution.slave_variables(idx)}
    assert variables["F_z"].type == CosimVariableType.REAL.value
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.real_initial_value(idx, variables["m"].reference, 7.5)
    assert execution.step()
    m, k, x, v_x = observer.last_real_values(
        slave_index=idx, variable_references=[variables[n].reference for n in ("m", "K", "x", "v_x")])
    assert m == 7.5
    assert abs(k - 6.518e9) / 6.518e9 < 1e-4
    # From rest at the (heavier) equilibrium, one step later still at rest.
    with Slave(fmu_path) as s:
        s.initialize(m=7.5)
        x_eq = s.get(*STATE_NAMES)[0]
    assert abs(x - x_eq) < 1e-12 and abs(v_x) < 1e-9
