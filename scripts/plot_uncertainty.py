#!/usr/bin/python3
"""Figures and an HTML report of one `exotendon uncertainty` output folder.

Usage:  /usr/bin/python3 scripts/plot_uncertainty.py [--quiet-missing-deps] [--svg] [--] OUTDIR

Reads OUTDIR/uncertainty.json, OUTDIR/draws.csv (Monte Carlo draws, if any) and OUTDIR/sobol.csv
(if a Saltelli design was run) and writes OUTDIR/figures/<stem>.png (<stem>.svg too with --svg) for
      uncertainty_histograms  histograms over the draws of the sweet spot (% K_SEE, A; N·m/rad,
                              B) and of its cost saving (C), with the median and the central
                              95 % of the draws
      sensitivity             first-order and total Sobol' indices of the three outputs to each
                              parameter, with their bootstrap confidence intervals
(each only when its data exist), and OUTDIR/report.html (scripts/report_page.py: the sweet spot's
spread first). Drawn into a temporary folder and swapped in when complete.
SVG ids: hist_* bars, median_*, interval_* markers, first_* and total_* index bars, ci_* their
error bars, undefined_* the note on an output that does not vary (its indices undefined: empty
cells in sobol.csv). Byte-identical reruns (the plotting set-up of plot_sweep.py).

Exit codes: 0 ok; 2 bad usage or not an uncertainty output; 3 matplotlib/numpy missing; 1 other.
"""

import csv
import json
import math
import os
import sys

import plot_common
import report_page

# matplotlib, pyplot and numpy, bound by plot_common.starter() once imported
matplotlib = plt = np = None
PROG = "exotendon uncertainty (figures)"
OUTPUTS = (("sweet_spot_percent_k_see", "sweet spot [% K_SEE]", "Sweet spot (K_EXO / K_SEE)"),
           ("sweet_spot_k_rot_Nm_per_rad", "sweet spot [N·m/rad]", "Sweet spot (rotational)"),
           ("saving_percent", "saving at the sweet spot [% of no exo]", "Cost saving there"))


class NotAnUncertainty(Exception):
    pass


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]




def quantile(sorted_x, p):
    h = (len(sorted_x) - 1) * p
    lo = int(math.floor(h))
    if lo + 1 >= len(sorted_x):
        return sorted_x[-1]
    return sorted_x[lo] + (h - lo) * (sorted_x[lo + 1] - sorted_x[lo])


def fig_histograms(header, rows):
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), constrained_layout=True)
    letters = "ABC"
    for ax, letter, (name, label, title) in zip(axes, letters, OUTPUTS):
        j = header.index(name)
        x = sorted(float(r[j]) for r in rows if r)
        ax.hist(x, bins=min(40, max(5, int(math.sqrt(len(x))))), color="tab:blue", alpha=0.75,
                gid=f"hist_{name}")
        med, lo, hi = quantile(x, 0.5), quantile(x, 0.025), quantile(x, 0.975)
        ax.axvline(med, color="black", gid=f"median_{name}", label=f"median {med:.3g}")
        ax.axvspan(lo, hi, color="tab:orange", alpha=0.12, linewidth=0, gid=f"interval_{name}",
                   label=f"95 %: {lo:.3g} … {hi:.3g}")
        ax.set_xlabel(label)
        ax.set_ylabel("draws")
        ax.set_title(f"{letter}  {title}", loc="left")
        ax.legend(loc="upper left")
    return fig


def fig_sensitivity(header, rows):
    col = {n: i for i, n in enumerate(header)}
    params = []
    for r in rows:
        if r and r[col["parameter"]] not in params:
            params.append(r[col["parameter"]])
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6), constrained_layout=True, sharey=True)
    width = 0.38
    for ax, letter, (name, label, title) in zip(axes, "ABC", OUTPUTS):
        sel = {r[col["parameter"]]: r for r in rows if r and r[col["output"]] == name}
        if any(sel[p][col["first"]] == "" for p in params):
            # an output that does not vary over the design: its indices are undefined
            ax.text(0.5, 0.5, "does not vary over the design:\nSobol' indices undefined",
                    transform=ax.transAxes, ha="center", va="center", fontsize=8,
                    gid=f"undefined_{name}")
            sel = None
        for k, (kind, colour, dx) in enumerate((("first", "tab:blue", -width / 2),
                                                 ("total", "tab:red", width / 2))):
            if sel is None:
                break
            y = [float(sel[p][col[kind]]) for p in params]
            lo = [float(sel[p][col[kind + "_low"]]) for p in params]
            hi = [float(sel[p][col[kind + "_high"]]) for p in params]
            xs = [i + dx for i in range(len(params))]
            ax.bar(xs, y, width, color=colour, alpha=0.8, gid=f"{kind}_{name}",
                   label="first-order S" if kind == "first" else "total S_T")
            ax.errorbar(xs, y, yerr=[[max(0.0, v - l) for v, l in zip(y, lo)],
                                     [max(0.0, h - v) for v, h in zip(y, hi)]],
                        fmt="none", ecolor="black", capsize=2, linewidth=0.8,
                        gid=f"ci_{kind}_{name}")
        ax.set_xticks(range(len(params)))
        ax.set_xticklabels([p.replace("muscle.", "") for p in params], rotation=30, ha="right",
                           fontsize=7)
        ax.axhline(0, color="black", linewidth=0.6)
        ax.set_title(f"{letter}  {title}", loc="left")
        if letter == "A":
            ax.set_ylabel("Sobol' index")
    for ax in axes:  # the legend on the first panel with bars
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper left")
            break
    return fig




# the key table's rows: (output, label)
KEY_OUTPUTS = (("sweet_spot_k_rot_Nm_per_rad", "sweet spot (N·m/rad)"),
               ("sweet_spot_percent_k_see", "sweet spot (% K_SEE)"),
               ("saving_percent", "saving (% of no exo)"))
FIGURE_TEXT = {
    "uncertainty_histograms": ("The sweet spot's distribution over the draws",
                               "Histograms of the sweet spot and its saving over the Monte Carlo "
                               "draws of the uncertain parameters."),
    "sensitivity": ("Sensitivity: Sobol' indices",
                    "First-order and total Sobol' indices of each uncertain parameter, with "
                    "their bootstrap confidence intervals.")}


def headline_text(u):
    """The answer in one sentence: the sweet spot's spread (uncertainty.json)."""
    mc = u.get("monte_carlo") or {}
    k, s = mc.get("sweet_spot_k_rot_Nm_per_rad"), mc.get("saving_percent")
    if not k:
        return "No Monte Carlo draws: see the Sobol' indices."
    text = (f"Sweet spot {k['median']:.0f} N·m/rad (median; 95 % of the {u.get('draws')} draws "
            f"within {k['q2_5']:.0f}–{k['q97_5']:.0f} N·m/rad)")
    if s:
        text += f", saving {s['median']:.1f} % ({s['q2_5']:.1f}–{s['q97_5']:.1f} %)"
    return text + "."


def key_table(u):
    mc, f = u.get("monte_carlo") or {}, report_page.fmt
    rows = [(label, f(mc[name]["median"], 4), f(mc[name]["mean"], 4), f(mc[name]["sd"], 3),
             f"{f(mc[name]['q2_5'], 4)}–{f(mc[name]['q97_5'], 4)}")
            for name, label in KEY_OUTPUTS if name in mc]
    return report_page.table(("output", "median", "mean", "SD", "95 % of the draws"), rows)


def report_html(u, stems):
    esc = report_page.esc
    middle = ["<p>Numbers: <a href='uncertainty.json'>uncertainty.json</a>, "
              "<a href='draws.csv'>draws.csv</a>, <a href='sobol.csv'>sobol.csv</a>.</p>"]
    params = report_page.table(("parameter", "distribution"),
                               [(name, json.dumps(spec)) for name, spec in
                                (u.get("parameters") or {}).items()])
    inputs = report_page.table(("input", "value"), [(k, report_page.fmt(v, 6))
                                                    for k, v in (u.get("inputs") or {}).items()])
    figures = [(stem, *FIGURE_TEXT[stem]) for stem in stems]
    return report_page.page("exotendon uncertainty report", headline_text(u), [], figures,
                            key_table(u), middle,
                            (("Uncertain parameters", f"<p>seed {esc(u.get('seed'))}</p>" + params),
                             ("Inputs", inputs)))


def make_all(outdir):
    if not os.path.exists(os.path.join(outdir, "uncertainty.json")):
        raise NotAnUncertainty(f"{outdir}/uncertainty.json is missing: not the output folder of "
                               "exotendon uncertainty")
    with open(os.path.join(outdir, "uncertainty.json")) as f:
        u = json.load(f)
    inputs = {"uncertainty_histograms": os.path.join(outdir, "draws.csv"),
              "sensitivity": os.path.join(outdir, "sobol.csv")}
    drawers = {"uncertainty_histograms": fig_histograms, "sensitivity": fig_sensitivity}
    stems = [stem for stem in ("uncertainty_histograms", "sensitivity")
             if os.path.exists(inputs[stem])]

    def draw(folder):
        plot_common.draw_figures(plt, folder, stems,
                                 lambda stem: (drawers[stem](*read_csv(inputs[stem])), ""))
        return report_html(u, stems)

    plot_common.replace_figures(outdir, draw, old_prefix=".figures.tmp-old-")


def main(argv):
    return plot_common.run(PROG, "plot_uncertainty.py", argv, plot_common.starter(globals()),
                           make_all, (NotAnUncertainty, ValueError, KeyError))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
