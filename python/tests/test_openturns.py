"""isbs.openturns.function drives OpenTURNS: FORM lands on the limit state, and its
Monte Carlo agrees with `isbs run` asked the same question."""

import json

import numpy as np
import openturns as ot
import pytest

import isbs
import isbs.openturns

KEYS = ["aircraft.mass", "run.v0"]


def test_a_function_describes_its_variables_and_evaluates_a_sample_in_one_call(monkeypatch):
    f = isbs.openturns.function(KEYS, ["stop_distance_m", "stop_time_s", "slip_max"], threads=2)
    assert list(f.getInputDescription()) == ["aircraft.mass [kg]", "run.v0 [m/s]"]
    assert list(f.getOutputDescription()) == ["stop_distance_m [m]", "stop_time_s [s]", "slip_max [-]"]
    simulate_many, calls = isbs.openturns._isbs.simulate_many, []

    def counted(keys, values, **keywords):
        calls.append(len(values))
        return simulate_many(keys, values, **keywords)

    monkeypatch.setattr(isbs.openturns._isbs, "simulate_many", counted)
    sample = ot.Sample([[5600, 80], [6000, 78], [5200, 82], [5900, 70]])
    got = np.array(f(sample))
    assert calls == [4]
    assert np.array_equal(got, simulate_many(KEYS, np.array(sample), outputs=["stop_distance_m", "stop_time_s", "slip_max"]))
    assert f([5600, 80])[0] == isbs.simulate()["stop_distance_m"]


def test_a_bad_key_fails_at_once_with_the_command_lines_message():
    with pytest.raises(ValueError, match=r"^aircraft.mas: unknown parameter key \(did you mean 'aircraft.mass'"):
        isbs.openturns.function(["aircraft.mas"])


def test_form_finds_a_design_point_on_the_limit_state():
    runway = 1550.0
    inputs = ot.ComposedDistribution([ot.Normal(5600, 280), ot.Normal(80, 2)])
    stop = isbs.openturns.function(KEYS, ["stop_distance_m"])
    event = ot.ThresholdEvent(ot.CompositeRandomVector(stop, ot.RandomVector(inputs)), ot.Greater(), runway)
    solver = ot.AbdoRackwitz()
    solver.setMaximumConstraintError(0.1)  # metres: the stop distance moves in jumps of a few tenths
    solver.setMaximumIterationNumber(50)
    form = ot.FORM(solver, event, inputs.getMean())
    form.run()
    result = form.getResult()
    mass, speed = result.getPhysicalSpaceDesignPoint()
    assert mass > 5600 and speed > 80  # heavier and faster than the mean: both lengthen the stop
    stop_m = isbs.simulate(inputs={"aircraft.mass": mass, "run.v0": speed})["stop_distance_m"]
    assert abs(stop_m - runway) < 0.5
    assert 2.5 < result.getHasoferReliabilityIndex() < 4.5


CAMPAIGN = """
[campaign]
name = "performance"
runs = {runs}
seed = 11
runway_length_m = {runway}

[inputs]
"aircraft.mass" = {{ normal = {{ mean = 5600, sd = 280 }}, min = 4500, max = 6700 }}
"run.v0" = {{ normal = {{ mean = 80, sd = 2 }}, min = 74, max = 86 }}
"""


def test_monte_carlo_agrees_with_isbs_run_on_the_same_question(cli, tmp_path):
    runway, runs = 1370.0, 1000
    (tmp_path / "performance.toml").write_text(CAMPAIGN.format(runs=runs, runway=runway))
    cli("run", tmp_path / "performance.toml", "--out", tmp_path / "run", "--threads", 2)
    with open(tmp_path / "run" / "summary.json") as file:
        overrun = json.load(file)["configurations"]["isbs"]["overrun"]
    assert overrun["probability"] == np.mean(isbs.read_runs(tmp_path / "run")["stop_distance_m"] > runway)

    ot.RandomGenerator.SetSeed(5)
    inputs = ot.ComposedDistribution([ot.TruncatedNormal(5600, 280, 4500, 6700), ot.TruncatedNormal(80, 2, 74, 86)])
    stop = isbs.openturns.function(KEYS, ["stop_distance_m"], set={"run.x_max": runway + 100})
    event = ot.ThresholdEvent(ot.CompositeRandomVector(stop, ot.RandomVector(inputs)), ot.Greater(), runway)
    monte_carlo = ot.ProbabilitySimulationAlgorithm(event, ot.MonteCarloExperiment())
    monte_carlo.setBlockSize(500)
    monte_carlo.setMaximumOuterSampling(runs // 500)
    monte_carlo.setMaximumCoefficientOfVariation(-1.0)
    monte_carlo.run()
    result = monte_carlo.getResult()
    assert result.getOuterSampling() * result.getBlockSize() == runs
    p = result.getProbabilityEstimate()
    assert 0.1 < p < 0.4
    # Two independent estimates of one probability: their difference within its 95 % interval.
    half_widths = [result.getConfidenceLength(0.95) / 2, (overrun["ci_high"] - overrun["ci_low"]) / 2]
    assert abs(p - overrun["probability"]) <= np.hypot(*half_widths)
