"""The figure of a `--triceps split` sweep (docs/model.md §13.2, §13.3), drawn by plot_sweep.py
when summary.csv has the soleus's and the gastrocnemius's columns (docs/outputs.md): A each
unit's metabolic cost versus stiffness, B each unit's peak force, C the knee's compensation
W_comp,knee beside the ankle's W_comp. Every data line carries an SVG id line_<name>."""

# the columns the figure needs (written only by a split run)
COLUMNS = ("sol_w_met_J", "gas_w_met_J", "sol_peak_force_N", "gas_peak_force_N",
           "w_comp_J", "w_comp_knee_J")
K_LABEL = "exoskeleton stiffness $K_\\mathrm{EXO}$ [% $K_\\mathrm{SEE}$]"
UNITS = (("sol", "soleus", "#1f77b4", "o"), ("gas", "gastrocnemius", "#d62728", "s"))


def has_columns(sweep):
    """True when the folder is a split run's (its summary.csv has the units' columns)."""
    return all(name in sweep.summary for name in COLUMNS)


def _line(ax, sweep, x, column, name, **style):
    ax.errorbar(x, sweep.column(column), yerr=sweep.sd(column), gid=f"line_{name}", capsize=2,
                **style)


def fig_triceps(plt, sweep):
    """Soleus vs gastrocnemius (W_met, peak force) and the knee's compensation beside the
    ankle's, versus stiffness. Returns (figure, caption)."""
    fig, (ax_w, ax_f, ax_c) = plt.subplots(1, 3, figsize=(11.5, 3.8), layout="constrained")
    x = sweep.pct()
    for prefix, label, colour, marker in UNITS:
        _line(ax_w, sweep, x, f"{prefix}_w_met_J", f"{prefix}_w_met", color=colour,
              marker=marker, label=label)
        _line(ax_f, sweep, x, f"{prefix}_peak_force_N", f"{prefix}_peak_force", color=colour,
              marker=marker, label=label)
    _line(ax_c, sweep, x, "w_comp_J", "w_comp", color="#7b5ea7", marker="D",
          label="ankle: $W_\\mathrm{comp}$")
    _line(ax_c, sweep, x, "w_comp_knee_J", "w_comp_knee", color="#1e8449", marker="^",
          label="knee: $W_\\mathrm{comp,knee}$")
    ax_c.axhline(0, color="#999999", linewidth=0.8, gid="ref_zero")
    for ax, ylabel, title in ((ax_w, "$W_\\mathrm{met}$ per stride [J]", "A  metabolic cost"),
                              (ax_f, "peak tendon force [N]", "B  peak force"),
                              (ax_c, "compensation per stride [J]", "C  compensation")):
        ax.set_xlabel(K_LABEL)
        ax.set_ylabel(ylabel)
        ax.set_title(title, loc="left", fontsize=9)
        ax.legend(fontsize=7.5)
    inputs = sweep.info.get("inputs", {})
    knee = inputs.get("knee_compensation", "none")
    model = inputs.get("metabolics", "minetti-alexander")
    caption = ("The triceps surae as soleus + gastrocnemius (equal-stress sharing of the "
               "plantarflexion demand, docs/model.md §13.2). A: each unit's metabolic cost "
               f"({model}); their sum is W_met in W_total. B: each unit's peak tendon force. "
               "C: the ankle's compensation W_comp and the knee's W_comp,knee (priced "
               f"'{knee}'; 0 at K_EXO = 0; under 'none' it is not in W_total).")
    return fig, caption
