#!/usr/bin/python3
"""Figures and an HTML report of one `exotendon batch` (or `exotendon merge`) output folder.

Usage:  /usr/bin/python3 scripts/plot_population.py [--quiet-missing-deps] [--svg] [--] OUTDIR

Reads OUTDIR/population.csv and OUTDIR/population_curves.csv and writes
  OUTDIR/figures/<stem>.png (<stem>.svg too with --svg) for the stems
      population_sweet_spot   the sweet spot (% K_SEE, A; N·m/rad, B) and its cost saving (C)
                              of every trial, with the mean ± SD and the median across trials
      population_curves       total metabolic cost relative to no exo versus K_EXO of every
                              trial (thin) and the population mean ± SD (thick, shaded)
The figures are drawn into a temporary folder beside figures/ and swapped in only when all are
complete, with OUTDIR/report.html (scripts/report_page.py: the population's sweet spot first).
Every plotted artist carries an SVG id (gid): trial_* one trial's points or curve,
mean_* the population mean, sd_* its band or error bar, median_* the median marker.

Reruns give byte-identical files (the plotting set-up of plot_sweep.py: fixed svg.hashsalt, no
dates, no software stamps).

Exit codes: 0 ok; 2 bad usage, or OUTDIR is not a batch output; 3 matplotlib/numpy cannot be
imported by this interpreter; 1 other failures.
"""

import math
import os
import sys

import plot_common
import report_page

# matplotlib, pyplot and numpy, bound by plot_common.starter() once imported
matplotlib = plt = np = None
PROG = "exotendon batch (figures)"
FIGURE_STEMS = ("population_sweet_spot", "population_curves")


class NotABatch(Exception):
    """The folder lacks a file or a column a batch output has (exit code 2)."""


def read_rows(path):
    if not os.path.exists(path):
        raise NotABatch(f"{path} is missing: not the output folder of exotendon batch")
    return plot_common.read_rows(path, NotABatch)


def number(cell):
    return float(cell) if cell.strip() else math.nan


class Population:
    def __init__(self, outdir):
        header, rows = read_rows(os.path.join(outdir, "population.csv"))
        for need in ("id", "sweet_spot_percent_k_see", "sweet_spot_k_rot_Nm_per_rad",
                     "saving_percent"):
            if need not in header:
                raise NotABatch(f"population.csv has no column {need}")
        col = {name: i for i, name in enumerate(header)}
        self.trials = [r for r in rows if r and not r[0].startswith("(")]
        self.ids = [r[col["id"]] for r in self.trials]
        self.values = {name: [number(r[i]) for r in self.trials] for name, i in col.items()
                       if name not in ("id",)}
        cheader, crows = read_rows(os.path.join(outdir, "population_curves.csv"))
        if cheader[:3] != ["k_frac", "mean_w_total_rel", "sd_w_total_rel"]:
            raise NotABatch("population_curves.csv does not start with k_frac, mean_w_total_rel, "
                            "sd_w_total_rel")
        self.k = [number(r[0]) for r in crows if r]
        self.mean = [number(r[1]) for r in crows if r]
        self.sd = [number(r[2]) for r in crows if r]
        self.curves = {cheader[j]: [number(r[j]) for r in crows if r]
                       for j in range(3, len(cheader))}




def stats(x):
    x = [v for v in x if not math.isnan(v)]
    if not x:
        return math.nan, math.nan, math.nan
    mean = sum(x) / len(x)
    sd = math.sqrt(sum((v - mean) ** 2 for v in x) / (len(x) - 1)) if len(x) > 1 else 0.0
    s = sorted(x)
    mid = len(s) // 2
    median = s[mid] if len(s) % 2 else 0.5 * (s[mid - 1] + s[mid])
    return mean, sd, median


def strip(ax, pop, name, ylabel, title, colour):
    y = pop.values[name]
    x = list(range(len(y)))
    for i, (xi, yi) in enumerate(zip(x, y)):
        ax.plot([xi], [yi], "o", color=colour, markersize=4, gid=f"trial_{name}_{i}")
    mean, sd, median = stats(y)
    if not math.isnan(mean):
        n = len(y)
        ax.axhline(mean, color="black", linewidth=1.2, gid=f"mean_{name}",
                   label=f"mean {mean:.3g}")
        ax.axhspan(mean - sd, mean + sd, color="black", alpha=0.08, linewidth=0,
                   gid=f"sd_{name}", label=f"± SD {sd:.2g}")
        ax.plot([n - 0.5 + 0.6], [median], "D", color="tab:red", markersize=5, clip_on=False,
                gid=f"median_{name}", label=f"median {median:.3g}")
    ax.set_xticks(x)
    ax.set_xticklabels(pop.ids, rotation=60, ha="right", fontsize=7)
    ax.set_xlim(-0.6, len(y) + 0.4)
    ax.set_ylabel(ylabel)
    ax.set_title(title, loc="left")
    ax.legend(loc="best")


def fig_sweet_spot(pop):
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.8), constrained_layout=True)
    strip(axes[0], pop, "sweet_spot_percent_k_see", "sweet spot [% K_SEE]",
          "A  Sweet spot (K_EXO / K_SEE)", "tab:blue")
    strip(axes[1], pop, "sweet_spot_k_rot_Nm_per_rad", "sweet spot [N·m/rad]",
          "B  Sweet spot (rotational)", "tab:purple")
    strip(axes[2], pop, "saving_percent", "saving [% of no exo]",
          "C  Metabolic cost saving at the sweet spot", "tab:green")
    return fig, (f"Sweet spot and its saving across {len(pop.ids)} trials (points), with the "
                 "mean (line), ± 1 SD (band) and the median (diamond).")


def fig_curves(pop):
    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    pct = [100 * k for k in pop.k]
    for i, (name, y) in enumerate(pop.curves.items()):
        ax.plot(pct, [100 * v for v in y], color="0.6", linewidth=0.8,
                gid=f"trial_curve_{i}", label="trials" if i == 0 else None)
    if pop.k:
        lo = [100 * (m - s) for m, s in zip(pop.mean, pop.sd)]
        hi = [100 * (m + s) for m, s in zip(pop.mean, pop.sd)]
        ax.fill_between(pct, lo, hi, color="tab:blue", alpha=0.15, linewidth=0, gid="sd_curve",
                        label="± SD")
        ax.plot(pct, [100 * m for m in pop.mean], color="tab:blue", linewidth=2.2,
                gid="mean_curve", label="population mean")
    ax.set_xlabel("K_EXO [% K_SEE]")
    ax.set_ylabel("total metabolic cost [% of no exo]")
    ax.set_title("Cost versus exoskeleton stiffness", loc="left")
    ax.legend(loc="best")
    return fig, f"Cost versus stiffness of {len(pop.curves)} trials and their mean ± 1 SD."


FIGURES = {"population_sweet_spot": fig_sweet_spot, "population_curves": fig_curves}




TITLES = {"population_sweet_spot": "Sweet spot across the trials",
          "population_curves": "Cost versus stiffness of every trial"}


def failures_of(outdir):
    path = os.path.join(outdir, "failures.csv")
    if not os.path.exists(path):
        return []
    return [r for r in plot_common.read_rows(path, NotABatch)[1] if r]


def headline_text(pop, failed):
    """The answer in one sentence: the population's sweet spot (population.csv)."""
    k, spot, cost = (stats(pop.values[name]) for name in (
        "sweet_spot_k_rot_Nm_per_rad", "sweet_spot_percent_k_see", "cost_relative_to_no_exo"))
    text = (f"Sweet spot over {len(pop.ids)} trials: {k[0]:.0f} ± {k[1]:.0f} N·m/rad "
            f"({spot[0]:.1f} ± {spot[1]:.1f} % K_SEE, mean ± SD; median {k[2]:.0f} N·m/rad), "
            f"total cost {100 * cost[0]:.1f} ± {100 * cost[1]:.1f} % of no exo")
    if failed:
        text += f"; {len(failed)} trial(s) failed (failures.csv)"
    return text + "."


def deviation_lines(pop):
    parts = []
    for name, what in (("infeasible_stiffnesses", "infeasible stiffnesses"),
                       ("passive_excess_stiffnesses", "passive excess"),
                       ("at_grid_edge", "the sweet spot at the grid's edge")):
        ids = [i for i, v in zip(pop.ids, pop.values.get(name, [])) if v and v > 0]
        if ids:
            parts.append(f"{what} in {len(ids)} of {len(pop.ids)} trials")
    unmet = [i for i, v in zip(pop.ids, pop.values.get("baseline_conditions_met", [])) if v == 0]
    if unmet:
        parts.append(f"baseline conditions not met in {len(unmet)} of {len(pop.ids)} trials")
    return ["Deviations: " + "; ".join(parts) + "."] if parts else []


def key_table(pop):
    v, f = pop.values, report_page.fmt
    rows = [(trial, f(v["sweet_spot_k_rot_Nm_per_rad"][n], 4),
             f(v["sweet_spot_percent_k_see"][n], 4),
             f(100 * v["cost_relative_to_no_exo"][n], 4) if "cost_relative_to_no_exo" in v else "—",
             f(v.get("infeasible_stiffnesses", [math.nan] * len(pop.ids))[n], 3))
            for n, trial in enumerate(pop.ids)]
    return report_page.table(("trial", "sweet spot (N·m/rad)", "sweet spot (% K_SEE)",
                              "total cost (% of no exo)", "infeasible stiffnesses"), rows)


def report_html(pop, captions, failed):
    esc = report_page.esc
    middle = []
    if failed:
        middle.append("<h2>Failed trials</h2>" + report_page.table(("line", "id", "message"),
                                                                  failed))
    middle.append("<p>Numbers: <a href='population.csv'>population.csv</a> (per trial, then the "
                  "statistics), <a href='population_curves.csv'>population_curves.csv</a>, "
                  "<a href='failures.csv'>failures.csv</a>, <a href='trials/'>trials/</a> (each "
                  "trial's sweep folder).</p>")
    figures = [(stem, TITLES[stem], captions[stem]) for stem in FIGURE_STEMS]
    return report_page.page("exotendon batch report", headline_text(pop, failed),
                            deviation_lines(pop), figures, key_table(pop), middle,
                            (("Provenance", "<p>Each trial's inputs, model and command are in "
                                            "its folder's summary.json under "
                                            "<a href='trials/'>trials/</a>.</p>"),))


def make_all(outdir):
    pop = Population(outdir)
    failed = failures_of(outdir)

    def draw(folder):
        captions = plot_common.draw_figures(plt, folder, FIGURE_STEMS,
                                            lambda stem: FIGURES[stem](pop))
        return report_html(pop, captions, failed)

    plot_common.replace_figures(outdir, draw, old_prefix=".figures.tmp-old-")


def main(argv):
    return plot_common.run(PROG, "plot_population.py", argv, plot_common.starter(globals()),
                           make_all, NotABatch)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
