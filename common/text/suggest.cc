#include "common/text/suggest.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace sprung::text {
namespace {

// The largest edit distance at which a name is near `given` (see suggest.h).
std::size_t Limit(const std::string& given) { return std::max<std::size_t>(1, given.size() / 3); }

// True when `name` may be suggested for `given` at edit distance `d` (see suggest.h).
bool Near(const std::string& given, const std::string& name, std::size_t d) {
  if (name == given) return false;
  return d <= Limit(given) && d < std::max(given.size(), name.size());
}

}  // namespace

std::size_t EditDistance(const std::string& a_in, const std::string& b_in) {
  const std::string a = absl::AsciiStrToLower(a_in);
  const std::string b = absl::AsciiStrToLower(b_in);
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // Three rows of the (n + 1) x (m + 1) table: the transposition looks two rows back.
  std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

std::string NearestName(const std::string& given, const std::vector<std::string>& known) {
  const std::string* best = nullptr;
  std::size_t best_distance = 0;
  for (const std::string& name : known) {
    // The distance is at least the difference in length: no need to compute it.
    const std::size_t shorter = std::min(given.size(), name.size());
    if (std::max(given.size(), name.size()) - shorter > Limit(given)) continue;
    const std::size_t d = EditDistance(given, name);
    if (!Near(given, name, d)) continue;
    if (best == nullptr || d < best_distance) {
      best = &name;
      best_distance = d;
    }
  }
  return best == nullptr ? std::string() : *best;
}

std::string KnownNamesHint(const std::string& given, const std::vector<std::string>& known) {
  if (known.empty()) return "(known: none)";
  const std::string nearest = NearestName(given, known);
  const std::string suggestion =
      nearest.empty() ? std::string() : absl::StrCat("did you mean '", nearest, "'? ");
  if (known.size() <= kMaxListedNames) {
    return absl::StrCat("(", suggestion, "known: ", absl::StrJoin(known, ", "), ")");
  }
  std::vector<std::size_t> order(known.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<std::size_t> distance(known.size());
  for (std::size_t i = 0; i < known.size(); ++i) distance[i] = EditDistance(given, known[i]);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return distance[x] < distance[y]; });
  std::vector<std::string> listed;
  for (std::size_t i = 0; i < kNearestListedNames; ++i) listed.push_back(known[order[i]]);
  return absl::StrCat("(", suggestion, "nearest of ", known.size(),
                      " known: ", absl::StrJoin(listed, ", "), ")");
}

std::string UnknownNameMessage(const std::string& what, const std::string& given,
                               const std::vector<std::string>& known) {
  return absl::StrCat("unknown ", what, " '", given, "' ", KnownNamesHint(given, known));
}

}  // namespace sprung::text
