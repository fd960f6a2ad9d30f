"""isbs.run_campaign writes what `isbs run` writes; isbs.read_runs reads runs.csv back;
simulate_many's rows are a campaign's [inputs]: it reproduces the campaign's landings."""

import csv
import json
import os

import numpy as np
import pandas
import pytest

import isbs

STATUS_CODES = ["ok", "not_stopped", "numerical_failure", "overrun"]


@pytest.fixture(scope="module")
def campaign(tmp_path_factory, source_dir, cli):
    """determinism.toml run by the module (2 threads) and by `isbs run` (1 thread)."""
    path = os.path.join(source_dir, "tests", "campaigns", "determinism.toml")
    work = tmp_path_factory.mktemp("campaign")
    summary = isbs.run_campaign(path, out=str(work / "python"), threads=2)
    cli("run", path, "--out", work / "cli", "--threads", 1)
    return {"path": path, "python": str(work / "python"), "cli": str(work / "cli"), "summary": summary}


def read_json(folder):
    with open(os.path.join(folder, "summary.json")) as file:
        return json.load(file)


def test_run_campaign_writes_what_isbs_run_writes(campaign):
    for name in ["runs.csv", "cutsets.csv"]:
        with open(os.path.join(campaign["python"], name), "rb") as a, open(os.path.join(campaign["cli"], name), "rb") as b:
            assert a.read() == b.read(), name
    python, command_line = read_json(campaign["python"]), read_json(campaign["cli"])
    assert campaign["summary"] == python
    assert python["provenance"]["threads"] == 2 and python["provenance"]["version"] == isbs.__version__
    del python["provenance"], command_line["provenance"]
    assert python == command_line
    assert os.path.exists(os.path.join(campaign["python"], "records.bin"))
    assert not os.path.exists(os.path.join(campaign["python"], "checkpoint.bin"))


def test_a_finished_campaign_resumes_to_its_summary(campaign):
    assert isbs.run_campaign(campaign["path"], out=campaign["python"], resume=True) == campaign["summary"]


def test_read_runs_equals_runs_csv(campaign):
    path = os.path.join(campaign["python"], "runs.csv")
    with open(path, newline="") as file:
        header = next(csv.reader(file))
    runs = isbs.read_runs(campaign["python"])
    expected = pandas.read_csv(path, float_precision="round_trip")
    assert list(runs.dtype.names) == header and len(runs) == len(expected) == 96
    for name in header:
        if runs.dtype[name].kind == "U":
            assert runs[name].tolist() == expected[name].fillna("").tolist(), name
        else:
            assert np.array_equal(runs[name], expected[name].to_numpy(dtype=runs.dtype[name]), equal_nan=True), name
    assert runs["run"].dtype == np.int64 and runs["stop_distance_m"].dtype == np.float64
    frame = isbs.read_runs(campaign["python"], frame=True)
    assert list(frame.columns) == header
    assert all(np.array_equal(frame[name].to_numpy(), runs[name], equal_nan=runs.dtype[name].kind == "f") for name in header)


def test_outputs_are_the_result_columns_of_runs_csv(campaign):
    header = list(isbs.read_runs(campaign["python"]).dtype.names)
    outputs = isbs.outputs()
    start = header.index(outputs[0])
    assert header[start:start + len(outputs)] == outputs


def test_simulate_many_reproduces_the_campaigns_fault_free_landings(campaign):
    runs = isbs.read_runs(campaign["python"])
    fault_free = (runs["pump-shaft-shear"] == 0) & (runs["servo-leakage"] == 0) & (runs["ground-speed-sensor"] == 0)
    outputs = isbs.outputs()
    compared = 0
    for configuration in np.unique(runs["configuration"]):
        for runway in np.unique(runs["runway"]):
            rows = runs[fault_free & (runs["configuration"] == configuration) & (runs["runway"] == runway)]
            values = np.column_stack([rows["aircraft.mass"], rows["run.v0"]])
            got = isbs.simulate_many(["aircraft.mass", "run.v0"], values, config=str(configuration), runway=str(runway),
                                     set={"run.t_max": 200, "run.x_max": 2000 + 100}, outputs=outputs)
            want = np.column_stack([[STATUS_CODES.index(s) for s in rows[name]] if name == "status" else rows[name]
                                    for name in outputs]).astype(np.float64)
            assert got.view(np.uint64).tolist() == want.view(np.uint64).tolist(), (configuration, runway)
            compared += len(rows)
    assert compared > 30


def test_run_campaign_returns_the_sensitivity_indices(tmp_path, source_dir):
    """A sensitivity campaign's summary carries its Sobol' indices, as summary.json does."""
    path = os.path.join(source_dir, "tests", "campaigns", "sensitivity-small.toml")
    summary = isbs.run_campaign(path, out=str(tmp_path / "out"), threads=2)
    assert summary == read_json(str(tmp_path / "out"))
    stop = summary["configurations"]["isbs"]["sensitivity"]["stop_distance_m"]
    assert set(stop) == {"run.v0", "sizing.p_min", "runway"}
    assert stop["sizing.p_min"]["total"] == 0.0
    low, high = stop["runway"]["total_ci"]
    assert low <= stop["runway"]["total"] <= high
