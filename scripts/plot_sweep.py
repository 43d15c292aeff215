#!/usr/bin/python3
"""Figures and an HTML report of one `exotendon sweep` or `exotendon forward` output folder (§10);
the report's page is written by scripts/sweep_report.py.

Usage:  /usr/bin/python3 scripts/plot_sweep.py [--quiet-missing-deps] [--svg] [--] OUTDIR

Reads OUTDIR/summary.csv, strides.csv, summary.json and series/stride<S>_k<I>_<K>.csv (a forward
run's series/stride<S>_k<I>_<K>_n<R>.csv, R the stride in a row: R = 1 is shown) and writes
  OUTDIR/figures/<stem>.png (<stem>.svg too with --svg) for the stems
      moments, peak_forces, fascicle_strain, powers, positive_work, activation_cost
  and, when the sweep priced the compensation by the modelled dorsiflexor
  (--compensation muscle, §12), also
      dorsiflexor
  and, when summary.csv has the soleus's and gastrocnemius's columns (--triceps split, §13.2),
      triceps  (scripts/plot_triceps.py)
  OUTDIR/report.html  (one offline page: inputs, model, clutch times, sweet spot, warnings,
                       flags, every figure, links to the numerical outputs)
The figures are drawn into a temporary folder beside figures/ and swapped in only when all of
them are complete, so a failed run leaves the previous set (or none) untouched.

Time-series figures show the first stride of the sweep (its number is in the caption); the
versus-stiffness figures show the mean over strides with ± 1 SD error bars when several
strides were analysed. Every plotted artist carries an SVG id (gid; --svg) so that tests can
count the series of a figure:  line_*  data lines,  fill_*  shaded areas,  errorbar_*  error bars,
clutch_*  clutch engage/disengage markers,  ref_*  reference lines,  sweetspot  the marker.

Reruns give byte-identical files (fixed svg.hashsalt, no dates, no software stamps).

Exit codes: 0 ok; 2 bad usage, or OUTDIR is not a sweep output (the message names what is
missing); 3 matplotlib/numpy cannot be imported by this interpreter (with
--quiet-missing-deps nothing is printed: the calling program prints the message); 1 other
failures.
"""

import json
import math
import os
import re
import sys

import plot_common
import plot_triceps
from sweep_report import report_html

# matplotlib, pyplot and numpy, bound by plot_common.starter() once imported
matplotlib = plt = np = None
PROG = "exotendon plot"
FIGURE_STEMS = ("moments", "peak_forces", "fascicle_strain", "powers", "positive_work",
                "activation_cost")
# the stiffnesses (fractions of K_SEE) shown in the moment figure: the nearest grid points
MOMENT_TARGETS = (0.0, 0.2, 0.5, 0.9)
# at most this many stiffnesses in a time-series figure (evenly picked from a finer grid)
MAX_TIME_SERIES = 21


class NotASweep(Exception):
    """The folder lacks a file or a column a sweep output has (exit code 2)."""


def fail(message, code):
    plot_common.fail(PROG, message, code)


# ----------------------------------------------------------------------------------------------
# reading the folder


def read_table(path):
    """A CSV file as {column: list of floats} (numbers; empty cells become NaN)."""
    def number(cell, name, line):
        try:
            return float(cell) if cell.strip() else math.nan
        except ValueError:
            raise NotASweep(f"{path}:{line}, column {name}: not a number: {cell!r}")

    return plot_common.read_columns(path, NotASweep, number)


def read_series_table(path):
    """A series file as {column: float array}, numpy converting a column at a time (the files
    are large); a file it cannot convert so (a row of another length, an empty or bad cell) is
    read again by read_table, whose values are the same and whose error names the cell."""
    header, rows = plot_common.read_rows(path, NotASweep)
    rows = [row for row in rows if row]
    if all(len(row) == len(header) for row in rows):
        try:
            return {name: np.array(cells, dtype=float)
                    for name, cells in zip(header, zip(*rows))}
        except ValueError:
            pass
    return {name: np.asarray(values, dtype=float) for name, values in read_table(path).items()}


def need_columns(table, names, where):
    missing = [n for n in names if n not in table]
    if missing:
        raise NotASweep(f"{where} lacks the column(s) {', '.join(missing)}")


# series/stride<S>_k<I>_<K>.csv: stride number, grid index (the row of summary.csv), value
SERIES_NAME = re.compile(r"^stride(\d+)_k(\d+)_(-?[0-9.]+)(?:_n(\d+))?\.csv$")

SERIES_COLUMNS = ("time", "pf_moment_total_Nm", "exo_moment_Nm", "pf_moment_mtu_Nm",
                  "df_moment_mtu_Nm", "moment_arm_m", "fascicle_length_m", "mtu_force_N",
                  "ce_passive_force_N", "ce_active_force_N", "activation", "mtu_power_W",
                  "ce_power_W", "see_power_W")

SUMMARY_COLUMNS = ("k_frac", "n_strides", "peak_total_force_N", "peak_exo_force_N",
                   "peak_ce_active_force_N", "peak_ce_passive_force_N", "int_activation",
                   "w_pos_mtu_J", "w_pos_ce_J", "w_pos_see_J", "w_pos_exo_J", "w_met_J",
                   "w_comp_J", "w_total_J")


class Sweep:
    """Everything read from one output folder."""

    def __init__(self, outdir):
        self.outdir = outdir
        if not os.path.isdir(outdir):
            raise NotASweep(f"{outdir} is not a folder")
        series_dir = os.path.join(outdir, "series")
        missing = [name for name in ("summary.csv", "strides.csv", "summary.json")
                   if not os.path.isfile(os.path.join(outdir, name))]
        if not os.path.isdir(series_dir):
            missing.append("series/")
        if missing:
            raise NotASweep(f"{outdir} is not a sweep output folder: missing "
                            + ", ".join(missing))
        try:
            with open(os.path.join(outdir, "summary.json")) as f:
                self.info = json.load(f)
        except ValueError as e:
            raise NotASweep(f"{os.path.join(outdir, 'summary.json')}: not valid JSON ({e})")
        # a forward simulation's folder (exotendon forward) has the sweep's tables and series
        self.forward = self.info.get("program") == "exotendon forward"
        options = self.info.get("options") or {}
        self.strides_in_a_row = int(options.get("strides_in_a_row", 1)) if self.forward else 1
        for key in ("strides", "model", "sweet_spot"):
            if key not in self.info:
                raise NotASweep(f"summary.json lacks '{key}'")
        self.summary = read_table(os.path.join(outdir, "summary.csv"))
        need_columns(self.summary, SUMMARY_COLUMNS, "summary.csv")
        self.strides_table = read_table(os.path.join(outdir, "strides.csv"))
        self.k = self.summary["k_frac"]
        if not self.k:
            raise NotASweep("summary.csv has no rows")
        self.i0 = min(range(len(self.k)), key=lambda i: abs(self.k[i]))
        if abs(self.k[self.i0]) > 1e-9:
            raise NotASweep("summary.csv has no row for K_EXO = 0")
        self.n_strides = int(round(max(self.summary["n_strides"])))
        try:
            self.l_ce0 = float(self.info["model"]["muscle"]["optimal_fascicle_length_m"])
        except (KeyError, TypeError, ValueError):
            raise NotASweep("summary.json lacks model.muscle.optimal_fascicle_length_m")
        self.k_see = float(self.info.get("tendon_stiffness_N_per_m")
                           or self.info["model"]["muscle"]["tendon_stiffness_N_per_m"])
        # rotational stiffness per % K_SEE: K_SEE * rbar^2 / 100
        arm = self.info.get("mean_moment_arm_m")
        if arm is None:
            ks = [(k, r) for k, r in zip(self.k, self.summary.get("k_rot_Nm_per_rad", []))
                  if k > 0]
            self.nm_per_rad_per_pct = ks[0][1] / (100 * ks[0][0]) if ks else math.nan
        else:
            self.nm_per_rad_per_pct = self.k_see * float(arm) ** 2 / 100
        # the series shown in time-series figures: the first stride's
        self.stride_info = self.info["strides"][0] if self.info["strides"] else None
        if self.stride_info is None:
            raise NotASweep("summary.json lists no strides")
        self.stride_no = int(self.stride_info.get("stride", 1))
        found = {}
        for name in sorted(os.listdir(series_dir)):
            m = SERIES_NAME.match(name)
            if m and int(m.group(1)) == self.stride_no and int(m.group(4) or 1) == 1:
                found[int(m.group(2))] = (m.group(3), os.path.join(series_dir, name))
        self.series_files = []
        for i, k in enumerate(self.k):
            if i not in found:
                raise NotASweep(f"series/ lacks the series of stride {self.stride_no} at grid "
                                f"point {i} (k = {k:g}): stride{self.stride_no}_k{i:02d}_*"
                                f"{'_n1' if self.forward else ''}.csv")
            text, path = found[i]
            decimals = len(text.split(".")[1]) if "." in text else 0
            if abs(float(text) - k) > 0.51 * 10.0 ** -decimals:
                raise NotASweep(f"{path} is named for k = {text}, but row {i} of summary.csv "
                                f"has k = {k:g}")
            self.series_files.append(path)
        self._series = {}

    def series(self, i):
        """Time series of the shown stride at grid index i, with the column 'pct' added."""
        if i not in self._series:
            path = self.series_files[i]
            s = read_series_table(path)
            need_columns(s, SERIES_COLUMNS, path)
            t0 = float(self.stride_info.get("start_time_s", s["time"][0]))
            duration = float(self.stride_info.get("duration_s") or
                             (s["time"][-1] - s["time"][0]))
            s["pct"] = (s["time"] - t0) / duration * 100.0
            self._series[i] = s
        return self._series[i]

    def column(self, name):
        return np.asarray(self.summary[name], dtype=float)

    def sd(self, name):
        """SD column of a field (zeros when the folder has none or one stride)."""
        values = self.summary.get(name + "_sd")
        if values is None or self.n_strides < 2:
            return np.zeros(len(self.k))
        return np.nan_to_num(np.asarray(values, dtype=float))

    def pct(self):
        return np.asarray(self.k, dtype=float) * 100.0

    def clutch_pcts(self):
        """Engage and disengage of the shown stride as stride % (None where absent); of a forward
        run, those of the data's stride (where a prescribed clutch acts)."""
        clutch = self.stride_info.get("clutch") or self.stride_info.get("clutch_data") or {}
        out = []
        for key in ("engage", "disengage"):
            event = clutch.get(key)
            out.append(None if not event or event.get("percent") is None
                       else float(event["percent"]))
        return out

    def time_series_indices(self):
        n = len(self.k)
        if n <= MAX_TIME_SERIES:
            return list(range(n))
        picks = sorted({int(round(j * (n - 1) / (MAX_TIME_SERIES - 1)))
                        for j in range(MAX_TIME_SERIES)})
        return picks


# ----------------------------------------------------------------------------------------------
# figures

K_LABEL = r"$K_\mathrm{EXO}$ (% $K_\mathrm{SEE}$)"
STRIDE_LABEL = "% stride"




def stiffness_colours(sweep):
    """A sequential colormap (viridis without its palest yellow) over the K_EXO grid."""
    cmap = matplotlib.colors.ListedColormap(
        matplotlib.cm.get_cmap("viridis")(np.linspace(0.0, 0.88, 256)), name="viridis_dark")
    kmax = max(sweep.pct())
    kmax = kmax if kmax > 1e-6 else 100.0  # a grid of K_EXO = 0 alone
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=kmax)
    return cmap, norm


def add_colourbar(fig, axes, cmap, norm):
    sm = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    sm.set_array([])
    bar = fig.colorbar(sm, ax=axes, pad=0.02, fraction=0.05, aspect=30)
    bar.set_label(K_LABEL)
    return bar


def mark_clutch(ax, sweep, tag, label=False):
    engage, disengage = sweep.clutch_pcts()
    for name, pct in (("engage", engage), ("disengage", disengage)):
        if pct is None:
            continue
        ax.axvline(pct, color="0.35", linestyle=":", linewidth=1.0, zorder=1,
                   gid=f"clutch_{name}_{tag}",
                   label=("clutch engage / disengage" if label and name == "engage" else None))


def clutch_caption(sweep):
    engage, disengage = sweep.clutch_pcts()
    parts = []
    if engage is not None:
        parts.append(f"engages at {engage:.1f} %")
    if disengage is not None:
        parts.append(f"disengages at {disengage:.1f} %")
    else:
        parts.append("stays engaged to the end of the stride")
    whose = "the data's clutch (a free ankle's may differ, events.csv)" if sweep.forward \
        else "the clutch"
    return f"Dotted vertical lines: {whose} " + " and ".join(parts) + " of the stride."


def stride_caption(sweep):
    if sweep.strides_in_a_row > 1:
        return (f"Time series of stride {sweep.stride_no}, the first of the "
                f"{sweep.strides_in_a_row} simulated in a row.")
    if sweep.n_strides > 1:
        return (f"Time series of stride {sweep.stride_no} (of {sweep.n_strides} strides "
                f"analysed).")
    return f"Time series of stride {sweep.stride_no}."


def secondary_k_axis(ax, sweep):
    """Top axis: the same stiffness as rotational stiffness K_EXO·r̄² (N·m/rad)."""
    c = sweep.nm_per_rad_per_pct
    if not (c > 0 and math.isfinite(c)):
        return
    top = ax.secondary_xaxis("top", functions=(lambda x: x * c, lambda y: y / c))
    top.set_xlabel(r"$K_\mathrm{EXO}\,\bar r^{2}$ (N·m/rad)")


def versus_k(ax, sweep, x, y, sd, name, dodge=0.0, **style):
    """A versus-stiffness series: a line with markers, ± SD error bars when several strides
    (shifted sideways by `dodge` % K_SEE so that the bars of different series do not hide each
    other)."""
    if sweep.n_strides > 1:
        container = ax.errorbar(np.asarray(x) + dodge, y, yerr=sd, capsize=2.5, elinewidth=0.9, markersize=4,
                                **style)
        container.lines[0].set_gid(f"line_{name}")
        for collection in container.lines[2]:
            collection.set_gid(f"errorbar_{name}")
    else:
        (line,) = ax.plot(x, y, markersize=4, **style)
        line.set_gid(f"line_{name}")


def dodges(sweep, n):
    """Sideways shifts (% K_SEE) of n series with error bars: a fifth of the grid step."""
    if sweep.n_strides < 2 or len(sweep.k) < 2:
        return [0.0] * n
    step = 100 * min(abs(b - a) for a, b in zip(sweep.k, sweep.k[1:]) if b != a)
    width = 0.2 * step
    return [width * (j - (n - 1) / 2) / max(n - 1, 1) for j in range(n)]


def panel_letters(fig, panels):
    """Panel labels at one height along the top of the figure, each above its panel's left edge
    (titles would sit at different heights when only some panels have a top axis). The layout
    leaves a band of 0.28 in at the top for them."""
    fig.get_layout_engine().set(rect=(0, 0, 1, 1 - 0.28 / fig.get_figheight()))
    fig.get_layout_engine().execute(fig)  # the layout alone, to find the panels' edges
    renderer = fig.canvas.get_renderer()
    to_fig = fig.transFigure.inverted()
    for ax, text in panels:
        x0 = to_fig.transform(ax.get_tightbbox(renderer).p0)[0]
        fig.text(max(x0, 0.005), 0.995, text, ha="left", va="top", fontsize=9.5,
                 fontweight="bold")


def k_limits(x):
    """x range of a versus-stiffness axis (% K_SEE), with a margin for markers and error bars."""
    low, high = min(x), max(x)
    if high - low < 1e-6:  # one stiffness only
        low, high = min(low, 0.0), max(high, 100.0)
    margin = 0.02 * (high - low)
    return low - margin, high + margin


def zero_bottom(ax, sweep):
    """y axis from 0 (for quantities that are never negative), unless error bars reach below."""
    low = ax.get_ylim()[0]
    ax.set_ylim(bottom=0 if sweep.n_strides < 2 or low >= 0 else low)


def legend_below(ax, ncol, offset=-0.17):
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, offset), ncol=ncol, handlelength=2.4,
              columnspacing=1.4)


def sd_caption(sweep):
    if sweep.n_strides > 1:
        return (f"Mean ± 1 SD over {sweep.n_strides} strides (error bars; the series are "
                f"shifted slightly sideways so that their bars stay apart).")
    return "One stride (no error bars)."


def fig_moments(sweep):
    picks = []
    for target in MOMENT_TARGETS:
        i = min(range(len(sweep.k)), key=lambda j: abs(sweep.k[j] - target))
        if i not in picks:
            picks.append(i)
    ncols = 2 if len(picks) > 1 else 1
    nrows = (len(picks) + ncols - 1) // ncols
    fig = plt.figure(figsize=(7.4, 2.5 * nrows + 0.7), layout="constrained")
    grid = fig.add_gridspec(nrows + 1, ncols, height_ratios=[1] * nrows + [0.16])
    axes = []
    for n, i in enumerate(picks):
        ax = fig.add_subplot(grid[n // ncols, n % ncols],
                             sharex=axes[0] if axes else None, sharey=axes[0] if axes else None)
        axes.append(ax)
        s = sweep.series(i)
        x = s["pct"]
        r = s["moment_arm_m"]
        active_force = s["ce_active_force_N"]
        # the passive part is the parallel element's force, but never more than what the MTU
        # carries: where the muscle is passively over-stretched (a = 0) the biological moment is
        # pf_moment_mtu, and the excess is a deviation that the report lists.
        passive_force = np.minimum(s["ce_passive_force_N"],
                                   np.maximum(s["mtu_force_N"] - active_force, 0.0))
        active = active_force * r
        passive = passive_force * r
        tag = f"k{sweep.k[i]:.3f}"
        ax.fill_between(x, 0.0, active, color="#e6862e", alpha=0.45, linewidth=0,
                        label="biological: CE active", gid=f"fill_active_{tag}")
        ax.fill_between(x, active, active + passive, color="#5b9bd5", alpha=0.45,
                        linewidth=0, label="biological: CE passive", gid=f"fill_passive_{tag}")
        ax.fill_between(x, 0.0, -s["df_moment_mtu_Nm"], color="#c0392b", alpha=0.35,
                        linewidth=0, hatch="////", edgecolor="#c0392b",
                        label="compensatory DF moment (drawn negative)",
                        gid=f"fill_compensation_{tag}")
        ax.plot(x, s["pf_moment_total_Nm"], color="black", linewidth=1.6,
                label="total PF moment (data)", gid=f"line_total_{tag}")
        ax.plot(x, s["pf_moment_mtu_Nm"], color="#7f3f00", linewidth=1.1, linestyle="--",
                label="biological PF moment (MTU)", gid=f"line_biological_{tag}")
        ax.plot(x, s["exo_moment_Nm"], color="#2a9d8f", linewidth=1.6,
                label="exoskeleton moment", gid=f"line_exo_{tag}")
        ax.axhline(0.0, color="0.5", linewidth=0.6, zorder=0, gid=f"ref_zero_{tag}")
        mark_clutch(ax, sweep, tag, label=(n == 0))
        kn = sweep.k[i] * sweep.k_see * 1e-3
        ax.set_title(f"$K_\\mathrm{{EXO}}$ = {100 * sweep.k[i]:.0f} % $K_\\mathrm{{SEE}}$ "
                     f"({kn:.0f} N/mm, {100 * sweep.k[i] * sweep.nm_per_rad_per_pct:.0f} N·m/rad)")
        ax.set_xlim(0, 100)
        if n % ncols == 0:
            ax.set_ylabel("ankle moment (N·m)\nplantarflexion +")
        if n // ncols == nrows - 1 or n + ncols >= len(picks):
            ax.set_xlabel(STRIDE_LABEL)
    legend_ax = fig.add_subplot(grid[nrows, :])
    legend_ax.axis("off")
    handles, labels = axes[0].get_legend_handles_labels()
    legend_ax.legend(handles, labels, loc="center", ncol=3, handlelength=2.2)
    caption = (stride_caption(sweep) + " Total PF moment: the plantarflexion moment the data "
               "demand (max(0, m_PF)); exoskeleton moment m_EXO; biological PF moment "
               "m_PF,mtu = what the plantarflexor MTU supplies, split into the moment of the "
               "CE active force (orange) and of the CE passive force (blue, capped at the MTU "
               "force where the muscle is passively over-stretched); red hatched: compensatory "
               "dorsiflexor moment m_DF,mtu where m_EXO exceeds the demand. "
               + clutch_caption(sweep))
    return fig, caption


def fig_peak_forces(sweep):
    fig, ax = plt.subplots(figsize=(5.6, 4.0), layout="constrained")
    ref = sweep.column("peak_total_force_N")[sweep.i0]
    x = sweep.pct()
    series = (("total", "peak_total_force_N", "total (MTU + EXO)", "black", "o", "-"),
              ("exo", "peak_exo_force_N", "exoskeleton", "#2a9d8f", "s", "-"),
              ("ce_active", "peak_ce_active_force_N", "CE active", "#e6862e", "^", "-"),
              ("ce_passive", "peak_ce_passive_force_N", "CE passive", "#5b9bd5", "v", "--"))
    for (name, column, label, colour, marker, ls), dx in zip(series, dodges(sweep, len(series))):
        versus_k(ax, sweep, x, sweep.column(column) / ref, sweep.sd(column) / ref, name,
                 dodge=dx, color=colour, marker=marker, linestyle=ls, label=label)
    ax.set_xlabel(K_LABEL)
    ax.set_ylabel("peak force / peak total force at $K_\\mathrm{EXO}$ = 0")
    ax.set_xlim(*k_limits(x))
    zero_bottom(ax, sweep)
    secondary_k_axis(ax, sweep)
    legend_below(ax, 4)
    caption = (f"Peak forces per stride versus exoskeleton stiffness, normalised to the peak "
               f"total force without exoskeleton ({ref:.0f} N). " + sd_caption(sweep))
    return fig, caption


def time_series_figure(sweep, panels, ylabels, titles, height):
    """One panel per entry of `panels` (functions of a series giving y), one line per K_EXO."""
    cmap, norm = stiffness_colours(sweep)
    fig, axes = plt.subplots(len(panels), 1, figsize=(6.4, height), sharex=True,
                             layout="constrained", squeeze=False)
    axes = axes[:, 0]
    for p, (ax, get) in enumerate(zip(axes, panels)):
        for i in sweep.time_series_indices():
            s = sweep.series(i)
            ax.plot(s["pct"], get(s), color=cmap(norm(100 * sweep.k[i])), linewidth=1.1,
                    gid=f"line_p{p}_k{sweep.k[i]:.3f}")
        mark_clutch(ax, sweep, f"p{p}")
        ax.set_ylabel(ylabels[p])
        if titles:
            ax.set_title(titles[p], loc="left")
        ax.set_xlim(0, 100)
    axes[-1].set_xlabel(STRIDE_LABEL)
    add_colourbar(fig, list(axes), cmap, norm)
    return fig, axes


def subsample_caption(sweep):
    n = len(sweep.time_series_indices())
    if n < len(sweep.k):
        return f" {n} of the {len(sweep.k)} stiffnesses of the grid are shown."
    return ""


def fig_fascicle_strain(sweep):
    fig, axes = time_series_figure(sweep, [lambda s: s["fascicle_length_m"] / sweep.l_ce0],
                                   [r"fascicle length $L_\mathrm{CE}/L_\mathrm{CE0}$"], None,
                                   3.6)
    axes[0].axhline(1.0, color="0.2", linewidth=0.9, linestyle="--", zorder=1,
                    gid="ref_optimal_length", label=r"$L_\mathrm{CE0}$ (optimal length)")
    axes[0].legend(loc="best")
    caption = (stride_caption(sweep) + f" Fascicle (CE) length normalised to the optimal "
               f"fascicle length L_CE0 = {1000 * sweep.l_ce0:.2f} mm (dashed line at 1.0), one "
               f"line per exoskeleton stiffness. " + clutch_caption(sweep)
               + subsample_caption(sweep))
    return fig, caption


def fig_powers(sweep):
    fig, axes = time_series_figure(
        sweep, [lambda s: s["mtu_power_W"], lambda s: s["see_power_W"],
                lambda s: s["ce_power_W"]],
        ["power (W)"] * 3, ["MTU", "SEE (tendon)", "CE (fascicles)"], 6.4)
    for p, ax in enumerate(axes):
        ax.axhline(0.0, color="0.5", linewidth=0.6, zorder=0, gid=f"ref_zero_p{p}")
    caption = (stride_caption(sweep) + " Mechanical power of the plantarflexor muscle-tendon "
               "unit, its series elastic element and its contractile element (force × "
               "shortening velocity: positive = energy delivered), one line per exoskeleton "
               "stiffness. " + clutch_caption(sweep) + subsample_caption(sweep))
    return fig, caption


def fig_positive_work(sweep):
    fig, ax = plt.subplots(figsize=(5.6, 4.0), layout="constrained")
    x = sweep.pct()
    series = (("ce", "w_pos_ce_J", "CE (fascicles)", "#e6862e", "^", "-"),
              ("see", "w_pos_see_J", "SEE (tendon)", "#5b9bd5", "v", "-"),
              ("mtu", "w_pos_mtu_J", "MTU", "black", "o", "-"),
              ("exo", "w_pos_exo_J", "exoskeleton", "#2a9d8f", "s", "--"))
    for (name, column, label, colour, marker, ls), dx in zip(series, dodges(sweep, len(series))):
        versus_k(ax, sweep, x, sweep.column(column), sweep.sd(column), name, dodge=dx,
                 color=colour, marker=marker, linestyle=ls, label=label)
    ax.set_xlabel(K_LABEL)
    ax.set_ylabel("positive work per stride (J)")
    ax.set_xlim(*k_limits(x))
    zero_bottom(ax, sweep)
    secondary_k_axis(ax, sweep)
    legend_below(ax, 4)
    caption = ("Positive mechanical work per stride, W⁺ = ∫max(P, 0) dt, of the contractile "
               "element, the tendon, the whole MTU and the exoskeleton spring, versus "
               "exoskeleton stiffness. " + sd_caption(sweep))
    return fig, caption


def fig_dorsiflexor(sweep):
    """The modelled dorsiflexor (§12) versus stiffness: its activation and its cost."""
    fig = plt.figure(figsize=(9.2, 4.0), layout="constrained")
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 0.2])
    ax_a = fig.add_subplot(grid[0, 0])
    ax_c = fig.add_subplot(grid[0, 1])
    x = sweep.pct()
    series_a = (("df_int_activation", "df_int_activation", "∫$a_\\mathrm{DF}$ dt [s]",
                 "#7b5ea7", "D", "-"),
                ("df_peak_activation", "df_peak_activation", "peak $a_\\mathrm{DF}$",
                 "#2e86c1", "s", "--"))
    for (name, column, label, colour, marker, ls), dx in zip(series_a, dodges(sweep, 2)):
        versus_k(ax_a, sweep, x, sweep.column(column), sweep.sd(column), name, dodge=dx,
                 color=colour, marker=marker, linestyle=ls, label=label)
    ax_a.set_xlabel(K_LABEL)
    ax_a.set_ylabel("dorsiflexor activation")
    ax_a.set_xlim(*k_limits(x))
    ax_a.set_ylim(bottom=0)
    ax_a.legend(loc="upper left", fontsize=7.5)
    model = sweep.info.get("inputs", {}).get("metabolics", "minetti-alexander")
    series_c = (("df_w_met", "df_w_met_J", f"dorsiflexor cost $W_\\mathrm{{met,DF}}$ ({model})",
                 "#1e8449", "^", "-"),
                ("w_comp_muscle", "w_comp_muscle_J",
                 "$W_\\mathrm{comp}$ = $W_\\mathrm{met,DF}(K) - W_\\mathrm{met,DF}(0)$",
                 "#c0392b", "v", "-"),
                ("w_comp_constant", "w_comp_constant_J", "$W_\\mathrm{comp}$ by the constant C",
                 "#999999", "o", ":"))
    for (name, column, label, colour, marker, ls), dx in zip(series_c, dodges(sweep, 3)):
        versus_k(ax_c, sweep, x, sweep.column(column), sweep.sd(column), name, dodge=dx,
                 color=colour, marker=marker, linestyle=ls, label=label)
    ax_c.set_xlabel(K_LABEL)
    ax_c.set_ylabel("energy per stride [J]")
    ax_c.set_xlim(*k_limits(x))
    legend_ax = fig.add_subplot(grid[1, :])
    legend_ax.axis("off")
    handles, labels = ax_c.get_legend_handles_labels()
    legend_ax.legend(handles, labels, loc="center", ncol=3, handlelength=2.4, fontsize=7.5)
    secondary_k_axis(ax_a, sweep)
    secondary_k_axis(ax_c, sweep)
    panel_letters(fig, ((ax_a, "A  dorsiflexor activation versus stiffness"),
                        (ax_c, "B  dorsiflexor cost and the compensation's price")))
    w_df0 = sweep.column("df_w_met_J")[sweep.i0]
    caption = ("The modelled dorsiflexor (tibialis anterior with the toe extensors, lumped) "
               "replayed on its demand, the data's own dorsiflexing moment plus the "
               "compensation. A: its integrated and peak activation. B: its metabolic cost "
               f"({model}; {w_df0:.2f} J per stride without exoskeleton), the compensation "
               "priced as its extra cost (which drives the total here) and, for comparison, "
               "priced by the constant C of the paper. " + sd_caption(sweep))
    return fig, caption


def fig_activation_cost(sweep):
    cmap, norm = stiffness_colours(sweep)
    fig = plt.figure(figsize=(9.2, 4.6), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=[1.05, 1], height_ratios=[1, 0.17])
    ax_a = fig.add_subplot(grid[0, 0])
    ax_c = fig.add_subplot(grid[0, 1])
    for i in sweep.time_series_indices():
        s = sweep.series(i)
        ax_a.plot(s["pct"], s["activation"], color=cmap(norm(100 * sweep.k[i])), linewidth=1.1,
                  gid=f"line_activation_k{sweep.k[i]:.3f}")
    mark_clutch(ax_a, sweep, "activation")
    ax_a.set_xlim(0, 100)
    ax_a.set_ylim(bottom=0)
    ax_a.set_xlabel(STRIDE_LABEL)
    ax_a.set_ylabel("activation $a$")
    cax = ax_a.inset_axes([1.03, 0.0, 0.035, 1.0])
    cax.grid(False)
    sm = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    sm.set_array([])
    fig.colorbar(sm, cax=cax).set_label(K_LABEL)

    x = sweep.pct()
    w0 = sweep.column("w_total_J")[sweep.i0]
    a0 = sweep.column("int_activation")[sweep.i0]
    series = (("int_activation", "int_activation", a0, "integrated activation ∫a dt",
               "#7b5ea7", "D", ":"),
              ("w_met", "w_met_J", w0, "metabolic cost, PF only ($W_\\mathrm{met}$)",
               "#e6862e", "^", "--"),
              ("w_comp", "w_comp_J", w0, "compensation ($W_\\mathrm{comp}$)", "#c0392b", "v",
               "--"),
              ("w_total", "w_total_J", w0, "total ($W_\\mathrm{met} + W_\\mathrm{comp}$)",
               "black", "o", "-"))
    for (name, column, ref, label, colour, marker, ls), dx in zip(series,
                                                                 dodges(sweep, len(series))):
        ref = ref if ref else math.nan
        versus_k(ax_c, sweep, x, sweep.column(column) / ref, sweep.sd(column) / ref, name,
                 dodge=dx, color=colour, marker=marker, linestyle=ls, label=label)
    spot = (sweep.info.get("sweet_spot") or {})
    best = (spot.get("refined") if spot.get("parabolic_refinement") else None) or spot.get("grid")
    if best and best.get("percent_k_see") is not None:
        sx = float(best["percent_k_see"])
        sy = float(best["cost_relative_to_no_exo"])
        (marker,) = ax_c.plot([sx], [sy], marker="*", markersize=13, color="#d4a017",
                              markeredgecolor="black", markeredgewidth=0.7, linestyle="none",
                              zorder=5, label="sweet spot", gid="sweetspot")
        kind = "refined" if spot.get("parabolic_refinement") and spot.get("refined") else "grid"
        marker.set_label(f"sweet spot ({kind}): {float(best['k_rot_Nm_per_rad']):.0f} N·m/rad, "
                         f"{sx:.1f} % $K_\\mathrm{{SEE}}$")
        ax_c.annotate(f"{float(best['k_rot_Nm_per_rad']):.0f} N·m/rad\n"
                      f"{sx:.1f} % $K_\\mathrm{{SEE}}$", xy=(sx, sy), xytext=(0, 12),
                      textcoords="offset points", ha="center", va="bottom", fontsize=7.5,
                      bbox=dict(boxstyle="round,pad=0.2", facecolor="white", edgecolor="none",
                                alpha=0.8))
    ax_c.set_xlabel(K_LABEL)
    ax_c.set_ylabel("relative to no exoskeleton")
    ax_c.set_xlim(*k_limits(x))
    low, high = ax_c.get_ylim()
    ax_c.set_ylim(min(low, 0.0), max(high, 1.05) + 0.08 * (high - low))
    legend_ax = fig.add_subplot(grid[1, :])
    legend_ax.axis("off")
    handles, labels = ax_c.get_legend_handles_labels()
    order = sorted(range(len(labels)), key=lambda j: labels[j].startswith("sweet spot"))
    legend_ax.legend([handles[j] for j in order], [labels[j] for j in order], loc="center",
                     ncol=3, handlelength=2.4, columnspacing=1.6)
    secondary_k_axis(ax_c, sweep)
    panel_letters(fig, ((ax_a, "A  activation over the stride"),
                        (ax_c, "B  activation and metabolic cost versus stiffness")))
    caption = (stride_caption(sweep).replace("Time series", "A: activation over the stride")
               + " " + clutch_caption(sweep) + " B: integrated activation normalised to its "
               "value without exoskeleton; metabolic cost of the plantarflexors (W_met), of the "
               "compensating dorsiflexors (W_comp) and their total, each divided by the total "
               f"cost without exoskeleton ({w0:.2f} J per stride). " + sd_caption(sweep)
               + " Star: the sweet spot (minimum mean total cost"
               + (", parabolic refinement" if spot.get("parabolic_refinement") else "")
               + ("; at the edge of the grid" if spot.get("at_grid_edge") else "") + ")."
               + subsample_caption(sweep))
    return fig, caption


FIGURES = {
    "moments": ("Ankle moments over the stride", fig_moments),
    "peak_forces": ("Peak forces versus stiffness", fig_peak_forces),
    "fascicle_strain": ("Fascicle strain over the stride", fig_fascicle_strain),
    "powers": ("Mechanical powers over the stride", fig_powers),
    "positive_work": ("Positive work versus stiffness", fig_positive_work),
    "activation_cost": ("Activation and metabolic cost", fig_activation_cost),
    "dorsiflexor": ("The modelled dorsiflexor versus stiffness", fig_dorsiflexor),
    "triceps": ("Soleus, gastrocnemius and the knee versus stiffness",
                lambda sweep: plot_triceps.fig_triceps(plt, sweep)),
}


# the report's headline figure
HEADLINE_FIGURE = "activation_cost"
# the figures that take longest to draw, slowest first (panel letters need a layout of their own)
SLOW_FIGURES = ("activation_cost", "dorsiflexor", "moments", "powers")


def figure_stems(sweep):
    """The figures of this folder: the dorsiflexor's too when it priced the compensation."""
    muscle = sweep.info.get("inputs", {}).get("compensation") == "muscle"
    split = plot_triceps.has_columns(sweep)  # --triceps split (§13.2)
    return FIGURE_STEMS + (("dorsiflexor",) if muscle else ()) + (("triceps",) if split else ())


# ----------------------------------------------------------------------------------------------


def make_all(outdir):
    sweep = Sweep(outdir)

    def draw(folder):
        # the slowest figures first, so that the workers finish at about the same time
        order = sorted(figure_stems(sweep), key=lambda stem: SLOW_FIGURES.index(stem)
                       if stem in SLOW_FIGURES else len(SLOW_FIGURES))
        captions = plot_common.draw_figures(plt, folder, order,
                                            lambda stem: FIGURES[stem][1](sweep))
        # the headline figure (the sweet spot on the cost curve) first
        shown = sorted(figure_stems(sweep), key=lambda stem: stem != HEADLINE_FIGURE)
        return report_html(sweep, [(stem, FIGURES[stem][0], captions[stem]) for stem in shown])

    plot_common.replace_figures(outdir, draw)


def main(argv):
    return plot_common.run(PROG, "plot_sweep.py", argv, plot_common.starter(globals()), make_all,
                           NotASweep)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
