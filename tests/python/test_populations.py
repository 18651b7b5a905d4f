"""Several populations from Python: the same bytes as the command line for the classes and
bimatrix scenarios, columns named as in trajectory.csv, one population's block, a rate per
population, mass conserved per population, and the per-population validation table."""
import json

import numpy as np

import popsim
from conftest import ROOT, VERDICT_STATUS, sets

POPULATIONS = ROOT / "tools" / "scenarios" / "populations"
CHEAP = {"agents.N": 2000, "time.horizon": 8.0}


def test_meanfield_of_two_classes_equals_the_command_line(cli, tmp_path):
    path = POPULATIONS / "classes.toml"
    cli("meanfield", path, "--out", tmp_path)
    result = popsim.meanfield(popsim.Scenario.from_file(path))
    assert result.to_csv() == (tmp_path / "trajectory.csv").read_text()
    header = (tmp_path / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert result.columns == header
    assert result.populations == ["fast", "slow"] and result.strategies == [3, 3]
    assert result.n == 6 and result.x.shape == (len(result), 6)
    assert result.lambda_.shape == (len(result), 2)  # one rate per class
    assert np.all(result.lambda_[:, 0] == 1.0) and np.all(result.lambda_[:, 1] == 0.1)
    x_slow, y_slow = result.block("slow")
    assert np.array_equal(x_slow, result.x[:, 3:]) and np.array_equal(
        result.column("x.slow.2"), result.x[:, 4])
    # Each class keeps its mass 0.5 (the solver's conservation, to rounding).
    assert np.max(np.abs(x_slow.sum(axis=1) + y_slow.sum(axis=1) - 0.5)) < 1e-12
    # y.<p> is the population's transit share summed in the writer's order: equal to rounding.
    assert np.allclose(result.column("y.slow"), y_slow.sum(axis=1), rtol=0, atol=1e-15)
    frame = result.to_pandas()
    assert list(frame.columns) == header and frame.shape == (len(result), len(header))


def test_simulate_and_validate_two_populations(cli, tmp_path):
    path = POPULATIONS / "bimatrix.toml"
    scenario = popsim.Scenario.from_file(path).set(CHEAP)
    cli("simulate", path, *sets(CHEAP), "--seed", 5, "--out", tmp_path / "s")
    result = popsim.simulate(scenario, seed=5)
    assert result.to_csv() == (tmp_path / "s" / "trajectory.csv").read_text()
    assert len(result.rate_updates) == 2
    assert np.array_equal(result.lambda_updates, result.rate_updates[0])
    done = cli("validate", path, *sets(CHEAP), "--N", "200,2000", "--replicates", 3, "--out",
               tmp_path / "v", check=False)
    validation = popsim.validate(scenario, N=[200, 2000], replicates=3, threads=2)
    assert done.returncode == VERDICT_STATUS[validation.verdict], done.stderr
    assert validation.passed == (validation.verdict == "pass")
    assert validation.populations_csv() == \
        (tmp_path / "v" / "validation_populations.csv").read_text()
    summary = json.loads((tmp_path / "v" / "summary.json").read_text())
    assert validation.summary["populations"] == summary["populations"]


def test_ensemble_names_every_population(tmp_path):
    scenario = popsim.Scenario.from_file(POPULATIONS / "classes.toml").set(CHEAP)
    result = popsim.ensemble(scenario, replicates=3, threads=2, keep_paths=True)
    assert result.populations == ["fast", "slow"] and result.n == 6
    assert "lambda.slow" in result.quantities and "x.fast.1" in result.quantities
    assert result.paths.shape[2] == 12  # x and y of both classes
    # (the mean of three 0.1 is 0.1 to rounding)
    assert np.allclose(result["lambda.slow"].mean, 0.1, rtol=0, atol=1e-15)


def plot(*words):
    import subprocess
    import sys
    return subprocess.run([sys.executable, str(ROOT / "tools" / "plot.py"), *map(str, words)],
                          capture_output=True, text=True)


def test_figures_per_population(cli, tmp_path):
    path = POPULATIONS / "classes.toml"
    cli("meanfield", path, *sets(CHEAP), "--out", tmp_path / "meanfield")
    cli("ensemble", path, *sets(CHEAP), "--replicates", 2, "--out", tmp_path / "ensemble")
    done = plot("run", tmp_path)
    assert done.returncode == 0, done.stderr
    drawn = sorted(p.name for p in (tmp_path / "figures").iterdir())
    assert drawn == ["simplex_fast.png", "simplex_slow.png", "trajectory_fast.png",
                     "trajectory_slow.png"], drawn  # fixed rates: no lambda figure
    refused = plot("trajectory", tmp_path / "meanfield")
    assert refused.returncode == 2 and "choose one with --population (allowed: fast, slow)" \
        in refused.stderr, refused.stderr
    done = plot("simplex", tmp_path / "meanfield", "--population", "slow")
    assert done.returncode == 0 and (tmp_path / "meanfield" / "simplex_slow.png").is_file()


def test_python_figures_per_population():
    import matplotlib
    import matplotlib.text
    matplotlib.use("Agg")
    import pytest
    scenario = popsim.Scenario.from_file(POPULATIONS / "classes.toml").set(CHEAP)
    mean_field = popsim.meanfield(scenario)
    ensemble = popsim.ensemble(scenario, replicates=2, threads=2)
    fig = popsim.plot.trajectory(mean_field, ensemble, population="fast")
    texts = {t.get_text() for t in fig.findobj(matplotlib.text.Text)}
    assert {"mean field, fast", "mean of 2 runs, fast"} <= texts, texts
    slow = popsim.plot.trajectory(mean_field, population="slow")
    x_slow, _ = mean_field.block("slow")
    drawn = slow.axes[0].lines[0].get_ydata()  # strategy 1 of the slow class
    assert np.array_equal(drawn, x_slow[:, 0])
    with pytest.raises(ValueError, match="population="):
        popsim.plot.simplex(mean_field)
