"""An argument of the wrong type or value raises TypeError or ValueError naming it, in
every public function: never a crash, a hang, RuntimeError, IndexError or
UnicodeDecodeError, nor a value silently taken for another (issue 22, items 2, 3, 12)."""

import os
import pathlib
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import isbs
import isbs.openturns
from conftest import SOURCE_DIR
from test_interrupt import interrupt

MASS = ["aircraft.mass"]
CAMPAIGN = os.path.join(SOURCE_DIR, "tests", "campaigns", "determinism.toml")


def run_python(code, address_space=None, timeout=60):
    """Runs `code` in a new interpreter, under an address-space limit (bytes) when given,
    so that a crash or a hang cannot take the test runner with it; returns its output."""
    code = textwrap.dedent(code)
    if address_space:
        code = f"import resource\nresource.setrlimit(resource.RLIMIT_AS, ({address_space}, {address_space}))\n{code}"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout)
    assert done.returncode == 0, (done.returncode, done.stdout, done.stderr)
    return done.stdout.strip()


# --- item 2: threads, the command line's rule 1…1024 at every front door ---------------

CALLS = {
    "simulate_many": "isbs.simulate_many(['aircraft.mass'], [[5600.0]], threads={threads})",
    "run_campaign": "isbs.run_campaign({campaign!r}, out={out!r}, threads={threads})",
}


@pytest.mark.parametrize("call", CALLS)
@pytest.mark.parametrize("threads, address_space", [(100000, 8_000_000 * 1024), (1025, 1_000_000 * 1024)])
def test_too_many_threads_raise_value_error_under_an_address_space_limit(tmp_path, call, threads, address_space):
    """The audit's reproductions: 100,000 threads crashed the interpreter under
    ulimit -v 8000000, 1025 under a tighter limit ("Thread creation failed")."""
    statement = CALLS[call].format(threads=threads, campaign=CAMPAIGN, out=str(tmp_path / "out"))
    output = run_python(f"""
        import isbs
        try:
            {statement}
        except ValueError as error:
            print("ValueError:", error)
    """, address_space)
    assert output == f"ValueError: threads: a whole number from 1 to 1024, got {threads}"
    assert not os.path.exists(tmp_path / "out")


@pytest.mark.parametrize("call", CALLS)
def test_threads_whose_stacks_exceed_the_address_space_limit_raise_value_error(tmp_path, call):
    """1024 is inside the rule, but 1024 stacks of 8 MiB do not fit ulimit -v 8000000:
    a ValueError that says so, not OpenMP's "Thread creation failed"."""
    statement = CALLS[call].format(threads=1024, campaign=CAMPAIGN, out=str(tmp_path / "out"))
    output = run_python(f"""
        import resource
        resource.setrlimit(resource.RLIMIT_STACK, (8 * 1024 * 1024, resource.getrlimit(resource.RLIMIT_STACK)[1]))
        import isbs
        try:
            {statement}
        except ValueError as error:
            print("ValueError:", error)
    """, 8_000_000 * 1024)
    assert output == ("ValueError: threads: 1024 threads reserve 8.59 GB of stack (ulimit -s each) and the "
                      "address-space limit, ulimit -v, is 8.19 GB: fewer threads")
    assert not os.path.exists(tmp_path / "out")


def test_the_thread_rule_is_the_command_lines(cli, tmp_path):
    with pytest.raises(ValueError) as error:
        isbs.run_campaign(CAMPAIGN, out=str(tmp_path / "out"), threads=1025)
    rule = str(error.value).removeprefix("threads: ").removesuffix(", got 1025")
    command_line = cli("run", CAMPAIGN, "--out", tmp_path / "out", "--threads", 1025, expect=2).stderr
    assert command_line.startswith(f"--threads: {rule}, got '1025'\n")


@pytest.mark.parametrize("threads, error, message", [
    (0, ValueError, "threads: a whole number from 1 to 1024, got 0"),
    (-1, ValueError, "threads: a whole number from 1 to 1024, got -1"),
    (2**70, ValueError, "threads: a whole number from 1 to 1024, got 1180591620717411303424"),
    (2.0, TypeError, "threads: expected a whole number from 1 to 1024 or None (every core), got float 2.0"),
    ("2", TypeError, "threads: expected a whole number from 1 to 1024 or None (every core), got str '2'"),
    (True, TypeError, "threads: expected a whole number from 1 to 1024 or None (every core), got bool True"),
    (np.True_, TypeError, "threads: expected a whole number from 1 to 1024 or None (every core), got numpy.bool_ True"),
])
def test_threads_outside_the_rule(threads, error, message):
    with pytest.raises(error) as raised:
        isbs.simulate_many(MASS, [[5600.0]], threads=threads)
    assert str(raised.value) == message


def test_a_numpy_integer_is_a_thread_count():
    assert isbs.simulate_many(MASS, [[5600.0]], threads=np.int64(1)).shape == (1, 1)


# --- item 3: arrays whose results do not fit, and Ctrl-C in the check of the values -----

@pytest.mark.parametrize("value, copy", [(5600.0, ""), (5600, " and a float64 copy of the values")])
def test_broadcast_rows_beyond_memory_raise_value_error_at_once(value, copy):
    """The audit's reproduction: 2**40 broadcast rows never returned (an int array
    raised MemoryError converting them). Refused before any allocation or loop."""
    output = run_python(f"""
        import numpy as np, isbs
        try:
            isbs.simulate_many(["aircraft.mass"], np.broadcast_to([[{value!r}]], (2**40, 1)))
        except ValueError as error:
            print("ValueError:", error)
    """, timeout=30)
    need = "1.76e+04" if copy else "8.8e+03"
    assert re.fullmatch(rf"ValueError: values: 1099511627776 rows need {re.escape(need)} GB of memory \(the float64 results{copy}\)"
                        r" and there are [0-9.e+]+ GB \(the machine's memory\)", output), output


def test_the_address_space_limit_is_the_memory_there_is():
    output = run_python("""
        import numpy as np, isbs
        try:
            isbs.simulate_many(["aircraft.mass"], np.broadcast_to([[5600.0]], (2**30, 1)))
        except ValueError as error:
            print("ValueError:", error)
    """, address_space=4_000_000_000, timeout=30)
    assert output == ("ValueError: values: 1073741824 rows need 8.59 GB of memory (the float64 results) "
                      "and there are 4 GB (the address-space limit, ulimit -v)")


CHECK_INTERRUPTED = """
    import signal, numpy as np, isbs
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal
    # 2**27 rows: their results (1.07 GB) fit, and checking them takes seconds (56 ns a
    # row), a loop that held the GIL and ignored SIGINT before the fix.
    print("started", flush=True)
    try:
        isbs.simulate_many(["aircraft.mass"], np.broadcast_to([[5600.0]], (2**27, 1)), threads=1)
        print("finished before the interrupt", flush=True)
    except KeyboardInterrupt as error:
        print("interrupted:", error, flush=True)
"""


def test_ctrl_c_stops_the_check_of_the_values():
    assert interrupt(CHECK_INTERRUPTED, 1) == ["started", "interrupted: simulate_many interrupted while checking the values"]


# --- item 12: every argument of the wrong type or value -------------------------------

# (a call, the error, the start of its message)
WRONG_ARGUMENTS = [
    (lambda: isbs.simulate(set={1: 2}), TypeError, "set: expected str keys, got int 1"),
    (lambda: isbs.simulate(set=[("aircraft.mass", 5600)]), TypeError, "set: expected a dict {str: value} or None, got list"),
    (lambda: isbs.simulate(set={"aircraft.mass": None}), TypeError, "set['aircraft.mass']: float() argument must be"),
    (lambda: isbs.simulate(set={"aircraft.mass": [5600]}), TypeError, "set['aircraft.mass']: float() argument must be"),
    (lambda: isbs.simulate(set={"aircraft.mass": True}), TypeError, "set['aircraft.mass']: expected a number, got bool True"),
    (lambda: isbs.simulate(set={"aircraft.mass": b"5600"}), TypeError, "set['aircraft.mass']: expected a number, got bytes"),
    (lambda: isbs.simulate(set={"aircraft.mass": float("nan")}), ValueError, "aircraft.mass: 'nan' is not a number"),
    (lambda: isbs.simulate(set={"aircraft.mass=5600": 1}), ValueError, "aircraft.mass=5600: unknown parameter key"),
    (lambda: isbs.simulate(inputs={5: 1.0}), TypeError, "inputs: expected str keys, got int 5"),
    (lambda: isbs.simulate(inputs={"aircraft.mass": "heavy"}), ValueError,
     "inputs['aircraft.mass']: could not convert string to float: 'heavy'"),
    (lambda: isbs.simulate(inputs={"aircraft.mass": 10**400}), ValueError,
     "inputs['aircraft.mass']: int too large to convert to float"),
    (lambda: isbs.simulate(inputs={"aircraft.mass": float("inf")}), ValueError, "aircraft.mass: value inf out of range"),
    (lambda: isbs.simulate(scenario=b"paper-sim"), TypeError, "scenario: expected a str, got bytes b'paper-sim'"),
    (lambda: isbs.simulate(scenario=None), TypeError, "scenario: expected a str, got None"),
    (lambda: isbs.simulate(scenario=["paper-sim"]), TypeError, "scenario: expected a str, got list"),
    (lambda: isbs.simulate(scenario="paper-sim\udcff"), ValueError, "scenario: not encodable as UTF-8"),
    (lambda: isbs.simulate(scenario="paper-sim\0.toml"), ValueError, "scenario: a NUL character at offset 9"),
    (lambda: isbs.simulate(config=b"isbs"), TypeError, "config: expected a str, got bytes"),
    (lambda: isbs.simulate(runway=1), TypeError, "runway: expected a str, got int 1"),
    (lambda: isbs.simulate(faults="pump-shaft-shear"), TypeError, "faults: expected a list of str, got str"),
    (lambda: isbs.simulate(faults=None), TypeError, "faults: expected a list of str, got None"),
    (lambda: isbs.simulate(faults=[1]), TypeError, "faults[0]: expected a str, got int 1"),
    (lambda: isbs.simulate(faults=[["pump-shaft-shear"]]), TypeError, "faults[0]: expected a str, got list"),
    (lambda: isbs.simulate(faults=["pump-shaft-shear\0@3"]), ValueError, "faults[0]: a NUL character at offset 16"),
    (lambda: isbs.simulate(trace=None), TypeError, "trace: expected True or False, got None"),
    (lambda: isbs.simulate(trace="yes"), TypeError, "trace: expected True or False, got str 'yes'"),
    (lambda: isbs.simulate(reference=1), TypeError, "reference: expected True or False, got int 1"),
    (lambda: isbs.parameters(scenario=None), TypeError, "scenario: expected a str, got None"),
    (lambda: isbs.parameters(set={1: 2}), TypeError, "set: expected str keys, got int 1"),
    (lambda: isbs.simulate_many("aircraft.mass", [[5600.0]]), TypeError, "keys: expected a list of str, got str"),
    (lambda: isbs.simulate_many([b"aircraft.mass"], [[5600.0]]), TypeError, "keys[0]: expected a str, got bytes"),
    (lambda: isbs.simulate_many(MASS, [[5600.0]], outputs="stop_distance_m"), TypeError,
     "outputs: expected a list of str, got str"),
    (lambda: isbs.simulate_many(MASS, None), TypeError,
     "values: expected an (N, 1) array of real numbers (floats or integers), got None"),
    (lambda: isbs.simulate_many(MASS, [[5600.0], [5600.0, 80.0]]), ValueError, "values: setting an array element"),
    (lambda: isbs.simulate_many(MASS, np.array([[5600 + 1j]])), TypeError,
     "values: expected an (N, 1) array of real numbers (floats or integers), got dtype complex128"),
    (lambda: isbs.simulate_many(MASS, np.array([["5600"]])), TypeError, "values: expected an (N, 1) array of real"),
    (lambda: isbs.simulate_many(MASS, np.array([[True]])), TypeError, "values: expected an (N, 1) array of real"),
    (lambda: isbs.simulate_many(MASS, np.ones((2, 1, 1))), ValueError, "values: expected an (N, 1) array, a column"),
    (lambda: isbs.simulate_many(MASS, [[5600.0], [np.nan]]), ValueError, "values[1]: aircraft.mass: value nan out of"),
    (lambda: isbs.simulate_many(MASS, [[5600.0], [-np.inf]]), ValueError, "values[1]: aircraft.mass: value -inf out"),
    (lambda: isbs.simulate_many(MASS, [[5600.0]], set={1: 2}), TypeError, "set: expected str keys, got int 1"),
    (lambda: isbs.simulate_many(MASS, [[5600.0]], faults="pump-shaft-shear"), TypeError, "faults: expected a list"),
    (lambda: isbs.run_campaign(None), TypeError, "path: expected a str or an os.PathLike (pathlib.Path), got None"),
    (lambda: isbs.run_campaign(CAMPAIGN.encode()), TypeError, "path: expected a str or an os.PathLike"),
    (lambda: isbs.run_campaign(CAMPAIGN, out=3), TypeError, "out: expected a str or an os.PathLike (pathlib.Path), got int"),
    (lambda: isbs.run_campaign(CAMPAIGN, resume="yes"), TypeError, "resume: expected True or False, got str 'yes'"),
    (lambda: isbs.run_campaign(CAMPAIGN + "\0x"), ValueError, "path: a NUL character at offset"),
    (lambda: isbs.openturns.function("aircraft.mass"), TypeError, "keys: expected a list of str, got str 'aircraft.mass'"),
    (lambda: isbs.openturns.function(MASS, "stop_distance_m"), TypeError, "outputs: expected a list of str, got str"),
    (lambda: isbs.openturns.function(MASS, gradient_step="1%"), TypeError, "gradient_step: expected a number, got str"),
    (lambda: isbs.openturns.function(MASS, gradient_step=np.nan), ValueError, "gradient_step: a finite number above 0"),
    (lambda: isbs.openturns.function(MASS, gradient_step=0), ValueError, "gradient_step: a finite number above 0, got 0"),
    (lambda: isbs.openturns.function(MASS, lanes=8), TypeError, "lanes: not a keyword of simulate_many that a function"),
    (lambda: isbs.openturns.function(MASS, threads=0), ValueError, "threads: a whole number from 1 to 1024, got 0"),
    (lambda: isbs.openturns.function(MASS, set={1: 2}), TypeError, "set: expected str keys, got int 1"),
    (lambda: isbs.openturns.output_unit(3), TypeError, "name: expected a str, got int 3"),
]


@pytest.mark.parametrize("call, error, message", WRONG_ARGUMENTS)
def test_a_wrong_argument_raises_type_or_value_error_naming_it(call, error, message):
    with pytest.raises(error) as raised:
        call()
    assert str(raised.value).startswith(message)


def test_a_path_may_be_a_pathlib_path(tmp_path):
    with pytest.raises(ValueError, match="no such file"):
        isbs.run_campaign(pathlib.Path(tmp_path / "absent.toml"))


# --- item 12: read_runs on a file that is not a runs.csv of isbs run ------------------

RUNS = "run,stratum,runway,stop_distance_m\n0,,dry,1293.5\n1,,wet,\n"


def write_runs(tmp_path, data):
    (tmp_path / "runs.csv").write_bytes(data if isinstance(data, bytes) else data.encode())
    return str(tmp_path / "runs.csv")


@pytest.mark.parametrize("data, line, message", [
    (b"", 1, "empty: no header line"),
    (RUNS[:-3].encode(), 3, "the last line has no newline: a truncated file"),
    (RUNS[:20].encode(), 1, "the last line has no newline: a truncated file"),
    (RUNS.replace("1,,wet,\n", "1,,wet\n").encode(), 3, "3 cells where the header has 4"),
    (bytes(range(128, 256)), 1, "byte 0x80 is not UTF-8 text"),
    (b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 3, "a NUL byte: not a text file"),
    (RUNS.replace("dry", "d\0ry").encode(), 2, "a NUL byte: not a text file"),
    (RUNS.replace("run,stratum", "r\0un,stratum").encode(), 1, "a NUL byte: not a text file"),
    (RUNS.encode("utf-16"), 1, "a UTF-16 byte-order mark: runs.csv is UTF-8 text"),
    (RUNS.encode("utf-32"), 1, "a UTF-32 byte-order mark: runs.csv is UTF-8 text"),
    (RUNS.replace("stratum", "runway").encode(), 1, "column 3 is named twice: 'runway'"),
    (RUNS.replace("stratum", "").encode(), 1, "column 2 is not named: ''"),
    (b"stop_distance_m\n1293.5\n", 1, "the first column is 'stop_distance_m', not 'run'"),
    (RUNS.replace("1,,wet", "x,,wet").encode(), 3, "run: 'x' is not a whole number"),
])
def test_read_runs_refuses_what_isbs_run_cannot_have_written(tmp_path, data, line, message):
    """The audit's reproductions: an empty or truncated runs.csv raised IndexError, a
    binary one UnicodeDecodeError, NUL bytes mangled the cells and column names."""
    path = write_runs(tmp_path, data)
    with pytest.raises(ValueError) as raised:
        isbs.read_runs(str(tmp_path))
    assert str(raised.value).startswith(f"{path}:{line}: {message}")


def test_read_runs_drops_a_utf8_byte_order_mark(tmp_path):
    """A BOM made the first column '\\ufeffrun'; it is an encoding mark, not a name."""
    write_runs(tmp_path, "\ufeff" + RUNS)
    runs = isbs.read_runs(tmp_path)
    assert runs.dtype.names == ("run", "stratum", "runway", "stop_distance_m")
    assert runs["run"].tolist() == [0, 1] and runs["runway"].tolist() == ["dry", "wet"]
    assert runs["stop_distance_m"][0] == 1293.5 and np.isnan(runs["stop_distance_m"][1])


@pytest.mark.parametrize("folder, frame, message", [
    (3, False, "folder: expected a str or an os.PathLike (pathlib.Path), got int 3"),
    (None, False, "folder: expected a str or an os.PathLike (pathlib.Path), got None"),
    (b"out", False, "folder: expected a str or an os.PathLike (pathlib.Path), got bytes b'out'"),
    (".", "yes", "frame: expected True or False, got str 'yes'"),
    (".", None, "frame: expected True or False, got None"),
])
def test_read_runs_names_an_argument_of_the_wrong_type(folder, frame, message):
    with pytest.raises(TypeError) as raised:
        isbs.read_runs(folder, frame=frame)
    assert str(raised.value) == message


def test_read_runs_refuses_a_nul_in_the_folder():
    with pytest.raises(ValueError, match=r"^folder: a NUL character in 'out\\x00'$"):
        isbs.read_runs("out\0")
