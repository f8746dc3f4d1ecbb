#include "worker/sim/models/quarter_car.h"

#include <utility>

namespace sprung::sim {
namespace {

// DOF, input and connection indices.
enum { kBody = 0, kWheel = 1 };
enum { kSuspension = 0, kTyre = 1 };

class QuarterCarModel final : public DynamicModel {
 public:
  using DynamicModel::DynamicModel;
  void Outputs(const Snapshot& s, double* out) const override {
    out[0] = s.q[kBody];
    out[1] = s.qd[kBody];
    out[2] = s.qdd[kBody];
    out[3] = s.q[kWheel];
    out[4] = s.qd[kWheel];
    out[5] = s.qdd[kWheel];
    out[6] = s.deflection[kSuspension];
    out[7] = s.rate[kSuspension];
    out[8] = s.force[kSuspension];
    // The tyre is reported the way tyre people read it: compression and contact force
    // positive, i.e. the negated extension and tension of the connection.
    out[9] = -s.deflection[kTyre];
    out[10] = -s.force[kTyre];
    out[11] = s.u[0];
    out[12] = s.ud[0];
  }
};

class QuarterCar final : public DynamicTopology {
 public:
  QuarterCar() {
    info_.name = "quarter_car";
    info_.description =
        "Two-DOF quarter car: body on the suspension, wheel on the tyre, road input. "
        "Defaults: seed 004 sports car.";
    info_.dynamic = true;
    info_.parameters = {
        {"ms", "kg", "sprung (body) mass of the corner", 395.0, 1.0, 1.0e5},
        {"mu", "kg", "unsprung (wheel) mass", 38.0, 0.1, 1.0e4},
        {"ks", "N/m", "suspension spring stiffness", 29300.0, 0.0, 1.0e7},
        {"cs", "N s/m", "suspension damping", 3000.0, 0.0, 1.0e6},
        {"kt", "N/m", "tyre vertical stiffness", 290000.0, 0.0, 1.0e8},
        {"ct", "N s/m", "tyre vertical damping", 3100.0, 0.0, 1.0e6},
    };
    info_.outputs = {
        {"body_disp", "m", "body displacement from static equilibrium, up positive"},
        {"body_vel", "m/s", "body velocity"},
        {"body_acc", "m/s^2", "body acceleration"},
        {"wheel_disp", "m", "wheel displacement from static equilibrium"},
        {"wheel_vel", "m/s", "wheel velocity"},
        {"wheel_acc", "m/s^2", "wheel acceleration"},
        {"susp_travel", "m", "suspension travel body - wheel, extension positive"},
        {"susp_vel", "m/s", "suspension extension rate"},
        {"susp_force", "N", "dynamic suspension force, tension positive"},
        {"tyre_deflection", "m", "dynamic tyre deflection road - wheel, compression positive"},
        {"tyre_force", "N", "dynamic tyre contact force, compression positive"},
        {"road_disp", "m", "road displacement under the wheel"},
        {"road_vel", "m/s", "road vertical velocity under the wheel"},
    };
    info_.input_channels = {"road"};
    info_.connections = {
        {"suspension",
         "between body and wheel (deflection body - wheel)",
         {"spring:linear_spring", "damper:linear_damper"}},
        {"tyre",
         "between wheel and road (deflection wheel - road)",
         {"tyre_spring:linear_spring", "tyre_damper:linear_damper"}},
    };
    builtins_ = {
        {"suspension", "spring", "linear_spring", {{"k", "ks"}}},
        {"suspension", "damper", "linear_damper", {{"c", "cs"}}},
        {"tyre", "tyre_spring", "linear_spring", {{"k", "kt"}}},
        {"tyre", "tyre_damper", "linear_damper", {{"c", "ct"}}},
    };
  }

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }

  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override {
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(2, 2);
    mass(kBody, kBody) = GetParameter(values, "ms");
    mass(kWheel, kWheel) = GetParameter(values, "mu");
    std::vector<ModelConnection> conns;
    conns.push_back({std::move(connections[kSuspension]), {1.0, -1.0}, {0.0}});
    conns.push_back({std::move(connections[kTyre]), {0.0, 1.0}, {-1.0}});
    return std::make_unique<QuarterCarModel>(
        std::vector<std::string>{"body", "wheel"}, std::move(mass),
        std::vector<InputChannel>{{"road", 0.0}}, std::move(conns),
        static_cast<int>(info_.outputs.size()));
  }

 private:
  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
};

}  // namespace

const DynamicTopology& QuarterCarTopology() {
  static const QuarterCar* const topology = new QuarterCar();
  return *topology;
}

}  // namespace sprung::sim
