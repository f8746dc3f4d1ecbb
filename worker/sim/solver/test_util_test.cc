// Holds the definitions of test_util.h; a *_test.cc so that it only links into the test binary.
#include "worker/sim/solver/test_util.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "common/status_macros.h"
#include "gtest/gtest.h"
#include "worker/sim/models/topology.h"

namespace sprung::sim::testing {

std::unique_ptr<DynamicModel> BuildModel(const ModelSpec& spec,
                                         const std::map<std::string, double>& overrides) {
  absl::StatusOr<std::unique_ptr<CompiledModel>> compiled = CompiledModel::Compile(spec);
  SPRUNG_CHECK(compiled.ok());
  absl::StatusOr<std::vector<double>> values = (*compiled)->Resolve(overrides);
  SPRUNG_CHECK(values.ok());
  return (*compiled)->Instantiate(*values);
}

namespace {
std::complex<double> QuarterCarBodyTransfer(double omega) {
  constexpr double kMs = 395.0, kMu = 38.0, kKs = 29300.0, kCs = 3000.0, kKt = 290000.0,
                   kCt = 3100.0;
  const std::complex<double> j(0.0, 1.0);
  const std::complex<double> susp = kKs + j * omega * kCs, tyre = kKt + j * omega * kCt;
  const std::complex<double> a11 = -kMs * omega * omega + susp, a12 = -susp;
  const std::complex<double> a22 = -kMu * omega * omega + susp + tyre;
  return -a12 * tyre / (a11 * a22 - a12 * a12);
}
}  // namespace

double QuarterCarSteadyBody(double amplitude, double omega, double t) {
  const std::complex<double> j(0.0, 1.0);
  return amplitude * std::imag(QuarterCarBodyTransfer(omega) * std::exp(j * omega * t));
}

double QuarterCarSteadyBodyAmplitude(double amplitude, double omega) {
  return amplitude * std::abs(QuarterCarBodyTransfer(omega));
}

std::unique_ptr<DynamicModel> QuarterCarWithStop(double k) {
  ModelSpec spec = Spec("quarter_car");
  spec.connections = {
      {"suspension",
       false,
       {{"bump_stop", "stop", {{"gap_compression", 0.02}, {"gap_rebound", 1.0}, {"k", k}}}}}};
  return BuildModel(spec);
}

double WorstRelative(const std::vector<double>& a, const std::vector<double>& b) {
  double peak = 0.0, worst = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    peak = std::max(peak, std::abs(b[i]));
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst / peak;
}

int OutputIndex(const std::string& topology, const std::string& name) {
  const std::vector<OutputInfo>& outs = FindTopology(topology)->info().outputs;
  for (size_t i = 0; i < outs.size(); ++i) {
    if (outs[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no output " << name << " in " << topology;
  return 0;
}

}  // namespace sprung::sim::testing
