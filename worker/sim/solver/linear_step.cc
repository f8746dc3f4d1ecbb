#include "worker/sim/solver/linear_step.h"

#include <cmath>

#include "Eigen/Core"
#include "unsupported/Eigen/MatrixFunctions"

namespace sprung::sim {

bool IsLinearModel(const DynamicModel& model) {
  if (model.num_element_states() > 0) return false;
  for (const ModelConnection& c : model.connections()) {
    for (int e = 0; e < c.forces.num_elements(); ++e) {
      if (!c.forces.element(e).IsLinear()) return false;
    }
  }
  return true;
}

namespace {

// exp(a) after a diagonal similarity D^-1 a D that balances the norms of each row and column
// (Parlett and Reinsch, "Balancing a matrix for calculation of eigenvalues and eigenvectors",
// Numer. Math. 13, 1969; powers of 2, so the scaling itself is exact). A stiff connection makes
// [0 I; -M^-1 K, ...] badly unbalanced (k / m = 8e7 / s^2 beside 1): scaling and squaring then
// leaves errors of eps ||exp(a)|| in every entry, 1e-8 relative in the small ones, which a stiff
// stop's contacts accumulate.
Eigen::MatrixXd BalancedExp(Eigen::MatrixXd a) {
  const int m = static_cast<int>(a.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Ones(m);
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < m; ++i) {
      const double c = a.col(i).lpNorm<1>() - std::abs(a(i, i));
      const double r = a.row(i).lpNorm<1>() - std::abs(a(i, i));
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      double cs = c, rs = r;
      while (cs < rs / 2.0) {
        cs *= 2.0;
        rs /= 2.0;
        f *= 2.0;
      }
      while (cs >= rs * 2.0) {
        cs /= 2.0;
        rs *= 2.0;
        f /= 2.0;
      }
      if (cs + rs >= 0.95 * (c + r)) continue;
      changed = true;
      d[i] *= f;
      a.row(i) /= f;
      a.col(i) *= f;
    }
  }
  Eigen::MatrixXd e = a.exp();
  for (int i = 0; i < m; ++i) {
    e.row(i) *= d[i];
    e.col(i) /= d[i];
  }
  return e;
}

}  // namespace

LinearSystem LinearisedSystem(const DynamicModel& model) {
  const int n = model.num_dofs();
  const int ni = model.num_inputs();
  // Input coupling: the forces a unit input displacement / rate puts on the DOFs.
  LinearSystem system{model.Stiffness(), model.Damping(), Eigen::MatrixXd::Zero(n, ni),
                      Eigen::MatrixXd::Zero(n, ni), {}};
  for (const ModelConnection& c : model.connections()) {
    const Linearisation l = c.forces.Linearise();
    const Eigen::Map<const Eigen::VectorXd> a(c.dof.data(), n);
    const Eigen::Map<const Eigen::VectorXd> b(c.input.data(), ni);
    system.input_stiffness.noalias() += l.stiffness * a * b.transpose();
    system.input_damping.noalias() += l.damping * a * b.transpose();
  }
  return system;
}

LinearStepper::LinearStepper(const DynamicModel& model, double h)
    : LinearStepper(model.inverse_mass(), LinearisedSystem(model), h) {}

LinearStepper::LinearStepper(const Eigen::MatrixXd& minv, const LinearSystem& system, double h)
    : size_(2 * static_cast<int>(minv.rows())),
      inputs_(static_cast<int>(system.input_stiffness.cols())),
      cols_(size_ + 4 * inputs_ + (system.constant_force.size() > 0 ? 1 : 0)),
      step_(static_cast<size_t>(size_) * cols_),
      w_(cols_, 1.0) {
  const int n = size_ / 2;
  const int ni = inputs_;
  // The augmented system [z; s; 1] with s = [u; u'; u''; u'''] and s' = shift(s): its
  // exponential carries the exact response to a cubic input in its top-right block (and to the
  // constant force in its last column).
  const int m = cols_;
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(m, m);
  aug.block(0, n, n, n).setIdentity();
  aug.block(n, 0, n, n) = -minv * system.stiffness;
  aug.block(n, n, n, n) = -minv * system.damping;
  aug.block(n, size_, n, ni) = -minv * system.input_stiffness;
  aug.block(n, size_ + ni, n, ni) = -minv * system.input_damping;
  for (int k = 0; k < 3; ++k) {
    aug.block(size_ + k * ni, size_ + (k + 1) * ni, ni, ni).setIdentity();
  }
  if (m > size_ + 4 * ni) aug.block(n, m - 1, n, 1) = minv * system.constant_force;
  const Eigen::MatrixXd e = BalancedExp(aug * h);

  // s(0) of the cubic Hermite polynomial through (u0, u0') at 0 and (u1, u1') at h.
  Eigen::MatrixXd hermite = Eigen::MatrixXd::Zero(4 * ni, 4 * ni);
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(ni, ni);
  const double h2 = h * h, h3 = h2 * h;
  auto set = [&](int row, int col, double v) { hermite.block(row * ni, col * ni, ni, ni) = v * id; };
  set(0, 0, 1.0);
  set(1, 1, 1.0);
  set(2, 0, -6.0 / h2);  // u'' = 6 (u1 - u0) / h^2 - (4 u0' + 2 u1') / h
  set(2, 1, -4.0 / h);
  set(2, 2, 6.0 / h2);
  set(2, 3, -2.0 / h);
  set(3, 0, 12.0 / h3);  // u''' = -12 (u1 - u0) / h^3 + 6 (u0' + u1') / h^2
  set(3, 1, 6.0 / h2);
  set(3, 2, -12.0 / h3);
  set(3, 3, 6.0 / h2);
  Eigen::Map<Eigen::MatrixXd> step(step_.data(), size_, cols_);
  step.leftCols(size_) = e.topLeftCorner(size_, size_);
  if (ni > 0) step.middleCols(size_, 4 * ni) = e.block(0, size_, size_, 4 * ni) * hermite;
  if (m > size_ + 4 * ni) step.rightCols(1) = e.topRightCorner(size_, 1);
}

namespace {

// z = [Phi G] w column by column, so that the rows accumulate independently, in SIMD lanes
// (Eigen's fixed-size arrays, whatever the optimisation level); with the size known at compile
// time the sums stay in registers.
template <int Size>
void MultiplyFixed(const double* matrix, int cols, const double* w, double* z) {
  using Column = Eigen::Array<double, Size, 1>;
  // Four partial sums, columns k mod 4, so that four chains of additions run at once instead
  // of one (the additions' latency, not their number, bounds a step this small).
  Column s0 = Column::Zero(), s1 = Column::Zero(), s2 = Column::Zero(), s3 = Column::Zero();
  int k = 0;
  for (; k + 4 <= cols; k += 4, matrix += 4 * Size) {
    s0 += Eigen::Map<const Column>(matrix) * w[k];
    s1 += Eigen::Map<const Column>(matrix + Size) * w[k + 1];
    s2 += Eigen::Map<const Column>(matrix + 2 * Size) * w[k + 2];
    s3 += Eigen::Map<const Column>(matrix + 3 * Size) * w[k + 3];
  }
  for (; k < cols; ++k, matrix += Size) s0 += Eigen::Map<const Column>(matrix) * w[k];
  Eigen::Map<Column> out(z);
  out = (s0 + s1) + (s2 + s3);
}

void Multiply(const double* matrix, int size, int cols, const double* w, double* z) {
  switch (size) {
    case 2: return MultiplyFixed<2>(matrix, cols, w, z);
    case 4: return MultiplyFixed<4>(matrix, cols, w, z);
    case 6: return MultiplyFixed<6>(matrix, cols, w, z);
    case 8: return MultiplyFixed<8>(matrix, cols, w, z);
    case 10: return MultiplyFixed<10>(matrix, cols, w, z);
    case 12: return MultiplyFixed<12>(matrix, cols, w, z);
    case 14: return MultiplyFixed<14>(matrix, cols, w, z);
    case 16: return MultiplyFixed<16>(matrix, cols, w, z);
    default: break;
  }
  // The same sums in the same order for any size.
  for (int i = 0; i < size; ++i) z[i] = 0.0;
  for (int k = 0; k < cols; ++k, matrix += size) {
    const double wk = w[k];
    for (int i = 0; i < size; ++i) z[i] += matrix[i] * wk;
  }
}

}  // namespace

void LinearStepper::Step(const double* u0, const double* ud0, const double* u1,
                         const double* ud1, double* z) {
  // Plain loops: at these sizes library copies and fills cost more than the arithmetic.
  double* w = w_.data();
  for (int i = 0; i < size_; ++i) w[i] = z[i];
  double* input = w + size_;
  for (int j = 0; j < inputs_; ++j) {
    input[j] = u0[j];
    input[inputs_ + j] = ud0[j];
    input[2 * inputs_ + j] = u1[j];
    input[3 * inputs_ + j] = ud1[j];
  }
  Multiply(step_.data(), size_, cols_, w, z);
}

double LinearStepper::CostPerStep(const DynamicModel& model) {
  const double size = 2.0 * model.num_dofs();
  return size * (size + 4.0 * model.num_inputs());
}

double LinearStepper::SetUpCost(const DynamicModel& model) {
  const double m = 2.0 * model.num_dofs() + 4.0 * model.num_inputs();
  return 20.0 * m * m * m;
}

}  // namespace sprung::sim
