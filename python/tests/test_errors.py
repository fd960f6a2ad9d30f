"""Bad input raises ValueError with the message `isbs` prints for it (exit code 2)."""

import glob
import os

import numpy as np
import pytest

import isbs

# (a call of the module, the same input on the command line)
SIMULATE_CASES = [
    (lambda: isbs.simulate(set={"aircraft.mas": 3}), ["--set", "aircraft.mas=3"]),
    (lambda: isbs.simulate(set={"aircraft.mass": 1e9}), ["--set", "aircraft.mass=1e9"]),
    (lambda: isbs.simulate(set={"run.v0": "fast"}), ["--set", "run.v0=fast"]),
    (lambda: isbs.simulate(inputs={"aircraft.mass": 1e9}), ["--set", "aircraft.mass=1e9"]),
    (lambda: isbs.simulate(faults=["pump-shaft-shea@3"]), ["--fault", "pump-shaft-shea@3"]),
    (lambda: isbs.simulate(faults=["servo-leakage:k=0.5"]), ["--fault", "servo-leakage:k=0.5"]),
    (lambda: isbs.simulate(faults=["pump-wear:d=0.5@3"]), ["--fault", "pump-wear:d=0.5@3"]),
    (lambda: isbs.simulate(config="isbs+turbo"), ["--config", "isbs+turbo"]),
    (lambda: isbs.simulate(runway="slush"), ["--runway", "slush"]),
    (lambda: isbs.simulate(scenario="paper-flight"), ["--scenario", "paper-flight"]),
    (lambda: isbs.parameters(scenario="paper-flight"), ["--scenario", "paper-flight"]),
    (lambda: isbs.simulate_many(["aircraft.mas"], [[3.0]]), ["--set", "aircraft.mas=3"]),
    (lambda: isbs.simulate_many(["run.v0"], [[80.0]], faults=["pump-shaft-shea@3"]), ["--fault", "pump-shaft-shea@3"]),
]


@pytest.mark.parametrize("call, options", SIMULATE_CASES)
def test_bad_input_raises_value_error_with_the_command_lines_message(cli, call, options):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == cli.error("simulate", *options)


def test_a_value_out_of_range_names_its_row(cli):
    values = np.array([[5600.0, 80.0], [5600.0, 80.0], [1e9, 80.0]])
    with pytest.raises(ValueError) as error:
        isbs.simulate_many(["aircraft.mass", "run.v0"], values)
    assert str(error.value) == "values[2]: " + cli.error("simulate", "--set", "aircraft.mass=1e9")


@pytest.mark.parametrize("keywords, message", [
    ({"outputs": ["stop_distance"]}, "outputs: unknown output 'stop_distance' (outputs: status, stopped, "),
    ({"threads": 0}, "threads: a whole number from 1 to 1024, got 0"),
    ({"values": np.ones((2, 3))}, "values: expected an (N, 1) array, a column per key, got shape (2, 3)"),
    ({"values": np.ones(2)}, "values: expected an (N, 1) array, a column per key, got shape (2,)"),
    ({"keys": ["run.v0", "run.v0"], "values": np.ones((1, 2))}, "keys: 'run.v0' given twice"),
])
def test_simulate_many_checks_its_own_arguments(keywords, message):
    arguments = {"keys": ["run.v0"], "values": np.full((2, 1), 80.0), **keywords}
    with pytest.raises(ValueError) as error:
        isbs.simulate_many(arguments.pop("keys"), arguments.pop("values"), **arguments)
    assert str(error.value).startswith(message)


def expected_message(path):
    """The first line's `# expect: …` of a bad campaign file, {file} standing for its path."""
    with open(path) as file:
        first = file.readline().rstrip("\n")
    assert first.startswith("# expect: "), path
    return first[len("# expect: "):].replace("{file}", path)


def test_every_bad_campaign_raises_its_message(source_dir, tmp_path, cli):
    files = sorted(glob.glob(os.path.join(source_dir, "tests", "bad_campaigns", "*.toml")))
    assert len(files) > 50
    for path in files:
        with pytest.raises(ValueError) as error:
            isbs.run_campaign(path, out=str(tmp_path / "out"))
        assert str(error.value) == expected_message(path)
    assert str(error.value) == cli.error("run", files[-1], "--out", tmp_path / "out")
    assert not os.path.exists(tmp_path / "out")


def test_bad_output_folders_raise_the_command_lines_message(source_dir, tmp_path, cli):
    campaign = os.path.join(source_dir, "tests", "campaigns", "determinism.toml")
    in_the_way = tmp_path / "a-file"
    in_the_way.write_text("")
    linked = tmp_path / "link"
    (tmp_path / "elsewhere").mkdir()
    linked.symlink_to(tmp_path / "elsewhere")
    for out, resume in [(in_the_way, False), (linked, True)]:
        with pytest.raises(ValueError) as error:
            isbs.run_campaign(campaign, out=str(out), resume=resume)
        assert str(error.value) == cli.error("run", campaign, "--out", out, *(["--resume"] if resume else []))
