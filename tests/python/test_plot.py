"""popsim.plot: the figures of tools/plot.py drawn from result objects, pixel for pixel the ones
tools/plot.py draws from the command line's files of the same run."""
import numpy as np
import pytest

import popsim
from conftest import FIG1, ROOT, SMALL, sets

from popsim_plot import figures, readers  # the code tools/plot.py runs


def pixels(fig):
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba()).copy()
    figures.plt.close(fig)
    return image


@pytest.fixture(scope="module")
def runs():
    scenario = popsim.Scenario.from_file(FIG1).set(SMALL)
    return {"meanfield": popsim.meanfield(scenario),
            "ensemble": popsim.ensemble(scenario, replicates=4),
            "replicate": popsim.simulate(scenario),
            "validation": popsim.validate(scenario, N=[300, 1000, 3000], replicates=3)}


def test_figures_of_results_are_the_figures_of_the_files(runs, cli, tmp_path):
    out = tmp_path
    cli("meanfield", FIG1, *sets(SMALL), "--out", out / "meanfield")
    cli("ensemble", FIG1, *sets(SMALL), "--replicates", 4, "--out", out / "ensemble")
    cli("simulate", FIG1, *sets(SMALL), "--out", out / "replicate0")
    cli("validate", FIG1, *sets(SMALL), "--N", "300,1000,3000", "--replicates", 3, "--out",
        out / "validate", check=False)
    mean_field = readers.load_trajectory(str(out / "meanfield"))
    ensemble = readers.load_ensemble(str(out / "ensemble"))
    replicate = readers.load_trajectory(str(out / "replicate0"))
    validation = readers.load_validation(str(out / "validate"))
    pairs = {
        "trajectory": (popsim.plot.trajectory(runs["meanfield"], runs["ensemble"]),
                       figures.trajectory_figure(mean_field, ensemble)),
        "lambda": (popsim.plot.lambda_(runs["meanfield"], runs["ensemble"]),
                   figures.lambda_figure(mean_field, ensemble)),
        "simplex": (popsim.plot.simplex(runs["meanfield"], runs["replicate"]),
                    figures.simplex_figure(mean_field, replicate)),
        "validation": (popsim.plot.validation(runs["validation"]),
                       figures.validation_figure(validation)),
    }
    for name, (mine, theirs) in pairs.items():
        assert np.array_equal(pixels(mine), pixels(theirs)), name


def test_save_writes_the_figure(runs, tmp_path):
    path = tmp_path / "fig" / "trajectory.png"
    popsim.plot.save(popsim.plot.trajectory(runs["meanfield"]), str(path))
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_wrong_results_are_refused(runs):
    with pytest.raises(TypeError, match="expected an EnsembleResult"):
        popsim.plot.trajectory(runs["meanfield"], runs["meanfield"])
    with pytest.raises(TypeError, match="expected a ValidationResult"):
        popsim.plot.validation(runs["meanfield"])
