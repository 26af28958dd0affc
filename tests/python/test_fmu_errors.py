"""Bad input never crashes the importer: refused with an error status and a message that names
the problem, and the instance stays usable (its values unchanged) and terminable."""

import math

import pytest

from fmu_support import FMI_ERROR, OUTPUT_REALS, FMICallException, Slave

H = 1e-4
PARAMS = dict(exc_F0=1500.0, exc_omega=1200.0)


def refused(call, *args):
    """The FMI status of a call that must fail (fmpy raises for Error and Fatal)."""
    with pytest.raises(FMICallException) as e:
        call(*args)
    return e.value.status


def reference_run(fmu_path, n):
    with Slave(fmu_path, name="reference") as s:
        s.initialize(**PARAMS)
        return s.run(H, n)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused_and_the_run_continues_unchanged(fmu_path, bad):
    expected = reference_run(fmu_path, 20)
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        rows = s.run(H, 10)
        status = refused(s.fmu.setReal, [s.vr("F_x")], [bad])
        assert status == FMI_ERROR
        assert s.get("F_x") == [0.0]
        assert any("F_x" in m for m in s.errors()), s.messages
        # Also within a vector of otherwise good values: nothing of it is applied.
        refused(s.fmu.setReal, [s.vr("F_y"), s.vr("M_x")], [25.0, bad])
        assert s.get("F_y", "M_x") == [0.0, 0.0]
        rows += s.run(H, 10)  # the next doStep succeeds
    assert rows == expected


@pytest.mark.parametrize("name", ["exc_F0", "exc_omega", "zeta_r"])
def test_non_finite_tunable_parameter_is_refused(fmu_path, name):
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        s.run(H, 3)
        before = s.get(name)
        assert refused(s.fmu.setReal, [s.vr(name)], [math.nan]) == FMI_ERROR
        assert s.get(name) == before
        assert any(name in m for m in s.errors()), s.messages
        s.step(H)


def test_non_finite_or_illegal_parameter_is_refused_before_initialization(fmu_path):
    with Slave(fmu_path) as s:
        s.fmu.setupExperiment(startTime=0.0)
        assert refused(s.fmu.setReal, [s.vr("m")], [math.nan]) == FMI_ERROR
        assert any("m" in m for m in s.errors())
        n0 = len(s.errors())
        try:
            s.set(m=-1.0)  # may be refused here already ...
        except FMICallException as e:
            assert e.status == FMI_ERROR
            s.fmu.enterInitializationMode()  # (getReal is not allowed before it)
            assert s.get("m") == [5.84]
        else:  # ... or else initialization must refuse it
            with pytest.raises(FMICallException):
                s.fmu.enterInitializationMode()
                s.fmu.exitInitializationMode()
        assert any("m" in msg for msg in s.errors()[n0:]), s.messages


def test_fixed_parameter_change_after_initialization_is_refused(fmu_path):
    expected = reference_run(fmu_path, 10)
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        rows = s.run(H, 5)
        n0 = len(s.errors())
        assert refused(s.fmu.setReal, [s.vr("m")], [6.0]) == FMI_ERROR
        assert refused(s.fmu.setReal, [s.vr("F_preload")], [2000.0]) >= FMI_ERROR
        assert refused(s.fmu.setInteger, [s.vr("N_balls")], [20]) >= FMI_ERROR
        msgs = s.errors()[n0:]
        assert len(msgs) >= 3
        assert "m" in msgs[0] and any(w in msgs[0].lower() for w in ("fixed", "initiali", "tunable")), msgs[0]
        assert s.get("m", "F_preload", "N_balls") == [5.84, 1690.0, 23]
        rows += s.run(H, 5)
    assert rows == expected


def test_tunable_excitation_change_mid_run_is_accepted_and_changes_the_response(fmu_path):
    with Slave(fmu_path, name="a") as a, Slave(fmu_path, name="b") as b:
        a.initialize(**PARAMS)
        b.initialize(**PARAMS)
        ra, rb = a.run(H, 30), b.run(H, 30)
        assert ra == rb
        b.set(exc_F0=3000.0)  # in step mode: tunable, accepted
        assert b.get("exc_F0") == [3000.0]
        ra, rb = a.run(H, 30), b.run(H, 30)
    x = OUTPUT_REALS.index("x")
    # Doubling the force roughly doubles the displacement response that follows.
    assert max(abs(r[x] - ra[0][x]) for r in ra) > 1e-7
    dx_a = max(abs(p[x] - q[x]) for p, q in zip(ra, rb))
    assert dx_a > 1e-7, dx_a


def test_wrong_communication_point_is_an_error_and_the_instance_stays_usable(fmu_path):
    expected = reference_run(fmu_path, 10)
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        rows = s.run(H, 5)
        before = s.reals()
        t = s.time
        for bad_t, bad_h in [(t + H, H), (t - H, H), (0.0, H), (t, 0.0), (t, -H), (t, math.nan), (math.nan, H)]:
            status = refused(s.fmu.doStep, bad_t, bad_h)
            assert status in (FMI_ERROR,), (bad_t, bad_h, status)
            assert s.reals() == before
        assert len(s.errors()) >= 7
        assert s.last_successful_time() == pytest.approx(t, abs=1e-15)
        rows += s.run(H, 5)
    assert rows == expected


def test_step_beyond_stop_time_is_refused(fmu_path):
    with Slave(fmu_path) as s:
        s.initialize(stop_time=10 * H, **PARAMS)
        s.run(H, 10)
        before = s.reals()
        assert refused(s.fmu.doStep, s.time, H) == FMI_ERROR
        assert s.reals() == before


def test_illegal_call_sequence_and_bad_references(fmu_path):
    with Slave(fmu_path) as s:
        assert refused(s.fmu.doStep, 0.0, H) == FMI_ERROR  # before initialization
        assert any("sequence" in m.lower() for m in s.errors()), s.messages
        s.initialize(**PARAMS)
        assert refused(s.fmu.getReal, [99_999_999]) == FMI_ERROR
        assert refused(s.fmu.setReal, [99_999_999], [1.0]) == FMI_ERROR
        assert refused(s.fmu.exitInitializationMode) == FMI_ERROR
        s.step(H)
        s.fmu.terminate()
        assert refused(s.fmu.doStep, s.time, H) == FMI_ERROR  # after terminate
        s._freed = True
        s.fmu.freeInstance()


def test_pressure_warning_is_logged_once_when_p_max_first_exceeds_p_limit(fmu_path):
    with Slave(fmu_path) as s:
        s.initialize(exc_F0=3000.0, exc_omega=1000.0)
        p_limit = s.get("p_limit")[0]
        first_over, warned_at = None, None
        for k in range(200):
            s.step(H)  # a Warning status is not an exception in fmpy
            if first_over is None and s.get("p_max")[0] > p_limit:
                first_over = k
            if warned_at is None and any(st == 1 and "p_max" in m for st, _c, m in s.messages):
                warned_at = k
        warnings = [m for st, _c, m in s.messages if st == 1 and "p_max" in m]
    assert first_over is not None, "the excitation should push p_max over p_limit"
    assert len(warnings) == 1, warnings
    assert warned_at is not None and warned_at <= first_over, (warned_at, first_over)
    with Slave(fmu_path) as quiet:
        quiet.initialize()
        quiet.run(H, 50)
        assert [m for st, _c, m in quiet.messages if st >= 1] == []
