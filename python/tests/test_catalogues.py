"""isbs.parameters, faults, configurations and runways hold what `isbs params`,
`isbs faults` and `isbs configs` print."""

import re

import isbs


def test_parameters_equal_isbs_params(cli):
    rows = [line.split(" | ") for line in cli("params", "--markdown", "--set", "run.v0=70").stdout.splitlines()[2:]]
    table = isbs.parameters(set={"run.v0": 70})
    assert list(table) == [row[0].strip("|` ") for row in rows]
    for key, unit, value, allowed, doc in rows:
        entry = table[key.strip("|` ")]
        low, high = allowed.strip("[]").split(", ")
        assert (entry["unit"], entry["value"], entry["min"], entry["max"], entry["doc"]) == (
            unit, float(value), float(low), float(high), doc.rstrip(" |"))
    assert table["run.v0"]["value"] == 70 and table["run.v0"]["default"] == 80


def test_faults_equal_isbs_faults(cli):
    text, runway_text = cli("faults").stdout.split("\nRunway conditions")
    listed = {}
    for line in text.splitlines()[1:]:
        if fault := re.fullmatch(r"  (\S+)(  \(latent.*\))?", line):
            current = listed[fault[1]] = {"latent": bool(fault[2]), "severities": {}, "modes": []}
        elif severity := re.fullmatch(r"      (\S+) = (\S+)  \[(\S+), (\S+)\].*", line):
            current["severities"][severity[1]] = tuple(float(severity[i]) for i in (2, 3, 4))
        elif mode := re.fullmatch(r"      mode=(\w+).*", line):
            current["modes"].append(mode[1])
    catalogue = isbs.faults()
    assert list(catalogue) == list(listed)
    for fault_id, fault in catalogue.items():
        assert fault["latent"] == listed[fault_id]["latent"]
        assert list(fault["modes"]) == listed[fault_id]["modes"]
        assert {k: (s["default"], s["min"], s["max"]) for k, s in fault["severities"].items()} == listed[fault_id]["severities"]
    assert catalogue["backup-motor-fail"]["component_of"] == "isbs+backup-motor"
    assert catalogue["pump-shaft-shear"]["component_of"] is None

    runways = {m[1]: tuple(map(float, m.group(2, 3, 4, 5)))
               for m in re.finditer(r"  (\w+)  B=(\S+) C=(\S+) D=(\S+) E=(\S+)", runway_text)}
    assert {name: (r["B"], r["C"], r["D"], r["E"]) for name, r in isbs.runways().items()} == runways


def test_configurations_equal_isbs_configs(cli):
    listed = re.findall(r"^  (\S+)  \(paper (.+)\)$", cli("configs").stdout, re.MULTILINE)
    assert [(id, c["figure"]) for id, c in isbs.configurations().items()] == listed
    assert isbs.configurations()["isbs+central"]["parameter_prefix"] == "central."

