// A connection of a model: the force elements acting between two points (or a point and an
// input), all seeing the same deflection and rate; their forces add. Owns its elements and lays
// out their internal states contiguously in the slice the solver passes. Immutable after
// building; thread-safe for concurrent const use.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_CONNECTION_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_CONNECTION_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "worker/sim/elements/element.h"

namespace sprung::sim {

class Connection {
 public:
  explicit Connection(std::string name) : name_(std::move(name)) {}
  Connection(Connection&&) = default;
  Connection& operator=(Connection&&) = default;

  // `name` (unique in the model; may be empty) lets outputs find the element (ElementIndex).
  void Add(std::unique_ptr<ForceElement> element, std::string name = "");

  const std::string& name() const { return name_; }
  int num_elements() const { return static_cast<int>(elements_.size()); }
  // Total internal states of all elements.
  int StateSize() const { return state_size_; }
  // Element i (in the order added) and the offset of its states in this connection's slice,
  // for models that read one element's state. REQUIRES: 0 <= i < num_elements().
  const ForceElement& element(int i) const { return *elements_[i]; }
  int element_state_offset(int i) const { return offsets_[i]; }
  // The index of the element added under `name`, or -1.
  int ElementIndex(std::string_view name) const;

  // The methods below take this connection's state slice (StateSize() entries; may be nullptr
  // when StateSize() == 0) and dispatch each element its own part.
  void InitialState(double* state) const;
  double Force(double x, double v, const double* state) const;
  void StateDerivative(double x, double v, const double* state, double* dstate) const;
  void AfterStep(double x, double v, double* state) const;
  // Sum of the elements' linearisations (parallel elements add).
  Linearisation Linearise() const;
  // Fastest internal rate of any element (1/s).
  double InternalRate() const;

 private:
  std::string name_;
  std::vector<std::unique_ptr<ForceElement>> elements_;
  std::vector<std::string> names_;
  std::vector<int> offsets_;   // state offset of each element
  std::vector<int> stateful_;  // indices of elements with StateSize() > 0
  int state_size_ = 0;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_CONNECTION_H_
