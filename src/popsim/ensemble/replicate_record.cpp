#include <cstring>
#include <limits>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/replicate_record.hpp"

namespace popsim {
namespace {

constexpr std::uint32_t kMagic = 0x31525350;  // "PSR1" in little-endian byte order
constexpr std::size_t kHeaderBytes = 4 + 4 + 8;
constexpr std::size_t kFixedPayloadBytes = 4 + 4 + 8 + 8 + 8;

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads a T at `at` and advances; the caller has checked the length.
template <class T>
T take(std::string_view bytes, std::size_t& at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  at += sizeof(T);
  return value;
}

std::string encode_payload(const ReplicateRecord& record) {
  const Trajectory& path = record.path;
  const Index n = path.strategies();
  std::string payload;
  payload.reserve(kFixedPayloadBytes +
                  static_cast<std::size_t>(path.rows() * (2 * n + 2)) * sizeof(double));
  put<std::int32_t>(payload, record.ensemble);
  put<std::int32_t>(payload, record.replicate);
  put<std::uint64_t>(payload, record.events);
  put<std::int64_t>(payload, path.rows());
  // Several populations: their count, negated, before n (one population: n alone, as before).
  if (path.populations() > 1) put<std::int64_t>(payload, -path.populations());
  put<std::int64_t>(payload, n);
  for (Index row = 0; row < path.rows(); ++row) {
    put<double>(payload, path.time(row));
    for (Index i = 0; i < n; ++i) put<double>(payload, path.x(row)[i]);
    for (Index i = 0; i < n; ++i) put<double>(payload, path.y(row)[i]);
    for (int q = 0; q < path.populations(); ++q) put<double>(payload, path.lambda(row, q));
  }
  return payload;
}

// The record in `payload` (checksum already verified); false when its sizes disagree.
bool decode_payload(std::string_view payload, ReplicateRecord& record) {
  if (payload.size() < kFixedPayloadBytes) return false;
  std::size_t at = 0;
  record.ensemble = take<std::int32_t>(payload, at);
  record.replicate = take<std::int32_t>(payload, at);
  record.events = take<std::uint64_t>(payload, at);
  const auto rows = take<std::int64_t>(payload, at);
  auto n = take<std::int64_t>(payload, at);
  std::int64_t populations = 1;
  if (n < 0) {
    populations = -n;
    if (payload.size() - at < sizeof(std::int64_t) || populations > (1 << 20)) return false;
    n = take<std::int64_t>(payload, at);
  }
  if (rows < 0 || n < 1 || n > (1 << 20)) return false;
  const auto row_bytes = static_cast<std::size_t>(2 * n + 1 + populations) * sizeof(double);
  if ((payload.size() - at) != static_cast<std::size_t>(rows) * row_bytes) return false;
  record.path = Trajectory(n, static_cast<int>(populations));
  record.path.reserve(rows);
  Vector x(n), y(n);
  std::vector<double> lambda(static_cast<std::size_t>(populations));
  for (std::int64_t row = 0; row < rows; ++row) {
    const double t = take<double>(payload, at);
    for (Index i = 0; i < n; ++i) x[i] = take<double>(payload, at);
    for (Index i = 0; i < n; ++i) y[i] = take<double>(payload, at);
    for (double& l : lambda) l = take<double>(payload, at);
    record.path.append(t, x, y, lambda.data());
  }
  return true;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) noexcept {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void append_record(std::string& out, const ReplicateRecord& record) {
  const std::string payload = encode_payload(record);
  if (payload.size() > std::numeric_limits<std::uint32_t>::max())
    throw RuntimeFailure("checkpoint: a replicate of " + std::to_string(record.path.rows()) +
                         " output rows is too large for one record (4 GiB)");
  put<std::uint32_t>(out, kMagic);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(payload.size()));
  put<std::uint64_t>(out, fnv1a64(payload));
  out += payload;
}

DecodedRecords decode_records(std::string_view bytes) {
  DecodedRecords decoded;
  std::size_t at = 0;
  while (bytes.size() - at >= kHeaderBytes) {
    std::size_t field = at;
    const auto magic = take<std::uint32_t>(bytes, field);
    const auto length = take<std::uint32_t>(bytes, field);
    const auto checksum = take<std::uint64_t>(bytes, field);
    if (magic != kMagic || bytes.size() - field < length) break;
    const std::string_view payload = bytes.substr(field, length);
    ReplicateRecord record;
    if (fnv1a64(payload) != checksum || !decode_payload(payload, record)) break;
    decoded.records.push_back(std::move(record));
    at = field + length;
  }
  decoded.valid_bytes = at;
  decoded.damaged_tail = at != bytes.size();
  return decoded;
}

}  // namespace popsim
