// Progress of long work in this process (identify, iterate, sweep, simulate), on stderr.
//
//   Progress progress("identify", Progress::ModeFor(flags.quiet, flags.json), &std::cerr);
//   progress.Update("step 1: screen bump_stop", done, estimated_total);  // as often as you like
//   progress.Note("step 1 bump_stop: fit 0.01, validation 0.02");        // a line that stays
//   progress.Finish();
//
// Modes (docs/cli.md, "Reference, verb by verb"):
// - kLive (stderr is a terminal): one line rewritten in place at most 10 times a second:
//   "sprung sweep [######------] 12/40 runs  3.0/s  eta 9s  candidate c12"; with an upper
//   bound for the total (identify stops when no effect is accepted) "1234/max 9000 evals
//   85/s  eta max 1m32s".
// - kLines (not a terminal): the same text as plain lines, at most one per kLineInterval,
//   the first after one interval (short work prints none).
// - kJson (--json): JSON lines {"verb", "event": "progress"|"note"|"done", "phase", "done",
//   "total", "unit", "rate", "eta_seconds", "elapsed_seconds", "message"}, progress at most
//   once a second.
// - kNone (--quiet): nothing.
// Notes are never dropped; progress updates in between the bounded rate are. The total is an
// count or an upper bound (0: unknown); below `done`, the bar shows no total and no ETA.
// Thread-safe: Update and Note may be called from evaluation threads.
#ifndef SPRUNG_CLI_PROGRESS_H_
#define SPRUNG_CLI_PROGRESS_H_

#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>

#include "absl/time/time.h"

namespace sprung::cli {

class Progress {
 public:
  enum class Mode { kNone, kLive, kLines, kJson };
  static constexpr absl::Duration kLiveInterval = absl::Milliseconds(100);
  static constexpr absl::Duration kLineInterval = absl::Seconds(10);
  static constexpr absl::Duration kJsonInterval = absl::Seconds(1);

  // kNone when quiet, kJson when json, else kLive when stderr is a terminal, else kLines.
  static Mode ModeFor(bool quiet, bool json);

  // `upper_bound_total`: totals are upper bounds, not counts. `now` is the clock (tests pass
  // their own); the default is absl::Now.
  Progress(std::string verb, Mode mode, std::ostream* out, bool upper_bound_total = false,
           std::function<absl::Time()> now = nullptr);
  ~Progress();  // Finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `unit` names what `done` counts ("evals", "rows", "fronts").
  void Update(std::string_view phase, int64_t done, int64_t total,
              std::string_view unit = "evals");
  void Note(std::string_view message);
  // Ends the live line (a newline) and, in kJson, writes the "done" event. Idempotent.
  void Finish();

  // The bar's text without the verb, e.g. "[####--] 12/40 evals  3.0/s  eta 9s  phase"
  // (exposed for tests). `width` is the bar's number of cells.
  static std::string Line(std::string_view phase, int64_t done, int64_t total,
                          bool upper_bound, double rate, std::string_view unit = "evals",
                          int width = 20);
  // "9s", "1m32s", "2h05m".
  static std::string Duration(double seconds);

 private:
  void Write(bool force);  // REQUIRES mu_ held
  void ClearLive();        // REQUIRES mu_ held

  const std::string verb_;
  const Mode mode_;
  std::ostream* const out_;
  const bool upper_bound_total_;
  const std::function<absl::Time()> now_;
  const absl::Time start_;
  std::mutex mu_;
  absl::Time start_of_unit_;  // when the count of unit_ began
  absl::Time last_update_;
  std::string phase_;
  std::string unit_;  // empty before the first Update
  int64_t done_ = 0;
  int64_t total_ = 0;
  absl::Time last_written_;
  bool live_shown_ = false;
  bool finished_ = false;
};

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_PROGRESS_H_
