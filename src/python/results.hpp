// The results the Python functions return, as C++ objects that own the engines' buffers; the
// numpy arrays of python/popsim/results.py are read-only views into them (results.cpp), which
// keep them alive.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "popsim/analysis/quantities.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/ensemble/replicate_store.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/policy.hpp"
#include "popsim/scenario/scenario.hpp"
#include "popsim/scenario/sweep.hpp"
#include "popsim/tuning/bench_run.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim::python {

// What the derived quantities (storage, dist_ne) and the CSV writers need of a scenario.
struct QuantitySource {
  Game game;
  Protocol protocol;
  std::vector<Vector> equilibria;  // the Nash equilibria the analysis finds

  explicit QuantitySource(const Scenario& scenario);
  QuantityContext context() const { return {game, protocol, equilibria}; }
};

// One path: a mean field or a run of agents, with its command's summary.json (JSON text).
struct PathData {
  PathData(QuantitySource source, Trajectory trajectory, std::vector<RateUpdate> updates,
           std::string summary_json);

  QuantitySource quantities;
  Trajectory path;
  std::vector<double> derived;  // per row: y (the share in transit), storage, dist_ne
  std::vector<RateUpdate> lambda_updates;
  std::string summary;
};

// One ensemble: the statistics, and every replicate's path when asked.
struct EnsembleData {
  // The statistics of `replicates` on `threads` threads; the store is kept when keep_paths.
  EnsembleData(const Scenario& scenario, ReplicateStore replicates, bool keep_paths, int threads);

  QuantitySource quantities;
  EnsembleStatistics statistics;
  std::size_t store_bytes = 0;  // what the replicates' paths took, kept or not (summary.json)
  std::optional<ReplicateStore> store;
  std::optional<std::uint64_t> events;  // agent events; unknown for a point of a sweep
  std::string summary;
};

struct ValidationData {
  std::vector<ValidationRow> rows;
  ValidationVerdict verdict;
  std::string summary;
};

struct SweepData {
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;
  std::vector<std::shared_ptr<EnsembleData>> ensembles;
  std::uint64_t events = 0;
  std::string table;  // sweep.csv
};

struct BenchData {
  BenchSpec spec;
  BenchResults results;
  std::string summary;
};

}  // namespace popsim::python
