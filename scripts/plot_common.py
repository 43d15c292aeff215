"""Shared by exotendon's plotting scripts (plot_sweep.py, plot_calibration.py, plot_design.py,
plot_population.py, plot_uncertainty.py): the command line `SCRIPT [--quiet-missing-deps] [--svg]
[--] OUTDIR`, the matplotlib import with its documented exit code 3, the house style, saving a
figure deterministically (PNG, and SVG when --svg asks for it; no dates or software stamps),
swapping a complete figures folder (and report page) into place, reading their CSV inputs, the
scripts' main(), and error exits. Imported from the scripts' own folder."""
import csv
import os
import shutil
import sys

MISSING_MATPLOTLIB_EXIT = 3
OPTIONS = ("--quiet-missing-deps", "--svg")


class Request:
    """What the command line asked for: SVGs besides the PNGs (--svg; set by parse_command_line(),
    read by save_figure() and report_page.figure())."""
    svg = False


def fail(prog, message, code):
    """Prints `prog: message` on stderr and exits with `code`."""
    sys.stderr.write(f"{prog}: {message}\n")
    sys.exit(code)


def parse_command_line(prog, script, argv):
    """(OUTDIR, quiet_missing_deps) from argv, and Request.svg set when --svg is given; a usage
    error exits with code 2."""
    options, args = [], []
    rest = argv[1:]
    while rest:
        arg = rest.pop(0)
        if arg == "--":
            args += rest
            break
        (options if arg.startswith("-") and arg != "-" else args).append(arg)
    unknown = [o for o in options if o not in OPTIONS]
    if unknown or len(args) != 1:
        fail(prog, f"usage: {script} [--quiet-missing-deps] [--svg] [--] OUTDIR"
             + (f" (unknown option {unknown[0]})" if unknown else ""), 2)
    Request.svg = "--svg" in options
    return args[0], "--quiet-missing-deps" in options


def import_matplotlib(prog, quiet):
    """(matplotlib, pyplot, numpy) with the Agg backend and deterministic SVG output, or None
    after saying (unless quiet) that matplotlib is missing for this interpreter."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except Exception:  # ImportError, or a broken installation
        if not quiet:
            sys.stderr.write(f"{prog}: matplotlib is not available for {sys.executable} "
                             "(install python3-matplotlib)\n")
        return None
    matplotlib.rcParams["svg.hashsalt"] = "exotendon"
    matplotlib.rcParams["svg.fonttype"] = "none"
    return matplotlib, plt, np


# The house style of every figure (fixed SVG hash salt and text as text: reruns are identical).
HOUSE_STYLE = {
    "svg.hashsalt": "exotendon",
    "svg.fonttype": "none",
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.titlesize": 9.5,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.grid": True,
    "grid.alpha": 0.25,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.4,
    "legend.frameon": False,
    "figure.dpi": 100,
    "savefig.dpi": 150,
}


def apply_house_style(matplotlib, **overrides):
    """Sets HOUSE_STYLE, then `overrides` (rcParams names with dots written as "__")."""
    matplotlib.rcParams.update(HOUSE_STYLE)
    matplotlib.rcParams.update({k.replace("__", "."): v for k, v in overrides.items()})


def starter(namespace, **overrides):
    """A start() for run(): binds matplotlib, plt and np in `namespace` (a script's globals())
    and sets the house style with `overrides` (as apply_house_style)."""
    def start(modules):
        namespace["matplotlib"], namespace["plt"], namespace["np"] = modules
        apply_house_style(modules[0], **overrides)
    return start


def read_rows(path, error):
    """(header, rows) of the CSV file `path`; raises `error` (an exception type) when the file
    has no line."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise error(f"{path} is empty")
    return rows[0], rows[1:]


def read_columns(path, error, cell_value):
    """The CSV file `path` as {column: list of cell_value(cell, column, line)}, blank lines
    skipped; raises `error` (an exception type) when the file is empty or a row's length is not
    the header's."""
    header, rows = read_rows(path, error)
    columns = {name: [] for name in header}
    for line, row in enumerate(rows, start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise error(f"{path}:{line}: {len(row)} cells, the header has {len(header)}")
        for name, cell in zip(header, row):
            columns[name].append(cell_value(cell, name, line))
    return columns


def lay_out(fig):
    """Runs the figure's layout engine (constrained or tight) at the resolution of the PNG, then
    removes it: savefig() then draws the figure once at these positions, without the extra pass
    over every artist it makes for a figure that has an engine (even a placeholder, 'none')."""
    engine = fig.get_layout_engine()
    if engine is None:
        return
    import matplotlib  # imported already (import_matplotlib)
    screen_dpi = fig.dpi
    saved_dpi = matplotlib.rcParams["savefig.dpi"]
    fig.dpi = screen_dpi if saved_dpi == "figure" else saved_dpi
    try:
        engine.execute(fig)
    finally:
        fig.dpi = screen_dpi
    fig.set_layout_engine(None)  # no engine (the house style sets no automatic layout)


def save_figure(plt, fig, folder, stem):
    """FOLDER/STEM.png of `fig` (and .svg when Request.svg) without dates or software stamps;
    closes it. The layout (a figure's constrained or tight layout engine) is computed once, for
    the PNG, and the SVG keeps it: both show the figure at the same positions, for the price of
    one layout."""
    lay_out(fig)
    fig.savefig(os.path.join(folder, stem + ".png"), format="png",
                metadata={"Software": None}, facecolor="white")
    if Request.svg:
        fig.savefig(os.path.join(folder, stem + ".svg"), format="svg", metadata={"Date": None})
    plt.close(fig)


def usable_cpus():
    """How many CPUs this process may run on (its affinity: a Slurm job's share, say)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


# (plt, folder, draw_one) of the figures being drawn, inherited by the forked workers
_FIGURE_JOB = None


def _draw_and_save(stem):
    plt, folder, draw_one = _FIGURE_JOB
    fig, caption = draw_one(stem)
    save_figure(plt, fig, folder, stem)
    return caption


def draw_figures(plt, folder, stems, draw_one):
    """{stem: caption} after drawing draw_one(stem) -> (figure, caption) for every stem and
    saving it in FOLDER (save_figure). With more than one usable CPU the figures are drawn in
    forked worker processes (matplotlib is imported once, in this process; each figure starts
    from the same state, so the files do not depend on which worker drew them); an exception of
    a worker is raised here."""
    global _FIGURE_JOB
    stems = list(stems)
    workers = min(usable_cpus(), len(stems))
    _FIGURE_JOB = (plt, folder, draw_one)
    try:
        if workers < 2:
            return {stem: _draw_and_save(stem) for stem in stems}
        import multiprocessing
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            return dict(zip(stems, pool.map(_draw_and_save, stems, chunksize=1)))
    finally:
        _FIGURE_JOB = None


def replace_figures(outdir, draw, old_prefix=".figures.old-"):
    """Calls draw(tmp) to fill a temporary folder beside OUTDIR/figures, then swaps it in for
    figures/ (and, when draw returns a text, writes it as OUTDIR/report.html); a failure leaves
    the previous figures and report as they were."""
    final = os.path.join(outdir, "figures")
    tmp = os.path.join(outdir, f".figures.tmp-{os.getpid()}")
    old = os.path.join(outdir, f"{old_prefix}{os.getpid()}")
    report_tmp = os.path.join(outdir, f".report.html.tmp-{os.getpid()}")
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    try:
        report = draw(tmp)
        if report is not None:
            with open(report_tmp, "w", encoding="utf-8") as f:
                f.write(report)
        if os.path.exists(final):
            os.rename(final, old)
        os.rename(tmp, final)
        if report is not None:
            os.replace(report_tmp, os.path.join(outdir, "report.html"))
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if os.path.exists(old) and not os.path.exists(final):
            os.rename(old, final)
        if os.path.exists(report_tmp):
            os.remove(report_tmp)
        raise
    shutil.rmtree(old, ignore_errors=True)


def run(prog, script, argv, start, make_all, not_an_output=()):
    """A script's main(): parses the command line, imports matplotlib (exit 3 without it),
    hands (matplotlib, pyplot, numpy) to start(), then make_all(absolute OUTDIR); an exception
    of the types `not_an_output` exits 2 (the folder is not this script's kind), OSError 1."""
    outdir, quiet_deps = parse_command_line(prog, script, argv)
    imported = import_matplotlib(prog, quiet_deps)
    if imported is None:
        return MISSING_MATPLOTLIB_EXIT
    start(imported)
    try:
        make_all(os.path.abspath(outdir))
    except not_an_output as e:
        fail(prog, str(e), 2)
    except OSError as e:
        fail(prog, f"cannot write the figures: {e}", 1)
    return 0
