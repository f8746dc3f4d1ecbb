// Suggestions for the "unknown X" errors a user meets: a misspelt topology, element type,
// output, parameter... is answered with the nearest known name and the names there are, e.g.
//   model.topology: unknown topology 'quarter_kar' (did you mean 'quarter_car'? known: ...)
// The rules, so every error reads the same:
//   - Distance is the optimal string alignment distance (Levenshtein plus the swap of two
//     adjacent characters, each edit costing 1) between the ASCII-lowercased names.
//   - A known name is near `given` when distance <= max(1, given.size() / 3) and the distance
//     is smaller than the longer name's length (a name sharing no character, such as 'c' for 'k',
//     is no near miss). A case-only difference (distance 0) is therefore always near. A name
//     equal to `given` is never suggested.
//   - The suggestion is the nearest near name; of equally near ones, the first in `known`.
//   - With at most kMaxListedNames known names all are listed, in the order given; with more,
//     only the kNearestListedNames nearest (ties in the order given) and how many there are.
// Pure functions of their arguments; thread-safe. A distance costs O(|a| |b|) time and
// O(|b|) memory; they are meant for error paths, not for hot loops.
#ifndef SPRUNG_COMMON_TEXT_SUGGEST_H_
#define SPRUNG_COMMON_TEXT_SUGGEST_H_

#include <cstddef>
#include <string>
#include <vector>

namespace sprung::text {

inline constexpr std::size_t kMaxListedNames = 20;
inline constexpr std::size_t kNearestListedNames = 8;

// The case-insensitive (ASCII) optimal string alignment distance between `a` and `b`.
std::size_t EditDistance(const std::string& a, const std::string& b);

// The name of `known` to suggest for `given` by the rules above, or "" when none is near.
std::string NearestName(const std::string& given, const std::vector<std::string>& known);

// The parenthesised hint that follows an "unknown X 'given'" message:
//   "(did you mean 'quarter_car'? known: quarter_car, half_car, cab_3dof)"
//   "(known: quarter_car, half_car, cab_3dof)"               nothing near
//   "(did you mean 'zdt1'? nearest of 42 known: zdt1, zdt2, ...)"  more than kMaxListedNames
//   "(known: none)"                                          `known` empty
std::string KnownNamesHint(const std::string& given, const std::vector<std::string>& known);

// "unknown <what> '<given>' <KnownNamesHint(given, known)>", e.g.
// UnknownNameMessage("topology", "quarter_kar", names) ==
//   "unknown topology 'quarter_kar' (did you mean 'quarter_car'? known: quarter_car, ...)".
// Callers prefix the field ("model.topology: ") as their other errors do.
std::string UnknownNameMessage(const std::string& what, const std::string& given,
                               const std::vector<std::string>& known);

}  // namespace sprung::text

#endif  // SPRUNG_COMMON_TEXT_SUGGEST_H_
