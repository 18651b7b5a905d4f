// popsim._popsim: the engines for Python. The user-facing names, docstrings and pandas helpers
// are in python/popsim/; this module holds what must be compiled.
#include "bindings.hpp"
#include "popsim/control/install.hpp"
#include "popsim/core/version.hpp"

PYBIND11_MODULE(_popsim, m) {
  m.doc() = "popsim's engines (the compiled part of the popsim package; use popsim itself)";
  m.attr("__version__") = popsim::version();
  popsim::install_control_policies();  // rate.policy = "predictive" (docs/architecture.md)
  popsim::python::bind_errors(m);
  popsim::python::bind_game(m);
  popsim::python::bind_scenario(m);
  popsim::python::bind_results(m);
  popsim::python::bind_commands(m);
}
