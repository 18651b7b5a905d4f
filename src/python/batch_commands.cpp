// ensemble, sweep, validate and tune_bench as library calls: the plans, batches and reductions
// of the command line's ensemble, validate and tune-bench, without checkpoints or files. A
// progress callback, called from the waiting Python thread, sees the finished replicates.
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "interrupt.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/io/bench_summary.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/io/sweep_summary.hpp"
#include "popsim/io/sweep_table.hpp"
#include "popsim/io/validation_csv.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/bench_file.hpp"
#include "popsim/scenario/run.hpp"
#include "popsim/validate/meanfield_check.hpp"
#include "popsim/validate/population_errors.hpp"
#include "results.hpp"

namespace popsim::python {
namespace {

// Counts finished replicates for a Python progress callback progress(done, total).
class ProgressReport {
 public:
  explicit ProgressReport(py::object callback) : callback_(std::move(callback)) {}

  BatchOptions options() {
    BatchOptions options;
    if (!callback_.is_none())
      options.on_finished = [this](const ReplicateRecord&) {
        done_.fetch_add(1, std::memory_order_relaxed);
      };
    return options;
  }
  void set_total(long total) { total_.store(total, std::memory_order_relaxed); }
  // With the GIL held (run_interruptible's tick).
  std::function<void()> tick() {
    if (callback_.is_none()) return {};
    return [this] {
      const long total = total_.load(std::memory_order_relaxed);
      if (total > 0) callback_(done_.load(std::memory_order_relaxed), total);
    };
  }

 private:
  py::object callback_;
  std::atomic<long> done_{0};
  std::atomic<long> total_{0};
};

long total_of(const std::vector<int>& replicates) {
  long total = 0;
  for (int r : replicates) total += r;
  return total;
}

// As the program's --threads: asked for (default every core) and run (at most every core).
ThreadCount thread_count(std::optional<int> threads) {
  return threads_for(threads.value_or(default_threads()), "threads");
}

// The plan's ensembles, run on one pool: one EnsembleData per ensemble, each with the
// summary.json of popsim ensemble (wall_s from `start`), and the agent events of all of them.
struct PlanRun {
  std::vector<std::shared_ptr<EnsembleData>> ensembles;
  std::uint64_t events = 0;
};

PlanRun run_plan(const EnsemblePlan& plan, ThreadCount threads, bool keep_paths,
                 ProgressReport& progress, Clock::time_point start) {
  progress.set_total(total_of(plan.replicates()));
  AgentEnsembles run =
      run_agent_ensembles(plan.runs(), plan.replicates(), threads.used, progress.options());
  PlanRun out{{}, run.events};
  for (std::size_t k = 0; k < plan.ensembles.size(); ++k)
    out.ensembles.push_back(std::make_shared<EnsembleData>(
        plan.ensembles[k].scenario, std::move(run.stores[k]), keep_paths, threads.used,
        plan.ensembles[k].point.overrides));
  const double wall_s = seconds_since(start);
  for (std::size_t k = 0; k < out.ensembles.size(); ++k) {
    EnsembleData& data = *out.ensembles[k];
    const PlannedEnsemble& e = plan.ensembles[k];
    nlohmann::ordered_json summary =
        ensemble_summary_json(e.scenario, e.replicates, threads, data.store_bytes, wall_s);
    if (!plan.axes.empty()) {  // as the point's summary.json of popsim ensemble --sweep
      summary["sweep"] = sweep_point_json(e.point);
      summary["metrics"] = ensemble_metrics_json(data.metrics, SweepMetricOptions{});
    }
    data.summary = summary.dump();
  }
  // The batch counts the events of all its ensembles together.
  if (out.ensembles.size() == 1) out.ensembles.front()->events = out.events;
  return out;
}

std::shared_ptr<EnsembleData> ensemble(const ScenarioHandle& handle, std::optional<int> replicates,
                                       std::optional<int> threads,
                                       std::optional<std::uint64_t> seed, bool keep_paths,
                                       py::object progress_callback) {
  ProgressReport progress(std::move(progress_callback));
  std::shared_ptr<EnsembleData> data;
  run_interruptible(
      [&] {
        const auto start = Clock::now();
        const EnsemblePlan plan = with_seed(handle, seed).plan_ensembles({}, replicates);
        data = run_plan(plan, thread_count(threads), keep_paths, progress, start).ensembles.front();
      },
      progress.tick());
  return data;
}

std::unique_ptr<SweepData> sweep(
    const ScenarioHandle& handle,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& axes,
    std::optional<int> replicates, std::optional<int> threads, std::optional<std::uint64_t> seed,
    bool keep_paths, py::object progress_callback) {
  ProgressReport progress(std::move(progress_callback));
  auto data = std::make_unique<SweepData>();
  for (const auto& [key, values] : axes) data->axes.push_back({key, values});
  run_interruptible(
      [&] {
        const auto start = Clock::now();
        const EnsemblePlan plan = with_seed(handle, seed).plan_ensembles(data->axes, replicates);
        PlanRun run = run_plan(plan, thread_count(threads), keep_paths, progress, start);
        data->ensembles = std::move(run.ensembles);
        data->events = run.events;
        std::vector<EnsembleStatistics> statistics;
        std::vector<PointMetrics> metrics;
        for (const PlannedEnsemble& e : plan.ensembles) data->points.push_back(e.point);
        for (const auto& e : data->ensembles) {
          statistics.push_back(e->statistics);
          metrics.push_back(e->metrics);
        }
        data->table = sweep_csv(data->axes, data->points, statistics, metrics);
      },
      progress.tick());
  return data;
}

std::unique_ptr<ValidationData> validate(const ScenarioHandle& handle,
                                         std::optional<std::vector<Count>> sizes,
                                         std::optional<int> replicates, std::optional<int> threads,
                                         std::optional<std::uint64_t> seed,
                                         std::optional<std::string> method,
                                         py::object progress_callback) {
  ProgressReport progress(std::move(progress_callback));
  auto data = std::make_unique<ValidationData>();
  run_interruptible(
      [&] {
        const auto start = Clock::now();
        ScenarioHandle seeded = with_seed(handle, seed);
        if (method) seeded.set("agents.method", "\"" + *method + "\"");  // as --method does
        const Scenario base = seeded.load(Uses::kMeanfield | Uses::kAgents | Uses::kValidation);
        const std::vector<Count> N = validation_sizes(sizes.value_or(base.validate.N), "N");
        const int count = replicates.value_or(base.validate.replicates);
        check_validation_replicates(count, replicates ? "replicates" : "validate.replicates");
        const ThreadCount workers = thread_count(threads);
        const std::vector<Scenario> scenarios = seeded.plan_validation(N);
        const Trajectory meanfield = solve_meanfield(base).path;
        std::vector<AgentRun> runs;
        for (const Scenario& scenario : scenarios) runs.push_back(scenario.agent_run());
        const std::vector<int> counts(N.size(), count);
        progress.set_total(total_of(counts));
        const AgentEnsembles run =
            run_agent_ensembles(runs, counts, workers.used, progress.options());
        for (std::size_t k = 0; k < N.size(); ++k)
          data->rows.push_back(validation_row(N[k], run.stores[k], meanfield));
        data->verdict = judge_validation(data->rows);
        nlohmann::ordered_json summary =
            validation_summary_json(base, data->rows, data->verdict, workers, seconds_since(start));
        if (base.population_count() > 1) {  // as popsim validate: per population
          const auto errors = population_errors(run.stores, meanfield, base.layout());
          data->populations_table = validation_populations_csv(base, N, errors);
          summary["populations"] = population_validation_json(base, N, errors);
        }
        data->summary = summary.dump();
      },
      progress.tick());
  return data;
}

std::unique_ptr<BenchData> tune_bench(const std::string& path, std::optional<int> threads) {
  auto data = std::make_unique<BenchData>();
  run_interruptible([&] {
    const auto start = Clock::now();
    data->spec = load_bench(path);
    const ThreadCount workers = thread_count(threads);
    data->results = run_bench(data->spec, workers.used, nullptr);
    data->summary =
        bench_summary_json(data->spec, data->results, workers, seconds_since(start)).dump();
  });
  return data;
}

}  // namespace

void bind_batch_commands(py::module_& m) {
  m.def("ensemble", &ensemble, py::arg("scenario"), py::arg("replicates"), py::arg("threads"),
        py::arg("seed"), py::arg("keep_paths"), py::arg("progress"));
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("axes"), py::arg("replicates"),
        py::arg("threads"), py::arg("seed"), py::arg("keep_paths"), py::arg("progress"));
  m.def("validate", &validate, py::arg("scenario"), py::arg("N"), py::arg("replicates"),
        py::arg("threads"), py::arg("seed"), py::arg("method"), py::arg("progress"));
  m.def("tune_bench", &tune_bench, py::arg("path"), py::arg("threads"));
}

}  // namespace popsim::python
