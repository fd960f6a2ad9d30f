"""isbs.simulate_many equals N isbs.simulate calls bit for bit, on 1 and 2 threads."""

import numpy as np
import pytest

import isbs

STATUS_CODES = ["ok", "not_stopped", "numerical_failure", "overrun"]
KEYS = ["aircraft.mass", "run.v0", "servo.tau"]


def varied_rows(count, seed):
    """Masses, touchdown speeds and servo time constants around paper-sim's."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(4800, 6400, count), rng.uniform(60, 84, count), rng.uniform(0.003, 0.006, count)])


def as_output(result, name):
    """simulate's field `name` as simulate_many gives it: status as its code, None as NaN."""
    value = result[name]
    if name == "status":
        return float(STATUS_CODES.index(value))
    return np.nan if value is None else float(value)


def one_at_a_time(values, outputs, **run):
    rows = [isbs.simulate(inputs=dict(zip(KEYS, row)), **run) for row in values]
    return np.array([[as_output(r, name) for name in outputs] for r in rows])


# The runs the rows share: healthy; and faults with a backup motor on a wet runway,
# overruns too (run.x_max) and a supply monitor that trips.
RUNS = [
    {},
    {"config": "isbs+backup-motor", "runway": "wet", "faults": ["pump-shaft-shear@12", "servo-leakage:k=8@5"],
     "set": {"run.x_max": 1400}},
]


# Every output, and every one but the monitor's (a healthy run needs no fault injector then).
OUTPUTS = [isbs.outputs(), [name for name in isbs.outputs() if name != "monitor_trip_time_s"]]


@pytest.mark.parametrize("run", RUNS)
@pytest.mark.parametrize("outputs", OUTPUTS)
def test_simulate_many_equals_one_simulate_per_row_on_1_and_2_threads(run, outputs):
    values = varied_rows(21, seed=len(run))
    want = one_at_a_time(values, outputs, **run)
    for threads in (1, 2):
        got = isbs.simulate_many(KEYS, values, threads=threads, outputs=outputs, **run)
        assert got.shape == (len(values), len(outputs))
        assert got.view(np.uint64).tolist() == want.view(np.uint64).tolist(), f"{threads} thread(s)"
    assert len(set(want[:, outputs.index("stop_distance_m")])) == len(values)  # the rows are different landings


def test_the_faulty_runs_reach_every_kind_of_result():
    values = varied_rows(21, seed=1)
    got = isbs.simulate_many(KEYS, values, outputs=["status", "monitor_trip_time_s"], **RUNS[1])
    assert {STATUS_CODES[int(code)] for code in got[:, 0]} == {"ok", "overrun"}
    assert np.isfinite(got[:, 1]).any()


def test_values_are_read_in_place_whatever_their_layout():
    values = varied_rows(9, seed=3)
    want = isbs.simulate_many(KEYS, values)
    wide = np.zeros((9, 2 * len(KEYS)))
    wide[:, ::2] = values
    assert np.array_equal(isbs.simulate_many(KEYS, wide[:, ::2]), want)        # strided columns
    assert np.array_equal(isbs.simulate_many(KEYS, np.asfortranarray(values)), want)
    assert np.array_equal(isbs.simulate_many(KEYS, values[::-1])[::-1], want)  # negative row stride
    assert np.array_equal(isbs.simulate_many(KEYS[:1], [[5600], [6000]]),       # a list, converted
                          isbs.simulate_many(KEYS[:1], np.array([[5600.0], [6000.0]])))


def test_no_rows_give_no_landings():
    assert isbs.simulate_many(KEYS, np.empty((0, 3)), outputs=["stop_time_s", "stopped"]).shape == (0, 2)
