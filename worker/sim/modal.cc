#include "worker/sim/modal.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "Eigen/Eigenvalues"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::sim {
namespace {

// Modal assurance criterion between a real undamped shape and a complex damped one: 1 when
// they are parallel, 0 when orthogonal.
double Mac(const Eigen::VectorXd& phi, const Eigen::VectorXcd& psi) {
  const std::complex<double> dot = phi.cast<std::complex<double>>().dot(psi);
  const double denominator = phi.squaredNorm() * psi.squaredNorm();
  return denominator > 0.0 ? std::norm(dot) / denominator : 0.0;
}

}  // namespace

absl::StatusOr<ModalResult> ModalAnalysis(const ModelSpec& spec,
                                          const std::map<std::string, double>& overrides) {
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<CompiledModel> compiled, CompiledModel::Compile(spec));
  if (!compiled->dynamic()) {
    return absl::InvalidArgumentError(absl::StrCat("model.topology: ", compiled->name(),
                                                   " is a static model; modal analysis needs a "
                                                   "dynamic one"));
  }
  SPRUNG_ASSIGN_OR_RETURN(std::vector<double> values, compiled->Resolve(overrides));
  std::unique_ptr<DynamicModel> model = compiled->Instantiate(values);
  const int n = model->num_dofs();
  const Eigen::MatrixXd& m = model->mass();
  const Eigen::MatrixXd k = model->Stiffness();
  const Eigen::MatrixXd c = model->Damping();

  // Undamped: K phi = lambda M phi with M symmetric positive definite, so the symmetric
  // generalised solver applies and returns eigenvalues in ascending order.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> undamped(k, m);
  if (undamped.info() != Eigen::Success) {
    return absl::InternalError("undamped eigenproblem did not converge");
  }
  // Damped: the first-order form z' = A z, z = (q, q').
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -model->inverse_mass() * k;
  a.bottomRightCorner(n, n) = -model->inverse_mass() * c;
  Eigen::EigenSolver<Eigen::MatrixXd> damped(a, true);
  if (damped.info() != Eigen::Success) {
    return absl::InternalError("damped eigenproblem did not converge");
  }

  // EigenSolver::eigenvectors() builds and normalises the whole matrix on every call: once
  // here, not per pair in the loop below (that was O(n^4), 11 s for a 200-DOF chain).
  const Eigen::MatrixXcd damped_vectors = damped.eigenvectors();
  ModalResult result;
  result.dofs = model->dofs();
  std::vector<bool> used(2 * n, false);
  for (int i = 0; i < n; ++i) {
    Mode mode;
    // A negative eigenvalue is a statically unstable mode; it has no frequency.
    const double lambda = undamped.eigenvalues()(i);
    mode.undamped_rad_s = lambda > 0.0 ? std::sqrt(lambda) : 0.0;
    mode.undamped_hz = mode.undamped_rad_s / (2.0 * std::numbers::pi);
    Eigen::VectorXd phi = undamped.eigenvectors().col(i);
    Eigen::Index largest = 0;
    phi.cwiseAbs().maxCoeff(&largest);
    if (phi(largest) != 0.0) phi /= phi(largest);
    mode.shape.assign(phi.data(), phi.data() + n);

    // Pair the mode with the damped eigenvalue whose shape resembles it most; complex pairs
    // are represented by their member with positive imaginary part.
    int best = -1;
    double best_mac = -1.0;
    for (int j = 0; j < 2 * n; ++j) {
      if (used[j] || damped.eigenvalues()(j).imag() < 0.0) continue;
      const double mac = Mac(phi, damped_vectors.col(j).head(n));
      if (mac > best_mac) {
        best_mac = mac;
        best = j;
      }
    }
    if (best >= 0) {
      used[best] = true;
      const std::complex<double> s = damped.eigenvalues()(best);
      mode.damped_hz = std::abs(s.imag()) / (2.0 * std::numbers::pi);
      mode.damping_ratio = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
    }
    result.modes.push_back(std::move(mode));
  }
  std::stable_sort(result.modes.begin(), result.modes.end(), [](const Mode& x, const Mode& y) {
    return x.undamped_rad_s < y.undamped_rad_s;
  });
  return result;
}

}  // namespace sprung::sim
