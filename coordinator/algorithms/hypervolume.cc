#include "coordinator/algorithms/hypervolume.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace sprung::coordinator {
namespace {

using Points = std::vector<std::vector<double>>;

// Lexicographic order on all coordinates: a total order, so sorting is unique whatever the
// standard library's sort does with ties.
bool LexLess(const std::vector<double>& a, const std::vector<double>& b, size_t first) {
  for (size_t j = first; j < a.size(); ++j) {
    if (a[j] != b[j]) return a[j] < b[j];
  }
  return false;
}

double Hv2D(Points& points, const std::vector<double>& reference) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  double volume = 0.0;
  double ceiling = reference[1];  // lowest second coordinate seen so far
  for (const auto& p : points) {
    if (p[1] < ceiling) {
      volume += (reference[0] - p[0]) * (ceiling - p[1]);
      ceiling = p[1];
    }
  }
  return volume;
}

// `points` use their first `d` coordinates; all are strictly inside the reference box.
double HvRecursive(Points points, const std::vector<double>& reference, size_t d) {
  if (points.empty()) return 0.0;
  if (d == 1) {
    double best = reference[0];
    for (const auto& p : points) best = std::min(best, p[0]);
    return reference[0] - best;
  }
  if (d == 2) return Hv2D(points, reference);
  const size_t last = d - 1;
  std::sort(points.begin(), points.end(), [last](const auto& a, const auto& b) {
    if (a[last] != b[last]) return a[last] < b[last];
    return LexLess(a, b, 0);
  });
  // Between consecutive values of the last objective, the dominated region is a prism whose
  // cross-section is the (d-1)-volume of the points seen so far.
  double volume = 0.0;
  Points slice;
  slice.reserve(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    slice.push_back(points[k]);
    const double top = k + 1 < points.size() ? points[k + 1][last] : reference[last];
    const double height = top - points[k][last];
    if (height > 0.0) volume += height * HvRecursive(slice, reference, d - 1);
  }
  return volume;
}

Points InsideReference(const Points& points, const std::vector<double>& reference) {
  Points inside;
  for (const auto& p : points) {
    bool strictly_inside = true;
    for (size_t j = 0; j < reference.size(); ++j) {
      if (!(p[j] < reference[j])) strictly_inside = false;
    }
    if (strictly_inside) inside.push_back(p);
  }
  return inside;
}

}  // namespace

double Hypervolume2D(const std::vector<std::vector<double>>& points,
                     const std::vector<double>& reference) {
  Points inside = InsideReference(points, reference);
  return Hv2D(inside, reference);
}

absl::StatusOr<double> Hypervolume(const std::vector<std::vector<double>>& points,
                                   const std::vector<double>& reference) {
  const size_t d = reference.size();
  if (d == 0) return absl::InvalidArgumentError("hypervolume reference point is empty");
  for (size_t j = 0; j < d; ++j) {
    if (!std::isfinite(reference[j])) {
      return absl::InvalidArgumentError(
          absl::StrCat("hypervolume reference[", j, "] is not finite"));
    }
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].size() != d) {
      return absl::InvalidArgumentError(absl::StrCat("hypervolume point ", i, " has ",
                                                     points[i].size(), " coordinates, the ",
                                                     "reference has ", d));
    }
    for (size_t j = 0; j < d; ++j) {
      if (!std::isfinite(points[i][j])) {
        return absl::InvalidArgumentError(
            absl::StrCat("hypervolume point ", i, " coordinate ", j, " is not finite"));
      }
    }
  }
  return HvRecursive(InsideReference(points, reference), reference, d);
}

}  // namespace sprung::coordinator
