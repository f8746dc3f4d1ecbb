#include "worker/sim/modal.h"

#include <cmath>
#include <numbers>
#include <string>

#include "gtest/gtest.h"

namespace sprung::sim {
namespace {

ModelSpec Spec(const std::string& topology) {
  ModelSpec spec;
  spec.topology = topology;
  return spec;
}

TEST(QuarterCarModal, FrequenciesMatchClosedFormRootsOfTheUndamped2x2Problem) {
  absl::StatusOr<ModalResult> r = ModalAnalysis(Spec("quarter_car"));
  ASSERT_TRUE(r.ok()) << r.status();
  // det(K - w^2 M) = ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0.
  const double ms = 395, mu = 38, ks = 29300, kt = 290000;
  const double a = ms * mu, b = -(ms * (ks + kt) + mu * ks), c = ks * kt;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double w1 = std::sqrt((-b - disc) / (2 * a)), w2 = std::sqrt((-b + disc) / (2 * a));
  ASSERT_EQ(r->modes.size(), 2u);
  EXPECT_NEAR(r->modes[0].undamped_rad_s, w1, 1e-9 * w1);
  EXPECT_NEAR(r->modes[1].undamped_rad_s, w2, 1e-9 * w2);
  EXPECT_NEAR(r->modes[0].undamped_hz, w1 / (2 * std::numbers::pi), 1e-9);
  EXPECT_EQ(r->dofs, (std::vector<std::string>{"body", "wheel"}));
  // Body mode: body leads, wheel follows a little; wheel hop: wheel leads.
  EXPECT_DOUBLE_EQ(r->modes[0].shape[0], 1.0);
  EXPECT_GT(r->modes[0].shape[1], 0.0);
  EXPECT_LT(r->modes[0].shape[1], 0.2);
  EXPECT_DOUBLE_EQ(std::abs(r->modes[1].shape[1]), 1.0);
}

TEST(QuarterCarModal, DampingRatiosMatchTheQuarterCarCharacteristicPolynomial) {
  // Without tyre damping and with light suspension damping the damped eigenvalues follow from
  // the quartic det(M s^2 + C s + K) = 0; check the body mode against an independent
  // single-mode estimate zeta = c_modal / (2 m_modal w) within 2 %.
  absl::StatusOr<ModalResult> r = ModalAnalysis(Spec("quarter_car"), {{"cs", 300.0}, {"ct", 0.0}});
  ASSERT_TRUE(r.ok()) << r.status();
  const double ms = 395, mu = 38, cs = 300;
  const Mode& body = r->modes[0];
  const double phi_w = body.shape[1];  // body entry is 1
  const double m_modal = ms + mu * phi_w * phi_w;
  const double c_modal = cs * (1 - phi_w) * (1 - phi_w);
  const double zeta = c_modal / (2 * m_modal * body.undamped_rad_s);
  EXPECT_NEAR(body.damping_ratio, zeta, 0.02 * zeta);
  EXPECT_GT(body.damped_hz, 0.0);
  EXPECT_LT(body.damped_hz, body.undamped_hz);
}

TEST(HalfCarModal, Seed004UndampedFrequenciesAre5Point4652And6Point0273RadPerSecond) {
  absl::StatusOr<ModalResult> r = ModalAnalysis(Spec("half_car"));
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->modes.size(), 2u);
  EXPECT_NEAR(r->modes[0].undamped_rad_s, 5.4652, 5.4652 * 2e-5);
  EXPECT_NEAR(r->modes[1].undamped_rad_s, 6.0273, 6.0273 * 2e-5);
  EXPECT_EQ(r->dofs, (std::vector<std::string>{"body.z", "body.pitch"}));
  for (const Mode& m : r->modes) {
    EXPECT_GT(m.damping_ratio, 0.0);
    EXPECT_LT(m.damping_ratio, 1.0);
  }
}

TEST(Modal, UserAddedSpringAddsToTheBuiltInStiffness) {
  // A 10 kN/m helper spring in the suspension equals raising ks by 10 kN/m.
  ModelSpec with_helper = Spec("quarter_car");
  with_helper.connections = {{"suspension", false, {{"linear_spring", "helper", {{"k", 1e4}}}}}};
  absl::StatusOr<ModalResult> a = ModalAnalysis(with_helper);
  absl::StatusOr<ModalResult> b = ModalAnalysis(Spec("quarter_car"), {{"ks", 39300.0}});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->modes[0].undamped_rad_s, b->modes[0].undamped_rad_s, 1e-9);
  // Replacing the defaults with the helper alone leaves only 10 kN/m and no damping.
  with_helper.connections[0].replace_defaults = true;
  absl::StatusOr<ModalResult> c = ModalAnalysis(with_helper);
  absl::StatusOr<ModalResult> d = ModalAnalysis(Spec("quarter_car"), {{"ks", 1e4}, {"cs", 0.0}});
  ASSERT_TRUE(c.ok() && d.ok());
  EXPECT_NEAR(c->modes[0].undamped_rad_s, d->modes[0].undamped_rad_s, 1e-9);
  EXPECT_NEAR(c->modes[0].damping_ratio, d->modes[0].damping_ratio, 1e-9);
}

TEST(Modal, RefusesStaticModelsUnknownTopologiesAndBadValuesNamingThem) {
  EXPECT_EQ(ModalAnalysis(Spec("zdt1")).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(std::string(ModalAnalysis(Spec("hexapod")).status().message())
                .rfind("model.topology: unknown topology 'hexapod' (known: quarter_car, ", 0),
            0u);
  EXPECT_EQ(ModalAnalysis(Spec("quarter_car"), {{"ms", -1.0}}).status().message(),
            "parameter ms = -1 is outside [1, 100000] kg");
}

}  // namespace
}  // namespace sprung::sim
