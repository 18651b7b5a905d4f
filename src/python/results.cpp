// The result objects of _popsim and their numpy views. A view is read-only (the C++ object's
// CSV writers read the same memory) and its base is the Python object that owns the buffer, so
// the buffer lives as long as any array over it.
#include "results.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "popsim/analysis/nash.hpp"
#include "popsim/io/bench_report.hpp"
#include "popsim/io/ensemble_csv.hpp"
#include "popsim/io/trajectory_csv.hpp"
#include "popsim/io/validation_csv.hpp"

namespace popsim::python {

PopulationNames::PopulationNames(const Problem& problem) {
  for (int p = 0; p < problem.population_count(); ++p) {
    names.push_back(problem.populations[static_cast<std::size_t>(p)].name);
    strategies.push_back(problem.size_of(p));
  }
}

PathData::PathData(PathQuantities source, const Problem& problem, Trajectory trajectory,
                   std::vector<std::vector<RateUpdate>> updates, std::string summary_json)
    : quantities(std::move(source)),
      populations(problem),
      path(std::move(trajectory)),
      rate_updates(std::move(updates)),
      summary(std::move(summary_json)) {
  const QuantityContext context = quantities.context();
  names = trajectory_quantities(context, path.strategies());
  const auto first = static_cast<std::size_t>(2 * path.strategies());
  std::vector<double> row(names.size());
  derived.reserve((names.size() - first) * static_cast<std::size_t>(path.rows()));
  for (Index r = 0; r < path.rows(); ++r) {
    trajectory_quantities_row(path, r, context, row.data());
    derived.insert(derived.end(), row.begin() + static_cast<std::ptrdiff_t>(first), row.end());
  }
}

EnsembleData::EnsembleData(const Scenario& scenario, ReplicateStore replicates, bool keep_paths,
                           int threads, std::vector<Override> point_values)
    : quantities(scenario),
      populations(scenario),
      statistics(ensemble_statistics(replicates, quantities.context(), threads)),
      store_bytes(replicates.bytes()),
      point(std::move(point_values)) {
  if (!point.empty())
    metrics = ensemble_point_metrics(scenario, replicates, quantities.equilibria(), {});
  if (keep_paths) store.emplace(std::move(replicates));
}

namespace {

constexpr auto kDouble = static_cast<py::ssize_t>(sizeof(double));

// A read-only float64 array over `data` with the given shape and strides (in doubles).
py::array view(py::handle owner, const double* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  for (py::ssize_t& s : strides) s *= kDouble;
  py::array out(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}

py::array matrix_copy(const std::vector<Vector>& rows, Index n) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(n)});
  auto cells = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (Index i = 0; i < n; ++i) cells(static_cast<py::ssize_t>(r), i) = rows[r][i];
  return out;
}

template <class T>
py::array_t<T> column(const std::vector<ValidationRow>& rows, T ValidationRow::*field) {
  py::array_t<T> out(static_cast<py::ssize_t>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) out.mutable_data()[k] = rows[k].*field;
  return out;
}

py::array updates_array(const std::vector<RateUpdate>& updates) {
  py::array_t<double> out({static_cast<py::ssize_t>(updates.size()), py::ssize_t{2}});
  auto cells = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < updates.size(); ++k) {
    cells(k, 0) = updates[k].t;
    cells(k, 1) = updates[k].lambda;
  }
  return out;
}

void bind_populations(py::module_& m) {
  py::class_<PopulationNames>(m, "PopulationNames", "the populations' names and sizes")
      .def_readonly("names", &PopulationNames::names)
      .def_readonly("strategies", &PopulationNames::strategies);
}

void bind_path(py::module_& m) {
  using Self = const PathData&;
  const auto rows = [](Self d) { return static_cast<py::ssize_t>(d.path.rows()); };
  const auto n = [](Self d) { return static_cast<py::ssize_t>(d.path.strategies()); };
  const auto stride = [](Self d) { return static_cast<py::ssize_t>(d.path.stride()); };
  // `width` columns of the (T x stride) buffer [x, y, lambda of each population] from `first`;
  // width 0: column `first` alone, as a vector.
  const auto values = [=](py::object self, py::ssize_t first, py::ssize_t width) -> py::array {
    Self d = self.cast<Self>();
    const double* start = d.path.values_data() + first;
    if (width == 0) return view(self, start, {rows(d)}, {stride(d)});
    return view(self, start, {rows(d), width}, {stride(d), 1});
  };
  py::class_<PathData>(m, "PathData", "one path (popsim.MeanfieldResult, SimulationResult)")
      .def_property_readonly("n", n)
      .def_readonly("populations", &PathData::populations)
      .def_property_readonly("t",
                             [=](py::object self) {
                               Self d = self.cast<Self>();
                               return view(self, d.path.times_data(), {rows(d)}, {1});
                             })
      .def_property_readonly("values",
                             [=](py::object s) { return values(s, 0, stride(s.cast<Self>())); })
      .def_property_readonly("x", [=](py::object s) { return values(s, 0, n(s.cast<Self>())); })
      .def_property_readonly("y",
                             [=](py::object s) {
                               const py::ssize_t k = n(s.cast<Self>());
                               return values(s, k, k);
                             })
      // One population: its rate (T); several: T x P.
      .def_property_readonly("lambda_",
                             [=](py::object s) {
                               Self d = s.cast<Self>();
                               const py::ssize_t P = stride(d) - 2 * n(d);
                               return values(s, 2 * n(d), P == 1 ? 0 : P);
                             })
      .def_readonly("names", &PathData::names)
      .def_property_readonly("derived",
                             [=](py::object self) {
                               Self d = self.cast<Self>();
                               const auto width =
                                   static_cast<py::ssize_t>(d.names.size()) - 2 * n(d);
                               return view(self, d.derived.data(), {rows(d), width}, {width, 1});
                             })
      .def_property_readonly("rate_updates",
                             [](Self d) {
                               py::list out;
                               for (const auto& updates : d.rate_updates)
                                 out.append(updates_array(updates));
                               return out;
                             })
      .def_property_readonly("equilibria",
                             [](Self d) {
                               const std::vector<Vector>& e = d.quantities.equilibria();
                               return matrix_copy(
                                   e, e.empty() ? d.path.strategies() : e.front().size());
                             })
      .def_readonly("summary_json", &PathData::summary)
      .def("csv", [](Self d) { return trajectory_csv(d.path, d.quantities.context()); });
}

void bind_ensemble(py::module_& m) {
  using Self = const EnsembleData&;
  static_assert(sizeof(Summary) == 5 * sizeof(double), "Summary is five doubles");
  const auto statistic = [](py::object self, std::size_t field) {
    Self d = self.cast<Self>();
    const auto rows = static_cast<py::ssize_t>(d.statistics.times.size());
    const auto quantities = static_cast<py::ssize_t>(d.statistics.quantities.size());
    const auto* first = reinterpret_cast<const double*>(d.statistics.cells.data()) + field;
    return view(self, first, {rows, quantities}, {5 * quantities, 5});
  };
  py::class_<EnsembleData, std::shared_ptr<EnsembleData>>(
      m, "EnsembleData", "one ensemble's statistics and paths (popsim.EnsembleResult)")
      .def_property_readonly("t",
                             [](py::object self) {
                               Self d = self.cast<Self>();
                               return view(self, d.statistics.times.data(),
                                           {static_cast<py::ssize_t>(d.statistics.times.size())},
                                           {1});
                             })
      .def_property_readonly("quantities", [](Self d) { return d.statistics.quantities; })
      .def_readonly("populations", &EnsembleData::populations)
      .def_property_readonly("mean", [=](py::object s) { return statistic(s, 0); })
      .def_property_readonly("sd", [=](py::object s) { return statistic(s, 1); })
      .def_property_readonly("q05", [=](py::object s) { return statistic(s, 2); })
      .def_property_readonly("q50", [=](py::object s) { return statistic(s, 3); })
      .def_property_readonly("q95", [=](py::object s) { return statistic(s, 4); })
      .def_property_readonly("replicates", [](Self d) { return d.statistics.replicates; })
      .def_property_readonly("paths",
                             [](py::object self) -> py::object {
                               Self d = self.cast<Self>();
                               if (!d.store) return py::none();
                               const ReplicateStore& s = *d.store;
                               const auto width = static_cast<py::ssize_t>(2 * s.strategies());
                               const py::ssize_t replicates = s.replicates();
                               return view(self, s.values_data(),
                                           {replicates, static_cast<py::ssize_t>(s.rows()), width},
                                           {width, replicates * width, 1});
                             })
      .def_readonly("store_bytes", &EnsembleData::store_bytes)
      .def_readonly("events", &EnsembleData::events)
      .def_readonly("summary_json", &EnsembleData::summary)
      .def("csv", [](Self d) { return ensemble_csv(d.statistics, d.point); });
}

void bind_validation(py::module_& m) {
  using Self = const ValidationData&;
  py::class_<ValidationData>(m, "ValidationData", "a validation (popsim.ValidationResult)")
      .def_property_readonly("N", [](Self d) { return column(d.rows, &ValidationRow::N); })
      .def_property_readonly("replicates",
                             [](Self d) { return column(d.rows, &ValidationRow::replicates); })
      .def_property_readonly("sup_error_mean",
                             [](Self d) { return column(d.rows, &ValidationRow::sup_error_mean); })
      .def_property_readonly("sup_error_ci95",
                             [](Self d) { return column(d.rows, &ValidationRow::sup_error_ci95); })
      .def_property_readonly("mean_path_error",
                             [](Self d) { return column(d.rows, &ValidationRow::mean_path_error); })
      .def_property_readonly(
          "sup_errors",
          [](Self d) {
            std::vector<Vector> rows;
            for (const ValidationRow& row : d.rows)
              rows.push_back(Eigen::Map<const Vector>(row.sup_errors.data(),
                                                      static_cast<Index>(row.sup_errors.size())));
            return matrix_copy(rows, d.rows.front().replicates);
          })
      .def_property_readonly("slope", [](Self d) { return d.verdict.slope; })
      .def_property_readonly("errors_decrease", [](Self d) { return d.verdict.errors_decrease; })
      .def_property_readonly("slope_in_range", [](Self d) { return d.verdict.slope_in_range; })
      .def_property_readonly("passed", [](Self d) { return d.verdict.pass; })
      .def_readonly("summary_json", &ValidationData::summary)
      .def("csv", [](Self d) { return validation_csv(d.rows); })
      .def("populations_csv", [](Self d) { return d.populations_table; });
}

void bind_sweep(py::module_& m) {
  using Self = const SweepData&;
  py::class_<SweepData>(m, "SweepData", "a sweep (popsim.SweepResult)")
      .def_property_readonly("axes",
                             [](Self d) {
                               py::list axes;
                               for (const SweepAxis& axis : d.axes)
                                 axes.append(py::make_tuple(axis.key, axis.values));
                               return axes;
                             })
      .def_property_readonly("points",
                             [](Self d) {
                               py::list points;
                               for (const SweepPoint& point : d.points) {
                                 py::dict values;
                                 for (const Override& o : point.overrides)
                                   values[o.key.c_str()] = o.value;
                                 points.append(py::make_tuple(values, point.folder));
                               }
                               return points;
                             })
      .def_readonly("ensembles", &SweepData::ensembles)
      .def_readonly("events", &SweepData::events)
      .def("csv", [](Self d) { return d.table; });
}

py::dict metrics_dict(const PathMetrics& m) {
  py::dict out;
  out["reached"] = m.reached;
  out["t_reach"] = m.t_reach;
  out["transit_integral"] = m.transit_integral;
  out["final_lambda"] = m.final_lambda;
  out["final_distance"] = m.final_distance;
  out["final_transit"] = m.final_transit;
  return out;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::dict path_dict(const BenchPath& path) {
  py::dict out;
  out["t"] = array_of(path.t);
  out["distance"] = array_of(path.distance);
  out["transit"] = array_of(path.transit);
  out["lambda"] = array_of(path.lambda);
  return out;
}

void bind_bench(py::module_& m) {
  using Self = const BenchData&;
  py::class_<BenchData>(m, "BenchData", "a tune-bench (popsim.BenchResult)")
      .def_property_readonly(
          "cases",
          [](Self d) {
            py::list cases;
            for (std::size_t k = 0; k < d.spec.cases.size(); ++k) {
              const BenchOutcome& o = d.results.outcomes[k];
              py::dict c;
              c["game"] = d.spec.cases[k].game;
              c["policy"] = d.spec.cases[k].policy;
              c["meanfield"] = metrics_dict(o.meanfield);
              c["meanfield_path"] = path_dict(o.meanfield_path);
              c["agents"] = o.has_agents ? py::object(metrics_dict(o.agents)) : py::none();
              c["agents_path"] = o.has_agents ? py::object(path_dict(o.agents_path)) : py::none();
              c["replicates_reached"] = o.replicates_reached;
              c["replicates"] = d.spec.agents.replicates;
              // The policy's own decisions in the mean field (the predictive policy's).
              c["decisions"] = o.meanfield_work.decisions;
              c["decision_seconds"] = o.meanfield_work.seconds;
              cases.append(c);
            }
            return cases;
          })
      .def_property_readonly("name", [](Self d) { return d.spec.name; })
      .def_readonly("summary_json", &BenchData::summary)
      .def("csv", [](Self d) { return bench_csv(d.spec, d.results); })
      .def("markdown", [](Self d) { return bench_markdown(d.spec, d.results); })
      .def("curves_csv", [](Self d) { return bench_curves_csv(d.spec, d.results); });
}

}  // namespace

void bind_results(py::module_& m) {
  bind_populations(m);
  bind_path(m);
  bind_ensemble(m);
  bind_validation(m);
  bind_sweep(m);
  bind_bench(m);
}

}  // namespace popsim::python
