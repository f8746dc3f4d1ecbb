// A force element: one physical effect (spring, damper, friction, hysteresis, ...) acting in a
// connection of a model. The connection imposes a deflection x (m, extension positive) and its
// rate v (m/s); the element returns the force F (N, tension positive, i.e. the force that pulls
// the connection's two ends together: a linear spring gives F = k x).
//
// Elements with memory (Maxwell, Berg friction, Bouc-Wen, ...) declare StateSize() > 0 internal
// states that the solver integrates with the model (StateDerivative) and may correct after each
// step (AfterStep, e.g. to reset a reference point at a reversal of motion). The solver owns the
// state storage and passes a pointer to this element's slice; an element never keeps a pointer.
//
// An element is created per candidate with its parameter values bound, is immutable afterwards
// and is safe for concurrent use from several threads (all mutable data lives in the state).
//
// Adding an element type: subclass ForceElement, then register it in element_registry.cc with
// its TypeInfo (one ParameterInfo per role); models and the catalogue pick it up from there.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_ELEMENT_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_ELEMENT_H_

#include <optional>
#include <vector>

namespace sprung::sim {

// A memoryless force that is affine between breakpoints of the deflection or of the rate: in
// piece i, F = stiffness x + damping v + offset, for breaks[i - 1] <= s <= breaks[i] (s = x or
// v by axis; the first and last pieces are unbounded), continuous across each break (the solver
// switches pieces within about 1e-12 of a break). A model made only of such elements is
// linear between the instants where some s crosses a break, and is stepped exactly with those
// instants located (worker/sim/solver/piecewise_step.h).
struct AffinePiece {
  double stiffness = 0.0;  // N/m
  double damping = 0.0;    // N s/m
  double offset = 0.0;     // N
};
struct PiecewiseAffine {
  enum class Axis { kDeflection, kRate };
  Axis axis = Axis::kDeflection;
  std::vector<double> breaks;       // strictly ascending (m or m/s)
  std::vector<AffinePiece> pieces;  // breaks.size() + 1
};

// Tangent stiffness dF/dx (N/m) and damping dF/dv (N s/m) about zero deflection and rate, for
// modal analysis and for choosing the solver step.
struct Linearisation {
  double stiffness = 0.0;
  double damping = 0.0;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;

  // Number of internal states (0 for memoryless elements).
  virtual int StateSize() const { return 0; }

  // Writes the internal state at static equilibrium (zero deflection, zero rate).
  // REQUIRES: `state` has StateSize() entries.
  virtual void InitialState(double* state) const {}

  // The force for deflection x, rate v and internal state `state` (nullptr if StateSize() == 0).
  virtual double Force(double x, double v, const double* state) const = 0;

  // Writes d(state)/dt. Only called when StateSize() > 0.
  virtual void StateDerivative(double x, double v, const double* state, double* dstate) const {}

  // Called once after every completed solver step with the step's final x, v; may edit the
  // state (e.g. reset a friction reference at a reversal of motion). Default: nothing.
  virtual void AfterStep(double x, double v, double* state) const {}

  virtual Linearisation Linearise() const = 0;

  // True when Force(x, v, state) is exactly Linearise().stiffness x + Linearise().damping v for
  // every x and v and StateSize() == 0, whatever the parameter values: a property of the type,
  // so that every candidate of a plan runs under the same method and a fit never sees the
  // objective jump where one parameter crosses zero. A model made only of such elements is
  // stepped exactly (worker/sim/solver/linear_step.h). Default: false.
  virtual bool IsLinear() const { return false; }

  // The pieces when Force is piecewise affine in x or v for these parameter values (a stop of
  // exponent 1, a dead band, a damper knee), else nullopt. Elements with states never are.
  // Default: one piece from Linearise() for a linear element, else nullopt.
  virtual std::optional<PiecewiseAffine> Pieces() const {
    if (!IsLinear()) return std::nullopt;
    const Linearisation l = Linearise();
    return PiecewiseAffine{PiecewiseAffine::Axis::kDeflection, {}, {{l.stiffness, l.damping}}};
  }

  // The fastest rate (1/s) of the element's own internal dynamics, e.g. k/c of a Maxwell
  // element; the solver keeps its step well below 1/rate. 0 for memoryless elements.
  virtual double InternalRate() const { return 0.0; }
  // The element's own quantities beyond its force that outputs may read (a series mount's
  // deflection), numbered as its ElementType::quantities lists them. Default: none.
  // REQUIRES: 0 <= index < the type's quantities.size(); `state` as for Force.
  virtual double Quantity(int index, double x, double v, const double* state) const {
    return 0.0;
  }
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_ELEMENT_H_
