#!/usr/bin/python3
"""The figure step's wall time on two free cores, projected from CPU times (bench/figures_bench.py
runs it): runs scripts/plot_sweep.py's main() on a finished sweep folder with each figure's CPU
time recorded in the worker that drew it, and prints one line

  critical path S s: parent P s (import, reading, report) + busiest worker W s; CPU C s

S = P + W is what the step takes when its processes never wait for a core (the parent works
before and after the workers, the workers at the same time). On a machine shared with other
work the wall time is longer, the CPU times (and so S) much less affected.

  bench/figures_critical_path.py [--script-dir DIR] [--svg] [--] OUTDIR"""

import os
import resource
import sys
import time

# plot_common._draw_and_save of the script drawn (bound by main)
_DRAW_AND_SAVE = None


def timed_draw_and_save(stem):
    """(caption, worker pid, CPU seconds) of one figure; at module level, so that the pool of
    forked workers can name it."""
    start = time.process_time()
    caption = _DRAW_AND_SAVE(stem)
    return caption, os.getpid(), time.process_time() - start


def main(argv):
    global _DRAW_AND_SAVE
    args = argv[1:]
    scripts = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts")
    if args[:1] == ["--script-dir"]:
        scripts, args = args[1], args[2:]
    sys.path.insert(0, scripts)
    import plot_common
    import plot_sweep

    drawn = []  # (worker pid, CPU seconds) of each figure
    _DRAW_AND_SAVE = plot_common._draw_and_save
    draw_figures = plot_common.draw_figures

    def draw_all(plt, folder, stems, draw_one):
        plot_common._draw_and_save = timed_draw_and_save
        try:
            results = draw_figures(plt, folder, stems, draw_one)
        finally:
            plot_common._draw_and_save = _DRAW_AND_SAVE
        drawn.extend((pid, cpu) for _, pid, cpu in results.values())
        return {stem: caption for stem, (caption, _, _) in results.items()}

    plot_common.draw_figures = draw_all
    code = plot_sweep.main(["plot_sweep.py"] + args)
    workers = {}
    for pid, cpu in drawn:
        workers[pid] = workers.get(pid, 0.0) + cpu
    parent = time.process_time()
    if os.getpid() in workers:  # one usable CPU: the figures were drawn here
        parent -= workers.pop(os.getpid())
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    busiest = max(workers.values(), default=0.0)
    print(f"critical path {parent + busiest:.2f} s: parent {parent:.2f} s + busiest worker "
          f"{busiest:.2f} s; CPU {time.process_time() + children.ru_utime + children.ru_stime:.2f} s")
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv))
