#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "popsim/core/atomic_file.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/file_bytes.hpp"
#include "popsim/ensemble/checkpoint.hpp"

namespace popsim {
namespace {

constexpr const char* kFormat = "popsim checkpoint 1";
const InputLocation kResumeOption{"command line", 0, "--resume"};

// The manifest's plan, or a RuntimeFailure when it is not one of ours.
nlohmann::ordered_json read_manifest(const std::filesystem::path& path) {
  try {
    nlohmann::ordered_json manifest =
        nlohmann::ordered_json::parse(read_file_bytes(path).value_or(""));
    if (manifest.value("format", "") == kFormat && manifest.contains("plan_hash")) return manifest;
  } catch (const nlohmann::json::exception&) {
  }
  throw RuntimeFailure(
      fmt::format("{} is not a popsim checkpoint manifest; delete {} to start over", path.string(),
                  path.parent_path().string()));
}

void check_same_plan(const std::filesystem::path& folder, const nlohmann::ordered_json& manifest,
                     const nlohmann::ordered_json& plan) {
  if (manifest["plan_hash"] == CheckpointLog::plan_hash(plan)) return;
  std::string differs;
  const nlohmann::ordered_json& old = manifest["plan"];  // the constructor always writes it
  for (const auto& [key, value] : plan.items())
    if (!old.contains(key) || old[key] != value) differs += (differs.empty() ? "" : ", ") + key;
  throw InputError(
      kResumeOption,
      fmt::format("{} belongs to a different run (it differs in: {}); resume with "
                  "the same scenario, options and --set values, or delete {} to "
                  "start over",
                  folder.string(), differs.empty() ? "the plan hash" : differs, folder.string()));
}

}  // namespace

std::filesystem::path CheckpointLog::folder_for(const std::filesystem::path& out) {
  return out / ".checkpoint";
}

std::string CheckpointLog::plan_hash(const nlohmann::ordered_json& plan) {
  return fmt::format("{:016x}", fnv1a64(plan.dump()));
}

CheckpointLog::CheckpointLog(const std::filesystem::path& out, const nlohmann::ordered_json& plan,
                             bool resume)
    : folder_(folder_for(out)), last_sync_(std::chrono::steady_clock::now()) {
  const auto manifest_path = folder_ / "manifest.json";
  const auto log_path = folder_ / "replicates.log";
  if (std::filesystem::exists(manifest_path)) {
    if (!resume)
      throw InputError(kResumeOption,
                       fmt::format("{} holds the finished replicates of an unfinished run: run "
                                   "the same command with --resume to continue it, or delete "
                                   "{} to start over",
                                   out.string(), folder_.string()));
    check_same_plan(folder_, read_manifest(manifest_path), plan);
    const std::string bytes = read_file_bytes(log_path).value_or("");
    DecodedRecords decoded = decode_records(bytes);
    finished_ = std::move(decoded.records);
    resumed_ = finished_.size();
    dropped_tail_ = decoded.damaged_tail;
    open_log(decoded.valid_bytes);
    return;
  }
  nlohmann::ordered_json manifest;
  manifest["format"] = kFormat;
  manifest["plan_hash"] = plan_hash(plan);
  manifest["plan"] = plan;
  write_file_atomically(manifest_path, manifest.dump(2) + "\n");
  open_log(0);
}

void CheckpointLog::open_log(std::size_t keep_bytes) {
  const auto log_path = folder_ / "replicates.log";
  fd_ = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  // A damaged tail is cut off, so that new records follow the last intact one.
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0)
    throw RuntimeFailure(
        fmt::format("cannot write the checkpoint {}: {}", log_path.string(), std::strerror(errno)));
}

CheckpointLog::~CheckpointLog() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void CheckpointLog::append(const ReplicateRecord& record) {
  std::string bytes;
  append_record(bytes, record);
  const std::lock_guard lock(mutex_);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0)
      throw RuntimeFailure(fmt::format("cannot append to the checkpoint in {}: {}",
                                       folder_.string(), std::strerror(errno)));
    done += static_cast<std::size_t>(wrote);
  }
  ++appended_;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ >= std::chrono::seconds(1)) {
    ::fdatasync(fd_);
    last_sync_ = now;
  }
}

std::size_t CheckpointLog::records_written() const {
  const std::lock_guard lock(mutex_);
  return appended_;
}

void CheckpointLog::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::remove_all(folder_, ec);
}

}  // namespace popsim
