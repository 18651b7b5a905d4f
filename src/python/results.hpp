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
#include "popsim/model/problem.hpp"
#include "popsim/model/rate/policy.hpp"
#include "popsim/scenario/scenario.hpp"
#include "popsim/scenario/sweep.hpp"
#include "popsim/tuning/bench_run.hpp"
#include "popsim/tuning/sweep_metrics.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim::python {

// The populations' names and numbers of strategies, in order (one unnamed population: "").
struct PopulationNames {
  std::vector<std::string> names;
  std::vector<Index> strategies;

  explicit PopulationNames(const Problem& problem);
};

// One path: a mean field or a run of agents, with its command's summary.json (JSON text).
struct PathData {
  PathData(PathQuantities source, const Problem& problem, Trajectory trajectory,
           std::vector<std::vector<RateUpdate>> updates, std::string summary_json);

  PathQuantities quantities;  // the context of the derived columns
  PopulationNames populations;
  Trajectory path;
  std::vector<std::string> names;                     // trajectory.csv's columns after t
  std::vector<double> derived;                        // names[2n:] (from y or y.<p> on), row by row
  std::vector<std::vector<RateUpdate>> rate_updates;  // of every population
  std::string summary;
};

// One ensemble: the statistics, and every replicate's path when asked.
struct EnsembleData {
  // The statistics of `replicates` on `threads` threads; the store is kept when keep_paths. A
  // sweep point (`point` its values) also gets the sweep metrics, as popsim ensemble --sweep.
  EnsembleData(const Scenario& scenario, ReplicateStore replicates, bool keep_paths, int threads,
               std::vector<Override> point = {});

  PathQuantities quantities;
  PopulationNames populations;
  EnsembleStatistics statistics;
  std::size_t store_bytes = 0;  // what the replicates' paths took, kept or not (summary.json)
  std::optional<ReplicateStore> store;
  std::optional<std::uint64_t> events;  // agent events; unknown for a point of a sweep
  std::vector<Override> point;          // the sweep point's values; empty outside a sweep
  PointMetrics metrics;                 // of a sweep point (tuning/sweep_metrics.hpp)
  std::string summary;
};

struct ValidationData {
  std::vector<ValidationRow> rows;
  ValidationVerdict verdict;
  std::string summary;
  std::string populations_table;  // validation_populations.csv; empty for one population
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
