#!/usr/bin/python3
"""Figures and an HTML report of one `exotendon validate` output folder (docs/validation.md).

Usage:  /usr/bin/python3 scripts/plot_validation.py [--quiet-missing-deps] [--svg] [--] OUTDIR

Reads OUTDIR/validation.json and writes OUTDIR/figures/<stem>.png (<stem>.svg too with --svg) for the stems
    study_<STUDY>     per study: its measured change against stiffness (± its spread where the
                      study gives one) beside the model's curve for every model choice (whole-body
                      change, or the plantarflexors' metabolic change for a study that reports
                      that), the study's best stiffness marked
    best_stiffness    the predicted best stiffness of every model choice against each study's
                      measured best, with the line of agreement
and OUTDIR/report.html (the calibration statement, the table of validation.csv, the figures).
As plot_sweep.py: drawn into a temporary folder and swapped in whole; reruns give identical
files.

Exit codes: 0 ok; 2 bad usage or OUTDIR is not a validate output; 3 matplotlib/numpy missing; 1
other failures.
"""

import html
import json
import os
import sys

import plot_common
import report_page

matplotlib = plt = np = None
PROG = "exotendon plot (validate)"
WHOLE_BODY = "whole_body_metabolic_change_percent"
PLANTARFLEXOR = "plantarflexor_metabolic_change_percent"
CURVE_OF = {WHOLE_BODY: "whole_body_change_percent",
            PLANTARFLEXOR: "plantarflexor_metabolic_change_percent"}
LABEL_OF = {WHOLE_BODY: "whole-body metabolic change [%]",
            PLANTARFLEXOR: "plantarflexor metabolic change [%]"}


class NotAValidation(Exception):
    """The folder lacks validation.json or a field of it (exit code 2)."""


def esc(v):
    return html.escape(str(v))


def read_validation(outdir):
    path = os.path.join(outdir, "validation.json")
    if not os.path.isfile(path):
        raise NotAValidation(f"{outdir} is not an exotendon validate output (no validation.json)")
    with open(path, encoding="utf-8") as f:
        v = json.load(f)
    for key in ("experiments", "curves", "rows", "calibration"):
        if key not in v:
            raise NotAValidation(f"{path}: no '{key}'")
    return v


def study_quantity(v, study):
    """The quantity the study's curve figure shows: whole-body change unless it has none."""
    quantities = {r["quantity"] for r in v["rows"] if r["study"] == study}
    return WHOLE_BODY if WHOLE_BODY in quantities or PLANTARFLEXOR not in quantities \
        else PLANTARFLEXOR


def study_figure(v, e):
    study = e["study"]
    quantity = study_quantity(v, study)
    rows = [r for r in v["rows"] if r["study"] == study and r["quantity"] == quantity]
    stiffness_max = max([max(c["stiffnesses_Nm_per_rad"]) for c in e["conditions"]] + [1])
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for i, c in enumerate(v["curves"]):
        k = np.array(c["stiffness_rot_Nm_per_rad"])
        y = np.array(c[CURVE_OF[quantity]])
        keep = k <= 1.3 * stiffness_max
        style = "-" if c["compensation"] == "constant" else "--"
        ax.plot(k[keep], y[keep], style, color=f"C{i % 3}", label=f"model {c['choice']}",
                gid=f"line_{c['choice'].replace('/', '_')}")
    for j, r in enumerate(rows):
        err = r["spread"] if r["spread"] is not None else None
        ax.errorbar([r["stiffness_Nm_per_rad"]], [r["measured"]], yerr=err, fmt="o", color="k",
                    capsize=3, label=f"measured ({r['condition']})" if j < 4 else None,
                    gid=f"measured_{j}")
    for c in e["conditions"]:
        best = c.get("best_stiffness_Nm_per_rad")
        if best:
            ax.axvline(best["value"], color="0.5", lw=0.8, ls=":")
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_xlabel("exo stiffness [N·m/rad]")
    ax.set_ylabel(LABEL_OF[quantity])
    ax.set_title(e["citation"][:90] + ("…" if len(e["citation"]) > 90 else ""))
    ax.legend(fontsize=7, ncol=2)
    caption = (f"{study}: measured {LABEL_OF[quantity]} (points; bars: the spread the study "
               f"gives) beside the model's curves (solid: constant compensation, dashed: muscle); "
               f"dotted: the study's best stiffness.")
    return fig, caption


def best_stiffness_figure(v):
    rows = [r for r in v["rows"] if r["quantity"] == "best_stiffness_Nm_per_rad"]
    fig, ax = plt.subplots(figsize=(5.2, 4.4))
    top = 10.0
    for i, c in enumerate(v["curves"]):
        xs = [r["stiffness_Nm_per_rad"] for r in rows]
        ys = [r["predicted"][c["choice"]] for r in rows]
        top = max([top] + xs + ys)
        marker = "o" if c["compensation"] == "constant" else "s"
        ax.plot(xs, ys, marker, color=f"C{i % 3}", label=c["choice"], alpha=0.8,
                gid=f"best_{c['choice'].replace('/', '_')}")
    names = {}
    for r in rows:
        names.setdefault(r["stiffness_Nm_per_rad"], []).append(f"{r['study']} {r['condition']}")
    for k, studies in names.items():
        ax.annotate("\n".join(studies), (k, 0), xytext=(4, 4), textcoords="offset points",
                    fontsize=6, va="bottom", ha="left", color="0.4")
    ax.plot([0, 1.1 * top], [0, 1.1 * top], color="0.4", lw=0.8, label="agreement")
    ax.set_xlim(0, 1.1 * top)
    ax.set_ylim(0, 1.1 * top)
    ax.set_xlabel("measured best stiffness [N·m/rad]")
    ax.set_ylabel("predicted best stiffness [N·m/rad]")
    ax.legend(fontsize=7)
    caption = ("The model's best stiffness (the sweet spot of every model choice) against the "
               "best stiffness each study found; on the line they agree.")
    return fig, caption


def table_html(v):
    names = [c["choice"] for c in v["curves"]]
    head = "".join(f"<th>{esc(n)}</th>" for n in names)
    parts = ["<table><tr><th>study</th><th>condition</th><th>quantity</th><th>stiffness</th>"
             f"<th>measured</th>{head}</tr>"]
    for r in v["rows"]:
        measured = f"{r['measured']:.4g}" + (f" ± {r['spread']:.4g}" if r["spread"] is not None
                                             else "")
        cells = "".join(f"<td>{r['predicted'][n]:.4g}</td>" if r["predicted"] else "<td></td>"
                        for n in names)
        parts.append(f"<tr><td>{esc(r['study'])}</td><td>{esc(r['condition'])}</td>"
                     f"<td>{esc(r['quantity'])}</td><td>{r['stiffness_Nm_per_rad']:.4g}</td>"
                     f"<td>{esc(measured)}</td>{cells}</tr>")
    parts.append("</table>")
    return "\n".join(parts)


def headline_text(v):
    """The answer in one sentence: the predicted whole-body change at the model's sweet spot
    beside the range the studies measured (validation.json)."""
    changes = [c["whole_body_change_at_best_percent"] for c in v["curves"]
               if c.get("whole_body_change_at_best_percent") is not None]
    bests = [c["best_stiffness_Nm_per_rad"] for c in v["curves"]
             if c.get("best_stiffness_Nm_per_rad") is not None]
    measured = v.get("measured_whole_body_change_percent") or {}
    if not changes:
        return "The model gives no sweet spot to compare with the studies."
    text = (f"Predicted whole-body metabolic change at the sweet spot: {min(changes):.1f} to "
            f"{max(changes):.1f} % over the {len(changes)} model choices (best stiffness "
            f"{min(bests):.0f}–{max(bests):.0f} N·m/rad)")
    if measured.get("low") is not None:
        text += f"; the studies measured {measured['low']:.1f} to {measured['high']:.1f} %"
    return text + "."


def key_table(v):
    rows = [(c["choice"], report_page.fmt(c.get("best_stiffness_Nm_per_rad"), 4),
             report_page.fmt(c.get("whole_body_change_at_best_percent"), 3),
             "yes" if c.get("best_at_grid_edge") else "no") for c in v["curves"]]
    return report_page.table(("model choice (compensation/metabolics)", "best N·m/rad",
                              "whole-body change at best (%)", "at the grid's edge"), rows)


def report_html(v, figures, captions):
    """The page; `figures` lists the stems, the headline figure (best_stiffness) first."""
    titles = {"best_stiffness": "Best stiffness: the model beside the studies"}
    shown = [(stem, titles.get(stem, stem), captions[stem]) for stem in figures]
    middle = [f"<p><b>{esc(v['calibration'])}</b></p>", "<h2>Every study's numbers</h2>",
              f'<div class="scroll">{table_html(v)}</div>']
    if v["warnings"]:
        middle.append("<h2>Warnings</h2><ul>"
                      + "".join(f"<li>{esc(w)}</li>" for w in v["warnings"]) + "</ul>")
    middle.append("<p>Numbers: <a href='validation.csv'>validation.csv</a>, "
                  "<a href='validation.json'>validation.json</a>.</p>")
    sources = "<ul>" + "".join(
        f"<li>{esc(e['citation'])}" + (f", doi {esc(e['doi'])}" if e["doi"] else "")
        + "".join(f"<br><i>omitted:</i> {esc(o)}" for o in e["omitted"]) + "</li>"
        for e in v["experiments"]) + "</ul>"
    inputs = (f"<p>{esc(v['inputs'].get('description', ''))}; model "
              f"{esc(v['inputs'].get('model_name', ''))}.</p>"
              + report_page.table(("input", "value"), [(k, report_page.fmt(x, 6))
                                                       for k, x in v["inputs"].items()]))
    return report_page.page("exotendon validate: the model beside the published stiffness "
                            "studies", headline_text(v), [], shown, key_table(v), middle,
                            (("Sources", sources), ("Inputs", inputs)))


def make_all(outdir):
    v = read_validation(outdir)
    drawers = {"best_stiffness": lambda stem: best_stiffness_figure(v)}
    for e in v["experiments"]:
        drawers["study_" + e["study"]] = lambda stem, e=e: study_figure(v, e)

    def draw(folder):
        captions = plot_common.draw_figures(plt, folder, list(drawers),
                                            lambda stem: drawers[stem](stem))
        return report_html(v, list(drawers), captions)

    plot_common.replace_figures(outdir, draw)


def main(argv):
    start = plot_common.starter(globals())
    return plot_common.run(PROG, "plot_validation.py", argv, start, make_all, NotAValidation)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
