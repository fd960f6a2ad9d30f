"""isbs landings as OpenTURNS functions: FORM/SORM, subset sampling, Monte Carlo,
Sobol' estimators and designs of experiments drive isbs.simulate_many.

    import openturns as ot
    import isbs.openturns
    f = isbs.openturns.function(["aircraft.mass", "run.v0"], ["stop_distance_m"])
    f(ot.Sample([[5600, 80], [6000, 78]]))   # one simulate_many call for the whole sample
"""

import math
import numbers

import numpy as np
import openturns as ot

from . import _isbs
from ._arguments import wrong_type

#: The keywords of simulate_many that a function fixes for every evaluation.
_FIXED_KEYWORDS = ("scenario", "set", "config", "runway", "faults", "threads")

#: The unit each output's name ends in (stop_distance_m: m); outputs without one are '-'.
_OUTPUT_UNITS = {"_m": "m", "_s": "s", "_pa": "Pa", "_nm": "N*m", "_mps": "m/s", "_j": "J"}


def output_unit(name):
    """The unit of output `name` (isbs.outputs()), read from the end of its name."""
    if not isinstance(name, str):
        raise wrong_type("name", "a str", name)
    for suffix, unit in _OUTPUT_UNITS.items():
        if name.endswith(suffix):
            return unit
    return "-"


def _names(name, value):
    """`value`, an iterable of names (a list, a tuple, numpy's str array), as a list; a
    str or bytes alone is refused (TypeError), not read as its characters."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise wrong_type(name, "a list of str", value)
    return list(value)


def function(keys, outputs=("stop_distance_m",), *, gradient_step=1e-2, **fixed):
    """An ot.Function from the parameters `keys` to the landing `outputs`.

    keys           parameter keys (isbs.parameters()) set in the true plant only, as a
                   campaign's [inputs] and simulate_many's keys
    outputs        names from isbs.outputs()
    gradient_step  the step of the gradient's centered finite differences, relative to
                   each key's scenario value (to 1 for a key whose value is 0). The
                   landing is tick-synchronous: events such as the start of braking
                   fall on 5 ms controller ticks, so the stop distance moves in small
                   jumps (a few tenths of a metre) as an input changes; steps of 1 %
                   see the trend, OpenTURNS' default absolute 1e-5 would see the jumps
    fixed          simulate_many's keywords: scenario, set, config, runway, faults, threads

    Evaluating it on a sample is one simulate_many call (parallel, in SIMD lanes); on a
    point, a call of one row. Its input description is 'key [unit]', its output
    description 'output [unit]'. Bad keys, outputs or keywords raise ValueError here,
    an argument of the wrong type (a str for keys, a keyword simulate_many does not
    fix) TypeError naming it.
    """
    keys, outputs = _names("keys", keys), _names("outputs", outputs)
    if isinstance(gradient_step, bool) or not isinstance(gradient_step, numbers.Real):
        raise wrong_type("gradient_step", "a number", gradient_step)
    if not (math.isfinite(gradient_step) and gradient_step > 0):
        raise ValueError(f"gradient_step: a finite number above 0, got {gradient_step!r}")
    for name in fixed:
        if name not in _FIXED_KEYWORDS:
            raise TypeError(f"{name}: not a keyword of simulate_many that a function fixes ({', '.join(_FIXED_KEYWORDS)})")
    _isbs.simulate_many(keys, np.empty((0, len(keys))), outputs=outputs, **fixed)  # checks every argument
    table = _isbs.parameters(fixed.get("scenario", "paper-sim"), fixed.get("set"))

    def evaluate_sample(sample):
        return _isbs.simulate_many(keys, np.array(sample, dtype=np.float64, ndmin=2), outputs=outputs, **fixed)

    f = ot.PythonFunction(len(keys), len(outputs), func_sample=evaluate_sample)
    f.setInputDescription([f"{key} [{table[key]['unit']}]" for key in keys])
    f.setOutputDescription([f"{name} [{output_unit(name)}]" for name in outputs])
    steps = [gradient_step * (abs(table[key]["value"]) or 1.0) for key in keys]
    f.setGradient(ot.CenteredFiniteDifferenceGradient(steps, f.getEvaluation()))
    return f
