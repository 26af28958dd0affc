"""FMI 2.0 Model Exchange of BallScrew.fmu and Shaker.fmu through fmpy: CVode and Euler against
the co-simulation (which is the library's Simulation bit for bit, tests/fmi_api.rs), the
directional derivatives against central differences of fmi2GetDerivatives, the call order,
validate_fmu for both interfaces.
"""

import ctypes
import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model
from fmpy.validation import validate_fmu

FORCED = {"exc_F0": 6000.0, "exc_omega": 1000.0}
COMPARED = ["x", "z", "phi_y", "v_z", "F_Nz"]


def shaker_path(fmu_path):
    return str(pathlib.Path(fmu_path).with_name("Shaker.fmu"))


def cs_run(fmu_path, stop):
    return simulate_fmu(fmu_path, stop_time=stop, output_interval=1e-4, start_values=FORCED,
                        output=COMPARED, fmi_type="CoSimulation")


def worst(res, ref):
    """Largest deviation from the reference over the compared outputs, relative to each span."""
    return max(np.max(np.abs(np.interp(ref["time"], res["time"], res[n]) - ref[n])) / np.ptp(ref[n])
               for n in COMPARED)


def test_validate_fmu_is_clean_for_both_interfaces(fmu_path):
    for path in (fmu_path, shaker_path(fmu_path)):
        assert validate_fmu(path) == [], path
        md = read_model_description(path)
        assert md.modelExchange is not None and md.coSimulation is not None
        assert md.modelExchange.providesDirectionalDerivative
        assert md.coSimulation.providesDirectionalDerivative
        assert md.numberOfEventIndicators == 0
    md = read_model_description(fmu_path)
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == ["x", "y", "z", "phi_x", "phi_y", "v_x", "v_y", "v_z", "w_x", "w_y", "exc_phase"]
    # Every state has a nominal value; velocities are nominal position × ω of the top mode.
    by_name = {v.name: v for v in md.modelVariables}
    assert float(by_name["v_z"].nominal) > 1e3 * float(by_name["z"].nominal)
    # The controller: Model Exchange without states or event indicators (time events only),
    # so no partial derivatives to provide.
    controller = read_model_description(str(pathlib.Path(fmu_path).with_name("Controller.fmu")))
    assert controller.modelExchange is not None
    assert not controller.modelExchange.providesDirectionalDerivative
    assert controller.numberOfContinuousStates == 0 and controller.numberOfEventIndicators == 0


def test_cvode_matches_the_cosimulation(fmu_path):
    """0.02 s of the forced run. Both sides integrate the same equations with their own
    error control at rtol 1e-8 (CVode: atol = rtol·nominal), so they differ by integration
    error only: measured 4.7e-6 of the span at rtol 1e-8, asserted below 2e-5; at rtol 1e-10
    the difference must shrink (it is integration error, not a model difference)."""
    cs = cs_run(fmu_path, 0.02)
    errors = {}
    for rtol in (1e-8, 1e-10):
        me = simulate_fmu(fmu_path, stop_time=0.02, output_interval=1e-4, start_values=FORCED,
                          output=COMPARED, fmi_type="ModelExchange", solver="CVode",
                          relative_tolerance=rtol)
        errors[rtol] = worst(me, cs)
    assert errors[1e-8] < 2e-5, errors
    assert errors[1e-10] < 0.3 * errors[1e-8], errors


def test_euler_converges_to_the_cosimulation_at_first_order(fmu_path):
    """Forward Euler (fmpy steps at the output interval) over 5 ms: the error against the
    co-simulation halves with the step (first order, ratio 2 up to O(h) terms: measured 2.2),
    and the Richardson extrapolation 2·x(h/2) − x(h) is far closer than either."""
    stop = 0.005
    cs = cs_run(fmu_path, stop)
    runs = {}
    for h in (5e-7, 2.5e-7):
        runs[h] = simulate_fmu(fmu_path, stop_time=stop, output_interval=h, step_size=h,
                               start_values=FORCED, output=COMPARED, fmi_type="ModelExchange",
                               solver="Euler")
    e1, e2 = worst(runs[5e-7], cs), worst(runs[2.5e-7], cs)
    assert 1.8 < e1 / e2 < 2.6, (e1, e2)
    assert e2 < 0.03, e2
    coarse, fine = runs[5e-7], runs[2.5e-7]
    extrapolated = {"time": cs["time"]}
    for n in COMPARED:
        extrapolated[n] = (2 * np.interp(cs["time"], fine["time"], fine[n])
                           - np.interp(cs["time"], coarse["time"], coarse[n]))
    assert worst(extrapolated, cs) < 0.2 * e2


def test_too_large_euler_steps_end_with_a_clear_error_not_nan(fmu_path, capfd):
    """Euler at 1e-4 s is unstable for the 1.6 kHz contact modes: the states grow until the
    FMU refuses them. (fmpy's default logger prints the message; a custom `logger=` to
    simulate_fmu is avoided: after it, the next FMU2Model.instantiate in the process crashed
    inside fmpy's ctypes callback handling.)"""
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.01, output_interval=1e-4, step_size=1e-4,
                     start_values=FORCED, output=COMPARED, fmi_type="ModelExchange",
                     solver="Euler")
    printed = capfd.readouterr().out
    assert "fmi2SetContinuousStates" in printed and "beyond the contact law" in printed, printed
    assert "step is too large" in printed


class Me:
    """One Model Exchange instance driven through fmpy's low-level API."""

    def __init__(self, path, start_values=()):
        self.md = read_model_description(path)
        self.unzipdir = extract(path)
        self.messages = []
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.modelExchange.modelIdentifier,
                             instanceName="me")
        self.fmu.instantiate(callbacks=None, loggingOn=True)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.nx = len(self.md.derivatives)
        self.states = [d.variable.derivative.valueReference for d in self.md.derivatives]
        self.ders = [d.variable.valueReference for d in self.md.derivatives]
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in start_values:
            self.fmu.setReal([self.vr[name]], [value])
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()

    def x(self):
        x = (ctypes.c_double * self.nx)()
        self.fmu.getContinuousStates(x, self.nx)
        return np.array(x)

    def set_x(self, x):
        self.fmu.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx)

    def dx(self):
        d = (ctypes.c_double * self.nx)()
        self.fmu.getDerivatives(d, self.nx)
        return np.array(d)

    def nominals(self):
        d = (ctypes.c_double * self.nx)()
        self.fmu.getNominalsOfContinuousStates(d, self.nx)
        return np.array(d)


def check_jacobian(me, x, inputs):
    """Columns of ∂ẋ/∂x and ∂ẋ/∂u from fmi2GetDirectionalDerivative against central
    differences of fmi2GetDerivatives, each within 1e-6 of the column's largest entry."""
    me.set_x(x)
    nominal = me.nominals()
    worst_rel = 0.0
    for j, known in enumerate(me.states + [me.vr[u] for u in inputs]):
        analytic = np.array(me.fmu.getDirectionalDerivative(me.ders, [known], [1.0]))
        if j < me.nx:
            h = 1e-4 * nominal[j]
            xp, xm = x.copy(), x.copy()
            xp[j] += h
            xm[j] -= h
            me.set_x(xp)
            fp = me.dx()
            me.set_x(xm)
            fm = me.dx()
            me.set_x(x)
        else:
            h = 1.0
            (u0,) = me.fmu.getReal([known])
            me.fmu.setReal([known], [u0 + h])
            fp = me.dx()
            me.fmu.setReal([known], [u0 - h])
            fm = me.dx()
            me.fmu.setReal([known], [u0])
        fd = (fp - fm) / (2 * h)
        scale = max(np.max(np.abs(analytic)), 1e-300)
        rel = np.max(np.abs(analytic - fd)) / scale
        worst_rel = max(worst_rel, rel)
        assert rel <= 1e-6, (j, analytic, fd)
    return worst_rel


INPUTS = ["F_x", "F_y", "F_z", "M_x", "M_y"]


def test_directional_derivatives_at_rest_and_with_balls_out_of_contact(fmu_path):
    me = Me(fmu_path, [("exc_F0", 2000.0), ("exc_omega", 500.0)])
    x0 = me.x()
    x0[10] = 0.4
    check_jacobian(me, x0, INPUTS)
    # A large radial displacement: the balls on one side lose contact.
    (n_rest,) = me.fmu.getInteger([me.vr["n_contact"]])
    x = x0.copy()
    x[0] += 3e-5
    x[4] += 2e-4
    me.set_x(x)
    (n_off,) = me.fmu.getInteger([me.vr["n_contact"]])
    assert 0 < n_off < n_rest, (n_off, n_rest)
    check_jacobian(me, x, INPUTS)
    # Outputs: ∂F_Nz/∂z equals the Jacobian entry; refused: Q_max, a parameter as known.
    (k_zz,) = me.fmu.getDirectionalDerivative([me.vr["F_Nz"]], [me.vr["z"]], [1.0])
    dz = 1e-9
    me.set_x(x + dz * (np.arange(me.nx) == 2))
    (fp,) = me.fmu.getReal([me.vr["F_Nz"]])
    me.set_x(x - dz * (np.arange(me.nx) == 2))
    (fm,) = me.fmu.getReal([me.vr["F_Nz"]])
    assert abs(k_zz - (fp - fm) / (2 * dz)) < 1e-6 * abs(k_zz)
    with pytest.raises(FMICallException):
        me.fmu.getDirectionalDerivative([me.vr["Q_max"]], [me.vr["z"]], [1.0])
    with pytest.raises(FMICallException):
        me.fmu.getDirectionalDerivative([me.ders[5]], [me.vr["m"]], [1.0])


def test_shaker_directional_derivatives(fmu_path):
    me = Me(shaker_path(fmu_path))
    me.fmu.setReal([me.vr["u"], me.vr["z_load"], me.vr["v_load"]], [2.0, 1e-6, 1e-3])
    check_jacobian(me, np.array([1.0, 2e-6, 1e-3]), ["u", "z_load", "v_load"])


def test_model_exchange_call_order(fmu_path):
    """Functions outside their phase are refused with fmi2Error (tests/fmi_me.rs checks every
    function in every phase; here the same through fmpy for the common mistakes)."""
    md = read_model_description(fmu_path)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(fmu_path),
                    modelIdentifier="BallScrew", instanceName="order")
    fmu.instantiate()
    nx = 11
    buf = (ctypes.c_double * nx)()
    with pytest.raises(FMICallException):
        fmu.getDerivatives(buf, nx)  # Instantiated
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.enterContinuousTimeMode()
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setContinuousStates(buf, nx)  # EventMode
    with pytest.raises(FMICallException):
        fmu.completedIntegratorStep()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    with pytest.raises(FMICallException):
        fmu.newDiscreteStates()
    fmu.getContinuousStates(buf, nx)
    fmu.setContinuousStates(buf, nx)
    fmu.getDerivatives(buf, nx)
    fmu.completedIntegratorStep()
    fmu.enterEventMode()
    fmu.terminate()
    with pytest.raises(FMICallException):
        fmu.setTime(1.0)
    fmu.freeInstance()
