// Finds and opens popsim_mpi.so (mpi_calls.hpp) in an MPI build, once per process.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "mpi_calls.hpp"
#include "popsim/core/error.hpp"

#ifndef POPSIM_MPI_MODULE_FROM_BINDIR
#error "the build names the module's place relative to the program (CMakeLists.txt)"
#endif
#ifndef POPSIM_MPI_MODULE_INSTALLED
#error "the build names the module's installed path (CMakeLists.txt)"
#endif

namespace popsim {
namespace {

constexpr const char* kModuleName = "popsim_mpi.so";

// $POPSIM_MPI_MODULE alone when set; otherwise beside the program (a build folder), where an
// installed program finds it (PREFIX/lib/popsim/ from PREFIX/bin/), and the installed path
// (for other programs built on the installed library).
std::vector<std::filesystem::path> candidates() {
  if (const char* chosen = std::getenv("POPSIM_MPI_MODULE"); chosen != nullptr && *chosen != '\0')
    return {chosen};
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    paths.push_back(program.parent_path() / kModuleName);
    paths.push_back((program.parent_path() / POPSIM_MPI_MODULE_FROM_BINDIR).lexically_normal());
  }
  paths.emplace_back(POPSIM_MPI_MODULE_INSTALLED);
  return paths;
}

const PopsimMpiCalls& open_module() {
  std::string tried;
  for (const std::filesystem::path& path : candidates()) {
    if (!tried.empty()) tried += "; ";
    // RTLD_GLOBAL: OpenMPI opens components of its own that look for its symbols globally.
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (module == nullptr) {
      const char* why = dlerror();  // names the file
      tried += why != nullptr ? why : path.string() + ": cannot be opened";
      continue;
    }
    const auto table =
        reinterpret_cast<PopsimMpiCallsFunction>(dlsym(module, kPopsimMpiCallsSymbol));
    const PopsimMpiCalls* calls = table != nullptr ? table(kPopsimMpiCallsVersion) : nullptr;
    if (calls != nullptr) return *calls;
    tried += path.string() + (table == nullptr ? ": not a popsim MPI module"
                                               : ": the module of another popsim version");
    dlclose(module);
  }
  throw RuntimeFailure("started by an MPI launcher, but popsim's MPI module cannot be loaded (" +
                       tried +
                       "); build it with the program (target popsim_mpi), install it, or set "
                       "POPSIM_MPI_MODULE to the path of popsim_mpi.so");
}

}  // namespace

const PopsimMpiCalls& mpi_calls() {
  static const PopsimMpiCalls& calls = open_module();
  return calls;
}

}  // namespace popsim
