#include "cli/progress.h"

#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace sprung::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A clock the test moves by hand.
struct FakeClock {
  absl::Time t = absl::FromUnixSeconds(1000);
  std::function<absl::Time()> Fn() {
    return [this] { return t; };
  }
};

std::vector<std::string> Lines(const std::string& s) {
  return absl::StrSplit(s, '\n', absl::SkipEmpty());
}

TEST(ProgressLine, BarCountRateAndEtaFromTheFigures) {
  // 25 of 100 at 5/s: a quarter of the cells, 75 left take 15 s.
  EXPECT_EQ(Progress::Line("sweep c25", 25, 100, false, 5.0, "evals", 8),
            "[##------] 25/100 evals  5.0/s  eta 15s  sweep c25");
  EXPECT_EQ(Progress::Line("", 25, 100, true, 50.0, "rows", 4),
            "[#---] 25/max 100 rows  50/s  eta max 2s");
}

TEST(ProgressLine, NoTotalOrEtaWhenTheTotalIsUnknownOrPassed) {
  EXPECT_EQ(Progress::Line("p", 7, 0, false, 2.0), "7 evals  2.0/s  p");
  EXPECT_EQ(Progress::Line("p", 120, 100, true, 2.0), "120 evals  2.0/s  p");
  EXPECT_EQ(Progress::Line("p", 0, 100, false, 0.0, "evals", 2), "[--] 0/100 evals  p");
}

TEST(ProgressLine, DurationsInSecondsMinutesAndHours) {
  EXPECT_EQ(Progress::Duration(9.4), "9s");
  EXPECT_EQ(Progress::Duration(92), "1m32s");
  EXPECT_EQ(Progress::Duration(2 * 3600 + 5 * 60 + 59), "2h05m");
  EXPECT_EQ(Progress::Duration(-3), "0s");
}

TEST(Progress, PlainLinesAreRateBoundedAndNotesAlwaysPrinted) {
  FakeClock clock;
  std::ostringstream out;
  {
    Progress p("sweep", Progress::Mode::kLines, &out, false, clock.Fn());
    p.Update("a", 1, 10);  // within the first interval: short work prints no line
    clock.t += Progress::kLineInterval;
    p.Update("b", 2, 10);  // printed
    clock.t += absl::Seconds(1);
    p.Update("c", 3, 10);  // within kLineInterval of the last: dropped
    p.Note("candidate c3 failed");
    clock.t += Progress::kLineInterval;
    p.Update("d", 4, 10);
  }
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 3u) << out.str();
  EXPECT_THAT(lines[0], HasSubstr("2/10 evals"));
  EXPECT_EQ(lines[1], "sprung sweep: candidate c3 failed");
  // 4 evaluations in 21 s.
  EXPECT_EQ(lines[2], "sprung sweep [########------------] 4/10 evals  0.2/s  eta 32s  d");
  EXPECT_THAT(out.str(), Not(HasSubstr("\r")));
}

TEST(Progress, LiveLineIsRewrittenInPlaceAndEndsWithANewline) {
  FakeClock clock;
  std::ostringstream out;
  Progress p("identify", Progress::Mode::kLive, &out, true, clock.Fn());
  p.Update("step 0: nominal", 10, 100);
  clock.t += Progress::kLiveInterval;
  p.Update("step 0: nominal", 20, 100);
  p.Note("step 0 (nominal): fit 0.5");
  p.Finish();
  p.Finish();  // idempotent
  const std::string s = out.str();
  // Two updates, then the note clears the line, prints itself, and the bar comes back; the
  // end draws the last count once more.
  EXPECT_EQ(std::count(s.begin(), s.end(), '\r'), 5) << s;
  EXPECT_THAT(s, HasSubstr("\r\033[Ksprung identify: step 0 (nominal): fit 0.5\n"));
  EXPECT_EQ(s.back(), '\n');
  EXPECT_THAT(s, HasSubstr("20/max 100 evals"));
}

TEST(Progress, JsonLinesCarryEveryFigure) {
  FakeClock clock;
  std::ostringstream out;
  {
    Progress p("iterate", Progress::Mode::kJson, &out, false, clock.Fn());
    clock.t += absl::Seconds(2);
    p.Update("iteration 1", 10, 40);
    p.Note("iteration 1: error 0.1");
  }
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 3u) << out.str();
  const nlohmann::json progress = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(progress["event"], "progress");
  EXPECT_EQ(progress["verb"], "iterate");
  EXPECT_EQ(progress["phase"], "iteration 1");
  EXPECT_EQ(progress["done"], 10);
  EXPECT_EQ(progress["total"], 40);
  EXPECT_DOUBLE_EQ(progress["rate"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(progress["eta_seconds"].get<double>(), 6.0);
  EXPECT_EQ(nlohmann::json::parse(lines[1])["message"], "iteration 1: error 0.1");
  EXPECT_EQ(nlohmann::json::parse(lines[2])["event"], "done");
}

TEST(Progress, ANewUnitStartsItsRateAgain) {
  FakeClock clock;
  std::ostringstream out;
  Progress p("report", Progress::Mode::kJson, &out, false, clock.Fn());
  clock.t += absl::Seconds(10);
  p.Update("reading evaluations", 1000, 1000, "rows");  // 100 rows/s
  clock.t += absl::Seconds(2);
  p.Update("reading fronts", 4, 10, "fronts");  // 4 fronts in the 2 s since the rows
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 2u) << out.str();
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(lines[0])["rate"].get<double>(), 100.0);
  const nlohmann::json fronts = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(fronts["unit"], "fronts");
  EXPECT_DOUBLE_EQ(fronts["rate"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(fronts["eta_seconds"].get<double>(), 3.0);
}

TEST(Progress, QuietPrintsNothing) {
  std::ostringstream out;
  {
    Progress p("sweep", Progress::Mode::kNone, &out);
    p.Update("a", 1, 2);
    p.Note("x");
  }
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, ModeFollowsTheFlags) {
  EXPECT_EQ(Progress::ModeFor(true, true), Progress::Mode::kNone);
  EXPECT_EQ(Progress::ModeFor(false, true), Progress::Mode::kJson);
}

}  // namespace
}  // namespace sprung::cli
