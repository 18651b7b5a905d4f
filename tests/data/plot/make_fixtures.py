#!/usr/bin/python3
"""Regenerates the synthetic popsim output folders that tests/cli/plot_test.sh plots.

Not popsim itself: a small numpy stand-in with the same file formats (docs/outputs.md) and
realistic content, so tools/plot.py can be developed before the simulator exists.
The model is the paper's RPS game (a = 1, b = 2) with the Smith protocol (rho = 1/4) and delays
d_ji = |i - j|: the mean field by explicit Euler on a grid that holds the delays exactly, the
agents by tau-leaping (multinomial switches per step, arrivals after exactly d_ji). Fixed seeds,
so the output is the same on every run.

    tests/data/plot/make_fixtures.py        # rewrites fig1/, tuned/ and incomplete/ beside it
"""
import json
import os
import shutil

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
A = np.array([[0.0, -1.0, 2.0], [2.0, 0.0, -1.0], [-1.0, 2.0, 0.0]])  # rps, a = 1, b = 2
RHO = 0.25
N_STRATEGIES = 3
DELAY = np.abs(np.subtract.outer(np.arange(3), np.arange(3))).astype(float)  # d[j, i]
NASH = np.full(3, 1.0 / 3.0)
X0 = np.array([0.6, 0.3, 0.1])


def smith_terms(x):
    """Switch probabilities r[.., j, i], storage S, grad S and V-bar for states x (R, n)."""
    p = x @ A.T
    gain = np.maximum(p[:, None, :] - p[:, :, None], 0.0)  # gain[r, j, i] = [p_i - p_j]_+
    r = RHO * gain
    storage = 0.5 * RHO * np.einsum("rj,rji->r", x, gain**2)
    grad = 0.5 * RHO * np.sum(gain**2, axis=2)  # dS/dx_k = rho/2 sum_j [p_j - p_k]_+^2
    inflow = np.einsum("rj,rji->ri", x, r)
    v_bar = inflow - x * r.sum(axis=2)
    return r, storage, grad, v_bar


class Algorithm1:
    """The paper's Algorithm 1, one independent copy per replicate."""

    def __init__(self, replicates, lambda0, delta=0.25):
        b = np.linalg.norm(A, 2)
        d_i = DELAY.sum(axis=0)
        self.b = b
        self.m = (1 + 2 * RHO * b * np.sqrt(3)) * 3 * np.sqrt(np.sum(d_i**2))
        self.delta = delta
        self.lam = np.full(replicates, lambda0)
        self.t_last = np.zeros(replicates)
        self.updates = [[0.0, lambda0]]  # of replicate 0

    def observe(self, t, grad, v_bar):
        f = self.m * (self.b * np.linalg.norm(v_bar, axis=1) + np.linalg.norm(grad, axis=1))
        descent = np.einsum("ri,ri->r", grad, v_bar)
        proposal = np.where(f > 0, -0.5 * descent / np.where(f > 0, f, 1.0), 0.0)
        update = (t >= self.t_last + 2 * DELAY.max() - 1e-9) & (f > 0)
        update &= (descent + self.lam * f / (1 - self.delta) >= 0) & (proposal > 0)
        self.lam = np.where(update, proposal, self.lam)
        self.t_last = np.where(update, t, self.t_last)
        if update[0]:
            self.updates.append([round(t, 10), float(self.lam[0])])


class FixedRate:
    def __init__(self, replicates, lam):
        self.lam = np.full(replicates, lam)
        self.updates = [[0.0, lam]]

    def observe(self, t, grad, v_bar):
        pass


def run(policy, horizon, h, output_step, replicates=1, agents=None, seed=1):
    """Integrates (agents=None) or simulates R replicates; returns times and rows (R, T, 2n+4)."""
    rng = np.random.default_rng(seed)
    n, lag = N_STRATEGIES, np.rint(DELAY / h).astype(int)
    slots = lag.max() + 1
    pending = np.zeros((slots, replicates, n, n))
    x = np.tile(X0, (replicates, 1))
    if agents:
        x = np.rint(x * agents) / agents
    y_to = np.zeros((replicates, n))
    steps, every = int(round(horizon / h)), int(round(output_step / h))
    times, rows = [], []
    for k in range(steps + 1):
        t = k * h
        r, storage, grad, v_bar = smith_terms(x)
        policy.observe(t, grad, v_bar)
        if k % every == 0:
            dist = np.linalg.norm(x - NASH, axis=1)
            lam = policy.lam[:, None]
            rows.append(np.hstack([x, y_to, y_to.sum(1, keepdims=True), lam, storage[:, None],
                                   dist[:, None]]))
            times.append(t)
        if k == steps:
            break
        prob = h * policy.lam[:, None, None] * r
        if agents:
            counts = np.rint(x * agents).astype(np.int64)
            leave = np.empty_like(prob)
            for j in range(n):
                stay = 1.0 - prob[:, j, :].sum(axis=1, keepdims=True)
                draw = rng.multinomial(counts[:, j], np.hstack([prob[:, j, :], stay]))
                leave[:, j, :] = draw[:, :n] / agents
        else:
            leave = prob * x[:, :, None]
        arrive = pending[k % slots].copy()
        pending[k % slots] = 0.0
        for j in range(n):
            for i in range(n):
                if i != j:
                    pending[(k + lag[j, i]) % slots, :, j, i] += leave[:, j, i]
        x = x - leave.sum(axis=2) + arrive.sum(axis=1)
        y_to = y_to + leave.sum(axis=1) - arrive.sum(axis=1)
    return np.array(times), np.stack(rows, axis=1)


QUANTITIES = [f"x{i}" for i in (1, 2, 3)] + [f"y{i}" for i in (1, 2, 3)] + [
    "y", "lambda", "storage", "dist_ne"]


def number(v, digits=9):
    return f"{v:.{digits}g}" if np.isfinite(v) else ""


def write_trajectory(folder, times, rows):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "trajectory.csv"), "w") as out:
        out.write(",".join(["t"] + QUANTITIES) + "\n")
        for t, row in zip(times, rows):
            out.write(",".join([number(t)] + [number(v) for v in row]) + "\n")


def write_ensemble(folder, times, rows, names=QUANTITIES, digits=9):
    """Writes the statistics of `names` only (the tuned fixture omits two, to stay small)."""
    os.makedirs(folder, exist_ok=True)
    stats = [np.mean(rows, 0), np.std(rows, 0, ddof=1)] + list(
        np.quantile(rows, [0.05, 0.5, 0.95], axis=0))
    with open(os.path.join(folder, "ensemble.csv"), "w") as out:
        out.write("t,quantity,mean,sd,q05,q50,q95\n")
        for name in names:
            q = QUANTITIES.index(name)
            for k, t in enumerate(times):
                fields = [number(s[k, q], digits) for s in stats]
                out.write(",".join([number(t), name] + fields) + "\n")


def write_summary(folder, command, scenario, **extra):
    summary = {"command": command, "scenario": scenario, "version": "0.1.0", "wall_s": 0.42}
    summary.update(extra)
    with open(os.path.join(folder, "summary.json"), "w") as out:
        json.dump(summary, out, indent=2)
        out.write("\n")


def final_row(times, rows):
    return dict(zip(["t"] + QUANTITIES, [float(times[-1])] + [float(v) for v in rows[-1]]))


def write_run(folder, scenario, make_policy, horizon, h, output_step, agents, replicates,
              **ensemble_format):
    policy = make_policy(1)
    times, mf = run(policy, horizon, h, output_step)
    write_trajectory(os.path.join(folder, "meanfield"), times, mf[0])
    write_summary(os.path.join(folder, "meanfield"), "meanfield", scenario,
                  steps=int(round(horizon / h)), lambda_updates=policy.updates,
                  final=final_row(times, mf[0]))
    ensemble = os.path.join(folder, "ensemble")
    times, reps = run(make_policy(replicates), horizon, h, output_step, replicates, agents)
    write_ensemble(ensemble, times, reps, **ensemble_format)
    write_summary(ensemble, "ensemble", scenario, replicates=replicates, threads=2, seed=1)
    write_trajectory(os.path.join(ensemble, "replicate0"), times, reps[0])
    return times, mf[0]


def write_validation(folder, scenario, mf, sizes=(1000, 10000, 100000), replicates=16):
    os.makedirs(folder, exist_ok=True)
    lines, means = ["N,replicates,sup_error_mean,sup_error_ci95,mean_path_error"], []
    for size in sizes:
        _, reps = run(FixedRate(replicates, 1.0), 30.0, 0.01, 0.1, replicates, size, seed=7)
        gap = np.abs(reps[:, :, :3] - mf[None, :, :3]).max(axis=2)
        sup = gap.max(axis=1)
        ci = 1.96 * sup.std(ddof=1) / np.sqrt(replicates)
        means.append(sup.mean())
        lines.append(f"{size},{replicates},{sup.mean():.9g},{ci:.9g},{gap.mean():.9g}")
    with open(os.path.join(folder, "validation.csv"), "w") as out:
        out.write("\n".join(lines) + "\n")
    slope = float(np.polyfit(np.log(sizes), np.log(means), 1)[0])
    write_summary(folder, "validate", scenario, N=list(sizes),
                  sup_error_mean=[float(m) for m in means], slope=slope,
                  **{"pass": bool(abs(slope + 0.5) < 0.15)})


def main():
    for name in ("fig1", "tuned", "incomplete"):
        shutil.rmtree(os.path.join(HERE, name), ignore_errors=True)
    fig1 = os.path.join(HERE, "fig1")
    _, mf = write_run(fig1, "paper-fig1", lambda r: FixedRate(r, 1.0), 30.0, 0.01, 0.1,
                      agents=2000, replicates=32)
    write_validation(os.path.join(fig1, "validate"), "paper-fig1", mf)
    # Algorithm 1 cuts lambda by four orders of magnitude at t = 4 and then in small steps, so
    # the run is long and the grid coarse (h = 0.5 still holds the delays exactly).
    write_run(os.path.join(HERE, "tuned"), "paper-fig3", lambda r: Algorithm1(r, 1.0), 20000.0,
              0.5, 40.0, agents=1000000, replicates=16, names=QUANTITIES[:8], digits=6)
    # A run folder whose mean-field trajectory is missing (its summary is there).
    incomplete = os.path.join(HERE, "incomplete", "meanfield")
    os.makedirs(incomplete)
    shutil.copy(os.path.join(fig1, "meanfield", "summary.json"), incomplete)


if __name__ == "__main__":
    main()
