// Fuzz target: the two CSV readers. The first byte picks the options of the measured-input
// reader (worker/sim/excitation/csv_channels.h: resampling rate, anti-alias, time column);
// the rest is the file. The same text then goes through the analyses' table reader
// (coordinator/analysis/csv_table.h), reading every cell as a number as the analyses do.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "coordinator/analysis/csv_table.h"
#include "worker/sim/excitation/csv_channels.h"

namespace {

// Output rates from "keep the file's time base" to fast and slow resampling.
constexpr double kRates[] = {0.0, 0.5, 1.0, 10.0, 100.0, 1000.0, 1e-3, 1e4};
constexpr double kFuzzMaxResampled = 2.0e5;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t options_byte = data[0];
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);

  sprung::sim::CsvChannelsOptions options;
  options.anti_alias = (options_byte & 8) != 0;
  if (options_byte & 16) options.time_column = "t";
  if (options_byte & 32) options.channels = {"a", "b"};
  auto channels = sprung::sim::ParseChannelsCsv(text, options, "fuzz");
  // Resampling is linear work in the output length, legitimate up to the reader's own limit
  // (kMaxResampledSamples, 2e7); a few million samples take seconds under the sanitizers, so
  // such records are resampled here only when the limit refuses them.
  options.sample_rate = kRates[options_byte & 7];
  if (channels.ok() && options.sample_rate > 0.0) {
    const double count =
        (channels->time.back() - channels->time.front()) * options.sample_rate;
    const bool heavy = count > kFuzzMaxResampled && count <= sprung::sim::kMaxResampledSamples;
    if (!heavy) channels = sprung::sim::ParseChannelsCsv(text, options, "fuzz");
  }
  if (channels.ok()) {
    for (const auto& name : channels->names) (void)channels->Series(name);
  }

  auto table = sprung::analysis::ParseCsv(std::string(text), "fuzz");
  if (table.ok()) {
    for (int r = 0; r < static_cast<int>(table->rows.size()); ++r) {
      for (int c = 0; c < static_cast<int>(table->header.size()); ++c) {
        (void)table->Number(r, c);
      }
    }
    for (const auto& name : table->header) (void)table->Column(name);
  }
  return 0;
}
