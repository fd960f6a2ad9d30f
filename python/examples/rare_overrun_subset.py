"""A rare performance overrun by subset sampling (OpenTURNS): P(stop distance > runway)
for paper-sim with normal aircraft mass and touchdown speed, no faults, each subset
step one isbs.simulate_many call through isbs.openturns.function. The PNG shows the
stop distance over (mass, speed) with the steps' intermediate thresholds as contour
lines, and the samples that reached the overrun domain.

    PYTHONPATH=build/python python3 python/examples/rare_overrun_subset.py [--out rare_overrun_subset.png] [--samples 2000]
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import openturns as ot  # noqa: E402

import isbs  # noqa: E402
import isbs.openturns  # noqa: E402

KEYS = ["aircraft.mass", "run.v0"]
MASS_KG = (5600.0, 280.0)   # mean, standard deviation
SPEED_MPS = (80.0, 2.0)
RUNWAY_M = 1650.0


def landing_distribution():
    """Aircraft mass and touchdown speed, independent normals."""
    return ot.ComposedDistribution([ot.Normal(*MASS_KG), ot.Normal(*SPEED_MPS)])


def overrun_event(runway_m=RUNWAY_M, threads=None):
    """Stop distance > runway_m, the landing's inputs drawn from landing_distribution()."""
    stop = isbs.openturns.function(KEYS, ["stop_distance_m"], threads=threads)
    return ot.ThresholdEvent(ot.CompositeRandomVector(stop, ot.RandomVector(landing_distribution())),
                             ot.Greater(), runway_m)


def estimate(runway_m=RUNWAY_M, samples=2000, seed=1, threads=None):
    """Subset sampling with `samples` landings per step (one simulate_many call each).

    Returns a dict: probability, coefficient_of_variation, thresholds (per step) and
    event_inputs (the samples in the overrun domain, an (n, 2) array).
    """
    ot.RandomGenerator.SetSeed(seed)
    algorithm = ot.SubsetSampling(overrun_event(runway_m, threads))
    algorithm.setBlockSize(samples)
    algorithm.setMaximumOuterSampling(1)
    algorithm.setKeepEventSample(True)
    algorithm.run()
    result = algorithm.getResult()
    return {"probability": result.getProbabilityEstimate(),
            "coefficient_of_variation": result.getCoefficientOfVariation(),
            "thresholds": list(algorithm.getThresholdPerStep()),
            "event_inputs": np.array(algorithm.getEventInputSample())}


def plot(found, runway_m, path, points=21, threads=None):
    """The stop distance on a grid (one simulate_many call), the steps' thresholds, the overrun samples."""
    masses = np.linspace(MASS_KG[0] - 5 * MASS_KG[1], MASS_KG[0] + 5 * MASS_KG[1], points)
    speeds = np.linspace(SPEED_MPS[0] - 5 * SPEED_MPS[1], SPEED_MPS[0] + 7 * SPEED_MPS[1], points)  # the overruns are fast
    mass, speed = np.meshgrid(masses, speeds)
    distance = isbs.simulate_many(KEYS, np.column_stack([mass.ravel(), speed.ravel()]), threads=threads)
    distance = distance[:, 0].reshape(mass.shape)
    figure, axes = plt.subplots(figsize=(7, 5), dpi=120)
    filled = axes.contourf(mass, speed, distance, levels=20, cmap="Greys")
    figure.colorbar(filled, ax=axes, label="stop distance [m]")
    steps = axes.contour(mass, speed, distance, levels=sorted(found["thresholds"]), colors="tab:blue", linewidths=0.8)
    axes.clabel(steps, fmt="%.0f m", fontsize=7)
    axes.contour(mass, speed, distance, levels=[runway_m], colors="tab:red", linewidths=1.5)
    events = found["event_inputs"]
    axes.plot(events[:, 0], events[:, 1], ".", color="tab:red", markersize=3, label="samples that overrun")
    axes.plot([MASS_KG[0]], [SPEED_MPS[0]], "k+", markersize=12, label="mean landing")
    axes.set(xlabel="aircraft mass [kg]", ylabel="touchdown speed [m/s]",
             title=f"P(stop > {runway_m:.0f} m) = {found['probability']:.2e} "
                   f"(c.o.v. {found['coefficient_of_variation']:.2f}); steps blue, runway end red")
    axes.legend(loc="lower left", fontsize=8)
    figure.savefig(path)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="rare_overrun_subset.png", help="the PNG to write")
    parser.add_argument("--runway", type=float, default=RUNWAY_M, help="runway length [m]")
    parser.add_argument("--samples", type=int, default=2000, help="landings per subset step")
    parser.add_argument("--seed", type=int, default=1, help="OpenTURNS' random seed")
    parser.add_argument("--threads", type=int, default=None, help="threads (default: every core)")
    args = parser.parse_args(argv)
    found = estimate(args.runway, args.samples, args.seed, args.threads)
    plot(found, args.runway, args.out, threads=args.threads)
    print(f"P(stop distance > {args.runway:g} m) = {found['probability']:.3e} "
          f"(c.o.v. {found['coefficient_of_variation']:.3f}) in {len(found['thresholds'])} steps "
          f"of {args.samples} landings; wrote {args.out}")
    return found


if __name__ == "__main__":
    main()
