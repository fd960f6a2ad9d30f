"""isbs.simulate_many against `isbs bench` on the same landings and threads.

    PYTHONPATH=build/python /usr/bin/python3 bench/simulate_many_vs_bench.py \\
        [--isbs build/cli/isbs] [--runs 10000] [--threads 2] [--repeats 3]

`isbs bench --runs N` times N landings of paper-sim; simulate_many times the same N
landings (aircraft.mass set to paper-sim's value in every row) on the same threads,
in the widest SIMD lanes, and writes their stop distances into one array. The two
are timed back to back, alternately, `--repeats` times (the machines are noisy), and
each pair's ratio printed: landings per second of wall time (what `isbs bench`
reports), and landings per CPU-second (user + system time of all threads), which
other jobs on a shared machine disturb far less. bench/README.md holds the numbers.
"""

import argparse
import json
import resource
import statistics
import subprocess
import time

import numpy as np

import isbs


def cpu_seconds(who):
    usage = resource.getrusage(who)
    return usage.ru_utime + usage.ru_stime


def bench_landings_per_second(executable, runs, threads):
    """(per wall second as `isbs bench` reports it, per CPU-second of the whole process)."""
    cpu = cpu_seconds(resource.RUSAGE_CHILDREN)
    done = subprocess.run([executable, "bench", "--runs", str(runs), "--threads", str(threads), "--json"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout)["landings_per_second"], runs / (cpu_seconds(resource.RUSAGE_CHILDREN) - cpu)


def simulate_many_landings_per_second(runs, threads):
    """(per wall second, per CPU-second) of one simulate_many call."""
    mass = isbs.parameters()["aircraft.mass"]["value"]
    values = np.full((runs, 1), mass)
    cpu, start = cpu_seconds(resource.RUSAGE_SELF), time.perf_counter()
    distances = isbs.simulate_many(["aircraft.mass"], values, threads=threads)
    seconds, cpu = time.perf_counter() - start, cpu_seconds(resource.RUSAGE_SELF) - cpu
    assert (distances == isbs.simulate()["stop_distance_m"]).all()
    return runs / seconds, runs / cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--isbs", default="build/cli/isbs", help="the isbs executable")
    parser.add_argument("--runs", type=int, default=10000, help="landings per timing")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3, help="pairs of timings")
    args = parser.parse_args()
    ratios = {"wall": [], "cpu": []}
    for repeat in range(args.repeats):
        bench = bench_landings_per_second(args.isbs, args.runs, args.threads)
        many = simulate_many_landings_per_second(args.runs, args.threads)
        for k, kind in enumerate(ratios):
            ratios[kind].append(many[k] / bench[k])
        print(f"pair {repeat + 1}: isbs bench {bench[0]:.0f} landings/s ({bench[1]:.0f} per CPU-s), "
              f"simulate_many {many[0]:.0f} landings/s ({many[1]:.0f} per CPU-s), "
              f"ratio {many[0] / bench[0]:.3f} ({many[1] / bench[1]:.3f} per CPU-s)", flush=True)
    for kind, values in ratios.items():
        print(f"{args.runs} landings on {args.threads} thread(s), per {kind} second: simulate_many / isbs bench "
              f"median {statistics.median(values):.3f} (min {min(values):.3f}, max {max(values):.3f})")


if __name__ == "__main__":
    main()
