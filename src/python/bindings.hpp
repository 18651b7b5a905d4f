// The compiled part of the Python package popsim (python/popsim/): the module popsim._popsim, a
// layer above io beside the command line. It calls the library, never the program. Each file
// binds one concern; module.cpp calls them in this order.
#pragma once

#include <pybind11/pybind11.h>

namespace popsim::python {

namespace py = pybind11;

void bind_errors(py::module_& m);    // errors.cpp: ScenarioError, RuntimeFailure, KeyboardInterrupt
void bind_game(py::module_& m);      // game.cpp: Game.from_callable
void bind_scenario(py::module_& m);  // scenario.cpp: the scenario handle
void bind_results(py::module_& m);   // results.cpp: result data as numpy views
void bind_commands(py::module_& m);  // commands.cpp, batch_commands.cpp

}  // namespace popsim::python
