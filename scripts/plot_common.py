"""Shared by exotendon's plotting scripts (plot_sweep.py, plot_calibration.py): the command line
`SCRIPT [--quiet-missing-deps] [--] OUTDIR`, the matplotlib import with its documented exit code 3,
and error exits. Imported from the scripts' own folder."""
import sys

MISSING_MATPLOTLIB_EXIT = 3


def fail(prog, message, code):
    """Prints `prog: message` on stderr and exits with `code`."""
    sys.stderr.write(f"{prog}: {message}\n")
    sys.exit(code)


def parse_command_line(prog, script, argv):
    """(OUTDIR, quiet_missing_deps) from argv; a usage error exits with code 2."""
    options, args = [], []
    rest = argv[1:]
    while rest:
        arg = rest.pop(0)
        if arg == "--":
            args += rest
            break
        (options if arg.startswith("-") and arg != "-" else args).append(arg)
    unknown = [o for o in options if o != "--quiet-missing-deps"]
    if unknown or len(args) != 1:
        fail(prog, f"usage: {script} [--quiet-missing-deps] [--] OUTDIR"
             + (f" (unknown option {unknown[0]})" if unknown else ""), 2)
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
