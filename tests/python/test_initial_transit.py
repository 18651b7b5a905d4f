"""Agents already on the road at t = 0 (initial.y) from Python: Scenario.set and from_dict reach
the key, the mean field, the exact simulator and an ensemble start with y at t = 0, x + y stays
1, and a share that makes x + y exceed 1 is refused naming the key; initial.y_arrival's
travellers join at their time in the mean field, the simulator and an ensemble, and a time no
trip takes is refused naming the entry."""
import numpy as np
import pytest

import popsim

ROAD = {"game": {"kind": "rps"},
        "initial": {"x": [0.5, 0.25, 0.15], "y": [0.04, 0.02, 0.04]},
        "time": {"horizon": 6.0}, "agents": {"N": 5000}}


def test_meanfield_and_simulate_start_on_the_road():
    scenario = popsim.Scenario.from_dict(ROAD)
    mf = popsim.meanfield(scenario)
    assert np.array_equal(mf.y[0], [0.04, 0.02, 0.04])
    assert np.max(np.abs(mf.x.sum(axis=1) + mf.y.sum(axis=1) - 1.0)) < 1e-13
    agents = popsim.simulate(scenario, seed=3)
    # 5000 agents by the largest remainder over x and y: exactly 200, 100, 200 on the road.
    assert np.array_equal(agents.y[0] * 5000, [200, 100, 200])
    assert np.allclose((agents.x.sum(axis=1) + agents.y.sum(axis=1)) * 5000, 5000, atol=1e-9)
    # The agents follow the mean field (N = 5000: fluctuations of about 0.01).
    assert np.max(np.abs(agents.x - mf.x)) < 0.05
    ensemble = popsim.ensemble(scenario, replicates=2, threads=1)
    assert ensemble.n == 3


def test_set_reaches_initial_y_and_bad_shares_are_refused():
    scenario = popsim.Scenario.from_dict({"game": {"kind": "rps"}})
    scenario.set("initial.x", [0.6, 0.3, 0.05]).set("initial.y", [0.0, 0.0, 0.05])
    assert np.array_equal(popsim.meanfield(scenario).y[0], [0.0, 0.0, 0.05])
    scenario.set("initial.y", [0.0, 0.1, 0.05])
    with pytest.raises(Exception, match="initial.y"):
        popsim.meanfield(scenario)


def test_arrival_times_reach_every_engine_and_bad_times_are_refused():
    # Nobody switches (a zero game: equal payoffs): the travellers to 1 and 2 join at 0.55 and
    # 1.55 exactly, in the mean field (the row at t_a shows them arrived) and in the agents
    # (the first row after t_a).
    scenario = popsim.Scenario.from_dict({
        "game": {"kind": "matrix", "A": [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]},
        "initial": {"x": [0.5, 0.25, 0.15], "y": [0.0, 0.04, 0.06]},
        "time": {"horizon": 3.0, "output_step": 0.05}, "agents": {"N": 1000}})
    scenario.set("initial.y_arrival", [0.0, 0.55, 1.55])
    mf = popsim.meanfield(scenario)
    before, after = mf.t < 0.55 - 1e-12, mf.t >= 0.55 - 1e-12
    assert np.array_equal(mf.y[0], [0.0, 0.04, 0.06])
    assert np.allclose(mf.x[before, 1], 0.25, atol=1e-15)
    assert np.allclose(mf.x[after, 1], 0.29, atol=1e-15)
    agents = popsim.simulate(scenario, seed=5)
    assert np.array_equal(agents.y[agents.t < 1.55, 2] * 1000, np.full(np.sum(agents.t < 1.55), 60))
    assert np.array_equal(agents.y[agents.t > 1.55, 2], np.zeros(np.sum(agents.t > 1.55)))
    assert np.allclose((agents.x.sum(axis=1) + agents.y.sum(axis=1)) * 1000, 1000, atol=1e-9)
    # An ensemble: every replicate has all 60 on the road to 2 before 1.55 and none after.
    ensemble = popsim.ensemble(scenario, replicates=3, threads=1)
    y3 = ensemble["y3"]
    assert np.array_equal(y3.q05[ensemble.t < 1.55] * 1000, np.full(np.sum(ensemble.t < 1.55), 60))
    assert np.array_equal(y3.q95[ensemble.t > 1.55], np.zeros(np.sum(ensemble.t > 1.55)))
    scenario.set("initial.y_arrival", [0.0, 0.55, 2.5])  # no trip into 2 takes 2.5 (d <= 2)
    with pytest.raises(Exception, match=r"initial.y_arrival\[2\]"):
        popsim.meanfield(scenario)
