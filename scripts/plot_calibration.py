#!/usr/bin/python3
"""Figures and an HTML report of one `exotendon calibrate` output folder (docs/calibration.md).

Usage:  /usr/bin/python3 scripts/plot_calibration.py [--quiet-missing-deps] [--svg] [--] OUTDIR

Reads OUTDIR/fit.csv and OUTDIR/calibration.json and writes OUTDIR/figures/<stem>.png (and
<stem>.svg with --svg) for the stems
    moment_fit       measured (max(0, m_PF)) and model plantarflexion moment over the stride,
                     with the fitted activation on a second axis
    fascicle_strain  model fascicle strain L_CE/L_CE0 over the stride (and the measured one when
                     the calibration had fascicle data), the optimum L_CE0 as a reference line
and OUTDIR/report.html (scripts/report_page.py: the fit's error and the fitted parameters first).
One line per stride (stride phase 0-100 %). Figures are drawn into a temporary folder and swapped
in (with the report) when complete. Reruns give byte-identical files (fixed svg.hashsalt, no dates).

Exit codes: 0 ok; 2 bad usage or OUTDIR is not a calibration output; 3 matplotlib/numpy cannot be
imported by this interpreter (with --quiet-missing-deps nothing is printed); 1 other failures.
"""

import csv
import json
import math
import os
import sys

import plot_common
import report_page
from plot_common import MISSING_MATPLOTLIB_EXIT, import_matplotlib, parse_command_line

PROG = "exotendon calibrate (figures)"
STEMS = ("moment_fit", "fascicle_strain")


def fail(message, code):
    plot_common.fail(PROG, message, code)


def read_fit(path):
    """fit.csv as {column: list of floats} (empty cells become NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    cols = {h: [] for h in head}
    for r in body:
        for h, v in zip(head, r):
            cols[h].append(float(v) if v.strip() else math.nan)
    return cols


def by_stride(cols):
    strides = {}
    for i, s in enumerate(cols["stride"]):
        strides.setdefault(int(s), []).append(i)
    return strides


def save(fig, folder, stem):
    """FOLDER/STEM.png (and .svg when --svg asked for it), without dates or software stamps."""
    if plot_common.Request.svg:
        fig.savefig(os.path.join(folder, stem + ".svg"), metadata={"Date": None})
    fig.savefig(os.path.join(folder, stem + ".png"), dpi=120, metadata={"Software": None})


def pick(cols, name, idx):
    return [cols[name][i] for i in idx]


def fig_moment_fit(plt, cols, cal, strides):
    """The measured and model moments over the stride, the activation on a second axis."""
    fig, ax = plt.subplots(figsize=(7, 4))
    ax2 = ax.twinx()
    for k, idx in sorted(strides.items()):
        pct = pick(cols, "stride_percent", idx)
        ax.plot(pct, pick(cols, "measured_moment", idx), color="black", lw=1.5,
                gid=f"line_measured_{k}", label="measured" if k == min(strides) else None)
        ax.plot(pct, pick(cols, "model_moment", idx), color="tab:red", lw=1.2, ls="--",
                gid=f"line_model_{k}", label="model" if k == min(strides) else None)
        ax2.plot(pct, pick(cols, "activation", idx), color="tab:blue", lw=0.8, alpha=0.6,
                 gid=f"line_activation_{k}", label="activation" if k == min(strides) else None)
    ax.set_xlabel("stride [%]")
    ax.set_ylabel("plantarflexion moment [N m]")
    ax2.set_ylabel("activation [-]")
    ax2.set_ylim(0, 1.05)
    final = cal.get("final", {})
    ax.set_title("moment fit: RMS error %.3g N m (%.2f %% of peak)"
                 % (final.get("moment_rms_N_m", math.nan),
                    final.get("moment_rms_percent_of_peak", math.nan)))
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper left", frameon=False)
    fig.tight_layout()
    return fig



def fig_fascicle_strain(plt, cols, cal, strides):
    """The model (and measured) fascicle strain over the stride."""
    fig, ax = plt.subplots(figsize=(7, 4))
    has_measured = "measured_fascicle_strain" in cols
    for k, idx in sorted(strides.items()):
        pct = pick(cols, "stride_percent", idx)
        ax.plot(pct, pick(cols, "fascicle_strain", idx), color="tab:red", lw=1.2,
                gid=f"line_model_{k}", label="model" if k == min(strides) else None)
        if has_measured:
            ax.plot(pct, pick(cols, "measured_fascicle_strain", idx), color="black", lw=1.5,
                    gid=f"line_measured_{k}", label="measured" if k == min(strides) else None)
    ax.axhline(1.0, color="grey", lw=0.8, ls=":", gid="ref_optimum")
    ax.set_xlabel("stride [%]")
    ax.set_ylabel("fascicle strain L_CE / L_CE0 [-]")
    ax.set_title("fascicle strain (L_CE0 = %.4g m)"
                 % cal.get("fitted_model", {}).get("optimal_fascicle_length_m", math.nan))
    ax.legend(loc="best", frameon=False)
    fig.tight_layout()
    return fig



def fitted_text(cal):
    return ", ".join(f"{p['name']} {report_page.fmt(p['value'] / 1000, 4) + ' N/mm'}"
                     if p.get("unit") == "N/m" else f"{p['name']} {report_page.fmt(p['value'], 4)}"
                     for p in cal.get("parameters", []) if p.get("fitted"))


def headline_text(cal):
    """The answer in one sentence, from calibration.json."""
    final = cal.get("final", {})
    base = (cal.get("baseline_conditions") or {}).get("fitted") or []
    met = all(b.get("met") for b in base) if base else None
    return (f"Moment fit: RMS error {report_page.fmt(final.get('moment_rms_N_m'), 3)} N·m "
            f"({report_page.fmt(final.get('moment_rms_percent_of_peak'), 3)} % of the peak "
            f"{report_page.fmt(final.get('peak_moment_N_m'), 3)} N·m); fitted "
            f"{fitted_text(cal)}"
            + ("" if met is None else "; baseline conditions at K_EXO = 0 "
               + ("met" if met else "not met")) + ".")


def deviation_lines(cal):
    params = cal.get("parameters", [])
    at_bound = [p["name"] for p in params if p.get("fitted") and p.get("at_bound")]
    unidentified = [p["name"] for p in (cal.get("identifiability") or {}).get("parameters", [])
                    if not p.get("identifiable", True)]
    parts = []
    if cal.get("status") and cal["status"] != "converged":
        parts.append(f"the optimiser stopped: {cal['status']}")
    if at_bound:
        parts.append("at a bound: " + ", ".join(at_bound))
    if unidentified:
        parts.append("not identifiable: " + ", ".join(unidentified))
    return ["Deviations: " + "; ".join(parts) + "."] if parts else []


def key_table(cal):
    ident = {p["name"]: p for p in (cal.get("identifiability") or {}).get("parameters", [])}
    rows = [(p["name"], report_page.fmt(p["value"], 5), p.get("unit", ""),
             report_page.fmt(p.get("start"), 4),
             f"{report_page.fmt(p.get('lower'), 4)}–{report_page.fmt(p.get('upper'), 4)}",
             "fitted" if p.get("fitted") else "held",
             report_page.fmt(ident[p["name"]].get("identifiable")) if p["name"] in ident else "—")
            for p in cal.get("parameters", [])]
    return report_page.table(("parameter", "value", "unit", "start", "bounds", "", "identifiable"),
                             rows)


def report_html(cal, captions):
    esc = report_page.esc
    base = (cal.get("baseline_conditions") or {}).get("fitted") or []
    rows = [(n, report_page.fmt(b.get("met")), report_page.fmt(b.get("max_stance_strain"), 4),
             report_page.fmt(b.get("passive_excess_samples"), 3),
             report_page.fmt(b.get("max_force_deficit_N"), 3)) for n, b in enumerate(base, 1)]
    middle = ["<h2>Baseline conditions at K_EXO = 0</h2>",
              f"<p>{esc((cal.get('baseline_conditions') or {}).get('definition', ''))}</p>",
              report_page.table(("stride", "met", "max stance L_CE/L_CE0", "passive-excess samples",
                                 "max force deficit (N)"), rows)]
    if cal.get("warnings"):
        middle.append("<h2>Warnings</h2><ul>"
                      + "".join(f"<li>{esc(w)}</li>" for w in cal["warnings"]) + "</ul>")
    middle.append("<p>Numbers: <a href='model.json'>model.json</a> (the fitted model), "
                  "<a href='calibration.json'>calibration.json</a>, <a href='fit.csv'>fit.csv</a>, "
                  "<a href='activation_pattern.csv'>activation_pattern.csv</a>.</p>")
    inputs = report_page.table(("input", "value"), [(k, report_page.fmt(v, 6))
                                                    for k, v in (cal.get("inputs") or {}).items()])
    options = report_page.table(("option", "value"), [(k, report_page.fmt(v, 6)) for k, v in
                                                      (cal.get("options") or {}).items()])
    figures = [(stem, TITLES[stem], captions[stem]) for stem in STEMS]
    return report_page.page("exotendon calibrate report", headline_text(cal),
                            deviation_lines(cal), figures, key_table(cal), middle,
                            (("Inputs", inputs), ("Options", options)))


TITLES = {"moment_fit": "Moment fit", "fascicle_strain": "Fascicle strain"}
CAPTIONS = {"moment_fit": "Measured plantarflexion moment (max(0, m_PF)) and the model's, one "
                          "line per stride, with the fitted activation on the right axis.",
            "fascicle_strain": "The model's fascicle strain L_CE/L_CE0 over the stride (and the "
                               "measured one where the calibration had fascicle data); dotted: "
                               "the optimal length."}


def make_all(outdir, plt):
    fit_path = os.path.join(outdir, "fit.csv")
    cal_path = os.path.join(outdir, "calibration.json")
    if not os.path.isfile(fit_path) or not os.path.isfile(cal_path):
        fail(f"{outdir} is not a calibration output (needs fit.csv and calibration.json)", 2)
    cols = read_fit(fit_path)
    with open(cal_path) as f:
        cal = json.load(f)
    strides = by_stride(cols)

    def draw(folder):
        for stem, figure in (("moment_fit", fig_moment_fit),
                             ("fascicle_strain", fig_fascicle_strain)):
            fig = figure(plt, cols, cal, strides)
            save(fig, folder, stem)
            plt.close(fig)
        return report_html(cal, CAPTIONS)

    plot_common.replace_figures(outdir, draw)
    print(f"{PROG}: wrote {os.path.join(outdir, 'figures')}/ ({', '.join(STEMS)}; "
          f"{'svg and png' if plot_common.Request.svg else 'png'}) "
          f"and {os.path.join(outdir, 'report.html')}")


def main(argv):
    outdir, quiet_deps = parse_command_line(PROG, "plot_calibration.py", argv)
    imported = import_matplotlib(PROG, quiet_deps)
    if imported is None:
        return MISSING_MATPLOTLIB_EXIT
    plt = imported[1]
    try:
        make_all(os.path.abspath(outdir), plt)
    except OSError as e:
        fail(str(e), 1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
