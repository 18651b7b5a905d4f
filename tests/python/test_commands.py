"""Every command as a function: the same numbers as the command line's files (to the byte) for
the same seed, results as read-only numpy views, independence of the thread count, progress
reports and the checks of the arguments."""
import gc
import json
import pydoc
import threading
import time

import numpy as np
import pandas as pd
import pytest

import popsim
from conftest import FIG1, ROOT, SMALL, VERDICT_STATUS, sets

TINY_BENCH = ROOT / "tools" / "scenarios" / "tuning" / "tiny_bench.toml"


def small(**more):
    return popsim.Scenario.from_file(FIG1).set({**SMALL, **more})


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def read_frame(path):
    """A CSV file of the command line in pandas, every number exactly as written."""
    return pd.read_csv(path, float_precision="round_trip")


def without_wall_clock(summary):
    return {k: v for k, v in summary.items() if k not in ("wall_s", "events_per_s", "scenario")}


def test_check_is_check_json(cli):
    expected = json.loads(cli("check", FIG1, "--json").stdout)
    assert popsim.check(popsim.Scenario.from_file(FIG1)) == expected
    assert popsim.check(str(FIG1)) == expected  # a path will do


def test_meanfield_equals_the_files_of_popsim_meanfield(cli, tmp_path):
    cli("meanfield", FIG1, "--out", tmp_path)
    result = popsim.meanfield(popsim.Scenario.from_file(FIG1))
    assert result.to_csv() == (tmp_path / "trajectory.csv").read_text()
    table = read_csv(tmp_path / "trajectory.csv")
    assert np.array_equal(result.t, table["t"])
    for i in range(3):
        assert np.array_equal(result.x[:, i], table[f"x{i + 1}"])
        assert np.array_equal(result.y[:, i], table[f"y{i + 1}"])
    for name, column in (("transit", "y"), ("lambda_", "lambda"), ("storage", "storage"),
                         ("dist_ne", "dist_ne")):
        assert np.array_equal(getattr(result, name), table[column]), name
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert without_wall_clock(result.summary) == without_wall_clock(summary)
    assert result.steps == summary["steps"] and result.x.shape == (301, 3)


def test_results_are_read_only_views_of_one_buffer():
    result = popsim.meanfield(small())
    for array in (result.t, result.x, result.y, result.lambda_, result.storage):
        assert not array.flags.writeable and not array.flags.owndata
    # x, y and lambda are columns of the one row-major buffer of the C++ trajectory.
    assert result.x.base is result._data and result.lambda_.base is result._data
    assert result.x.strides == (7 * 8, 8)  # rows of x1..x3, y1..y3, lambda
    with pytest.raises(ValueError):
        result.x[0, 0] = 1.0
    x, expected = result.x, result.x.copy()
    del result  # the array keeps the C++ result alive
    gc.collect()
    assert np.array_equal(x, expected)


def test_to_pandas_is_the_csv_file(cli, tmp_path):
    cli("meanfield", FIG1, "--out", tmp_path)
    frame = popsim.meanfield(popsim.Scenario.from_file(FIG1)).to_pandas()
    # (a column of whole numbers, lambda = 1, reads back as integers)
    pd.testing.assert_frame_equal(frame, read_frame(tmp_path / "trajectory.csv"),
                                  check_exact=True, check_dtype=False)


def test_simulate_equals_popsim_simulate_with_the_same_seed(cli, tmp_path):
    cli("simulate", FIG1, *sets(SMALL), "--seed", 7, "--out", tmp_path)
    result = popsim.simulate(small(), seed=7)
    assert result.to_csv() == (tmp_path / "trajectory.csv").read_text()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert (result.seed, result.N, result.events) == (7, 1000, summary["events"])
    assert without_wall_clock(result.summary) == without_wall_clock(summary)
    assert not np.array_equal(result.x, popsim.simulate(small(), seed=8).x)


def test_ensemble_equals_popsim_ensemble(cli, tmp_path):
    cli("ensemble", FIG1, *sets(SMALL), "--replicates", 8, "--threads", 2, "--out", tmp_path)
    result = popsim.ensemble(small(), replicates=8, threads=2)
    assert result.to_csv() == (tmp_path / "ensemble.csv").read_text()
    pd.testing.assert_frame_equal(result.to_pandas(), read_frame(tmp_path / "ensemble.csv"),
                                  check_exact=True)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert without_wall_clock(result.summary) == without_wall_clock(summary)
    assert result.replicates == 8 and result.events > 0
    assert result.quantities == ["x1", "x2", "x3", "y1", "y2", "y3", "y", "lambda", "storage",
                                 "dist_ne"]
    x1 = result["x1"]
    assert np.array_equal(x1.mean, result.mean[:, 0]) and x1.q95.shape == (101,)


def test_ensembles_do_not_depend_on_the_thread_count():
    one = popsim.ensemble(small(), replicates=6, threads=1, keep_paths=True)
    two = popsim.ensemble(small(), replicates=6, threads=2, keep_paths=True)
    for name in ("mean", "sd", "q05", "q50", "q95", "paths"):
        assert np.array_equal(getattr(one, name), getattr(two, name), equal_nan=True), name


def test_paths_are_a_view_of_the_replicates():
    result = popsim.ensemble(small(), replicates=5, threads=2, keep_paths=True, seed=3)
    paths = result.paths
    assert paths.shape == (5, 101, 6) and not paths.flags.owndata
    assert paths.strides == (6 * 8, 5 * 6 * 8, 8)  # the store is [row][replicate][x, y]
    # The store holds the paths, the times and the changes of lambda: the array is nearly all.
    assert paths.nbytes < result.summary["store_bytes"] < 1.1 * paths.nbytes
    replicate0 = popsim.simulate(small(), seed=3)  # stream (seed, 0), as replicate 0
    x, y = result.replicate(0)
    assert np.array_equal(x, replicate0.x) and np.array_equal(y, replicate0.y)
    assert np.allclose(paths[:, :, 0].mean(axis=0), result["x1"].mean, rtol=0, atol=1e-15)
    assert popsim.ensemble(small(), replicates=2).paths is None


def test_validate_equals_popsim_validate(cli, tmp_path):
    sizes = [300, 3000]
    done = cli("validate", FIG1, *sets(SMALL), "--N", "300,3000", "--replicates", 4, "--out",
               tmp_path, check=False)
    result = popsim.validate(small(), N=sizes, replicates=4, threads=2)
    assert done.returncode == VERDICT_STATUS[result.verdict], done.stderr
    assert result.passed == (result.verdict == "pass")
    assert result.to_csv() == (tmp_path / "validation.csv").read_text()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert without_wall_clock(result.summary) == without_wall_clock(summary)
    assert result.slope == summary["slope"] and list(result.N) == sizes
    assert result.sup_errors.shape == (2, 4)
    assert np.allclose(result.sup_errors.mean(axis=1), result.sup_error_mean, rtol=1e-15)
    pd.testing.assert_frame_equal(result.to_pandas(), read_frame(tmp_path / "validation.csv"),
                                  check_exact=True, check_dtype=False)


def test_sweep_equals_popsim_ensemble_sweep(cli, tmp_path):
    cli("ensemble", FIG1, *sets(SMALL), "--replicates", 3, "--sweep", "rate.lambda=0.5,1",
        "--sweep", "protocol.kind=smith,bnn", "--out", tmp_path)
    result = popsim.sweep(small(), {"rate.lambda": [0.5, 1], "protocol.kind": ["smith", "bnn"]},
                          replicates=3)
    assert result.to_csv() == (tmp_path / "sweep.csv").read_text()
    assert len(result) == 4 and result.points[1] == {"rate.lambda": 0.5, "protocol.kind": "bnn"}
    for folder, ensemble in zip(result.folders, result.ensembles):
        assert ensemble.to_csv() == (tmp_path / folder / "ensemble.csv").read_text(), folder
        point = json.loads((tmp_path / folder / "summary.json").read_text())
        assert ensemble.summary["sweep"] == point["sweep"]
    frame = read_frame(tmp_path / "sweep.csv")
    mine = result.to_pandas()
    assert list(mine.columns) == list(frame.columns)
    assert np.array_equal(mine["x1_final_mean"], frame["x1_final_mean"])


def test_tune_bench_equals_popsim_tune_bench(cli, tmp_path):
    cli("tune-bench", TINY_BENCH, "--no-figures", "--out", tmp_path)
    result = popsim.tune_bench(TINY_BENCH, threads=2)
    assert result.to_csv() == (tmp_path / "tune_bench.csv").read_text()
    assert result.markdown == (tmp_path / "tune_bench.md").read_text()
    assert result.curves_csv() == (tmp_path / "curves.csv").read_text()
    frame = read_frame(tmp_path / "tune_bench.csv")
    pd.testing.assert_frame_equal(result.to_pandas(), frame, check_dtype=False)


def test_arguments_are_checked():
    with pytest.raises(popsim.ScenarioError, match=r"^argument 'threads': the number of threads"):
        popsim.ensemble(small(), threads=0)
    with pytest.raises(popsim.ScenarioError, match=r"^argument 'replicates': .* at least 1"):
        popsim.ensemble(small(), replicates=0)
    with pytest.raises(popsim.ScenarioError, match=r"^argument 'N': a slope needs at least two"):
        popsim.validate(small(), N=[1000])
    with pytest.raises(popsim.ScenarioError, match=r"unknown method 'euler'"):
        popsim.validate(small(), method="euler")
    with pytest.raises(ValueError, match="seed must be at least 0, got -1"):
        popsim.simulate(small(), seed=-1)
    with pytest.raises(TypeError, match="replicates must be a whole number, got 2.5"):
        popsim.ensemble(small(), replicates=2.5)
    assert popsim.ensemble(small(), replicates=np.int64(2), seed=np.uint64(4)).replicates == 2
    with pytest.raises(TypeError, match="progress must be"):
        popsim.ensemble(small(), replicates=2, progress="yes")
    with pytest.raises(TypeError, match="expected a popsim.Scenario"):
        popsim.meanfield(42)


def test_progress_reports_reach_the_total():
    calls = []
    popsim.ensemble(small(), replicates=7, threads=2, progress=lambda *a: calls.append(a))
    assert calls and calls[-1] == (7, 7)
    assert all(done <= total == 7 for done, total in calls)
    assert [done for done, _ in calls] == sorted(done for done, _ in calls)


def test_progress_bar_is_drawn_on_stderr(capsys):
    popsim.validate(small(), N=[300, 1000], replicates=3, progress=True)
    drawn = capsys.readouterr().err
    assert "validate [" in drawn and "6/6 replicates" in drawn and drawn.endswith("\n")


def test_engines_run_without_the_gil():
    """Python code keeps running in this thread while another thread's ensemble runs."""
    scenario = small(**{"agents.N": 10**5, "time.horizon": 30.0})  # about 0.1 s of work
    worker = threading.Thread(target=popsim.ensemble, args=(scenario,),
                              kwargs={"replicates": 4, "threads": 1})
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    assert ticks >= 20  # with the GIL held throughout, this loop would not run at all


def test_every_public_name_is_documented():
    for name in popsim.__all__:
        value = getattr(popsim, name)
        if callable(value) or isinstance(value, type):
            assert value.__doc__ and len(value.__doc__) > 40, name
    shown = pydoc.render_doc(popsim.ensemble)  # what help() shows
    assert "keep_paths" in shown and "progress(done, total)" in shown
    assert "rate__lambda" in pydoc.render_doc(popsim.Scenario.set)
