// The checkpoint of a batch (ensemble, sweep, validate): DIR/.checkpoint/ holds manifest.json,
// which names the plan (a hash of everything that decides the results), and replicates.log,
// to which every finished replicate is appended as one record (replicate_record.hpp) the
// moment it finishes. A process killed at any moment (even SIGKILL) loses only the replicates
// that were running; a record cut short is detected by its checksum and dropped.
//
// Policy: with --resume the intact records of a checkpoint of the same plan are loaded and
// only the missing replicates run; a checkpoint of another plan is an InputError (exit 2), as
// is a checkpoint found without --resume (so that finished work is never thrown away by
// accident: the message says to add --resume, or to delete DIR/.checkpoint to start over).
// --resume without a checkpoint simply starts one. The command removes the checkpoint once
// its final files are written.
//
// This is the file layer of the ensemble engine: the engine itself only sees a callback.
#pragma once

#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "popsim/ensemble/replicate_record.hpp"

namespace popsim {

class CheckpointLog {
 public:
  // DIR/.checkpoint for output folder `out`.
  static std::filesystem::path folder_for(const std::filesystem::path& out);
  // The manifest's plan_hash: FNV-1a of plan.dump().
  static std::string plan_hash(const nlohmann::ordered_json& plan);

  // Opens or creates the checkpoint of `out` for `plan` as the policy above says. Throws
  // InputError (option --resume) when the policy refuses, RuntimeFailure when the folder
  // cannot be written.
  CheckpointLog(const std::filesystem::path& out, const nlohmann::ordered_json& plan, bool resume);
  ~CheckpointLog();
  CheckpointLog(const CheckpointLog&) = delete;
  CheckpointLog& operator=(const CheckpointLog&) = delete;

  // The records a resumed checkpoint held (empty for a new one); moves them out.
  std::vector<ReplicateRecord> take_finished() { return std::move(finished_); }
  std::size_t resumed_records() const { return resumed_; }
  bool dropped_damaged_tail() const { return dropped_tail_; }

  // Appends one record with one write(); safe from several threads. The data reach the
  // kernel at once (a killed process loses nothing written); fdatasync at most once a second
  // bounds what a power cut could lose.
  void append(const ReplicateRecord& record);
  std::size_t records_written() const;

  // Deletes DIR/.checkpoint: call after the final files are written.
  void remove();
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void open_log(std::size_t keep_bytes);

  std::filesystem::path folder_;
  std::vector<ReplicateRecord> finished_;
  std::size_t resumed_ = 0;
  bool dropped_tail_ = false;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::size_t appended_ = 0;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace popsim
