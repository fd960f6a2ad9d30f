"""isbs from Python: landings of the integrated self-powered brake system, many at a time.

    import isbs
    isbs.simulate()["stop_distance_m"]                  # one landing, as `isbs simulate --json`
    isbs.simulate_many(["aircraft.mass"], [[5200.0], [6000.0]])   # N landings in parallel
    isbs.run_campaign("campaigns/smoke.toml")           # `isbs run`, returns summary.json
    isbs.read_runs("out/smoke")                         # runs.csv as a numpy structured array

The catalogues: isbs.parameters(), isbs.faults(), isbs.configurations(),
isbs.runways(), isbs.outputs(). Bad input raises ValueError with the message the
command line prints. `import isbs.openturns` for OpenTURNS functions (python/README.md).
"""

from ._isbs import (
    __version__,
    configurations,
    faults,
    git_commit,
    outputs,
    parameters,
    run_campaign,
    runways,
    simulate,
    simulate_many,
)
from .runs import read_runs

__all__ = [
    "configurations",
    "faults",
    "git_commit",
    "outputs",
    "parameters",
    "read_runs",
    "run_campaign",
    "runways",
    "simulate",
    "simulate_many",
]
