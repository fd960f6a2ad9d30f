#!/usr/bin/env python3
"""fault_trees.xml checked on its own structure and against summary.json.

Usage: fault_trees_match_summary.py OUT_DIR

Needs no schema (the validation against the Open-PSA schema is
fault_trees_schema.py). Checks OUT_DIR/fault_trees.xml for:
- well-formed XML with an <opsa-mef> root;
- every gate and basic event defined exactly once, and every <gate> and
  <basic-event> a formula references defined;
- per fault tree, one top gate (named <tree>_top, referenced by no gate), every
  gate of the tree reachable from it, and no gate reaching itself;
- every basic event with one probability, a finite <float> in [0, 1];
- each tree's top event by the rare-event sum (OR = sum, AND = product) equal to
  the configuration's failure risk in OUT_DIR/summary.json: the estimate tree
  against `failure_overrun.probability`, the upper tree against
  `failure_overrun.ci_high`. The rare-event sum multiplies the faults' own
  probabilities where the estimate uses P(exactly these faults), so the two agree
  to a relative Σ p_i (the campaign's total fault probability); docs/statistics.md,
  "Cut sets and fault trees".
Also that cutsets.csv lists the same cut sets as summary.json, and that report.html
has the cut-set section. Prints every failure and exits 1 if there is any.
"""
import csv
import json
import math
import sys
import xml.etree.ElementTree as ET

FORMULA_TAGS = {"or", "and", "gate", "basic-event"}


def formula(gate):
    """The one formula element of a <define-gate> (its label and attributes aside)."""
    children = [child for child in gate if child.tag not in ("label", "attributes")]
    return children[0] if len(children) == 1 else None


def references(node, tag):
    """The names of every <tag name=…> inside a formula."""
    return [element.get("name") for element in node.iter(tag)]


def check_structure(root, failures):
    """The structural checks; returns (gates, basic-event probabilities, tops by tree)."""
    if root.tag != "opsa-mef":
        failures.append(f"root element is <{root.tag}>, not <opsa-mef>")
    gates, basic, tops = {}, {}, {}
    for element in root.iter("define-gate"):
        name = element.get("name")
        if not name:
            failures.append("a <define-gate> without a name")
        elif name in gates:
            failures.append(f"gate {name} defined more than once")
        else:
            gates[name] = element
    for element in root.iter("define-basic-event"):
        name = element.get("name")
        if not name:
            failures.append("a <define-basic-event> without a name")
            continue
        if name in basic:
            failures.append(f"basic event {name} defined more than once")
        floats = element.findall("float")
        if len(floats) != 1:
            failures.append(f"basic event {name} has {len(floats)} <float> probabilities, not one")
            basic.setdefault(name, math.nan)
            continue
        try:
            p = float(floats[0].get("value"))
        except (TypeError, ValueError):
            p = math.nan
        if not (0.0 <= p <= 1.0):  # also NaN
            failures.append(f"basic event {name} has probability {floats[0].get('value')}, not in [0, 1]")
        basic.setdefault(name, p)

    for name, gate in gates.items():
        f = formula(gate)
        if f is None or f.tag not in FORMULA_TAGS:
            failures.append(f"gate {name} does not hold exactly one formula (or, and, gate, basic-event)")
            continue
        for ref in references(f, "gate"):
            if ref not in gates:
                failures.append(f"gate {name} references gate {ref}, which is not defined")
        for ref in references(f, "basic-event"):
            if ref not in basic:
                failures.append(f"gate {name} references basic event {ref}, which is not defined")

    referenced = set()
    for gate in gates.values():
        f = formula(gate)
        if f is not None:
            referenced.update(references(f, "gate"))
    for tree in root.findall("define-fault-tree"):
        name = tree.get("name")
        own = [g.get("name") for g in tree.findall("define-gate")]
        candidates = [g for g in own if g not in referenced]
        if candidates != [f"{name}_top"]:
            failures.append(f"tree {name}: top gates {candidates}, want exactly [{name}_top]")
            continue
        tops[name] = candidates[0]
        reached = {candidates[0]} | reached_from(children(candidates[0], gates), gates)
        for gate in own:
            if gate not in reached:
                failures.append(f"tree {name}: gate {gate} is not reachable from {name}_top")
    for gate in gates:
        if gate in reached_from(children(gate, gates), gates):
            failures.append(f"gate {gate} reaches itself")
    return gates, basic, tops


def children(gate, gates):
    """The gates a gate's formula references."""
    f = formula(gates[gate])
    return references(f, "gate") if f is not None else []


def reached_from(start, gates):
    """Every defined gate reachable from the gates in `start` (themselves included)."""
    reached, stack = set(), list(start)
    while stack:
        gate = stack.pop()
        if gate in reached or gate not in gates:
            continue
        reached.add(gate)
        stack.extend(children(gate, gates))
    return reached


def rare_event_sum(node, gates, basic):
    if node.tag == "basic-event":
        return basic[node.get("name")]
    if node.tag == "gate":
        return rare_event_sum(formula(gates[node.get("name")]), gates, basic)
    if node.tag == "or":
        return sum(rare_event_sum(child, gates, basic) for child in node)
    if node.tag == "and":
        product = 1.0
        for child in node:
            product *= rare_event_sum(child, gates, basic)
        return product
    raise ValueError(f"unexpected formula {node.tag}")


def main(out):
    failures = []
    try:
        root = ET.parse(f"{out}/fault_trees.xml").getroot()
    except ET.ParseError as error:
        print(f"FAIL: fault_trees.xml is not well-formed XML: {error}")
        return 1
    gates, basic, tops = check_structure(root, failures)

    summary = json.load(open(f"{out}/summary.json"))
    configurations = summary["configurations"]
    model_data = root.find("model-data")
    fault_total = sum(basic.get(e.get("name"), 0.0) for e in model_data.iter("define-basic-event")) if model_data is not None else 0.0
    trees = root.findall("define-fault-tree")
    if len(trees) != 2 * len(configurations):
        failures.append(f"{len(trees)} trees for {len(configurations)} configurations (want two each)")
    if not failures:  # the sums need a sound structure
        for tree in trees:
            attributes = {a.get("name"): a.get("value") for a in tree.iter("attribute")}
            config = attributes.get("configuration")
            if config not in configurations:
                failures.append(f"tree {tree.get('name')}: configuration {config} is not in summary.json")
                continue
            upper = tree.get("name").endswith("_upper")
            computed = rare_event_sum(formula(gates[tops[tree.get("name")]]), gates, basic)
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
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
