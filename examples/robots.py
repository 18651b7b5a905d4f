#!/usr/bin/python3
"""Task allocation for a robot swarm, with popsim from Python.

N robots share four tasks at four sites. A task's payoff falls as more robots crowd it (a
congestion game: F_i(x) = -(alpha_i + beta_i x_i^2), alpha_i the task's base cost, beta_i how
badly it congests), and a robot that switches tasks drives from one site to the other first,
out of work for the travel time d_ji. Each robot reconsiders its task at the jumps of a Poisson
clock of rate lambda (Smith protocol). The game is strictly monotone, so the swarm settles on
the equilibrium allocation, the sooner the larger lambda; but a small swarm never settles
exactly, and the more eagerly its robots reconsider, the more of them are on the road. This
script measures both against lambda.

    PYTHONPATH=build/python /usr/bin/python3 examples/robots.py [OUT]   (default out/robots)

Writes OUT/trajectory.png (the mean field and an ensemble of swarms at lambda = 1) and
OUT/lambda_sweep.png (robot-time spent on the road, distance to the equilibrium at the end,
against lambda), and prints the numbers.
"""
import os
import sys

import numpy as np

import popsim

SITES = np.array([[0.0, 0.0], [2.0, 0.0], [0.0, 1.5], [2.0, 1.5]])  # km
SPEED = 2.0  # km per unit of time
ROBOTS = 200


def swarm_scenario():
    """The task-allocation game as a dict with the keys of a scenario file."""
    travel = np.linalg.norm(SITES[:, None, :] - SITES[None, :, :], axis=2) / SPEED
    scenario = popsim.Scenario.from_dict({
        "name": "robots",
        "game": {"kind": "congestion", "alpha": [0.0, 0.1, 0.2, 0.3],
                 "beta": [2.0, 1.5, 1.0, 1.0], "exponent": 2.0},
        "protocol": {"kind": "smith"},
        "delays": {"kind": "matrix", "d": travel},
        "initial": {"x": [0.85, 0.05, 0.05, 0.05]},  # the swarm starts at the depot's task
        "rate": {"policy": "fixed", "lambda": 1.0},
        "time": {"horizon": 40.0, "output_step": 0.1},
        "agents": {"N": ROBOTS, "seed": 2024},
    })
    # The revision scale: 90% of the largest that keeps switch probabilities below 1.
    rho_max = popsim.check(scenario.copy().set("protocol.rho", 1e-6))["rho_max"]
    return scenario.set("protocol.rho", 0.9 * rho_max)


def main(out):
    os.makedirs(out, exist_ok=True)
    scenario = swarm_scenario()
    analysis = popsim.check(scenario)
    equilibrium = np.array(analysis["nash_equilibria"][0])
    print(f"equilibrium task shares: {np.round(equilibrium, 3)}, rho = "
          f"{scenario.to_dict()['protocol']['rho']:.3f}")

    meanfield = popsim.meanfield(scenario)
    swarms = popsim.ensemble(scenario, replicates=64)
    popsim.plot.save(popsim.plot.trajectory(meanfield, swarms),
                     os.path.join(out, "trajectory.png"))
    print(f"lambda = 1: mean field final transit {meanfield.transit[-1]:.4f}, swarms "
          f"{swarms['y'].mean[-1]:.4f} +- {swarms['y'].sd[-1]:.4f}")

    rates = [0.25, 0.5, 1.0, 2.0, 4.0, 8.0]
    sweep = popsim.sweep(scenario, {"rate.lambda": rates}, replicates=64, keep_paths=True)
    table = sweep.to_pandas()
    table["road_time"] = [road_time(e).mean() for e in sweep.ensembles]
    print(table[["rate.lambda", "road_time", "y_final_mean", "dist_ne_final_mean"]]
          .to_string(index=False))
    draw_sweep(rates, sweep, os.path.join(out, "lambda_sweep.png"))
    print(f"wrote {out}/trajectory.png and {out}/lambda_sweep.png")


def road_time(ensemble):
    """Per swarm: the integral over time of the share of robots on the road (sum of y_i), from
    the replicates' paths (R x T x 2n)."""
    n = ensemble.n
    on_road = ensemble.paths[:, :, n:].sum(axis=2)
    dt = np.diff(ensemble.t)
    return ((on_road[:, 1:] + on_road[:, :-1]) / 2 * dt).sum(axis=1)


def draw_sweep(rates, sweep, path):
    """Robot-time on the road and the distance to the equilibrium at the end: the mean and the
    5-95% range over the swarms, against lambda."""
    import matplotlib.pyplot as plt
    fig, (road, distance) = plt.subplots(1, 2, figsize=(7.0, 2.8))
    times = [road_time(e) for e in sweep.ensembles]
    road.fill_between(rates, [np.quantile(t, 0.05) for t in times],
                      [np.quantile(t, 0.95) for t in times], alpha=0.25)
    road.plot(rates, [t.mean() for t in times], "o-")
    road.set_ylabel("robot-time on the road")
    final = [e["dist_ne"] for e in sweep.ensembles]
    distance.fill_between(rates, [s.q05[-1] for s in final], [s.q95[-1] for s in final],
                          alpha=0.25)
    distance.plot(rates, [s.mean[-1] for s in final], "o-")
    distance.set_ylabel("distance to the equilibrium at t = 40")
    for ax in (road, distance):
        ax.set_xscale("log", base=2)
        ax.set_xlabel("revision rate $\\lambda$")
    fig.suptitle(f"{ROBOTS} robots, 64 swarms per rate")
    fig.tight_layout()
    popsim.plot.save(fig, path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "robots"))
