#include "coordinator/identification/levenberg_marquardt.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Dense"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"

namespace sprung::coordinator::identification {
namespace {

Eigen::VectorXd Clamp(const Eigen::VectorXd& x, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi) {
  return x.cwiseMax(lo).cwiseMin(hi);
}

struct Jacobian {
  Eigen::MatrixXd j;
  bool ok = true;
};

absl::StatusOr<Jacobian> FiniteDifferences(const BatchResiduals& residuals,
                                           const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                                           const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                           double rel, int* evaluations) {
  const int n = static_cast<int>(x.size());
  std::vector<Eigen::VectorXd> points;
  std::vector<double> steps;
  for (int i = 0; i < n; ++i) {
    const double range = hi[i] - lo[i];
    double h = rel * std::max(std::abs(x[i]), 1e-3 * range);
    if (h == 0.0) h = rel;
    if (x[i] + h > hi[i]) h = -h;  // backward at the upper bound
    Eigen::VectorXd p = x;
    p[i] += h;
    points.push_back(p);
    steps.push_back(h);
  }
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> rs, residuals(points));
  *evaluations += n;
  Jacobian jac;
  jac.j.resize(r.size(), n);
  for (int i = 0; i < n; ++i) {
    if (!rs[i].has_value() || rs[i]->size() != r.size()) {
      jac.j.col(i).setZero();
      jac.ok = false;
      continue;
    }
    jac.j.col(i) = (*rs[i] - r) / steps[i];
  }
  return jac;
}

void Uncertainty(const std::vector<std::string>& names, const Eigen::VectorXd& lo,
                 const Eigen::VectorXd& hi, LmResult* out) {
  const int n = static_cast<int>(out->x.size());
  const int m = static_cast<int>(out->residual.size());
  const Eigen::MatrixXd a = out->jacobian.transpose() * out->jacobian;
  // Condition of J^T J with unit columns: scale-free measure of identifiability.
  Eigen::VectorXd d = a.diagonal().cwiseSqrt();
  Eigen::MatrixXd scaled = a;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      scaled(i, k) = d[i] > 0 && d[k] > 0 ? a(i, k) / (d[i] * d[k]) : (i == k ? 0.0 : 0.0);
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
  const Eigen::VectorXd sv = svd.singularValues();
  out->condition = sv[n - 1] > 0 ? sv[0] / sv[n - 1] : std::numeric_limits<double>::infinity();
  const double sigma2 = m > n ? out->cost / (m - n) : 0.0;
  // Invert in unit-column scaling: the pseudo-inverse's rank cut-off is then relative to the
  // parameters' own sensitivities, not to whichever parameter has the largest units.
  const Eigen::MatrixXd scaled_inverse = scaled.completeOrthogonalDecomposition().pseudoInverse();
  out->covariance = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      if (d[i] > 0 && d[k] > 0) out->covariance(i, k) = sigma2 * scaled_inverse(i, k) / (d[i] * d[k]);
    }
  }
  out->std_error = out->covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  out->correlation = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      const double s = out->std_error[i] * out->std_error[k];
      if (i != k) out->correlation(i, k) = s > 0 ? out->covariance(i, k) / s : 0.0;
    }
  }
  if (!(out->condition < 1e10)) {
    out->warnings.push_back(absl::StrFormat(
        "J^T J is near-singular (condition %.3g): some parameter combination is not identifiable",
        out->condition));
  }
  for (int i = 0; i < n; ++i) {
    if (d[i] == 0.0) {
      out->warnings.push_back(absl::StrFormat("%s has no effect on the residual", names[i]));
    }
    for (int k = i + 1; k < n; ++k) {
      if (std::abs(out->correlation(i, k)) > 0.95) {
        out->warnings.push_back(absl::StrFormat("%s and %s are correlated (%.3f)", names[i],
                                                names[k], out->correlation(i, k)));
      }
    }
    const double tol = 1e-6 * (hi[i] - lo[i]);
    if (out->x[i] <= lo[i] + tol || out->x[i] >= hi[i] - tol) {
      out->warnings.push_back(absl::StrFormat("%s = %.6g is at a bound [%.6g, %.6g]", names[i],
                                              out->x[i], lo[i], hi[i]));
    }
  }
}

}  // namespace

absl::StatusOr<LmResult> LevenbergMarquardt(const BatchResiduals& residuals,
                                            const Eigen::VectorXd& x0,
                                            const Eigen::VectorXd& lower,
                                            const Eigen::VectorXd& upper,
                                            const std::vector<std::string>& names,
                                            const LmOptions& options) {
  LmResult out;
  out.x = Clamp(x0, lower, upper);
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> r0, residuals({out.x}));
  out.evaluations = 1;
  if (!r0[0].has_value()) {
    return absl::FailedPreconditionError("the starting point of the refinement failed to evaluate");
  }
  out.residual = *r0[0];
  out.cost = out.residual.squaredNorm();
  double lambda = options.initial_lambda;
  const int n = static_cast<int>(out.x.size());
  out.stop_reason = "iteration limit";
  for (out.iterations = 0; out.iterations < options.max_iterations;) {
    SPRUNG_ASSIGN_OR_RETURN(Jacobian jac, FiniteDifferences(residuals, out.x, out.residual, lower,
                                                            upper, options.fd_step,
                                                            &out.evaluations));
    out.jacobian = jac.j;
    ++out.iterations;
    const Eigen::MatrixXd a = jac.j.transpose() * jac.j;
    const Eigen::VectorXd g = jac.j.transpose() * out.residual;
    Eigen::VectorXd diag = a.diagonal();
    const double floor = 1e-12 * std::max(diag.maxCoeff(), 1e-300);
    diag = diag.cwiseMax(floor);
    // Three dampings per iteration, evaluated together: the middle one is the classic
    // lambda, the others a decade either side.
    bool improved = false;
    for (int attempt = 0; attempt < 6 && !improved; ++attempt) {
      std::vector<Eigen::VectorXd> trials;
      const double lambdas[3] = {lambda / 10, lambda, lambda * 10};
      // Solved in unit-diagonal scaling (s = sqrt(diag)) so that parameters of very different
      // magnitude do not ruin the factorisation.
      const Eigen::VectorXd s = diag.cwiseSqrt();
      Eigen::MatrixXd as = s.cwiseInverse().asDiagonal() * a * s.cwiseInverse().asDiagonal();
      const Eigen::VectorXd gs = s.cwiseInverse().asDiagonal() * g;
      for (double l : lambdas) {
        Eigen::MatrixXd m = as;
        m.diagonal().array() += l;
        const Eigen::VectorXd dx = s.cwiseInverse().asDiagonal() * m.ldlt().solve(-gs).eval();
        trials.push_back(Clamp(out.x + dx, lower, upper));
      }
      SPRUNG_ASSIGN_OR_RETURN(std::vector<std::optional<Eigen::VectorXd>> rs, residuals(trials));
      out.evaluations += 3;
      int best = -1;
      double best_cost = out.cost;
      for (int t = 0; t < 3; ++t) {
        if (!rs[t].has_value()) continue;
        const double c = rs[t]->squaredNorm();
        if (c < best_cost) {
          best_cost = c;
          best = t;
        }
      }
      if (best < 0) {
        lambda *= 100;
        continue;
      }
      improved = true;
      const double decrease = (out.cost - best_cost) / std::max(out.cost, 1e-300);
      const double step = (trials[best] - out.x).norm() / std::max(out.x.norm(), 1e-300);
      out.x = trials[best];
      out.residual = *rs[best];
      out.cost = best_cost;
      lambda = std::max(lambdas[best], 1e-12);
      if (decrease < options.cost_tolerance || step < options.step_tolerance) {
        out.converged = true;
        out.stop_reason = "converged";
      }
    }
    if (!improved) {
      out.converged = true;
      out.stop_reason = "no further decrease";
      break;
    }
    if (out.converged) break;
  }
  if (!options.uncertainty) return out;
  // The uncertainty needs the Jacobian at the final point.
  SPRUNG_ASSIGN_OR_RETURN(Jacobian jac, FiniteDifferences(residuals, out.x, out.residual, lower,
                                                          upper, options.fd_step, &out.evaluations));
  out.jacobian = jac.j;
  Uncertainty(names, lower, upper, &out);
  (void)n;
  return out;
}

}  // namespace sprung::coordinator::identification
