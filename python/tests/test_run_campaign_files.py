"""isbs.run_campaign goes through the same entry point as `isbs run`
(reports/campaign_run.h): on the same campaign it writes the same files, byte for byte
outside provenance, subset campaigns included (tests/test_front_doors.cpp holds
`isbs merge` and `isbs report` to the same)."""

import os
import re

import pytest

import isbs

RUN_FILES = ["runs.csv", "records.bin", "junit.xml", "cutsets.csv", "fault_trees.xml", "summary.json", "report.html"]
SUBSET_FILES = ["junit.xml", "summary.json", "report.html"]


def without_provenance(name, data):
    """The file's bytes outside provenance: summary.json without its "provenance"
    object, report.html up to its provenance section."""
    if name == "summary.json":
        return re.sub(rb'"provenance": \{[^}]*\}', b"", data)
    if name == "report.html":
        return data[: data.find(b"id=provenance")]
    return data


@pytest.mark.parametrize("campaign, files", [
    ("determinism.toml", RUN_FILES),
    ("stratified.toml", RUN_FILES),
    ("subset.toml", SUBSET_FILES),
])
def test_run_campaign_writes_the_files_isbs_run_writes(campaign, files, source_dir, cli, tmp_path):
    path = os.path.join(source_dir, "tests", "campaigns", campaign)
    summary = isbs.run_campaign(path, out=str(tmp_path / "python"), threads=2)
    done = cli("run", path, "--out", tmp_path / "cli", "--threads", 1,
               expect=0 if all(c["holds"] for c in summary["criteria"]) else 1)
    assert "report:" in done.stdout
    assert sorted(os.listdir(tmp_path / "python")) == sorted(os.listdir(tmp_path / "cli")) == sorted(files)
    for name in files:
        python = (tmp_path / "python" / name).read_bytes()
        command_line = (tmp_path / "cli" / name).read_bytes()
        assert without_provenance(name, python) == without_provenance(name, command_line), name


def test_a_subset_campaign_takes_no_resume(source_dir, tmp_path):
    path = os.path.join(source_dir, "tests", "campaigns", "subset.toml")
    with pytest.raises(ValueError, match="--resume: not for mode = \"subset\""):
        isbs.run_campaign(path, out=str(tmp_path / "out"), resume=True)
    assert not (tmp_path / "out").exists()
