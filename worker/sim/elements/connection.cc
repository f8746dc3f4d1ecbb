#include "worker/sim/elements/connection.h"

#include <algorithm>
#include <utility>

namespace sprung::sim {

void Connection::Add(std::unique_ptr<ForceElement> element, std::string name) {
  offsets_.push_back(state_size_);
  if (element->StateSize() > 0) stateful_.push_back(static_cast<int>(elements_.size()));
  state_size_ += element->StateSize();
  elements_.push_back(std::move(element));
  names_.push_back(std::move(name));
}

int Connection::ElementIndex(std::string_view name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (!name.empty() && names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void Connection::InitialState(double* state) const {
  for (int i : stateful_) elements_[i]->InitialState(state + offsets_[i]);
}

double Connection::Force(double x, double v, const double* state) const {
  double force = 0.0;
  for (size_t i = 0; i < elements_.size(); ++i) {
    // Memoryless elements get nullptr so that a null slice is never offset.
    const double* s = elements_[i]->StateSize() > 0 ? state + offsets_[i] : nullptr;
    force += elements_[i]->Force(x, v, s);
  }
  return force;
}

void Connection::StateDerivative(double x, double v, const double* state, double* dstate) const {
  for (int i : stateful_) {
    elements_[i]->StateDerivative(x, v, state + offsets_[i], dstate + offsets_[i]);
  }
}

void Connection::AfterStep(double x, double v, double* state) const {
  for (int i : stateful_) elements_[i]->AfterStep(x, v, state + offsets_[i]);
}

Linearisation Connection::Linearise() const {
  Linearisation sum;
  for (const auto& e : elements_) {
    Linearisation l = e->Linearise();
    sum.stiffness += l.stiffness;
    sum.damping += l.damping;
  }
  return sum;
}

double Connection::InternalRate() const {
  double rate = 0.0;
  for (const auto& e : elements_) rate = std::max(rate, e->InternalRate());
  return rate;
}

}  // namespace sprung::sim
