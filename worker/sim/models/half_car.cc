#include "worker/sim/models/half_car.h"

#include <utility>

namespace sprung::sim {
namespace {

// DOFs: bounce z (m, up positive) and pitch theta (rad, nose up positive), so the body moves by
// z + l1 theta at the front axle and z - l2 theta at the rear one.
enum { kBounce = 0, kPitch = 1 };
enum { kFront = 0, kRear = 1 };

class HalfCarModel final : public DynamicModel {
 public:
  HalfCarModel(double l1, double l2, Eigen::MatrixXd mass, std::vector<ModelConnection> conns,
               int num_outputs)
      : DynamicModel({"bounce", "pitch"}, std::move(mass), {{"front", 0.0}, {"rear", l1 + l2}},
                     std::move(conns), num_outputs),
        l1_(l1),
        l2_(l2) {}

  void Outputs(const Snapshot& s, double* out) const override {
    out[0] = s.q[kBounce];
    out[1] = s.qd[kBounce];
    out[2] = s.qdd[kBounce];
    out[3] = s.q[kPitch];
    out[4] = s.qd[kPitch];
    out[5] = s.qdd[kPitch];
    out[6] = s.q[kBounce] + l1_ * s.q[kPitch];
    out[7] = s.q[kBounce] - l2_ * s.q[kPitch];
    out[8] = s.qdd[kBounce] + l1_ * s.qdd[kPitch];
    out[9] = s.qdd[kBounce] - l2_ * s.qdd[kPitch];
    out[10] = s.deflection[kFront];
    out[11] = s.deflection[kRear];
    out[12] = s.force[kFront];
    out[13] = s.force[kRear];
    out[14] = s.u[kFront];
    out[15] = s.u[kRear];
  }

 private:
  double l1_;
  double l2_;
};

class HalfCar final : public DynamicTopology {
 public:
  HalfCar() {
    info_.name = "half_car";
    info_.description =
        "Two-DOF bounce-pitch half car, suspensions acting directly on the road (seed 004); "
        "rear input delayed by the wheelbase l1 + l2 over the speed.";
    info_.dynamic = true;
    info_.parameters = {
        {"m", "kg", "body mass", 1580.0, 1.0, 1.0e6},
        {"J", "kg m^2", "pitch moment of inertia about the centre of gravity", 2500.0, 0.01, 1.0e7},
        {"k1", "N/m", "front suspension stiffness (both wheels)", 29350.0, 0.0, 1.0e7},
        {"k2", "N/m", "rear suspension stiffness (both wheels)", 24730.0, 0.0, 1.0e7},
        {"c1", "N s/m", "front suspension damping", 3890.0, 0.0, 1.0e6},
        {"c2", "N s/m", "rear suspension damping", 2915.0, 0.0, 1.0e6},
        {"l1", "m", "centre of gravity to front axle", 1.00, 0.0, 10.0},
        {"l2", "m", "centre of gravity to rear axle", 1.43, 0.0, 10.0},
    };
    info_.outputs = {
        {"bounce_disp", "m", "centre-of-gravity displacement, up positive"},
        {"bounce_vel", "m/s", "centre-of-gravity velocity"},
        {"bounce_acc", "m/s^2", "centre-of-gravity acceleration"},
        {"pitch_angle", "rad", "pitch angle, nose up positive"},
        {"pitch_rate", "rad/s", "pitch rate"},
        {"pitch_acc", "rad/s^2", "pitch acceleration"},
        {"front_disp", "m", "body displacement above the front axle"},
        {"rear_disp", "m", "body displacement above the rear axle"},
        {"front_acc", "m/s^2", "body acceleration above the front axle"},
        {"rear_acc", "m/s^2", "body acceleration above the rear axle"},
        {"front_travel", "m", "front suspension travel body - road, extension positive"},
        {"rear_travel", "m", "rear suspension travel body - road, extension positive"},
        {"front_force", "N", "dynamic front suspension force, tension positive"},
        {"rear_force", "N", "dynamic rear suspension force, tension positive"},
        {"front_road", "m", "road displacement under the front axle"},
        {"rear_road", "m", "road displacement under the rear axle"},
    };
    info_.input_channels = {"front", "rear"};
    info_.connections = {
        {"front",
         "between the body at the front axle and the front road input",
         {"front_spring:linear_spring", "front_damper:linear_damper"}},
        {"rear",
         "between the body at the rear axle and the rear road input",
         {"rear_spring:linear_spring", "rear_damper:linear_damper"}},
    };
    builtins_ = {
        {"front", "front_spring", "linear_spring", {{"k", "k1"}}},
        {"front", "front_damper", "linear_damper", {{"c", "c1"}}},
        {"rear", "rear_spring", "linear_spring", {{"k", "k2"}}},
        {"rear", "rear_damper", "linear_damper", {{"c", "c2"}}},
    };
  }

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }

  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override {
    const double l1 = GetParameter(values, "l1");
    const double l2 = GetParameter(values, "l2");
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(2, 2);
    mass(kBounce, kBounce) = GetParameter(values, "m");
    mass(kPitch, kPitch) = GetParameter(values, "J");
    std::vector<ModelConnection> conns;
    conns.push_back({std::move(connections[kFront]), {1.0, l1}, {-1.0, 0.0}});
    conns.push_back({std::move(connections[kRear]), {1.0, -l2}, {0.0, -1.0}});
    return std::make_unique<HalfCarModel>(l1, l2, std::move(mass), std::move(conns),
                                          static_cast<int>(info_.outputs.size()));
  }

 private:
  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
};

}  // namespace

const DynamicTopology& HalfCarTopology() {
  static const HalfCar* const topology = new HalfCar();
  return *topology;
}

}  // namespace sprung::sim
