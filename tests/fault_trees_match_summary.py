#!/usr/bin/env python3
"""fault_trees.xml against summary.json (STATISTICS.md "Cut sets").

Usage: fault_trees_match_summary.py OUT_DIR SCHEMA

Validates OUT_DIR/fault_trees.xml with xmllint against the Open-PSA schema, then
evaluates every tree's top event by the rare-event sum (OR = sum, AND = product of
basic-event probabilities) and checks it against the configuration's failure risk in
OUT_DIR/summary.json: the estimate tree against `failure_overrun.probability`, the
upper tree against `failure_overrun.ci_high`. The rare-event sum multiplies the
faults' own probabilities where the estimate uses P(exactly these faults), so the two
agree to a relative Σ p_i (the campaign's total fault probability). Also checks that
cutsets.csv lists the same cut sets, and that report.html has the section.
"""
import csv
import json
import subprocess
import sys
import xml.etree.ElementTree as ET

out, schema = sys.argv[1], sys.argv[2]
subprocess.run(["xmllint", "--noout", "--relaxng", schema, f"{out}/fault_trees.xml"], check=True)
summary = json.load(open(f"{out}/summary.json"))
root = ET.parse(f"{out}/fault_trees.xml").getroot()

basic = {e.get("name"): float(e.find("float").get("value")) for e in root.iter("define-basic-event")}
gates = {g.get("name"): g for g in root.iter("define-gate")}
fault_total = sum(float(f.find("float").get("value")) for f in root.find("model-data"))


def value(node):
    if node.tag == "basic-event":
        return basic[node.get("name")]
    if node.tag == "gate":
        return value(formula(gates[node.get("name")]))
    if node.tag == "or":
        return sum(value(child) for child in node)
    if node.tag == "and":
        product = 1.0
        for child in node:
            product *= value(child)
        return product
    raise ValueError(f"unexpected formula {node.tag}")


def formula(gate):
    return [child for child in gate if child.tag not in ("label", "attributes")][0]


failures = []
trees = root.findall("define-fault-tree")
configurations = summary["configurations"]
if len(trees) != 2 * len(configurations):
    failures.append(f"{len(trees)} trees for {len(configurations)} configurations (want two each)")
for tree in trees:
    attributes = {a.get("name"): a.get("value") for a in tree.iter("attribute")}
    config = attributes["configuration"]
    upper = tree.get("name").endswith("_upper")
    top = [g for g in tree.findall("define-gate") if g.get("name").endswith("_top")]
    computed = value(formula(top[0]))
    risk = configurations[config]["failure_overrun"]
    expected = risk["ci_high"] if upper else risk["probability"]
    tolerance = fault_total * expected + 1e-15
    print(f"{tree.get('name')}: top event {computed:.6g}, summary {expected:.6g}")
    if abs(computed - expected) > tolerance:
        failures.append(f"{tree.get('name')}: top event {computed} != summary {expected} (tolerance {tolerance})")

with open(f"{out}/cutsets.csv") as f:
    rows = list(csv.DictReader(f))
for config, stats in configurations.items():
    listed = [r["combination"] for r in rows if r["configuration"] == config]
    summarised = [c["combination"] for c in stats["cut_sets"]]
    if listed != summarised:
        failures.append(f"{config}: cutsets.csv {listed} != summary.json {summarised}")
if "Cut sets of the failure condition" not in open(f"{out}/report.html").read():
    failures.append("report.html has no cut-set section")
if not any(stats["cut_sets"] for stats in configurations.values()):
    failures.append("no configuration has a cut set: the test proves nothing")

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
