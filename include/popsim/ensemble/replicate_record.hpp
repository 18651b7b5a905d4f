// One finished replicate as bytes: what the checkpoint log appends and what MPI ranks send to
// rank 0. Exact: every double is copied bit for bit, so a path read back gives the same
// statistics bytes as the path that was written.
//
// Layout (native byte order; the magic word tells a foreign or garbled file):
//   u32 magic "PSR1" | u32 payload bytes | u64 FNV-1a checksum of the payload | payload
//   payload: i32 ensemble | i32 replicate | u64 events | i64 rows | i64 strategies |
//            rows x (t, x_1..x_n, y_1..y_n, lambda) as doubles
// A record cut short (a process killed while appending) or damaged fails its length or
// checksum test, and decoding stops there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "popsim/core/trajectory.hpp"

namespace popsim {

struct ReplicateRecord {
  int ensemble = 0;
  int replicate = 0;
  std::uint64_t events = 0;  // what the simulator counted (summary.json sums them)
  Trajectory path;
};

// 64-bit FNV-1a: detects torn or damaged records (not an adversary).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL) noexcept;

// Appends the encoded record to `out`.
void append_record(std::string& out, const ReplicateRecord& record);

struct DecodedRecords {
  std::vector<ReplicateRecord> records;
  std::size_t valid_bytes = 0;  // length of the prefix made of whole, intact records
  bool damaged_tail = false;    // bytes after that prefix were ignored
};

// Decodes consecutive records, stopping at the first one that is incomplete or fails its
// checks (everything from there on is reported as the damaged tail).
DecodedRecords decode_records(std::string_view bytes);

}  // namespace popsim
