"""Game.from_callable: a payoff map written in Python runs in the mean field, check() and the
agents, and a Python rock-paper-scissors gives the built-in game's results."""
import numpy as np
import pytest

import popsim
from conftest import FIG1, SMALL

A, B = 1.0, 2.0
RPS = np.array([[0.0, -A, B], [B, 0.0, -A], [-A, B, 0.0]])


def rps(x):
    # The built-in rps is the matrix game A x with this A; written out, the sums are in the
    # order Eigen's product adds them, so the payoffs are the same doubles.
    return [-A * x[1] + B * x[2], B * x[0] - A * x[2], -A * x[0] + B * x[1]]


def both(**more):
    """fig1 with the built-in game, and the same with the Python one."""
    builtin = popsim.Scenario.from_file(FIG1).set({**SMALL, **more})
    python = builtin.copy().set_game(popsim.Game.from_callable(rps, 3))
    return builtin, python


def test_the_mean_field_of_a_python_rps_is_the_built_in_one():
    builtin, python = both()
    a, b = popsim.meanfield(builtin), popsim.meanfield(python)
    assert np.allclose(a.x, b.x, rtol=0, atol=1e-14) and np.allclose(a.y, b.y, rtol=0, atol=1e-14)
    assert np.allclose(a.dist_ne, b.dist_ne, atol=1e-9)


def test_the_agents_of_a_python_rps_are_the_built_in_ones():
    # Same random stream and payoffs equal to rounding: a decision could only differ where a
    # uniform draw falls within rounding of a threshold, so the paths are the same.
    builtin, python = both()
    assert np.array_equal(popsim.simulate(builtin, seed=3).x, popsim.simulate(python, seed=3).x)
    tau = {"agents.method": "tau-leap", "agents.N": 10**6}
    builtin, python = both(**tau)
    assert np.array_equal(popsim.simulate(builtin).x, popsim.simulate(python).x)


def test_ensembles_of_a_python_game_run_on_several_threads():
    _, python = both()
    one = popsim.ensemble(python, replicates=4, threads=1)
    two = popsim.ensemble(python, replicates=4, threads=2)
    assert np.array_equal(one.mean, two.mean, equal_nan=True)


def test_check_of_a_python_rps_agrees_with_the_built_in_one():
    builtin, python = both()
    exact, sampled = popsim.check(builtin), popsim.check(python)
    assert sampled["game"] == {"kind": "callable"}
    assert sampled["nash_method"] == "extragradient" and not sampled["contractivity_exact"]
    assert np.allclose(sampled["nash_equilibria"], exact["nash_equilibria"], atol=1e-8)
    # B, contractivity and rho_max from samples of X_ext and finite differences: a linear
    # game's are exact up to the differences' rounding.
    assert sampled["B"] == pytest.approx(exact["B"], rel=1e-6)
    assert sampled["contractivity_eigenvalue"] == pytest.approx(
        exact["contractivity_eigenvalue"], abs=1e-6)
    assert sampled["rho_max"] == pytest.approx(exact["rho_max"], rel=1e-9)
    assert sampled["contractive"] == exact["contractive"]


def test_a_given_jacobian_is_used():
    game = popsim.Game.from_callable(rps, 3, jacobian=lambda x: RPS)
    assert np.array_equal(game.jacobian([0.2, 0.3, 0.5]), RPS)
    assert np.allclose(popsim.Game.from_callable(rps, 3).jacobian([0.0, 0.5, 0.5]), RPS,
                       atol=1e-8)  # finite differences, one-sided at x_1 = 0
    scenario = popsim.Scenario.from_file(FIG1).set_game(game)
    assert popsim.check(scenario)["B"] == pytest.approx(np.linalg.norm(RPS, 2), rel=1e-12)


def test_a_dict_takes_a_game_and_its_size_sizes_the_scenario():
    congestion = popsim.Game.from_callable(lambda x: -(1.0 + x ** 2), 4)
    scenario = popsim.Scenario.from_dict({"game": congestion, "time": {"horizon": 5.0}})
    result = popsim.meanfield(scenario)
    assert result.x.shape == (51, 4)
    assert np.allclose(result.x[0], 0.25)  # the default initial state, the barycenter
    with pytest.raises(popsim.ScenarioError, match="has no TOML form"):
        scenario.to_toml()


def test_errors_of_the_python_function_reach_the_caller():
    with pytest.raises(ValueError, match=r"returned an array of shape \(2,\), expected \(3,\)"):
        popsim.Game.from_callable(lambda x: x[:2], 3)
    with pytest.raises(ValueError, match="at least 2 strategies"):
        popsim.Game.from_callable(rps, 1)

    calls = []

    def failing(x):
        calls.append(1)
        if len(calls) > 50:
            raise ZeroDivisionError("from the payoff function")
        return rps(x)

    scenario = popsim.Scenario.from_file(FIG1).set(SMALL)
    with pytest.raises(ZeroDivisionError, match="from the payoff function"):
        popsim.meanfield(scenario.set_game(popsim.Game.from_callable(failing, 3)))
    nan = popsim.Game.from_callable(lambda x: [float("nan")] * 3 if x[0] < 0.5 else rps(x), 3)
    with pytest.raises(popsim.RuntimeFailure, match="not finite|non-finite"):
        popsim.meanfield(popsim.Scenario.from_file(FIG1).set(SMALL).set_game(nan))
