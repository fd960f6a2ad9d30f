"""The examples in python/examples run and write their plots (small sizes here)."""

import importlib.util
import os

import numpy as np
import openturns as ot
import pytest


@pytest.fixture
def example(source_dir):
    """Imports python/examples/NAME.py as a module."""
    def load(name):
        spec = importlib.util.spec_from_file_location(name, os.path.join(source_dir, "python", "examples", name + ".py"))
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module
    return load


def assert_png(path):
    with open(path, "rb") as file:
        assert file.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(path) > 10_000  # a plot, not an empty canvas


def test_the_grid_example_plots_stop_distances_growing_with_speed(example, tmp_path):
    out = tmp_path / "grid.png"
    masses, speeds, distances = example("stop_distance_grid").main(["--out", str(out), "--points", "6"])
    assert distances.shape == (6, 6)
    # Faster is always longer; heavier is not everywhere (the plot shows where).
    assert (np.diff(distances, axis=0) > 0).all()
    assert distances.argmin() == 0 and distances.argmax() == distances.size - 1
    assert_png(out)


def test_the_subset_example_estimates_an_overrun_near_form(example, tmp_path):
    subset = example("rare_overrun_subset")
    out = tmp_path / "subset.png"
    # A shorter runway than the example's (1,650 m, about 1e-5: five steps of 2,000
    # landings) keeps the test short: two steps of 500. At 500 landings per step subset
    # sampling's estimates spread wide (up to 5x apart between seeds at 1,550 m, three
    # steps), hence the factor 2 against FORM here.
    runway = 1450.0
    found = subset.main(["--out", str(out), "--runway", str(runway), "--samples", "500"])
    assert_png(out)
    solver = ot.AbdoRackwitz()
    solver.setMaximumConstraintError(0.1)  # metres: the stop distance moves in jumps of a few tenths
    form = ot.FORM(solver, subset.overrun_event(runway), subset.landing_distribution().getMean())
    form.run()
    p_form = form.getResult().getEventProbability()
    assert 1e-2 < p_form < 1e-1
    assert p_form / 2 < found["probability"] < 2 * p_form
    assert len(found["thresholds"]) >= 2 and found["thresholds"][-1] == runway
    assert found["event_inputs"].shape[1] == 2 and (found["event_inputs"][:, 1] > 80).all()  # fast landings
