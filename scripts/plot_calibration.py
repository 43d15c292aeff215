#!/usr/bin/python3
"""Figures of one `exotendon calibrate` output folder (docs/calibration.md).

Usage:  /usr/bin/python3 scripts/plot_calibration.py [--quiet-missing-deps] [--] OUTDIR

Reads OUTDIR/fit.csv and OUTDIR/calibration.json and writes OUTDIR/figures/<stem>.svg and .png
for the stems
    moment_fit       measured (max(0, m_PF)) and model plantarflexion moment over the stride,
                     with the fitted activation on a second axis
    fascicle_strain  model fascicle strain L_CE/L_CE0 over the stride (and the measured one when
                     the calibration had fascicle data), the optimum L_CE0 as a reference line
One line per stride (stride phase 0-100 %). Figures are drawn into a temporary folder and swapped
in when complete. Reruns give byte-identical files (fixed svg.hashsalt, no dates).

Exit codes: 0 ok; 2 bad usage or OUTDIR is not a calibration output; 3 matplotlib/numpy cannot be
imported by this interpreter (with --quiet-missing-deps nothing is printed); 1 other failures.
"""

import csv
import json
import math
import os
import shutil
import sys

import plot_common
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
    fig.savefig(os.path.join(folder, stem + ".svg"), metadata={"Date": None})
    fig.savefig(os.path.join(folder, stem + ".png"), dpi=120, metadata={"Software": None})


def make_all(outdir, plt):
    fit_path = os.path.join(outdir, "fit.csv")
    cal_path = os.path.join(outdir, "calibration.json")
    if not os.path.isfile(fit_path) or not os.path.isfile(cal_path):
        fail(f"{outdir} is not a calibration output (needs fit.csv and calibration.json)", 2)
    cols = read_fit(fit_path)
    with open(cal_path) as f:
        cal = json.load(f)
    strides = by_stride(cols)
    tmp = os.path.join(outdir, "figures.tmp-%d" % os.getpid())
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)

    def pick(name, idx):
        return [cols[name][i] for i in idx]

    # moment fit
    fig, ax = plt.subplots(figsize=(7, 4))
    ax2 = ax.twinx()
    for k, idx in sorted(strides.items()):
        pct = pick("stride_percent", idx)
        ax.plot(pct, pick("measured_moment", idx), color="black", lw=1.5,
                gid=f"line_measured_{k}", label="measured" if k == min(strides) else None)
        ax.plot(pct, pick("model_moment", idx), color="tab:red", lw=1.2, ls="--",
                gid=f"line_model_{k}", label="model" if k == min(strides) else None)
        ax2.plot(pct, pick("activation", idx), color="tab:blue", lw=0.8, alpha=0.6,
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
    save(fig, tmp, "moment_fit")
    plt.close(fig)

    # fascicle strain
    fig, ax = plt.subplots(figsize=(7, 4))
    has_measured = "measured_fascicle_strain" in cols
    for k, idx in sorted(strides.items()):
        pct = pick("stride_percent", idx)
        ax.plot(pct, pick("fascicle_strain", idx), color="tab:red", lw=1.2,
                gid=f"line_model_{k}", label="model" if k == min(strides) else None)
        if has_measured:
            ax.plot(pct, pick("measured_fascicle_strain", idx), color="black", lw=1.5,
                    gid=f"line_measured_{k}", label="measured" if k == min(strides) else None)
    ax.axhline(1.0, color="grey", lw=0.8, ls=":", gid="ref_optimum")
    ax.set_xlabel("stride [%]")
    ax.set_ylabel("fascicle strain L_CE / L_CE0 [-]")
    ax.set_title("fascicle strain (L_CE0 = %.4g m)"
                 % cal.get("fitted_model", {}).get("optimal_fascicle_length_m", math.nan))
    ax.legend(loc="best", frameon=False)
    fig.tight_layout()
    save(fig, tmp, "fascicle_strain")
    plt.close(fig)

    final_dir = os.path.join(outdir, "figures")
    old = final_dir + ".old-%d" % os.getpid()
    if os.path.exists(final_dir):
        os.rename(final_dir, old)
    os.rename(tmp, final_dir)
    shutil.rmtree(old, ignore_errors=True)
    print(f"{PROG}: wrote {final_dir}/ ({', '.join(STEMS)}; svg and png)")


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
