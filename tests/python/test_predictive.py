"""The predictive rate policy from Python: a scenario key like any other (Scenario.set), and
tune_bench's rows with the fixed-oracle (docs/tuning.md)."""
import numpy as np

import popsim
from conftest import ROOT

RPS = ROOT / "tools" / "scenarios" / "tuning" / "rps.toml"
BENCH = ROOT / "tests" / "data" / "predictive_bench.toml"


def test_predictive_policy_via_scenario_set():
    scenario = popsim.Scenario.from_file(RPS).set({"time.horizon": 60.0, "meanfield.step": 0.1})
    scenario = scenario.set("rate.policy", "predictive")
    result = popsim.meanfield(scenario)
    updates = result.lambda_updates
    assert updates[0, 1] == 1.0  # lambda_0
    assert len(updates) > 1  # it decided to change the rate
    assert np.all(updates[:, 1] >= 0.01) and np.all(updates[:, 1] <= 1.0)  # [lambda_min, lambda_0]


def test_tune_bench_rows_include_the_fixed_oracle():
    result = popsim.tune_bench(BENCH, threads=1)
    policies = [row["policy"] for row in result.rows]
    assert policies == ["fixed-0.2", "fixed-oracle", "predictive"]
    times = {row["policy"]: row for row in result.rows}
    # The oracle searched over the fixed rates, 0.2 among the ones it could pick: it is no later.
    assert times["fixed-oracle"]["reached"]
    assert times["fixed-oracle"]["t_reach"] <= times["fixed-0.2"]["t_reach"]
    assert "MF ms per decision" in result.markdown


def test_tune_bench_cases_report_the_decisions():
    cases = {c["policy"]: c for c in popsim.tune_bench(BENCH, threads=1).cases}
    assert cases["predictive"]["decisions"] > 0
    assert cases["predictive"]["decision_seconds"] > 0.0
    assert cases["fixed-oracle"]["decisions"] == 0
