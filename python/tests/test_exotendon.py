"""The Python module against the program (the same numbers, bit for bit), arrays in and out,
the mapped exceptions, and sweeps in two threads at once. Run by scripts/python_test.sh (after
`pip install .`); EXOTENDON_APP names the program to compare with."""
import csv
import json
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import exotendon

APP = os.environ.get("EXOTENDON_APP", "")


@pytest.fixture(scope="module")
def main_job(tmp_path_factory):
    """The program's main job (`exotendon sweep`): summary.csv rows and summary.json."""
    if not APP:
        pytest.fail("EXOTENDON_APP must name the exotendon program (scripts/python_test.sh)")
    out = tmp_path_factory.mktemp("main") / "results"
    subprocess.run([APP, "sweep", "--out", str(out)], check=True, capture_output=True)
    with open(out / "summary.csv", newline="") as f:
        rows = list(csv.reader(f))
    with open(out / "summary.json") as f:
        record = json.load(f)
    return rows[0], [[float(x) if x else math.nan for x in r] for r in rows[1:]], record


@pytest.fixture(scope="module")
def default_sweep():
    return exotendon.sweep()


def same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


def test_default_sweep_equals_the_main_job_bit_for_bit(main_job, default_sweep):
    labels, rows, _ = main_job
    assert default_sweep.labels == labels
    assert default_sweep.rows.shape == (len(rows), len(labels))
    for i, row in enumerate(rows):
        for j, value in enumerate(row):
            assert same(float(default_sweep.rows[i, j]), value), (labels[j], i)


def test_sweet_spot_is_the_main_jobs_refined_one(main_job, default_sweep):
    spot = main_job[2]["sweet_spot"]
    assert default_sweep.sweet_spot.refined == spot["parabolic_refinement"]
    assert default_sweep.sweet_spot.k_frac == spot["refined"]["k_frac"]
    assert default_sweep.sweet_spot.cost_J == spot["refined"]["w_total_J"]
    assert default_sweep.sweet_spot.k_Nm_per_rad == pytest.approx(
        spot["refined"]["k_rot_Nm_per_rad"], rel=1e-12)


def test_at_looks_up_by_stiffness_not_by_index(default_sweep):
    row = default_sweep.at(0.5)
    assert row["k_frac"] == 0.5
    assert default_sweep.at(0)["w_pos_exo_J"] == 0
    with pytest.raises(KeyError, match="no stiffness 0.55"):
        default_sweep.at(0.55)


def test_arrays_in_give_the_files_numbers():
    s = exotendon.default_stride()
    from_arrays = exotendon.Stride.from_arrays(s.time, s.angle, s.moment, periodic=True)
    degrees = exotendon.Stride.from_arrays(s.time, np.degrees(s.angle), s.moment,
                                           angle_unit="deg", periodic=True)
    grid = [0, 0.5]
    a = exotendon.sweep(strides=s, stiffness=grid, keep_series=False)
    b = exotendon.sweep(strides=from_arrays, stiffness=grid, keep_series=False)
    c = exotendon.sweep(strides=degrees, stiffness=grid, keep_series=False)
    assert np.array_equal(a.rows, b.rows, equal_nan=True)
    assert np.allclose(a.rows, c.rows, rtol=1e-9, atol=1e-9, equal_nan=True)


def test_series_are_arrays_of_the_stride(default_sweep):
    series = default_sweep.series(0.5)
    columns = series if isinstance(series, dict) else {c: series[c].to_numpy() for c in series}
    time = np.asarray(columns["time"])
    assert time.shape == (len(exotendon.default_stride()),)
    assert np.all(np.diff(time) > 0)
    force = np.asarray(columns["exo_force_N"])
    assert force.max() > 0 and force.min() >= 0
    assert np.all(np.asarray(default_sweep.series(0)["exo_force_N"]) == 0)


def test_bad_arrays_raise_the_mapped_exception_with_the_librarys_message():
    s = exotendon.default_stride()
    t, a, m = np.array(s.time), np.array(s.angle), np.array(s.moment)
    with pytest.raises(exotendon.InputError, match="column angle: has 999 values, time has 1000"):
        exotendon.Stride.from_arrays(t, a[:-1], m)
    t_nan = t.copy()
    t_nan[5] = np.nan
    with pytest.raises(exotendon.InputError, match="column time: sample 6 is nan"):
        exotendon.Stride.from_arrays(t_nan, a, m)
    with pytest.raises(exotendon.InputError, match="look like degrees"):
        exotendon.Stride.from_arrays(t, np.degrees(a), m, angle_unit="rad")
    with pytest.raises(exotendon.InputError, match="one-dimensional"):
        exotendon.Stride.from_arrays(np.vstack([t, t]), a, m)
    with pytest.raises(exotendon.ParameterError, match="angle_unit = degrees: expected 'rad'"):
        exotendon.Stride.from_arrays(t, a, m, angle_unit="degrees")
    assert issubclass(exotendon.InputError, exotendon.Error)
    assert issubclass(exotendon.ParameterError, exotendon.Error)
    assert issubclass(exotendon.NumericalError, exotendon.Error)


def test_a_bad_file_names_the_file(tmp_path):
    bad = tmp_path / "model.json"
    bad.write_text("{ not json")
    with pytest.raises(exotendon.Error, match="model.json"):
        exotendon.Model.from_file(bad)
    with pytest.raises(exotendon.InputError, match="missing.csv"):
        exotendon.Stride.from_csv(tmp_path / "missing.csv")


def test_two_threads_sweep_at_once_with_the_same_numbers(default_sweep):
    results = [None, None]
    errors = []

    def run(i):
        try:
            results[i] = exotendon.sweep()
        except Exception as e:  # noqa: BLE001 (reported below)
            errors.append(e)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for r in results:
        assert np.array_equal(r.rows, default_sweep.rows, equal_nan=True)


TRIAL = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data", "rajagopal2016")


def number(cell):
    try:
        return float(cell) if cell else math.nan
    except ValueError:  # a text cell (e.g. designs.csv's feasible)
        return cell


def program_csv(args, tmp_path, name):
    """Runs the program with `args` and reads `name` of its output folder: labels, rows."""
    out = tmp_path / "out"
    subprocess.run([APP, *args, "--out", str(out)], check=True, capture_output=True)
    with open(out / name, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[number(x) for x in r] for r in rows[1:]]


def test_the_default_grid_is_the_programs():
    assert exotendon.DEFAULT_STIFFNESS == tuple(round(0.1 * i, 12) for i in range(11))
    assert exotendon.DEFAULTS["metabolics"] == "minetti-alexander"


def test_opensim_files_sweep_as_the_program_does_bit_for_bit(tmp_path):
    files = dict(kinematics=os.path.join(TRIAL, "coordinates.sto"),
                 moments=os.path.join(TRIAL, "id_walk.sto"))
    strides = exotendon.load_strides(**files, heel_strikes=[0.45, 1.4112], resample=1000,
                                     model=exotendon.Model.from_file(
                                         exotendon.data_dir() / "models" / "baseline.json"))
    assert len(strides) == 1 and len(strides[0]) == 1000
    assert list(strides.heel_strikes) == [0.45, 1.4112]
    mine = exotendon.sweep(exotendon.Model.from_file(exotendon.data_dir() / "models" /
                                                     "baseline.json"), strides, [0, 0.5, 1])
    labels, rows = program_csv(["sweep", "--kinematics", files["kinematics"], "--moments",
                                files["moments"], "--heel-strikes", "0.45,1.4112", "--resample",
                                "1000", "--stiffness", "0,0.5,1", "--no-plots"],
                               tmp_path, "summary.csv")
    assert mine.labels == labels
    for i, row in enumerate(rows):
        for j, value in enumerate(row):
            assert same(float(mine.rows[i, j]), value), (labels[j], i)


def test_arrays_with_opensims_sign_and_heel_strikes_cut_as_files_are():
    s = exotendon.default_stride()
    n = len(s)  # two strides in a row, uniform steps
    t = s.time[0] + (s.time[1] - s.time[0]) * np.arange(2 * n)
    a, m = np.tile(s.angle, 2), np.tile(s.moment, 2)
    strikes = [t[0], t[n], t[-1]]
    pf = exotendon.strides_from_arrays(t, a, m, heel_strikes=strikes)
    opensim = exotendon.strides_from_arrays(t, a, -m, moment_sign="opensim", heel_strikes=strikes)
    assert len(pf) == 2 and len(opensim) == 2
    for x, y in zip(pf, opensim):
        assert np.array_equal(x.moment, y.moment)
    with pytest.raises(exotendon.InputError, match="sign"):
        exotendon.strides_from_arrays(t, a, m, moment_sign="opensim", heel_strikes=strikes)


def test_a_parameter_error_names_the_python_keyword():
    s = exotendon.default_stride()
    with pytest.raises(exotendon.ParameterError) as e:
        exotendon.strides_from_arrays(s.time, s.angle, s.moment)  # neither cut given
    text = str(e.value)
    assert "heel_strikes" in text and "periodic" in text
    assert "{" not in text and "--" not in text and "heelStrikes" not in text
    with pytest.raises(exotendon.Error, match="stiffness"):
        exotendon.sweep(stiffness=[-0.5])


def test_warnings_are_records():
    s = exotendon.default_stride()
    sparse = exotendon.Stride.from_arrays(s.time[::20], s.angle[::20], s.moment[::20],
                                          periodic=True)
    result = exotendon.sweep(strides=sparse, stiffness=[0, 0.5], keep_series=False)
    assert result.warnings, "a stride of few samples is warned of"
    for w in result.warnings:
        assert isinstance(w, exotendon.Warning) and w.code and w.text
        assert "{" not in w.text and "--" not in w.text


def test_forward_of_one_condition_is_the_programs_bit_for_bit(tmp_path):
    labels, rows = program_csv(["forward", "--stiffness", "0.5"], tmp_path,
                               "strides.csv")
    k = labels.index("k_frac")
    row = next(r for r in rows if r[k] == 0.5)
    mine = exotendon.forward(0.5)
    assert mine.k_frac == 0.5 and mine.rows.shape == (1, len(mine.labels))
    assert labels[2:2 + len(mine.labels)] == mine.labels
    for j, label in enumerate(mine.labels):
        assert same(float(mine.rows[0, j]), row[2 + j]), label
    assert mine.integrator["steps"] > 0
    series = mine.series(0)
    assert len(np.asarray(series["time"])) == len(exotendon.default_stride())
    with pytest.raises(exotendon.ParameterError, match="activation"):
        exotendon.forward(0.5, activation="own")


def test_design_map_is_the_programs(tmp_path):
    labels, rows = program_csv(["design", "--map", "k=0:0.5:1", "--threads", "1", "--no-plots"],
                               tmp_path, "designs.csv")
    mine = exotendon.design({"family": "linear", "map": {"k": "0:0.5:1"}})
    assert len(mine.rows) == len(rows) == 3
    w = labels.index("w_total_J")
    assert [r["w_total_J"] for r in mine.rows] == [r[w] for r in rows]
    assert mine.optimum["feasible"] in (True, False)
    with pytest.raises(exotendon.InputError, match="spec"):
        exotendon.design({"family": "linear", "map": {"stiffness": "0:0.5:1"}})
    with pytest.raises(exotendon.InputError, match="missing.json"):
        exotendon.design(tmp_path / "missing.json")


def test_calibrate_fits_as_the_program_does(tmp_path):
    out = tmp_path / "cal"
    subprocess.run([APP, "calibrate", "--max-evaluations", "4", "--no-plots", "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "calibration.json") as f:
        record = json.load(f)
    mine = exotendon.calibrate(max_evaluations=4)
    assert isinstance(mine.model, exotendon.Model)
    assert mine.evaluations == record["evaluations"] and mine.status == record["status"]
    assert [(p["name"], p["start"], p["value"], p["fitted"]) for p in mine.parameters] == \
        [(p["name"], p["start"], p["value"], p["fitted"]) for p in record["parameters"]]
    assert mine.model.parameters["muscle"] == record["fitted_model"]["model"]["muscle"]
