#include "popsim/ensemble/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace popsim {
namespace {

TEST(Progress, LineShowsCountRateAndEta) {
  const std::string line = progress_line("ensemble", 16, 64, 4.0, 80);
  EXPECT_NE(line.find("16/64 replicates"), std::string::npos) << line;
  EXPECT_NE(line.find("4.0/s"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 0:12"), std::string::npos) << line;  // 48 left at 4 per second
  EXPECT_LT(line.size(), 80u);
  // A quarter of the bar is filled ('=' then the '>' head).
  const auto open = line.find('['), close = line.find(']');
  ASSERT_LT(open, close);
  const std::string bar = line.substr(open + 1, close - open - 1);
  EXPECT_EQ(bar.find_first_not_of("=>"), bar.size() / 4) << line;
  EXPECT_EQ(bar[bar.size() / 4 - 1], '>') << line;
}

TEST(Progress, UnknownRateAndNarrowTerminals) {
  EXPECT_NE(progress_line("x", 0, 10, 0.0, 80).find("ETA --:--"), std::string::npos);
  EXPECT_NE(progress_line("x", 10, 10, 2.0, 80).find("ETA 0:00"), std::string::npos);
  EXPECT_LE(progress_line("ensemble", 3, 10, 1.0, 20).size(), 19u);
}

TEST(Progress, QuietGivesNoBar) {
  EXPECT_EQ(Progress::on_terminal(true, "ensemble", 10), nullptr);
}

TEST(Progress, DrawsAndEndsTheLine) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    Progress progress("run", 4, out, 60);
    progress.advance(4);
  }  // the destructor finishes
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += static_cast<char>(c);
  std::fclose(out);
  EXPECT_NE(text.find("4/4 replicates"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace popsim
