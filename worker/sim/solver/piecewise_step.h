// Exact steps with located switches, for piecewise-linear models: every element memoryless and
// affine between breakpoints of its deflection or rate (ForceElement::Pieces: stops of
// exponent 1, dead bands, damper knees, and every linear element). Between the instants where
// some switching variable s (a connection's deflection or rate) crosses a break, the model is
// the linear system of its current pieces (a regime), stepped exactly as in linear_step.h, with
// each regime's constant forces as one more column.
//
// A step of h under the cubic hold of the input:
//  - in a regime whose fastest mode |lambda| h <= 1/2, one exact step; a stiffer regime (a stop
//    of 3e9 N/m in contact) takes m exact sub-steps of h / m with |lambda| h / m <= 1/2, the
//    input's cubic restricted to each (which its Hermite form reproduces exactly);
//  - after each (sub-)step, every switching variable is checked at the end, and between the
//    ends through the cubic Hermite polynomial of s and s' (a graze that enters and leaves a
//    piece within one step is found there and confirmed exactly);
//  - a crossing is located to 1e-14 of the step by a safeguarded Newton iteration on the
//    regime's Taylor series about the sub-step's start (at most 20 terms, as many as leave
//    (|lambda| tau)^K / K! < 1e-18), the state is carried to that instant and the piece
//    changes; a Taylor piece takes the new regime to its next sub-step boundary, and exact
//    sub-steps go on from there, all checked the same way.
// A piece's ends are widened by 1e-13 + 1e-12 |break| (hysteresis), so that a motion touching a
// break tangentially does not switch on rounding noise without end.
// So the only error is the input's cubic hold, as for linear models, whatever the stiffness of
// a piece: the stiff-stop case of docs/performance.md needs no implicit method.
//
// Regimes are built when first entered (an expm of the augmented system each) and kept for the
// run. Deterministic: the same model, inputs and step give bit-identical states. Not
// thread-safe (one instance per run).
#ifndef SPRUNG_WORKER_SIM_SOLVER_PIECEWISE_STEP_H_
#define SPRUNG_WORKER_SIM_SOLVER_PIECEWISE_STEP_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "worker/sim/elements/element.h"
#include "worker/sim/models/dynamic_model.h"
#include "worker/sim/solver/linear_step.h"

namespace sprung::sim {

// True when every element has Pieces(), none has states, and some element has a break (a model
// without breaks is linear: IsLinearModel).
bool IsPiecewiseLinearModel(const DynamicModel& model);

class PiecewiseStepper {
 public:
  // REQUIRES: IsPiecewiseLinearModel(model), h > 0.
  PiecewiseStepper(const DynamicModel& model, double h);
  ~PiecewiseStepper();

  // Advances z = [q; q'] by h, with the inputs (u, u') held as a cubic between (u0, ud0) and
  // (u1, ud1) as LinearStepper::Step does. Returns false, with the reason in *why, when the
  // step needs more than kMaxSwitchesPerStep switches (a variable that sticks to a break).
  bool Step(const double* u0, const double* ud0, const double* u1, const double* ud1, double* z,
            std::string* why);

  std::int64_t switches() const { return switches_; }

  static constexpr int kMaxSwitchesPerStep = 1000;

 private:
  struct Switch;
  struct Regime;
  struct Hold;
  // A located crossing: switch `which` leaves its piece upwards (+1) or downwards (-1) at
  // local time `time`.
  struct Crossing {
    int which = 0;
    int direction = 0;
    double time = 0.0;
  };

  // The regime of the current pieces, built on first use.
  Regime& Current();
  // Each switch's piece at the run's first state.
  void ChoosePieces(const Eigen::VectorXd& z);
  // s and s' of switch i at state z and local time tau, in regime r.
  void Value(int i, const Regime& r, const Eigen::VectorXd& z, double tau, double* s,
             double* sd) const;
  // The Taylor coefficients of the motion in r from za at local time ta (into r.taylor), with
  // as many terms as dt <= span needs, and the state dt later.
  void Expand(Regime& r, const Eigen::VectorXd& za, double ta, double span) const;
  void Evaluate(const Regime& r, double dt, Eigen::VectorXd* out) const;
  // The earliest crossing of the motion in r from za at ta to zb at tb; `expanded`: r.taylor
  // already holds the expansion about (za, ta).
  bool FindCrossing(Regime& r, const Eigen::VectorXd& za, double ta, const Eigen::VectorXd& zb,
                    double tb, bool expanded, Crossing* found);
  // The instant in (ta, hi] where switch i passes its break (Newton on the expansion, safeguarded by the bracket).
  double Locate(const Regime& r, int i, int direction, double ta, double hi);
  // Moves the switch to its next piece; false, with *why, once the step's budget is spent.
  bool Switched(const Crossing& c, int* budget, std::string* why);

  const DynamicModel& model_;
  const double h_;
  const int n_, ni_;
  std::vector<Switch> switches_list_;
  std::vector<int> pieces_;  // each switch's current piece
  bool chosen_ = false;
  std::map<std::vector<int>, std::unique_ptr<Regime>> regimes_;
  std::int64_t switches_ = 0;
  std::unique_ptr<Hold> hold_;
  std::vector<double> sub_u_;     // a sub-step's end inputs
  Eigen::VectorXd za_, zb_, zc_;  // scratch states
  // (s, s') of every switch at the checked interval's start and end; the start's are known
  // when the previous interval of the same regime ended there.
  std::vector<double> start_values_, end_values_;
  bool start_known_ = false;
  std::vector<double> last_u_;  // the last step's end inputs (u1, ud1)
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_PIECEWISE_STEP_H_
