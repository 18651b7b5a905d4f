// Game.from_callable: a payoff map written in Python, as a CallableGame (model/game.hpp) whose
// functions take the GIL for every evaluation, so that the engines can call them from their
// threads while the GIL is released (interrupt.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "popsim/model/game.hpp"

namespace popsim::python {
namespace {

// The Python thread state of an engine thread (the run's worker, oneTBB's), made at its first
// call into Python and kept until the thread ends: taking the GIL without one makes and frees
// a thread state every time, which was most of the cost of a call (15 us of 18). Threads that
// outlive the interpreter (oneTBB's, at exit) leave theirs to it.
class EngineThreadState {
 public:
  EngineThreadState() : state_(PyGILState_Ensure()), thread_(PyEval_SaveThread()) {}
  ~EngineThreadState() {
    if (!Py_IsInitialized()) return;
    PyEval_RestoreThread(thread_);
    PyGILState_Release(state_);
  }
  EngineThreadState(const EngineThreadState&) = delete;
  EngineThreadState& operator=(const EngineThreadState&) = delete;

 private:
  PyGILState_STATE state_;
  PyThreadState* thread_;
};

// Gives a thread that does not hold the GIL its kept thread state, before CallGil takes the GIL.
struct KeptThreadState {
  KeptThreadState() {
    if (PyGILState_Check() == 0) {
      thread_local EngineThreadState kept;
    }
  }
};

// The GIL for one call into Python, from any thread.
class CallGil : KeptThreadState {
  py::gil_scoped_acquire gil_;
};

// A Python callable that C++ threads may copy and destroy without the GIL: copies share one
// reference, released with the GIL taken when the last copy goes.
class PythonFunction {
 public:
  explicit PythonFunction(py::object function)
      : function_(new py::object(std::move(function)), [](py::object* f) {
          const CallGil gil;
          delete f;
        }) {}

  // f(x) as a C-contiguous float64 array of `shape` (checked); `what` names f in messages.
  py::array_t<double> call(const Vector& x, std::initializer_list<Index> shape,
                           const char* what) const {
    py::array_t<double> argument(x.size());
    std::copy(x.data(), x.data() + x.size(), argument.mutable_data());
    py::object out = (*function_)(argument);
    auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out);
    if (!values) throw py::type_error(std::string(what) + " must return an array of numbers");
    bool same = values.ndim() == static_cast<py::ssize_t>(shape.size());
    std::size_t k = 0;
    for (Index extent : shape) same = same && values.shape(k++) == extent;
    if (!same)
      throw py::value_error(std::string(what) + " returned an array of shape " +
                            shape_text(values) + ", expected " + expected_text(shape));
    return values;
  }

 private:
  static std::string shape_text(const py::array& a) {
    std::string text = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
    return text + (a.ndim() == 1 ? ",)" : ")");
  }
  static std::string expected_text(std::initializer_list<Index> shape) {
    std::string text = "(";
    std::size_t k = 0;
    for (Index extent : shape) text += (k++ ? ", " : "") + std::to_string(extent);
    return text + (shape.size() == 1 ? ",)" : ")");
  }

  std::shared_ptr<py::object> function_;
};

Game callable_game(py::function payoff, Index n, py::object jacobian) {
  if (n < 2 || n > 1000)
    throw py::value_error("a game needs at least 2 strategies and at most 1000, got " +
                          std::to_string(n));
  const PythonFunction F(std::move(payoff));
  CallableGame::Payoff evaluate = [F, n](const Vector& x, Vector& p) {
    const CallGil gil;
    const auto values = F.call(x, {n}, "the payoff function");
    std::copy(values.data(), values.data() + n, p.data());
  };
  CallableGame::Jacobian derivative;
  if (!jacobian.is_none()) {
    if (!PyCallable_Check(jacobian.ptr())) throw py::type_error("jacobian must be callable");
    const PythonFunction DF(std::move(jacobian));
    derivative = [DF, n](const Vector& x) {
      const CallGil gil;
      const auto values = DF.call(x, {n, n}, "the jacobian");
      return Matrix(
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              values.data(), n, n));
    };
  }
  Game game = Game::callable(n, std::move(evaluate), std::move(derivative));
  // One evaluation now, so that a function of the wrong shape fails here rather than in a run.
  game.payoff(Vector::Constant(n, 1.0 / static_cast<double>(n)));
  return game;
}

py::array_t<double> to_array(const Vector& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

Vector to_vector(const py::array_t<double, py::array::c_style | py::array::forcecast>& x, Index n) {
  if (x.ndim() != 1 || x.shape(0) != n)
    throw py::value_error("x must have " + std::to_string(n) + " entries");
  return Eigen::Map<const Vector>(x.data(), n);
}

}  // namespace

void bind_game(py::module_& m) {
  py::class_<Game>(m, "Game",
                   "A payoff map p = F(x) on X_ext = {x >= 0, sum x <= 1}, for "
                   "Scenario.set_game or the 'game' entry of Scenario.from_dict.")
      .def_static("from_callable", &callable_game, py::arg("F"), py::arg("n"),
                  py::arg("jacobian") = py::none(),
                  R"(A game whose payoffs are the Python function F.

F(x) takes the in-game shares x (a numpy array of n entries, x >= 0, sum x <= 1) and
returns the n payoffs; jacobian(x), when given, returns DF(x) as an n x n array (row i:
the gradient of F_i), else central differences of F are used (steps of 1e-6, one-sided
at x_i = 0). The mean field, check() and the agents all accept it. Cost: every payoff
evaluation is a Python call with the GIL taken (about a microsecond or more); the exact
agent simulator evaluates F at every change of a count (about two per event), tau-leaping
once or twice per leap, the mean field about four times per step, and check() samples
X_ext (thousands of evaluations) where the built-in games are exact. F is called once
here, at the barycenter, to check the shape of what it returns.)")
      .def_property_readonly("n", &Game::size, "the number of strategies")
      .def_property_readonly("kind", &Game::kind,
                             "'callable' for Game.from_callable (the name check() reports)")
      .def(
          "payoff",
          [](const Game& game,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
            return to_array(game.payoff(to_vector(x, game.size())));
          },
          py::arg("x"), "F(x), as the engines evaluate it")
      .def(
          "jacobian",
          [](const Game& game,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
            const Matrix J = game.jacobian(to_vector(x, game.size()));
            py::array_t<double> out({J.rows(), J.cols()});
            auto view = out.mutable_unchecked<2>();
            for (Index i = 0; i < J.rows(); ++i)
              for (Index j = 0; j < J.cols(); ++j) view(i, j) = J(i, j);
            return out;
          },
          py::arg("x"), "DF(x), as the analysis evaluates it (finite differences without jacobian)")
      .def("__repr__", [](const Game& game) {
        return "<popsim.Game " + game.kind() + ", n = " + std::to_string(game.size()) + ">";
      });
}

}  // namespace popsim::python
