// The library's exceptions as Python exceptions: InputError -> popsim.ScenarioError (a
// ValueError, with the message the command line prints and the key path, file and line as
// attributes), RuntimeFailure -> popsim.RuntimeFailure (a RuntimeError), Interrupted ->
// KeyboardInterrupt.
#include <Python.h>

#include <string>

#include "bindings.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"

namespace popsim::python {
namespace {

// The exception types live as long as the interpreter: they are never released, so no
// destructor runs after it has gone.
PyObject* scenario_error = nullptr;
PyObject* runtime_failure = nullptr;

// The library checks the Python functions' arguments with the command line's checks, which
// name them as options ("--replicates", or the name given: "threads"); here they are
// arguments. "--set KEY" stays: Scenario.set is the command line's --set.
bool names_an_argument(const InputLocation& where) {
  return where.file == "command line" && !where.key.empty() && where.key.rfind("--set ", 0) != 0;
}

std::string argument_name(const std::string& key) {
  return key.rfind("--", 0) == 0 ? key.substr(2) : key;
}

// "--set protocol.rho" was given through Scenario.set: its key path is protocol.rho.
std::string key_path(const std::string& key) {
  const std::string option = "--set ";
  return key.rfind(option, 0) == 0 ? key.substr(option.size()) : key;
}

void raise_scenario_error(const InputError& e) {
  const InputLocation& where = e.where();
  const bool argument = names_an_argument(where);
  const std::string message =
      argument ? "argument '" + argument_name(where.key) + "': " + e.reason() : e.what();
  py::object error = py::reinterpret_steal<py::object>(
      PyObject_CallFunction(scenario_error, "s", message.c_str()));
  if (!error) return;  // the call set its own error
  error.attr("key") = argument ? argument_name(where.key) : key_path(where.key);
  error.attr("file") = argument ? py::none() : py::object(py::str(where.file));
  error.attr("line") = where.line > 0 ? py::object(py::int_(where.line)) : py::none();
  error.attr("reason") = e.reason();
  PyErr_SetObject(scenario_error, error.ptr());
}

void translate(std::exception_ptr failure) {
  try {
    if (failure) std::rethrow_exception(failure);
  } catch (const InputError& e) {
    raise_scenario_error(e);
  } catch (const RuntimeFailure& e) {
    PyErr_SetString(runtime_failure, e.what());
  } catch (const Interrupted&) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
  }
}

}  // namespace

void bind_errors(py::module_& m) {
  scenario_error = PyErr_NewExceptionWithDoc(
      "popsim.ScenarioError",
      "Bad input: a scenario value, key or file, or an argument. The message is the one the "
      "command line prints; attributes: key (the key path, e.g. 'protocol.rho', or the "
      "argument), file and line (None when unknown), reason (the message without its place).",
      PyExc_ValueError, nullptr);
  runtime_failure = PyErr_NewExceptionWithDoc(
      "popsim.RuntimeFailure",
      "A failure while running, with its context: a payoff map that produced a non-finite value, "
      "say.",
      PyExc_RuntimeError, nullptr);
  if (scenario_error == nullptr || runtime_failure == nullptr) throw py::error_already_set();
  m.attr("ScenarioError") = py::handle(scenario_error);
  m.attr("RuntimeFailure") = py::handle(runtime_failure);
  py::register_exception_translator(&translate);
}

}  // namespace popsim::python
