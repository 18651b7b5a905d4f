// The parts of `popsim run` that finished, so that running the same `run` again skips them:
// DIR/.run/<part>.json records what the part ran (its plan: popsim's version, a hash of the
// scenario file, the part's command line less the options that do not change its results) and
// the files it wrote, each with a hash. A part is done when its record has the same plan and
// every file it lists is there with the same bytes; then run says so and uses the recorded exit
// status (a validation's verdict) instead of running it again.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace popsim::cli {

class StageRecords {
 public:
  StageRecords(std::filesystem::path run_folder, const std::string& scenario_path);

  // The recorded exit status of `part` when it is done for these words (the part's command
  // line) and its files in `folder` are unchanged; nullopt otherwise.
  std::optional<int> finished(const std::string& part, const std::vector<std::string>& words,
                              const std::filesystem::path& folder) const;
  // After `part` ran with these words and wrote the files of `folder`, with exit status `status`.
  void record(const std::string& part, const std::vector<std::string>& words,
              const std::filesystem::path& folder, int status) const;

 private:
  std::filesystem::path path_of(const std::string& part) const;

  std::filesystem::path records_;
  std::string scenario_hash_;
};

}  // namespace popsim::cli
