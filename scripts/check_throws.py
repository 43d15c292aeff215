#!/usr/bin/env python3
"""Checks that the library throws its own errors (core/Errors.h), not std:: exceptions.

A failure of the input, of a parameter or of the numerics is an exotendon::Error (InputError,
SettingError, ParameterError, NumericalError) whose message names the file, line, column or
parameter. A `throw std::...` in src/ is allowed only as std::logic_error for a violated internal
invariant, in a file of ALLOWED below (at most that many sites), with a comment saying
"invariant" on its line or on one of the three lines before it. The script fails naming the
file, line and what is wrong. Usage: check_throws.py REPO_ROOT
"""
import pathlib
import re
import sys

# file under src/exotendon/ -> the std::logic_error sites it may have (internal invariants)
ALLOWED = {
    "batch/Uncertainty.cpp": 1,
    "forward/CvodeIntegrator.cpp": 2,
    "forward/StrideSignals.cpp": 1,
    "io/AtomicDirectory.cpp": 1,
    "output/SummaryTables.cpp": 1,
    "output/SweepOutput.cpp": 2,
    "validate/Validation.cpp": 3,
}

THROW = re.compile(r"\bthrow\s+std::(\w+)")


def problems_of(root: pathlib.Path) -> list:
    problems = []
    base = root / "src/exotendon"
    seen = {}
    for f in sorted(base.rglob("*")):
        if f.suffix not in (".h", ".cpp") or not f.is_file():
            continue
        name = f.relative_to(base).as_posix()
        lines = f.read_text(encoding="utf-8").splitlines()
        for n, text in enumerate(lines, 1):
            m = THROW.search(text.split("//")[0])
            if not m:
                continue
            where = f"src/exotendon/{name}:{n}"
            seen[name] = seen.get(name, 0) + 1
            if m.group(1) != "logic_error":
                problems.append(f"{where}: throw std::{m.group(1)}: throw the exotendon error "
                                "that names the input, parameter or numerics (core/Errors.h)")
            elif name not in ALLOWED:
                problems.append(f"{where}: throw std::logic_error in a file "
                                "scripts/check_throws.py does not allow")
            elif not any("invariant" in lines[i] for i in range(max(0, n - 4), n)):
                problems.append(f"{where}: throw std::logic_error without a comment saying "
                                "which internal invariant it guards")
    for name, count in sorted(seen.items()):
        if name in ALLOWED and count > ALLOWED[name]:
            problems.append(f"src/exotendon/{name}: {count} throw std:: sites, "
                            f"scripts/check_throws.py allows {ALLOWED[name]}")
    return problems


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    problems = problems_of(root)
    for p in problems:
        print(p, file=sys.stderr)
    if not problems:
        print("no throw std:: in src/ but the allowed internal invariants")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
