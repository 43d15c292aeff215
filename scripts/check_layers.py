#!/usr/bin/env python3
"""Checks that every layer of the library includes only the layers docs/architecture.md allows.

The table of docs/architecture.md lists, per layer folder (`core/`, `io/`, ...), the exotendon
layers it may include. This script reads that table and every `#include "exotendon/<layer>/..."`
of src/exotendon/<layer>/, and fails naming the file, line and include that the page does not
allow (or a layer folder the page does not list). Usage: check_layers.py REPO_ROOT
"""
import pathlib
import re
import sys


def allowed_layers(page: str) -> dict:
    layers = {}
    for line in page.splitlines():
        m = re.match(r"\|\s*`([a-z]+)/`\s*\|", line)
        if not m:
            continue
        # cells split at unescaped bars ("fast\\|simbody" is one cell's text)
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]
        may = cells[2]
        layers[m.group(1)] = set() if may in ("—", "-") else {
            x.strip().split()[0] for x in may.split(",") if x.strip()}
    return layers


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    layers = allowed_layers((root / "docs/architecture.md").read_text(encoding="utf-8"))
    include = re.compile(r'#\s*include\s*"exotendon/([a-z]+)/')
    problems = []
    for folder in sorted(p for p in (root / "src/exotendon").iterdir() if p.is_dir()):
        name = folder.name
        if name not in layers:
            problems.append(f"src/exotendon/{name}/: a layer docs/architecture.md does not list")
            continue
        for f in sorted(folder.glob("*")):
            for n, text in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
                m = include.search(text)
                if m and m.group(1) != name and m.group(1) not in layers[name]:
                    problems.append(f"{f.relative_to(root)}:{n}: {name}/ includes {m.group(1)}/, "
                                    f"which docs/architecture.md does not allow")
    for p in problems:
        print(p)
    if not problems:
        print(f"{len(layers)} layers include only what docs/architecture.md allows")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
