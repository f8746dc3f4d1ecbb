#include "worker/sim/models/quarter_car_top_mount.h"

#include <utility>

#include "worker/sim/elements/series_damper_mount.h"

namespace sprung::sim {
namespace {

// DOF and connection indices.
enum { kBody = 0, kWheel = 1 };
enum { kSpring = 0, kStrut = 1, kTyre = 2 };

class QuarterCarTopMountModel final : public DynamicModel {
 public:
  // `strut` is the built-in series element of the strut connection (owned by this model's
  // connections, so it lives as long as the model), or nullptr when the request replaced it;
  // `strut_offset` its state offset in the element-state block.
  QuarterCarTopMountModel(std::vector<std::string> dofs, Eigen::MatrixXd mass,
                          std::vector<InputChannel> inputs,
                          std::vector<ModelConnection> connections, int num_outputs)
      : DynamicModel(std::move(dofs), std::move(mass), std::move(inputs), std::move(connections),
                     num_outputs) {
    const Connection& c = this->connections()[kStrut].forces;
    if (c.num_elements() > 0) {
      strut_ = dynamic_cast<const SeriesDamperMount*>(&c.element(0));
      strut_offset_ = state_offset(kStrut) + c.element_state_offset(0);
    }
  }

  void Outputs(const Snapshot& s, double* out) const override {
    out[0] = s.q[kBody];
    out[1] = s.qd[kBody];
    out[2] = s.qdd[kBody];
    out[3] = s.q[kWheel];
    out[4] = s.qd[kWheel];
    out[5] = s.qdd[kWheel];
    out[6] = s.deflection[kSpring];  // = xb - xw, the strut sees the same
    // Without the built-in strut element there is no mount: its deformation is reported as 0
    // and the strut connection's force as both forces.
    const double* state = strut_ != nullptr ? s.states + strut_offset_ : nullptr;
    const double tmd = state != nullptr ? SeriesDamperMount::MountDeflection(state) : 0.0;
    out[7] = tmd;
    out[8] = s.deflection[kSpring] - tmd;  // damper travel Xk - Xw
    // Damper and mount carry the same force (massless node); user elements added to the strut
    // connection act in parallel with both and are not part of either.
    const double through = state != nullptr ? strut_->MountForce(state) : s.force[kStrut];
    out[9] = through;
    out[10] = through;
    out[11] = s.force[kSpring] + s.force[kStrut];
    out[12] = -s.deflection[kTyre];
    out[13] = -s.force[kTyre];
    out[14] = s.u[0];
    out[15] = s.ud[0];
  }

 private:
  const SeriesDamperMount* strut_ = nullptr;
  int strut_offset_ = 0;
};

class QuarterCarTopMount final : public DynamicTopology {
 public:
  QuarterCarTopMount() {
    info_.name = "quarter_car_top_mount";
    info_.description =
        "Seed 000 quarter vehicle: body on a main spring and a damper in series with a rubber "
        "top mount (cubic elastic + Berg friction + Maxwell), wheel on the tyre, road input.";
    info_.dynamic = true;
    // Readings of seed 000's Table 1 and the nominal strut: docs/models.md.
    info_.parameters = {
        {"mb", "kg", "body (sprung) mass of the corner", 270.8, 1.0, 1.0e5},
        {"mw", "kg", "wheel (unsprung) mass", 46.5, 0.1, 1.0e4},
        {"ks", "N/m", "main spring stiffness", 32000.0, 0.0, 1.0e7},
        {"kt", "N/m", "tyre vertical stiffness", 320000.0, 0.0, 1.0e8},
        {"ct", "N s/m", "tyre vertical damping", 200.0, 0.0, 1.0e6},
        {"c", "N s/m", "damper linear damping", 1500.0, 1.0, 1.0e6},
        {"ke1", "N/m", "top mount linear stiffness", 5.0e5, 0.0, 1.0e10},
        {"ke2", "N/m^2", "top mount quadratic stiffness", 0.0, -1.0e13, 1.0e13},
        {"ke3", "N/m^3", "top mount cubic stiffness", 2.0e10, -1.0e16, 1.0e16},
        {"ffr_max", "N", "top mount maximum friction force", 30.0, 0.0, 1.0e5},
        {"x_fr", "m", "top mount friction development displacement", 2.0e-4, 1.0e-7, 0.1},
        {"kd", "N/m", "top mount Maxwell spring stiffness", 2.0e5, 0.0, 1.0e10},
        {"cd", "N s/m", "top mount Maxwell damping", 200.0, 1.0e-3, 1.0e7},
        {"fd", "-", "scale of the top mount's viscous damping (seed 000's Fd)", 1.0, 0.01, 100.0},
    };
    info_.outputs = {
        {"body_disp", "m", "body displacement from static equilibrium, up positive"},
        {"body_vel", "m/s", "body velocity"},
        {"body_acc", "m/s^2", "body acceleration"},
        {"wheel_disp", "m", "wheel displacement from static equilibrium"},
        {"wheel_vel", "m/s", "wheel velocity"},
        {"wheel_acc", "m/s^2", "wheel acceleration"},
        {"susp_travel", "m", "suspension travel body - wheel, extension positive"},
        {"tmd", "m", "top mount deformation Xb - Xk, extension positive"},
        {"damper_travel", "m", "damper travel Xk - Xw, extension positive"},
        {"damper_force", "N", "damper force, tension positive"},
        {"mount_force", "N", "top mount force on the body, tension positive (= damper_force)"},
        {"susp_force", "N", "total force between body and wheel, tension positive"},
        {"tyre_deflection", "m", "dynamic tyre deflection road - wheel, compression positive"},
        {"tyre_force", "N", "dynamic tyre contact force, compression positive"},
        {"road_disp", "m", "road displacement under the wheel"},
        {"road_vel", "m/s", "road vertical velocity under the wheel"},
    };
    info_.input_channels = {"road"};
    info_.connections = {
        {"suspension",
         "between body and wheel, parallel to the strut (deflection body - wheel)",
         {"spring:linear_spring"}},
        {"strut",
         "damper in series with the top mount, between body and wheel (deflection body - wheel)",
         {"strut:series_damper_mount"}},
        {"tyre",
         "between wheel and road (deflection wheel - road)",
         {"tyre_spring:linear_spring", "tyre_damper:linear_damper"}},
    };
    // The damper's power-law roles (cp, eta, n) stay unbound: they are addressed as strut.cp,
    // strut.eta, strut.n and default to a linear damper.
    builtins_ = {
        {"suspension", "spring", "linear_spring", {{"k", "ks"}}},
        {"strut",
         "strut",
         "series_damper_mount",
         {{"c", "c"},
          {"ke1", "ke1"},
          {"ke2", "ke2"},
          {"ke3", "ke3"},
          {"ffr_max", "ffr_max"},
          {"x_fr", "x_fr"},
          {"kd", "kd"},
          {"cd", "cd"},
          {"fd", "fd"}}},
        {"tyre", "tyre_spring", "linear_spring", {{"k", "kt"}}},
        {"tyre", "tyre_damper", "linear_damper", {{"c", "ct"}}},
    };
  }

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }

  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override {
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(2, 2);
    mass(kBody, kBody) = GetParameter(values, "mb");
    mass(kWheel, kWheel) = GetParameter(values, "mw");
    std::vector<ModelConnection> conns;
    conns.push_back({std::move(connections[kSpring]), {1.0, -1.0}, {0.0}});
    conns.push_back({std::move(connections[kStrut]), {1.0, -1.0}, {0.0}});
    conns.push_back({std::move(connections[kTyre]), {0.0, 1.0}, {-1.0}});
    return std::make_unique<QuarterCarTopMountModel>(
        std::vector<std::string>{"body", "wheel"}, std::move(mass),
        std::vector<InputChannel>{{"road", 0.0}}, std::move(conns),
        static_cast<int>(info_.outputs.size()));
  }

 private:
  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
};

}  // namespace

const DynamicTopology& QuarterCarTopMountTopology() {
  static const QuarterCarTopMount* const topology = new QuarterCarTopMount();
  return *topology;
}

}  // namespace sprung::sim
