#!/usr/bin/python3
"""Figures and an HTML report of one `exotendon design` output folder (docs/design.md).

Usage:  /usr/bin/python3 scripts/plot_design.py [--quiet-missing-deps] [--svg] [--] OUTDIR

Reads OUTDIR/designs.csv, comparison.csv, optimum.json and series/{optimum,best_linear}_stride1.csv
and writes OUTDIR/figures/<stem>.png (<stem>.svg too with --svg) for the stems
    design_map        total metabolic cost relative to no exo over the first two mapped
                      dimensions (the lowest over any further dimension), infeasible cells
                      hatched, the best grid design and the optimiser's result marked; with one
                      mapped dimension the cost along it, infeasible designs hatched
    design_map_torque, design_map_strain, design_map_exo_work
                      the same maps of the peak exo moment, the peak fascicle strain and the
                      device's positive work
    heatmap_<QUANTITY>
                      one for each designs.csv column optimum.json's "heatmaps" names (the
                      design command's --heatmap, the design file's "heatmaps"): the same map of
                      that quantity, each cell showing its cheapest design (the lowest W_total of
                      its feasible designs, of all when none is feasible) when a third dimension
                      is mapped
    optimum_moments   for the optimum and the best linear auto-clutch spring, side by side: the
                      biological demand, the exo moment, the MTU's moment and the compensation
    cost_breakdown    W_met and W_comp (and the device's positive and negative work) for no exo,
                      the best linear spring and the optimum
and OUTDIR/report.html. As plot_sweep.py: the figures are drawn into a temporary folder and
swapped in whole; reruns give byte-identical files; every plotted artist carries an SVG id
(gid): cell_* heat-map cells, hatch_* infeasible cells, line_* lines, bar_* bars, optimum and
grid_best the markers.

Exit codes: 0 ok; 2 bad usage or OUTDIR is not a design output; 3 matplotlib/numpy missing; 1
other failures.
"""

import json
import math
import os
import sys

import plot_common
import report_page
import sweep_report

# matplotlib, pyplot and numpy, bound by plot_common.starter() once imported
matplotlib = plt = np = None
PROG = "exotendon plot (design)"
FIGURE_STEMS = ("design_map", "design_map_torque", "design_map_strain", "design_map_exo_work",
                "optimum_moments", "cost_breakdown")


class NotADesign(Exception):
    """The folder lacks a file or a column a design output has (exit code 2)."""


def number_or_text(cell, name, line):
    try:
        return float(cell)
    except ValueError:
        return cell


def read_csv(path):
    """{column: list} with numbers as floats and other cells (yes/no, names) as text."""
    if not os.path.exists(path):
        raise NotADesign(f"{path} is missing (not an exotendon design output folder)")
    return plot_common.read_columns(path, NotADesign, number_or_text)


class Design:
    def __init__(self, outdir):
        self.outdir = outdir
        self.designs = read_csv(os.path.join(outdir, "designs.csv"))
        self.comparison = read_csv(os.path.join(outdir, "comparison.csv"))
        path = os.path.join(outdir, "optimum.json")
        if not os.path.exists(path):
            raise NotADesign(f"{path} is missing (not an exotendon design output folder)")
        with open(path) as f:
            self.info = json.load(f)
        for name in ("w_total_rel", "feasible", "peak_exo_moment_Nm"):
            if name not in self.designs:
                raise NotADesign(f"designs.csv has no column {name}")
        self.dims = self.info["map"]["dimensions"]
        self.heatmaps = list(self.info.get("heatmaps", []))
        for name in self.heatmaps:
            if name not in self.designs or not all(isinstance(v, float)
                                                   for v in self.designs[name]):
                raise NotADesign(f"optimum.json asks for a heat map of {name}, which is not a "
                                 "numeric column of designs.csv")
        self.series = {}
        for which in ("optimum", "best_linear"):
            p = os.path.join(outdir, "series", f"{which}_stride1.csv")
            self.series[which] = read_csv(p)




LABELS = {"k": "K / K_SEE", "k2": "K₂ / K_SEE", "knee_mm": "knee x₁ [mm]",
          "xref_mm": "x_ref [mm]", "scale": "table scale", "lever": "lever ρ",
          "engage_pct": "engage [% stride]", "engage_deg": "engage [deg]",
          "disengage_pct": "disengage [% stride]", "disengage_deg": "disengage [deg]",
          "theta_on_deg": "θ_on [deg]", "onset_pct": "onset [% stride]",
          "peak_pct": "peak [% stride]", "release_pct": "release [% stride]",
          "torque_Nm": "peak torque [N·m]"}


def label(column):
    return LABELS.get(column, column)


def design_value(row_json, name):
    v = row_json["design"][name]
    if isinstance(v, str):  # engage/disengage "12%", "-2deg"
        return float(v.rstrip("%").replace("deg", "")) if v != "auto" else math.nan
    return v


def fig_map(d, quantity, title, unit_label, cheapest=False):
    """The map of `quantity`; a cell with several designs (a third mapped dimension) shows the
    lowest value of its feasible designs, or with `cheapest` the value of its cheapest feasible
    design (lowest W_total); cells without a feasible design do the same over all, hatched."""
    fig, ax = plt.subplots(figsize=(6.2, 4.4))
    q = d.designs[quantity]
    feasible = [v == "yes" for v in d.designs["feasible"]]
    grid_best = d.info.get("grid_best")
    optimum = d.info["optimum"]
    caption = ""
    if len(d.dims) == 0:
        ax.bar([0], [q[0]], gid="bar_design")
        caption = "One design (nothing mapped)."
    elif len(d.dims) == 1:
        col = d.dims[0]["column"]
        x = d.designs[col]
        ax.plot(x, q, "-o", ms=3, color="#1f4e79", gid="line_map")
        for xi, qi, ok in zip(x, q, feasible):
            if not ok:
                ax.bar([xi], [qi], width=(max(x) - min(x)) / max(len(x), 1) or 1, color="none",
                       edgecolor="0.5", hatch="///", gid="hatch_design")
        ax.set_xlabel(label(col))
        ax.set_ylabel(unit_label)
        if grid_best:
            key = {"w_total_rel": "cost_relative_to_no_exo"}.get(quantity, quantity)
            value = (q[int(grid_best["index"])] if cheapest and "index" in grid_best else
                     grid_best.get(key, grid_best["summary_mean"].get(quantity, math.nan)))
            ax.plot([design_value(grid_best, d.dims[0]["name"])], [value], "s",
                    color="#d62728", ms=7, gid="grid_best", label="best grid design")
        caption = f"{title} along {label(col)}; hatched: infeasible."
    else:
        cx, cy = d.dims[0]["column"], d.dims[1]["column"]
        xs, ys = d.dims[0]["values"], d.dims[1]["values"]
        ix = {v: i for i, v in enumerate(xs)}
        iy = {v: i for i, v in enumerate(ys)}
        best = np.full((len(ys), len(xs)), np.nan)
        anyfeasible = np.zeros((len(ys), len(xs)), dtype=bool)
        # the ordering key of a cell's designs: the quantity itself, or (cheapest) the cost
        rank = d.designs["w_total_rel"] if cheapest else q
        key = np.full((len(ys), len(xs)), np.nan)

        def take(i, j, qv, rv):
            if math.isnan(key[i, j]) or rv < key[i, j]:
                key[i, j], best[i, j] = rv, qv

        for xv, yv, qv, rv, ok in zip(d.designs[cx], d.designs[cy], q, rank, feasible):
            i, j = iy.get(yv), ix.get(xv)
            if i is None or j is None:
                continue
            if ok:
                anyfeasible[i, j] = True
                take(i, j, qv, rv)
        # cells without a feasible design show the value of any design, hatched
        for xv, yv, qv, rv, ok in zip(d.designs[cx], d.designs[cy], q, rank, feasible):
            i, j = iy.get(yv), ix.get(xv)
            if i is None or j is None or anyfeasible[i, j]:
                continue
            take(i, j, qv, rv)

        def edges(v):
            v = list(v)
            if len(v) == 1:
                return [v[0] - 0.5, v[0] + 0.5]
            mids = [(a + b) / 2 for a, b in zip(v[:-1], v[1:])]
            return [v[0] - (mids[0] - v[0])] + mids + [v[-1] + (v[-1] - mids[-1])]

        ex, ey = edges(xs), edges(ys)
        # the colour scale spans the feasible cells (infeasible ones above it saturate)
        finite = best[np.isfinite(best)]
        shown = best[anyfeasible & np.isfinite(best)]
        vmin = float(finite.min()) if finite.size else 0.0
        vmax = float(shown.max()) if shown.size else (float(finite.max()) if finite.size else 1.0)
        if not vmax > vmin:
            vmax = vmin + 1e-9
        mesh = ax.pcolormesh(ex, ey, np.ma.masked_invalid(best), cmap="viridis_r", shading="flat",
                             vmin=vmin, vmax=vmax)
        mesh.set_gid("cell_map")
        cb = fig.colorbar(mesh, ax=ax, extend="max" if finite.size and finite.max() > vmax
                          else "neither")
        cb.set_label(unit_label)
        for i in range(len(ys)):
            for j in range(len(xs)):
                if not anyfeasible[i, j] and not math.isnan(best[i, j]):
                    ax.add_patch(matplotlib.patches.Rectangle(
                        (ex[j], ey[i]), ex[j + 1] - ex[j], ey[i + 1] - ey[i], fill=False,
                        hatch="///", edgecolor="white", linewidth=0, gid=f"hatch_{i}_{j}"))
        if grid_best:
            ax.plot([design_value(grid_best, d.dims[0]["name"])],
                    [design_value(grid_best, d.dims[1]["name"])], "s", mfc="none", mec="#d62728",
                    ms=9, mew=1.6, gid="grid_best", label="best grid design")
        ax.plot([design_value(optimum, d.dims[0]["name"])],
                [design_value(optimum, d.dims[1]["name"])], "*", color="#d62728", ms=12,
                gid="optimum", label="optimum")
        ax.set_xlabel(label(cx))
        ax.set_ylabel(label(cy))
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)
        over = ", ".join(label(x["column"]) for x in d.dims[2:])
        more = ((f" (the cheapest design over {over})" if cheapest else f" (the lowest over {over})")
                if len(d.dims) > 2 else "")
        caption = (f"{title} over {label(cx)} and {label(cy)}{more}; hatched: no feasible design "
                   "in the cell; square: best grid design; star: optimum.")
    ax.set_title(f"{d.info['family']} family: {title}")
    fig.tight_layout()
    return fig, caption


def fig_design_map(d):
    return fig_map(d, "w_total_rel", "total metabolic cost", "W_total / W_total(no exo)")


def fig_design_map_torque(d):
    return fig_map(d, "peak_exo_moment_Nm", "peak exo moment", "peak m_EXO [N·m]")


def fig_design_map_strain(d):
    return fig_map(d, "max_ce_strain", "peak fascicle strain", "max L_CE / L_CE0")


def fig_design_map_exo_work(d):
    return fig_map(d, "w_pos_exo_J", "device positive work", "W⁺ of the device [J]")


# Titles of the quantities a heat map is likely asked for (others are titled by their column).
QUANTITY_TITLES = {"w_total_J": "total metabolic cost", "w_total_rel": "total metabolic cost",
                   "w_met_J": "plantarflexor metabolic cost", "w_comp_J": "compensation cost",
                   "max_ce_strain": "peak fascicle strain", "w_pos_exo_J": "device positive work",
                   "w_neg_exo_J": "device negative work", "peak_exo_moment_Nm": "peak exo moment",
                   "max_force_deficit_N": "peak force deficit",
                   "max_passive_excess_moment_Nm": "peak passive-excess moment"}


def fig_heatmap(d, quantity):
    return fig_map(d, quantity, QUANTITY_TITLES.get(quantity, quantity), quantity, cheapest=True)


def figure_list(d):
    """(stem, title, draw) of every figure of `d`: the fixed ones, then the chosen heat maps."""
    out = [(stem, FIGURES[stem][0], FIGURES[stem][1]) for stem in FIGURE_STEMS]
    for q in d.heatmaps:
        out.append((f"heatmap_{q}", f"Heat map: {QUANTITY_TITLES.get(q, q)} ({q})",
                    lambda d, q=q: fig_heatmap(d, q)))
    return out


def fig_optimum_moments(d):
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
    for ax, which, title in zip(axes, ("optimum", "best_linear"),
                                (f"optimum ({d.info['family']})", "best linear auto-clutch spring")):
        s = d.series[which]
        t0 = s["time"][0]
        period = d.info["optimum"]["summary_mean"]["stride_duration_s"]
        pct = [100 * (t - t0) / period for t in s["time"]]
        ax.plot(pct, s["pf_moment_total_Nm"], color="0.2", lw=1.6, label="biological demand",
                gid=f"line_{which}_demand")
        ax.plot(pct, s["exo_moment_Nm"], color="#d62728", label="exo", gid=f"line_{which}_exo")
        ax.plot(pct, s["pf_moment_mtu_Nm"], color="#1f77b4", label="MTU (plantarflexors)",
                gid=f"line_{which}_mtu")
        ax.plot(pct, s["df_moment_mtu_Nm"], color="#ff7f0e", ls="--",
                label="compensation (dorsiflexors)", gid=f"line_{which}_comp")
        ax.set_title(title)
        ax.set_xlabel("stride [%]")
        ax.set_xlim(0, 100)
    axes[0].set_ylabel("moment [N·m]")
    axes[0].legend(loc="upper left")
    fig.tight_layout()
    return fig, ("Ankle moments over the first stride: the biological plantarflexion demand, "
                 "the exo's moment, what the MTU delivers and the dorsiflexors' compensation.")


def fig_cost_breakdown(d):
    c = d.comparison
    names = {"no_exo": "no exo", "best_linear": "best linear", "optimum": "optimum"}
    conditions = c["condition"]
    x = np.arange(len(conditions))
    fig, axes = plt.subplots(1, 2, figsize=(8.4, 3.4))
    ax = axes[0]
    met, comp = c["w_met_J"], c["w_comp_J"]
    ax.bar(x, met, 0.6, color="#1f77b4", label="W_met (plantarflexors)", gid="bar_met")
    ax.bar(x, comp, 0.6, bottom=met, color="#ff7f0e", label="W_comp (compensation)",
           gid="bar_comp")
    for xi, total in zip(x, c["w_total_J"]):
        ax.text(xi, total, f"{total:.1f} J", ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x, [names.get(n, n) for n in conditions])
    ax.set_ylabel("metabolic cost per stride [J]")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    ax = axes[1]
    ax.bar(x - 0.18, c["w_pos_exo_J"], 0.34, color="#2ca02c", label="W⁺ device", gid="bar_wpos")
    ax.bar(x + 0.18, c["w_neg_exo_J"], 0.34, color="#9467bd", label="W⁻ device", gid="bar_wneg")
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_xticks(x, [names.get(n, n) for n in conditions])
    ax.set_ylabel("device work per stride [J]")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    fig.tight_layout()
    return fig, ("Metabolic cost (mean over strides) without exo, with the best linear "
                 "auto-clutch spring and with the optimum; right: the device's positive and "
                 "negative work (a motor's is energy a battery supplies).")


FIGURES = {
    "design_map": ("Design map: total cost", fig_design_map),
    "design_map_torque": ("Design map: peak exo moment", fig_design_map_torque),
    "design_map_strain": ("Design map: peak fascicle strain", fig_design_map_strain),
    "design_map_exo_work": ("Design map: device positive work", fig_design_map_exo_work),
    "optimum_moments": ("Moments of the optimum and the best linear spring", fig_optimum_moments),
    "cost_breakdown": ("Cost breakdown", fig_cost_breakdown),
}




def design_text(row):
    return ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                     for k, v in row["design"].items())


def cost_text(row):
    rel = row.get("cost_relative_to_no_exo")
    return f"{100 * rel:.1f} % of no exo" if rel is not None else "no cost"


def headline_text(d):
    """The answer in one sentence, from optimum.json."""
    i = d.info
    best, linear = i.get("optimum"), i.get("best_linear")
    if not best:
        return f"No feasible {i['family']} design among the {i['map']['designs']} mapped."
    text = (f"Best {i['family']} design {design_text(best)}: total cost {cost_text(best)} "
            f"({report_page.fmt(best.get('w_total_J'), 4)} J per stride)")
    if linear:
        text += f"; the best linear auto-clutch spring: {cost_text(linear)}"
    return text + "."


def deviation_lines(d):
    i = d.info
    lines = []
    if i["map"]["feasible"] < i["map"]["designs"]:
        lines.append(f"{i['map']['designs'] - i['map']['feasible']} of the {i['map']['designs']} "
                     "designs mapped break a constraint (infeasible).")
    if i["optimum"] and not i["optimum"].get("feasible", True):
        lines.append("The optimum breaks a constraint.")
    return lines


def key_table(d):
    i = d.info
    rows = []
    for title, row in (("best grid design", i.get("grid_best")), ("optimum", i["optimum"]),
                       ("best linear auto-clutch", i["best_linear"])):
        if not row:
            rows.append((title, "none", "—", "—", "—"))
            continue
        rel = row.get("cost_relative_to_no_exo")
        rows.append((title, design_text(row), report_page.fmt(row.get("w_total_J"), 4),
                     report_page.fmt(100 * rel, 4) if rel is not None else "—",
                     "yes" if row.get("feasible") else "no"))
    return report_page.table(("", "design", "W_total (J/stride)", "cost (% of no exo)",
                              "feasible"), rows)


def report_html(d, captions):
    i = d.info
    o = i["optimiser"]
    esc = report_page.esc
    figures = [(stem, title, captions[stem]) for stem, title, _ in figure_list(d)]
    middle = [f"<p>Optimiser {esc(o['algorithm'])}: ran {esc(o['ran'])}, {esc(o['status'])}, "
              f"{esc(o['evaluations'])} evaluations.</p>"]
    middle += sweep_report.evidence_html(i.get("evidence"))  # linear springs beside the studies
    if i["warnings"]:
        middle.append("<h2>Warnings</h2><ul>"
                      + "".join(f"<li>{esc(w)}</li>" for w in i["warnings"]) + "</ul>")
    middle.append("<p>Numbers: <a href='designs.csv'>designs.csv</a>, <a href='comparison.csv'>"
                  "comparison.csv</a>, <a href='optimum.json'>optimum.json</a>.</p>")
    inputs = report_page.table(("input", "value"), [(k, report_page.fmt(v, 6))
                                                    for k, v in i["inputs"].items()])
    model = report_page.table(("parameter", "value"),
                              [(k, report_page.fmt(v, 6))
                               for k, v in sweep_report.flatten("", i.get("model", {}), [])])
    folds = (("Inputs", f"<p>{esc(i['inputs'].get('description', ''))}; model "
                        f"{esc(i['inputs'].get('model_name', ''))}.</p>" + inputs),
             ("Model parameters", model))
    return report_page.page(f"exotendon design: {i['family']} family", headline_text(d),
                            deviation_lines(d), figures, key_table(d), middle, folds)


def make_all(outdir):
    d = Design(outdir)

    def draw(folder):
        drawers = {stem: draw_figure for stem, _, draw_figure in figure_list(d)}
        captions = plot_common.draw_figures(plt, folder, list(drawers),
                                            lambda stem: drawers[stem](d))
        return report_html(d, captions)

    plot_common.replace_figures(outdir, draw)


def main(argv):
    # pyplot imports matplotlib.patches (the hatched cells)
    start = plot_common.starter(globals(), axes__grid=False, lines__linewidth=1.5,
                                hatch__linewidth=0.6)
    return plot_common.run(PROG, "plot_design.py", argv, start, make_all, NotADesign)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
