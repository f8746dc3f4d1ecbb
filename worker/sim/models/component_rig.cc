#include "worker/sim/models/component_rig.h"

#include <utility>

namespace sprung::sim {
namespace {

enum { kAssembly = 0, kScaled = 1 };
enum { kDisplacement = 0, kCommand = 1 };

class ComponentTestModel final : public DynamicModel {
 public:
  ComponentTestModel(Eigen::MatrixXd mass, std::vector<InputChannel> inputs,
                     std::vector<ModelConnection> conns, double f0, int num_outputs)
      : DynamicModel({"crosshead"}, std::move(mass), std::move(inputs), std::move(conns),
                     num_outputs),
        f0_(f0) {}

  void Outputs(const Snapshot& s, double* out) const override {
    const double scaled = s.u[kCommand] * s.force[kScaled];
    out[0] = f0_ + s.force[kAssembly] + scaled;
    out[1] = s.force[kAssembly];
    out[2] = scaled;
    out[3] = s.deflection[kAssembly];
    out[4] = s.rate[kAssembly];
    out[5] = s.u[kCommand];
  }

 private:
  double f0_;
};

class ComponentTest final : public DynamicTopology {
 public:
  ComponentTest() {
    info_.name = "component_test";
    info_.description =
        "Component test rig: measured displacement imposed across an element assembly, "
        "transmitted force out; a second connection's force is scaled by a measured command "
        "channel (e.g. an MR damper's voltage).";
    info_.dynamic = true;
    info_.parameters = {
        {"k", "N/m", "assembly stiffness", 0.0, -1.0e8, 1.0e8},
        {"c", "N s/m", "assembly viscous damping", 1000.0, 0.0, 1.0e7},
        {"f0", "N", "force offset (load-cell zero, preload)", 0.0, -1.0e7, 1.0e7},
    };
    info_.outputs = {
        {"force", "N", "transmitted force f0 + assembly + command * scaled, tension positive"},
        {"assembly_force", "N", "force of the assembly connection"},
        {"scaled_force", "N", "command times the force of the scaled connection"},
        {"displacement", "m", "imposed displacement (extension positive)"},
        {"velocity", "m/s", "imposed velocity"},
        {"command", "-", "measured command channel (units as recorded, e.g. V)"},
    };
    info_.input_channels = {"displacement", "command"};
    info_.connections = {
        {"assembly",
         "the tested assembly: deflection = imposed displacement",
         {"spring:linear_spring", "damper:linear_damper"}},
        {"scaled",
         "elements whose force is multiplied by the command channel; same deflection",
         {}},
    };
    builtins_ = {
        {"assembly", "spring", "linear_spring", {{"k", "k"}}},
        {"assembly", "damper", "linear_damper", {{"c", "c"}}},
    };
  }

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }

  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override {
    // The solver integrates degrees of freedom; a rig with imposed motion has none, so the
    // crosshead is one unit mass that no connection acts on (it stays at rest).
    Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(1, 1);
    std::vector<ModelConnection> conns;
    conns.push_back({std::move(connections[kAssembly]), {0.0}, {1.0, 0.0}});
    conns.push_back({std::move(connections[kScaled]), {0.0}, {1.0, 0.0}});
    // The command is a measured signal, not a road: only its own excitation drives it.
    std::vector<InputChannel> inputs = {{"displacement", 0.0, false}, {"command", 0.0, false}};
    return std::make_unique<ComponentTestModel>(std::move(mass), std::move(inputs),
                                                std::move(conns), GetParameter(values, "f0"),
                                                static_cast<int>(info_.outputs.size()));
  }

 private:
  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
};

}  // namespace

const DynamicTopology& ComponentTestTopology() {
  static const ComponentTest* const topology = new ComponentTest();
  return *topology;
}

}  // namespace sprung::sim
