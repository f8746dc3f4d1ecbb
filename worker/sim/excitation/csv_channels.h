// Measured multi-channel inputs from CSV text: a time column plus one column per channel,
// checked strictly and optionally resampled onto a uniform grid, ready to be used as `series`
// excitations (ChannelsTable::Series). Pure functions (LoadChannelsCsv reads a file); thread-safe.
//
// Format: a header line of comma-separated names, then one row of numbers per line. Fields are
// trimmed of spaces and tabs; CRLF line ends and empty lines are accepted; there is no quoting.
// Every error is INVALID_ARGUMENT and names the place: "<source>:<line>: column '<name>': ..."
// (lines counted from 1, the header being line 1), or "<source>: channels: ..." for a
// requested channel the header lacks.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_CSV_CHANNELS_H_
#define SPRUNG_WORKER_SIM_EXCITATION_CSV_CHANNELS_H_

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

// Most samples a resampled record may have (the simulator's own limit of samples per scenario,
// sim::Limits::max_samples); beyond it ParseChannelsCsv is INVALID_ARGUMENT naming sample_rate.
inline constexpr double kMaxResampledSamples = 2.0e7;

struct CsvChannelsOptions {
  // Name of the time column (s). Empty: the first column.
  std::string time_column;
  // Channels to return, in this order. Empty: every column but the time column, in file order.
  std::vector<std::string> channels;
  // Hz. 0: keep the file's time base. > 0: resample onto t_k = t_0 + k / sample_rate for every
  // t_k <= t_last by linear interpolation between the file's samples.
  double sample_rate = 0.0;
  // When resampling below the file's mean rate, first average the (linearly interpolated)
  // signal over one output period centred on each t_k (shrunk symmetrically near the ends).
  // That boxcar is a modest anti-alias filter (gain 0.64 at the output's Nyquist, zeros at
  // multiples of the output rate) and costs gain in band (0.90 at a quarter of the output
  // rate), so it is off by default: pick an output rate well above the content of interest,
  // or switch it on for noisy records. It leaves linear signals unchanged.
  bool anti_alias = false;
};

struct ChannelsTable {
  std::vector<double> time;                 // s, strictly increasing
  std::vector<std::string> names;           // channel names, as options.channels or file order
  std::vector<std::vector<double>> values;  // values[c][k] at time[k]

  // A `series` excitation of channel `name`. REQUIRES: name is in `names`.
  ExcitationSpec Series(std::string_view name) const;
};

// Parses `text`. `source` prefixes messages (e.g. the file name).
absl::StatusOr<ChannelsTable> ParseChannelsCsv(std::string_view text,
                                               const CsvChannelsOptions& options,
                                               std::string_view source = "csv");

// Reads the file at `path` (NOT_FOUND if it cannot be opened) and parses it with `path` as the
// source in messages.
absl::StatusOr<ChannelsTable> LoadChannelsCsv(const std::string& path,
                                              const CsvChannelsOptions& options);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_CSV_CHANNELS_H_
