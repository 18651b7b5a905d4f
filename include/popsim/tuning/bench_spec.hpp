// A tune-bench file: which rate policies to compare on which games, with what thresholds,
// horizon and agent ensemble (docs/tuning.md, "Bench files"). Plain data; read and checked by
// load_bench (scenario/bench_file.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "popsim/agents/simulate.hpp"
#include "popsim/core/types.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

// The epsilon-neighbourhood of the Nash equilibria: distance to the nearest one and the share
// in transit, both at most these.
struct BenchThresholds {
  double distance = 0.01;
  double transit = 1e-3;
};

struct BenchAgents {
  bool enabled = true;
  Count N = 100000;
  int replicates = 4;
  std::uint64_t seed = 1;
  std::optional<AgentMethod> method;  // agents.method of every game (default: each file's)
};

// policy = "fixed-oracle" (bench files only): the best fixed rate in hindsight, searched for
// on the mean field over [lambda_min, lambda] (tuning/fixed_oracle.hpp); that rate is then the
// case's fixed rate, in the mean field and in the agents.
struct OracleSearch {
  double lambda_min = 1e-3;
  double lambda_max = 1.0;
  std::vector<double> rate_scale;  // the game's (bench_file: rate_scale), one per population
};

// One run: a game (its scenario file, with the bench's horizon, grid and agents) under one
// policy (the bench's [rate] table in place of the file's own).
struct BenchCase {
  std::string game;    // the game's scenario name
  std::string policy;  // the policy's name in the bench file
  Problem problem;
  MeanfieldSpec meanfield;
  AgentSpec agents;
  std::optional<OracleSearch> oracle = std::nullopt;  // its rate is the search's
};

struct BenchSpec {
  std::string name;
  std::string source;
  BenchThresholds thresholds;
  BenchAgents agents;
  std::vector<std::string> games;     // in file order
  std::vector<std::string> policies;  // in file order
  std::vector<BenchCase> cases;       // game-major: every policy on games[0], then games[1], ...
};

}  // namespace popsim
