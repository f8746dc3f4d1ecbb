#include "worker/sim/models/cab_3dof.h"

#include <string>
#include <utility>

#include "absl/strings/str_cat.h"

namespace sprung::sim {
namespace {

// DOFs in the seed's signs: bounce z (up), pitch theta (front down positive: z_fl = z - lc1
// theta) and roll phi (left side up positive: z_fl = z + lcfl phi).
enum { kBounce = 0, kPitch = 1, kRoll = 2 };
// Mounts, connections and input channels share one order: fl, fr, rl, rr (seed q1, q3, q2, q4).
constexpr const char* kMounts[4] = {"fl", "fr", "rl", "rr"};
constexpr int kNumMounts = 4;

// A point of the cab relative to its centre of mass; its vertical motion is
// z - ahead theta + left phi (seed 001 eqs. 1-5).
struct Point {
  double ahead;  // m in front of the centre of mass
  double left;   // m to the left of it
};

class Cab3DofModel final : public DynamicModel {
 public:
  Cab3DofModel(Eigen::MatrixXd mass, std::vector<InputChannel> inputs,
               std::vector<ModelConnection> conns, const Point (&mounts)[4], Point seat,
               int num_outputs)
      : DynamicModel({"bounce", "pitch", "roll"}, std::move(mass), std::move(inputs),
                     std::move(conns), num_outputs),
        seat_(seat) {
    for (int i = 0; i < kNumMounts; ++i) mounts_[i] = mounts[i];
  }

  // Order as in Cab3Dof's info_.outputs.
  void Outputs(const Snapshot& s, double* out) const override {
    int o = 0;
    out[o++] = Vertical(s.q, seat_);
    out[o++] = Vertical(s.qdd, seat_);
    for (int dof : {kBounce, kPitch, kRoll}) {
      out[o++] = s.q[dof];
      out[o++] = s.qd[dof];
      out[o++] = s.qdd[dof];
    }
    for (int i = 0; i < kNumMounts; ++i) out[o++] = Vertical(s.qdd, mounts_[i]);
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.deflection[i];
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.force[i];
    for (int i = 0; i < kNumMounts; ++i) out[o++] = s.u[i];
  }

 private:
  static double Vertical(const double* q, Point p) {
    return q[kBounce] - p.ahead * q[kPitch] + p.left * q[kRoll];
  }

  Point mounts_[4];
  Point seat_;
};

class Cab3Dof final : public DynamicTopology {
 public:
  Cab3Dof() {
    info_.name = "cab_3dof";
    info_.description =
        "Three-DOF truck cab (bounce, pitch, roll) on four spring-damper mounts driven by the "
        "frame's vertical motion at each mount (seed 001). Rear mounts see a road input "
        "lc1 + lc2 later.";
    info_.dynamic = true;
    // Seed 001 Table 2 gives m, Icx, Icy; its lengths were lost in extraction, so the geometry
    // is a plausible heavy-truck cab (docs/models.md). Stiffness: mid-range of the bench values
    // 23,112 to 23,897 N/m; damping: the bench values behind the printed deviations
    // (127 / 0.0906, 143 / 0.1022, 151 / 0.1085, 128 / 0.0910 N s/m).
    info_.parameters = {
        {"m", "kg", "cab system mass (cab, seat, driver)", 865.0, 1.0, 1.0e5},
        {"Icx", "kg m^2", "roll moment of inertia about the centre of mass", 816.0, 0.01, 1.0e6},
        {"Icy", "kg m^2", "pitch moment of inertia about the centre of mass", 778.0, 0.01, 1.0e6},
        {"lc1", "m", "centre of mass to the front mounts, longitudinal", 0.7, 0.0, 5.0},
        {"lc2", "m", "centre of mass to the rear mounts, longitudinal", 0.9, 0.0, 5.0},
        {"lcfl", "m", "centre of mass to the front-left mount, lateral", 0.55, 0.0, 3.0},
        {"lcfr", "m", "centre of mass to the front-right mount, lateral", 0.55, 0.0, 3.0},
        {"lcrl", "m", "centre of mass to the rear-left mount, lateral", 0.5, 0.0, 3.0},
        {"lcrr", "m", "centre of mass to the rear-right mount, lateral", 0.5, 0.0, 3.0},
        {"rx", "m", "seat point ahead of the centre of mass", 0.4, -5.0, 5.0},
        {"ry", "m", "seat point left of the centre of mass (driver on the left)", 0.45, -3.0, 3.0},
        {"k_fl", "N/m", "front-left mount stiffness", 23500.0, 0.0, 1.0e7},
        {"k_fr", "N/m", "front-right mount stiffness", 23500.0, 0.0, 1.0e7},
        {"k_rl", "N/m", "rear-left mount stiffness", 23500.0, 0.0, 1.0e7},
        {"k_rr", "N/m", "rear-right mount stiffness", 23500.0, 0.0, 1.0e7},
        {"c_fl", "N s/m", "front-left mount damping", 1402.0, 0.0, 1.0e6},
        {"c_fr", "N s/m", "front-right mount damping", 1399.0, 0.0, 1.0e6},
        {"c_rl", "N s/m", "rear-left mount damping", 1392.0, 0.0, 1.0e6},
        {"c_rr", "N s/m", "rear-right mount damping", 1407.0, 0.0, 1.0e6},
    };
    info_.outputs = {
        {"seat_disp", "m", "vertical displacement at the seat point (rx, ry)"},
        {"seat_acc", "m/s^2", "vertical acceleration at the seat point (rx, ry)"},
        {"bounce_disp", "m", "centre-of-mass displacement, up positive"},
        {"bounce_vel", "m/s", "centre-of-mass velocity"},
        {"bounce_acc", "m/s^2", "centre-of-mass acceleration"},
        {"pitch_angle", "rad", "pitch angle, front down positive (seed 001)"},
        {"pitch_rate", "rad/s", "pitch rate"},
        {"pitch_acc", "rad/s^2", "pitch acceleration"},
        {"roll_angle", "rad", "roll angle, left side up positive (seed 001)"},
        {"roll_rate", "rad/s", "roll rate"},
        {"roll_acc", "rad/s^2", "roll acceleration"},
    };
    for (const char* corner : kMounts) {
      info_.outputs.push_back(
          {absl::StrCat(corner, "_acc"), "m/s^2",
           absl::StrCat("cab vertical acceleration above the ", corner, " mount")});
    }
    for (const char* corner : kMounts) {
      info_.outputs.push_back(
          {absl::StrCat(corner, "_travel"), "m",
           absl::StrCat(corner, " mount travel cab - frame, extension positive")});
    }
    for (const char* corner : kMounts) {
      info_.outputs.push_back({absl::StrCat(corner, "_force"), "N",
                               absl::StrCat("dynamic ", corner, " mount force, tension positive")});
    }
    for (const char* corner : kMounts) {
      info_.outputs.push_back({absl::StrCat(corner, "_frame"), "m",
                               absl::StrCat("frame displacement under the ", corner, " mount")});
    }
    for (const char* corner : kMounts) {
      info_.input_channels.push_back(corner);
      info_.connections.push_back(
          {corner,
           absl::StrCat("between the cab and the frame at the ", corner, " mount"),
           {absl::StrCat(corner, "_spring:linear_spring"),
            absl::StrCat(corner, "_damper:linear_damper")}});
      builtins_.push_back({corner,
                           absl::StrCat(corner, "_spring"),
                           "linear_spring",
                           {{"k", absl::StrCat("k_", corner)}}});
      builtins_.push_back({corner,
                           absl::StrCat(corner, "_damper"),
                           "linear_damper",
                           {{"c", absl::StrCat("c_", corner)}}});
    }
  }

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }

  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override {
    auto p = [&](std::string_view name) { return GetParameter(values, name); };
    const double lc1 = p("lc1"), lc2 = p("lc2");
    const Point mounts[4] = {
        {lc1, p("lcfl")}, {lc1, -p("lcfr")}, {-lc2, p("lcrl")}, {-lc2, -p("lcrr")}};
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(3, 3);
    mass(kBounce, kBounce) = p("m");
    mass(kPitch, kPitch) = p("Icy");
    mass(kRoll, kRoll) = p("Icx");
    std::vector<ModelConnection> conns;
    std::vector<InputChannel> inputs;
    for (int i = 0; i < kNumMounts; ++i) {
      // Travel z_i - q_i (seed 001 eqs. 1-4); the framework applies -a_i F_i to the DOFs,
      // which is the seed's eqs. 6-8.
      std::vector<double> input(kNumMounts, 0.0);
      input[i] = -1.0;
      conns.push_back(
          {std::move(connections[i]), {1.0, -mounts[i].ahead, mounts[i].left}, std::move(input)});
      // A road profile reaches the rear mounts one mount spacing after the front ones.
      inputs.push_back({kMounts[i], i < 2 ? 0.0 : lc1 + lc2});
    }
    return std::make_unique<Cab3DofModel>(std::move(mass), std::move(inputs), std::move(conns),
                                          mounts, Point{p("rx"), p("ry")},
                                          static_cast<int>(info_.outputs.size()));
  }

 private:
  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
};

}  // namespace

const DynamicTopology& Cab3DofTopology() {
  static const Cab3Dof* const topology = new Cab3Dof();
  return *topology;
}

}  // namespace sprung::sim
