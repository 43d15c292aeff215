#!/usr/bin/env python3
"""Benchmark of the figure step of the main job (README "Quick start": exotendon sweep --out
results-default): times the README's main command with its figures, the same with --no-plots,
and the plotting script alone (scripts/plot_sweep.py on the finished folder), each REPEAT times,
and prints the median and the fastest wall time and the CPU time of the children; then the
figure step's critical path (bench/figures_critical_path.py: the parent's CPU time plus the busier
worker's, what the wall time is on two free cores), median of REPEAT runs.

  bench/figures_bench.py [--build BUILD] [--repeat N] [--script PATH] [--svg]

--script times another plot_sweep.py (an older checkout's, say) on the same folder; --svg times
the figures with their SVGs (the program's and the script's --svg; the default is PNG only). A benchmark,
not a test: the times depend on the machine and on what else it runs (the target is 2 s on two
cores for the figure step)."""

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def timed(command):
    """(wall seconds, CPU seconds of the children) of one run of `command`; exits if it fails."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}): {done.stderr.decode()[-500:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def report(name, runs):
    walls = [w for w, _ in runs]
    cpus = [c for _, c in runs]
    print(f"{name:<34} wall median {statistics.median(walls):6.2f} s, fastest {min(walls):6.2f} s;"
          f" CPU median {statistics.median(cpus):6.2f} s  ({len(runs)} runs)")


def critical_path(python, script, svg, out):
    """Seconds of the figure step's critical path (bench/figures_critical_path.py) on `out`."""
    done = subprocess.run([python, os.path.join(HERE, "figures_critical_path.py"), "--script-dir",
                           os.path.dirname(os.path.abspath(script)), *svg, "--", out],
                          capture_output=True, text=True, check=False)
    if done.returncode != 0 or not done.stdout.startswith("critical path "):
        sys.exit(f"figures_critical_path.py failed ({done.returncode}): {done.stderr[-500:]}")
    return float(done.stdout.split()[2])


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--script", default=os.path.join(ROOT, "scripts", "plot_sweep.py"))
    parser.add_argument("--svg", action="store_true", help="the figures as SVG too")
    args = parser.parse_args(argv[1:])
    svg = ["--svg"] if args.svg else []
    exotendon = os.path.join(args.build, "exotendon")
    python = os.environ.get("EXOTENDON_PYTHON") or "/usr/bin/python3"
    print(f"figures benchmark{' with SVG' if args.svg else ''}: {exotendon}, {python}, "
          f"{os.cpu_count()} CPUs, load "
          + " ".join(f"{x:.2f}" for x in os.getloadavg()))
    with tempfile.TemporaryDirectory(prefix="exotendon-figures-bench-") as work:
        out = os.path.join(work, "results-default")
        steps = {"sweep with figures (main job)": [], "sweep --no-plots": [],
                 "figure step (plot script alone)": []}
        for _ in range(args.repeat):
            shutil.rmtree(out, ignore_errors=True)
            steps["sweep with figures (main job)"].append(timed([exotendon, "sweep", *svg, "--out", out]))
            shutil.rmtree(out, ignore_errors=True)
            steps["sweep --no-plots"].append(timed([exotendon, "sweep", "--no-plots", "--out", out]))
            steps["figure step (plot script alone)"].append(
                timed([python, args.script, *svg, "--", out]))
        for name, runs in steps.items():
            report(name, runs)
        paths = [critical_path(python, args.script, svg, out) for _ in range(args.repeat)]
        print(f"{'figure step, critical path':<34} median {statistics.median(paths):6.2f} s, "
              f"fastest {min(paths):6.2f} s  (parent's CPU + the busier worker's: the wall time "
              f"on two free cores)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
