"""Stop distance of paper-sim over a grid of aircraft mass and touchdown speed — one
isbs.simulate_many call for the whole grid — as a filled contour plot (PNG).

    PYTHONPATH=build/python python3 python/examples/stop_distance_grid.py [--out stop_distance_grid.png] [--points 25]

Mass and speed are set in the true plant only, as a campaign's [inputs]: the
anti-skid controller keeps paper-sim's nominal model, as it would in service.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import isbs  # noqa: E402


def stop_distance_grid(masses, speeds, threads=None):
    """Stop distance [m] at every (speed, mass): an array of shape (len(speeds), len(masses))."""
    mass, speed = np.meshgrid(masses, speeds)
    values = np.column_stack([mass.ravel(), speed.ravel()])
    distances = isbs.simulate_many(["aircraft.mass", "run.v0"], values, threads=threads)
    return distances[:, 0].reshape(mass.shape)


def plot(masses, speeds, distances, path):
    """A filled contour plot of the grid, with labelled contour lines, written to `path`."""
    figure, axes = plt.subplots(figsize=(7, 5), dpi=120)
    filled = axes.contourf(masses, speeds, distances, levels=20, cmap="viridis")
    lines = axes.contour(masses, speeds, distances, levels=8, colors="white", linewidths=0.7)
    axes.clabel(lines, fmt="%.0f m", fontsize=8)
    figure.colorbar(filled, ax=axes, label="stop distance from touchdown [m]")
    axes.plot([5600], [80], "r+", markersize=12, label="paper-sim")
    axes.set(xlabel="aircraft mass on the braked wheel [kg]", ylabel="touchdown speed [m/s]",
             title="isbs: stop distance, paper-sim, dry runway")
    axes.legend(loc="upper left")
    figure.savefig(path)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="stop_distance_grid.png", help="the PNG to write")
    parser.add_argument("--points", type=int, default=25, help="grid points per axis")
    parser.add_argument("--threads", type=int, default=None, help="threads (default: every core)")
    args = parser.parse_args(argv)
    masses = np.linspace(4400, 6800, args.points)
    speeds = np.linspace(60, 90, args.points)
    distances = stop_distance_grid(masses, speeds, args.threads)
    plot(masses, speeds, distances, args.out)
    print(f"{distances.size} landings: stop distance {distances.min():.1f} … {distances.max():.1f} m; wrote {args.out}")
    return masses, speeds, distances


if __name__ == "__main__":
    main()
