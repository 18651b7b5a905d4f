#include "run_stages.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "popsim/core/file_bytes.hpp"
#include "popsim/core/version.hpp"
#include "popsim/ensemble/replicate_record.hpp"
#include "popsim/io/summary.hpp"

namespace popsim::cli {
namespace {

using Json = nlohmann::ordered_json;

std::string hash_of(const std::optional<std::string>& bytes) {
  return bytes ? fmt::format("{:016x}", fnv1a64(*bytes)) : std::string();
}

// The part's command line less what does not change its files: the thread count and --quiet.
Json plan_of(const std::vector<std::string>& words, const std::string& scenario_hash) {
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < words.size(); ++k) {
    if (words[k] == "--threads") {
      ++k;
      continue;
    }
    if (words[k] != "--quiet") kept.push_back(words[k]);
  }
  return Json{{"version", version()}, {"scenario_file_fnv1a", scenario_hash}, {"words", kept}};
}

// The files directly in `folder` (not hidden, not in subfolders: those are other parts), with
// their hashes, by name.
Json files_of(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  Json files = Json::object();
  for (const std::string& name : names) files[name] = hash_of(read_file_bytes(folder / name));
  return files;
}

}  // namespace

StageRecords::StageRecords(std::filesystem::path run_folder, const std::string& scenario_path)
    : records_(std::move(run_folder) / ".run"),
      scenario_hash_(hash_of(read_file_bytes(scenario_path))) {}

std::filesystem::path StageRecords::path_of(const std::string& part) const {
  return records_ / (part + ".json");
}

std::optional<int> StageRecords::finished(const std::string& part,
                                          const std::vector<std::string>& words,
                                          const std::filesystem::path& folder) const {
  const std::optional<std::string> text = read_file_bytes(path_of(part));
  if (!text) return std::nullopt;
  const Json record = Json::parse(*text, nullptr, false);
  if (record.is_discarded() || !record.is_object() || !record.contains("status") ||
      !record["status"].is_number_integer() ||
      record.value("plan", Json()) != plan_of(words, scenario_hash_))
    return std::nullopt;
  const Json files = record.value("files", Json());
  if (!files.is_object() || files.empty()) return std::nullopt;
  for (const auto& [name, hash] : files.items())
    if (hash != hash_of(read_file_bytes(folder / name))) return std::nullopt;
  return record["status"].get<int>();
}

void StageRecords::record(const std::string& part, const std::vector<std::string>& words,
                          const std::filesystem::path& folder, int status) const {
  write_json_atomically(path_of(part), Json{{"plan", plan_of(words, scenario_hash_)},
                                            {"status", status},
                                            {"files", files_of(folder)}});
}

}  // namespace popsim::cli
