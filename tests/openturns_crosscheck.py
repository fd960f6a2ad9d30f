"""isbs' Sobol' indices and subset simulation against OpenTURNS 1.20 (python3-openturns).

Reads the JSON of the uq_crosscheck helper (argv[1]) and checks
- the same Ishigami pick-freeze sample through ot.MartinezSensitivityAlgorithm (first
  order) and ot.JansenSensitivityAlgorithm (total) gives isbs' indices to 1e-12;
- ot.SaltelliSensitivityAlgorithm, a different estimator on the same sample, agrees
  with them within 0.05 (its sampling error at N = 2000 is about 0.02);
- ot.SubsetSampling on the same limit state (N = 1000 per level, p0 = 0.1) agrees with
  isbs' estimate within 3 combined standard deviations, √((δ P)² + (δ_ot P_ot)²).
Exit 0 when all hold, 1 otherwise (each failure printed).
"""
import json
import math
import sys

import openturns as ot

data = json.load(open(sys.argv[1]))
n = data["base_rows"]
inputs = ot.Sample([data["inputs"][3 * e:3 * e + 3] for e in range(5 * n)])
outputs = ot.Sample([[y] for y in data["outputs"]])
failures = []


def compare(name, ours, theirs, tolerance):
    for i, (a, b) in enumerate(zip(ours, theirs)):
        print(f"{name} {i + 1}: isbs {a:.15f}  OpenTURNS {b:.15f}  |diff| {abs(a - b):.2e}")
        if not abs(a - b) <= tolerance:
            failures.append(f"{name} {i + 1}: {a} vs {b} (tolerance {tolerance})")


martinez = ot.MartinezSensitivityAlgorithm(inputs, outputs, n)
jansen = ot.JansenSensitivityAlgorithm(inputs, outputs, n)
saltelli = ot.SaltelliSensitivityAlgorithm(inputs, outputs, n)
compare("first order vs Martinez", data["first"], martinez.getFirstOrderIndices(), 1e-12)
compare("total vs Jansen", data["total"], jansen.getTotalOrderIndices(), 1e-12)
compare("first order vs Saltelli", data["first"], saltelli.getFirstOrderIndices(), 0.05)
compare("total vs Saltelli", data["total"], saltelli.getTotalOrderIndices(), 0.05)

subset = data["subset"]
d = subset["dimensions"]
names = [f"u{j}" for j in range(d)]
g = ot.SymbolicFunction(names, ["(" + "+".join(names) + f")/sqrt({d})"])
event = ot.ThresholdEvent(ot.CompositeRandomVector(g, ot.RandomVector(ot.Normal(d))), ot.GreaterOrEqual(),
                          subset["threshold"])
ot.RandomGenerator.SetSeed(1)
algorithm = ot.SubsetSampling(event)
algorithm.setMaximumOuterSampling(subset["samples_per_level"])
algorithm.setBlockSize(1)
algorithm.setConditionalProbability(0.1)
algorithm.run()
result = algorithm.getResult()
p_ot, cov_ot = result.getProbabilityEstimate(), result.getCoefficientOfVariation()
p, cov = subset["probability"], subset["cov"]
sd = math.hypot(p * cov, p_ot * cov_ot)
print(f"subset: isbs {p:.3e} (CoV {cov:.3f}, {subset['evaluations']} calls), "
      f"OpenTURNS {p_ot:.3e} (CoV {cov_ot:.3f}, {result.getOuterSampling() * result.getBlockSize()} calls)")
if not abs(p - p_ot) <= 3.0 * sd:
    failures.append(f"subset: {p} vs {p_ot}, more than 3 sd ({sd}) apart")

for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures else 0)
