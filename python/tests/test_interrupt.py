"""Ctrl-C stops a long simulate_many or run_campaign (KeyboardInterrupt) and hands
SIGINT back to Python; an interrupted campaign resumes to its end."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import isbs

LONG_SIMULATE_MANY = """
    import signal, sys, time, numpy as np, isbs
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal, even when started in the background
    print("started", flush=True)
    try:
        isbs.simulate_many(["run.v0"], np.full((1_000_000, 1), 80.0), threads=2)
    except KeyboardInterrupt as error:
        print("interrupted:", error, flush=True)
    try:
        time.sleep(30)
    except KeyboardInterrupt:
        print("python's handler is back", flush=True)
"""


def interrupt(code, count):
    """Runs `code` in a new interpreter and returns the lines it prints; half a second
    after each of its first `count` lines it is sent SIGINT. Killed after 120 s."""
    process = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)], stdout=subprocess.PIPE, text=True)
    watchdog = threading.Timer(120, process.kill)  # one that ignores SIGINT fails the test, not the run
    watchdog.start()
    lines = []
    try:
        for line in process.stdout:
            lines.append(line.strip())
            if len(lines) <= count:
                time.sleep(0.5)
                process.send_signal(signal.SIGINT)
        assert process.wait() == 0, lines
    finally:
        watchdog.cancel()
    return lines


def test_ctrl_c_stops_simulate_many_and_python_gets_it_back():
    lines = interrupt(LONG_SIMULATE_MANY, 2)
    assert lines == ["started", "interrupted: simulate_many interrupted", "python's handler is back"]


CAMPAIGN = """
[campaign]
name = "long"
runs = {runs}
seed = 3
runway_length_m = 2000

[set]
"run.t_max" = 2    # landings of 400 ticks: a campaign of many, quickly

[inputs]
"run.v0" = {{ uniform = {{ min = 70, max = 80 }} }}
"""


def test_an_interrupted_campaign_keeps_its_checkpoint_and_resumes(tmp_path):
    runs = 40_000
    (tmp_path / "long.toml").write_text(CAMPAIGN.format(runs=runs))
    out = tmp_path / "out"
    code = f"""
        import signal, isbs
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print("started", flush=True)
        try:
            isbs.run_campaign({str(tmp_path / "long.toml")!r}, out={str(out)!r}, threads=2)
            print("finished before the interrupt", flush=True)
        except KeyboardInterrupt as error:
            print("interrupted:", error, flush=True)
    """
    lines = interrupt(code, 1)
    assert lines[1].startswith("interrupted: interrupted; the finished runs are kept in ")
    assert sorted(os.listdir(out)) == ["checkpoint.bin"]
    summary = isbs.run_campaign(str(tmp_path / "long.toml"), out=str(out), resume=True)
    assert summary["campaign"]["runs_done"] == runs
    assert os.path.exists(out / "records.bin") and not os.path.exists(out / "checkpoint.bin")


def test_resume_without_a_checkpoint_starts_afresh_and_warns(tmp_path):
    (tmp_path / "short.toml").write_text(CAMPAIGN.format(runs=20))
    out = tmp_path / "never-run"
    with pytest.warns(UserWarning, match="no checkpoint in .*never-run: started the campaign afresh"):
        summary = isbs.run_campaign(str(tmp_path / "short.toml"), out=str(out), resume=True)
    assert summary["campaign"]["runs_done"] == 20
