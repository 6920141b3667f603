// Secondary and later bounces against a closed form.
//
// Geometry: sunlight along d = -x (s = +x) falls on a square plate M of side L = 1 m centred at the
// origin with front normal n_M = (1, 1, 0)/sqrt 2 (incidence 45 deg, cos = 1/sqrt 2). Its specular
// reflection r = d - 2 (d.n) n = +y strikes a second plate R in the plane y = D, normal (0, -1, 0),
// large enough to catch every reflected ray; R is edge-on to the Sun, so it intercepts no
// primary ray and casts no shadow. R's own reflection goes back along -y to the very point of M it
// came from, strikes M's front at 45 deg again, and leaves along +x, back to the Sun.
//
// With W = E L^2 cos(45) the power M intercepts (Ziebart's W = E x pixel area, summed), and
// rho_s, rho_d of M (index 1) and R (index 2), the force of each bounce level is (see docs/conventions.md):
//   level 0 (M, primary):    F0 = (W/c)   [(1 - rho_s1) d  - (2 rho_s1 cos + 2/3 rho_d1) n_M]
//   level 1 (R, W1 = W rho_s1 along +y, cos = 1, n = -y):
//                            F1 = (W1/c)  [(1 - rho_s2) y  + (2 rho_s2 + 2/3 rho_d2) y]
//   level 2 (M, W2 = W1 rho_s2 along -y, cos = 1/sqrt 2):
//                            F2 = (W2/c)  [(1 - rho_s1)(-y) - (2 rho_s1 cos + 2/3 rho_d1) n_M]
//   after that the light escapes along +x.
// So --bounces 0 gives F0, --bounces 1 gives F0 + F1, and --bounces >= 2 gives F0 + F1 + F2.
// Check: two perfect mirrors give -2 P A cos x: all the light turned back to the Sun.
#include <fmt/format.h>

#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

const double kD = 0.7313;  // not a pixel-centre coordinate: R is exactly edge-on

Spacecraft mirrorAndReceiver(const Optics& mirror, const Optics& receiver) {
  const Vec3 nM = Vec3(1, 1, 0).normalized();
  TriangleMesh m = squarePlate(Vec3::Zero(), nM, 1.0, Vec3::UnitZ());
  TriangleMesh r = squarePlate(Vec3(0, kD, 0), -Vec3::UnitY(), 2.0, Vec3::UnitX());
  return craftOf({m, r}, {mirror, receiver}, {{0, 0}, {1, 1}});
}

std::array<Vec3, 3> levelForces(const Optics& o1, const Optics& o2) {
  const Vec3 d = -Vec3::UnitX(), y = Vec3::UnitY(), nM = Vec3(1, 1, 0).normalized();
  const double cos45 = 1.0 / std::sqrt(2.0);
  const double momentum = kP * 1.0 * cos45;  // W / c
  const double w1 = momentum * o1.specular(), w2 = w1 * o2.specular();
  return {momentum * ((1.0 - o1.specular()) * d - (2.0 * o1.specular() * cos45 + (2.0 / 3.0) * o1.diffuse()) * nM),
          w1 * ((1.0 - o2.specular()) * y + (2.0 * o2.specular() + (2.0 / 3.0) * o2.diffuse()) * y),
          w2 * ((1.0 - o1.specular()) * (-y) - (2.0 * o1.specular() * cos45 + (2.0 / 3.0) * o1.diffuse()) * nM)};
}

TEST(Bounces, TwoPlatesAtEveryBounceLimit) {
  const std::vector<std::pair<Optics, Optics>> optics = {
      {{1.0, 1.0}, {0.0, 0.0}},   // mirror onto a black absorber
      {{1.0, 1.0}, {1.0, 1.0}},   // two mirrors: light returned to the Sun
      {{0.8, 0.75}, {0.5, 0.6}},  // mixed optics on both
  };
  for (const auto& [o1, o2] : optics) {
    const SrpModel model(mirrorAndReceiver(o1, o2));
    const auto f = levelForces(o1, o2);
    const Vec3 want[] = {f[0], f[0] + f[1], f[0] + f[1] + f[2], f[0] + f[1] + f[2]};
    for (int bounces = 0; bounces <= 3; ++bounces) {
      std::vector<double> errors;
      for (double pitch : {16e-3, 4e-3, 1e-3}) {
        TraceSettings s;
        s.pitch_m = pitch;
        s.bounces = bounces;
        const SrpResult r = model.compute(Vec3::UnitX(), s);
        errors.push_back(relErr(r.force_N, want[bounces]));
        EXPECT_EQ(r.hitsPerBounce.size(), static_cast<std::size_t>(bounces) + 1);
        if (bounces >= 1 && o1.specular() > 0) {
          EXPECT_EQ(r.hitsPerBounce[1], r.hitsPerBounce[0]);  // every reflection lands on R
        }
      }
      SCOPED_TRACE(fmt::format("mirror nu {} mu {}, receiver nu {} mu {}, bounces {}: {:.2e} {:.2e} {:.2e}", o1.reflectivity,
                               o1.specularity, o2.reflectivity, o2.specularity, bounces, errors[0], errors[1], errors[2]));
      EXPECT_LT(errors[2], 1e-3);
      EXPECT_LT(errors[2], 0.5 * errors[0]);
    }
  }
}

TEST(Bounces, TwoPerfectMirrorsReturnTheLight) {
  const SrpModel model(mirrorAndReceiver({1.0, 1.0}, {1.0, 1.0}));
  TraceSettings s;
  s.pitch_m = 1e-3;
  const SrpResult r = model.compute(Vec3::UnitX(), s);
  const Vec3 want = -2.0 * kP * (1.0 / std::sqrt(2.0)) * Vec3::UnitX();
  EXPECT_LT(relErr(r.force_N, want), 1e-3);
  // The return ray ends on the very point it left, so within float error of M's edge a few miss.
  const double primaryHits = static_cast<double>(r.hitsPerBounce[0]);
  EXPECT_NEAR(static_cast<double>(r.hitsPerBounce[2]), primaryHits, 1e-4 * primaryHits);
  EXPECT_EQ(r.hitsPerBounce[3], 0u);  // the third reflection escapes to the Sun
}

}  // namespace
}  // namespace pixsrp::test
