// cli/progress.h: live lines only when enabled, --quiet silences everything, and the tables.
#include "cli/progress.h"

#include <gtest/gtest.h>
#include <unistd.h>

namespace geode::cli {
namespace {

TEST(Progress, DrawsStagesOnOneLineEachWhenEnabled) {
  Progress p(false, /*force=*/true);
  std::string out;
  p.sink = [&](const std::string& s) { out += s; };
  ASSERT_TRUE(p.enabled());
  auto cb = p.callback();
  ASSERT_TRUE(cb);
  cb("read", 0.0);
  cb("read", 1.0);
  cb("quality", 0.5);
  p.finish();
  EXPECT_NE(out.find("\r  read"), std::string::npos) << out;
  EXPECT_NE(out.find("100%"), std::string::npos) << out;
  EXPECT_NE(out.find(" 50%"), std::string::npos) << out;
  // A new stage ends the previous stage's line; finish() ends the last one.
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2) << out;
}

TEST(Progress, ThrottlesRedrawsWithinAStage) {
  Progress p(false, true);
  int draws = 0;
  p.sink = [&](const std::string&) { ++draws; };
  for (int i = 1; i < 1000; ++i) p.update("smooth", i / 1000.0);
  EXPECT_LE(draws, 3);  // the first draw, then at most every 100 ms
}

TEST(Progress, QuietOrNotATerminalDrawsNothing) {
  Progress q(true, true);
  EXPECT_FALSE(q.enabled());
  EXPECT_FALSE(q.callback());
  std::string out;
  q.sink = [&](const std::string& s) { out += s; };
  q.update("read", 0.5);
  EXPECT_EQ(out, "");
  if (::isatty(STDERR_FILENO) != 1) {
    Progress p(false);
    EXPECT_FALSE(p.enabled());  // ctest pipes stderr: no carriage returns in logs
  }
}

TEST(Progress, TablesFromTheSummary) {
  nlohmann::json j;
  j["time_s"] = {{"read", 0.5}, {"quality", 1.5}, {"total", 2.0}};
  nlohmann::json hist = nlohmann::json::array();
  for (int b = 0; b < 20; ++b)
    hist.push_back({{"lo", -1 + 0.1 * b}, {"hi", -0.9 + 0.1 * b}, {"count", b == 19 ? 90 : b == 15 ? 10 : 0}});
  j["quality"] = {{"scaled_jacobian", {{"min", 0.52}, {"mean", 0.95}, {"max", 1.0}, {"histogram", hist}}},
                  {"inverted", 0}, {"invalid", 0}};
  const std::string t = stage_table(j);
  EXPECT_NE(t.find("quality"), std::string::npos);
  EXPECT_NE(t.find("75.0%"), std::string::npos) << t;
  EXPECT_NE(t.find("2.000"), std::string::npos) << t;
  const std::string q = quality_table(j);
  EXPECT_EQ(q.find("[-1.00"), std::string::npos) << "empty bins below the minimum are skipped\n" << q;
  EXPECT_NE(q.find("[ 0.50,  0.60)         10"), std::string::npos) << q;
  EXPECT_NE(q.find("[ 0.90,  1.00]         90  " + std::string(40, '#')), std::string::npos) << q;
  EXPECT_NE(q.find("invalid 0"), std::string::npos) << q;
}

}  // namespace
}  // namespace geode::cli
