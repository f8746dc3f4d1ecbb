#include "cli/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "nlohmann/json.hpp"

namespace sprung::cli {
namespace {

// A live line longer than the terminal would wrap and no longer rewrite in place: cut one
// column short of the terminal's width (80 when it cannot be read).
std::size_t LiveColumns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 10) return w.ws_col - 1;
  return 79;
}

}  // namespace

Progress::Mode Progress::ModeFor(bool quiet, bool json) {
  if (quiet) return Mode::kNone;
  if (json) return Mode::kJson;
  return isatty(STDERR_FILENO) ? Mode::kLive : Mode::kLines;
}

Progress::Progress(std::string verb, Mode mode, std::ostream* out, bool upper_bound_total,
                   std::function<absl::Time()> now)
    : verb_(std::move(verb)),
      mode_(out == nullptr ? Mode::kNone : mode),
      out_(out),
      upper_bound_total_(upper_bound_total),
      now_(now ? std::move(now) : std::function<absl::Time()>(&absl::Now)),
      start_(now_()),
      start_of_unit_(start_),
      // Plain lines begin after one interval, so that short work in scripts prints none.
      last_written_(mode_ == Mode::kLines ? start_ : absl::InfinitePast()) {}

Progress::~Progress() { Finish(); }

std::string Progress::Duration(double seconds) {
  // Clamped: an upper-bound total at a slow rate can give any number of seconds.
  const int64_t s = static_cast<int64_t>(std::llround(std::clamp(seconds, 0.0, 1e9)));
  if (s < 60) return absl::StrCat(s, "s");
  if (s < 3600) return absl::StrFormat("%dm%02ds", s / 60, s % 60);
  return absl::StrFormat("%dh%02dm", s / 3600, (s % 3600) / 60);
}

std::string Progress::Line(std::string_view phase, int64_t done, int64_t total,
                           bool upper_bound, double rate, std::string_view unit,
                           int width) {
  std::string line;
  const bool known = total > 0 && total >= done;
  if (known && width > 0) {
    const int filled = static_cast<int>(width * static_cast<double>(done) / total);
    line = absl::StrCat("[", std::string(filled, '#'), std::string(width - filled, '-'), "] ");
  }
  absl::StrAppend(&line, done);
  if (known) absl::StrAppend(&line, "/", upper_bound ? "max " : "", total);
  absl::StrAppend(&line, " ", std::string(unit));
  if (rate > 0) {
    absl::StrAppend(&line, "  ", rate >= 10 ? absl::StrFormat("%.0f", rate)
                                            : absl::StrFormat("%.1f", rate), "/s");
    if (known) {
      absl::StrAppend(&line, "  eta ", upper_bound ? "max " : "", Duration((total - done) / rate));
    }
  }
  if (!phase.empty()) absl::StrAppend(&line, "  ", std::string(phase));
  return line;
}

void Progress::Update(std::string_view phase, int64_t done, int64_t total,
                      std::string_view unit) {
  if (mode_ == Mode::kNone) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  const absl::Time now = now_();
  // A new count starts its rate from where the last one ended.
  if (!unit_.empty() && unit != unit_) start_of_unit_ = last_update_;
  last_update_ = now;
  phase_ = std::string(phase);
  unit_ = std::string(unit);
  done_ = done;
  total_ = total;
  Write(false);
}

void Progress::Note(std::string_view message) {
  if (mode_ == Mode::kNone) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (mode_ == Mode::kJson) {
    *out_ << nlohmann::json{{"verb", verb_}, {"event", "note"}, {"message", message}}.dump()
          << std::endl;
    return;
  }
  const bool shown = live_shown_;
  ClearLive();
  *out_ << "sprung " << verb_ << ": " << message << std::endl;
  // The bar comes back below the note, without using up the next update's turn.
  if (shown && !finished_) {
    const absl::Time turn = last_written_;
    Write(true);
    last_written_ = turn;
  }
}

void Progress::Finish() {
  if (mode_ == Mode::kNone) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  finished_ = true;
  if (mode_ == Mode::kJson) {
    const double elapsed = absl::ToDoubleSeconds(now_() - start_);
    *out_ << nlohmann::json{{"verb", verb_}, {"event", "done"}, {"done", done_},
                            {"elapsed_seconds", elapsed}}
                 .dump()
          << std::endl;
  } else if (mode_ == Mode::kLive && live_shown_) {
    Write(true);  // the last count, not the last one the rate limit let through
    *out_ << "\n" << std::flush;
  }
}

void Progress::ClearLive() {
  if (mode_ == Mode::kLive && live_shown_) *out_ << "\r\033[K";
  live_shown_ = false;
}

void Progress::Write(bool force) {
  const absl::Time now = now_();
  const absl::Duration interval = mode_ == Mode::kLive    ? kLiveInterval
                                  : mode_ == Mode::kJson ? kJsonInterval
                                                          : kLineInterval;
  if (!force && now - last_written_ < interval) return;
  last_written_ = now;
  const double elapsed = absl::ToDoubleSeconds(now - start_);
  const double counting = absl::ToDoubleSeconds(now - start_of_unit_);
  const double rate = counting > 0 ? done_ / counting : 0;
  if (mode_ == Mode::kJson) {
    nlohmann::json j{{"verb", verb_},         {"event", "progress"}, {"phase", phase_},
                     {"done", done_},         {"total", total_},     {"unit", unit_},
                     {"rate", rate},          {"eta_seconds", nullptr},
                     {"elapsed_seconds", elapsed}};
    if (rate > 0 && total_ >= done_) j["eta_seconds"] = (total_ - done_) / rate;
    *out_ << j.dump() << std::endl;
    return;
  }
  std::string line = absl::StrCat("sprung ", verb_, " ",
                                  Line(phase_, done_, total_, upper_bound_total_, rate, unit_));
  if (mode_ == Mode::kLines) {
    *out_ << line << std::endl;
    return;
  }
  const std::size_t columns = LiveColumns();
  if (line.size() > columns) line.resize(columns);  // the line is ASCII but for the phase
  *out_ << "\r\033[K" << line << std::flush;
  live_shown_ = true;
}

}  // namespace sprung::cli
