#include "popsim/core/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <system_error>

#include "popsim/core/durable_writes.hpp"
#include "popsim/core/error.hpp"

namespace popsim {
namespace {

std::atomic<bool> g_durable{true};

}  // namespace

void set_durable_writes(bool durable) {
  g_durable.store(durable, std::memory_order_relaxed);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec)
    throw RuntimeFailure(
        fmt::format("cannot create folder {}: {}", path.parent_path().string(), ec.message()));
  // The temporary lives in the same folder, so the rename cannot cross file systems.
  const std::filesystem::path temp = path.string() + fmt::format(".tmp.{}", ::getpid());
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) throw RuntimeFailure(fmt::format("cannot write {}", temp.string()));
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool flushed = std::fflush(file) == 0 &&
                       (!g_durable.load(std::memory_order_relaxed) || ::fsync(::fileno(file)) == 0);
  const bool closed = std::fclose(file) == 0;
  if (!(written && flushed && closed)) {
    std::filesystem::remove(temp, ec);
    throw RuntimeFailure(fmt::format("cannot write {} (disk full?)", path.string()));
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw RuntimeFailure(fmt::format("cannot rename {} into place", path.string()));
  }
}

}  // namespace popsim
