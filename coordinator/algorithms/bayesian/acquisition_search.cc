#include "coordinator/algorithms/bayesian/acquisition_search.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>

#include "coordinator/algorithms/bayesian/unit_box.h"
#include "nlopt.hpp"

namespace sprung::coordinator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two perturbation scales (in units of the box): one to move between basins near the
// incumbent, one to polish inside its basin.
constexpr double kPerturbationScales[] = {0.1, 0.01};

struct Scored {
  Eigen::VectorXd u;
  double value;
};

struct Refinement {
  const std::function<double(const Eigen::VectorXd&)>* acquisition;
  const std::vector<Variable>* variables;
  Scored best;
};

double Score(const std::function<double(const Eigen::VectorXd&)>& acquisition,
             const Eigen::VectorXd& u) {
  const double v = acquisition(u);
  return std::isnan(v) ? -kInf : v;
}

double NegativeAcquisition(const std::vector<double>& t, std::vector<double>& /*grad*/,
                           void* data) {
  Refinement& r = *static_cast<Refinement*>(data);
  const Eigen::VectorXd u =
      SnapUnit(*r.variables, Eigen::Map<const Eigen::VectorXd>(t.data(), t.size()));
  const double v = Score(*r.acquisition, u);
  if (v > r.best.value) r.best = Scored{u, v};
  // NLopt's model-based methods need finite values; -infinity (no improvement possible) is
  // reported as a very bad finite one.
  return std::isfinite(v) ? -v : 1e300;
}

}  // namespace

AcquisitionMaximum MaximizeAcquisition(
    const std::function<double(const Eigen::VectorXd&)>& acquisition,
    const std::vector<Variable>& variables, const std::vector<Eigen::VectorXd>& anchors,
    const AcquisitionSearchOptions& options, Random& rng) {
  const Eigen::Index d = static_cast<Eigen::Index>(variables.size());
  std::vector<Scored> screened;
  for (int k = 0; k < options.num_candidates; ++k) {
    Eigen::VectorXd u(d);
    for (Eigen::Index i = 0; i < d; ++i) u[i] = rng.UniformReal();
    u = SnapUnit(variables, u);
    screened.push_back(Scored{u, Score(acquisition, u)});
  }
  if (!anchors.empty()) {
    for (int k = 0; k < options.num_candidates / 2; ++k) {
      const Eigen::VectorXd& anchor = anchors[rng.UniformInt(anchors.size())];
      const double scale = kPerturbationScales[k % 2];
      Eigen::VectorXd u(d);
      for (Eigen::Index i = 0; i < d; ++i) {
        u[i] = std::clamp(anchor[i] + scale * rng.Normal(), 0.0, 1.0);
      }
      u = SnapUnit(variables, u);
      screened.push_back(Scored{u, Score(acquisition, u)});
    }
  }
  std::vector<size_t> order(screened.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return screened[a].value > screened[b].value; });
  Scored best = screened[order.front()];
  const size_t starts = std::min(order.size(), static_cast<size_t>(options.refine_starts));
  const std::vector<double> lower(static_cast<size_t>(d), 0.0);
  const std::vector<double> upper(static_cast<size_t>(d), 1.0);
  for (size_t s = 0; s < starts; ++s) {
    const Scored& start = screened[order[s]];
    if (!std::isfinite(start.value)) break;  // nothing to climb from here on
    Refinement r{&acquisition, &variables, start};
    std::vector<double> t(start.u.data(), start.u.data() + d);
    try {
      nlopt::opt opt(d >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, static_cast<unsigned>(d));
      opt.set_lower_bounds(lower);
      opt.set_upper_bounds(upper);
      opt.set_min_objective(NegativeAcquisition, &r);
      opt.set_maxeval(options.refine_max_evaluations);
      opt.set_xtol_abs(1e-6);
      opt.set_initial_step(0.02);
      double value = 0.0;
      opt.optimize(t, value);
    } catch (const std::exception&) {
      // A stopped refinement still leaves its best point in r.best.
    }
    if (r.best.value > best.value) best = r.best;
  }
  return AcquisitionMaximum{best.u, best.value};
}

}  // namespace sprung::coordinator
