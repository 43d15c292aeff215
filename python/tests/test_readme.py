"""The README's Python block runs as written (with time, angle_deg and moment given as numpy
arrays of the default stride), and what its comments state holds."""
import re
from pathlib import Path

import numpy as np

import exotendon

README = Path(__file__).resolve().parents[2] / "README.md"


def python_blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)


def test_the_readme_python_block_runs_and_its_comments_hold():
    blocks = python_blocks()
    assert len(blocks) == 1, "README.md should have one Python block"
    s = exotendon.default_stride()
    namespace = {"time": s.time, "angle_deg": np.degrees(s.angle), "moment": s.moment}
    exec(compile(blocks[0], str(README), "exec"), namespace)
    spot = namespace["result"].sweet_spot
    assert f"{spot.k_frac:.4f} K_SEE" in blocks[0]
    assert f"{spot.k_Nm_per_rad:.0f} N·m/rad" in blocks[0]
    assert namespace["mine"].at(0.5)["k_frac"] == 0.5
    assert len(blocks[0].strip().splitlines()) <= 12


def test_the_pipeline_example_runs_in_about_ten_lines():
    """examples/python/pipeline.py: trial, sweep, forward, design, a bad file (issue 30's steps)."""
    import ast
    import subprocess
    import sys

    root = README.parent
    example = root / "examples" / "python" / "pipeline.py"
    tree = ast.parse(example.read_text(encoding="utf-8"))
    statements = [n for n in tree.body if not isinstance(n, (ast.Import, ast.ImportFrom))
                  and not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))]
    assert len(statements) <= 10
    out = subprocess.run([sys.executable, str(example)], cwd=root, check=True,
                         capture_output=True, text=True).stdout
    trial = root / "tests" / "data" / "rajagopal2016"
    model = exotendon.Model.from_file(exotendon.data_dir() / "models" / "baseline.json")
    strides = exotendon.load_strides(kinematics=trial / "coordinates.sto",
                                     moments=trial / "id_walk.sto", heel_strikes=[0.45, 1.4112],
                                     resample=1000, model=model)
    inverse = exotendon.sweep(model, strides).at(0.5)["w_total_J"]
    assert f"W_total at 0.5 K_SEE: {inverse:.3f} J" in out
    forward = float(re.search(r"forward W_total: ([0-9.]+) J", out).group(1))
    assert abs(forward - inverse) <= 0.004 * inverse + 0.001  # §8: forward = inverse within 0.4 %
    assert "designs mapped" in out
    assert re.search(r"refused: .*missing\.sto: cannot open file", out)
