#include "coordinator/identification/residual_structure.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "Eigen/Dense"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/levenberg_marquardt.h"
#include "coordinator/identification/objective.h"
#include "worker/sim/elements/force_map.h"

namespace sprung::coordinator::identification {
namespace {

using sim::ForceMap;
constexpr int kNx = ForceMap::kDeflectionNodes;
constexpr int kNv = ForceMap::kRateNodes;
constexpr int kMapIterations = 5;
// A force map that cuts the held-out error by this fraction shows structure at the sites.
constexpr double kMapGain = 0.1;

std::vector<double> Nodes(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * i / (n - 1));
  return v;
}

double Rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

// Where |profile| exceeds a quarter of its largest magnitude, as ranges of `nodes` scaled by
// `scale` in `unit`: "beyond +11.2 mm and below -10.9 mm".
std::string Ranges(const std::vector<double>& profile, const std::vector<double>& nodes,
                   double scale, const char* unit) {
  double peak = 0.0;
  for (double p : profile) peak = std::max(peak, std::abs(p));
  const double threshold = 0.25 * peak;
  const int n = static_cast<int>(profile.size());
  // Where |p| crosses the threshold between node a and its neighbour b.
  const auto crossing = [&](int a, int b) {
    const double pa = std::abs(profile[a]), pb = std::abs(profile[b]);
    const double t = pb != pa ? (threshold - pa) / (pb - pa) : 0.5;
    return scale * (nodes[a] + t * (nodes[b] - nodes[a]));
  };
  std::vector<std::string> parts;
  for (int i = 0; i < n;) {
    if (std::abs(profile[i]) <= threshold) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < n && std::abs(profile[j + 1]) > threshold) ++j;
    if (i == 0 && j == n - 1) {
      parts.push_back("throughout the range");
    } else if (j == n - 1) {
      parts.push_back(absl::StrFormat("beyond %+.3g %s", crossing(i - 1, i), unit));
    } else if (i == 0) {
      parts.push_back(absl::StrFormat("below %+.3g %s", crossing(j + 1, j), unit));
    } else {
      parts.push_back(absl::StrFormat("between %+.3g and %+.3g %s", crossing(i - 1, i),
                                      crossing(j + 1, j), unit));
    }
    i = j + 1;
  }
  return absl::StrJoin(parts, " and ");
}

double Spread(const std::vector<double>& p) {
  if (p.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(p.begin(), p.end());
  return *hi - *lo;
}

double Peak(const std::vector<double>& p) {
  double m = 0.0;
  for (double v : p) m = std::max(m, std::abs(v));
  return m;
}

// Second differences along both grid directions: the smoothness penalty's operator.
Eigen::MatrixXd SecondDifferences() {
  const int rows = kNv * (kNx - 2) + kNx * (kNv - 2);
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(rows, ForceMap::kNodes);
  int r = 0;
  for (int j = 0; j < kNv; ++j) {
    for (int i = 1; i + 1 < kNx; ++i, ++r) {
      l(r, (i - 1) * kNv + j) = 1.0;
      l(r, i * kNv + j) = -2.0;
      l(r, (i + 1) * kNv + j) = 1.0;
    }
  }
  for (int i = 0; i < kNx; ++i) {
    for (int j = 1; j + 1 < kNv; ++j, ++r) {
      l(r, i * kNv + j - 1) = 1.0;
      l(r, i * kNv + j) = -2.0;
      l(r, i * kNv + j + 1) = 1.0;
    }
  }
  return l;
}

// The fit window's samples around each node (bilinear weights summed), flat index.
std::vector<double> NodeSamples(const std::vector<double>& x, const std::vector<double>& v,
                                const ResidualForceMap& map) {
  std::vector<double> weight(ForceMap::kNodes, 0.0);
  for (std::size_t k = 0; k < x.size() && k < v.size(); ++k) {
    std::array<int, 4> nodes;
    std::array<double, 4> w;
    ForceMap::Weights(x[k], v[k], map.deflection.front(), map.deflection.back(),
                      map.rate.front(), map.rate.back(), &nodes, &w);
    for (int n = 0; n < 4; ++n) weight[nodes[n]] += w[n];
  }
  return weight;
}

// The profiles of the fitted map, weighted by the samples around each node.
void Profiles(const std::vector<double>& weight, ResidualForceMap* map) {
  const auto average = [&](bool along_deflection, int index) {
    double sum = 0.0, total = 0.0, plain = 0.0;
    const int count = along_deflection ? kNv : kNx;
    for (int m = 0; m < count; ++m) {
      const int i = along_deflection ? index : m, j = along_deflection ? m : index;
      sum += weight[i * kNv + j] * map->force[i][j];
      total += weight[i * kNv + j];
      plain += map->force[i][j];
    }
    return total > 0.0 ? sum / total : plain / count;
  };
  for (int i = 0; i < kNx; ++i) map->by_deflection.push_back(average(true, i));
  for (int j = 0; j < kNv; ++j) map->by_rate.push_back(average(false, j));
  map->samples.assign(kNx, std::vector<double>(kNv, 0.0));
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNv; ++j) map->samples[i][j] = weight[i * kNv + j];
  }
}

// The part of the map that is not a sum of a deflection and a rate profile, weighted by the
// samples: its RMS against the additive part's, and the node where it is largest.
struct Interaction {
  double rms = 0.0, additive_rms = 0.0;
  int i = 0, j = 0;
  double peak = 0.0;
};

Interaction Interact(const ResidualForceMap& map) {
  Interaction out;
  double total = 0.0, mean = 0.0;
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNv; ++j) {
      total += map.samples[i][j];
      mean += map.samples[i][j] * map.force[i][j];
    }
  }
  if (!(total > 0.0)) return out;
  mean /= total;
  double interaction = 0.0, additive = 0.0;
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNv; ++j) {
      const double sum = map.by_deflection[i] + map.by_rate[j] - mean;
      const double rest = map.force[i][j] - sum;
      const double w = map.samples[i][j];
      interaction += w * rest * rest;
      additive += w * (sum - mean) * (sum - mean);
      // The peak among well-visited nodes (half an average node's share of the samples).
      if (w > 0.5 * total / ForceMap::kNodes && std::abs(rest) > std::abs(out.peak)) {
        out.peak = rest;
        out.i = i;
        out.j = j;
      }
    }
  }
  out.rms = std::sqrt(interaction / total);
  out.additive_rms = std::sqrt(additive / total);
  return out;
}

// Fits the map's node values to the residual of `final_fit` (everything else held) by
// Levenberg-Marquardt over the nodes the fit window's motion visits (the others stay 0: no
// data speaks for them). A light second-difference penalty, appended to the residual, keeps
// neighbouring nodes from trading huge cancelling forces.
absl::Status FitForceMap(const IdentificationProblem& problem, const FitOutcome& final_fit,
                         const Diagnosis& d, Evaluator& evaluator, const RunControl& control,
                         int step, RemainingStructure* out) {
  const auto [x_lo, x_hi] = std::minmax_element(d.deflection.begin(), d.deflection.end());
  const auto [v_lo, v_hi] = std::minmax_element(d.velocity.begin(), d.velocity.end());
  if (!(*x_hi > *x_lo) || !(*v_hi > *v_lo)) return absl::OkStatus();
  const double force_scale = final_fit.response.force.empty()
                                 ? 1000.0
                                 : std::max(Rms(final_fit.response.force), 1e-6);
  ResidualForceMap& map = out->map;
  map.deflection = Nodes(*x_lo, *x_hi, kNx);
  map.rate = Nodes(*v_lo, *v_hi, kNv);
  const std::vector<double> weight = NodeSamples(d.deflection, d.velocity, map);
  Effect effect{"force_map", "non-parametric force at the sites", "force_map", false, false,
                false, {{"x_min", *x_lo}, {"x_max", *x_hi}, {"v_min", *v_lo}, {"v_max", *v_hi}}, {}};
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNv; ++j) {
      effect.free.push_back({ForceMap::NodeRole(i, j), -20 * force_scale, 20 * force_scale, 0.0});
    }
  }
  ModelUnderTest model = final_fit.sim->model();
  std::vector<double> values(final_fit.x.data(), final_fit.x.data() + final_fit.x.size());
  const int first = static_cast<int>(values.size());
  ApplyEffect(effect, problem.sites, problem.sites.damping_parameter, &model.model,
              &model.parameters, &values);
  absl::StatusOr<std::unique_ptr<Simulation>> sim = Simulation::Create(problem, model);
  if (!sim.ok()) return absl::OkStatus();  // a site the map cannot go into: left unmapped
  std::vector<int> nodes, free;
  for (int n = 0; n < ForceMap::kNodes; ++n) {
    if (weight[n] >= 0.5) {
      nodes.push_back(n);
      free.push_back(first + n);
    }
  }
  if (nodes.empty()) return absl::OkStatus();
  Objective objective(**sim, evaluator, problem, control, free,
                      Eigen::Map<Eigen::VectorXd>(values.data(), values.size()), step,
                      "structure: force map");
  const BatchResiduals data = objective.Residuals();
  const Eigen::MatrixXd l = SecondDifferences();
  Eigen::MatrixXd smooth(l.rows(), static_cast<int>(nodes.size()));
  for (std::size_t c = 0; c < nodes.size(); ++c) smooth.col(static_cast<int>(c)) = l.col(nodes[c]);
  // A second difference of the force scale costs 1e-6 of a perfect fit's unit error.
  smooth *= 1e-3 / force_scale;
  const BatchResiduals penalised = [&](const std::vector<Eigen::VectorXd>& points)
      -> absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>> {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> rs, data(points));
    for (std::size_t p = 0; p < rs.size(); ++p) {
      if (!rs[p].has_value()) continue;
      Eigen::VectorXd r(rs[p]->size() + smooth.rows());
      r << *rs[p], smooth * points[p];
      rs[p] = std::move(r);
    }
    return rs;
  };
  LmOptions options;
  options.max_iterations = kMapIterations;
  options.cost_tolerance = 1e-6;
  options.uncertainty = false;
  absl::StatusOr<LmResult> lm =
      LevenbergMarquardt(penalised, Eigen::VectorXd::Zero(static_cast<int>(nodes.size())),
                         objective.Bound(false), objective.Bound(true), objective.Names(), options);
  if (!lm.ok()) {
    out->evaluations += objective.evaluations();
    if (absl::IsCancelled(lm.status())) return lm.status();
    return absl::OkStatus();  // the map's fit failed: left unmapped
  }
  SPRUNG_ASSIGN_OR_RETURN(PointResponse response, objective.Response(objective.Full(lm->x)));
  out->evaluations += objective.evaluations();
  if (!response.ok) return absl::OkStatus();
  out->mapped = true;
  out->map_fit_error = response.fit_error;
  out->map_validation_error = response.validation_error;
  map.force.assign(kNx, std::vector<double>(kNv, 0.0));
  for (std::size_t c = 0; c < nodes.size(); ++c) {
    map.force[nodes[c] / kNv][nodes[c] % kNv] = lm->x[static_cast<int>(c)];
  }
  Profiles(weight, &map);
  out->where = DescribeWhere(map);
  return absl::OkStatus();
}

}  // namespace

std::string DescribeWhere(const ResidualForceMap& map) {
  const Interaction both = Interact(map);
  if (both.rms > both.additive_rms) {
    return absl::StrFormat(
        "residual force depends on deflection and rate together (not on either alone): up "
        "to %.3g N, largest at %+.3g mm and %+.3g m/s",
        std::abs(both.peak), 1e3 * map.deflection[both.i], map.rate[both.j]);
  }
  const double along_x = Spread(map.by_deflection), along_v = Spread(map.by_rate);
  const std::string x = absl::StrFormat("up to %.3g N %s of deflection", Peak(map.by_deflection),
                                        Ranges(map.by_deflection, map.deflection, 1e3, "mm"));
  const std::string v = absl::StrFormat("up to %.3g N %s of rate", Peak(map.by_rate),
                                        Ranges(map.by_rate, map.rate, 1.0, "m/s"));
  if (along_x >= along_v) {
    return absl::StrCat("residual force ", x, along_v >= 0.5 * along_x ? absl::StrCat("; ", v) : "");
  }
  return absl::StrCat("residual force ", v, along_x >= 0.5 * along_v ? absl::StrCat("; ", x) : "");
}

absl::StatusOr<RemainingStructure> AssessRemainingStructure(const IdentificationProblem& problem,
                                                            const FitOutcome& final_fit,
                                                            const Diagnosis& diagnosis,
                                                            Evaluator& evaluator,
                                                            const RunControl& control, int step) {
  RemainingStructure out;
  out.validation_error = final_fit.summary.validation_error;
  out.noise = EstimateNoiseFloor(problem, *final_fit.sim, final_fit.response);
  const bool floor = out.noise.estimated && out.noise.error > 0.0;
  std::string level;
  if (floor) {
    out.ratio = out.validation_error / out.noise.error;
    out.excess = std::sqrt(std::max(0.0, out.validation_error * out.validation_error -
                                             out.noise.error * out.noise.error));
    level = absl::StrFormat("validation error %.4g is %.2f x the noise floor %.4g%s",
                            out.validation_error, out.ratio, out.noise.error,
                            out.noise.upper_bound
                                ? " (an upper bound: the residual still falls across the band)"
                                : "");
  } else {
    level = absl::StrFormat("validation error %.4g (no noise floor: %s)", out.validation_error,
                            problem.domain == FitDomain::kTime ? "the fit window is too short"
                                                               : "frequency-domain fit");
  }
  // A trustworthy floor that the error sits at needs no map; otherwise the map decides.
  const bool at_floor = floor && !out.noise.upper_bound &&
                        out.ratio <= problem.acceptance.structure_ratio;
  if (!at_floor && !diagnosis.deflection.empty() && !problem.sites.connections.empty()) {
    SPRUNG_RETURN_IF_ERROR(
        FitForceMap(problem, final_fit, diagnosis, evaluator, control, step, &out));
  }
  // Held-out evidence that a force at the sites still explains something, whatever the floor.
  const double gain = out.mapped ? 1.0 - out.map_validation_error / out.validation_error : 0.0;
  const bool site_force = gain >= kMapGain;
  out.remains = (floor && out.ratio > problem.acceptance.structure_ratio) || site_force;
  if (!out.remains) {
    out.summary = absl::StrCat(level, ": at the floor, nothing left to explain");
  } else if (site_force) {
    out.summary = absl::StrFormat(
        "structure remains: %s; a non-parametric force at the sites reaches %.4g (%.0f %% "
        "lower): %s",
        level, out.map_validation_error, 100 * gain, out.where);
  } else if (out.mapped) {
    out.summary = absl::StrFormat(
        "structure remains that no force at the sites explains: %s, and a non-parametric force "
        "at the sites reaches only %.4g; look at the inputs, the sensors or other parts of the "
        "model",
        level, out.map_validation_error);
  } else {
    out.summary = absl::StrCat("structure remains: ", level,
                               "; no force map was fitted (no site deflection output)");
  }
  return out;
}

}  // namespace sprung::coordinator::identification
