// `popsim meanfield` end to end: the files docs/outputs.md describes, their columns and keys, and
// the first Algorithm 1 update of figure 3 checked by hand from trajectory.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // empty fields as NaN
  double at(std::size_t row, const std::string& column) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == column) return rows[row][k];
    ADD_FAILURE() << "no column " << column;
    return NAN;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

Csv read_csv(const fs::path& path) {
  std::ifstream in(path);
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& f : split(line)) row.push_back(f.empty() ? NAN : std::stod(f));
    csv.rows.push_back(row);
  }
  return csv;
}

// Runs popsim meanfield on a paper scenario into a fresh folder; returns the folder.
fs::path run_meanfield(const std::string& scenario) {
  const fs::path out = fs::temp_directory_path() / ("popsim_meanfield_test_" + scenario);
  fs::remove_all(out);
  const std::string command = std::string(POPSIM_BINARY) + " meanfield " + POPSIM_SOURCE_DIR +
                              "/tools/scenarios/paper/" + scenario + ".toml --quiet --out " +
                              out.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

TEST(MeanfieldCommand, WritesTrajectoryAndSummary) {
  const fs::path out = run_meanfield("fig1");
  const Csv csv = read_csv(out / "trajectory.csv");
  const std::vector<std::string> header = {"t",  "x1", "x2",     "x3",      "y1",     "y2",
                                           "y3", "y",  "lambda", "storage", "dist_ne"};
  EXPECT_EQ(csv.header, header);
  ASSERT_EQ(csv.rows.size(), 301u);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    EXPECT_EQ(csv.at(r, "t"), static_cast<double>(r) / 10.0);
    const double mass = csv.at(r, "x1") + csv.at(r, "x2") + csv.at(r, "x3") + csv.at(r, "y");
    EXPECT_NEAR(mass, 1.0, 1e-12);
    const double dist =
        std::hypot(csv.at(r, "x1") - 1.0 / 3, csv.at(r, "x2") - 1.0 / 3, csv.at(r, "x3") - 1.0 / 3);
    EXPECT_NEAR(csv.at(r, "dist_ne"), dist, 1e-12);
  }
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["command"], "meanfield");
  EXPECT_TRUE(summary.contains("version"));
  EXPECT_TRUE(summary.contains("wall_s"));
  EXPECT_GT(summary["steps"].get<long>(), 3000);
  EXPECT_EQ(summary["lambda_updates"], nlohmann::json::parse("[[0.0, 1.0]]"));
  for (std::size_t k = 0; k < csv.header.size(); ++k)
    EXPECT_EQ(summary["final"][csv.header[k]].get<double>(), csv.rows.back()[k]) << k;
  fs::remove_all(out);
}

// The first update of figure 3 by hand from trajectory.csv (numbers there are round-trip
// exact): lambda_1 = -1/2 gradS.Vbar / f at the row t = 4, with B = sqrt(7) and
// M = (1 + 2 rho B sqrt(3)) 3 sqrt(22) for d_ji = |i - j|.
TEST(MeanfieldCommand, Fig3FirstRateUpdateByHand) {
  const fs::path out = run_meanfield("fig3");
  const Csv csv = read_csv(out / "trajectory.csv");
  std::ifstream in(out / "summary.json");
  const auto updates = nlohmann::json::parse(in)["lambda_updates"];
  ASSERT_GE(updates.size(), 2u);
  EXPECT_EQ(updates[1][0].get<double>(), 4.0);
  const std::size_t row = 40;
  ASSERT_EQ(csv.at(row, "t"), 4.0);
  const double x[3] = {csv.at(row, "x1"), csv.at(row, "x2"), csv.at(row, "x3")};
  const double p[3] = {-x[1] + 2 * x[2], 2 * x[0] - x[2], -x[0] + 2 * x[1]};
  const double rho = 0.25, B = std::sqrt(7.0);
  double grad[3] = {}, vbar[3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double up = std::max(0.0, p[j] - p[i]), down = std::max(0.0, p[i] - p[j]);
      grad[i] += rho / 2 * up * up;
      vbar[i] += x[j] * rho * down - x[i] * rho * up;
    }
  const double descent = grad[0] * vbar[0] + grad[1] * vbar[1] + grad[2] * vbar[2];
  const double M = (1 + 2 * rho * B * std::sqrt(3.0)) * 3 * std::sqrt(22.0);
  const double f =
      M * (B * std::hypot(vbar[0], vbar[1], vbar[2]) + std::hypot(grad[0], grad[1], grad[2]));
  const double by_hand = -0.5 * descent / f;
  EXPECT_NEAR(updates[1][1].get<double>(), by_hand, 1e-12 * by_hand);
  EXPECT_EQ(csv.at(row, "lambda"), updates[1][1].get<double>());
  EXPECT_EQ(csv.at(row - 1, "lambda"), 1.0);
  fs::remove_all(out);
}

}  // namespace
