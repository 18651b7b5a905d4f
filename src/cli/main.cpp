// The popsim program: MPI when started by mpirun/srun in an MPI build (distributed.hpp),
// signal handling, then the command line (dispatch.cpp); the work is in popsim::core.
#include <fmt/format.h>

#include <csignal>
#include <optional>

#include "command.hpp"
#include "popsim/control/install.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/ensemble/distributed.hpp"

namespace {

// First SIGINT/SIGTERM: ask the running command to stop cleanly; a second one kills at once.
extern "C" void on_stop_signal(int signal_number) {
  popsim::request_stop();
  std::signal(signal_number, SIG_DFL);
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<popsim::DistributedSession> session;
  try {
    session.emplace(argc, argv);
  } catch (const popsim::RuntimeFailure& e) {  // an MPI build's module missing under mpirun
    fmt::print(stderr, "popsim: error: {}\n", e.what());
    return popsim::cli::kInternalError;
  }
  popsim::install_control_policies();  // rate.policy = "predictive" (docs/architecture.md)
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return session->finish(popsim::cli::run_popsim(argc, argv));
}
