"""The figure of a `--triceps split` sweep (docs/model.md §13.2, §13.3), drawn by plot_sweep.py
when summary.csv has the soleus's and the gastrocnemius's columns (docs/outputs.md): A each
unit's metabolic cost versus stiffness, B each unit's peak force, C the knee's compensation
W_comp,knee beside the ankle's W_comp. A `forward --triceps split` folder has the units' columns
in strides.csv (`soleus_…`, `gastrocnemius_…`) and no knee compensation: its figure is A and B,
the means over its simulated strides (± SD). Every data line carries an SVG id line_<name>."""

# the columns the figure needs (written only by a split run)
COLUMNS = ("sol_w_met_J", "gas_w_met_J", "sol_peak_force_N", "gas_peak_force_N",
           "w_comp_J", "w_comp_knee_J")
K_LABEL = "exoskeleton stiffness $K_\\mathrm{EXO}$ [% $K_\\mathrm{SEE}$]"
UNITS = (("sol", "soleus", "#1f77b4", "o"), ("gas", "gastrocnemius", "#d62728", "s"))
# a forward folder's strides.csv columns of A and B, by the sweep's unit prefix and quantity
FORWARD_COLUMNS = {("sol", "w_met_J"): "soleus_w_met_J",
                   ("gas", "w_met_J"): "gastrocnemius_w_met_J",
                   ("sol", "peak_force_N"): "soleus_peak_total_force_N",
                   ("gas", "peak_force_N"): "gastrocnemius_peak_total_force_N"}


def has_columns(sweep):
    """True when the folder is a split run's (the units' columns in its summary.csv, or in a
    forward folder's strides.csv)."""
    if getattr(sweep, "forward", False):
        return all(name in sweep.strides_table for name in FORWARD_COLUMNS.values())
    return all(name in sweep.summary for name in COLUMNS)


def _line(ax, x, values, name, **style):
    y, sd = values
    ax.errorbar(x, y, yerr=sd, gid=f"line_{name}", capsize=2, **style)


def _sweep_values(sweep, column):
    return sweep.column(column), sweep.sd(column)


def _forward_values(sweep, column):
    """Mean and SD over a forward folder's simulated strides (strides.csv) at each stiffness."""
    import numpy as np  # here: plot_sweep.py imports this module before it checks for numpy
    k = np.asarray(sweep.strides_table["k_frac"], dtype=float)
    v = np.asarray(sweep.strides_table[column], dtype=float)
    rows = [v[np.abs(k - kk) < 1e-9] for kk in sweep.k]
    return (np.array([r.mean() for r in rows]),
            np.array([r.std(ddof=1) if len(r) > 1 else 0.0 for r in rows]))


def _unit_panels(ax_w, ax_f, x, values):
    """A and B: each unit's W_met and peak force; values(prefix, quantity) gives (mean, SD)."""
    for prefix, label, colour, marker in UNITS:
        _line(ax_w, x, values(prefix, "w_met_J"), f"{prefix}_w_met", color=colour,
              marker=marker, label=label)
        _line(ax_f, x, values(prefix, "peak_force_N"), f"{prefix}_peak_force", color=colour,
              marker=marker, label=label)


def _label(ax, ylabel, title):
    ax.set_xlabel(K_LABEL)
    ax.set_ylabel(ylabel)
    ax.set_title(title, loc="left", fontsize=9)
    ax.legend(fontsize=7.5)


PANEL_A = ("$W_\\mathrm{met}$ per stride [J]", "A  metabolic cost")
PANEL_B = ("peak tendon force [N]", "B  peak force")


def fig_forward_triceps(plt, sweep):
    """A forward folder's soleus vs gastrocnemius (W_met, peak force) versus stiffness. Returns
    (figure, caption)."""
    fig, (ax_w, ax_f) = plt.subplots(1, 2, figsize=(8.0, 3.8), layout="constrained")
    _unit_panels(ax_w, ax_f, sweep.pct(),
                 lambda prefix, q: _forward_values(sweep, FORWARD_COLUMNS[(prefix, q)]))
    _label(ax_w, *PANEL_A)
    _label(ax_f, *PANEL_B)
    mode = (sweep.info.get("options") or {}).get("mode", "prescribed")
    caption = ("The triceps surae as soleus + gastrocnemius simulated forward (docs/model.md "
               f"§8, §13.2; {mode} mode), each unit driven by its split inverse replay's "
               "activation. A: each unit's metabolic cost (strides.csv's <unit>_w_met_J). "
               "B: each unit's peak tendon force. Means over the simulated strides (± SD).")
    return fig, caption


def fig_triceps(plt, sweep):
    """Soleus vs gastrocnemius (W_met, peak force) and the knee's compensation beside the
    ankle's, versus stiffness. Returns (figure, caption)."""
    if getattr(sweep, "forward", False):
        return fig_forward_triceps(plt, sweep)
    fig, (ax_w, ax_f, ax_c) = plt.subplots(1, 3, figsize=(11.5, 3.8), layout="constrained")
    x = sweep.pct()
    _unit_panels(ax_w, ax_f, x, lambda prefix, q: _sweep_values(sweep, f"{prefix}_{q}"))
    _line(ax_c, x, _sweep_values(sweep, "w_comp_J"), "w_comp", color="#7b5ea7", marker="D",
          label="ankle: $W_\\mathrm{comp}$")
    _line(ax_c, x, _sweep_values(sweep, "w_comp_knee_J"), "w_comp_knee", color="#1e8449",
          marker="^", label="knee: $W_\\mathrm{comp,knee}$")
    ax_c.axhline(0, color="#999999", linewidth=0.8, gid="ref_zero")
    for ax, (ylabel, title) in ((ax_w, PANEL_A), (ax_f, PANEL_B),
                                (ax_c, ("compensation per stride [J]", "C  compensation"))):
        _label(ax, ylabel, title)
    inputs = sweep.info.get("inputs", {})
    knee = inputs.get("knee_compensation", "none")
    model = inputs.get("metabolics", "minetti-alexander")
    caption = ("The triceps surae as soleus + gastrocnemius (equal-stress sharing of the "
               "plantarflexion demand, docs/model.md §13.2). A: each unit's metabolic cost "
               f"({model}); their sum is W_met in W_total. B: each unit's peak tendon force. "
               "C: the ankle's compensation W_comp and the knee's W_comp,knee (priced "
               f"'{knee}'; 0 at K_EXO = 0; under 'none' it is not in W_total).")
    return fig, caption
