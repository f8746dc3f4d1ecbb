#include "worker/sim/excitation/csv_channels.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "worker/sim/excitation/excitation.h"

namespace sprung::sim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Two channels linear in time, at uneven times, with CRLF ends, spaces and an empty line.
constexpr char kLinear[] =
    "time, fl ,fr\r\n"
    "0, 1, 0\r\n"
    "0.013, 1.026, -0.039\r\n"
    "\r\n"
    "0.05, 1.1, -0.15\n"
    "0.2, 1.4, -0.6\n"
    "0.31, 1.62, -0.93\n";

void ExpectInvalid(std::string_view text, const CsvChannelsOptions& options,
                   const std::string& message) {
  absl::StatusOr<ChannelsTable> t = ParseChannelsCsv(text, options);
  ASSERT_FALSE(t.ok()) << message;
  EXPECT_EQ(t.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(t.status().message()), HasSubstr(message));
}

TEST(ParseChannelsCsv, ReadsEveryChannelAtTheFilesTimesWithoutResampling) {
  absl::StatusOr<ChannelsTable> t = ParseChannelsCsv(kLinear, {});
  ASSERT_TRUE(t.ok()) << t.status();
  EXPECT_THAT(t->time, ElementsAre(0, 0.013, 0.05, 0.2, 0.31));
  EXPECT_THAT(t->names, ElementsAre("fl", "fr"));
  EXPECT_THAT(t->values[1], ElementsAre(0, -0.039, -0.15, -0.6, -0.93));
}

TEST(ParseChannelsCsv, ResamplesALinearSignalExactlyWithAndWithoutTheAntiAliasAverage) {
  // fl = 1 + 2 t, fr = -3 t; 10 Hz over [0, 0.31] gives t = 0, 0.1, 0.2, 0.3.
  for (bool anti_alias : {false, true}) {
    CsvChannelsOptions options;
    options.sample_rate = 10.0;
    options.channels = {"fr", "fl"};
    options.anti_alias = anti_alias;
    absl::StatusOr<ChannelsTable> t = ParseChannelsCsv(kLinear, options);
    ASSERT_TRUE(t.ok()) << t.status();
    ASSERT_EQ(t->time.size(), 4u);
    EXPECT_THAT(t->names, ElementsAre("fr", "fl"));
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_DOUBLE_EQ(t->time[k], 0.1 * static_cast<double>(k));
      EXPECT_NEAR(t->values[0][k], -3.0 * t->time[k], 1e-12) << k;
      EXPECT_NEAR(t->values[1][k], 1.0 + 2.0 * t->time[k], 1e-12) << k;
    }
  }
}

TEST(ParseChannelsCsv, AntiAliasAverageScalesAToneBySincOfItsFrequencyTimesTheOutputPeriod) {
  // A 40 Hz tone at 2 kHz, resampled to 100 Hz: the 10 ms boxcar's gain is
  // sin(pi 40 / 100) / (pi 40 / 100) = 0.757 (without it the tone would alias to 40 Hz whole).
  std::string text = "t,x\n";
  for (int i = 0; i <= 4000; ++i) {
    const double t = i / 2000.0;
    absl::StrAppend(&text, t, ",", std::sin(2 * std::numbers::pi * 40 * t), "\n");
  }
  CsvChannelsOptions options;
  options.sample_rate = 100.0;
  options.anti_alias = true;
  absl::StatusOr<ChannelsTable> t = ParseChannelsCsv(text, options);
  ASSERT_TRUE(t.ok()) << t.status();
  double peak = 0.0;
  for (std::size_t k = 10; k + 10 < t->time.size(); ++k) {
    peak = std::max(peak, std::abs(t->values[0][k]));
  }
  const double x = std::numbers::pi * 0.4;
  // At 100 Hz the tone's phase steps by 0.8 pi, so the samples pass within 0.1 pi of a crest
  // (cos(0.1 pi) = 0.951): the largest sample is between 0.94 and 1 times the gain (0.94:
  // StrCat writes the file with 6 significant digits).
  EXPECT_GE(peak, 0.94 * std::sin(x) / x);
  EXPECT_LE(peak, std::sin(x) / x * (1 + 1e-3));
}

TEST(ParseChannelsCsv, RaggedRowNamesItsLine) {
  ExpectInvalid("time,a,b\n0,1,2\n0.1,1\n", {}, "csv:3: has 2 fields, the header has 3");
}

TEST(ParseChannelsCsv, NonIncreasingTimeNamesTheLineAndTheTimeColumn) {
  ExpectInvalid("time,a\n0,1\n0.1,1\n0.1,2\n", {},
                "csv:4: column 'time': 0.1 is not after the previous time 0.1");
  ExpectInvalid("time,a\n0,1\n0.1,1\n0.05,2\n", {}, "csv:4: column 'time'");
}

TEST(ParseChannelsCsv, NanOrTextNamesTheLineAndColumn) {
  ExpectInvalid("time,a,b\n0,1,2\n0.1,1,nan\n", {}, "csv:3: column 'b': 'nan' is not a finite");
  ExpectInvalid("time,a,b\n0,1,2\n0.1,x1,2\n", {}, "csv:3: column 'a': 'x1'");
  ExpectInvalid("time,a,b\n0,1,2\n0.1,,2\n", {}, "csv:3: column 'a': ''");
}

TEST(ParseChannelsCsv, MissingChannelOrTimeColumnNamesTheOptionAndTheHeader) {
  CsvChannelsOptions missing;
  missing.channels = {"fl", "rr"};
  ExpectInvalid(kLinear, missing,
                "csv: channels: column 'rr' is not a channel of the header (did you mean 'fr'? "
                "known: fl, fr)");
  missing.channels = {"time"};
  ExpectInvalid(kLinear, missing, "csv: channels: column 'time' is the time column, not a channel");
  CsvChannelsOptions time;
  time.time_column = "t";
  ExpectInvalid(kLinear, time, "csv: time_column: 't' is not in the header (known: time, fl, fr)");
}

TEST(ParseChannelsCsv, TooFewRowsDuplicateNamesAndABadRateAreRejected) {
  ExpectInvalid("time,a\n0,1\n", {}, "needs at least 2 data rows, has 1");
  ExpectInvalid("time,a,a\n0,1,1\n1,2,2\n", {}, "csv:1: duplicate column name 'a'");
  CsvChannelsOptions rate;
  rate.sample_rate = -1.0;
  ExpectInvalid(kLinear, rate, "csv: sample_rate");
}

TEST(LoadChannelsCsv, ReadsAFileIntoSeriesExcitationsThatReproduceTheSamples) {
  const std::string path = ::testing::TempDir() + "/sprung_channels.csv";
  std::ofstream(path) << kLinear;
  CsvChannelsOptions options;
  options.sample_rate = 100.0;
  absl::StatusOr<ChannelsTable> t = LoadChannelsCsv(path, options);
  ASSERT_TRUE(t.ok()) << t.status();
  absl::StatusOr<std::unique_ptr<Excitation>> fl =
      MakeExcitation(t->Series("fl"), 0.0, 0.3, 0.0, "scenarios[0].channels.fl");
  ASSERT_TRUE(fl.ok()) << fl.status();
  EXPECT_NEAR((*fl)->Displacement(0.123), 1.246, 1e-12);
  EXPECT_NEAR((*fl)->Velocity(0.123), 2.0, 1e-9);
  EXPECT_EQ(LoadChannelsCsv(path + ".missing", options).status().code(),
            absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace sprung::sim
