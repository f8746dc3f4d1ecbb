#include "worker/sim/models/cab_6dof.h"

#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "worker/sim/elements/air_spring_damper_types.h"
#include "worker/sim/elements/element_registry.h"

namespace sprung::sim {
namespace {

// DOFs of the centre of mass, ISO 8855 axes (x forward, y left, z up) and right-handed small
// rotations about them: roll raises the left side, pitch lowers the front (as in seed 001),
// yaw turns the nose left. A cab point r = (ahead, left, up) moves by
//   dx = x + up pitch - left yaw,  dy = y + ahead yaw - up roll,  dz = z + left roll - ahead pitch.
enum { kX = 0, kY, kZ, kRoll, kPitch, kYaw, kNumDofs };
constexpr const char* kMounts[4] = {"fl", "fr", "rl", "rr"};
constexpr int kNumMounts = 4;
// Connections: 4 vertical air units, 4 lateral bushings, 4 longitudinal bushings.
constexpr int kLatBase = 4;
constexpr int kLongBase = 8;
// Input channels: the four vertical ones share the mount order.
enum { kLatFront = 4, kLatRear = 5, kLong = 6, kNumInputs = 7 };

struct Point {
  double ahead, left, up;  // m from the centre of mass
};

class Cab6DofModel final : public DynamicModel {
 public:
  Cab6DofModel(Eigen::MatrixXd mass, std::vector<InputChannel> inputs,
               std::vector<ModelConnection> conns, const Point (&mounts)[4], Point seat,
               int num_outputs)
      : DynamicModel({"x", "y", "z", "roll", "pitch", "yaw"}, std::move(mass), std::move(inputs),
                     std::move(conns), num_outputs),
        seat_(seat) {
    for (int i = 0; i < kNumMounts; ++i) mounts_[i] = mounts[i];
  }

  // Order as in Cab6Dof's info_.outputs.
  void Outputs(const Snapshot& s, double* out) const override {
    int o = 0;
    out[o++] = Dx(s.qdd, seat_);
    out[o++] = Dy(s.qdd, seat_);
    out[o++] = Dz(s.qdd, seat_);
    for (int dof = 0; dof < kNumDofs; ++dof) out[o++] = s.q[dof];
    for (int dof = 0; dof < kNumDofs; ++dof) out[o++] = s.qdd[dof];
    for (int i = 0; i < kNumMounts; ++i) out[o++] = Dz(s.qdd, mounts_[i]);
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.deflection[i];
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.force[i];
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.force[kLatBase + i];
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.force[kLongBase + i];
  }

 private:
  static double Dx(const double* q, Point p) { return q[kX] + p.up * q[kPitch] - p.left * q[kYaw]; }
  static double Dy(const double* q, Point p) { return q[kY] + p.ahead * q[kYaw] - p.up * q[kRoll]; }
  static double Dz(const double* q, Point p) {
    return q[kZ] + p.left * q[kRoll] - p.ahead * q[kPitch];
  }

  Point mounts_[4];
  Point seat_;
};

// The roles of element type `type` as model parameters "<prefix>_<role>", with the type's unit
// and range; `defaults` (in role order) replace the type's defaults when given.
void AddRoleParameters(const char* type, const char* prefix, const char* what,
                       std::vector<double> defaults, ModelInfo* info, BuiltinElement* element) {
  const ElementType* t = FindElementType(type);
  SPRUNG_CHECK(t != nullptr);
  for (size_t r = 0; r < t->info.parameters.size(); ++r) {
    ParameterInfo p = t->info.parameters[r];
    const std::string role = p.name;
    p.name = absl::StrCat(prefix, "_", role);
    p.description = absl::StrCat(what, ": ", p.description);
    if (r < defaults.size()) p.default_value = defaults[r];
    element->roles.push_back({role, p.name});
    info->parameters.push_back(std::move(p));
  }
}

class Cab6Dof final : public DynamicTopology {
 public:
  Cab6Dof() {
    info_.name = "cab_6dof";
    info_.description =
        "Six-DOF commercial-vehicle cab on four air spring-damper units (seed 002 force laws) "
        "and lateral / longitudinal mount bushings; seven frame channels (4 vertical, "
        "2 lateral, 1 longitudinal). Modes near seed 002's roll 0.973, pitch 1.316, vertical "
        "2.181 and lateral 7.827 Hz.";
    info_.dynamic = true;
    // Tuned so the linearised modes match seed 002 Table 2 (docs/models.md lists the result).
    // The air springs' stiffness about the ride position is the seed fits' linear terms
    // (front 2.8 kN/m, rear 33.4 kN/m), so the mass centre sits 0.35 m ahead of the rear mounts
    // and the cab is light (the seed's model omits interior components).
    info_.parameters = {
        {"m", "kg", "cab mass", 440.0, 1.0, 1.0e5},
        {"Ixx", "kg m^2", "roll moment of inertia about the centre of mass", 400.0, 0.01, 1.0e6},
        {"Iyy", "kg m^2", "pitch moment of inertia about the centre of mass", 140.0, 0.01, 1.0e6},
        {"Izz", "kg m^2", "yaw moment of inertia about the centre of mass", 260.0, 0.01, 1.0e6},
        {"lf", "m", "centre of mass to the front mounts, longitudinal", 1.45, 0.0, 5.0},
        {"lr", "m", "centre of mass to the rear mounts, longitudinal", 0.35, 0.0, 5.0},
        {"yf", "m", "half track of the front mounts", 0.45, 0.0, 3.0},
        {"yr", "m", "half track of the rear mounts", 0.50, 0.0, 3.0},
        {"h", "m", "height of the centre of mass above the mount points", 0.40, -3.0, 3.0},
        {"seat_x", "m", "seat-floor point ahead of the centre of mass", 0.80, -5.0, 5.0},
        {"seat_y", "m", "seat-floor point left of the centre of mass (driver)", 0.50, -3.0, 3.0},
        {"seat_z", "m", "seat-floor point above the centre of mass", -0.30, -3.0, 3.0},
        {"k_lat_front", "N/m", "lateral bushing stiffness per front mount", 240000.0, 0.0, 1.0e9},
        {"k_lat_rear", "N/m", "lateral bushing stiffness per rear mount", 370000.0, 0.0, 1.0e9},
        {"k_long_front", "N/m", "longitudinal bushing stiffness per front mount", 210000.0, 0.0,
         1.0e9},
        {"k_long_rear", "N/m", "longitudinal bushing stiffness per rear mount", 140000.0, 0.0,
         1.0e9},
        {"c_lat", "N s/m", "lateral bushing damping per mount", 1000.0, 0.0, 1.0e7},
        {"c_long", "N s/m", "longitudinal bushing damping per mount", 1000.0, 0.0, 1.0e7},
    };
    // The left and right units of an axle share one set of coefficients, as in the seed, so
    // each of its design variables is one parameter here.
    using S = Seed002AirUnit;
    BuiltinElement front_spring{"", "", "polynomial_spring", {}};
    AddRoleParameters("polynomial_spring", "front", "front air spring", {}, &info_, &front_spring);
    BuiltinElement rear_spring{"", "", "piecewise_spring", {}};
    AddRoleParameters("piecewise_spring", "rear", "rear air spring", {}, &info_, &rear_spring);
    BuiltinElement front_damper{"", "", "power_law_damper", {}};
    AddRoleParameters("power_law_damper", "front_damper", "front damper",
                      {S::FrontC(), S::kFrontEta, S::kFrontN}, &info_, &front_damper);
    BuiltinElement rear_damper{"", "", "power_law_damper", {}};
    AddRoleParameters("power_law_damper", "rear_damper", "rear damper",
                      {S::RearC(), S::kRearEta, S::kRearN}, &info_, &rear_damper);

    info_.outputs = {
        {"seat_x_acc", "m/s^2", "longitudinal acceleration at the seat-floor point"},
        {"seat_y_acc", "m/s^2", "lateral acceleration at the seat-floor point"},
        {"seat_z_acc", "m/s^2", "vertical acceleration at the seat-floor point"},
        {"x_disp", "m", "centre-of-mass longitudinal displacement, forward positive"},
        {"y_disp", "m", "centre-of-mass lateral displacement, left positive"},
        {"z_disp", "m", "centre-of-mass vertical displacement, up positive"},
        {"roll_angle", "rad", "roll angle, left side up positive"},
        {"pitch_angle", "rad", "pitch angle, front down positive"},
        {"yaw_angle", "rad", "yaw angle, nose left positive"},
        {"x_acc", "m/s^2", "centre-of-mass longitudinal acceleration"},
        {"y_acc", "m/s^2", "centre-of-mass lateral acceleration"},
        {"z_acc", "m/s^2", "centre-of-mass vertical acceleration"},
        {"roll_acc", "rad/s^2", "roll acceleration"},
        {"pitch_acc", "rad/s^2", "pitch acceleration"},
        {"yaw_acc", "rad/s^2", "yaw acceleration"},
    };
    auto add_outputs = [&](const char* suffix, const char* unit, const std::string& what) {
      for (const char* m : kMounts) {
        info_.outputs.push_back({absl::StrCat(m, suffix), unit, absl::StrCat(m, " ", what)});
      }
    };
    add_outputs("_acc", "m/s^2", "cab vertical acceleration above the mount (upper end)");
    add_outputs("_travel", "m", "air unit travel cab - frame, extension positive");
    add_outputs("_force", "N", "dynamic air unit force, tension positive");
    add_outputs("_lat_force", "N", "lateral bushing force, tension (cab pulled right) positive");
    add_outputs("_long_force", "N", "longitudinal bushing force, tension positive");

    info_.input_channels = {"fl", "fr", "rl", "rr", "lat_front", "lat_rear", "long"};
    for (int i = 0; i < kNumMounts; ++i) {
      const std::string m = kMounts[i];
      const bool front = i < 2;
      BuiltinElement spring = front ? front_spring : rear_spring;
      BuiltinElement damper = front ? front_damper : rear_damper;
      spring.connection = damper.connection = m;
      spring.name = m + "_spring";
      damper.name = m + "_damper";
      info_.connections.push_back(
          {m,
           absl::StrCat("vertical air spring-damper unit between cab and frame at ", m),
           {absl::StrCat(spring.name, ":", spring.type),
            absl::StrCat(damper.name, ":", damper.type)}});
      builtins_.push_back(std::move(spring));
      builtins_.push_back(std::move(damper));
    }
    for (const char* dir : {"lat", "long"}) {
      for (int i = 0; i < kNumMounts; ++i) {
        const std::string c = absl::StrCat(kMounts[i], "_", dir);
        const char* axle = i < 2 ? "front" : "rear";
        info_.connections.push_back(
            {c,
             absl::StrCat(dir, " bushing between cab and frame at ", kMounts[i]),
             {c + "_spring:linear_spring", c + "_damper:linear_damper"}});
        builtins_.push_back(
            {c, c + "_spring", "linear_spring", {{"k", absl::StrCat("k_", dir, "_", axle)}}});
        builtins_.push_back({c, c + "_damper", "linear_damper", {{"c", absl::StrCat("c_", dir)}}});
      }
    }
  }

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }

  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override {
    auto p = [&](std::string_view name) { return GetParameter(values, name); };
    const double lf = p("lf"), lr = p("lr"), yf = p("yf"), yr = p("yr");
    // Mount points at the bushings, h below the centre of mass.
    const double up = -p("h");
    const Point mounts[4] = {{lf, yf, up}, {lf, -yf, up}, {-lr, yr, up}, {-lr, -yr, up}};
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(kNumDofs, kNumDofs);
    mass(kX, kX) = mass(kY, kY) = mass(kZ, kZ) = p("m");
    mass(kRoll, kRoll) = p("Ixx");
    mass(kPitch, kPitch) = p("Iyy");
    mass(kYaw, kYaw) = p("Izz");

    std::vector<ModelConnection> conns;
    auto add = [&](int c, std::vector<double> dof, int channel) {
      std::vector<double> input(kNumInputs, 0.0);
      input[channel] = -1.0;  // deflection = cab point - frame point
      conns.push_back({std::move(connections[c]), std::move(dof), std::move(input)});
    };
    // The rows are d(point motion)/d(q) from the kinematics above, one direction each.
    for (int i = 0; i < kNumMounts; ++i) {
      const Point& r = mounts[i];
      add(i, {0, 0, 1, r.left, -r.ahead, 0}, i);
    }
    // The frame is taken as rigid across its width: both mounts of an axle see the left rail's
    // lateral channel, and all four the one longitudinal channel.
    for (int i = 0; i < kNumMounts; ++i) {
      const Point& r = mounts[i];
      add(kLatBase + i, {0, 1, 0, -r.up, 0, r.ahead}, i < 2 ? kLatFront : kLatRear);
    }
    for (int i = 0; i < kNumMounts; ++i) {
      const Point& r = mounts[i];
      add(kLongBase + i, {1, 0, 0, 0, r.up, -r.left}, kLong);
    }
    // A road profile reaches the rear mounts one mount spacing after the front ones; the
    // longitudinal channel (second cross member) is referred to the front mounts.
    const double rear = lf + lr;
    // A road profile drives the four vertical channels; the lateral and longitudinal ones
    // move only when the scenario gives them their own excitation.
    std::vector<InputChannel> inputs = {{"fl", 0.0},
                                        {"fr", 0.0},
                                        {"rl", rear},
                                        {"rr", rear},
                                        {"lat_front", 0.0, false},
                                        {"lat_rear", rear, false},
                                        {"long", 0.0, false}};
    return std::make_unique<Cab6DofModel>(std::move(mass), std::move(inputs), std::move(conns),
                                          mounts, Point{p("seat_x"), p("seat_y"), p("seat_z")},
                                          static_cast<int>(info_.outputs.size()));
  }

 private:
  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
};

}  // namespace

const DynamicTopology& Cab6DofTopology() {
  static const Cab6Dof* const topology = new Cab6Dof();
  return *topology;
}

}  // namespace sprung::sim
