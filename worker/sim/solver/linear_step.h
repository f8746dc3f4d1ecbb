// Exact steps for linear models. When every element of every connection is linear and
// memoryless (ForceElement::IsLinear), the model is the linear system
//
//     z' = A z + Bu u + Bd u',   z = [q; q'],   A = [0 I; -M^-1 K, -M^-1 C],
//     Bu = [0; -M^-1 Ku],  Bd = [0; -M^-1 Cu],  Ku = sum_c a_c b_c^T k_c, Cu likewise,
//
// and a step of h is exact for any input that is a cubic polynomial over the step. Between the
// step's ends the input is held as the cubic Hermite polynomial through u and u' at both ends
// (so piecewise-cubic roads and ramps are followed exactly, and smooth inputs with an
// O(h^4) error), and the step is
//
//     z(t + h) = Phi z(t) + G [u(t); u'(t); u(t + h); u'(t + h)],
//
// with Phi = exp(A h) and G from the exponential of the system augmented with the input's
// derivatives (Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC
// 23(3), 1978). Phi and G are computed once per run; a step is one dense matrix-vector product.
#ifndef SPRUNG_WORKER_SIM_SOLVER_LINEAR_STEP_H_
#define SPRUNG_WORKER_SIM_SOLVER_LINEAR_STEP_H_

#include <vector>

#include "Eigen/Core"
#include "worker/sim/models/dynamic_model.h"

namespace sprung::sim {

// True when every connection's force is k x + c v exactly and no element has a state.
bool IsLinearModel(const DynamicModel& model);

// A linear system in the model's coordinates, M q'' = -K q - C q' - Ku u - Cu u' + Q0: the
// model's linearisation, or one regime of a piecewise-linear model (piecewise_step.h).
struct LinearSystem {
  Eigen::MatrixXd stiffness, damping;              // K, C (n x n)
  Eigen::MatrixXd input_stiffness, input_damping;  // Ku, Cu (n x ni)
  Eigen::VectorXd constant_force;                  // Q0 (n); empty: none
};
// K and C of the model's linearisation (DynamicModel::Stiffness, Damping), Ku and Cu likewise.
LinearSystem LinearisedSystem(const DynamicModel& model);

class LinearStepper {
 public:
  // REQUIRES: IsLinearModel(model), h > 0.
  LinearStepper(const DynamicModel& model, double h);
  // The system's exact step of h under inverse mass `inverse_mass`; a constant force is one
  // more column of the step, multiplied by 1. REQUIRES: h > 0.
  LinearStepper(const Eigen::MatrixXd& inverse_mass, const LinearSystem& system, double h);

  // Advances z = [q; q'] (2n values) by h; u0, ud0 / u1, ud1 are the inputs and their rates at
  // the start / end of the step (num_inputs() values each). Does not allocate.
  void Step(const double* u0, const double* ud0, const double* u1, const double* ud1, double* z);

  // Multiply-adds per step, and of the constructor's matrix exponential (Pade 13 with scaling
  // and squaring: about 20 m^3 for the augmented size m), for choosing between this and RK4.
  static double CostPerStep(const DynamicModel& model);
  static double SetUpCost(const DynamicModel& model);

 private:
  const int size_;    // 2n
  const int inputs_;  // ni
  const int cols_;    // 2n + 4 ni, + 1 with a constant force
  // [Phi G] column-major, multiplied by w = [z; u0; ud0; u1; ud1; 1] in plain loops: at these
  // sizes they run several times faster than a general dynamic-size product.
  std::vector<double> step_;
  std::vector<double> w_;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_LINEAR_STEP_H_
