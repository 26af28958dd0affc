"""The packaged FMU's modelDescription.xml: valid, complete, and as the contract names it."""

import fmpy
from fmpy.validation import validate_fmu

from fmu_support import model_description
from reference_model import INPUT_NAMES, LOAD_NAMES, STATE_NAMES

START_NAMES = [n + "_start" for n in STATE_NAMES]

FIXED_REAL_PARAMETERS = [
    "d_m", "lead", "D_ball", "alpha_0", "L_nut", "N_c", "m", "I_x", "I_y", "F_preload",
    "f_s", "f_n", "E", "nu", "stiffness_factor", "p_limit", "f_r", "f_a", "g",
    "deflection_angle", "exc_arm", "step_size", "max_step", "rel_tol", "abs_tol",
] + START_NAMES
TUNABLE_REAL_PARAMETERS = ["exc_F0", "exc_omega", "zeta_r", "zeta_a"]
INTEGER_PARAMETERS = ["N_balls", "ball_layout", "solver"]
CALCULATED = ["A", "K", "z_p", "c_r", "c_a", "c_phi_x", "c_phi_y", "M_hold"] + [f"f_nat_{i}" for i in range(1, 6)]
UNITS = {
    "x": "m", "z": "m", "phi_x": "rad", "phi_y": "rad", "v_x": "m/s", "w_y": "rad/s",
    "F_x": "N", "M_y": "N.m", "F_Nz": "N", "M_Nx": "N.m", "K": "N/m1.5", "p_max": "Pa",
    "exc_omega": "rad/s", "m": "kg", "I_x": "kg.m2",
}


def test_validate_fmu_reports_no_problems(fmu_path):
    problems = validate_fmu(fmu_path)
    assert problems == [], "\n".join(problems)


def test_contract_variables_have_legal_causality_and_variability(fmu_path):
    md = model_description(fmu_path)
    v = {x.name: x for x in md.modelVariables}
    missing = [n for n in STATE_NAMES + INPUT_NAMES + LOAD_NAMES + FIXED_REAL_PARAMETERS
               + TUNABLE_REAL_PARAMETERS + INTEGER_PARAMETERS + CALCULATED
               + ["n_contact", "Q_max", "p_max", "start_at_equilibrium"] if n not in v]
    assert missing == [], f"contract variables missing from the FMU: {missing}"

    for n in INPUT_NAMES:
        assert (v[n].causality, v[n].variability, v[n].type) == ("input", "continuous", "Real"), n
        assert float(v[n].start) == 0.0, n
    for n in STATE_NAMES + LOAD_NAMES + ["Q_max", "p_max"]:
        assert (v[n].causality, v[n].type) == ("output", "Real"), n
        assert v[n].variability == "continuous", n
    assert (v["n_contact"].causality, v["n_contact"].type, v["n_contact"].variability) == (
        "output", "Integer", "discrete")
    for n in FIXED_REAL_PARAMETERS:
        assert (v[n].causality, v[n].variability, v[n].type) == ("parameter", "fixed", "Real"), n
    for n in TUNABLE_REAL_PARAMETERS:
        assert (v[n].causality, v[n].variability, v[n].type) == ("parameter", "tunable", "Real"), n
    for n in INTEGER_PARAMETERS:
        assert (v[n].causality, v[n].variability) == ("parameter", "fixed"), n
        assert v[n].type in ("Integer", "Enumeration"), n
    assert (v["start_at_equilibrium"].type, v["start_at_equilibrium"].causality) == ("Boolean", "parameter")
    for n in CALCULATED:
        assert v[n].causality == "calculatedParameter", n
        assert v[n].variability in ("fixed", "tunable"), n
    # The damping coefficients follow the tunable damping ratios.
    for n in ("c_r", "c_a", "c_phi_x", "c_phi_y"):
        assert v[n].variability == "tunable", n


def test_contract_defaults(fmu_path):
    v = {x.name: x for x in model_description(fmu_path).modelVariables}
    defaults = {
        "d_m": 0.042, "lead": 0.016, "D_ball": 0.007144, "alpha_0": 0.7853981633974483, "L_nut": 0.144,
        "N_c": 2.5, "m": 5.84, "I_x": 0.296, "I_y": 0.296, "F_preload": 1690.0, "f_s": 0.55,
        "f_n": 0.55, "E": 2.07e11, "nu": 0.3, "stiffness_factor": 1.0, "p_limit": 4.2e9,
        "zeta_r": 0.0124, "f_r": 65.9, "zeta_a": 0.0213, "f_a": 102.0, "g": 9.81,
        "deflection_angle": 0.0, "exc_F0": 0.0, "exc_omega": 0.0, "exc_arm": 0.072,
        "step_size": 5e-6, "max_step": 1e-3, "rel_tol": 1e-8, "abs_tol": 1e-12,
    }
    wrong = {n: (v[n].start, d) for n, d in defaults.items() if float(v[n].start) != d}
    assert wrong == {}, wrong
    assert int(v["N_balls"].start) == 23 and int(v["ball_layout"].start) == 1 and int(v["solver"].start) == 2
    assert v["start_at_equilibrium"].start in (True, "true", "1", 1)


def test_units_and_display_units(fmu_path):
    md = model_description(fmu_path)
    v = {x.name: x for x in md.modelVariables}
    wrong = {n: v[n].unit for n, u in UNITS.items() if v[n].unit != u}
    assert wrong == {}, f"unexpected units: {wrong}"
    units = {u.name: u for u in md.unitDefinitions}
    m = units["m"]
    assert m.baseUnit is not None and m.baseUnit.m == 1 and m.baseUnit.kg == 0
    newton = units["N"].baseUnit
    assert (newton.kg, newton.m, newton.s) == (1, 1, -2)
    displays = {d.name: d for d in m.displayUnits}
    assert {"mm", "um"} <= set(displays) or {"mm", "µm"} <= set(displays), list(displays)
    assert displays["mm"].factor == 1000.0
    deg = {d.name: d for d in units["rad"].displayUnits}["deg"]
    assert abs(deg.factor - 180.0 / 3.141592653589793) < 1e-12
    rpm = {d.name: d for d in units["rad/s"].displayUnits}["rpm"]
    assert abs(rpm.factor - 60.0 / (2 * 3.141592653589793)) < 1e-12


def test_co_simulation_capabilities_and_experiment(fmu_path):
    md = model_description(fmu_path)
    cs = md.coSimulation
    assert cs.modelIdentifier == "BallScrew"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canInterpolateInputs
    assert cs.maxOutputDerivativeOrder == 1
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert md.defaultExperiment is not None and md.defaultExperiment.stopTime is not None
    assert md.numberOfEventIndicators == 0
    outputs = {u.variable.name for u in md.outputs}
    assert set(STATE_NAMES + LOAD_NAMES + ["n_contact", "Q_max", "p_max"]) <= outputs
    assert {c.name for c in md.logCategories}, "no LogCategories"


def test_wrong_guid_is_refused(fmu_path):
    from fmpy.fmi2 import FMU2Slave

    from fmu_support import extracted

    md = model_description(fmu_path)
    wrong = md.guid[:-1] + ("0" if md.guid[-1] != "0" else "1")
    fmu = FMU2Slave(guid=wrong, unzipDirectory=extracted(fmu_path), modelIdentifier="BallScrew")
    try:
        fmu.instantiate()
    except Exception as e:  # fmpy: "Failed to instantiate model"
        assert "instantiate" in str(e).lower()
    else:
        fmu.fmi2FreeInstance(fmu.component)
        raise AssertionError("fmi2Instantiate accepted a wrong GUID")
    finally:
        fmu.freeLibrary()
