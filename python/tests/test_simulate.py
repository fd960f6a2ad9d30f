"""isbs.simulate is `isbs simulate --json`, field for field and bit for bit."""

import csv

import numpy as np
import pytest

import isbs

# (simulate's keywords, the same landing's command-line options)
CASES = [
    ({}, []),
    ({"faults": ["pump-shaft-shear@10"], "config": "isbs+backup-motor"},
     ["--fault", "pump-shaft-shear@10", "--config", "isbs+backup-motor"]),
    ({"runway": "wet", "set": {"aircraft.mass": 6100, "run.v0": "76.5"}, "faults": ["servo-leakage:k=10@20"]},
     ["--runway", "wet", "--set", "aircraft.mass=6100", "--set", "run.v0=76.5", "--fault", "servo-leakage:k=10@20"]),
    ({"scenario": "paper-bench", "faults": ["wheel-speed-sensor:mode=bias,value=3@10", "pump-wear:d=0.6"]},
     ["--scenario", "paper-bench", "--fault", "wheel-speed-sensor:mode=bias,value=3@10", "--fault", "pump-wear:d=0.6"]),
]


def test_the_default_landing_stops_where_the_paper_says():
    assert isbs.simulate()["stop_distance_m"] == pytest.approx(1293.36, abs=0.01)


@pytest.mark.parametrize("keywords, options", CASES)
def test_simulate_equals_the_command_lines_json(cli, keywords, options):
    got = isbs.simulate(**keywords)
    want = cli.json("simulate", *options)
    assert list(got) == list(want)
    assert got == want


def test_reference_integration_equals_the_command_lines(cli):
    assert isbs.simulate(reference=True, set={"run.v0": 30}) == cli.json("simulate", "--reference", "--set", "run.v0=30")


def test_inputs_change_the_plant_and_not_the_controllers_model():
    healthy = isbs.simulate()
    plant_only = isbs.simulate(inputs={"aircraft.mass": 6200})
    both = isbs.simulate(set={"aircraft.mass": 6200})
    assert plant_only["stop_distance_m"] > healthy["stop_distance_m"]
    assert plant_only["stop_distance_m"] != both["stop_distance_m"]
    assert isbs.simulate(inputs={"aircraft.mass": 5600}) == healthy


def test_the_trace_equals_the_command_lines_trace_csv(cli, tmp_path):
    options = ["--fault", "ground-speed-sensor:mode=scale,value=0.2@5", "--set", "run.v0=40"]
    cli("simulate", *options, "--trace", tmp_path / "trace.csv")
    with open(tmp_path / "trace.csv", newline="") as file:
        rows = list(csv.reader(file))
    trace = isbs.simulate(faults=[options[1]], set={"run.v0": 40}, trace=True)["trace"]
    assert list(trace) == rows[0]
    for i, name in enumerate(rows[0]):
        column = np.array([float(row[i]) for row in rows[1:]])
        assert trace[name].dtype == np.float64
        assert np.array_equal(trace[name], column), name
