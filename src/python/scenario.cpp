// The scenario handle behind popsim.Scenario (python/popsim/scenario.py), which converts
// Python values to TOML text and holds the user-facing docstrings.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "scenario_handle.hpp"

namespace popsim::python {

void bind_scenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "ScenarioHandle", "the document behind a popsim.Scenario")
      .def_static("from_file", &ScenarioHandle::from_file, py::arg("path"))
      .def_static("from_text", &ScenarioHandle::from_text, py::arg("text"), py::arg("source"),
                  py::arg("lines"))
      .def("copy", [](const ScenarioHandle& h) { return ScenarioHandle(h); })
      .def("set", &ScenarioHandle::set, py::arg("key"), py::arg("toml_value"))
      .def("set_game", &ScenarioHandle::set_game, py::arg("game"))
      .def_property_readonly("game", &ScenarioHandle::game)
      .def("to_toml", &ScenarioHandle::to_toml)
      .def_property_readonly("source", &ScenarioHandle::source)
      .def("name", &ScenarioHandle::name);
}

}  // namespace popsim::python
