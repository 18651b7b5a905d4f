// popsim simulate end to end: the files, the summary keys, the same seed giving the same bytes,
// --seed, and bad input writing nothing (exit status 2).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace popsim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class SimulateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("popsim_simulate_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(work_); }

  // Exit status of `popsim simulate fig1.toml <args> --out work/<out>`.
  int simulate(const std::string& out, const std::string& args) const {
    const std::string command = std::string(POPSIM_BINARY) + " simulate " + POPSIM_SOURCE_DIR +
                                "/tools/scenarios/paper/fig1.toml --quiet " +
                                "--set agents.N=3000 --set time.horizon=5 " + args + " --out " +
                                (work_ / out).string() + " 2>" + (work_ / "stderr").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path work_;
};

TEST_F(SimulateCommand, WritesTrajectoryAndSummary) {
  ASSERT_EQ(simulate("a", "--seed 7"), 0) << read(work_ / "stderr");
  const std::string csv = read(work_ / "a" / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x1,x2,x3,y1,y2,y3,y,lambda,storage,dist_ne");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 52);  // header + t = 0, 0.1, ..., 5
  const auto summary = nlohmann::json::parse(read(work_ / "a" / "summary.json"));
  for (const char* key : {"command", "scenario", "version", "wall_s", "seed", "N", "events",
                          "events_per_s", "lambda_updates", "final"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["command"], "simulate");
  EXPECT_EQ(summary["seed"], 7);
  EXPECT_EQ(summary["N"], 3000);
  EXPECT_GT(summary["events"].get<long>(), 1000);
  EXPECT_EQ(summary["lambda_updates"], nlohmann::json::parse("[[0.0, 1.0]]"));
  EXPECT_EQ(summary["final"]["t"], 5.0);
  // The paper game's Nash equilibrium is (1/3, 1/3, 1/3): dist_ne is filled in.
  EXPECT_TRUE(summary["final"]["dist_ne"].is_number());
}

TEST_F(SimulateCommand, SameSeedSameBytesOtherSeedOtherBytes) {
  ASSERT_EQ(simulate("a", "--seed 7"), 0);
  ASSERT_EQ(simulate("b", "--set agents.seed=7"), 0);
  ASSERT_EQ(simulate("c", "--seed 8"), 0);
  const std::string a = read(work_ / "a" / "trajectory.csv");
  EXPECT_EQ(a, read(work_ / "b" / "trajectory.csv"));
  EXPECT_NE(a, read(work_ / "c" / "trajectory.csv"));
}

TEST_F(SimulateCommand, BadInputExitsTwoAndWritesNothing) {
  EXPECT_EQ(simulate("bad", "--set agents.N=0"), 2);
  EXPECT_FALSE(fs::exists(work_ / "bad"));
  EXPECT_NE(read(work_ / "stderr").find("agents.N"), std::string::npos) << read(work_ / "stderr");
}

}  // namespace
}  // namespace popsim
