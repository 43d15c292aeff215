"""A gait pipeline's use in ten lines: an OpenSim trial (IK and ID files) cut at its heel
strikes, a stiffness sweep looked up by value, one forward condition, a small design map, and
a bad file refused with the library's message.

    python examples/python/pipeline.py [TRIAL_FOLDER]   # default: tests/data/rajagopal2016
"""
import sys
from pathlib import Path

import exotendon

trial = Path(sys.argv[1] if len(sys.argv) > 1 else "tests/data/rajagopal2016")
model = exotendon.Model.from_file(exotendon.data_dir() / "models" / "baseline.json")
strides = exotendon.load_strides(kinematics=trial / "coordinates.sto",
                                 moments=trial / "id_walk.sto", heel_strikes=[0.45, 1.4112],
                                 resample=1000, model=model)
result = exotendon.sweep(model, strides)
print(f"W_total at 0.5 K_SEE: {result.at(0.5)['w_total_J']:.3f} J, "
      f"sweet spot {result.sweet_spot.k_frac:.4f} K_SEE")
forward = exotendon.forward(0.5, strides[0], model, activation="same-k")
print(f"forward W_total: {forward.summary['w_total_J'][0]:.3f} J")
print(exotendon.design({"family": "linear", "map": {"k": "0:0.25:1"}}, strides, model).describe())
try:
    exotendon.load_strides(trial / "missing.sto", model=model)
except exotendon.InputError as e:
    print(f"refused: {e}")
