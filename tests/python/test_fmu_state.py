"""FMU state: get/set and serialize/deserialize continue a run bit for bit (same instance, a
second instance, a second process); instances are independent, also in parallel threads."""

import json
import os
import subprocess
import sys
import threading

import pytest

from fmu_support import OUTPUT_REALS, FMICallException, Slave, bits

H = 1e-4
PARAMS = dict(exc_F0=3000.0, exc_omega=1000.0)


def first_difference(a, b):
    for k, (ra, rb) in enumerate(zip(a, b)):
        if ra != rb:
            i = next(i for i, (x, y) in enumerate(zip(ra, rb)) if x != y)
            return f"row {k}, {OUTPUT_REALS[i]}: {ra[i]!r} != {rb[i]!r} ({bits([ra[i], rb[i]])})"
    return None


def test_get_set_state_continues_bit_for_bit(fmu_path):
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        s.run(H, 50)
        state = s.fmu.getFMUstate()
        t_saved = s.time
        first = s.run(H, 50)
        # Perturb everything a state must hold: a tunable, an input, then go back.
        s.set(exc_F0=10.0, F_z=55.0)
        s.run(H, 3)
        s.fmu.setFMUstate(state)
        s.time = t_saved
        assert s.get("exc_F0", "F_z") == [3000.0, 0.0]
        again = s.run(H, 50)
        s.fmu.freeFMUstate(state)
    assert len(first) == 50 and first_difference(first, again) is None, first_difference(first, again)
    # The run moved: a trivial state would pass the equality above too.
    assert abs(first[-1][4] - first[0][4]) > 1e-4


def test_serialized_state_continues_bit_for_bit_in_a_second_instance(fmu_path):
    with Slave(fmu_path, name="a") as a:
        a.initialize(**PARAMS)
        a.run(H, 60)
        st = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(st)
        a.fmu.freeFMUstate(st)
        t_saved = a.time
        expected = a.run(H, 40)
    assert len(blob) > 10 * 8
    # The second instance starts from the defaults (exc_F0 = 0): the state carries everything.
    with Slave(fmu_path, name="b") as b:
        b.initialize()
        b.run(H, 5)
        st = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(st)
        b.fmu.freeFMUstate(st)
        b.time = t_saved
        assert b.get("exc_F0") == [3000.0]
        got = b.run(H, 40)
    assert first_difference(expected, got) is None, first_difference(expected, got)


SECOND_PROCESS = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from fmu_support import Slave, OUTPUT_REALS
fmu, blob_file, t0, h, n = sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
with Slave(fmu, name="other-process") as s:
    s.initialize()
    st = s.fmu.deSerializeFMUstate(open(blob_file, "rb").read())
    s.fmu.setFMUstate(st)
    s.time = t0
    rows = s.run(h, n)
print(json.dumps([[v.hex() for v in r] for r in rows]))
"""


def test_serialized_state_restores_in_another_process(fmu_path, tmp_path):
    with Slave(fmu_path) as a:
        a.initialize(**PARAMS)
        a.run(H, 30)
        st = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(st)
        a.fmu.freeFMUstate(st)
        t_saved = a.time
        expected = a.run(H, 20)
    blob_file = tmp_path / "state.bin"
    blob_file.write_bytes(blob)
    here = os.path.dirname(os.path.abspath(__file__))
    out = subprocess.run(
        [sys.executable, "-c", SECOND_PROCESS, here, fmu_path, str(blob_file), repr(t_saved), repr(H), "20"],
        capture_output=True, text=True, timeout=120,
    )
    assert out.returncode == 0, out.stderr
    rows = [[float.fromhex(v) for v in r] for r in json.loads(out.stdout.strip().splitlines()[-1])]
    assert first_difference(expected, rows) is None, first_difference(expected, rows)


def test_truncated_or_corrupted_state_buffer_is_refused(fmu_path):
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        s.run(H, 10)
        st = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(st)
        s.fmu.freeFMUstate(st)
        before = s.reals()
        bad_buffers = {
            "truncated by one byte": blob[:-1],
            "half": blob[: len(blob) // 2],
            "empty-ish": blob[:1],
            "header byte flipped": bytes([blob[0] ^ 0xFF]) + blob[1:],
            "payload byte flipped": blob[: len(blob) // 2] + bytes([blob[len(blob) // 2] ^ 0x01]) + blob[len(blob) // 2 + 1:],
            "one byte too many": blob + b"\0",
        }
        accepted = []
        for what, buf in bad_buffers.items():
            try:
                st = s.fmu.deSerializeFMUstate(buf)
            except FMICallException as e:
                assert e.status >= 3, (what, e.status)
            else:
                accepted.append(what)
                s.fmu.freeFMUstate(st)
        assert accepted == [], f"deserialization accepted a bad buffer: {accepted}"
        assert s.errors(), "refusals were not reported through the logger"
        # The instance is untouched and keeps working.
        assert s.reals() == before
        s.step(H)
        assert s.last_successful_time() == pytest.approx(s.time, abs=1e-15)


def run_alone(fmu_path, name, exc_F0, n=1500):
    with Slave(fmu_path, name=name) as s:
        s.initialize(exc_F0=exc_F0, exc_omega=1000.0)
        return s.run(H, n)


def test_two_instances_in_two_threads_equal_serial_runs(fmu_path):
    serial = {f0: run_alone(fmu_path, f"serial-{f0}", f0) for f0 in (1000.0, 3000.0)}
    assert serial[1000.0] != serial[3000.0]

    results, errors = {}, []
    barrier = threading.Barrier(2)

    def worker(f0):
        try:
            barrier.wait()
            results[f0] = run_alone(fmu_path, f"thread-{f0}", f0)
        except Exception as e:  # reported below: an exception in a thread must fail the test
            errors.append(repr(e))

    threads = [threading.Thread(target=worker, args=(f0,)) for f0 in (1000.0, 3000.0)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert errors == []
    for f0 in (1000.0, 3000.0):
        assert first_difference(serial[f0], results[f0]) is None, (f0, first_difference(serial[f0], results[f0]))


def test_interleaved_instances_do_not_affect_each_other(fmu_path):
    alone = run_alone(fmu_path, "alone", 3000.0, n=100)
    with Slave(fmu_path, name="a") as a, Slave(fmu_path, name="b") as b:
        a.initialize(exc_F0=3000.0, exc_omega=1000.0)
        b.initialize(exc_F0=500.0, exc_omega=2500.0, m=7.0, solver=1)
        rows = []
        for _ in range(100):
            a.step(H)
            b.step(H / 2)
            b.step(H / 2)
            rows.append(a.reals())
    assert first_difference(alone, rows) is None, first_difference(alone, rows)


def test_reset_returns_to_start_values(fmu_path):
    with Slave(fmu_path) as s:
        s.initialize(**PARAMS)
        y0 = s.reals()
        first = s.run(H, 20)
        s.fmu.reset()
        # After reset the defaults are back (exc_F0 = 0) and a new experiment can start
        # (values are readable again from initialization mode on).
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        assert s.get("exc_F0", "m", "F_z") == [0.0, 5.84, 0.0]
        s.set(**PARAMS)
        s.fmu.exitInitializationMode()
        s.time = 0.0
        assert s.reals() == y0
        assert s.run(H, 20) == first
